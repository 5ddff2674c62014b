# Calibration table of the turning-radius lookup: robot tethered, substrate polymer, 160 Hz square. Written by `calibrate` (docs/calibration.md).
format: footpad_robot/calibration_table/1
robot: tethered
substrate: polymer
frequency_hz: 160.0
waveform: square
min_speed_m_s: 0.0006
provenance:
  command: calibrate --robot tethered --substrate polymer --freq 160 --seconds 6 --out config/calibration/tethered_polymer_160.yaml
  vpp: [100.0, 125.0, 150.0, 175.0, 200.0, 225.0, 250.0, 275.0, 300.0, 325.0, 350.0, 375.0, 400.0, 425.0, 450.0, 475.0, 500.0]
  bias_v: [-250.0, -225.0, -200.0, -175.0, -150.0, -125.0, -100.0, -75.0, -50.0, -25.0, 0.0, 25.0, 50.0, 75.0, 100.0, 125.0,
    150.0, 175.0, 200.0, 225.0, 250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 2
  run_time_s: 8.8
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.000197736, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -225.0, speed_m_s: 0.000300009, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.00133317, curvature_1_m: -11.06, direction: cw, source: sim}
- {vpp: 100.0, bias_v: -175.0, speed_m_s: 0.00541347, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.0135375, curvature_1_m: 14.9378, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -125.0, speed_m_s: 0.021682, curvature_1_m: 31.3264, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0145329, curvature_1_m: 26.9083, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -75.0, speed_m_s: 0.0104102, curvature_1_m: 29.9982, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.00885758, curvature_1_m: 29.8256, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -25.0, speed_m_s: 0.0100667, curvature_1_m: 8.81075, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.00946618, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 25.0, speed_m_s: 0.0100667, curvature_1_m: -8.81075, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.00885758, curvature_1_m: -29.8256, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 75.0, speed_m_s: 0.0104102, curvature_1_m: -29.9982, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0145329, curvature_1_m: -26.9083, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 125.0, speed_m_s: 0.021682, curvature_1_m: -31.3264, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.0135375, curvature_1_m: -14.9378, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 175.0, speed_m_s: 0.00541347, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.00133317, curvature_1_m: 11.06, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 225.0, speed_m_s: 0.000300009, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.000197736, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.000469818, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -225.0, speed_m_s: 0.00164108, curvature_1_m: -11.8971, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00560038, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: -175.0, speed_m_s: 0.0132152, curvature_1_m: 17.0566, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0213863, curvature_1_m: 35.959, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -125.0, speed_m_s: 0.0300648, curvature_1_m: 39.2473, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0163998, curvature_1_m: 27.7327, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -75.0, speed_m_s: 0.012702, curvature_1_m: 28.7771, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.013251, curvature_1_m: 16.1235, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -25.0, speed_m_s: 0.0242672, curvature_1_m: 16.344, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.0205014, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 25.0, speed_m_s: 0.0242672, curvature_1_m: -16.344, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.013251, curvature_1_m: -16.1235, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 75.0, speed_m_s: 0.012702, curvature_1_m: -28.7771, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0163998, curvature_1_m: -27.7327, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 125.0, speed_m_s: 0.0300648, curvature_1_m: -39.2473, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0213863, curvature_1_m: -35.959, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 175.0, speed_m_s: 0.0132152, curvature_1_m: -17.0566, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00560038, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 225.0, speed_m_s: 0.00164108, curvature_1_m: 11.8971, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.000469818, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00170345, curvature_1_m: -11.2686, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -225.0, speed_m_s: 0.00516061, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.011915, curvature_1_m: 18.3929, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -175.0, speed_m_s: 0.0198705, curvature_1_m: 40.0501, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0290244, curvature_1_m: 44.4027, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -125.0, speed_m_s: 0.0252092, curvature_1_m: 32.9905, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0164452, curvature_1_m: 26.3456, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -75.0, speed_m_s: 0.0207084, curvature_1_m: 19.6523, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0220905, curvature_1_m: 5.40498, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -25.0, speed_m_s: 0.0333069, curvature_1_m: 11.6377, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0289613, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 25.0, speed_m_s: 0.0333069, curvature_1_m: -11.6377, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0220905, curvature_1_m: -5.40498, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 75.0, speed_m_s: 0.0207084, curvature_1_m: -19.6523, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0164452, curvature_1_m: -26.3456, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 125.0, speed_m_s: 0.0252092, curvature_1_m: -32.9905, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0290244, curvature_1_m: -44.4027, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 175.0, speed_m_s: 0.0198705, curvature_1_m: -40.0501, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.011915, curvature_1_m: -18.3929, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 225.0, speed_m_s: 0.00516061, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00170345, curvature_1_m: 11.2686, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00444557, curvature_1_m: -1.13063, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -225.0, speed_m_s: 0.0101206, curvature_1_m: 18.9465, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0174855, curvature_1_m: 44.2217, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -175.0, speed_m_s: 0.0266004, curvature_1_m: 50.1813, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0362795, curvature_1_m: 48.903, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -125.0, speed_m_s: 0.0239717, curvature_1_m: 29.3422, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0199068, curvature_1_m: 26.268, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -75.0, speed_m_s: 0.0247159, curvature_1_m: 22.6601, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0267948, curvature_1_m: 11.9801, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -25.0, speed_m_s: 0.026209, curvature_1_m: 5.44973, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.037559, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 25.0, speed_m_s: 0.026209, curvature_1_m: -5.44973, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0267948, curvature_1_m: -11.9801, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 75.0, speed_m_s: 0.0247159, curvature_1_m: -22.6601, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0199068, curvature_1_m: -26.268, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 125.0, speed_m_s: 0.0239717, curvature_1_m: -29.3422, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0362795, curvature_1_m: -48.903, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 175.0, speed_m_s: 0.0266004, curvature_1_m: -50.1813, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0174855, curvature_1_m: -44.2217, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 225.0, speed_m_s: 0.0101206, curvature_1_m: -18.9465, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00444557, curvature_1_m: 1.13063, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.00821254, curvature_1_m: 18.7678, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -225.0, speed_m_s: 0.0146812, curvature_1_m: 48.5547, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0234401, curvature_1_m: 56.5693, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -175.0, speed_m_s: 0.0332093, curvature_1_m: 54.9433, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.043384, curvature_1_m: 51.2527, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -125.0, speed_m_s: 0.0297166, curvature_1_m: 29.7292, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0235694, curvature_1_m: 25.4627, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -75.0, speed_m_s: 0.031102, curvature_1_m: 23.7168, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0304866, curvature_1_m: 11.9795, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -25.0, speed_m_s: 0.0325878, curvature_1_m: 4.41358, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.029832, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 25.0, speed_m_s: 0.0325878, curvature_1_m: -4.41358, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0304866, curvature_1_m: -11.9795, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 75.0, speed_m_s: 0.031102, curvature_1_m: -23.7168, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0235694, curvature_1_m: -25.4627, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 125.0, speed_m_s: 0.0297166, curvature_1_m: -29.7292, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.043384, curvature_1_m: -51.2527, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 175.0, speed_m_s: 0.0332093, curvature_1_m: -54.9433, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0234401, curvature_1_m: -56.5693, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 225.0, speed_m_s: 0.0146812, curvature_1_m: -48.5547, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.00821254, curvature_1_m: -18.7678, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.011843, curvature_1_m: 52.677, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -225.0, speed_m_s: 0.0199892, curvature_1_m: 63.5766, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0293378, curvature_1_m: 62.4458, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -175.0, speed_m_s: 0.0395327, curvature_1_m: 57.7804, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0503008, curvature_1_m: 52.4996, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -125.0, speed_m_s: 0.02909, curvature_1_m: 26.78, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0273589, curvature_1_m: 23.5262, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -75.0, speed_m_s: 0.0344987, curvature_1_m: 22.5133, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0341148, curvature_1_m: 10.9018, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -25.0, speed_m_s: 0.0382831, curvature_1_m: 1.99311, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0410706, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 25.0, speed_m_s: 0.0382831, curvature_1_m: -1.99311, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0341148, curvature_1_m: -10.9018, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 75.0, speed_m_s: 0.0344987, curvature_1_m: -22.5133, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0273589, curvature_1_m: -23.5262, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 125.0, speed_m_s: 0.02909, curvature_1_m: -26.78, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0503008, curvature_1_m: -52.4996, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 175.0, speed_m_s: 0.0395327, curvature_1_m: -57.7804, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0293378, curvature_1_m: -62.4458, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 225.0, speed_m_s: 0.0199892, curvature_1_m: -63.5766, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.011843, curvature_1_m: -52.677, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0166214, curvature_1_m: 71.429, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -225.0, speed_m_s: 0.0253925, curvature_1_m: 70.3699, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.035139, curvature_1_m: 65.2849, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -175.0, speed_m_s: 0.0456677, curvature_1_m: 59.4209, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0570087, curvature_1_m: 53.1276, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -125.0, speed_m_s: 0.0345394, curvature_1_m: 26.522, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0313594, curvature_1_m: 21.4549, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -75.0, speed_m_s: 0.0329287, curvature_1_m: 17.261, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.052602, curvature_1_m: 13.3291, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -25.0, speed_m_s: 0.0563523, curvature_1_m: 6.65303, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0450019, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 25.0, speed_m_s: 0.0563523, curvature_1_m: -6.65303, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.052602, curvature_1_m: -13.3291, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 75.0, speed_m_s: 0.0329287, curvature_1_m: -17.261, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0313594, curvature_1_m: -21.4549, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 125.0, speed_m_s: 0.0345394, curvature_1_m: -26.522, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0570087, curvature_1_m: -53.1276, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 175.0, speed_m_s: 0.0456677, curvature_1_m: -59.4209, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.035139, curvature_1_m: -65.2849, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 225.0, speed_m_s: 0.0253925, curvature_1_m: -70.3699, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0166214, curvature_1_m: -71.429, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0216504, curvature_1_m: 78.8862, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -225.0, speed_m_s: 0.0306245, curvature_1_m: 74.0091, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0406675, curvature_1_m: 67.0909, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -175.0, speed_m_s: 0.0516173, curvature_1_m: 60.3404, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0635236, curvature_1_m: 53.3633, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -125.0, speed_m_s: 0.0406076, curvature_1_m: 26.4424, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0357449, curvature_1_m: 19.8337, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -75.0, speed_m_s: 0.032627, curvature_1_m: 12.4707, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0399028, curvature_1_m: 7.69197, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -25.0, speed_m_s: 0.0599319, curvature_1_m: 4.21766, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0612933, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 25.0, speed_m_s: 0.0599319, curvature_1_m: -4.21766, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0399028, curvature_1_m: -7.69197, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 75.0, speed_m_s: 0.032627, curvature_1_m: -12.4707, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0357449, curvature_1_m: -19.8337, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 125.0, speed_m_s: 0.0406076, curvature_1_m: -26.4424, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0635236, curvature_1_m: -53.3633, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 175.0, speed_m_s: 0.0516173, curvature_1_m: -60.3404, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0406675, curvature_1_m: -67.0909, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 225.0, speed_m_s: 0.0306245, curvature_1_m: -74.0091, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0216504, curvature_1_m: -78.8862, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0265855, curvature_1_m: 82.5414, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -225.0, speed_m_s: 0.035698, curvature_1_m: 75.8516, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0459979, curvature_1_m: 68.1447, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -175.0, speed_m_s: 0.0573861, curvature_1_m: 60.7874, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0638134, curvature_1_m: 47.7206, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -125.0, speed_m_s: 0.059154, curvature_1_m: 31.9819, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0404223, curvature_1_m: 18.2171, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -75.0, speed_m_s: 0.0380175, curvature_1_m: 10.178, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0466576, curvature_1_m: 5.77999, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -25.0, speed_m_s: 0.0531053, curvature_1_m: 2.233, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0596335, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 25.0, speed_m_s: 0.0531053, curvature_1_m: -2.233, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0466576, curvature_1_m: -5.77999, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 75.0, speed_m_s: 0.0380175, curvature_1_m: -10.178, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0404223, curvature_1_m: -18.2171, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 125.0, speed_m_s: 0.059154, curvature_1_m: -31.9819, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0638134, curvature_1_m: -47.7206, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 175.0, speed_m_s: 0.0573861, curvature_1_m: -60.7874, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0459979, curvature_1_m: -68.1447, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 225.0, speed_m_s: 0.035698, curvature_1_m: -75.8516, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0265855, curvature_1_m: -82.5414, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0313196, curvature_1_m: 84.562, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -225.0, speed_m_s: 0.0405831, curvature_1_m: 76.8404, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0511394, curvature_1_m: 68.7153, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -175.0, speed_m_s: 0.0629738, curvature_1_m: 60.9065, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0692975, curvature_1_m: 47.486, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -125.0, speed_m_s: 0.0636016, curvature_1_m: 32.3757, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0635625, curvature_1_m: 24.6407, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -75.0, speed_m_s: 0.0658252, curvature_1_m: 16.9079, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0518241, curvature_1_m: 3.32999, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -25.0, speed_m_s: 0.0593826, curvature_1_m: 0.8806, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0612896, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 25.0, speed_m_s: 0.0593826, curvature_1_m: -0.8806, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0518241, curvature_1_m: -3.32999, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 75.0, speed_m_s: 0.0658252, curvature_1_m: -16.9079, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0635625, curvature_1_m: -24.6407, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 125.0, speed_m_s: 0.0636016, curvature_1_m: -32.3757, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0692975, curvature_1_m: -47.486, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 175.0, speed_m_s: 0.0629738, curvature_1_m: -60.9065, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0511394, curvature_1_m: -68.7153, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 225.0, speed_m_s: 0.0405831, curvature_1_m: -76.8404, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0313196, curvature_1_m: -84.562, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0358322, curvature_1_m: 85.7404, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -225.0, speed_m_s: 0.0452488, curvature_1_m: 77.4358, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0560936, curvature_1_m: 68.9527, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -175.0, speed_m_s: 0.068379, curvature_1_m: 60.7845, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0820445, curvature_1_m: 52.6702, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -125.0, speed_m_s: 0.0689175, curvature_1_m: 32.3083, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0705199, curvature_1_m: 24.4501, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -75.0, speed_m_s: 0.061911, curvature_1_m: 11.8365, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0569085, curvature_1_m: 1.81835, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -25.0, speed_m_s: 0.0645304, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0658364, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 25.0, speed_m_s: 0.0645304, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0569085, curvature_1_m: -1.81835, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 75.0, speed_m_s: 0.061911, curvature_1_m: -11.8365, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0705199, curvature_1_m: -24.4501, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 125.0, speed_m_s: 0.0689175, curvature_1_m: -32.3083, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0820445, curvature_1_m: -52.6702, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 175.0, speed_m_s: 0.068379, curvature_1_m: -60.7845, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0560936, curvature_1_m: -68.9527, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 225.0, speed_m_s: 0.0452488, curvature_1_m: -77.4358, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0358322, curvature_1_m: -85.7404, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0401472, curvature_1_m: 86.3326, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -225.0, speed_m_s: 0.0497165, curvature_1_m: 77.7255, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0608641, curvature_1_m: 68.9454, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -175.0, speed_m_s: 0.0735992, curvature_1_m: 60.477, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0878736, curvature_1_m: 52.1271, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -125.0, speed_m_s: 0.0701197, curvature_1_m: 30.7217, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0719206, curvature_1_m: 22.0609, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -75.0, speed_m_s: 0.0756562, curvature_1_m: 14.0247, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.0779412, curvature_1_m: 5.56495, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -25.0, speed_m_s: 0.0656122, curvature_1_m: -1.19204, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.0664419, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 25.0, speed_m_s: 0.0656122, curvature_1_m: 1.19204, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.0779412, curvature_1_m: -5.56495, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 75.0, speed_m_s: 0.0756562, curvature_1_m: -14.0247, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0719206, curvature_1_m: -22.0609, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 125.0, speed_m_s: 0.0701197, curvature_1_m: -30.7217, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0878736, curvature_1_m: -52.1271, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 175.0, speed_m_s: 0.0735992, curvature_1_m: -60.477, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0608641, curvature_1_m: -68.9454, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 225.0, speed_m_s: 0.0497165, curvature_1_m: -77.7255, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0401472, curvature_1_m: -86.3326, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0442802, curvature_1_m: 86.5404, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -225.0, speed_m_s: 0.0539964, curvature_1_m: 77.7854, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0654525, curvature_1_m: 68.7505, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -175.0, speed_m_s: 0.0786335, curvature_1_m: 60.0189, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0935133, curvature_1_m: 51.4682, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -125.0, speed_m_s: 0.0784135, curvature_1_m: 31.2955, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0784441, curvature_1_m: 21.5357, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -75.0, speed_m_s: 0.0848629, curvature_1_m: 13.9725, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.0886581, curvature_1_m: 5.97217, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -25.0, speed_m_s: 0.0855725, curvature_1_m: 0.630495, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.0860164, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 25.0, speed_m_s: 0.0855725, curvature_1_m: -0.630495, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.0886581, curvature_1_m: -5.97217, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 75.0, speed_m_s: 0.0848629, curvature_1_m: -13.9725, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0784441, curvature_1_m: -21.5357, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 125.0, speed_m_s: 0.0784135, curvature_1_m: -31.2955, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0935133, curvature_1_m: -51.4682, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 175.0, speed_m_s: 0.0786335, curvature_1_m: -60.0189, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0654525, curvature_1_m: -68.7505, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 225.0, speed_m_s: 0.0539964, curvature_1_m: -77.7854, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0442802, curvature_1_m: -86.5404, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0482154, curvature_1_m: 86.5783, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -225.0, speed_m_s: 0.0580922, curvature_1_m: 77.6706, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0698593, curvature_1_m: 68.4051, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -175.0, speed_m_s: 0.0834821, curvature_1_m: 59.4336, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0989492, curvature_1_m: 50.7066, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -125.0, speed_m_s: 0.0854528, curvature_1_m: 31.2611, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0858548, curvature_1_m: 20.7552, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -75.0, speed_m_s: 0.0868831, curvature_1_m: 11.0438, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.098555, curvature_1_m: 6.17129, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -25.0, speed_m_s: 0.098286, curvature_1_m: 1.08566, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.0993095, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 25.0, speed_m_s: 0.098286, curvature_1_m: -1.08566, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.098555, curvature_1_m: -6.17129, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 75.0, speed_m_s: 0.0868831, curvature_1_m: -11.0438, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0858548, curvature_1_m: -20.7552, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 125.0, speed_m_s: 0.0854528, curvature_1_m: -31.2611, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0989492, curvature_1_m: -50.7066, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 175.0, speed_m_s: 0.0834821, curvature_1_m: -59.4336, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0698593, curvature_1_m: -68.4051, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 225.0, speed_m_s: 0.0580922, curvature_1_m: -77.6706, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0482154, curvature_1_m: -86.5783, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0519583, curvature_1_m: 86.4904, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -225.0, speed_m_s: 0.0620057, curvature_1_m: 77.4182, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0740841, curvature_1_m: 67.9353, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -175.0, speed_m_s: 0.0881441, curvature_1_m: 58.7378, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.104175, curvature_1_m: 49.8506, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -125.0, speed_m_s: 0.0922955, curvature_1_m: 30.7395, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.0960177, curvature_1_m: 20.8162, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -75.0, speed_m_s: 0.101304, curvature_1_m: 12.3981, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.101662, curvature_1_m: 4.01471, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -25.0, speed_m_s: 0.108736, curvature_1_m: 1.30597, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.109688, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 25.0, speed_m_s: 0.108736, curvature_1_m: -1.30597, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.101662, curvature_1_m: -4.01471, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 75.0, speed_m_s: 0.101304, curvature_1_m: -12.3981, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.0960177, curvature_1_m: -20.8162, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 125.0, speed_m_s: 0.0922955, curvature_1_m: -30.7395, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.104175, curvature_1_m: -49.8506, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 175.0, speed_m_s: 0.0881441, curvature_1_m: -58.7378, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0740841, curvature_1_m: -67.9353, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 225.0, speed_m_s: 0.0620057, curvature_1_m: -77.4182, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0519583, curvature_1_m: -86.4904, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0555135, curvature_1_m: 86.2984, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -225.0, speed_m_s: 0.065737, curvature_1_m: 77.0524, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0781255, curvature_1_m: 67.3582, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -175.0, speed_m_s: 0.0926186, curvature_1_m: 57.9429, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.109195, curvature_1_m: 48.902, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -125.0, speed_m_s: 0.107168, curvature_1_m: 32.9701, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.0998142, curvature_1_m: 18.2778, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -75.0, speed_m_s: 0.104976, curvature_1_m: 9.97474, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.117795, curvature_1_m: 5.39507, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -25.0, speed_m_s: 0.109732, curvature_1_m: 0.365823, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.110486, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 25.0, speed_m_s: 0.109732, curvature_1_m: -0.365823, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.117795, curvature_1_m: -5.39507, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 75.0, speed_m_s: 0.104976, curvature_1_m: -9.97474, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.0998142, curvature_1_m: -18.2778, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 125.0, speed_m_s: 0.107168, curvature_1_m: -32.9701, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.109195, curvature_1_m: -48.902, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 175.0, speed_m_s: 0.0926186, curvature_1_m: -57.9429, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0781255, curvature_1_m: -67.3582, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 225.0, speed_m_s: 0.065737, curvature_1_m: -77.0524, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0555135, curvature_1_m: -86.2984, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0588835, curvature_1_m: 86.0189, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -225.0, speed_m_s: 0.0692854, curvature_1_m: 76.5897, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0819812, curvature_1_m: 66.6866, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -175.0, speed_m_s: 0.0969037, curvature_1_m: 57.0581, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.114014, curvature_1_m: 47.8638, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -125.0, speed_m_s: 0.133035, curvature_1_m: 38.7489, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.109675, curvature_1_m: 18.0075, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -75.0, speed_m_s: 0.118452, curvature_1_m: 10.4395, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.121667, curvature_1_m: 3.64512, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -25.0, speed_m_s: 0.129063, curvature_1_m: 1.22436, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.129999, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 25.0, speed_m_s: 0.129063, curvature_1_m: -1.22436, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.121667, curvature_1_m: -3.64512, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 75.0, speed_m_s: 0.118452, curvature_1_m: -10.4395, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.109675, curvature_1_m: -18.0075, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 125.0, speed_m_s: 0.133035, curvature_1_m: -38.7489, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.114014, curvature_1_m: -47.8638, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 175.0, speed_m_s: 0.0969037, curvature_1_m: -57.0581, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0819812, curvature_1_m: -66.6866, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 225.0, speed_m_s: 0.0692854, curvature_1_m: -76.5897, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0588835, curvature_1_m: -86.0189, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 10.2181, speed_m_s: 0.00615796}
  curvature_1_m:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [21.334727370688896, 21.334727370688896, 21.334727370688896, 21.334727370688896, 13.891583795349511, -13.891583795350751,
      -21.334727370690068, -21.334727370690068, -21.334727370690068, -21.334727370690068]
    - [43.049191525786, 43.049191525786, 43.049191525786, 31.206546461410674, 11.22363782680254, -11.22363782680112, -31.206546461408802,
      -43.049191525789496, -43.049191525789496, -43.049191525789496]
    - [70.75832908465638, 70.75832908465638, 60.79357495879582, 27.595074548297404, 4.595646275951225, -4.5956462759522765,
      -27.59507454829709, -60.79357495879423, -70.75832908465665, -70.75832908465665]
    - [88.9674193825204, 82.82580650752894, 63.71688669924302, 22.687686381403708, -6.394884621840902e-13, -6.394884621840902e-13,
      -22.68768638140199, -63.71688669924099, -82.82580650753013, -88.96741938252148]
    - [89.58999187877582, 80.48078153101274, 59.88520206071502, 22.606052839448374, 0.7418848858626035, -0.7418848858646356,
      -22.60605283944654, -59.88520206071584, -80.48078153101113, -89.589991878775]
    - [86.76651484862798, 77.03932347897995, 57.462341743320096, 23.490589058570208, 1.626948587423847, -1.6269485874259217,
      -23.49058905856984, -57.46234174331819, -77.03932347897972, -86.76651484862751]
  speed_m_s:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [-0.0035189486561372552, -0.002234125904563542, 0.008506933656666174, 0.014115215257629876, 0.011285274357241193, 0.011285274357241137,
      0.014115215257629654, 0.00850693365666608, -0.002234125904563551, -0.0035189486561370276]
    - [-0.0006203130943347943, 0.007969760477953045, 0.020929917384146596, 0.019764204147238017, 0.022833653744857643, 0.022833653744857452,
      0.01976420414723777, 0.020929917384146332, 0.007969760477953145, -0.0006203130943346416]
    - [0.014019131521122538, 0.027492215549804064, 0.04408805057297145, 0.03660925160394771, 0.03729383566076308, 0.03729383566076252,
      0.03660925160394761, 0.04408805057297118, 0.027492215549804126, 0.014019131521122889]
    - [0.03617777099656949, 0.051245464892257515, 0.072629299797501, 0.07015623610858399, 0.06744195215344458, 0.06744195215344428,
      0.0701562361085839, 0.07262929979750078, 0.05124546489225758, 0.036177770996569776]
    - [0.05114212721241738, 0.06661727033429873, 0.09013637337711783, 0.09926665787247557, 0.10445460026017934, 0.10445460026017896,
      0.0992666578724752, 0.09013637337711791, 0.06661727033429878, 0.05114212721241734]
    - [0.05776968370516543, 0.07392239192267115, 0.10056721982373315, 0.11852461024482111, 0.12768914980298224, 0.12768914980298154,
      0.11852461024482029, 0.10056721982373315, 0.07392239192267147, 0.05776968370516535]
  residuals:
    curvature_1_m: [null, null, -32.39, -21.33, -6.318, 10.51, 7.226, 12.53, 16.19, 1.157, 6.167e-13, -1.157, -16.19, -12.53,
      -7.226, -10.51, 6.318, 21.33, 32.39, null, null, null, -44.52, -32.13, -14.04, 6.595, 12.38, 4.177, 9.436, 2.081, 8.858,
      5.539e-14, -8.858, -2.081, -9.436, -4.177, -12.38, -6.595, 14.04, 32.13, 44.52, null, -53.93, -42.26, -22.63, 1.298,
      9.071, 2.047, 0.5333, -0.444, -8.436, 4.552, -1.847e-13, -4.552, 8.436, 0.444, -0.5333, -2.047, -9.071, -1.298, 22.63,
      42.26, 53.93, -52.35, -31.46, -4.021, 5.567, 9.36, -4.107, -0.5469, 2.652, -1.216, -1.074, -1.906e-13, 1.074, 1.216,
      -2.652, 0.5469, 4.107, -9.36, -5.567, 4.021, 31.46, 52.35, -39.83, -8.673, 2.546, 5.934, 8.872, -5.052, -1.462, 4.367,
      -0.2929, -1.457, -5.242e-14, 1.457, 0.2929, -4.367, 1.462, 5.052, -8.872, -5.934, -2.546, 8.673, 39.83, -12.27, 0.6846,
      3.843, 5.518, 8.272, -8.558, -2.979, 4.119, -0.333, -3.206, 1.432e-13, 3.206, 0.333, -4.119, 2.979, 8.558, -8.272, -5.518,
      -3.843, -0.6846, 12.27, 1.008, 2.813, 3.073, 4.739, 7.677, -8.981, -4.445, -0.1412, 3.088, 2.077, 3.122e-13, -2.077,
      -3.088, 0.1412, 4.445, 8.981, -7.677, -4.739, -3.073, -2.813, -1.008, 3.79, 2.676, 2.095, 3.897, 7.126, -9.015, -5.432,
      -4.018, -1.667, 0.187, 4.295e-13, -0.187, 1.667, 4.018, 5.432, 9.015, -7.126, -3.897, -2.095, -2.676, -3.79, 3.525,
      1.553, 1.102, 3.155, 1.063, -3.27, -6.418, -5.494, -2.819, -1.335, 5.101e-13, 1.335, 2.819, 5.494, 6.418, 3.27, -1.063,
      -3.155, -1.102, -1.553, -3.525, 2.339, 0.3088, 0.2703, 2.574, 0.7072, -2.56, 0.6007, 1.937, -4.64, -2.311, 5.679e-13,
      2.311, 4.64, -1.937, -0.6007, 2.56, -0.7072, -2.574, -0.2703, -0.3088, -2.339, 0.9855, -0.6748, -0.3383, 2.158, 6.0,
      -2.248, 0.9393, -2.567, -5.664, -2.905, 6.174e-13, 2.905, 5.664, 2.567, -0.9393, 2.248, -6.0, -2.158, 0.3383, 0.6748,
      -0.9855, -0.3201, -1.387, -0.725, 1.878, 5.727, -3.443, -1.018, 0.03626, -1.58, -3.904, 6.733e-13, 3.904, 1.58, -0.03626,
      1.018, 3.443, -5.727, -1.878, 0.725, 1.387, 0.3201, -1.397, -1.806, -0.897, 1.707, 5.451, -2.499, -1.228, 0.2376, -0.9886,
      -1.983, 7.416e-13, 1.983, 0.9886, -0.2376, 1.228, 2.499, -5.451, -1.707, 0.897, 1.806, 1.397, -2.023, -1.889, -0.8426,
      1.641, 5.158, -2.2, -1.818, -2.596, -0.7512, -1.517, 8.15e-13, 1.517, 0.7512, 2.596, 1.818, 2.2, -5.158, -1.641, 0.8426,
      1.889, 2.023, -2.143, -1.608, -0.5576, 1.669, 4.837, -2.44, -1.693, -1.302, -3.007, -1.367, 8.857e-13, 1.367, 3.007,
      1.302, 1.693, 2.44, -4.837, -1.669, 0.5576, 1.608, 2.143, -1.727, -0.9511, -0.04709, 1.779, 4.466, 0.007948, -4.298,
      -3.937, -1.857, -2.453, 9.454e-13, 2.453, 1.857, 3.937, 4.298, -0.007948, -4.466, -1.779, 0.04709, 0.9511, 1.727, -0.7476,
      0.08957, 0.6796, 1.952, 4.027, 5.926, -4.771, -3.831, -3.959, -1.809, 9.862e-13, 1.809, 3.959, 3.831, 4.771, -5.926,
      -4.027, -1.952, -0.6796, -0.08957, 0.7476]
    speed_m_s: [0.003717, 0.001219, -0.00185, -0.001873, 0.003255, 0.00959, 0.001725, -0.002241, -0.003224, -0.00151, -0.001937,
      -0.00151, -0.003224, -0.002241, 0.001725, 0.00959, 0.003255, -0.001873, -0.00185, 0.001219, 0.003717, 0.001921, -0.002294,
      -0.003556, -4.707e-05, 0.005706, 0.01324, -0.0008654, -0.004716, -0.00417, 0.006882, 0.003129, 0.006882, -0.00417, -0.004716,
      -0.0008654, 0.01324, 0.005706, -4.707e-05, -0.003556, -0.002294, 0.001921, 0.0003277, -0.003749, -0.003131, 0.0006641,
      0.007835, 0.003435, -0.005452, -0.001424, -0.0003296, 0.01067, 0.006253, 0.01067, -0.0003296, -0.001424, -0.005452,
      0.003435, 0.007835, 0.0006641, -0.003131, -0.003749, 0.0003277, -0.0003426, -0.003825, -0.003347, 0.001501, 0.009498,
      -0.00295, -0.00681, -0.002157, -0.0004305, -0.001314, 0.009935, -0.001314, -0.0004305, -0.002157, -0.00681, -0.00295,
      0.009498, 0.001501, -0.003347, -0.003825, -0.0003426, -0.0003999, -0.004301, -0.003055, 0.002287, 0.01095, -0.002529,
      -0.008167, -0.0006127, -0.001497, 0.0003417, -0.002505, 0.0003417, -0.001497, -0.0006127, -0.008167, -0.002529, 0.01095,
      0.002287, -0.003055, -0.004301, -0.0003999, -0.0008322, -0.003971, -0.002677, 0.002876, 0.01218, -0.008636, -0.00961,
      -0.002235, -0.002726, 0.00128, 0.004011, 0.00128, -0.002726, -0.002235, -0.00961, -0.008636, 0.01218, 0.002876, -0.002677,
      -0.003971, -0.0008322, -0.0001899, -0.00343, -0.002232, 0.003383, 0.01319, -0.008807, -0.01107, -0.009078, 0.01066,
      0.01437, 0.002999, 0.01437, 0.01066, -0.009078, -0.01107, -0.008807, 0.01319, 0.003383, -0.002232, -0.00343, -0.0001899,
      0.0006944, -0.002937, -0.001909, 0.003803, 0.014, -0.008504, -0.0124, -0.01497, -0.007489, 0.0126, 0.01398, 0.0126,
      -0.007489, -0.01497, -0.0124, -0.008504, 0.014, 0.003803, -0.001909, -0.002937, 0.0006944, 0.001477, -0.002501, -0.001657,
      0.004116, 0.00854, 0.004108, -0.01373, -0.01555, -0.006618, -3.875e-05, 0.006532, -3.875e-05, -0.006618, -0.01555, -0.01373,
      0.004108, 0.00854, 0.004116, -0.001657, -0.002501, 0.001477, 0.00205, -0.002173, -0.001497, 0.004297, 0.008221, 0.002428,
      0.003082, 0.005853, -0.007852, -0.00014, 0.001818, -0.00014, -0.007852, 0.005853, 0.003082, 0.002428, 0.008221, 0.004297,
      -0.001497, -0.002173, 0.00205, 0.002392, -0.002007, -0.001453, 0.004321, 0.01509, 0.001401, 0.003347, -0.004961, -0.009769,
      -0.002039, -0.000697, -0.002039, -0.009769, -0.004961, 0.003347, 0.001401, 0.01509, 0.004321, -0.001453, -0.002007,
      0.002392, 0.002527, -0.002004, -0.001549, 0.00416, 0.01493, -0.00398, -0.002344, 0.001333, 0.003579, -0.008773, -0.00795,
      -0.008773, 0.003579, 0.001333, -0.002344, -0.00398, 0.01493, 0.00416, -0.001549, -0.002004, 0.002527, 0.002484, -0.002167,
      -0.001814, 0.003772, 0.01444, -0.002562, -0.003366, 0.002471, 0.005858, 0.002529, 0.002892, 0.002529, 0.005858, 0.002471,
      -0.003366, -0.002562, 0.01444, 0.003772, -0.001814, -0.002167, 0.002484, 0.00228, -0.002488, -0.002282, 0.00309, 0.01351,
      -0.002786, -0.004047, -0.004264, 0.006514, 0.005707, 0.006551, 0.005707, 0.006514, -0.004264, -0.004047, -0.002786,
      0.01351, 0.00309, -0.002282, -0.002488, 0.00228, 0.001958, -0.002965, -0.002988, 0.002045, 0.01205, -0.003696, -0.002612,
      0.0006404, -0.0004709, 0.005715, 0.00637, 0.005715, -0.0004709, 0.0006404, -0.002612, -0.003696, 0.01205, 0.002045,
      -0.002988, -0.002965, 0.001958, 0.001556, -0.003592, -0.003969, 0.0005666, 0.009954, 0.002836, -0.008275, -0.006036,
      0.004671, -0.004668, -0.00434, -0.004668, 0.004671, -0.006036, -0.008275, 0.002836, 0.009954, 0.0005666, -0.003969,
      -0.003592, 0.001556, 0.001114, -0.004369, -0.005261, -0.001416, 0.00715, 0.01968, -0.008697, -0.003814, -0.003396, 0.002317,
      0.002691, 0.002317, -0.003396, -0.003814, -0.008697, 0.01968, 0.00715, -0.001416, -0.005261, -0.004369, 0.001114]
