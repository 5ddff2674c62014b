# Calibration table of the turning-radius lookup: robot tethered, substrate paper, 160 Hz square. Written by `calibrate` (docs/calibration.md).
format: footpad_robot/calibration_table/1
robot: tethered
substrate: paper
frequency_hz: 160.0
waveform: square
min_speed_m_s: 0.0006
provenance:
  command: calibrate --robot tethered --substrate paper --freq 160 --seconds 6 --bias=-250:250:10 --jobs 2 --out config/calibration/tethered_paper_160.yaml
  vpp: [100.0, 125.0, 150.0, 175.0, 200.0, 225.0, 250.0, 275.0, 300.0, 325.0, 350.0, 375.0, 400.0, 425.0, 450.0, 475.0, 500.0]
  bias_v: [-250.0, -240.0, -230.0, -220.0, -210.0, -200.0, -190.0, -180.0, -170.0, -160.0, -150.0, -140.0, -130.0, -120.0,
    -110.0, -100.0, -90.0, -80.0, -70.0, -60.0, -50.0, -40.0, -30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0,
    70.0, 80.0, 90.0, 100.0, 110.0, 120.0, 130.0, 140.0, 150.0, 160.0, 170.0, 180.0, 190.0, 200.0, 210.0, 220.0, 230.0, 240.0,
    250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 2
  run_time_s: 31.4
  fit: grid resolution (robot_control.lookup_fit.grid_fit_options)
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 7.10299e-05, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -240.0, speed_m_s: 0.000246257, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -230.0, speed_m_s: 0.000250586, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -220.0, speed_m_s: 0.000305652, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -210.0, speed_m_s: 0.000457095, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.000654731, curvature_1_m: 90.7703, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -190.0, speed_m_s: 0.000849603, curvature_1_m: 90.857, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -180.0, speed_m_s: 0.00163151, curvature_1_m: 50.7745, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -170.0, speed_m_s: 0.00282644, curvature_1_m: 25.0867, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -160.0, speed_m_s: 0.00432985, curvature_1_m: 14.0573, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.00588547, curvature_1_m: 14.1238, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -140.0, speed_m_s: 0.00668131, curvature_1_m: 23.6026, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -130.0, speed_m_s: 0.0102495, curvature_1_m: 37.5837, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -120.0, speed_m_s: 0.0146132, curvature_1_m: 42.5729, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -110.0, speed_m_s: 0.0178556, curvature_1_m: 47.9798, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.020291, curvature_1_m: 57.3584, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -90.0, speed_m_s: 0.0215612, curvature_1_m: 58.7398, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -80.0, speed_m_s: 0.0172272, curvature_1_m: 44.926, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -70.0, speed_m_s: 0.0165479, curvature_1_m: 42.6678, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -60.0, speed_m_s: 0.0155423, curvature_1_m: 34.4072, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.0147462, curvature_1_m: 35.006, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -40.0, speed_m_s: 0.0135255, curvature_1_m: 35.4599, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -30.0, speed_m_s: 0.0118941, curvature_1_m: 24.8004, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -20.0, speed_m_s: 0.0140954, curvature_1_m: 9.14966, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -10.0, speed_m_s: 0.0132154, curvature_1_m: 6.02097, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.0126283, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 10.0, speed_m_s: 0.0132154, curvature_1_m: -6.02097, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 20.0, speed_m_s: 0.0140954, curvature_1_m: -9.14966, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 30.0, speed_m_s: 0.0118941, curvature_1_m: -24.8004, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 40.0, speed_m_s: 0.0135255, curvature_1_m: -35.4599, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.0147462, curvature_1_m: -35.006, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 60.0, speed_m_s: 0.0155423, curvature_1_m: -34.4072, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 70.0, speed_m_s: 0.0165479, curvature_1_m: -42.6678, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 80.0, speed_m_s: 0.0172272, curvature_1_m: -44.926, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 90.0, speed_m_s: 0.0215612, curvature_1_m: -58.7398, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.020291, curvature_1_m: -57.3584, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 110.0, speed_m_s: 0.0178556, curvature_1_m: -47.9798, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 120.0, speed_m_s: 0.0146132, curvature_1_m: -42.5729, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 130.0, speed_m_s: 0.0102495, curvature_1_m: -37.5837, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 140.0, speed_m_s: 0.00668131, curvature_1_m: -23.6026, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.00588547, curvature_1_m: -14.1238, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 160.0, speed_m_s: 0.00432985, curvature_1_m: -14.0573, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 170.0, speed_m_s: 0.00282644, curvature_1_m: -25.0867, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 180.0, speed_m_s: 0.00163151, curvature_1_m: -50.7745, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 190.0, speed_m_s: 0.000849603, curvature_1_m: -90.857, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.000654731, curvature_1_m: -90.7703, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 210.0, speed_m_s: 0.000457095, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 220.0, speed_m_s: 0.000305652, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 230.0, speed_m_s: 0.000250586, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 240.0, speed_m_s: 0.000246257, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 7.10299e-05, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.000418442, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -240.0, speed_m_s: 0.000690517, curvature_1_m: 69.1085, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -230.0, speed_m_s: 0.000943474, curvature_1_m: 88.6214, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -220.0, speed_m_s: 0.00104191, curvature_1_m: 88.2206, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -210.0, speed_m_s: 0.00147443, curvature_1_m: 70.1337, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00236267, curvature_1_m: 39.9113, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -190.0, speed_m_s: 0.00359267, curvature_1_m: 24.7714, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -180.0, speed_m_s: 0.00512554, curvature_1_m: 19.1233, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -170.0, speed_m_s: 0.0068188, curvature_1_m: 22.3816, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -160.0, speed_m_s: 0.00786994, curvature_1_m: 32.035, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.00893239, curvature_1_m: 48.422, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -140.0, speed_m_s: 0.0137886, curvature_1_m: 53.6893, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -130.0, speed_m_s: 0.0177167, curvature_1_m: 54.8752, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -120.0, speed_m_s: 0.0215132, curvature_1_m: 56.7959, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -110.0, speed_m_s: 0.0245887, curvature_1_m: 64.31, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0267649, curvature_1_m: 65.6399, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -90.0, speed_m_s: 0.0270827, curvature_1_m: 65.242, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -80.0, speed_m_s: 0.0188265, curvature_1_m: 42.3814, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -70.0, speed_m_s: 0.01718, curvature_1_m: 34.9095, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -60.0, speed_m_s: 0.0177887, curvature_1_m: 33.861, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0173086, curvature_1_m: 32.7961, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -40.0, speed_m_s: 0.0162537, curvature_1_m: 31.7831, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -30.0, speed_m_s: 0.0149804, curvature_1_m: 29.8886, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -20.0, speed_m_s: 0.0133606, curvature_1_m: 24.167, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -10.0, speed_m_s: 0.0158363, curvature_1_m: 0.872938, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.0157731, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 10.0, speed_m_s: 0.0158363, curvature_1_m: -0.872938, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 20.0, speed_m_s: 0.0133606, curvature_1_m: -24.167, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 30.0, speed_m_s: 0.0149804, curvature_1_m: -29.8886, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 40.0, speed_m_s: 0.0162537, curvature_1_m: -31.7831, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0173086, curvature_1_m: -32.7961, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 60.0, speed_m_s: 0.0177887, curvature_1_m: -33.861, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 70.0, speed_m_s: 0.01718, curvature_1_m: -34.9095, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 80.0, speed_m_s: 0.0188265, curvature_1_m: -42.3814, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 90.0, speed_m_s: 0.0270827, curvature_1_m: -65.242, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0267649, curvature_1_m: -65.6399, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 110.0, speed_m_s: 0.0245887, curvature_1_m: -64.31, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 120.0, speed_m_s: 0.0215132, curvature_1_m: -56.7959, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 130.0, speed_m_s: 0.0177167, curvature_1_m: -54.8752, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 140.0, speed_m_s: 0.0137886, curvature_1_m: -53.6893, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.00893239, curvature_1_m: -48.422, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 160.0, speed_m_s: 0.00786994, curvature_1_m: -32.035, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 170.0, speed_m_s: 0.0068188, curvature_1_m: -22.3816, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 180.0, speed_m_s: 0.00512554, curvature_1_m: -19.1233, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 190.0, speed_m_s: 0.00359267, curvature_1_m: -24.7714, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00236267, curvature_1_m: -39.9113, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 210.0, speed_m_s: 0.00147443, curvature_1_m: -70.1337, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 220.0, speed_m_s: 0.00104191, curvature_1_m: -88.2206, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 230.0, speed_m_s: 0.000943474, curvature_1_m: -88.6214, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 240.0, speed_m_s: 0.000690517, curvature_1_m: -69.1085, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.000418442, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00136696, curvature_1_m: 89.4004, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -240.0, speed_m_s: 0.00127586, curvature_1_m: 91.6448, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -230.0, speed_m_s: 0.00191531, curvature_1_m: 61.2132, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -220.0, speed_m_s: 0.00274864, curvature_1_m: 42.6649, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -210.0, speed_m_s: 0.00395404, curvature_1_m: 30.9061, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.00544401, curvature_1_m: 29.1671, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -190.0, speed_m_s: 0.00709365, curvature_1_m: 33.7019, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -180.0, speed_m_s: 0.00862971, curvature_1_m: 40.7551, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -170.0, speed_m_s: 0.00875268, curvature_1_m: 57.9134, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -160.0, speed_m_s: 0.0115073, curvature_1_m: 67.8528, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0159498, curvature_1_m: 67.2347, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -140.0, speed_m_s: 0.0202888, curvature_1_m: 64.1418, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -130.0, speed_m_s: 0.0243187, curvature_1_m: 63.36, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -120.0, speed_m_s: 0.0279767, curvature_1_m: 67.3043, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -110.0, speed_m_s: 0.0313329, curvature_1_m: 70.904, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0328806, curvature_1_m: 69.9403, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -90.0, speed_m_s: 0.0249516, curvature_1_m: 42.622, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -80.0, speed_m_s: 0.022164, curvature_1_m: 40.2018, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -70.0, speed_m_s: 0.019456, curvature_1_m: 32.9215, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -60.0, speed_m_s: 0.0203108, curvature_1_m: 31.1115, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0202037, curvature_1_m: 29.3646, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -40.0, speed_m_s: 0.0195512, curvature_1_m: 26.5775, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -30.0, speed_m_s: 0.0183275, curvature_1_m: 24.3549, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -20.0, speed_m_s: 0.0176578, curvature_1_m: 19.0884, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -10.0, speed_m_s: 0.0175616, curvature_1_m: 10.5792, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0178926, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 10.0, speed_m_s: 0.0175616, curvature_1_m: -10.5792, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 20.0, speed_m_s: 0.0176578, curvature_1_m: -19.0884, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 30.0, speed_m_s: 0.0183275, curvature_1_m: -24.3549, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 40.0, speed_m_s: 0.0195512, curvature_1_m: -26.5775, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0202037, curvature_1_m: -29.3646, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 60.0, speed_m_s: 0.0203108, curvature_1_m: -31.1115, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 70.0, speed_m_s: 0.019456, curvature_1_m: -32.9215, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 80.0, speed_m_s: 0.022164, curvature_1_m: -40.2018, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 90.0, speed_m_s: 0.0249516, curvature_1_m: -42.622, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0328806, curvature_1_m: -69.9403, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 110.0, speed_m_s: 0.0313329, curvature_1_m: -70.904, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 120.0, speed_m_s: 0.0279767, curvature_1_m: -67.3043, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 130.0, speed_m_s: 0.0243187, curvature_1_m: -63.36, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 140.0, speed_m_s: 0.0202888, curvature_1_m: -64.1418, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0159498, curvature_1_m: -67.2347, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 160.0, speed_m_s: 0.0115073, curvature_1_m: -67.8528, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 170.0, speed_m_s: 0.00875268, curvature_1_m: -57.9134, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 180.0, speed_m_s: 0.00862971, curvature_1_m: -40.7551, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 190.0, speed_m_s: 0.00709365, curvature_1_m: -33.7019, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.00544401, curvature_1_m: -29.1671, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 210.0, speed_m_s: 0.00395404, curvature_1_m: -30.9061, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 220.0, speed_m_s: 0.00274864, curvature_1_m: -42.6649, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 230.0, speed_m_s: 0.00191531, curvature_1_m: -61.2132, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 240.0, speed_m_s: 0.00127586, curvature_1_m: -91.6448, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00136696, curvature_1_m: -89.4004, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00212571, curvature_1_m: 68.7971, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -240.0, speed_m_s: 0.00290197, curvature_1_m: 49.4855, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -230.0, speed_m_s: 0.00405033, curvature_1_m: 41.5164, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -220.0, speed_m_s: 0.00549931, curvature_1_m: 41.2773, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -210.0, speed_m_s: 0.00707145, curvature_1_m: 46.4041, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0087002, curvature_1_m: 51.3069, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -190.0, speed_m_s: 0.0104027, curvature_1_m: 56.5524, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -180.0, speed_m_s: 0.0104295, curvature_1_m: 78.7138, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -170.0, speed_m_s: 0.0127426, curvature_1_m: 83.8791, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -160.0, speed_m_s: 0.0177622, curvature_1_m: 76.852, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0221239, curvature_1_m: 72.5947, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -140.0, speed_m_s: 0.0263836, curvature_1_m: 70.5199, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -130.0, speed_m_s: 0.0307576, curvature_1_m: 68.3678, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -120.0, speed_m_s: 0.0350408, curvature_1_m: 72.1576, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -110.0, speed_m_s: 0.0378108, curvature_1_m: 74.1675, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0388466, curvature_1_m: 72.5113, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -90.0, speed_m_s: 0.0297862, curvature_1_m: 41.0835, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -80.0, speed_m_s: 0.0261514, curvature_1_m: 36.5892, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -70.0, speed_m_s: 0.0219817, curvature_1_m: 29.4179, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -60.0, speed_m_s: 0.0232193, curvature_1_m: 27.2161, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0236267, curvature_1_m: 24.8822, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -40.0, speed_m_s: 0.0234192, curvature_1_m: 22.0941, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -30.0, speed_m_s: 0.0230368, curvature_1_m: 18.2638, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -20.0, speed_m_s: 0.0226949, curvature_1_m: 13.521, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -10.0, speed_m_s: 0.0227844, curvature_1_m: 6.54924, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0227334, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 10.0, speed_m_s: 0.0227844, curvature_1_m: -6.54924, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 20.0, speed_m_s: 0.0226949, curvature_1_m: -13.521, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 30.0, speed_m_s: 0.0230368, curvature_1_m: -18.2638, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 40.0, speed_m_s: 0.0234192, curvature_1_m: -22.0941, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0236267, curvature_1_m: -24.8822, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 60.0, speed_m_s: 0.0232193, curvature_1_m: -27.2161, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 70.0, speed_m_s: 0.0219817, curvature_1_m: -29.4179, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 80.0, speed_m_s: 0.0261514, curvature_1_m: -36.5892, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 90.0, speed_m_s: 0.0297862, curvature_1_m: -41.0835, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0388466, curvature_1_m: -72.5113, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 110.0, speed_m_s: 0.0378108, curvature_1_m: -74.1675, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 120.0, speed_m_s: 0.0350408, curvature_1_m: -72.1576, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 130.0, speed_m_s: 0.0307576, curvature_1_m: -68.3678, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 140.0, speed_m_s: 0.0263836, curvature_1_m: -70.5199, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0221239, curvature_1_m: -72.5947, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 160.0, speed_m_s: 0.0177622, curvature_1_m: -76.852, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 170.0, speed_m_s: 0.0127426, curvature_1_m: -83.8791, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 180.0, speed_m_s: 0.0104295, curvature_1_m: -78.7138, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 190.0, speed_m_s: 0.0104027, curvature_1_m: -56.5524, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0087002, curvature_1_m: -51.3069, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 210.0, speed_m_s: 0.00707145, curvature_1_m: -46.4041, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 220.0, speed_m_s: 0.00549931, curvature_1_m: -41.2773, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 230.0, speed_m_s: 0.00405033, curvature_1_m: -41.5164, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 240.0, speed_m_s: 0.00290197, curvature_1_m: -49.4855, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00212571, curvature_1_m: -68.7971, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.00401127, curvature_1_m: 54.9988, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -240.0, speed_m_s: 0.00540254, curvature_1_m: 55.4752, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -230.0, speed_m_s: 0.00693144, curvature_1_m: 59.7679, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -220.0, speed_m_s: 0.00855116, curvature_1_m: 64.2128, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -210.0, speed_m_s: 0.0103157, curvature_1_m: 66.3262, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0118443, curvature_1_m: 77.7657, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -190.0, speed_m_s: 0.0126644, curvature_1_m: 89.4767, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -180.0, speed_m_s: 0.0137397, curvature_1_m: 96.2662, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -170.0, speed_m_s: 0.0188785, curvature_1_m: 86.1786, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -160.0, speed_m_s: 0.0234035, curvature_1_m: 80.4654, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.02774, curvature_1_m: 77.4389, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -140.0, speed_m_s: 0.0320465, curvature_1_m: 74.723, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -130.0, speed_m_s: 0.0366644, curvature_1_m: 71.453, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -120.0, speed_m_s: 0.0414587, curvature_1_m: 75.9065, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -110.0, speed_m_s: 0.0443802, curvature_1_m: 74.5476, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0449811, curvature_1_m: 73.0232, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -90.0, speed_m_s: 0.0366725, curvature_1_m: 39.4399, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -80.0, speed_m_s: 0.0307992, curvature_1_m: 33.1248, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -70.0, speed_m_s: 0.0311204, curvature_1_m: 33.1179, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -60.0, speed_m_s: 0.0264221, curvature_1_m: 23.0417, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0276465, curvature_1_m: 20.3115, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -40.0, speed_m_s: 0.0280813, curvature_1_m: 17.4449, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -30.0, speed_m_s: 0.0282138, curvature_1_m: 13.8526, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -20.0, speed_m_s: 0.0284471, curvature_1_m: 8.91713, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -10.0, speed_m_s: 0.0281867, curvature_1_m: 4.60685, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0282376, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 10.0, speed_m_s: 0.0281867, curvature_1_m: -4.60685, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 20.0, speed_m_s: 0.0284471, curvature_1_m: -8.91713, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 30.0, speed_m_s: 0.0282138, curvature_1_m: -13.8526, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 40.0, speed_m_s: 0.0280813, curvature_1_m: -17.4449, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0276465, curvature_1_m: -20.3115, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 60.0, speed_m_s: 0.0264221, curvature_1_m: -23.0417, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 70.0, speed_m_s: 0.0311204, curvature_1_m: -33.1179, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 80.0, speed_m_s: 0.0307992, curvature_1_m: -33.1248, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 90.0, speed_m_s: 0.0366725, curvature_1_m: -39.4399, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0449811, curvature_1_m: -73.0232, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 110.0, speed_m_s: 0.0443802, curvature_1_m: -74.5476, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 120.0, speed_m_s: 0.0414587, curvature_1_m: -75.9065, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 130.0, speed_m_s: 0.0366644, curvature_1_m: -71.453, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 140.0, speed_m_s: 0.0320465, curvature_1_m: -74.723, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.02774, curvature_1_m: -77.4389, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 160.0, speed_m_s: 0.0234035, curvature_1_m: -80.4654, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 170.0, speed_m_s: 0.0188785, curvature_1_m: -86.1786, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 180.0, speed_m_s: 0.0137397, curvature_1_m: -96.2662, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 190.0, speed_m_s: 0.0126644, curvature_1_m: -89.4767, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0118443, curvature_1_m: -77.7657, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 210.0, speed_m_s: 0.0103157, curvature_1_m: -66.3262, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 220.0, speed_m_s: 0.00855116, curvature_1_m: -64.2128, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 230.0, speed_m_s: 0.00693144, curvature_1_m: -59.7679, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 240.0, speed_m_s: 0.00540254, curvature_1_m: -55.4752, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.00401127, curvature_1_m: -54.9988, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.00674494, curvature_1_m: 75.2473, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -240.0, speed_m_s: 0.00840221, curvature_1_m: 77.1991, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -230.0, speed_m_s: 0.010223, curvature_1_m: 79.223, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -220.0, speed_m_s: 0.0123097, curvature_1_m: 81.23, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -210.0, speed_m_s: 0.0145965, curvature_1_m: 84.0417, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.015043, curvature_1_m: 95.5801, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -190.0, speed_m_s: 0.0158192, curvature_1_m: 100.613, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -180.0, speed_m_s: 0.019304, curvature_1_m: 95.2627, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -170.0, speed_m_s: 0.0241719, curvature_1_m: 87.9419, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -160.0, speed_m_s: 0.0284919, curvature_1_m: 84.3113, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0328245, curvature_1_m: 80.9286, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -140.0, speed_m_s: 0.037853, curvature_1_m: 76.0731, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -130.0, speed_m_s: 0.0427235, curvature_1_m: 72.6122, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -120.0, speed_m_s: 0.0478879, curvature_1_m: 75.7199, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -110.0, speed_m_s: 0.0502876, curvature_1_m: 75.6992, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0511138, curvature_1_m: 72.7735, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -90.0, speed_m_s: 0.0453637, curvature_1_m: 38.3466, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -80.0, speed_m_s: 0.0367497, curvature_1_m: 29.3779, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -70.0, speed_m_s: 0.0379401, curvature_1_m: 28.9459, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -60.0, speed_m_s: 0.0300189, curvature_1_m: 19.1239, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0317378, curvature_1_m: 16.5999, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -40.0, speed_m_s: 0.0329386, curvature_1_m: 13.5874, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -30.0, speed_m_s: 0.0338801, curvature_1_m: 9.87717, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -20.0, speed_m_s: 0.0339867, curvature_1_m: 6.72916, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -10.0, speed_m_s: 0.0338964, curvature_1_m: 3.45388, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0339223, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 10.0, speed_m_s: 0.0338964, curvature_1_m: -3.45388, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 20.0, speed_m_s: 0.0339867, curvature_1_m: -6.72916, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 30.0, speed_m_s: 0.0338801, curvature_1_m: -9.87717, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 40.0, speed_m_s: 0.0329386, curvature_1_m: -13.5874, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0317378, curvature_1_m: -16.5999, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 60.0, speed_m_s: 0.0300189, curvature_1_m: -19.1239, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 70.0, speed_m_s: 0.0379401, curvature_1_m: -28.9459, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 80.0, speed_m_s: 0.0367497, curvature_1_m: -29.3779, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 90.0, speed_m_s: 0.0453637, curvature_1_m: -38.3466, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0511138, curvature_1_m: -72.7735, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 110.0, speed_m_s: 0.0502876, curvature_1_m: -75.6992, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 120.0, speed_m_s: 0.0478879, curvature_1_m: -75.7199, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 130.0, speed_m_s: 0.0427235, curvature_1_m: -72.6122, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 140.0, speed_m_s: 0.037853, curvature_1_m: -76.0731, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0328245, curvature_1_m: -80.9286, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 160.0, speed_m_s: 0.0284919, curvature_1_m: -84.3113, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 170.0, speed_m_s: 0.0241719, curvature_1_m: -87.9419, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 180.0, speed_m_s: 0.019304, curvature_1_m: -95.2627, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 190.0, speed_m_s: 0.0158192, curvature_1_m: -100.613, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.015043, curvature_1_m: -95.5801, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 210.0, speed_m_s: 0.0145965, curvature_1_m: -84.0417, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 220.0, speed_m_s: 0.0123097, curvature_1_m: -81.23, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 230.0, speed_m_s: 0.010223, curvature_1_m: -79.223, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 240.0, speed_m_s: 0.00840221, curvature_1_m: -77.1991, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.00674494, curvature_1_m: -75.2473, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0102336, curvature_1_m: 89.1684, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -240.0, speed_m_s: 0.0124804, curvature_1_m: 90.5214, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -230.0, speed_m_s: 0.0146813, curvature_1_m: 90.9965, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -220.0, speed_m_s: 0.0169087, curvature_1_m: 91.307, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -210.0, speed_m_s: 0.0176764, curvature_1_m: 97.9986, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0184109, curvature_1_m: 102.019, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -190.0, speed_m_s: 0.0191559, curvature_1_m: 104.486, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -180.0, speed_m_s: 0.0245009, curvature_1_m: 95.1206, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -170.0, speed_m_s: 0.0288159, curvature_1_m: 90.9025, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -160.0, speed_m_s: 0.0336687, curvature_1_m: 85.6468, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.038314, curvature_1_m: 81.3263, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -140.0, speed_m_s: 0.0429406, curvature_1_m: 77.3611, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -130.0, speed_m_s: 0.0482227, curvature_1_m: 74.1441, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -120.0, speed_m_s: 0.0539127, curvature_1_m: 76.4124, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -110.0, speed_m_s: 0.0560683, curvature_1_m: 76.2152, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0570959, curvature_1_m: 72.4599, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -90.0, speed_m_s: 0.055307, curvature_1_m: 38.3732, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -80.0, speed_m_s: 0.0446748, curvature_1_m: 26.8432, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -70.0, speed_m_s: 0.0462468, curvature_1_m: 25.8511, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -60.0, speed_m_s: 0.0480319, curvature_1_m: 23.5605, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.037157, curvature_1_m: 12.262, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -40.0, speed_m_s: 0.0393264, curvature_1_m: 9.3109, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -30.0, speed_m_s: 0.0407084, curvature_1_m: 6.91698, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -20.0, speed_m_s: 0.0410589, curvature_1_m: 4.84872, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -10.0, speed_m_s: 0.0411505, curvature_1_m: 2.50483, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0412377, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 10.0, speed_m_s: 0.0411505, curvature_1_m: -2.50483, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 20.0, speed_m_s: 0.0410589, curvature_1_m: -4.84872, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 30.0, speed_m_s: 0.0407084, curvature_1_m: -6.91698, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 40.0, speed_m_s: 0.0393264, curvature_1_m: -9.3109, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.037157, curvature_1_m: -12.262, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 60.0, speed_m_s: 0.0480319, curvature_1_m: -23.5605, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 70.0, speed_m_s: 0.0462468, curvature_1_m: -25.8511, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 80.0, speed_m_s: 0.0446748, curvature_1_m: -26.8432, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 90.0, speed_m_s: 0.055307, curvature_1_m: -38.3732, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0570959, curvature_1_m: -72.4599, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 110.0, speed_m_s: 0.0560683, curvature_1_m: -76.2152, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 120.0, speed_m_s: 0.0539127, curvature_1_m: -76.4124, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 130.0, speed_m_s: 0.0482227, curvature_1_m: -74.1441, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 140.0, speed_m_s: 0.0429406, curvature_1_m: -77.3611, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.038314, curvature_1_m: -81.3263, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 160.0, speed_m_s: 0.0336687, curvature_1_m: -85.6468, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 170.0, speed_m_s: 0.0288159, curvature_1_m: -90.9025, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 180.0, speed_m_s: 0.0245009, curvature_1_m: -95.1206, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 190.0, speed_m_s: 0.0191559, curvature_1_m: -104.486, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0184109, curvature_1_m: -102.019, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 210.0, speed_m_s: 0.0176764, curvature_1_m: -97.9986, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 220.0, speed_m_s: 0.0169087, curvature_1_m: -91.307, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 230.0, speed_m_s: 0.0146813, curvature_1_m: -90.9965, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 240.0, speed_m_s: 0.0124804, curvature_1_m: -90.5214, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0102336, curvature_1_m: -89.1684, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0151311, curvature_1_m: 97.8169, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -240.0, speed_m_s: 0.0171823, curvature_1_m: 97.0305, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -230.0, speed_m_s: 0.0192529, curvature_1_m: 95.9099, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -220.0, speed_m_s: 0.0202914, curvature_1_m: 100.134, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -210.0, speed_m_s: 0.020991, curvature_1_m: 103.59, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.021664, curvature_1_m: 104.823, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -190.0, speed_m_s: 0.0239249, curvature_1_m: 102.751, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -180.0, speed_m_s: 0.0290471, curvature_1_m: 96.2301, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -170.0, speed_m_s: 0.0336357, curvature_1_m: 91.4409, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -160.0, speed_m_s: 0.0378165, curvature_1_m: 87.9276, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0433402, curvature_1_m: 81.6165, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -140.0, speed_m_s: 0.0482977, curvature_1_m: 77.1057, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -130.0, speed_m_s: 0.0540514, curvature_1_m: 72.8103, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -120.0, speed_m_s: 0.0595399, curvature_1_m: 77.6869, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -110.0, speed_m_s: 0.0621969, curvature_1_m: 74.5716, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0629187, curvature_1_m: 71.9667, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -90.0, speed_m_s: 0.0705902, curvature_1_m: 44.635, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -80.0, speed_m_s: 0.0534527, curvature_1_m: 24.8281, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -70.0, speed_m_s: 0.055819, curvature_1_m: 23.2355, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -60.0, speed_m_s: 0.0581536, curvature_1_m: 20.9227, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.060937, curvature_1_m: 17.7448, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -40.0, speed_m_s: 0.0509886, curvature_1_m: 6.67919, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -30.0, speed_m_s: 0.0522069, curvature_1_m: 5.20056, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -20.0, speed_m_s: 0.0528235, curvature_1_m: 3.60679, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -10.0, speed_m_s: 0.0529941, curvature_1_m: 1.83595, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0531627, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 10.0, speed_m_s: 0.0529941, curvature_1_m: -1.83595, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 20.0, speed_m_s: 0.0528235, curvature_1_m: -3.60679, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 30.0, speed_m_s: 0.0522069, curvature_1_m: -5.20056, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 40.0, speed_m_s: 0.0509886, curvature_1_m: -6.67919, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.060937, curvature_1_m: -17.7448, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 60.0, speed_m_s: 0.0581536, curvature_1_m: -20.9227, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 70.0, speed_m_s: 0.055819, curvature_1_m: -23.2355, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 80.0, speed_m_s: 0.0534527, curvature_1_m: -24.8281, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 90.0, speed_m_s: 0.0705902, curvature_1_m: -44.635, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0629187, curvature_1_m: -71.9667, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 110.0, speed_m_s: 0.0621969, curvature_1_m: -74.5716, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 120.0, speed_m_s: 0.0595399, curvature_1_m: -77.6869, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 130.0, speed_m_s: 0.0540514, curvature_1_m: -72.8103, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 140.0, speed_m_s: 0.0482977, curvature_1_m: -77.1057, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0433402, curvature_1_m: -81.6165, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 160.0, speed_m_s: 0.0378165, curvature_1_m: -87.9276, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 170.0, speed_m_s: 0.0336357, curvature_1_m: -91.4409, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 180.0, speed_m_s: 0.0290471, curvature_1_m: -96.2301, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 190.0, speed_m_s: 0.0239249, curvature_1_m: -102.751, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.021664, curvature_1_m: -104.823, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 210.0, speed_m_s: 0.020991, curvature_1_m: -103.59, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 220.0, speed_m_s: 0.0202914, curvature_1_m: -100.134, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 230.0, speed_m_s: 0.0192529, curvature_1_m: -95.9099, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 240.0, speed_m_s: 0.0171823, curvature_1_m: -97.0305, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0151311, curvature_1_m: -97.8169, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0199872, curvature_1_m: 100.671, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -240.0, speed_m_s: 0.021819, curvature_1_m: 99.14, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -230.0, speed_m_s: 0.0232914, curvature_1_m: 99.2193, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -220.0, speed_m_s: 0.0239785, curvature_1_m: 101.85, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -210.0, speed_m_s: 0.0243577, curvature_1_m: 104.874, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0246393, curvature_1_m: 106.676, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -190.0, speed_m_s: 0.0285372, curvature_1_m: 102.082, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -180.0, speed_m_s: 0.0329539, curvature_1_m: 98.2644, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -170.0, speed_m_s: 0.0380129, curvature_1_m: 91.6527, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -160.0, speed_m_s: 0.0425577, curvature_1_m: 87.2008, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0477857, curvature_1_m: 81.7225, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -140.0, speed_m_s: 0.0530805, curvature_1_m: 76.757, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -130.0, speed_m_s: 0.0588936, curvature_1_m: 72.929, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -120.0, speed_m_s: 0.0647169, curvature_1_m: 77.2289, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -110.0, speed_m_s: 0.0673897, curvature_1_m: 75.0888, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0687783, curvature_1_m: 70.7282, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -90.0, speed_m_s: 0.0691128, curvature_1_m: 65.9562, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -80.0, speed_m_s: 0.0796563, curvature_1_m: 32.0392, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -70.0, speed_m_s: 0.0807831, curvature_1_m: 24.9789, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -60.0, speed_m_s: 0.0819103, curvature_1_m: 16.6112, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0731871, curvature_1_m: 15.5581, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -40.0, speed_m_s: 0.0756378, curvature_1_m: 12.5281, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -30.0, speed_m_s: 0.0776274, curvature_1_m: 9.32712, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -20.0, speed_m_s: 0.0601015, curvature_1_m: 2.75172, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -10.0, speed_m_s: 0.0602608, curvature_1_m: 1.40422, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0602649, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 10.0, speed_m_s: 0.0602608, curvature_1_m: -1.40422, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 20.0, speed_m_s: 0.0601015, curvature_1_m: -2.75172, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 30.0, speed_m_s: 0.0776274, curvature_1_m: -9.32712, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 40.0, speed_m_s: 0.0756378, curvature_1_m: -12.5281, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0731871, curvature_1_m: -15.5581, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 60.0, speed_m_s: 0.0819103, curvature_1_m: -16.6112, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 70.0, speed_m_s: 0.0807831, curvature_1_m: -24.9789, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 80.0, speed_m_s: 0.0796563, curvature_1_m: -32.0392, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 90.0, speed_m_s: 0.0691128, curvature_1_m: -65.9562, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0687783, curvature_1_m: -70.7282, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 110.0, speed_m_s: 0.0673897, curvature_1_m: -75.0888, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 120.0, speed_m_s: 0.0647169, curvature_1_m: -77.2289, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 130.0, speed_m_s: 0.0588936, curvature_1_m: -72.929, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 140.0, speed_m_s: 0.0530805, curvature_1_m: -76.757, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0477857, curvature_1_m: -81.7225, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 160.0, speed_m_s: 0.0425577, curvature_1_m: -87.2008, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 170.0, speed_m_s: 0.0380129, curvature_1_m: -91.6527, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 180.0, speed_m_s: 0.0329539, curvature_1_m: -98.2644, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 190.0, speed_m_s: 0.0285372, curvature_1_m: -102.082, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0246393, curvature_1_m: -106.676, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 210.0, speed_m_s: 0.0243577, curvature_1_m: -104.874, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 220.0, speed_m_s: 0.0239785, curvature_1_m: -101.85, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 230.0, speed_m_s: 0.0232914, curvature_1_m: -99.2193, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 240.0, speed_m_s: 0.021819, curvature_1_m: -99.14, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0199872, curvature_1_m: -100.671, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0244363, curvature_1_m: 102.623, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -240.0, speed_m_s: 0.0252909, curvature_1_m: 105.345, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -230.0, speed_m_s: 0.0260278, curvature_1_m: 106.612, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -220.0, speed_m_s: 0.0271893, curvature_1_m: 104.174, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -210.0, speed_m_s: 0.0274398, curvature_1_m: 105.707, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.027219, curvature_1_m: 108.782, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -190.0, speed_m_s: 0.0324824, curvature_1_m: 102.434, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -180.0, speed_m_s: 0.0373498, curvature_1_m: 96.7941, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -170.0, speed_m_s: 0.041785, curvature_1_m: 92.2678, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -160.0, speed_m_s: 0.0467904, curvature_1_m: 86.7711, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0520942, curvature_1_m: 81.2538, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -140.0, speed_m_s: 0.0574585, curvature_1_m: 76.1392, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -130.0, speed_m_s: 0.0637307, curvature_1_m: 71.8091, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -120.0, speed_m_s: 0.0694285, curvature_1_m: 75.2311, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -110.0, speed_m_s: 0.073035, curvature_1_m: 72.8124, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0744223, curvature_1_m: 69.5971, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -90.0, speed_m_s: 0.0753848, curvature_1_m: 64.2047, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -80.0, speed_m_s: 0.0816356, curvature_1_m: 41.79, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -70.0, speed_m_s: 0.0874699, curvature_1_m: 24.4606, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -60.0, speed_m_s: 0.0890279, curvature_1_m: 21.0516, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0904274, curvature_1_m: 14.2724, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -40.0, speed_m_s: 0.09192, curvature_1_m: 7.80268, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -30.0, speed_m_s: 0.0916606, curvature_1_m: 8.05051, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -20.0, speed_m_s: 0.0928965, curvature_1_m: 5.41518, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -10.0, speed_m_s: 0.0939542, curvature_1_m: 2.69762, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0949631, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 10.0, speed_m_s: 0.0939542, curvature_1_m: -2.69762, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 20.0, speed_m_s: 0.0928965, curvature_1_m: -5.41518, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 30.0, speed_m_s: 0.0916606, curvature_1_m: -8.05051, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 40.0, speed_m_s: 0.09192, curvature_1_m: -7.80268, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0904274, curvature_1_m: -14.2724, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 60.0, speed_m_s: 0.0890279, curvature_1_m: -21.0516, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 70.0, speed_m_s: 0.0874699, curvature_1_m: -24.4606, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 80.0, speed_m_s: 0.0816356, curvature_1_m: -41.79, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 90.0, speed_m_s: 0.0753848, curvature_1_m: -64.2047, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0744223, curvature_1_m: -69.5971, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 110.0, speed_m_s: 0.073035, curvature_1_m: -72.8124, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 120.0, speed_m_s: 0.0694285, curvature_1_m: -75.2311, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 130.0, speed_m_s: 0.0637307, curvature_1_m: -71.8091, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 140.0, speed_m_s: 0.0574585, curvature_1_m: -76.1392, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0520942, curvature_1_m: -81.2538, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 160.0, speed_m_s: 0.0467904, curvature_1_m: -86.7711, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 170.0, speed_m_s: 0.041785, curvature_1_m: -92.2678, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 180.0, speed_m_s: 0.0373498, curvature_1_m: -96.7941, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 190.0, speed_m_s: 0.0324824, curvature_1_m: -102.434, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.027219, curvature_1_m: -108.782, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 210.0, speed_m_s: 0.0274398, curvature_1_m: -105.707, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 220.0, speed_m_s: 0.0271893, curvature_1_m: -104.174, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 230.0, speed_m_s: 0.0260278, curvature_1_m: -106.612, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 240.0, speed_m_s: 0.0252909, curvature_1_m: -105.345, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0244363, curvature_1_m: -102.623, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.027884, curvature_1_m: 106.297, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -240.0, speed_m_s: 0.0288726, curvature_1_m: 105.007, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -230.0, speed_m_s: 0.0294085, curvature_1_m: 106.397, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -220.0, speed_m_s: 0.0297675, curvature_1_m: 107.577, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -210.0, speed_m_s: 0.0301651, curvature_1_m: 107.374, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0302626, curvature_1_m: 108.537, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -190.0, speed_m_s: 0.0360771, curvature_1_m: 102.675, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -180.0, speed_m_s: 0.0409, curvature_1_m: 97.1383, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -170.0, speed_m_s: 0.0456884, curvature_1_m: 91.6111, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -160.0, speed_m_s: 0.0506434, curvature_1_m: 86.1829, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0562289, curvature_1_m: 80.276, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -140.0, speed_m_s: 0.0614095, curvature_1_m: 75.4403, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -130.0, speed_m_s: 0.0677704, curvature_1_m: 69.6301, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -120.0, speed_m_s: 0.0738914, curvature_1_m: 75.1586, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -110.0, speed_m_s: 0.0779245, curvature_1_m: 71.7645, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0799912, curvature_1_m: 67.7845, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -90.0, speed_m_s: 0.0817684, curvature_1_m: 61.9145, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -80.0, speed_m_s: 0.0829571, curvature_1_m: 55.4865, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -70.0, speed_m_s: 0.0844558, curvature_1_m: 47.8269, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -60.0, speed_m_s: 0.0949397, curvature_1_m: 22.6277, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.098784, curvature_1_m: 14.8746, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -40.0, speed_m_s: 0.101012, curvature_1_m: 11.5517, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -30.0, speed_m_s: 0.102304, curvature_1_m: 8.57636, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -20.0, speed_m_s: 0.103386, curvature_1_m: 5.55061, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -10.0, speed_m_s: 0.102051, curvature_1_m: 2.24, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.103096, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 10.0, speed_m_s: 0.102051, curvature_1_m: -2.24, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 20.0, speed_m_s: 0.103386, curvature_1_m: -5.55061, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 30.0, speed_m_s: 0.102304, curvature_1_m: -8.57636, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 40.0, speed_m_s: 0.101012, curvature_1_m: -11.5517, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.098784, curvature_1_m: -14.8746, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 60.0, speed_m_s: 0.0949397, curvature_1_m: -22.6277, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 70.0, speed_m_s: 0.0844558, curvature_1_m: -47.8269, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 80.0, speed_m_s: 0.0829571, curvature_1_m: -55.4865, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 90.0, speed_m_s: 0.0817684, curvature_1_m: -61.9145, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0799912, curvature_1_m: -67.7845, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 110.0, speed_m_s: 0.0779245, curvature_1_m: -71.7645, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 120.0, speed_m_s: 0.0738914, curvature_1_m: -75.1586, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 130.0, speed_m_s: 0.0677704, curvature_1_m: -69.6301, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 140.0, speed_m_s: 0.0614095, curvature_1_m: -75.4403, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0562289, curvature_1_m: -80.276, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 160.0, speed_m_s: 0.0506434, curvature_1_m: -86.1829, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 170.0, speed_m_s: 0.0456884, curvature_1_m: -91.6111, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 180.0, speed_m_s: 0.0409, curvature_1_m: -97.1383, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 190.0, speed_m_s: 0.0360771, curvature_1_m: -102.675, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0302626, curvature_1_m: -108.537, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 210.0, speed_m_s: 0.0301651, curvature_1_m: -107.374, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 220.0, speed_m_s: 0.0297675, curvature_1_m: -107.577, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 230.0, speed_m_s: 0.0294085, curvature_1_m: -106.397, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 240.0, speed_m_s: 0.0288726, curvature_1_m: -105.007, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.027884, curvature_1_m: -106.297, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0316749, curvature_1_m: 106.269, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -240.0, speed_m_s: 0.0322698, curvature_1_m: 106.08, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -230.0, speed_m_s: 0.0324682, curvature_1_m: 107.242, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -220.0, speed_m_s: 0.0329988, curvature_1_m: 106.347, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -210.0, speed_m_s: 0.0327399, curvature_1_m: 108.201, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0336815, curvature_1_m: 107.78, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -190.0, speed_m_s: 0.039345, curvature_1_m: 102.601, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -180.0, speed_m_s: 0.0443694, curvature_1_m: 96.383, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -170.0, speed_m_s: 0.0488744, curvature_1_m: 91.3967, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -160.0, speed_m_s: 0.0541076, curvature_1_m: 85.4733, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0600591, curvature_1_m: 79.0678, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -140.0, speed_m_s: 0.0654545, curvature_1_m: 73.9049, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -130.0, speed_m_s: 0.0716699, curvature_1_m: 68.7497, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -120.0, speed_m_s: 0.077207, curvature_1_m: 73.8961, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -110.0, speed_m_s: 0.0824558, curvature_1_m: 69.787, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0855514, curvature_1_m: 65.3343, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -90.0, speed_m_s: 0.0882109, curvature_1_m: 59.2539, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -80.0, speed_m_s: 0.0900334, curvature_1_m: 53.0126, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -70.0, speed_m_s: 0.0922002, curvature_1_m: 45.5901, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -60.0, speed_m_s: 0.0950731, curvature_1_m: 37.4431, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.104043, curvature_1_m: 18.5413, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -40.0, speed_m_s: 0.107486, curvature_1_m: 12.6395, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -30.0, speed_m_s: 0.10858, curvature_1_m: 7.65603, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -20.0, speed_m_s: 0.109575, curvature_1_m: 5.0398, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -10.0, speed_m_s: 0.110311, curvature_1_m: 2.45047, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.112198, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 10.0, speed_m_s: 0.110311, curvature_1_m: -2.45047, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 20.0, speed_m_s: 0.109575, curvature_1_m: -5.0398, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 30.0, speed_m_s: 0.10858, curvature_1_m: -7.65603, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 40.0, speed_m_s: 0.107486, curvature_1_m: -12.6395, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.104043, curvature_1_m: -18.5413, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 60.0, speed_m_s: 0.0950731, curvature_1_m: -37.4431, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 70.0, speed_m_s: 0.0922002, curvature_1_m: -45.5901, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 80.0, speed_m_s: 0.0900334, curvature_1_m: -53.0126, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 90.0, speed_m_s: 0.0882109, curvature_1_m: -59.2539, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0855514, curvature_1_m: -65.3343, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 110.0, speed_m_s: 0.0824558, curvature_1_m: -69.787, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 120.0, speed_m_s: 0.077207, curvature_1_m: -73.8961, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 130.0, speed_m_s: 0.0716699, curvature_1_m: -68.7497, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 140.0, speed_m_s: 0.0654545, curvature_1_m: -73.9049, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0600591, curvature_1_m: -79.0678, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 160.0, speed_m_s: 0.0541076, curvature_1_m: -85.4733, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 170.0, speed_m_s: 0.0488744, curvature_1_m: -91.3967, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 180.0, speed_m_s: 0.0443694, curvature_1_m: -96.383, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 190.0, speed_m_s: 0.039345, curvature_1_m: -102.601, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0336815, curvature_1_m: -107.78, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 210.0, speed_m_s: 0.0327399, curvature_1_m: -108.201, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 220.0, speed_m_s: 0.0329988, curvature_1_m: -106.347, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 230.0, speed_m_s: 0.0324682, curvature_1_m: -107.242, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 240.0, speed_m_s: 0.0322698, curvature_1_m: -106.08, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0316749, curvature_1_m: -106.269, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0349574, curvature_1_m: 106.505, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -240.0, speed_m_s: 0.0352927, curvature_1_m: 107.136, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -230.0, speed_m_s: 0.0354085, curvature_1_m: 107.514, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -220.0, speed_m_s: 0.0352807, curvature_1_m: 108.346, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -210.0, speed_m_s: 0.0352478, curvature_1_m: 108.273, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0371145, curvature_1_m: 106.834, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -190.0, speed_m_s: 0.0424524, curvature_1_m: 101.737, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -180.0, speed_m_s: 0.0474153, curvature_1_m: 95.785, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -170.0, speed_m_s: 0.0522745, curvature_1_m: 90.0148, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -160.0, speed_m_s: 0.0572041, curvature_1_m: 84.6604, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0630604, curvature_1_m: 78.4019, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -140.0, speed_m_s: 0.0694819, curvature_1_m: 71.9285, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -130.0, speed_m_s: 0.0754364, curvature_1_m: 66.5016, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -120.0, speed_m_s: 0.0800695, curvature_1_m: 70.8353, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -110.0, speed_m_s: 0.0870146, curvature_1_m: 67.193, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0913648, curvature_1_m: 62.3489, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -90.0, speed_m_s: 0.0938949, curvature_1_m: 57.5016, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -80.0, speed_m_s: 0.0971553, curvature_1_m: 50.3084, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -70.0, speed_m_s: 0.100292, curvature_1_m: 42.8695, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -60.0, speed_m_s: 0.103777, curvature_1_m: 35.2174, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.108588, curvature_1_m: 27.1008, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -40.0, speed_m_s: 0.111616, curvature_1_m: 20.8043, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -30.0, speed_m_s: 0.114929, curvature_1_m: 14.8188, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -20.0, speed_m_s: 0.116872, curvature_1_m: 6.19003, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -10.0, speed_m_s: 0.119024, curvature_1_m: 2.95716, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.119665, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 10.0, speed_m_s: 0.119024, curvature_1_m: -2.95716, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 20.0, speed_m_s: 0.116872, curvature_1_m: -6.19003, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 30.0, speed_m_s: 0.114929, curvature_1_m: -14.8188, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 40.0, speed_m_s: 0.111616, curvature_1_m: -20.8043, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.108588, curvature_1_m: -27.1008, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 60.0, speed_m_s: 0.103777, curvature_1_m: -35.2174, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 70.0, speed_m_s: 0.100292, curvature_1_m: -42.8695, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 80.0, speed_m_s: 0.0971553, curvature_1_m: -50.3084, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 90.0, speed_m_s: 0.0938949, curvature_1_m: -57.5016, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0913648, curvature_1_m: -62.3489, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 110.0, speed_m_s: 0.0870146, curvature_1_m: -67.193, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 120.0, speed_m_s: 0.0800695, curvature_1_m: -70.8353, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 130.0, speed_m_s: 0.0754364, curvature_1_m: -66.5016, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 140.0, speed_m_s: 0.0694819, curvature_1_m: -71.9285, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0630604, curvature_1_m: -78.4019, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 160.0, speed_m_s: 0.0572041, curvature_1_m: -84.6604, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 170.0, speed_m_s: 0.0522745, curvature_1_m: -90.0148, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 180.0, speed_m_s: 0.0474153, curvature_1_m: -95.785, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 190.0, speed_m_s: 0.0424524, curvature_1_m: -101.737, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0371145, curvature_1_m: -106.834, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 210.0, speed_m_s: 0.0352478, curvature_1_m: -108.273, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 220.0, speed_m_s: 0.0352807, curvature_1_m: -108.346, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 230.0, speed_m_s: 0.0354085, curvature_1_m: -107.514, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 240.0, speed_m_s: 0.0352927, curvature_1_m: -107.136, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0349574, curvature_1_m: -106.505, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0380092, curvature_1_m: 106.522, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -240.0, speed_m_s: 0.0380292, curvature_1_m: 107.465, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -230.0, speed_m_s: 0.0380502, curvature_1_m: 107.937, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -220.0, speed_m_s: 0.0377929, curvature_1_m: 108.364, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -210.0, speed_m_s: 0.0376051, curvature_1_m: 108.108, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0399585, curvature_1_m: 106.115, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -190.0, speed_m_s: 0.0452009, curvature_1_m: 100.925, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -180.0, speed_m_s: 0.0500723, curvature_1_m: 95.1992, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -170.0, speed_m_s: 0.0555823, curvature_1_m: 88.314, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -160.0, speed_m_s: 0.0603213, curvature_1_m: 83.1865, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0660487, curvature_1_m: 76.9457, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -140.0, speed_m_s: 0.0725584, curvature_1_m: 70.3971, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -130.0, speed_m_s: 0.0792639, curvature_1_m: 64.1199, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -120.0, speed_m_s: 0.0841216, curvature_1_m: 68.2161, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -110.0, speed_m_s: 0.0901804, curvature_1_m: 66.0645, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0952926, curvature_1_m: 60.6478, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -90.0, speed_m_s: 0.100541, curvature_1_m: 53.8546, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -80.0, speed_m_s: 0.104174, curvature_1_m: 47.3725, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -70.0, speed_m_s: 0.108506, curvature_1_m: 39.9479, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -60.0, speed_m_s: 0.113489, curvature_1_m: 32.1971, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.117469, curvature_1_m: 25.5752, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -40.0, speed_m_s: 0.120553, curvature_1_m: 19.7665, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -30.0, speed_m_s: 0.12353, curvature_1_m: 14.2504, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -20.0, speed_m_s: 0.126337, curvature_1_m: 9.21811, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -10.0, speed_m_s: 0.128226, curvature_1_m: 4.49864, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.131149, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 10.0, speed_m_s: 0.128226, curvature_1_m: -4.49864, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 20.0, speed_m_s: 0.126337, curvature_1_m: -9.21811, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 30.0, speed_m_s: 0.12353, curvature_1_m: -14.2504, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 40.0, speed_m_s: 0.120553, curvature_1_m: -19.7665, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.117469, curvature_1_m: -25.5752, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 60.0, speed_m_s: 0.113489, curvature_1_m: -32.1971, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 70.0, speed_m_s: 0.108506, curvature_1_m: -39.9479, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 80.0, speed_m_s: 0.104174, curvature_1_m: -47.3725, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 90.0, speed_m_s: 0.100541, curvature_1_m: -53.8546, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0952926, curvature_1_m: -60.6478, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 110.0, speed_m_s: 0.0901804, curvature_1_m: -66.0645, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 120.0, speed_m_s: 0.0841216, curvature_1_m: -68.2161, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 130.0, speed_m_s: 0.0792639, curvature_1_m: -64.1199, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 140.0, speed_m_s: 0.0725584, curvature_1_m: -70.3971, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0660487, curvature_1_m: -76.9457, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 160.0, speed_m_s: 0.0603213, curvature_1_m: -83.1865, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 170.0, speed_m_s: 0.0555823, curvature_1_m: -88.314, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 180.0, speed_m_s: 0.0500723, curvature_1_m: -95.1992, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 190.0, speed_m_s: 0.0452009, curvature_1_m: -100.925, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0399585, curvature_1_m: -106.115, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 210.0, speed_m_s: 0.0376051, curvature_1_m: -108.108, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 220.0, speed_m_s: 0.0377929, curvature_1_m: -108.364, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 230.0, speed_m_s: 0.0380502, curvature_1_m: -107.937, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 240.0, speed_m_s: 0.0380292, curvature_1_m: -107.465, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0380092, curvature_1_m: -106.522, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0408532, curvature_1_m: 106.75, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -240.0, speed_m_s: 0.0407546, curvature_1_m: 107.415, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -230.0, speed_m_s: 0.0405657, curvature_1_m: 107.79, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -220.0, speed_m_s: 0.040272, curvature_1_m: 107.84, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -210.0, speed_m_s: 0.0398258, curvature_1_m: 107.867, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0424921, curvature_1_m: 105.219, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -190.0, speed_m_s: 0.0477337, curvature_1_m: 100.009, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -180.0, speed_m_s: 0.0527736, curvature_1_m: 93.5797, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -170.0, speed_m_s: 0.0584381, curvature_1_m: 86.4772, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -160.0, speed_m_s: 0.063593, curvature_1_m: 80.8446, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0687812, curvature_1_m: 75.3713, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -140.0, speed_m_s: 0.0751888, curvature_1_m: 68.8772, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -130.0, speed_m_s: 0.0821088, curvature_1_m: 62.8278, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -120.0, speed_m_s: 0.0875599, curvature_1_m: 64.1018, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -110.0, speed_m_s: 0.093122, curvature_1_m: 62.6581, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.101062, curvature_1_m: 56.4639, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -90.0, speed_m_s: 0.105931, curvature_1_m: 51.4468, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -80.0, speed_m_s: 0.111077, curvature_1_m: 44.5829, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -70.0, speed_m_s: 0.11674, curvature_1_m: 37.1756, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -60.0, speed_m_s: 0.122025, curvature_1_m: 30.067, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.125553, curvature_1_m: 24.2955, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -40.0, speed_m_s: 0.128639, curvature_1_m: 18.9269, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -30.0, speed_m_s: 0.131662, curvature_1_m: 13.7505, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -20.0, speed_m_s: 0.134035, curvature_1_m: 8.91817, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -10.0, speed_m_s: 0.136835, curvature_1_m: 4.26173, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.142573, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 10.0, speed_m_s: 0.136835, curvature_1_m: -4.26173, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 20.0, speed_m_s: 0.134035, curvature_1_m: -8.91817, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 30.0, speed_m_s: 0.131662, curvature_1_m: -13.7505, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 40.0, speed_m_s: 0.128639, curvature_1_m: -18.9269, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.125553, curvature_1_m: -24.2955, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 60.0, speed_m_s: 0.122025, curvature_1_m: -30.067, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 70.0, speed_m_s: 0.11674, curvature_1_m: -37.1756, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 80.0, speed_m_s: 0.111077, curvature_1_m: -44.5829, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 90.0, speed_m_s: 0.105931, curvature_1_m: -51.4468, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.101062, curvature_1_m: -56.4639, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 110.0, speed_m_s: 0.093122, curvature_1_m: -62.6581, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 120.0, speed_m_s: 0.0875599, curvature_1_m: -64.1018, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 130.0, speed_m_s: 0.0821088, curvature_1_m: -62.8278, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 140.0, speed_m_s: 0.0751888, curvature_1_m: -68.8772, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0687812, curvature_1_m: -75.3713, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 160.0, speed_m_s: 0.063593, curvature_1_m: -80.8446, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 170.0, speed_m_s: 0.0584381, curvature_1_m: -86.4772, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 180.0, speed_m_s: 0.0527736, curvature_1_m: -93.5797, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 190.0, speed_m_s: 0.0477337, curvature_1_m: -100.009, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0424921, curvature_1_m: -105.219, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 210.0, speed_m_s: 0.0398258, curvature_1_m: -107.867, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 220.0, speed_m_s: 0.040272, curvature_1_m: -107.84, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 230.0, speed_m_s: 0.0405657, curvature_1_m: -107.79, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 240.0, speed_m_s: 0.0407546, curvature_1_m: -107.415, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0408532, curvature_1_m: -106.75, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0435544, curvature_1_m: 106.783, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -240.0, speed_m_s: 0.0432669, curvature_1_m: 107.336, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -230.0, speed_m_s: 0.042851, curvature_1_m: 107.8, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -220.0, speed_m_s: 0.0424365, curvature_1_m: 107.726, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -210.0, speed_m_s: 0.0418636, curvature_1_m: 107.366, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0446331, curvature_1_m: 104.442, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -190.0, speed_m_s: 0.0501206, curvature_1_m: 98.389, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -180.0, speed_m_s: 0.054817, curvature_1_m: 92.7721, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -170.0, speed_m_s: 0.0603426, curvature_1_m: 85.7419, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -160.0, speed_m_s: 0.0658756, curvature_1_m: 79.4445, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0722998, curvature_1_m: 72.4446, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -140.0, speed_m_s: 0.0787151, curvature_1_m: 66.0671, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -130.0, speed_m_s: 0.0852014, curvature_1_m: 60.3826, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -120.0, speed_m_s: 0.090408, curvature_1_m: 61.9052, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -110.0, speed_m_s: 0.0966972, curvature_1_m: 58.919, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.103827, curvature_1_m: 53.5277, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -90.0, speed_m_s: 0.112188, curvature_1_m: 47.5806, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -80.0, speed_m_s: 0.118208, curvature_1_m: 40.7541, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -70.0, speed_m_s: 0.124764, curvature_1_m: 34.3172, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -60.0, speed_m_s: 0.129027, curvature_1_m: 28.4779, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.132987, curvature_1_m: 23.1256, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -40.0, speed_m_s: 0.13594, curvature_1_m: 18.2135, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -30.0, speed_m_s: 0.138805, curvature_1_m: 13.2542, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -20.0, speed_m_s: 0.140664, curvature_1_m: 8.66905, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -10.0, speed_m_s: 0.142549, curvature_1_m: 4.15084, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.146073, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 10.0, speed_m_s: 0.142549, curvature_1_m: -4.15084, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 20.0, speed_m_s: 0.140664, curvature_1_m: -8.66905, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 30.0, speed_m_s: 0.138805, curvature_1_m: -13.2542, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 40.0, speed_m_s: 0.13594, curvature_1_m: -18.2135, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.132987, curvature_1_m: -23.1256, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 60.0, speed_m_s: 0.129027, curvature_1_m: -28.4779, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 70.0, speed_m_s: 0.124764, curvature_1_m: -34.3172, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 80.0, speed_m_s: 0.118208, curvature_1_m: -40.7541, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 90.0, speed_m_s: 0.112188, curvature_1_m: -47.5806, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.103827, curvature_1_m: -53.5277, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 110.0, speed_m_s: 0.0966972, curvature_1_m: -58.919, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 120.0, speed_m_s: 0.090408, curvature_1_m: -61.9052, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 130.0, speed_m_s: 0.0852014, curvature_1_m: -60.3826, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 140.0, speed_m_s: 0.0787151, curvature_1_m: -66.0671, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0722998, curvature_1_m: -72.4446, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 160.0, speed_m_s: 0.0658756, curvature_1_m: -79.4445, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 170.0, speed_m_s: 0.0603426, curvature_1_m: -85.7419, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 180.0, speed_m_s: 0.054817, curvature_1_m: -92.7721, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 190.0, speed_m_s: 0.0501206, curvature_1_m: -98.389, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0446331, curvature_1_m: -104.442, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 210.0, speed_m_s: 0.0418636, curvature_1_m: -107.366, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 220.0, speed_m_s: 0.0424365, curvature_1_m: -107.726, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 230.0, speed_m_s: 0.042851, curvature_1_m: -107.8, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 240.0, speed_m_s: 0.0432669, curvature_1_m: -107.336, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0435544, curvature_1_m: -106.783, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0460285, curvature_1_m: 106.745, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -240.0, speed_m_s: 0.045548, curvature_1_m: 107.185, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -230.0, speed_m_s: 0.045025, curvature_1_m: 107.464, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -220.0, speed_m_s: 0.0444607, curvature_1_m: 107.126, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -210.0, speed_m_s: 0.0435664, curvature_1_m: 107.618, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0463885, curvature_1_m: 103.671, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -190.0, speed_m_s: 0.0521395, curvature_1_m: 96.9485, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -180.0, speed_m_s: 0.0569596, curvature_1_m: 91.0887, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -170.0, speed_m_s: 0.0619343, curvature_1_m: 85.0525, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -160.0, speed_m_s: 0.0677448, curvature_1_m: 77.9943, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.07426, curvature_1_m: 70.7453, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -140.0, speed_m_s: 0.0812023, curvature_1_m: 63.777, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -130.0, speed_m_s: 0.0882741, curvature_1_m: 57.3347, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -120.0, speed_m_s: 0.0944272, curvature_1_m: 56.2423, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -110.0, speed_m_s: 0.0995799, curvature_1_m: 55.8929, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.106813, curvature_1_m: 50.1345, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -90.0, speed_m_s: 0.117525, curvature_1_m: 43.4721, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -80.0, speed_m_s: 0.125522, curvature_1_m: 37.1466, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -70.0, speed_m_s: 0.130942, curvature_1_m: 31.9408, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -60.0, speed_m_s: 0.135808, curvature_1_m: 27.0115, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.139604, curvature_1_m: 22.0015, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -40.0, speed_m_s: 0.143214, curvature_1_m: 17.1788, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -30.0, speed_m_s: 0.145124, curvature_1_m: 12.7233, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -20.0, speed_m_s: 0.147647, curvature_1_m: 8.21571, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -10.0, speed_m_s: 0.152922, curvature_1_m: 3.84624, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.152636, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 10.0, speed_m_s: 0.152922, curvature_1_m: -3.84624, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 20.0, speed_m_s: 0.147647, curvature_1_m: -8.21571, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 30.0, speed_m_s: 0.145124, curvature_1_m: -12.7233, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 40.0, speed_m_s: 0.143214, curvature_1_m: -17.1788, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.139604, curvature_1_m: -22.0015, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 60.0, speed_m_s: 0.135808, curvature_1_m: -27.0115, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 70.0, speed_m_s: 0.130942, curvature_1_m: -31.9408, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 80.0, speed_m_s: 0.125522, curvature_1_m: -37.1466, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 90.0, speed_m_s: 0.117525, curvature_1_m: -43.4721, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.106813, curvature_1_m: -50.1345, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 110.0, speed_m_s: 0.0995799, curvature_1_m: -55.8929, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 120.0, speed_m_s: 0.0944272, curvature_1_m: -56.2423, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 130.0, speed_m_s: 0.0882741, curvature_1_m: -57.3347, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 140.0, speed_m_s: 0.0812023, curvature_1_m: -63.777, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.07426, curvature_1_m: -70.7453, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 160.0, speed_m_s: 0.0677448, curvature_1_m: -77.9943, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 170.0, speed_m_s: 0.0619343, curvature_1_m: -85.0525, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 180.0, speed_m_s: 0.0569596, curvature_1_m: -91.0887, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 190.0, speed_m_s: 0.0521395, curvature_1_m: -96.9485, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0463885, curvature_1_m: -103.671, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 210.0, speed_m_s: 0.0435664, curvature_1_m: -107.618, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 220.0, speed_m_s: 0.0444607, curvature_1_m: -107.126, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 230.0, speed_m_s: 0.0450216, curvature_1_m: -107.472, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 240.0, speed_m_s: 0.0455444, curvature_1_m: -107.239, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0460223, curvature_1_m: -106.761, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 6.96548, speed_m_s: 0.00129651}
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
    - [133.85595642105636, 133.2403135242701, 133.2403135242701, 129.42750481872338, 117.46989465303515, 98.26034317045192,
      89.9551358533155, 75.36761396130301, 41.24555572244431, 41.24555572244431, 41.24555572244431, 41.24555572244431, 41.24555572244431,
      41.24555572244431, 41.24555572244431, 41.24555572244431, 41.24555572244431, 41.24555572244431, 41.24555572244431, 35.24500758610358,
      35.24500758610358, 35.24500758610358, 29.639421517765925, 6.762274637936386, 6.762274637936386, 5.968558980384842e-13,
      -6.7622746379364, -6.7622746379364, -29.639421517765854, -35.24500758609999, -35.24500758609999, -35.24500758609999,
      -41.24555572185613, -41.24555572185613, -41.24555572185613, -41.24555572185613, -41.24555572185613, -41.24555572185613,
      -41.24555572185613, -41.24555572185613, -41.24555572185613, -41.24555572185613, -41.24555572185613, -75.36761396155845,
      -89.9551358540036, -98.2603431687622, -117.46989464808445, -129.4275048117865, -133.2403135165308, -133.2403135165308,
      -133.85595641359257]
    - [121.39536259407767, 106.98424808435949, 106.98424808435949, 106.98424808435949, 106.98424808435949, 76.4617834902303,
      49.45260728712215, 48.02077892452078, 48.02077892452078, 48.02077892452078, 48.02077892452078, 48.02077892452078, 48.02077892452078,
      48.02077892452078, 48.02077892452078, 48.02077892452078, 48.02077892452078, 47.05532009824023, 36.13052083547046, 34.70969462692243,
      34.70969462692243, 34.70969462692243, 33.46573896922399, 25.83251778148697, 3.172346204726658, 3.623767952376511e-13,
      -3.172346204727333, -25.83251778148498, -33.46573896922014, -34.70969462691639, -34.70969462691639, -34.70969462691639,
      -36.130520835429735, -47.05532009807112, -48.020778923706565, -48.020778923706565, -48.020778923706565, -48.020778923706565,
      -48.020778923706565, -48.020778923706565, -48.020778923706565, -48.020778923706565, -48.020778923706565, -48.020778923706565,
      -49.45260728616271, -76.46178348835309, -106.98424808147033, -106.98424808147033, -106.98424808147033, -106.98424808147033,
      -121.39536258959949]
    - [108.31907355708378, 86.06075235082344, 79.76778394869993, 79.76778394869993, 79.76778394869993, 56.776939872907, 55.269242942679746,
      55.269242942679746, 55.269242942679746, 55.269242942679746, 55.269242942679746, 55.269242942679746, 55.269242942679746,
      55.269242942679746, 55.269242942679746, 55.269242942679746, 55.269242942679746, 48.22977663585374, 34.2486809075902,
      33.91621658922522, 33.12402418583587, 31.048187868935138, 31.048187868935138, 29.477357641537942, 7.395366596312741,
      -3.268496584496461e-13, -7.395366596314062, -29.477357641539136, -31.048187868939344, -31.048187868939344, -33.12402418583774,
      -33.91621658921886, -34.248680907670774, -48.22977663593308, -55.26924294247873, -55.26924294247873, -55.26924294247873,
      -55.26924294247873, -55.26924294247873, -55.26924294247873, -55.26924294247873, -55.26924294247873, -55.26924294247873,
      -55.26924294247873, -55.26924294247873, -56.776939873602565, -79.76778395010413, -79.76778395010413, -79.76778395010413,
      -86.06075235318599, -108.319073555314]
    - [80.44759456875633, 73.94329846308688, 65.30225288940224, 65.30225288940224, 65.30225288940224, 65.30225288940224, 65.30225288940224,
      65.30225288940224, 65.30225288940224, 65.30225288940224, 65.30225288940224, 65.30225288940224, 65.30225288940224, 65.30225288940224,
      65.30225288940224, 65.30225288940224, 53.575283099830095, 40.484407390587094, 32.517085639179314, 29.967786695418667,
      29.725036428913057, 25.436731754379814, 22.568272404501563, 18.68112846378229, 11.80966157847563, 4.689582056016661e-13,
      -11.80966157847531, -18.681128463781217, -22.56827240449957, -25.436731754376122, -29.72503642891293, -29.96778669542919,
      -32.517085639124005, -40.48440739053751, -53.57528310063904, -65.30225289266262, -65.30225289266262, -65.30225289266262,
      -65.30225289266262, -65.30225289266262, -65.30225289266262, -65.30225289266262, -65.30225289266262, -65.30225289266262,
      -65.30225289266262, -65.30225289266262, -65.30225289266262, -65.30225289266262, -65.30225289266262, -73.94329846906113,
      -80.4475945705423]
    - [72.76830661058257, 72.76830661058257, 72.76830661058257, 72.76830661058257, 72.76830661058257, 72.76830661058257, 72.76830661058257,
      72.76830661058257, 72.76830661058257, 72.76830661058257, 72.76830661058257, 72.76830661058257, 72.76830661058257, 72.76830661058257,
      72.76830661058257, 72.76830661058257, 46.338113974085196, 33.543253682031924, 33.543253682031924, 24.89468245716608,
      23.33964026211657, 20.73819522328511, 16.834356189412134, 11.088273847423114, 4.592810974748684, -1.2789769243681803e-13,
      -4.592810974749025, -11.088273847423256, -16.83435618941439, -20.738195223288454, -23.339640262120138, -24.89468245715531,
      -33.54325368198975, -33.54325368198975, -46.338113974376284, -72.76830660533285, -72.76830660533285, -72.76830660533285,
      -72.76830660533285, -72.76830660533285, -72.76830660533285, -72.76830660533285, -72.76830660533285, -72.76830660533285,
      -72.76830660533285, -72.76830660533285, -72.76830660533285, -72.76830660533285, -72.76830660533285, -72.76830660533285,
      -72.76830660533285]
    - [81.27937975181356, 81.27937975181356, 81.27937975181356, 81.27937975181356, 81.27937975181356, 81.27937975181356, 81.27937975181356,
      81.27937975181356, 81.27937975181356, 81.27937975181356, 81.27937975181356, 80.1507542430188, 76.0532132104572, 76.0532132104572,
      76.0532132104572, 76.0532132104572, 43.23368334988976, 30.964334710659013, 30.964334710659013, 23.010607412686475, 16.869597104313534,
      16.869597104313534, 11.896566072134434, 7.379898923228154, 4.289475227120931, 5.684341886080802e-14, -4.289475227120683,
      -7.379898923228012, -11.896566072130717, -16.86959710430491, -16.86959710430491, -23.01060741270006, -30.964334710715256,
      -30.964334710715256, -43.23368335133356, -76.05321321098842, -76.05321321098842, -76.05321321098842, -76.05321321098842,
      -80.1507542798035, -81.27937969087024, -81.27937969087024, -81.27937969087024, -81.27937969087024, -81.27937969087024,
      -81.27937969087024, -81.27937969087024, -81.27937969087024, -81.27937969087024, -81.27937969087024, -81.27937969087024]
    - [90.48435030099245, 90.48435030099245, 90.48435030099245, 90.48435030099245, 90.48435030099245, 90.48435030099245, 90.48435030099245,
      90.48435030099245, 90.48435030099245, 90.48435030099245, 85.48002416387624, 78.10099078121475, 75.88728577782085, 75.88728577782085,
      75.88728577782085, 75.88728577782085, 43.64858852706201, 26.58118448565494, 26.58118448565494, 26.58118448565494, 13.912875425364842,
      9.499101077880582, 8.19994165000599, 5.884322456636731, 2.7532509405825465, 3.126388037344441e-13, -2.7532509405826993,
      -5.884322456637232, -8.199941650009233, -9.49910107791025, -13.912875425353093, -26.581184485821446, -26.581184485821446,
      -26.581184485821446, -43.648588524034, -75.88728577819904, -75.88728577819904, -75.88728577819904, -75.88728577819904,
      -78.10099076316163, -85.48002416317607, -90.48435055489425, -90.48435055489425, -90.48435055489425, -90.48435055489425,
      -90.48435055489425, -90.48435055489425, -90.48435055489425, -90.48435055489425, -90.48435055489425, -90.48435055489425]
    - [99.06463394356433, 99.06463394356433, 99.06463394356433, 99.06463394356433, 99.06463394356433, 99.06463394356433, 99.06463394356433,
      99.06463394356433, 97.25865112073427, 89.78417003115514, 86.10786287239156, 78.50119802948875, 76.04131547800954, 76.04131547800954,
      76.04131547800954, 76.04131547800954, 53.655694081119975, 22.760169873265326, 22.760169873265326, 22.760169873265326,
      21.48751294979813, 5.157959262006379, 3.283356376050399, 3.283356376050399, 2.3213512338594384, 3.836930773104541e-13,
      -2.321351233862522, -3.2833563760453686, -3.2833563760453686, -5.157959261948228, -21.48751294965554, -22.760169873043466,
      -22.760169873043466, -22.760169873043466, -53.65569407909352, -76.04131547787237, -76.04131547787237, -76.04131547787237,
      -76.04131547787237, -78.50119802771171, -86.10786297587876, -89.78416957385457, -97.25865133901497, -99.06463416062664,
      -99.06463416062664, -99.06463416062664, -99.06463416062664, -99.06463416062664, -99.06463416062664, -99.06463416062664,
      -99.06463416062664]
    - [102.0522674856434, 102.0522674856434, 102.0522674856434, 102.0522674856434, 102.0522674856434, 102.0522674856434, 102.0522674856434,
      102.0522674856434, 96.84358715449638, 89.02054488022348, 86.51992299742928, 78.61107373003159, 75.17269795591601, 75.17269795591601,
      75.17269795591601, 74.82243122511343, 70.90580666057406, 35.273104669356414, 20.83408290656473, 16.292796723274336,
      16.292796723274336, 14.124684693219741, 12.221448840904465, 1.6741779993116381, 0.7314583197503026, -2.7711166694643907e-12,
      -0.7314583197473041, -1.6741779992943577, -12.221448841051306, -14.124684692894768, -16.292796723741944, -16.292796723741944,
      -20.834082903634737, -35.273104670086084, -70.90580667928056, -74.8224311998595, -75.17269799591085, -75.17269799591085,
      -75.17269799591085, -78.6110736659889, -86.51992296259145, -89.02054506052423, -96.84358819343049, -102.05226450982443,
      -102.05226450982443, -102.05226450982443, -102.05226450982443, -102.05226450982443, -102.05226450982443, -102.05226450982443,
      -102.05226450982443]
    - [106.1081509612976, 106.1081509612976, 106.1081509612976, 106.1081509612976, 106.1081509612976, 106.1081509612976, 106.1081509612976,
      102.16070911140116, 94.6378593422038, 90.88348643046302, 84.81566837602944, 78.49596431355403, 73.98025528312525, 73.98025528312525,
      73.98025528312525, 70.12158764391543, 70.12158764391543, 51.923301869934896, 28.299804206349087, 21.146701737623978,
      15.039312502117596, 8.380455370270546, 8.380455370270546, 6.453163181104479, 3.3512362672302984, 2.0961010704922955e-12,
      -3.3512362672330696, -6.453163181124701, -8.380455370156106, -8.380455370156106, -15.039312502624995, -21.14670173840547,
      -28.299804201434952, -51.92330187299457, -70.12158763825127, -70.12158763825127, -73.98025529119197, -73.98025529119197,
      -73.98025529119197, -78.4959642034366, -84.81566878096949, -90.88348596871829, -94.63785755384083, -102.16071186786439,
      -106.1081625000491, -106.1081625000491, -106.1081625000491, -106.1081625000491, -106.1081625000491, -106.1081625000491,
      -106.1081625000491]
    - [107.14658046961539, 107.14658046961539, 107.14658046961539, 107.14658046961539, 107.14658046961539, 107.14658046961539,
      107.14658046961539, 101.92315570669322, 95.06007827810193, 90.27289222755357, 83.41081203501992, 77.39051714578653,
      73.52818412171663, 73.52818412171663, 73.52818412171663, 69.89361610308916, 63.01584068264896, 61.15488790818647, 54.617178029187144,
      34.31917523034208, 13.10227841271687, 9.960315706211944, 8.075591171287108, 5.981969414191674, 2.088114841148901, 1.0160761121369433e-12,
      -2.088114841153846, -5.981969414172646, -8.075591171292992, -9.960315707365389, -13.102278412711904, -34.31917522111966,
      -54.61717802741689, -61.15488792141759, -63.01584066625002, -69.89361616130773, -73.52818405008534, -73.52818405008534,
      -73.52818405008534, -77.3905172933718, -83.4108117825756, -90.27289156218913, -95.06008325135342, -101.92315406412966,
      -107.14654968281933, -107.14654968281933, -107.14654968281933, -107.14654968281933, -107.14654968281933, -107.14654968281933,
      -107.14654968281933]
    - [107.0950233160668, 107.0950233160668, 107.0950233160668, 107.0950233160668, 107.0950233160668, 107.0950233160668, 107.0950233160668,
      100.83153126308542, 94.19923895313815, 89.41829713561773, 83.17517270548748, 75.59467556269215, 70.44202017402299, 70.44202017402299,
      70.44202017402299, 65.93875357945453, 60.525943278505586, 52.92033780418905, 46.05077369932312, 42.52986429652779, 26.281691958079143,
      16.462161937381076, 9.885640846628291, 3.62463149755029, 2.2287041082783006, 4.234834705130197e-12, -2.2287041082844823,
      -3.624631497586904, -9.88564084633991, -16.462161936298124, -26.281691960319414, -42.529864287286564, -46.05077371395475,
      -52.92033778737838, -60.52594328418296, -65.93875353948638, -70.44202014788362, -70.44202014788362, -70.44202014788362,
      -75.59467573749774, -83.17517223044393, -89.4182993999656, -94.19923258424072, -100.83152027265677, -107.09509636001928,
      -107.09509636001928, -107.09509636001928, -107.09509636001928, -107.09509636001928, -107.09509636001928, -107.09509636001928]
    - [107.89556562895031, 107.89556562895031, 107.89556562895031, 107.89556562895031, 107.89556562895031, 107.89556562895031,
      107.34310815887567, 99.4681993430352, 94.07668277064407, 87.091841442381, 82.7311025170672, 74.10784727683419, 68.59271515287293,
      68.59271515287293, 68.59271515287293, 64.79354529191943, 58.063175040211135, 51.98457343152592, 42.998999258001675,
      34.817533769776176, 29.11657570748055, 24.08339199463269, 17.997604812101272, 8.878628525663544, 4.281260867208104,
      -1.7195134205394424e-12, -4.281260867200061, -8.878628525644885, -17.997604812355775, -24.08339199316289, -29.116575710878045,
      -34.817533763161656, -42.99899928003658, -51.984573361525726, -58.063175196044504, -64.79354511783183, -68.5927155640116,
      -68.5927155640116, -68.5927155640116, -74.10784661021407, -82.73110311781609, -87.09184016231062, -94.07668386456598,
      -99.4682331725642, -107.34302105361027, -107.89538180839807, -107.89538180839807, -107.89538180839807, -107.89538180839807,
      -107.89538180839807, -107.89538180839807]
    - [107.56166245670609, 107.56166245670609, 107.56166245670609, 107.56166245670609, 107.56166245670609, 107.56166245670609,
      105.35178685597239, 98.87021942598686, 92.1717305051541, 83.97746450259667, 79.73097105013625, 74.30559671137601, 64.74418274326982,
      64.74418274326982, 64.74418274326982, 61.881230405811216, 53.47058798141203, 48.22722109972058, 40.39140122321119, 31.715430358349337,
      24.648728901426807, 18.491402065059134, 13.294746279802844, 9.750877390878074, 4.904652326171373, 3.410605131648481e-13,
      -4.904652326186621, -9.750877390803169, -13.294746280069035, -18.49140206476725, -24.648728902339677, -31.715430353898817,
      -40.39140123419405, -48.227221084856055, -53.470588077401764, -61.88122991156913, -64.74418309244643, -64.74418309244643,
      -64.74418309244643, -74.30559512134843, -79.73097599220299, -83.97745567701426, -92.17174534858722, -98.87015861178915,
      -105.35182135696843, -107.56221655928957, -107.56221655928957, -107.56221655928957, -107.56221655928957, -107.56221655928957,
      -107.56221655928957]
    - [107.505497361447, 107.505497361447, 107.505497361447, 107.505497361447, 107.505497361447, 107.505497361447, 104.2237186264302,
      96.98871761736652, 90.95888973121015, 83.19926322831408, 76.91894433692977, 71.35217678327655, 61.38469511473158, 61.38469511473158,
      61.38469511473158, 56.09644101671139, 50.549362390629646, 44.42397378965286, 36.473105339793264, 30.291639075557697,
      24.99073832709506, 20.237598553979453, 14.482768847417574, 9.009580272495974, 3.891174773415308, -1.0373923942097463e-12,
      -3.891174773414292, -9.00958027250816, -14.482768847199168, -20.237598554339108, -24.990738326457233, -30.29163908013394,
      -36.473105325427866, -44.423973803112716, -50.54936224644651, -56.09644167709025, -61.38469563996622, -61.38469563996622,
      -61.38469563996622, -71.35217139493213, -76.91895282294782, -83.19924337984321, -90.95894001899754, -96.98865833550101,
      -104.2240524472754, -107.5039470644052, -107.5039470644052, -107.5039470644052, -107.5039470644052, -107.5039470644052,
      -107.5039470644052]
    - [107.38991430497268, 107.38991430497268, 107.38991430497268, 107.38991430497268, 107.38991430497268, 107.38991430497268,
      103.13684885042672, 95.91906636983197, 90.79635567277117, 83.60573941834355, 75.4879066797748, 67.91785626780904, 59.90481004299185,
      59.90481004299185, 59.90481004299185, 54.60654978600763, 47.69547864768279, 40.16932822004796, 33.655068862380716, 28.476319253220225,
      22.782051632748946, 17.726079104622244, 13.039604353419008, 8.821317568503524, 4.423554934382089, 1.057287590811029e-11,
      -4.423554934428864, -8.82131756829881, -13.03960435453942, -17.726079100966132, -22.782051643153984, -28.47631922155741,
      -33.6550689426552, -40.16932808023763, -47.69547903083058, -54.60654886698693, -59.904808522276625, -59.904808522276625,
      -59.904808522276625, -67.91787178893512, -75.48787652537574, -83.60580620247939, -90.79620128422658, -95.91932786889464,
      -103.13604410699543, -107.39235626539798, -107.39235626539798, -107.39235626539798, -107.39235626539798, -107.39235626539798,
      -107.39235626539798]
    - [107.29092332545304, 107.29092332545304, 107.29092332545304, 107.29092332545304, 107.29092332545304, 107.29092332545304,
      103.29395566837742, 94.73802625669899, 89.69093377110684, 83.11279150535901, 74.81660880599972, 68.5445462424564, 59.071038105984385,
      56.29580637198993, 56.29580637198993, 54.42058911726004, 45.29362973256536, 39.20859176908009, 33.1241840857646, 28.365679383257827,
      22.989093404026725, 17.855615344228013, 13.291855223395864, 8.589261225280339, 3.8952655395532787, 2.3368329493678175e-10,
      -3.895265540742919, -8.589261220561333, -13.291855240124995, -17.855615291355868, -22.98909355528898, -28.365678987024374,
      -33.12418504510949, -39.208589604768854, -45.293634296245834, -54.420580337733334, -56.29581903346899, -56.29581903346899,
      -59.07095921326221, -68.54473410994177, -74.81621015777, -83.11365075539936, -89.68898877848756, -94.74257923619825,
      -103.28379491353371, -107.30732940245272, -107.30732940245272, -107.30732940245272, -107.30732940245272, -107.30732940245272,
      -107.30732940245272]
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
    - [6.798959167445696e-05, 0.0001914719613794335, 0.000273648010585637, 0.0002382000177323638, 0.0002946145950750538, 0.0004868643066908516,
      0.0006914002356509068, 0.0007963117322864408, 0.0019617075822073657, 0.0031145043825553526, 0.0052197681238318056, 0.006087426614941278,
      0.007150279057368543, 0.012858127074131543, 0.01672853720331229, 0.019244590969184704, 0.022228650712659993, 0.018390901397362987,
      0.01658516964325057, 0.01584076457912304, 0.014844435981458723, 0.01424166626193299, 0.010856901324891255, 0.014701013271000651,
      0.0132671095984494, 0.01227810263773349, 0.013267109598449525, 0.014701013271001543, 0.010856901324890839, 0.014241666261933704,
      0.01484443598145846, 0.01584076457912339, 0.016585169643250464, 0.018390901397361995, 0.022228650712660315, 0.01924459096918422,
      0.016728537203313062, 0.012858127074130407, 0.0071502790573698145, 0.006087426614940016, 0.0052197681238349255, 0.003114504382550334,
      0.0019617075822104773, 0.0007963117322888771, 0.0006914002356511929, 0.00048686430668179367, 0.000294614595076071, 0.00023820001765718451,
      0.00027364801085475387, 0.00019147196076732268, 6.79895915235315e-05]
    - [-0.00022141282102514093, 0.00027163903116103724, 0.0006082697491651304, 0.0006640159488412187, 0.0003111530754354953,
      0.00037107271039408347, 0.0008129516462093627, 0.0015746005862396699, 0.004014179257380981, 0.006238343881802552, 0.005812787269869824,
      0.00727911515990992, 0.011356563848076182, 0.015829585443856032, 0.019208107825234005, 0.022608590796973263, 0.024639746349270505,
      0.019585538692281253, 0.01577177336477474, 0.01647172131291804, 0.015970153382080035, 0.01471688889233419, 0.013189945036595327,
      0.012481455301582234, 0.01471812854421388, 0.015397847837999067, 0.014718128544213982, 0.012481455301581488, 0.013189945036595072,
      0.014716888892333541, 0.015970153382080427, 0.016471721312918308, 0.015771773364774526, 0.019585538692275136, 0.024639746349262623,
      0.02260859079697787, 0.01920810782523418, 0.015829585443844482, 0.011356563848095537, 0.007279115159906516, 0.005812787269819223,
      0.006238343881691013, 0.0040141792575916525, 0.0015746005864698308, 0.0008129516460597989, 0.0003710727095876496, 0.00031115307416414726,
      0.000664015947830422, 0.0006082697489621822, 0.0002716390284788186, -0.00022141283785048535]
    - [0.000637653577986938, 0.0004858524577416925, 0.0006803188947861931, 0.0009463073864326779, 0.0009243591101376714, 0.0015908174060672979,
      0.0027261378559833593, 0.00440806509945418, 0.006390436820068222, 0.007434656325062749, 0.008122085900471256, 0.011924567688361098,
      0.016818750737531276, 0.02066928303552716, 0.023985246928322292, 0.027930407372327225, 0.027901706732549002, 0.021087199341611806,
      0.016262656722140865, 0.01820164370423414, 0.0180130280394034, 0.016897549794148172, 0.015417534889260604, 0.01339243041674492,
      0.015183466688690006, 0.0159294186607208, 0.015183466688690219, 0.013392430416745298, 0.015417534889261038, 0.016897549794148665,
      0.01801302803940286, 0.018201643704234563, 0.016262656722141125, 0.02108719934160583, 0.027901706732543535, 0.02793040737232862,
      0.02398524692830898, 0.020669283035544363, 0.01681875073753484, 0.011924567688325985, 0.00812208590037006, 0.007434656325216309,
      0.006390436820086132, 0.004408065099329378, 0.0027261378561626846, 0.0015908174068947163, 0.0009243591114860042, 0.0009463073880565031,
      0.0006803188955044039, 0.00048585245990656037, 0.0006376535976698732]
    - [0.0015621843353978212, 0.0011007352096720424, 0.001218078106490595, 0.002077569588435127, 0.0034047612260705417, 0.004930132286440842,
      0.006815231310494897, 0.009058136401220815, 0.008292693419064683, 0.009078126486497574, 0.01438013365606019, 0.01989191935030101,
      0.024097958398576654, 0.028236325807071846, 0.03179294317214166, 0.03530218569981289, 0.030592325288462174, 0.02399106759112251,
      0.019455738564281806, 0.02084068563134215, 0.021329299851275137, 0.020506591484966367, 0.019456951460907725, 0.018518814675973702,
      0.018198373054119813, 0.018331140793770188, 0.018198373054120007, 0.018518814675973848, 0.019456951460907607, 0.020506591484965853,
      0.021329299851274977, 0.020840685631343538, 0.01945573856428048, 0.0239910675911252, 0.030592325288485732, 0.03530218569983031,
      0.03179294317212786, 0.02823632580712072, 0.02409795839845965, 0.019891919350457487, 0.014380133655984298, 0.009078126486941613,
      0.008292693417913263, 0.009058136401030255, 0.006815231310015502, 0.0049301322857158835, 0.0034047612244684994, 0.0020775695854709556,
      0.0012180781049101449, 0.001100735207345789, 0.0015621843087459582]
    - [0.002381907691273266, 0.002972926484682209, 0.0038749748008850295, 0.005393284390118957, 0.006899643975557222, 0.008525771638340996,
      0.010659020534813553, 0.01136193113739161, 0.01100741058707664, 0.016876347635210148, 0.022637958676130512, 0.026586024868487365,
      0.03060313773834915, 0.03611440981433167, 0.03998250817389716, 0.04232551469242118, 0.03556508150377526, 0.027713450868454375,
      0.024935268763283957, 0.023784584892769182, 0.0253138684482835, 0.02545237320849171, 0.024889182628533433, 0.02524412663626273,
      0.025302503817811853, 0.025293983174229515, 0.025302503817812072, 0.025244126636262573, 0.024889182628533492, 0.025452373208492318,
      0.025313868448283604, 0.023784584892768374, 0.024935268763273406, 0.027713450868464003, 0.03556508150384213, 0.042325514692501974,
      0.039982508173834565, 0.03611440981432239, 0.030603137738332543, 0.026586024868740545, 0.022637958675359234, 0.016876347635240003,
      0.011007410586639102, 0.011361931141511853, 0.01065902053712131, 0.008525771638038753, 0.006899643979275017, 0.005393284396967116,
      0.0038749748052602086, 0.0029729264907469174, 0.0023819077465292416]
    - [0.0055125575070267205, 0.005864173647779914, 0.006872535469423141, 0.008407210030771118, 0.010509964860665435, 0.013146455320799347,
      0.013747033870705066, 0.01387781157882182, 0.017976447608652753, 0.024124649520670668, 0.027612524081185356, 0.03247058473210494,
      0.03731019231653192, 0.0431025137781572, 0.047178674123569186, 0.04968657932870553, 0.04515055636976018, 0.03461435585395734,
      0.0323665104185557, 0.02860212711995915, 0.028437081901870484, 0.03100664591898646, 0.03174039046914703, 0.03164496533116181,
      0.031196709977471405, 0.031328284605753334, 0.03119670997747146, 0.03164496533116213, 0.03174039046914776, 0.031006645918985148,
      0.028437081901866175, 0.02860212711995982, 0.032366510418546005, 0.03461435585395601, 0.04515055636980936, 0.04968657932874914,
      0.047178674123467976, 0.04310251377844585, 0.03731019231663586, 0.03247058473175572, 0.027612524081667134, 0.024124649522667217,
      0.017976447608769663, 0.01387781157553319, 0.013747033860829318, 0.013146455324429873, 0.01050996485019763, 0.008407210015749827,
      0.006872535454028166, 0.005864173629859236, 0.005512557381391509]
    - [0.008677891826690227, 0.009664599708039977, 0.010982703197629402, 0.013457922443826901, 0.016239356701577706, 0.017342705617888785,
      0.01727999730013287, 0.018408218338719813, 0.025039493749528036, 0.029035604837719834, 0.03401543473413636, 0.03880423319601095,
      0.04327651296249414, 0.05032871372866149, 0.054144484890520365, 0.05543831748662094, 0.05583156885998306, 0.046350863094023746,
      0.04238366287757048, 0.04010569135536664, 0.03537376507926109, 0.0344701326444108, 0.03754511483038372, 0.03809908353174386,
      0.037837170631367316, 0.03787965457552917, 0.037837170631367475, 0.038099083531743974, 0.03754511483038378, 0.03447013264440926,
      0.03537376507926708, 0.040105691355388044, 0.042383662877568874, 0.04635086309397091, 0.05583156885994346, 0.05543831748663102,
      0.05414448489022838, 0.050328713728839944, 0.04327651296143975, 0.03880423319674256, 0.034015434733900486, 0.02903560483334557,
      0.02503949374911704, 0.01840821834228081, 0.017279997321034694, 0.017342705640155633, 0.016239356722333245, 0.013457922483795862,
      0.010982703257263485, 0.009664599757082597, 0.008677892134380385]
    - [0.014359622718439479, 0.01496561789935927, 0.016656407192916334, 0.019089158382652634, 0.019940959110824576, 0.020535472372268982,
      0.021049808125656794, 0.02369992764124099, 0.030533959157769498, 0.0340692953441789, 0.039120996478754694, 0.04516273851566608,
      0.04961679295854461, 0.056959053659692796, 0.06143591553530196, 0.061618334356586174, 0.06341191039527291, 0.060147710172458325,
      0.0577352581605567, 0.056931140989657125, 0.053394688763774255, 0.049114896121594157, 0.048685293749501285, 0.04872342433441167,
      0.04976182001084541, 0.050268847374442656, 0.04976182001084551, 0.04872342433441169, 0.048685293749501375, 0.04911489612159769,
      0.05339468876379178, 0.05693114098968454, 0.05773525816053991, 0.060147710172334834, 0.06341191039511893, 0.06161833435678631,
      0.06143591553496214, 0.05695905366052407, 0.04961679295668915, 0.04516273851960331, 0.03912099647246664, 0.03406929534616537,
      0.030533959173432153, 0.023699927626389675, 0.02104980806847794, 0.020535472291929528, 0.019940959049557956, 0.01908915821181609,
      0.01665640700560046, 0.014965617742080183, 0.01435962189320279]
    - [0.020140561617035514, 0.020817863905717826, 0.02229896061196735, 0.02378971889318322, 0.024285908868034185, 0.024375848580328173,
      0.02436375759481397, 0.029833631543823416, 0.034461165926150394, 0.039691956150602684, 0.044244054601947524, 0.05023623868904399,
      0.05532766159128646, 0.06254018856631911, 0.0670092385310654, 0.06833192741404374, 0.06895259353745084, 0.07401732860839975,
      0.08042648872932526, 0.0800346418685869, 0.0761546343026719, 0.07636128118037436, 0.0750921101987512, 0.07054169230509798,
      0.06849389916702613, 0.06835197217098352, 0.06849389916702614, 0.07054169230509809, 0.07509211019875113, 0.07636128118037502,
      0.07615463430268153, 0.08003464186860543, 0.08042648872931378, 0.07401732860833043, 0.06895259353737004, 0.06833192741413503,
      0.06700923853088385, 0.06254018856666511, 0.05532766159035951, 0.05023623869178282, 0.04424405459255594, 0.03969195618427833,
      0.03446116585579325, 0.02983363157166663, 0.02436375769307152, 0.02437584901674022, 0.024285908834044016, 0.023789719709931576,
      0.022298961163811915, 0.020817864253772075, 0.02014056393326319]
    - [0.025167291710119742, 0.025396722373346444, 0.025691533448965208, 0.026259011869323463, 0.02798561363230172, 0.027866959981579797,
      0.027316609502074974, 0.03522133354456759, 0.0390234596594698, 0.04399557576712629, 0.04932884724826202, 0.05494644931101922,
      0.06060745397316237, 0.06803705034165575, 0.07300199935022214, 0.07538520563364516, 0.07493894983941182, 0.08015074014133461,
      0.08835678988318427, 0.09174491135392165, 0.09301284164391725, 0.09563792975346823, 0.09578481419916528, 0.09565257770615769,
      0.09366964981265406, 0.09394441529165869, 0.09366964981265435, 0.09565257770615833, 0.09578481419916506, 0.09563792975346667,
      0.09301284164391632, 0.09174491135392021, 0.08835678988317877, 0.08015074014135319, 0.07493894983953744, 0.07538520563350641,
      0.07300199935048884, 0.06803705034118127, 0.06060745397459862, 0.054946449307969374, 0.04932884725420538, 0.04399557575573962,
      0.03902345961678315, 0.035221333845135025, 0.027316608916285075, 0.027866958880993754, 0.027985613193547212, 0.026259009007461746,
      0.0256915318584525, 0.025396721780637503, 0.02516728537074248]
    - [0.028801621691457724, 0.029647035478144335, 0.030039705688693203, 0.0303101793735279, 0.031035498829751224, 0.03063166069814663,
      0.030759571855251747, 0.03917292012435545, 0.04309823314558033, 0.04822197844127792, 0.05403180065871913, 0.05955929498190101,
      0.06489291967503744, 0.07259103757780885, 0.07806716668274591, 0.08100805033167986, 0.0825549561685679, 0.08419172280424597,
      0.08615010558868176, 0.09273834970653216, 0.10062609689370296, 0.10393959766464256, 0.1047691779175452, 0.1063746818754762,
      0.10504757334159567, 0.10722469638309845, 0.10504757334159648, 0.10637468187547627, 0.10476917791754468, 0.10393959766464907,
      0.10062609689370326, 0.09273834970649512, 0.08615010558866155, 0.08419172280425236, 0.08255495616861008, 0.08100805033158791,
      0.07806716668311688, 0.07259103757672214, 0.06489291967648403, 0.05955929497737361, 0.05403180067222957, 0.048221978404190555,
      0.04309823331185977, 0.03917291969831451, 0.030759570476444956, 0.03063165994843822, 0.03103550822334389, 0.03031018596713356,
      0.03003970986168098, 0.029647038169735546, 0.02880163779663092]
    - [0.03336714571092592, 0.03355258987581826, 0.03370917592419784, 0.03384850221191801, 0.03436756348679519, 0.033503345750477975,
      0.03513700086445401, 0.042831960743743624, 0.04699997579141605, 0.05175868929626675, 0.05757980419650454, 0.06395873741368978,
      0.0701852413094807, 0.07574598333786711, 0.0818420300153738, 0.08752161426678662, 0.09007046158669595, 0.09274094103478137,
      0.09352759287546022, 0.09596162464266277, 0.10356354235379304, 0.10896686365899376, 0.11034098526666297, 0.11136741521996951,
      0.11308035086870608, 0.11526117281069016, 0.11308035086870645, 0.11136741521996879, 0.11034098526666215, 0.10896686365899899,
      0.10356354235380553, 0.09596162464264824, 0.09352759287551402, 0.09274094103477196, 0.09007046158615122, 0.08752161426640884,
      0.08184203001538291, 0.07574598333857625, 0.07018524131015853, 0.06395873741412782, 0.057579804207484396, 0.05175868927191881,
      0.04699997579447875, 0.042831960572351835, 0.03513700321729413, 0.03350334639090882, 0.034367553890775705, 0.03384848476897432,
      0.03370916430218988, 0.03355258090034479, 0.03336710755355453]
    - [0.036680785581559634, 0.036820822093142226, 0.03689877608371936, 0.0369827311060989, 0.03651365380086487, 0.0361852556432594,
      0.03932735940748619, 0.04567036065411709, 0.05026287377308597, 0.05593114064827448, 0.060535794403544035, 0.06757144023054346,
      0.07508371728064424, 0.0800922704460122, 0.08570162042815208, 0.09279135892319137, 0.09666697532914362, 0.10021597284945291,
      0.10378726058510714, 0.10820917454670803, 0.11272591204951136, 0.1160636539812183, 0.11914759360919865, 0.12208632603989343,
      0.12433572503430972, 0.12657361434963013, 0.12433572503430966, 0.12208632603989439, 0.11914759360919809, 0.1160636539812148,
      0.11272591204952309, 0.1082091745466827, 0.10378726058520181, 0.10021597284943629, 0.09666697532894827, 0.09279135892430995,
      0.08570162042700556, 0.08009227044714419, 0.07508371727545729, 0.06757144023505814, 0.060535794389963773, 0.05593114068152939,
      0.050262873767367384, 0.04567036085976288, 0.03932735767606948, 0.036185251350961206, 0.03651366777598858, 0.03698277423143794,
      0.03689881164909086, 0.036820848199662776, 0.03668087441899664]
    - [0.04014988835185619, 0.04012556557803807, 0.03998637212556612, 0.039991082063564456, 0.039715802958748485, 0.0386647790120391,
      0.042437761256794146, 0.04854104851578353, 0.0534961941163053, 0.06015384367070305, 0.06439892582542894, 0.06986844546218521,
      0.07770484087776185, 0.08467404513853727, 0.08891348366045503, 0.09643484384363003, 0.10314526550720826, 0.1072213187672245,
      0.11260232563976952, 0.11946720707475172, 0.1234543929927619, 0.12615703763972672, 0.12972271866287816, 0.1323280860508957,
      0.13508168315209565, 0.1396083524412952, 0.1350816831520954, 0.1323280860508956, 0.12972271866287707, 0.12615703763972833,
      0.12345439299275791, 0.11946720707473629, 0.11260232563978403, 0.1072213187669805, 0.10314526550740363, 0.09643484384725529,
      0.08891348365664409, 0.08467404514406385, 0.0777048408660186, 0.0698684454854369, 0.06439892578936109, 0.060153843729492944,
      0.05349619386864506, 0.048541048840049825, 0.0424377613926824, 0.03866479048638581, 0.03971578763341438, 0.03999097943415101,
      0.03998622550319835, 0.0401255329889949, 0.04014967016530723]
    - [0.04315917465131572, 0.043158968991078975, 0.04294027683854445, 0.04259475093346343, 0.04218606703492356, 0.04085916442509727,
      0.045099506815613186, 0.05146697379877711, 0.055918859280824844, 0.0622160673291133, 0.06778911819270045, 0.07425507735246739,
      0.08132294040823015, 0.08762494936820042, 0.09266962898292928, 0.10021918963797075, 0.10844035627802115, 0.11489448517530139,
      0.12212633167364575, 0.12731831999056317, 0.13127797683590317, 0.13430035251416658, 0.13776161321275762, 0.13938706336619774,
      0.14151674800128228, 0.1459333611306461, 0.14151674800128208, 0.1393870633661979, 0.13776161321275404, 0.13430035251418024,
      0.13127797683586515, 0.12731831999066007, 0.1221263316735278, 0.11489448517575182, 0.10844035627741928, 0.10021918964048745,
      0.09266962897823754, 0.08762494937795852, 0.08132294039146228, 0.07425507738189986, 0.06778911812104493, 0.06221606749446662,
      0.055918859174692026, 0.051466974685839884, 0.04509950276719628, 0.040859156029697974, 0.042186039604932446, 0.04259505605278096,
      0.042940667373690934, 0.043159283478338015, 0.043159758310294276]
    - [0.04519227612794493, 0.04501618059922225, 0.0446865312875335, 0.0441820702868843, 0.043479798954846875, 0.042541497627728,
      0.04659125482043222, 0.05278177637498822, 0.05717130818282238, 0.062917771398839, 0.06961796773870213, 0.0772976650593349,
      0.08407851553280497, 0.08976761238907022, 0.09546082962458508, 0.10237009978400768, 0.11182261359960062, 0.12061450837507048,
      0.12779054280077315, 0.13239690390791628, 0.13667163054818002, 0.1401018537130983, 0.14292296172640245, 0.14444801769673796,
      0.1465488738333565, 0.14903115632742153, 0.14654887383335805, 0.1444480176967356, 0.14292296172641006, 0.1401018537130722,
      0.13667163054824696, 0.13239690390771924, 0.12779054280145788, 0.12061450837398956, 0.11182261360270455, 0.10237009977670393,
      0.09546082963732928, 0.08976761236328594, 0.08407851558095246, 0.07729766497086478, 0.06961796793053039, 0.06291777098532846,
      0.05717130875198601, 0.05278177385471582, 0.04659126441499054, 0.042541494911005485, 0.043479886249775175, 0.044181578774937606,
      0.04468596106415402, 0.045015443338056946, 0.045191375851272524]
    - [0.04603302793967302, 0.045983283251078214, 0.045463892939293045, 0.045034988133560716, 0.04446850807133411, 0.042737867874601015,
      0.04706812403583798, 0.05390238641213841, 0.058097857960715364, 0.06364492176985874, 0.07001533874369462, 0.07703986049113307,
      0.08452844221528547, 0.0917804717161592, 0.09742899242678255, 0.10203923592685685, 0.11373981881035095, 0.12416965205445595,
      0.12937912647739255, 0.13501645280492267, 0.13872882488447066, 0.1431498325207851, 0.1449256669829482, 0.1466146582754778,
      0.1531517423639364, 0.15265326729600467, 0.15315174236395424, 0.14661465827543688, 0.14492566698308693, 0.14314983252034608,
      0.13872882488573432, 0.13501645280159563, 0.12937912648549352, 0.12416965203603587, 0.11373981884987956, 0.10203923584592399,
      0.09742899258687904, 0.09178047140559864, 0.08452844281590212, 0.07703985931053808, 0.07001534115607895, 0.0636449165039659,
      0.05809787064397342, 0.05390235175709525, 0.04706823138203521, 0.042737506125591046, 0.04446974677206588, 0.04503101448173047,
      0.045460146241189395, 0.045979992133360084, 0.046026847396854684]
  residuals:
    curvature_1_m: [null, null, null, null, null, -0.3243, 13.43, -2.076, -16.35, -27.19, -27.12, -17.64, -3.662, 1.327, 6.734,
      16.11, 17.49, 3.713, 3.454, -1.277, -0.2315, 1.677, -0.1387, -0.5811, 0.5263, -3.841e-13, -0.5263, 0.5811, 0.1387, -1.677,
      0.2315, 1.277, -3.454, -3.713, -17.49, -16.11, -6.734, -1.327, 3.662, 17.64, 27.12, 27.19, 16.35, 2.076, -13.43, 0.3243,
      null, null, null, null, null, null, -19.95, 0.7911, 3.027, 0.4604, -17.42, -29.29, -34.71, -31.43, -21.78, -5.388, -0.1209,
      1.065, 2.986, 10.52, 12.45, 14.98, -0.3636, -0.2499, 0.1761, -0.09721, 0.1086, -0.2082, 1.011, -7.357, 1.578e-13, 7.357,
      -1.011, 0.2082, -0.1086, 0.09721, -0.1761, 0.2499, 0.3636, -14.98, -12.45, -10.52, -2.986, -1.065, 0.1209, 5.388, 21.78,
      31.43, 34.71, 29.29, 17.42, -0.4604, -3.027, -0.7911, 19.95, null, 0.5867, 19.07, -9.317, -27.03, -34.13, -33.62, -28.91,
      -21.86, -4.698, 5.241, 4.623, 1.53, 0.7487, 4.693, 8.421, 11.29, -6.873, 0.5935, -0.03103, 0.2416, -0.05579, -0.1402,
      0.02964, -0.4536, 0.8264, -6.075e-14, -0.8264, 0.4536, -0.02964, 0.1402, 0.05579, -0.2416, 0.03103, -0.5935, 6.873,
      -11.29, -8.421, -4.693, -0.7487, -1.53, -4.623, -5.241, 4.698, 21.86, 28.91, 33.62, 34.13, 27.03, 9.317, -19.07, -0.5867,
      -7.687, -21.7, -28.69, -28.9, -23.65, -18.69, -13.44, 8.725, 13.89, 6.866, 2.639, 0.6675, -1.411, 2.382, 4.684, 11.64,
      -3.879, 0.8279, -1.747, 0.2356, -0.02291, 0.1467, -0.02539, 0.1545, -0.5068, -5.395e-14, 0.5068, -0.1545, 0.02539, -0.1467,
      0.02291, -0.2356, 1.747, -0.8279, 3.879, -11.64, -4.684, -2.382, 1.411, -0.6675, -2.639, -6.866, -13.89, -8.725, 13.44,
      18.69, 23.65, 28.9, 28.69, 21.7, 7.687, -22.38, -21.64, -17.29, -12.85, -10.73, 0.7056, 12.42, 19.21, 9.124, 3.499,
      0.9534, -0.4531, -2.836, 1.655, 0.7119, 11.37, -1.781, 0.26, 3.692, -0.4437, 0.2091, -0.3207, 0.1305, -0.09169, 0.194,
      2.632e-14, -0.194, 0.09169, -0.1305, 0.3207, -0.2091, 0.4437, -3.692, -0.26, 1.781, -11.37, -0.7119, -1.655, 2.836,
      0.4531, -0.9534, -3.499, -9.124, -19.21, -12.42, -0.7056, 10.73, 12.85, 17.29, 21.64, 22.38, -9.507, -7.555, -5.531,
      -3.524, -0.7123, 10.83, 15.86, 10.52, 3.351, 1.02, 0.4581, -1.273, -3.3, -0.1335, 0.3035, 10.78, -0.9915, -0.6011, 1.331,
      -3.08, 0.4518, 0.2897, -0.211, 0.03287, -0.006297, -1.025e-13, 0.006297, -0.03287, 0.211, -0.2897, -0.4518, 3.08, -1.331,
      0.6011, 0.9915, -10.78, -0.3035, 0.1335, 3.3, 1.273, -0.4581, -1.02, -3.351, -10.52, -15.86, -10.83, 0.7123, 3.524,
      5.531, 7.555, 9.507, -3.403, -2.05, -1.574, -1.264, 5.428, 9.448, 11.96, 3.083, 0.6365, -1.124, 0.01331, 0.2115, -1.846,
      0.4668, 0.6831, 9.118, -1.374, 0.0445, 0.4031, 1.106, -2.752, 0.3241, 0.21, -0.02723, -0.06487, -2.816e-14, 0.06487,
      0.02723, -0.21, -0.3241, 2.752, -1.106, -0.4031, -0.0445, 1.374, -9.118, -0.6831, -0.4668, 1.846, -0.2115, -0.01331,
      1.124, -0.6365, -3.083, -11.96, -9.448, -5.428, 1.264, 1.574, 2.05, 3.403, -0.9971, -1.783, -2.904, 1.32, 4.776, 6.009,
      4.114, -0.5709, -0.535, 0.6704, -0.0626, -0.0337, -3.057, 1.87, -0.9372, 4.686, -0.7269, -1.659, 0.6608, -0.09073, 1.452,
      -1.761, -0.3076, 0.307, 0.03818, 4.689e-13, -0.03818, -0.307, 0.3076, 1.761, -1.452, 0.09073, -0.6608, 1.659, 0.7269,
      -4.686, 0.9372, -1.87, 3.057, 0.0337, 0.0626, -0.6704, 0.535, 0.5709, -4.114, -6.009, -4.776, -1.32, 2.904, 1.783, 0.9971,
      -1.559, -3.09, -3.011, -0.3803, 2.644, 4.502, 0.6729, 0.4557, -0.2611, 0.007264, 0.00837, -0.04174, -2.253, 2.126, 0.459,
      -0.5073, 10.53, -0.5971, 3.169, -1.483, 0.004193, 0.7471, 0.7716, -0.6675, 0.04724, 7.879e-13, -0.04724, 0.6675, -0.7716,
      -0.7471, -0.004193, 1.483, -3.169, 0.5971, -10.53, 0.5073, -0.459, -2.126, 2.253, 0.04174, -0.00837, -0.007264, 0.2611,
      -0.4557, -0.6729, -4.502, -2.644, 0.3803, 3.011, 3.09, 1.559, -2.642, 0.0804, 1.347, -1.091, 0.4424, 3.787, -0.1501,
      -0.4597, 0.3605, -0.1407, 0.1147, -0.07302, -2.48, 1.075, -0.008124, -0.7771, 2.888, -1.085, -3.497, 0.9801, 0.08983,
      -2.45, -0.3465, 0.1893, 0.1966, -2.712e-13, -0.1966, -0.1893, 0.3465, 2.45, -0.08983, -0.9801, 3.497, 1.085, -2.888,
      0.7771, 0.008124, -1.075, 2.48, 0.07302, -0.1147, 0.1407, -0.3605, 0.4597, 0.1501, -3.787, -0.4424, 1.091, -1.347, -0.08039,
      2.642, -0.5055, -1.795, -0.4055, 0.7745, 0.5715, 2.151, -0.248, 0.1404, -0.1257, -0.02069, 0.09047, 0.001826, -3.904,
      1.77, 0.08191, -0.01451, -0.3241, 1.966, 6.563, -4.163, 0.1991, 1.575, 0.6332, 0.01731, -0.2956, -3.233e-13, 0.2956,
      -0.01731, -0.6332, -1.575, -0.1991, 4.163, -6.563, -1.966, 0.3241, 0.01451, -0.08191, -1.77, 3.904, -0.001826, -0.09047,
      0.02069, 0.1257, -0.1404, 0.248, -2.151, -0.5715, -0.7745, 0.4055, 1.795, 0.5055, -0.8704, -1.059, 0.1026, -0.7924,
      1.064, 1.16, 0.03506, -0.1388, 0.2346, -0.0628, -0.08126, 0.06392, -2.962, 2.346, 0.122, 0.2924, -0.3375, -0.8047, -0.4315,
      3.442, -2.044, -0.9603, -1.259, 0.1626, 0.2353, -9.444e-13, -0.2353, -0.1626, 1.259, 0.9603, 2.044, -3.442, 0.4315,
      0.8047, 0.3375, -0.2924, -0.122, -2.346, 2.962, -0.06392, 0.08126, 0.0628, -0.2346, 0.1388, -0.03505, -1.16, -1.064,
      0.7925, -0.1025, 1.059, 0.8705, -0.9844, -0.3534, 0.02459, 0.8566, 0.8143, 0.166, -0.1634, -0.03552, -0.1158, -0.03472,
      0.2427, -0.14, -3.099, 1.41, -0.3494, -0.5052, 0.6987, 0.3429, -0.1274, -0.2056, 0.9061, 1.67, 2.055, -0.4599, -0.1461,
      -8.955e-13, 0.1461, 0.4599, -2.055, -1.67, -0.9061, 0.2056, 0.1274, -0.3429, -0.6987, 0.5052, 0.3494, -1.41, 3.099,
      0.14, -0.2427, 0.03472, 0.1158, 0.03552, 0.1634, -0.166, -0.8143, -0.8566, -0.02463, 0.3534, 0.9844, -1.205, -0.2616,
      0.2104, 0.6374, 0.5013, -0.124, -0.1584, 0.3157, -0.1093, 0.198, -0.1636, -0.03268, -3.084, 1.208, 0.6745, 0.1006, -0.3696,
      -0.2533, 0.1863, -0.1707, -0.5615, -0.8187, -0.5906, 0.2875, 0.2149, 7.53e-13, -0.2149, -0.2875, 0.5906, 0.8187, 0.5615,
      0.1707, -0.1863, 0.2533, 0.3696, -0.1006, -0.6745, -1.208, 3.084, 0.03267, 0.1636, -0.198, 0.1093, -0.3157, 0.1584,
      0.124, -0.5012, -0.6373, -0.2103, 0.2617, 1.205, -0.8168, -0.1518, 0.2232, 0.2732, 0.541, -0.02059, 0.04092, -0.03276,
      -0.1754, 0.04578, -0.1083, 0.5777, -1.287, 0.2283, 0.5048, -0.7096, 0.5438, -0.01723, 0.04163, 0.02491, 0.2926, 0.3461,
      0.1977, -0.09435, -0.1523, 1.577e-12, 0.1523, 0.09435, -0.1977, -0.3461, -0.2926, -0.02491, -0.04163, 0.01723, -0.5438,
      0.7096, -0.5048, -0.2283, 1.287, -0.5777, 0.1083, -0.04578, 0.1754, 0.03276, -0.04092, 0.02061, -0.5411, -0.2733, -0.2233,
      0.1517, 0.8167, -0.6877, -0.1347, 0.3293, 0.2553, 0.2416, 0.09115, -0.2356, 0.2266, -0.1582, 0.2795, -0.4235, 0.5424,
      -1.019, 0.7686, 0.06222, -0.09525, 0.08156, -0.1689, 0.03031, -0.01269, -0.09448, -0.06107, -0.06453, 0.03289, 0.03212,
      8.905e-13, -0.03212, -0.03289, 0.06453, 0.06107, 0.09448, 0.01269, -0.03031, 0.1689, -0.08155, 0.09525, -0.06222, -0.7686,
      1.019, -0.5424, 0.4235, -0.2795, 0.1582, -0.2266, 0.2356, -0.09118, -0.2415, -0.2552, -0.3292, 0.1348, 0.6878, -0.5459,
      -0.1059, 0.1731, -0.1649, 0.7219, -0.02799, -0.08916, 0.06699, -0.0669, 0.116, -0.2144, 0.387, -0.4817, -0.08398, 0.58,
      -0.4067, 0.2362, -0.1223, 0.06878, -0.01914, 0.0176, -0.002798, 0.01152, 0.0007844, -0.01099, 4.249e-11, 0.01099, -0.0007844,
      -0.01152, 0.002798, -0.0176, 0.01914, -0.06878, 0.1223, -0.2362, 0.4067, -0.58, 0.08399, 0.4817, -0.387, 0.2144, -0.1159,
      0.0667, -0.06661, 0.08873, 0.02663, -0.7081, 0.1813, -0.1647, 0.06833, 0.5463]
    speed_m_s: [3.04e-06, 9.479e-07, -2.358e-06, 2.353e-06, -3.158e-07, 1.272e-05, 1.112e-06, -6.983e-06, 3.099e-05, -8.536e-05,
      0.0001513, -0.00014, 8.858e-05, -3.47e-05, 5.3e-05, -9.13e-05, 0.0009964, -0.0006982, 0.0001061, -4.182e-05, -7.556e-06,
      9.528e-05, -0.0002436, 0.000194, -7.777e-05, 2.053e-05, -7.777e-05, 0.000194, -0.0002436, 9.528e-05, -7.556e-06, -4.182e-05,
      0.0001061, -0.0006982, 0.0009964, -9.13e-05, 5.3e-05, -3.47e-05, 8.858e-05, -0.00014, 0.0001513, -8.536e-05, 3.099e-05,
      -6.983e-06, 1.112e-06, 1.272e-05, -3.158e-07, 2.353e-06, -2.358e-06, 9.479e-07, 3.04e-06, -1.889e-05, 4.588e-06, 2.408e-05,
      -1.562e-06, -1.237e-05, 1.361e-05, -2.138e-05, -9.469e-05, 0.0001227, 6.274e-05, -0.001043, 8.171e-05, -8.277e-05, 0.0001136,
      -0.000161, 2.452e-05, 0.002523, -0.0007562, -2.783e-05, 8.354e-05, -4.556e-05, -9.786e-06, 7.287e-05, -0.0008293, 0.0006133,
      -1.328e-05, 0.0006133, -0.0008293, 7.287e-05, -9.786e-06, -4.556e-05, 8.354e-05, -2.783e-05, -0.0007562, 0.002523, 2.452e-05,
      -0.000161, 0.0001136, -8.277e-05, 8.171e-05, -0.001043, 6.274e-05, 0.0001227, -9.469e-05, -2.138e-05, 1.361e-05, -1.237e-05,
      -1.562e-06, 2.408e-05, 4.588e-06, -1.889e-05, 4.423e-05, -8.011e-06, -2.707e-06, -4.174e-05, -2.253e-06, -2.794e-05,
      -3.728e-05, 0.0007372, -9.745e-05, -0.0001288, 8.188e-05, 2.1e-05, -3.859e-05, -5.769e-05, -8.144e-06, 0.001076, -0.002562,
      0.0001295, -0.0001163, 0.0001037, -7.214e-05, 6.64e-05, -7.333e-05, 6.481e-05, -0.0001802, -5.72e-05, -0.0001802, 6.481e-05,
      -7.333e-05, 6.64e-05, -7.214e-05, 0.0001037, -0.0001163, 0.0001295, -0.002562, 0.001076, -8.144e-06, -5.769e-05, -3.859e-05,
      2.1e-05, 8.188e-05, -0.0001288, -9.745e-05, 0.0007372, -3.728e-05, -2.794e-05, -2.253e-06, -4.174e-05, -2.707e-06, -8.011e-06,
      4.423e-05, -4.191e-05, -2.758e-05, -3.284e-05, 5.045e-05, 7.491e-05, -3.58e-05, 0.0003489, -7.976e-05, -0.0001285, 0.0003197,
      -3.923e-05, 1.971e-05, 2.567e-05, 0.0001606, -0.0001586, 0.00179, -0.001397, 0.0005827, -0.001144, 0.0001235, -3.048e-05,
      -4.651e-05, 8.031e-05, -3.342e-05, 0.0001336, 6.82e-05, 0.0001336, -3.342e-05, 8.031e-05, -4.651e-05, -3.048e-05, 0.0001235,
      -0.001144, 0.0005827, -0.001397, 0.00179, -0.0001586, 0.0001606, 2.567e-05, 1.971e-05, -3.923e-05, 0.0003197, -0.0001285,
      -7.976e-05, 0.0003489, -3.58e-05, 7.491e-05, 5.045e-05, -3.284e-05, -2.758e-05, -4.191e-05, 1.517e-05, 3.836e-05, 8.095e-05,
      -1.455e-05, -0.0001235, -6.726e-06, 7.06e-06, -0.0005568, 0.0003546, 8.239e-06, -4.51e-06, 1.219e-05, -0.0002017, 3.081e-05,
      -8.416e-05, 0.001527, -0.0004036, -4.928e-05, 0.003016, -0.0003019, 0.0003993, -2.476e-05, -0.0001218, 6.502e-05, -9.432e-05,
      -4.409e-05, -9.432e-05, 6.502e-05, -0.0001218, -2.476e-05, 0.0003993, -0.0003019, 0.003016, -4.928e-05, -0.0004036,
      0.001527, -8.416e-05, 3.081e-05, -0.0002017, 1.219e-05, -4.51e-06, 8.239e-06, 0.0003546, -0.0005568, 7.06e-06, -6.726e-06,
      -0.0001235, -1.455e-05, 8.095e-05, 3.836e-05, 1.517e-05, 2.185e-05, -3.455e-05, -6.76e-05, -9.47e-05, 0.0003725, 1.769e-05,
      -2.918e-05, 3.967e-05, 3.629e-05, -7.931e-05, -0.0001194, 0.0003353, -4.682e-05, 0.0002576, -0.0002526, 0.0006195, 3.597e-05,
      -0.001901, 0.002518, -0.002836, -1.302e-05, 0.0003077, 9.817e-05, -2.231e-05, 6.495e-05, 9.614e-05, 6.495e-05, -2.231e-05,
      9.817e-05, 0.0003077, -1.302e-05, -0.002836, 0.002518, -0.001901, 3.597e-05, 0.0006195, -0.0002526, 0.0002576, -4.682e-05,
      0.0003353, -0.0001194, -7.931e-05, 3.629e-05, 3.967e-05, -2.918e-05, 1.769e-05, 0.0003725, -9.47e-05, -6.76e-05, -3.455e-05,
      2.185e-05, -4.192e-05, 1.419e-05, 4.086e-06, 0.000261, -0.00014, 8.932e-05, -0.0006255, 0.0001632, -0.0002396, 0.000211,
      2.035e-05, -3.336e-05, -0.000309, 0.000156, -0.0002743, -9.034e-06, 0.0008433, -0.004434, 8.638e-05, 0.004447, -0.003372,
      -0.0002573, 8.958e-05, -2.781e-06, -7.441e-05, -9.967e-05, -7.441e-05, -2.781e-06, 8.958e-05, -0.0002573, -0.003372,
      0.004447, 8.638e-05, -0.004434, 0.0008433, -9.034e-06, -0.0002743, 0.000156, -0.000309, -3.336e-05, 2.035e-05, 0.000211,
      -0.0002396, 0.0001632, -0.0006255, 8.932e-05, -0.00014, 0.000261, 4.086e-06, 1.419e-05, -4.192e-05, 3.803e-05, -5.21e-05,
      1.775e-05, -9.462e-05, 9.135e-06, 7.549e-05, -0.0001165, 8.985e-05, 3.76e-05, -0.0002229, 7.878e-05, 4.5e-06, 2.412e-05,
      2.567e-05, 0.0001033, -0.0001349, 0.007564, -0.00835, -0.00529, -0.001254, 0.004658, -0.003156, -0.001279, -4.064e-05,
      9.617e-05, 9.591e-05, 9.617e-05, -4.064e-05, -0.001279, -0.003156, 0.004658, -0.001254, -0.00529, -0.00835, 0.007564,
      -0.0001349, 0.0001033, 2.567e-05, 2.412e-05, 4.5e-06, 7.878e-05, -0.0002229, 3.76e-05, 8.985e-05, -0.0001165, 7.549e-05,
      9.135e-06, -9.462e-05, 1.775e-05, -5.21e-05, 3.803e-05, -2.766e-05, 4.544e-05, 8.829e-05, -3.783e-05, 7.792e-05, -0.0001294,
      0.0001529, -0.0002539, 0.0001175, -1.452e-05, 3.593e-06, 8.013e-06, -0.0001195, 0.0001288, -0.0001611, 0.0001259, -0.001392,
      0.005199, 0.003096, 0.004709, -0.002197, 0.0008238, 0.004098, -0.01107, -0.009538, -0.009327, -0.009538, -0.01107, 0.004098,
      0.0008238, -0.002197, 0.004709, 0.003096, 0.005199, -0.001392, 0.0001259, -0.0001611, 0.0001288, -0.0001195, 8.013e-06,
      3.593e-06, -1.452e-05, 0.0001175, -0.0002539, 0.0001529, -0.0001294, 7.792e-05, -3.783e-05, 8.829e-05, 4.544e-05, -2.766e-05,
      5.306e-05, -2.871e-05, -0.0001124, 5.952e-05, 9.958e-05, -0.0005121, 9.656e-05, 2.189e-05, -6.135e-05, -1.024e-05, 2.811e-05,
      -1.561e-05, 6.536e-05, -6.183e-05, 3.004e-05, 9.417e-05, -0.0009323, 0.000124, 0.0007131, -9.495e-05, 1.898e-05, 0.0001593,
      -1.175e-05, 0.002264, 0.004613, 0.00572, 0.004613, 0.002264, -1.175e-05, 0.0001593, 1.898e-05, -9.495e-05, 0.0007131,
      0.000124, -0.0009323, 9.417e-05, 3.004e-05, -6.183e-05, 6.536e-05, -1.561e-05, 2.811e-05, -1.024e-05, -6.135e-05, 2.189e-05,
      9.656e-05, -0.0005121, 9.958e-05, 5.952e-05, -0.0001124, -2.871e-05, 5.306e-05, -7.089e-05, 1.028e-05, 8.505e-05, -0.0002451,
      0.0001287, -0.0003974, 0.0001782, -0.0001281, 0.0001499, -9.684e-05, 8.954e-05, -0.0001165, 1.359e-05, 6.243e-05, 1.546e-05,
      -1.382e-05, 7.069e-06, -0.001831, -0.004459, 0.0009111, -1.491e-05, -0.0004415, -0.0001083, 0.0005392, -0.0003705, 0.0001161,
      -0.0003705, 0.0005392, -0.0001083, -0.0004415, -1.491e-05, 0.0009111, -0.004459, -0.001831, 7.069e-06, -1.382e-05, 1.546e-05,
      6.243e-05, 1.359e-05, -0.0001165, 8.954e-05, -9.684e-05, 0.0001499, -0.0001281, 0.0001782, -0.0003974, 0.0001287, -0.0002451,
      8.505e-05, 1.028e-05, -7.089e-05, 6.258e-05, 3.62e-06, -6.615e-05, 0.0001341, 4.585e-05, -0.0001862, 8.914e-05, -3.526e-05,
      -4.374e-05, -5.22e-05, 0.00021, -0.0001471, 0.0001503, -0.0001495, 7.528e-05, -0.0002695, 0.0001637, 7.578e-05, -0.000115,
      -0.002113, 0.0007427, 0.000475, 5.578e-05, -3.423e-05, -0.000192, 0.0005849, -0.000192, -3.423e-05, 5.578e-05, 0.000475,
      0.0007427, -0.002113, -0.000115, 7.578e-05, 0.0001637, -0.0002695, 7.528e-05, -0.0001495, 0.0001503, -0.0001471, 0.00021,
      -5.22e-05, -4.374e-05, -3.526e-05, 8.914e-05, -0.0001862, 4.585e-05, 0.0001341, -6.614e-05, 3.624e-06, 6.259e-05, -4.372e-05,
      1.732e-05, 2.325e-05, -8.105e-05, 2.229e-05, -1.891e-05, 8.748e-05, -1.878e-05, 8.986e-05, -4.955e-05, -2.083e-05, -3.892e-05,
      8.224e-05, -0.0006888, 0.0004948, 8.066e-05, -0.0005546, 2.96e-05, 0.0005148, -0.0001069, -0.0004305, -0.001155, -0.0001308,
      -0.0001108, 0.0001207, -0.0006042, 0.0001207, -0.0001108, -0.0001308, -0.001155, -0.0004305, -0.0001069, 0.0005148,
      2.96e-05, -0.0005546, 8.066e-05, 0.0004948, -0.0006888, 8.224e-05, -3.892e-05, -2.083e-05, -4.955e-05, 8.986e-05, -1.878e-05,
      8.748e-05, -1.891e-05, 2.229e-05, -8.105e-05, 2.324e-05, 1.731e-05, -4.374e-05, 2.522e-05, -3.182e-05, 4.263e-06, 3.344e-05,
      3.53e-06, -7.708e-05, 7.4e-05, -0.0001494, 8.643e-05, -0.0001385, 0.00014, -5.242e-05, 0.0003031, -0.0001437, 9.347e-05,
      -0.0007023, 0.0001609, -3.341e-05, -8.983e-05, 0.0001342, 0.000156, 8.208e-05, 9.712e-05, 0.0003007, -0.0003163, 0.0007316,
      -0.0003163, 0.0003007, 9.712e-05, 8.208e-05, 0.000156, 0.0001342, -8.983e-05, -3.341e-05, 0.0001609, -0.0007023, 9.347e-05,
      -0.0001437, 0.0003031, -5.242e-05, 0.00014, -0.0001385, 8.643e-05, -0.0001494, 7.4e-05, -7.708e-05, 3.528e-06, 3.344e-05,
      4.28e-06, -3.18e-05, 2.525e-05, -1.678e-05, 1.294e-05, -2.545e-05, 3.727e-05, -3.192e-05, -8.364e-06, 4.813e-05, -3.501e-05,
      7.78e-05, 3.345e-05, -4.378e-05, -0.0001578, 5.21e-05, 5.082e-05, -0.0001467, 0.0009157, -9.588e-05, -3.736e-05, -2.704e-05,
      3.055e-05, -0.0001252, -4.056e-05, -3.553e-05, -6.348e-05, 6.002e-06, 0.003301, 6.002e-06, -6.348e-05, -3.553e-05, -4.056e-05,
      -0.0001252, 3.055e-05, -2.704e-05, -3.736e-05, -9.588e-05, 0.0009157, -0.0001467, 5.082e-05, 5.21e-05, -0.0001578, -4.378e-05,
      3.345e-05, 7.78e-05, -3.501e-05, 4.813e-05, -8.364e-06, -3.192e-05, 3.728e-05, -2.548e-05, 1.29e-05, -1.684e-05, 9.855e-06,
      2.005e-05, -2.812e-05, 8.193e-05, -5.336e-05, -6.495e-05, 0.0001451, -0.0001171, 8.01e-05, -0.0001263, 0.0001512, -5.447e-05,
      0.0001409, -0.0001547, 0.0001572, -0.0001542, 0.0006753, -9.12e-05, 0.000362, -0.0001126, 0.0001226, -3.985e-05, 8.124e-05,
      2.866e-05, -0.0004201, 0.0009882, -0.0004201, 2.866e-05, 8.124e-05, -3.985e-05, 0.0001226, -0.0001126, 0.000362, -9.12e-05,
      0.0006753, -0.0001542, 0.0001572, -0.0001547, 0.0001409, -5.447e-05, 0.0001512, -0.0001263, 8.01e-05, -0.0001171, 0.0001451,
      -6.495e-05, -5.336e-05, 8.193e-05, -2.81e-05, 2.01e-05, 9.897e-06, -4.528e-06, 1.321e-06, -2.648e-05, 5.648e-05, -4.63e-05,
      -3.533e-05, 6.463e-05, -3.795e-05, 1.391e-05, -1.217e-05, 6.265e-06, -3.083e-05, 1.654e-05, -7.846e-06, 5.213e-05, -0.0001482,
      0.0001266, -4.345e-05, -3.515e-05, 3.978e-05, -6.597e-05, 4.139e-05, 4.121e-06, -0.0001192, 0.0008276, -0.0001834, 0.0008276,
      -0.0001192, 4.121e-06, 4.139e-05, -6.597e-05, 3.978e-05, -3.515e-05, -4.345e-05, 0.0001266, -0.0001482, 5.213e-05, -7.846e-06,
      1.654e-05, -3.083e-05, 6.265e-06, -1.217e-05, 1.391e-05, -3.795e-05, 6.462e-05, -3.529e-05, -4.639e-05, 5.664e-05, -2.663e-05,
      1.373e-06, -4.547e-06]
