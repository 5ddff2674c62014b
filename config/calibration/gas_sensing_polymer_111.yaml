# Calibration table of the turning-radius lookup: robot gas_sensing, substrate polymer, 111 Hz square. Written by `calibrate` (docs/calibration.md).
format: footpad_robot/calibration_table/1
robot: gas_sensing
substrate: polymer
frequency_hz: 111.0
waveform: square
min_speed_m_s: 0.0006
provenance:
  command: calibrate --robot gas_sensing --substrate polymer --freq 111 --seconds 6 --jobs 1 --out config/calibration/gas_sensing_polymer_111.yaml
  vpp: [100.0, 125.0, 150.0, 175.0, 200.0, 225.0, 250.0, 275.0, 300.0, 325.0, 350.0, 375.0, 400.0, 425.0, 450.0, 475.0, 500.0]
  bias_v: [-250.0, -240.0, -230.0, -220.0, -210.0, -200.0, -190.0, -180.0, -170.0, -160.0, -150.0, -140.0, -130.0, -120.0,
    -110.0, -100.0, -90.0, -80.0, -70.0, -60.0, -50.0, -40.0, -30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0,
    70.0, 80.0, 90.0, 100.0, 110.0, 120.0, 130.0, 140.0, 150.0, 160.0, 170.0, 180.0, 190.0, 200.0, 210.0, 220.0, 230.0, 240.0,
    250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 1
  run_time_s: 41.8
  fit: grid resolution (robot_control.lookup_fit.grid_fit_options)
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.000637321, curvature_1_m: 85.3409, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -240.0, speed_m_s: 0.00101594, curvature_1_m: 87.9844, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -230.0, speed_m_s: 0.00159102, curvature_1_m: 69.2865, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -220.0, speed_m_s: 0.00225775, curvature_1_m: 50.9777, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -210.0, speed_m_s: 0.00290123, curvature_1_m: 42.0239, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.00339928, curvature_1_m: 35.329, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -190.0, speed_m_s: 0.0035305, curvature_1_m: 34.3212, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -180.0, speed_m_s: 0.0043974, curvature_1_m: 38.4522, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -170.0, speed_m_s: 0.00633968, curvature_1_m: 48.3111, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -160.0, speed_m_s: 0.00973682, curvature_1_m: 51.9927, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.0121728, curvature_1_m: 55.2612, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -140.0, speed_m_s: 0.0126938, curvature_1_m: 63.3022, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -130.0, speed_m_s: 0.0128071, curvature_1_m: 67.5342, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -120.0, speed_m_s: 0.0125247, curvature_1_m: 70.713, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -110.0, speed_m_s: 0.0117826, curvature_1_m: 74.8651, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0107451, curvature_1_m: 80.0356, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -90.0, speed_m_s: 0.00969084, curvature_1_m: 84.212, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -80.0, speed_m_s: 0.0113971, curvature_1_m: 51.8563, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -70.0, speed_m_s: 0.0116258, curvature_1_m: 38.4144, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -60.0, speed_m_s: 0.0104147, curvature_1_m: 38.5399, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.00882786, curvature_1_m: 37.0293, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -40.0, speed_m_s: 0.00763824, curvature_1_m: 38.4485, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -30.0, speed_m_s: 0.00658166, curvature_1_m: 39.0772, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -20.0, speed_m_s: 0.00656717, curvature_1_m: 22.866, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -10.0, speed_m_s: 0.00591478, curvature_1_m: 13.2326, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.00570618, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 10.0, speed_m_s: 0.00591478, curvature_1_m: -13.2326, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 20.0, speed_m_s: 0.00656717, curvature_1_m: -22.866, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 30.0, speed_m_s: 0.00658166, curvature_1_m: -39.0772, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 40.0, speed_m_s: 0.00763824, curvature_1_m: -38.4485, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.00882786, curvature_1_m: -37.0293, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 60.0, speed_m_s: 0.0104147, curvature_1_m: -38.5399, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 70.0, speed_m_s: 0.0116258, curvature_1_m: -38.4144, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 80.0, speed_m_s: 0.0113971, curvature_1_m: -51.8563, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 90.0, speed_m_s: 0.00969084, curvature_1_m: -84.212, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0107451, curvature_1_m: -80.0356, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 110.0, speed_m_s: 0.0117826, curvature_1_m: -74.8651, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 120.0, speed_m_s: 0.0125247, curvature_1_m: -70.713, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 130.0, speed_m_s: 0.0128071, curvature_1_m: -67.5342, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 140.0, speed_m_s: 0.0126938, curvature_1_m: -63.3022, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.0121728, curvature_1_m: -55.2612, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 160.0, speed_m_s: 0.00973682, curvature_1_m: -51.9927, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 170.0, speed_m_s: 0.00633968, curvature_1_m: -48.3111, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 180.0, speed_m_s: 0.0043974, curvature_1_m: -38.4522, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 190.0, speed_m_s: 0.0035305, curvature_1_m: -34.3212, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.00339928, curvature_1_m: -35.329, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 210.0, speed_m_s: 0.00290123, curvature_1_m: -42.0239, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 220.0, speed_m_s: 0.00225775, curvature_1_m: -50.9777, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 230.0, speed_m_s: 0.00159102, curvature_1_m: -69.2865, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 240.0, speed_m_s: 0.00101594, curvature_1_m: -87.9844, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.000637321, curvature_1_m: -85.3409, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.00287926, curvature_1_m: 48.8522, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -240.0, speed_m_s: 0.00362962, curvature_1_m: 40.4558, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -230.0, speed_m_s: 0.00424937, curvature_1_m: 36.6886, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -220.0, speed_m_s: 0.00452658, curvature_1_m: 36.6226, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -210.0, speed_m_s: 0.00475261, curvature_1_m: 41.3541, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00606865, curvature_1_m: 50.1047, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -190.0, speed_m_s: 0.00925111, curvature_1_m: 56.2635, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -180.0, speed_m_s: 0.0126477, curvature_1_m: 58.7201, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -170.0, speed_m_s: 0.014862, curvature_1_m: 63.2421, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -160.0, speed_m_s: 0.0157096, curvature_1_m: 72.1988, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0162125, curvature_1_m: 76.2794, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -140.0, speed_m_s: 0.0161787, curvature_1_m: 79.5531, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -130.0, speed_m_s: 0.0155552, curvature_1_m: 84.082, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -120.0, speed_m_s: 0.01466, curvature_1_m: 87.9871, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -110.0, speed_m_s: 0.0135854, curvature_1_m: 91.4478, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0134879, curvature_1_m: 75.1686, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -90.0, speed_m_s: 0.0139168, curvature_1_m: 58.1508, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -80.0, speed_m_s: 0.014113, curvature_1_m: 42.9623, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -70.0, speed_m_s: 0.0129128, curvature_1_m: 41.8073, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -60.0, speed_m_s: 0.0118542, curvature_1_m: 40.4689, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0100021, curvature_1_m: 37.9391, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -40.0, speed_m_s: 0.00897875, curvature_1_m: 37.2935, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -30.0, speed_m_s: 0.00809396, curvature_1_m: 35.2761, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -20.0, speed_m_s: 0.00962299, curvature_1_m: 16.1285, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -10.0, speed_m_s: 0.00898875, curvature_1_m: 9.03518, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.00877188, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 10.0, speed_m_s: 0.00898875, curvature_1_m: -9.03518, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 20.0, speed_m_s: 0.00962299, curvature_1_m: -16.1285, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 30.0, speed_m_s: 0.00809396, curvature_1_m: -35.2761, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 40.0, speed_m_s: 0.00897875, curvature_1_m: -37.2935, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0100021, curvature_1_m: -37.9391, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 60.0, speed_m_s: 0.0118542, curvature_1_m: -40.4689, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 70.0, speed_m_s: 0.0129128, curvature_1_m: -41.8073, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 80.0, speed_m_s: 0.014113, curvature_1_m: -42.9623, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 90.0, speed_m_s: 0.0139168, curvature_1_m: -58.1508, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0134879, curvature_1_m: -75.1686, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 110.0, speed_m_s: 0.0135854, curvature_1_m: -91.4478, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 120.0, speed_m_s: 0.01466, curvature_1_m: -87.9871, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 130.0, speed_m_s: 0.0155552, curvature_1_m: -84.082, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 140.0, speed_m_s: 0.0161787, curvature_1_m: -79.5531, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0162125, curvature_1_m: -76.2794, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 160.0, speed_m_s: 0.0157096, curvature_1_m: -72.1988, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 170.0, speed_m_s: 0.014862, curvature_1_m: -63.2421, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 180.0, speed_m_s: 0.0126477, curvature_1_m: -58.7201, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 190.0, speed_m_s: 0.00925111, curvature_1_m: -56.2635, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00606865, curvature_1_m: -50.1047, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 210.0, speed_m_s: 0.00475261, curvature_1_m: -41.3541, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 220.0, speed_m_s: 0.00452658, curvature_1_m: -36.6226, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 230.0, speed_m_s: 0.00424937, curvature_1_m: -36.6886, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 240.0, speed_m_s: 0.00362962, curvature_1_m: -40.4558, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.00287926, curvature_1_m: -48.8522, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00552996, curvature_1_m: 36.8143, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -240.0, speed_m_s: 0.00556694, curvature_1_m: 42.9627, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -230.0, speed_m_s: 0.00573816, curvature_1_m: 51.3256, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -220.0, speed_m_s: 0.00731871, curvature_1_m: 60.9147, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -210.0, speed_m_s: 0.0111138, curvature_1_m: 63.7754, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.0145675, curvature_1_m: 65.2539, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -190.0, speed_m_s: 0.0172921, curvature_1_m: 66.6644, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -180.0, speed_m_s: 0.0181167, curvature_1_m: 78.4399, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -170.0, speed_m_s: 0.0193731, curvature_1_m: 82.5217, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -160.0, speed_m_s: 0.0197368, curvature_1_m: 86.6192, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0196251, curvature_1_m: 90.0756, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -140.0, speed_m_s: 0.019054, curvature_1_m: 93.1079, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -130.0, speed_m_s: 0.0181499, curvature_1_m: 95.7794, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -120.0, speed_m_s: 0.0170011, curvature_1_m: 98.2719, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -110.0, speed_m_s: 0.0163545, curvature_1_m: 81.7562, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0161799, curvature_1_m: 63.9931, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -90.0, speed_m_s: 0.0160493, curvature_1_m: 49.2897, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -80.0, speed_m_s: 0.0150062, curvature_1_m: 48.6324, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -70.0, speed_m_s: 0.0138194, curvature_1_m: 46.4886, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -60.0, speed_m_s: 0.0128603, curvature_1_m: 43.9805, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0115421, curvature_1_m: 37.1363, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -40.0, speed_m_s: 0.0105075, curvature_1_m: 35.6092, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -30.0, speed_m_s: 0.00975411, curvature_1_m: 32.1504, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -20.0, speed_m_s: 0.0091561, curvature_1_m: 25.769, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -10.0, speed_m_s: 0.00879627, curvature_1_m: 14.1425, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.00866655, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 10.0, speed_m_s: 0.00879627, curvature_1_m: -14.1425, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 20.0, speed_m_s: 0.0091561, curvature_1_m: -25.769, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 30.0, speed_m_s: 0.00975411, curvature_1_m: -32.1504, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 40.0, speed_m_s: 0.0105075, curvature_1_m: -35.6092, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0115421, curvature_1_m: -37.1363, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 60.0, speed_m_s: 0.0128603, curvature_1_m: -43.9805, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 70.0, speed_m_s: 0.0138194, curvature_1_m: -46.4886, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 80.0, speed_m_s: 0.0150062, curvature_1_m: -48.6324, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 90.0, speed_m_s: 0.0160493, curvature_1_m: -49.2897, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0161799, curvature_1_m: -63.9931, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 110.0, speed_m_s: 0.0163545, curvature_1_m: -81.7562, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 120.0, speed_m_s: 0.0170011, curvature_1_m: -98.2719, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 130.0, speed_m_s: 0.0181499, curvature_1_m: -95.7794, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 140.0, speed_m_s: 0.019054, curvature_1_m: -93.1079, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0196251, curvature_1_m: -90.0756, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 160.0, speed_m_s: 0.0197368, curvature_1_m: -86.6192, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 170.0, speed_m_s: 0.0193731, curvature_1_m: -82.5217, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 180.0, speed_m_s: 0.0181167, curvature_1_m: -78.4399, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 190.0, speed_m_s: 0.0172921, curvature_1_m: -66.6644, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.0145675, curvature_1_m: -65.2539, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 210.0, speed_m_s: 0.0111138, curvature_1_m: -63.7754, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 220.0, speed_m_s: 0.00731871, curvature_1_m: -60.9147, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 230.0, speed_m_s: 0.00573816, curvature_1_m: -51.3256, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 240.0, speed_m_s: 0.00556694, curvature_1_m: -42.9627, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00552996, curvature_1_m: -36.8143, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00655163, curvature_1_m: 61.8895, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -240.0, speed_m_s: 0.00798517, curvature_1_m: 70.9844, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -230.0, speed_m_s: 0.012015, curvature_1_m: 71.5838, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -220.0, speed_m_s: 0.0156707, curvature_1_m: 71.8121, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -210.0, speed_m_s: 0.0185465, curvature_1_m: 72.7559, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0200931, curvature_1_m: 80.6997, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -190.0, speed_m_s: 0.0216417, curvature_1_m: 87.1295, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -180.0, speed_m_s: 0.0229288, curvature_1_m: 91.0787, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -170.0, speed_m_s: 0.0235089, curvature_1_m: 94.1648, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -160.0, speed_m_s: 0.0234574, curvature_1_m: 96.8959, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.022991, curvature_1_m: 98.896, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -140.0, speed_m_s: 0.0221271, curvature_1_m: 100.722, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -130.0, speed_m_s: 0.0209329, curvature_1_m: 102.541, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -120.0, speed_m_s: 0.0195831, curvature_1_m: 103.988, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -110.0, speed_m_s: 0.0189174, curvature_1_m: 64.54, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0179527, curvature_1_m: 66.3012, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -90.0, speed_m_s: 0.0176619, curvature_1_m: 50.1265, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -80.0, speed_m_s: 0.0164877, curvature_1_m: 51.0632, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -70.0, speed_m_s: 0.0148844, curvature_1_m: 50.3415, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -60.0, speed_m_s: 0.0139513, curvature_1_m: 46.8717, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0132333, curvature_1_m: 42.9995, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -40.0, speed_m_s: 0.0126334, curvature_1_m: 39.1552, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -30.0, speed_m_s: 0.0116781, curvature_1_m: 29.5556, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -20.0, speed_m_s: 0.0111296, curvature_1_m: 22.8794, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -10.0, speed_m_s: 0.0108377, curvature_1_m: 11.9952, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0107522, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 10.0, speed_m_s: 0.0108377, curvature_1_m: -11.9952, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 20.0, speed_m_s: 0.0111296, curvature_1_m: -22.8794, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 30.0, speed_m_s: 0.0116781, curvature_1_m: -29.5556, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 40.0, speed_m_s: 0.0126334, curvature_1_m: -39.1552, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0132333, curvature_1_m: -42.9995, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 60.0, speed_m_s: 0.0139513, curvature_1_m: -46.8717, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 70.0, speed_m_s: 0.0148844, curvature_1_m: -50.3415, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 80.0, speed_m_s: 0.0164877, curvature_1_m: -51.0632, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 90.0, speed_m_s: 0.0176619, curvature_1_m: -50.1265, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0179527, curvature_1_m: -66.3012, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 110.0, speed_m_s: 0.0189174, curvature_1_m: -64.54, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 120.0, speed_m_s: 0.0195831, curvature_1_m: -103.988, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 130.0, speed_m_s: 0.0209329, curvature_1_m: -102.541, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 140.0, speed_m_s: 0.0221271, curvature_1_m: -100.722, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.022991, curvature_1_m: -98.896, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 160.0, speed_m_s: 0.0234574, curvature_1_m: -96.8959, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 170.0, speed_m_s: 0.0235089, curvature_1_m: -94.1648, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 180.0, speed_m_s: 0.0229288, curvature_1_m: -91.0787, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 190.0, speed_m_s: 0.0216417, curvature_1_m: -87.1295, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0200931, curvature_1_m: -80.6997, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 210.0, speed_m_s: 0.0185465, curvature_1_m: -72.7559, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 220.0, speed_m_s: 0.0156707, curvature_1_m: -71.8121, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 230.0, speed_m_s: 0.012015, curvature_1_m: -71.5838, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 240.0, speed_m_s: 0.00798517, curvature_1_m: -70.9844, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00655163, curvature_1_m: -61.8895, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.0119174, curvature_1_m: 80.6709, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -240.0, speed_m_s: 0.0160457, curvature_1_m: 78.9892, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -230.0, speed_m_s: 0.0191143, curvature_1_m: 79.1028, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -220.0, speed_m_s: 0.0219969, curvature_1_m: 78.6053, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -210.0, speed_m_s: 0.023107, curvature_1_m: 88.9995, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0248597, curvature_1_m: 94.5957, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -190.0, speed_m_s: 0.0265571, curvature_1_m: 97.1633, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -180.0, speed_m_s: 0.0275434, curvature_1_m: 99.0599, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -170.0, speed_m_s: 0.0277426, curvature_1_m: 100.906, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -160.0, speed_m_s: 0.0273406, curvature_1_m: 102.652, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0265026, curvature_1_m: 104.137, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -140.0, speed_m_s: 0.0253814, curvature_1_m: 105.125, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -130.0, speed_m_s: 0.0239237, curvature_1_m: 106.335, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -120.0, speed_m_s: 0.0214679, curvature_1_m: 75.1363, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -110.0, speed_m_s: 0.0207133, curvature_1_m: 65.6046, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0198068, curvature_1_m: 66.4862, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -90.0, speed_m_s: 0.0194455, curvature_1_m: 48.8469, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -80.0, speed_m_s: 0.0184049, curvature_1_m: 49.9273, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -70.0, speed_m_s: 0.0168376, curvature_1_m: 49.6453, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -60.0, speed_m_s: 0.0153049, curvature_1_m: 48.3651, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0143876, curvature_1_m: 44.48, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -40.0, speed_m_s: 0.0139067, curvature_1_m: 39.1747, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -30.0, speed_m_s: 0.0135573, curvature_1_m: 33.0995, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -20.0, speed_m_s: 0.0133101, curvature_1_m: 24.8507, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -10.0, speed_m_s: 0.0132206, curvature_1_m: 12.4329, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0131547, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 10.0, speed_m_s: 0.0132206, curvature_1_m: -12.4329, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 20.0, speed_m_s: 0.0133101, curvature_1_m: -24.8507, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 30.0, speed_m_s: 0.0135573, curvature_1_m: -33.0995, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 40.0, speed_m_s: 0.0139067, curvature_1_m: -39.1747, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0143876, curvature_1_m: -44.48, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 60.0, speed_m_s: 0.0153049, curvature_1_m: -48.3651, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 70.0, speed_m_s: 0.0168376, curvature_1_m: -49.6453, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 80.0, speed_m_s: 0.0184049, curvature_1_m: -49.9273, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 90.0, speed_m_s: 0.0194455, curvature_1_m: -48.8469, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0198068, curvature_1_m: -66.4862, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 110.0, speed_m_s: 0.0207133, curvature_1_m: -65.6046, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 120.0, speed_m_s: 0.0214679, curvature_1_m: -75.1363, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 130.0, speed_m_s: 0.0239237, curvature_1_m: -106.335, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 140.0, speed_m_s: 0.0253814, curvature_1_m: -105.125, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0265026, curvature_1_m: -104.137, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 160.0, speed_m_s: 0.0273406, curvature_1_m: -102.652, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 170.0, speed_m_s: 0.0277426, curvature_1_m: -100.906, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 180.0, speed_m_s: 0.0275434, curvature_1_m: -99.0599, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 190.0, speed_m_s: 0.0265571, curvature_1_m: -97.1633, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0248597, curvature_1_m: -94.5957, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 210.0, speed_m_s: 0.023107, curvature_1_m: -88.9995, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 220.0, speed_m_s: 0.0219969, curvature_1_m: -78.6053, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 230.0, speed_m_s: 0.0191143, curvature_1_m: -79.1028, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 240.0, speed_m_s: 0.0160457, curvature_1_m: -78.9892, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.0119174, curvature_1_m: -80.6709, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.01914, curvature_1_m: 85.7637, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -240.0, speed_m_s: 0.0220532, curvature_1_m: 85.4311, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -230.0, speed_m_s: 0.0249106, curvature_1_m: 84.4701, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -220.0, speed_m_s: 0.0259714, curvature_1_m: 95.0366, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -210.0, speed_m_s: 0.0282745, curvature_1_m: 98.8968, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0302334, curvature_1_m: 101.117, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -190.0, speed_m_s: 0.031748, curvature_1_m: 102.15, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -180.0, speed_m_s: 0.0321684, curvature_1_m: 103.819, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -170.0, speed_m_s: 0.0321377, curvature_1_m: 104.729, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -160.0, speed_m_s: 0.0313207, curvature_1_m: 106.195, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0302726, curvature_1_m: 106.831, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -140.0, speed_m_s: 0.0287145, curvature_1_m: 108.004, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -130.0, speed_m_s: 0.0271011, curvature_1_m: 108.396, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -120.0, speed_m_s: 0.0233802, curvature_1_m: 75.6633, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -110.0, speed_m_s: 0.022556, curvature_1_m: 65.1515, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0217303, curvature_1_m: 65.1745, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -90.0, speed_m_s: 0.0213061, curvature_1_m: 46.3363, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -80.0, speed_m_s: 0.0202981, curvature_1_m: 47.1055, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -70.0, speed_m_s: 0.0192473, curvature_1_m: 47.1328, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -60.0, speed_m_s: 0.0177342, curvature_1_m: 45.4827, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0163721, curvature_1_m: 42.6319, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -40.0, speed_m_s: 0.0153815, curvature_1_m: 38.4763, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -30.0, speed_m_s: 0.0149062, curvature_1_m: 31.9452, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -20.0, speed_m_s: 0.0147884, curvature_1_m: 22.3467, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -10.0, speed_m_s: 0.0146739, curvature_1_m: 11.0473, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0146262, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 10.0, speed_m_s: 0.0146739, curvature_1_m: -11.0473, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 20.0, speed_m_s: 0.0147884, curvature_1_m: -22.3467, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 30.0, speed_m_s: 0.0149062, curvature_1_m: -31.9452, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 40.0, speed_m_s: 0.0153815, curvature_1_m: -38.4763, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0163721, curvature_1_m: -42.6319, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 60.0, speed_m_s: 0.0177342, curvature_1_m: -45.4827, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 70.0, speed_m_s: 0.0192473, curvature_1_m: -47.1328, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 80.0, speed_m_s: 0.0202981, curvature_1_m: -47.1055, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 90.0, speed_m_s: 0.0213061, curvature_1_m: -46.3363, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0217303, curvature_1_m: -65.1745, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 110.0, speed_m_s: 0.022556, curvature_1_m: -65.1515, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 120.0, speed_m_s: 0.0233802, curvature_1_m: -75.6633, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 130.0, speed_m_s: 0.0271011, curvature_1_m: -108.396, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 140.0, speed_m_s: 0.0287145, curvature_1_m: -108.004, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0302726, curvature_1_m: -106.831, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 160.0, speed_m_s: 0.0313207, curvature_1_m: -106.195, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 170.0, speed_m_s: 0.0321377, curvature_1_m: -104.729, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 180.0, speed_m_s: 0.0321684, curvature_1_m: -103.819, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 190.0, speed_m_s: 0.031748, curvature_1_m: -102.15, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0302334, curvature_1_m: -101.117, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 210.0, speed_m_s: 0.0282745, curvature_1_m: -98.8968, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 220.0, speed_m_s: 0.0259714, curvature_1_m: -95.0366, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 230.0, speed_m_s: 0.0249106, curvature_1_m: -84.4701, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 240.0, speed_m_s: 0.0220532, curvature_1_m: -85.4311, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.01914, curvature_1_m: -85.7637, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0244997, curvature_1_m: 91.7858, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -240.0, speed_m_s: 0.0274994, curvature_1_m: 89.7945, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -230.0, speed_m_s: 0.0290519, curvature_1_m: 97.4563, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -220.0, speed_m_s: 0.0313398, curvature_1_m: 101.857, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -210.0, speed_m_s: 0.0338705, curvature_1_m: 103.65, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0357934, curvature_1_m: 104.497, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -190.0, speed_m_s: 0.0368374, curvature_1_m: 105.358, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -180.0, speed_m_s: 0.0370642, curvature_1_m: 106.19, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -170.0, speed_m_s: 0.0364289, curvature_1_m: 107.486, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -160.0, speed_m_s: 0.0354522, curvature_1_m: 108.153, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0341113, curvature_1_m: 108.572, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -140.0, speed_m_s: 0.0323686, curvature_1_m: 109.064, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -130.0, speed_m_s: 0.0268054, curvature_1_m: 81.9389, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -120.0, speed_m_s: 0.0250315, curvature_1_m: 63.9684, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -110.0, speed_m_s: 0.0243897, curvature_1_m: 63.904, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0236582, curvature_1_m: 63.2319, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -90.0, speed_m_s: 0.0231932, curvature_1_m: 43.3458, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -80.0, speed_m_s: 0.0223139, curvature_1_m: 43.3872, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -70.0, speed_m_s: 0.0212551, curvature_1_m: 43.1819, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -60.0, speed_m_s: 0.0202892, curvature_1_m: 41.8329, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0192489, curvature_1_m: 38.9221, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -40.0, speed_m_s: 0.0180598, curvature_1_m: 34.313, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -30.0, speed_m_s: 0.0172938, curvature_1_m: 27.9409, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -20.0, speed_m_s: 0.0168008, curvature_1_m: 19.4999, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -10.0, speed_m_s: 0.0166141, curvature_1_m: 9.88756, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0166728, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 10.0, speed_m_s: 0.0166141, curvature_1_m: -9.88756, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 20.0, speed_m_s: 0.0168008, curvature_1_m: -19.4999, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 30.0, speed_m_s: 0.0172938, curvature_1_m: -27.9409, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 40.0, speed_m_s: 0.0180598, curvature_1_m: -34.313, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0192489, curvature_1_m: -38.9221, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 60.0, speed_m_s: 0.0202892, curvature_1_m: -41.8329, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 70.0, speed_m_s: 0.0212551, curvature_1_m: -43.1819, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 80.0, speed_m_s: 0.0223139, curvature_1_m: -43.3872, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 90.0, speed_m_s: 0.0231932, curvature_1_m: -43.3458, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0236582, curvature_1_m: -63.2319, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 110.0, speed_m_s: 0.0243897, curvature_1_m: -63.904, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 120.0, speed_m_s: 0.0250315, curvature_1_m: -63.9684, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 130.0, speed_m_s: 0.0268054, curvature_1_m: -81.9389, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 140.0, speed_m_s: 0.0323686, curvature_1_m: -109.064, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0341113, curvature_1_m: -108.572, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 160.0, speed_m_s: 0.0354522, curvature_1_m: -108.153, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 170.0, speed_m_s: 0.0364289, curvature_1_m: -107.486, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 180.0, speed_m_s: 0.0370642, curvature_1_m: -106.19, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 190.0, speed_m_s: 0.0368374, curvature_1_m: -105.358, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0357934, curvature_1_m: -104.497, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 210.0, speed_m_s: 0.0338705, curvature_1_m: -103.65, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 220.0, speed_m_s: 0.0313398, curvature_1_m: -101.857, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 230.0, speed_m_s: 0.0290519, curvature_1_m: -97.4563, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 240.0, speed_m_s: 0.0274994, curvature_1_m: -89.7945, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0244997, curvature_1_m: -91.7858, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0299114, curvature_1_m: 94.6358, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -240.0, speed_m_s: 0.0320457, curvature_1_m: 98.5229, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -230.0, speed_m_s: 0.0343477, curvature_1_m: 103.217, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -220.0, speed_m_s: 0.0372689, curvature_1_m: 105.054, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -210.0, speed_m_s: 0.0395526, curvature_1_m: 106.19, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.041188, curvature_1_m: 106.771, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -190.0, speed_m_s: 0.0418844, curvature_1_m: 107.432, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -180.0, speed_m_s: 0.0418503, curvature_1_m: 107.938, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -170.0, speed_m_s: 0.0409881, curvature_1_m: 108.831, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -160.0, speed_m_s: 0.0397019, curvature_1_m: 109.236, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.037978, curvature_1_m: 109.716, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -140.0, speed_m_s: 0.0360771, curvature_1_m: 109.708, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -130.0, speed_m_s: 0.0292678, curvature_1_m: 80.7294, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -120.0, speed_m_s: 0.0269853, curvature_1_m: 62.0434, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -110.0, speed_m_s: 0.0264231, curvature_1_m: 61.5523, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.025716, curvature_1_m: 60.5601, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -90.0, speed_m_s: 0.025126, curvature_1_m: 40.1663, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -80.0, speed_m_s: 0.0243942, curvature_1_m: 39.4814, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -70.0, speed_m_s: 0.023379, curvature_1_m: 38.8458, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -60.0, speed_m_s: 0.0223937, curvature_1_m: 37.3017, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.021581, curvature_1_m: 34.3495, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -40.0, speed_m_s: 0.0210417, curvature_1_m: 29.7725, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -30.0, speed_m_s: 0.0206721, curvature_1_m: 23.6778, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -20.0, speed_m_s: 0.0202676, curvature_1_m: 16.2925, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -10.0, speed_m_s: 0.0201594, curvature_1_m: 8.22947, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0203985, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 10.0, speed_m_s: 0.0201594, curvature_1_m: -8.22947, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 20.0, speed_m_s: 0.0202676, curvature_1_m: -16.2925, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 30.0, speed_m_s: 0.0206721, curvature_1_m: -23.6778, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 40.0, speed_m_s: 0.0210417, curvature_1_m: -29.7725, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.021581, curvature_1_m: -34.3495, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 60.0, speed_m_s: 0.0223937, curvature_1_m: -37.3017, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 70.0, speed_m_s: 0.023379, curvature_1_m: -38.8458, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 80.0, speed_m_s: 0.0243942, curvature_1_m: -39.4814, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 90.0, speed_m_s: 0.025126, curvature_1_m: -40.1663, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.025716, curvature_1_m: -60.5601, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 110.0, speed_m_s: 0.0264231, curvature_1_m: -61.5523, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 120.0, speed_m_s: 0.0269853, curvature_1_m: -62.0434, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 130.0, speed_m_s: 0.0292678, curvature_1_m: -80.7294, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 140.0, speed_m_s: 0.0360771, curvature_1_m: -109.708, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.037978, curvature_1_m: -109.716, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 160.0, speed_m_s: 0.0397019, curvature_1_m: -109.236, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 170.0, speed_m_s: 0.0409881, curvature_1_m: -108.831, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 180.0, speed_m_s: 0.0418503, curvature_1_m: -107.938, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 190.0, speed_m_s: 0.0418844, curvature_1_m: -107.432, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.041188, curvature_1_m: -106.771, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 210.0, speed_m_s: 0.0395526, curvature_1_m: -106.19, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 220.0, speed_m_s: 0.0372689, curvature_1_m: -105.054, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 230.0, speed_m_s: 0.0343477, curvature_1_m: -103.217, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 240.0, speed_m_s: 0.0320457, curvature_1_m: -98.5229, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0299114, curvature_1_m: -94.6358, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0348474, curvature_1_m: 98.9054, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -240.0, speed_m_s: 0.0371922, curvature_1_m: 103.055, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -230.0, speed_m_s: 0.0400013, curvature_1_m: 105.853, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -220.0, speed_m_s: 0.0430014, curvature_1_m: 107.054, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -210.0, speed_m_s: 0.045218, curvature_1_m: 107.776, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0465145, curvature_1_m: 108.228, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -190.0, speed_m_s: 0.0470232, curvature_1_m: 108.508, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -180.0, speed_m_s: 0.0466844, curvature_1_m: 109.02, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -170.0, speed_m_s: 0.0456381, curvature_1_m: 109.483, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -160.0, speed_m_s: 0.0440807, curvature_1_m: 109.728, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0421664, curvature_1_m: 109.767, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -140.0, speed_m_s: 0.0400085, curvature_1_m: 109.563, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -130.0, speed_m_s: 0.0321401, curvature_1_m: 78.593, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -120.0, speed_m_s: 0.0291379, curvature_1_m: 59.4348, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -110.0, speed_m_s: 0.0286301, curvature_1_m: 58.6061, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0280329, curvature_1_m: 57.1532, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -90.0, speed_m_s: 0.0273949, curvature_1_m: 55.0591, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -80.0, speed_m_s: 0.026607, curvature_1_m: 35.4072, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -70.0, speed_m_s: 0.0256907, curvature_1_m: 34.3112, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -60.0, speed_m_s: 0.0247511, curvature_1_m: 32.4873, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0240938, curvature_1_m: 29.1483, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -40.0, speed_m_s: 0.0237436, curvature_1_m: 24.2616, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -30.0, speed_m_s: 0.0235821, curvature_1_m: 18.9975, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -20.0, speed_m_s: 0.0236919, curvature_1_m: 12.9022, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -10.0, speed_m_s: 0.0239551, curvature_1_m: 6.38863, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0241925, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 10.0, speed_m_s: 0.0239551, curvature_1_m: -6.38863, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 20.0, speed_m_s: 0.0236919, curvature_1_m: -12.9022, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 30.0, speed_m_s: 0.0235821, curvature_1_m: -18.9975, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 40.0, speed_m_s: 0.0237436, curvature_1_m: -24.2616, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0240938, curvature_1_m: -29.1483, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 60.0, speed_m_s: 0.0247511, curvature_1_m: -32.4873, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 70.0, speed_m_s: 0.0256907, curvature_1_m: -34.3112, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 80.0, speed_m_s: 0.026607, curvature_1_m: -35.4072, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 90.0, speed_m_s: 0.0273949, curvature_1_m: -55.0591, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0280329, curvature_1_m: -57.1532, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 110.0, speed_m_s: 0.0286301, curvature_1_m: -58.6061, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 120.0, speed_m_s: 0.0291379, curvature_1_m: -59.4348, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 130.0, speed_m_s: 0.0321401, curvature_1_m: -78.593, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 140.0, speed_m_s: 0.0400085, curvature_1_m: -109.563, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0421664, curvature_1_m: -109.767, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 160.0, speed_m_s: 0.0440807, curvature_1_m: -109.728, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 170.0, speed_m_s: 0.0456381, curvature_1_m: -109.483, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 180.0, speed_m_s: 0.0466844, curvature_1_m: -109.02, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 190.0, speed_m_s: 0.0470232, curvature_1_m: -108.508, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0465145, curvature_1_m: -108.228, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 210.0, speed_m_s: 0.045218, curvature_1_m: -107.776, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 220.0, speed_m_s: 0.0430014, curvature_1_m: -107.054, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 230.0, speed_m_s: 0.0400013, curvature_1_m: -105.853, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 240.0, speed_m_s: 0.0371922, curvature_1_m: -103.055, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0348474, curvature_1_m: -98.9054, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0397894, curvature_1_m: 102.299, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -240.0, speed_m_s: 0.0426135, curvature_1_m: 105.378, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -230.0, speed_m_s: 0.0458527, curvature_1_m: 107.398, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -220.0, speed_m_s: 0.0487092, curvature_1_m: 108.297, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -210.0, speed_m_s: 0.0507899, curvature_1_m: 108.813, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0519519, curvature_1_m: 108.971, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -190.0, speed_m_s: 0.0520892, curvature_1_m: 109.382, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -180.0, speed_m_s: 0.0513965, curvature_1_m: 109.82, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -170.0, speed_m_s: 0.0502869, curvature_1_m: 109.78, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -160.0, speed_m_s: 0.0486065, curvature_1_m: 109.639, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0464342, curvature_1_m: 109.589, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -140.0, speed_m_s: 0.0440498, curvature_1_m: 109.146, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -130.0, speed_m_s: 0.0353431, curvature_1_m: 76.5082, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -120.0, speed_m_s: 0.033114, curvature_1_m: 67.4179, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -110.0, speed_m_s: 0.0311712, curvature_1_m: 55.0901, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0306373, curvature_1_m: 53.4644, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -90.0, speed_m_s: 0.0301171, curvature_1_m: 51.1028, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -80.0, speed_m_s: 0.0290174, curvature_1_m: 31.1744, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -70.0, speed_m_s: 0.0283483, curvature_1_m: 29.4361, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -60.0, speed_m_s: 0.0277315, curvature_1_m: 26.9529, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0273119, curvature_1_m: 23.2257, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -40.0, speed_m_s: 0.0270488, curvature_1_m: 19.2878, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -30.0, speed_m_s: 0.0270064, curvature_1_m: 14.759, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -20.0, speed_m_s: 0.0270442, curvature_1_m: 9.91077, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -10.0, speed_m_s: 0.0270905, curvature_1_m: 4.90524, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.027202, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 10.0, speed_m_s: 0.0270905, curvature_1_m: -4.90524, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 20.0, speed_m_s: 0.0270442, curvature_1_m: -9.91077, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 30.0, speed_m_s: 0.0270064, curvature_1_m: -14.759, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 40.0, speed_m_s: 0.0270488, curvature_1_m: -19.2878, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0273119, curvature_1_m: -23.2257, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 60.0, speed_m_s: 0.0277315, curvature_1_m: -26.9529, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 70.0, speed_m_s: 0.0283483, curvature_1_m: -29.4361, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 80.0, speed_m_s: 0.0290174, curvature_1_m: -31.1744, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 90.0, speed_m_s: 0.0301171, curvature_1_m: -51.1028, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0306373, curvature_1_m: -53.4644, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 110.0, speed_m_s: 0.0311712, curvature_1_m: -55.0901, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 120.0, speed_m_s: 0.033114, curvature_1_m: -67.4179, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 130.0, speed_m_s: 0.0353431, curvature_1_m: -76.5082, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 140.0, speed_m_s: 0.0440498, curvature_1_m: -109.146, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0464342, curvature_1_m: -109.589, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 160.0, speed_m_s: 0.0486065, curvature_1_m: -109.639, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 170.0, speed_m_s: 0.0502869, curvature_1_m: -109.78, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 180.0, speed_m_s: 0.0513965, curvature_1_m: -109.82, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 190.0, speed_m_s: 0.0520892, curvature_1_m: -109.382, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0519519, curvature_1_m: -108.971, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 210.0, speed_m_s: 0.0507899, curvature_1_m: -108.813, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 220.0, speed_m_s: 0.0487092, curvature_1_m: -108.297, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 230.0, speed_m_s: 0.0458527, curvature_1_m: -107.398, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 240.0, speed_m_s: 0.0426135, curvature_1_m: -105.378, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0397894, curvature_1_m: -102.299, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0448637, curvature_1_m: 104.769, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -240.0, speed_m_s: 0.0481103, curvature_1_m: 107.069, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -230.0, speed_m_s: 0.0515302, curvature_1_m: 108.453, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -220.0, speed_m_s: 0.0543909, curvature_1_m: 109.12, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -210.0, speed_m_s: 0.056333, curvature_1_m: 109.336, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0571356, curvature_1_m: 109.608, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -190.0, speed_m_s: 0.0572131, curvature_1_m: 109.6, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -180.0, speed_m_s: 0.05642, curvature_1_m: 109.825, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -170.0, speed_m_s: 0.0548537, curvature_1_m: 110.011, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -160.0, speed_m_s: 0.0531239, curvature_1_m: 109.51, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0507646, curvature_1_m: 109.139, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -140.0, speed_m_s: 0.0481883, curvature_1_m: 108.515, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -130.0, speed_m_s: 0.0395163, curvature_1_m: 73.6054, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -120.0, speed_m_s: 0.0364375, curvature_1_m: 64.559, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -110.0, speed_m_s: 0.0339588, curvature_1_m: 51.622, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0335995, curvature_1_m: 49.7359, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -90.0, speed_m_s: 0.0332136, curvature_1_m: 47.0584, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -80.0, speed_m_s: 0.0327752, curvature_1_m: 43.8851, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -70.0, speed_m_s: 0.0314692, curvature_1_m: 24.367, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -60.0, speed_m_s: 0.0312326, curvature_1_m: 21.2533, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0309115, curvature_1_m: 18.1688, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -40.0, speed_m_s: 0.0306158, curvature_1_m: 15.0865, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -30.0, speed_m_s: 0.030445, curvature_1_m: 11.5933, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -20.0, speed_m_s: 0.0302921, curvature_1_m: 7.88127, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -10.0, speed_m_s: 0.0302019, curvature_1_m: 3.97558, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.030338, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 10.0, speed_m_s: 0.0302019, curvature_1_m: -3.97558, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 20.0, speed_m_s: 0.0302921, curvature_1_m: -7.88127, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 30.0, speed_m_s: 0.030445, curvature_1_m: -11.5933, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 40.0, speed_m_s: 0.0306158, curvature_1_m: -15.0865, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0309115, curvature_1_m: -18.1688, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 60.0, speed_m_s: 0.0312326, curvature_1_m: -21.2533, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 70.0, speed_m_s: 0.0314692, curvature_1_m: -24.367, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 80.0, speed_m_s: 0.0327752, curvature_1_m: -43.8851, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 90.0, speed_m_s: 0.0332136, curvature_1_m: -47.0584, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0335995, curvature_1_m: -49.7359, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 110.0, speed_m_s: 0.0339588, curvature_1_m: -51.622, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 120.0, speed_m_s: 0.0364375, curvature_1_m: -64.559, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 130.0, speed_m_s: 0.0395163, curvature_1_m: -73.6054, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 140.0, speed_m_s: 0.0481883, curvature_1_m: -108.515, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0507646, curvature_1_m: -109.139, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 160.0, speed_m_s: 0.0531239, curvature_1_m: -109.51, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 170.0, speed_m_s: 0.0548537, curvature_1_m: -110.011, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 180.0, speed_m_s: 0.05642, curvature_1_m: -109.825, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 190.0, speed_m_s: 0.0572131, curvature_1_m: -109.6, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0571356, curvature_1_m: -109.608, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 210.0, speed_m_s: 0.056333, curvature_1_m: -109.336, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 220.0, speed_m_s: 0.0543909, curvature_1_m: -109.12, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 230.0, speed_m_s: 0.0515302, curvature_1_m: -108.453, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 240.0, speed_m_s: 0.0481103, curvature_1_m: -107.069, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0448637, curvature_1_m: -104.769, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0500105, curvature_1_m: 106.372, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -240.0, speed_m_s: 0.0535192, curvature_1_m: 108.15, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -230.0, speed_m_s: 0.0572311, curvature_1_m: 109.065, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -220.0, speed_m_s: 0.0598998, curvature_1_m: 109.556, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -210.0, speed_m_s: 0.0616848, curvature_1_m: 109.657, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0624792, curvature_1_m: 109.753, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -190.0, speed_m_s: 0.0621329, curvature_1_m: 110.008, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -180.0, speed_m_s: 0.0613733, curvature_1_m: 109.709, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -170.0, speed_m_s: 0.05962, curvature_1_m: 109.797, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -160.0, speed_m_s: 0.0576842, curvature_1_m: 109.067, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0551397, curvature_1_m: 108.67, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -140.0, speed_m_s: 0.0524123, curvature_1_m: 107.746, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -130.0, speed_m_s: 0.0497887, curvature_1_m: 106.15, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -120.0, speed_m_s: 0.0410558, curvature_1_m: 60.9759, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -110.0, speed_m_s: 0.0369543, curvature_1_m: 48.3682, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0368111, curvature_1_m: 46.1015, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -90.0, speed_m_s: 0.0365692, curvature_1_m: 43.2937, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -80.0, speed_m_s: 0.0363893, curvature_1_m: 39.666, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -70.0, speed_m_s: 0.0363908, curvature_1_m: 35.3312, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -60.0, speed_m_s: 0.0343515, curvature_1_m: 17.0315, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.0340539, curvature_1_m: 14.7321, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -40.0, speed_m_s: 0.0337735, curvature_1_m: 12.2046, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -30.0, speed_m_s: 0.033586, curvature_1_m: 9.4489, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -20.0, speed_m_s: 0.0334556, curvature_1_m: 6.42029, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -10.0, speed_m_s: 0.0333827, curvature_1_m: 3.23824, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.033588, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 10.0, speed_m_s: 0.0333827, curvature_1_m: -3.23824, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 20.0, speed_m_s: 0.0334556, curvature_1_m: -6.42029, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 30.0, speed_m_s: 0.033586, curvature_1_m: -9.4489, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 40.0, speed_m_s: 0.0337735, curvature_1_m: -12.2046, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.0340539, curvature_1_m: -14.7321, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 60.0, speed_m_s: 0.0343515, curvature_1_m: -17.0315, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 70.0, speed_m_s: 0.0363908, curvature_1_m: -35.3312, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 80.0, speed_m_s: 0.0363893, curvature_1_m: -39.666, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 90.0, speed_m_s: 0.0365692, curvature_1_m: -43.2937, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0368111, curvature_1_m: -46.1015, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 110.0, speed_m_s: 0.0369543, curvature_1_m: -48.3682, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 120.0, speed_m_s: 0.0410558, curvature_1_m: -60.9759, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 130.0, speed_m_s: 0.0497887, curvature_1_m: -106.15, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 140.0, speed_m_s: 0.0524123, curvature_1_m: -107.746, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0551397, curvature_1_m: -108.67, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 160.0, speed_m_s: 0.0576842, curvature_1_m: -109.067, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 170.0, speed_m_s: 0.05962, curvature_1_m: -109.797, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 180.0, speed_m_s: 0.0613733, curvature_1_m: -109.709, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 190.0, speed_m_s: 0.0621329, curvature_1_m: -110.008, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0624792, curvature_1_m: -109.753, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 210.0, speed_m_s: 0.0616848, curvature_1_m: -109.657, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 220.0, speed_m_s: 0.0598998, curvature_1_m: -109.556, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 230.0, speed_m_s: 0.0572311, curvature_1_m: -109.065, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 240.0, speed_m_s: 0.0535192, curvature_1_m: -108.15, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0500105, curvature_1_m: -106.372, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0551174, curvature_1_m: 107.394, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -240.0, speed_m_s: 0.058956, curvature_1_m: 108.705, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -230.0, speed_m_s: 0.0626565, curvature_1_m: 109.477, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -220.0, speed_m_s: 0.0653581, curvature_1_m: 109.75, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -210.0, speed_m_s: 0.0669716, curvature_1_m: 109.831, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0675567, curvature_1_m: 109.843, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -190.0, speed_m_s: 0.0672668, curvature_1_m: 109.829, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -180.0, speed_m_s: 0.0662006, curvature_1_m: 109.492, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -170.0, speed_m_s: 0.064378, curvature_1_m: 109.461, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -160.0, speed_m_s: 0.0623452, curvature_1_m: 108.548, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0595482, curvature_1_m: 108.036, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -140.0, speed_m_s: 0.0568923, curvature_1_m: 106.504, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -130.0, speed_m_s: 0.0540974, curvature_1_m: 104.799, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -120.0, speed_m_s: 0.0492564, curvature_1_m: 65.3947, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -110.0, speed_m_s: 0.0460641, curvature_1_m: 55.1732, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0404064, curvature_1_m: 42.4737, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -90.0, speed_m_s: 0.0404166, curvature_1_m: 39.3872, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -80.0, speed_m_s: 0.0404558, curvature_1_m: 35.7334, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -70.0, speed_m_s: 0.0406067, curvature_1_m: 31.653, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -60.0, speed_m_s: 0.0406076, curvature_1_m: 27.6522, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.040862, curvature_1_m: 23.2159, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -40.0, speed_m_s: 0.0370608, curvature_1_m: 9.938, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -30.0, speed_m_s: 0.0369311, curvature_1_m: 7.66455, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -20.0, speed_m_s: 0.036819, curvature_1_m: 5.2152, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -10.0, speed_m_s: 0.0367412, curvature_1_m: 2.63223, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.0369729, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 10.0, speed_m_s: 0.0367412, curvature_1_m: -2.63223, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 20.0, speed_m_s: 0.036819, curvature_1_m: -5.2152, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 30.0, speed_m_s: 0.0369311, curvature_1_m: -7.66455, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 40.0, speed_m_s: 0.0370608, curvature_1_m: -9.938, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.040862, curvature_1_m: -23.2159, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 60.0, speed_m_s: 0.0406076, curvature_1_m: -27.6522, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 70.0, speed_m_s: 0.0406067, curvature_1_m: -31.653, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 80.0, speed_m_s: 0.0404558, curvature_1_m: -35.7334, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 90.0, speed_m_s: 0.0404166, curvature_1_m: -39.3872, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0404064, curvature_1_m: -42.4737, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 110.0, speed_m_s: 0.0460641, curvature_1_m: -55.1732, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 120.0, speed_m_s: 0.0492564, curvature_1_m: -65.3947, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 130.0, speed_m_s: 0.0540974, curvature_1_m: -104.799, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 140.0, speed_m_s: 0.0568923, curvature_1_m: -106.504, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0595482, curvature_1_m: -108.036, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 160.0, speed_m_s: 0.0623452, curvature_1_m: -108.548, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 170.0, speed_m_s: 0.064378, curvature_1_m: -109.461, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 180.0, speed_m_s: 0.0662006, curvature_1_m: -109.492, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 190.0, speed_m_s: 0.0672668, curvature_1_m: -109.829, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0675567, curvature_1_m: -109.843, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 210.0, speed_m_s: 0.0669716, curvature_1_m: -109.831, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 220.0, speed_m_s: 0.0653581, curvature_1_m: -109.75, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 230.0, speed_m_s: 0.0626565, curvature_1_m: -109.477, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 240.0, speed_m_s: 0.058956, curvature_1_m: -108.705, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0551174, curvature_1_m: -107.394, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0601893, curvature_1_m: 108.028, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -240.0, speed_m_s: 0.0643178, curvature_1_m: 109.014, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -230.0, speed_m_s: 0.0680011, curvature_1_m: 109.613, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -220.0, speed_m_s: 0.0705875, curvature_1_m: 109.786, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -210.0, speed_m_s: 0.0721279, curvature_1_m: 109.896, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0725933, curvature_1_m: 109.803, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -190.0, speed_m_s: 0.072233, curvature_1_m: 109.665, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -180.0, speed_m_s: 0.0711406, curvature_1_m: 109.169, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -170.0, speed_m_s: 0.0691251, curvature_1_m: 108.976, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -160.0, speed_m_s: 0.0669563, curvature_1_m: 107.995, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.064104, curvature_1_m: 107.031, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -140.0, speed_m_s: 0.0613332, curvature_1_m: 105.478, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -130.0, speed_m_s: 0.0585544, curvature_1_m: 103.199, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -120.0, speed_m_s: 0.0565101, curvature_1_m: 80.9048, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -110.0, speed_m_s: 0.0519391, curvature_1_m: 51.8833, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0520247, curvature_1_m: 48.3014, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -90.0, speed_m_s: 0.0448916, curvature_1_m: 35.4787, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -80.0, speed_m_s: 0.0453056, curvature_1_m: 31.8031, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -70.0, speed_m_s: 0.0455973, curvature_1_m: 28.2672, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -60.0, speed_m_s: 0.0459616, curvature_1_m: 24.4614, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.0465122, curvature_1_m: 20.2861, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -40.0, speed_m_s: 0.0470814, curvature_1_m: 16.1325, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -30.0, speed_m_s: 0.0475697, curvature_1_m: 12.1646, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -20.0, speed_m_s: 0.048009, curvature_1_m: 8.15458, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -10.0, speed_m_s: 0.0483868, curvature_1_m: 4.11941, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.0487887, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 10.0, speed_m_s: 0.0483868, curvature_1_m: -4.11941, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 20.0, speed_m_s: 0.048009, curvature_1_m: -8.15458, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 30.0, speed_m_s: 0.0475697, curvature_1_m: -12.1646, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 40.0, speed_m_s: 0.0470814, curvature_1_m: -16.1325, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.0465122, curvature_1_m: -20.2861, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 60.0, speed_m_s: 0.0459616, curvature_1_m: -24.4614, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 70.0, speed_m_s: 0.0455973, curvature_1_m: -28.2672, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 80.0, speed_m_s: 0.0453056, curvature_1_m: -31.8031, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 90.0, speed_m_s: 0.0448916, curvature_1_m: -35.4787, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0520247, curvature_1_m: -48.3014, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 110.0, speed_m_s: 0.0519391, curvature_1_m: -51.8833, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 120.0, speed_m_s: 0.0565101, curvature_1_m: -80.9048, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 130.0, speed_m_s: 0.0585544, curvature_1_m: -103.199, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 140.0, speed_m_s: 0.0613332, curvature_1_m: -105.478, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.064104, curvature_1_m: -107.031, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 160.0, speed_m_s: 0.0669563, curvature_1_m: -107.995, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 170.0, speed_m_s: 0.0691251, curvature_1_m: -108.976, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 180.0, speed_m_s: 0.0711406, curvature_1_m: -109.169, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 190.0, speed_m_s: 0.072233, curvature_1_m: -109.665, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0725933, curvature_1_m: -109.803, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 210.0, speed_m_s: 0.0721279, curvature_1_m: -109.896, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 220.0, speed_m_s: 0.0705875, curvature_1_m: -109.786, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 230.0, speed_m_s: 0.0680011, curvature_1_m: -109.613, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 240.0, speed_m_s: 0.0643178, curvature_1_m: -109.014, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0601893, curvature_1_m: -108.028, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0650137, curvature_1_m: 108.362, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -240.0, speed_m_s: 0.0693382, curvature_1_m: 109.249, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -230.0, speed_m_s: 0.07312, curvature_1_m: 109.651, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -220.0, speed_m_s: 0.0756845, curvature_1_m: 109.775, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -210.0, speed_m_s: 0.0771513, curvature_1_m: 109.775, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0776397, curvature_1_m: 109.62, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -190.0, speed_m_s: 0.0771253, curvature_1_m: 109.306, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -180.0, speed_m_s: 0.0759027, curvature_1_m: 108.783, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -170.0, speed_m_s: 0.0738022, curvature_1_m: 108.412, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -160.0, speed_m_s: 0.0714902, curvature_1_m: 107.403, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.068894, curvature_1_m: 105.8, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -140.0, speed_m_s: 0.0658635, curvature_1_m: 104.194, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -130.0, speed_m_s: 0.0630066, curvature_1_m: 101.789, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -120.0, speed_m_s: 0.0604654, curvature_1_m: 98.3309, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -110.0, speed_m_s: 0.0614272, curvature_1_m: 56.0249, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.0586566, curvature_1_m: 45.1484, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -90.0, speed_m_s: 0.0590756, curvature_1_m: 40.9675, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -80.0, speed_m_s: 0.0509808, curvature_1_m: 28.844, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -70.0, speed_m_s: 0.0515398, curvature_1_m: 25.4161, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -60.0, speed_m_s: 0.0521501, curvature_1_m: 21.6968, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.0528401, curvature_1_m: 17.7834, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -40.0, speed_m_s: 0.053374, curvature_1_m: 14.3987, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -30.0, speed_m_s: 0.0538841, curvature_1_m: 10.9038, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -20.0, speed_m_s: 0.0542733, curvature_1_m: 7.356, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -10.0, speed_m_s: 0.0547224, curvature_1_m: 3.69815, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.0551481, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 10.0, speed_m_s: 0.0547224, curvature_1_m: -3.69815, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 20.0, speed_m_s: 0.0542733, curvature_1_m: -7.356, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 30.0, speed_m_s: 0.0538841, curvature_1_m: -10.9038, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 40.0, speed_m_s: 0.053374, curvature_1_m: -14.3987, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.0528401, curvature_1_m: -17.7834, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 60.0, speed_m_s: 0.0521501, curvature_1_m: -21.6968, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 70.0, speed_m_s: 0.0515398, curvature_1_m: -25.4161, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 80.0, speed_m_s: 0.0509808, curvature_1_m: -28.844, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 90.0, speed_m_s: 0.0590756, curvature_1_m: -40.9675, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.0586566, curvature_1_m: -45.1484, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 110.0, speed_m_s: 0.0614272, curvature_1_m: -56.0249, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 120.0, speed_m_s: 0.0604654, curvature_1_m: -98.3309, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 130.0, speed_m_s: 0.0630066, curvature_1_m: -101.789, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 140.0, speed_m_s: 0.0658635, curvature_1_m: -104.194, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.068894, curvature_1_m: -105.8, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 160.0, speed_m_s: 0.0714902, curvature_1_m: -107.403, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 170.0, speed_m_s: 0.0738022, curvature_1_m: -108.412, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 180.0, speed_m_s: 0.0759027, curvature_1_m: -108.783, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 190.0, speed_m_s: 0.0771253, curvature_1_m: -109.306, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0776397, curvature_1_m: -109.62, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 210.0, speed_m_s: 0.0771513, curvature_1_m: -109.775, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 220.0, speed_m_s: 0.0756845, curvature_1_m: -109.775, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 230.0, speed_m_s: 0.07312, curvature_1_m: -109.651, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 240.0, speed_m_s: 0.0693382, curvature_1_m: -109.249, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0650137, curvature_1_m: -108.362, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.069713, curvature_1_m: 108.543, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -240.0, speed_m_s: 0.0741907, curvature_1_m: 109.289, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -230.0, speed_m_s: 0.0779474, curvature_1_m: 109.561, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -220.0, speed_m_s: 0.080587, curvature_1_m: 109.705, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -210.0, speed_m_s: 0.0819929, curvature_1_m: 109.534, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0824919, curvature_1_m: 109.238, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -190.0, speed_m_s: 0.0819618, curvature_1_m: 108.897, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -180.0, speed_m_s: 0.0806878, curvature_1_m: 108.223, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -170.0, speed_m_s: 0.0786239, curvature_1_m: 107.502, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -160.0, speed_m_s: 0.0759543, curvature_1_m: 106.652, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0733252, curvature_1_m: 105.048, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -140.0, speed_m_s: 0.0704872, curvature_1_m: 102.857, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -130.0, speed_m_s: 0.0676919, curvature_1_m: 100.028, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -120.0, speed_m_s: 0.0650979, curvature_1_m: 96.4124, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -110.0, speed_m_s: 0.062932, curvature_1_m: 91.7203, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.0680566, curvature_1_m: 50.6152, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -90.0, speed_m_s: 0.0663367, curvature_1_m: 38.1634, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -80.0, speed_m_s: 0.0669628, curvature_1_m: 34.0275, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -70.0, speed_m_s: 0.0588517, curvature_1_m: 23.7266, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -60.0, speed_m_s: 0.058579, curvature_1_m: 19.2199, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.0592142, curvature_1_m: 16.1158, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -40.0, speed_m_s: 0.0597222, curvature_1_m: 13.0692, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -30.0, speed_m_s: 0.0602586, curvature_1_m: 9.90824, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -20.0, speed_m_s: 0.0607109, curvature_1_m: 6.68419, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -10.0, speed_m_s: 0.0610732, curvature_1_m: 3.33359, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.0613231, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 10.0, speed_m_s: 0.0610732, curvature_1_m: -3.33359, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 20.0, speed_m_s: 0.0607109, curvature_1_m: -6.68419, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 30.0, speed_m_s: 0.0602586, curvature_1_m: -9.90824, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 40.0, speed_m_s: 0.0597222, curvature_1_m: -13.0692, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.0592142, curvature_1_m: -16.1158, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 60.0, speed_m_s: 0.058579, curvature_1_m: -19.2199, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 70.0, speed_m_s: 0.0588517, curvature_1_m: -23.7266, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 80.0, speed_m_s: 0.0669628, curvature_1_m: -34.0275, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 90.0, speed_m_s: 0.0663367, curvature_1_m: -38.1634, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.0680566, curvature_1_m: -50.6152, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 110.0, speed_m_s: 0.062932, curvature_1_m: -91.7203, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 120.0, speed_m_s: 0.0650979, curvature_1_m: -96.4124, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 130.0, speed_m_s: 0.0676919, curvature_1_m: -100.028, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 140.0, speed_m_s: 0.0704872, curvature_1_m: -102.857, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0733252, curvature_1_m: -105.048, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 160.0, speed_m_s: 0.0759543, curvature_1_m: -106.652, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 170.0, speed_m_s: 0.0786239, curvature_1_m: -107.502, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 180.0, speed_m_s: 0.0806878, curvature_1_m: -108.223, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 190.0, speed_m_s: 0.0819618, curvature_1_m: -108.897, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0824919, curvature_1_m: -109.238, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 210.0, speed_m_s: 0.0819929, curvature_1_m: -109.534, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 220.0, speed_m_s: 0.080587, curvature_1_m: -109.705, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 230.0, speed_m_s: 0.0779474, curvature_1_m: -109.561, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 240.0, speed_m_s: 0.0741907, curvature_1_m: -109.289, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.069713, curvature_1_m: -108.543, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0742893, curvature_1_m: 108.645, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -240.0, speed_m_s: 0.0788519, curvature_1_m: 109.194, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -230.0, speed_m_s: 0.0826736, curvature_1_m: 109.472, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -220.0, speed_m_s: 0.0853957, curvature_1_m: 109.485, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -210.0, speed_m_s: 0.0867719, curvature_1_m: 109.204, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0871515, curvature_1_m: 108.851, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -190.0, speed_m_s: 0.0866308, curvature_1_m: 108.396, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -180.0, speed_m_s: 0.0853326, curvature_1_m: 107.758, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -170.0, speed_m_s: 0.0833432, curvature_1_m: 106.671, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -160.0, speed_m_s: 0.0809962, curvature_1_m: 105.241, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0782133, curvature_1_m: 103.489, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -140.0, speed_m_s: 0.075301, curvature_1_m: 101.218, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -130.0, speed_m_s: 0.0724502, curvature_1_m: 98.2387, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -120.0, speed_m_s: 0.0698631, curvature_1_m: 94.3824, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -110.0, speed_m_s: 0.0677579, curvature_1_m: 89.4496, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.0662467, curvature_1_m: 83.3323, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -90.0, speed_m_s: 0.0741859, curvature_1_m: 50.3147, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -80.0, speed_m_s: 0.0746434, curvature_1_m: 32.1232, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -70.0, speed_m_s: 0.0755501, curvature_1_m: 27.8657, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -60.0, speed_m_s: 0.0767579, curvature_1_m: 23.3435, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.0715413, curvature_1_m: 17.8345, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -40.0, speed_m_s: 0.0662907, curvature_1_m: 11.9446, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -30.0, speed_m_s: 0.066818, curvature_1_m: 9.06667, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -20.0, speed_m_s: 0.0672624, curvature_1_m: 6.0833, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -10.0, speed_m_s: 0.0674958, curvature_1_m: 3.06099, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.0678468, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 10.0, speed_m_s: 0.0674958, curvature_1_m: -3.06099, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 20.0, speed_m_s: 0.0672624, curvature_1_m: -6.0833, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 30.0, speed_m_s: 0.066818, curvature_1_m: -9.06667, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 40.0, speed_m_s: 0.0662907, curvature_1_m: -11.9446, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.0715413, curvature_1_m: -17.8345, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 60.0, speed_m_s: 0.0767579, curvature_1_m: -23.3435, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 70.0, speed_m_s: 0.0755501, curvature_1_m: -27.8657, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 80.0, speed_m_s: 0.0746434, curvature_1_m: -32.1232, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 90.0, speed_m_s: 0.0741859, curvature_1_m: -50.3147, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.0662467, curvature_1_m: -83.3323, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 110.0, speed_m_s: 0.0677579, curvature_1_m: -89.4496, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 120.0, speed_m_s: 0.0698631, curvature_1_m: -94.3824, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 130.0, speed_m_s: 0.0724502, curvature_1_m: -98.2387, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 140.0, speed_m_s: 0.075301, curvature_1_m: -101.218, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0782133, curvature_1_m: -103.489, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 160.0, speed_m_s: 0.0809962, curvature_1_m: -105.241, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 170.0, speed_m_s: 0.0833432, curvature_1_m: -106.671, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 180.0, speed_m_s: 0.0853326, curvature_1_m: -107.758, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 190.0, speed_m_s: 0.0866308, curvature_1_m: -108.396, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0871515, curvature_1_m: -108.851, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 210.0, speed_m_s: 0.0867719, curvature_1_m: -109.204, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 220.0, speed_m_s: 0.0853957, curvature_1_m: -109.485, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 230.0, speed_m_s: 0.0826997, curvature_1_m: -109.51, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 240.0, speed_m_s: 0.0788262, curvature_1_m: -109.287, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0742829, curvature_1_m: -108.59, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 7.29802, speed_m_s: 0.000571816}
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
    - [86.15518274949925, 86.15518274949925, 86.15518274949925, 66.5588405660793, 54.88018992282596, 54.88018992282596, 54.88018992282596,
      54.88018992282596, 54.88018992282596, 54.88018992282596, 54.88018992282596, 54.88018992282596, 54.88018992282596, 54.88018992282596,
      54.88018992282596, 54.88018992282596, 54.88018992282596, 54.88018992282596, 38.62464317545319, 38.15909207904427, 38.15909207904427,
      38.15909207904427, 38.15909207904427, 23.522136075983575, 14.195881580931548, -9.237055564881302e-13, -14.195881580931058,
      -23.522136075984747, -38.15909207904417, -38.15909207904417, -38.15909207904417, -38.15909207904417, -38.6246431754573,
      -54.880189922767734, -54.880189922767734, -54.880189922767734, -54.880189922767734, -54.880189922767734, -54.880189922767734,
      -54.880189922767734, -54.880189922767734, -54.880189922767734, -54.880189922767734, -54.880189922767734, -54.880189922767734,
      -54.880189922767734, -54.880189922767734, -66.55884056608207, -86.15518274948737, -86.15518274948737, -86.15518274948737]
    - [58.51335703274846, 58.51335703274846, 58.51335703274846, 58.51335703274846, 58.51335703274846, 58.51335703274846, 58.51335703274846,
      58.51335703274846, 58.51335703274846, 58.51335703274846, 58.51335703274846, 58.51335703274846, 58.51335703274846, 58.51335703274846,
      58.51335703274846, 58.51335703274846, 58.51335703274846, 45.396050146411255, 38.92884129167648, 38.92884129167648, 38.92884129167648,
      38.92884129167648, 38.92884129167648, 15.209512960890436, 3.751423375539801, -2.913225216616411e-13, -3.751423375540945,
      -15.209512960888873, -38.928841291666224, -38.928841291666224, -38.928841291666224, -38.928841291666224, -38.928841291666224,
      -45.39605014616404, -58.51335703184391, -58.51335703184391, -58.51335703184391, -58.51335703184391, -58.51335703184391,
      -58.51335703184391, -58.51335703184391, -58.51335703184391, -58.51335703184391, -58.51335703184391, -58.51335703184391,
      -58.51335703184391, -58.51335703184391, -58.51335703184391, -58.51335703184391, -58.51335703184391, -58.51335703184391]
    - [63.61379485089313, 63.61379485089313, 63.61379485089313, 63.61379485089313, 63.61379485089313, 63.61379485089313, 63.61379485089313,
      63.61379485089313, 63.61379485089313, 63.61379485089313, 63.61379485089313, 63.61379485089313, 63.61379485089313, 63.61379485089313,
      63.61379485089313, 63.61379485089313, 63.61379485089313, 44.27092612472452, 41.58961715056049, 41.58961715056049, 37.20978698201579,
      37.20978698201579, 37.20978698201579, 22.566012306809306, 10.985204332769761, 2.0605739337042905e-13, -10.985204332769356,
      -22.566012306809675, -37.20978698202009, -37.20978698202009, -37.20978698202009, -41.589617150592005, -41.589617150592005,
      -44.27092612475403, -63.613794850822075, -63.613794850822075, -63.613794850822075, -63.613794850822075, -63.613794850822075,
      -63.613794850822075, -63.613794850822075, -63.613794850822075, -63.613794850822075, -63.613794850822075, -63.613794850822075,
      -63.613794850822075, -63.613794850822075, -63.613794850822075, -63.613794850822075, -63.613794850822075, -63.613794850822075]
    - [78.41231382376347, 78.41231382376347, 78.41231382376347, 78.41231382376347, 78.41231382376347, 78.41231382376347, 78.41231382376347,
      78.41231382376347, 78.41231382376347, 78.41231382376347, 78.41231382376347, 78.41231382376347, 78.41231382376347, 78.41231382376347,
      78.41231382376347, 77.3039419462602, 49.36810215075198, 49.36810215075198, 49.36810215075198, 47.79961696622324, 36.688713072297304,
      35.88208642837035, 31.401245698367255, 28.296194603934254, 16.821035296140412, -4.440892098500626e-13, -16.821035296140288,
      -28.296194603933458, -31.401245698367582, -35.88208642836896, -36.688713072285154, -47.79961696622159, -49.36810215068837,
      -49.36810215068837, -49.36810215068837, -77.30394194627344, -78.41231382775668, -78.41231382775668, -78.41231382775668,
      -78.41231382775668, -78.41231382775668, -78.41231382775668, -78.41231382775668, -78.41231382775668, -78.41231382775668,
      -78.41231382775668, -78.41231382775668, -78.41231382775668, -78.41231382775668, -78.41231382775668, -78.41231382775668]
    - [92.63722180473087, 92.63722180473087, 92.63722180473087, 92.63722180473087, 92.63722180473087, 92.63722180473087, 92.63722180473087,
      92.63722180473087, 92.63722180473087, 92.63722180473087, 92.63722180473087, 92.63722180473087, 92.63722180473087, 92.63722180473087,
      67.21544688303425, 67.21544688303425, 51.23936448711242, 51.23936448711242, 51.23936448711242, 50.66757054954917, 46.78405236538866,
      43.43893351628374, 30.20036338056241, 23.582790871313932, 11.327691109696696, 1.3500311979441904e-13, -11.327691109696751,
      -23.582790871315986, -30.200363380559168, -43.43893351628091, -46.78405236541364, -50.66757054955091, -51.239364487181795,
      -51.239364487181795, -51.239364487181795, -67.2154468827047, -67.2154468827047, -92.63722181513175, -92.63722181513175,
      -92.63722181513175, -92.63722181513175, -92.63722181513175, -92.63722181513175, -92.63722181513175, -92.63722181513175,
      -92.63722181513175, -92.63722181513175, -92.63722181513175, -92.63722181513175, -92.63722181513175, -92.63722181513175]
    - [100.79608608788271, 100.79608608788271, 100.79608608788271, 100.79608608788271, 100.79608608788271, 100.79608608788271,
      100.79608608788271, 100.79608608788271, 100.79608608788271, 100.79608608788271, 100.79608608788271, 100.79608608788271,
      100.79608608788271, 96.15665659463242, 64.56632467808012, 64.56632467808012, 48.28082803005671, 48.28082803005671, 48.28082803005671,
      48.28082803005671, 44.832491282378314, 40.273443432999144, 36.420524194423535, 27.65420475293243, 13.065744090668204,
      -4.867217739956686e-13, -13.065744090669345, -27.654204752928877, -36.42052419442705, -40.2734434330155, -44.832491282337344,
      -48.2808280299955, -48.2808280299955, -48.2808280299955, -48.2808280299955, -64.56632468121796, -64.56632468121796,
      -96.15665657265666, -100.79608604927671, -100.79608604927671, -100.79608604927671, -100.79608604927671, -100.79608604927671,
      -100.79608604927671, -100.79608604927671, -100.79608604927671, -100.79608604927671, -100.79608604927671, -100.79608604927671,
      -100.79608604927671, -100.79608604927671]
    - [104.12703129768765, 104.12703129768765, 104.12703129768765, 104.12703129768765, 104.12703129768765, 104.12703129768765,
      104.12703129768765, 104.12703129768765, 104.12703129768765, 104.12703129768765, 104.12703129768765, 104.12703129768765,
      104.12703129768765, 67.37446408300829, 65.63942558466765, 65.63942558466765, 44.72457670115263, 44.26000322284375, 44.26000322284375,
      44.26000322284375, 41.26284709761339, 37.33491732772025, 30.41471472123625, 20.4246404084014, 10.1336993347347, -8.597567102697212e-13,
      -10.133699334730856, -20.42464040840835, -30.414714721234944, -37.334917327697795, -41.262847097602645, -44.26000322313858,
      -44.26000322313858, -44.26000322313858, -44.72457669159623, -65.63942556565792, -65.63942556565792, -67.37446415349726,
      -104.12703125612359, -104.12703125612359, -104.12703125612359, -104.12703125612359, -104.12703125612359, -104.12703125612359,
      -104.12703125612359, -104.12703125612359, -104.12703125612359, -104.12703125612359, -104.12703125612359, -104.12703125612359,
      -104.12703125612359]
    - [106.81169373562867, 106.81169373562867, 106.81169373562867, 106.81169373562867, 106.81169373562867, 106.81169373562867,
      106.81169373562867, 106.81169373562867, 106.81169373562867, 106.81169373562867, 106.81169373562867, 106.81169373562867,
      103.37883176675695, 61.47376985124042, 61.47376985124042, 61.47376985124042, 49.57453748666039, 39.083085515272245,
      39.083085515272245, 39.083085515272245, 36.05839748975298, 31.819125073423216, 25.583575065982323, 17.95389162853617,
      9.245876476832223, -1.4210854715202004e-12, -9.245876476826183, -17.95389162856057, -25.58357506590051, -31.819125073596133,
      -36.05839748959634, -39.083085515021374, -39.083085515021374, -39.083085515021374, -49.574537470928476, -61.47376988781784,
      -61.47376988781784, -61.47376988781784, -103.37883175181028, -106.81169427605495, -106.81169427605495, -106.81169427605495,
      -106.81169427605495, -106.81169427605495, -106.81169427605495, -106.81169427605495, -106.81169427605495, -106.81169427605495,
      -106.81169427605495, -106.81169427605495, -106.81169427605495]
    - [108.37211294754005, 108.37211294754005, 108.37211294754005, 108.37211294754005, 108.37211294754005, 108.37211294754005,
      108.37211294754005, 108.37211294754005, 108.37211294754005, 108.37211294754005, 108.37211294754005, 108.37211294754005,
      99.60555409717705, 58.22469812599952, 58.22469812599952, 58.22469812599952, 58.22469812599952, 35.099464636626266, 33.993845070763356,
      33.993845070763356, 30.248045827796957, 25.0649886128638, 19.881788286040845, 13.467236276601426, 6.444197333229795,
      -1.7905676941154525e-12, -6.444197333221496, -13.467236276628228, -19.881788285940587, -25.064988613259914, -30.248045826579784,
      -33.99384507312999, -33.99384507312999, -35.09946464300417, -58.22469810539983, -58.22469810539983, -58.22469810539983,
      -58.22469810539983, -99.60555331777233, -108.37211077307151, -108.37211077307151, -108.37211077307151, -108.37211077307151,
      -108.37211077307151, -108.37211077307151, -108.37211077307151, -108.37211077307151, -108.37211077307151, -108.37211077307151,
      -108.37211077307151, -108.37211077307151]
    - [109.03694624240372, 109.03694624240372, 109.03694624240372, 109.03694624240372, 109.03694624240372, 109.03694624240372,
      109.03694624240372, 109.03694624240372, 109.03694624240372, 109.03694624240372, 109.03694624240372, 109.03694624240372,
      100.71060219525084, 65.73788426961022, 57.785935980317646, 53.63889878432051, 53.63889878432051, 40.698928912416214,
      26.526114591287275, 26.526114591287275, 24.45715182258821, 19.04931935324224, 14.078841742788569, 9.426749275209353,
      4.686946369044755, -5.684341886080802e-14, -4.686946369039973, -9.426749275238151, -14.07884174269067, -19.049319353444517,
      -24.457151822024812, -26.526114592524095, -26.526114592524095, -40.698928844355436, -53.638898873236194, -53.638898873236194,
      -57.785935792160934, -65.73788414112116, -100.71060693148415, -109.03695255357955, -109.03695255357955, -109.03695255357955,
      -109.03695255357955, -109.03695255357955, -109.03695255357955, -109.03695255357955, -109.03695255357955, -109.03695255357955,
      -109.03695255357955, -109.03695255357955, -109.03695255357955]
    - [109.24059322327606, 109.24059322327606, 109.24059322327606, 109.24059322327606, 109.24059322327606, 109.24059322327606,
      109.24059322327606, 109.24059322327606, 109.24059322327606, 109.24059322327606, 109.24059322327606, 109.24059322327606,
      108.7077982704334, 74.2920801877002, 51.10735173722699, 47.844774957160794, 47.844774957160794, 47.844774957160794,
      32.835794251121285, 17.249319696443216, 14.736072034368682, 14.736072034368682, 12.645182257944207, 8.311537719937647,
      4.258339508800702, -6.110667527536862e-13, -4.258339508800397, -8.311537719927223, -12.645182257954495, -14.736072034461266,
      -14.736072034461266, -17.249319696255917, -32.83579423828511, -47.844774990990324, -47.844774990990324, -47.844774990990324,
      -51.107351067216364, -74.29208142803091, -108.707805896278, -109.24057690176598, -109.24057690176598, -109.24057690176598,
      -109.24057690176598, -109.24057690176598, -109.24057690176598, -109.24057690176598, -109.24057690176598, -109.24057690176598,
      -109.24057690176598, -109.24057690176598, -109.24057690176598]
    - [109.33193578997214, 109.33193578997214, 109.33193578997214, 109.33193578997214, 109.33193578997214, 109.33193578997214,
      109.33193578997214, 109.33193578997214, 109.33193578997214, 109.33193578997214, 108.82577643756306, 108.82577643756306,
      108.82577643756306, 82.63654048010406, 45.92651368151457, 45.92651368151457, 41.75853327020754, 39.60940625295512, 38.55255855517071,
      27.259739682572715, 17.43500470130146, 8.876714678476723, 6.408585404695003, 4.653864795625552, 2.289151329121623, -5.684341886080801e-13,
      -2.2891513291200525, -4.653864795625154, -6.40858540477096, -8.87671467808935, -17.435004701408317, -27.259739687377504,
      -38.55255853259115, -39.60940625922498, -41.75853321152571, -45.926513804568934, -45.926513804568934, -82.63654072072461,
      -108.82577790108712, -108.82577790108712, -108.82577790108712, -109.33198200701017, -109.33198200701017, -109.33198200701017,
      -109.33198200701017, -109.33198200701017, -109.33198200701017, -109.33198200701017, -109.33198200701017, -109.33198200701017,
      -109.33198200701017]
    - [109.4049567401865, 109.4049567401865, 109.4049567401865, 109.4049567401865, 109.4049567401865, 109.4049567401865, 109.4049567401865,
      109.4049567401865, 109.4049567401865, 109.3989186994016, 107.6990627304314, 107.0262419120408, 107.0262419120408, 98.78616217436704,
      53.73822149851821, 44.249923821115885, 38.38724026978274, 32.54812873024407, 30.847321157237456, 29.03514978126833,
      26.23749121871623, 15.3833519735158, 10.629754045626278, 7.432869644504123, 3.7084640484880396, -9.947598300641403e-14,
      -3.708464048486263, -7.432869644507697, -10.629754045533382, -15.383351973971621, -26.237491218272737, -29.03514978028177,
      -30.8473211593475, -32.54812877668689, -38.387240214110996, -44.24992377043094, -53.7382220011237, -98.78616228661942,
      -107.02624455846399, -107.02624455846399, -107.69903910008145, -109.39895190106924, -109.40482423220865, -109.40482423220865,
      -109.40482423220865, -109.40482423220865, -109.40482423220865, -109.40482423220865, -109.40482423220865, -109.40482423220865,
      -109.40482423220865]
    - [109.42904680659788, 109.42904680659788, 109.42904680659788, 109.42904680659788, 109.42904680659788, 109.42904680659788,
      109.42904680659788, 109.42904680659788, 108.81035346837282, 108.5174623409171, 107.2359897078728, 104.75441638670092,
      104.74260884363343, 104.74260884363343, 68.86438347653537, 42.783861560299485, 42.783861560299485, 29.79918558406645,
      25.189531732086337, 23.021123133744382, 17.90915381633321, 16.582844582562316, 13.725006229566318, 9.107453189384962,
      4.60296811276563, -2.2737367544323206e-13, -4.602968112760649, -9.10745318942761, -13.72500622946766, -16.582844582799474,
      -17.909153814883872, -23.021123135637914, -25.189531739621565, -29.79918553123874, -42.783861366901135, -42.783861366901135,
      -68.86438491844395, -104.74260637734109, -104.74260637734109, -104.75442630696851, -107.23597304870472, -108.5175039231529,
      -108.81030222088239, -109.42944689990262, -109.42944689990262, -109.42944689990262, -109.42944689990262, -109.42944689990262,
      -109.42944689990262, -109.42944689990262, -109.42944689990262]
    - [109.35408233592103, 109.35408233592103, 109.35408233592103, 109.35408233592103, 109.35408233592103, 109.35408233592103,
      109.35408233592103, 108.9994127674216, 108.06253206671663, 107.62402884000223, 106.37334928295562, 104.95338739616605,
      100.29338816329636, 100.29338816329636, 93.90705989900438, 54.48537729792994, 36.543594245232725, 36.543594245232725,
      25.35986691844326, 19.57412105140193, 16.94871376149294, 12.87970071516532, 8.877347422789704, 5.8561625138823885, 2.9244638163432555,
      -2.0961010704922955e-12, -2.9244638163381893, -5.856162513880449, -8.87734742271897, -12.879700715359924, -16.94871376233985,
      -19.574121054460065, -25.35986690097775, -36.54359419665772, -36.54359419665772, -54.485378105364646, -93.90706229705953,
      -100.29338814676427, -100.29338814676427, -104.95338644738621, -106.37334503169048, -107.62404835210748, -108.06244954740093,
      -108.99919837021643, -109.35288724372877, -109.35288724372877, -109.35288724372877, -109.35288724372877, -109.35288724372877,
      -109.35288724372877, -109.35288724372877]
    - [109.2449791212328, 109.2449791212328, 109.2449791212328, 109.2449791212328, 109.2449791212328, 109.2449791212328, 109.1262037659646,
      108.41346426105788, 107.51566614858164, 106.70605810513328, 105.54680472832203, 104.2141766457654, 99.92255016063064,
      99.92255016063064, 99.92255016063064, 70.919135693958, 41.11024681769786, 38.45947593507218, 27.53868598205893, 18.248650922763552,
      16.344108284648136, 13.595008087536876, 10.962454319981617, 7.747703420958771, 3.8537134519883836, -4.263256414560601e-14,
      -3.853713451983367, -7.747703420998221, -10.962454319956791, -13.595008087736659, -16.344108282170282, -18.248650921398806,
      -27.53868599162429, -38.45947607900575, -41.110246870672555, -70.91913435267791, -99.92254812024447, -99.92254812024447,
      -99.92254812024447, -104.21419464700645, -105.54676768875453, -106.7061235258989, -107.51553339923605, -108.41430063646493,
      -109.12655314164272, -109.24707199871801, -109.24707199871801, -109.24707199871801, -109.24707199871801, -109.24707199871801,
      -109.24707199871801]
    - [109.20698222862562, 109.20698222862562, 109.20698222862562, 109.20698222862562, 109.20698222862562, 109.20698222862562,
      108.77595484526628, 108.30691258035719, 107.57253488243317, 106.30769106978651, 104.6009139544984, 102.92943596684748,
      99.70877236138993, 97.34426872790607, 90.54522753623318, 90.54522753623318, 62.430537738351305, 30.91264274586669, 29.275106957186793,
      24.691659450495983, 19.418068216619794, 11.97961345405868, 9.425553134951066, 6.401461746256778, 3.178571947562965,
      -1.7216450487467228e-11, -3.1785719474724345, -6.401461746612242, -9.425553133697917, -11.979613457968, -19.418068205745,
      -24.69165947708879, -29.27510690443866, -30.912642782583717, -62.430538310018854, -90.54522034507073, -90.54522034507073,
      -97.34430782261498, -99.70868174749351, -102.92962223739862, -104.60053086635787, -106.30851365207175, -107.57066678912523,
      -108.31130371331383, -108.76613717673689, -109.22289997311637, -109.22289997311637, -109.22289997311637, -109.22289997311637,
      -109.22289997311637, -109.22289997311637]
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
    - [0.0006332368685082879, 0.0006879442480301328, 0.0010237813445537862, 0.0016323808498749572, 0.0023374753900864227,
      0.003035097281144215, 0.003494255317390009, 0.003448047012976363, 0.0046061968934242616, 0.007066056278688334, 0.011387503576984107,
      0.012786446460795343, 0.012701584815529899, 0.012899522834716508, 0.012172378732372702, 0.011321999719005577, 0.009774222164262408,
      0.011026492080452383, 0.012115407462829936, 0.010916977080960913, 0.009001843429456619, 0.007890317550619835, 0.006356335887778675,
      0.006771213171560486, 0.005863620035184314, 0.005614912317256804, 0.005863620035183925, 0.006771213171561194, 0.006356335887778765,
      0.007890317550620033, 0.009001843429457248, 0.010916977080961343, 0.012115407462829755, 0.011026492080452952, 0.009774222164262322,
      0.011321999719005575, 0.012172378732373023, 0.012899522834715762, 0.012701584815532812, 0.012786446460792465, 0.011387503576988098,
      0.00706605627867459, 0.004606196893445905, 0.0034480470129502694, 0.0034942553174286753, 0.003035097281171071, 0.0023374753899181784,
      0.0016323808503279494, 0.0010237813416960437, 0.0006879442544956975, 0.0006332368692193914]
    - [0.0014169698340600863, 0.002067107830689828, 0.0028698042230330383, 0.0034722835968527513, 0.002702638121563441, 0.0016395663491416037,
      0.0027829570682802785, 0.005946143023588791, 0.009796834524398383, 0.012122225167978121, 0.013415208046141526, 0.014410251127308949,
      0.014319420468636181, 0.013849220692374148, 0.012517723503283028, 0.011461440008137104, 0.011888653963861628, 0.013014137161263222,
      0.012716191253372583, 0.011630563214750195, 0.009510014626358435, 0.008218099016772977, 0.007429089444535459, 0.008398192065619921,
      0.008955737737088644, 0.008763767824215448, 0.008955737737088488, 0.008398192065619777, 0.0074290894445357405, 0.0082180990167732,
      0.009510014626358537, 0.011630563214751432, 0.012716191253371588, 0.013014137161256911, 0.011888653963867837, 0.011461440008144782,
      0.012517723503289434, 0.013849220692445164, 0.014319420468728751, 0.014410251127247876, 0.013415208046055185, 0.012122225167628954,
      0.00979683452543691, 0.005946143022113657, 0.0027829570619335615, 0.0016395663409929171, 0.002702638110715408, 0.0034722835767989125,
      0.002869804215529141, 0.0020671078605422116, 0.0014169699528954892]
    - [0.003410594228200161, 0.0034088530690839446, 0.0038263788941904665, 0.0043250786407588405, 0.004479541334260125, 0.004979981532869195,
      0.007734499260849353, 0.011385651157446046, 0.014973360798496524, 0.01655646261002818, 0.01662523636514194, 0.016938498375682846,
      0.016414649127481536, 0.01553746918541759, 0.014185985143313116, 0.013612222394714216, 0.014432095503801154, 0.01466343713761146,
      0.013389898633245629, 0.012536851006519467, 0.01029500739021624, 0.009015468324475171, 0.008308923452135355, 0.008717967822184838,
      0.00900146967648861, 0.008687121645574392, 0.0090014696764888, 0.00871796782218516, 0.008308923452135764, 0.009015468324475607,
      0.010295007390215508, 0.01253685100651833, 0.013389898633245734, 0.01466343713760844, 0.01443209550380911, 0.013612222394693863,
      0.014185985143307803, 0.015537469185388418, 0.01641464912735337, 0.01693849837560969, 0.016625236365482278, 0.01655646260986302,
      0.014973360799554518, 0.011385651154185937, 0.007734499242294484, 0.004979981517689394, 0.004479541336437469, 0.004325078643051857,
      0.0038263788981836005, 0.003408853053604032, 0.0034105942199057705]
    - [0.00516544875460996, 0.005367063490178396, 0.005614683716127949, 0.006848120957808939, 0.010246711402937309, 0.013767193256430173,
      0.017013641532200814, 0.018673563428670686, 0.020066543889446058, 0.020761821538470143, 0.020824585243796198, 0.020394146548558426,
      0.01947989606706858, 0.01814861703555599, 0.017266984314278824, 0.01700910217746256, 0.01697234379873896, 0.015908121325026812,
      0.014013146273815147, 0.013506135047416813, 0.012305879923952524, 0.011226713339268998, 0.01012568538553063, 0.009082063596644926,
      0.008572089584364125, 0.008377135902319742, 0.008572089584363897, 0.009082063596644544, 0.010125685385530575, 0.011226713339268796,
      0.012305879923952644, 0.013506135047417947, 0.01401314627381806, 0.01590812132502451, 0.016972343798737147, 0.01700910217744615,
      0.017266984314326994, 0.018148617035469595, 0.019479896067285073, 0.020394146548751775, 0.020824585243550867, 0.020761821537782048,
      0.020066543889564185, 0.018673563430324003, 0.017013641502827328, 0.013767193246904364, 0.01024671143981384, 0.0068481210139510265,
      0.005614683750005539, 0.005367063390732807, 0.005165448397493995]
    - [0.007718789055162122, 0.010076236123846135, 0.012170782672833893, 0.01550850462973881, 0.019232505151195265, 0.021125635284806585,
      0.022778354929772406, 0.024091761139191564, 0.02527949954309926, 0.02533475096598541, 0.02497188872019703, 0.024009744164314555,
      0.023094595142072596, 0.02136554045711784, 0.020131189552774886, 0.019050301085893576, 0.018548387538613213, 0.017929413825822034,
      0.015781806256205285, 0.014355611158646135, 0.013827989930691615, 0.013688402998472224, 0.012876620114678371, 0.012322166536862196,
      0.012190696675475055, 0.012141407120091964, 0.012190696675475319, 0.012322166536862647, 0.012876620114678619, 0.013688402998470581,
      0.013827989930690777, 0.014355611158645455, 0.015781806256198915, 0.017929413825823127, 0.018548387538620772, 0.01905030108599311,
      0.02013118955288445, 0.021365540457034586, 0.023094595142295667, 0.02400974416313459, 0.02497188872110166, 0.025334750967142838,
      0.02527949954367792, 0.024091761139252835, 0.02277835493395657, 0.021125635336394607, 0.01923250520123567, 0.01550850468233307,
      0.01217078271305584, 0.01007623604312334, 0.007718788624811246]
    - [0.015949412304160256, 0.017421191418708674, 0.020242340592565616, 0.02348676435988475, 0.02474782716663554, 0.026004315913184944,
      0.028158267159559658, 0.029870866512706012, 0.03032916604467644, 0.030261901146656032, 0.029224451397734906, 0.02816831302975832,
      0.02694411791278947, 0.023833799251751678, 0.02209619971155452, 0.021066281950887524, 0.020706184242801393, 0.02009074655702704,
      0.018744579612610595, 0.016835822164615134, 0.015029594840237286, 0.014237450000625372, 0.014148087509204234, 0.014324107180142834,
      0.014298035346921902, 0.014164775916706899, 0.014298035346922025, 0.014324107180142159, 0.014148087509203293, 0.014237450000626987,
      0.015029594840241195, 0.016835822164612425, 0.018744579612622544, 0.020090746557030328, 0.02070618424275975, 0.021066281950924963,
      0.022096199711324784, 0.02383379925133941, 0.026944117912406692, 0.028168313029580606, 0.02922445140102489, 0.030261901137734377,
      0.030329166049543905, 0.029870866501602717, 0.028158267198269856, 0.026004316013495052, 0.02474782711815789, 0.02348676429879419,
      0.020242340552459746, 0.01742119148532761, 0.015949412746771672]
    - [0.023057858907085563, 0.024473261660780635, 0.026233094592720035, 0.0277329942893709, 0.029658642765607337, 0.032703012796908,
      0.034823874965473095, 0.035784948581951304, 0.03566785297611285, 0.0349699546602584, 0.03381810641897615, 0.032694718496085386,
      0.029562989073747898, 0.024817860755085415, 0.023999612719750277, 0.023325907066708954, 0.022882680487146905, 0.022124501409979024,
      0.02094812442074573, 0.020099189950269616, 0.018919411746657323, 0.017177736645341737, 0.01606835505190562, 0.015576397047027932,
      0.01533174272500068, 0.015405940078726471, 0.01533174272500065, 0.01557639704702878, 0.016068355051909046, 0.01717773664534119,
      0.018919411746648126, 0.020099189950259982, 0.020948124420803082, 0.022124501409940257, 0.02288268048720933, 0.023325907066778766,
      0.023999612719339865, 0.024817860755117525, 0.029562989074189947, 0.03269471849681285, 0.033818106414631524, 0.034969954662986,
      0.035667853006941946, 0.03578494852958349, 0.03482387485626525, 0.03270301269778453, 0.029658642576554355, 0.027732994293610782,
      0.026233094586032155, 0.024473261761834366, 0.023057859650312807]
    - [0.0292540042605299, 0.0301248458788909, 0.031314577491609846, 0.03345407868025351, 0.0368531542366098, 0.03930144955933931,
      0.040788185825342854, 0.04133185950388317, 0.0411586403090505, 0.03992523929984075, 0.03853519975660332, 0.03680158902564462,
      0.031765506901282194, 0.02653595323444638, 0.026457088443705486, 0.02567267773200795, 0.02493076334907609, 0.024469353106887023,
      0.023315946290165066, 0.02222788489218154, 0.021410058749710074, 0.0208353957239732, 0.02045984550400832, 0.019748960269159732,
      0.01942701646182641, 0.01988709524668196, 0.019427016461826666, 0.019748960269159378, 0.02045984550399923, 0.020835395723968843,
      0.021410058749736352, 0.02222788489220889, 0.023315946290101086, 0.024469353106794968, 0.024930763349268015, 0.025672677731483212,
      0.026457088444510144, 0.026535953235429035, 0.0317655068992707, 0.03680158902129051, 0.038535199761495616, 0.03992523931287894,
      0.041158640235632496, 0.04133185954085824, 0.040788186140350076, 0.039301449841720106, 0.036853154583398114, 0.03345407908633587,
      0.03131457751067438, 0.030124845981673566, 0.02925400243784254]
    - [0.0348556756461554, 0.035524042842723896, 0.03709508994235741, 0.04019943187888739, 0.04358875357796821, 0.04561730011009151,
      0.0468444052586149, 0.0471677073352829, 0.04660209174263216, 0.04522832370121504, 0.043477291086621996, 0.04149175584051431,
      0.035206421918877434, 0.028975589277726303, 0.02866240572562162, 0.028293461644355363, 0.0275338785315626, 0.026833715986876172,
      0.02594556261717669, 0.024814436957549806, 0.023881649110837178, 0.023523446497896762, 0.02339312524129122, 0.023652295973830225,
      0.02410467608327849, 0.0245637444174504, 0.02410467608327701, 0.023652295973833563, 0.023393125241295262, 0.023523446497927175,
      0.023881649110789105, 0.024814436957482748, 0.025945562617151037, 0.02683371598723776, 0.027533878531199193, 0.028293461644664616,
      0.02866240572643909, 0.028975589270719637, 0.03520642191418896, 0.04149175585307275, 0.04347729108678114, 0.04522832365957261,
      0.04660209182916005, 0.04716770752503212, 0.04684440441887364, 0.04561729906730552, 0.04358875278691953, 0.04019943093202337,
      0.03709508929509213, 0.03552404371681683, 0.0348556805497048]
    - [0.040452200353178806, 0.04134970103872396, 0.04351401319372823, 0.047030487136474626, 0.05000621583646382, 0.05205493644051425,
      0.053013984949601176, 0.05282734017603212, 0.05179140744706824, 0.05053320553793116, 0.048606290658351085, 0.04624606948425612,
      0.040333359469484374, 0.03355188918205678, 0.031681757949085586, 0.03121469308478056, 0.030804001952052528, 0.029738931710518612,
      0.02864360530922034, 0.028154178854048518, 0.02788458269782309, 0.027592943009419085, 0.027522865111152834, 0.027567985115142184,
      0.027504056406072758, 0.027638321985430685, 0.027504056406078108, 0.027567985115137337, 0.027522865111133676, 0.027592943009379024,
      0.0278845826977065, 0.02815417885437552, 0.028643605309511398, 0.02973893171053187, 0.030804001951009057, 0.031214693087162026,
      0.03168175794511511, 0.03355188916558775, 0.040333359450940486, 0.046246069454304393, 0.04860629065373166, 0.050533205587583056,
      0.05179140747851238, 0.052827339443877144, 0.05301398609359978, 0.05205494064952919, 0.05000621790367116, 0.047030488886782386,
      0.043514015396373305, 0.04134969921856922, 0.04045218707241852]
    - [0.046336280639786995, 0.04733027425069513, 0.049820824727975374, 0.05360654568237877, 0.05646229499906502, 0.058307784276644084,
      0.05882079076498952, 0.058715848444717, 0.05759866639375767, 0.055592438032413136, 0.05364902070693321, 0.05112263104766282,
      0.047140302127672014, 0.03962617193300711, 0.034671472598158316, 0.03400157435566824, 0.03437501771267733, 0.034125732979445024,
      0.03314305021793763, 0.03216599508652126, 0.031827101849480004, 0.03148999610244344, 0.03150210074838705, 0.03123285350898201,
      0.03095771511699361, 0.03131159268214763, 0.03095771511698441, 0.031232853508980245, 0.03150210074843157, 0.031489996102585995,
      0.03182710185028542, 0.03216599508632678, 0.03314305021362449, 0.03412573297648959, 0.03437501771421533, 0.03400157435693367,
      0.034671472595633704, 0.03962617194414192, 0.047140302133985436, 0.05112263095641148, 0.05364902090041582, 0.05559243779108587,
      0.057598666432965746, 0.058715849145180965, 0.05882079306580513, 0.05830777021908663, 0.05646228748291852, 0.05360654423767159,
      0.04982082455308417, 0.04733026157224955, 0.046336314284268175]
    - [0.052194706768012834, 0.05331000909415807, 0.05602361246031998, 0.06012231640645109, 0.0627147877668983, 0.06440281000947562,
      0.06490524450945652, 0.06429263474147698, 0.06311977501919491, 0.06105119500994757, 0.05890596101813875, 0.055809011472392145,
      0.05377725977785422, 0.04818100784676635, 0.04179648029103413, 0.03846217834395462, 0.03737893495148253, 0.037838882070878224,
      0.03836428725076001, 0.03768732220395019, 0.036471690352859194, 0.034817487323558355, 0.03448466907298432, 0.034466101144021356,
      0.03437531160730019, 0.034748678217017104, 0.034375311607299966, 0.03446610114405889, 0.03448466907293383, 0.034817487323410695,
      0.03647169035358903, 0.03768732220321041, 0.038364287247361906, 0.03783888207701079, 0.0373789349600717, 0.03846217833931085,
      0.041796480308454585, 0.04818100789787987, 0.053777259846007536, 0.055809011408153544, 0.05890596114044974, 0.061051194443850675,
      0.06311977680479884, 0.0642926308594921, 0.06490523113321593, 0.06440283698912252, 0.06271483247543763, 0.06012229009092174,
      0.05602364365158525, 0.05330999305333207, 0.052194626701060884]
    - [0.05806431288133529, 0.05950425687706129, 0.06231269591802413, 0.06621364287484247, 0.06884393540010673, 0.07027759812083226,
      0.07052212454609116, 0.07010158203507838, 0.06867532300336399, 0.06644391234071985, 0.06416888280460026, 0.06055378161451908,
      0.05833723541879011, 0.05545873304825236, 0.051317797435026305, 0.04716249602401845, 0.043439112962066324, 0.04196277172381913,
      0.04290942497935243, 0.04369862190297886, 0.043898612051847245, 0.04321760359131357, 0.04291624925343653, 0.04305269761026386,
      0.04339463704682553, 0.04377961051794698, 0.04339463704689066, 0.04305269761019222, 0.04291624925240315, 0.04321760359037008,
      0.04389861205305851, 0.04369862190330194, 0.042909424983831386, 0.04196277172954651, 0.04343911294429323, 0.04716249598114992,
      0.051317797400029036, 0.055458733003085424, 0.0583372354859203, 0.060553781511052784, 0.06416888295658561, 0.0664439116884878,
      0.06867532381912562, 0.07010158008664114, 0.07052214495731716, 0.07027759553712461, 0.06884375069349723, 0.06621371944717643,
      0.062312672376313175, 0.0595043028271226, 0.058064499455303516]
    - [0.0637221104084723, 0.06536318337224929, 0.06828587364517108, 0.07227661108635677, 0.07473850867958659, 0.07613127609771184,
      0.07638792630243546, 0.07568241091543557, 0.07420646321275552, 0.07167122028728896, 0.06952360445718583, 0.06639371477466538,
      0.06311916426175544, 0.06036944527253839, 0.05861423655046571, 0.0575825513533894, 0.055157441619106296, 0.050957391188530266,
      0.04906874578754987, 0.049858997627424954, 0.051284045604607795, 0.05179008800410412, 0.052276511364188455, 0.0526359678785849,
      0.05316113001164568, 0.05387964449675103, 0.053161130011671394, 0.0526359678787864, 0.052276511363062265, 0.05179008800401122,
      0.05128404560606705, 0.04985899760866145, 0.04906874578326003, 0.0509573912070334, 0.05515744158181021, 0.057582551290411364,
      0.05861423651017121, 0.06036944516085727, 0.06311916441446463, 0.0663937145358033, 0.06952360490110263, 0.07167121982761554,
      0.07420646482596335, 0.07568240703765927, 0.07638792311686964, 0.07613119520405938, 0.07473886571733392, 0.07227698047749329,
      0.06828502271132704, 0.0653635628176432, 0.06372164705896624]
    - [0.06904052607225374, 0.07068789350791573, 0.07377381689510364, 0.07778972810468332, 0.08038048907101566, 0.08163118253410434,
      0.08200895137951242, 0.0811090042155603, 0.07964710834779284, 0.0770516665341377, 0.07429669222849337, 0.07160913190075813,
      0.06847503875955102, 0.06517721414342163, 0.06348184840007631, 0.06529945760544792, 0.06632174398492295, 0.06273450890286696,
      0.05752085342937264, 0.05584959791855141, 0.0574285426241144, 0.05852230281124301, 0.05929932653390355, 0.05978850784830539,
      0.060169648345861595, 0.06062987585194401, 0.06016964834577823, 0.05978850784824876, 0.059299326534726915, 0.058522302815538406,
      0.05742854262293676, 0.055849597899148444, 0.057520853461815055, 0.06273450904007095, 0.066321744112712, 0.06529945768418302,
      0.063481848507224, 0.06517721398947006, 0.06847503891707282, 0.07160913161709581, 0.07429669278796212, 0.0770516648741948,
      0.0796471103025593, 0.08110899952726303, 0.08200898978248027, 0.08163121158786199, 0.08038042822387956, 0.07778711435698135,
      0.07377618373366017, 0.07069177053824542, 0.06904180571627473]
    - [0.07254290822262618, 0.07435721976694044, 0.07745302533102337, 0.08128227046504258, 0.08398682157974185, 0.08521942499163251,
      0.0855531769446636, 0.08477303059895826, 0.08330197003389056, 0.08077648103338647, 0.07769865906930194, 0.07495749402984879,
      0.0720685381019924, 0.06880601832165863, 0.0665623872882149, 0.06819130083360152, 0.07114981646480294, 0.07046176316522547,
      0.0666733672751979, 0.06441848520294297, 0.06412884644169793, 0.0637416104862887, 0.06401117579212949, 0.06454861601755293,
      0.06483651844942098, 0.06504949949414374, 0.06483651844944137, 0.06454861601772408, 0.06401117579151401, 0.06374161047815832,
      0.06412884644615774, 0.06441848522534986, 0.06667336729708867, 0.07046176340788797, 0.0711498171498768, 0.06819130142980548,
      0.06656238718494263, 0.06880601852071855, 0.07206853758393672, 0.07495749489274217, 0.07769865741873339, 0.08077648494476483,
      0.08330196397422523, 0.08477304740406688, 0.08555308430531994, 0.0852195536751125, 0.08398622667367747, 0.08128744098056132,
      0.07744978955673888, 0.07434626954234003, 0.0725408424946069]
    - [0.07429138027085234, 0.07619448278952787, 0.0790919628536913, 0.08316289630083969, 0.08590718790185471, 0.0870593989965261,
      0.08728068066346278, 0.0865241853510196, 0.08492305082515826, 0.0826619817350658, 0.08006942054632654, 0.07702804503488846,
      0.0738837437648184, 0.07120471280737264, 0.0682557214739653, 0.06690078660909338, 0.07155264023029086, 0.07459258156673727,
      0.07524952862220587, 0.0763681331156952, 0.07284519568285729, 0.06716717220416428, 0.06653850249139016, 0.06734549728766293,
      0.06742329397130599, 0.06802260559320926, 0.06742329397082301, 0.0673454972876601, 0.06653850249955444, 0.06716717214445769,
      0.07284519568721504, 0.07636813331579449, 0.07524952848853833, 0.07459258152968701, 0.07155264200293804, 0.06690078875503437,
      0.06825571913448647, 0.07120471612017194, 0.07388373801503528, 0.0770280559858251, 0.08006939834185027, 0.08266203025806165,
      0.08492293292755729, 0.08652451418132001, 0.08727962622652158, 0.08706311458038948, 0.08589379595656749, 0.08320863241506869,
      0.07906718754202734, 0.07613516438991923, 0.07428479935624674]
  residuals:
    curvature_1_m: [-0.8143, 4.719, 0.134, -6.633, -12.86, -19.55, -20.56, -16.43, -6.569, -2.887, 0.381, 8.422, 12.65, 15.83,
      19.98, 25.16, 29.46, 2.944, -1.064, 0.3468, -1.13, 0.2994, 4.335, -0.5988, 0.3226, 5.578e-13, -0.3226, 0.5988, -4.335,
      -0.2994, 1.13, -0.3468, 1.064, -2.944, -29.46, -25.16, -19.98, -15.83, -12.65, -8.422, -0.381, 2.887, 6.569, 16.43,
      20.56, 19.55, 12.86, 6.633, -0.134, -4.719, 0.8143, -14.66, -23.05, -26.79, -26.84, -22.1, -13.35, -7.19, -4.733, -0.2113,
      8.745, 12.83, 16.1, 20.63, 24.54, 28.09, 13.32, 3.753, -1.704, 0.1317, 0.2298, -0.09889, -0.2435, 1.915, -4.22, -0.05495,
      7.294e-14, 0.05495, 4.22, -1.915, 0.2435, 0.09889, -0.2298, -0.1317, 1.704, -3.753, -13.32, -28.09, -24.54, -20.63,
      -16.1, -12.83, -8.745, 0.2113, 4.733, 7.19, 13.35, 22.1, 26.84, 26.79, 23.05, 14.66, -37.88, -31.73, -23.37, -13.78,
      -10.92, -9.437, -8.027, 3.749, 7.831, 11.93, 15.38, 18.42, 21.13, 24.46, 9.368, -0.4419, -3.082, 0.7504, -0.2138, 0.517,
      -0.9434, -0.352, 0.2131, 1.164, 0.6129, 1.242e-13, -0.6129, -1.164, -0.2131, 0.352, 0.9434, -0.517, 0.2138, -0.7504,
      3.082, 0.4419, -9.368, -24.46, -21.13, -18.42, -15.38, -11.93, -7.831, -3.749, 8.027, 9.437, 10.92, 13.78, 23.37, 31.73,
      37.88, -25.16, -16.07, -15.47, -15.24, -14.3, -6.351, 0.07851, 4.028, 7.114, 9.845, 11.84, 13.68, 15.95, 24.56, -6.949,
      3.961, -1.189, 0.7553, 0.3938, -0.443, 0.5033, 1.068, -1.231, -0.9099, -0.8155, 1.066e-13, 0.8155, 0.9099, 1.231, -1.068,
      -0.5033, 0.443, -0.3938, -0.7553, 1.189, -3.961, 6.949, -24.56, -15.95, -13.68, -11.84, -9.845, -7.114, -4.028, -0.07851,
      6.351, 14.3, 15.24, 15.47, 16.07, 25.16, -15.82, -17.5, -17.39, -17.88, -7.49, -1.894, 0.6736, 2.57, 4.417, 6.162, 7.647,
      8.722, 12.03, -5.167, -1.098, 7.37, -1.516, 0.2911, 0.1257, 0.2044, -0.2535, -0.6665, 0.7192, 1.086, 0.5157, 2.325e-13,
      -0.5157, -1.086, -0.7192, 0.6665, 0.2535, -0.2044, -0.1257, -0.2911, 1.516, -7.37, 1.098, 5.167, -12.03, -8.722, -7.647,
      -6.162, -4.417, -2.57, -0.6736, 1.894, 7.49, 17.88, 17.39, 17.5, 15.82, -16.08, -16.41, -17.37, -6.806, -2.946, -0.7261,
      0.3066, 1.976, 2.886, 4.352, 4.989, 6.692, 16.08, 0.302, -0.2272, 7.792, -1.341, 0.3715, 0.4331, -0.1852, 0.154, 0.3177,
      -0.2184, -0.6961, -0.4132, 2.731e-13, 0.4132, 0.6961, 0.2184, -0.3177, -0.154, 0.1852, -0.4331, -0.3715, 1.341, -7.792,
      0.2272, -0.302, -16.08, -6.692, -4.989, -4.352, -2.886, -1.976, -0.3066, 0.7261, 2.946, 6.806, 17.37, 16.41, 16.08,
      -12.96, -14.96, -7.294, -2.892, -1.099, -0.2525, 0.6084, 1.44, 2.736, 3.404, 3.862, 5.973, -3.043, -2.801, -0.1729,
      6.565, -2.52, 0.3094, 0.3081, -0.0976, -0.01692, -0.1811, 0.05491, 0.2917, 0.2339, -7.293e-15, -0.2339, -0.2917, -0.05491,
      0.1811, 0.01692, 0.0976, -0.3081, -0.3094, 2.52, -6.565, 0.1729, 2.801, 3.043, -5.973, -3.862, -3.404, -2.736, -1.44,
      -0.6084, 0.2525, 1.099, 2.892, 7.294, 14.96, 12.96, -12.25, -8.358, -3.664, -1.827, -0.6905, -0.1101, 0.5513, 1.057,
      1.95, 2.355, 2.99, 6.381, -0.6966, -0.1942, 0.5196, 3.816, -6.457, 0.2099, 0.385, -0.152, 0.07828, 0.06842, -0.007686,
      -0.08248, -0.07658, -7.641e-14, 0.07658, 0.08248, 0.007686, -0.06842, -0.07828, 0.152, -0.385, -0.2099, 6.457, -3.816,
      -0.5196, 0.1942, 0.6966, -6.381, -2.99, -2.355, -1.95, -1.057, -0.5513, 0.1101, 0.6905, 1.827, 3.664, 8.358, 12.25,
      -9.317, -5.168, -2.37, -1.169, -0.4467, 0.004726, 0.2851, 0.7967, 1.261, 1.505, 1.825, 6.775, -1.132, -0.8748, 0.2169,
      0.176, 6.628, -1.165, 0.5332, -0.05833, 0.05653, -0.04843, 0.005108, -0.007715, -0.00989, -2.517e-13, 0.00989, 0.007715,
      -0.005108, 0.04843, -0.05653, 0.05833, -0.5332, 1.165, -6.628, -0.176, -0.2169, 0.8748, 1.132, -6.775, -1.825, -1.505,
      -1.261, -0.7967, -0.2851, -0.004726, 0.4467, 1.169, 2.37, 5.168, 9.317, -6.603, -3.524, -1.504, -0.6047, -0.08899, 0.06852,
      0.4798, 0.918, 0.8783, 0.7367, 0.9593, 5.429, -6.034, 5.472, -0.8861, -0.573, 2.619, -5.618, 0.342, 0.3614, -0.3756,
      0.04335, 0.109, 0.09049, 0.03033, -4.914e-13, -0.03033, -0.09049, -0.109, -0.04335, 0.3756, -0.3614, -0.342, 5.618,
      -2.619, 0.573, 0.8861, -5.472, 6.034, -5.429, -0.9593, -0.7367, -0.8783, -0.918, -0.4798, -0.06852, 0.08899, 0.6047,
      1.504, 3.524, 6.603, -4.412, -2.112, -0.7281, -0.06046, 0.1555, 0.4278, 0.4191, 0.6444, 0.8326, 0.3508, 0.1003, 1.986,
      -14.64, 1.03, -0.3008, 0.2247, -0.4193, 3.773, -4.231, 0.4813, 0.5555, -0.06704, -0.4339, -0.2181, -0.09957, -6.2e-15,
      0.09957, 0.2181, 0.4339, 0.06704, -0.5555, -0.4813, 4.231, -3.773, 0.4193, -0.2247, 0.3008, -1.03, 14.64, -1.986, -0.1003,
      -0.3508, -0.8326, -0.6444, -0.4191, -0.4278, -0.1555, 0.06046, 0.7281, 2.112, 4.412, -2.924, -1.146, -0.2308, 0.2604,
      0.3614, 0.457, 0.7122, 0.4134, 0.5198, -0.01653, -0.2542, -0.1753, 13.08, -4.256, -0.143, 0.4469, -0.3045, -0.4786,
      3.315, -5.173, -1.123, 0.7556, 0.7114, 0.4364, 0.2181, 1.959e-13, -0.2181, -0.4364, -0.7114, -0.7556, 1.123, 5.173,
      -3.315, 0.4786, 0.3045, -0.4469, 0.143, 4.256, -13.08, 0.1753, 0.2542, 0.01654, -0.5198, -0.4134, -0.7122, -0.4569,
      -0.3614, -0.2604, 0.2309, 1.146, 2.924, -1.973, -0.6616, 0.11, 0.3831, 0.4637, 0.4756, 0.4626, 0.1339, 0.1692, -0.1263,
      -0.02132, -0.8787, 6.735, -5.978, 6.15, -0.7216, 0.5219, -0.003246, -0.6437, 1.303, 3.734, -2.339, -0.8559, -0.6219,
      -0.3094, -5.555e-14, 0.3094, 0.6219, 0.8559, 2.339, -3.734, -1.303, 0.6437, 0.003246, -0.5219, 0.7216, -6.15, 5.978,
      -6.735, 0.8787, 0.02131, 0.1263, -0.1692, -0.1339, -0.4626, -0.4756, -0.4637, -0.3832, -0.11, 0.6616, 1.973, -1.383,
      -0.397, 0.2021, 0.3754, 0.4846, 0.3922, 0.2751, -0.06308, -0.02302, -0.08143, 0.2569, -0.5286, 0.9141, 0.3024, -1.785,
      5.509, -1.555, 0.6654, 0.04423, -0.9374, -0.5705, 0.8849, 0.9117, 0.5349, 0.2835, -3.807e-13, -0.2835, -0.5349, -0.9117,
      -0.8849, 0.5705, 0.9374, -0.04423, -0.6654, 1.555, -5.509, 1.785, -0.3024, -0.9141, 0.5286, -0.2569, 0.08144, 0.02301,
      0.06306, -0.275, -0.3922, -0.4846, -0.3753, -0.202, 0.3971, 1.383, -1.041, -0.1539, 0.2482, 0.3722, 0.372, 0.227, 0.03129,
      -0.03871, 0.06677, -0.018, 0.006871, 0.01797, -0.7929, 9.102, -7.214, 0.1404, 3.552, -1.337, 0.4968, 0.4099, 0.05888,
      -0.3416, -0.515, -0.2993, -0.1435, -2.543e-13, 0.1435, 0.2993, 0.515, 0.3416, -0.05888, -0.4099, -0.4968, 1.337, -3.552,
      -0.1404, 7.214, -9.102, 0.7929, -0.01796, -0.006873, 0.018, -0.06677, 0.03873, -0.03124, -0.2271, -0.3721, -0.3723,
      -0.2483, 0.1538, 1.041, -0.7808, -0.03521, 0.2369, 0.3809, 0.2147, -0.01762, -0.0152, 0.003458, -0.04052, 0.05386, -0.1296,
      0.3533, -0.5283, -0.00697, 14.12, -1.06, -0.5667, 1.275, -0.7834, 0.06651, -0.01555, 0.07654, 0.1328, 0.097, 0.0306,
      -6.594e-14, -0.0306, -0.097, -0.1328, -0.07654, 0.01555, -0.06651, 0.7834, -1.275, 0.5667, 1.06, -14.12, 0.00697, 0.5283,
      -0.3533, 0.1296, -0.05386, 0.04051, -0.00344, 0.01518, 0.01738, -0.2146, -0.3807, -0.2367, 0.03539, 0.781, -0.562, -0.01275,
      0.2654, 0.2779, 0.03975, -0.007449, -0.004225, 0.01355, -0.01495, 0.02802, -0.05322, 0.08946, -0.1524, 0.2802, -0.8955,
      5.081, -0.853, 0.1848, 0.05974, -0.02706, 0.08234, -0.1086, 0.05745, -0.03454, 0.003024, -3.606e-12, -0.003024, 0.03454,
      -0.05745, 0.1086, -0.08234, 0.02706, -0.05974, -0.1848, 0.853, -5.081, 0.8955, -0.2802, 0.1524, -0.08943, 0.05316, -0.02792,
      0.01476, -0.01318, 0.0038, 0.006153, -0.02637, -0.262, -0.2867, -0.06433, 0.6325]
    speed_m_s: [4.084e-06, -3.162e-06, -5.202e-06, 5.707e-06, 1.317e-06, 4.03e-05, -1.559e-05, 3.01e-05, -4.389e-05, 1.825e-05,
      3.054e-05, -3.236e-05, 1.902e-05, -1.837e-06, -2.063e-06, 3.745e-05, -0.0006553, 4.323e-05, -9.171e-06, 7.915e-06, -1.969e-05,
      3.376e-05, -4.543e-05, 4.014e-05, -3.605e-05, 8.36e-06, -3.605e-05, 4.014e-05, -4.543e-05, 3.376e-05, -1.969e-05, 7.915e-06,
      -9.171e-06, 4.323e-05, -0.0006553, 3.745e-05, -2.063e-06, -1.837e-06, 1.902e-05, -3.236e-05, 3.054e-05, 1.825e-05, -4.389e-05,
      3.01e-05, -1.559e-05, 4.03e-05, 1.317e-06, 5.707e-06, -5.202e-06, -3.162e-06, 4.084e-06, -1.999e-05, 4.901e-06, 5.265e-05,
      4.526e-05, -0.0001754, -0.0005918, -0.0002534, 1.295e-05, 4.885e-05, -5.031e-05, 7.539e-06, 7.836e-06, -3.124e-05, 5.123e-05,
      -7.68e-05, -1.901e-05, -2.099e-05, 0.0002894, -5.762e-05, 0.0001159, -5.7e-05, 7.605e-05, -0.0002967, 0.0009778, 0.0001484,
      1.245e-05, 0.0001484, 0.0009778, -0.0002967, 7.605e-05, -5.7e-05, 0.0001159, -5.762e-05, 0.0002894, -2.099e-05, -1.901e-05,
      -7.68e-05, 5.123e-05, -3.124e-05, 7.836e-06, 7.539e-06, -5.031e-05, 4.885e-05, 1.295e-05, -0.0002534, -0.0005918, -0.0001754,
      4.526e-05, 5.265e-05, 4.901e-06, -1.999e-05, 0.0007503, 1.559e-05, -0.0009829, -0.001441, -2.806e-05, 0.0007698, 0.001134,
      -2.479e-05, -4.372e-06, 1.936e-07, 1.592e-05, -2.466e-05, 3.296e-05, -4.625e-05, 2.8e-05, 2.085e-05, 4.987e-05, -4.281e-05,
      1.259e-05, 1.957e-05, -4.833e-05, -4.601e-05, 3.442e-05, -5.936e-05, -0.0001588, -0.0001481, -0.0001588, -5.936e-05,
      3.442e-05, -4.601e-05, -4.833e-05, 1.957e-05, 1.259e-05, -4.281e-05, 4.987e-05, 2.085e-05, 2.8e-05, -4.625e-05, 3.296e-05,
      -2.466e-05, 1.592e-05, 1.936e-07, -4.372e-06, -2.479e-05, 0.001134, 0.0007698, -2.806e-05, -0.001441, -0.0009829, 1.559e-05,
      0.0007503, -0.0004477, -0.001809, -0.0002031, 0.0004451, 0.0007132, 5.753e-05, -4.084e-05, 2.227e-05, 6.529e-06, -1.407e-05,
      2.849e-05, -9.949e-06, 2.258e-05, -3.416e-05, 0.0002102, -0.0002104, 4.097e-06, 4.623e-06, -5.062e-05, 3.97e-05, 7.731e-05,
      0.0001213, -5.081e-05, 1.281e-05, 1.066e-05, 1.972e-05, 1.066e-05, 1.281e-05, -5.081e-05, 0.0001213, 7.731e-05, 3.97e-05,
      -5.062e-05, 4.623e-06, 4.097e-06, -0.0002104, 0.0002102, -3.416e-05, 2.258e-05, -9.949e-06, 2.849e-05, -1.407e-05, 6.529e-06,
      2.227e-05, -4.084e-05, 5.753e-05, 0.0007132, 0.0004451, -0.0002031, -0.001809, -0.0004477, -1.156e-05, 5.158e-05, 5.786e-05,
      0.0004888, -0.0002089, -0.0002038, -2.201e-05, 1.829e-05, -1.991e-05, 2.128e-06, 1.992e-06, -6.473e-05, 0.0001982, -0.0004157,
      5.2e-05, -0.0001065, 4.997e-05, 8.194e-06, 1.209e-05, -9.586e-05, -4.606e-05, 7.373e-06, 5.779e-05, 1.985e-05, 3.355e-05,
      2.414e-05, 3.355e-05, 1.985e-05, 5.779e-05, 7.373e-06, -4.606e-05, -9.586e-05, 1.209e-05, 8.194e-06, 4.997e-05, -0.0001065,
      5.2e-05, -0.0004157, 0.0001982, -6.473e-05, 1.992e-06, 2.128e-06, -1.991e-05, 1.829e-05, -2.201e-05, -0.0002038, -0.0002089,
      0.0004888, 5.786e-05, 5.158e-05, -1.156e-05, 0.0005786, -5.599e-05, 0.0002907, -0.0004567, -5.381e-06, 1.426e-05, 7.45e-05,
      -6.485e-05, 5.51e-05, -1.556e-05, -5.021e-06, 2.345e-05, 0.001141, -0.0001914, 0.0001144, -4.769e-05, 4.237e-05, -9.949e-05,
      0.0001242, 1.361e-05, -1.599e-05, -3.875e-05, -4.026e-05, 8.138e-06, -4.851e-06, -1.463e-05, -4.851e-06, 8.138e-06,
      -4.026e-05, -3.875e-05, -1.599e-05, 1.361e-05, 0.0001242, -9.949e-05, 4.237e-05, -4.769e-05, 0.0001144, -0.0001914,
      0.001141, 2.345e-05, -5.021e-06, -1.556e-05, 5.51e-05, -6.485e-05, 7.45e-05, 1.426e-05, -5.381e-06, -0.0004567, 0.0002907,
      -5.599e-05, 0.0005786, -4.148e-05, 0.0002537, -0.0001387, -3.865e-05, 4.168e-05, 1.585e-06, -2.404e-05, 3.529e-05, -3.716e-05,
      1.332e-05, -2.391e-05, 0.0007615, -0.0008683, -5.351e-05, 5.946e-05, -5.421e-05, 5.116e-05, -1.449e-05, -2.814e-05,
      1.109e-05, 8.186e-05, -1.22e-06, -1.42e-05, -3.701e-05, -2.95e-05, -2.098e-05, -2.95e-05, -3.701e-05, -1.42e-05, -1.22e-06,
      8.186e-05, 1.109e-05, -2.814e-05, -1.449e-05, 5.116e-05, -5.421e-05, 5.946e-05, -5.351e-05, -0.0008683, 0.0007615, -2.391e-05,
      1.332e-05, -3.716e-05, 3.529e-05, -2.404e-05, 1.585e-06, 4.168e-05, -3.865e-05, -0.0001387, 0.0002537, -4.148e-05, 2.356e-05,
      -3.049e-05, -1.718e-06, 0.0001055, -2.895e-05, 1.471e-05, -1.947e-05, 5.69e-06, -7.2e-06, 1.611e-05, -3.998e-05, 0.001547,
      -0.0003686, 5.408e-05, 2.868e-05, -3.024e-05, 3.172e-06, 5.085e-06, 2.987e-06, -1.057e-05, -2.566e-05, 1.699e-05, 6.933e-05,
      2.879e-05, -1.43e-05, 4.439e-05, -1.43e-05, 2.879e-05, 6.933e-05, 1.699e-05, -2.566e-05, -1.057e-05, 2.987e-06, 5.085e-06,
      3.172e-06, -3.024e-05, 2.868e-05, 5.408e-05, -0.0003686, 0.001547, -3.998e-05, 1.611e-05, -7.2e-06, 5.69e-06, -1.947e-05,
      1.471e-05, -2.895e-05, 0.0001055, -1.718e-06, -3.049e-05, 2.356e-05, -7.37e-06, -1.81e-06, -1.165e-05, 2.837e-06, 4.077e-06,
      -2.135e-05, 1.556e-05, 1.258e-05, 7.999e-06, -3.147e-05, 8.893e-06, 0.001935, -0.0002755, -7.09e-05, 3.321e-05, -2.225e-05,
      1.241e-05, 5.718e-06, 2.081e-05, -1.274e-05, -2.592e-06, -6.353e-06, -4.327e-05, -4.256e-06, 2.254e-05, 3.075e-05, 2.254e-05,
      -4.256e-06, -4.327e-05, -6.353e-06, -2.592e-06, -1.274e-05, 2.081e-05, 5.718e-06, 1.241e-05, -2.225e-05, 3.321e-05,
      -7.09e-05, -0.0002755, 0.001935, 8.893e-06, -3.147e-05, 7.999e-06, 1.258e-05, 1.556e-05, -2.135e-05, 4.077e-06, 2.837e-06,
      -1.165e-05, -1.81e-06, -7.371e-06, 4.688e-06, -1.506e-05, 3.083e-05, -1.37e-05, -1.202e-05, 3.337e-05, -3.282e-06, -4.631e-05,
      3.571e-05, -6.778e-06, -1.72e-05, 0.001701, -0.001133, 0.0007126, 3.397e-05, -3.211e-05, 2.981e-05, -0.0001874, 1.35e-05,
      4.281e-06, -1.428e-05, -2.814e-05, -6.485e-06, -5.663e-06, -3.337e-05, -3.979e-05, -3.337e-05, -5.663e-06, -6.485e-06,
      -2.814e-05, -1.428e-05, 4.281e-06, 1.35e-05, -0.0001874, 2.981e-05, -3.211e-05, 3.397e-05, 0.0007126, -0.001133, 0.001701,
      -1.72e-05, -6.778e-06, 3.571e-05, -4.631e-05, -3.282e-06, 3.337e-05, -1.202e-05, -1.37e-05, 3.083e-05, -1.506e-05, 4.692e-06,
      -4.817e-07, 2.442e-07, -2.008e-05, 1.33e-05, 2.74e-05, -4.954e-05, 2.09e-05, 3.1e-05, -5.58e-05, 4.395e-05, -5.486e-05,
      0.0009014, -0.002222, -2.671e-05, -1.469e-05, 0.0001447, -4.039e-05, 0.0001047, -0.000388, 2.208e-05, 0.0001064, 0.0001096,
      3.91e-05, 2.745e-05, 2.776e-05, 5.518e-05, 2.776e-05, 2.745e-05, 3.91e-05, 0.0001096, 0.0001064, 2.208e-05, -0.000388,
      0.0001047, -4.039e-05, 0.0001447, -1.469e-05, -2.671e-05, -0.002222, 0.0009014, -5.486e-05, 4.395e-05, -5.58e-05, 3.1e-05,
      2.09e-05, -4.954e-05, 2.74e-05, 1.33e-05, -2.008e-05, 2.456e-07, -4.925e-07, 1.243e-05, -2.724e-05, 5.025e-05, -2.995e-05,
      -1.955e-05, 5.061e-05, -0.0001131, 5.801e-05, -3.266e-05, 3.878e-05, -5.894e-05, 5.526e-05, 0.001891, -0.001235, -0.001424,
      8.587e-06, 0.0001377, -3.295e-05, 0.000253, -0.001101, -0.0005573, -5.446e-05, 1.108e-05, 4.075e-06, -2.843e-05, 2.4e-05,
      -2.843e-05, 4.075e-06, 1.108e-05, -5.446e-05, -0.0005573, -0.001101, 0.000253, -3.295e-05, 0.0001377, 8.587e-06, -0.001424,
      -0.001235, 0.001891, 5.526e-05, -5.894e-05, 3.878e-05, -3.266e-05, 5.801e-05, -0.0001131, 5.061e-05, -1.956e-05, -2.995e-05,
      5.025e-05, -2.725e-05, 1.245e-05, -7.943e-06, -2.076e-05, -3.044e-06, 1.949e-05, 4.701e-06, -4.072e-07, 6.37e-06, -4.859e-06,
      -4.717e-05, 6.236e-05, -2.01e-05, -4.37e-05, 0.0003614, -7.047e-06, 0.001034, -0.001657, -5.194e-05, 0.0001774, -2.474e-05,
      5.179e-05, 0.0008974, -0.002101, -0.001949, -0.002091, -0.00233, -0.002301, -0.00233, -0.002091, -0.001949, -0.002101,
      0.0008974, 5.179e-05, -2.474e-05, 0.0001774, -5.194e-05, -0.001657, 0.001034, -7.047e-06, 0.0003614, -4.37e-05, -2.01e-05,
      6.236e-05, -4.717e-05, -4.858e-06, 6.371e-06, -4.117e-07, 4.71e-06, 1.952e-05, -3.054e-06, -2.076e-05, -7.985e-06, 1.494e-05,
      2.504e-06, 1.517e-05, -1.848e-05, 3.176e-06, -1.386e-05, -1.482e-05, 5.086e-05, -2.69e-05, 3.051e-05, -5.06e-05, 2.601e-05,
      -4.744e-05, 0.0008718, -0.0007691, 0.002134, -0.002309, -0.0002947, 3.437e-05, -0.000199, -2.257e-05, 0.0006299, 0.001077,
      0.001289, 0.001285, 0.00138, 0.001285, 0.001289, 0.001077, 0.0006299, -2.257e-05, -0.000199, 3.437e-05, -0.0002947,
      -0.002309, 0.002134, -0.0007691, 0.0008718, -4.744e-05, 2.601e-05, -5.06e-05, 3.051e-05, -2.69e-05, 5.086e-05, -1.483e-05,
      -1.386e-05, 3.185e-06, -1.854e-05, 1.512e-05, 2.609e-06, 1.501e-05, -1.395e-05, -4.003e-05, 1.544e-05, -1.159e-05, -8.568e-06,
      1.356e-05, -2.717e-05, 1.053e-07, -3.963e-05, -4.933e-06, 4.322e-05, -2.773e-05, 4.954e-06, -0.0002383, 0.00189, -2.704e-05,
      0.002641, -0.00231, 5.547e-06, 0.0003574, 4.273e-05, -4.778e-05, -1.465e-05, -2.77e-05, -4.294e-05, 2.071e-05, -4.294e-05,
      -2.77e-05, -1.465e-05, -4.778e-05, 4.273e-05, 0.0003574, 5.547e-06, -0.00231, 0.002641, -2.704e-05, 0.00189, -0.0002383,
      4.954e-06, -2.773e-05, 4.322e-05, -4.933e-06, -3.963e-05, 1.056e-07, -2.717e-05, 1.356e-05, -8.59e-06, -1.158e-05, 1.575e-05,
      -4.047e-05, -1.408e-05, 2.307e-05, 5.347e-06, 2.179e-05, 2.454e-05, -5.5e-06, 2.444e-05, 6.515e-06, 1.089e-05, 4.879e-05,
      -2.666e-05, 1.7e-05, -4.389e-06, 0.000187, -1.338e-05, -0.001824, 0.002113, 0.0006812, 0.00426, -0.0007144, -5.428e-05,
      1.809e-05, 3.133e-07, 1.946e-05, 1.798e-05, 7.159e-06, 1.062e-05, 7.159e-06, 1.798e-05, 1.946e-05, 3.133e-07, 1.809e-05,
      -5.428e-05, -0.0007144, 0.00426, 0.0006812, 0.002113, -0.001824, -1.338e-05, 0.000187, -4.389e-06, 1.7e-05, -2.666e-05,
      4.879e-05, 1.089e-05, 6.517e-06, 2.443e-05, -5.478e-06, 2.456e-05, 2.146e-05, 5.797e-06, 2.317e-05, -2.104e-06, -2.556e-05,
      8.54e-06, -9.258e-07, -1.009e-05, -1.964e-07, -1.093e-05, 5.364e-06, -2.133e-05, 1.561e-05, -2.284e-05, 2.161e-05, -4.271e-05,
      5.089e-05, -3.362e-05, -0.002714, 0.001628, -3.704e-05, -2.441e-05, 0.00158, 8.887e-06, -0.001276, 1.98e-05, 5.315e-06,
      -2.833e-05, 2.401e-05, -2.833e-05, 5.315e-06, 1.98e-05, -0.001276, 8.887e-06, 0.00158, -2.441e-05, -3.704e-05, 0.001628,
      -0.002714, -3.362e-05, 5.089e-05, -4.271e-05, 2.161e-05, -2.283e-05, 1.561e-05, -2.132e-05, 5.325e-06, -1.081e-05, -5.919e-07,
      -8.96e-06, -3.251e-06, 1.139e-05, -2.723e-05, -1.87e-06]
