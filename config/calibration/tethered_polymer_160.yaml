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
  run_time_s: 15.3
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.000113812, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -225.0, speed_m_s: 0.000281734, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.000700898, curvature_1_m: 91.5877, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -175.0, speed_m_s: 0.00244402, curvature_1_m: 29.5901, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.00633336, curvature_1_m: 11.6792, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -125.0, speed_m_s: 0.0135203, curvature_1_m: 37.7913, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0213241, curvature_1_m: 51.4758, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -75.0, speed_m_s: 0.0167517, curvature_1_m: 39.2042, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.0148938, curvature_1_m: 33.2433, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -25.0, speed_m_s: 0.0142444, curvature_1_m: 10.0794, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.0125425, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 25.0, speed_m_s: 0.0142444, curvature_1_m: -10.0794, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.0148938, curvature_1_m: -33.2433, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 75.0, speed_m_s: 0.0167517, curvature_1_m: -39.2042, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0213241, curvature_1_m: -51.4758, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 125.0, speed_m_s: 0.0135203, curvature_1_m: -37.7913, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.00633336, curvature_1_m: -11.6792, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 175.0, speed_m_s: 0.00244402, curvature_1_m: -29.5901, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.000700898, curvature_1_m: -91.5877, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 225.0, speed_m_s: 0.000281734, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.000113812, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.000382741, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -225.0, speed_m_s: 0.00100652, curvature_1_m: 90.0792, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.0026327, curvature_1_m: 33.8224, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -175.0, speed_m_s: 0.00645441, curvature_1_m: 16.3582, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0103271, curvature_1_m: 43.5955, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -125.0, speed_m_s: 0.0205173, curvature_1_m: 52.2766, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0273509, curvature_1_m: 60.4221, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -75.0, speed_m_s: 0.0166652, curvature_1_m: 33.8369, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0173968, curvature_1_m: 31.3226, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -25.0, speed_m_s: 0.0143149, curvature_1_m: 26.3331, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.0157705, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 25.0, speed_m_s: 0.0143149, curvature_1_m: -26.3331, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0173968, curvature_1_m: -31.3226, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 75.0, speed_m_s: 0.0166652, curvature_1_m: -33.8369, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0273509, curvature_1_m: -60.4221, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 125.0, speed_m_s: 0.0205173, curvature_1_m: -52.2766, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0103271, curvature_1_m: -43.5955, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 175.0, speed_m_s: 0.00645441, curvature_1_m: -16.3582, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.0026327, curvature_1_m: -33.8224, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 225.0, speed_m_s: 0.00100652, curvature_1_m: -90.0792, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.000382741, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00126388, curvature_1_m: 98.7817, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -225.0, speed_m_s: 0.00252668, curvature_1_m: 43.0797, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.00591903, curvature_1_m: 25.5646, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -175.0, speed_m_s: 0.00963055, curvature_1_m: 41.539, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0170849, curvature_1_m: 62.5329, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -125.0, speed_m_s: 0.0273709, curvature_1_m: 59.7148, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.028419, curvature_1_m: 50.4542, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -75.0, speed_m_s: 0.018837, curvature_1_m: 32.4413, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0202767, curvature_1_m: 27.8914, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -25.0, speed_m_s: 0.0181484, curvature_1_m: 21.5222, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0179227, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 25.0, speed_m_s: 0.0181484, curvature_1_m: -21.5222, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0202767, curvature_1_m: -27.8914, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 75.0, speed_m_s: 0.018837, curvature_1_m: -32.4413, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.028419, curvature_1_m: -50.4542, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 125.0, speed_m_s: 0.0273709, curvature_1_m: -59.7148, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0170849, curvature_1_m: -62.5329, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 175.0, speed_m_s: 0.00963055, curvature_1_m: -41.539, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.00591903, curvature_1_m: -25.5646, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 225.0, speed_m_s: 0.00252668, curvature_1_m: -43.0797, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00126388, curvature_1_m: -98.7817, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00232581, curvature_1_m: 57.4736, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -225.0, speed_m_s: 0.00519019, curvature_1_m: 35.6335, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.00908783, curvature_1_m: 48.3683, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -175.0, speed_m_s: 0.0116857, curvature_1_m: 78.4586, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0231733, curvature_1_m: 68.8612, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -125.0, speed_m_s: 0.0338996, curvature_1_m: 64.2138, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0295275, curvature_1_m: 38.3012, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -75.0, speed_m_s: 0.021167, curvature_1_m: 29.4826, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0239722, curvature_1_m: 24.105, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -25.0, speed_m_s: 0.0230421, curvature_1_m: 16.02, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0228985, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 25.0, speed_m_s: 0.0230421, curvature_1_m: -16.02, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0239722, curvature_1_m: -24.105, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 75.0, speed_m_s: 0.021167, curvature_1_m: -29.4826, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0295275, curvature_1_m: -38.3012, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 125.0, speed_m_s: 0.0338996, curvature_1_m: -64.2138, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0231733, curvature_1_m: -68.8612, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 175.0, speed_m_s: 0.0116857, curvature_1_m: -78.4586, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.00908783, curvature_1_m: -48.3683, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 225.0, speed_m_s: 0.00519019, curvature_1_m: -35.6335, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00232581, curvature_1_m: -57.4736, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.00439894, curvature_1_m: 47.908, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -225.0, speed_m_s: 0.00804189, curvature_1_m: 58.0384, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0127349, curvature_1_m: 69.5594, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -175.0, speed_m_s: 0.0175552, curvature_1_m: 84.2935, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0286633, curvature_1_m: 74.0224, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -125.0, speed_m_s: 0.0404818, curvature_1_m: 66.9496, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0364831, curvature_1_m: 36.8845, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -75.0, speed_m_s: 0.0233961, curvature_1_m: 25.9892, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0279944, curvature_1_m: 19.9495, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -25.0, speed_m_s: 0.0285704, curvature_1_m: 11.4692, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0286028, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 25.0, speed_m_s: 0.0285704, curvature_1_m: -11.4692, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0279944, curvature_1_m: -19.9495, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 75.0, speed_m_s: 0.0233961, curvature_1_m: -25.9892, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0364831, curvature_1_m: -36.8845, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 125.0, speed_m_s: 0.0404818, curvature_1_m: -66.9496, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0286633, curvature_1_m: -74.0224, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 175.0, speed_m_s: 0.0175552, curvature_1_m: -84.2935, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0127349, curvature_1_m: -69.5594, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 225.0, speed_m_s: 0.00804189, curvature_1_m: -58.0384, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.00439894, curvature_1_m: -47.908, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.00708834, curvature_1_m: 68.0998, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -225.0, speed_m_s: 0.01159, curvature_1_m: 79.1079, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0153687, curvature_1_m: 91.3023, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -175.0, speed_m_s: 0.0230537, curvature_1_m: 86.2181, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0339725, curvature_1_m: 76.7835, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -125.0, speed_m_s: 0.0463641, curvature_1_m: 70.1949, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0452763, curvature_1_m: 36.1485, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -75.0, speed_m_s: 0.0384503, curvature_1_m: 28.0151, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0321982, curvature_1_m: 16.4129, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -25.0, speed_m_s: 0.0392095, curvature_1_m: 7.73461, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0349239, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 25.0, speed_m_s: 0.0392095, curvature_1_m: -7.73461, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0321982, curvature_1_m: -16.4129, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 75.0, speed_m_s: 0.0384503, curvature_1_m: -28.0151, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0452763, curvature_1_m: -36.1485, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 125.0, speed_m_s: 0.0463641, curvature_1_m: -70.1949, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0339725, curvature_1_m: -76.7835, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 175.0, speed_m_s: 0.0230537, curvature_1_m: -86.2181, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0153687, curvature_1_m: -91.3023, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 225.0, speed_m_s: 0.01159, curvature_1_m: -79.1079, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.00708834, curvature_1_m: -68.0998, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0104834, curvature_1_m: 86.4777, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -225.0, speed_m_s: 0.0160116, curvature_1_m: 89.4222, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0184045, curvature_1_m: 100.363, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -175.0, speed_m_s: 0.0278518, curvature_1_m: 88.2489, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0392715, curvature_1_m: 77.7127, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -125.0, speed_m_s: 0.0523773, curvature_1_m: 70.0804, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0557111, curvature_1_m: 36.0157, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -75.0, speed_m_s: 0.0467052, curvature_1_m: 25.4648, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0377657, curvature_1_m: 12.2728, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -25.0, speed_m_s: 0.0436053, curvature_1_m: 5.7629, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.044001, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 25.0, speed_m_s: 0.0436053, curvature_1_m: -5.7629, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0377657, curvature_1_m: -12.2728, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 75.0, speed_m_s: 0.0467052, curvature_1_m: -25.4648, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0557111, curvature_1_m: -36.0157, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 125.0, speed_m_s: 0.0523773, curvature_1_m: -70.0804, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0392715, curvature_1_m: -77.7127, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 175.0, speed_m_s: 0.0278518, curvature_1_m: -88.2489, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0184045, curvature_1_m: -100.363, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 225.0, speed_m_s: 0.0160116, curvature_1_m: -89.4222, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0104834, curvature_1_m: -86.4777, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0153373, curvature_1_m: 96.7801, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -225.0, speed_m_s: 0.0194819, curvature_1_m: 99.5568, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0216376, curvature_1_m: 102.52, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -175.0, speed_m_s: 0.0320947, curvature_1_m: 90.9524, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0445639, curvature_1_m: 77.4402, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -125.0, speed_m_s: 0.0582179, curvature_1_m: 69.8183, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0716441, curvature_1_m: 37.0536, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -75.0, speed_m_s: 0.0562754, curvature_1_m: 23.0617, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0485057, curvature_1_m: 9.16416, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -25.0, speed_m_s: 0.0538319, curvature_1_m: 4.2798, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0544452, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 25.0, speed_m_s: 0.0538319, curvature_1_m: -4.2798, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0485057, curvature_1_m: -9.16416, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 75.0, speed_m_s: 0.0562754, curvature_1_m: -23.0617, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0716441, curvature_1_m: -37.0536, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 125.0, speed_m_s: 0.0582179, curvature_1_m: -69.8183, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0445639, curvature_1_m: -77.4402, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 175.0, speed_m_s: 0.0320947, curvature_1_m: -90.9524, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0216376, curvature_1_m: -102.52, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 225.0, speed_m_s: 0.0194819, curvature_1_m: -99.5568, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0153373, curvature_1_m: -96.7801, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0200221, curvature_1_m: 99.5311, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -225.0, speed_m_s: 0.0226767, curvature_1_m: 104.749, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0244271, curvature_1_m: 105.037, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -175.0, speed_m_s: 0.0367107, curvature_1_m: 90.486, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0492784, curvature_1_m: 77.4454, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -125.0, speed_m_s: 0.0632577, curvature_1_m: 69.694, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0743559, curvature_1_m: 47.9898, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -75.0, speed_m_s: 0.0810336, curvature_1_m: 18.2576, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0560645, curvature_1_m: 6.20929, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -25.0, speed_m_s: 0.0614278, curvature_1_m: 3.21852, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0619348, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 25.0, speed_m_s: 0.0614278, curvature_1_m: -3.21852, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0560645, curvature_1_m: -6.20929, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 75.0, speed_m_s: 0.0810336, curvature_1_m: -18.2576, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0743559, curvature_1_m: -47.9898, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 125.0, speed_m_s: 0.0632577, curvature_1_m: -69.694, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0492784, curvature_1_m: -77.4454, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 175.0, speed_m_s: 0.0367107, curvature_1_m: -90.486, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0244271, curvature_1_m: -105.037, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 225.0, speed_m_s: 0.0226767, curvature_1_m: -104.749, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0200221, curvature_1_m: -99.5311, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0241484, curvature_1_m: 102.313, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -225.0, speed_m_s: 0.0261082, curvature_1_m: 105.617, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0280019, curvature_1_m: 104.775, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -175.0, speed_m_s: 0.0411184, curvature_1_m: 89.5756, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0537345, curvature_1_m: 76.888, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -125.0, speed_m_s: 0.0682365, curvature_1_m: 68.0217, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0758164, curvature_1_m: 63.0913, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -75.0, speed_m_s: 0.0888687, curvature_1_m: 23.9202, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0884941, curvature_1_m: 13.385, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -25.0, speed_m_s: 0.0666457, curvature_1_m: 2.2802, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.06683, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 25.0, speed_m_s: 0.0666457, curvature_1_m: -2.2802, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0884941, curvature_1_m: -13.385, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 75.0, speed_m_s: 0.0888687, curvature_1_m: -23.9202, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0758164, curvature_1_m: -63.0913, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 125.0, speed_m_s: 0.0682365, curvature_1_m: -68.0217, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0537345, curvature_1_m: -76.888, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 175.0, speed_m_s: 0.0411184, curvature_1_m: -89.5756, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0280019, curvature_1_m: -104.775, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 225.0, speed_m_s: 0.0261082, curvature_1_m: -105.617, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0241484, curvature_1_m: -102.313, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0278282, curvature_1_m: 103.276, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -225.0, speed_m_s: 0.0293964, curvature_1_m: 105.05, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0320915, curvature_1_m: 104.128, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -175.0, speed_m_s: 0.044766, curvature_1_m: 89.8298, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0579222, curvature_1_m: 76.1059, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -125.0, speed_m_s: 0.0724194, curvature_1_m: 67.4714, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0818526, curvature_1_m: 61.4203, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -75.0, speed_m_s: 0.094253, curvature_1_m: 21.1518, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0991742, curvature_1_m: 11.244, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -25.0, speed_m_s: 0.099938, curvature_1_m: 4.0089, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.100736, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 25.0, speed_m_s: 0.099938, curvature_1_m: -4.0089, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0991742, curvature_1_m: -11.244, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 75.0, speed_m_s: 0.094253, curvature_1_m: -21.1518, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0818526, curvature_1_m: -61.4203, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 125.0, speed_m_s: 0.0724194, curvature_1_m: -67.4714, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0579222, curvature_1_m: -76.1059, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 175.0, speed_m_s: 0.044766, curvature_1_m: -89.8298, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0320915, curvature_1_m: -104.128, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 225.0, speed_m_s: 0.0293964, curvature_1_m: -105.05, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0278282, curvature_1_m: -103.276, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0311083, curvature_1_m: 106.313, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -225.0, speed_m_s: 0.0320969, curvature_1_m: 107.02, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0357837, curvature_1_m: 103.281, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -175.0, speed_m_s: 0.048325, curvature_1_m: 89.2186, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0615532, curvature_1_m: 75.52, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -125.0, speed_m_s: 0.0769071, curvature_1_m: 64.0134, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0878872, curvature_1_m: 59.1038, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -75.0, speed_m_s: 0.0978201, curvature_1_m: 29.8816, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.107781, curvature_1_m: 12.1744, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -25.0, speed_m_s: 0.112368, curvature_1_m: 5.87226, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.115131, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 25.0, speed_m_s: 0.112368, curvature_1_m: -5.87226, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.107781, curvature_1_m: -12.1744, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 75.0, speed_m_s: 0.0978201, curvature_1_m: -29.8816, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0878872, curvature_1_m: -59.1038, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 125.0, speed_m_s: 0.0769071, curvature_1_m: -64.0134, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0615532, curvature_1_m: -75.52, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 175.0, speed_m_s: 0.048325, curvature_1_m: -89.2186, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0357837, curvature_1_m: -103.281, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 225.0, speed_m_s: 0.0320969, curvature_1_m: -107.02, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0311083, curvature_1_m: -106.313, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0344089, curvature_1_m: 106.002, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -225.0, speed_m_s: 0.0348196, curvature_1_m: 107.349, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.038972, curvature_1_m: 102.879, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -175.0, speed_m_s: 0.0518288, curvature_1_m: 87.8498, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0650491, curvature_1_m: 74.3251, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -125.0, speed_m_s: 0.0810376, curvature_1_m: 62.2682, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0929715, curvature_1_m: 58.0099, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -75.0, speed_m_s: 0.101764, curvature_1_m: 42.4374, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.114952, curvature_1_m: 13.3074, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -25.0, speed_m_s: 0.118211, curvature_1_m: 5.14238, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.121849, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 25.0, speed_m_s: 0.118211, curvature_1_m: -5.14238, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.114952, curvature_1_m: -13.3074, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 75.0, speed_m_s: 0.101764, curvature_1_m: -42.4374, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0929715, curvature_1_m: -58.0099, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 125.0, speed_m_s: 0.0810376, curvature_1_m: -62.2682, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0650491, curvature_1_m: -74.3251, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 175.0, speed_m_s: 0.0518288, curvature_1_m: -87.8498, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.038972, curvature_1_m: -102.879, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 225.0, speed_m_s: 0.0348196, curvature_1_m: -107.349, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0344089, curvature_1_m: -106.002, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0373306, curvature_1_m: 106.112, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -225.0, speed_m_s: 0.0373906, curvature_1_m: 107.438, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0418837, curvature_1_m: 102.085, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -175.0, speed_m_s: 0.0548669, curvature_1_m: 86.8127, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0679054, curvature_1_m: 73.6062, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -125.0, speed_m_s: 0.0847567, curvature_1_m: 60.5684, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0986593, curvature_1_m: 54.7134, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -75.0, speed_m_s: 0.109783, curvature_1_m: 39.9711, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.122136, curvature_1_m: 23.1791, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -25.0, speed_m_s: 0.12728, curvature_1_m: 6.43435, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.129394, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 25.0, speed_m_s: 0.12728, curvature_1_m: -6.43435, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.122136, curvature_1_m: -23.1791, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 75.0, speed_m_s: 0.109783, curvature_1_m: -39.9711, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0986593, curvature_1_m: -54.7134, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 125.0, speed_m_s: 0.0847567, curvature_1_m: -60.5684, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0679054, curvature_1_m: -73.6062, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 175.0, speed_m_s: 0.0548669, curvature_1_m: -86.8127, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0418837, curvature_1_m: -102.085, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 225.0, speed_m_s: 0.0373906, curvature_1_m: -107.438, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0373306, curvature_1_m: -106.112, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0401122, curvature_1_m: 106.53, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -225.0, speed_m_s: 0.0397277, curvature_1_m: 107.518, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0446447, curvature_1_m: 100.869, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -175.0, speed_m_s: 0.0570086, curvature_1_m: 86.7984, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.071777, curvature_1_m: 71.0253, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -125.0, speed_m_s: 0.0882916, curvature_1_m: 58.6945, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.103616, curvature_1_m: 52.928, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -75.0, speed_m_s: 0.118153, curvature_1_m: 36.9232, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.131443, curvature_1_m: 21.7287, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -25.0, speed_m_s: 0.139413, curvature_1_m: 10.1524, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.148959, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 25.0, speed_m_s: 0.139413, curvature_1_m: -10.1524, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.131443, curvature_1_m: -21.7287, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 75.0, speed_m_s: 0.118153, curvature_1_m: -36.9232, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.103616, curvature_1_m: -52.928, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 125.0, speed_m_s: 0.0882916, curvature_1_m: -58.6945, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.071777, curvature_1_m: -71.0253, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 175.0, speed_m_s: 0.0570086, curvature_1_m: -86.7984, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0446447, curvature_1_m: -100.869, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 225.0, speed_m_s: 0.0397277, curvature_1_m: -107.518, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0401122, curvature_1_m: -106.53, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0427502, curvature_1_m: 106.511, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -225.0, speed_m_s: 0.0419677, curvature_1_m: 107.158, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0468576, curvature_1_m: 100.203, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -175.0, speed_m_s: 0.0594349, curvature_1_m: 85.4899, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0748097, curvature_1_m: 69.0169, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -125.0, speed_m_s: 0.0920542, curvature_1_m: 55.1323, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.107724, curvature_1_m: 50.0144, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -75.0, speed_m_s: 0.125959, curvature_1_m: 34.3318, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.139532, curvature_1_m: 20.7464, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -25.0, speed_m_s: 0.14799, curvature_1_m: 9.77598, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.156371, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 25.0, speed_m_s: 0.14799, curvature_1_m: -9.77598, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.139532, curvature_1_m: -20.7464, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 75.0, speed_m_s: 0.125959, curvature_1_m: -34.3318, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.107724, curvature_1_m: -50.0144, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 125.0, speed_m_s: 0.0920542, curvature_1_m: -55.1323, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0748097, curvature_1_m: -69.0169, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 175.0, speed_m_s: 0.0594349, curvature_1_m: -85.4899, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0468576, curvature_1_m: -100.203, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 225.0, speed_m_s: 0.0419677, curvature_1_m: -107.158, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0427502, curvature_1_m: -106.511, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0452393, curvature_1_m: 106.446, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -225.0, speed_m_s: 0.0441443, curvature_1_m: 106.489, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0489217, curvature_1_m: 99.1584, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -175.0, speed_m_s: 0.0616615, curvature_1_m: 84.0661, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0766595, curvature_1_m: 67.9356, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -125.0, speed_m_s: 0.0951276, curvature_1_m: 53.9911, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.111608, curvature_1_m: 46.6644, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -75.0, speed_m_s: 0.134283, curvature_1_m: 31.691, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.147353, curvature_1_m: 19.6411, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -25.0, speed_m_s: 0.155156, curvature_1_m: 9.38444, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.161324, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 25.0, speed_m_s: 0.155156, curvature_1_m: -9.38444, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.147353, curvature_1_m: -19.6411, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 75.0, speed_m_s: 0.134283, curvature_1_m: -31.691, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.111608, curvature_1_m: -46.6644, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 125.0, speed_m_s: 0.0951276, curvature_1_m: -53.9911, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0766595, curvature_1_m: -67.9356, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 175.0, speed_m_s: 0.0616621, curvature_1_m: -84.0664, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0489005, curvature_1_m: -99.2179, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 225.0, speed_m_s: 0.0441463, curvature_1_m: -106.499, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0452364, curvature_1_m: -106.446, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 10.5682, speed_m_s: 0.00470149}
  curvature_1_m:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [43.39787245205368, 42.00613042880302, 42.00613042880302, 42.00613042880302, 24.267961985975496, -24.267962863039266,
      -42.006127655702876, -42.006127655702876, -42.006127655702876, -43.398053206005955]
    - [64.20324745140384, 64.20324745140384, 64.20324745140384, 51.48395474986978, 17.768991668394236, -17.768916054701734,
      -51.48397924878649, -64.20354384049239, -64.20354384049239, -64.20354384049239]
    - [92.40230886215882, 92.40230886215882, 92.40230886215882, 51.831641267984814, 6.096324256039928, -6.0962685374381, -51.83187293969672,
      -92.40253694199495, -92.40253694199495, -92.40253694199495]
    - [110.56208611861989, 110.56208611861989, 99.9115326382187, 53.89961046427245, 6.482343469475978, -6.482534461169941,
      -53.899676612435066, -99.91053646989315, -110.56107790986833, -110.56107790986833]
    - [111.00536526023367, 111.00536526023367, 90.875820248326, 54.26096278926999, 14.471383519217149, -14.471552557178498,
      -54.2601038090085, -90.87485633486588, -111.00518629377781, -111.00518629377781]
    - [109.24532268361706, 107.56852399500285, 83.53599942339257, 48.16107346689976, 15.104488486232107, -15.103636518096138,
      -48.16019628703389, -83.54746868951813, -107.58741668368523, -109.24750434457971]
  speed_m_s:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [-0.001981154679694579, -0.002835381549328747, 0.003475673177185154, 0.014013860864622668, 0.013785400312175206, 0.013785404975719895,
      0.014013874421545558, 0.00347568494550066, -0.0028353757047678493, -0.0019811427739372667]
    - [-0.0014128334600126617, 0.0008914397286581277, 0.012359714003573736, 0.022076491619407907, 0.01218058813978913, 0.012180599489227235,
      0.02207649674315097, 0.012359673726101313, 0.0008913794955902471, -0.00141286462121043]
    - [0.009344591746410759, 0.01077810529373173, 0.02846884981823296, 0.04882163368342466, 0.040479390341666074, 0.0404793629225802,
      0.04882154888313414, 0.02846876812100658, 0.01077807050431083, 0.009344531631933141]
    - [0.027721046824286336, 0.025099283987034232, 0.04614394114766234, 0.08511478158917773, 0.10246300393758025, 0.10246292438647285,
      0.08511472645005513, 0.04614423703815165, 0.025099745757031007, 0.027721223471094066]
    - [0.039215316176678616, 0.03535022407487749, 0.05552456733962307, 0.10348758605427358, 0.1450039763951138, 0.1450039964738266,
      0.10348782811904632, 0.0555247956204065, 0.03535024741517984, 0.03921547411043208]
    - [0.04366815948391001, 0.03998854019830889, 0.05890716760212136, 0.10975061353133583, 0.160914816020022, 0.16091513624200904,
      0.1097508530949641, 0.058903742875259235, 0.03998343830814096, 0.043666564670719055]
  residuals:
    curvature_1_m: [null, null, 49.54, -12.42, -30.14, -2.968, 13.4, 6.14, 8.079, -3.773, 3.625e-07, 3.773, -8.079, -6.14,
      -13.4, 2.968, 30.14, 12.42, -49.54, null, null, null, 36.26, -19.44, -35.9, -6.707, 5.368, 18.82, -0.2568, 6.843, 13.44,
      -1.558e-05, -13.44, -6.843, 0.2568, -18.82, -5.368, 6.707, 35.9, 19.44, -36.26, null, 34.67, -20.67, -37.35, -19.38,
      5.325, 8.123, 6.516, -1.929, 4.42, 9.659, -2.353e-05, -9.659, -4.42, 1.929, -6.516, -8.123, -5.325, 19.38, 37.35, 20.67,
      -34.67, -15.15, -36.7, -22.77, 10.32, 6.114, 9.138, -7.069, -4.648, 1.808, 5.182, -2.457e-05, -5.182, -1.808, 4.648,
      7.07, -9.138, -6.114, -10.32, 22.77, 36.7, 15.15, -32.12, -21.66, -8.51, 10.2, 6.888, 9.323, -9.292, -7.618, -1.163,
      1.576, -1.978e-05, -1.576, 1.163, 7.618, 9.292, -9.323, -6.888, -10.2, 8.51, 21.66, 32.12, -18.34, -6.877, 7.444, 7.285,
      6.2, 10.68, -10.49, -5.022, -3.663, -1.367, -1.025e-05, 1.367, 3.663, 5.022, 10.49, -10.68, -6.2, -7.285, -7.444, 6.877,
      18.34, -5.494, -1.901, 11.72, 5.432, 4.414, 9.095, -11.0, -7.176, -7.062, -2.772, 2.917e-06, 2.772, 7.062, 7.176, 11.0,
      -9.095, -4.414, -5.432, -11.72, 1.901, 5.494, 0.09913, 3.758, 10.01, 5.109, 2.054, 7.662, -10.35, -9.43, -9.766, -3.929,
      1.827e-05, 3.929, 9.766, 9.43, 10.35, -7.662, -2.054, -5.109, -10.01, -3.758, -0.09934, -1.084, 5.287, 9.516, 2.414,
      0.5569, 6.653, 0.1805, -14.31, -12.63, -4.887, 3.415e-05, 4.887, 12.63, 14.31, -0.1805, -6.654, -0.557, -2.414, -9.516,
      -5.287, 1.083, -1.503, 3.256, 7.037, 0.01373, -0.9578, 4.372, 14.89, -8.915, -5.637, -5.927, 4.887e-05, 5.927, 5.637,
      8.915, -14.89, -4.372, 0.9575, -0.01415, -7.038, -3.256, 1.503, -3.055, 0.5011, 4.908, -0.5424, -2.193, 3.473, 12.83,
      -12.13, -8.217, -4.486, 6.078e-05, 4.486, 8.217, 12.13, -12.83, -3.473, 2.192, 0.5418, -4.908, -0.5017, 3.054, -1.887,
      0.9467, 3.254, -1.343, -2.767, -0.08539, 10.16, -3.982, -7.951, -3.078, 6.809e-05, 3.078, 7.951, 3.982, -10.16, 0.08503,
      2.766, 1.342, -3.255, -0.9473, 1.887, -3.466, 0.384, 2.691, -2.303, -3.478, -1.633, 8.829, 7.939, -7.62, -4.378, 6.309e-05,
      4.379, 7.62, -7.939, -8.83, 1.632, 3.477, 2.302, -2.691, -0.3844, 3.465, -4.056, 0.2176, 2.392, -2.302, -3.158, -2.693,
      5.593, 4.991, 1.486, -3.67, 2.886e-05, 3.67, -1.486, -4.991, -5.593, 2.692, 3.158, 2.302, -2.391, -0.217, 4.056, -3.81,
      0.681, 2.344, -0.6128, -4.057, -3.333, 4.368, 1.826, -0.5138, -0.4413, -5.233e-05, 0.4411, 0.5135, -1.826, -4.368, 3.333,
      4.058, 0.6148, -2.341, -0.6781, 3.81, -3.509, 1.348, 3.533, 0.4837, -3.652, -4.915, 2.716, -0.307, -1.646, -1.106, -0.0001982,
      1.106, 1.646, 0.3065, -2.715, 4.917, 3.655, -0.4783, -3.526, -1.341, 3.51, -2.799, 2.356, 5.048, 2.203, -1.499, -3.178,
      1.527, -1.702, -2.321, -1.479, -0.0004265, 1.478, 2.32, 1.702, -1.526, 3.182, 1.506, -2.192, -5.094, -2.353, 2.802]
    speed_m_s: [0.002095, 0.001851, -0.0001043, -0.001711, -0.001281, 0.002895, 0.008641, 0.003136, 0.001058, 0.0004355, -0.001252,
      0.0004355, 0.001058, 0.003136, 0.008641, 0.002895, -0.001281, -0.001711, -0.0001043, 0.00185, 0.002095, 0.001566, 0.0003396,
      -0.001645, -0.002061, -0.002067, 0.005202, 0.0106, 2.305e-05, 0.001641, -0.0006213, 0.001117, -0.0006213, 0.001641,
      2.305e-05, 0.0106, 0.005202, -0.002067, -0.002061, -0.001645, 0.0003396, 0.001566, 0.0008103, -0.0007038, -0.001928,
      -0.003349, -0.0003996, 0.006681, 0.006413, -0.002586, 0.000325, -0.0005437, -0.000338, -0.0005437, 0.000325, -0.002586,
      0.006413, 0.006681, -0.0003996, -0.003349, -0.001928, -0.0007038, 0.0008103, -0.0004285, -0.0008507, -0.002378, -0.005801,
      0.0003969, 0.007335, 0.001348, -0.006442, -0.00203, -0.001567, -0.001233, -0.001567, -0.00203, -0.006442, 0.001348,
      0.007335, 0.0003969, -0.005801, -0.002378, -0.0008507, -0.0004285, -0.001144, -0.0009755, -0.002351, -0.00442, 0.0005047,
      0.007723, 0.001475, -0.01146, -0.005492, -0.003649, -0.003181, -0.003649, -0.005492, -0.01146, 0.001475, 0.007723, 0.0005047,
      -0.004419, -0.002351, -0.0009755, -0.001144, -0.001557, -0.0004892, -0.00329, -0.003327, 0.000452, 0.007275, 0.00305,
      -0.004352, -0.009787, -0.001847, -0.005809, -0.001847, -0.009787, -0.004352, 0.00305, 0.007275, 0.000452, -0.003327,
      -0.00329, -0.0004893, -0.001557, -0.001408, 0.0008621, -0.003736, -0.002794, 0.0005152, 0.006994, 0.006132, -0.004421,
      -0.01333, -0.007063, -0.006513, -0.007063, -0.01333, -0.004421, 0.006132, 0.006994, 0.0005153, -0.002794, -0.003736,
      0.0008621, -0.001408, 0.0001345, 0.001283, -0.003882, -0.002656, 0.0007421, 0.00666, 0.0147, -0.003372, -0.01209, -0.006981,
      -0.006429, -0.006981, -0.01209, -0.003372, 0.0147, 0.00666, 0.0007421, -0.002656, -0.003882, 0.001282, 0.0001345, 0.001466,
      0.001446, -0.004379, -0.001993, 0.0005663, 0.005667, 0.01009, 0.01274, -0.01433, -0.009952, -0.009764, -0.009952, -0.01433,
      0.01274, 0.01009, 0.005667, 0.0005662, -0.001993, -0.004379, 0.001446, 0.001466, 0.00222, 0.001863, -0.004009, -0.001392,
      0.0003114, 0.004778, 0.004316, 0.01187, 0.00809, -0.01562, -0.01604, -0.01562, 0.00809, 0.01187, 0.004316, 0.004778,
      0.0003114, -0.001392, -0.004009, 0.001863, 0.00222, 0.00253, 0.00215, -0.003052, -0.001413, -2.822e-05, 0.003279, 0.003242,
      0.008564, 0.008649, 0.00659, 0.006449, 0.00659, 0.008649, 0.008564, 0.003242, 0.003279, -2.833e-05, -0.001413, -0.003052,
      0.00215, 0.00253, 0.002466, 0.001862, -0.002432, -0.001391, -0.0007365, 0.002294, 0.00234, 0.003525, 0.007114, 0.007835,
      0.009307, 0.007835, 0.007114, 0.003525, 0.00234, 0.002293, -0.0007367, -0.001391, -0.002433, 0.001862, 0.002466, 0.002478,
      0.001618, -0.002251, -0.001284, -0.001373, 0.001196, 0.0007228, -0.0009599, 0.004248, 0.002541, 0.004518, 0.002541,
      0.004248, -0.0009599, 0.0007227, 0.001196, -0.001373, -0.001284, -0.002251, 0.001618, 0.002477, 0.002208, 0.001275,
      -0.002254, -0.001473, -0.002402, -9.959e-06, 3.386e-05, -0.001059, 0.001672, 0.000723, 0.0007959, 0.000723, 0.001672,
      -0.001059, 3.377e-05, -1.002e-05, -0.002402, -0.001472, -0.002253, 0.001275, 0.002208, 0.001941, 0.0007816, -0.002285,
      -0.002353, -0.002127, -0.001037, -0.0009702, -0.0003659, 0.001672, 0.002425, 0.009552, 0.002425, 0.001672, -0.000366,
      -0.0009702, -0.001037, -0.002126, -0.002352, -0.002284, 0.0007824, 0.001942, 0.001716, 0.0003061, -0.002714, -0.002711,
      -0.002358, -0.001412, -0.002317, 0.0003408, 0.001084, 0.001236, 0.00683, 0.001236, 0.001084, 0.0003407, -0.002317, -0.001412,
      -0.002357, -0.00271, -0.002712, 0.0003081, 0.001717, 0.001571, -8.601e-05, -0.003111, -0.002998, -0.003397, -0.001993,
      -0.00329, 0.002276, 0.001037, -0.0004934, 0.002541, -0.0004935, 0.001037, 0.002276, -0.00329, -0.001992, -0.003395,
      -0.002994, -0.003128, -8.02e-05, 0.00157]
