# Calibration table of the turning-radius lookup: robot tethered, substrate metal, 160 Hz square. Written by `calibrate` (docs/calibration.md).
format: footpad_robot/calibration_table/1
robot: tethered
substrate: metal
frequency_hz: 160.0
waveform: square
min_speed_m_s: 0.0006
provenance:
  command: calibrate --robot tethered --substrate metal --freq 160 --seconds 6 --jobs 1 --out config/calibration/tethered_metal_160.yaml
  vpp: [100.0, 125.0, 150.0, 175.0, 200.0, 225.0, 250.0, 275.0, 300.0, 325.0, 350.0, 375.0, 400.0, 425.0, 450.0, 475.0, 500.0]
  bias_v: [-250.0, -240.0, -230.0, -220.0, -210.0, -200.0, -190.0, -180.0, -170.0, -160.0, -150.0, -140.0, -130.0, -120.0,
    -110.0, -100.0, -90.0, -80.0, -70.0, -60.0, -50.0, -40.0, -30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0,
    70.0, 80.0, 90.0, 100.0, 110.0, 120.0, 130.0, 140.0, 150.0, 160.0, 170.0, 180.0, 190.0, 200.0, 210.0, 220.0, 230.0, 240.0,
    250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 1
  run_time_s: 135.6
  fit: grid resolution (robot_control.lookup_fit.grid_fit_options)
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.000248029, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -240.0, speed_m_s: 0.000311072, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -230.0, speed_m_s: 0.000468976, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -220.0, speed_m_s: 0.00070295, curvature_1_m: 92.6173, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -210.0, speed_m_s: 0.00109757, curvature_1_m: 80.7827, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.00208771, curvature_1_m: 38.9372, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -190.0, speed_m_s: 0.00330665, curvature_1_m: 20.2789, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -180.0, speed_m_s: 0.00477589, curvature_1_m: 11.0695, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -170.0, speed_m_s: 0.00597969, curvature_1_m: 10.9324, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -160.0, speed_m_s: 0.00721955, curvature_1_m: 14.5014, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.0103692, curvature_1_m: 26.3575, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -140.0, speed_m_s: 0.015293, curvature_1_m: 33.0166, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -130.0, speed_m_s: 0.0190015, curvature_1_m: 37.3371, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -120.0, speed_m_s: 0.0208772, curvature_1_m: 47.4457, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -110.0, speed_m_s: 0.021916, curvature_1_m: 51.912, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0218413, curvature_1_m: 53.2513, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -90.0, speed_m_s: 0.0166558, curvature_1_m: 37.4891, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -80.0, speed_m_s: 0.0156882, curvature_1_m: 30.8928, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -70.0, speed_m_s: 0.0154778, curvature_1_m: 32.8998, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -60.0, speed_m_s: 0.0144087, curvature_1_m: 34.9824, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.0127261, curvature_1_m: 36.5511, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -40.0, speed_m_s: 0.0112829, curvature_1_m: 27.7929, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -30.0, speed_m_s: 0.0135418, curvature_1_m: 12.6921, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -20.0, speed_m_s: 0.011546, curvature_1_m: 11.6002, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -10.0, speed_m_s: 0.00544033, curvature_1_m: 20.2884, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.00500383, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 10.0, speed_m_s: 0.00544033, curvature_1_m: -20.2884, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 20.0, speed_m_s: 0.011546, curvature_1_m: -11.6002, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 30.0, speed_m_s: 0.0135418, curvature_1_m: -12.6921, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 40.0, speed_m_s: 0.0112829, curvature_1_m: -27.7929, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.0127261, curvature_1_m: -36.5511, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 60.0, speed_m_s: 0.0144087, curvature_1_m: -34.9824, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 70.0, speed_m_s: 0.0154778, curvature_1_m: -32.8998, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 80.0, speed_m_s: 0.0156882, curvature_1_m: -30.8928, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 90.0, speed_m_s: 0.0166558, curvature_1_m: -37.4891, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0218413, curvature_1_m: -53.2513, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 110.0, speed_m_s: 0.021916, curvature_1_m: -51.912, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 120.0, speed_m_s: 0.0208772, curvature_1_m: -47.4457, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 130.0, speed_m_s: 0.0190015, curvature_1_m: -37.3371, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 140.0, speed_m_s: 0.015293, curvature_1_m: -33.0166, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.0103692, curvature_1_m: -26.3575, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 160.0, speed_m_s: 0.00721955, curvature_1_m: -14.5014, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 170.0, speed_m_s: 0.00597969, curvature_1_m: -10.9324, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 180.0, speed_m_s: 0.00477589, curvature_1_m: -11.0695, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 190.0, speed_m_s: 0.00330665, curvature_1_m: -20.2789, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.00208771, curvature_1_m: -38.9372, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 210.0, speed_m_s: 0.00109757, curvature_1_m: -80.7827, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 220.0, speed_m_s: 0.00070295, curvature_1_m: -92.6173, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 230.0, speed_m_s: 0.000468976, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 240.0, speed_m_s: 0.000311072, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.000248029, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.000986071, curvature_1_m: 89.1003, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -240.0, speed_m_s: 0.00132039, curvature_1_m: 83.557, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -230.0, speed_m_s: 0.00217079, curvature_1_m: 47.5293, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -220.0, speed_m_s: 0.00324866, curvature_1_m: 27.3473, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -210.0, speed_m_s: 0.00459385, curvature_1_m: 17.407, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00618384, curvature_1_m: 12.4677, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -190.0, speed_m_s: 0.00739091, curvature_1_m: 17.2272, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -180.0, speed_m_s: 0.00826541, curvature_1_m: 22.1845, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -170.0, speed_m_s: 0.0112641, curvature_1_m: 34.1388, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -160.0, speed_m_s: 0.0164817, curvature_1_m: 39.6869, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0202283, curvature_1_m: 42.3817, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -140.0, speed_m_s: 0.0228807, curvature_1_m: 50.8919, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -130.0, speed_m_s: 0.0253215, curvature_1_m: 58.1365, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -120.0, speed_m_s: 0.0269634, curvature_1_m: 60.4141, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -110.0, speed_m_s: 0.0273786, curvature_1_m: 60.0323, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0190946, curvature_1_m: 37.9886, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -90.0, speed_m_s: 0.0192924, curvature_1_m: 40.9129, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -80.0, speed_m_s: 0.0177795, curvature_1_m: 33.0223, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -70.0, speed_m_s: 0.017607, curvature_1_m: 33.6674, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -60.0, speed_m_s: 0.0166289, curvature_1_m: 34.1556, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0152529, curvature_1_m: 35.5265, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -40.0, speed_m_s: 0.0132773, curvature_1_m: 35.1864, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -30.0, speed_m_s: 0.0152784, curvature_1_m: 8.97285, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -20.0, speed_m_s: 0.0217327, curvature_1_m: 15.3516, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -10.0, speed_m_s: 0.0190734, curvature_1_m: 8.6061, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.0181754, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 10.0, speed_m_s: 0.0190734, curvature_1_m: -8.6061, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 20.0, speed_m_s: 0.0217327, curvature_1_m: -15.3516, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 30.0, speed_m_s: 0.0152784, curvature_1_m: -8.97285, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 40.0, speed_m_s: 0.0132773, curvature_1_m: -35.1864, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0152529, curvature_1_m: -35.5265, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 60.0, speed_m_s: 0.0166289, curvature_1_m: -34.1556, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 70.0, speed_m_s: 0.017607, curvature_1_m: -33.6674, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 80.0, speed_m_s: 0.0177795, curvature_1_m: -33.0223, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 90.0, speed_m_s: 0.0192924, curvature_1_m: -40.9129, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0190946, curvature_1_m: -37.9886, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 110.0, speed_m_s: 0.0273786, curvature_1_m: -60.0323, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 120.0, speed_m_s: 0.0269634, curvature_1_m: -60.4141, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 130.0, speed_m_s: 0.0253215, curvature_1_m: -58.1365, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 140.0, speed_m_s: 0.0228807, curvature_1_m: -50.8919, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0202283, curvature_1_m: -42.3817, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 160.0, speed_m_s: 0.0164817, curvature_1_m: -39.6869, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 170.0, speed_m_s: 0.0112641, curvature_1_m: -34.1388, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 180.0, speed_m_s: 0.00826541, curvature_1_m: -22.1845, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 190.0, speed_m_s: 0.00739091, curvature_1_m: -17.2272, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00618384, curvature_1_m: -12.4677, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 210.0, speed_m_s: 0.00459385, curvature_1_m: -17.407, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 220.0, speed_m_s: 0.00324866, curvature_1_m: -27.3473, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 230.0, speed_m_s: 0.00217079, curvature_1_m: -47.5293, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 240.0, speed_m_s: 0.00132039, curvature_1_m: -83.557, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.000986071, curvature_1_m: -89.1003, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00290105, curvature_1_m: 38.391, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -240.0, speed_m_s: 0.00405661, curvature_1_m: 26.1595, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -230.0, speed_m_s: 0.00547716, curvature_1_m: 19.3502, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -220.0, speed_m_s: 0.00708717, curvature_1_m: 18.0641, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -210.0, speed_m_s: 0.0085931, curvature_1_m: 23.6605, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.00938613, curvature_1_m: 29.4663, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -190.0, speed_m_s: 0.01079, curvature_1_m: 41.6851, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -180.0, speed_m_s: 0.0161269, curvature_1_m: 47.0444, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -170.0, speed_m_s: 0.0197768, curvature_1_m: 50.7516, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -160.0, speed_m_s: 0.0236846, curvature_1_m: 51.4794, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0268488, curvature_1_m: 57.5395, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -140.0, speed_m_s: 0.0299416, curvature_1_m: 64.2256, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -130.0, speed_m_s: 0.0321545, curvature_1_m: 65.7599, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -120.0, speed_m_s: 0.0330382, curvature_1_m: 65.4326, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -110.0, speed_m_s: 0.0250268, curvature_1_m: 40.6688, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0221861, curvature_1_m: 38.9616, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -90.0, speed_m_s: 0.0194613, curvature_1_m: 32.4156, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -80.0, speed_m_s: 0.0201674, curvature_1_m: 32.2428, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -70.0, speed_m_s: 0.0200653, curvature_1_m: 32.1604, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -60.0, speed_m_s: 0.0192168, curvature_1_m: 31.4843, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0180564, curvature_1_m: 31.4545, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -40.0, speed_m_s: 0.0165104, curvature_1_m: 31.4996, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -30.0, speed_m_s: 0.014737, curvature_1_m: 29.0378, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -20.0, speed_m_s: 0.0303723, curvature_1_m: 12.7711, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -10.0, speed_m_s: 0.0284424, curvature_1_m: 7.35892, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0164731, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 10.0, speed_m_s: 0.0284424, curvature_1_m: -7.35892, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 20.0, speed_m_s: 0.0303723, curvature_1_m: -12.7711, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 30.0, speed_m_s: 0.014737, curvature_1_m: -29.0378, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 40.0, speed_m_s: 0.0165104, curvature_1_m: -31.4996, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0180564, curvature_1_m: -31.4545, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 60.0, speed_m_s: 0.0192168, curvature_1_m: -31.4843, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 70.0, speed_m_s: 0.0200653, curvature_1_m: -32.1604, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 80.0, speed_m_s: 0.0201674, curvature_1_m: -32.2428, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 90.0, speed_m_s: 0.0194613, curvature_1_m: -32.4156, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0221861, curvature_1_m: -38.9616, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 110.0, speed_m_s: 0.0250268, curvature_1_m: -40.6688, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 120.0, speed_m_s: 0.0330382, curvature_1_m: -65.4326, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 130.0, speed_m_s: 0.0321545, curvature_1_m: -65.7599, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 140.0, speed_m_s: 0.0299416, curvature_1_m: -64.2256, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0268488, curvature_1_m: -57.5395, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 160.0, speed_m_s: 0.0236846, curvature_1_m: -51.4794, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 170.0, speed_m_s: 0.0197768, curvature_1_m: -50.7516, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 180.0, speed_m_s: 0.0161269, curvature_1_m: -47.0444, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 190.0, speed_m_s: 0.01079, curvature_1_m: -41.6851, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.00938613, curvature_1_m: -29.4663, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 210.0, speed_m_s: 0.0085931, curvature_1_m: -23.6605, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 220.0, speed_m_s: 0.00708717, curvature_1_m: -18.0641, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 230.0, speed_m_s: 0.00547716, curvature_1_m: -19.3502, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 240.0, speed_m_s: 0.00405661, curvature_1_m: -26.1595, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00290105, curvature_1_m: -38.391, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00597593, curvature_1_m: 25.5941, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -240.0, speed_m_s: 0.00759131, curvature_1_m: 25.8078, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -230.0, speed_m_s: 0.00926757, curvature_1_m: 29.8754, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -220.0, speed_m_s: 0.0108135, curvature_1_m: 33.6759, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -210.0, speed_m_s: 0.0103105, curvature_1_m: 49.8263, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0143342, curvature_1_m: 56.2256, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -190.0, speed_m_s: 0.0185533, curvature_1_m: 59.3389, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -180.0, speed_m_s: 0.0226205, curvature_1_m: 59.2444, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -170.0, speed_m_s: 0.0267206, curvature_1_m: 58.6196, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -160.0, speed_m_s: 0.0303852, curvature_1_m: 60.7497, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0336125, curvature_1_m: 68.5089, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -140.0, speed_m_s: 0.0370456, curvature_1_m: 69.2855, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -130.0, speed_m_s: 0.0384402, curvature_1_m: 70.4028, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -120.0, speed_m_s: 0.0389208, curvature_1_m: 68.683, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -110.0, speed_m_s: 0.0261181, curvature_1_m: 34.2968, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0261153, curvature_1_m: 37.0635, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -90.0, speed_m_s: 0.022187, curvature_1_m: 30.4455, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -80.0, speed_m_s: 0.0229899, curvature_1_m: 29.8316, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -70.0, speed_m_s: 0.0229977, curvature_1_m: 29.2678, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -60.0, speed_m_s: 0.0222981, curvature_1_m: 28.0107, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0214947, curvature_1_m: 26.9658, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -40.0, speed_m_s: 0.0199984, curvature_1_m: 26.3559, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -30.0, speed_m_s: 0.0188706, curvature_1_m: 23.7623, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -20.0, speed_m_s: 0.0181362, curvature_1_m: 18.5364, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -10.0, speed_m_s: 0.0177686, curvature_1_m: 10.3579, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0179536, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 10.0, speed_m_s: 0.0177686, curvature_1_m: -10.3579, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 20.0, speed_m_s: 0.0181362, curvature_1_m: -18.5364, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 30.0, speed_m_s: 0.0188706, curvature_1_m: -23.7623, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 40.0, speed_m_s: 0.0199984, curvature_1_m: -26.3559, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0214947, curvature_1_m: -26.9658, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 60.0, speed_m_s: 0.0222981, curvature_1_m: -28.0107, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 70.0, speed_m_s: 0.0229977, curvature_1_m: -29.2678, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 80.0, speed_m_s: 0.0229899, curvature_1_m: -29.8316, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 90.0, speed_m_s: 0.022187, curvature_1_m: -30.4455, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0261153, curvature_1_m: -37.0635, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 110.0, speed_m_s: 0.0261181, curvature_1_m: -34.2968, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 120.0, speed_m_s: 0.0389208, curvature_1_m: -68.683, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 130.0, speed_m_s: 0.0384402, curvature_1_m: -70.4028, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 140.0, speed_m_s: 0.0370456, curvature_1_m: -69.2855, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0336125, curvature_1_m: -68.5089, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 160.0, speed_m_s: 0.0303852, curvature_1_m: -60.7497, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 170.0, speed_m_s: 0.0267206, curvature_1_m: -58.6196, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 180.0, speed_m_s: 0.0226205, curvature_1_m: -59.2444, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 190.0, speed_m_s: 0.0185533, curvature_1_m: -59.3389, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0143342, curvature_1_m: -56.2256, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 210.0, speed_m_s: 0.0103105, curvature_1_m: -49.8263, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 220.0, speed_m_s: 0.0108135, curvature_1_m: -33.6759, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 230.0, speed_m_s: 0.00926757, curvature_1_m: -29.8754, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 240.0, speed_m_s: 0.00759131, curvature_1_m: -25.8078, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00597593, curvature_1_m: -25.5941, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.00945954, curvature_1_m: 38.4196, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -240.0, speed_m_s: 0.0111294, curvature_1_m: 40.43, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -230.0, speed_m_s: 0.0113568, curvature_1_m: 54.6714, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -220.0, speed_m_s: 0.0116575, curvature_1_m: 68.3742, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -210.0, speed_m_s: 0.0161518, curvature_1_m: 70.4244, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0205914, curvature_1_m: 69.2213, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -190.0, speed_m_s: 0.0249875, curvature_1_m: 66.6482, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -180.0, speed_m_s: 0.0291963, curvature_1_m: 65.0817, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -170.0, speed_m_s: 0.0332933, curvature_1_m: 64.8103, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -160.0, speed_m_s: 0.0370617, curvature_1_m: 67.2411, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0411361, curvature_1_m: 72.2313, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -140.0, speed_m_s: 0.0435904, curvature_1_m: 73.4889, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -130.0, speed_m_s: 0.0447901, curvature_1_m: 72.3466, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -120.0, speed_m_s: 0.0365502, curvature_1_m: 38.6041, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -110.0, speed_m_s: 0.0303233, curvature_1_m: 33.4787, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0306226, curvature_1_m: 34.9568, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -90.0, speed_m_s: 0.0249278, curvature_1_m: 27.899, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -80.0, speed_m_s: 0.026095, curvature_1_m: 26.9159, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -70.0, speed_m_s: 0.0263645, curvature_1_m: 25.9912, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -60.0, speed_m_s: 0.0266598, curvature_1_m: 24.4614, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.025515, curvature_1_m: 22.7843, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -40.0, speed_m_s: 0.0246595, curvature_1_m: 21.0887, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -30.0, speed_m_s: 0.0237742, curvature_1_m: 18.4642, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -20.0, speed_m_s: 0.0232297, curvature_1_m: 13.9011, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -10.0, speed_m_s: 0.0232001, curvature_1_m: 7.13166, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0231875, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 10.0, speed_m_s: 0.0232001, curvature_1_m: -7.13166, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 20.0, speed_m_s: 0.0232297, curvature_1_m: -13.9011, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 30.0, speed_m_s: 0.0237742, curvature_1_m: -18.4642, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 40.0, speed_m_s: 0.0246595, curvature_1_m: -21.0887, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.025515, curvature_1_m: -22.7843, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 60.0, speed_m_s: 0.0266598, curvature_1_m: -24.4614, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 70.0, speed_m_s: 0.0263645, curvature_1_m: -25.9912, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 80.0, speed_m_s: 0.026095, curvature_1_m: -26.9159, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 90.0, speed_m_s: 0.0249278, curvature_1_m: -27.899, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0306226, curvature_1_m: -34.9568, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 110.0, speed_m_s: 0.0303233, curvature_1_m: -33.4787, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 120.0, speed_m_s: 0.0365502, curvature_1_m: -38.6041, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 130.0, speed_m_s: 0.0447901, curvature_1_m: -72.3466, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 140.0, speed_m_s: 0.0435904, curvature_1_m: -73.4889, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0411361, curvature_1_m: -72.2313, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 160.0, speed_m_s: 0.0370617, curvature_1_m: -67.2411, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 170.0, speed_m_s: 0.0332933, curvature_1_m: -64.8103, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 180.0, speed_m_s: 0.0291963, curvature_1_m: -65.0817, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 190.0, speed_m_s: 0.0249875, curvature_1_m: -66.6482, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0205914, curvature_1_m: -69.2213, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 210.0, speed_m_s: 0.0161518, curvature_1_m: -70.4244, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 220.0, speed_m_s: 0.0116575, curvature_1_m: -68.3742, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 230.0, speed_m_s: 0.0113568, curvature_1_m: -54.6714, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 240.0, speed_m_s: 0.0111294, curvature_1_m: -40.43, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.00945954, curvature_1_m: -38.4196, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.0128227, curvature_1_m: 53.8994, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -240.0, speed_m_s: 0.0128055, curvature_1_m: 70.7593, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -230.0, speed_m_s: 0.0135286, curvature_1_m: 83.1792, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -220.0, speed_m_s: 0.0175149, curvature_1_m: 81.3795, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -210.0, speed_m_s: 0.0224794, curvature_1_m: 76.4579, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0268339, curvature_1_m: 73.3484, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -190.0, speed_m_s: 0.0310121, curvature_1_m: 71.5806, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -180.0, speed_m_s: 0.0352759, curvature_1_m: 70.2567, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -170.0, speed_m_s: 0.0398435, curvature_1_m: 68.2191, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -160.0, speed_m_s: 0.0438411, curvature_1_m: 71.6996, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0479706, curvature_1_m: 74.0866, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -140.0, speed_m_s: 0.0501706, curvature_1_m: 75.2846, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -130.0, speed_m_s: 0.0510191, curvature_1_m: 73.569, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -120.0, speed_m_s: 0.0447949, curvature_1_m: 39.8648, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -110.0, speed_m_s: 0.0358474, curvature_1_m: 31.4575, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0368005, curvature_1_m: 32.4715, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -90.0, speed_m_s: 0.0280827, curvature_1_m: 25.1163, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -80.0, speed_m_s: 0.0295277, curvature_1_m: 24.0385, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -70.0, speed_m_s: 0.0301184, curvature_1_m: 22.9568, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -60.0, speed_m_s: 0.0303613, curvature_1_m: 21.4255, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0303719, curvature_1_m: 19.2654, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -40.0, speed_m_s: 0.0299397, curvature_1_m: 17.1635, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -30.0, speed_m_s: 0.0294923, curvature_1_m: 14.1714, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -20.0, speed_m_s: 0.0293743, curvature_1_m: 9.90478, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -10.0, speed_m_s: 0.0294806, curvature_1_m: 4.862, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0294009, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 10.0, speed_m_s: 0.0294806, curvature_1_m: -4.862, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 20.0, speed_m_s: 0.0293743, curvature_1_m: -9.90478, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 30.0, speed_m_s: 0.0294923, curvature_1_m: -14.1714, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 40.0, speed_m_s: 0.0299397, curvature_1_m: -17.1635, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0303719, curvature_1_m: -19.2654, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 60.0, speed_m_s: 0.0303613, curvature_1_m: -21.4255, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 70.0, speed_m_s: 0.0301184, curvature_1_m: -22.9568, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 80.0, speed_m_s: 0.0295277, curvature_1_m: -24.0385, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 90.0, speed_m_s: 0.0280827, curvature_1_m: -25.1163, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0368005, curvature_1_m: -32.4715, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 110.0, speed_m_s: 0.0358474, curvature_1_m: -31.4575, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 120.0, speed_m_s: 0.0447949, curvature_1_m: -39.8648, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 130.0, speed_m_s: 0.0510191, curvature_1_m: -73.569, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 140.0, speed_m_s: 0.0501706, curvature_1_m: -75.2846, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0479706, curvature_1_m: -74.0866, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 160.0, speed_m_s: 0.0438411, curvature_1_m: -71.6996, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 170.0, speed_m_s: 0.0398435, curvature_1_m: -68.2191, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 180.0, speed_m_s: 0.0352759, curvature_1_m: -70.2567, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 190.0, speed_m_s: 0.0310121, curvature_1_m: -71.5806, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0268339, curvature_1_m: -73.3484, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 210.0, speed_m_s: 0.0224794, curvature_1_m: -76.4579, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 220.0, speed_m_s: 0.0175149, curvature_1_m: -81.3795, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 230.0, speed_m_s: 0.0135286, curvature_1_m: -83.1792, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 240.0, speed_m_s: 0.0128055, curvature_1_m: -70.7593, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.0128227, curvature_1_m: -53.8994, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0147863, curvature_1_m: 83.9068, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -240.0, speed_m_s: 0.0157218, curvature_1_m: 91.8914, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -230.0, speed_m_s: 0.0181145, curvature_1_m: 92.3654, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -220.0, speed_m_s: 0.0236276, curvature_1_m: 84.4626, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -210.0, speed_m_s: 0.0283036, curvature_1_m: 79.3759, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0323347, curvature_1_m: 77.6826, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -190.0, speed_m_s: 0.0369526, curvature_1_m: 75.0679, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -180.0, speed_m_s: 0.0412321, curvature_1_m: 73.3127, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -170.0, speed_m_s: 0.0457027, curvature_1_m: 71.0102, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -160.0, speed_m_s: 0.0507935, curvature_1_m: 75.3777, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0545065, curvature_1_m: 77.5662, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -140.0, speed_m_s: 0.0564615, curvature_1_m: 76.3557, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -130.0, speed_m_s: 0.0570156, curvature_1_m: 74.8079, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -120.0, speed_m_s: 0.0548823, curvature_1_m: 41.2341, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -110.0, speed_m_s: 0.0436047, curvature_1_m: 30.2172, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.044562, curvature_1_m: 30.7399, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -90.0, speed_m_s: 0.0320984, curvature_1_m: 22.1206, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -80.0, speed_m_s: 0.0341568, curvature_1_m: 20.7058, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -70.0, speed_m_s: 0.0352707, curvature_1_m: 19.2832, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -60.0, speed_m_s: 0.0378759, curvature_1_m: 17.7372, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.038224, curvature_1_m: 15.8386, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -40.0, speed_m_s: 0.0407806, curvature_1_m: 12.9275, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -30.0, speed_m_s: 0.0414932, curvature_1_m: 10.0862, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -20.0, speed_m_s: 0.0418422, curvature_1_m: 6.61279, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -10.0, speed_m_s: 0.0417713, curvature_1_m: 3.29206, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0419641, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 10.0, speed_m_s: 0.0417713, curvature_1_m: -3.29206, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 20.0, speed_m_s: 0.0418422, curvature_1_m: -6.61279, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 30.0, speed_m_s: 0.0414932, curvature_1_m: -10.0862, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 40.0, speed_m_s: 0.0407806, curvature_1_m: -12.9275, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.038224, curvature_1_m: -15.8386, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 60.0, speed_m_s: 0.0378759, curvature_1_m: -17.7372, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 70.0, speed_m_s: 0.0352707, curvature_1_m: -19.2832, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 80.0, speed_m_s: 0.0341568, curvature_1_m: -20.7058, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 90.0, speed_m_s: 0.0320984, curvature_1_m: -22.1206, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.044562, curvature_1_m: -30.7399, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 110.0, speed_m_s: 0.0436047, curvature_1_m: -30.2172, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 120.0, speed_m_s: 0.0548823, curvature_1_m: -41.2341, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 130.0, speed_m_s: 0.0570156, curvature_1_m: -74.8079, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 140.0, speed_m_s: 0.0564615, curvature_1_m: -76.3557, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0545065, curvature_1_m: -77.5662, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 160.0, speed_m_s: 0.0507935, curvature_1_m: -75.3777, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 170.0, speed_m_s: 0.0457027, curvature_1_m: -71.0102, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 180.0, speed_m_s: 0.0412321, curvature_1_m: -73.3127, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 190.0, speed_m_s: 0.0369526, curvature_1_m: -75.0679, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0323347, curvature_1_m: -77.6826, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 210.0, speed_m_s: 0.0283036, curvature_1_m: -79.3759, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 220.0, speed_m_s: 0.0236276, curvature_1_m: -84.4626, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 230.0, speed_m_s: 0.0181145, curvature_1_m: -92.3654, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 240.0, speed_m_s: 0.0157218, curvature_1_m: -91.8914, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0147863, curvature_1_m: -83.9068, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0181684, curvature_1_m: 96.3254, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -240.0, speed_m_s: 0.0190658, curvature_1_m: 99.7301, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -230.0, speed_m_s: 0.0245628, curvature_1_m: 90.7408, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -220.0, speed_m_s: 0.0293527, curvature_1_m: 85.3252, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -210.0, speed_m_s: 0.0334816, curvature_1_m: 82.8941, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0380737, curvature_1_m: 80.0839, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -190.0, speed_m_s: 0.0422214, curvature_1_m: 78.2201, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -180.0, speed_m_s: 0.04706, curvature_1_m: 75.013, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -170.0, speed_m_s: 0.0520988, curvature_1_m: 72.0966, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -160.0, speed_m_s: 0.0576857, curvature_1_m: 75.4507, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0609241, curvature_1_m: 77.9994, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -140.0, speed_m_s: 0.0626554, curvature_1_m: 77.1034, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -130.0, speed_m_s: 0.0631348, curvature_1_m: 74.9943, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -120.0, speed_m_s: 0.0711639, curvature_1_m: 44.2105, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -110.0, speed_m_s: 0.0520543, curvature_1_m: 29.4011, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0535305, curvature_1_m: 29.3196, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -90.0, speed_m_s: 0.0414512, curvature_1_m: 19.941, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -80.0, speed_m_s: 0.0440358, curvature_1_m: 18.4215, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -70.0, speed_m_s: 0.0461682, curvature_1_m: 16.7241, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -60.0, speed_m_s: 0.0473401, curvature_1_m: 14.8724, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0484316, curvature_1_m: 12.7176, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -40.0, speed_m_s: 0.0491502, curvature_1_m: 10.5031, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -30.0, speed_m_s: 0.0533784, curvature_1_m: 9.02323, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -20.0, speed_m_s: 0.0518319, curvature_1_m: 5.05707, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -10.0, speed_m_s: 0.0517131, curvature_1_m: 2.5702, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0518665, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 10.0, speed_m_s: 0.0517131, curvature_1_m: -2.5702, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 20.0, speed_m_s: 0.0518319, curvature_1_m: -5.05707, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 30.0, speed_m_s: 0.0533784, curvature_1_m: -9.02323, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 40.0, speed_m_s: 0.0491502, curvature_1_m: -10.5031, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0484316, curvature_1_m: -12.7176, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 60.0, speed_m_s: 0.0473401, curvature_1_m: -14.8724, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 70.0, speed_m_s: 0.0461682, curvature_1_m: -16.7241, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 80.0, speed_m_s: 0.0440358, curvature_1_m: -18.4215, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 90.0, speed_m_s: 0.0414512, curvature_1_m: -19.941, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0535305, curvature_1_m: -29.3196, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 110.0, speed_m_s: 0.0520543, curvature_1_m: -29.4011, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 120.0, speed_m_s: 0.0711639, curvature_1_m: -44.2105, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 130.0, speed_m_s: 0.0631348, curvature_1_m: -74.9943, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 140.0, speed_m_s: 0.0626554, curvature_1_m: -77.1034, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0609241, curvature_1_m: -77.9994, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 160.0, speed_m_s: 0.0576857, curvature_1_m: -75.4507, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 170.0, speed_m_s: 0.0520988, curvature_1_m: -72.0966, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 180.0, speed_m_s: 0.04706, curvature_1_m: -75.013, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 190.0, speed_m_s: 0.0422214, curvature_1_m: -78.2201, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0380737, curvature_1_m: -80.0839, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 210.0, speed_m_s: 0.0334816, curvature_1_m: -82.8941, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 220.0, speed_m_s: 0.0293527, curvature_1_m: -85.3252, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 230.0, speed_m_s: 0.0245628, curvature_1_m: -90.7408, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 240.0, speed_m_s: 0.0190658, curvature_1_m: -99.7301, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0181684, curvature_1_m: -96.3254, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0215372, curvature_1_m: 102.7, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -240.0, speed_m_s: 0.0243012, curvature_1_m: 100.045, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -230.0, speed_m_s: 0.0299649, curvature_1_m: 91.3865, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -220.0, speed_m_s: 0.0343021, curvature_1_m: 87.8804, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -210.0, speed_m_s: 0.0386877, curvature_1_m: 85.2348, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0429455, curvature_1_m: 82.6809, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -190.0, speed_m_s: 0.0481395, curvature_1_m: 78.7222, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -180.0, speed_m_s: 0.0527111, curvature_1_m: 75.9979, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -170.0, speed_m_s: 0.0582996, curvature_1_m: 72.6136, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -160.0, speed_m_s: 0.0637536, curvature_1_m: 77.8779, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0671515, curvature_1_m: 78.7076, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -140.0, speed_m_s: 0.068732, curvature_1_m: 77.2943, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -130.0, speed_m_s: 0.0693722, curvature_1_m: 74.3838, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -120.0, speed_m_s: 0.0775378, curvature_1_m: 38.4858, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -110.0, speed_m_s: 0.0773208, curvature_1_m: 24.6926, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0640058, curvature_1_m: 28.6022, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -90.0, speed_m_s: 0.0655124, curvature_1_m: 27.517, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -80.0, speed_m_s: 0.0509314, curvature_1_m: 16.2876, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -70.0, speed_m_s: 0.0535164, curvature_1_m: 14.6641, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -60.0, speed_m_s: 0.0557893, curvature_1_m: 12.6558, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0573731, curvature_1_m: 10.6949, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -40.0, speed_m_s: 0.0590558, curvature_1_m: 8.40083, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -30.0, speed_m_s: 0.0600519, curvature_1_m: 6.09705, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -20.0, speed_m_s: 0.0600187, curvature_1_m: 4.1873, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -10.0, speed_m_s: 0.0598916, curvature_1_m: 2.1415, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0599187, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 10.0, speed_m_s: 0.0598916, curvature_1_m: -2.1415, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 20.0, speed_m_s: 0.0600187, curvature_1_m: -4.1873, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 30.0, speed_m_s: 0.0600519, curvature_1_m: -6.09705, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 40.0, speed_m_s: 0.0590558, curvature_1_m: -8.40083, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0573731, curvature_1_m: -10.6949, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 60.0, speed_m_s: 0.0557893, curvature_1_m: -12.6558, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 70.0, speed_m_s: 0.0535164, curvature_1_m: -14.6641, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 80.0, speed_m_s: 0.0509314, curvature_1_m: -16.2876, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 90.0, speed_m_s: 0.0655124, curvature_1_m: -27.517, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0640058, curvature_1_m: -28.6022, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 110.0, speed_m_s: 0.0773208, curvature_1_m: -24.6926, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 120.0, speed_m_s: 0.0775378, curvature_1_m: -38.4858, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 130.0, speed_m_s: 0.0693722, curvature_1_m: -74.3838, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 140.0, speed_m_s: 0.068732, curvature_1_m: -77.2943, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0671515, curvature_1_m: -78.7076, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 160.0, speed_m_s: 0.0637536, curvature_1_m: -77.8779, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 170.0, speed_m_s: 0.0582996, curvature_1_m: -72.6136, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 180.0, speed_m_s: 0.0527111, curvature_1_m: -75.9979, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 190.0, speed_m_s: 0.0481395, curvature_1_m: -78.7222, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0429455, curvature_1_m: -82.6809, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 210.0, speed_m_s: 0.0386877, curvature_1_m: -85.2348, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 220.0, speed_m_s: 0.0343021, curvature_1_m: -87.8804, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 230.0, speed_m_s: 0.0299649, curvature_1_m: -91.3865, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 240.0, speed_m_s: 0.0243012, curvature_1_m: -100.045, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0215372, curvature_1_m: -102.7, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.024627, curvature_1_m: 106.234, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -240.0, speed_m_s: 0.0302607, curvature_1_m: 96.5065, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -230.0, speed_m_s: 0.0348429, curvature_1_m: 92.5417, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -220.0, speed_m_s: 0.0389224, curvature_1_m: 90.4811, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -210.0, speed_m_s: 0.0437762, curvature_1_m: 86.2018, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0484156, curvature_1_m: 82.9706, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -190.0, speed_m_s: 0.0531995, curvature_1_m: 79.7267, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -180.0, speed_m_s: 0.0583283, curvature_1_m: 76.2821, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -170.0, speed_m_s: 0.0637808, curvature_1_m: 73.892, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -160.0, speed_m_s: 0.069384, curvature_1_m: 78.6692, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0730095, curvature_1_m: 78.65, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -140.0, speed_m_s: 0.0748844, curvature_1_m: 76.2217, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -130.0, speed_m_s: 0.075303, curvature_1_m: 74.3347, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -120.0, speed_m_s: 0.0822831, curvature_1_m: 42.6122, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -110.0, speed_m_s: 0.08348, curvature_1_m: 34.6769, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0813937, curvature_1_m: 22.2167, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -90.0, speed_m_s: 0.0773202, curvature_1_m: 26.6469, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -80.0, speed_m_s: 0.0568823, curvature_1_m: 14.1487, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -70.0, speed_m_s: 0.0602481, curvature_1_m: 12.5196, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -60.0, speed_m_s: 0.0630519, curvature_1_m: 10.7406, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0655344, curvature_1_m: 8.80246, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -40.0, speed_m_s: 0.0673707, curvature_1_m: 6.70369, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -30.0, speed_m_s: 0.0679675, curvature_1_m: 5.08437, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -20.0, speed_m_s: 0.0682438, curvature_1_m: 3.44171, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -10.0, speed_m_s: 0.0681499, curvature_1_m: 1.76271, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0683797, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 10.0, speed_m_s: 0.0681499, curvature_1_m: -1.76271, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 20.0, speed_m_s: 0.0682438, curvature_1_m: -3.44171, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 30.0, speed_m_s: 0.0679675, curvature_1_m: -5.08437, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 40.0, speed_m_s: 0.0673707, curvature_1_m: -6.70369, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0655344, curvature_1_m: -8.80246, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 60.0, speed_m_s: 0.0630519, curvature_1_m: -10.7406, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 70.0, speed_m_s: 0.0602481, curvature_1_m: -12.5196, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 80.0, speed_m_s: 0.0568823, curvature_1_m: -14.1487, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 90.0, speed_m_s: 0.0773202, curvature_1_m: -26.6469, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0813937, curvature_1_m: -22.2167, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 110.0, speed_m_s: 0.08348, curvature_1_m: -34.6769, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 120.0, speed_m_s: 0.0822831, curvature_1_m: -42.6122, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 130.0, speed_m_s: 0.075303, curvature_1_m: -74.3347, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 140.0, speed_m_s: 0.0748844, curvature_1_m: -76.2217, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0730095, curvature_1_m: -78.65, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 160.0, speed_m_s: 0.069384, curvature_1_m: -78.6692, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 170.0, speed_m_s: 0.0637808, curvature_1_m: -73.892, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 180.0, speed_m_s: 0.0583283, curvature_1_m: -76.2821, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 190.0, speed_m_s: 0.0531995, curvature_1_m: -79.7267, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0484156, curvature_1_m: -82.9706, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 210.0, speed_m_s: 0.0437762, curvature_1_m: -86.2018, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 220.0, speed_m_s: 0.0389224, curvature_1_m: -90.4811, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 230.0, speed_m_s: 0.0348429, curvature_1_m: -92.5417, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 240.0, speed_m_s: 0.0302607, curvature_1_m: -96.5065, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.024627, curvature_1_m: -106.234, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0289317, curvature_1_m: 104.591, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -240.0, speed_m_s: 0.0351147, curvature_1_m: 96.8983, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -230.0, speed_m_s: 0.0392058, curvature_1_m: 94.6066, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -220.0, speed_m_s: 0.0443805, curvature_1_m: 89.3988, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -210.0, speed_m_s: 0.0480747, curvature_1_m: 88.0254, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0535269, curvature_1_m: 83.287, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -190.0, speed_m_s: 0.0579653, curvature_1_m: 80.4582, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -180.0, speed_m_s: 0.0636777, curvature_1_m: 76.2966, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -170.0, speed_m_s: 0.0693318, curvature_1_m: 72.7444, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -160.0, speed_m_s: 0.075075, curvature_1_m: 77.7492, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0792295, curvature_1_m: 77.1891, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -140.0, speed_m_s: 0.0805973, curvature_1_m: 76.2682, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -130.0, speed_m_s: 0.0813125, curvature_1_m: 73.6571, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -120.0, speed_m_s: 0.0857848, curvature_1_m: 46.7918, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -110.0, speed_m_s: 0.0879421, curvature_1_m: 33.494, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0887793, curvature_1_m: 31.7033, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -90.0, speed_m_s: 0.0857565, curvature_1_m: 18.8354, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -80.0, speed_m_s: 0.0861169, curvature_1_m: 17.9354, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -70.0, speed_m_s: 0.0862987, curvature_1_m: 16.5355, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -60.0, speed_m_s: 0.0692665, curvature_1_m: 8.55822, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0723494, curvature_1_m: 6.72483, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -40.0, speed_m_s: 0.0737405, curvature_1_m: 5.4056, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -30.0, speed_m_s: 0.0744657, curvature_1_m: 4.19118, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -20.0, speed_m_s: 0.0749124, curvature_1_m: 2.86009, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -10.0, speed_m_s: 0.0751705, curvature_1_m: 1.43817, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0754391, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 10.0, speed_m_s: 0.0751705, curvature_1_m: -1.43817, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 20.0, speed_m_s: 0.0749124, curvature_1_m: -2.86009, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 30.0, speed_m_s: 0.0744657, curvature_1_m: -4.19118, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 40.0, speed_m_s: 0.0737405, curvature_1_m: -5.4056, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0723494, curvature_1_m: -6.72483, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 60.0, speed_m_s: 0.0692665, curvature_1_m: -8.55822, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 70.0, speed_m_s: 0.0862987, curvature_1_m: -16.5355, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 80.0, speed_m_s: 0.0861169, curvature_1_m: -17.9354, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 90.0, speed_m_s: 0.0857565, curvature_1_m: -18.8354, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0887793, curvature_1_m: -31.7033, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 110.0, speed_m_s: 0.0879421, curvature_1_m: -33.494, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 120.0, speed_m_s: 0.0857848, curvature_1_m: -46.7918, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 130.0, speed_m_s: 0.0813125, curvature_1_m: -73.6571, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 140.0, speed_m_s: 0.0805973, curvature_1_m: -76.2682, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0792295, curvature_1_m: -77.1891, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 160.0, speed_m_s: 0.075075, curvature_1_m: -77.7492, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 170.0, speed_m_s: 0.0693318, curvature_1_m: -72.7444, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 180.0, speed_m_s: 0.0636777, curvature_1_m: -76.2966, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 190.0, speed_m_s: 0.0579653, curvature_1_m: -80.4582, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0535269, curvature_1_m: -83.287, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 210.0, speed_m_s: 0.0480747, curvature_1_m: -88.0254, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 220.0, speed_m_s: 0.0443805, curvature_1_m: -89.3988, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 230.0, speed_m_s: 0.0392058, curvature_1_m: -94.6066, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 240.0, speed_m_s: 0.0351147, curvature_1_m: -96.8983, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0289317, curvature_1_m: -104.591, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0345272, curvature_1_m: 101.857, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -240.0, speed_m_s: 0.0394662, curvature_1_m: 97.8775, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -230.0, speed_m_s: 0.0440501, curvature_1_m: 94.0589, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -220.0, speed_m_s: 0.0485219, curvature_1_m: 90.704, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -210.0, speed_m_s: 0.0528593, curvature_1_m: 87.8839, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0584181, curvature_1_m: 83.058, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -190.0, speed_m_s: 0.0630161, curvature_1_m: 80.0902, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -180.0, speed_m_s: 0.0687924, curvature_1_m: 76.0402, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -170.0, speed_m_s: 0.0745259, curvature_1_m: 73.6248, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -160.0, speed_m_s: 0.0804317, curvature_1_m: 77.0907, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0844255, curvature_1_m: 76.9623, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -140.0, speed_m_s: 0.0862636, curvature_1_m: 75.5914, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -130.0, speed_m_s: 0.087317, curvature_1_m: 72.5701, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -120.0, speed_m_s: 0.087768, curvature_1_m: 68.372, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -110.0, speed_m_s: 0.0922571, curvature_1_m: 38.6093, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0931654, curvature_1_m: 29.9425, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -90.0, speed_m_s: 0.0941002, curvature_1_m: 27.5915, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -80.0, speed_m_s: 0.0930494, curvature_1_m: 21.0379, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -70.0, speed_m_s: 0.0927512, curvature_1_m: 13.7207, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -60.0, speed_m_s: 0.0941647, curvature_1_m: 12.1149, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.0772227, curvature_1_m: 5.08411, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -40.0, speed_m_s: 0.0787519, curvature_1_m: 4.25689, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -30.0, speed_m_s: 0.0796823, curvature_1_m: 3.32899, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -20.0, speed_m_s: 0.0801809, curvature_1_m: 2.28415, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -10.0, speed_m_s: 0.0804271, curvature_1_m: 1.17927, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.0805381, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 10.0, speed_m_s: 0.0804271, curvature_1_m: -1.17927, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 20.0, speed_m_s: 0.0801809, curvature_1_m: -2.28415, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 30.0, speed_m_s: 0.0796823, curvature_1_m: -3.32899, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 40.0, speed_m_s: 0.0787519, curvature_1_m: -4.25689, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.0772227, curvature_1_m: -5.08411, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 60.0, speed_m_s: 0.0941647, curvature_1_m: -12.1149, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 70.0, speed_m_s: 0.0927512, curvature_1_m: -13.7207, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 80.0, speed_m_s: 0.0930494, curvature_1_m: -21.0379, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 90.0, speed_m_s: 0.0941002, curvature_1_m: -27.5915, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0931654, curvature_1_m: -29.9425, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 110.0, speed_m_s: 0.0922571, curvature_1_m: -38.6093, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 120.0, speed_m_s: 0.087768, curvature_1_m: -68.372, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 130.0, speed_m_s: 0.087317, curvature_1_m: -72.5701, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 140.0, speed_m_s: 0.0862636, curvature_1_m: -75.5914, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0844255, curvature_1_m: -76.9623, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 160.0, speed_m_s: 0.0804317, curvature_1_m: -77.0907, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 170.0, speed_m_s: 0.0745259, curvature_1_m: -73.6248, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 180.0, speed_m_s: 0.0687924, curvature_1_m: -76.0402, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 190.0, speed_m_s: 0.0630161, curvature_1_m: -80.0902, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0584181, curvature_1_m: -83.058, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 210.0, speed_m_s: 0.0528593, curvature_1_m: -87.8839, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 220.0, speed_m_s: 0.0485219, curvature_1_m: -90.704, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 230.0, speed_m_s: 0.0440501, curvature_1_m: -94.0589, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 240.0, speed_m_s: 0.0394662, curvature_1_m: -97.8775, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0345272, curvature_1_m: -101.857, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0389629, curvature_1_m: 101.809, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -240.0, speed_m_s: 0.0433047, curvature_1_m: 99.3693, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -230.0, speed_m_s: 0.0483304, curvature_1_m: 94.4076, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -220.0, speed_m_s: 0.0525078, curvature_1_m: 91.4822, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -210.0, speed_m_s: 0.0576411, curvature_1_m: 87.0767, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0628584, curvature_1_m: 83.0249, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -190.0, speed_m_s: 0.0676022, curvature_1_m: 79.7642, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -180.0, speed_m_s: 0.0736529, curvature_1_m: 75.4848, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -170.0, speed_m_s: 0.0792679, curvature_1_m: 71.8132, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -160.0, speed_m_s: 0.0857234, curvature_1_m: 76.2196, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.08958, curvature_1_m: 76.1812, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -140.0, speed_m_s: 0.0920753, curvature_1_m: 74.3875, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -130.0, speed_m_s: 0.093451, curvature_1_m: 70.8629, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -120.0, speed_m_s: 0.0937572, curvature_1_m: 67.6221, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -110.0, speed_m_s: 0.0959661, curvature_1_m: 44.473, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0980379, curvature_1_m: 34.1855, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -90.0, speed_m_s: 0.0995244, curvature_1_m: 25.2368, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -80.0, speed_m_s: 0.10102, curvature_1_m: 22.6802, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -70.0, speed_m_s: 0.102295, curvature_1_m: 20.277, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -60.0, speed_m_s: 0.102084, curvature_1_m: 14.1818, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.102246, curvature_1_m: 8.23382, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -40.0, speed_m_s: 0.102926, curvature_1_m: 6.86992, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -30.0, speed_m_s: 0.103474, curvature_1_m: 5.19378, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -20.0, speed_m_s: 0.103992, curvature_1_m: 3.35708, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -10.0, speed_m_s: 0.104184, curvature_1_m: 1.63296, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.104628, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 10.0, speed_m_s: 0.104184, curvature_1_m: -1.63296, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 20.0, speed_m_s: 0.103992, curvature_1_m: -3.35708, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 30.0, speed_m_s: 0.103474, curvature_1_m: -5.19378, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 40.0, speed_m_s: 0.102926, curvature_1_m: -6.86992, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.102246, curvature_1_m: -8.23382, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 60.0, speed_m_s: 0.102084, curvature_1_m: -14.1818, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 70.0, speed_m_s: 0.102295, curvature_1_m: -20.277, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 80.0, speed_m_s: 0.10102, curvature_1_m: -22.6802, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 90.0, speed_m_s: 0.0995244, curvature_1_m: -25.2368, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0980379, curvature_1_m: -34.1855, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 110.0, speed_m_s: 0.0959661, curvature_1_m: -44.473, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 120.0, speed_m_s: 0.0937572, curvature_1_m: -67.6221, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 130.0, speed_m_s: 0.093451, curvature_1_m: -70.8629, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 140.0, speed_m_s: 0.0920753, curvature_1_m: -74.3875, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.08958, curvature_1_m: -76.1812, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 160.0, speed_m_s: 0.0857234, curvature_1_m: -76.2196, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 170.0, speed_m_s: 0.0792679, curvature_1_m: -71.8132, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 180.0, speed_m_s: 0.0736529, curvature_1_m: -75.4848, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 190.0, speed_m_s: 0.0676022, curvature_1_m: -79.7642, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0628584, curvature_1_m: -83.0249, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 210.0, speed_m_s: 0.0576411, curvature_1_m: -87.0767, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 220.0, speed_m_s: 0.0525078, curvature_1_m: -91.4822, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 230.0, speed_m_s: 0.0483304, curvature_1_m: -94.4076, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 240.0, speed_m_s: 0.0433047, curvature_1_m: -99.3693, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0389629, curvature_1_m: -101.809, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0429033, curvature_1_m: 102.313, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -240.0, speed_m_s: 0.0476849, curvature_1_m: 98.1486, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -230.0, speed_m_s: 0.0526495, curvature_1_m: 93.6751, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -220.0, speed_m_s: 0.0564037, curvature_1_m: 91.7039, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -210.0, speed_m_s: 0.0619185, curvature_1_m: 86.6901, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0673242, curvature_1_m: 82.5404, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -190.0, speed_m_s: 0.0718374, curvature_1_m: 79.5139, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -180.0, speed_m_s: 0.0782042, curvature_1_m: 74.8793, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -170.0, speed_m_s: 0.0840561, curvature_1_m: 71.4695, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -160.0, speed_m_s: 0.0901023, curvature_1_m: 75.1849, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0947173, curvature_1_m: 74.9235, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -140.0, speed_m_s: 0.0975745, curvature_1_m: 72.4634, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -130.0, speed_m_s: 0.0990476, curvature_1_m: 70.2483, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -120.0, speed_m_s: 0.100252, curvature_1_m: 65.6396, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -110.0, speed_m_s: 0.100632, curvature_1_m: 61.3227, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.102947, curvature_1_m: 35.9931, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -90.0, speed_m_s: 0.105099, curvature_1_m: 28.6908, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -80.0, speed_m_s: 0.107388, curvature_1_m: 20.3212, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -70.0, speed_m_s: 0.109633, curvature_1_m: 17.7974, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -60.0, speed_m_s: 0.111333, curvature_1_m: 15.2883, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.112884, curvature_1_m: 12.6812, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -40.0, speed_m_s: 0.11435, curvature_1_m: 9.89056, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -30.0, speed_m_s: 0.112064, curvature_1_m: 5.95403, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -20.0, speed_m_s: 0.108672, curvature_1_m: 2.66549, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -10.0, speed_m_s: 0.108709, curvature_1_m: 1.40345, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.108968, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 10.0, speed_m_s: 0.108709, curvature_1_m: -1.40345, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 20.0, speed_m_s: 0.108672, curvature_1_m: -2.66549, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 30.0, speed_m_s: 0.112064, curvature_1_m: -5.95403, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 40.0, speed_m_s: 0.11435, curvature_1_m: -9.89056, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.112884, curvature_1_m: -12.6812, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 60.0, speed_m_s: 0.111333, curvature_1_m: -15.2883, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 70.0, speed_m_s: 0.109633, curvature_1_m: -17.7974, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 80.0, speed_m_s: 0.107388, curvature_1_m: -20.3212, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 90.0, speed_m_s: 0.105099, curvature_1_m: -28.6908, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.102947, curvature_1_m: -35.9931, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 110.0, speed_m_s: 0.100632, curvature_1_m: -61.3227, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 120.0, speed_m_s: 0.100252, curvature_1_m: -65.6396, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 130.0, speed_m_s: 0.0990476, curvature_1_m: -70.2483, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 140.0, speed_m_s: 0.0975745, curvature_1_m: -72.4634, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0947173, curvature_1_m: -74.9235, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 160.0, speed_m_s: 0.0901023, curvature_1_m: -75.1849, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 170.0, speed_m_s: 0.0840561, curvature_1_m: -71.4695, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 180.0, speed_m_s: 0.0782042, curvature_1_m: -74.8793, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 190.0, speed_m_s: 0.0718374, curvature_1_m: -79.5139, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0673242, curvature_1_m: -82.5404, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 210.0, speed_m_s: 0.0619185, curvature_1_m: -86.6901, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 220.0, speed_m_s: 0.0564037, curvature_1_m: -91.7039, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 230.0, speed_m_s: 0.0526495, curvature_1_m: -93.6751, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 240.0, speed_m_s: 0.0476849, curvature_1_m: -98.1486, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0429033, curvature_1_m: -102.313, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0466848, curvature_1_m: 102.468, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -240.0, speed_m_s: 0.0515189, curvature_1_m: 98.0963, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -230.0, speed_m_s: 0.0564897, curvature_1_m: 93.6298, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -220.0, speed_m_s: 0.0603238, curvature_1_m: 91.3399, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -210.0, speed_m_s: 0.065611, curvature_1_m: 86.6959, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0713037, curvature_1_m: 81.9504, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -190.0, speed_m_s: 0.076197, curvature_1_m: 78.6887, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -180.0, speed_m_s: 0.0823062, curvature_1_m: 74.1663, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -170.0, speed_m_s: 0.0883021, curvature_1_m: 70.5936, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -160.0, speed_m_s: 0.0945254, curvature_1_m: 76.6482, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.098987, curvature_1_m: 74.9579, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -140.0, speed_m_s: 0.102866, curvature_1_m: 72.2492, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -130.0, speed_m_s: 0.105026, curvature_1_m: 68.1632, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -120.0, speed_m_s: 0.106171, curvature_1_m: 64.6237, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -110.0, speed_m_s: 0.107247, curvature_1_m: 59.7907, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.108246, curvature_1_m: 54.3567, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -90.0, speed_m_s: 0.110992, curvature_1_m: 32.6084, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -80.0, speed_m_s: 0.113905, curvature_1_m: 23.238, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -70.0, speed_m_s: 0.116481, curvature_1_m: 20.1204, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -60.0, speed_m_s: 0.118625, curvature_1_m: 13.3191, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.120672, curvature_1_m: 10.8265, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -40.0, speed_m_s: 0.121513, curvature_1_m: 8.69189, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -30.0, speed_m_s: 0.122214, curvature_1_m: 6.49341, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -20.0, speed_m_s: 0.122982, curvature_1_m: 4.27374, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -10.0, speed_m_s: 0.124219, curvature_1_m: 2.05532, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.125579, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 10.0, speed_m_s: 0.124219, curvature_1_m: -2.05532, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 20.0, speed_m_s: 0.122982, curvature_1_m: -4.27374, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 30.0, speed_m_s: 0.122214, curvature_1_m: -6.49341, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 40.0, speed_m_s: 0.121513, curvature_1_m: -8.69189, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.120672, curvature_1_m: -10.8265, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 60.0, speed_m_s: 0.118625, curvature_1_m: -13.3191, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 70.0, speed_m_s: 0.116481, curvature_1_m: -20.1204, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 80.0, speed_m_s: 0.113905, curvature_1_m: -23.238, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 90.0, speed_m_s: 0.110992, curvature_1_m: -32.6084, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.108246, curvature_1_m: -54.3567, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 110.0, speed_m_s: 0.107247, curvature_1_m: -59.7907, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 120.0, speed_m_s: 0.106171, curvature_1_m: -64.6237, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 130.0, speed_m_s: 0.105026, curvature_1_m: -68.1632, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 140.0, speed_m_s: 0.102866, curvature_1_m: -72.2492, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.098987, curvature_1_m: -74.9579, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 160.0, speed_m_s: 0.0945254, curvature_1_m: -76.6482, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 170.0, speed_m_s: 0.0883021, curvature_1_m: -70.5936, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 180.0, speed_m_s: 0.0823062, curvature_1_m: -74.1663, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 190.0, speed_m_s: 0.076197, curvature_1_m: -78.6887, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0713037, curvature_1_m: -81.9504, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 210.0, speed_m_s: 0.065611, curvature_1_m: -86.6959, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 220.0, speed_m_s: 0.0603238, curvature_1_m: -91.3399, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 230.0, speed_m_s: 0.0564897, curvature_1_m: -93.6298, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 240.0, speed_m_s: 0.0515189, curvature_1_m: -98.0963, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0466848, curvature_1_m: -102.468, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0502119, curvature_1_m: 102.251, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -240.0, speed_m_s: 0.0550211, curvature_1_m: 97.9891, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -230.0, speed_m_s: 0.0599459, curvature_1_m: 93.463, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -220.0, speed_m_s: 0.0641118, curvature_1_m: 90.4084, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -210.0, speed_m_s: 0.0696115, curvature_1_m: 85.631, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0751937, curvature_1_m: 81.2629, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -190.0, speed_m_s: 0.0802468, curvature_1_m: 77.5642, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -180.0, speed_m_s: 0.0860265, curvature_1_m: 73.4356, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -170.0, speed_m_s: 0.0924725, curvature_1_m: 69.5416, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -160.0, speed_m_s: 0.0979081, curvature_1_m: 74.0203, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.104054, curvature_1_m: 73.3676, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -140.0, speed_m_s: 0.107616, curvature_1_m: 69.5245, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -130.0, speed_m_s: 0.110335, curvature_1_m: 67.1974, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -120.0, speed_m_s: 0.112401, curvature_1_m: 62.672, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -110.0, speed_m_s: 0.114179, curvature_1_m: 57.6434, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.115654, curvature_1_m: 52.41, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -90.0, speed_m_s: 0.1175, curvature_1_m: 46.4461, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -80.0, speed_m_s: 0.119786, curvature_1_m: 40.1531, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -70.0, speed_m_s: 0.123736, curvature_1_m: 20.6283, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -60.0, speed_m_s: 0.126561, curvature_1_m: 14.9818, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.129288, curvature_1_m: 12.0899, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -40.0, speed_m_s: 0.128278, curvature_1_m: 7.67646, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -30.0, speed_m_s: 0.129077, curvature_1_m: 5.76238, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -20.0, speed_m_s: 0.129727, curvature_1_m: 3.8225, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -10.0, speed_m_s: 0.130936, curvature_1_m: 1.87712, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.132678, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 10.0, speed_m_s: 0.130936, curvature_1_m: -1.87712, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 20.0, speed_m_s: 0.129727, curvature_1_m: -3.8225, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 30.0, speed_m_s: 0.129077, curvature_1_m: -5.76238, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 40.0, speed_m_s: 0.128278, curvature_1_m: -7.67646, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.129288, curvature_1_m: -12.0899, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 60.0, speed_m_s: 0.126561, curvature_1_m: -14.9818, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 70.0, speed_m_s: 0.123736, curvature_1_m: -20.6283, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 80.0, speed_m_s: 0.119786, curvature_1_m: -40.1531, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 90.0, speed_m_s: 0.1175, curvature_1_m: -46.4461, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.115654, curvature_1_m: -52.41, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 110.0, speed_m_s: 0.114179, curvature_1_m: -57.6434, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 120.0, speed_m_s: 0.112401, curvature_1_m: -62.672, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 130.0, speed_m_s: 0.110335, curvature_1_m: -67.1974, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 140.0, speed_m_s: 0.107616, curvature_1_m: -69.5245, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.104054, curvature_1_m: -73.3676, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 160.0, speed_m_s: 0.0979081, curvature_1_m: -74.0203, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 170.0, speed_m_s: 0.0924725, curvature_1_m: -69.5416, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 180.0, speed_m_s: 0.0860265, curvature_1_m: -73.4356, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 190.0, speed_m_s: 0.0802468, curvature_1_m: -77.5642, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0751937, curvature_1_m: -81.2629, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 210.0, speed_m_s: 0.0696115, curvature_1_m: -85.631, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 220.0, speed_m_s: 0.0641118, curvature_1_m: -90.4084, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 230.0, speed_m_s: 0.0599459, curvature_1_m: -93.463, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 240.0, speed_m_s: 0.0550211, curvature_1_m: -97.9891, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0502119, curvature_1_m: -102.251, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0536791, curvature_1_m: 101.447, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -240.0, speed_m_s: 0.0589186, curvature_1_m: 96.3646, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -230.0, speed_m_s: 0.063575, curvature_1_m: 92.619, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -220.0, speed_m_s: 0.0675384, curvature_1_m: 89.8051, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -210.0, speed_m_s: 0.0729446, curvature_1_m: 85.1424, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0789071, curvature_1_m: 80.1954, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -190.0, speed_m_s: 0.0845817, curvature_1_m: 75.9737, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -180.0, speed_m_s: 0.0898912, curvature_1_m: 72.2151, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -170.0, speed_m_s: 0.0963504, curvature_1_m: 68.8846, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -160.0, speed_m_s: 0.102349, curvature_1_m: 71.368, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.107999, curvature_1_m: 71.5008, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -140.0, speed_m_s: 0.112328, curvature_1_m: 68.9298, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -130.0, speed_m_s: 0.11642, curvature_1_m: 64.4235, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -120.0, speed_m_s: 0.118785, curvature_1_m: 60.1161, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -110.0, speed_m_s: 0.121153, curvature_1_m: 55.309, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.123181, curvature_1_m: 50.2734, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -90.0, speed_m_s: 0.125609, curvature_1_m: 44.4861, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -80.0, speed_m_s: 0.128767, curvature_1_m: 38.1361, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -70.0, speed_m_s: 0.132152, curvature_1_m: 31.9993, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -60.0, speed_m_s: 0.136046, curvature_1_m: 26.0343, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.137476, curvature_1_m: 12.3689, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -40.0, speed_m_s: 0.137722, curvature_1_m: 8.65784, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -30.0, speed_m_s: 0.138847, curvature_1_m: 6.44062, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -20.0, speed_m_s: 0.139805, curvature_1_m: 4.20344, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -10.0, speed_m_s: 0.141976, curvature_1_m: 1.99551, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.141665, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 10.0, speed_m_s: 0.141976, curvature_1_m: -1.99551, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 20.0, speed_m_s: 0.139805, curvature_1_m: -4.20344, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 30.0, speed_m_s: 0.138847, curvature_1_m: -6.44062, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 40.0, speed_m_s: 0.137722, curvature_1_m: -8.65784, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.137476, curvature_1_m: -12.3689, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 60.0, speed_m_s: 0.136046, curvature_1_m: -26.0343, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 70.0, speed_m_s: 0.132152, curvature_1_m: -31.9993, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 80.0, speed_m_s: 0.128767, curvature_1_m: -38.1361, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 90.0, speed_m_s: 0.125609, curvature_1_m: -44.4861, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.123181, curvature_1_m: -50.2734, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 110.0, speed_m_s: 0.121153, curvature_1_m: -55.309, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 120.0, speed_m_s: 0.118785, curvature_1_m: -60.1161, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 130.0, speed_m_s: 0.11642, curvature_1_m: -64.4235, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 140.0, speed_m_s: 0.112328, curvature_1_m: -68.9298, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.107999, curvature_1_m: -71.5008, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 160.0, speed_m_s: 0.102349, curvature_1_m: -71.368, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 170.0, speed_m_s: 0.0963504, curvature_1_m: -68.8846, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 180.0, speed_m_s: 0.0898912, curvature_1_m: -72.2151, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 190.0, speed_m_s: 0.0845817, curvature_1_m: -75.9737, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0789071, curvature_1_m: -80.1954, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 210.0, speed_m_s: 0.0729446, curvature_1_m: -85.1424, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 220.0, speed_m_s: 0.0675384, curvature_1_m: -89.8051, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 230.0, speed_m_s: 0.063575, curvature_1_m: -92.619, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 240.0, speed_m_s: 0.0589133, curvature_1_m: -96.4215, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0536761, curvature_1_m: -101.425, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 6.80586, speed_m_s: 0.00167961}
  curvature_1_m:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 128.57142857142858, 157.14285714285714, 185.71428571428572, 214.28571428571428,
      242.85714285714286, 271.42857142857144, 300.0, 328.57142857142856, 357.14285714285717, 385.7142857142857, 414.2857142857143,
      442.8571428571429, 471.42857142857144, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -239.58333333333334, -229.16666666666666, -218.75, -208.33333333333334, -197.91666666666669,
      -187.5, -177.08333333333334, -166.66666666666669, -156.25, -145.83333333333334, -135.41666666666669, -125.0, -114.58333333333334,
      -104.16666666666669, -93.75, -83.33333333333334, -72.91666666666669, -62.5, -52.08333333333334, -41.666666666666686,
      -31.25, -20.833333333333343, -10.416666666666686, 0.0, 10.416666666666629, 20.833333333333314, 31.25, 41.66666666666663,
      52.083333333333314, 62.5, 72.91666666666663, 83.33333333333331, 93.75, 104.16666666666663, 114.58333333333331, 125.0,
      135.41666666666663, 145.83333333333331, 156.25, 166.66666666666663, 177.08333333333331, 187.5, 197.91666666666663, 208.33333333333331,
      218.75, 229.16666666666663, 239.58333333333331, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [184.98112204658773, 149.29383425264868, 116.94816574731246, 95.9900664871484, 94.0389985188836, 78.2201190873096, 33.240671395455834,
      33.240671395455834, 33.240671395455834, 33.240671395455834, 33.240671395455834, 33.240671395455834, 33.240671395455834,
      33.240671395455834, 33.240671395455834, 33.240671395455834, 33.240671395455834, 33.240671395455834, 33.240671395455834,
      33.240671395455834, 33.240671395455834, 33.240671395455834, 11.668432854568778, 11.668432854568778, 11.668432854568778,
      -5.115907697472721e-13, -11.668432854565609, -11.668432854565609, -11.668432854565609, -33.24067139547505, -33.24067139547505,
      -33.24067139547505, -33.24067139547505, -33.24067139547505, -33.24067139547505, -33.24067139547505, -33.24067139547505,
      -33.24067139547505, -33.24067139547505, -33.24067139547505, -33.24067139547505, -33.24067139547505, -33.24067139547505,
      -33.24067139547505, -33.24067139547505, -78.22011908729847, -94.0389985187781, -95.99006648750017, -116.94816574781825,
      -149.29383425310343, -184.9811220471561]
    - [129.1629428089068, 111.9986773617137, 86.25790802720488, 51.01535951573444, 37.391719084271834, 37.391719084271834,
      37.391719084271834, 37.391719084271834, 37.391719084271834, 37.391719084271834, 37.391719084271834, 37.391719084271834,
      37.391719084271834, 37.391719084271834, 37.391719084271834, 37.391719084271834, 37.391719084271834, 35.08215426321008,
      35.08215426321008, 35.08215426321008, 35.08215426321008, 35.08215426321008, 19.09335175416647, 15.078226697188718, 12.353908931016072,
      -1.8474111129762605e-12, -12.353908931013287, -15.078226697189201, -19.093351754172268, -35.08215426323029, -35.08215426323029,
      -35.08215426323029, -35.08215426323029, -35.08215426323029, -37.39171908451379, -37.39171908451379, -37.39171908451379,
      -37.39171908451379, -37.39171908451379, -37.39171908451379, -37.39171908451379, -37.39171908451379, -37.39171908451379,
      -37.39171908451379, -37.39171908451379, -37.39171908451379, -37.39171908451379, -51.01535951635554, -86.25790802734937,
      -111.99867736140715, -129.16294280900144]
    - [70.20795406730436, 70.20795406730436, 56.286936847147786, 38.884758495086075, 38.884758495086075, 38.884758495086075,
      38.884758495086075, 38.884758495086075, 38.884758495086075, 38.884758495086075, 38.884758495086075, 38.884758495086075,
      38.884758495086075, 38.884758495086075, 38.884758495086075, 38.884758495086075, 38.884758495086075, 34.4859610886895,
      34.4859610886895, 34.4859610886895, 34.4859610886895, 34.4859610886895, 27.18510558505993, 13.943129909934555, 7.401016415974922,
      1.4210854715202004e-12, -7.401016415974716, -13.9431299099354, -27.185105585060203, -34.485961088676945, -34.485961088676945,
      -34.485961088676945, -34.485961088676945, -34.485961088676945, -38.88475849399518, -38.88475849399518, -38.88475849399518,
      -38.88475849399518, -38.88475849399518, -38.88475849399518, -38.88475849399518, -38.88475849399518, -38.88475849399518,
      -38.88475849399518, -38.88475849399518, -38.88475849399518, -38.88475849399518, -38.88475849399518, -56.28693684669008,
      -70.2079540667686, -70.2079540667686]
    - [48.986752987992986, 48.986752987992986, 48.986752987992986, 48.986752987992986, 48.986752987992986, 48.986752987992986,
      48.986752987992986, 48.986752987992986, 48.986752987992986, 48.986752987992986, 48.986752987992986, 48.986752987992986,
      48.986752987992986, 48.986752987992986, 45.86595393480988, 41.53996616499644, 33.30940427165457, 31.20689873102134,
      31.20689873102134, 31.20689873102134, 31.20689873102134, 31.20689873102134, 31.20689873102134, 17.638006832374938, 8.05384948345877,
      -6.465938895416912e-13, -8.053849483460315, -17.638006832374444, -31.20689873102765, -31.20689873102765, -31.20689873102765,
      -31.20689873102765, -31.20689873102765, -31.20689873102765, -33.30940427199726, -41.53996616565373, -45.86595393506627,
      -48.98675298995656, -48.98675298995656, -48.98675298995656, -48.98675298995656, -48.98675298995656, -48.98675298995656,
      -48.98675298995656, -48.98675298995656, -48.98675298995656, -48.98675298995656, -48.98675298995656, -48.98675298995656,
      -48.98675298995656, -48.98675298995656]
    - [62.621926496298066, 62.621926496298066, 62.621926496298066, 62.621926496298066, 62.621926496298066, 62.621926496298066,
      62.621926496298066, 62.621926496298066, 62.621926496298066, 62.621926496298066, 62.621926496298066, 62.621926496298066,
      62.621926496298066, 62.621926496298066, 35.90221258210222, 35.90221258210222, 31.07102637902736, 28.220403690125583,
      28.220403690125583, 26.641362716785313, 24.357055387404028, 23.63485801630337, 21.926179309373598, 19.77417383383966,
      12.267578287811638, 7.354117315117037e-13, -12.267578287810792, -19.77417383383997, -21.926179309372184, -23.634858016299496,
      -24.357055387398837, -26.641362716790162, -28.220403690099403, -28.220403690099403, -31.07102637892664, -35.90221258212369,
      -35.90221258212369, -62.62192651000649, -62.62192651000649, -62.62192651000649, -62.62192651000649, -62.62192651000649,
      -62.62192651000649, -62.62192651000649, -62.62192651000649, -62.62192651000649, -62.62192651000649, -62.62192651000649,
      -62.62192651000649, -62.62192651000649, -62.62192651000649]
    - [72.64009238344562, 72.64009238344562, 72.64009238344562, 72.64009238344562, 72.64009238344562, 72.64009238344562, 72.64009238344562,
      71.49167124145873, 71.49167124145873, 71.49167124145873, 71.49167124145873, 71.49167124145873, 71.49167124145873, 58.512636976245105,
      30.55352072451706, 30.55352072451706, 28.657453656753606, 25.072028112974927, 25.072028112974927, 23.549645984403035,
      21.29572742427181, 19.65273498628961, 16.61167913407295, 11.398384811205705, 4.5028944948072045, -7.069900220812997e-13,
      -4.502894494807432, -11.398384811204203, -16.611679134072943, -19.652734986292316, -21.29572742427306, -23.549645984397436,
      -25.072028113002524, -25.072028113002524, -28.65745365680074, -30.55352072435052, -30.55352072435052, -58.512636980994415,
      -71.49167123404571, -71.49167123404571, -71.49167123404571, -71.49167123404571, -71.49167123404571, -71.49167123404571,
      -72.6400923937419, -72.6400923937419, -72.6400923937419, -72.6400923937419, -72.6400923937419, -72.6400923937419, -72.6400923937419]
    - [86.96727346465742, 86.96727346465742, 86.96727346465742, 86.96727346465742, 86.96727346465742, 79.03365011877072, 74.8599675044286,
      74.57003652673777, 74.57003652673777, 74.57003652673777, 74.57003652673777, 74.57003652673777, 74.57003652673777, 57.54125730595234,
      30.137613815924894, 30.137613815924894, 24.259725739244345, 20.80764950054552, 20.80764950054552, 19.036736813114228,
      17.518568038139232, 14.049594766951259, 10.995667104436833, 7.459208960526276, 4.040595045484217, -7.815970093361102e-14,
      -4.04059504548384, -7.45920896052737, -10.995667104438333, -14.049594766951351, -17.51856803813881, -19.03673681311667,
      -20.80764950053146, -20.80764950053146, -24.25972573913898, -30.137613815411086, -30.137613815411086, -57.54125731264631,
      -74.5700365401145, -74.5700365401145, -74.5700365401145, -74.5700365401145, -74.5700365401145, -74.5700365401145, -74.85996753984958,
      -79.03364989798123, -86.96727308472292, -86.96727308472292, -86.96727308472292, -86.96727308472292, -86.96727308472292]
    - [96.97824743660838, 96.97824743660838, 96.97824743660838, 91.96528941436341, 82.78692463884171, 81.17562936205263, 80.22630910116575,
      76.64485951111631, 76.64485951111631, 76.64485951111631, 76.64485951111631, 76.64485951111631, 76.64485951111631, 60.205700413226026,
      28.78774049813333, 28.78774049813333, 24.72233432833697, 17.627442774010234, 17.627442774010234, 15.482184265603038,
      13.336226466149895, 10.774845893706924, 10.294126048802703, 5.087596283153253, 2.449590431779818, -8.455458555545192e-13,
      -2.4495904317800807, -5.087596283152067, -10.294126048802212, -10.77484589370573, -13.336226466149235, -15.48218426560959,
      -17.62744277400418, -17.62744277400418, -24.722334328671145, -28.787740499310722, -28.787740499310722, -60.20570041245337,
      -76.64485946760101, -76.64485946760101, -76.64485946760101, -76.64485946760101, -76.64485946760101, -76.64485946760101,
      -80.2263090404733, -81.17562965487218, -82.78692618339372, -91.96529090733549, -96.97824743677208, -96.97824743677208,
      -96.97824743677208]
    - [102.9977038451788, 102.9977038451788, 102.9977038451788, 88.79268319384386, 87.68824630520365, 85.5703180521919, 82.51811805673094,
      77.62772552310948, 77.62772552310948, 77.62772552310948, 77.62772552310948, 77.62772552310948, 77.62772552310948, 56.60242420300837,
      27.826909004786927, 27.826909004786927, 27.826909004786927, 18.024530408969355, 14.203940403919333, 13.773258644083853,
      11.195138478333234, 8.459540907493277, 6.1730363715445975, 4.125279294583265, 2.325372475480286, 9.237055564881302e-14,
      -2.325372475480279, -4.125279294583933, -6.173036371546473, -8.45954090749354, -11.195138478334101, -13.773258644073344,
      -14.203940403936166, -18.024530408973582, -27.826909004162694, -27.826909004162694, -27.826909004162694, -56.602424194151176,
      -77.62772558817511, -77.62772558817511, -77.62772558817511, -77.62772558817511, -77.62772558817511, -77.62772558817511,
      -82.51811843833838, -85.57031748087054, -87.68824268171731, -88.7926771140545, -102.997704444297, -102.997704444297,
      -102.997704444297]
    - [107.76420279444125, 99.29149068751438, 94.61173954981079, 92.61026986931037, 90.98762703885421, 85.51390703657316,
      82.5851526297961, 77.69988991436853, 77.69988991436853, 77.69988991436853, 77.69988991436853, 77.69988991436853, 77.69988991436853,
      56.78640243895296, 29.275998561462927, 29.275998561462927, 29.275998561462927, 14.082289252026683, 11.773776556647775,
      10.362382263251106, 9.040581228310458, 7.093139394698774, 5.0404137154274125, 3.7527175167772597, 1.9052379351964106,
      -7.247535904753022e-13, -1.9052379351969293, -3.7527175167775226, -5.0404137154275475, -7.093139394695115, -9.040581228320669,
      -10.362382263256656, -11.773776556654461, -14.082289252104864, -29.27599856150112, -29.27599856150112, -29.27599856150112,
      -56.78640242565255, -77.6998899231548, -77.6998899231548, -77.6998899231548, -77.6998899231548, -77.6998899231548, -77.6998899231548,
      -82.58515081277652, -85.51390840308133, -90.98763464478279, -92.61028703310546, -94.61174968107248, -99.29149393589869,
      -107.76419337239975]
    - [103.29678787386037, 98.83389401663032, 96.81325696468043, 94.9201826776071, 88.33236628707306, 88.33236628707306, 82.82500655341656,
      79.00108188259622, 76.48763834867233, 76.48763834867233, 76.48763834867233, 76.48763834867233, 76.48763834867233, 66.8786300337446,
      35.57678382650306, 31.225467557854515, 29.899444134232596, 19.120685773993294, 17.293406604746366, 9.739492163215722,
      5.0396490050155265, 5.0396490050155265, 3.8831068498726182, 2.275425477961406, 1.0738386030286193, -7.105427357601002e-13,
      -1.0738386030297562, -2.275425477960397, -3.883106849871538, -5.039649005017374, -5.039649005017374, -9.739492163166759,
      -17.293406604695306, -19.120685773905933, -29.899444134269494, -31.225467556871884, -35.57678382600054, -66.87863003236936,
      -76.48763831782793, -76.48763831782793, -76.48763831782793, -76.48763831782793, -76.48763831782793, -79.00107865952671,
      -82.82501418584187, -88.33236148463843, -88.33236148463843, -94.9201185925557, -96.81323561812206, -98.83387579813126,
      -103.29681610604051]
    - [100.97507315239817, 100.97507315239817, 99.17845741892629, 93.4930616960091, 91.06042790539016, 87.08398450271534,
      82.1140652957449, 78.09911962517032, 76.20897684055586, 76.20897684055586, 76.20897684055586, 76.20897684055586, 74.78576552467221,
      74.78576552467221, 51.61087973235971, 28.613307456320392, 28.613307456320392, 24.48574785600978, 20.520709748926905,
      16.285133178812117, 3.8526714504391464, 3.373190501299092, 3.373190501299092, 3.195325820987179, 1.6451950987785864,
      7.105427357601002e-13, -1.6451950987778616, -3.1953258209888986, -3.373190501300016, -3.373190501300016, -3.852671450386829,
      -16.28513317896671, -20.52070974914927, -24.485747856131432, -28.613307456799205, -28.613307456799205, -51.610879734040324,
      -74.78576553470165, -74.78576553470165, -76.20897689592826, -76.20897689592826, -76.20897689592826, -76.20897689592826,
      -78.09912050819844, -82.11406844155479, -87.08395549987975, -91.06044381212428, -93.49322272201712, -99.1785824288801,
      -100.975000963356, -100.975000963356]
    - [102.37370398615988, 102.28873883991793, 98.89164043114343, 93.25460407301732, 92.20072431525615, 84.98482592311285,
      82.74348449537976, 78.28853176295382, 74.46014724605871, 74.46014724605871, 74.46014724605871, 74.46014724605871, 70.97976789037412,
      70.28328102308255, 64.04974067692463, 42.55847567485859, 27.830255931111658, 21.42415284432542, 20.873838424926802,
      17.574025827167475, 12.873874729008513, 11.361025582687724, 6.803473441853484, 2.5060639721576834, 1.4154583589475678,
      -8.881784197001252e-13, -1.4154583589496852, -2.5060639721585503, -6.803473441851473, -11.36102558267364, -12.873874729126314,
      -17.57402582698142, -20.873838424314023, -21.4241528444255, -27.830255927635832, -42.55847567500366, -64.04974069847842,
      -70.28328100752469, -70.97976792015703, -74.46014713334279, -74.46014713334279, -74.46014713334279, -74.46014713334279,
      -78.28853237467204, -82.74347506810192, -84.98486550124592, -92.20079484818419, -93.25417736144172, -98.89133393809192,
      -102.2885626769012, -102.37389666866925]
    - [102.48534056292593, 101.37205822453713, 97.02487432531984, 92.48431881993835, 92.30546718796343, 85.45426034413406,
      81.76475313647755, 77.18474375381739, 74.50007080787238, 74.50007080787238, 74.50007080787238, 74.50007080787238, 71.44377286858851,
      65.97289125040264, 64.87224584214283, 58.50628909641411, 35.65160408084961, 17.697182525785465, 17.697182525785465,
      14.321105731538395, 11.791662353104854, 10.071267925524111, 6.863555071812748, 3.661296003081567, 1.9090217376674374,
      2.913225216616411e-13, -1.9090217376671816, -3.6612960030791086, -6.863555071824415, -10.071267925523323, -11.791662353058484,
      -14.321105731299241, -17.69718252758227, -17.69718252758227, -35.65160406556422, -58.50628907078822, -64.87224586954305,
      -65.9728911977368, -71.44377293881146, -74.50007082171669, -74.50007082171669, -74.50007082171669, -74.50007082171669,
      -77.18474568858673, -81.7647548974414, -85.45424632657003, -92.30523234812819, -92.4848377728317, -97.02683083182984,
      -101.37210947945039, -102.48486015825489]
    - [102.42226728921418, 101.59007117239481, 98.14546424929755, 93.16166788320596, 90.78955116994072, 84.77417694702834,
      80.89467643925742, 76.1394069868229, 73.6178993696333, 73.6178993696333, 73.6178993696333, 73.6178993696333, 68.27787959141097,
      66.09744810652674, 59.45817087905186, 56.629292728805545, 48.59545146032392, 40.24701666386393, 23.22482513996127, 12.2828834432514,
      11.810962288153114, 7.0500478083671965, 6.186500587729185, 5.1190529948488575, 2.4723089487482923, 1.2789769243681803e-13,
      -2.472308948748193, -5.119052994847003, -6.186500587733086, -7.050047808304129, -11.810962288353537, -12.28288344320444,
      -23.224825141844192, -40.24701665632179, -48.59545145868491, -56.62929271556609, -59.45817091182432, -66.09744806596325,
      -68.27787969436021, -73.61789905870465, -73.61789905870465, -73.61789905870465, -73.61789905870465, -76.13940426526453,
      -80.89466963394847, -84.77422879639732, -90.78981095670721, -93.16180933243413, -98.13947651400784, -101.5847620224811,
      -102.42350297244279]
    - [101.96854229591308, 100.50724969201822, 97.14910329650593, 92.63193634390372, 89.27908877724889, 83.9374561549368,
      79.98558247646261, 75.3206911828751, 71.52675647265887, 71.52675647265887, 71.52675647265887, 71.47798601007327, 66.65352069354738,
      65.18776614683222, 57.621173023737214, 53.10622126434575, 53.10622126434575, 51.582403702706415, 29.02117347086019,
      17.660132607041604, 15.329889154656527, 8.484377794046978, 5.107224718599831, 2.9574022025782725, 1.1912400157123457,
      -3.552713678800501e-14, -1.1912400157099654, -2.957402202589442, -5.107224718566023, -8.484377794203155, -15.32988915429717,
      -17.660132607284048, -29.021173466305406, -51.58240371215553, -53.10622128121279, -53.10622128121279, -57.62117295955604,
      -65.18776624983138, -66.65352046568948, -71.47798652750446, -71.52675690205628, -71.52675690205628, -71.52675690205628,
      -75.32069466077581, -79.98559947654006, -83.93733009405709, -89.27901958520911, -92.63063097787631, -97.15838467761506,
      -100.52066919936021, -101.96675055972028]
    - [101.45028385484646, 99.34975357863591, 95.93648036996136, 92.18752401489151, 89.84246471385353, 84.18240022966633,
      79.16923247759794, 74.81992978128775, 70.97234891431053, 70.97234891431053, 70.97234891431053, 70.97234891431053, 67.30923108424591,
      62.08216503544944, 57.72005435893848, 52.522203955502846, 46.70022060765116, 41.03259099492468, 32.068120255617025,
      31.323266836890753, 12.449940337424785, 8.332907318649426, 6.99230087472759, 4.291359260984223, 2.0501652685109377,
      -8.917311333789257e-12, -2.0501652684650153, -4.2913592611698235, -6.992300874069052, -8.332907320738542, -12.44994033142973,
      -31.323266852641353, -32.06812021733002, -41.03259108173893, -46.70022042184095, -52.522204335990594, -57.72005360856577,
      -62.08216647092103, -67.30922847870468, -70.97235254094716, -70.97235254094716, -70.97235254094716, -70.97235254094716,
      -74.81986883166715, -79.16949199458155, -84.18131332029837, -89.84702314769585, -92.16941917589067, -96.00130992036212,
      -99.42378732134185, -101.42922973593139]
  speed_m_s:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 128.57142857142858, 157.14285714285714, 185.71428571428572, 214.28571428571428,
      242.85714285714286, 271.42857142857144, 300.0, 328.57142857142856, 357.14285714285717, 385.7142857142857, 414.2857142857143,
      442.8571428571429, 471.42857142857144, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -239.58333333333334, -229.16666666666666, -218.75, -208.33333333333334, -197.91666666666669,
      -187.5, -177.08333333333334, -166.66666666666669, -156.25, -145.83333333333334, -135.41666666666669, -125.0, -114.58333333333334,
      -104.16666666666669, -93.75, -83.33333333333334, -72.91666666666669, -62.5, -52.08333333333334, -41.666666666666686,
      -31.25, -20.833333333333343, -10.416666666666686, 0.0, 10.416666666666629, 20.833333333333314, 31.25, 41.66666666666663,
      52.083333333333314, 62.5, 72.91666666666663, 83.33333333333331, 93.75, 104.16666666666663, 114.58333333333331, 125.0,
      135.41666666666663, 145.83333333333331, 156.25, 166.66666666666663, 177.08333333333331, 187.5, 197.91666666666663, 208.33333333333331,
      218.75, 229.16666666666663, 239.58333333333331, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [0.00024629978235015624, 0.0001906255794340702, 0.00031535523292045356, 0.00047387337492515655, 0.0006948569392222371,
      0.0010803913872990054, 0.0023234129524715534, 0.0035970300707051546, 0.005256721871406619, 0.006259918694789715, 0.007512717744515014,
      0.012248406264812446, 0.017702551873851134, 0.02041807541878746, 0.021326078188835557, 0.02309952070390207, 0.018032536227913787,
      0.015163248083003233, 0.015952994632400325, 0.014728307082317177, 0.01351673055490038, 0.010011378429986728, 0.01417735132764214,
      0.013104251676502428, 0.0046316838729614, 0.004950160265957057, 0.004631683872961784, 0.013104251676502268, 0.014177351327642293,
      0.010011378429986457, 0.01351673055489977, 0.014728307082316885, 0.015952994632400477, 0.015163248083003103, 0.018032536227912666,
      0.02309952070390173, 0.021326078188836015, 0.0204180754187874, 0.0177025518738511, 0.012248406264811275, 0.007512717744515614,
      0.0062599186947897125, 0.005256721871406477, 0.0035970300707033574, 0.002323412952471158, 0.0010803913872982854, 0.0006948569392318169,
      0.00047387337488878335, 0.0003153552330729952, 0.0001906255790800141, 0.00024629978226147273]
    - [0.0003239852527447116, 7.136380500800477e-05, 0.00015648375909612777, 0.0005481962375139428, 0.0009500990734404464,
      0.002521001241405271, 0.004914036996363244, 0.0048916988159105335, 0.003757460937611707, 0.007527684687421252, 0.013612959784403932,
      0.01703430586126429, 0.019610239309228544, 0.022654818417306398, 0.025468258775749247, 0.023081979687563824, 0.019512796525538355,
      0.016887664645142488, 0.016191818212859217, 0.01551508719503914, 0.014043208553577182, 0.011005657095935404, 0.013729614865060408,
      0.018378360391232765, 0.01638286640077047, 0.015359220063792253, 0.01638286640076988, 0.01837836039123263, 0.013729614865060417,
      0.011005657095935865, 0.014043208553577838, 0.015515087195038855, 0.016191818212858616, 0.016887664645142818, 0.019512796525538955,
      0.02308197968756528, 0.025468258775756054, 0.022654818417315432, 0.019610239309218125, 0.01703430586124043, 0.01361295978441027,
      0.0075276846873965405, 0.003757460937545703, 0.004891698815774158, 0.00491403699635243, 0.002521001241499345, 0.0009500990735470018,
      0.0005481962372983635, 0.00015648375916688394, 7.136380356556e-05, 0.0003239852428509611]
    - [0.0008677271764384778, 0.0010419783012888106, 0.0013543963373494647, 0.0022452736191586886, 0.003842101543630428, 0.0056442702199105705,
      0.006821771261003563, 0.007878996733003777, 0.009189472437939395, 0.013994664923251013, 0.02011281354304895, 0.022708372962857062,
      0.0248580768164874, 0.02780076394801066, 0.028448066713302154, 0.02301946197340819, 0.019304587739131143, 0.0180296970792482,
      0.01815046381123271, 0.017406456608579635, 0.01640714429541016, 0.013186278989868344, 0.013928956753881441, 0.021715198637714674,
      0.021603826643123446, 0.019115478981439775, 0.02160382664312402, 0.02171519863771398, 0.013928956753881385, 0.01318627898986828,
      0.016407144295410507, 0.01740645660857968, 0.018150463811233194, 0.018029697079248425, 0.019304587739130488, 0.023019461973407963,
      0.028448066713302324, 0.027800763947997166, 0.02485807681648466, 0.022708372962891625, 0.020112813543080862, 0.01399466492320571,
      0.009189472437939206, 0.007878996733052862, 0.006821771261047687, 0.0056442702198044445, 0.0038421015434159434, 0.0022452736190198674,
      0.0013543963380251009, 0.0010419783028466122, 0.000867727188009165]
    - [0.003542285868454321, 0.003754774107102841, 0.004651329966507482, 0.006910856987144351, 0.008913974033532803, 0.009120290836585334,
      0.010062520107089109, 0.014170395691629194, 0.019604946751654962, 0.023710533853214182, 0.026781105099890925, 0.029697166700025156,
      0.03355620097083945, 0.03546552143360198, 0.029453017750552403, 0.023234092523643012, 0.01980695960702308, 0.020270179750948466,
      0.021206133800957712, 0.019841500766465226, 0.0191709842096374, 0.017462599394285707, 0.014872543901077248, 0.019097573349414407,
      0.019080820319160214, 0.015662298196878675, 0.0190808203191603, 0.019097573349413744, 0.014872543901077541, 0.017462599394285665,
      0.019170984209637396, 0.019841500766465188, 0.021206133800957504, 0.02027017975094833, 0.01980695960702139, 0.023234092523643106,
      0.0294530177505545, 0.035465521433606706, 0.03355620097087121, 0.029697166699972542, 0.026781105099809906, 0.023710533853281073,
      0.019604946751724188, 0.01417039569205889, 0.010062520106827599, 0.00912029083691171, 0.008913974033752322, 0.00691085698838468,
      0.004651329964506824, 0.003754774104420403, 0.0035422858528013066]
    - [0.0072011816518160795, 0.0084907905903284, 0.009896669276362, 0.011121643253909661, 0.010945674465650188, 0.01230248201708878,
      0.017854212874917084, 0.022802872182616, 0.02665824674913552, 0.0307164411495741, 0.03450509275843051, 0.038266161006509446,
      0.04195277806651088, 0.04061112694047468, 0.029432267352613038, 0.025603352696364386, 0.02305373804657115, 0.024112822310005836,
      0.024811439318465828, 0.024043873751926823, 0.023585138555878866, 0.022308305871166046, 0.020440270334719155, 0.01963386743296699,
      0.01895988465204876, 0.01815587329050458, 0.018959884652048974, 0.01963386743296692, 0.020440270334719166, 0.022308305871166056,
      0.023585138555878925, 0.024043873751926813, 0.02481143931846635, 0.02411282231000614, 0.023053738046571893, 0.025603352696372983,
      0.029432267352619012, 0.04061112694047723, 0.041952778066479644, 0.03826616100651148, 0.03450509275866963, 0.030716441149519796,
      0.02665824674873819, 0.02280287218282762, 0.017854212873775515, 0.012302482019921967, 0.010945674462848559, 0.011121643251901023,
      0.00989666927800112, 0.008490790596762297, 0.007201181684222591]
    - [0.01206237101606111, 0.01240480901544937, 0.012013011967784128, 0.011183870038044635, 0.014814401646922583, 0.0207167836637687,
      0.025435618740431928, 0.02941887391578011, 0.03418960024041314, 0.03855402080580926, 0.042676468142866714, 0.04667946409806097,
      0.04904798285632296, 0.04678865007265027, 0.03397072101915287, 0.029947701430107516, 0.025984406371647138, 0.027042838855511366,
      0.028577531159270902, 0.028101572852002123, 0.027640401622894297, 0.026907783382037167, 0.02649702968303669, 0.025994272102556143,
      0.025766682165409664, 0.025865989914904106, 0.025766682165409692, 0.02599427210255608, 0.026497029683036744, 0.026907783382037188,
      0.02764040162289441, 0.02810157285200193, 0.028577531159270343, 0.027042838855510926, 0.02598440637164708, 0.02994770143011355,
      0.033970721019135744, 0.04678865007253602, 0.04904798285608791, 0.04667946409846475, 0.042676468142634476, 0.038554020805203974,
      0.03418960024177946, 0.02941887391558878, 0.025435618740441316, 0.020716783665578064, 0.014814401634700342, 0.011183870031891441,
      0.012013011991830443, 0.012404809023230691, 0.012062370942471094]
    - [0.013924436996577728, 0.014426077903560357, 0.014158896337738884, 0.015488888165847082, 0.022954108635963904, 0.02780971651523982,
      0.03158224639278709, 0.03654955583857613, 0.04075988014024176, 0.045399216033417844, 0.050670235629910396, 0.054106838392111445,
      0.055128743629600366, 0.055292642956400975, 0.046908057172049294, 0.0392890350046356, 0.03139327516059446, 0.029693239374892197,
      0.03248274186226944, 0.03432827051510776, 0.034527565076882066, 0.036048444788223326, 0.03820567867218554, 0.03851266154822645,
      0.03845388536653581, 0.03883685842689287, 0.03845388536653596, 0.03851266154822648, 0.03820567867218573, 0.03604844478822327,
      0.03452756507688234, 0.03432827051510773, 0.03248274186227148, 0.029693239374892946, 0.03139327516058416, 0.039289035004631954,
      0.046908057172093814, 0.055292642956543986, 0.05512874362975371, 0.05410683839209408, 0.05067023562897011, 0.045399216036241793,
      0.04075988013787815, 0.036549555835631145, 0.03158224639655504, 0.027809716510728603, 0.02295410864922073, 0.015488888202422843,
      0.014158896302267113, 0.014426077867393803, 0.013924437176998976]
    - [0.017480126461851236, 0.01591625036083561, 0.017837906069751167, 0.02446050181986908, 0.02959479130940466, 0.033391947133870434,
      0.03816875086170829, 0.042589560708202134, 0.04735448700522239, 0.053179937619730513, 0.05902520914088173, 0.061253731073420956,
      0.061801291679889916, 0.0652877445370144, 0.06424792093207891, 0.05453428127825247, 0.04432533749770938, 0.04070240653413923,
      0.04394164950803931, 0.046665349833749106, 0.04694049531355095, 0.047638240345261, 0.05172785262326566, 0.05138224162411123,
      0.05095968921827539, 0.05141262897531857, 0.05095968921827542, 0.05138224162411133, 0.05172785262326561, 0.047638240345260985,
      0.04694049531355075, 0.04666534983374901, 0.043941649508043426, 0.040702406534134164, 0.044325337497687654, 0.05453428127826027,
      0.0642479209322068, 0.06528774453734561, 0.061801291680206955, 0.061253731072622324, 0.05902520914279295, 0.05317993761796878,
      0.047354486997654974, 0.04258956073161606, 0.03816875084368593, 0.03339194714182845, 0.029594791294791065, 0.024460501710889544,
      0.01783790592038276, 0.01591625026292982, 0.017480125976735556]
    - [0.0217468420989714, 0.020763762901833797, 0.024099475791699215, 0.03104503322596114, 0.03473559152651352, 0.03936402684032596,
      0.04385254916917151, 0.049546358925477096, 0.05401311573076177, 0.060599019841431845, 0.06592996751354313, 0.06816984717093813,
      0.06880785303741296, 0.07523196266369339, 0.08061819008531217, 0.07288245448904633, 0.06482877824042783, 0.05509983941087607,
      0.05154800184852015, 0.05551860660179491, 0.05782105209609815, 0.059005417672742484, 0.06024588934945403, 0.05985321661996815,
      0.059577424652809796, 0.059714822384222786, 0.05957742465280962, 0.059853216619968334, 0.0602458893494539, 0.05900541767274244,
      0.057821052096097864, 0.05551860660179545, 0.051548001848521235, 0.0550998394108591, 0.06482877824039844, 0.0728824544890707,
      0.08061819008540226, 0.07523196266364617, 0.0688078530371046, 0.06816984717134102, 0.06592996751400658, 0.06059901983469279,
      0.054013115757120776, 0.04954635889925751, 0.04385254910567602, 0.03936402689970236, 0.03473559149865566, 0.031045033777381943,
      0.024099476167296168, 0.02076376319608749, 0.02174684346148195]
    - [0.02467827585037697, 0.027950595721073484, 0.03175169524928928, 0.03574554667316414, 0.040065512331166064, 0.04536177600593787,
      0.05024543653734414, 0.055082532928486146, 0.060615358883452056, 0.06648293816032005, 0.07220367110761551, 0.07543446564433574,
      0.07561647715425956, 0.08059500272672997, 0.08599558898971897, 0.08507573002373674, 0.08259629041234805, 0.07227582956085553,
      0.06409062477906421, 0.062172002532823706, 0.06510238336841637, 0.06930163231415812, 0.06955636265640587, 0.06989390152393797,
      0.06975453407174753, 0.07014937787470828, 0.06975453407174766, 0.06989390152393771, 0.06955636265640625, 0.0693016323141584,
      0.06510238336841648, 0.06217200253282417, 0.06409062477906097, 0.07227582956083524, 0.08259629041231656, 0.08507573002376409,
      0.0859955889897427, 0.0805950027265203, 0.07561647715418104, 0.07543446564508727, 0.07220367110417261, 0.06648293817090349,
      0.06061535886679241, 0.05508253285586791, 0.05024543686917959, 0.0453617758231074, 0.04006551197042678, 0.0357455447006795,
      0.03175169419978669, 0.02795059521235871, 0.024678272122239515]
    - [0.030346622783890397, 0.03362271047033303, 0.03679818008424912, 0.040815557479682074, 0.04630953414552419, 0.04980278815463371,
      0.05631358036678107, 0.06020155391081952, 0.06713463981272666, 0.07279364886904745, 0.07930508164563171, 0.08232692683735116,
      0.08198422173736693, 0.08386382120341994, 0.0880649774687565, 0.0903919119323697, 0.0906058046372269, 0.08836829047845397,
      0.08623938543478384, 0.07924571650558879, 0.07268077238225647, 0.0739070261106428, 0.07522108256968757, 0.07593305313072565,
      0.07637084568849982, 0.07686578906631591, 0.07637084568850015, 0.07593305313072568, 0.07522108256968763, 0.07390702611064297,
      0.07268077238225651, 0.07924571650558851, 0.08623938543478243, 0.08836829047844534, 0.09060580463721343, 0.09039191193238928,
      0.08806497746872702, 0.08386382120310094, 0.08198422173728183, 0.08232692683654523, 0.07930508164771469, 0.07279364886968163,
      0.06713463978732444, 0.06020155410506827, 0.05631358001872295, 0.04980278714498657, 0.0463095401600544, 0.04081556238796926,
      0.03679818337486287, 0.03362271098886014, 0.030346632259101444]
    - [0.03702470943562339, 0.0380332271030545, 0.04125954532728978, 0.046528755367456195, 0.05079557700294843, 0.05565679720824522,
      0.061743500186810914, 0.06617902558718658, 0.07285526394294531, 0.07845712502371036, 0.08525103795925683, 0.0875352988222255,
      0.08999538987909445, 0.08942210479477018, 0.09164155398473521, 0.0949627675040266, 0.09632967270309774, 0.09697331250545639,
      0.09876453906821954, 0.09768382123919123, 0.09285751387858708, 0.09144179864617583, 0.09000733169823594, 0.08834001358577469,
      0.08775113260163395, 0.08774633772754922, 0.08775113260163407, 0.08834001358577492, 0.09000733169823687, 0.09144179864617678,
      0.09285751387858743, 0.09768382123918887, 0.09876453906822291, 0.09697331250544908, 0.09632967270306879, 0.09496276750395824,
      0.09164155398479476, 0.08942210479468847, 0.08999538987969427, 0.08753529882233768, 0.08525103796113906, 0.07845712501055259,
      0.07285526398140983, 0.06617902542932669, 0.06174350002603366, 0.05565679992305847, 0.050795574090631804, 0.04652873954876024,
      0.041259538899625185, 0.038033220090029664, 0.03702468693747713]
    - [0.04110650385502821, 0.042360016707224585, 0.04599492637024247, 0.05139838443728638, 0.05484644742383693, 0.061536813015162554,
      0.06645459040760905, 0.07096390626025603, 0.07840659684723575, 0.08383604330178648, 0.09107096771847735, 0.0939772242897382,
      0.09650322178713315, 0.09691418044466847, 0.09741392438396061, 0.09972525927507245, 0.10203398708840285, 0.10369508179079301,
      0.10616903954313889, 0.10808223621587676, 0.10972114490289363, 0.11251563818067402, 0.1091556562654625, 0.10561523308940034,
      0.10485411726272569, 0.10494477481095237, 0.10485411726272595, 0.10561523308940081, 0.10915565626546335, 0.1125156381806734,
      0.10972114490289306, 0.10808223621587693, 0.10616903954314466, 0.10369508179078289, 0.102033987088464, 0.09972525927510988,
      0.09741392438405501, 0.09691418044431008, 0.09650322178835215, 0.09397722428678304, 0.09107096771859083, 0.08383604328799688,
      0.07840659689478664, 0.07096390619100716, 0.0664545912659019, 0.061536809633569604, 0.054846440411731284, 0.05139842447133728,
      0.045994952732572876, 0.04236003777418818, 0.04110655628809927]
    - [0.045755964025016735, 0.04712992140935386, 0.05107270261527713, 0.056317416102745835, 0.05923450754077693, 0.0656755886499955,
      0.07146278571420575, 0.07606274036922522, 0.0833106473766275, 0.08927264622261805, 0.09571635671902867, 0.09957042419718638,
      0.10290196215379965, 0.10418096945165468, 0.10493768763242863, 0.10511560169648479, 0.10789641486997885, 0.11141886381714529,
      0.11417681084905248, 0.11583275893203021, 0.11816729446990085, 0.12012426567951164, 0.12046888113238828, 0.12109482418310687,
      0.12230152503267633, 0.12356156232296635, 0.12230152503267606, 0.12109482418310667, 0.1204688811323888, 0.12012426567951075,
      0.11816729446990357, 0.11583275893202967, 0.11417681084904725, 0.11141886381713165, 0.10789641486997378, 0.1051156016962251,
      0.10493768763280086, 0.10418096945084693, 0.10290196215450495, 0.0995704241961175, 0.0957163567338271, 0.0892726462097323,
      0.08331064737208761, 0.0760627402062903, 0.07146278547848815, 0.06567558949627707, 0.059234530425541145, 0.056317372141768275,
      0.05107251178430288, 0.047129928625866686, 0.04575583462815403]
    - [0.04971356622382139, 0.05104366298139434, 0.05473049910423515, 0.05996916372201627, 0.06378615695149185, 0.06999706290199496,
      0.07586780789969487, 0.08067910307731474, 0.08743700286710819, 0.09390542194812514, 0.09978441892974514, 0.10537917116594665,
      0.10855541803129817, 0.11055687151175188, 0.11262603831116141, 0.11361726990739618, 0.1154528300144595, 0.11737256526965739,
      0.12156885342743749, 0.12457025996740693, 0.12747944412664683, 0.12654152998307344, 0.12791848237163578, 0.12910805489486066,
      0.1305735481020497, 0.13338951816080016, 0.13057354810204985, 0.12910805489486066, 0.1279184823716363, 0.12654152998307172,
      0.12747944412665305, 0.12457025996738867, 0.12156885342746883, 0.11737256526966913, 0.11545283001452782, 0.11361726990706814,
      0.11262603831168723, 0.11055687151107199, 0.10855541803334469, 0.10537917116204686, 0.09978441893976876, 0.0939054219087164,
      0.08743700298025445, 0.08067910330542662, 0.07586780861634086, 0.06999705901950455, 0.06378613097855886, 0.059969142664865124,
      0.05473103759273105, 0.05104424292282178, 0.04971391674531191]
    - [0.05229828382008227, 0.05398671538617661, 0.05754726535081001, 0.06242546345458821, 0.06688473439567062, 0.07302872417957637,
      0.0787596909197039, 0.08385296665545108, 0.09022473530675483, 0.09676046643537577, 0.10275023363751223, 0.10887024073421664,
      0.11203006113659468, 0.11495829614928257, 0.11765137242532499, 0.11985921318224967, 0.12137157505116643, 0.12255970143337598,
      0.1270195549865183, 0.1314140992340737, 0.13417066084870513, 0.133002898052537, 0.13313156542016252, 0.13308426516863928,
      0.13437371678362817, 0.13640911974538117, 0.13437371678362867, 0.1330842651686395, 0.13313156542016205, 0.1330028980525409,
      0.13417066084869314, 0.13141409923409877, 0.12701955498645523, 0.12255970143365491, 0.12137157505076261, 0.11985921318330489,
      0.11765137242333654, 0.1149582961529186, 0.11203006112876025, 0.10887024074721469, 0.1027502336244807, 0.0967604665100094,
      0.0902247351305909, 0.08385296637470646, 0.07875968915204476, 0.07302873506315886, 0.06688474183906831, 0.06242559386929907,
      0.05754647730685853, 0.053985201979700886, 0.05229773355894559]
    - [0.05367809959397325, 0.055664733911611974, 0.05924708262770305, 0.06406160226504859, 0.06775174173589486, 0.07388431311179938,
      0.08027519656566878, 0.08588789552731063, 0.09142310187080897, 0.09861544138203855, 0.10466810457714233, 0.11009307837139079,
      0.11442052301602672, 0.11808210340408043, 0.11987721985642633, 0.12257716607134467, 0.12425370471220872, 0.12783118816086025,
      0.13070517457205083, 0.13570588461377162, 0.13780211644462884, 0.1373282524976839, 0.13885583457022221, 0.13926285813061978,
      0.14253524229181105, 0.1414121014826843, 0.14253524229180986, 0.1392628581306258, 0.13885583457020279, 0.137328252497747,
      0.13780211644444856, 0.1357058846142472, 0.13070517457089292, 0.1278311881634948, 0.12425370470655786, 0.12257716608291505,
      0.11987721983353816, 0.11808210344848094, 0.11442052293012392, 0.11009307854046727, 0.10466810422960038, 0.09861544215706805,
      0.09142309989096226, 0.08588790164086194, 0.08027517386988761, 0.07388440659363618, 0.06775135153990672, 0.06406314457982687,
      0.059241558049534196, 0.055656861108912624, 0.05367508985656862]
  residuals:
    curvature_1_m: [null, null, null, -0.08626, 2.922, -7.099, -13.07, -22.17, -22.31, -18.74, -6.883, -0.2241, 4.096, 14.21,
      18.67, 20.01, 4.248, -2.348, -0.3409, 1.742, 3.339, 0.1201, -1.426, -0.0672, 10.81, -1.676e-13, -10.81, 0.0672, 1.426,
      -0.1201, -3.339, -1.742, 0.3409, 2.348, -4.248, -20.01, -18.67, -14.21, -4.096, 0.2241, 6.883, 18.74, 22.31, 22.17,
      13.07, 7.099, -2.922, 0.08626, null, null, null, 0.2824, 15.96, -0.8049, -13.37, -22.16, -27.03, -22.25, -17.29, -5.337,
      0.2109, 2.906, 11.42, 18.67, 21.12, 21.13, -0.2463, 4.493, -1.483, -0.6599, -0.1717, 1.212, 3.337, -14.53, 0.4618, 0.295,
      -1.625e-13, -0.295, -0.4618, 14.53, -3.337, -1.212, 0.1717, 0.6599, 1.483, -4.493, 0.2463, -21.13, -21.12, -18.67, -11.42,
      -2.906, -0.2109, 5.337, 17.29, 22.25, 27.03, 22.16, 13.37, 0.8049, -15.96, -0.2824, -18.53, -26.65, -28.6, -28.68, -23.07,
      -17.26, -5.045, 0.3142, 4.021, 4.749, 10.81, 17.5, 19.12, 20.59, -1.103, 0.8897, -1.598, 0.05162, 0.1575, -0.4038, -0.3108,
      0.4231, 2.46, -3.712, -0.5201, 8.563e-14, 0.5201, 3.712, -2.46, -0.4231, 0.3108, 0.4038, -0.1575, -0.05162, 1.598, -0.8897,
      1.103, -20.59, -19.12, -17.5, -10.81, -4.749, -4.021, -0.3142, 5.045, 17.26, 23.07, 28.68, 28.6, 26.65, 18.53, -32.07,
      -31.75, -27.55, -23.72, -7.566, -1.163, 1.979, 1.898, 1.274, 3.404, 11.16, 11.96, 13.73, 20.2, -5.013, 1.636, -0.7224,
      0.3643, 0.2527, -0.03793, -0.06439, 0.024, -0.2005, 0.8482, 0.8205, -4.537e-14, -0.8205, -0.8482, 0.2005, -0.024, 0.06439,
      0.03793, -0.2527, -0.3643, 0.7224, -1.636, 5.013, -20.2, -13.73, -11.96, -11.16, -3.404, -1.274, -1.898, -1.979, 1.163,
      7.566, 23.72, 27.55, 31.75, 32.07, -29.23, -27.22, -12.97, 0.7476, 2.91, 1.851, -0.3618, -1.757, -2.027, 0.4042, 5.394,
      6.844, 9.524, -8.796, -0.6426, 3.147, -0.8071, 0.137, -0.1047, -0.05805, 0.05111, -0.1087, -0.2382, -0.5583, -0.6601,
      -3.056e-14, 0.6601, 0.5583, 0.2382, 0.1087, -0.05111, 0.05805, 0.1047, -0.137, 0.8071, -3.147, 0.6426, 8.796, -9.524,
      -6.844, -5.394, -0.4042, 2.027, 1.757, 0.3618, -1.851, -2.91, -0.7476, 12.97, 27.22, 29.23, -24.25, -7.384, 5.074, 3.696,
      0.9511, -0.2464, -1.068, -2.148, -4.183, -0.702, 1.685, 3.296, 9.075, -5.33, 0.1076, 3.459, -0.6132, 0.4252, 0.07851,
      0.1135, -0.07991, 0.1956, 0.3305, 0.369, 0.2999, 2.644e-13, -0.2999, -0.369, -0.3305, -0.1956, 0.07991, -0.1135, -0.07851,
      -0.4252, 0.6132, -3.459, -0.1076, 5.33, -9.075, -3.296, -1.685, 0.702, 4.183, 2.148, 1.068, 0.2464, -0.9511, -3.696,
      -5.074, 7.384, 24.25, -5.249, 2.974, 4.863, -0.248, -1.005, 0.5674, -0.3891, -1.708, -4.005, 0.3624, 2.551, 1.825, 8.998,
      -3.676, -0.2875, 3.185, -0.9909, 0.3791, -0.1667, -0.06233, 0.1077, -0.1901, -0.3497, -0.1935, -0.1098, 2.266e-13, 0.1098,
      0.1935, 0.3497, 0.1901, -0.1077, 0.06233, 0.1667, -0.3791, 0.9909, -3.185, 0.2875, 3.676, -8.998, -1.825, -2.551, -0.3624,
      4.005, 1.708, 0.3891, -0.5674, 1.005, 0.248, -4.863, -2.974, 5.249, -0.9592, 3.426, -0.4959, -0.2699, 0.464, -0.3004,
      0.4752, -1.645, -4.549, -1.195, 1.354, 0.9727, 8.118, -0.5411, -0.152, 2.093, -2.699, 0.3027, 0.07831, -0.04276, 0.004742,
      -0.04555, 0.487, -0.09223, 0.08678, 3.846e-13, -0.08678, 0.09223, -0.487, 0.04555, -0.004742, 0.04276, -0.07831, -0.3027,
      2.699, -2.093, 0.152, 0.5411, -8.118, -0.9727, -1.354, 1.195, 4.549, 1.645, -0.4752, 0.3004, -0.464, 0.2699, 0.4959,
      -3.426, 0.9592, -0.08876, 0.7973, -0.4731, 0.1588, 0.0002911, 0.1673, -0.2121, -1.495, -4.862, 0.4019, 1.232, 0.4108,
      8.012, -5.155, -4.375, 0.7711, 4.017, -0.4702, 0.4185, -0.1783, 0.03997, 0.03284, -0.2236, 0.05466, 0.004938, 1.581e-13,
      -0.004938, -0.05466, 0.2236, -0.03284, -0.03997, 0.1783, -0.4185, 0.4702, -4.017, -0.7711, 4.375, 5.155, -8.012, -0.4108,
      -1.232, -0.4019, 4.862, 1.495, 0.2121, -0.1673, -0.0002914, -0.1588, 0.4731, -0.7973, 0.08876, 0.09659, -0.5344, -0.18,
      0.5521, -0.3698, -0.145, 0.4299, -1.378, -3.657, 1.122, 1.103, -0.7495, 7.582, -2.018, 4.436, -6.746, 2.974, -1.163,
      0.03075, 0.1294, 0.07529, -0.154, 0.02757, -0.05948, -0.05084, 4.34e-13, 0.05084, 0.05948, -0.02757, 0.154, -0.07529,
      -0.1294, -0.03075, 1.163, -2.974, 6.746, -4.436, 2.018, -7.582, 0.7495, -1.103, -1.122, 3.657, 1.378, -0.4299, 0.145,
      0.3698, -0.5521, 0.18, 0.5344, -0.09659, 0.0505, 0.1265, 0.6756, -0.8331, 0.6135, -0.3789, 0.748, -1.137, -4.118, 0.8962,
      0.3397, -0.1637, 4.045, -3.329, -0.1097, 1.6, -6.159, 0.2274, 2.462, -0.942, 0.3234, 0.1146, 0.1475, 0.1672, 0.1064,
      5.457e-13, -0.1064, -0.1672, -0.1475, -0.1146, -0.3234, 0.942, -2.462, -0.2274, 6.159, -1.6, 0.1097, 3.329, -4.045,
      0.1637, -0.3397, -0.8962, 4.118, 1.137, -0.748, 0.3789, -0.6135, 0.8331, -0.6757, -0.1265, -0.05049, -0.1589, -0.2526,
      -0.3313, 0.03234, 0.2436, -0.4695, 0.5448, -0.9812, -2.649, 0.8288, 0.7338, -0.0467, -0.09803, 9.756, -0.6985, -0.2815,
      1.224, -0.3447, -3.744, 0.8137, -0.3184, 0.0005936, -0.2608, -0.3491, -0.1727, -1.854e-14, 0.1727, 0.3491, 0.2608, -0.0005936,
      0.3184, -0.8137, 3.744, 0.3447, -1.224, 0.2815, 0.6985, -9.756, 0.09803, 0.0467, -0.7338, -0.8288, 2.649, 0.9812, -0.5448,
      0.4695, -0.2436, -0.03233, 0.3313, 0.2527, 0.1589, 0.08394, 0.5052, 0.0891, 0.1074, -0.05546, -0.08012, 0.4586, -0.8363,
      -3.544, 0.8784, 0.9269, 0.3803, -1.43, 2.886, -3.563, 0.7137, -1.253, 0.4477, 0.9063, -0.2234, -0.5607, -0.01423, 0.3592,
      0.4885, 0.1952, 1.794e-13, -0.1952, -0.4885, -0.3592, 0.01423, 0.5607, 0.2234, -0.9063, -0.4477, 1.253, -0.7137, 3.563,
      -2.886, 1.43, -0.3803, -0.9269, -0.8784, 3.544, 0.8363, -0.4586, 0.08012, 0.05547, -0.1074, -0.08918, -0.5053, -0.08389,
      -0.04895, -0.282, -0.2715, 0.1253, -0.0632, -0.2336, 0.5292, -0.7882, -3.088, 0.6451, 0.5005, -0.2329, 0.337, -0.4831,
      4.588, -5.547, 1.108, -0.2375, -0.6782, 0.1393, 0.7179, 0.2335, -0.3047, -0.5363, -0.1259, 4.054e-13, 0.1259, 0.5363,
      0.3047, -0.2335, -0.7179, -0.1393, 0.6782, 0.2375, -1.108, 5.547, -4.588, 0.4831, -0.337, 0.2329, -0.5005, -0.6451,
      3.088, 0.7882, -0.5292, 0.2336, 0.0632, -0.1254, 0.2716, 0.2822, 0.04887, 0.01194, 0.1667, 0.002376, 0.05897, 0.148,
      -0.2533, 0.5139, -0.9797, -3.63, 2.439, 0.8863, 0.2362, -0.1256, -0.1037, -0.2692, 4.966, -1.779, -0.6287, 2.044, -0.3878,
      -0.4703, -0.116, 0.1701, 0.3176, 0.09809, -1.085e-13, -0.09809, -0.3176, -0.1701, 0.116, 0.4703, 0.3878, -2.044, 0.6287,
      1.779, -4.966, 0.2692, 0.1037, 0.1256, -0.2362, -0.8863, -2.439, 3.63, 0.9797, -0.5139, 0.2533, -0.148, -0.05893, -0.002307,
      -0.1675, -0.01184, -0.01665, 0.03858, -0.114, 0.07183, -0.05646, -0.1157, 0.3467, -0.569, -3.45, 1.046, 0.5789, -0.6959,
      0.3837, 0.009341, -0.1182, -0.3272, 0.3213, 4.379, -1.632, 0.2375, 0.3886, -0.2073, 0.04516, -0.1214, -0.04323, -2.123e-13,
      0.04323, 0.1214, -0.04516, 0.2073, -0.3886, -0.2375, 1.632, -4.379, -0.3213, 0.3272, 0.1182, -0.009341, -0.3837, 0.6959,
      -0.5789, -1.046, 3.45, 0.569, -0.3467, 0.1156, 0.05648, -0.07185, 0.1138, -0.03783, 0.01659, -0.003679, 0.02118, -0.05078,
      0.05733, -0.007271, -0.03395, 0.0717, -0.07579, -2.109, 0.3956, 0.6604, 0.1066, -0.1591, 0.1229, -0.09065, 0.1009, -0.1548,
      0.1001, -0.3053, 0.533, -0.5206, 0.2661, -0.07319, 0.03169, -0.0008134, -1.705e-12, 0.0008134, -0.03169, 0.07319, -0.2661,
      0.5206, -0.533, 0.3053, -0.1001, 0.1548, -0.1009, 0.09065, -0.1229, 0.1591, -0.1065, -0.6603, -0.3956, 2.109, 0.07577,
      -0.07166, 0.03381, 0.007758, -0.05868, 0.05298, -0.02287, 0.004004]
    speed_m_s: [1.729e-06, 7.406e-06, -3.203e-07, 1.59e-05, -5.954e-06, 9.146e-06, -1.303e-05, 2.33e-05, 3.13e-05, 3.734e-06,
      -4.791e-05, 6.025e-05, -2.029e-05, 4.967e-05, -0.0001186, 0.0009914, -0.0004682, 9.15e-05, -6.994e-06, -2.449e-05, 9.598e-05,
      -0.0001493, 9.037e-05, 7.915e-05, -0.0005004, 0.0001598, -0.0005004, 7.915e-05, 9.037e-05, -0.0001493, 9.598e-05, -2.449e-05,
      -6.994e-06, 9.15e-05, -0.0004682, 0.0009914, -0.0001186, 4.967e-05, -2.029e-05, 6.025e-05, -4.791e-05, 3.734e-06, 3.13e-05,
      2.33e-05, -1.303e-05, 9.146e-06, -5.954e-06, 1.59e-05, -3.203e-07, 7.406e-06, 1.729e-06, 1.236e-05, -2.257e-05, 2.907e-05,
      -2.576e-05, -8.782e-05, 4.431e-05, 0.000123, -0.0001258, -0.0002222, 0.0001224, -2.63e-05, 6.983e-06, -9.014e-05, -4.17e-05,
      0.001969, -0.002568, 0.0003201, -0.0001428, 7.633e-05, -7.826e-05, 0.0001259, -0.0001894, -2.585e-05, 0.002478, -0.0001044,
      0.0001052, -0.0001044, 0.002478, -2.585e-05, -0.0001894, 0.0001259, -7.826e-05, 7.633e-05, -0.0001428, 0.0003201, -0.002568,
      0.001969, -4.17e-05, -9.014e-05, 6.983e-06, -2.63e-05, 0.0001224, -0.0002222, -0.0001258, 0.000123, 4.431e-05, -8.782e-05,
      -2.576e-05, 2.907e-05, -2.257e-05, 1.236e-05, -4.665e-05, 4.029e-05, -9.65e-05, -3.622e-05, 0.0004386, -7.642e-05, -0.001274,
      0.0004547, 7.868e-05, 3.125e-05, -6.005e-05, 6.527e-05, -8.246e-05, 0.001882, -0.001535, 0.0001156, -0.0005505, 0.0001056,
      8.691e-06, 2.035e-05, 1.212e-05, 0.0002378, -0.001558, 0.01109, 0.009124, -0.001425, 0.009124, 0.01109, -0.001558, 0.0002378,
      1.212e-05, 2.035e-05, 8.691e-06, 0.0001056, -0.0005505, 0.0001156, -0.001535, 0.001882, -8.246e-05, 6.527e-05, -6.005e-05,
      3.125e-05, 7.868e-05, 0.0004547, -0.001274, -7.642e-05, 0.0004386, -3.622e-05, -9.65e-05, 4.029e-05, -4.665e-05, 8.927e-05,
      -0.0001417, 0.0001111, 0.0006597, -0.001088, 1.939e-05, 0.0001398, -9.771e-05, -3.636e-05, 3.161e-05, -8.642e-05, 2.549e-05,
      -3.118e-06, 0.004713, -0.001537, 0.002382, -0.0001137, 8.688e-05, -8.372e-05, -7.855e-05, -6.903e-05, -9.613e-05, -7.733e-05,
      -0.001313, -0.001255, -0.0001393, -0.001255, -0.001313, -7.733e-05, -9.613e-05, -6.903e-05, -7.855e-05, -8.372e-05,
      8.688e-05, -0.0001137, 0.002382, -0.001537, 0.004713, -3.118e-06, 2.549e-05, -8.642e-05, 3.161e-05, -3.636e-05, -9.771e-05,
      0.0001398, 1.939e-05, -0.001088, 0.0006597, 0.0001111, -0.0001417, 8.927e-05, -0.0001348, 0.0003405, 1.717e-05, -0.001325,
      -8.924e-06, 2.969e-05, -8.432e-06, 3.754e-06, 2.511e-05, -0.0001006, 0.0002599, -0.0003911, 0.0005361, -0.001462, -0.0001025,
      0.003973, -0.0001834, 0.0001759, -6.485e-05, 0.0006443, 8.834e-05, 0.000151, 0.000177, 0.0001878, 0.0005812, 0.0008246,
      0.0005812, 0.0001878, 0.000177, 0.000151, 8.834e-05, 0.0006443, -6.485e-05, 0.0001759, -0.0001834, 0.003973, -0.0001025,
      -0.001462, 0.0005361, -0.0003911, 0.0002599, -0.0001006, 2.511e-05, 3.754e-06, -8.432e-06, 2.969e-05, -8.924e-06, -0.001325,
      1.717e-05, 0.0003405, -0.0001348, 0.0001693, -0.0001233, -9.657e-05, 5.764e-05, 0.0001042, 2.073e-05, -3.859e-05, -7.385e-05,
      0.0001811, -0.0001443, 0.0001259, -0.000182, 0.0006379, 6.068e-05, -0.001094, 0.005248, -0.0003221, 0.0006826, -2.682e-05,
      -0.000124, -7.613e-05, -0.0007395, -0.001529, -0.001555, -0.001342, -0.00148, -0.001342, -0.001555, -0.001529, -0.0007395,
      -7.613e-05, -0.000124, -2.682e-05, 0.0006826, -0.0003221, 0.005248, -0.001094, 6.068e-05, 0.0006379, -0.000182, 0.0001259,
      -0.0001443, 0.0001811, -7.385e-05, -3.859e-05, 2.073e-05, 0.0001042, 5.764e-05, -9.657e-05, -0.0001233, 0.0001693, -0.000148,
      0.0002258, -0.0001766, 0.0001065, -1.674e-05, -0.0001394, 0.0001229, 2.62e-05, -0.0001296, 4.325e-05, -2.886e-05, 7.479e-05,
      -0.0002015, 0.0002368, -0.00436, 0.004323, -0.002619, -4.493e-05, -0.001088, 0.0001273, -9.228e-05, 0.001105, 7.598e-05,
      0.0001434, 0.0001144, 0.0001504, 0.0001144, 0.0001434, 7.598e-05, 0.001105, -9.228e-05, 0.0001273, -0.001088, -4.493e-05,
      -0.002619, 0.004323, -0.00436, 0.0002368, -0.0002015, 7.479e-05, -2.886e-05, 4.325e-05, -0.0001296, 2.62e-05, 0.0001229,
      -0.0001394, -1.674e-05, 0.0001065, -0.0001766, 0.0002258, -0.000148, 7.6e-05, -0.0001786, 0.0001714, -3.616e-06, -8.968e-05,
      0.0001979, -0.0001814, 8.665e-05, -8.408e-05, 0.0001426, -0.000124, 0.0001461, -0.001522, 0.005061, -0.009904, 0.0001006,
      -0.004785, 0.0003036, 0.000812, -6.272e-05, 0.0001055, -0.0006201, 0.001574, -8.265e-05, -1.085e-05, 1.61e-05, -1.085e-05,
      -8.265e-05, 0.001574, -0.0006201, 0.0001055, -6.272e-05, 0.000812, 0.0003036, -0.004785, 0.0001006, -0.009904, 0.005061,
      -0.001522, 0.0001461, -0.000124, 0.0001426, -8.408e-05, 8.665e-05, -0.0001814, 0.0001979, -8.968e-05, -3.616e-06, 0.0001714,
      -0.0001786, 7.6e-05, 1.29e-05, -8.034e-05, 5.244e-05, -4.419e-05, 5.504e-05, -0.0001676, 0.0001568, -7.828e-05, 2.101e-05,
      4.332e-05, -1.556e-05, 7.347e-05, -0.002426, 0.001236, 0.001921, -0.004823, 0.004325, -0.003937, -2.055e-06, 0.0001939,
      -0.0001296, -1.267e-05, -8.845e-05, -7.207e-05, -3.032e-05, -7.387e-05, -3.032e-05, -7.207e-05, -8.845e-05, -1.267e-05,
      -0.0001296, 0.0001939, -2.055e-06, -0.003937, 0.004325, -0.004823, 0.001921, 0.001236, -0.002426, 7.347e-05, -1.556e-05,
      4.332e-05, 2.101e-05, -7.828e-05, 0.0001568, -0.0001676, 5.504e-05, -4.419e-05, 5.244e-05, -8.034e-05, 1.29e-05, 1.002e-05,
      8.197e-05, 7.057e-05, -0.0001346, 0.0001239, 2.954e-06, 3.146e-06, 3.225e-05, -7.696e-05, 5.267e-05, -0.0001581, 0.0001701,
      -0.002093, 0.0001987, -0.0002799, 0.0001202, 0.001605, -0.01125, -0.003384, -7.35e-05, 0.0005603, 0.0001467, 2.484e-06,
      0.0001005, -1.596e-05, 6.419e-05, -1.596e-05, 0.0001005, 2.484e-06, 0.0001467, 0.0005603, -7.35e-05, -0.003384, -0.01125,
      0.001605, 0.0001202, -0.0002799, 0.0001987, -0.002093, 0.0001701, -0.0001581, 5.267e-05, -7.696e-05, 3.225e-05, 3.146e-06,
      2.954e-06, 0.0001239, -0.0001346, 7.057e-05, 8.197e-05, 1.002e-05, -7.591e-05, -2.982e-05, -0.0001803, 0.000456, -0.0002249,
      0.0001141, -0.0001602, 7.825e-05, -3.342e-05, 2.226e-05, 0.0001016, 6.49e-05, -0.000686, 0.0004662, -0.0001779, 0.000129,
      -0.0008349, 0.003469, 0.007702, -0.005135, -0.0001784, 8.247e-05, 1.933e-05, 6.867e-05, 7.476e-05, 0.0001118, 7.476e-05,
      6.867e-05, 1.933e-05, 8.247e-05, -0.0001784, -0.005135, 0.007702, 0.003469, -0.0008349, 0.000129, -0.0001779, 0.0004662,
      -0.000686, 6.49e-05, 0.0001016, 2.226e-05, -3.342e-05, 7.825e-05, -0.0001602, 0.0001141, -0.0002249, 0.000456, -0.0001803,
      -2.982e-05, -7.592e-05, 0.0001036, 7.859e-05, 7.92e-05, 4.568e-05, -9.036e-05, 0.0001511, -5.054e-05, 6.413e-05, -4.143e-05,
      3.902e-06, -5.771e-05, -5.434e-05, 7.404e-05, -0.001148, 0.0006324, -0.0003642, 0.0001975, -0.0006284, 0.0001303, 0.00508,
      -0.008446, -0.006281, -0.004902, -0.003823, -0.003396, -0.003355, -0.003396, -0.003823, -0.004902, -0.006281, -0.008446,
      0.00508, 0.0001303, -0.0006284, 0.0001975, -0.0003642, 0.0006324, -0.001148, 7.404e-05, -5.434e-05, -5.771e-05, 3.902e-06,
      -4.143e-05, 6.413e-05, -5.054e-05, 0.0001511, -9.036e-05, 4.568e-05, 7.921e-05, 7.859e-05, 0.0001036, -6.043e-05, -0.0001518,
      -5.856e-06, -5.858e-05, 1.852e-05, -3.47e-05, -6.745e-05, 0.0001018, -0.0001734, 0.0002858, -7.92e-05, 1.282e-05, 0.0002537,
      -0.0001796, 0.0001194, -1.189e-05, -4.441e-05, 7.464e-06, -4.158e-05, -5.452e-05, 0.0008594, 0.001812, 0.004283, 0.006759,
      0.00765, 0.008147, 0.00765, 0.006759, 0.004283, 0.001812, 0.0008594, -5.452e-05, -4.158e-05, 7.464e-06, -4.441e-05,
      -1.189e-05, 0.0001194, -0.0001796, 0.0002537, 1.282e-05, -7.92e-05, 0.0002858, -0.0001734, 0.0001018, -6.745e-05, -3.47e-05,
      1.852e-05, -5.858e-05, -5.864e-06, -0.0001518, -6.044e-05, 3.626e-05, 4.987e-05, 0.0001096, -7.797e-05, 5.645e-05, 0.0001164,
      -0.0001581, 0.0001373, -5.9e-05, -2.937e-05, 4.211e-05, 4.791e-06, -0.0001839, 0.0002869, -0.0003692, 0.0001325, -3.132e-06,
      -5.89e-05, 2.048e-05, 4.52e-05, -0.0001659, 0.0002193, -0.0007707, -0.002849, -0.002722, -0.002746, -0.002722, -0.002849,
      -0.0007707, 0.0002193, -0.0001659, 4.52e-05, 2.048e-05, -5.89e-05, -3.132e-06, 0.0001325, -0.0003692, 0.0002869, -0.0001839,
      4.791e-06, 4.211e-05, -2.937e-05, -5.9e-05, 0.0001373, -0.0001581, 0.0001164, 5.645e-05, -7.797e-05, 0.0001096, 4.99e-05,
      3.628e-05, -1.169e-05, -6.492e-05, 2.947e-05, -2.753e-05, -7.631e-05, 2.654e-05, -4.365e-05, 6.22e-05, -0.0001306, 0.0001915,
      -0.000251, 9.174e-05, 4.88e-05, -8.057e-05, 0.0001061, -0.0002655, 2.578e-05, 8.373e-05, -2.617e-05, -8.108e-05, 1.242e-05,
      -0.000138, 8.067e-05, 0.0002385, 0.0003577, 0.0007484, 0.0003577, 0.0002385, 8.067e-05, -0.000138, 1.242e-05, -8.108e-05,
      -2.617e-05, 8.373e-05, 2.578e-05, -0.0002655, 0.0001061, -8.057e-05, 4.88e-05, 9.174e-05, -0.000251, 0.0001915, -0.0001306,
      6.22e-05, -4.365e-05, 2.654e-05, -7.631e-05, -2.753e-05, 2.948e-05, -6.5e-05, -1.172e-05, 2.255e-05, -2.309e-05, 7.24e-05,
      -4.924e-05, 5.405e-05, 3.31e-05, 3.358e-07, -6.195e-05, 0.000155, -0.0003016, 0.0004099, -7.822e-05, 2.559e-05, -1.897e-05,
      5.869e-05, 2.195e-05, 0.0001071, -0.0002042, 0.00017, -8.551e-05, 0.0009065, -0.0001243, 6.557e-05, -0.0001054, -0.0003138,
      9.333e-05, -0.0003138, -0.0001054, 6.557e-05, -0.0001243, 0.0009065, -8.551e-05, 0.00017, -0.0002042, 0.0001071, 2.195e-05,
      5.869e-05, -1.897e-05, 2.559e-05, -7.822e-05, 0.0004099, -0.0003016, 0.000155, -6.195e-05, 3.359e-07, 3.31e-05, 5.405e-05,
      -4.924e-05, 7.238e-05, -2.301e-05, 2.257e-05, 1.018e-06, -3.109e-05, 4.457e-05, -4.756e-05, 1.427e-05, -2.389e-05, 4.828e-05,
      -8.489e-05, 8.716e-05, -0.0001041, 0.0001217, -0.0001534, 0.000151, -0.0001316, 7.616e-05, -5.047e-05, -1.017e-05, 4.18e-05,
      -7.545e-05, 5.495e-05, -1.421e-05, -4.745e-05, 6.844e-05, -9.088e-05, 0.0001339, -0.0001212, 0.0001339, -9.088e-05,
      6.844e-05, -4.745e-05, -1.421e-05, 5.495e-05, -7.545e-05, 4.18e-05, -1.017e-05, -5.047e-05, 7.616e-05, -0.0001316, 0.000151,
      -0.0001534, 0.0001217, -0.0001041, 8.716e-05, -8.489e-05, 4.828e-05, -2.39e-05, 1.431e-05, -4.767e-05, 4.474e-05, -3.123e-05,
      1.033e-06]
