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
  bias_v: [-250.0, -225.0, -200.0, -175.0, -150.0, -125.0, -100.0, -75.0, -50.0, -25.0, 0.0, 25.0, 50.0, 75.0, 100.0, 125.0,
    150.0, 175.0, 200.0, 225.0, 250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 1
  run_time_s: 117.6
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.000142447, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -225.0, speed_m_s: 0.000955109, curvature_1_m: 95.3918, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.00240991, curvature_1_m: 42.0445, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -175.0, speed_m_s: 0.00577973, curvature_1_m: 11.4633, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.01158, curvature_1_m: 27.5773, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -125.0, speed_m_s: 0.019972, curvature_1_m: 44.2671, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0210076, curvature_1_m: 52.6665, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -75.0, speed_m_s: 0.0153886, curvature_1_m: 32.1376, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.0126287, curvature_1_m: 26.4483, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -25.0, speed_m_s: 0.0117145, curvature_1_m: 13.1595, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.00936789, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 25.0, speed_m_s: 0.0117145, curvature_1_m: -13.1595, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.0126287, curvature_1_m: -26.4483, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 75.0, speed_m_s: 0.0153886, curvature_1_m: -32.1376, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0210076, curvature_1_m: -52.6665, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 125.0, speed_m_s: 0.019972, curvature_1_m: -44.2671, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.01158, curvature_1_m: -27.5773, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 175.0, speed_m_s: 0.00577973, curvature_1_m: -11.4633, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.00240991, curvature_1_m: -42.0445, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 225.0, speed_m_s: 0.000955109, curvature_1_m: -95.3918, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.000142447, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.00144546, curvature_1_m: 95.3543, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -225.0, speed_m_s: 0.0030554, curvature_1_m: 45.8415, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00656259, curvature_1_m: 15.6135, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -175.0, speed_m_s: 0.0101046, curvature_1_m: 30.8584, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.020781, curvature_1_m: 41.8549, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -125.0, speed_m_s: 0.025918, curvature_1_m: 59.3391, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0187229, curvature_1_m: 39.1306, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -75.0, speed_m_s: 0.0173685, curvature_1_m: 33.7407, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0146549, curvature_1_m: 36.1804, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -25.0, speed_m_s: 0.0148552, curvature_1_m: 8.64927, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.017062, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 25.0, speed_m_s: 0.0148552, curvature_1_m: -8.64927, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0146549, curvature_1_m: -36.1804, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 75.0, speed_m_s: 0.0173685, curvature_1_m: -33.7407, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0187229, curvature_1_m: -39.1306, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 125.0, speed_m_s: 0.025918, curvature_1_m: -59.3391, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.020781, curvature_1_m: -41.8549, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 175.0, speed_m_s: 0.0101046, curvature_1_m: -30.8584, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00656259, curvature_1_m: -15.6135, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 225.0, speed_m_s: 0.0030554, curvature_1_m: -45.8415, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.00144546, curvature_1_m: -95.3543, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00339413, curvature_1_m: 52.5377, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -225.0, speed_m_s: 0.00674919, curvature_1_m: 22.43, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.00912243, curvature_1_m: 32.7043, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -175.0, speed_m_s: 0.0190221, curvature_1_m: 47.4535, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0267474, curvature_1_m: 59.8963, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -125.0, speed_m_s: 0.0317089, curvature_1_m: 65.8691, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0217643, curvature_1_m: 39.6909, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -75.0, speed_m_s: 0.0196666, curvature_1_m: 32.6846, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0171674, curvature_1_m: 32.689, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -25.0, speed_m_s: 0.0163673, curvature_1_m: 3.72861, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0272341, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 25.0, speed_m_s: 0.0163673, curvature_1_m: -3.72861, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0171674, curvature_1_m: -32.689, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 75.0, speed_m_s: 0.0196666, curvature_1_m: -32.6846, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0217643, curvature_1_m: -39.6909, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 125.0, speed_m_s: 0.0317089, curvature_1_m: -65.8691, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0267474, curvature_1_m: -59.8963, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 175.0, speed_m_s: 0.0190221, curvature_1_m: -47.4535, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.00912243, curvature_1_m: -32.7043, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 225.0, speed_m_s: 0.00674919, curvature_1_m: -22.43, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00339413, curvature_1_m: -52.5377, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.0065755, curvature_1_m: 28.8907, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -225.0, speed_m_s: 0.0100691, curvature_1_m: 35.5755, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0158179, curvature_1_m: 54.3362, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -175.0, speed_m_s: 0.0254603, curvature_1_m: 57.2308, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0339865, curvature_1_m: 68.2195, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -125.0, speed_m_s: 0.0375603, curvature_1_m: 68.97, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0253558, curvature_1_m: 38.1442, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -75.0, speed_m_s: 0.0223353, curvature_1_m: 30.2908, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0203402, curvature_1_m: 28.2129, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -25.0, speed_m_s: 0.0172144, curvature_1_m: 22.5602, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0165101, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 25.0, speed_m_s: 0.0172144, curvature_1_m: -22.5602, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0203402, curvature_1_m: -28.2129, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 75.0, speed_m_s: 0.0223353, curvature_1_m: -30.2908, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0253558, curvature_1_m: -38.1442, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 125.0, speed_m_s: 0.0375603, curvature_1_m: -68.97, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0339865, curvature_1_m: -68.2195, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 175.0, speed_m_s: 0.0254603, curvature_1_m: -57.2308, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0158179, curvature_1_m: -54.3362, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 225.0, speed_m_s: 0.0100691, curvature_1_m: -35.5755, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.0065755, curvature_1_m: -28.8907, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.010085, curvature_1_m: 37.2077, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -225.0, speed_m_s: 0.0111603, curvature_1_m: 64.8695, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0218866, curvature_1_m: 65.6903, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -175.0, speed_m_s: 0.0318478, curvature_1_m: 63.6973, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0408577, curvature_1_m: 72.1048, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -125.0, speed_m_s: 0.0380674, curvature_1_m: 45.3165, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0295652, curvature_1_m: 36.326, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -75.0, speed_m_s: 0.0255017, curvature_1_m: 27.2191, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0241515, curvature_1_m: 23.8691, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -25.0, speed_m_s: 0.0219473, curvature_1_m: 17.4568, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0217492, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 25.0, speed_m_s: 0.0219473, curvature_1_m: -17.4568, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0241515, curvature_1_m: -23.8691, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 75.0, speed_m_s: 0.0255017, curvature_1_m: -27.2191, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0295652, curvature_1_m: -36.326, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 125.0, speed_m_s: 0.0380674, curvature_1_m: -45.3165, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0408577, curvature_1_m: -72.1048, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 175.0, speed_m_s: 0.0318478, curvature_1_m: -63.6973, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0218866, curvature_1_m: -65.6903, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 225.0, speed_m_s: 0.0111603, curvature_1_m: -64.8695, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.010085, curvature_1_m: -37.2077, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.0125643, curvature_1_m: 58.7934, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -225.0, speed_m_s: 0.0166066, curvature_1_m: 79.5473, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0279378, curvature_1_m: 70.344, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -175.0, speed_m_s: 0.0380508, curvature_1_m: 67.8367, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0475011, curvature_1_m: 75.2327, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -125.0, speed_m_s: 0.042577, curvature_1_m: 39.5856, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0353877, curvature_1_m: 33.3291, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -75.0, speed_m_s: 0.0290944, curvature_1_m: 24.1054, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0287964, curvature_1_m: 20.01, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -25.0, speed_m_s: 0.0273648, curvature_1_m: 13.2139, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0270653, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 25.0, speed_m_s: 0.0273648, curvature_1_m: -13.2139, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0287964, curvature_1_m: -20.01, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 75.0, speed_m_s: 0.0290944, curvature_1_m: -24.1054, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0353877, curvature_1_m: -33.3291, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 125.0, speed_m_s: 0.042577, curvature_1_m: -39.5856, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0475011, curvature_1_m: -75.2327, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 175.0, speed_m_s: 0.0380508, curvature_1_m: -67.8367, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0279378, curvature_1_m: -70.344, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 225.0, speed_m_s: 0.0166066, curvature_1_m: -79.5473, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.0125643, curvature_1_m: -58.7934, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0144555, curvature_1_m: 86.8362, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -225.0, speed_m_s: 0.0226549, curvature_1_m: 82.8264, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0335199, curvature_1_m: 74.9741, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -175.0, speed_m_s: 0.0441572, curvature_1_m: 70.5964, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0538037, curvature_1_m: 76.7491, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -125.0, speed_m_s: 0.0520331, curvature_1_m: 41.2703, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0427334, curvature_1_m: 31.55, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -75.0, speed_m_s: 0.0334405, curvature_1_m: 21.232, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0406798, curvature_1_m: 16.1103, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -25.0, speed_m_s: 0.037428, curvature_1_m: 9.21616, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0364095, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 25.0, speed_m_s: 0.037428, curvature_1_m: -9.21616, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0406798, curvature_1_m: -16.1103, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 75.0, speed_m_s: 0.0334405, curvature_1_m: -21.232, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0427334, curvature_1_m: -31.55, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 125.0, speed_m_s: 0.0520331, curvature_1_m: -41.2703, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0538037, curvature_1_m: -76.7491, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 175.0, speed_m_s: 0.0441572, curvature_1_m: -70.5964, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0335199, curvature_1_m: -74.9741, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 225.0, speed_m_s: 0.0226549, curvature_1_m: -82.8264, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0144555, curvature_1_m: -86.8362, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0176186, curvature_1_m: 98.0918, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -225.0, speed_m_s: 0.0283016, curvature_1_m: 84.1096, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0386121, curvature_1_m: 78.7037, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -175.0, speed_m_s: 0.050358, curvature_1_m: 71.9736, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0600697, curvature_1_m: 76.9715, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -125.0, speed_m_s: 0.0626023, curvature_1_m: 43.3796, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0513075, curvature_1_m: 29.868, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -75.0, speed_m_s: 0.0422347, curvature_1_m: 18.0925, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0444152, curvature_1_m: 13.5973, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -25.0, speed_m_s: 0.0478806, curvature_1_m: 6.66397, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0480441, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 25.0, speed_m_s: 0.0478806, curvature_1_m: -6.66397, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0444152, curvature_1_m: -13.5973, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 75.0, speed_m_s: 0.0422347, curvature_1_m: -18.0925, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0513075, curvature_1_m: -29.868, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 125.0, speed_m_s: 0.0626023, curvature_1_m: -43.3796, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0600697, curvature_1_m: -76.9715, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 175.0, speed_m_s: 0.050358, curvature_1_m: -71.9736, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0386121, curvature_1_m: -78.7037, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 225.0, speed_m_s: 0.0283016, curvature_1_m: -84.1096, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0176186, curvature_1_m: -98.0918, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0211268, curvature_1_m: 101.695, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -225.0, speed_m_s: 0.0333252, curvature_1_m: 86.3048, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0443311, curvature_1_m: 79.6507, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -175.0, speed_m_s: 0.0562926, curvature_1_m: 72.9482, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0658623, curvature_1_m: 77.9171, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -125.0, speed_m_s: 0.0752846, curvature_1_m: 40.3357, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0611713, curvature_1_m: 29.0711, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -75.0, speed_m_s: 0.050069, curvature_1_m: 15.765, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0541391, curvature_1_m: 11.1362, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -25.0, speed_m_s: 0.0561502, curvature_1_m: 5.45241, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0585189, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 25.0, speed_m_s: 0.0561502, curvature_1_m: -5.45241, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0541391, curvature_1_m: -11.1362, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 75.0, speed_m_s: 0.050069, curvature_1_m: -15.765, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0611713, curvature_1_m: -29.0711, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 125.0, speed_m_s: 0.0752846, curvature_1_m: -40.3357, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0658623, curvature_1_m: -77.9171, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 175.0, speed_m_s: 0.0562926, curvature_1_m: -72.9482, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0443311, curvature_1_m: -79.6507, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 225.0, speed_m_s: 0.0333252, curvature_1_m: -86.3048, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0211268, curvature_1_m: -101.695, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0260528, curvature_1_m: 101.109, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -225.0, speed_m_s: 0.0383385, curvature_1_m: 87.8849, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0495496, curvature_1_m: 80.5581, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -175.0, speed_m_s: 0.0615924, curvature_1_m: 73.5664, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0718465, curvature_1_m: 77.4447, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -125.0, speed_m_s: 0.079983, curvature_1_m: 43.8181, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0723223, curvature_1_m: 28.4938, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -75.0, speed_m_s: 0.0565889, curvature_1_m: 13.7194, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0619117, curvature_1_m: 9.17382, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -25.0, speed_m_s: 0.0645471, curvature_1_m: 4.51741, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0646751, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 25.0, speed_m_s: 0.0645471, curvature_1_m: -4.51741, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0619117, curvature_1_m: -9.17382, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 75.0, speed_m_s: 0.0565889, curvature_1_m: -13.7194, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0723223, curvature_1_m: -28.4938, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 125.0, speed_m_s: 0.079983, curvature_1_m: -43.8181, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0718465, curvature_1_m: -77.4447, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 175.0, speed_m_s: 0.0615924, curvature_1_m: -73.5664, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0495496, curvature_1_m: -80.5581, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 225.0, speed_m_s: 0.0383385, curvature_1_m: -87.8849, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0260528, curvature_1_m: -101.109, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0315832, curvature_1_m: 98.5265, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -225.0, speed_m_s: 0.0430152, curvature_1_m: 89.1079, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0541067, curvature_1_m: 81.6449, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -175.0, speed_m_s: 0.0669341, curvature_1_m: 73.8532, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0774911, curvature_1_m: 77.9143, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -125.0, speed_m_s: 0.084285, curvature_1_m: 43.002, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0832754, curvature_1_m: 20.8484, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -75.0, speed_m_s: 0.0620302, curvature_1_m: 11.6128, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0694822, curvature_1_m: 7.25279, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -25.0, speed_m_s: 0.0715957, curvature_1_m: 3.75451, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.071938, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 25.0, speed_m_s: 0.0715957, curvature_1_m: -3.75451, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0694822, curvature_1_m: -7.25279, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 75.0, speed_m_s: 0.0620302, curvature_1_m: -11.6128, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0832754, curvature_1_m: -20.8484, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 125.0, speed_m_s: 0.084285, curvature_1_m: -43.002, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0774911, curvature_1_m: -77.9143, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 175.0, speed_m_s: 0.0669341, curvature_1_m: -73.8532, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0541067, curvature_1_m: -81.6449, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 225.0, speed_m_s: 0.0430152, curvature_1_m: -89.1079, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0315832, curvature_1_m: -98.5265, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0363086, curvature_1_m: 98.0548, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -225.0, speed_m_s: 0.0469205, curvature_1_m: 91.0044, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0588452, curvature_1_m: 81.8213, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -175.0, speed_m_s: 0.0720168, curvature_1_m: 73.4396, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0830797, curvature_1_m: 77.0507, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -125.0, speed_m_s: 0.0846163, curvature_1_m: 70.3148, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.091112, curvature_1_m: 30.4099, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -75.0, speed_m_s: 0.0890944, curvature_1_m: 15.6723, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.0753446, curvature_1_m: 5.56219, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -25.0, speed_m_s: 0.0775018, curvature_1_m: 3.05675, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.0776532, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 25.0, speed_m_s: 0.0775018, curvature_1_m: -3.05675, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.0753446, curvature_1_m: -5.56219, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 75.0, speed_m_s: 0.0890944, curvature_1_m: -15.6723, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.091112, curvature_1_m: -30.4099, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 125.0, speed_m_s: 0.0846163, curvature_1_m: -70.3148, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0830797, curvature_1_m: -77.0507, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 175.0, speed_m_s: 0.0720168, curvature_1_m: -73.4396, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0588452, curvature_1_m: -81.8213, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 225.0, speed_m_s: 0.0469205, curvature_1_m: -91.0044, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0363086, curvature_1_m: -98.0548, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0400435, curvature_1_m: 100.201, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -225.0, speed_m_s: 0.0514266, curvature_1_m: 90.5813, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0635003, curvature_1_m: 81.5424, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -175.0, speed_m_s: 0.0768931, curvature_1_m: 72.5405, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0887274, curvature_1_m: 75.5133, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -125.0, speed_m_s: 0.0908469, curvature_1_m: 68.6475, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0957759, curvature_1_m: 28.3542, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -75.0, speed_m_s: 0.0964746, curvature_1_m: 18.4724, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.0990733, curvature_1_m: 9.06907, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -25.0, speed_m_s: 0.100288, curvature_1_m: 4.64656, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.1015, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 25.0, speed_m_s: 0.100288, curvature_1_m: -4.64656, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.0990733, curvature_1_m: -9.06907, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 75.0, speed_m_s: 0.0964746, curvature_1_m: -18.4724, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0957759, curvature_1_m: -28.3542, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 125.0, speed_m_s: 0.0908469, curvature_1_m: -68.6475, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0887274, curvature_1_m: -75.5133, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 175.0, speed_m_s: 0.0768931, curvature_1_m: -72.5405, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0635003, curvature_1_m: -81.5424, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 225.0, speed_m_s: 0.0514266, curvature_1_m: -90.5813, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0400435, curvature_1_m: -100.201, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0442701, curvature_1_m: 99.6879, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -225.0, speed_m_s: 0.0556856, curvature_1_m: 90.2096, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.067884, curvature_1_m: 81.1353, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -175.0, speed_m_s: 0.0815107, curvature_1_m: 71.6517, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0937126, curvature_1_m: 75.2802, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -125.0, speed_m_s: 0.0965898, curvature_1_m: 67.8605, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.100788, curvature_1_m: 32.4323, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -75.0, speed_m_s: 0.104855, curvature_1_m: 20.0116, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.104446, curvature_1_m: 7.54626, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -25.0, speed_m_s: 0.106178, curvature_1_m: 3.77734, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.106713, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 25.0, speed_m_s: 0.106178, curvature_1_m: -3.77734, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.104446, curvature_1_m: -7.54626, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 75.0, speed_m_s: 0.104855, curvature_1_m: -20.0116, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.100788, curvature_1_m: -32.4323, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 125.0, speed_m_s: 0.0965898, curvature_1_m: -67.8605, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0937126, curvature_1_m: -75.2802, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 175.0, speed_m_s: 0.0815107, curvature_1_m: -71.6517, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.067884, curvature_1_m: -81.1353, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 225.0, speed_m_s: 0.0556856, curvature_1_m: -90.2096, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0442701, curvature_1_m: -99.6879, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.048441, curvature_1_m: 98.6725, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -225.0, speed_m_s: 0.0595301, curvature_1_m: 90.1279, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0718548, curvature_1_m: 80.6962, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -175.0, speed_m_s: 0.0858806, curvature_1_m: 70.7443, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0979365, curvature_1_m: 75.0218, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -125.0, speed_m_s: 0.102813, curvature_1_m: 65.8561, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.105769, curvature_1_m: 37.0181, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -75.0, speed_m_s: 0.1116, curvature_1_m: 17.7313, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.11625, curvature_1_m: 11.4904, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -25.0, speed_m_s: 0.11838, curvature_1_m: 5.60117, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.12059, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 25.0, speed_m_s: 0.11838, curvature_1_m: -5.60117, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.11625, curvature_1_m: -11.4904, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 75.0, speed_m_s: 0.1116, curvature_1_m: -17.7313, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.105769, curvature_1_m: -37.0181, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 125.0, speed_m_s: 0.102813, curvature_1_m: -65.8561, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0979365, curvature_1_m: -75.0218, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 175.0, speed_m_s: 0.0858806, curvature_1_m: -70.7443, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0718548, curvature_1_m: -80.6962, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 225.0, speed_m_s: 0.0595301, curvature_1_m: -90.1279, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.048441, curvature_1_m: -98.6725, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0522479, curvature_1_m: 97.9518, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -225.0, speed_m_s: 0.0632382, curvature_1_m: 89.6366, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0757609, curvature_1_m: 79.8797, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -175.0, speed_m_s: 0.0905621, curvature_1_m: 69.4973, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.103169, curvature_1_m: 72.9439, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -125.0, speed_m_s: 0.108416, curvature_1_m: 64.9127, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.111267, curvature_1_m: 52.256, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -75.0, speed_m_s: 0.118186, curvature_1_m: 20.3041, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.123146, curvature_1_m: 10.0889, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -25.0, speed_m_s: 0.125193, curvature_1_m: 5.04876, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.128692, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 25.0, speed_m_s: 0.125193, curvature_1_m: -5.04876, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.123146, curvature_1_m: -10.0889, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 75.0, speed_m_s: 0.118186, curvature_1_m: -20.3041, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.111267, curvature_1_m: -52.256, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 125.0, speed_m_s: 0.108416, curvature_1_m: -64.9127, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.103169, curvature_1_m: -72.9439, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 175.0, speed_m_s: 0.0905621, curvature_1_m: -69.4973, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0757609, curvature_1_m: -79.8797, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 225.0, speed_m_s: 0.0632382, curvature_1_m: -89.6366, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0522479, curvature_1_m: -97.9518, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0553588, curvature_1_m: 97.9893, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -225.0, speed_m_s: 0.0667541, curvature_1_m: 88.914, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0792808, curvature_1_m: 79.246, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -175.0, speed_m_s: 0.09462, curvature_1_m: 68.2822, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.107982, curvature_1_m: 71.4477, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -125.0, speed_m_s: 0.114367, curvature_1_m: 62.8484, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.118715, curvature_1_m: 50.2227, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -75.0, speed_m_s: 0.124268, curvature_1_m: 35.4003, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.131478, curvature_1_m: 11.4193, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -25.0, speed_m_s: 0.131524, curvature_1_m: 4.47281, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.136043, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 25.0, speed_m_s: 0.131524, curvature_1_m: -4.47281, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.131478, curvature_1_m: -11.4193, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 75.0, speed_m_s: 0.124268, curvature_1_m: -35.4003, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.118715, curvature_1_m: -50.2227, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 125.0, speed_m_s: 0.114367, curvature_1_m: -62.8484, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.107982, curvature_1_m: -71.4477, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 175.0, speed_m_s: 0.09462, curvature_1_m: -68.2822, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0792808, curvature_1_m: -79.246, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 225.0, speed_m_s: 0.066763, curvature_1_m: -88.9058, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0553585, curvature_1_m: -97.9884, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 11.217, speed_m_s: 0.00400692}
  curvature_1_m:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [40.59977614148351, 40.58426641166689, 40.58426641166689, 40.58426641166689, 21.00303217564257, -21.003031222146312,
      -40.58426809643274, -40.58426809643274, -40.58426809643274, -40.59977131749751]
    - [55.39226115861868, 55.39226115861868, 55.39226115861868, 46.83571265471902, 19.797531517015482, -19.797540416009486,
      -46.8357130700262, -55.39222768303347, -55.39222768303347, -55.39222768303347]
    - [83.6017448139751, 81.23349010540248, 72.39888005943742, 37.608703160275184, 9.011497960157861, -9.011508118788292,
      -37.6086874164236, -72.39884061664938, -81.23347789108134, -83.60172640824146]
    - [103.23524384110623, 94.70929147999225, 78.64348163854132, 31.500145154614046, 0.3429312744264479, -0.3429158422389378,
      -31.50012473900994, -78.64355020947391, -94.7095128517609, -103.2354663655554]
    - [101.68686873416291, 92.47598207069422, 78.2541610286288, 40.405530410172446, 4.758930998036448, -4.758914192441367,
      -40.40561473891951, -78.2542888124875, -92.47594374007413, -101.68695286755049]
    - [97.124791647791, 87.03755917738145, 76.89712542778327, 52.72510044798612, 13.376809942322843, -13.376859091654914,
      -52.72537794684988, -76.89665328976187, -87.03496164949371, -97.12285941753629]
  speed_m_s:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [-0.0021360706917517825, -0.0018811976210391795, 0.007727067182109401, 0.016495484971780744, 0.012594688498945072, 0.012594687893887402,
      0.01649548016851033, 0.007727062390673972, -0.001881198354832317, -0.002136077288615798]
    - [0.0013143932348287368, 0.006573170080228313, 0.02142626886474327, 0.022273864057456495, 0.010247578845999054, 0.010247573233136992,
      0.022273858575833333, 0.021426283716991346, 0.006573200705404902, 0.0013144201954637044]
    - [0.011999210031670739, 0.02344302889307618, 0.04578465486991535, 0.04531359293194881, 0.028291281233601046, 0.028291281191608064,
      0.04531361367880852, 0.0457846892225684, 0.02344303510549136, 0.011999245211768067]
    - [0.03104824776403585, 0.045925398163548764, 0.0739367200030079, 0.084986513590489, 0.0760069138200716, 0.07600693814384973,
      0.08498655564070337, 0.07393664750297554, 0.04592516635191338, 0.031048095611927683]
    - [0.04698078017067184, 0.06181332144066674, 0.08932291277134577, 0.11158338996614625, 0.11941374854297768, 0.11941376340367202,
      0.11158333775918744, 0.08932279633121229, 0.061813370205070495, 0.04698069998208001]
    - [0.055057538830512856, 0.07003719059787428, 0.09553491647493675, 0.12069036514921394, 0.1367640686883988, 0.13676400123185745,
      0.12069009477738452, 0.09553549040932226, 0.07003993128156634, 0.0550589133880051]
  residuals:
    curvature_1_m: [null, 54.8, 1.46, -29.12, -12.8, 5.06, 16.42, 1.248, 3.469, 0.74, -4.218e-07, -0.74, -3.469, -1.248, -16.42,
      -5.06, 12.8, 29.12, -1.46, -54.8, null, 46.53, -2.79, -32.58, -16.49, -3.965, 16.26, 0.5827, 1.858, 13.09, -3.592, 1.754e-06,
      3.592, -13.09, -1.858, -0.5827, -16.26, 3.965, 16.49, 32.58, 2.79, -46.53, -4.25, -33.7, -22.25, -5.495, 10.05, 20.46,
      0.3229, 1.053, 10.36, -7.886, 3.064e-06, 7.886, -10.36, -1.053, -0.3229, -20.46, -10.05, 5.495, 22.25, 33.7, 4.25, -35.47,
      -27.45, -6.535, -0.2906, 15.49, 22.42, -0.9375, -0.1849, 7.278, 11.89, 3.604e-06, -11.89, -7.278, 0.1849, 0.9375, -22.42,
      -15.49, 0.2906, 6.535, 27.45, 35.47, -34.21, -4.379, -0.3, 2.482, 17.39, -1.53, -1.741, -1.538, 4.696, 7.903, 3.471e-06,
      -7.903, -4.696, 1.538, 1.741, 1.53, -17.39, -2.482, 0.3, 4.379, 34.21, -19.05, 4.815, 0.005343, 3.662, 19.17, -7.067,
      -3.374, -2.712, 2.717, 4.828, 2.761e-06, -4.828, -2.717, 2.712, 3.374, 7.067, -19.17, -3.662, -0.005346, -4.815, 19.05,
      3.32, 3.408, 1.027, 4.053, 19.71, -5.028, -3.803, -3.753, 0.5715, 1.916, 1.575e-06, -1.916, -0.5715, 3.753, 3.803, 5.028,
      -19.71, -4.053, -1.026, -3.408, -3.32, 9.695, 0.799, 1.834, 3.552, 19.2, -2.583, -4.336, -5.334, -0.4391, 0.299, 6.074e-08,
      -0.299, 0.4391, 5.334, 4.336, 2.583, -19.2, -3.552, -1.834, -0.7989, -9.695, 9.207, -0.1491, 0.4781, 3.061, 19.56, -5.388,
      -4.258, -6.443, -1.701, -0.1558, -1.601e-06, 0.1558, 1.701, 6.443, 4.258, 5.388, -19.56, -3.061, -0.4781, 0.1492, -9.207,
      5.314, -1.009, -0.3636, 2.553, 18.58, -1.841, -4.307, -7.675, -2.817, -0.5409, -3.229e-06, 0.5409, 2.817, 7.675, 4.307,
      1.841, -18.58, -2.553, 0.3637, 1.009, -5.314, 0.2043, -1.569, -0.5392, 1.976, 18.54, -2.843, -11.84, -9.435, -4.295,
      -0.9889, -4.644e-06, 0.9889, 4.295, 9.435, 11.84, 2.843, -18.54, -1.976, 0.5393, 1.569, -0.2042, -2.019, -0.8436, -1.205,
      0.887, 17.08, 23.96, -2.666, -5.563, -5.997, -1.635, -5.657e-06, 1.635, 5.996, 5.563, 2.666, -23.96, -17.08, -0.8869,
      1.205, 0.8437, 2.019, -0.8507, -1.841, -1.939, -0.5555, 14.8, 21.35, -5.7, -3.581, -3.036, -0.3043, -5.674e-06, 0.3043,
      3.036, 3.581, 5.7, -21.35, -14.8, 0.5555, 1.939, 1.841, 0.8508, -1.563, -2.159, -2.399, -1.88, 13.59, 19.09, -3.344,
      -3.648, -5.771, -1.82, -3.466e-06, 1.82, 5.771, 3.648, 3.344, -19.09, -13.59, 1.88, 2.399, 2.159, 1.563, -1.993, -1.525,
      -2.47, -3.136, 12.05, 14.94, -1.379, -8.48, -3.84, -1.108, 2.25e-06, 1.108, 3.84, 8.48, 1.379, -14.94, -12.05, 3.136,
      2.469, 1.525, 1.993, -1.341, -0.6047, -2.476, -4.668, 8.312, 11.07, 10.19, -9.564, -8.191, -3.317, 1.275e-05, 3.317,
      8.191, 9.564, -10.19, -11.07, -8.312, 4.668, 2.475, 0.6036, 1.34, 0.8645, 0.8162, -1.837, -6.125, 4.704, 5.171, 3.274,
      0.6115, -10.88, -6.173, 2.933e-05, 6.173, 10.88, -0.6113, -3.274, -5.171, -4.704, 6.125, 1.836, -0.81, -0.8655]
    speed_m_s: [0.002279, 0.001387, -0.0007936, -0.001579, 0.0006838, 0.006574, 0.006441, 0.0009405, -0.001062, -0.001282,
      -0.003389, -0.001282, -0.001062, 0.0009405, 0.006441, 0.006574, 0.0006838, -0.001579, -0.0007936, 0.001387, 0.002279,
      0.00145, -0.0009411, -0.002444, -0.003483, 0.004116, 0.007806, 0.0007649, 0.0008423, -2.601e-06, 0.001621, 0.004312,
      0.001621, -2.598e-06, 0.0008423, 0.0007649, 0.007806, 0.004116, -0.003483, -0.002444, -0.0009411, 0.00145, 0.0009235,
      -0.001719, -0.00561, -0.000799, 0.004034, 0.008212, -0.0006768, -0.0004119, -0.0002367, 0.0009205, 0.01245, 0.0009205,
      -0.0002367, -0.0004119, -0.0006768, 0.008212, 0.004034, -0.000799, -0.00561, -0.001719, 0.0009235, 0.00134, -0.002889,
      -0.004546, -0.0005603, 0.005028, 0.008148, -0.002464, -0.002526, -0.001311, -0.002119, -0.002038, -0.002119, -0.001311,
      -0.002526, -0.002464, 0.008148, 0.005028, -0.0005603, -0.004546, -0.002889, 0.00134, 0.001851, -0.006279, -0.003993,
      -0.0003003, 0.00554, 0.002346, -0.004334, -0.00513, -0.002969, -0.002645, -0.001987, -0.002645, -0.002969, -0.00513,
      -0.004334, 0.002346, 0.00554, -0.0003003, -0.003993, -0.006279, 0.001851, 0.001151, -0.00528, -0.003324, -0.0001144,
      0.005792, 0.0002942, -0.005095, -0.008052, -0.004735, -0.003557, -0.002974, -0.003557, -0.004735, -0.008052, -0.005095,
      0.0002942, 0.005792, -0.0001144, -0.003324, -0.00528, 0.001151, -0.0002639, -0.00362, -0.002972, 0.0001209, 0.005747,
      0.003068, -0.004649, -0.01073, 6.145e-05, -0.0006083, -0.0007525, -0.0006083, 6.144e-05, -0.01073, -0.004649, 0.003068,
      0.005747, 0.0001209, -0.002972, -0.00362, -0.0002638, -0.0005217, -0.002308, -0.002965, 0.0006033, 0.005743, 0.006896,
      -0.003204, -0.009366, -0.003846, 0.002074, 0.003069, 0.002074, -0.003846, -0.009366, -0.003204, 0.006896, 0.005743,
      0.0006033, -0.002965, -0.002308, -0.0005217, -0.0005609, -0.001587, -0.002206, 0.0009598, 0.005343, 0.01279, -0.0006729,
      -0.009336, -0.002294, 0.001941, 0.005064, 0.001941, -0.002294, -0.009336, -0.0006729, 0.01279, 0.005343, 0.0009598,
      -0.002206, -0.001587, -0.0005609, 0.0006794, -0.0008657, -0.001844, 0.0008091, 0.005213, 0.01067, 0.002964, -0.01097,
      -0.003198, 0.001325, 0.002095, 0.001325, -0.003198, -0.01097, 0.002964, 0.01067, 0.005213, 0.0008091, -0.001844, -0.0008656,
      0.0006794, 0.002374, -0.0004926, -0.002062, 0.0008153, 0.004823, 0.008144, 0.006246, -0.01401, -0.004785, -0.001225,
      -0.0003893, -0.001225, -0.004785, -0.01401, 0.006246, 0.008144, 0.004823, 0.0008154, -0.002062, -0.0004925, 0.002374,
      0.003101, -0.0009244, -0.002038, 0.0006655, 0.004458, 0.001643, 0.006278, 0.004274, -0.008535, -0.005481, -0.005021,
      -0.005481, -0.008535, 0.004274, 0.006278, 0.001643, 0.004458, 0.0006655, -0.002038, -0.0009243, 0.003101, 0.002678,
      -0.0007984, -0.002042, 0.0004218, 0.004265, 0.001098, 0.003084, 0.002677, 0.005237, 0.006697, 0.007999, 0.006697, 0.005237,
      0.002677, 0.003084, 0.001098, 0.004265, 0.0004218, -0.002042, -0.0007983, 0.002678, 0.002613, -0.0009529, -0.002245,
      7.552e-05, 0.003603, 0.0002469, 0.000356, 0.002089, 0.0005496, 0.001797, 0.002176, 0.001797, 0.0005496, 0.002089, 0.000356,
      0.000247, 0.003603, 7.551e-05, -0.002245, -0.000953, 0.002613, 0.002386, -0.001544, -0.002768, -0.0003153, 0.00246,
      0.000189, -0.002111, 9.333e-05, 0.002444, 0.003298, 0.005087, 0.003298, 0.002444, 9.337e-05, -0.002111, 0.0001891, 0.00246,
      -0.0003155, -0.002768, -0.001545, 0.002386, 0.001717, -0.002283, -0.003243, -0.000145, 0.002691, -4.712e-05, -0.003592,
      -0.001613, -0.0001673, -0.0002227, 0.002576, -0.0002227, -0.0001672, -0.001613, -0.003592, -4.711e-05, 0.002691, -0.0001454,
      -0.003243, -0.002284, 0.001717, 0.0003012, -0.003214, -0.003971, -0.0003019, 0.002953, 0.0006383, -0.002477, -0.00316,
      -0.0006874, -0.003586, -5.095e-05, -0.003586, -0.0006872, -0.00316, -0.002477, 0.0006383, 0.002953, -0.0003027, -0.003973,
      -0.003207, 0.0002996]
