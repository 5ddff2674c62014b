# Calibration table of the turning-radius lookup: robot tethered, substrate polymer, 160 Hz square. Written by `calibrate` (docs/calibration.md).
format: footpad_robot/calibration_table/1
robot: tethered
substrate: polymer
frequency_hz: 160.0
waveform: square
min_speed_m_s: 0.0006
provenance:
  command: calibrate --robot tethered --substrate polymer --freq 160 --seconds 6 --jobs 1 --out config/calibration/tethered_polymer_160.yaml
  vpp: [100.0, 125.0, 150.0, 175.0, 200.0, 225.0, 250.0, 275.0, 300.0, 325.0, 350.0, 375.0, 400.0, 425.0, 450.0, 475.0, 500.0]
  bias_v: [-250.0, -225.0, -200.0, -175.0, -150.0, -125.0, -100.0, -75.0, -50.0, -25.0, 0.0, 25.0, 50.0, 75.0, 100.0, 125.0,
    150.0, 175.0, 200.0, 225.0, 250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 1
  run_time_s: 187.5
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 2.02461e-05, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -225.0, speed_m_s: 0.000180522, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.0010752, curvature_1_m: 95.0976, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -175.0, speed_m_s: 0.00255461, curvature_1_m: 38.2847, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.00644041, curvature_1_m: 11.7801, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -125.0, speed_m_s: 0.0136117, curvature_1_m: 37.1338, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0207652, curvature_1_m: 51.1693, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -75.0, speed_m_s: 0.0165426, curvature_1_m: 38.9198, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.0145382, curvature_1_m: 33.3438, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -25.0, speed_m_s: 0.0140264, curvature_1_m: 10.3206, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.0119278, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 25.0, speed_m_s: 0.0140264, curvature_1_m: -10.3206, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.0145382, curvature_1_m: -33.3438, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 75.0, speed_m_s: 0.0165426, curvature_1_m: -38.9198, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0207652, curvature_1_m: -51.1693, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 125.0, speed_m_s: 0.0136117, curvature_1_m: -37.1338, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.00644041, curvature_1_m: -11.7801, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 175.0, speed_m_s: 0.00255461, curvature_1_m: -38.2847, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.0010752, curvature_1_m: -95.0976, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 225.0, speed_m_s: 0.000180522, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 2.02461e-05, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.000447295, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -225.0, speed_m_s: 0.00184219, curvature_1_m: 94.4629, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00281764, curvature_1_m: 46.805, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -175.0, speed_m_s: 0.00656848, curvature_1_m: 17.9033, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0107389, curvature_1_m: 43.134, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -125.0, speed_m_s: 0.0204007, curvature_1_m: 51.3299, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.026699, curvature_1_m: 59.0658, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -75.0, speed_m_s: 0.0168004, curvature_1_m: 33.3195, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0169877, curvature_1_m: 31.4695, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -25.0, speed_m_s: 0.0136851, curvature_1_m: 26.4981, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.0155627, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 25.0, speed_m_s: 0.0136851, curvature_1_m: -26.4981, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0169877, curvature_1_m: -31.4695, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 75.0, speed_m_s: 0.0168004, curvature_1_m: -33.3195, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.026699, curvature_1_m: -59.0658, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 125.0, speed_m_s: 0.0204007, curvature_1_m: -51.3299, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0107389, curvature_1_m: -43.134, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 175.0, speed_m_s: 0.00656848, curvature_1_m: -17.9033, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00281764, curvature_1_m: -46.805, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 225.0, speed_m_s: 0.00184219, curvature_1_m: -94.4629, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.000447295, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00232163, curvature_1_m: 94.8977, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -225.0, speed_m_s: 0.00283855, curvature_1_m: 63.0312, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.0061477, curvature_1_m: 27.2073, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -175.0, speed_m_s: 0.00913966, curvature_1_m: 45.3026, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0169932, curvature_1_m: 61.8685, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -125.0, speed_m_s: 0.0269209, curvature_1_m: 59.3954, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0258052, curvature_1_m: 44.1252, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -75.0, speed_m_s: 0.0189263, curvature_1_m: 32.1915, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.019803, curvature_1_m: 28.1514, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -25.0, speed_m_s: 0.0175063, curvature_1_m: 21.915, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0172255, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 25.0, speed_m_s: 0.0175063, curvature_1_m: -21.915, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.019803, curvature_1_m: -28.1514, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 75.0, speed_m_s: 0.0189263, curvature_1_m: -32.1915, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0258052, curvature_1_m: -44.1252, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 125.0, speed_m_s: 0.0269209, curvature_1_m: -59.3954, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0169932, curvature_1_m: -61.8685, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 175.0, speed_m_s: 0.00913966, curvature_1_m: -45.3026, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.0061477, curvature_1_m: -27.2073, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 225.0, speed_m_s: 0.00283855, curvature_1_m: -63.0312, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00232163, curvature_1_m: -94.8977, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00285492, curvature_1_m: 77.3879, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -225.0, speed_m_s: 0.00547409, curvature_1_m: 39.4484, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.00917862, curvature_1_m: 47.1597, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -175.0, speed_m_s: 0.0118073, curvature_1_m: 77.5596, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0231178, curvature_1_m: 67.1434, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -125.0, speed_m_s: 0.0333244, curvature_1_m: 63.8152, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0289512, curvature_1_m: 38.499, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -75.0, speed_m_s: 0.021166, curvature_1_m: 29.4728, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0233666, curvature_1_m: 24.1743, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -25.0, speed_m_s: 0.0220902, curvature_1_m: 16.6362, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0219335, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 25.0, speed_m_s: 0.0220902, curvature_1_m: -16.6362, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0233666, curvature_1_m: -24.1743, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 75.0, speed_m_s: 0.021166, curvature_1_m: -29.4728, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0289512, curvature_1_m: -38.499, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 125.0, speed_m_s: 0.0333244, curvature_1_m: -63.8152, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0231178, curvature_1_m: -67.1434, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 175.0, speed_m_s: 0.0118073, curvature_1_m: -77.5596, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.00917862, curvature_1_m: -47.1597, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 225.0, speed_m_s: 0.00547409, curvature_1_m: -39.4484, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00285492, curvature_1_m: -77.3879, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.00473212, curvature_1_m: 54.2222, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -225.0, speed_m_s: 0.00826302, curvature_1_m: 57.9682, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0124456, curvature_1_m: 71.8773, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -175.0, speed_m_s: 0.0176331, curvature_1_m: 82.6809, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0285025, curvature_1_m: 72.4727, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -125.0, speed_m_s: 0.0397418, curvature_1_m: 66.3224, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0351472, curvature_1_m: 37.1213, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -75.0, speed_m_s: 0.0234941, curvature_1_m: 26.1053, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.027191, curvature_1_m: 20.4926, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -25.0, speed_m_s: 0.0275196, curvature_1_m: 11.9648, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0273746, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 25.0, speed_m_s: 0.0275196, curvature_1_m: -11.9648, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.027191, curvature_1_m: -20.4926, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 75.0, speed_m_s: 0.0234941, curvature_1_m: -26.1053, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0351472, curvature_1_m: -37.1213, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 125.0, speed_m_s: 0.0397418, curvature_1_m: -66.3224, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0285025, curvature_1_m: -72.4727, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 175.0, speed_m_s: 0.0176331, curvature_1_m: -82.6809, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0124456, curvature_1_m: -71.8773, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 225.0, speed_m_s: 0.00826302, curvature_1_m: -57.9682, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.00473212, curvature_1_m: -54.2222, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.0073333, curvature_1_m: 68.4296, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -225.0, speed_m_s: 0.011643, curvature_1_m: 78.0143, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0147565, curvature_1_m: 93.3774, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -175.0, speed_m_s: 0.0229663, curvature_1_m: 84.4333, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.033718, curvature_1_m: 75.1611, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -125.0, speed_m_s: 0.0457637, curvature_1_m: 68.6992, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0435623, curvature_1_m: 35.8369, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -75.0, speed_m_s: 0.0258031, curvature_1_m: 22.5791, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0314422, curvature_1_m: 16.7698, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -25.0, speed_m_s: 0.0363101, curvature_1_m: 8.1593, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0331064, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 25.0, speed_m_s: 0.0363101, curvature_1_m: -8.1593, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0314422, curvature_1_m: -16.7698, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 75.0, speed_m_s: 0.0258031, curvature_1_m: -22.5791, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0435623, curvature_1_m: -35.8369, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 125.0, speed_m_s: 0.0457637, curvature_1_m: -68.6992, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.033718, curvature_1_m: -75.1611, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 175.0, speed_m_s: 0.0229663, curvature_1_m: -84.4333, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0147565, curvature_1_m: -93.3774, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 225.0, speed_m_s: 0.011643, curvature_1_m: -78.0143, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.0073333, curvature_1_m: -68.4296, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0105445, curvature_1_m: 86.6665, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -225.0, speed_m_s: 0.0157925, curvature_1_m: 87.9921, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0178518, curvature_1_m: 99.9477, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -175.0, speed_m_s: 0.0276515, curvature_1_m: 86.6093, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.038985, curvature_1_m: 76.0756, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -125.0, speed_m_s: 0.0514882, curvature_1_m: 69.3555, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0535305, curvature_1_m: 35.5913, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -75.0, speed_m_s: 0.0447918, curvature_1_m: 25.8429, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0363306, curvature_1_m: 13.2756, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -25.0, speed_m_s: 0.0395761, curvature_1_m: 6.16695, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0395965, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 25.0, speed_m_s: 0.0395761, curvature_1_m: -6.16695, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0363306, curvature_1_m: -13.2756, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 75.0, speed_m_s: 0.0447918, curvature_1_m: -25.8429, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0535305, curvature_1_m: -35.5913, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 125.0, speed_m_s: 0.0514882, curvature_1_m: -69.3555, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.038985, curvature_1_m: -76.0756, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 175.0, speed_m_s: 0.0276515, curvature_1_m: -86.6093, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0178518, curvature_1_m: -99.9477, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 225.0, speed_m_s: 0.0157925, curvature_1_m: -87.9921, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0105445, curvature_1_m: -86.6665, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0150629, curvature_1_m: 95.5413, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -225.0, speed_m_s: 0.019757, curvature_1_m: 93.5282, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0205895, curvature_1_m: 104.631, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -175.0, speed_m_s: 0.0322236, curvature_1_m: 87.9642, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0438801, curvature_1_m: 76.4151, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -125.0, speed_m_s: 0.0568959, curvature_1_m: 69.3401, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0694227, curvature_1_m: 38.0607, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -75.0, speed_m_s: 0.0539503, curvature_1_m: 23.2657, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0453392, curvature_1_m: 9.46515, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -25.0, speed_m_s: 0.0501407, curvature_1_m: 4.55212, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0503028, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 25.0, speed_m_s: 0.0501407, curvature_1_m: -4.55212, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0453392, curvature_1_m: -9.46515, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 75.0, speed_m_s: 0.0539503, curvature_1_m: -23.2657, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0694227, curvature_1_m: -38.0607, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 125.0, speed_m_s: 0.0568959, curvature_1_m: -69.3401, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0438801, curvature_1_m: -76.4151, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 175.0, speed_m_s: 0.0322236, curvature_1_m: -87.9642, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0205895, curvature_1_m: -104.631, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 225.0, speed_m_s: 0.019757, curvature_1_m: -93.5282, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0150629, curvature_1_m: -95.5413, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0195092, curvature_1_m: 98.9386, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -225.0, speed_m_s: 0.0223478, curvature_1_m: 101.947, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0239458, curvature_1_m: 104.809, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -175.0, speed_m_s: 0.0364987, curvature_1_m: 88.4997, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0483115, curvature_1_m: 76.712, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -125.0, speed_m_s: 0.0622469, curvature_1_m: 69.3763, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0751501, curvature_1_m: 38.8971, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -75.0, speed_m_s: 0.0798312, curvature_1_m: 19.6621, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0532534, curvature_1_m: 6.64741, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -25.0, speed_m_s: 0.0584853, curvature_1_m: 3.33, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0588241, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 25.0, speed_m_s: 0.0584853, curvature_1_m: -3.33, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0532534, curvature_1_m: -6.64741, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 75.0, speed_m_s: 0.0798312, curvature_1_m: -19.6621, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0751501, curvature_1_m: -38.8971, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 125.0, speed_m_s: 0.0622469, curvature_1_m: -69.3763, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0483115, curvature_1_m: -76.712, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 175.0, speed_m_s: 0.0364987, curvature_1_m: -88.4997, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0239458, curvature_1_m: -104.809, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 225.0, speed_m_s: 0.0223478, curvature_1_m: -101.947, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0195092, curvature_1_m: -98.9386, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0234649, curvature_1_m: 100.411, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -225.0, speed_m_s: 0.0256193, curvature_1_m: 102.649, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0280151, curvature_1_m: 103.488, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -175.0, speed_m_s: 0.040433, curvature_1_m: 88.8969, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0526356, curvature_1_m: 76.3373, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -125.0, speed_m_s: 0.0665928, curvature_1_m: 67.5852, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0735532, curvature_1_m: 62.4196, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -75.0, speed_m_s: 0.0856766, curvature_1_m: 20.6554, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.084786, curvature_1_m: 13.4913, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -25.0, speed_m_s: 0.0640412, curvature_1_m: 2.41085, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0641396, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 25.0, speed_m_s: 0.0640412, curvature_1_m: -2.41085, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.084786, curvature_1_m: -13.4913, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 75.0, speed_m_s: 0.0856766, curvature_1_m: -20.6554, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0735532, curvature_1_m: -62.4196, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 125.0, speed_m_s: 0.0665928, curvature_1_m: -67.5852, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0526356, curvature_1_m: -76.3373, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 175.0, speed_m_s: 0.040433, curvature_1_m: -88.8969, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0280151, curvature_1_m: -103.488, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 225.0, speed_m_s: 0.0256193, curvature_1_m: -102.649, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0234649, curvature_1_m: -100.411, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0270363, curvature_1_m: 102.756, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -225.0, speed_m_s: 0.0281191, curvature_1_m: 106.59, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0319341, curvature_1_m: 102.569, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -175.0, speed_m_s: 0.0441581, curvature_1_m: 88.6294, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.056799, curvature_1_m: 75.4484, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -125.0, speed_m_s: 0.0712753, curvature_1_m: 68.1392, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0794637, curvature_1_m: 60.7832, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -75.0, speed_m_s: 0.0924854, curvature_1_m: 21.4131, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0948699, curvature_1_m: 7.89869, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -25.0, speed_m_s: 0.0980706, curvature_1_m: 4.31343, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0989659, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 25.0, speed_m_s: 0.0980706, curvature_1_m: -4.31343, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0948699, curvature_1_m: -7.89869, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 75.0, speed_m_s: 0.0924854, curvature_1_m: -21.4131, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0794637, curvature_1_m: -60.7832, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 125.0, speed_m_s: 0.0712753, curvature_1_m: -68.1392, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.056799, curvature_1_m: -75.4484, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 175.0, speed_m_s: 0.0441581, curvature_1_m: -88.6294, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0319341, curvature_1_m: -102.569, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 225.0, speed_m_s: 0.0281191, curvature_1_m: -106.59, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0270363, curvature_1_m: -102.756, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.030302, curvature_1_m: 103.731, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -225.0, speed_m_s: 0.0312669, curvature_1_m: 105.326, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0354689, curvature_1_m: 101.69, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -175.0, speed_m_s: 0.0476383, curvature_1_m: 88.0757, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0609549, curvature_1_m: 74.1204, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -125.0, speed_m_s: 0.0754618, curvature_1_m: 63.9179, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0852258, curvature_1_m: 59.0269, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -75.0, speed_m_s: 0.0971005, curvature_1_m: 24.1434, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.10514, curvature_1_m: 12.5556, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -25.0, speed_m_s: 0.106449, curvature_1_m: 4.92082, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.102029, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 25.0, speed_m_s: 0.106449, curvature_1_m: -4.92082, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.10514, curvature_1_m: -12.5556, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 75.0, speed_m_s: 0.0971005, curvature_1_m: -24.1434, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0852258, curvature_1_m: -59.0269, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 125.0, speed_m_s: 0.0754618, curvature_1_m: -63.9179, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0609549, curvature_1_m: -74.1204, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 175.0, speed_m_s: 0.0476383, curvature_1_m: -88.0757, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0354689, curvature_1_m: -101.69, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 225.0, speed_m_s: 0.0312669, curvature_1_m: -105.326, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.030302, curvature_1_m: -103.731, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0333009, curvature_1_m: 104.752, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -225.0, speed_m_s: 0.0336408, curvature_1_m: 106.798, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0385581, curvature_1_m: 101.066, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -175.0, speed_m_s: 0.0508985, curvature_1_m: 87.1983, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0644287, curvature_1_m: 72.9714, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -125.0, speed_m_s: 0.0798703, curvature_1_m: 61.8052, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0906278, curvature_1_m: 57.3506, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -75.0, speed_m_s: 0.0986603, curvature_1_m: 41.9052, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.112272, curvature_1_m: 13.5098, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -25.0, speed_m_s: 0.115946, curvature_1_m: 5.20942, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.118987, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 25.0, speed_m_s: 0.115946, curvature_1_m: -5.20942, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.112272, curvature_1_m: -13.5098, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 75.0, speed_m_s: 0.0986603, curvature_1_m: -41.9052, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0906278, curvature_1_m: -57.3506, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 125.0, speed_m_s: 0.0798703, curvature_1_m: -61.8052, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0644287, curvature_1_m: -72.9714, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 175.0, speed_m_s: 0.0508985, curvature_1_m: -87.1983, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0385581, curvature_1_m: -101.066, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 225.0, speed_m_s: 0.0336408, curvature_1_m: -106.798, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0333009, curvature_1_m: -104.752, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0362072, curvature_1_m: 105.123, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -225.0, speed_m_s: 0.0360729, curvature_1_m: 106.963, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0412135, curvature_1_m: 100.869, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -175.0, speed_m_s: 0.0541282, curvature_1_m: 85.6489, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0677062, curvature_1_m: 71.6976, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -125.0, speed_m_s: 0.0835579, curvature_1_m: 59.7209, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0962014, curvature_1_m: 54.4809, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -75.0, speed_m_s: 0.106417, curvature_1_m: 39.6553, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.11817, curvature_1_m: 22.9105, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -25.0, speed_m_s: 0.123286, curvature_1_m: 5.79582, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.126421, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 25.0, speed_m_s: 0.123286, curvature_1_m: -5.79582, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.11817, curvature_1_m: -22.9105, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 75.0, speed_m_s: 0.106417, curvature_1_m: -39.6553, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0962014, curvature_1_m: -54.4809, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 125.0, speed_m_s: 0.0835579, curvature_1_m: -59.7209, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0677062, curvature_1_m: -71.6976, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 175.0, speed_m_s: 0.0541282, curvature_1_m: -85.6489, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0412135, curvature_1_m: -100.869, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 225.0, speed_m_s: 0.0360729, curvature_1_m: -106.963, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0362072, curvature_1_m: -105.123, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0388071, curvature_1_m: 105.768, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -225.0, speed_m_s: 0.0383753, curvature_1_m: 106.888, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0439437, curvature_1_m: 99.4906, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -175.0, speed_m_s: 0.0562207, curvature_1_m: 85.7524, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0703196, curvature_1_m: 70.643, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -125.0, speed_m_s: 0.0872255, curvature_1_m: 56.0622, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.100928, curvature_1_m: 52.1549, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -75.0, speed_m_s: 0.11438, curvature_1_m: 37.0261, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.127057, curvature_1_m: 21.6807, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -25.0, speed_m_s: 0.135441, curvature_1_m: 10.0287, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.144185, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 25.0, speed_m_s: 0.135441, curvature_1_m: -10.0287, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.127057, curvature_1_m: -21.6807, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 75.0, speed_m_s: 0.11438, curvature_1_m: -37.0261, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.100928, curvature_1_m: -52.1549, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 125.0, speed_m_s: 0.0872255, curvature_1_m: -56.0622, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0703196, curvature_1_m: -70.643, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 175.0, speed_m_s: 0.0562207, curvature_1_m: -85.7524, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0439437, curvature_1_m: -99.4906, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 225.0, speed_m_s: 0.0383753, curvature_1_m: -106.888, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0388071, curvature_1_m: -105.768, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0413477, curvature_1_m: 105.637, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -225.0, speed_m_s: 0.0406913, curvature_1_m: 106.056, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0461416, curvature_1_m: 98.7103, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -175.0, speed_m_s: 0.0592913, curvature_1_m: 83.2061, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0738513, curvature_1_m: 68.0985, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -125.0, speed_m_s: 0.0907922, curvature_1_m: 53.6902, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.105631, curvature_1_m: 49.5128, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -75.0, speed_m_s: 0.122426, curvature_1_m: 34.1437, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.13511, curvature_1_m: 20.6512, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -25.0, speed_m_s: 0.142852, curvature_1_m: 9.77005, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.151177, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 25.0, speed_m_s: 0.142852, curvature_1_m: -9.77005, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.13511, curvature_1_m: -20.6512, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 75.0, speed_m_s: 0.122426, curvature_1_m: -34.1437, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.105631, curvature_1_m: -49.5128, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 125.0, speed_m_s: 0.0907922, curvature_1_m: -53.6902, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0738513, curvature_1_m: -68.0985, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 175.0, speed_m_s: 0.0592913, curvature_1_m: -83.2061, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0461416, curvature_1_m: -98.7103, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 225.0, speed_m_s: 0.0406913, curvature_1_m: -106.056, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0413477, curvature_1_m: -105.637, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0436848, curvature_1_m: 105.781, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -225.0, speed_m_s: 0.0425239, curvature_1_m: 106.26, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0480526, curvature_1_m: 97.8226, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -175.0, speed_m_s: 0.0611739, curvature_1_m: 82.3391, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0766351, curvature_1_m: 65.9835, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -125.0, speed_m_s: 0.0943955, curvature_1_m: 50.9167, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.10903, curvature_1_m: 46.6178, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -75.0, speed_m_s: 0.130563, curvature_1_m: 31.3234, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.142513, curvature_1_m: 19.6419, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -25.0, speed_m_s: 0.150717, curvature_1_m: 9.31629, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.156874, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 25.0, speed_m_s: 0.150717, curvature_1_m: -9.31629, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.142513, curvature_1_m: -19.6419, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 75.0, speed_m_s: 0.130563, curvature_1_m: -31.3234, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.10903, curvature_1_m: -46.6178, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 125.0, speed_m_s: 0.0943955, curvature_1_m: -50.9167, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0766351, curvature_1_m: -65.9835, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 175.0, speed_m_s: 0.0611643, curvature_1_m: -82.3647, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0480514, curvature_1_m: -97.8252, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 225.0, speed_m_s: 0.042506, curvature_1_m: -106.367, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0436847, curvature_1_m: -105.802, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 10.0894, speed_m_s: 0.00487026}
  curvature_1_m:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [53.458409099248904, 45.760035804205685, 43.31203720714342, 43.31203720714342, 24.102817172565633, -24.102829320935804,
      -43.31197788393515, -43.31197788393515, -45.76030048691719, -53.45922261957434]
    - [68.45314302246389, 67.18081405947888, 67.18081405947888, 50.036643602176184, 17.289422574561385, -17.289315299993987,
      -50.036655863266596, -67.18135134456094, -67.18135134456094, -68.45415819201918]
    - [91.69402437164707, 91.69402437164707, 91.69402437164707, 49.83128681287161, 6.0599059354763085, -6.0598012790137545,
      -49.831643606191406, -91.69453615949186, -91.69453615949186, -91.69453615949186]
    - [108.544035088999, 108.544035088999, 98.16244240465075, 52.47390521315278, 6.346147824568632, -6.346368162220166, -52.474332849012356,
      -98.1612499591058, -108.54072424565089, -108.54072424565089]
    - [109.92529029512079, 109.92529029512079, 89.65489487564194, 53.44865371530742, 14.342859188609431, -14.343146393094841,
      -53.4476386248965, -89.65294484881919, -109.92464160613963, -109.92464160613963]
    - [108.92440601189975, 106.62294194108303, 81.6619462817763, 47.013214378971846, 15.0819805657678, -15.081214349431448,
      -47.011111925801885, -81.67401886883687, -106.660722835001, -108.95408255698415]
  speed_m_s:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [-0.0018222372389337018, -0.0024926474840269944, 0.0036658341779008258, 0.013830004693579645, 0.013497072809534522,
      0.013497080219918578, 0.013830023583974088, 0.0036658473344186836, -0.002492644825521202, -0.001822220706625896]
    - [-0.0007014407769739724, 0.0012998896004442345, 0.012344486367058592, 0.021551950056649154, 0.011841198578513928, 0.011841207299443227,
      0.021551949099640928, 0.012344436945012374, 0.0012998132987208297, -0.0007014972850152706]
    - [0.009486611151209301, 0.010914007133957362, 0.028212014649561794, 0.047300608907066416, 0.038834168746461, 0.03883412375513243,
      0.047300488959609185, 0.028211923598028404, 0.01091400018394371, 0.009486523208299298]
    - [0.026825553138146375, 0.024707395473166097, 0.04578502018230491, 0.08283626036256471, 0.09850947806137364, 0.09850938359939844,
      0.08283618333079942, 0.04578536568623075, 0.02470803961828332, 0.026825868561891092]
    - [0.037739611794961284, 0.03453306833562991, 0.05521149011335774, 0.10132910710502833, 0.14017289944690955, 0.14017292645353496,
      0.10132938987993204, 0.05521181983318687, 0.03453305656753259, 0.03773982659691389]
    - [0.04192803410504465, 0.03905503055101691, 0.05881946479785975, 0.10781324706501555, 0.1558989783405359, 0.15589931001112173,
      0.10781338602252885, 0.058815833283398566, 0.039048007649420215, 0.04192513784465236]
  residuals:
    curvature_1_m: [null, null, 50.3, -5.552, -31.46, -4.837, 12.12, 5.225, 7.899, -3.6, 4.585e-06, 3.6, -7.899, -5.225, -12.12,
      4.837, 31.46, 5.552, -50.3, null, null, null, 36.57, -9.047, -36.18, -8.332, 3.829, 17.3, -0.7036, 7.144, 13.72, -2.068e-05,
      -13.72, -7.144, 0.7036, -17.3, -3.829, 8.332, 36.18, 9.047, -36.57, null, 25.97, -3.762, -37.85, -17.13, 3.882, 7.741,
      0.5939, -1.65, 5.1, 10.27, -3.471e-05, -10.27, -5.1, 1.65, -0.5939, -7.74, -3.882, 17.13, 37.85, 3.763, -25.97, 1.763,
      -34.93, -25.49, 8.392, 4.074, 9.118, -6.08, -3.861, 2.434, 6.06, -3.894e-05, -6.06, -2.434, 3.861, 6.08, -9.118, -4.074,
      -8.392, 25.5, 34.93, -1.762, -27.44, -22.85, -7.007, 8.149, 5.489, 9.43, -8.026, -6.577, -0.01839, 2.338, -3.478e-05,
      -2.338, 0.01839, 6.577, 8.026, -9.43, -5.489, -8.148, 7.007, 22.85, 27.44, -18.61, -8.283, 9.39, 5.643, 5.165, 10.19,
      -9.636, -9.491, -2.711, -0.6915, -2.364e-05, 0.6914, 2.711, 9.491, 9.636, -10.19, -5.164, -5.643, -9.39, 8.283, 18.61,
      -5.118, -2.989, 11.75, 4.419, 3.71, 9.571, -10.19, -5.827, -5.485, -2.134, -6.975e-06, 2.134, 5.485, 5.828, 10.19, -9.571,
      -3.71, -4.419, -11.75, 2.989, 5.118, -0.3677, -1.431, 13.01, 3.108, 2.207, 8.506, -8.083, -8.269, -8.912, -3.436, 1.346e-05,
      3.436, 8.912, 8.269, 8.083, -8.506, -2.207, -3.108, -13.01, 1.431, 0.3669, -0.4973, 3.679, 10.48, 1.662, 1.157, 7.718,
      -7.655, -11.97, -11.66, -4.566, 3.568e-05, 4.566, 11.66, 11.97, 7.655, -7.718, -1.157, -1.663, -10.48, -3.68, 0.496,
      -1.975, 1.706, 7.14, 0.72, -0.09686, 5.323, 15.43, -11.29, -5.026, -5.595, 5.774e-05, 5.595, 5.026, 11.29, -15.43, -5.323,
      0.09655, -0.7206, -7.141, -1.708, 1.973, -2.026, 3.57, 4.835, -0.2918, -1.425, 5.49, 13.35, -11.03, -11.09, -3.989,
      7.766e-05, 3.989, 11.09, 11.03, -13.35, -5.49, 1.424, 0.2909, -4.836, -3.572, 2.024, -2.912, 0.7926, 3.161, -1.039,
      -2.779, 1.096, 11.16, -8.955, -7.129, -3.848, 9.336e-05, 3.848, 7.129, 8.955, -11.16, -1.097, 2.779, 1.038, -3.163,
      -0.7945, 2.91, -3.244, 1.303, 2.322, -1.558, -3.512, -0.9074, 9.148, 8.102, -7.014, -4.142, 9.613e-05, 4.142, 7.014,
      -8.102, -9.149, 0.9068, 3.511, 1.557, -2.323, -1.304, 3.243, -3.747, 1.087, 2.54, -2.126, -3.808, -2.427, 6.261, 5.31,
      1.585, -4.153, 6.697e-05, 4.153, -1.586, -5.31, -6.261, 2.426, 3.808, 2.126, -2.539, -1.086, 3.748, -3.528, 1.243, 2.258,
      -0.3421, -3.196, -4.88, 4.455, 2.526, -0.2196, -0.4221, -1.401e-05, 0.422, 0.2194, -2.526, -4.456, 4.88, 3.197, 0.3447,
      -2.253, -1.236, 3.534, -3.667, 1.284, 3.31, -0.432, -3.258, -5.222, 3.096, 0.1012, -1.411, -0.9798, -0.0001667, 0.9794,
      1.41, -0.102, -3.096, 5.223, 3.261, 0.4392, -3.298, -1.268, 3.683, -3.144, 3.037, 5.043, 2.011, -1.948, -4.957, 2.467,
      -1.423, -1.981, -1.421, -0.0004109, 1.42, 1.98, 1.422, -2.467, 4.96, 1.956, -2.021, -5.022, -3.112, 3.152]
    speed_m_s: [0.001842, 0.001483, 2.648e-05, -0.001752, -0.001212, 0.003058, 0.008244, 0.003148, 0.0009601, 0.0004951, -0.001583,
      0.000495, 0.0009601, 0.003148, 0.008244, 0.003058, -0.001212, -0.001752, 2.648e-05, 0.001483, 0.001842, 0.001244, 0.0008535,
      -0.001661, -0.001998, -0.001552, 0.005323, 0.01028, 0.0005291, 0.001611, -0.0008727, 0.001286, -0.0008727, 0.001611,
      0.0005291, 0.01028, 0.005323, -0.001552, -0.001998, -0.001661, 0.0008535, 0.001244, 0.001398, -0.0007111, -0.001842,
      -0.003789, -0.0002432, 0.006651, 0.004334, -0.001917, 0.000435, -0.0006099, -0.0004622, -0.0006099, 0.000435, -0.001917,
      0.004334, 0.006651, -0.0002431, -0.003789, -0.001842, -0.0007111, 0.001398, -0.0003395, -0.0008384, -0.00236, -0.005528,
      0.0007339, 0.00737, 0.001534, -0.00561, -0.001785, -0.001669, -0.001349, -0.001669, -0.001785, -0.00561, 0.001534, 0.00737,
      0.000734, -0.005528, -0.00236, -0.0008383, -0.0003395, -0.001141, -0.0009459, -0.002637, -0.004092, 0.0008759, 0.007784,
      0.001142, -0.01024, -0.005133, -0.00352, -0.003223, -0.00352, -0.005133, -0.01024, 0.001142, 0.007784, 0.000876, -0.004092,
      -0.002637, -0.0009459, -0.001141, -0.001482, -0.000528, -0.00382, -0.003072, 0.0008598, 0.007658, 0.00258, -0.01559,
      -0.009043, -0.0032, -0.006066, -0.0032, -0.009043, -0.01559, 0.00258, 0.007658, 0.0008598, -0.003072, -0.00382, -0.000528,
      -0.001482, -0.001339, 0.0006584, -0.004128, -0.002568, 0.001008, 0.007257, 0.005425, -0.004634, -0.01292, -0.009165,
      -0.008963, -0.009165, -0.01292, -0.004634, 0.005425, 0.007257, 0.001008, -0.002568, -0.004128, 0.0006583, -0.001339,
      5.14e-05, 0.001683, -0.004694, -0.002027, 0.0009385, 0.006639, 0.01417, -0.003715, -0.01307, -0.008361, -0.008219, -0.008361,
      -0.01307, -0.003715, 0.01417, 0.006639, 0.0009385, -0.002027, -0.004694, 0.001682, 5.134e-05, 0.00133, 0.001354, -0.004552,
      -0.00164, 0.0005652, 0.006088, 0.01277, 0.01378, -0.01462, -0.0102, -0.01013, -0.0102, -0.01462, 0.01378, 0.01277, 0.006088,
      0.0005651, -0.00164, -0.004552, 0.001353, 0.00133, 0.0021, 0.001723, -0.003618, -0.001456, 0.0002479, 0.004674, 0.004101,
      0.01117, 0.007221, -0.01516, -0.0156, -0.01516, 0.007221, 0.01117, 0.004101, 0.004674, 0.0002478, -0.001457, -0.003618,
      0.001722, 0.0021, 0.002486, 0.001335, -0.002766, -0.001353, -6.293e-05, 0.003761, 0.003046, 0.009509, 0.007477, 0.008125,
      0.008172, 0.008125, 0.007477, 0.009509, 0.003046, 0.003761, -6.307e-05, -0.001353, -0.002766, 0.001334, 0.002485, 0.002586,
      0.001606, -0.002239, -0.001373, -0.0002099, 0.002537, 0.001987, 0.005708, 0.00787, 0.005634, 3.227e-05, 0.005634, 0.00787,
      0.005708, 0.001987, 0.002537, -0.0002101, -0.001373, -0.002239, 0.001606, 0.002586, 0.00247, 0.001125, -0.002098, -0.001484,
      -0.0008509, 0.001754, 0.0007731, -0.001004, 0.005194, 0.004275, 0.00578, 0.004275, 0.005194, -0.001004, 0.0007731, 0.001754,
      -0.0008511, -0.001484, -0.002098, 0.001124, 0.00247, 0.002354, 0.0007479, -0.002307, -0.00147, -0.001463, 0.000526,
      2.307e-05, -0.001246, 0.001523, 0.0009688, 0.002206, 0.0009687, 0.001523, -0.001246, 2.297e-05, 0.0005259, -0.001463,
      -0.00147, -0.002307, 0.0007481, 0.002354, 0.002068, 0.0003165, -0.002335, -0.002411, -0.002476, -0.0003893, -0.001193,
      -0.000875, 0.001254, 0.002893, 0.009376, 0.002893, 0.001254, -0.0008751, -0.001193, -0.0003893, -0.002476, -0.00241,
      -0.002334, 0.0003176, 0.002068, 0.001902, 1.361e-06, -0.002763, -0.002161, -0.002269, -0.001015, -0.001961, 0.0001156,
      0.000739, 0.0006915, 0.006403, 0.0006914, 0.0007388, 0.0001154, -0.001961, -0.001015, -0.002268, -0.002159, -0.002761,
      4.164e-06, 0.001904, 0.001757, -0.0006664, -0.003323, -0.00286, -0.002469, -0.001156, -0.003474, 0.001866, 0.0003355,
      -0.0002336, 0.002979, -0.0002337, 0.0003352, 0.001866, -0.003473, -0.001155, -0.002466, -0.002866, -0.003319, -0.0006789,
      0.00176]
