# Calibration table of the turning-radius lookup: robot tethered, substrate paper, 160 Hz square. Written by `calibrate` (docs/calibration.md).
format: footpad_robot/calibration_table/1
robot: tethered
substrate: paper
frequency_hz: 160.0
waveform: square
min_speed_m_s: 0.0006
provenance:
  command: calibrate --robot tethered --substrate paper --freq 160 --seconds 6 --jobs 1 --out config/calibration/tethered_paper_160.yaml
  vpp: [100.0, 125.0, 150.0, 175.0, 200.0, 225.0, 250.0, 275.0, 300.0, 325.0, 350.0, 375.0, 400.0, 425.0, 450.0, 475.0, 500.0]
  bias_v: [-250.0, -240.0, -230.0, -220.0, -210.0, -200.0, -190.0, -180.0, -170.0, -160.0, -150.0, -140.0, -130.0, -120.0,
    -110.0, -100.0, -90.0, -80.0, -70.0, -60.0, -50.0, -40.0, -30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0,
    70.0, 80.0, 90.0, 100.0, 110.0, 120.0, 130.0, 140.0, 150.0, 160.0, 170.0, 180.0, 190.0, 200.0, 210.0, 220.0, 230.0, 240.0,
    250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 1
  run_time_s: 23.2
  fit: grid resolution (robot_control.lookup_fit.grid_fit_options)
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 7.76189e-05, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -240.0, speed_m_s: 0.000108444, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -230.0, speed_m_s: 0.000166233, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -220.0, speed_m_s: 0.000279932, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -210.0, speed_m_s: 0.000468383, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.000668509, curvature_1_m: 92.8503, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -190.0, speed_m_s: 0.000771891, curvature_1_m: 88.0967, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -180.0, speed_m_s: 0.00157251, curvature_1_m: 45.5053, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -170.0, speed_m_s: 0.0027463, curvature_1_m: 22.5079, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -160.0, speed_m_s: 0.0042504, curvature_1_m: 14.7875, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.00583906, curvature_1_m: 18.5848, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -140.0, speed_m_s: 0.00704047, curvature_1_m: 30.8387, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -130.0, speed_m_s: 0.0111123, curvature_1_m: 39.7915, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -120.0, speed_m_s: 0.0156335, curvature_1_m: 43.5615, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -110.0, speed_m_s: 0.0186016, curvature_1_m: 51.7995, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0209695, curvature_1_m: 59.3011, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -90.0, speed_m_s: 0.0219851, curvature_1_m: 61.2977, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -80.0, speed_m_s: 0.0183163, curvature_1_m: 49.5839, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -70.0, speed_m_s: 0.0167431, curvature_1_m: 44.1503, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -60.0, speed_m_s: 0.0155194, curvature_1_m: 35.9807, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.0147682, curvature_1_m: 36.9234, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -40.0, speed_m_s: 0.0133989, curvature_1_m: 36.6175, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -30.0, speed_m_s: 0.011905, curvature_1_m: 25.5024, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -20.0, speed_m_s: 0.0143919, curvature_1_m: 8.97945, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -10.0, speed_m_s: 0.0136477, curvature_1_m: 5.63025, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.0131737, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 10.0, speed_m_s: 0.0136477, curvature_1_m: -5.63025, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 20.0, speed_m_s: 0.0143919, curvature_1_m: -8.97945, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 30.0, speed_m_s: 0.011905, curvature_1_m: -25.5024, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 40.0, speed_m_s: 0.0133989, curvature_1_m: -36.6175, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.0147682, curvature_1_m: -36.9234, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 60.0, speed_m_s: 0.0155194, curvature_1_m: -35.9807, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 70.0, speed_m_s: 0.0167431, curvature_1_m: -44.1503, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 80.0, speed_m_s: 0.0183163, curvature_1_m: -49.5839, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 90.0, speed_m_s: 0.0219851, curvature_1_m: -61.2977, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0209695, curvature_1_m: -59.3011, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 110.0, speed_m_s: 0.0186016, curvature_1_m: -51.7995, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 120.0, speed_m_s: 0.0156335, curvature_1_m: -43.5615, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 130.0, speed_m_s: 0.0111123, curvature_1_m: -39.7915, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 140.0, speed_m_s: 0.00704047, curvature_1_m: -30.8387, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.00583906, curvature_1_m: -18.5848, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 160.0, speed_m_s: 0.0042504, curvature_1_m: -14.7875, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 170.0, speed_m_s: 0.0027463, curvature_1_m: -22.5079, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 180.0, speed_m_s: 0.00157251, curvature_1_m: -45.5053, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 190.0, speed_m_s: 0.000771891, curvature_1_m: -88.0967, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.000668509, curvature_1_m: -92.8503, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 210.0, speed_m_s: 0.000468383, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 220.0, speed_m_s: 0.000279932, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 230.0, speed_m_s: 0.000166233, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 240.0, speed_m_s: 0.000108444, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 7.76189e-05, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.000448255, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -240.0, speed_m_s: 0.00073844, curvature_1_m: 94.3476, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -230.0, speed_m_s: 0.00100849, curvature_1_m: 93.8946, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -220.0, speed_m_s: 0.00106762, curvature_1_m: 92.1848, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -210.0, speed_m_s: 0.00142069, curvature_1_m: 72.2285, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00224147, curvature_1_m: 42.8464, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -190.0, speed_m_s: 0.00344048, curvature_1_m: 27.286, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -180.0, speed_m_s: 0.00496719, curvature_1_m: 23.0942, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -170.0, speed_m_s: 0.00670619, curvature_1_m: 26.8662, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -160.0, speed_m_s: 0.00759768, curvature_1_m: 39.455, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0105059, curvature_1_m: 49.1853, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -140.0, speed_m_s: 0.0151683, curvature_1_m: 52.7491, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -130.0, speed_m_s: 0.0188362, curvature_1_m: 55.5538, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -120.0, speed_m_s: 0.0222871, curvature_1_m: 61.2026, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -110.0, speed_m_s: 0.02547, curvature_1_m: 66.7871, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0273872, curvature_1_m: 68.1369, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -90.0, speed_m_s: 0.0276992, curvature_1_m: 67.2326, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -80.0, speed_m_s: 0.0193601, curvature_1_m: 42.8889, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -70.0, speed_m_s: 0.0174404, curvature_1_m: 35.3824, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -60.0, speed_m_s: 0.0178142, curvature_1_m: 34.8238, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0172863, curvature_1_m: 34.2959, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -40.0, speed_m_s: 0.0161105, curvature_1_m: 33.0971, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -30.0, speed_m_s: 0.0148298, curvature_1_m: 30.6443, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -20.0, speed_m_s: 0.0132306, curvature_1_m: 24.8925, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -10.0, speed_m_s: 0.0123175, curvature_1_m: 14.9289, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.0121472, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 10.0, speed_m_s: 0.0123175, curvature_1_m: -14.9289, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 20.0, speed_m_s: 0.0132306, curvature_1_m: -24.8925, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 30.0, speed_m_s: 0.0148298, curvature_1_m: -30.6443, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 40.0, speed_m_s: 0.0161105, curvature_1_m: -33.0971, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0172863, curvature_1_m: -34.2959, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 60.0, speed_m_s: 0.0178142, curvature_1_m: -34.8238, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 70.0, speed_m_s: 0.0174404, curvature_1_m: -35.3824, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 80.0, speed_m_s: 0.0193601, curvature_1_m: -42.8889, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 90.0, speed_m_s: 0.0276992, curvature_1_m: -67.2326, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0273872, curvature_1_m: -68.1369, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 110.0, speed_m_s: 0.02547, curvature_1_m: -66.7871, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 120.0, speed_m_s: 0.0222871, curvature_1_m: -61.2026, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 130.0, speed_m_s: 0.0188362, curvature_1_m: -55.5538, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 140.0, speed_m_s: 0.0151683, curvature_1_m: -52.7491, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0105059, curvature_1_m: -49.1853, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 160.0, speed_m_s: 0.00759768, curvature_1_m: -39.455, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 170.0, speed_m_s: 0.00670619, curvature_1_m: -26.8662, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 180.0, speed_m_s: 0.00496719, curvature_1_m: -23.0942, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 190.0, speed_m_s: 0.00344048, curvature_1_m: -27.286, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00224147, curvature_1_m: -42.8464, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 210.0, speed_m_s: 0.00142069, curvature_1_m: -72.2285, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 220.0, speed_m_s: 0.00106762, curvature_1_m: -92.1848, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 230.0, speed_m_s: 0.00100849, curvature_1_m: -93.8946, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 240.0, speed_m_s: 0.00073844, curvature_1_m: -94.3476, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.000448255, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00148611, curvature_1_m: 93.6511, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -240.0, speed_m_s: 0.00136614, curvature_1_m: 90.5486, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -230.0, speed_m_s: 0.00187159, curvature_1_m: 70.7393, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -220.0, speed_m_s: 0.00261754, curvature_1_m: 50.2061, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -210.0, speed_m_s: 0.00376994, curvature_1_m: 37.4577, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.00525816, curvature_1_m: 34.7602, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -190.0, speed_m_s: 0.00697655, curvature_1_m: 37.9687, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -180.0, speed_m_s: 0.00856356, curvature_1_m: 45.3684, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -170.0, speed_m_s: 0.00920416, curvature_1_m: 59.8026, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -160.0, speed_m_s: 0.0133345, curvature_1_m: 64.5438, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0174682, curvature_1_m: 65.3629, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -140.0, speed_m_s: 0.0214859, curvature_1_m: 64.5877, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -130.0, speed_m_s: 0.0253967, curvature_1_m: 65.9608, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -120.0, speed_m_s: 0.0292133, curvature_1_m: 70.8686, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -110.0, speed_m_s: 0.0323351, curvature_1_m: 72.741, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0336489, curvature_1_m: 72.2041, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -90.0, speed_m_s: 0.0254114, curvature_1_m: 43.895, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -80.0, speed_m_s: 0.0227584, curvature_1_m: 40.4831, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -70.0, speed_m_s: 0.019819, curvature_1_m: 33.0077, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -60.0, speed_m_s: 0.0205178, curvature_1_m: 31.4751, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.020317, curvature_1_m: 29.9573, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -40.0, speed_m_s: 0.0194331, curvature_1_m: 27.5605, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -30.0, speed_m_s: 0.0183691, curvature_1_m: 24.9039, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -20.0, speed_m_s: 0.0175816, curvature_1_m: 19.5747, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -10.0, speed_m_s: 0.0173035, curvature_1_m: 10.8111, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0172891, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 10.0, speed_m_s: 0.0173035, curvature_1_m: -10.8111, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 20.0, speed_m_s: 0.0175816, curvature_1_m: -19.5747, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 30.0, speed_m_s: 0.0183691, curvature_1_m: -24.9039, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 40.0, speed_m_s: 0.0194331, curvature_1_m: -27.5605, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.020317, curvature_1_m: -29.9573, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 60.0, speed_m_s: 0.0205178, curvature_1_m: -31.4751, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 70.0, speed_m_s: 0.019819, curvature_1_m: -33.0077, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 80.0, speed_m_s: 0.0227584, curvature_1_m: -40.4831, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 90.0, speed_m_s: 0.0254114, curvature_1_m: -43.895, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0336489, curvature_1_m: -72.2041, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 110.0, speed_m_s: 0.0323351, curvature_1_m: -72.741, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 120.0, speed_m_s: 0.0292133, curvature_1_m: -70.8686, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 130.0, speed_m_s: 0.0253967, curvature_1_m: -65.9608, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 140.0, speed_m_s: 0.0214859, curvature_1_m: -64.5877, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0174682, curvature_1_m: -65.3629, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 160.0, speed_m_s: 0.0133345, curvature_1_m: -64.5438, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 170.0, speed_m_s: 0.00920416, curvature_1_m: -59.8026, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 180.0, speed_m_s: 0.00856356, curvature_1_m: -45.3684, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 190.0, speed_m_s: 0.00697655, curvature_1_m: -37.9687, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.00525816, curvature_1_m: -34.7602, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 210.0, speed_m_s: 0.00376994, curvature_1_m: -37.4577, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 220.0, speed_m_s: 0.00261754, curvature_1_m: -50.2061, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 230.0, speed_m_s: 0.00187159, curvature_1_m: -70.7393, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 240.0, speed_m_s: 0.00136614, curvature_1_m: -90.5486, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00148611, curvature_1_m: -93.6511, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.0021365, curvature_1_m: 71.2319, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -240.0, speed_m_s: 0.00282831, curvature_1_m: 61.5187, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -230.0, speed_m_s: 0.00388481, curvature_1_m: 50.7311, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -220.0, speed_m_s: 0.00530274, curvature_1_m: 48.3739, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -210.0, speed_m_s: 0.00694131, curvature_1_m: 50.8652, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.00864683, curvature_1_m: 54.901, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -190.0, speed_m_s: 0.00998777, curvature_1_m: 64.4124, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -180.0, speed_m_s: 0.0109637, curvature_1_m: 78.104, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -170.0, speed_m_s: 0.0149176, curvature_1_m: 78.4096, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -160.0, speed_m_s: 0.0193124, curvature_1_m: 75.1111, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0234651, curvature_1_m: 72.5524, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -140.0, speed_m_s: 0.0276239, curvature_1_m: 71.4281, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -130.0, speed_m_s: 0.031928, curvature_1_m: 71.9102, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -120.0, speed_m_s: 0.0361823, curvature_1_m: 75.2675, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -110.0, speed_m_s: 0.038946, curvature_1_m: 75.662, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0398718, curvature_1_m: 74.1195, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -90.0, speed_m_s: 0.0304332, curvature_1_m: 41.9848, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -80.0, speed_m_s: 0.0269215, curvature_1_m: 36.7517, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -70.0, speed_m_s: 0.0224149, curvature_1_m: 29.3767, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -60.0, speed_m_s: 0.0236078, curvature_1_m: 27.2652, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.023883, curvature_1_m: 25.1356, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -40.0, speed_m_s: 0.0236346, curvature_1_m: 22.5096, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -30.0, speed_m_s: 0.0231533, curvature_1_m: 18.7398, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -20.0, speed_m_s: 0.0228261, curvature_1_m: 13.85, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -10.0, speed_m_s: 0.022671, curvature_1_m: 7.07602, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0225513, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 10.0, speed_m_s: 0.022671, curvature_1_m: -7.07602, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 20.0, speed_m_s: 0.0228261, curvature_1_m: -13.85, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 30.0, speed_m_s: 0.0231533, curvature_1_m: -18.7398, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 40.0, speed_m_s: 0.0236346, curvature_1_m: -22.5096, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.023883, curvature_1_m: -25.1356, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 60.0, speed_m_s: 0.0236078, curvature_1_m: -27.2652, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 70.0, speed_m_s: 0.0224149, curvature_1_m: -29.3767, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 80.0, speed_m_s: 0.0269215, curvature_1_m: -36.7517, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 90.0, speed_m_s: 0.0304332, curvature_1_m: -41.9848, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0398718, curvature_1_m: -74.1195, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 110.0, speed_m_s: 0.038946, curvature_1_m: -75.662, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 120.0, speed_m_s: 0.0361823, curvature_1_m: -75.2675, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 130.0, speed_m_s: 0.031928, curvature_1_m: -71.9102, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 140.0, speed_m_s: 0.0276239, curvature_1_m: -71.4281, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0234651, curvature_1_m: -72.5524, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 160.0, speed_m_s: 0.0193124, curvature_1_m: -75.1111, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 170.0, speed_m_s: 0.0149176, curvature_1_m: -78.4096, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 180.0, speed_m_s: 0.0109637, curvature_1_m: -78.104, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 190.0, speed_m_s: 0.00998777, curvature_1_m: -64.4124, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.00864683, curvature_1_m: -54.901, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 210.0, speed_m_s: 0.00694131, curvature_1_m: -50.8652, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 220.0, speed_m_s: 0.00530274, curvature_1_m: -48.3739, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 230.0, speed_m_s: 0.00388481, curvature_1_m: -50.7311, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 240.0, speed_m_s: 0.00282831, curvature_1_m: -61.5187, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.0021365, curvature_1_m: -71.2319, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.00389376, curvature_1_m: 61.3495, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -240.0, speed_m_s: 0.0052252, curvature_1_m: 59.6503, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -230.0, speed_m_s: 0.00680174, curvature_1_m: 64.6305, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -220.0, speed_m_s: 0.00847784, curvature_1_m: 67.5358, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -210.0, speed_m_s: 0.0103438, curvature_1_m: 70.5906, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0119107, curvature_1_m: 79.9917, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -190.0, speed_m_s: 0.0130819, curvature_1_m: 89.7439, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -180.0, speed_m_s: 0.0159094, curvature_1_m: 89.8202, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -170.0, speed_m_s: 0.0206544, curvature_1_m: 83.6343, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -160.0, speed_m_s: 0.0248905, curvature_1_m: 79.835, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0291412, curvature_1_m: 77.6922, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -140.0, speed_m_s: 0.0336111, curvature_1_m: 75.043, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -130.0, speed_m_s: 0.0383527, curvature_1_m: 75.2655, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -120.0, speed_m_s: 0.0428259, curvature_1_m: 77.503, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -110.0, speed_m_s: 0.0453515, curvature_1_m: 77.0388, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.046071, curvature_1_m: 74.8584, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -90.0, speed_m_s: 0.0378147, curvature_1_m: 40.445, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -80.0, speed_m_s: 0.0316703, curvature_1_m: 33.169, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -70.0, speed_m_s: 0.0322408, curvature_1_m: 32.745, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -60.0, speed_m_s: 0.027007, curvature_1_m: 22.9392, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.027979, curvature_1_m: 20.571, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -40.0, speed_m_s: 0.0284094, curvature_1_m: 17.7244, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -30.0, speed_m_s: 0.0286208, curvature_1_m: 14.0863, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -20.0, speed_m_s: 0.0294794, curvature_1_m: 9.20504, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -10.0, speed_m_s: 0.028515, curvature_1_m: 4.79876, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0284224, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 10.0, speed_m_s: 0.028515, curvature_1_m: -4.79876, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 20.0, speed_m_s: 0.0294794, curvature_1_m: -9.20504, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 30.0, speed_m_s: 0.0286208, curvature_1_m: -14.0863, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 40.0, speed_m_s: 0.0284094, curvature_1_m: -17.7244, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.027979, curvature_1_m: -20.571, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 60.0, speed_m_s: 0.027007, curvature_1_m: -22.9392, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 70.0, speed_m_s: 0.0322408, curvature_1_m: -32.745, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 80.0, speed_m_s: 0.0316703, curvature_1_m: -33.169, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 90.0, speed_m_s: 0.0378147, curvature_1_m: -40.445, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.046071, curvature_1_m: -74.8584, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 110.0, speed_m_s: 0.0453515, curvature_1_m: -77.0388, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 120.0, speed_m_s: 0.0428259, curvature_1_m: -77.503, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 130.0, speed_m_s: 0.0383527, curvature_1_m: -75.2655, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 140.0, speed_m_s: 0.0336111, curvature_1_m: -75.043, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0291412, curvature_1_m: -77.6922, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 160.0, speed_m_s: 0.0248905, curvature_1_m: -79.835, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 170.0, speed_m_s: 0.0206544, curvature_1_m: -83.6343, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 180.0, speed_m_s: 0.0159094, curvature_1_m: -89.8202, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 190.0, speed_m_s: 0.0130819, curvature_1_m: -89.7439, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0119107, curvature_1_m: -79.9917, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 210.0, speed_m_s: 0.0103438, curvature_1_m: -70.5906, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 220.0, speed_m_s: 0.00847784, curvature_1_m: -67.5358, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 230.0, speed_m_s: 0.00680174, curvature_1_m: -64.6305, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 240.0, speed_m_s: 0.0052252, curvature_1_m: -59.6503, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.00389376, curvature_1_m: -61.3495, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.00660907, curvature_1_m: 75.244, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -240.0, speed_m_s: 0.00829355, curvature_1_m: 78.5262, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -230.0, speed_m_s: 0.0102242, curvature_1_m: 81.6158, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -220.0, speed_m_s: 0.0124129, curvature_1_m: 83.9052, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -210.0, speed_m_s: 0.0143791, curvature_1_m: 88.6549, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0154825, curvature_1_m: 95.5985, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -190.0, speed_m_s: 0.0167361, curvature_1_m: 98.9022, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -180.0, speed_m_s: 0.0215324, curvature_1_m: 91.4174, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -170.0, speed_m_s: 0.0258638, curvature_1_m: 86.563, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -160.0, speed_m_s: 0.0301182, curvature_1_m: 83.7573, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.034601, curvature_1_m: 80.4367, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -140.0, speed_m_s: 0.0394337, curvature_1_m: 76.7181, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -130.0, speed_m_s: 0.044462, curvature_1_m: 77.0859, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -120.0, speed_m_s: 0.0491142, curvature_1_m: 78.5311, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -110.0, speed_m_s: 0.0515726, curvature_1_m: 77.4972, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0522479, curvature_1_m: 74.8287, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -90.0, speed_m_s: 0.0469001, curvature_1_m: 39.4525, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -80.0, speed_m_s: 0.0380985, curvature_1_m: 29.5902, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -70.0, speed_m_s: 0.0394801, curvature_1_m: 28.899, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -60.0, speed_m_s: 0.0307233, curvature_1_m: 19.0705, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0324897, curvature_1_m: 16.5138, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -40.0, speed_m_s: 0.0336776, curvature_1_m: 13.4975, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -30.0, speed_m_s: 0.0346353, curvature_1_m: 9.82145, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -20.0, speed_m_s: 0.0347172, curvature_1_m: 6.76335, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -10.0, speed_m_s: 0.0346291, curvature_1_m: 3.49777, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0345766, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 10.0, speed_m_s: 0.0346291, curvature_1_m: -3.49777, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 20.0, speed_m_s: 0.0347172, curvature_1_m: -6.76335, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 30.0, speed_m_s: 0.0346353, curvature_1_m: -9.82145, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 40.0, speed_m_s: 0.0336776, curvature_1_m: -13.4975, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0324897, curvature_1_m: -16.5138, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 60.0, speed_m_s: 0.0307233, curvature_1_m: -19.0705, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 70.0, speed_m_s: 0.0394801, curvature_1_m: -28.899, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 80.0, speed_m_s: 0.0380985, curvature_1_m: -29.5902, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 90.0, speed_m_s: 0.0469001, curvature_1_m: -39.4525, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0522479, curvature_1_m: -74.8287, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 110.0, speed_m_s: 0.0515726, curvature_1_m: -77.4972, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 120.0, speed_m_s: 0.0491142, curvature_1_m: -78.5311, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 130.0, speed_m_s: 0.044462, curvature_1_m: -77.0859, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 140.0, speed_m_s: 0.0394337, curvature_1_m: -76.7181, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.034601, curvature_1_m: -80.4367, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 160.0, speed_m_s: 0.0301182, curvature_1_m: -83.7573, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 170.0, speed_m_s: 0.0258638, curvature_1_m: -86.563, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 180.0, speed_m_s: 0.0215324, curvature_1_m: -91.4174, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 190.0, speed_m_s: 0.0167361, curvature_1_m: -98.9022, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0154825, curvature_1_m: -95.5985, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 210.0, speed_m_s: 0.0143791, curvature_1_m: -88.6549, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 220.0, speed_m_s: 0.0124129, curvature_1_m: -83.9052, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 230.0, speed_m_s: 0.0102242, curvature_1_m: -81.6158, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 240.0, speed_m_s: 0.00829355, curvature_1_m: -78.5262, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.00660907, curvature_1_m: -75.244, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0101796, curvature_1_m: 90.1344, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -240.0, speed_m_s: 0.0123691, curvature_1_m: 91.5409, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -230.0, speed_m_s: 0.0148624, curvature_1_m: 92.7252, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -220.0, speed_m_s: 0.0171153, curvature_1_m: 92.4404, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -210.0, speed_m_s: 0.0180878, curvature_1_m: 98.3075, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0190997, curvature_1_m: 101.232, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -190.0, speed_m_s: 0.0217075, curvature_1_m: 99.1641, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -180.0, speed_m_s: 0.0264338, curvature_1_m: 92.9216, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -170.0, speed_m_s: 0.0306941, curvature_1_m: 89.4599, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -160.0, speed_m_s: 0.0351881, curvature_1_m: 85.6115, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0398547, curvature_1_m: 81.683, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -140.0, speed_m_s: 0.0448245, curvature_1_m: 77.633, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -130.0, speed_m_s: 0.0501902, curvature_1_m: 77.8206, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -120.0, speed_m_s: 0.0550725, curvature_1_m: 78.7455, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -110.0, speed_m_s: 0.0576021, curvature_1_m: 77.31, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0583684, curvature_1_m: 74.2948, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -90.0, speed_m_s: 0.0575454, curvature_1_m: 39.3909, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -80.0, speed_m_s: 0.0462297, curvature_1_m: 27.04, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -70.0, speed_m_s: 0.0480691, curvature_1_m: 25.7844, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -60.0, speed_m_s: 0.0498234, curvature_1_m: 23.5271, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0406042, curvature_1_m: 12.0157, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -40.0, speed_m_s: 0.0431386, curvature_1_m: 9.30401, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -30.0, speed_m_s: 0.0444758, curvature_1_m: 6.94442, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -20.0, speed_m_s: 0.0448335, curvature_1_m: 4.84458, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -10.0, speed_m_s: 0.0449411, curvature_1_m: 2.4894, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0449246, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 10.0, speed_m_s: 0.0449411, curvature_1_m: -2.4894, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 20.0, speed_m_s: 0.0448335, curvature_1_m: -4.84458, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 30.0, speed_m_s: 0.0444758, curvature_1_m: -6.94442, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 40.0, speed_m_s: 0.0431386, curvature_1_m: -9.30401, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0406042, curvature_1_m: -12.0157, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 60.0, speed_m_s: 0.0498234, curvature_1_m: -23.5271, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 70.0, speed_m_s: 0.0480691, curvature_1_m: -25.7844, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 80.0, speed_m_s: 0.0462297, curvature_1_m: -27.04, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 90.0, speed_m_s: 0.0575454, curvature_1_m: -39.3909, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0583684, curvature_1_m: -74.2948, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 110.0, speed_m_s: 0.0576021, curvature_1_m: -77.31, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 120.0, speed_m_s: 0.0550725, curvature_1_m: -78.7455, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 130.0, speed_m_s: 0.0501902, curvature_1_m: -77.8206, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 140.0, speed_m_s: 0.0448245, curvature_1_m: -77.633, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0398547, curvature_1_m: -81.683, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 160.0, speed_m_s: 0.0351881, curvature_1_m: -85.6115, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 170.0, speed_m_s: 0.0306941, curvature_1_m: -89.4599, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 180.0, speed_m_s: 0.0264338, curvature_1_m: -92.9216, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 190.0, speed_m_s: 0.0217075, curvature_1_m: -99.1641, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0190997, curvature_1_m: -101.232, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 210.0, speed_m_s: 0.0180878, curvature_1_m: -98.3075, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 220.0, speed_m_s: 0.0171153, curvature_1_m: -92.4404, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 230.0, speed_m_s: 0.0148624, curvature_1_m: -92.7252, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 240.0, speed_m_s: 0.0123691, curvature_1_m: -91.5409, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0101796, curvature_1_m: -90.1344, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0151436, curvature_1_m: 98.0635, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -240.0, speed_m_s: 0.0173724, curvature_1_m: 97.6174, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -230.0, speed_m_s: 0.0195928, curvature_1_m: 96.8463, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -220.0, speed_m_s: 0.0208105, curvature_1_m: 99.8463, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -210.0, speed_m_s: 0.0217349, curvature_1_m: 102.225, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0224987, curvature_1_m: 104.026, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -190.0, speed_m_s: 0.0265281, curvature_1_m: 99.1643, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -180.0, speed_m_s: 0.0309734, curvature_1_m: 94.5742, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -170.0, speed_m_s: 0.0353577, curvature_1_m: 90.7462, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -160.0, speed_m_s: 0.0398169, curvature_1_m: 86.8226, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0448727, curvature_1_m: 82.0274, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -140.0, speed_m_s: 0.0499164, curvature_1_m: 77.812, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -130.0, speed_m_s: 0.0555338, curvature_1_m: 77.7338, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -120.0, speed_m_s: 0.0606942, curvature_1_m: 78.414, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -110.0, speed_m_s: 0.0634232, curvature_1_m: 76.6399, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0644297, curvature_1_m: 73.2984, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -90.0, speed_m_s: 0.0644668, curvature_1_m: 68.5704, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -80.0, speed_m_s: 0.0744817, curvature_1_m: 37.1836, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -70.0, speed_m_s: 0.0579904, curvature_1_m: 23.3074, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -60.0, speed_m_s: 0.0604959, curvature_1_m: 20.9129, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0630294, curvature_1_m: 17.768, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -40.0, speed_m_s: 0.0535413, curvature_1_m: 6.62229, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -30.0, speed_m_s: 0.054034, curvature_1_m: 5.15619, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -20.0, speed_m_s: 0.0546939, curvature_1_m: 3.58345, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -10.0, speed_m_s: 0.054931, curvature_1_m: 1.83407, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0549111, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 10.0, speed_m_s: 0.054931, curvature_1_m: -1.83407, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 20.0, speed_m_s: 0.0546939, curvature_1_m: -3.58345, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 30.0, speed_m_s: 0.054034, curvature_1_m: -5.15619, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 40.0, speed_m_s: 0.0535413, curvature_1_m: -6.62229, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0630294, curvature_1_m: -17.768, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 60.0, speed_m_s: 0.0604959, curvature_1_m: -20.9129, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 70.0, speed_m_s: 0.0579904, curvature_1_m: -23.3074, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 80.0, speed_m_s: 0.0744817, curvature_1_m: -37.1836, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 90.0, speed_m_s: 0.0644668, curvature_1_m: -68.5704, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0644297, curvature_1_m: -73.2984, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 110.0, speed_m_s: 0.0634232, curvature_1_m: -76.6399, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 120.0, speed_m_s: 0.0606942, curvature_1_m: -78.414, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 130.0, speed_m_s: 0.0555338, curvature_1_m: -77.7338, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 140.0, speed_m_s: 0.0499164, curvature_1_m: -77.812, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0448727, curvature_1_m: -82.0274, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 160.0, speed_m_s: 0.0398169, curvature_1_m: -86.8226, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 170.0, speed_m_s: 0.0353577, curvature_1_m: -90.7462, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 180.0, speed_m_s: 0.0309734, curvature_1_m: -94.5742, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 190.0, speed_m_s: 0.0265281, curvature_1_m: -99.1643, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0224987, curvature_1_m: -104.026, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 210.0, speed_m_s: 0.0217349, curvature_1_m: -102.225, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 220.0, speed_m_s: 0.0208105, curvature_1_m: -99.8463, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 230.0, speed_m_s: 0.0195928, curvature_1_m: -96.8463, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 240.0, speed_m_s: 0.0173724, curvature_1_m: -97.6174, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0151436, curvature_1_m: -98.0635, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0201527, curvature_1_m: 100.605, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -240.0, speed_m_s: 0.0221451, curvature_1_m: 99.6678, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -230.0, speed_m_s: 0.023814, curvature_1_m: 99.3941, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -220.0, speed_m_s: 0.0243987, curvature_1_m: 102.916, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -210.0, speed_m_s: 0.0250631, curvature_1_m: 104.487, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.025746, curvature_1_m: 105.614, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -190.0, speed_m_s: 0.0308385, curvature_1_m: 99.4641, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -180.0, speed_m_s: 0.0351067, curvature_1_m: 96.0177, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -170.0, speed_m_s: 0.039723, curvature_1_m: 91.2549, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -160.0, speed_m_s: 0.0442291, curvature_1_m: 87.148, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0494746, curvature_1_m: 82.0162, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -140.0, speed_m_s: 0.0546878, curvature_1_m: 77.4751, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -130.0, speed_m_s: 0.0604876, curvature_1_m: 77.0019, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -120.0, speed_m_s: 0.0659231, curvature_1_m: 77.6242, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -110.0, speed_m_s: 0.0689924, curvature_1_m: 75.6413, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0703562, curvature_1_m: 72.0666, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -90.0, speed_m_s: 0.0708207, curvature_1_m: 66.9804, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -80.0, speed_m_s: 0.0799301, curvature_1_m: 37.5101, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -70.0, speed_m_s: 0.0824665, curvature_1_m: 28.9562, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -60.0, speed_m_s: 0.0824876, curvature_1_m: 15.9355, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0839483, curvature_1_m: 13.2733, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -40.0, speed_m_s: 0.0781738, curvature_1_m: 12.556, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -30.0, speed_m_s: 0.0803866, curvature_1_m: 9.18433, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -20.0, speed_m_s: 0.0816958, curvature_1_m: 6.02421, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -10.0, speed_m_s: 0.0626462, curvature_1_m: 1.40151, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0625518, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 10.0, speed_m_s: 0.0626462, curvature_1_m: -1.40151, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 20.0, speed_m_s: 0.0816958, curvature_1_m: -6.02421, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 30.0, speed_m_s: 0.0803866, curvature_1_m: -9.18433, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 40.0, speed_m_s: 0.0781738, curvature_1_m: -12.556, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0839483, curvature_1_m: -13.2733, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 60.0, speed_m_s: 0.0824876, curvature_1_m: -15.9355, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 70.0, speed_m_s: 0.0824665, curvature_1_m: -28.9562, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 80.0, speed_m_s: 0.0799301, curvature_1_m: -37.5101, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 90.0, speed_m_s: 0.0708207, curvature_1_m: -66.9804, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0703562, curvature_1_m: -72.0666, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 110.0, speed_m_s: 0.0689924, curvature_1_m: -75.6413, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 120.0, speed_m_s: 0.0659231, curvature_1_m: -77.6242, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 130.0, speed_m_s: 0.0604876, curvature_1_m: -77.0019, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 140.0, speed_m_s: 0.0546878, curvature_1_m: -77.4751, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0494746, curvature_1_m: -82.0162, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 160.0, speed_m_s: 0.0442291, curvature_1_m: -87.148, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 170.0, speed_m_s: 0.039723, curvature_1_m: -91.2549, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 180.0, speed_m_s: 0.0351067, curvature_1_m: -96.0177, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 190.0, speed_m_s: 0.0308385, curvature_1_m: -99.4641, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.025746, curvature_1_m: -105.614, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 210.0, speed_m_s: 0.0250631, curvature_1_m: -104.487, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 220.0, speed_m_s: 0.0243987, curvature_1_m: -102.916, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 230.0, speed_m_s: 0.023814, curvature_1_m: -99.3941, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 240.0, speed_m_s: 0.0221451, curvature_1_m: -99.6678, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0201527, curvature_1_m: -100.605, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0248117, curvature_1_m: 101.657, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -240.0, speed_m_s: 0.0264458, curvature_1_m: 100.549, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -230.0, speed_m_s: 0.0271563, curvature_1_m: 102.893, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -220.0, speed_m_s: 0.0277479, curvature_1_m: 104.64, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -210.0, speed_m_s: 0.0281764, curvature_1_m: 106.127, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0294922, curvature_1_m: 105.791, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -190.0, speed_m_s: 0.0345647, curvature_1_m: 100.795, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -180.0, speed_m_s: 0.039094, curvature_1_m: 96.2083, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -170.0, speed_m_s: 0.0436358, curvature_1_m: 91.6038, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -160.0, speed_m_s: 0.0483836, curvature_1_m: 86.914, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0537701, curvature_1_m: 81.5629, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -140.0, speed_m_s: 0.0590911, curvature_1_m: 76.7951, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -130.0, speed_m_s: 0.0650675, curvature_1_m: 75.7198, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -120.0, speed_m_s: 0.0707068, curvature_1_m: 76.3693, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -110.0, speed_m_s: 0.0742944, curvature_1_m: 74.2033, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0761628, curvature_1_m: 70.4498, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -90.0, speed_m_s: 0.077171, curvature_1_m: 65.1345, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -80.0, speed_m_s: 0.0778339, curvature_1_m: 58.6527, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -70.0, speed_m_s: 0.0875643, curvature_1_m: 29.9237, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -60.0, speed_m_s: 0.0903998, curvature_1_m: 21.229, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0922558, curvature_1_m: 17.3286, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -40.0, speed_m_s: 0.0936419, curvature_1_m: 11.0292, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -30.0, speed_m_s: 0.093516, curvature_1_m: 6.08515, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -20.0, speed_m_s: 0.0959967, curvature_1_m: 5.37777, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -10.0, speed_m_s: 0.0970224, curvature_1_m: 2.66008, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0975665, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 10.0, speed_m_s: 0.0970224, curvature_1_m: -2.66008, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 20.0, speed_m_s: 0.0959967, curvature_1_m: -5.37777, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 30.0, speed_m_s: 0.093516, curvature_1_m: -6.08515, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 40.0, speed_m_s: 0.0936419, curvature_1_m: -11.0292, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0922558, curvature_1_m: -17.3286, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 60.0, speed_m_s: 0.0903998, curvature_1_m: -21.229, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 70.0, speed_m_s: 0.0875643, curvature_1_m: -29.9237, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 80.0, speed_m_s: 0.0778339, curvature_1_m: -58.6527, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 90.0, speed_m_s: 0.077171, curvature_1_m: -65.1345, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0761628, curvature_1_m: -70.4498, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 110.0, speed_m_s: 0.0742944, curvature_1_m: -74.2033, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 120.0, speed_m_s: 0.0707068, curvature_1_m: -76.3693, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 130.0, speed_m_s: 0.0650675, curvature_1_m: -75.7198, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 140.0, speed_m_s: 0.0590911, curvature_1_m: -76.7951, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0537701, curvature_1_m: -81.5629, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 160.0, speed_m_s: 0.0483836, curvature_1_m: -86.914, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 170.0, speed_m_s: 0.0436358, curvature_1_m: -91.6038, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 180.0, speed_m_s: 0.039094, curvature_1_m: -96.2083, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 190.0, speed_m_s: 0.0345647, curvature_1_m: -100.795, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0294922, curvature_1_m: -105.791, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 210.0, speed_m_s: 0.0281764, curvature_1_m: -106.127, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 220.0, speed_m_s: 0.0277479, curvature_1_m: -104.64, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 230.0, speed_m_s: 0.0271563, curvature_1_m: -102.893, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 240.0, speed_m_s: 0.0264458, curvature_1_m: -100.549, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0248117, curvature_1_m: -101.657, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0289888, curvature_1_m: 102.094, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -240.0, speed_m_s: 0.0304019, curvature_1_m: 100.907, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -230.0, speed_m_s: 0.0305043, curvature_1_m: 104.162, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -220.0, speed_m_s: 0.0308069, curvature_1_m: 105.943, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -210.0, speed_m_s: 0.0310527, curvature_1_m: 106.978, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0333422, curvature_1_m: 105.397, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -190.0, speed_m_s: 0.0380294, curvature_1_m: 101.519, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -180.0, speed_m_s: 0.0426966, curvature_1_m: 96.3008, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -170.0, speed_m_s: 0.0473351, curvature_1_m: 91.4165, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -160.0, speed_m_s: 0.0521734, curvature_1_m: 86.4261, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0577997, curvature_1_m: 80.7016, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -140.0, speed_m_s: 0.0631884, curvature_1_m: 75.7702, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -130.0, speed_m_s: 0.0693049, curvature_1_m: 73.9284, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -120.0, speed_m_s: 0.0749751, curvature_1_m: 74.984, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -110.0, speed_m_s: 0.0792752, curvature_1_m: 72.5833, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0818493, curvature_1_m: 68.5169, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -90.0, speed_m_s: 0.0834958, curvature_1_m: 63.0561, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -80.0, speed_m_s: 0.0849418, curvature_1_m: 56.2392, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -70.0, speed_m_s: 0.0863753, curvature_1_m: 48.782, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -60.0, speed_m_s: 0.0951894, curvature_1_m: 25.7473, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0990094, curvature_1_m: 18.609, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -40.0, speed_m_s: 0.102222, curvature_1_m: 11.5849, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -30.0, speed_m_s: 0.103392, curvature_1_m: 8.62284, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -20.0, speed_m_s: 0.104524, curvature_1_m: 5.60407, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -10.0, speed_m_s: 0.105594, curvature_1_m: 2.69692, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.106594, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 10.0, speed_m_s: 0.105594, curvature_1_m: -2.69692, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 20.0, speed_m_s: 0.104524, curvature_1_m: -5.60407, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 30.0, speed_m_s: 0.103392, curvature_1_m: -8.62284, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 40.0, speed_m_s: 0.102222, curvature_1_m: -11.5849, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0990094, curvature_1_m: -18.609, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 60.0, speed_m_s: 0.0951894, curvature_1_m: -25.7473, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 70.0, speed_m_s: 0.0863753, curvature_1_m: -48.782, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 80.0, speed_m_s: 0.0849418, curvature_1_m: -56.2392, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 90.0, speed_m_s: 0.0834958, curvature_1_m: -63.0561, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0818493, curvature_1_m: -68.5169, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 110.0, speed_m_s: 0.0792752, curvature_1_m: -72.5833, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 120.0, speed_m_s: 0.0749751, curvature_1_m: -74.984, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 130.0, speed_m_s: 0.0693049, curvature_1_m: -73.9284, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 140.0, speed_m_s: 0.0631884, curvature_1_m: -75.7702, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0577997, curvature_1_m: -80.7016, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 160.0, speed_m_s: 0.0521734, curvature_1_m: -86.4261, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 170.0, speed_m_s: 0.0473351, curvature_1_m: -91.4165, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 180.0, speed_m_s: 0.0426966, curvature_1_m: -96.3008, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 190.0, speed_m_s: 0.0380294, curvature_1_m: -101.519, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0333422, curvature_1_m: -105.397, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 210.0, speed_m_s: 0.0310527, curvature_1_m: -106.978, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 220.0, speed_m_s: 0.0308069, curvature_1_m: -105.943, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 230.0, speed_m_s: 0.0305043, curvature_1_m: -104.162, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 240.0, speed_m_s: 0.0304019, curvature_1_m: -100.907, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0289888, curvature_1_m: -102.094, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0326599, curvature_1_m: 103.848, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -240.0, speed_m_s: 0.0330999, curvature_1_m: 105.813, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -230.0, speed_m_s: 0.0333303, curvature_1_m: 106.852, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -220.0, speed_m_s: 0.03358, curvature_1_m: 107.419, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -210.0, speed_m_s: 0.0338138, curvature_1_m: 107.493, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0367665, curvature_1_m: 105.106, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -190.0, speed_m_s: 0.0411272, curvature_1_m: 101.851, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -180.0, speed_m_s: 0.0460212, curvature_1_m: 95.945, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -170.0, speed_m_s: 0.0506351, curvature_1_m: 90.9035, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -160.0, speed_m_s: 0.0556341, curvature_1_m: 85.6247, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0614542, curvature_1_m: 79.6431, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -140.0, speed_m_s: 0.0671534, curvature_1_m: 74.2756, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -130.0, speed_m_s: 0.0732041, curvature_1_m: 71.654, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -120.0, speed_m_s: 0.0788296, curvature_1_m: 73.0103, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -110.0, speed_m_s: 0.0838344, curvature_1_m: 70.5389, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0872943, curvature_1_m: 66.2962, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -90.0, speed_m_s: 0.0898409, curvature_1_m: 60.4709, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -80.0, speed_m_s: 0.0919794, curvature_1_m: 53.8332, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -70.0, speed_m_s: 0.0944199, curvature_1_m: 46.1392, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -60.0, speed_m_s: 0.0972071, curvature_1_m: 38.1329, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.100751, curvature_1_m: 29.9435, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -40.0, speed_m_s: 0.108536, curvature_1_m: 14.183, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -30.0, speed_m_s: 0.110469, curvature_1_m: 9.31094, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -20.0, speed_m_s: 0.111712, curvature_1_m: 6.07488, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -10.0, speed_m_s: 0.113002, curvature_1_m: 2.93568, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.113126, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 10.0, speed_m_s: 0.113002, curvature_1_m: -2.93568, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 20.0, speed_m_s: 0.111712, curvature_1_m: -6.07488, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 30.0, speed_m_s: 0.110469, curvature_1_m: -9.31094, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 40.0, speed_m_s: 0.108536, curvature_1_m: -14.183, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.100751, curvature_1_m: -29.9435, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 60.0, speed_m_s: 0.0972071, curvature_1_m: -38.1329, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 70.0, speed_m_s: 0.0944199, curvature_1_m: -46.1392, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 80.0, speed_m_s: 0.0919794, curvature_1_m: -53.8332, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 90.0, speed_m_s: 0.0898409, curvature_1_m: -60.4709, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0872943, curvature_1_m: -66.2962, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 110.0, speed_m_s: 0.0838344, curvature_1_m: -70.5389, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 120.0, speed_m_s: 0.0788296, curvature_1_m: -73.0103, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 130.0, speed_m_s: 0.0732041, curvature_1_m: -71.654, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 140.0, speed_m_s: 0.0671534, curvature_1_m: -74.2756, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0614542, curvature_1_m: -79.6431, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 160.0, speed_m_s: 0.0556341, curvature_1_m: -85.6247, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 170.0, speed_m_s: 0.0506351, curvature_1_m: -90.9035, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 180.0, speed_m_s: 0.0460212, curvature_1_m: -95.945, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 190.0, speed_m_s: 0.0411272, curvature_1_m: -101.851, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0367665, curvature_1_m: -105.106, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 210.0, speed_m_s: 0.0338138, curvature_1_m: -107.493, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 220.0, speed_m_s: 0.03358, curvature_1_m: -107.419, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 230.0, speed_m_s: 0.0333303, curvature_1_m: -106.852, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 240.0, speed_m_s: 0.0330999, curvature_1_m: -105.813, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0326599, curvature_1_m: -103.848, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0358224, curvature_1_m: 105.727, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -240.0, speed_m_s: 0.0362868, curvature_1_m: 105.924, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -230.0, speed_m_s: 0.0364386, curvature_1_m: 106.646, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -220.0, speed_m_s: 0.0364534, curvature_1_m: 107.248, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -210.0, speed_m_s: 0.0363576, curvature_1_m: 108.006, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0396916, curvature_1_m: 104.938, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -190.0, speed_m_s: 0.0439967, curvature_1_m: 101.61, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -180.0, speed_m_s: 0.0489121, curvature_1_m: 95.6128, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -170.0, speed_m_s: 0.0538736, curvature_1_m: 89.8145, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -160.0, speed_m_s: 0.0587744, curvature_1_m: 84.7915, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.064537, curvature_1_m: 78.6781, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -140.0, speed_m_s: 0.0708822, curvature_1_m: 72.489, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -130.0, speed_m_s: 0.0767049, curvature_1_m: 68.8916, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -120.0, speed_m_s: 0.0823231, curvature_1_m: 70.7778, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -110.0, speed_m_s: 0.0879873, curvature_1_m: 68.0333, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0926248, curvature_1_m: 63.4605, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -90.0, speed_m_s: 0.0960107, curvature_1_m: 57.764, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -80.0, speed_m_s: 0.0991963, curvature_1_m: 50.9046, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -70.0, speed_m_s: 0.102497, curvature_1_m: 43.4133, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -60.0, speed_m_s: 0.106444, curvature_1_m: 35.388, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.11094, curvature_1_m: 27.5671, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -40.0, speed_m_s: 0.114276, curvature_1_m: 21.0165, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -30.0, speed_m_s: 0.117103, curvature_1_m: 15.1757, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -20.0, speed_m_s: 0.119838, curvature_1_m: 9.74516, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -10.0, speed_m_s: 0.122668, curvature_1_m: 4.66985, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.125092, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 10.0, speed_m_s: 0.122668, curvature_1_m: -4.66985, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 20.0, speed_m_s: 0.119838, curvature_1_m: -9.74516, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 30.0, speed_m_s: 0.117103, curvature_1_m: -15.1757, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 40.0, speed_m_s: 0.114276, curvature_1_m: -21.0165, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.11094, curvature_1_m: -27.5671, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 60.0, speed_m_s: 0.106444, curvature_1_m: -35.388, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 70.0, speed_m_s: 0.102497, curvature_1_m: -43.4133, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 80.0, speed_m_s: 0.0991963, curvature_1_m: -50.9046, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 90.0, speed_m_s: 0.0960107, curvature_1_m: -57.764, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0926248, curvature_1_m: -63.4605, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 110.0, speed_m_s: 0.0879873, curvature_1_m: -68.0333, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 120.0, speed_m_s: 0.0823231, curvature_1_m: -70.7778, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 130.0, speed_m_s: 0.0767049, curvature_1_m: -68.8916, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 140.0, speed_m_s: 0.0708822, curvature_1_m: -72.489, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.064537, curvature_1_m: -78.6781, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 160.0, speed_m_s: 0.0587744, curvature_1_m: -84.7915, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 170.0, speed_m_s: 0.0538736, curvature_1_m: -89.8145, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 180.0, speed_m_s: 0.0489121, curvature_1_m: -95.6128, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 190.0, speed_m_s: 0.0439967, curvature_1_m: -101.61, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0396916, curvature_1_m: -104.938, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 210.0, speed_m_s: 0.0363576, curvature_1_m: -108.006, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 220.0, speed_m_s: 0.0364534, curvature_1_m: -107.248, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 230.0, speed_m_s: 0.0364386, curvature_1_m: -106.646, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 240.0, speed_m_s: 0.0362868, curvature_1_m: -105.924, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0358224, curvature_1_m: -105.727, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.039023, curvature_1_m: 106.222, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -240.0, speed_m_s: 0.0391519, curvature_1_m: 107.038, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -230.0, speed_m_s: 0.0391262, curvature_1_m: 107.568, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -220.0, speed_m_s: 0.0391657, curvature_1_m: 107.131, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -210.0, speed_m_s: 0.0386119, curvature_1_m: 108.151, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0422333, curvature_1_m: 104.626, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -190.0, speed_m_s: 0.0466079, curvature_1_m: 100.988, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -180.0, speed_m_s: 0.0518294, curvature_1_m: 94.1542, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -170.0, speed_m_s: 0.0568362, curvature_1_m: 88.6178, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -160.0, speed_m_s: 0.0617249, curvature_1_m: 83.3074, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0673583, curvature_1_m: 77.3807, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -140.0, speed_m_s: 0.0737593, curvature_1_m: 71.055, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -130.0, speed_m_s: 0.0803194, curvature_1_m: 65.364, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -120.0, speed_m_s: 0.085701, curvature_1_m: 67.7624, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -110.0, speed_m_s: 0.0913915, curvature_1_m: 65.9842, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0971381, curvature_1_m: 61.0536, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -90.0, speed_m_s: 0.102007, curvature_1_m: 54.7507, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -80.0, speed_m_s: 0.106159, curvature_1_m: 48.0948, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -70.0, speed_m_s: 0.110659, curvature_1_m: 40.5291, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -60.0, speed_m_s: 0.115721, curvature_1_m: 32.769, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.119733, curvature_1_m: 26.0413, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -40.0, speed_m_s: 0.122933, curvature_1_m: 20.0951, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -30.0, speed_m_s: 0.125801, curvature_1_m: 14.5944, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -20.0, speed_m_s: 0.128561, curvature_1_m: 9.39906, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -10.0, speed_m_s: 0.130934, curvature_1_m: 4.53382, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.133658, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 10.0, speed_m_s: 0.130934, curvature_1_m: -4.53382, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 20.0, speed_m_s: 0.128561, curvature_1_m: -9.39906, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 30.0, speed_m_s: 0.125801, curvature_1_m: -14.5944, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 40.0, speed_m_s: 0.122933, curvature_1_m: -20.0951, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.119733, curvature_1_m: -26.0413, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 60.0, speed_m_s: 0.115721, curvature_1_m: -32.769, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 70.0, speed_m_s: 0.110659, curvature_1_m: -40.5291, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 80.0, speed_m_s: 0.106159, curvature_1_m: -48.0948, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 90.0, speed_m_s: 0.102007, curvature_1_m: -54.7507, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0971381, curvature_1_m: -61.0536, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 110.0, speed_m_s: 0.0913915, curvature_1_m: -65.9842, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 120.0, speed_m_s: 0.085701, curvature_1_m: -67.7624, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 130.0, speed_m_s: 0.0803194, curvature_1_m: -65.364, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 140.0, speed_m_s: 0.0737593, curvature_1_m: -71.055, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0673583, curvature_1_m: -77.3807, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 160.0, speed_m_s: 0.0617249, curvature_1_m: -83.3074, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 170.0, speed_m_s: 0.0568362, curvature_1_m: -88.6178, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 180.0, speed_m_s: 0.0518294, curvature_1_m: -94.1542, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 190.0, speed_m_s: 0.0466079, curvature_1_m: -100.988, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0422333, curvature_1_m: -104.626, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 210.0, speed_m_s: 0.0386119, curvature_1_m: -108.151, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 220.0, speed_m_s: 0.0391657, curvature_1_m: -107.131, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 230.0, speed_m_s: 0.0391262, curvature_1_m: -107.568, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 240.0, speed_m_s: 0.0391519, curvature_1_m: -107.038, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.039023, curvature_1_m: -106.222, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0420668, curvature_1_m: 106.259, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -240.0, speed_m_s: 0.0419599, curvature_1_m: 106.977, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -230.0, speed_m_s: 0.0417328, curvature_1_m: 107.448, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -220.0, speed_m_s: 0.0415052, curvature_1_m: 107.344, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -210.0, speed_m_s: 0.0408278, curvature_1_m: 108.04, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0443229, curvature_1_m: 104.4, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -190.0, speed_m_s: 0.04902, curvature_1_m: 99.8847, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -180.0, speed_m_s: 0.0535038, curvature_1_m: 94.8238, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -170.0, speed_m_s: 0.0594463, curvature_1_m: 87.0279, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -160.0, speed_m_s: 0.0648062, curvature_1_m: 81.119, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0703099, curvature_1_m: 75.4, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -140.0, speed_m_s: 0.0764876, curvature_1_m: 69.2621, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -130.0, speed_m_s: 0.0832877, curvature_1_m: 63.0454, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -120.0, speed_m_s: 0.0890271, curvature_1_m: 64.1804, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -110.0, speed_m_s: 0.0948109, curvature_1_m: 62.2376, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.101465, curvature_1_m: 57.4441, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -90.0, speed_m_s: 0.107487, curvature_1_m: 51.7328, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -80.0, speed_m_s: 0.113446, curvature_1_m: 44.4709, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -70.0, speed_m_s: 0.119401, curvature_1_m: 37.1146, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -60.0, speed_m_s: 0.124141, curvature_1_m: 30.5694, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.127598, curvature_1_m: 24.8363, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -40.0, speed_m_s: 0.131042, curvature_1_m: 19.1831, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -30.0, speed_m_s: 0.133965, curvature_1_m: 13.9763, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -20.0, speed_m_s: 0.136307, curvature_1_m: 9.0989, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -10.0, speed_m_s: 0.138425, curvature_1_m: 4.3531, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.142233, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 10.0, speed_m_s: 0.138425, curvature_1_m: -4.3531, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 20.0, speed_m_s: 0.136307, curvature_1_m: -9.0989, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 30.0, speed_m_s: 0.133965, curvature_1_m: -13.9763, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 40.0, speed_m_s: 0.131042, curvature_1_m: -19.1831, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.127598, curvature_1_m: -24.8363, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 60.0, speed_m_s: 0.124141, curvature_1_m: -30.5694, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 70.0, speed_m_s: 0.119401, curvature_1_m: -37.1146, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 80.0, speed_m_s: 0.113446, curvature_1_m: -44.4709, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 90.0, speed_m_s: 0.107487, curvature_1_m: -51.7328, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.101465, curvature_1_m: -57.4441, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 110.0, speed_m_s: 0.0948109, curvature_1_m: -62.2376, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 120.0, speed_m_s: 0.0890271, curvature_1_m: -64.1804, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 130.0, speed_m_s: 0.0832877, curvature_1_m: -63.0454, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 140.0, speed_m_s: 0.0764876, curvature_1_m: -69.2621, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0703099, curvature_1_m: -75.4, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 160.0, speed_m_s: 0.0648062, curvature_1_m: -81.119, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 170.0, speed_m_s: 0.0594463, curvature_1_m: -87.0279, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 180.0, speed_m_s: 0.0535038, curvature_1_m: -94.8238, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 190.0, speed_m_s: 0.04902, curvature_1_m: -99.8847, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0443229, curvature_1_m: -104.4, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 210.0, speed_m_s: 0.0408278, curvature_1_m: -108.04, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 220.0, speed_m_s: 0.0415052, curvature_1_m: -107.344, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 230.0, speed_m_s: 0.0417328, curvature_1_m: -107.448, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 240.0, speed_m_s: 0.0419599, curvature_1_m: -106.977, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0420668, curvature_1_m: -106.259, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0448126, curvature_1_m: 106.334, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -240.0, speed_m_s: 0.0445038, curvature_1_m: 107.005, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -230.0, speed_m_s: 0.0440719, curvature_1_m: 107.604, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -220.0, speed_m_s: 0.0437076, curvature_1_m: 107.063, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -210.0, speed_m_s: 0.0428878, curvature_1_m: 107.576, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0461903, curvature_1_m: 103.639, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -190.0, speed_m_s: 0.0510201, curvature_1_m: 98.8081, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -180.0, speed_m_s: 0.0557085, curvature_1_m: 93.1621, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -170.0, speed_m_s: 0.0606875, curvature_1_m: 87.3398, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -160.0, speed_m_s: 0.0666306, curvature_1_m: 80.2381, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0732466, curvature_1_m: 72.9543, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -140.0, speed_m_s: 0.0798307, curvature_1_m: 66.417, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -130.0, speed_m_s: 0.086808, curvature_1_m: 60.1083, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -120.0, speed_m_s: 0.092274, curvature_1_m: 60.4184, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -110.0, speed_m_s: 0.0980029, curvature_1_m: 58.739, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.105127, curvature_1_m: 53.7695, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -90.0, speed_m_s: 0.113035, curvature_1_m: 47.8761, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -80.0, speed_m_s: 0.120538, curvature_1_m: 40.8806, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -70.0, speed_m_s: 0.126929, curvature_1_m: 34.4214, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -60.0, speed_m_s: 0.131077, curvature_1_m: 29.008, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.134917, curvature_1_m: 23.573, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -40.0, speed_m_s: 0.13824, curvature_1_m: 18.4002, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -30.0, speed_m_s: 0.141005, curvature_1_m: 13.4469, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -20.0, speed_m_s: 0.143186, curvature_1_m: 8.72001, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -10.0, speed_m_s: 0.145434, curvature_1_m: 4.17967, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.150382, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 10.0, speed_m_s: 0.145434, curvature_1_m: -4.17967, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 20.0, speed_m_s: 0.143186, curvature_1_m: -8.72001, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 30.0, speed_m_s: 0.141005, curvature_1_m: -13.4469, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 40.0, speed_m_s: 0.13824, curvature_1_m: -18.4002, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.134917, curvature_1_m: -23.573, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 60.0, speed_m_s: 0.131077, curvature_1_m: -29.008, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 70.0, speed_m_s: 0.126929, curvature_1_m: -34.4214, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 80.0, speed_m_s: 0.120538, curvature_1_m: -40.8806, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 90.0, speed_m_s: 0.113035, curvature_1_m: -47.8761, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.105127, curvature_1_m: -53.7695, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 110.0, speed_m_s: 0.0980029, curvature_1_m: -58.739, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 120.0, speed_m_s: 0.092274, curvature_1_m: -60.4184, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 130.0, speed_m_s: 0.086808, curvature_1_m: -60.1083, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 140.0, speed_m_s: 0.0798307, curvature_1_m: -66.417, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0732466, curvature_1_m: -72.9543, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 160.0, speed_m_s: 0.0666306, curvature_1_m: -80.2381, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 170.0, speed_m_s: 0.0606875, curvature_1_m: -87.3398, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 180.0, speed_m_s: 0.0557085, curvature_1_m: -93.1621, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 190.0, speed_m_s: 0.0510201, curvature_1_m: -98.8081, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0461903, curvature_1_m: -103.639, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 210.0, speed_m_s: 0.0428878, curvature_1_m: -107.576, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 220.0, speed_m_s: 0.0437076, curvature_1_m: -107.063, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 230.0, speed_m_s: 0.0440719, curvature_1_m: -107.604, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 240.0, speed_m_s: 0.0445038, curvature_1_m: -107.005, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0448126, curvature_1_m: -106.334, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0473424, curvature_1_m: 106.343, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -240.0, speed_m_s: 0.0468564, curvature_1_m: 106.857, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -230.0, speed_m_s: 0.0463031, curvature_1_m: 107.085, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -220.0, speed_m_s: 0.0456665, curvature_1_m: 106.777, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -210.0, speed_m_s: 0.0449866, curvature_1_m: 106.436, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0475453, curvature_1_m: 103.417, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -190.0, speed_m_s: 0.0531586, curvature_1_m: 97.0325, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -180.0, speed_m_s: 0.0577795, curvature_1_m: 91.3702, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -170.0, speed_m_s: 0.0627224, curvature_1_m: 85.4005, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -160.0, speed_m_s: 0.0682351, curvature_1_m: 78.9551, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0745557, curvature_1_m: 71.937, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -140.0, speed_m_s: 0.0818702, curvature_1_m: 64.4301, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -130.0, speed_m_s: 0.0890812, curvature_1_m: 57.8741, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -120.0, speed_m_s: 0.0956441, curvature_1_m: 56.195, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -110.0, speed_m_s: 0.101062, curvature_1_m: 55.3523, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.109116, curvature_1_m: 49.6264, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -90.0, speed_m_s: 0.118196, curvature_1_m: 43.6871, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -80.0, speed_m_s: 0.126948, curvature_1_m: 37.3793, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -70.0, speed_m_s: 0.132681, curvature_1_m: 32.1976, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -60.0, speed_m_s: 0.137439, curvature_1_m: 27.2477, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.141374, curvature_1_m: 22.2225, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -40.0, speed_m_s: 0.144856, curvature_1_m: 17.4107, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -30.0, speed_m_s: 0.147311, curvature_1_m: 12.8191, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -20.0, speed_m_s: 0.149467, curvature_1_m: 8.26515, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -10.0, speed_m_s: 0.152072, curvature_1_m: 4.0051, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.154912, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 10.0, speed_m_s: 0.152072, curvature_1_m: -4.0051, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 20.0, speed_m_s: 0.149467, curvature_1_m: -8.26515, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 30.0, speed_m_s: 0.147311, curvature_1_m: -12.8191, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 40.0, speed_m_s: 0.144856, curvature_1_m: -17.4107, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.141374, curvature_1_m: -22.2225, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 60.0, speed_m_s: 0.137439, curvature_1_m: -27.2477, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 70.0, speed_m_s: 0.132681, curvature_1_m: -32.1976, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 80.0, speed_m_s: 0.126948, curvature_1_m: -37.3793, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 90.0, speed_m_s: 0.118196, curvature_1_m: -43.6871, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.109116, curvature_1_m: -49.6264, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 110.0, speed_m_s: 0.101062, curvature_1_m: -55.3523, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 120.0, speed_m_s: 0.0956441, curvature_1_m: -56.195, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 130.0, speed_m_s: 0.0890812, curvature_1_m: -57.8741, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 140.0, speed_m_s: 0.0818702, curvature_1_m: -64.4301, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0745557, curvature_1_m: -71.937, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 160.0, speed_m_s: 0.0682351, curvature_1_m: -78.9551, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 170.0, speed_m_s: 0.0627224, curvature_1_m: -85.4005, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 180.0, speed_m_s: 0.0577795, curvature_1_m: -91.3702, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 190.0, speed_m_s: 0.0531586, curvature_1_m: -97.0325, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0475453, curvature_1_m: -103.417, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 210.0, speed_m_s: 0.0449866, curvature_1_m: -106.436, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 220.0, speed_m_s: 0.0456665, curvature_1_m: -106.777, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 230.0, speed_m_s: 0.046302, curvature_1_m: -107.079, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 240.0, speed_m_s: 0.0468471, curvature_1_m: -106.864, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0473411, curvature_1_m: -106.323, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 5.9989, speed_m_s: 0.00127424}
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
    - [141.19396765861117, 141.07833514899116, 141.07833514899116, 137.07606157285937, 124.45694133352002, 104.12412704099434,
      90.88147560578369, 72.10728963021157, 41.552605006148376, 41.552605006148376, 41.552605006148376, 41.552605006148376,
      41.552605006148376, 41.552605006148376, 41.552605006148376, 41.552605006148376, 41.552605006148376, 41.552605006148376,
      41.552605006148376, 37.1311182490022, 37.1311182490022, 37.1311182490022, 30.359017352830776, 6.431920502116597, 6.431920502116597,
      -8.355982572538778e-12, -6.431920502100368, -6.431920502100368, -30.359017353097464, -37.1311182474488, -37.1311182474488,
      -37.1311182474488, -41.552604766987095, -41.552604766987095, -41.552604766987095, -41.552604766987095, -41.552604766987095,
      -41.552604766987095, -41.552604766987095, -41.552604766987095, -41.552604766987095, -41.552604766987095, -41.552604766987095,
      -72.10728949061382, -90.88147559916251, -104.12412709538572, -124.4569413852096, -137.0760616038792, -141.07833516536317,
      -141.07833516536317, -141.1939676719649]
    - [126.71153379156341, 114.0251802200151, 113.9555328086237, 113.9555328086237, 109.9490563665828, 79.01796262758684,
      52.18437372344664, 46.731513027286105, 46.731513027286105, 46.731513027286105, 46.731513027286105, 46.731513027286105,
      46.731513027286105, 46.731513027286105, 46.731513027286105, 46.731513027286105, 46.731513027286105, 46.731513027286105,
      36.99890148552907, 36.43317641696386, 36.43317641696386, 36.43317641696386, 33.79844741228227, 26.05192276526889, 16.68332649424145,
      -3.055333763768431e-12, -16.68332649428416, -26.05192276544139, -33.798447412409985, -36.433176411098, -36.433176411098,
      -36.433176411098, -36.998901463067725, -46.731512977965636, -46.731512977965636, -46.731512977965636, -46.731512977965636,
      -46.731512977965636, -46.731512977965636, -46.731512977965636, -46.731512977965636, -46.731512977965636, -46.731512977965636,
      -46.731512977965636, -52.184373716604526, -79.01796263666871, -109.94905637784233, -113.95553281464393, -113.95553281464393,
      -114.02518022483444, -126.71153379695261]
    - [112.1134303275146, 92.45357811194012, 85.6839219383637, 85.6839219383637, 81.96169683947134, 59.175320657626685, 54.73507673350298,
      54.73507673350298, 54.73507673350298, 54.73507673350298, 54.73507673350298, 54.73507673350298, 54.73507673350298, 54.73507673350298,
      54.73507673350298, 54.73507673350298, 54.73507673350298, 48.80187449723984, 34.44647006271859, 34.44647006271859, 34.44647006271859,
      32.869058551081444, 31.94636023552024, 27.879790482266763, 17.47070439012861, -5.400124791776761e-13, -17.470704390100636,
      -27.879790482027545, -31.946360236279688, -32.86905855217779, -34.44647007118575, -34.44647007118575, -34.44647007118575,
      -48.80187452535517, -54.735076750450816, -54.735076750450816, -54.735076750450816, -54.735076750450816, -54.735076750450816,
      -54.735076750450816, -54.735076750450816, -54.735076750450816, -54.735076750450816, -54.735076750450816, -54.735076750450816,
      -59.175320651607635, -81.96169683228528, -85.6839219347321, -85.6839219347321, -92.45357811000667, -112.1134303279496]
    - [85.3594151995873, 78.01686679268965, 68.7207687408223, 67.17930755220897, 67.17930755220897, 67.17930755220897, 67.17930755220897,
      67.17930755220897, 67.17930755220897, 67.17930755220897, 67.17930755220897, 67.17930755220897, 67.17930755220897, 67.17930755220897,
      67.17930755220897, 67.17930755220897, 54.71952972870179, 41.269129766417976, 32.358621588365025, 30.173697379528654,
      29.813864672633194, 26.089710694110636, 23.533833326298478, 18.537530563589293, 9.580890986354696, 6.103562100179261e-12,
      -9.580890986408484, -18.53753056355896, -23.533833326173028, -26.089710693521358, -29.81386466874862, -30.173697377451212,
      -32.3586215794562, -41.269129762319544, -54.71952976189049, -67.17930755041954, -67.17930755041954, -67.17930755041954,
      -67.17930755041954, -67.17930755041954, -67.17930755041954, -67.17930755041954, -67.17930755041954, -67.17930755041954,
      -67.17930755041954, -67.17930755041954, -67.17930755041954, -67.17930755041954, -68.7207687391045, -78.01686679166912,
      -85.35941519929497]
    - [74.78058730215494, 74.78058730215494, 74.78058730215494, 74.78058730215494, 74.78058730215494, 74.78058730215494, 74.78058730215494,
      74.78058730215494, 74.78058730215494, 74.78058730215494, 74.78058730215494, 74.78058730215494, 74.78058730215494, 74.78058730215494,
      74.78058730215494, 74.78058730215494, 48.39484740498098, 33.74193755150756, 33.74193755150756, 24.86117002085385, 23.669002801881323,
      21.17629144636978, 17.15587722401633, 11.972964389790857, 5.9288215411588645, 3.566924533515703e-12, -5.928821541142934,
      -11.972964389816195, -17.155877224032427, -21.17629144678634, -23.669002803347826, -24.861170022316553, -33.74193755071025,
      -33.74193755071025, -48.39484745784909, -74.78058730283065, -74.78058730283065, -74.78058730283065, -74.78058730283065,
      -74.78058730283065, -74.78058730283065, -74.78058730283065, -74.78058730283065, -74.78058730283065, -74.78058730283065,
      -74.78058730283065, -74.78058730283065, -74.78058730283065, -74.78058730283065, -74.78058730283065, -74.78058730283065]
    - [83.4925867136954, 83.4925867136954, 83.4925867136954, 83.4925867136954, 83.4925867136954, 83.4925867136954, 83.4925867136954,
      83.4925867136954, 83.4925867136954, 83.4925867136954, 83.4925867136954, 78.0544535932776, 78.0544535932776, 78.0544535932776,
      78.0544535932776, 78.0544535932776, 45.53240731614032, 30.76601534071531, 30.76601534071531, 22.50442130385069, 16.859850923546723,
      16.81604031000436, 11.771907624201717, 7.270307947793555, 4.015893687398531, -4.661160346586257e-12, -4.0158936873956605,
      -7.2703079478056765, -11.771907624154768, -16.816040309768578, -16.859850923307622, -22.504421302596977, -30.766015338998937,
      -30.766015338998937, -45.53240736354937, -78.05445359423722, -78.05445359423722, -78.05445359423722, -78.05445359423722,
      -78.05445359423722, -83.49258670944657, -83.49258670944657, -83.49258670944657, -83.49258670944657, -83.49258670944657,
      -83.49258670944657, -83.49258670944657, -83.49258670944657, -83.49258670944657, -83.49258670944657, -83.49258670944657]
    - [91.78574790873549, 91.78574790873549, 91.78574790873549, 91.78574790873549, 91.78574790873549, 91.78574790873549, 91.78574790873549,
      91.78574790873549, 91.78574790873549, 89.28068131759146, 84.24739356849103, 78.06272911912973, 78.06272911912973, 78.06272911912973,
      78.06272911912973, 78.06272911912973, 51.390110333274464, 25.48824626761229, 25.48824626761229, 25.48824626761229, 14.635345341606175,
      9.488861102887498, 8.361936018110278, 5.9129341385066, 3.0903991264961803, 2.8634872251132037e-12, -3.090399126498795,
      -5.91293413850007, -8.3619360181141, -9.488861103122012, -14.635345341136698, -25.48824626719704, -25.48824626719704,
      -25.48824626719704, -51.39011035188473, -78.06272911942276, -78.06272911942276, -78.06272911942276, -78.06272911942276,
      -78.06272911942276, -84.24739356323198, -89.28068131954703, -91.78574792040982, -91.78574792040982, -91.78574792040982,
      -91.78574792040982, -91.78574792040982, -91.78574792040982, -91.78574792040982, -91.78574792040982, -91.78574792040982]
    - [99.03157268624966, 99.03157268624966, 99.03157268624966, 99.03157268624966, 99.03157268624966, 99.03157268624966, 99.03157268624966,
      99.03157268624966, 94.1133813825416, 88.56716919677794, 86.11764983291371, 78.73450185401039, 77.98923027781521, 77.98923027781521,
      77.98923027781521, 77.1678898181311, 71.66509875809422, 39.722212397807034, 22.908322915894082, 22.908322915894082,
      20.789284370566143, 5.450155702685464, 2.813435220958418, 2.7691604709133557, 1.672113607163645, 1.9682033780554775e-12,
      -1.672113607174957, -2.7691604708900783, -2.813435220986797, -5.4501557027646825, -20.78928436922652, -22.908322916658904,
      -22.908322916658904, -39.7222123972023, -71.66509875731829, -77.16788981711, -77.98923027755845, -77.98923027755845,
      -77.98923027755845, -78.73450185591057, -86.11764981682651, -88.56716926135007, -94.11338128232332, -99.03157278375645,
      -99.03157278375645, -99.03157278375645, -99.03157278375645, -99.03157278375645, -99.03157278375645, -99.03157278375645,
      -99.03157278375645]
    - [101.83611076318151, 101.83611076318151, 101.83611076318151, 101.83611076318151, 101.83611076318151, 101.83611076318151,
      101.83611076318151, 99.72615795911318, 94.32684936839932, 89.75293576488762, 86.45405089403893, 78.43426863560614, 77.35498968710519,
      77.35498968710519, 77.35498968710519, 73.11207378881787, 73.11207378881787, 56.37418804949677, 30.01651614768995, 13.07272350863267,
      12.992629647463353, 12.992629647463353, 11.391344726885073, 7.565681944074271, 0.5297453850861942, 3.0482283364108298e-12,
      -0.5297453850939249, -7.56568194405407, -11.391344726908407, -12.992629647659065, -12.992629647659065, -13.072723508531759,
      -30.016516148691842, -56.37418804929519, -73.11207378909617, -73.11207378909617, -77.35498968671517, -77.35498968671517,
      -77.35498968671517, -78.43426864027228, -86.45405090512548, -89.75293573017905, -94.32684923204398, -99.72615843979555,
      -101.8361102037334, -101.8361102037334, -101.8361102037334, -101.8361102037334, -101.8361102037334, -101.8361102037334,
      -101.8361102037334]
    - [103.74407628956158, 103.74407628956158, 103.74407628956158, 103.74407628956158, 103.74407628956158, 103.74407628956158,
      103.74407628956158, 100.27458320873322, 94.89766590786604, 90.10527457807231, 85.50484769607604, 78.2348166719275, 75.85684429066855,
      75.85684429066855, 75.85684429066855, 71.70857401850907, 67.01193856604384, 63.88230587493224, 43.87618898400838, 20.686491524311876,
      16.722586661013793, 12.322098394756907, 5.626840897255704, 5.626840897255704, 3.265422296422912, 5.826450433232822e-13,
      -3.265422296426763, -5.626840897250901, -5.626840897250901, -12.322098394755457, -16.722586660823232, -20.68649152414826,
      -43.87618898529227, -63.88230587463879, -67.01193856626058, -71.70857401787264, -75.85684428986127, -75.85684428986127,
      -75.85684428986127, -78.23481667775594, -85.50484765766888, -90.10527460642328, -94.89766628104695, -100.27458266726447,
      -103.74407537500534, -103.74407537500534, -103.74407537500534, -103.74407537500534, -103.74407537500534, -103.74407537500534,
      -103.74407537500534]
    - [105.7391386874662, 105.7391386874662, 105.7391386874662, 105.7391386874662, 105.7391386874662, 105.7391386874662, 105.7391386874662,
      100.73072672805287, 94.36581273315178, 89.9054745973302, 84.45071462341555, 77.44481495370928, 73.996023998142, 73.996023998142,
      73.996023998142, 70.82729557964348, 64.23104008788778, 58.64617664636919, 53.52322129348662, 36.73113867012697, 21.99218880287539,
      10.16690825307505, 7.365134285484643, 5.546858535525864, 2.29933578895119, -5.258016244624741e-13, -2.2993357889484045,
      -5.546858535529175, -7.365134285509349, -10.166908253057194, -21.992188802899747, -36.73113867104803, -53.523221294383504,
      -58.64617664456141, -64.23104008974502, -70.82729557805183, -73.99602400426421, -73.99602400426421, -73.99602400426421,
      -77.4448149107891, -84.45071472468061, -89.90547456157721, -94.36581218588162, -100.73072632210133, -105.7391433131572,
      -105.7391433131572, -105.7391433131572, -105.7391433131572, -105.7391433131572, -105.7391433131572, -105.7391433131572]
    - [106.78208832387617, 106.78208832387617, 106.78208832387617, 106.78208832387617, 106.78208832387617, 106.78208832387617,
      105.37565916271977, 101.10787628560983, 94.0992054180359, 88.93731919549077, 83.39424740157, 76.012903359691, 71.24796963016338,
      71.24796963016338, 71.24796963016338, 67.21568788487046, 62.04416308682232, 54.46142057221681, 46.96406442827197, 41.75614057627515,
      33.47525773705696, 19.44528304236762, 11.890936002123269, 7.736146464909275, 3.694099853199056, 1.7053025658242404e-13,
      -3.694099853200285, -7.736146464908764, -11.890936002097526, -19.44528304243667, -33.475257736881055, -41.75614057711811,
      -46.964064426602626, -54.4614205739857, -62.044163088615065, -67.21568787841254, -71.24796962899912, -71.24796962899912,
      -71.24796962899912, -76.01290330913253, -83.3942475455182, -88.93731868466406, -94.0992069042648, -101.10787737922576,
      -105.37565194838402, -106.78207263761357, -106.78207263761357, -106.78207263761357, -106.78207263761357, -106.78207263761357,
      -106.78207263761357]
    - [106.79859770371054, 106.79859770371054, 106.79859770371054, 106.79859770371054, 106.79859770371054, 106.79859770371054,
      104.67346265155241, 100.31875748321058, 92.0922027757182, 87.93613969857368, 82.6357329774181, 75.2102731299176, 68.54941366852611,
      68.54941366852611, 68.54941366852611, 65.32237694244365, 58.27559732615627, 52.2750767538736, 44.327239287169526, 34.54219510023561,
      26.732366555422978, 22.948107634964792, 17.90399224777083, 11.515392268514255, 5.448126948184431, 6.252776074688882e-13,
      -5.448126948183798, -11.51539226852033, -17.903992247731665, -22.94810763505972, -26.732366555084624, -34.54219510099222,
      -44.327239284938855, -52.27507676072241, -58.27559730733629, -65.32237696834832, -68.54941366472252, -68.54941366472252,
      -68.54941366472252, -75.21027323285887, -82.63573279666115, -87.93614003540515, -92.0922023141991, -100.31875104811596,
      -104.67347548415933, -106.79864026232926, -106.79864026232926, -106.79864026232926, -106.79864026232926, -106.79864026232926,
      -106.79864026232926]
    - [107.43773834988343, 107.43773834988343, 107.43773834988343, 107.43773834988343, 107.43773834988343, 107.43773834988343,
      104.17933778832571, 99.44864799339068, 92.61990410223832, 84.52590615776846, 79.1853743052835, 75.0016364153323, 64.96405411574293,
      64.96405411574293, 64.96405411574293, 61.69052419766892, 55.03653226632224, 48.40370460193158, 40.20594187883009, 32.883254976631605,
      26.45803009512619, 19.630310317304577, 13.511347509228884, 8.70355288440787, 4.108817179025166, 7.105427357601002e-14,
      -4.108817179023866, -8.703552884409824, -13.511347509228536, -19.63031031732831, -26.458030095093562, -32.88325497685668,
      -40.20594187792097, -48.40370460412172, -55.0365322600391, -61.690524245117665, -64.9640539907098, -64.9640539907098,
      -64.9640539907098, -75.00163696735828, -79.1853730422296, -84.52590845427156, -92.61990024449267, -99.4486635513038,
      -104.17932707801894, -107.4376207790245, -107.4376207790245, -107.4376207790245, -107.4376207790245, -107.4376207790245,
      -107.4376207790245]
    - [107.11947970549134, 107.11947970549134, 107.11947970549134, 107.11947970549134, 107.11947970549134, 107.11947970549134,
      103.2471026572953, 97.88861626248504, 92.49230390258342, 85.09645650321228, 76.80940114753545, 71.68123242529319, 61.36842507294816,
      60.63719106373592, 60.63719106373592, 56.88455497499552, 50.90471294108979, 43.95139969107254, 35.77525937810381, 30.174822996211276,
      24.937921359468746, 19.764028949598483, 14.855417219985426, 9.865062341312722, 4.649963487911748, 7.673861546209082e-13,
      -4.649963487914874, -9.865062341298149, -14.855417220026887, -19.764028949442675, -24.93792135983817, -30.174822995198113,
      -35.775259381165114, -43.95139968456667, -50.90471295449446, -56.884554900638534, -60.637191202786155, -60.637191202786155,
      -61.36842443616415, -71.68123357276185, -76.80939905664789, -85.09646142816999, -92.49229118332826, -97.88863035605866,
      -103.2470228971321, -107.11987876967137, -107.11987876967137, -107.11987876967137, -107.11987876967137, -107.11987876967137,
      -107.11987876967137]
    - [107.12931329364582, 107.12931329364582, 107.12931329364582, 107.12931329364582, 107.12931329364582, 107.12931329364582,
      102.62889524087119, 95.99788091190148, 90.6103814299281, 85.60902436657709, 76.60524763316123, 69.00333569455255, 60.178724875571376,
      57.94788892071394, 57.94788892071394, 54.57746093794232, 47.84193623622029, 41.019683326261784, 34.517719149896635,
      29.5918437964825, 23.831990197625522, 18.25080386282623, 13.08091706924727, 8.215457357124784, 3.8385690574858344, -1.4068746168049984e-12,
      -3.838569057474025, -8.21545735718663, -13.080917068999533, -18.250803863729537, -23.831990194919385, -29.591843804018815,
      -34.51771913007254, -41.01968337058363, -47.841936147858334, -54.57746114739733, -57.94788865969079, -57.94788865969079,
      -60.17872652709434, -69.00333196706025, -76.60525512470417, -85.60900767317546, -90.61042050874929, -95.99781642236313,
      -102.62909009512947, -107.12868278308167, -107.12868278308167, -107.12868278308167, -107.12868278308167, -107.12868278308167,
      -107.12868278308167]
    - [106.78092411473766, 106.78092411473766, 106.78092411473766, 106.78092411473766, 106.78092411473766, 106.78092411473766,
      102.91676131167264, 95.04864611619246, 89.93363786493329, 83.42885020617068, 76.31359364039915, 69.3833112531976, 59.8500282443992,
      56.28489940117656, 56.28489940117656, 53.30753360488654, 45.507567389422285, 39.501090965116155, 33.35355061331668,
      28.639995769385912, 23.183710884828884, 18.14421320941559, 13.392921979111094, 8.572823154994865, 4.11709240523669,
      -5.874767339264508e-11, -4.117092404939044, -8.572823156175687, -13.392921974925983, -18.144213222643984, -23.183710846985498,
      -28.639995868510987, -33.35355037331052, -39.5010915065592, -45.507566247986894, -53.307535801256044, -56.28489623224331,
      -56.28489623224331, -59.850047946281485, -69.38326439120019, -76.31369305733116, -83.42863593238839, -89.93412288541998,
      -95.04751076181617, -102.91929509916807, -106.77683275527912, -106.77683275527912, -106.77683275527912, -106.77683275527912,
      -106.77683275527912, -106.77683275527912]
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
    - [7.36763530190496e-05, 5.711966831792846e-05, 0.00011837539584933507, 0.00016343731110528628, 0.0002763167264991928,
      0.0005163198907863643, 0.0007026530414511144, 0.0006881221915978515, 0.0019062224453868862, 0.0030537647540956545, 0.005048250574244052,
      0.005946130650882855, 0.007843902186261471, 0.013992037505353723, 0.017554253597931536, 0.019992202621478293, 0.022679110847161753,
      0.0193379470881065, 0.016960608878500892, 0.015673357518838443, 0.015006727385429297, 0.013929443657581086, 0.011240078985234603,
      0.014197835937158322, 0.013773548457155595, 0.01285329961659811, 0.013773548457156375, 0.014197835937157382, 0.01124007898523386,
      0.013929443657581033, 0.015006727385428513, 0.015673357518838166, 0.016960608878500885, 0.019337947088108102, 0.02267911084716196,
      0.01999220262147839, 0.017554253597930388, 0.01399203750535471, 0.007843902186260408, 0.00594613065088412, 0.005048250574244763,
      0.003053764754094871, 0.001906222445390135, 0.0006881221915821671, 0.0007026530414387937, 0.0005163198907726224, 0.00027631672648620873,
      0.00016343731106099668, 0.00011837539593890742, 5.711966808856668e-05, 7.36763529633626e-05]
    - [-0.00028742324603953096, 0.00020240462984034196, 0.0005666955460348583, 0.0007437813129035425, 0.00042965114661299656,
      0.0004041921016050259, 0.0006816159314071485, 0.0014750731527222467, 0.0034743872291449675, 0.004347738957331383, 0.004590908148991765,
      0.008285085883350446, 0.012795505103829485, 0.016456959853896905, 0.01978068181904733, 0.02345253928523622, 0.024966233574562777,
      0.020255617062016402, 0.01616953017342546, 0.016377640400707792, 0.01593751885773451, 0.014559621351354243, 0.013142644024736793,
      0.011467145003265886, 0.010086163916356746, 0.009718851803371712, 0.010086163916356701, 0.011467145003265775, 0.013142644024736479,
      0.014559621351354784, 0.015937518857734697, 0.016377640400709756, 0.016169530173427905, 0.02025561706201701, 0.02496623357456061,
      0.023452539285229043, 0.019780681819052917, 0.016456959853900673, 0.012795505103817533, 0.008285085883362932, 0.0045909081490276326,
      0.004347738957289169, 0.003474387228772808, 0.0014750731516358908, 0.0006816159299343757, 0.0004041920997874263, 0.0004296511444783012,
      0.0007437813109253082, 0.0005666955451528233, 0.00020240462872692645, -0.0002874232522382474]
    - [0.0007108621278252344, 0.0005855723264751251, 0.0007908675112803399, 0.001043991942991776, 0.00095995504225534, 0.0014583188191520397,
      0.0025799621257323237, 0.004386057920206265, 0.006157312790891363, 0.006978713738550736, 0.008615310883903663, 0.013627440556417642,
      0.018304153374040094, 0.0215610893003695, 0.02495183986515976, 0.02869214996020658, 0.028217775874256126, 0.021817183477048273,
      0.01669644851911706, 0.018148474955215637, 0.018064570869754992, 0.016649969556438715, 0.015481430756803714, 0.013318934611411192,
      0.012317168503059372, 0.012368179751327079, 0.012317168503059295, 0.013318934611410831, 0.01548143075680338, 0.016649969556438785,
      0.018064570869753997, 0.01814847495521471, 0.01669644851911559, 0.021817183477046476, 0.028217775874258985, 0.028692149960199496,
      0.024951839865170976, 0.021561089300354313, 0.01830415337404601, 0.013627440556425459, 0.008615310883982201, 0.006978713738469708,
      0.006157312791039903, 0.004386057921835455, 0.0025799621276789463, 0.0014583188208451712, 0.0009599550444199062, 0.0010439919455930199,
      0.0007908675128934829, 0.0005855723279309025, 0.0007108621350962188]
    - [0.001718337896974194, 0.0012638862328074338, 0.001333042011608828, 0.001970280515101043, 0.0031372886113379267, 0.0046786884658374,
      0.006687836572820214, 0.008581907300928738, 0.009118506294774027, 0.011793655659365243, 0.01678545817721917, 0.021197046677518448,
      0.02492602673774225, 0.02928931953787442, 0.03330691670698156, 0.03593962594517828, 0.031372522891117235, 0.02472636861310102,
      0.01989656321414379, 0.021143204738042643, 0.021582037396568436, 0.020313123545393507, 0.019267841030207542, 0.01871386743386673,
      0.018781154232867345, 0.01884952203690249, 0.018781154232867626, 0.018713867433866896, 0.01926784103020761, 0.020313123545393403,
      0.021582037396570466, 0.02114320473804348, 0.019896563214140534, 0.024726368613102873, 0.031372522891137115, 0.035939625945201836,
      0.03330691670696844, 0.02928931953785821, 0.02492602673781199, 0.021197046677406333, 0.01678545817730711, 0.011793655659112107,
      0.00911850629423651, 0.008581907298667493, 0.006687836569280501, 0.004678688464448455, 0.0031372886089921113, 0.0019702805114229084,
      0.0013330420077840778, 0.001263886230397122, 0.0017183378871088095]
    - [0.0023082219336345625, 0.0028532920782459604, 0.003654979094252232, 0.005131678008968819, 0.00670735376374576, 0.008627851422695901,
      0.010508168665921747, 0.011014135508284716, 0.013325301171054443, 0.019065269515937414, 0.02350933611723035, 0.027679476753309007,
      0.03210636986495328, 0.03735184393872279, 0.041252053862730474, 0.042951797216704016, 0.036695195998797905, 0.02855666310321778,
      0.025038329923653364, 0.02451562375002101, 0.025532114273768818, 0.026025857694367143, 0.025555825248369142, 0.025363032059688862,
      0.025136995919083745, 0.02486316513389934, 0.025136995919083586, 0.025363032059688772, 0.025555825248368472, 0.02602585769436885,
      0.02553211427376685, 0.024515623750017194, 0.025038329923658433, 0.028556663103222128, 0.03669519599882234, 0.042951797216771476,
      0.04125205386265363, 0.03735184393883455, 0.032106369864822376, 0.027679476753323943, 0.02350933611748239, 0.01906526951580777,
      0.013325301172032383, 0.011014135511334637, 0.010508168675257976, 0.00862785142566683, 0.006707353765937664, 0.005131678016491282,
      0.003654979107184769, 0.0028532920835770454, 0.0023082219541099127]
    - [0.005334001546210731, 0.005679132148919961, 0.006739193117906597, 0.00840819975170064, 0.010562416538917013, 0.013056188866350016,
      0.013968346926694367, 0.014993710939718146, 0.020531767620678838, 0.025455481097838722, 0.029352334510975332, 0.034268238567314466,
      0.03914889869600892, 0.04477170439298471, 0.04838207142342042, 0.05030235130356668, 0.04631515262777127, 0.03647361945039859,
      0.03238108438743134, 0.02898406241750089, 0.0281551335066196, 0.03074208895486277, 0.03149401077369318, 0.03159445027003077,
      0.031604809824766815, 0.03153657838322522, 0.03160480982476593, 0.03159445027003087, 0.031494010773695305, 0.030742088954862582,
      0.02815513350660837, 0.028984062417511454, 0.03238108438745456, 0.036473619450374244, 0.046315152627763555, 0.05030235130357188,
      0.04838207142337677, 0.04477170439312842, 0.0391488986956042, 0.03426823856827009, 0.029352334509481503, 0.02545548109869422,
      0.020531767620386037, 0.014993710936140698, 0.013968346909992987, 0.013056188844954386, 0.010562416551016007, 0.008408199727734296,
      0.006739193085375677, 0.005679132119824721, 0.005334001499599358]
    - [0.00859997945731059, 0.009388453359184343, 0.010798161136318377, 0.013587724392583597, 0.016377915212731856, 0.017487585293801847,
      0.017943736297520427, 0.02085637289399922, 0.026838173737296342, 0.03066594828486624, 0.035482745647744666, 0.040463789185522535,
      0.04558251950489586, 0.051733956541798375, 0.05537338767714389, 0.057068167621853114, 0.056711841124648395, 0.04933870381131344,
      0.04372167318107137, 0.04066771233321026, 0.0374754964874445, 0.03747003307099086, 0.0398431499344659, 0.041005894534921636,
      0.040677315851081725, 0.04045722709143442, 0.04067731585108226, 0.04100589453492202, 0.03984314993446469, 0.03747003307098792,
      0.037475496487454955, 0.040667712333262336, 0.043721673181097126, 0.049338703811256476, 0.05671184112474892, 0.05706816762174444,
      0.05537338767730052, 0.05173395654155986, 0.04558251950520958, 0.040463789185435764, 0.03548274564607334, 0.030665948291642205,
      0.026838173727179705, 0.020856372885032077, 0.017943736305087672, 0.017487585399634863, 0.016377915150009217, 0.01358772446096806,
      0.010798161248653059, 0.009388453415697273, 0.008599979571301536]
    - [0.014359005038017382, 0.014953784307837115, 0.016842929769253653, 0.01947119752284484, 0.02065732618498483, 0.021252277480887954,
      0.0218795824726919, 0.027248135949422297, 0.03176012947771499, 0.036111181765839856, 0.04100494453639318, 0.04640058550360058,
      0.05147189178188397, 0.05812208956463948, 0.0621830033016388, 0.06345978192199478, 0.0639512970060124, 0.06358684835553528,
      0.061760675569221164, 0.06059363044033893, 0.059221595200546547, 0.0552598891077442, 0.05512104130369917, 0.055106416375347314,
      0.05227499414042754, 0.0510603162788782, 0.05227499414042884, 0.05510641637534846, 0.05512104130369763, 0.05525988910774814,
      0.05922159520057026, 0.06059363044035212, 0.06176067556911278, 0.06358684835532886, 0.06395129700619327, 0.06345978192174041,
      0.062183003302066324, 0.05812208956384336, 0.0514718917834677, 0.0464005855003147, 0.04100494454327063, 0.03611118175487144,
      0.03176012947781255, 0.027248135999399802, 0.021879582442418857, 0.021252277325844334, 0.02065732591545247, 0.019471197446060393,
      0.01684292938435518, 0.014953784242314212, 0.01435900473182919]
    - [0.020265067533271418, 0.020891300015834845, 0.022464793108858648, 0.02422620045695051, 0.024507147907191155, 0.025089111443645014,
      0.026046939801737185, 0.032460140261096934, 0.036249790015957614, 0.04136138362993158, 0.045961393809488035, 0.05186922943719412,
      0.057012832992317866, 0.06396082197211073, 0.0683639315679996, 0.07028624096883221, 0.07028605413201906, 0.07366948431782132,
      0.0797863366899719, 0.08296484935720226, 0.08254287649161274, 0.07916631795436008, 0.07875778795868392, 0.07832240582593913,
      0.07309053981463988, 0.07047401137887063, 0.0730905398146411, 0.07832240582594167, 0.0787577879586845, 0.0791663179543581,
      0.08254287649163036, 0.0829648493571889, 0.07978633668976, 0.0736694843175788, 0.07028605413233663, 0.07028624096846843,
      0.0683639315685885, 0.06396082197103736, 0.057012832994376, 0.05186922943287163, 0.045961393819567396, 0.041361383601534504,
      0.036249790101147664, 0.03246014008326434, 0.026046939799580737, 0.025089111556271533, 0.024507148950281613, 0.024226200837632897,
      0.02246479344630692, 0.020891300883755067, 0.02026506839463223]
    - [0.025524879013579978, 0.02656787179136263, 0.02733069317575116, 0.027703248984558608, 0.02842364367478453, 0.02840477791087724,
      0.03027577842155053, 0.036771129775706846, 0.04083621631911502, 0.04579166962137711, 0.05085552740266929, 0.056751666720534916,
      0.062082605548538145, 0.06920553000723038, 0.07401922639155697, 0.07681762878658271, 0.0774026107969252, 0.07850054052652586,
      0.08529359333666446, 0.0922447203201735, 0.09461590663459078, 0.09621516727295215, 0.09648704379520784, 0.09800429242974432,
      0.09739439155318792, 0.09702002015951376, 0.097394391553188, 0.09800429242974613, 0.0964870437952084, 0.0962151672729373,
      0.0946159066345986, 0.09224472032019186, 0.0852935933364776, 0.07850054052622872, 0.07740261079719225, 0.07681762878622066,
      0.07401922639214853, 0.06920553000619163, 0.062082605550369256, 0.056751666717530375, 0.05085552740814505, 0.045791669610666066,
      0.0408362163513658, 0.03677112955764142, 0.030275779374632956, 0.028404778252253928, 0.02842364085441394, 0.027703246188761167,
      0.027330694686244182, 0.026567871441847062, 0.025524876673059586]
    - [0.030244873957409817, 0.031068228746942792, 0.03142330932924336, 0.03138412340739362, 0.03172579650133492, 0.03154277751286116,
      0.03493447871499439, 0.04037482385512372, 0.045155426058231904, 0.049752270179389615, 0.055295995228175535, 0.06125300234709872,
      0.0669005264473547, 0.07379319492518378, 0.07909713873675439, 0.08268511839203574, 0.0849528652137453, 0.08572430363745781,
      0.08749598831505045, 0.09354580548799309, 0.09940811905902303, 0.10472146876927706, 0.10598097578273238, 0.10665583155049206,
      0.10858339917777958, 0.11036141378477246, 0.1085833991777798, 0.10665583155049116, 0.10598097578273373, 0.10472146876928133,
      0.09940811905902128, 0.09354580548797631, 0.08749598831502343, 0.08572430363737174, 0.08495286521398988, 0.08268511839171734,
      0.07909713873726022, 0.07379319492430184, 0.0669005264489412, 0.06125300234403936, 0.05529599523190617, 0.049752270177502,
      0.045155426047418824, 0.040374824032149106, 0.03493447809008052, 0.031542776118842354, 0.03172580080901831, 0.03138413697374703,
      0.03142330037958358, 0.031068210915289524, 0.03024487992074574]
    - [0.03410605683445453, 0.03432708043403149, 0.03430870931194048, 0.03463745506588123, 0.034773640500034744, 0.03452255967139868,
      0.039049699598908055, 0.0434221783218859, 0.04882737991934502, 0.05354758127775763, 0.05911431926545558, 0.06556380190931752,
      0.07165802106279706, 0.07752401088766492, 0.08368331379307126, 0.08868006639713964, 0.0915477675826129, 0.09471130572835612,
      0.09645621556944485, 0.09931324247942971, 0.10445238007388628, 0.11016183615309028, 0.11291367619714954, 0.11410709969756808,
      0.11705241498707378, 0.11953553595654598, 0.1170524149870746, 0.11410709969756819, 0.1129136761971486, 0.11016183615309583,
      0.10445238007388331, 0.09931324247941596, 0.09645621556951392, 0.0947113057282934, 0.0915477675827063, 0.08868006639697493,
      0.08368331379346056, 0.077524010886899, 0.0716580210642167, 0.0655638019069403, 0.05911431927306059, 0.053547581262490866,
      0.048827379920650026, 0.0434221782859754, 0.03904969945394477, 0.034522563843546634, 0.03477363384837747, 0.034637428212586335,
      0.034308679191163934, 0.0343270532286552, 0.0341060423179183]
    - [0.037599064857014856, 0.03800093956445123, 0.03800820280694709, 0.03823214880700214, 0.038187017154210835, 0.0370892072198909,
      0.04230920669393651, 0.04651901549659975, 0.05240231807557892, 0.05707019573053923, 0.06203558629929759, 0.06881108807236556,
      0.07594041661059872, 0.08158664751846675, 0.08720157017058754, 0.09358435663928732, 0.09825884266826004, 0.10186328750092309,
      0.10576379166063213, 0.11080200024980867, 0.11553797194784259, 0.11865581010115049, 0.12141233172252518, 0.12477237303870506,
      0.12793912156795736, 0.13143385464283755, 0.12793912156795714, 0.1247723730387055, 0.12141233172252375, 0.11865581010115209,
      0.11553797194784222, 0.11080200024981028, 0.10576379166067951, 0.10186328750089955, 0.09825884266829744, 0.09358435663908911,
      0.08720157017073987, 0.08158664751818735, 0.0759404166113848, 0.06881108806983649, 0.062035586300480415, 0.05707019571938233,
      0.0524023181700392, 0.046519015357991196, 0.04230920702810493, 0.037089203241757435, 0.03818701220110132, 0.038232225148118894,
      0.03800826560163371, 0.03800097678310665, 0.037599098705825375]
    - [0.041346332418412374, 0.04143153309589156, 0.04109401057578871, 0.041029035032547394, 0.04099028947626806, 0.039388410332546274,
      0.044983435771180504, 0.049462742441285346, 0.0550860091105539, 0.06104153676558816, 0.06605439699874424, 0.07147943038499802,
      0.07871074932006716, 0.08570595108009661, 0.0907550458428319, 0.09780553015950182, 0.10423797552554487, 0.10927457850926586,
      0.11554490941234939, 0.12148459615883743, 0.1251390846307196, 0.12862589047428993, 0.13194994981583932, 0.13440907006186084,
      0.13619957792418205, 0.13996224166317972, 0.1361995779241796, 0.13440907006186056, 0.13194994981583932, 0.1286258904742892,
      0.1251390846307214, 0.1214845961588313, 0.11554490941235991, 0.1092745785092336, 0.10423797552554394, 0.09780553015975677,
      0.09075504584306342, 0.08570595107985811, 0.0787107493199658, 0.0714794303870971, 0.06605439700329763, 0.061041536768061296,
      0.05508600902885428, 0.04946274225987482, 0.04498343654654938, 0.039388413044346975, 0.04099031279488006, 0.04102892725780682,
      0.0410936760967947, 0.041431523144469684, 0.04134624815595683]
    - [0.044448623304659055, 0.044459802583408765, 0.044187283302108055, 0.04388825498344945, 0.04338773442043376, 0.04179043057217718,
      0.04692605989596316, 0.05200554431293576, 0.05666757616757068, 0.06240026487815905, 0.06907853178916892, 0.07551399820896279,
      0.08255486317851968, 0.089498478180394, 0.0944274420138572, 0.10139603403493078, 0.10946633073470277, 0.11727283007992753,
      0.1251181635047786, 0.12959885937352236, 0.13311215095730553, 0.13687900239023337, 0.13998897644954258, 0.14207733313774062,
      0.14425128810141472, 0.14723702860300297, 0.14425128810141427, 0.1420773331377402, 0.13998897644954303, 0.13687900239023296,
      0.13311215095730858, 0.12959885937351626, 0.12511816350478971, 0.11727283007992662, 0.10946633073481031, 0.1013960340344503,
      0.09442744201255401, 0.08949847818158468, 0.08255486317859324, 0.07551399820727071, 0.06907853177214925, 0.06240026488394315,
      0.05666757629906871, 0.05200554562153035, 0.04692605793006972, 0.041790420847892605, 0.04338771561439145, 0.043888321517506934,
      0.044188260619182275, 0.04446071832249274, 0.04444885645601447]
    - [0.04643181339578513, 0.04626027697856141, 0.04590046776070806, 0.04541266583240008, 0.044702913540330395, 0.04380219949891746,
      0.04801147288227595, 0.053555927549817875, 0.057922264876946405, 0.06289161036494002, 0.0700092684724319, 0.07773209796789741,
      0.08518153239847115, 0.0918502991901918, 0.09691326854182486, 0.10366880957469336, 0.11285697796249637, 0.12231226630608392,
      0.12988337514622705, 0.13419331006422666, 0.13838638509682108, 0.14214754173410182, 0.14485298063784807, 0.14701743608065132,
      0.1496497862038284, 0.15196122725605613, 0.14964978620382857, 0.1470174360806515, 0.14485298063784763, 0.14214754173410207,
      0.1383863850968146, 0.1341933100642439, 0.12988337514618853, 0.12231226630613157, 0.11285697796228736, 0.10366880957525529,
      0.0969132685443308, 0.09185029918770278, 0.08518153240257101, 0.07773209796292545, 0.07000926851006757, 0.06289161035309836,
      0.05792226459405307, 0.05355592636973148, 0.04801147160747184, 0.04380222527757009, 0.04470299025795909, 0.04541271353221431,
      0.045898977712434, 0.04625796933233348, 0.046431437736954295]
    - [0.04734639421422386, 0.047267096311621494, 0.04679742298302384, 0.046304689732188514, 0.04562294769190322, 0.04428550464201528,
      0.0481028772440269, 0.05491842150924462, 0.05882524084810089, 0.06451600113525147, 0.07019487824292582, 0.07748451847108283,
      0.08522485674960761, 0.09288549489270065, 0.09847500206565436, 0.10524462068694335, 0.11447154711994229, 0.12500514416910266,
      0.1314683229925268, 0.1364416172552539, 0.1406671336243337, 0.14455271753202012, 0.14715489613952082, 0.14915366140054756,
      0.1518446649125685, 0.1555973722015067, 0.15184466491256782, 0.14915366140055025, 0.14715489613951319, 0.14455271753204585,
      0.1406671336242601, 0.13644161725544665, 0.13146832299206423, 0.12500514417011294, 0.11447154711809274, 0.10524462068799355,
      0.09847500209156225, 0.09288549486080566, 0.085224856799533, 0.07748451837975269, 0.07019487842267157, 0.06451600077260743,
      0.05882524152887636, 0.054918420838933765, 0.048102872938103065, 0.04428554799720876, 0.045622680226325756, 0.04630604236326386,
      0.046787116029121806, 0.047254834565775346, 0.0473450599624848]
  residuals:
    curvature_1_m: [null, null, null, null, null, -0.2171, 12.36, -6.46, -19.21, -26.77, -22.97, -10.71, -1.761, 2.009, 10.25,
      17.75, 19.75, 8.055, 4.095, -1.474, -0.1987, 1.251, -0.04384, -0.5572, 0.404, 2.877e-12, -0.404, 0.5572, 0.04384, -1.251,
      0.1987, 1.474, -4.095, -8.055, -19.75, -17.75, -10.25, -2.009, 1.761, 10.71, 22.97, 26.77, 19.21, 6.46, -12.36, 0.2171,
      null, null, null, null, null, null, -0.7937, 0.6294, 3.763, 0.2905, -15.68, -26.69, -30.21, -26.42, -13.83, -4.096,
      -0.532, 2.273, 7.922, 13.53, 15.5, 17.23, -0.1342, -0.3425, 0.1321, 0.01838, 0.04502, 0.08008, 0.09585, 0.2377, 1.503e-12,
      -0.2377, -0.09585, -0.08008, -0.04502, -0.01838, -0.1321, 0.3425, 0.1342, -17.23, -15.5, -13.53, -7.922, -2.273, 0.532,
      4.096, 13.83, 26.42, 30.21, 26.69, 15.68, -0.2905, -3.763, -0.6294, 0.7937, null, 0.4785, 13.84, -3.009, -21.76, -29.52,
      -29.42, -25.77, -18.36, -3.926, 0.815, 1.634, 0.8589, 2.232, 7.14, 9.147, 12.63, -6.286, 0.4538, -0.07736, 0.2674, -0.08954,
      -0.08557, 0.0004962, -0.1438, -0.1574, 1.348e-12, 0.1574, 0.1438, -0.0004962, 0.08557, 0.08954, -0.2674, 0.07736, -0.4538,
      6.286, -12.63, -9.147, -7.14, -2.232, -0.8589, -1.634, -0.815, 3.926, 18.36, 25.77, 29.42, 29.52, 21.76, 3.009, -13.84,
      -0.4785, -8.443, -12.27, -21.6, -23.78, -21.15, -17.04, -7.52, 6.171, 6.477, 3.188, 0.7469, -0.2865, 0.1988, 3.556,
      4.247, 11.43, -4.167, 0.6442, -1.855, 0.1808, -0.06423, 0.0622, -0.0731, 0.1525, 0.006893, -7.496e-13, -0.006893, -0.1525,
      0.0731, -0.0622, 0.06423, -0.1808, 1.855, -0.6442, 4.167, -11.43, -4.247, -3.556, -0.1988, 0.2865, -0.7469, -3.188,
      -6.477, -6.171, 7.52, 17.04, 21.15, 23.78, 21.6, 12.27, 8.443, -18.18, -19.58, -14.53, -11.62, -8.56, 0.8407, 10.59,
      10.67, 4.522, 0.9186, 0.2686, -1.255, -0.9938, 1.244, 1.192, 11.11, -2.134, 0.1997, 3.427, -0.4266, 0.329, -0.2157,
      0.1786, -0.1613, 0.01916, -1.072e-12, -0.01916, 0.1613, -0.1786, 0.2157, -0.329, 0.4266, -3.427, -0.1997, 2.134, -11.11,
      -1.192, -1.244, 0.9938, 1.255, -0.2686, -0.9186, -4.522, -10.67, -10.59, -0.8407, 8.56, 11.62, 14.53, 19.58, 18.18,
      -11.33, -8.05, -4.96, -2.671, 2.079, 9.022, 12.33, 4.935, 0.798, -0.2727, 0.1322, -1.287, -0.8382, 0.6073, -0.001769,
      9.753, -2.395, -0.2072, 1.868, -2.743, 0.2478, 0.1785, -0.2641, 0.07148, 0.01908, 6.722e-13, -0.01908, -0.07148, 0.2641,
      -0.1785, -0.2478, 2.743, -1.868, 0.2072, 2.395, -9.753, 0.001769, -0.6073, 0.8382, 1.287, -0.1322, 0.2727, -0.798, -4.935,
      -12.33, -9.022, -2.079, 2.671, 4.96, 8.05, 11.33, -3.378, -1.971, -0.7868, -1.072, 4.796, 7.72, 5.77, 0.6543, -0.2046,
      -0.4474, 0.6047, -0.6048, -0.2209, 0.7134, -0.3155, 5.459, -8.191, -2.827, 0.6322, 1.462, -3.098, 0.2609, 0.2995, 0.07059,
      -0.04813, -5.336e-13, 0.04813, -0.07059, -0.2995, -0.2609, 3.098, -1.462, -0.6322, 2.827, 8.191, -5.459, 0.3155, -0.7134,
      0.2209, 0.6048, -0.6047, 0.4474, 0.2046, -0.6543, -5.77, -7.72, -4.796, 1.072, 0.7868, 1.971, 3.378, -0.8224, -1.269,
      -2.04, 0.9604, 3.339, 5.182, 0.9503, -0.5398, 0.1223, -0.04446, 0.287, -0.4775, -0.1269, 0.5953, -0.414, 0.02272, 9.631,
      -0.007546, -1.277, 0.5822, 2.291, -1.531, -0.2729, -0.2615, 0.1685, 3.644e-14, -0.1685, 0.2615, 0.2729, 1.531, -2.291,
      -0.5822, 1.277, 0.007546, -9.631, -0.02272, 0.414, -0.5953, 0.1269, 0.4775, -0.287, 0.04446, -0.1223, 0.5398, -0.9503,
      -5.182, -3.339, -0.9604, 2.04, 1.269, 0.8224, -1.082, -2.019, -2.293, 1.229, 2.801, 4.096, -0.4658, 0.1214, 0.03744,
      -0.1245, 0.261, -0.4108, -0.232, 0.4806, 0.1186, -0.7147, 1.968, -9.449, 1.476, -0.8154, -0.7936, 1.286, 0.4837, 0.3537,
      -0.3308, -3.561e-13, 0.3308, -0.3537, -0.4837, -1.286, 0.7936, 0.8154, -1.476, 9.449, -1.968, 0.7147, -0.1186, -0.4806,
      0.232, 0.4108, -0.261, 0.1245, -0.03744, -0.1214, 0.4658, -4.096, -2.801, -1.229, 2.293, 2.019, 1.082, -1.858, -2.967,
      -0.6222, 1.125, 2.612, 2.56, -0.03039, -0.07397, 0.07829, -0.1472, 0.2462, -0.3104, -0.3239, 0.4408, 0.1016, 0.04764,
      -0.397, 4.183, -5.863, 0.342, 1.732, -0.3166, -1.411, -0.09292, 0.09404, -1.866e-14, -0.09404, 0.09292, 1.411, 0.3166,
      -1.732, -0.342, 5.863, -4.183, 0.397, -0.04764, -0.1016, -0.4408, 0.3239, 0.3104, -0.2462, 0.1472, -0.07829, 0.07397,
      0.03039, -2.56, -2.612, -1.125, 0.6222, 2.967, 1.858, -3.079, -4.266, -1.012, 0.7693, 1.814, 0.6749, -0.03327, -0.006899,
      0.06172, -0.06588, 0.1381, -0.1839, -0.5285, 0.6514, -0.1197, 0.08667, -0.1275, -0.2372, 4.328, -4.141, -0.6976, 0.256,
      1.313, 0.3257, 0.05792, 1.925e-14, -0.05792, -0.3257, -1.313, -0.256, 0.6976, 4.141, -4.328, 0.2372, 0.1275, -0.08667,
      0.1197, -0.6514, 0.5285, 0.1839, -0.1381, 0.06588, -0.06172, 0.006899, 0.03327, -0.6749, -1.814, -0.7693, 1.012, 4.266,
      3.079, -2.493, -0.5283, 0.5112, 1.078, 1.237, -0.2278, 0.009858, -0.1993, 0.08646, -0.07293, 0.09307, -0.0553, -0.6979,
      0.805, 0.01275, 0.09147, 0.1101, -0.1315, -0.2368, 1.497, 4.14, -1.463, -0.8324, -0.5547, -0.229, -8.5e-15, 0.229, 0.5547,
      0.8324, 1.463, -4.14, -1.497, 0.2368, 0.1315, -0.1101, -0.09147, -0.01275, -0.805, 0.6979, 0.0553, -0.09307, 0.07293,
      -0.08646, 0.1993, -0.009858, 0.2278, -1.237, -1.078, -0.5112, 0.5283, 2.493, -1.055, -0.8575, -0.1361, 0.4658, 1.398,
      -0.2141, 0.1253, 0.2142, -0.06299, -0.03635, 0.07359, -0.1156, -1.096, 0.9632, -0.1169, -0.2584, 0.09555, 0.03494, -0.1287,
      -0.6299, -0.4445, 0.8102, 0.9695, 0.6004, 0.2635, -2.068e-13, -0.2635, -0.6004, -0.9695, -0.8102, 0.4445, 0.6299, 0.1287,
      -0.03494, -0.09555, 0.2584, 0.1169, -0.9632, 1.096, 0.1156, -0.07359, 0.03635, 0.06299, -0.2142, -0.1253, 0.2141, -1.398,
      -0.4658, 0.1361, 0.8576, 1.055, -0.8328, -0.01673, 0.5124, 0.0755, 1.349, -0.2099, 0.153, -0.4609, 0.1368, 0.1686, -0.1187,
      0.1773, -1.948, 0.6605, 0.4125, 0.01774, -0.0546, 0.007528, 0.2427, 0.2721, 0.08857, -0.4553, -0.6013, -0.4318, -0.191,
      -3.818e-13, 0.191, 0.4318, 0.6013, 0.4553, -0.08857, -0.2721, -0.2427, -0.007528, 0.0546, -0.01774, -0.4125, -0.6605,
      1.948, -0.1773, 0.1187, -0.1686, -0.1368, 0.4609, -0.153, 0.2099, -1.349, -0.07552, -0.5124, 0.01671, 0.8328, -1.033,
      -0.315, 0.1558, 0.05227, 1.082, -0.05545, -0.1823, 0.5518, -0.4111, 0.109, -0.2703, 0.636, -1.083, 0.4069, 0.05528,
      -0.2656, 0.2226, -0.09496, -0.1025, -0.1511, 0.05881, 0.1456, 0.2556, 0.2154, 0.07949, -1.921e-13, -0.07949, -0.2154,
      -0.2556, -0.1456, -0.05881, 0.1511, 0.1025, 0.09496, -0.2226, 0.2656, -0.05528, -0.4069, 1.083, -0.636, 0.2703, -0.109,
      0.4111, -0.5518, 0.1823, 0.05545, -1.082, -0.05221, -0.1558, 0.3151, 1.033, -0.8238, -0.1531, 0.4458, -0.09449, 0.8157,
      -0.1467, 0.02869, -0.1654, 0.09722, 0.1927, -0.3949, 0.5798, -0.8104, 0.2914, 0.2852, -0.1973, 0.1013, -0.07341, 0.02752,
      0.07189, -0.04651, -0.02769, -0.06364, -0.05412, -0.03163, -4.004e-13, 0.03163, 0.05412, 0.06364, 0.02769, 0.04651,
      -0.07189, -0.02752, 0.07341, -0.1013, 0.1973, -0.2852, -0.2914, 0.8104, -0.5798, 0.3949, -0.1927, -0.09722, 0.1654,
      -0.02869, 0.1467, -0.8157, 0.09446, -0.4458, 0.1531, 0.8237, -0.4376, 0.07636, 0.3043, -0.003548, 0.037, 0.07413, -0.09665,
      0.08076, -0.0703, 0.07666, -0.1267, 0.2477, -0.3157, -0.1186, 0.5331, -0.4066, 0.2646, -0.155, 0.07735, -0.02943, 0.01074,
      -0.001776, 0.01234, 0.001469, 0.002752, -1.044e-11, -0.002752, -0.001469, -0.01234, 0.001776, -0.01074, 0.02943, -0.07735,
      0.155, -0.2646, 0.4066, -0.5331, 0.1186, 0.3157, -0.2477, 0.1267, -0.07669, 0.07035, -0.08085, 0.09675, -0.07379, -0.04044,
      -0.0005429, -0.3021, -0.08738, 0.4536]
    speed_m_s: [3.942e-06, 6.45e-07, -2.397e-06, 2.703e-06, -4.322e-06, 2.033e-05, -9.438e-06, 7.232e-06, 1.575e-05, -3.851e-05,
      0.0002278, -0.000107, 5.366e-05, 1.29e-05, 4.027e-06, -4.214e-05, 0.0007647, -0.0003173, 7.282e-05, -3.845e-05, 1.416e-05,
      5.516e-05, -0.0003305, 0.000667, -1.594e-05, 1.362e-05, -1.594e-05, 0.000667, -0.0003305, 5.516e-05, 1.416e-05, -3.845e-05,
      7.282e-05, -0.0003173, 0.0007647, -4.214e-05, 4.027e-06, 1.29e-05, 5.366e-05, -0.000107, 0.0002278, -3.851e-05, 1.575e-05,
      7.232e-06, -9.438e-06, 2.033e-05, -4.322e-06, 2.703e-06, -2.397e-06, 6.45e-07, 3.942e-06, -2.24e-05, -3.264e-06, 2.813e-05,
      -1.99e-06, -4.356e-06, 1.293e-05, -5.263e-05, -4.794e-05, 0.0004377, -9.105e-05, -0.0003144, 9.575e-05, -6.226e-05,
      2.419e-05, -0.0001097, 3.462e-05, 0.002619, -0.0008066, -5.507e-05, 8.225e-05, -3.427e-05, -2.142e-05, 3.639e-05, -6.147e-05,
      -7.045e-05, -4.497e-05, -7.045e-05, -6.147e-05, 3.639e-05, -2.142e-05, -3.427e-05, 8.225e-05, -5.507e-05, -0.0008066,
      0.002619, 3.462e-05, -0.0001097, 2.419e-05, -6.226e-05, 9.575e-05, -0.0003144, -9.105e-05, 0.0004377, -4.794e-05, -5.263e-05,
      1.293e-05, -4.356e-06, -1.99e-06, 2.813e-05, -3.264e-06, -2.24e-05, 5.028e-05, 4.581e-06, -8.625e-06, -3.098e-05, -9.364e-06,
      -4.769e-05, 4.338e-05, 0.0003208, -0.0009138, 4.238e-05, 8.384e-05, -1.789e-05, -2.176e-05, 2.627e-05, -2.458e-05, 0.001152,
      -0.002791, 0.0001081, -0.0001221, 8.81e-05, -5.061e-05, 4.299e-05, -5.24e-06, 4.857e-05, 8.743e-05, 9.869e-05, 8.743e-05,
      4.857e-05, -5.24e-06, 4.299e-05, -5.061e-05, 8.81e-05, -0.0001221, 0.0001081, -0.002791, 0.001152, -2.458e-05, 2.627e-05,
      -2.176e-05, -1.789e-05, 8.384e-05, 4.238e-05, -0.0009138, 0.0003208, 4.338e-05, -4.769e-05, -9.364e-06, -3.098e-05,
      -8.625e-06, 4.581e-06, 5.028e-05, -4.597e-05, -2.575e-05, -3.118e-05, 4.016e-05, 4.273e-05, 3.322e-05, 5.513e-05, -0.0006034,
      -8.494e-06, 4.679e-05, -4.852e-05, 2.63e-05, -1.977e-05, 4.674e-05, -5.237e-05, 0.002009, -0.001658, 0.0007245, -0.001086,
      9.712e-05, -1.72e-05, -7.082e-05, -4.691e-05, -5.954e-05, -7.819e-05, -0.0001216, -7.819e-05, -5.954e-05, -4.691e-05,
      -7.082e-05, -1.72e-05, 9.712e-05, -0.001086, 0.0007245, -0.001658, 0.002009, -5.237e-05, 4.674e-05, -1.977e-05, 2.63e-05,
      -4.852e-05, 4.679e-05, -8.494e-06, -0.0006034, 5.513e-05, 3.322e-05, 4.273e-05, 4.016e-05, -3.118e-05, -2.575e-05, -4.597e-05,
      1.69e-05, 1.864e-05, 7.827e-05, -1.371e-05, -8.401e-05, -4.456e-06, -1.616e-05, -6.679e-05, 0.0001628, -2.268e-05, -1.407e-05,
      1.819e-05, -5.664e-05, 5.782e-05, -9.493e-05, 0.001741, -0.0004584, -7.131e-05, 0.00381, -6.958e-05, 0.0006143, 0.0001055,
      7.879e-05, 0.0009619, 0.0001027, 0.0001063, 0.0001027, 0.0009619, 7.879e-05, 0.0001055, 0.0006143, -6.958e-05, 0.00381,
      -7.131e-05, -0.0004584, 0.001741, -9.493e-05, 5.782e-05, -5.664e-05, 1.819e-05, -1.407e-05, -2.268e-05, 0.0001628, -6.679e-05,
      -1.616e-05, -4.456e-06, -8.401e-05, -1.371e-05, 7.827e-05, 1.864e-05, 1.69e-05, 1.864e-05, -5.464e-07, -7.443e-05, -5.798e-05,
      8.378e-05, 7.025e-05, -0.0003859, 0.0002974, -3.733e-05, -1.89e-05, -1.415e-05, 5.751e-05, -6.464e-05, 9.412e-05, -0.000107,
      0.0006973, 5.207e-05, -0.002144, 0.003399, -0.002712, -9.015e-05, 2.682e-05, -0.0001155, -0.0004775, -0.000502, -0.0004605,
      -0.000502, -0.0004775, -0.0001155, 2.682e-05, -9.015e-05, -0.002712, 0.003399, -0.002144, 5.207e-05, 0.0006973, -0.000107,
      9.412e-05, -6.464e-05, 5.751e-05, -1.415e-05, -1.89e-05, -3.733e-05, 0.0002974, -0.0003859, 7.025e-05, 8.378e-05, -5.798e-05,
      -7.443e-05, -5.464e-07, 1.864e-05, -3.582e-05, -3.854e-05, 2.484e-05, 0.0001799, -7.709e-05, 2.592e-05, -7.315e-05,
      7.914e-05, -7.49e-05, 6.832e-05, -3.281e-05, 1.273e-05, -5.1e-05, 7.172e-05, -6.28e-05, -1.283e-05, 0.001369, -0.00545,
      -5.561e-05, 0.00417, -0.00309, -5.654e-05, 0.0003041, 0.0002736, 0.001099, 0.001499, 0.001099, 0.0002736, 0.0003041,
      -5.654e-05, -0.00309, 0.00417, -5.561e-05, -0.00545, 0.001369, -1.283e-05, -6.28e-05, 7.172e-05, -5.1e-05, 1.273e-05,
      -3.281e-05, 6.832e-05, -7.49e-05, 7.914e-05, -7.315e-05, 2.592e-05, -7.709e-05, 0.0001799, 2.484e-05, -3.854e-05, -3.582e-05,
      3.009e-05, 9.309e-06, 1.627e-05, -8.456e-05, 9.563e-05, -0.0001876, 9.281e-05, -3.301e-05, 2.561e-05, -4.194e-05, 3.574e-05,
      -8.49e-06, -2.618e-05, 4.678e-05, -1.796e-05, 4.673e-06, -5.673e-05, 0.01023, -0.005918, -0.002761, 0.001565, -0.005742,
      -0.004967, -0.003675, -0.001167, -4.002e-05, -0.001167, -0.003675, -0.004967, -0.005742, 0.001565, -0.002761, -0.005918,
      0.01023, -5.673e-05, 4.673e-06, -1.796e-05, 4.678e-05, -2.618e-05, -8.49e-06, 3.574e-05, -4.194e-05, 2.561e-05, -3.301e-05,
      9.281e-05, -0.0001876, 9.563e-05, -8.456e-05, 1.627e-05, 9.309e-06, 3.009e-05, -4.633e-06, -2.14e-05, 8.656e-05, -5.618e-05,
      8.195e-05, -0.0005445, 0.0001852, -0.0001055, 9.175e-05, -6.643e-05, 4.325e-05, -1.724e-05, -2.267e-05, 4.648e-05, -4.949e-05,
      8.812e-05, -0.0005674, 0.005443, 0.004028, 0.001972, 0.004022, -4.627e-05, 0.002595, 0.004809, -0.01125, -0.009781,
      -0.01125, 0.004809, 0.002595, -4.627e-05, 0.004022, 0.001972, 0.004028, 0.005443, -0.0005674, 8.812e-05, -4.949e-05,
      4.648e-05, -2.267e-05, -1.724e-05, 4.325e-05, -6.643e-05, 9.175e-05, -0.0001055, 0.0001852, -0.0005445, 8.195e-05, -5.618e-05,
      8.656e-05, -2.14e-05, -4.633e-06, 4.787e-06, -3.107e-05, -7.171e-05, 4.673e-06, 5.323e-05, -0.0003271, 9.381e-05, -4.263e-05,
      2.761e-05, -4.632e-05, 4.512e-05, -3.027e-05, -5.195e-07, 3.225e-05, -4.188e-05, 4.523e-05, -4.383e-05, -0.002504, 0.001685,
      -8.873e-06, -9.334e-05, 0.0005388, -3.228e-05, 0.002108, 0.004044, 0.005116, 0.004044, 0.002108, -3.228e-05, 0.0005388,
      -9.334e-05, -8.873e-06, 0.001685, -0.002504, -4.383e-05, 4.523e-05, -4.188e-05, 3.225e-05, -5.195e-07, -3.027e-05, 4.512e-05,
      -4.632e-05, 2.761e-05, -4.263e-05, 9.381e-05, -0.0003271, 5.323e-05, 4.673e-06, -7.171e-05, -3.107e-05, 4.787e-06, -1.424e-05,
      0.0002003, 3.746e-05, 4.555e-05, -2.327e-05, -2.904e-05, 3.901e-05, -4.941e-05, 6.028e-05, -5.71e-05, 8.338e-05, -8.139e-05,
      4.457e-05, -3.654e-05, 4.813e-05, -1.821e-05, 0.0001325, -0.0003193, -0.00291, 0.000653, 2.172e-05, 2.868e-06, -0.0001222,
      2.317e-05, -5.85e-06, 0.0002745, -5.85e-06, 2.317e-05, -0.0001222, 2.868e-06, 2.172e-05, 0.000653, -0.00291, -0.0003193,
      0.0001325, -1.821e-05, 4.813e-05, -3.654e-05, 4.457e-05, -8.139e-05, 8.338e-05, -5.71e-05, 6.028e-05, -4.941e-05, 3.901e-05,
      -2.904e-05, -2.327e-05, 4.555e-05, 3.745e-05, 0.0002003, -1.424e-05, 2.432e-05, -0.0001367, -8.791e-05, 1.62e-05, -4.218e-05,
      4.753e-05, -2.266e-05, 5.582e-05, -2.426e-05, -5.475e-05, 5.999e-05, -8.698e-05, 9.159e-05, -4.232e-05, 1.434e-05, -9.779e-05,
      -2.925e-06, 9.74e-05, -9.179e-05, -0.001591, -0.003137, 0.0002994, 0.000104, -0.0001096, -0.0009932, -0.002304, -0.0009932,
      -0.0001096, 0.000104, 0.0002994, -0.003137, -0.001591, -9.179e-05, 9.74e-05, -2.925e-06, -9.779e-05, 1.434e-05, -4.232e-05,
      9.159e-05, -8.698e-05, 5.999e-05, -5.475e-05, -2.426e-05, 5.582e-05, -2.266e-05, 4.753e-05, -4.218e-05, 1.62e-05, -8.79e-05,
      -0.0001367, 2.433e-05, -2.775e-05, 8.402e-05, 6.189e-05, 6.75e-05, -9.039e-05, 5.234e-05, -2.953e-05, -5.525e-05, 4.712e-05,
      2.987e-05, -1.624e-06, 5.337e-05, -5.833e-05, -4.978e-05, 0.0001017, 8.37e-05, -6.811e-05, 4.195e-05, 0.0001647, 3.663e-05,
      1.39e-05, -0.0004987, -0.0003499, 1.38e-05, 6.114e-05, 0.0006145, 6.114e-05, 1.38e-05, -0.0003499, -0.0004987, 1.39e-05,
      3.663e-05, 0.0001647, 4.195e-05, -6.811e-05, 8.37e-05, 0.0001017, -4.978e-05, -5.833e-05, 5.337e-05, -1.624e-06, 2.987e-05,
      4.712e-05, -5.525e-05, -2.953e-05, 5.234e-05, -9.039e-05, 6.75e-05, 6.187e-05, 8.401e-05, -2.776e-05, 1.406e-05, -4.213e-05,
      -9.499e-05, 9.082e-05, -0.0001844, 9.687e-05, -6.72e-05, 0.000106, -4.522e-05, -9.614e-05, 1.454e-06, -1.783e-05, 0.0002021,
      -2.784e-05, -6.485e-05, -7.037e-05, 7.783e-05, -6.657e-05, -0.0003037, 8.11e-06, 7.405e-05, 5.43e-05, 3.776e-05, 6.489e-05,
      -0.0002775, 0.0003592, -0.0002775, 6.489e-05, 3.776e-05, 5.43e-05, 7.405e-05, 8.11e-06, -0.0003037, -6.657e-05, 7.783e-05,
      -7.037e-05, -6.485e-05, -2.784e-05, 0.0002021, -1.783e-05, 1.454e-06, -9.614e-05, -4.522e-05, 0.000106, -6.72e-05, 9.687e-05,
      -0.0001844, 9.081e-05, -9.497e-05, -4.209e-05, 1.408e-05, -9.379e-06, 2.872e-05, -1.481e-05, 7.901e-05, -0.0001086,
      4.599e-05, 1.886e-05, -0.000438, 0.0001143, 5.307e-05, 1.53e-05, -0.0001177, 9.16e-06, -2.052e-05, 5.149e-06, 8.957e-05,
      -6.246e-05, -1.529e-05, 4.91e-05, 5.308e-05, -0.0001176, -6.297e-06, -1.406e-05, 9.704e-06, -0.0001311, 0.001706, -0.0001311,
      9.704e-06, -1.406e-05, -6.297e-06, -0.0001176, 5.308e-05, 4.91e-05, -1.529e-05, -6.246e-05, 8.957e-05, 5.149e-06, -2.052e-05,
      9.16e-06, -0.0001177, 1.53e-05, 5.307e-05, 0.0001143, -0.000438, 1.886e-05, 4.599e-05, -0.0001086, 7.901e-05, -1.481e-05,
      2.859e-05, -9.401e-06, 6.497e-06, 1.637e-05, -4.188e-05, 0.0001516, -0.0001768, 3.262e-05, 2.704e-05, 2.803e-05, -4.684e-05,
      -6.271e-05, 9.242e-05, -4.942e-05, 0.0002385, -2.278e-05, -1.009e-05, -3.664e-05, 5.208e-05, -1.041e-05, 9.439e-05,
      -9.169e-05, 8.041e-05, 7.949e-06, 2.359e-05, 1.059e-05, -2.723e-05, 0.003223, -2.723e-05, 1.059e-05, 2.359e-05, 7.949e-06,
      8.041e-05, -9.169e-05, 9.439e-05, -1.041e-05, 5.208e-05, -3.664e-05, -1.009e-05, -2.278e-05, 0.0002385, -4.942e-05,
      9.242e-05, -6.271e-05, -4.684e-05, 2.802e-05, 2.704e-05, 3.262e-05, -0.0001768, 0.0001516, -4.19e-05, 1.65e-05, 6.517e-06,
      -3.971e-06, -3.715e-07, -1.651e-05, 3.624e-05, -2.163e-05, -5.681e-05, 8.184e-05, -5.218e-05, 1.828e-05, 1.434e-05,
      -4.638e-05, 4.706e-05, -7.722e-05, 0.0001025, -0.0004614, 7.831e-05, -9.325e-05, 9.608e-05, -8.435e-05, 3.873e-05, -3.951e-05,
      1.462e-05, -1.538e-05, 7.81e-06, -7.949e-05, 0.0005659, -7.949e-05, 7.81e-06, -1.538e-05, 1.462e-05, -3.951e-05, 3.873e-05,
      -8.435e-05, 9.608e-05, -9.325e-05, 7.831e-05, -0.0004614, 0.0001025, -7.722e-05, 4.706e-05, -4.638e-05, 1.434e-05, 1.828e-05,
      -5.218e-05, 8.184e-05, -5.682e-05, -2.159e-05, 3.61e-05, -1.625e-05, -5.918e-07, -3.937e-06]
