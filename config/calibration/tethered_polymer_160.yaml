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
  run_time_s: 9.4
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.000182504, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -225.0, speed_m_s: 0.000274612, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.000986932, curvature_1_m: -11.4945, direction: cw, source: sim}
- {vpp: 100.0, bias_v: -175.0, speed_m_s: 0.00432356, curvature_1_m: -3.44254, direction: cw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.0121451, curvature_1_m: 11.6517, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -125.0, speed_m_s: 0.0203151, curvature_1_m: 30.7658, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0138987, curvature_1_m: 26.0119, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -75.0, speed_m_s: 0.0100484, curvature_1_m: 29.2676, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.00857981, curvature_1_m: 29.4722, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -25.0, speed_m_s: 0.0102162, curvature_1_m: 8.01116, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.00985739, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 25.0, speed_m_s: 0.0102162, curvature_1_m: -8.01116, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.00857981, curvature_1_m: -29.4722, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 75.0, speed_m_s: 0.0100484, curvature_1_m: -29.2676, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0138987, curvature_1_m: -26.0119, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 125.0, speed_m_s: 0.0203151, curvature_1_m: -30.7658, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.0121451, curvature_1_m: -11.6517, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 175.0, speed_m_s: 0.00432356, curvature_1_m: 3.44254, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.000986932, curvature_1_m: 11.4945, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 225.0, speed_m_s: 0.000274612, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.000182504, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.000400045, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -225.0, speed_m_s: 0.00125894, curvature_1_m: -13.5234, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00442557, curvature_1_m: -3.60077, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -175.0, speed_m_s: 0.0115756, curvature_1_m: 13.2609, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0196399, curvature_1_m: 35.1711, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -125.0, speed_m_s: 0.0287482, curvature_1_m: 39.0157, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0158026, curvature_1_m: 27.0412, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -75.0, speed_m_s: 0.0123128, curvature_1_m: 28.2067, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.016226, curvature_1_m: 14.7263, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -25.0, speed_m_s: 0.0260867, curvature_1_m: 16.2427, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.0217132, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 25.0, speed_m_s: 0.0260867, curvature_1_m: -16.2427, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.016226, curvature_1_m: -14.7263, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 75.0, speed_m_s: 0.0123128, curvature_1_m: -28.2067, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0158026, curvature_1_m: -27.0412, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 125.0, speed_m_s: 0.0287482, curvature_1_m: -39.0157, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0196399, curvature_1_m: -35.1711, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 175.0, speed_m_s: 0.0115756, curvature_1_m: -13.2609, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00442557, curvature_1_m: 3.60077, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 225.0, speed_m_s: 0.00125894, curvature_1_m: 13.5234, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.000400045, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00132757, curvature_1_m: -13.0977, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -225.0, speed_m_s: 0.0040328, curvature_1_m: -4.62613, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.0101466, curvature_1_m: 13.908, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -175.0, speed_m_s: 0.0177483, curvature_1_m: 39.2992, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0270918, curvature_1_m: 44.6893, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -125.0, speed_m_s: 0.0263995, curvature_1_m: 34.6501, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0156271, curvature_1_m: 25.9047, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -75.0, speed_m_s: 0.0199998, curvature_1_m: 18.8641, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0215308, curvature_1_m: 4.6856, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -25.0, speed_m_s: 0.0347042, curvature_1_m: 11.0596, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0305169, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 25.0, speed_m_s: 0.0347042, curvature_1_m: -11.0596, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0215308, curvature_1_m: -4.6856, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 75.0, speed_m_s: 0.0199998, curvature_1_m: -18.8641, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0156271, curvature_1_m: -25.9047, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 125.0, speed_m_s: 0.0263995, curvature_1_m: -34.6501, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0270918, curvature_1_m: -44.6893, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 175.0, speed_m_s: 0.0177483, curvature_1_m: -39.2992, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.0101466, curvature_1_m: -13.908, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 225.0, speed_m_s: 0.0040328, curvature_1_m: 4.62613, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00132757, curvature_1_m: 13.0977, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00345718, curvature_1_m: -6.13558, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -225.0, speed_m_s: 0.00836914, curvature_1_m: 13.4891, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0151323, curvature_1_m: 43.5003, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -175.0, speed_m_s: 0.0241865, curvature_1_m: 51.1968, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0342272, curvature_1_m: 49.2519, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -125.0, speed_m_s: 0.0261631, curvature_1_m: 30.863, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0190679, curvature_1_m: 25.8377, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -75.0, speed_m_s: 0.0241822, curvature_1_m: 21.8205, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0272067, curvature_1_m: 11.9158, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -25.0, speed_m_s: 0.0263713, curvature_1_m: 4.57022, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0379574, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 25.0, speed_m_s: 0.0263713, curvature_1_m: -4.57022, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0272067, curvature_1_m: -11.9158, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 75.0, speed_m_s: 0.0241822, curvature_1_m: -21.8205, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0190679, curvature_1_m: -25.8377, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 125.0, speed_m_s: 0.0261631, curvature_1_m: -30.863, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0342272, curvature_1_m: -49.2519, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 175.0, speed_m_s: 0.0241865, curvature_1_m: -51.1968, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0151323, curvature_1_m: -43.5003, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 225.0, speed_m_s: 0.00836914, curvature_1_m: -13.4891, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00345718, curvature_1_m: 6.13558, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.0066168, curvature_1_m: 11.9913, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -225.0, speed_m_s: 0.0122769, curvature_1_m: 47.6781, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0207626, curvature_1_m: 58.1227, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -175.0, speed_m_s: 0.0305906, curvature_1_m: 56.3803, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0411117, curvature_1_m: 51.7385, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -125.0, speed_m_s: 0.0282838, curvature_1_m: 29.2157, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0226611, curvature_1_m: 24.9667, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -75.0, speed_m_s: 0.0306191, curvature_1_m: 22.8287, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0267233, curvature_1_m: 11.9673, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -25.0, speed_m_s: 0.0327069, curvature_1_m: 3.39559, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0341645, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 25.0, speed_m_s: 0.0327069, curvature_1_m: -3.39559, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0267233, curvature_1_m: -11.9673, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 75.0, speed_m_s: 0.0306191, curvature_1_m: -22.8287, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0226611, curvature_1_m: -24.9667, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 125.0, speed_m_s: 0.0282838, curvature_1_m: -29.2157, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0411117, curvature_1_m: -51.7385, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 175.0, speed_m_s: 0.0305906, curvature_1_m: -56.3803, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0207626, curvature_1_m: -58.1227, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 225.0, speed_m_s: 0.0122769, curvature_1_m: -47.6781, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.0066168, curvature_1_m: -11.9913, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.00956174, curvature_1_m: 50.9806, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -225.0, speed_m_s: 0.0172208, curvature_1_m: 66.0315, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0264343, curvature_1_m: 64.6954, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -175.0, speed_m_s: 0.0367368, curvature_1_m: 59.199, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0478106, curvature_1_m: 53.0492, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -125.0, speed_m_s: 0.0274236, curvature_1_m: 26.0144, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0263496, curvature_1_m: 22.9614, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -75.0, speed_m_s: 0.0338331, curvature_1_m: 21.492, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0337533, curvature_1_m: 10.3409, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -25.0, speed_m_s: 0.0349479, curvature_1_m: 0.696616, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0423832, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 25.0, speed_m_s: 0.0349479, curvature_1_m: -0.696616, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0337533, curvature_1_m: -10.3409, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 75.0, speed_m_s: 0.0338331, curvature_1_m: -21.492, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0263496, curvature_1_m: -22.9614, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 125.0, speed_m_s: 0.0274236, curvature_1_m: -26.0144, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0478106, curvature_1_m: -53.0492, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 175.0, speed_m_s: 0.0367368, curvature_1_m: -59.199, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0264343, curvature_1_m: -64.6954, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 225.0, speed_m_s: 0.0172208, curvature_1_m: -66.0315, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.00956174, curvature_1_m: -50.9806, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0139853, curvature_1_m: 74.8032, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -225.0, speed_m_s: 0.0223821, curvature_1_m: 73.573, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0319415, curvature_1_m: 68.0323, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -175.0, speed_m_s: 0.0426388, curvature_1_m: 60.8392, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0543164, curvature_1_m: 53.6866, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -125.0, speed_m_s: 0.032648, curvature_1_m: 25.8797, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0301496, curvature_1_m: 20.628, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -75.0, speed_m_s: 0.0318033, curvature_1_m: 16.1344, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0528279, curvature_1_m: 12.1102, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -25.0, speed_m_s: 0.0582061, curvature_1_m: 5.81201, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0610359, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 25.0, speed_m_s: 0.0582061, curvature_1_m: -5.81201, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0528279, curvature_1_m: -12.1102, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 75.0, speed_m_s: 0.0318033, curvature_1_m: -16.1344, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0301496, curvature_1_m: -20.628, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 125.0, speed_m_s: 0.032648, curvature_1_m: -25.8797, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0543164, curvature_1_m: -53.6866, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 175.0, speed_m_s: 0.0426388, curvature_1_m: -60.8392, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0319415, curvature_1_m: -68.0323, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 225.0, speed_m_s: 0.0223821, curvature_1_m: -73.573, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0139853, curvature_1_m: -74.8032, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0187886, curvature_1_m: 82.9299, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -225.0, speed_m_s: 0.0274251, curvature_1_m: 77.3217, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0372733, curvature_1_m: 69.728, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -175.0, speed_m_s: 0.0483375, curvature_1_m: 61.7385, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0606231, curvature_1_m: 53.908, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -125.0, speed_m_s: 0.038467, curvature_1_m: 25.8814, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0342909, curvature_1_m: 18.9079, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -75.0, speed_m_s: 0.0312438, curvature_1_m: 11.0779, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0394988, curvature_1_m: 6.35328, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -25.0, speed_m_s: 0.0603209, curvature_1_m: 3.34198, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0617412, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 25.0, speed_m_s: 0.0603209, curvature_1_m: -3.34198, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0394988, curvature_1_m: -6.35328, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 75.0, speed_m_s: 0.0312438, curvature_1_m: -11.0779, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0342909, curvature_1_m: -18.9079, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 125.0, speed_m_s: 0.038467, curvature_1_m: -25.8814, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0606231, curvature_1_m: -53.908, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 175.0, speed_m_s: 0.0483375, curvature_1_m: -61.7385, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0372733, curvature_1_m: -69.728, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 225.0, speed_m_s: 0.0274251, curvature_1_m: -77.3217, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0187886, curvature_1_m: -82.9299, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0235365, curvature_1_m: 86.5693, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -225.0, speed_m_s: 0.0322593, curvature_1_m: 79.3703, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.042363, curvature_1_m: 70.7378, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -175.0, speed_m_s: 0.0538376, curvature_1_m: 62.1634, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0667281, curvature_1_m: 53.8479, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -125.0, speed_m_s: 0.0566624, curvature_1_m: 31.4569, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0386487, curvature_1_m: 16.9689, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -75.0, speed_m_s: 0.0363282, curvature_1_m: 8.5214, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0458552, curvature_1_m: 4.3323, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -25.0, speed_m_s: 0.0535251, curvature_1_m: 1.38841, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0540655, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 25.0, speed_m_s: 0.0535251, curvature_1_m: -1.38841, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0458552, curvature_1_m: -4.3323, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 75.0, speed_m_s: 0.0363282, curvature_1_m: -8.5214, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0386487, curvature_1_m: -16.9689, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 125.0, speed_m_s: 0.0566624, curvature_1_m: -31.4569, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0667281, curvature_1_m: -53.8479, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 175.0, speed_m_s: 0.0538376, curvature_1_m: -62.1634, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.042363, curvature_1_m: -70.7378, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 225.0, speed_m_s: 0.0322593, curvature_1_m: -79.3703, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0235365, curvature_1_m: -86.5693, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0280961, curvature_1_m: 88.4421, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -225.0, speed_m_s: 0.0368815, curvature_1_m: 80.4739, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0472362, curvature_1_m: 71.2817, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -175.0, speed_m_s: 0.0591406, curvature_1_m: 62.2623, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0726298, curvature_1_m: 53.5814, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -125.0, speed_m_s: 0.0646361, curvature_1_m: 33.0718, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0615654, curvature_1_m: 23.6597, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -75.0, speed_m_s: 0.0644098, curvature_1_m: 15.6662, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0505424, curvature_1_m: 1.68333, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -25.0, speed_m_s: 0.0590685, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0609154, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 25.0, speed_m_s: 0.0590685, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0505424, curvature_1_m: -1.68333, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 75.0, speed_m_s: 0.0644098, curvature_1_m: -15.6662, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0615654, curvature_1_m: -23.6597, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 125.0, speed_m_s: 0.0646361, curvature_1_m: -33.0718, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0726298, curvature_1_m: -53.5814, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 175.0, speed_m_s: 0.0591406, curvature_1_m: -62.2623, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0472362, curvature_1_m: -71.2817, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 225.0, speed_m_s: 0.0368815, curvature_1_m: -80.4739, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0280961, curvature_1_m: -88.4421, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0324331, curvature_1_m: 89.47, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -225.0, speed_m_s: 0.0413082, curvature_1_m: 80.9865, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0519097, curvature_1_m: 71.4893, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -175.0, speed_m_s: 0.0642479, curvature_1_m: 62.1233, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0783263, curvature_1_m: 53.1537, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -125.0, speed_m_s: 0.0659918, curvature_1_m: 31.672, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0684301, curvature_1_m: 23.3781, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -75.0, speed_m_s: 0.0604507, curvature_1_m: 10.3717, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0552645, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: -25.0, speed_m_s: 0.0633909, curvature_1_m: -0.838471, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0647015, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 25.0, speed_m_s: 0.0633909, curvature_1_m: 0.838471, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0552645, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 75.0, speed_m_s: 0.0604507, curvature_1_m: -10.3717, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0684301, curvature_1_m: -23.3781, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 125.0, speed_m_s: 0.0659918, curvature_1_m: -31.672, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0783263, curvature_1_m: -53.1537, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 175.0, speed_m_s: 0.0642479, curvature_1_m: -62.1233, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0519097, curvature_1_m: -71.4893, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 225.0, speed_m_s: 0.0413082, curvature_1_m: -80.9865, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0324331, curvature_1_m: -89.47, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0365462, curvature_1_m: 90.025, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -225.0, speed_m_s: 0.045526, curvature_1_m: 81.1975, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0563872, curvature_1_m: 71.4548, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -175.0, speed_m_s: 0.0691592, curvature_1_m: 61.8002, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0838159, curvature_1_m: 52.5888, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -125.0, speed_m_s: 0.0732116, curvature_1_m: 32.3736, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0693221, curvature_1_m: 20.8552, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -75.0, speed_m_s: 0.0739376, curvature_1_m: 12.6074, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.0765836, curvature_1_m: 3.97218, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -25.0, speed_m_s: 0.0635069, curvature_1_m: -2.42318, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.0643656, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 25.0, speed_m_s: 0.0635069, curvature_1_m: 2.42318, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.0765836, curvature_1_m: -3.97218, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 75.0, speed_m_s: 0.0739376, curvature_1_m: -12.6074, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0693221, curvature_1_m: -20.8552, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 125.0, speed_m_s: 0.0732116, curvature_1_m: -32.3736, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0838159, curvature_1_m: -52.5888, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 175.0, speed_m_s: 0.0691592, curvature_1_m: -61.8002, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0563872, curvature_1_m: -71.4548, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 225.0, speed_m_s: 0.045526, curvature_1_m: -81.1975, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0365462, curvature_1_m: -90.025, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0404436, curvature_1_m: 90.2822, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -225.0, speed_m_s: 0.049538, curvature_1_m: 81.2082, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0606699, curvature_1_m: 71.2382, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -175.0, speed_m_s: 0.0738732, curvature_1_m: 61.3289, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0890973, curvature_1_m: 51.905, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -125.0, speed_m_s: 0.0751256, curvature_1_m: 30.534, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0809982, curvature_1_m: 22.0062, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -75.0, speed_m_s: 0.0831678, curvature_1_m: 12.5065, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.0877771, curvature_1_m: 4.50826, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -25.0, speed_m_s: 0.0835679, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.0841343, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 25.0, speed_m_s: 0.0835679, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.0877771, curvature_1_m: -4.50826, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 75.0, speed_m_s: 0.0831678, curvature_1_m: -12.5065, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0809982, curvature_1_m: -22.0062, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 125.0, speed_m_s: 0.0751256, curvature_1_m: -30.534, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0890973, curvature_1_m: -51.905, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 175.0, speed_m_s: 0.0738732, curvature_1_m: -61.3289, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0606699, curvature_1_m: -71.2382, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 225.0, speed_m_s: 0.049538, curvature_1_m: -81.2082, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0404436, curvature_1_m: -90.2822, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0441344, curvature_1_m: 90.3335, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -225.0, speed_m_s: 0.05335, curvature_1_m: 81.0641, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0647576, curvature_1_m: 70.8769, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -175.0, speed_m_s: 0.0783885, curvature_1_m: 60.7328, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0941704, curvature_1_m: 51.1123, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -125.0, speed_m_s: 0.081908, curvature_1_m: 30.4917, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0830105, curvature_1_m: 19.457, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -75.0, speed_m_s: 0.0845021, curvature_1_m: 9.40054, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.0979201, curvature_1_m: 4.77588, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -25.0, speed_m_s: 0.0968224, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.0977231, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 25.0, speed_m_s: 0.0968224, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.0979201, curvature_1_m: -4.77588, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 75.0, speed_m_s: 0.0845021, curvature_1_m: -9.40054, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0830105, curvature_1_m: -19.457, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 125.0, speed_m_s: 0.081908, curvature_1_m: -30.4917, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0941704, curvature_1_m: -51.1123, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 175.0, speed_m_s: 0.0783885, curvature_1_m: -60.7328, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0647576, curvature_1_m: -70.8769, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 225.0, speed_m_s: 0.05335, curvature_1_m: -81.0641, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0441344, curvature_1_m: -90.3335, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0476251, curvature_1_m: 90.2401, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -225.0, speed_m_s: 0.0569651, curvature_1_m: 80.7952, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0686492, curvature_1_m: 70.3956, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -175.0, speed_m_s: 0.0827023, curvature_1_m: 60.0285, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0990329, curvature_1_m: 50.22, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -125.0, speed_m_s: 0.0935389, curvature_1_m: 32.2507, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.0933741, curvature_1_m: 19.5243, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -75.0, speed_m_s: 0.0995003, curvature_1_m: 10.9284, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.0999432, curvature_1_m: 2.45463, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -25.0, speed_m_s: 0.10746, curvature_1_m: 0.388949, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.108364, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 25.0, speed_m_s: 0.10746, curvature_1_m: -0.388949, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.0999432, curvature_1_m: -2.45463, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 75.0, speed_m_s: 0.0995003, curvature_1_m: -10.9284, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.0933741, curvature_1_m: -19.5243, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 125.0, speed_m_s: 0.0935389, curvature_1_m: -32.2507, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0990329, curvature_1_m: -50.22, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 175.0, speed_m_s: 0.0827023, curvature_1_m: -60.0285, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0686492, curvature_1_m: -70.3956, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 225.0, speed_m_s: 0.0569651, curvature_1_m: -80.7952, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0476251, curvature_1_m: -90.2401, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0509182, curvature_1_m: 90.0431, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -225.0, speed_m_s: 0.0603838, curvature_1_m: 80.4223, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0723429, curvature_1_m: 69.8095, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -175.0, speed_m_s: 0.0868115, curvature_1_m: 59.2266, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.103684, curvature_1_m: 49.234, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -125.0, speed_m_s: 0.122931, curvature_1_m: 39.648, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.102541, curvature_1_m: 19.0742, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -75.0, speed_m_s: 0.102356, curvature_1_m: 8.33563, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.116817, curvature_1_m: 4.04444, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -25.0, speed_m_s: 0.106999, curvature_1_m: -0.542393, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.107746, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 25.0, speed_m_s: 0.106999, curvature_1_m: 0.542393, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.116817, curvature_1_m: -4.04444, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 75.0, speed_m_s: 0.102356, curvature_1_m: -8.33563, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.102541, curvature_1_m: -19.0742, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 125.0, speed_m_s: 0.122931, curvature_1_m: -39.648, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.103684, curvature_1_m: -49.234, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 175.0, speed_m_s: 0.0868115, curvature_1_m: -59.2266, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0723429, curvature_1_m: -69.8095, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 225.0, speed_m_s: 0.0603838, curvature_1_m: -80.4223, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0509182, curvature_1_m: -90.0431, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0540149, curvature_1_m: 89.7666, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -225.0, speed_m_s: 0.0636053, curvature_1_m: 79.9602, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0758356, curvature_1_m: 69.1292, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -175.0, speed_m_s: 0.090711, curvature_1_m: 58.3354, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.108118, curvature_1_m: 48.1599, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -125.0, speed_m_s: 0.12806, curvature_1_m: 38.493, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.111109, curvature_1_m: 18.3246, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -75.0, speed_m_s: 0.115979, curvature_1_m: 8.86657, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.119474, curvature_1_m: 2.1937, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -25.0, speed_m_s: 0.126907, curvature_1_m: 0.553119, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.128095, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 25.0, speed_m_s: 0.126907, curvature_1_m: -0.553119, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.119474, curvature_1_m: -2.1937, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 75.0, speed_m_s: 0.115979, curvature_1_m: -8.86657, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.111109, curvature_1_m: -18.3246, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 125.0, speed_m_s: 0.12806, curvature_1_m: -38.493, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.108118, curvature_1_m: -48.1599, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 175.0, speed_m_s: 0.090711, curvature_1_m: -58.3354, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0758356, curvature_1_m: -69.1292, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 225.0, speed_m_s: 0.0636053, curvature_1_m: -79.9602, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0540149, curvature_1_m: -89.7666, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 11.2133, speed_m_s: 0.00646662}
  curvature_1_m:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [19.59240070890211, 19.59240070890211, 19.59240070890211, 19.59240070890211, 13.473964418634893, -13.473964418635543,
      -19.592400708902048, -19.592400708902048, -19.592400708902048, -19.592400708902048]
    - [43.3780512837959, 43.3780512837959, 43.3780512837959, 31.048814632540072, 10.543060425859519, -10.54306042585944, -31.048814632538612,
      -43.37805128379705, -43.37805128379705, -43.37805128379705]
    - [73.74201016617259, 73.74201016617259, 63.21289058795841, 27.039948503958385, 3.256016771895375, -3.2560167718956308,
      -27.039948503957774, -63.212890587957546, -73.74201016617366, -73.74201016617366]
    - [93.24436724972428, 86.61334457371876, 66.09123284852487, 21.812312214251612, -6.181721801112872e-13, -6.181721801112872e-13,
      -21.812312214250774, -66.0912328485235, -86.61334457371927, -93.24436724972529]
    - [93.59483870331712, 83.7636172227376, 61.45981176826493, 21.7552808889968, -3.552713678800501e-13, -3.552713678800501e-13,
      -21.755280888995138, -61.45981176826557, -83.7636172227378, -93.59483870331725]
    - [90.58031059466889, 80.0664835762103, 59.126300959256675, 23.452533724814423, 0.5639856383704895, -0.5639856383712214,
      -23.452533724813875, -59.12630095925542, -80.06648357621013, -90.58031059466857]
  speed_m_s:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [-0.003079087880592827, -0.002552038858443368, 0.007390564817897238, 0.013521592740747324, 0.011852787946359022, 0.011852787946358606,
      0.013521592740747393, 0.0073905648178971585, -0.0025520388584434235, -0.003079087880592961]
    - [-0.0013705319166992386, 0.0061427095571918305, 0.019191398237055624, 0.01941035841392875, 0.023357318861906635, 0.023357318861906562,
      0.019410358413928935, 0.019191398237055513, 0.006142709557191754, -0.00137053191669885]
    - [0.011597954608830313, 0.024081249601469956, 0.041167996091830084, 0.03551180600796561, 0.03684218586566016, 0.03684218586565999,
      0.035511806007965725, 0.04116799609182996, 0.02408124960147003, 0.011597954608830383]
    - [0.032519839264988165, 0.0464730842073846, 0.068829550628694, 0.0688875415688675, 0.06628049563841434, 0.06628049563841408,
      0.06888754156886756, 0.0688295506286941, 0.04647308420738491, 0.03251983926498835]
    - [0.04662828608078695, 0.0608077731563742, 0.08576012155617982, 0.09807487624338308, 0.10294273036959553, 0.10294273036959514,
      0.09807487624338324, 0.08576012155617993, 0.06080777315637447, 0.04662828608078687]
    - [0.05260549195239286, 0.06725864009671217, 0.09520001546040191, 0.11678568044101299, 0.1258461792938225, 0.1258461792938223,
      0.11678568044101284, 0.09520001546040201, 0.06725864009671242, 0.052605491952392676]
  residuals:
    curvature_1_m: [null, null, -31.09, -23.03, -7.875, 11.6, 7.778, 12.91, 16.56, 0.6997, 3.086e-13, -0.6997, -16.56, -12.91,
      -7.778, -11.6, 7.875, 23.03, 31.09, null, null, null, -45.48, -35.05, -17.1, 6.63, 13.04, 4.369, 9.654, 1.286, 9.086,
      1.433e-13, -9.086, -1.286, -9.654, -4.369, -13.04, -6.63, 17.1, 35.05, 45.48, null, -56.04, -47.15, -27.31, 0.4976,
      9.511, 4.075, 0.6334, -0.6133, -8.591, 4.32, 5.777e-14, -4.32, 8.591, 0.6133, -0.6334, -4.075, -9.511, -0.4976, 27.31,
      47.15, 56.04, -58.46, -37.96, -5.649, 5.92, 9.388, -2.537, -0.61, 2.375, -0.6985, -1.576, 3.726e-14, 1.576, 0.6985,
      -2.375, 0.61, 2.537, -9.388, -5.92, 5.649, 37.96, 58.46, -48.4, -11.24, 2.62, 6.247, 8.718, -5.691, -1.65, 4.054, 0.3173,
      -2.066, 6.379e-14, 2.066, -0.3173, -4.054, 1.65, 5.691, -8.718, -6.247, -2.62, 11.24, 48.4, -16.34, 0.9166, 4.166, 5.478,
      7.977, -9.532, -3.233, 3.707, -0.2379, -4.075, 1.202e-13, 4.075, 0.2379, -3.707, 3.233, 9.532, -7.977, -5.478, -4.166,
      -0.9166, 16.34, 1.537, 3.376, 3.558, 4.461, 7.26, -9.87, -4.949, -0.6427, 2.524, 1.654, 1.895e-13, -1.654, -2.524, 0.6427,
      4.949, 9.87, -7.26, -4.461, -3.558, -3.376, -1.537, 4.6, 3.031, 2.232, 3.443, 6.62, -9.839, -6.03, -4.798, -2.388, -0.3051,
      2.61e-13, 0.3051, 2.388, 4.798, 6.03, 9.839, -6.62, -3.443, -2.232, -3.031, -4.6, 4.014, 1.886, 1.041, 2.594, 6.111,
      -4.055, -7.337, -6.566, -3.704, -1.843, 3.282e-13, 1.843, 3.704, 6.566, 7.337, 4.055, -6.111, -2.594, -1.041, -1.886,
      -4.014, 2.452, 0.6082, 0.1052, 1.97, 5.733, -2.102, -0.04584, 1.249, -5.782, -2.902, 3.833e-13, 2.902, 5.782, -1.249,
      0.04584, 2.102, -5.733, -1.97, -0.1052, -0.6082, -2.452, 0.7907, -0.5361, -0.5477, 1.563, 5.457, -3.087, 0.214, -3.499,
      -7.02, -3.489, 4.197e-13, 3.489, 7.02, 3.499, -0.214, 3.087, -5.457, -1.563, 0.5477, 0.5361, -0.7907, -0.6454, -1.345,
      -0.9236, 1.335, 5.23, -1.944, -1.852, -0.8449, -2.721, -4.891, 4.303e-13, 4.891, 2.721, 0.8449, 1.852, 1.944, -5.23,
      -1.335, 0.9236, 1.345, 0.6454, -1.709, -1.781, -1.041, 1.243, 5.006, -3.363, -0.3571, -0.6671, -1.976, -2.352, 4.154e-13,
      2.352, 1.976, 0.6671, 0.3571, 3.363, -5.006, -1.243, 1.041, 1.781, 1.709, -2.311, -1.825, -0.9046, 1.259, 4.743, -3.048,
      -2.705, -3.653, -1.625, -2.303, 3.866e-13, 2.303, 1.625, 3.653, 2.705, 3.048, -4.743, -1.259, 0.9046, 1.825, 2.311,
      -2.387, -1.467, -0.5312, 1.351, 4.404, -1.036, -2.61, -2.182, -4.001, -1.939, 3.56e-13, 1.939, 4.001, 2.182, 2.61, 1.036,
      -4.404, -1.351, 0.5312, 1.467, 2.387, -1.897, -0.7113, 0.05435, 1.479, 3.944, 6.469, -3.236, -5.03, -2.612, -2.971,
      3.36e-13, 2.971, 2.612, 5.03, 3.236, -6.469, -3.944, -1.479, -0.05435, 0.7113, 1.897, -0.8137, 0.4357, 0.8223, 1.602,
      3.32, 5.234, -4.396, -4.971, -4.822, -2.057, 3.391e-13, 2.057, 4.822, 4.971, 4.396, -5.234, -3.32, -1.602, -0.8223,
      -0.4357, 0.8137]
    speed_m_s: [0.003262, 0.00142, -0.001547, -0.002118, 0.002702, 0.008898, 0.001491, -0.002531, -0.003739, -0.001808, -0.002065,
      -0.001808, -0.003739, -0.002531, 0.001491, 0.008898, 0.002702, -0.002118, -0.001547, 0.00142, 0.003262, 0.002044, -0.00178,
      -0.003538, -0.0004853, 0.004989, 0.01267, -0.001055, -0.005031, -0.001404, 0.008306, 0.003883, 0.008306, -0.001404,
      -0.005031, -0.001055, 0.01267, 0.004989, -0.0004853, -0.003538, -0.00178, 0.002044, 0.0007087, -0.003406, -0.003229,
      8.482e-05, 0.007153, 0.005502, -0.005776, -0.001974, -0.0009924, 0.0118, 0.007486, 0.0118, -0.0009924, -0.001974, -0.005776,
      0.005502, 0.007153, 8.482e-05, -0.003229, -0.003406, 0.0007087, -7.37e-05, -0.003612, -0.00361, 0.000952, 0.00893, 0.0002896,
      -0.007014, -0.00239, 3.87e-05, -0.001242, 0.01019, -0.001242, 3.87e-05, -0.00239, -0.007014, 0.0002896, 0.00893, 0.000952,
      -0.00361, -0.003612, -7.37e-05, -0.0002959, -0.004315, -0.003274, 0.001832, 0.0104, -0.002724, -0.008272, -0.0006218,
      -0.005013, 0.000575, 0.001898, 0.000575, -0.005013, -0.0006218, -0.008272, -0.002724, 0.0104, 0.001832, -0.003274, -0.004315,
      -0.0002959, -0.001023, -0.003979, -0.002796, 0.002515, 0.01163, -0.00888, -0.009646, -0.00225, -0.002646, -0.001732,
      0.005607, -0.001732, -0.002646, -0.00225, -0.009646, -0.00888, 0.01163, 0.002515, -0.002796, -0.003979, -0.001023, -0.000392,
      -0.003352, -0.002356, 0.00303, 0.01264, -0.009113, -0.01116, -0.009395, 0.0115, 0.01673, 0.01951, 0.01673, 0.0115, -0.009395,
      -0.01116, -0.009113, 0.01264, 0.00303, -0.002356, -0.003352, -0.000392, 0.0005718, -0.002752, -0.001969, 0.003411, 0.0134,
      -0.008926, -0.01261, -0.01542, -0.007126, 0.01367, 0.01508, 0.01367, -0.007126, -0.01542, -0.01261, -0.008926, 0.0134,
      0.003411, -0.001969, -0.002752, 0.0005718, 0.001442, -0.002283, -0.001722, 0.003645, 0.0139, 0.003444, -0.01416, -0.01619,
      -0.006525, 0.001206, 0.001766, 0.001206, -0.006525, -0.01619, -0.01416, 0.003444, 0.0139, 0.003645, -0.001722, -0.002283,
      0.001442, 0.002094, -0.001963, -0.001608, 0.003714, 0.01413, 0.00538, 0.002503, 0.005572, -0.008129, 0.0004993, 0.00238,
      0.0004993, -0.008129, 0.005572, 0.002503, 0.00538, 0.01413, 0.003714, -0.001608, -0.001963, 0.002094, 0.002501, -0.00179,
      -0.001632, 0.003601, 0.01405, 0.0004678, 0.002736, -0.005213, -0.01031, -0.00211, -0.0007732, -0.00211, -0.01031, -0.005213,
      0.002736, 0.0004678, 0.01405, 0.003601, -0.001632, -0.00179, 0.002501, 0.002671, -0.001792, -0.00181, 0.003288, 0.01366,
      0.00117, -0.003412, 0.0008849, 0.003409, -0.009703, -0.008855, -0.009703, 0.003409, 0.0008849, -0.003412, 0.00117, 0.01366,
      0.003288, -0.00181, -0.001792, 0.002671, 0.002633, -0.001968, -0.00216, 0.002745, 0.01293, -0.003724, 0.0007685, 0.002107,
      0.006248, 0.001801, 0.00229, 0.001801, 0.006248, 0.002107, 0.0007685, -0.003724, 0.01293, 0.002745, -0.00216, -0.001968,
      0.002633, 0.002439, -0.002297, -0.002698, 0.001927, 0.01177, -0.004112, -0.005239, -0.005239, 0.007242, 0.005628, 0.006358,
      0.005628, 0.007242, -0.005239, -0.005239, -0.004112, 0.01177, 0.001927, -0.002698, -0.002297, 0.002439, 0.002139, -0.00276,
      -0.003441, 0.0007848, 0.01014, -8.828e-05, -0.003491, 0.0003491, -0.0007133, 0.005946, 0.006565, 0.005946, -0.0007133,
      0.0003491, -0.003491, -8.828e-05, 0.01014, 0.0007848, -0.003441, -0.00276, 0.002139, 0.001781, -0.003339, -0.004405,
      -0.0007285, 0.007954, 0.02118, -0.003607, -0.006988, 0.005317, -0.005748, -0.005415, -0.005748, 0.005317, -0.006988,
      -0.003607, 0.02118, 0.007954, -0.0007285, -0.004405, -0.003339, 0.001781, 0.001409, -0.004019, -0.00561, -0.002663,
      0.005149, 0.0176, -0.005059, -0.004399, -0.00377, 0.001993, 0.002627, 0.001993, -0.00377, -0.004399, -0.005059, 0.0176,
      0.005149, -0.002663, -0.00561, -0.004019, 0.001409]
