# Calibration table of the turning-radius lookup: robot tethered, substrate paper, 160 Hz square. Written by `calibrate` (docs/calibration.md).
format: footpad_robot/calibration_table/1
robot: tethered
substrate: paper
frequency_hz: 160.0
waveform: square
min_speed_m_s: 0.0006
provenance:
  command: calibrate --robot tethered --substrate paper --freq 160 --seconds 6 --out config/calibration/tethered_paper_160.yaml
  vpp: [100.0, 125.0, 150.0, 175.0, 200.0, 225.0, 250.0, 275.0, 300.0, 325.0, 350.0, 375.0, 400.0, 425.0, 450.0, 475.0, 500.0]
  bias_v: [-250.0, -225.0, -200.0, -175.0, -150.0, -125.0, -100.0, -75.0, -50.0, -25.0, 0.0, 25.0, 50.0, 75.0, 100.0, 125.0,
    150.0, 175.0, 200.0, 225.0, 250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 2
  run_time_s: 9.5
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.000160677, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -225.0, speed_m_s: 0.000243801, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.000645103, curvature_1_m: -5.77934, direction: cw, source: sim}
- {vpp: 100.0, bias_v: -175.0, speed_m_s: 0.00310801, curvature_1_m: -3.832, direction: cw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.010001, curvature_1_m: 15.703, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -125.0, speed_m_s: 0.0184199, curvature_1_m: 35.3254, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0248419, curvature_1_m: 41.1349, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -75.0, speed_m_s: 0.0123312, curvature_1_m: 36.0338, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.0105744, curvature_1_m: 37.9967, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -25.0, speed_m_s: 0.00927031, curvature_1_m: 22.6048, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.00983323, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 25.0, speed_m_s: 0.00927031, curvature_1_m: -22.6048, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.0105744, curvature_1_m: -37.9967, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 75.0, speed_m_s: 0.0123312, curvature_1_m: -36.0338, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0248419, curvature_1_m: -41.1349, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 125.0, speed_m_s: 0.0184199, curvature_1_m: -35.3254, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.010001, curvature_1_m: -15.703, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 175.0, speed_m_s: 0.00310801, curvature_1_m: 3.832, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.000645103, curvature_1_m: 5.77934, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 225.0, speed_m_s: 0.000243801, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.000160677, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.000342593, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -225.0, speed_m_s: 0.000856172, curvature_1_m: -7.05503, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00311336, curvature_1_m: -3.2011, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -175.0, speed_m_s: 0.00939185, curvature_1_m: 18.0555, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0176446, curvature_1_m: 40.1372, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -125.0, speed_m_s: 0.0257442, curvature_1_m: 47.4471, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.020262, curvature_1_m: 37.3745, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -75.0, speed_m_s: 0.0150418, curvature_1_m: 34.4796, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0129307, curvature_1_m: 32.1573, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -25.0, speed_m_s: 0.0150772, curvature_1_m: 4.55632, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.0224135, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 25.0, speed_m_s: 0.0150772, curvature_1_m: -4.55632, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0129307, curvature_1_m: -32.1573, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 75.0, speed_m_s: 0.0150418, curvature_1_m: -34.4796, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.020262, curvature_1_m: -37.3745, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 125.0, speed_m_s: 0.0257442, curvature_1_m: -47.4471, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0176446, curvature_1_m: -40.1372, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 175.0, speed_m_s: 0.00939185, curvature_1_m: -18.0555, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00311336, curvature_1_m: 3.2011, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 225.0, speed_m_s: 0.000856172, curvature_1_m: 7.05503, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.000342593, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.000906968, curvature_1_m: -3.27922, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -225.0, speed_m_s: 0.00278039, curvature_1_m: -2.70888, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.00804536, curvature_1_m: 19.9275, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -175.0, speed_m_s: 0.0158024, curvature_1_m: 44.3819, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0244167, curvature_1_m: 52.1278, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -125.0, speed_m_s: 0.0330378, curvature_1_m: 52.578, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0213911, curvature_1_m: 35.5043, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -75.0, speed_m_s: 0.0179493, curvature_1_m: 31.1115, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0225183, curvature_1_m: 20.3601, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -25.0, speed_m_s: 0.0255252, curvature_1_m: 2.76233, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0266226, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 25.0, speed_m_s: 0.0255252, curvature_1_m: -2.76233, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0225183, curvature_1_m: -20.3601, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 75.0, speed_m_s: 0.0179493, curvature_1_m: -31.1115, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0213911, curvature_1_m: -35.5043, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 125.0, speed_m_s: 0.0330378, curvature_1_m: -52.578, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0244167, curvature_1_m: -52.1278, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 175.0, speed_m_s: 0.0158024, curvature_1_m: -44.3819, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.00804536, curvature_1_m: -19.9275, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 225.0, speed_m_s: 0.00278039, curvature_1_m: 2.70888, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.000906968, curvature_1_m: 3.27922, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00233856, curvature_1_m: -1.90374, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -225.0, speed_m_s: 0.00644743, curvature_1_m: 21.5331, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0133098, curvature_1_m: 48.3926, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -175.0, speed_m_s: 0.0218107, curvature_1_m: 58.9637, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0308968, curvature_1_m: 58.4996, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -125.0, speed_m_s: 0.0399074, curvature_1_m: 55.1453, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0225211, curvature_1_m: 32.6317, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -75.0, speed_m_s: 0.0212753, curvature_1_m: 28.6846, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0253549, curvature_1_m: 19.859, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -25.0, speed_m_s: 0.0250732, curvature_1_m: 6.67397, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0262031, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 25.0, speed_m_s: 0.0250732, curvature_1_m: -6.67397, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0253549, curvature_1_m: -19.859, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 75.0, speed_m_s: 0.0212753, curvature_1_m: -28.6846, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0225211, curvature_1_m: -32.6317, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 125.0, speed_m_s: 0.0399074, curvature_1_m: -55.1453, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0308968, curvature_1_m: -58.4996, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 175.0, speed_m_s: 0.0218107, curvature_1_m: -58.9637, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0133098, curvature_1_m: -48.3926, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 225.0, speed_m_s: 0.00644743, curvature_1_m: -21.5331, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00233856, curvature_1_m: 1.90374, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.00494198, curvature_1_m: 23.0118, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -225.0, speed_m_s: 0.0106285, curvature_1_m: 52.4549, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0187909, curvature_1_m: 66.0807, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -175.0, speed_m_s: 0.0278522, curvature_1_m: 64.7233, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0372603, curvature_1_m: 61.8579, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -125.0, speed_m_s: 0.0464729, curvature_1_m: 56.4982, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0269563, curvature_1_m: 30.8019, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -75.0, speed_m_s: 0.0250497, curvature_1_m: 26.2479, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0322448, curvature_1_m: 21.3279, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -25.0, speed_m_s: 0.030654, curvature_1_m: 6.33243, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0412677, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 25.0, speed_m_s: 0.030654, curvature_1_m: -6.33243, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0322448, curvature_1_m: -21.3279, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 75.0, speed_m_s: 0.0250497, curvature_1_m: -26.2479, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0269563, curvature_1_m: -30.8019, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 125.0, speed_m_s: 0.0464729, curvature_1_m: -56.4982, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0372603, curvature_1_m: -61.8579, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 175.0, speed_m_s: 0.0278522, curvature_1_m: -64.7233, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0187909, curvature_1_m: -66.0807, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 225.0, speed_m_s: 0.0106285, curvature_1_m: -52.4549, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.00494198, curvature_1_m: -23.0118, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.0081682, curvature_1_m: 56.9556, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -225.0, speed_m_s: 0.0156307, curvature_1_m: 74.1683, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0242678, curvature_1_m: 73.2858, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -175.0, speed_m_s: 0.0335737, curvature_1_m: 68.2836, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0434696, curvature_1_m: 63.6704, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -125.0, speed_m_s: 0.0528892, curvature_1_m: 57.113, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.031867, curvature_1_m: 29.3631, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -75.0, speed_m_s: 0.0291599, curvature_1_m: 23.2214, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0363577, curvature_1_m: 18.8422, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -25.0, speed_m_s: 0.038595, curvature_1_m: 6.47302, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0346416, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 25.0, speed_m_s: 0.038595, curvature_1_m: -6.47302, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0363577, curvature_1_m: -18.8422, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 75.0, speed_m_s: 0.0291599, curvature_1_m: -23.2214, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.031867, curvature_1_m: -29.3631, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 125.0, speed_m_s: 0.0528892, curvature_1_m: -57.113, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0434696, curvature_1_m: -63.6704, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 175.0, speed_m_s: 0.0335737, curvature_1_m: -68.2836, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0242678, curvature_1_m: -73.2858, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 225.0, speed_m_s: 0.0156307, curvature_1_m: -74.1683, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.0081682, curvature_1_m: -56.9556, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0127761, curvature_1_m: 82.5091, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -225.0, speed_m_s: 0.0208434, curvature_1_m: 81.8608, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0295857, curvature_1_m: 76.4564, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -175.0, speed_m_s: 0.0391058, curvature_1_m: 70.3451, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0494981, curvature_1_m: 64.5847, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -125.0, speed_m_s: 0.0592343, curvature_1_m: 57.2233, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0373288, curvature_1_m: 28.0224, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -75.0, speed_m_s: 0.0336633, curvature_1_m: 20.3125, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0362785, curvature_1_m: 11.703, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -25.0, speed_m_s: 0.0406679, curvature_1_m: 5.19767, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0425501, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 25.0, speed_m_s: 0.0406679, curvature_1_m: -5.19767, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0362785, curvature_1_m: -11.703, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 75.0, speed_m_s: 0.0336633, curvature_1_m: -20.3125, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0373288, curvature_1_m: -28.0224, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 125.0, speed_m_s: 0.0592343, curvature_1_m: -57.2233, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0494981, curvature_1_m: -64.5847, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 175.0, speed_m_s: 0.0391058, curvature_1_m: -70.3451, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0295857, curvature_1_m: -76.4564, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 225.0, speed_m_s: 0.0208434, curvature_1_m: -81.8608, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0127761, curvature_1_m: -82.5091, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0178224, curvature_1_m: 90.2322, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -225.0, speed_m_s: 0.0258544, curvature_1_m: 85.4178, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0346401, curvature_1_m: 78.3721, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -175.0, speed_m_s: 0.0444387, curvature_1_m: 71.4968, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0553235, curvature_1_m: 64.9303, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -125.0, speed_m_s: 0.0655272, curvature_1_m: 56.9786, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0437638, curvature_1_m: 27.1655, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -75.0, speed_m_s: 0.0385943, curvature_1_m: 17.6213, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0427417, curvature_1_m: 9.57737, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -25.0, speed_m_s: 0.0427243, curvature_1_m: 2.3809, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0439495, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 25.0, speed_m_s: 0.0427243, curvature_1_m: -2.3809, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0427417, curvature_1_m: -9.57737, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 75.0, speed_m_s: 0.0385943, curvature_1_m: -17.6213, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0437638, curvature_1_m: -27.1655, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 125.0, speed_m_s: 0.0655272, curvature_1_m: -56.9786, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0553235, curvature_1_m: -64.9303, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 175.0, speed_m_s: 0.0444387, curvature_1_m: -71.4968, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0346401, curvature_1_m: -78.3721, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 225.0, speed_m_s: 0.0258544, curvature_1_m: -85.4178, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0178224, curvature_1_m: -90.2322, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0227292, curvature_1_m: 93.3236, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -225.0, speed_m_s: 0.0305561, curvature_1_m: 87.4602, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0394796, curvature_1_m: 79.4845, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -175.0, speed_m_s: 0.0495743, curvature_1_m: 72.0596, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0609359, curvature_1_m: 64.8837, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -125.0, speed_m_s: 0.0717655, curvature_1_m: 56.4608, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0668057, curvature_1_m: 35.6273, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -75.0, speed_m_s: 0.0439409, curvature_1_m: 15.1757, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0515542, curvature_1_m: 10.4951, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -25.0, speed_m_s: 0.0495865, curvature_1_m: 1.16335, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.050514, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 25.0, speed_m_s: 0.0495865, curvature_1_m: -1.16335, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0515542, curvature_1_m: -10.4951, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 75.0, speed_m_s: 0.0439409, curvature_1_m: -15.1757, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0668057, curvature_1_m: -35.6273, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 125.0, speed_m_s: 0.0717655, curvature_1_m: -56.4608, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0609359, curvature_1_m: -64.8837, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 175.0, speed_m_s: 0.0495743, curvature_1_m: -72.0596, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0394796, curvature_1_m: -79.4845, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 225.0, speed_m_s: 0.0305561, curvature_1_m: -87.4602, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0227292, curvature_1_m: -93.3236, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0273672, curvature_1_m: 94.8231, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -225.0, speed_m_s: 0.0350999, curvature_1_m: 88.1037, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0441089, curvature_1_m: 80.0808, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -175.0, speed_m_s: 0.0545097, curvature_1_m: 72.2081, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0663314, curvature_1_m: 64.545, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -125.0, speed_m_s: 0.077923, curvature_1_m: 55.7315, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0696039, curvature_1_m: 33.3136, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -75.0, speed_m_s: 0.0717511, curvature_1_m: 23.0901, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0587565, curvature_1_m: 8.68733, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -25.0, speed_m_s: 0.0764048, curvature_1_m: 4.68836, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0775973, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 25.0, speed_m_s: 0.0764048, curvature_1_m: -4.68836, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0587565, curvature_1_m: -8.68733, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 75.0, speed_m_s: 0.0717511, curvature_1_m: -23.0901, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0696039, curvature_1_m: -33.3136, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 125.0, speed_m_s: 0.077923, curvature_1_m: -55.7315, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0663314, curvature_1_m: -64.545, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 175.0, speed_m_s: 0.0545097, curvature_1_m: -72.2081, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0441089, curvature_1_m: -80.0808, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 225.0, speed_m_s: 0.0350999, curvature_1_m: -88.1037, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0273672, curvature_1_m: -94.8231, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0317149, curvature_1_m: 95.6681, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -225.0, speed_m_s: 0.0393843, curvature_1_m: 88.5682, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0485292, curvature_1_m: 80.3137, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -175.0, speed_m_s: 0.0592414, curvature_1_m: 72.0492, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0715097, curvature_1_m: 63.9739, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -125.0, speed_m_s: 0.0839619, curvature_1_m: 54.8303, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0772234, curvature_1_m: 34.208, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -75.0, speed_m_s: 0.0772725, curvature_1_m: 22.1646, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0824131, curvature_1_m: 12.9644, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -25.0, speed_m_s: 0.0844488, curvature_1_m: 4.43926, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0783407, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 25.0, speed_m_s: 0.0844488, curvature_1_m: -4.43926, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0824131, curvature_1_m: -12.9644, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 75.0, speed_m_s: 0.0772725, curvature_1_m: -22.1646, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0772234, curvature_1_m: -34.208, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 125.0, speed_m_s: 0.0839619, curvature_1_m: -54.8303, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0715097, curvature_1_m: -63.9739, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 175.0, speed_m_s: 0.0592414, curvature_1_m: -72.0492, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0485292, curvature_1_m: -80.3137, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 225.0, speed_m_s: 0.0393843, curvature_1_m: -88.5682, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0317149, curvature_1_m: -95.6681, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0357767, curvature_1_m: 96.2681, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -225.0, speed_m_s: 0.0434467, curvature_1_m: 88.7738, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0527436, curvature_1_m: 80.2778, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -175.0, speed_m_s: 0.0637666, curvature_1_m: 71.6504, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0764709, curvature_1_m: 63.208, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -125.0, speed_m_s: 0.0898462, curvature_1_m: 53.7768, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0857068, curvature_1_m: 35.3398, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -75.0, speed_m_s: 0.0833235, curvature_1_m: 21.0328, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.0856753, curvature_1_m: 10.2261, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -25.0, speed_m_s: 0.0928965, curvature_1_m: 4.17925, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.0942171, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 25.0, speed_m_s: 0.0928965, curvature_1_m: -4.17925, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.0856753, curvature_1_m: -10.2261, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 75.0, speed_m_s: 0.0833235, curvature_1_m: -21.0328, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0857068, curvature_1_m: -35.3398, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 125.0, speed_m_s: 0.0898462, curvature_1_m: -53.7768, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0764709, curvature_1_m: -63.208, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 175.0, speed_m_s: 0.0637666, curvature_1_m: -71.6504, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0527436, curvature_1_m: -80.2778, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 225.0, speed_m_s: 0.0434467, curvature_1_m: -88.7738, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0357767, curvature_1_m: -96.2681, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0396402, curvature_1_m: 96.2318, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -225.0, speed_m_s: 0.0472987, curvature_1_m: 88.7768, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0567537, curvature_1_m: 80.0339, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -175.0, speed_m_s: 0.0680854, curvature_1_m: 71.0561, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0812187, curvature_1_m: 62.2708, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -125.0, speed_m_s: 0.0955201, curvature_1_m: 52.5955, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.10765, curvature_1_m: 41.8024, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -75.0, speed_m_s: 0.0919856, curvature_1_m: 20.6411, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.0969294, curvature_1_m: 10.8069, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -25.0, speed_m_s: 0.0999146, curvature_1_m: 3.93698, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.0956866, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 25.0, speed_m_s: 0.0999146, curvature_1_m: -3.93698, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.0969294, curvature_1_m: -10.8069, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 75.0, speed_m_s: 0.0919856, curvature_1_m: -20.6411, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.10765, curvature_1_m: -41.8024, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 125.0, speed_m_s: 0.0955201, curvature_1_m: -52.5955, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0812187, curvature_1_m: -62.2708, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 175.0, speed_m_s: 0.0680854, curvature_1_m: -71.0561, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0567537, curvature_1_m: -80.0339, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 225.0, speed_m_s: 0.0472987, curvature_1_m: -88.7768, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0396402, curvature_1_m: -96.2318, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.043279, curvature_1_m: 96.1554, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -225.0, speed_m_s: 0.0509436, curvature_1_m: 88.6245, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0605604, curvature_1_m: 79.6225, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -175.0, speed_m_s: 0.0721983, curvature_1_m: 70.2968, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0857586, curvature_1_m: 61.1767, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -125.0, speed_m_s: 0.100948, curvature_1_m: 51.2911, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.114891, curvature_1_m: 40.3959, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -75.0, speed_m_s: 0.102977, curvature_1_m: 21.0719, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.107179, curvature_1_m: 10.6333, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -25.0, speed_m_s: 0.107848, curvature_1_m: 3.60177, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.108795, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 25.0, speed_m_s: 0.107848, curvature_1_m: -3.60177, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.107179, curvature_1_m: -10.6333, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 75.0, speed_m_s: 0.102977, curvature_1_m: -21.0719, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.114891, curvature_1_m: -40.3959, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 125.0, speed_m_s: 0.100948, curvature_1_m: -51.2911, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0857586, curvature_1_m: -61.1767, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 175.0, speed_m_s: 0.0721983, curvature_1_m: -70.2968, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0605604, curvature_1_m: -79.6225, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 225.0, speed_m_s: 0.0509436, curvature_1_m: -88.6245, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.043279, curvature_1_m: -96.1554, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0467023, curvature_1_m: 96.0248, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -225.0, speed_m_s: 0.0543835, curvature_1_m: 88.3475, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0641636, curvature_1_m: 79.0711, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -175.0, speed_m_s: 0.076107, curvature_1_m: 69.3937, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0900968, curvature_1_m: 59.938, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -125.0, speed_m_s: 0.106092, curvature_1_m: 49.8703, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.121867, curvature_1_m: 38.9029, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -75.0, speed_m_s: 0.136366, curvature_1_m: 27.5082, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.116791, curvature_1_m: 10.0089, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -25.0, speed_m_s: 0.119155, curvature_1_m: 3.62146, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.120201, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 25.0, speed_m_s: 0.119155, curvature_1_m: -3.62146, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.116791, curvature_1_m: -10.0089, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 75.0, speed_m_s: 0.136366, curvature_1_m: -27.5082, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.121867, curvature_1_m: -38.9029, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 125.0, speed_m_s: 0.106092, curvature_1_m: -49.8703, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0900968, curvature_1_m: -59.938, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 175.0, speed_m_s: 0.076107, curvature_1_m: -69.3937, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0641636, curvature_1_m: -79.0711, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 225.0, speed_m_s: 0.0543835, curvature_1_m: -88.3475, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0467023, curvature_1_m: -96.0248, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0499164, curvature_1_m: 95.83, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -225.0, speed_m_s: 0.0576184, curvature_1_m: 87.9659, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0675626, curvature_1_m: 78.3988, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -175.0, speed_m_s: 0.0798116, curvature_1_m: 68.3631, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0942384, curvature_1_m: 58.5645, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -125.0, speed_m_s: 0.110938, curvature_1_m: 48.3346, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.128456, curvature_1_m: 37.3335, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -75.0, speed_m_s: 0.145241, curvature_1_m: 26.0632, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.162616, curvature_1_m: 15.2706, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -25.0, speed_m_s: 0.134416, curvature_1_m: 4.04287, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.135665, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 25.0, speed_m_s: 0.134416, curvature_1_m: -4.04287, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.162616, curvature_1_m: -15.2706, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 75.0, speed_m_s: 0.145241, curvature_1_m: -26.0632, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.128456, curvature_1_m: -37.3335, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 125.0, speed_m_s: 0.110938, curvature_1_m: -48.3346, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0942384, curvature_1_m: -58.5645, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 175.0, speed_m_s: 0.0798116, curvature_1_m: -68.3631, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0675626, curvature_1_m: -78.3988, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 225.0, speed_m_s: 0.0576184, curvature_1_m: -87.9659, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0499164, curvature_1_m: -95.83, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.052924, curvature_1_m: 95.5752, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -225.0, speed_m_s: 0.0606485, curvature_1_m: 87.4942, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0707564, curvature_1_m: 77.6197, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -175.0, speed_m_s: 0.0833124, curvature_1_m: 67.2177, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0981836, curvature_1_m: 57.0683, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -125.0, speed_m_s: 0.115495, curvature_1_m: 46.681, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.134572, curvature_1_m: 35.6709, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -75.0, speed_m_s: 0.153685, curvature_1_m: 24.537, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.1729, curvature_1_m: 14.2104, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -25.0, speed_m_s: 0.186015, curvature_1_m: 6.38272, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.188781, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 25.0, speed_m_s: 0.186015, curvature_1_m: -6.38272, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.1729, curvature_1_m: -14.2104, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 75.0, speed_m_s: 0.153685, curvature_1_m: -24.537, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.134572, curvature_1_m: -35.6709, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 125.0, speed_m_s: 0.115495, curvature_1_m: -46.681, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0981836, curvature_1_m: -57.0683, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 175.0, speed_m_s: 0.0833124, curvature_1_m: -67.2177, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0707564, curvature_1_m: -77.6197, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 225.0, speed_m_s: 0.0606485, curvature_1_m: -87.4942, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.052924, curvature_1_m: -95.5752, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 12.1371, speed_m_s: 0.00601489}
  curvature_1_m:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [27.837993391206982, 27.837993391206982, 27.837993391206982, 27.837993391206982, 17.06506202693476, -17.065062026935614,
      -27.837993391208293, -27.837993391208293, -27.837993391208293, -27.837993391208293]
    - [52.79361978549923, 52.79361978549923, 52.79361978549923, 42.745341379749576, 14.469614815185583, -14.469614815187349,
      -42.74534137975172, -52.793619785501484, -52.793619785501484, -52.793619785501484]
    - [81.18211497339121, 81.18211497339121, 75.96307130134784, 43.362008887137236, 6.967674950629487, -6.967674950629075,
      -43.362008887137186, -75.96307130134778, -81.18211497339146, -81.18211497339146]
    - [99.06546027348142, 92.6679214952457, 78.703720944356, 40.07942708706801, 3.8340659681760485, -3.834065968175949, -40.07942708706776,
      -78.70372094435568, -92.66792149524557, -99.06546027348153]
    - [99.06618691681359, 89.93186087752802, 72.60677117603986, 40.16659800722273, 7.430814741776388, -7.430814741776658,
      -40.16659800722291, -72.60677117604016, -89.93186087752838, -99.06618691681396]
    - [96.4505086353368, 86.55239464174441, 67.7981490173931, 39.20863219638176, 10.410136156915996, -10.410136156915833,
      -39.20863219638161, -67.79814901739304, -86.55239464174426, -96.45050863533655]
  speed_m_s:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [-0.002833664996795368, -0.003546560038923601, 0.005836737183932517, 0.014599421578296273, 0.011301015309832463, 0.011301015309832546,
      0.014599421578295725, 0.005836737183932197, -0.0035465600389236393, -0.002833664996795396]
    - [-0.0024495531779377133, 0.0034401043056927066, 0.018580125431394003, 0.022681345796077446, 0.017943817830653026, 0.01794381783065323,
      0.02268134579607737, 0.01858012543139371, 0.0034401043056927483, -0.0024495531779376713]
    - [0.010285716459913805, 0.019826896630886666, 0.04115789116415275, 0.045256176733713405, 0.03351293101494392, 0.03351293101494392,
      0.0452561767337133, 0.041157891164152687, 0.019826896630886687, 0.01028571645991401]
    - [0.03178399265562851, 0.040630754026164055, 0.06631082065941331, 0.08348058777357284, 0.07678382743130296, 0.07678382743130271,
      0.08348058777357308, 0.0663108206594132, 0.04063075402616413, 0.031783992655628854]
    - [0.04593250662369103, 0.05358871188463024, 0.0799648377759335, 0.11418174460447007, 0.12513408761540867, 0.12513408761540862,
      0.11418174460447021, 0.07996483777593347, 0.0535887118846302, 0.04593250662369108]
    - [0.05212350053446214, 0.05808058175336446, 0.08260197534478268, 0.13424832152121643, 0.1783381491280986, 0.1783381491280985,
      0.13424832152121624, 0.08260197534478265, 0.05808058175336453, 0.05212350053446231]
  residuals:
    curvature_1_m: [null, null, -33.62, -31.67, -12.02, 8.245, 15.69, 13.7, 20.78, 13.04, 4.334e-13, -13.04, -20.78, -13.7,
      -15.69, -8.245, 12.02, 31.67, 33.62, null, null, null, -47.75, -43.53, -21.41, 2.253, 12.2, 6.173, 8.932, 13.82, -5.1,
      5.936e-13, 5.1, -13.82, -8.932, -6.173, -12.2, -2.253, 21.41, 43.53, 47.75, null, -55.0, -54.16, -30.62, -4.301, 6.547,
      11.52, 0.5476, 3.774, 1.697, -6.668, 5.926e-13, 6.668, -1.697, -3.774, -0.5476, -11.52, -6.547, 4.301, 30.62, 54.16,
      55.0, -62.82, -38.82, -10.39, 3.132, 7.28, 10.18, -4.503, 0.6463, 1.456, -2.311, 4.839e-13, 2.311, -1.456, -0.6463,
      4.503, -10.18, -7.28, -3.132, 10.39, 38.82, 62.82, -45.62, -15.18, 0.7649, 3.471, 6.651, 9.092, -7.357, -1.733, 3.563,
      -2.083, 3.181e-13, 2.083, -3.563, 1.733, 7.357, -9.092, -6.651, -3.471, -0.7649, 15.18, 45.62, -18.17, 0.6063, 2.859,
      2.996, 5.722, 8.285, -9.086, -4.277, 1.882, -1.343, 1.464e-13, 1.343, -1.882, 4.277, 9.086, -8.285, -5.722, -2.996,
      -2.859, -0.6063, 18.17, 1.855, 3.493, 2.068, 2.077, 4.748, 7.567, -10.39, -6.594, -4.485, -2.081, 1.744e-14, 2.081,
      4.485, 6.594, 10.39, -7.567, -4.748, -2.077, -2.068, -3.493, -1.855, 4.89, 3.214, 0.9956, 1.107, 3.848, 6.876, -11.06,
      -8.729, -5.959, -4.461, -5.683e-14, 4.461, 5.959, 8.729, 11.06, -6.876, -3.848, -1.107, -0.9956, -3.214, -4.89, 4.087,
      2.299, -0.01734, 0.2937, 3.099, 6.218, -2.334, -10.69, -4.53, -5.35, -8.67e-14, 5.35, 4.53, 10.69, 2.334, -6.218, -3.099,
      -0.2937, 0.01734, -2.299, -4.087, 2.44, 0.7734, -0.7945, -0.2977, 2.507, 5.582, -4.342, -2.38, -5.98, -1.61, -8.298e-14,
      1.61, 5.98, 2.38, 4.342, -5.582, -2.507, 0.2977, 0.7945, -0.7734, -2.44, 0.8427, -0.2339, -1.294, -0.6707, 2.036, 4.935,
      -3.153, -3.042, -1.516, -1.765, -5.643e-14, 1.765, 1.516, 3.042, 3.153, -4.935, -2.036, 0.6707, 1.294, 0.2339, -0.8427,
      -0.341, -0.8927, -1.53, -0.8673, 1.628, 4.223, -1.788, -4.07, -4.253, -2.057, -1.756e-14, 2.057, 4.253, 4.07, 1.788,
      -4.223, -1.628, 0.8673, 1.53, 0.8927, 0.341, -1.536, -1.21, -1.516, -0.9113, 1.256, 3.44, 4.833, -4.522, -3.859, -2.458,
      2.064e-14, 2.458, 3.859, 4.522, -4.833, -3.44, -1.256, 0.9113, 1.516, 1.21, 1.536, -2.161, -1.16, -1.228, -0.7758, 0.9485,
      2.62, 3.546, -4.282, -4.386, -3.069, 4.677e-14, 3.069, 4.386, 4.282, -3.546, -2.62, -0.9485, 0.7758, 1.228, 1.16, 2.161,
      -2.245, -0.7301, -0.651, -0.4379, 0.7369, 1.806, 2.175, 1.866, -5.507, -3.432, 4.713e-14, 3.432, 5.507, -1.866, -2.175,
      -1.806, -0.7369, 0.4379, 0.651, 0.7301, 2.245, -1.814, 0.08132, 0.2225, 0.1207, 0.6516, 1.035, 0.7738, 0.07233, -0.8634,
      -3.49, 8.271e-15, 3.49, 0.8634, -0.07233, -0.7738, -1.035, -0.6516, -0.1207, -0.2225, -0.08132, 1.814, -0.8753, 1.271,
      1.394, 0.9145, 0.7247, 0.3409, -0.6338, -1.828, -2.64, -1.716, -8.227e-14, 1.716, 2.64, 1.828, 0.6338, -0.3409, -0.7247,
      -0.9145, -1.394, -1.271, 0.8753]
    speed_m_s: [0.002994, 0.00211, -0.0008114, -0.002408, 0.0009791, 0.006873, 0.01204, -0.0004996, -0.001652, -0.00237, -0.001605,
      -0.00237, -0.001652, -0.0004996, 0.01204, 0.006873, 0.0009791, -0.002408, -0.0008114, 0.00211, 0.002994, 0.002366, -0.0008697,
      -0.003597, -0.002088, 0.002692, 0.008729, 0.002549, -0.002255, -0.003453, -0.0005372, 0.007062, -0.0005372, -0.003453,
      -0.002255, 0.002549, 0.008729, 0.002692, -0.002088, -0.003597, -0.0008697, 0.002366, 0.001079, -0.002887, -0.003941,
      -0.00161, 0.00344, 0.01027, -0.001645, -0.004252, 0.001581, 0.005584, 0.007021, 0.005584, 0.001581, -0.004252, -0.001645,
      0.01027, 0.00344, -0.00161, -0.003941, -0.002887, 0.001079, -0.0001618, -0.003409, -0.003927, -0.001469, 0.003847, 0.01117,
      -0.006208, -0.006257, -0.0005681, 0.0003853, 0.001935, 0.0003853, -0.0005681, -0.006257, -0.006208, 0.01117, 0.003847,
      -0.001469, -0.003927, -0.003409, -0.0001618, -0.0008299, -0.003561, -0.003624, -0.001194, 0.00413, 0.01158, -0.00779,
      -0.008231, 0.0008713, 0.0007323, 0.01184, 0.0007323, 0.0008713, -0.008231, -0.00779, 0.01158, 0.00413, -0.001194, -0.003624,
      -0.003561, -0.0008299, -0.001254, -0.002933, -0.003205, -0.001105, 0.004297, 0.01173, -0.009175, -0.01028, -0.0009653,
      0.002885, -0.0005202, 0.002885, -0.0009653, -0.01028, -0.009175, 0.01173, 0.004297, -0.001105, -0.003205, -0.002933,
      -0.001254, -0.0004643, -0.002039, -0.002781, -0.001039, 0.004361, 0.01174, -0.01025, -0.01233, -0.007528, -0.001451,
      0.001005, -0.001451, -0.007528, -0.01233, -0.01025, 0.01174, 0.004361, -0.001039, -0.002781, -0.002039, -0.0004643,
      0.0006901, -0.001255, -0.00245, -0.001008, 0.0043, 0.01163, -0.01059, -0.01437, -0.008126, -0.006487, -0.004697, -0.006487,
      -0.008126, -0.01437, -0.01059, 0.01163, 0.0043, -0.001008, -0.00245, -0.001255, 0.0006901, 0.00165, -0.0006993, -0.002184,
      -0.001033, 0.004081, 0.01138, 0.00541, -0.01646, -0.007003, -0.007456, -0.006011, -0.007456, -0.007003, -0.01646, 0.00541,
      0.01138, 0.004081, -0.001033, -0.002184, -0.0006993, 0.00165, 0.002304, -0.0002269, -0.001998, -0.001141, 0.003674,
      0.01092, 0.0008594, 0.003407, -0.00817, 0.01073, 0.01236, 0.01073, -0.00817, 0.003407, 0.0008594, 0.01092, 0.003674,
      -0.001141, -0.001998, -0.0002269, 0.002304, 0.002648, 5.186e-05, -0.001909, -0.001359, 0.003054, 0.01021, 0.0007944,
      0.0004446, 0.006388, 0.009294, 0.003487, 0.009294, 0.006388, 0.0004446, 0.0007944, 0.01021, 0.003054, -0.001359, -0.001909,
      5.186e-05, 0.002648, 0.002704, 0.0001667, -0.001936, -0.001712, 0.002197, 0.009166, 0.001224, -0.002575, -0.0002333,
      0.00734, 0.008789, 0.00734, -0.0002333, -0.002575, 0.001224, 0.009166, 0.002197, -0.001712, -0.001936, 0.0001667, 0.002704,
      0.002584, 0.0001493, -0.002056, -0.00219, 0.001094, 0.007685, 0.01462, -0.003787, 5.002e-05, 0.002675, -0.001664, 0.002675,
      5.002e-05, -0.003787, 0.01462, 0.007685, 0.001094, -0.00219, -0.002056, 0.0001493, 0.002584, 0.002292, 6.691e-05, -0.002189,
      -0.002727, -0.0002438, 0.005626, 0.01254, -0.003956, -0.002447, -0.003186, -0.002703, -0.003186, -0.002447, -0.003956,
      0.01254, 0.005626, -0.0002438, -0.002727, -0.002189, 6.691e-05, 0.002292, 0.001872, -1.098e-05, -0.002252, -0.003253,
      -0.001802, 0.002845, 0.009154, 0.01648, -0.008082, -0.008657, -0.00859, -0.008657, -0.008082, 0.01648, 0.009154, 0.002845,
      -0.001802, -0.003253, -0.002252, -1.098e-05, 0.001872, 0.001363, -1.663e-05, -0.002161, -0.003699, -0.003567, -0.0007808,
      0.004042, 0.0101, 0.01928, -0.01403, -0.01449, -0.01403, 0.01928, 0.0101, 0.004042, -0.0007808, -0.003567, -0.003699,
      -0.002161, -1.663e-05, 0.001363, 0.0008005, 0.0001175, -0.001831, -0.003996, -0.005531, -0.005349, -0.00316, 0.0004758,
      0.007152, 0.01221, 0.01228, 0.01221, 0.007152, 0.0004758, -0.00316, -0.005349, -0.005531, -0.003996, -0.001831, 0.0001175,
      0.0008005]
