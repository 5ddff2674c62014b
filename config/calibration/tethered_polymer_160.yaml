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
  run_time_s: 5.2
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.117304, curvature_1_m: 3.16745, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -225.0, speed_m_s: 0.148773, curvature_1_m: 8.81185, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.117011, curvature_1_m: 11.5788, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -175.0, speed_m_s: 0.0963647, curvature_1_m: 12.7368, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.0697524, curvature_1_m: 14.5356, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -125.0, speed_m_s: 0.0542351, curvature_1_m: 15.5788, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0369634, curvature_1_m: 18.4787, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -75.0, speed_m_s: 0.024951, curvature_1_m: 18.9174, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.0140929, curvature_1_m: 22.6077, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -25.0, speed_m_s: 0.00927064, curvature_1_m: 18.4844, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.00810159, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 25.0, speed_m_s: 0.00927064, curvature_1_m: -18.4844, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.0140929, curvature_1_m: -22.6077, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 75.0, speed_m_s: 0.024951, curvature_1_m: -18.9174, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0369634, curvature_1_m: -18.4787, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 125.0, speed_m_s: 0.0542351, curvature_1_m: -15.5788, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.0697524, curvature_1_m: -14.5356, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 175.0, speed_m_s: 0.0963647, curvature_1_m: -12.7368, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.117011, curvature_1_m: -11.5788, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 225.0, speed_m_s: 0.148773, curvature_1_m: -8.81185, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.117304, curvature_1_m: -3.16745, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.169474, curvature_1_m: 9.53945, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -225.0, speed_m_s: 0.156052, curvature_1_m: 11.5709, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.118284, curvature_1_m: 14.725, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -175.0, speed_m_s: 0.102242, curvature_1_m: 15.8432, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0747359, curvature_1_m: 17.1057, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -125.0, speed_m_s: 0.0544614, curvature_1_m: 20.3601, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0389207, curvature_1_m: 22.5002, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -75.0, speed_m_s: 0.0288056, curvature_1_m: 22.3948, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0186732, curvature_1_m: 22.8424, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -25.0, speed_m_s: 0.0137281, curvature_1_m: 14.434, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.0105366, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 25.0, speed_m_s: 0.0137281, curvature_1_m: -14.434, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0186732, curvature_1_m: -22.8424, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 75.0, speed_m_s: 0.0288056, curvature_1_m: -22.3948, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0389207, curvature_1_m: -22.5002, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 125.0, speed_m_s: 0.0544614, curvature_1_m: -20.3601, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0747359, curvature_1_m: -17.1057, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 175.0, speed_m_s: 0.102242, curvature_1_m: -15.8432, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.118284, curvature_1_m: -14.725, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 225.0, speed_m_s: 0.156052, curvature_1_m: -11.5709, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.169474, curvature_1_m: -9.53945, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.192829, curvature_1_m: 12.2754, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -225.0, speed_m_s: 0.164809, curvature_1_m: 14.6628, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.134356, curvature_1_m: 14.8844, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -175.0, speed_m_s: 0.100571, curvature_1_m: 17.301, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0804551, curvature_1_m: 20.3324, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -125.0, speed_m_s: 0.0617687, curvature_1_m: 20.7194, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0439261, curvature_1_m: 23.2321, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -75.0, speed_m_s: 0.0323276, curvature_1_m: 21.2966, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0238511, curvature_1_m: 21.5635, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -25.0, speed_m_s: 0.0181662, curvature_1_m: 13.8595, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0176916, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 25.0, speed_m_s: 0.0181662, curvature_1_m: -13.8595, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0238511, curvature_1_m: -21.5635, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 75.0, speed_m_s: 0.0323276, curvature_1_m: -21.2966, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0439261, curvature_1_m: -23.2321, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 125.0, speed_m_s: 0.0617687, curvature_1_m: -20.7194, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0804551, curvature_1_m: -20.3324, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 175.0, speed_m_s: 0.100571, curvature_1_m: -17.301, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.134356, curvature_1_m: -14.8844, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 225.0, speed_m_s: 0.164809, curvature_1_m: -14.6628, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.192829, curvature_1_m: -12.2754, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.181579, curvature_1_m: 12.8533, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -225.0, speed_m_s: 0.15984, curvature_1_m: 17.0113, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.132805, curvature_1_m: 18.2984, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -175.0, speed_m_s: 0.107905, curvature_1_m: 19.6799, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0859548, curvature_1_m: 20.6279, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -125.0, speed_m_s: 0.068598, curvature_1_m: 20.0307, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0533745, curvature_1_m: 19.6899, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -75.0, speed_m_s: 0.037592, curvature_1_m: 22.1327, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0325249, curvature_1_m: 17.745, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -25.0, speed_m_s: 0.0262901, curvature_1_m: 9.97465, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0236739, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 25.0, speed_m_s: 0.0262901, curvature_1_m: -9.97465, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0325249, curvature_1_m: -17.745, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 75.0, speed_m_s: 0.037592, curvature_1_m: -22.1327, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0533745, curvature_1_m: -19.6899, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 125.0, speed_m_s: 0.068598, curvature_1_m: -20.0307, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0859548, curvature_1_m: -20.6279, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 175.0, speed_m_s: 0.107905, curvature_1_m: -19.6799, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.132805, curvature_1_m: -18.2984, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 225.0, speed_m_s: 0.15984, curvature_1_m: -17.0113, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.181579, curvature_1_m: -12.8533, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.187653, curvature_1_m: 14.8523, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -225.0, speed_m_s: 0.172234, curvature_1_m: 19.1902, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.140689, curvature_1_m: 20.6507, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -175.0, speed_m_s: 0.110052, curvature_1_m: 22.8488, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0928638, curvature_1_m: 22.7356, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -125.0, speed_m_s: 0.074577, curvature_1_m: 21.8221, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0561109, curvature_1_m: 23.9114, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -75.0, speed_m_s: 0.0494633, curvature_1_m: 18.8802, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0356557, curvature_1_m: 16.9123, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -25.0, speed_m_s: 0.0309296, curvature_1_m: 10.1628, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0282503, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 25.0, speed_m_s: 0.0309296, curvature_1_m: -10.1628, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0356557, curvature_1_m: -16.9123, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 75.0, speed_m_s: 0.0494633, curvature_1_m: -18.8802, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0561109, curvature_1_m: -23.9114, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 125.0, speed_m_s: 0.074577, curvature_1_m: -21.8221, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0928638, curvature_1_m: -22.7356, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 175.0, speed_m_s: 0.110052, curvature_1_m: -22.8488, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.140689, curvature_1_m: -20.6507, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 225.0, speed_m_s: 0.172234, curvature_1_m: -19.1902, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.187653, curvature_1_m: -14.8523, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.185632, curvature_1_m: 22.8393, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -225.0, speed_m_s: 0.138958, curvature_1_m: 21.5525, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.14129, curvature_1_m: 22.0272, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -175.0, speed_m_s: 0.1025, curvature_1_m: 23.4775, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0968113, curvature_1_m: 23.7292, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -125.0, speed_m_s: 0.0729093, curvature_1_m: 26.9303, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0647872, curvature_1_m: 23.482, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -75.0, speed_m_s: 0.0548174, curvature_1_m: 19.7981, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0427554, curvature_1_m: 17.9399, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -25.0, speed_m_s: 0.040576, curvature_1_m: 9.40307, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0370413, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 25.0, speed_m_s: 0.040576, curvature_1_m: -9.40307, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0427554, curvature_1_m: -17.9399, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 75.0, speed_m_s: 0.0548174, curvature_1_m: -19.7981, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0647872, curvature_1_m: -23.482, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 125.0, speed_m_s: 0.0729093, curvature_1_m: -26.9303, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0968113, curvature_1_m: -23.7292, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 175.0, speed_m_s: 0.1025, curvature_1_m: -23.4775, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.14129, curvature_1_m: -22.0272, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 225.0, speed_m_s: 0.138958, curvature_1_m: -21.5525, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.185632, curvature_1_m: -22.8393, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.188889, curvature_1_m: 22.3463, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -225.0, speed_m_s: 0.16073, curvature_1_m: 24.6579, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.150173, curvature_1_m: 22.0865, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -175.0, speed_m_s: 0.125824, curvature_1_m: 21.942, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0985086, curvature_1_m: 25.2851, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -125.0, speed_m_s: 0.0909008, curvature_1_m: 24.033, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0686087, curvature_1_m: 23.5964, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -75.0, speed_m_s: 0.0623033, curvature_1_m: 16.6913, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0534234, curvature_1_m: 14.8046, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -25.0, speed_m_s: 0.0461658, curvature_1_m: 9.12316, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.046548, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 25.0, speed_m_s: 0.0461658, curvature_1_m: -9.12316, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0534234, curvature_1_m: -14.8046, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 75.0, speed_m_s: 0.0623033, curvature_1_m: -16.6913, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0686087, curvature_1_m: -23.5964, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 125.0, speed_m_s: 0.0909008, curvature_1_m: -24.033, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0985086, curvature_1_m: -25.2851, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 175.0, speed_m_s: 0.125824, curvature_1_m: -21.942, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.150173, curvature_1_m: -22.0865, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 225.0, speed_m_s: 0.16073, curvature_1_m: -24.6579, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.188889, curvature_1_m: -22.3463, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.183007, curvature_1_m: 21.343, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -225.0, speed_m_s: 0.139599, curvature_1_m: 24.9327, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.151231, curvature_1_m: 25.4251, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -175.0, speed_m_s: 0.116259, curvature_1_m: 28.3486, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0996582, curvature_1_m: 27.5281, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -125.0, speed_m_s: 0.0992227, curvature_1_m: 23.2965, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0764538, curvature_1_m: 24.5309, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -75.0, speed_m_s: 0.0669902, curvature_1_m: 22.1808, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.05853, curvature_1_m: 16.264, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -25.0, speed_m_s: 0.0592892, curvature_1_m: 7.39846, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0555992, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 25.0, speed_m_s: 0.0592892, curvature_1_m: -7.39846, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.05853, curvature_1_m: -16.264, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 75.0, speed_m_s: 0.0669902, curvature_1_m: -22.1808, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0764538, curvature_1_m: -24.5309, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 125.0, speed_m_s: 0.0992227, curvature_1_m: -23.2965, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0996582, curvature_1_m: -27.5281, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 175.0, speed_m_s: 0.116259, curvature_1_m: -28.3486, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.151231, curvature_1_m: -25.4251, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 225.0, speed_m_s: 0.139599, curvature_1_m: -24.9327, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.183007, curvature_1_m: -21.343, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.186898, curvature_1_m: 22.2519, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -225.0, speed_m_s: 0.143939, curvature_1_m: 27.7911, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.132505, curvature_1_m: 27.6953, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -175.0, speed_m_s: 0.12904, curvature_1_m: 28.0498, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.115806, curvature_1_m: 24.0317, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -125.0, speed_m_s: 0.103983, curvature_1_m: 26.1649, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0894154, curvature_1_m: 22.2217, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -75.0, speed_m_s: 0.0819484, curvature_1_m: 17.9894, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0693702, curvature_1_m: 14.3587, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -25.0, speed_m_s: 0.072374, curvature_1_m: 6.14076, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0629325, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 25.0, speed_m_s: 0.072374, curvature_1_m: -6.14076, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0693702, curvature_1_m: -14.3587, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 75.0, speed_m_s: 0.0819484, curvature_1_m: -17.9894, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0894154, curvature_1_m: -22.2217, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 125.0, speed_m_s: 0.103983, curvature_1_m: -26.1649, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.115806, curvature_1_m: -24.0317, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 175.0, speed_m_s: 0.12904, curvature_1_m: -28.0498, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.132505, curvature_1_m: -27.6953, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 225.0, speed_m_s: 0.143939, curvature_1_m: -27.7911, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.186898, curvature_1_m: -22.2519, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.173739, curvature_1_m: 30.3154, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -225.0, speed_m_s: 0.170801, curvature_1_m: 23.5852, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.138634, curvature_1_m: 25.2689, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -175.0, speed_m_s: 0.144239, curvature_1_m: 27.1332, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.116171, curvature_1_m: 29.4311, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -125.0, speed_m_s: 0.11113, curvature_1_m: 22.6101, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0891515, curvature_1_m: 25.4652, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -75.0, speed_m_s: 0.0695347, curvature_1_m: 22.1186, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.080732, curvature_1_m: 13.3867, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -25.0, speed_m_s: 0.0824719, curvature_1_m: 6.15861, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0745826, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 25.0, speed_m_s: 0.0824719, curvature_1_m: -6.15861, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.080732, curvature_1_m: -13.3867, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 75.0, speed_m_s: 0.0695347, curvature_1_m: -22.1186, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0891515, curvature_1_m: -25.4652, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 125.0, speed_m_s: 0.11113, curvature_1_m: -22.6101, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.116171, curvature_1_m: -29.4311, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 175.0, speed_m_s: 0.144239, curvature_1_m: -27.1332, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.138634, curvature_1_m: -25.2689, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 225.0, speed_m_s: 0.170801, curvature_1_m: -23.5852, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.173739, curvature_1_m: -30.3154, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.142919, curvature_1_m: 17.5756, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -225.0, speed_m_s: 0.149154, curvature_1_m: 32.6619, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.14553, curvature_1_m: 25.7783, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -175.0, speed_m_s: 0.130233, curvature_1_m: 27.4121, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.127018, curvature_1_m: 26.9291, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -125.0, speed_m_s: 0.114837, curvature_1_m: 24.8705, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.102627, curvature_1_m: 23.2911, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -75.0, speed_m_s: 0.0870497, curvature_1_m: 19.1682, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.10157, curvature_1_m: 10.2748, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -25.0, speed_m_s: 0.0847776, curvature_1_m: 6.39161, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0864807, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 25.0, speed_m_s: 0.0847776, curvature_1_m: -6.39161, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.10157, curvature_1_m: -10.2748, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 75.0, speed_m_s: 0.0870497, curvature_1_m: -19.1682, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.102627, curvature_1_m: -23.2911, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 125.0, speed_m_s: 0.114837, curvature_1_m: -24.8705, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.127018, curvature_1_m: -26.9291, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 175.0, speed_m_s: 0.130233, curvature_1_m: -27.4121, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.14553, curvature_1_m: -25.7783, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 225.0, speed_m_s: 0.149154, curvature_1_m: -32.6619, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.142919, curvature_1_m: -17.5756, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.183147, curvature_1_m: 25.8631, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -225.0, speed_m_s: 0.166924, curvature_1_m: 9.47454, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.138105, curvature_1_m: 21.7099, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -175.0, speed_m_s: 0.131237, curvature_1_m: 33.9953, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.107146, curvature_1_m: 29.5592, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -125.0, speed_m_s: 0.122548, curvature_1_m: 21.8049, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0984681, curvature_1_m: 21.6892, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -75.0, speed_m_s: 0.104022, curvature_1_m: 17.863, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.107565, curvature_1_m: 12.071, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -25.0, speed_m_s: 0.106788, curvature_1_m: 6.18174, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.0964504, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 25.0, speed_m_s: 0.106788, curvature_1_m: -6.18174, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.107565, curvature_1_m: -12.071, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 75.0, speed_m_s: 0.104022, curvature_1_m: -17.863, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0984681, curvature_1_m: -21.6892, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 125.0, speed_m_s: 0.122548, curvature_1_m: -21.8049, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.107146, curvature_1_m: -29.5592, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 175.0, speed_m_s: 0.131237, curvature_1_m: -33.9953, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.138105, curvature_1_m: -21.7099, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 225.0, speed_m_s: 0.166924, curvature_1_m: -9.47454, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.183147, curvature_1_m: -25.8631, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.109724, curvature_1_m: 13.0624, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -225.0, speed_m_s: 0.146313, curvature_1_m: 7.52675, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.16458, curvature_1_m: 28.7093, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -175.0, speed_m_s: 0.127302, curvature_1_m: 8.31954, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.121803, curvature_1_m: 34.5472, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -125.0, speed_m_s: 0.131008, curvature_1_m: 22.5919, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.117557, curvature_1_m: 22.6949, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -75.0, speed_m_s: 0.101463, curvature_1_m: 23.3114, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.104618, curvature_1_m: 12.588, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -25.0, speed_m_s: 0.114488, curvature_1_m: 6.81116, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.110203, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 25.0, speed_m_s: 0.114488, curvature_1_m: -6.81116, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.104618, curvature_1_m: -12.588, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 75.0, speed_m_s: 0.101463, curvature_1_m: -23.3114, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.117557, curvature_1_m: -22.6949, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 125.0, speed_m_s: 0.131008, curvature_1_m: -22.5919, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.121803, curvature_1_m: -34.5472, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 175.0, speed_m_s: 0.127302, curvature_1_m: -8.31954, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.16458, curvature_1_m: -28.7093, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 225.0, speed_m_s: 0.146313, curvature_1_m: -7.52675, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.109724, curvature_1_m: -13.0624, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.17885, curvature_1_m: 21.0218, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -225.0, speed_m_s: 0.117042, curvature_1_m: 16.1322, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.131376, curvature_1_m: 28.7583, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -175.0, speed_m_s: 0.146517, curvature_1_m: 11.3872, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.114743, curvature_1_m: 11.0587, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -125.0, speed_m_s: 0.131458, curvature_1_m: 24.5173, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.131908, curvature_1_m: 16.4789, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -75.0, speed_m_s: 0.13108, curvature_1_m: 17.2687, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.127477, curvature_1_m: 12.0841, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -25.0, speed_m_s: 0.127888, curvature_1_m: 6.09513, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.121065, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 25.0, speed_m_s: 0.127888, curvature_1_m: -6.09513, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.127477, curvature_1_m: -12.0841, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 75.0, speed_m_s: 0.13108, curvature_1_m: -17.2687, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.131908, curvature_1_m: -16.4789, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 125.0, speed_m_s: 0.131458, curvature_1_m: -24.5173, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.114743, curvature_1_m: -11.0587, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 175.0, speed_m_s: 0.146517, curvature_1_m: -11.3872, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.131376, curvature_1_m: -28.7583, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 225.0, speed_m_s: 0.117042, curvature_1_m: -16.1322, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.17885, curvature_1_m: -21.0218, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0809037, curvature_1_m: 7.88638, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -225.0, speed_m_s: 0.151399, curvature_1_m: 28.2286, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.12522, curvature_1_m: 19.1698, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -175.0, speed_m_s: 0.138738, curvature_1_m: 21.8091, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.128585, curvature_1_m: 23.3248, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -125.0, speed_m_s: 0.144509, curvature_1_m: 25.366, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.126544, curvature_1_m: 23.9744, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -75.0, speed_m_s: 0.141987, curvature_1_m: 17.4269, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.143112, curvature_1_m: 11.0757, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -25.0, speed_m_s: 0.141172, curvature_1_m: 4.9213, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.136572, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 25.0, speed_m_s: 0.141172, curvature_1_m: -4.9213, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.143112, curvature_1_m: -11.0757, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 75.0, speed_m_s: 0.141987, curvature_1_m: -17.4269, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.126544, curvature_1_m: -23.9744, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 125.0, speed_m_s: 0.144509, curvature_1_m: -25.366, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.128585, curvature_1_m: -23.3248, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 175.0, speed_m_s: 0.138738, curvature_1_m: -21.8091, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.12522, curvature_1_m: -19.1698, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 225.0, speed_m_s: 0.151399, curvature_1_m: -28.2286, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0809037, curvature_1_m: -7.88638, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0905617, curvature_1_m: 15.654, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -225.0, speed_m_s: 0.141316, curvature_1_m: 14.2487, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.108927, curvature_1_m: 8.8669, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -175.0, speed_m_s: 0.109505, curvature_1_m: 11.7715, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.126471, curvature_1_m: 17.6454, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -125.0, speed_m_s: 0.125464, curvature_1_m: 24.8995, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.129852, curvature_1_m: 21.8962, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -75.0, speed_m_s: 0.160283, curvature_1_m: 14.373, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.142193, curvature_1_m: 10.3528, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -25.0, speed_m_s: 0.156406, curvature_1_m: 5.14793, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.156889, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 25.0, speed_m_s: 0.156406, curvature_1_m: -5.14793, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.142193, curvature_1_m: -10.3528, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 75.0, speed_m_s: 0.160283, curvature_1_m: -14.373, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.129852, curvature_1_m: -21.8962, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 125.0, speed_m_s: 0.125464, curvature_1_m: -24.8995, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.126471, curvature_1_m: -17.6454, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 175.0, speed_m_s: 0.109505, curvature_1_m: -11.7715, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.108927, curvature_1_m: -8.8669, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 225.0, speed_m_s: 0.141316, curvature_1_m: -14.2487, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0905617, curvature_1_m: -15.654, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.079038, curvature_1_m: 3.63512, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -225.0, speed_m_s: 0.0884131, curvature_1_m: 5.65698, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.113153, curvature_1_m: 16.0528, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -175.0, speed_m_s: 0.102353, curvature_1_m: 12.2556, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.144054, curvature_1_m: 18.9914, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -125.0, speed_m_s: 0.130994, curvature_1_m: 6.95522, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.184987, curvature_1_m: 16.1159, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -75.0, speed_m_s: 0.162939, curvature_1_m: 15.4734, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.134535, curvature_1_m: 12.1013, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -25.0, speed_m_s: 0.164626, curvature_1_m: 5.59009, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.163594, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 25.0, speed_m_s: 0.164626, curvature_1_m: -5.59009, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.134535, curvature_1_m: -12.1013, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 75.0, speed_m_s: 0.162939, curvature_1_m: -15.4734, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.184987, curvature_1_m: -16.1159, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 125.0, speed_m_s: 0.130994, curvature_1_m: -6.95522, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.144054, curvature_1_m: -18.9914, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 175.0, speed_m_s: 0.102353, curvature_1_m: -12.2556, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.113153, curvature_1_m: -16.0528, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 225.0, speed_m_s: 0.0884131, curvature_1_m: -5.65698, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.079038, curvature_1_m: -3.63512, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 4.80065, speed_m_s: 0.011016}
  curvature_1_m:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [13.856992603772603, 13.856992603772603, 13.856992603772603, 13.856992603772603, 12.04295355362256, -12.042953553623484,
      -13.856992603773355, -13.856992603773355, -13.856992603773355, -13.856992603773355]
    - [19.25316689986629, 19.25316689986629, 19.25316689986629, 19.25316689986629, 13.958487206379273, -13.95848720637923,
      -19.25316689986626, -19.25316689986626, -19.25316689986626, -19.25316689986626]
    - [25.15097242586538, 25.15097242586538, 25.15097242586538, 25.15097242586538, 13.84637581869163, -13.84637581869136,
      -25.150972425865188, -25.150972425865188, -25.150972425865188, -25.150972425865188]
    - [26.6143852053813, 26.6143852053813, 26.6143852053813, 26.6143852053813, 11.629897798783848, -11.629897798784022, -26.614385205381502,
      -26.614385205381502, -26.614385205381502, -26.614385205381502]
    - [21.464103868269262, 21.464103868269262, 21.464103868269262, 21.464103868269262, 9.666044307825503, -9.666044307825734,
      -21.46410386826947, -21.46410386826947, -21.46410386826947, -21.46410386826947]
    - [13.949857403753649, 13.949857403753649, 13.949857403753649, 13.949857403753649, 8.43982050085938, -8.439820500858925,
      -13.949857403753015, -13.949857403753015, -13.949857403753015, -13.949857403753015]
  speed_m_s:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [0.1702317092959203, 0.14365282972160662, 0.0924270229269043, 0.03684441370253708, 0.00493693617781471, 0.004936936177815515,
      0.036844413702537784, 0.09242702292689821, 0.14365282972159707, 0.1702317092959169]
    - [0.1906170607875243, 0.15712195577458318, 0.10282655451121553, 0.04459220627022892, 0.011728492244713565, 0.011728492244713187,
      0.04459220627022911, 0.10282655451121545, 0.15712195577458346, 0.19061706078752444]
    - [0.19221609925951963, 0.16220763004525446, 0.11930117668520693, 0.06906285623557039, 0.03871269224248454, 0.038712692242483776,
      0.06906285623557042, 0.11930117668520751, 0.1622076300452535, 0.19221609925951988]
    - [0.16822244157856225, 0.15498284881227864, 0.1340798580308481, 0.10672125116122322, 0.09073803536843554, 0.0907380353684358,
      0.10672125116122338, 0.13407985803084702, 0.1549828488122738, 0.16822244157855853]
    - [0.12298944118973917, 0.1307288245308737, 0.1322265136368983, 0.1348818430121407, 0.14017410964115418, 0.14017410964115393,
      0.134881843012141, 0.13222651363689825, 0.13072882453087115, 0.12298944118973548]
    - [0.07382449110524057, 0.0957383170385236, 0.11929728986458407, 0.1490018532336987, 0.16879769754216994, 0.16879769754216986,
      0.1490018532336985, 0.1192972898645838, 0.09573831703852323, 0.07382449110524063]
  residuals:
    curvature_1_m: [-10.69, -5.045, -2.278, -1.12, 0.698, 1.849, 5.027, 6.265, 12.1, 12.32, 4.567e-13, -12.32, -12.1, -6.265,
      -5.027, -1.849, -0.698, 1.12, 2.278, 5.045, 10.69, -7.103, -5.071, -1.917, -0.799, 0.5031, 3.979, 6.685, 7.865, 11.07,
      7.64, 2.3e-13, -7.64, -11.07, -7.865, -6.685, -3.979, -0.5031, 0.799, 1.917, 5.071, 7.103, -6.684, -4.297, -4.075, -1.658,
      1.432, 2.147, 5.496, 5.293, 8.843, 6.621, 7.706e-14, -6.621, -8.843, -5.293, -5.496, -2.147, -1.432, 1.658, 4.075, 4.297,
      6.684, -8.003, -3.845, -2.558, -1.177, -0.1523, -0.3223, 0.4232, 5.005, 4.354, 2.448, -1.51e-14, -2.448, -4.354, -5.005,
      -0.4232, 0.3223, 0.1523, 1.177, 2.558, 3.845, 8.003, -7.53, -3.192, -1.731, 0.4671, 0.4462, 0.04971, 3.453, 0.9243,
      3.077, 2.473, -5.81e-14, -2.473, -3.077, -0.9243, -3.453, -0.04971, -0.4462, -0.4671, 1.731, 3.192, 7.53, -0.7442, -2.031,
      -1.556, -0.1058, 0.2524, 4.051, 2.118, 1.256, 3.839, 1.645, -7.129e-14, -1.645, -3.839, -1.256, -2.118, -4.051, -0.2524,
      0.1058, 1.556, 2.031, 0.7442, -2.16, 0.1513, -2.42, -2.564, 0.8977, 0.3116, 1.566, -2.245, 0.5698, 1.364, -6.509e-14,
      -1.364, -0.5698, 2.245, -1.566, -0.3116, -0.8977, 2.564, 2.42, -0.1513, 2.16, -3.819, -0.229, 0.2635, 3.187, 2.496,
      -1.013, 2.057, 3.022, 2.007, -0.3083, -4.557e-14, 0.3083, -2.007, -3.022, -2.057, 1.013, -2.496, -3.187, -0.2635, 0.229,
      3.819, -3.286, 2.254, 2.158, 2.513, -1.369, 1.532, -0.4657, -1.216, 0.1911, -1.463, -1.979e-14, 1.463, -0.1911, 1.216,
      0.4657, -1.532, 1.369, -2.513, -2.158, -2.254, 3.286, 4.694, -2.037, -0.353, 1.512, 3.952, -2.073, 2.802, 3.044, -0.5826,
      -1.293, 9.43e-15, 1.293, 0.5826, -3.044, -2.802, 2.073, -3.952, -1.512, 0.353, 2.037, -4.694, -7.827, 7.259, 0.3752,
      2.009, 1.671, 0.4221, 0.8973, 0.4048, -3.388, -0.8606, 3.898e-14, 0.8606, 3.388, -0.4048, -0.8973, -0.4221, -1.671,
      -2.009, -0.3752, -7.259, 7.827, 0.9946, -15.39, -3.159, 9.127, 4.835, -2.113, -0.1824, -0.4059, -1.179, -0.8269, 6.428e-14,
      0.8269, 1.179, 0.4059, 0.1824, 2.113, -4.835, -9.127, 3.159, 15.39, -0.9946, -10.9, -16.43, 4.75, -15.64, 10.73, -0.4453,
      1.643, 5.75, -0.1271, 0.09517, 7.816e-14, -0.09517, 0.1271, -5.75, -1.643, 0.4453, -10.73, 15.64, -4.75, 16.43, 10.9,
      -1.527, -6.416, 6.21, -11.16, -11.36, 2.83, -3.355, 0.699, 0.06397, -0.2644, 6.865e-14, 0.2644, -0.06397, -0.699, 3.355,
      -2.83, 11.36, 11.16, -6.21, 6.416, 1.527, -12.61, 7.729, -1.33, 1.31, 2.94, 5.624, 5.863, 2.207, -0.04821, -1.002, 2.237e-14,
      1.002, 0.04821, -2.207, -5.863, -5.624, -2.94, -1.31, 1.33, -7.729, 12.61, -2.024, -3.429, -8.811, -5.907, 0.05867,
      7.824, 6.119, 0.937, 0.3671, -0.2445, -7.336e-14, 0.2445, -0.3671, -0.937, -6.119, -7.824, -0.05867, 5.907, 8.811, 3.429,
      2.024, -10.31, -8.293, 2.103, -1.694, 5.1, -6.607, 3.388, 4.328, 3.537, 0.8395, -2.318e-13, -0.8395, -3.537, -4.328,
      -3.388, 6.607, -5.1, 1.694, -2.103, 8.293, 10.31]
    speed_m_s: [-0.05293, 0.005984, 0.0002916, 0.003679, -0.001459, 0.001775, 0.0004279, 0.001324, 2.01e-05, 0.00105, 0.001835,
      0.00105, 2.01e-05, 0.001324, 0.0004279, 0.001775, -0.001459, 0.003679, 0.0002916, 0.005984, -0.05293, -0.01026, 0.006088,
      -0.004542, 0.003906, -0.001794, -0.003045, -0.00245, 0.0004949, 1.66e-05, 0.0009802, -0.0002381, 0.0009802, 1.66e-05,
      0.0004949, -0.00245, -0.003045, -0.001794, 0.003906, -0.004542, 0.006088, -0.01026, 0.007126, 0.009829, 0.006634, -0.002883,
      -0.001394, -0.001199, -0.003007, -0.001616, -0.0004847, -0.0002871, 0.001203, -0.0002871, -0.0004847, -0.001616, -0.003007,
      -0.001199, -0.001394, -0.002883, 0.006634, 0.009829, 0.007126, -0.007164, 0.001643, 0.001217, -0.0001867, -0.00117,
      -0.0001373, 0.0003038, -0.00276, 0.001598, 0.00114, 0.0004534, 0.00114, 0.001598, -0.00276, 0.0003038, -0.0001373, -0.00117,
      -0.0001867, 0.001217, 0.001643, -0.007164, -0.001802, 0.01226, 0.006085, -0.002247, 0.0005504, -0.000121, -0.003522,
      0.002101, -0.00259, -0.001721, -0.002531, -0.001721, -0.00259, 0.002101, -0.003522, -0.000121, 0.0005504, -0.002247,
      0.006085, 0.01226, -0.001802, -0.002805, -0.02171, 0.00434, -0.01363, -0.0005577, -0.007836, -0.001679, 1.832e-05, -0.003354,
      -0.0001925, -0.001943, -0.0001925, -0.003354, 1.832e-05, -0.001679, -0.007836, -0.0005577, -0.01363, 0.00434, -0.02171,
      -0.002805, 0.002633, 0.0001161, 0.01138, 0.006204, -0.00374, 0.004128, -0.00482, -0.0001969, -0.0009225, -0.003163,
      -0.001105, -0.003163, -0.0009225, -0.0001969, -0.00482, 0.004128, -0.00374, 0.006204, 0.01138, 0.0001161, 0.002633,
      -5.868e-05, -0.02029, 0.01107, -0.00651, -0.007265, 0.006482, -0.004025, -0.003436, -0.004391, 0.0009873, -0.001159,
      0.0009873, -0.004391, -0.003436, -0.004025, 0.006482, -0.007265, -0.00651, 0.01107, -0.02029, -5.868e-05, 0.008142,
      -0.01447, -0.008486, 0.003509, 0.004434, 0.005332, 0.001775, 0.003329, -0.00252, 0.004623, -0.003435, 0.004623, -0.00252,
      0.003329, 0.001775, 0.005332, 0.004434, 0.003509, -0.008486, -0.01447, 0.008142, 0.000528, 0.01472, -0.002567, 0.01638,
      0.0005976, 0.006621, -0.005786, -0.01759, -0.0005788, 0.004731, -0.001966, 0.004731, -0.0005788, -0.01759, -0.005786,
      0.006621, 0.0005976, 0.01638, -0.002567, 0.01472, 0.000528, -0.0234, -0.003644, 0.004801, 0.0005233, 0.007511, 0.004522,
      0.0002307, -0.00893, 0.01033, -0.00356, -0.0008877, -0.00356, 0.01033, -0.00893, 0.0002307, 0.004522, 0.007511, 0.0005233,
      0.004801, -0.003644, -0.0234, 0.02519, 0.01845, -0.001395, 0.0002044, -0.01601, 0.006473, -0.01157, -0.001209, 0.005836,
      0.007184, -0.002445, 0.007184, 0.005836, -0.001209, -0.01157, 0.006473, -0.01601, 0.0002044, -0.001395, 0.01845, 0.02519,
      -0.03804, 0.003506, 0.02731, -0.00436, -0.004603, 0.009269, -0.000307, -0.01344, -0.008201, 0.002903, -0.0009705, 0.002903,
      -0.008201, -0.01344, -0.000307, 0.009269, -0.004603, -0.00436, 0.02731, 0.003506, -0.03804, 0.04384, -0.0181, -0.002169,
      0.01528, -0.0143, 0.004275, 0.006099, 0.006117, 0.002971, 0.003603, -0.003148, 0.003603, 0.002971, 0.006117, 0.006099,
      0.004275, -0.0143, 0.01528, -0.002169, -0.0181, 0.04384, -0.03805, 0.02658, -0.002571, 0.009336, -0.002237, 0.01224,
      -0.007272, 0.006583, 0.006322, 0.00346, -0.001449, 0.00346, 0.006322, 0.006583, -0.007272, 0.01224, -0.002237, 0.009336,
      -0.002571, 0.02658, -0.03805, -0.008245, 0.03015, -0.01056, -0.01627, -0.00504, -0.01141, -0.01197, 0.01408, -0.007475,
      0.004537, 0.004283, 0.004537, -0.007475, 0.01408, -0.01197, -0.01141, -0.00504, -0.01627, -0.01056, 0.03015, -0.008245,
      0.005214, -0.005091, 0.005053, -0.01762, 0.01318, -0.00987, 0.03521, 0.005605, -0.0286, -0.002134, -0.004379, -0.002134,
      -0.0286, 0.005605, 0.03521, -0.00987, 0.01318, -0.01762, 0.005053, -0.005091, 0.005214]
