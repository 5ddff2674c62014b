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
  bias_v: [-250.0, -240.0, -230.0, -220.0, -210.0, -200.0, -190.0, -180.0, -170.0, -160.0, -150.0, -140.0, -130.0, -120.0,
    -110.0, -100.0, -90.0, -80.0, -70.0, -60.0, -50.0, -40.0, -30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0,
    70.0, 80.0, 90.0, 100.0, 110.0, 120.0, 130.0, 140.0, 150.0, 160.0, 170.0, 180.0, 190.0, 200.0, 210.0, 220.0, 230.0, 240.0,
    250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 1
  run_time_s: 137.8
  fit: grid resolution (robot_control.lookup_fit.grid_fit_options)
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.000113812, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -240.0, speed_m_s: 0.000132171, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -230.0, speed_m_s: 0.000270431, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -220.0, speed_m_s: 0.00033286, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -210.0, speed_m_s: 0.000500596, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.000700898, curvature_1_m: 91.5877, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -190.0, speed_m_s: 0.000919144, curvature_1_m: 88.0586, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -180.0, speed_m_s: 0.00184982, curvature_1_m: 42.7381, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -170.0, speed_m_s: 0.0031157, curvature_1_m: 20.6814, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -160.0, speed_m_s: 0.00468336, curvature_1_m: 11.4781, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.00633336, curvature_1_m: 11.6792, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -140.0, speed_m_s: 0.00737775, curvature_1_m: 21.0267, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -130.0, speed_m_s: 0.0113007, curvature_1_m: 34.3404, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -120.0, speed_m_s: 0.0153264, curvature_1_m: 40.5987, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -110.0, speed_m_s: 0.0186293, curvature_1_m: 44.7232, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0213241, curvature_1_m: 51.4758, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -90.0, speed_m_s: 0.0221277, curvature_1_m: 54.0102, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -80.0, speed_m_s: 0.0165304, curvature_1_m: 37.5635, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -70.0, speed_m_s: 0.0153737, curvature_1_m: 32.0619, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -60.0, speed_m_s: 0.0157154, curvature_1_m: 32.6495, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.0148938, curvature_1_m: 33.2433, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -40.0, speed_m_s: 0.0136336, curvature_1_m: 33.7253, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -30.0, speed_m_s: 0.0118924, curvature_1_m: 24.1964, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -20.0, speed_m_s: 0.0140639, curvature_1_m: 9.08937, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -10.0, speed_m_s: 0.0131159, curvature_1_m: 5.99853, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.0125425, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 10.0, speed_m_s: 0.0131159, curvature_1_m: -5.99853, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 20.0, speed_m_s: 0.0140639, curvature_1_m: -9.08937, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 30.0, speed_m_s: 0.0118924, curvature_1_m: -24.1964, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 40.0, speed_m_s: 0.0136336, curvature_1_m: -33.7253, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.0148938, curvature_1_m: -33.2433, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 60.0, speed_m_s: 0.0157154, curvature_1_m: -32.6495, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 70.0, speed_m_s: 0.0153737, curvature_1_m: -32.0619, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 80.0, speed_m_s: 0.0165304, curvature_1_m: -37.5635, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 90.0, speed_m_s: 0.0221277, curvature_1_m: -54.0102, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0213241, curvature_1_m: -51.4758, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 110.0, speed_m_s: 0.0186293, curvature_1_m: -44.7232, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 120.0, speed_m_s: 0.0153264, curvature_1_m: -40.5987, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 130.0, speed_m_s: 0.0113007, curvature_1_m: -34.3404, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 140.0, speed_m_s: 0.00737775, curvature_1_m: -21.0267, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.00633336, curvature_1_m: -11.6792, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 160.0, speed_m_s: 0.00468336, curvature_1_m: -11.4781, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 170.0, speed_m_s: 0.0031157, curvature_1_m: -20.6814, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 180.0, speed_m_s: 0.00184982, curvature_1_m: -42.7381, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 190.0, speed_m_s: 0.000919144, curvature_1_m: -88.0586, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.000700898, curvature_1_m: -91.5877, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 210.0, speed_m_s: 0.000500596, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 220.0, speed_m_s: 0.00033286, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 230.0, speed_m_s: 0.000270431, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 240.0, speed_m_s: 0.000132171, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.000113812, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.000382741, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -240.0, speed_m_s: 0.00069506, curvature_1_m: 90.9677, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -230.0, speed_m_s: 0.000996201, curvature_1_m: 89.3067, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -220.0, speed_m_s: 0.00107772, curvature_1_m: 87.2304, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -210.0, speed_m_s: 0.00166474, curvature_1_m: 60.4516, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.0026327, curvature_1_m: 33.8224, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -190.0, speed_m_s: 0.0039562, curvature_1_m: 20.237, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -180.0, speed_m_s: 0.00555744, curvature_1_m: 16.2074, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -170.0, speed_m_s: 0.00725317, curvature_1_m: 18.884, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -160.0, speed_m_s: 0.00821762, curvature_1_m: 29.361, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0103271, curvature_1_m: 43.5955, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -140.0, speed_m_s: 0.0146846, curvature_1_m: 50.4038, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -130.0, speed_m_s: 0.0185795, curvature_1_m: 52.2138, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -120.0, speed_m_s: 0.0224037, curvature_1_m: 53.2205, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -110.0, speed_m_s: 0.0257486, curvature_1_m: 58.0673, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0273509, curvature_1_m: 60.4221, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -90.0, speed_m_s: 0.0210179, curvature_1_m: 41.4517, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -80.0, speed_m_s: 0.0193589, curvature_1_m: 39.7453, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -70.0, speed_m_s: 0.017486, curvature_1_m: 33.1188, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -60.0, speed_m_s: 0.0179812, curvature_1_m: 32.3591, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0173968, curvature_1_m: 31.3226, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -40.0, speed_m_s: 0.0164376, curvature_1_m: 30.4069, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -30.0, speed_m_s: 0.0151352, curvature_1_m: 28.6246, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -20.0, speed_m_s: 0.01594, curvature_1_m: 3.211, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -10.0, speed_m_s: 0.0158346, curvature_1_m: 0.855798, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.0157705, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 10.0, speed_m_s: 0.0158346, curvature_1_m: -0.855798, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 20.0, speed_m_s: 0.01594, curvature_1_m: -3.211, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 30.0, speed_m_s: 0.0151352, curvature_1_m: -28.6246, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 40.0, speed_m_s: 0.0164376, curvature_1_m: -30.4069, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0173968, curvature_1_m: -31.3226, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 60.0, speed_m_s: 0.0179812, curvature_1_m: -32.3591, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 70.0, speed_m_s: 0.017486, curvature_1_m: -33.1188, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 80.0, speed_m_s: 0.0193589, curvature_1_m: -39.7453, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 90.0, speed_m_s: 0.0210179, curvature_1_m: -41.4517, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0273509, curvature_1_m: -60.4221, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 110.0, speed_m_s: 0.0257486, curvature_1_m: -58.0673, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 120.0, speed_m_s: 0.0224037, curvature_1_m: -53.2205, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 130.0, speed_m_s: 0.0185795, curvature_1_m: -52.2138, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 140.0, speed_m_s: 0.0146846, curvature_1_m: -50.4038, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0103271, curvature_1_m: -43.5955, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 160.0, speed_m_s: 0.00821762, curvature_1_m: -29.361, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 170.0, speed_m_s: 0.00725317, curvature_1_m: -18.884, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 180.0, speed_m_s: 0.00555744, curvature_1_m: -16.2074, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 190.0, speed_m_s: 0.0039562, curvature_1_m: -20.237, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.0026327, curvature_1_m: -33.8224, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 210.0, speed_m_s: 0.00166474, curvature_1_m: -60.4516, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 220.0, speed_m_s: 0.00107772, curvature_1_m: -87.2304, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 230.0, speed_m_s: 0.000996201, curvature_1_m: -89.3067, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 240.0, speed_m_s: 0.00069506, curvature_1_m: -90.9677, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.000382741, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00126388, curvature_1_m: 98.7817, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -240.0, speed_m_s: 0.00146335, curvature_1_m: 83.513, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -230.0, speed_m_s: 0.00210555, curvature_1_m: 52.6912, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -220.0, speed_m_s: 0.00305265, curvature_1_m: 35.5721, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -210.0, speed_m_s: 0.00436359, curvature_1_m: 25.5518, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.00591903, curvature_1_m: 25.5646, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -190.0, speed_m_s: 0.00755266, curvature_1_m: 28.9312, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -180.0, speed_m_s: 0.00866434, curvature_1_m: 41.6365, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -170.0, speed_m_s: 0.00924675, curvature_1_m: 52.5242, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -160.0, speed_m_s: 0.0126892, curvature_1_m: 62.2299, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0170849, curvature_1_m: 62.5329, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -140.0, speed_m_s: 0.0212056, curvature_1_m: 61.1066, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -130.0, speed_m_s: 0.0252221, curvature_1_m: 60.2079, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -120.0, speed_m_s: 0.0291061, curvature_1_m: 61.6471, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -110.0, speed_m_s: 0.0322663, curvature_1_m: 64.1208, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.028419, curvature_1_m: 50.4542, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -90.0, speed_m_s: 0.0226689, curvature_1_m: 34.7062, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -80.0, speed_m_s: 0.0226717, curvature_1_m: 38.0357, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -70.0, speed_m_s: 0.019783, curvature_1_m: 31.4001, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -60.0, speed_m_s: 0.0205201, curvature_1_m: 29.9537, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0202767, curvature_1_m: 27.8914, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -40.0, speed_m_s: 0.019733, curvature_1_m: 25.7323, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -30.0, speed_m_s: 0.0185439, curvature_1_m: 23.5596, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -20.0, speed_m_s: 0.0178677, curvature_1_m: 18.6516, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -10.0, speed_m_s: 0.0177079, curvature_1_m: 10.6023, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0179227, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 10.0, speed_m_s: 0.0177079, curvature_1_m: -10.6023, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 20.0, speed_m_s: 0.0178677, curvature_1_m: -18.6516, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 30.0, speed_m_s: 0.0185439, curvature_1_m: -23.5596, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 40.0, speed_m_s: 0.019733, curvature_1_m: -25.7323, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0202767, curvature_1_m: -27.8914, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 60.0, speed_m_s: 0.0205201, curvature_1_m: -29.9537, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 70.0, speed_m_s: 0.019783, curvature_1_m: -31.4001, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 80.0, speed_m_s: 0.0226717, curvature_1_m: -38.0357, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 90.0, speed_m_s: 0.0226689, curvature_1_m: -34.7062, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.028419, curvature_1_m: -50.4542, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 110.0, speed_m_s: 0.0322663, curvature_1_m: -64.1208, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 120.0, speed_m_s: 0.0291061, curvature_1_m: -61.6471, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 130.0, speed_m_s: 0.0252221, curvature_1_m: -60.2079, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 140.0, speed_m_s: 0.0212056, curvature_1_m: -61.1066, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0170849, curvature_1_m: -62.5329, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 160.0, speed_m_s: 0.0126892, curvature_1_m: -62.2299, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 170.0, speed_m_s: 0.00924675, curvature_1_m: -52.5242, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 180.0, speed_m_s: 0.00866434, curvature_1_m: -41.6365, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 190.0, speed_m_s: 0.00755266, curvature_1_m: -28.9312, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.00591903, curvature_1_m: -25.5646, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 210.0, speed_m_s: 0.00436359, curvature_1_m: -25.5518, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 220.0, speed_m_s: 0.00305265, curvature_1_m: -35.5721, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 230.0, speed_m_s: 0.00210555, curvature_1_m: -52.6912, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 240.0, speed_m_s: 0.00146335, curvature_1_m: -83.513, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00126388, curvature_1_m: -98.7817, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00232581, curvature_1_m: 57.4736, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -240.0, speed_m_s: 0.00321502, curvature_1_m: 42.2075, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -230.0, speed_m_s: 0.00445997, curvature_1_m: 35.7667, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -220.0, speed_m_s: 0.00596264, curvature_1_m: 36.8414, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -210.0, speed_m_s: 0.00746725, curvature_1_m: 41.892, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.00908783, curvature_1_m: 48.3683, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -190.0, speed_m_s: 0.010781, curvature_1_m: 53.204, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -180.0, speed_m_s: 0.0108516, curvature_1_m: 74.4452, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -170.0, speed_m_s: 0.0140273, curvature_1_m: 76.6599, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -160.0, speed_m_s: 0.0187967, curvature_1_m: 72.6377, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0231733, curvature_1_m: 68.8612, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -140.0, speed_m_s: 0.0273816, curvature_1_m: 66.9124, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -130.0, speed_m_s: 0.0317307, curvature_1_m: 64.4652, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -120.0, speed_m_s: 0.0359706, curvature_1_m: 65.823, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -110.0, speed_m_s: 0.0386093, curvature_1_m: 67.5661, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0295275, curvature_1_m: 38.3012, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -90.0, speed_m_s: 0.026958, curvature_1_m: 32.0093, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -80.0, speed_m_s: 0.0268332, curvature_1_m: 34.7396, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -70.0, speed_m_s: 0.0223249, curvature_1_m: 28.248, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -60.0, speed_m_s: 0.0235228, curvature_1_m: 26.3302, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0239722, curvature_1_m: 24.105, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -40.0, speed_m_s: 0.0235966, curvature_1_m: 21.2347, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -30.0, speed_m_s: 0.0232832, curvature_1_m: 17.9881, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -20.0, speed_m_s: 0.0228877, curvature_1_m: 13.5428, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -10.0, speed_m_s: 0.0230121, curvature_1_m: 6.63079, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0228985, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 10.0, speed_m_s: 0.0230121, curvature_1_m: -6.63079, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 20.0, speed_m_s: 0.0228877, curvature_1_m: -13.5428, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 30.0, speed_m_s: 0.0232832, curvature_1_m: -17.9881, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 40.0, speed_m_s: 0.0235966, curvature_1_m: -21.2347, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0239722, curvature_1_m: -24.105, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 60.0, speed_m_s: 0.0235228, curvature_1_m: -26.3302, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 70.0, speed_m_s: 0.0223249, curvature_1_m: -28.248, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 80.0, speed_m_s: 0.0268332, curvature_1_m: -34.7396, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 90.0, speed_m_s: 0.026958, curvature_1_m: -32.0093, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0295275, curvature_1_m: -38.3012, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 110.0, speed_m_s: 0.0386093, curvature_1_m: -67.5661, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 120.0, speed_m_s: 0.0359706, curvature_1_m: -65.823, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 130.0, speed_m_s: 0.0317307, curvature_1_m: -64.4652, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 140.0, speed_m_s: 0.0273816, curvature_1_m: -66.9124, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0231733, curvature_1_m: -68.8612, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 160.0, speed_m_s: 0.0187967, curvature_1_m: -72.6377, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 170.0, speed_m_s: 0.0140273, curvature_1_m: -76.6599, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 180.0, speed_m_s: 0.0108516, curvature_1_m: -74.4452, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 190.0, speed_m_s: 0.010781, curvature_1_m: -53.204, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.00908783, curvature_1_m: -48.3683, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 210.0, speed_m_s: 0.00746725, curvature_1_m: -41.892, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 220.0, speed_m_s: 0.00596264, curvature_1_m: -36.8414, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 230.0, speed_m_s: 0.00445997, curvature_1_m: -35.7667, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 240.0, speed_m_s: 0.00321502, curvature_1_m: -42.2075, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00232581, curvature_1_m: -57.4736, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.00439894, curvature_1_m: 47.908, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -240.0, speed_m_s: 0.0058058, curvature_1_m: 49.8712, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -230.0, speed_m_s: 0.00727312, curvature_1_m: 54.1598, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -220.0, speed_m_s: 0.00890085, curvature_1_m: 60.4651, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -210.0, speed_m_s: 0.0106737, curvature_1_m: 64.2845, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0127349, curvature_1_m: 69.5594, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -190.0, speed_m_s: 0.0130053, curvature_1_m: 85.2374, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -180.0, speed_m_s: 0.0146992, curvature_1_m: 89.403, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -170.0, speed_m_s: 0.0199703, curvature_1_m: 81.5106, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -160.0, speed_m_s: 0.0244386, curvature_1_m: 76.5731, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0286633, curvature_1_m: 74.0224, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -140.0, speed_m_s: 0.0330571, curvature_1_m: 70.9304, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -130.0, speed_m_s: 0.0378646, curvature_1_m: 67.0519, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -120.0, speed_m_s: 0.0424849, curvature_1_m: 70.0315, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -110.0, speed_m_s: 0.04464, curvature_1_m: 69.6773, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0364831, curvature_1_m: 36.8845, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -90.0, speed_m_s: 0.0315042, curvature_1_m: 29.7431, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -80.0, speed_m_s: 0.0316124, curvature_1_m: 31.5771, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -70.0, speed_m_s: 0.02485, curvature_1_m: 24.6733, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -60.0, speed_m_s: 0.0268474, curvature_1_m: 22.467, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0279944, curvature_1_m: 19.9495, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -40.0, speed_m_s: 0.0288239, curvature_1_m: 16.8915, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -30.0, speed_m_s: 0.0284762, curvature_1_m: 13.5484, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -20.0, speed_m_s: 0.0287138, curvature_1_m: 9.07909, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -10.0, speed_m_s: 0.0285888, curvature_1_m: 4.56953, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0286028, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 10.0, speed_m_s: 0.0285888, curvature_1_m: -4.56953, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 20.0, speed_m_s: 0.0287138, curvature_1_m: -9.07909, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 30.0, speed_m_s: 0.0284762, curvature_1_m: -13.5484, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 40.0, speed_m_s: 0.0288239, curvature_1_m: -16.8915, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0279944, curvature_1_m: -19.9495, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 60.0, speed_m_s: 0.0268474, curvature_1_m: -22.467, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 70.0, speed_m_s: 0.02485, curvature_1_m: -24.6733, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 80.0, speed_m_s: 0.0316124, curvature_1_m: -31.5771, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 90.0, speed_m_s: 0.0315042, curvature_1_m: -29.7431, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0364831, curvature_1_m: -36.8845, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 110.0, speed_m_s: 0.04464, curvature_1_m: -69.6773, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 120.0, speed_m_s: 0.0424849, curvature_1_m: -70.0315, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 130.0, speed_m_s: 0.0378646, curvature_1_m: -67.0519, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 140.0, speed_m_s: 0.0330571, curvature_1_m: -70.9304, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0286633, curvature_1_m: -74.0224, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 160.0, speed_m_s: 0.0244386, curvature_1_m: -76.5731, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 170.0, speed_m_s: 0.0199703, curvature_1_m: -81.5106, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 180.0, speed_m_s: 0.0146992, curvature_1_m: -89.403, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 190.0, speed_m_s: 0.0130053, curvature_1_m: -85.2374, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0127349, curvature_1_m: -69.5594, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 210.0, speed_m_s: 0.0106737, curvature_1_m: -64.2845, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 220.0, speed_m_s: 0.00890085, curvature_1_m: -60.4651, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 230.0, speed_m_s: 0.00727312, curvature_1_m: -54.1598, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 240.0, speed_m_s: 0.0058058, curvature_1_m: -49.8712, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.00439894, curvature_1_m: -47.908, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.00708834, curvature_1_m: 68.0998, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -240.0, speed_m_s: 0.00864648, curvature_1_m: 73.7203, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -230.0, speed_m_s: 0.0104851, curvature_1_m: 76.3193, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -220.0, speed_m_s: 0.0126789, curvature_1_m: 79.9138, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -210.0, speed_m_s: 0.0148292, curvature_1_m: 80.6451, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0153687, curvature_1_m: 91.3023, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -190.0, speed_m_s: 0.0159738, curvature_1_m: 97.2111, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -180.0, speed_m_s: 0.0205315, curvature_1_m: 90.2454, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -170.0, speed_m_s: 0.0252854, curvature_1_m: 83.6831, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -160.0, speed_m_s: 0.0293809, curvature_1_m: 80.9907, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0339725, curvature_1_m: 76.7835, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -140.0, speed_m_s: 0.0391462, curvature_1_m: 71.7431, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -130.0, speed_m_s: 0.0437696, curvature_1_m: 67.9668, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -120.0, speed_m_s: 0.048547, curvature_1_m: 71.4513, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -110.0, speed_m_s: 0.0509519, curvature_1_m: 69.1361, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0452763, curvature_1_m: 36.1485, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -90.0, speed_m_s: 0.0369302, curvature_1_m: 26.7391, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -80.0, speed_m_s: 0.0378414, curvature_1_m: 28.2035, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -70.0, speed_m_s: 0.0276184, curvature_1_m: 21.0511, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -60.0, speed_m_s: 0.0304515, curvature_1_m: 18.7693, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0321982, curvature_1_m: 16.4129, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -40.0, speed_m_s: 0.0333721, curvature_1_m: 13.5266, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -30.0, speed_m_s: 0.034242, curvature_1_m: 10.0323, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -20.0, speed_m_s: 0.0394598, curvature_1_m: 6.19252, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -10.0, speed_m_s: 0.0348771, curvature_1_m: 3.29661, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0349239, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 10.0, speed_m_s: 0.0348771, curvature_1_m: -3.29661, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 20.0, speed_m_s: 0.0394598, curvature_1_m: -6.19252, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 30.0, speed_m_s: 0.034242, curvature_1_m: -10.0323, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 40.0, speed_m_s: 0.0333721, curvature_1_m: -13.5266, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0321982, curvature_1_m: -16.4129, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 60.0, speed_m_s: 0.0304515, curvature_1_m: -18.7693, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 70.0, speed_m_s: 0.0276184, curvature_1_m: -21.0511, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 80.0, speed_m_s: 0.0378414, curvature_1_m: -28.2035, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 90.0, speed_m_s: 0.0369302, curvature_1_m: -26.7391, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0452763, curvature_1_m: -36.1485, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 110.0, speed_m_s: 0.0509519, curvature_1_m: -69.1361, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 120.0, speed_m_s: 0.048547, curvature_1_m: -71.4513, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 130.0, speed_m_s: 0.0437696, curvature_1_m: -67.9668, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 140.0, speed_m_s: 0.0391462, curvature_1_m: -71.7431, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0339725, curvature_1_m: -76.7835, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 160.0, speed_m_s: 0.0293809, curvature_1_m: -80.9907, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 170.0, speed_m_s: 0.0252854, curvature_1_m: -83.6831, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 180.0, speed_m_s: 0.0205315, curvature_1_m: -90.2454, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 190.0, speed_m_s: 0.0159738, curvature_1_m: -97.2111, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0153687, curvature_1_m: -91.3023, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 210.0, speed_m_s: 0.0148292, curvature_1_m: -80.6451, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 220.0, speed_m_s: 0.0126789, curvature_1_m: -79.9138, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 230.0, speed_m_s: 0.0104851, curvature_1_m: -76.3193, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 240.0, speed_m_s: 0.00864648, curvature_1_m: -73.7203, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.00708834, curvature_1_m: -68.0998, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0104834, curvature_1_m: 86.4777, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -240.0, speed_m_s: 0.012811, curvature_1_m: 88.7785, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -230.0, speed_m_s: 0.0149117, curvature_1_m: 89.4011, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -220.0, speed_m_s: 0.01665, curvature_1_m: 92.1696, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -210.0, speed_m_s: 0.0179779, curvature_1_m: 93.937, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0184045, curvature_1_m: 100.363, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -190.0, speed_m_s: 0.0200772, curvature_1_m: 100.044, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -180.0, speed_m_s: 0.0256508, curvature_1_m: 90.6522, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -170.0, speed_m_s: 0.0299361, curvature_1_m: 86.6172, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -160.0, speed_m_s: 0.0347886, curvature_1_m: 81.433, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0392715, curvature_1_m: 77.7127, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -140.0, speed_m_s: 0.0441619, curvature_1_m: 73.1093, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -130.0, speed_m_s: 0.0497068, curvature_1_m: 68.2852, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -120.0, speed_m_s: 0.0546084, curvature_1_m: 70.0396, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -110.0, speed_m_s: 0.0565477, curvature_1_m: 70.3808, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0557111, curvature_1_m: 36.0157, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -90.0, speed_m_s: 0.0445431, curvature_1_m: 25.4112, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -80.0, speed_m_s: 0.0460057, curvature_1_m: 25.7825, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -70.0, speed_m_s: 0.0474496, curvature_1_m: 24.8111, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -60.0, speed_m_s: 0.0351639, curvature_1_m: 14.6523, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0377657, curvature_1_m: 12.2728, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -40.0, speed_m_s: 0.0397895, curvature_1_m: 9.48559, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -30.0, speed_m_s: 0.0433506, curvature_1_m: 6.80482, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -20.0, speed_m_s: 0.0437397, curvature_1_m: 4.71245, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -10.0, speed_m_s: 0.0439033, curvature_1_m: 2.39812, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.044001, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 10.0, speed_m_s: 0.0439033, curvature_1_m: -2.39812, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 20.0, speed_m_s: 0.0437397, curvature_1_m: -4.71245, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 30.0, speed_m_s: 0.0433506, curvature_1_m: -6.80482, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 40.0, speed_m_s: 0.0397895, curvature_1_m: -9.48559, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0377657, curvature_1_m: -12.2728, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 60.0, speed_m_s: 0.0351639, curvature_1_m: -14.6523, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 70.0, speed_m_s: 0.0474496, curvature_1_m: -24.8111, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 80.0, speed_m_s: 0.0460057, curvature_1_m: -25.7825, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 90.0, speed_m_s: 0.0445431, curvature_1_m: -25.4112, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0557111, curvature_1_m: -36.0157, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 110.0, speed_m_s: 0.0565477, curvature_1_m: -70.3808, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 120.0, speed_m_s: 0.0546084, curvature_1_m: -70.0396, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 130.0, speed_m_s: 0.0497068, curvature_1_m: -68.2852, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 140.0, speed_m_s: 0.0441619, curvature_1_m: -73.1093, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0392715, curvature_1_m: -77.7127, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 160.0, speed_m_s: 0.0347886, curvature_1_m: -81.433, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 170.0, speed_m_s: 0.0299361, curvature_1_m: -86.6172, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 180.0, speed_m_s: 0.0256508, curvature_1_m: -90.6522, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 190.0, speed_m_s: 0.0200772, curvature_1_m: -100.044, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0184045, curvature_1_m: -100.363, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 210.0, speed_m_s: 0.0179779, curvature_1_m: -93.937, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 220.0, speed_m_s: 0.01665, curvature_1_m: -92.1696, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 230.0, speed_m_s: 0.0149117, curvature_1_m: -89.4011, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 240.0, speed_m_s: 0.012811, curvature_1_m: -88.7785, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0104834, curvature_1_m: -86.4777, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0153373, curvature_1_m: 96.7801, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -240.0, speed_m_s: 0.0173857, curvature_1_m: 95.9577, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -230.0, speed_m_s: 0.0191963, curvature_1_m: 95.4366, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -220.0, speed_m_s: 0.0206516, curvature_1_m: 95.862, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -210.0, speed_m_s: 0.0210759, curvature_1_m: 100.463, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0216376, curvature_1_m: 102.52, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -190.0, speed_m_s: 0.0254202, curvature_1_m: 97.474, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -180.0, speed_m_s: 0.0300988, curvature_1_m: 92.2104, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -170.0, speed_m_s: 0.0346078, curvature_1_m: 87.7916, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -160.0, speed_m_s: 0.0390634, curvature_1_m: 83.5489, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0445639, curvature_1_m: 77.4402, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -140.0, speed_m_s: 0.0493204, curvature_1_m: 73.346, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -130.0, speed_m_s: 0.0552384, curvature_1_m: 68.662, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -120.0, speed_m_s: 0.0599259, curvature_1_m: 71.0952, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -110.0, speed_m_s: 0.0624488, curvature_1_m: 69.728, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0716441, curvature_1_m: 37.0536, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -90.0, speed_m_s: 0.0528254, curvature_1_m: 24.144, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -80.0, speed_m_s: 0.0549476, curvature_1_m: 23.8126, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -70.0, speed_m_s: 0.0573584, curvature_1_m: 22.2638, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -60.0, speed_m_s: 0.0446115, curvature_1_m: 11.3099, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0485057, curvature_1_m: 9.16416, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -40.0, speed_m_s: 0.0519429, curvature_1_m: 6.72593, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -30.0, speed_m_s: 0.0534935, curvature_1_m: 4.99526, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -20.0, speed_m_s: 0.0540936, curvature_1_m: 3.48722, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -10.0, speed_m_s: 0.0543493, curvature_1_m: 1.80055, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0544452, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 10.0, speed_m_s: 0.0543493, curvature_1_m: -1.80055, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 20.0, speed_m_s: 0.0540936, curvature_1_m: -3.48722, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 30.0, speed_m_s: 0.0534935, curvature_1_m: -4.99526, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 40.0, speed_m_s: 0.0519429, curvature_1_m: -6.72593, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0485057, curvature_1_m: -9.16416, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 60.0, speed_m_s: 0.0446115, curvature_1_m: -11.3099, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 70.0, speed_m_s: 0.0573584, curvature_1_m: -22.2638, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 80.0, speed_m_s: 0.0549476, curvature_1_m: -23.8126, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 90.0, speed_m_s: 0.0528254, curvature_1_m: -24.144, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0716441, curvature_1_m: -37.0536, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 110.0, speed_m_s: 0.0624488, curvature_1_m: -69.728, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 120.0, speed_m_s: 0.0599259, curvature_1_m: -71.0952, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 130.0, speed_m_s: 0.0552384, curvature_1_m: -68.662, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 140.0, speed_m_s: 0.0493204, curvature_1_m: -73.346, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0445639, curvature_1_m: -77.4402, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 160.0, speed_m_s: 0.0390634, curvature_1_m: -83.5489, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 170.0, speed_m_s: 0.0346078, curvature_1_m: -87.7916, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 180.0, speed_m_s: 0.0300988, curvature_1_m: -92.2104, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 190.0, speed_m_s: 0.0254202, curvature_1_m: -97.474, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0216376, curvature_1_m: -102.52, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 210.0, speed_m_s: 0.0210759, curvature_1_m: -100.463, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 220.0, speed_m_s: 0.0206516, curvature_1_m: -95.862, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 230.0, speed_m_s: 0.0191963, curvature_1_m: -95.4366, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 240.0, speed_m_s: 0.0173857, curvature_1_m: -95.9577, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0153373, curvature_1_m: -96.7801, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0200221, curvature_1_m: 99.5311, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -240.0, speed_m_s: 0.0218376, curvature_1_m: 99.1887, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -230.0, speed_m_s: 0.0222245, curvature_1_m: 105.11, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -220.0, speed_m_s: 0.0234702, curvature_1_m: 102.609, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -210.0, speed_m_s: 0.0243197, curvature_1_m: 102.366, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0244271, curvature_1_m: 105.037, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -190.0, speed_m_s: 0.0298422, curvature_1_m: 97.6135, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -180.0, speed_m_s: 0.0342602, curvature_1_m: 93.3353, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -170.0, speed_m_s: 0.039296, curvature_1_m: 87.2788, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -160.0, speed_m_s: 0.0435343, curvature_1_m: 83.7214, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0492784, curvature_1_m: 77.4454, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -140.0, speed_m_s: 0.0542576, curvature_1_m: 72.9822, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -130.0, speed_m_s: 0.0607846, curvature_1_m: 67.2246, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -120.0, speed_m_s: 0.0654827, curvature_1_m: 70.8267, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -110.0, speed_m_s: 0.0681589, curvature_1_m: 68.8909, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0743559, curvature_1_m: 47.9898, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -90.0, speed_m_s: 0.0800862, curvature_1_m: 30.974, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -80.0, speed_m_s: 0.0804195, curvature_1_m: 18.3711, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -70.0, speed_m_s: 0.0685736, curvature_1_m: 20.4718, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -60.0, speed_m_s: 0.071573, curvature_1_m: 18.0328, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0560645, curvature_1_m: 6.20929, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -40.0, speed_m_s: 0.0594646, curvature_1_m: 4.74538, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -30.0, speed_m_s: 0.0609069, curvature_1_m: 3.77764, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -20.0, speed_m_s: 0.0617614, curvature_1_m: 2.66636, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -10.0, speed_m_s: 0.0620335, curvature_1_m: 1.40826, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0619348, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 10.0, speed_m_s: 0.0620335, curvature_1_m: -1.40826, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 20.0, speed_m_s: 0.0617614, curvature_1_m: -2.66636, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 30.0, speed_m_s: 0.0609069, curvature_1_m: -3.77764, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 40.0, speed_m_s: 0.0594646, curvature_1_m: -4.74538, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0560645, curvature_1_m: -6.20929, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 60.0, speed_m_s: 0.071573, curvature_1_m: -18.0328, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 70.0, speed_m_s: 0.0685736, curvature_1_m: -20.4718, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 80.0, speed_m_s: 0.0804195, curvature_1_m: -18.3711, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 90.0, speed_m_s: 0.0800862, curvature_1_m: -30.974, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0743559, curvature_1_m: -47.9898, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 110.0, speed_m_s: 0.0681589, curvature_1_m: -68.8909, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 120.0, speed_m_s: 0.0654827, curvature_1_m: -70.8267, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 130.0, speed_m_s: 0.0607846, curvature_1_m: -67.2246, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 140.0, speed_m_s: 0.0542576, curvature_1_m: -72.9822, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0492784, curvature_1_m: -77.4454, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 160.0, speed_m_s: 0.0435343, curvature_1_m: -83.7214, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 170.0, speed_m_s: 0.039296, curvature_1_m: -87.2788, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 180.0, speed_m_s: 0.0342602, curvature_1_m: -93.3353, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 190.0, speed_m_s: 0.0298422, curvature_1_m: -97.6135, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0244271, curvature_1_m: -105.037, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 210.0, speed_m_s: 0.0243197, curvature_1_m: -102.366, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 220.0, speed_m_s: 0.0234702, curvature_1_m: -102.609, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 230.0, speed_m_s: 0.0222245, curvature_1_m: -105.11, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 240.0, speed_m_s: 0.0218376, curvature_1_m: -99.1887, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0200221, curvature_1_m: -99.5311, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0241484, curvature_1_m: 102.313, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -240.0, speed_m_s: 0.0249022, curvature_1_m: 104.573, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -230.0, speed_m_s: 0.0257338, curvature_1_m: 105.468, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -220.0, speed_m_s: 0.0270275, curvature_1_m: 102.101, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -210.0, speed_m_s: 0.027167, curvature_1_m: 104.491, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0280019, curvature_1_m: 104.775, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -190.0, speed_m_s: 0.0338197, curvature_1_m: 97.972, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -180.0, speed_m_s: 0.0381627, curvature_1_m: 93.9414, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -170.0, speed_m_s: 0.0431459, curvature_1_m: 87.9192, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -160.0, speed_m_s: 0.047818, curvature_1_m: 83.3391, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0537345, curvature_1_m: 76.888, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -140.0, speed_m_s: 0.0589058, curvature_1_m: 72.1905, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -130.0, speed_m_s: 0.065671, curvature_1_m: 66.3237, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -120.0, speed_m_s: 0.0709788, curvature_1_m: 69.1185, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -110.0, speed_m_s: 0.0737872, curvature_1_m: 67.1359, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0758164, curvature_1_m: 63.0913, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -90.0, speed_m_s: 0.0847438, curvature_1_m: 33.6253, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -80.0, speed_m_s: 0.0879635, curvature_1_m: 25.0951, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -70.0, speed_m_s: 0.0884452, curvature_1_m: 18.7806, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -60.0, speed_m_s: 0.0890084, curvature_1_m: 11.6622, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0884941, curvature_1_m: 13.385, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -40.0, speed_m_s: 0.0915489, curvature_1_m: 10.751, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -30.0, speed_m_s: 0.0661296, curvature_1_m: 2.60036, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -20.0, speed_m_s: 0.0669149, curvature_1_m: 1.84607, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -10.0, speed_m_s: 0.067005, curvature_1_m: 0.952357, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.06683, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 10.0, speed_m_s: 0.067005, curvature_1_m: -0.952357, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 20.0, speed_m_s: 0.0669149, curvature_1_m: -1.84607, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 30.0, speed_m_s: 0.0661296, curvature_1_m: -2.60036, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 40.0, speed_m_s: 0.0915489, curvature_1_m: -10.751, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0884941, curvature_1_m: -13.385, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 60.0, speed_m_s: 0.0890084, curvature_1_m: -11.6622, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 70.0, speed_m_s: 0.0884452, curvature_1_m: -18.7806, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 80.0, speed_m_s: 0.0879635, curvature_1_m: -25.0951, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 90.0, speed_m_s: 0.0847438, curvature_1_m: -33.6253, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0758164, curvature_1_m: -63.0913, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 110.0, speed_m_s: 0.0737872, curvature_1_m: -67.1359, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 120.0, speed_m_s: 0.0709788, curvature_1_m: -69.1185, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 130.0, speed_m_s: 0.065671, curvature_1_m: -66.3237, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 140.0, speed_m_s: 0.0589058, curvature_1_m: -72.1905, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0537345, curvature_1_m: -76.888, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 160.0, speed_m_s: 0.047818, curvature_1_m: -83.3391, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 170.0, speed_m_s: 0.0431459, curvature_1_m: -87.9192, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 180.0, speed_m_s: 0.0381627, curvature_1_m: -93.9414, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 190.0, speed_m_s: 0.0338197, curvature_1_m: -97.972, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0280019, curvature_1_m: -104.775, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 210.0, speed_m_s: 0.027167, curvature_1_m: -104.491, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 220.0, speed_m_s: 0.0270275, curvature_1_m: -102.101, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 230.0, speed_m_s: 0.0257338, curvature_1_m: -105.468, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 240.0, speed_m_s: 0.0249022, curvature_1_m: -104.573, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0241484, curvature_1_m: -102.313, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0278282, curvature_1_m: 103.276, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -240.0, speed_m_s: 0.0282639, curvature_1_m: 106.412, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -230.0, speed_m_s: 0.0288894, curvature_1_m: 106.453, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -220.0, speed_m_s: 0.0292778, curvature_1_m: 107.23, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -210.0, speed_m_s: 0.0298622, curvature_1_m: 105.943, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0320915, curvature_1_m: 104.128, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -190.0, speed_m_s: 0.0373319, curvature_1_m: 98.7024, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -180.0, speed_m_s: 0.0423968, curvature_1_m: 92.2722, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -170.0, speed_m_s: 0.0471239, curvature_1_m: 87.3409, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -160.0, speed_m_s: 0.05197, curvature_1_m: 82.3312, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0579222, curvature_1_m: 76.1059, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -140.0, speed_m_s: 0.0631769, curvature_1_m: 71.3211, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -130.0, speed_m_s: 0.0695401, curvature_1_m: 65.6663, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -120.0, speed_m_s: 0.0750119, curvature_1_m: 68.4607, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -110.0, speed_m_s: 0.0793909, curvature_1_m: 65.3666, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0818526, curvature_1_m: 61.4203, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -90.0, speed_m_s: 0.0837396, curvature_1_m: 56.0262, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -80.0, speed_m_s: 0.0920182, curvature_1_m: 28.2043, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -70.0, speed_m_s: 0.095734, curvature_1_m: 19.8492, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -60.0, speed_m_s: 0.0982128, curvature_1_m: 17.1237, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0991742, curvature_1_m: 11.244, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -40.0, speed_m_s: 0.0983241, curvature_1_m: 6.18981, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -30.0, speed_m_s: 0.0994407, curvature_1_m: 4.86105, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -20.0, speed_m_s: 0.100224, curvature_1_m: 3.21596, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -10.0, speed_m_s: 0.100513, curvature_1_m: 1.59299, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.100736, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 10.0, speed_m_s: 0.100513, curvature_1_m: -1.59299, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 20.0, speed_m_s: 0.100224, curvature_1_m: -3.21596, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 30.0, speed_m_s: 0.0994407, curvature_1_m: -4.86105, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 40.0, speed_m_s: 0.0983241, curvature_1_m: -6.18981, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0991742, curvature_1_m: -11.244, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 60.0, speed_m_s: 0.0982128, curvature_1_m: -17.1237, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 70.0, speed_m_s: 0.095734, curvature_1_m: -19.8492, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 80.0, speed_m_s: 0.0920182, curvature_1_m: -28.2043, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 90.0, speed_m_s: 0.0837396, curvature_1_m: -56.0262, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0818526, curvature_1_m: -61.4203, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 110.0, speed_m_s: 0.0793909, curvature_1_m: -65.3666, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 120.0, speed_m_s: 0.0750119, curvature_1_m: -68.4607, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 130.0, speed_m_s: 0.0695401, curvature_1_m: -65.6663, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 140.0, speed_m_s: 0.0631769, curvature_1_m: -71.3211, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0579222, curvature_1_m: -76.1059, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 160.0, speed_m_s: 0.05197, curvature_1_m: -82.3312, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 170.0, speed_m_s: 0.0471239, curvature_1_m: -87.3409, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 180.0, speed_m_s: 0.0423968, curvature_1_m: -92.2722, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 190.0, speed_m_s: 0.0373319, curvature_1_m: -98.7024, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0320915, curvature_1_m: -104.128, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 210.0, speed_m_s: 0.0298622, curvature_1_m: -105.943, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 220.0, speed_m_s: 0.0292778, curvature_1_m: -107.23, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 230.0, speed_m_s: 0.0288894, curvature_1_m: -106.453, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 240.0, speed_m_s: 0.0282639, curvature_1_m: -106.412, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0278282, curvature_1_m: -103.276, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0311083, curvature_1_m: 106.313, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -240.0, speed_m_s: 0.0317682, curvature_1_m: 106.039, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -230.0, speed_m_s: 0.0319986, curvature_1_m: 106.676, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -220.0, speed_m_s: 0.0323694, curvature_1_m: 106.169, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -210.0, speed_m_s: 0.0322274, curvature_1_m: 107.319, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0357837, curvature_1_m: 103.281, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -190.0, speed_m_s: 0.0406065, curvature_1_m: 98.7218, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -180.0, speed_m_s: 0.0455633, curvature_1_m: 92.6967, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -170.0, speed_m_s: 0.0505141, curvature_1_m: 86.9633, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -160.0, speed_m_s: 0.055565, curvature_1_m: 81.6586, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0615532, curvature_1_m: 75.52, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -140.0, speed_m_s: 0.0675751, curvature_1_m: 69.6952, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -130.0, speed_m_s: 0.0735319, curvature_1_m: 64.5261, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -120.0, speed_m_s: 0.079105, curvature_1_m: 67.3547, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -110.0, speed_m_s: 0.0840792, curvature_1_m: 63.5539, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0878872, curvature_1_m: 59.1038, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -90.0, speed_m_s: 0.0900514, curvature_1_m: 54.571, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -80.0, speed_m_s: 0.0927275, curvature_1_m: 47.8833, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -70.0, speed_m_s: 0.100782, curvature_1_m: 22.3931, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -60.0, speed_m_s: 0.1046, curvature_1_m: 14.8122, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.107781, curvature_1_m: 12.1744, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -40.0, speed_m_s: 0.110377, curvature_1_m: 9.49247, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -30.0, speed_m_s: 0.111729, curvature_1_m: 7.09486, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -20.0, speed_m_s: 0.112843, curvature_1_m: 4.66966, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -10.0, speed_m_s: 0.114112, curvature_1_m: 2.29008, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.115131, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 10.0, speed_m_s: 0.114112, curvature_1_m: -2.29008, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 20.0, speed_m_s: 0.112843, curvature_1_m: -4.66966, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 30.0, speed_m_s: 0.111729, curvature_1_m: -7.09486, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 40.0, speed_m_s: 0.110377, curvature_1_m: -9.49247, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.107781, curvature_1_m: -12.1744, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 60.0, speed_m_s: 0.1046, curvature_1_m: -14.8122, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 70.0, speed_m_s: 0.100782, curvature_1_m: -22.3931, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 80.0, speed_m_s: 0.0927275, curvature_1_m: -47.8833, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 90.0, speed_m_s: 0.0900514, curvature_1_m: -54.571, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0878872, curvature_1_m: -59.1038, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 110.0, speed_m_s: 0.0840792, curvature_1_m: -63.5539, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 120.0, speed_m_s: 0.079105, curvature_1_m: -67.3547, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 130.0, speed_m_s: 0.0735319, curvature_1_m: -64.5261, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 140.0, speed_m_s: 0.0675751, curvature_1_m: -69.6952, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0615532, curvature_1_m: -75.52, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 160.0, speed_m_s: 0.055565, curvature_1_m: -81.6586, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 170.0, speed_m_s: 0.0505141, curvature_1_m: -86.9633, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 180.0, speed_m_s: 0.0455633, curvature_1_m: -92.6967, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 190.0, speed_m_s: 0.0406065, curvature_1_m: -98.7218, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0357837, curvature_1_m: -103.281, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 210.0, speed_m_s: 0.0322274, curvature_1_m: -107.319, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 220.0, speed_m_s: 0.0323694, curvature_1_m: -106.169, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 230.0, speed_m_s: 0.0319986, curvature_1_m: -106.676, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 240.0, speed_m_s: 0.0317682, curvature_1_m: -106.039, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0311083, curvature_1_m: -106.313, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0344089, curvature_1_m: 106.002, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -240.0, speed_m_s: 0.0347142, curvature_1_m: 106.736, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -230.0, speed_m_s: 0.0348054, curvature_1_m: 107.193, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -220.0, speed_m_s: 0.0347466, curvature_1_m: 107.492, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -210.0, speed_m_s: 0.034626, curvature_1_m: 107.983, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.038972, curvature_1_m: 102.879, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -190.0, speed_m_s: 0.0436741, curvature_1_m: 98.3235, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -180.0, speed_m_s: 0.049189, curvature_1_m: 90.8809, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -170.0, speed_m_s: 0.0541948, curvature_1_m: 85.5187, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -160.0, speed_m_s: 0.0586762, curvature_1_m: 81.1993, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0650491, curvature_1_m: 74.3251, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -140.0, speed_m_s: 0.0716943, curvature_1_m: 68.1168, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -130.0, speed_m_s: 0.0780699, curvature_1_m: 62.5477, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -120.0, speed_m_s: 0.0830212, curvature_1_m: 64.8531, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -110.0, speed_m_s: 0.0889806, curvature_1_m: 62.3277, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0929715, curvature_1_m: 58.0099, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -90.0, speed_m_s: 0.0969728, curvature_1_m: 51.7704, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -80.0, speed_m_s: 0.100061, curvature_1_m: 45.8025, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -70.0, speed_m_s: 0.103612, curvature_1_m: 38.9033, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -60.0, speed_m_s: 0.110133, curvature_1_m: 20.9967, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.114952, curvature_1_m: 13.3074, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -40.0, speed_m_s: 0.117488, curvature_1_m: 10.3715, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -30.0, speed_m_s: 0.117708, curvature_1_m: 6.14828, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -20.0, speed_m_s: 0.118834, curvature_1_m: 4.08563, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -10.0, speed_m_s: 0.120848, curvature_1_m: 1.97923, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.121849, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 10.0, speed_m_s: 0.120848, curvature_1_m: -1.97923, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 20.0, speed_m_s: 0.118834, curvature_1_m: -4.08563, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 30.0, speed_m_s: 0.117708, curvature_1_m: -6.14828, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 40.0, speed_m_s: 0.117488, curvature_1_m: -10.3715, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.114952, curvature_1_m: -13.3074, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 60.0, speed_m_s: 0.110133, curvature_1_m: -20.9967, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 70.0, speed_m_s: 0.103612, curvature_1_m: -38.9033, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 80.0, speed_m_s: 0.100061, curvature_1_m: -45.8025, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 90.0, speed_m_s: 0.0969728, curvature_1_m: -51.7704, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0929715, curvature_1_m: -58.0099, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 110.0, speed_m_s: 0.0889806, curvature_1_m: -62.3277, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 120.0, speed_m_s: 0.0830212, curvature_1_m: -64.8531, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 130.0, speed_m_s: 0.0780699, curvature_1_m: -62.5477, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 140.0, speed_m_s: 0.0716943, curvature_1_m: -68.1168, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0650491, curvature_1_m: -74.3251, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 160.0, speed_m_s: 0.0586762, curvature_1_m: -81.1993, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 170.0, speed_m_s: 0.0541948, curvature_1_m: -85.5187, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 180.0, speed_m_s: 0.049189, curvature_1_m: -90.8809, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 190.0, speed_m_s: 0.0436741, curvature_1_m: -98.3235, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.038972, curvature_1_m: -102.879, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 210.0, speed_m_s: 0.034626, curvature_1_m: -107.983, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 220.0, speed_m_s: 0.0347466, curvature_1_m: -107.492, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 230.0, speed_m_s: 0.0348054, curvature_1_m: -107.193, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 240.0, speed_m_s: 0.0347142, curvature_1_m: -106.736, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0344089, curvature_1_m: -106.002, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0373306, curvature_1_m: 106.112, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -240.0, speed_m_s: 0.0374839, curvature_1_m: 106.764, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -230.0, speed_m_s: 0.037321, curvature_1_m: 107.571, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -220.0, speed_m_s: 0.0372133, curvature_1_m: 107.659, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -210.0, speed_m_s: 0.0369726, curvature_1_m: 107.744, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0418837, curvature_1_m: 102.085, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -190.0, speed_m_s: 0.0465551, curvature_1_m: 97.5339, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -180.0, speed_m_s: 0.0517538, curvature_1_m: 90.9011, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -170.0, speed_m_s: 0.0574421, curvature_1_m: 84.0108, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -160.0, speed_m_s: 0.0622887, curvature_1_m: 79.1587, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0679054, curvature_1_m: 73.6062, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -140.0, speed_m_s: 0.0745491, curvature_1_m: 67.1858, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -130.0, speed_m_s: 0.0818, curvature_1_m: 60.8918, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -120.0, speed_m_s: 0.0873628, curvature_1_m: 62.1113, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -110.0, speed_m_s: 0.0931379, curvature_1_m: 59.857, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0986593, curvature_1_m: 54.7134, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -90.0, speed_m_s: 0.103164, curvature_1_m: 49.7609, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -80.0, speed_m_s: 0.107679, curvature_1_m: 43.2148, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -70.0, speed_m_s: 0.111936, curvature_1_m: 36.6745, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -60.0, speed_m_s: 0.117059, curvature_1_m: 29.6358, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.122136, curvature_1_m: 23.1791, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -40.0, speed_m_s: 0.12588, curvature_1_m: 17.7726, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -30.0, speed_m_s: 0.126291, curvature_1_m: 7.83724, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -20.0, speed_m_s: 0.126944, curvature_1_m: 4.49064, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -10.0, speed_m_s: 0.128225, curvature_1_m: 2.05828, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.129394, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 10.0, speed_m_s: 0.128225, curvature_1_m: -2.05828, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 20.0, speed_m_s: 0.126944, curvature_1_m: -4.49064, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 30.0, speed_m_s: 0.126291, curvature_1_m: -7.83724, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 40.0, speed_m_s: 0.12588, curvature_1_m: -17.7726, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.122136, curvature_1_m: -23.1791, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 60.0, speed_m_s: 0.117059, curvature_1_m: -29.6358, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 70.0, speed_m_s: 0.111936, curvature_1_m: -36.6745, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 80.0, speed_m_s: 0.107679, curvature_1_m: -43.2148, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 90.0, speed_m_s: 0.103164, curvature_1_m: -49.7609, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0986593, curvature_1_m: -54.7134, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 110.0, speed_m_s: 0.0931379, curvature_1_m: -59.857, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 120.0, speed_m_s: 0.0873628, curvature_1_m: -62.1113, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 130.0, speed_m_s: 0.0818, curvature_1_m: -60.8918, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 140.0, speed_m_s: 0.0745491, curvature_1_m: -67.1858, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0679054, curvature_1_m: -73.6062, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 160.0, speed_m_s: 0.0622887, curvature_1_m: -79.1587, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 170.0, speed_m_s: 0.0574421, curvature_1_m: -84.0108, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 180.0, speed_m_s: 0.0517538, curvature_1_m: -90.9011, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 190.0, speed_m_s: 0.0465551, curvature_1_m: -97.5339, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0418837, curvature_1_m: -102.085, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 210.0, speed_m_s: 0.0369726, curvature_1_m: -107.744, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 220.0, speed_m_s: 0.0372133, curvature_1_m: -107.659, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 230.0, speed_m_s: 0.037321, curvature_1_m: -107.571, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 240.0, speed_m_s: 0.0374839, curvature_1_m: -106.764, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0373306, curvature_1_m: -106.112, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0401122, curvature_1_m: 106.53, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -240.0, speed_m_s: 0.0400578, curvature_1_m: 107.071, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -230.0, speed_m_s: 0.0397967, curvature_1_m: 107.568, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -220.0, speed_m_s: 0.039596, curvature_1_m: 107.327, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -210.0, speed_m_s: 0.0392055, curvature_1_m: 107.076, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0446447, curvature_1_m: 100.869, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -190.0, speed_m_s: 0.0493112, curvature_1_m: 96.0632, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -180.0, speed_m_s: 0.0540355, curvature_1_m: 90.7006, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -170.0, speed_m_s: 0.0599686, curvature_1_m: 83.2767, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -160.0, speed_m_s: 0.0658858, curvature_1_m: 76.8731, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.071777, curvature_1_m: 71.0253, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -140.0, speed_m_s: 0.0776355, curvature_1_m: 65.5342, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -130.0, speed_m_s: 0.0850831, curvature_1_m: 58.9194, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -120.0, speed_m_s: 0.0899832, curvature_1_m: 61.2677, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -110.0, speed_m_s: 0.0963282, curvature_1_m: 58.203, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.103616, curvature_1_m: 52.928, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -90.0, speed_m_s: 0.11025, curvature_1_m: 46.2659, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -80.0, speed_m_s: 0.115473, curvature_1_m: 40.2164, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -70.0, speed_m_s: 0.12104, curvature_1_m: 33.6592, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -60.0, speed_m_s: 0.126552, curvature_1_m: 27.4987, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.131443, curvature_1_m: 21.7287, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -40.0, speed_m_s: 0.134734, curvature_1_m: 16.9738, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -30.0, speed_m_s: 0.138081, curvature_1_m: 12.3348, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -20.0, speed_m_s: 0.141076, curvature_1_m: 8.06293, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -10.0, speed_m_s: 0.144539, curvature_1_m: 3.95396, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.148959, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 10.0, speed_m_s: 0.144539, curvature_1_m: -3.95396, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 20.0, speed_m_s: 0.141076, curvature_1_m: -8.06293, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 30.0, speed_m_s: 0.138081, curvature_1_m: -12.3348, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 40.0, speed_m_s: 0.134734, curvature_1_m: -16.9738, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.131443, curvature_1_m: -21.7287, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 60.0, speed_m_s: 0.126552, curvature_1_m: -27.4987, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 70.0, speed_m_s: 0.12104, curvature_1_m: -33.6592, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 80.0, speed_m_s: 0.115473, curvature_1_m: -40.2164, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 90.0, speed_m_s: 0.11025, curvature_1_m: -46.2659, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.103616, curvature_1_m: -52.928, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 110.0, speed_m_s: 0.0963282, curvature_1_m: -58.203, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 120.0, speed_m_s: 0.0899832, curvature_1_m: -61.2677, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 130.0, speed_m_s: 0.0850831, curvature_1_m: -58.9194, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 140.0, speed_m_s: 0.0776355, curvature_1_m: -65.5342, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.071777, curvature_1_m: -71.0253, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 160.0, speed_m_s: 0.0658858, curvature_1_m: -76.8731, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 170.0, speed_m_s: 0.0599686, curvature_1_m: -83.2767, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 180.0, speed_m_s: 0.0540355, curvature_1_m: -90.7006, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 190.0, speed_m_s: 0.0493112, curvature_1_m: -96.0632, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0446447, curvature_1_m: -100.869, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 210.0, speed_m_s: 0.0392055, curvature_1_m: -107.076, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 220.0, speed_m_s: 0.039596, curvature_1_m: -107.327, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 230.0, speed_m_s: 0.0397967, curvature_1_m: -107.568, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 240.0, speed_m_s: 0.0400578, curvature_1_m: -107.071, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0401122, curvature_1_m: -106.53, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0427502, curvature_1_m: 106.511, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -240.0, speed_m_s: 0.0425166, curvature_1_m: 106.909, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -230.0, speed_m_s: 0.0421093, curvature_1_m: 107.338, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -220.0, speed_m_s: 0.0416942, curvature_1_m: 107.048, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -210.0, speed_m_s: 0.0413833, curvature_1_m: 106.2, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0468576, curvature_1_m: 100.203, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -190.0, speed_m_s: 0.0519607, curvature_1_m: 94.2716, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -180.0, speed_m_s: 0.0567001, curvature_1_m: 88.7889, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -170.0, speed_m_s: 0.0623615, curvature_1_m: 82.0294, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -160.0, speed_m_s: 0.0686178, curvature_1_m: 75.0993, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0748097, curvature_1_m: 69.0169, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -140.0, speed_m_s: 0.0816218, curvature_1_m: 62.7217, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -130.0, speed_m_s: 0.0885466, curvature_1_m: 57.1453, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -120.0, speed_m_s: 0.0945511, curvature_1_m: 56.0572, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -110.0, speed_m_s: 0.0997945, curvature_1_m: 55.2251, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.107724, curvature_1_m: 50.0144, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -90.0, speed_m_s: 0.115966, curvature_1_m: 43.6164, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -80.0, speed_m_s: 0.122854, curvature_1_m: 37.7079, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -70.0, speed_m_s: 0.129821, curvature_1_m: 31.1675, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -60.0, speed_m_s: 0.135292, curvature_1_m: 25.5086, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.139532, curvature_1_m: 20.7464, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -40.0, speed_m_s: 0.142952, curvature_1_m: 16.2955, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -30.0, speed_m_s: 0.146441, curvature_1_m: 11.9457, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -20.0, speed_m_s: 0.149662, curvature_1_m: 7.73825, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -10.0, speed_m_s: 0.153205, curvature_1_m: 3.76389, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.156371, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 10.0, speed_m_s: 0.153205, curvature_1_m: -3.76389, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 20.0, speed_m_s: 0.149662, curvature_1_m: -7.73825, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 30.0, speed_m_s: 0.146441, curvature_1_m: -11.9457, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 40.0, speed_m_s: 0.142952, curvature_1_m: -16.2955, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.139532, curvature_1_m: -20.7464, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 60.0, speed_m_s: 0.135292, curvature_1_m: -25.5086, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 70.0, speed_m_s: 0.129821, curvature_1_m: -31.1675, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 80.0, speed_m_s: 0.122854, curvature_1_m: -37.7079, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 90.0, speed_m_s: 0.115966, curvature_1_m: -43.6164, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.107724, curvature_1_m: -50.0144, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 110.0, speed_m_s: 0.0997945, curvature_1_m: -55.2251, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 120.0, speed_m_s: 0.0945511, curvature_1_m: -56.0572, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 130.0, speed_m_s: 0.0885466, curvature_1_m: -57.1453, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 140.0, speed_m_s: 0.0816218, curvature_1_m: -62.7217, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0748097, curvature_1_m: -69.0169, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 160.0, speed_m_s: 0.0686178, curvature_1_m: -75.0993, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 170.0, speed_m_s: 0.0623615, curvature_1_m: -82.0294, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 180.0, speed_m_s: 0.0567001, curvature_1_m: -88.7889, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 190.0, speed_m_s: 0.0519607, curvature_1_m: -94.2716, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0468576, curvature_1_m: -100.203, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 210.0, speed_m_s: 0.0413833, curvature_1_m: -106.2, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 220.0, speed_m_s: 0.0416942, curvature_1_m: -107.048, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 230.0, speed_m_s: 0.0421093, curvature_1_m: -107.338, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 240.0, speed_m_s: 0.0425166, curvature_1_m: -106.909, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0427502, curvature_1_m: -106.511, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0452393, curvature_1_m: 106.446, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -240.0, speed_m_s: 0.0447414, curvature_1_m: 106.821, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -230.0, speed_m_s: 0.04432, curvature_1_m: 106.776, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -220.0, speed_m_s: 0.0437876, curvature_1_m: 106.469, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -210.0, speed_m_s: 0.0431534, curvature_1_m: 106.168, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0489217, curvature_1_m: 99.1584, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -190.0, speed_m_s: 0.0541744, curvature_1_m: 92.9164, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -180.0, speed_m_s: 0.0590401, curvature_1_m: 87.1765, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -170.0, speed_m_s: 0.0644114, curvature_1_m: 80.831, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -160.0, speed_m_s: 0.0703576, curvature_1_m: 74.2996, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0766595, curvature_1_m: 67.9356, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -140.0, speed_m_s: 0.0840083, curvature_1_m: 61.0576, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -130.0, speed_m_s: 0.0916014, curvature_1_m: 54.717, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -120.0, speed_m_s: 0.0975952, curvature_1_m: 54.079, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -110.0, speed_m_s: 0.104558, curvature_1_m: 50.0455, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.111608, curvature_1_m: 46.6644, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -90.0, speed_m_s: 0.121896, curvature_1_m: 40.5805, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -80.0, speed_m_s: 0.1295, curvature_1_m: 34.51, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -70.0, speed_m_s: 0.137484, curvature_1_m: 28.6792, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -60.0, speed_m_s: 0.142637, curvature_1_m: 24.2854, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.147353, curvature_1_m: 19.6411, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -40.0, speed_m_s: 0.150811, curvature_1_m: 15.4441, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -30.0, speed_m_s: 0.154627, curvature_1_m: 11.3376, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -20.0, speed_m_s: 0.157203, curvature_1_m: 7.38636, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -10.0, speed_m_s: 0.159984, curvature_1_m: 3.45633, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.161324, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 10.0, speed_m_s: 0.159984, curvature_1_m: -3.45633, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 20.0, speed_m_s: 0.157203, curvature_1_m: -7.38636, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 30.0, speed_m_s: 0.154627, curvature_1_m: -11.3376, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 40.0, speed_m_s: 0.150811, curvature_1_m: -15.4441, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.147353, curvature_1_m: -19.6411, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 60.0, speed_m_s: 0.142637, curvature_1_m: -24.2854, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 70.0, speed_m_s: 0.137484, curvature_1_m: -28.6792, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 80.0, speed_m_s: 0.1295, curvature_1_m: -34.51, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 90.0, speed_m_s: 0.121896, curvature_1_m: -40.5805, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.111608, curvature_1_m: -46.6644, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 110.0, speed_m_s: 0.104558, curvature_1_m: -50.0455, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 120.0, speed_m_s: 0.0975952, curvature_1_m: -54.079, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 130.0, speed_m_s: 0.0916014, curvature_1_m: -54.717, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 140.0, speed_m_s: 0.0840083, curvature_1_m: -61.0576, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0766595, curvature_1_m: -67.9356, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 160.0, speed_m_s: 0.0703576, curvature_1_m: -74.2996, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 170.0, speed_m_s: 0.0644114, curvature_1_m: -80.831, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 180.0, speed_m_s: 0.0590401, curvature_1_m: -87.1765, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 190.0, speed_m_s: 0.0541744, curvature_1_m: -92.9164, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0489217, curvature_1_m: -99.1584, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 210.0, speed_m_s: 0.0431534, curvature_1_m: -106.168, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 220.0, speed_m_s: 0.0437876, curvature_1_m: -106.469, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 230.0, speed_m_s: 0.0443175, curvature_1_m: -106.819, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 240.0, speed_m_s: 0.0447593, curvature_1_m: -106.79, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0452364, curvature_1_m: -106.446, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 6.58728, speed_m_s: 0.00157961}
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
    - [152.60873093318423, 146.72082491728358, 142.29733042061915, 134.25839898916243, 117.97148160184175, 98.12613247387955,
      91.46391306520363, 72.86040968485447, 34.4829024543416, 34.4829024543416, 34.4829024543416, 34.4829024543416, 34.4829024543416,
      34.4829024543416, 34.4829024543416, 34.4829024543416, 34.4829024543416, 34.4829024543416, 33.0716748578227, 33.0716748578227,
      33.0716748578227, 33.0716748578227, 29.063858084070517, 6.7156734082121545, 6.7156734082121545, -3.922195901395753e-12,
      -6.715673408219615, -6.715673408219615, -29.063858084070887, -33.07167485779465, -33.07167485779465, -33.07167485779465,
      -33.07167485779465, -34.48290245433195, -34.48290245433195, -34.48290245433195, -34.48290245433195, -34.48290245433195,
      -34.48290245433195, -34.48290245433195, -34.48290245433195, -34.48290245433195, -34.48290245433195, -72.86040968512145,
      -91.46391306562982, -98.1261324727942, -117.97148159931048, -134.25839898619358, -142.29733041799338, -146.72082491564325,
      -152.60873093280858]
    - [139.00064971449046, 116.09802162861223, 111.88162707655613, 111.88162707655613, 100.5908910717832, 62.901791592520645,
      41.26142451676497, 41.26142451676497, 41.26142451676497, 41.26142451676497, 41.26142451676497, 41.26142451676497, 41.26142451676497,
      41.26142451676497, 41.26142451676497, 41.26142451676497, 41.26142451676497, 41.048323058584046, 34.29370401206775, 33.083786233482314,
      33.083786233482314, 33.083786233482314, 30.90323578176394, 4.556581156745082, -3.716849050761084e-10, -3.716849050761084e-10,
      -3.716849050761084e-10, -4.556581158793534, -30.903235782920945, -33.083786231903275, -33.083786231903275, -33.083786231903275,
      -34.29370401164276, -41.04832305893753, -41.26142451704255, -41.26142451704255, -41.26142451704255, -41.26142451704255,
      -41.26142451704255, -41.26142451704255, -41.26142451704255, -41.26142451704255, -41.26142451704255, -41.26142451704255,
      -41.26142451704255, -62.90179159111336, -100.59089107006274, -111.88162707540867, -111.88162707540867, -116.09802162805711,
      -139.00064971469195]
    - [123.92810636681209, 91.79728974584823, 80.71349836304088, 80.71349836304088, 71.60880947997727, 48.31074143698933,
      48.31074143698933, 48.31074143698933, 48.31074143698933, 48.31074143698933, 48.31074143698933, 48.31074143698933, 48.31074143698933,
      48.31074143698933, 48.31074143698933, 48.31074143698933, 44.28048665947301, 43.587897191445606, 34.25418416847933, 31.69910132854382,
      31.40691089400501, 30.91688398360842, 30.91688398360842, 12.691448525411033, 7.145217750803567e-10, 7.145217750803567e-10,
      7.145217750803567e-10, -12.691448527676272, -30.916883985331232, -30.916883985331232, -31.4069108958142, -31.699101329915344,
      -34.254184169175964, -43.58789719120541, -44.28048665936507, -48.31074143796438, -48.31074143796438, -48.31074143796438,
      -48.31074143796438, -48.31074143796438, -48.31074143796438, -48.31074143796438, -48.31074143796438, -48.31074143796438,
      -48.31074143796438, -48.31074143796438, -71.60880948022887, -80.713498363605, -80.713498363605, -91.79728974629478,
      -123.92810636730259]
    - [88.21150136584038, 73.69408500994089, 60.6636169080202, 60.02946554898747, 60.02946554898747, 60.02946554898747, 60.02946554898747,
      60.02946554898747, 60.02946554898747, 60.02946554898747, 60.02946554898747, 60.02946554898747, 60.02946554898747, 60.02946554898747,
      60.02946554898747, 60.02946554898747, 35.67429377873517, 35.67429377873517, 32.60899121188069, 29.014388830563824, 28.163487407086635,
      23.767906795361604, 23.26270953018758, 23.187401477292696, 14.219169239883612, -7.557687808912306e-10, -14.219169236696828,
      -23.187401476423844, -23.262709528381194, -23.767906793162922, -28.16348740426487, -29.01438882924962, -32.6089912109013,
      -35.67429377782289, -35.67429377782289, -60.02946555053825, -60.02946555053825, -60.02946555053825, -60.02946555053825,
      -60.02946555053825, -60.02946555053825, -60.02946555053825, -60.02946555053825, -60.02946555053825, -60.02946555053825,
      -60.02946555053825, -60.02946555053825, -60.02946555053825, -60.66361690877062, -73.69408501028374, -88.21150136588457]
    - [66.77265750922503, 66.77265750922503, 66.77265750922503, 66.77265750922503, 66.77265750922503, 66.77265750922503, 66.77265750922503,
      66.77265750922503, 66.77265750922503, 66.77265750922503, 66.77265750922503, 66.77265750922503, 66.77265750922503, 66.77265750922503,
      66.77265750922503, 49.901733759108396, 29.559793129303234, 29.559793129303234, 28.79605138201803, 24.412255805444772,
      23.285316863294852, 19.626366192668527, 15.69723779525205, 10.10252689388043, 3.6180240380963014, 3.681677185340959e-10,
      -3.6180240390976763, -10.10252689581877, -15.69723779852388, -19.62636619673183, -23.285316869356034, -24.412255809523,
      -28.796051382241313, -29.559793130834567, -29.559793130834567, -49.90173375797741, -66.77265750673024, -66.77265750673024,
      -66.77265750673024, -66.77265750673024, -66.77265750673024, -66.77265750673024, -66.77265750673024, -66.77265750673024,
      -66.77265750673024, -66.77265750673024, -66.77265750673024, -66.77265750673024, -66.77265750673024, -66.77265750673024,
      -66.77265750673024]
    - [75.87326627068246, 75.87326627068246, 75.87326627068246, 75.87326627068246, 75.87326627068246, 75.87326627068246, 75.87326627068246,
      75.87326627068246, 75.87326627068246, 75.87326627068246, 75.87326627068246, 75.87326627068246, 72.77597855142017, 72.77597855142017,
      72.77597855142017, 43.67311271803283, 27.25987573356069, 27.25987573356069, 24.482686328041147, 19.482205010907755,
      19.35423022390895, 15.450603403287452, 12.584829214367922, 7.721985188761224, 4.502832997827937, -8.190426115106675e-10,
      -4.502832998034243, -7.7219851846781395, -12.584829207929609, -15.450603392144714, -19.354230213414787, -19.482204991357257,
      -24.482686335332044, -27.259875729033826, -27.259875729033826, -43.67311271327476, -72.77597855404507, -72.77597855404507,
      -72.77597855404507, -75.8732662605155, -75.8732662605155, -75.8732662605155, -75.8732662605155, -75.8732662605155, -75.8732662605155,
      -75.8732662605155, -75.8732662605155, -75.8732662605155, -75.8732662605155, -75.8732662605155, -75.8732662605155]
    - [89.60092556211444, 89.60092556211444, 89.60092556211444, 89.60092556211444, 89.60092556211444, 89.60092556211444, 89.60092556211444,
      89.60092556211444, 89.60092556211444, 87.66606841350344, 81.29591973163352, 75.7717276391925, 69.38258876389236, 69.38258876389236,
      69.38258876389236, 42.592128949718465, 25.655059983619672, 25.655059983619672, 25.655059983619672, 15.576929342216332,
      13.801775065180166, 11.434983285879326, 7.275211713423033, 4.716692595838296, 2.567827343276562, -3.5718983326660236e-10,
      -2.5678273378494865, -4.716692605190872, -7.275211728151092, -11.434983316978432, -13.801775097014009, -15.576929403911997,
      -25.65505999853184, -25.65505999853184, -25.65505999853184, -42.59212895129816, -69.38258876262225, -69.38258876262225,
      -69.38258876262225, -75.77172764330139, -81.29591973542573, -87.66606840688951, -89.60092560047134, -89.60092560047134,
      -89.60092560047134, -89.60092560047134, -89.60092560047134, -89.60092560047134, -89.60092560047134, -89.60092560047134,
      -89.60092560047134]
    - [96.9152744321236, 96.9152744321236, 96.9152744321236, 96.9152744321236, 96.9152744321236, 96.9152744321236, 96.9152744321236,
      96.9152744321236, 91.98138728650422, 85.65502178982562, 80.76930987111456, 75.44172879735993, 71.23963492423715, 71.23963492423715,
      71.23963492423715, 46.39955821655426, 23.565299913864884, 23.565299913864884, 23.565299913864884, 15.120251632666339,
      7.816593309420426, 7.352524024344696, 5.389252703280441, 3.9162060867602833, 1.9365888024848132, 5.439680705876526e-09,
      -1.9365888171245444, -3.9162060859039656, -5.389252636301961, -7.352523971292186, -7.8165930763466065, -15.120251530948345,
      -23.565299879795525, -23.565299879795525, -23.565299879795525, -46.39955821871865, -71.23963492405454, -71.23963492405454,
      -71.23963492405454, -75.44172879881316, -80.76930987107384, -85.65502177930713, -91.98138724528097, -96.9152744905888,
      -96.9152744905888, -96.9152744905888, -96.9152744905888, -96.9152744905888, -96.9152744905888, -96.9152744905888, -96.9152744905888]
    - [102.45605101478134, 102.45605101478134, 102.45605101478134, 102.45605101478134, 102.45605101478134, 102.45605101478134,
      102.45605101478134, 97.48460732843802, 91.08113518655877, 85.75459672711916, 82.82043476278221, 74.68060914952918, 70.96875528388043,
      70.96875528388043, 70.96875528388043, 60.71821926829857, 31.453769746314546, 20.760049304087218, 20.760049304087218,
      20.760049304087218, 6.699980774579494, 3.3274796782779177, 3.3274796782779177, 3.0861416399306876, 1.4914673527694546,
      -5.506130662524811e-09, -1.491467354461534, -3.086141562361469, -3.3274798934656573, -3.3274798934656573, -6.699981963597075,
      -20.76004936071253, -20.76004936071253, -20.76004936071253, -31.45376969676046, -60.71821927797377, -70.96875528626589,
      -70.96875528626589, -70.96875528626589, -74.68060914255142, -82.82043475874838, -85.75459674789812, -91.08113527194216,
      -97.48460721154524, -102.45605053281427, -102.45605053281427, -102.45605053281427, -102.45605053281427, -102.45605053281427,
      -102.45605053281427, -102.45605053281427]
    - [104.96288392335862, 104.96288392335862, 104.96288392335862, 104.96288392335862, 104.96288392335862, 104.96288392335862,
      104.96288392335862, 95.8996603451358, 92.93993994282079, 86.42044507051978, 81.01520379055853, 74.74611337237596, 68.37423115100276,
      68.37423115100276, 68.37423115100276, 68.37423115100276, 51.70710383533476, 25.40909530988685, 17.499242177468417, 16.49388278253268,
      15.310850913080515, 12.296198161049915, 1.6597527377012185, 0.8494383648923503, 0.8443252458381636, -1.438540664366883e-08,
      -0.8443251898042732, -0.8494384919314868, -1.6597528292071289, -12.296195207321261, -15.310851605895152, -16.493883947030454,
      -17.499241694598766, -25.409095482387173, -51.707103949798466, -68.3742311520819, -68.3742311520819, -68.3742311520819,
      -68.3742311520819, -74.7461133532197, -81.01520385884739, -86.42044497155693, -92.9399398484394, -95.89966026773723,
      -104.96288547792768, -104.96288547792768, -104.96288547792768, -104.96288547792768, -104.96288547792768, -104.96288547792768,
      -104.96288547792768]
    - [106.69447236393772, 106.69447236393772, 106.69447236393772, 106.69447236393772, 106.69447236393772, 106.69447236393772,
      104.18851471537637, 96.95416457542622, 90.22557793441977, 85.65609880978636, 79.43914061822873, 74.41989614362002, 67.15106134149251,
      67.15106134149251, 67.15106134149251, 62.174935023959755, 62.174935023959755, 44.04121196032908, 19.17691664572442,
      16.287497085949816, 12.915425256856913, 6.418778932434364, 5.883184173684818, 4.461668472983995, 1.9046010128454967,
      -1.2348920108706807e-08, -1.90460097518757, -4.461668526294439, -5.88318431394088, -6.418777152542589, -12.915425987590076,
      -16.28749766275645, -19.176916309393874, -44.04121195811103, -62.174935011350144, -62.174935011350144, -67.15106133507417,
      -67.15106133507417, -67.15106133507417, -74.41989617076226, -79.43914056859883, -85.6560987313581, -90.22557859371354,
      -96.9541642762015, -104.18851265520577, -106.6944674357825, -106.6944674357825, -106.6944674357825, -106.6944674357825,
      -106.6944674357825, -106.6944674357825]
    - [106.56487173325723, 106.56487173325723, 106.56487173325723, 106.56487173325723, 106.56487173325723, 106.56487173325723,
      102.28925599307736, 97.90694965947611, 89.92642691244356, 85.82186385194305, 79.39377571095399, 72.01712047704115, 65.94735046539594,
      65.94735046539594, 65.94735046539594, 59.9821352632616, 55.38963037881388, 53.88145003667793, 35.6494042640832, 13.238625058255224,
      9.691249899584449, 9.691249899584449, 7.9772515583578425, 5.813133410601601, 2.782790067565962, -1.6598065144535212e-09,
      -2.7827900785409554, -5.813133338055373, -7.9772516697715545, -9.691250575971672, -9.691250575971672, -13.238624459895185,
      -35.64940393519432, -53.88145010832466, -55.38963035682947, -59.982135288603644, -65.9473504671048, -65.9473504671048,
      -65.9473504671048, -72.01712052930827, -79.3937755561424, -85.82186435523792, -89.92642570108026, -97.90694891078542,
      -102.2892612457909, -106.56488232174856, -106.56488232174856, -106.56488232174856, -106.56488232174856, -106.56488232174856,
      -106.56488232174856]
    - [107.42295067455258, 107.42295067455258, 107.42295067455258, 107.42295067455258, 107.42295067455258, 107.42295067455258,
      101.90052557731111, 96.97140646058546, 87.01669652208885, 82.99121801615834, 78.6603976310578, 72.33097883494179, 62.023474592758646,
      62.023474592758646, 62.023474592758646, 59.51544103061164, 52.20650760729342, 46.42755822628489, 43.09694762475988,
      31.66372313540414, 22.574577434307713, 15.847598076357144, 4.122166538832765, 2.0533609493896208, 1.0759597206755913,
      3.501156697893748e-09, -1.0759597213804781, -2.05336099409935, -4.122166418755754, -15.847597663011669, -22.57457759684098,
      -31.663723149046817, -43.09694765261416, -46.4275582727591, -52.206507585274245, -59.51544101855222, -62.02347456709001,
      -62.02347456709001, -62.02347456709001, -72.33097879821895, -78.66039770605363, -82.99121791844607, -87.01669614131477,
      -96.97141285652178, -101.90051363291529, -107.42292153224592, -107.42292153224592, -107.42292153224592, -107.42292153224592,
      -107.42292153224592, -107.42292153224592]
    - [107.2720122480685, 107.2720122480685, 107.2720122480685, 107.2720122480685, 107.2720122480685, 107.2720122480685, 99.30438638516912,
      96.37980713219473, 89.51719815161933, 81.06668295157209, 74.69455966493423, 71.28288646157874, 61.286079656759384, 61.286079656759384,
      61.286079656759384, 55.91215498380612, 49.64561977890354, 42.98314847924436, 35.63529910903053, 30.90449000951878, 25.2583711221955,
      20.416743246287012, 12.837859210365494, 8.303209775040187, 3.944122788003142, -3.166775286445045e-09, -3.9441227788386755,
      -8.303209774963776, -12.837859284337952, -20.4167431989666, -25.258371106586864, -30.904489987798954, -35.63529912096561,
      -42.983148440145214, -49.64561981405261, -55.912154960987024, -61.286079797226876, -61.286079797226876, -61.286079797226876,
      -71.28288605301145, -74.69456049031774, -81.06668147427047, -89.51720098802832, -96.37979675042837, -99.30438994431486,
      -107.2720977132814, -107.2720977132814, -107.2720977132814, -107.2720977132814, -107.2720977132814, -107.2720977132814]
    - [107.0849518536867, 107.0849518536867, 107.0849518536867, 107.0849518536867, 107.0849518536867, 107.0849518536867, 98.15313483837252,
      93.24157930669385, 87.79508314509799, 79.77547765529951, 72.09072583805053, 67.29858079357882, 58.52541791088723, 57.719313863368974,
      57.719313863368974, 54.752975741155, 45.84591247042525, 40.409950382172944, 33.04137025319363, 25.63402066402667, 19.60674893162078,
      15.641241645674853, 13.171133634147814, 9.284552669162537, 4.610060420694467, -5.144471515450277e-10, -4.610060423765731,
      -9.284552651515895, -13.171133621988432, -15.641241698834484, -19.606748955093707, -25.634020667733978, -33.04137026463426,
      -40.409950373562815, -45.845912517728294, -54.752975580882634, -57.719313824307775, -57.719313824307775, -58.52541851104483,
      -67.29858001020534, -72.09072721067128, -79.77547440592957, -87.79509116273366, -93.24156865904487, -98.15319371678864,
      -107.08471350462473, -107.08471350462473, -107.08471350462473, -107.08471350462473, -107.08471350462473, -107.08471350462473]
    - [106.74391818926141, 106.74391818926141, 106.74391818926141, 106.74391818926141, 106.74391818926141, 106.29396788871018,
      98.28189052021261, 91.72479671792797, 85.79076882365486, 78.92842281092042, 71.86997067046227, 65.7835475821874, 57.359013191021624,
      52.597720384425934, 52.597720384425934, 50.89220152402004, 43.916885075191644, 38.28225218853717, 31.93555126427418,
      26.675097870842222, 22.78322669327902, 17.587074257402797, 11.604173400872583, 6.4585610416485295, 2.858408912519515,
      2.88064683218181e-09, -2.858408917549518, -6.458561058056482, -11.604173385898626, -17.587074219313322, -22.78322666211954,
      -26.67509787109929, -31.935551244730014, -38.28225221557291, -43.91688499032756, -50.892201770992784, -52.59772047489547,
      -52.59772047489547, -57.3590117589902, -65.78355001594124, -71.86996603041374, -78.92843305679989, -85.7907454839133,
      -91.72483624226341, -98.28176815214813, -106.29431102170857, -106.74429884014627, -106.74429884014627, -106.74429884014627,
      -106.74429884014627, -106.74429884014627]
    - [106.69988393699177, 106.69988393699177, 106.69988393699177, 106.69988393699177, 106.69988393699177, 106.69988393699177,
      97.05058252835347, 91.62175937413488, 85.4530274297405, 78.77948911154087, 71.50398841535177, 66.13658167152202, 56.06327394991382,
      54.25970309057843, 52.65679022327855, 48.10276732715506, 43.57039967832629, 36.304472772960864, 29.98680755602578, 25.378184851359933,
      20.572137981064515, 16.095754327909567, 11.811809646755428, 7.717085085584522, 3.4922416764304174, -3.5555558497435413e-11,
      -3.4922416760882626, -7.717085086935249, -11.811809643098833, -16.095754339091975, -20.572137946977847, -25.378184940370886,
      -29.98680734026614, -36.30447326139607, -43.5703986343593, -48.102769455524175, -52.656786030977834, -54.2597112055764,
      -56.06325829667064, -66.13661227566142, -71.50392649941188, -78.77962102310005, -85.45272961861026, -91.62245614814917,
      -97.04902771660076, -106.70239431316395, -106.70239431316395, -106.70239431316395, -106.70239431316395, -106.70239431316395,
      -106.70239431316395]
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
    - [0.00011090732220010735, 2.7695992144972242e-05, 0.00014370544818170035, 0.00029987855710344926, 0.0003090924388385232,
      0.0005404691090497953, 0.0007259951730679733, 0.0008634349435301739, 0.0022540292433310856, 0.003392299619631396, 0.005633581720610133,
      0.00647751010123182, 0.008186353814572025, 0.013855309318209112, 0.017219295770861204, 0.020245933308773202, 0.023495709483175788,
      0.01747773746091047, 0.014579055122838969, 0.016166932130372652, 0.015039012981318656, 0.014392640238756749, 0.01071138894369783,
      0.014766050309714743, 0.013145396389917657, 0.012194676946472839, 0.013145396389917399, 0.014766050309714899, 0.010711388943697752,
      0.014392640238757057, 0.0150390129813188, 0.016166932130372992, 0.01457905512283856, 0.0174777374609105, 0.02349570948317621,
      0.020245933308772657, 0.017219295770861252, 0.013855309318208867, 0.008186353814572656, 0.006477510101233172, 0.005633581720608306,
      0.003392299619633073, 0.002254029243327457, 0.0008634349435357199, 0.0007259951730630176, 0.000540469109076824, 0.0003090924388729464,
      0.00029987855715633355, 0.00014370544822555782, 2.7695992153372322e-05, 0.00011090732218989626]
    - [-0.00011916314340701395, 0.0001765822986062541, 0.0005413085010929153, 0.0006952022736180343, 0.00020590314864768835,
      0.0003693213567397321, 0.0008546087569569799, 0.001780256820109914, 0.00449591682374196, 0.006439095973949876, 0.005590098585077331,
      0.007640790618725676, 0.012470065059581367, 0.016340663815266113, 0.020163962919454527, 0.024104204361717785, 0.02225310906824739,
      0.0186006827588134, 0.01607545434092337, 0.01656362051573557, 0.0160916929667889, 0.014788410672475672, 0.012988288785736452,
      0.015423851743630906, 0.015554430234775752, 0.015060360889059196, 0.015554430234774715, 0.015423851743631558, 0.012988288785737184,
      0.01478841067247633, 0.016091692966789285, 0.016563620515735306, 0.01607545434092575, 0.018600682758817398, 0.022253109068243366,
      0.02410420436170831, 0.020163962919423073, 0.016340663815263296, 0.01247006505963314, 0.007640790618727114, 0.005590098585061728,
      0.006439095973933545, 0.004495916823742939, 0.0017802568202495732, 0.0008546087576028073, 0.0003693213595423652, 0.00020590315296953394,
      0.0006952022785558892, 0.000541308504520201, 0.0001765822997566264, -0.00011916314460968527]
    - [0.000514487191615978, 0.0004805407728255128, 0.0007241871219273131, 0.0009359072364001318, 0.000912814373392936, 0.001956387451366136,
      0.0031548033938701998, 0.0049231687687478695, 0.006873567024808283, 0.007701361443992849, 0.008685192924791935, 0.012600373029159687,
      0.017995568195825234, 0.021121820351443096, 0.025813656807130922, 0.028976827033828943, 0.02259530954637334, 0.0202152335595003,
      0.017413011325433297, 0.01828104022655226, 0.01809167851940341, 0.01727230796729454, 0.015078194425598544, 0.01576692355333321,
      0.015544900613485048, 0.01555149153900104, 0.015544900613485587, 0.015766923553333253, 0.015078194425598358, 0.017272307967294,
      0.01809167851940325, 0.018281040226551935, 0.01741301132543346, 0.020215233559497333, 0.0225953095463573, 0.02897682703382795,
      0.025813656807126308, 0.02112182035147539, 0.017995568195802985, 0.012600373029064475, 0.008685192924861319, 0.007701361443993304,
      0.006873567024862484, 0.004923168768392439, 0.0031548033930085956, 0.0019563874487374066, 0.0009128143684288981, 0.0009359072295197021,
      0.0007241871176990028, 0.00048054077157273854, 0.0005144871929778562]
    - [0.0014368301669170956, 0.001256537173086136, 0.0014443703597939255, 0.0023664704298742905, 0.003949122955402257, 0.005386041764403408,
      0.007167443940735776, 0.00959599149412036, 0.008684964739048508, 0.010124541908830666, 0.01611763957957349, 0.020961158289075528,
      0.025204934983192435, 0.028569889020467934, 0.0343023310060275, 0.032936270875698115, 0.02366996123903864, 0.024409000471623588,
      0.019997055934427757, 0.021020044483541667, 0.021297575898220508, 0.020579317528855497, 0.019525868193707954, 0.018198311057614328,
      0.018079095336670247, 0.018404714746112882, 0.018079095336669893, 0.018198311057614547, 0.019525868193708038, 0.020579317528855747,
      0.021297575898221142, 0.021020044483542173, 0.01999705593442685, 0.024409000471620656, 0.023669961239018905, 0.03293627087572467,
      0.03430233100613568, 0.028569889020393292, 0.025204934983121638, 0.020961158289304713, 0.016117639579619383, 0.010124541908490272,
      0.008684964739451191, 0.00959599149420355, 0.007167443943925993, 0.005386041765265989, 0.003949122963214214, 0.002366470440690897,
      0.0014443703659290448, 0.0012565371747836958, 0.0014368301651488187]
    - [0.002783535707450207, 0.003383036512807149, 0.0043312342231979295, 0.005842918842109907, 0.0072493016179715, 0.008698923116990987,
      0.011587870054692318, 0.011437413540033112, 0.011650431959476614, 0.018682742078910335, 0.02354584510594556, 0.027099379092048632,
      0.03198645769018353, 0.03661121431845682, 0.04221109239157704, 0.036391150377520574, 0.026988834008913457, 0.029552299611706113,
      0.023460908574084692, 0.024425844431263645, 0.02589201659007059, 0.025798325175723974, 0.025630975092750766, 0.02541980003944149,
      0.025759031317943052, 0.02566852808043576, 0.02575903131794291, 0.025419800039441668, 0.025630975092750433, 0.025798325175723873,
      0.025892016590070233, 0.024425844431262306, 0.023460908574092165, 0.029552299611741776, 0.026988834008911625, 0.03639115037746729,
      0.04221109239161203, 0.03661121431828253, 0.031986457690661434, 0.02709937909158718, 0.023545845105394352, 0.01868274207975027,
      0.011650431959878159, 0.011437413537126719, 0.011587870042938767, 0.008698923119505089, 0.007249301596792134, 0.005842918819551461,
      0.004331234208557894, 0.0033830365089988616, 0.0027835357110062068]
    - [0.005924287326401132, 0.006168734972551017, 0.007118815269743275, 0.008735753097647327, 0.011017322509719736, 0.013822829334802958,
      0.014610902203253992, 0.013820839063358199, 0.019652039163657365, 0.02504540984721529, 0.028436423555063553, 0.03369466525672635,
      0.039012582885269036, 0.043115396311118645, 0.04972325943408514, 0.04599691842077028, 0.03417713760750411, 0.03366230897900722,
      0.0283253935398699, 0.027008076616388845, 0.0305650532753533, 0.03152916005069734, 0.030730926675822046, 0.03236199762237716,
      0.03141308685414743, 0.03144075935560229, 0.0314130868541475, 0.03236199762237707, 0.030730926675822612, 0.03152916005069797,
      0.030565053275353853, 0.027008076616389338, 0.028325393539858634, 0.033662308979022615, 0.03417713760746807, 0.04599691842053938,
      0.04972325943378652, 0.04311539631148536, 0.03901258288502566, 0.03369466525561501, 0.028436423558929225, 0.025045409844193314,
      0.01965203916280025, 0.013820839071723412, 0.014610902209400407, 0.013822829379464949, 0.011017322555589315, 0.0087357531513827,
      0.007118815305549718, 0.006168734989449388, 0.005924287318515392]
    - [0.00891194755561666, 0.009921382199213184, 0.01132121088457877, 0.013637829171934426, 0.015845656005178003, 0.017822302020366283,
      0.016750745700440935, 0.018683250023431186, 0.026656541551689818, 0.029912847640660573, 0.03504166054912056, 0.03978409585674362,
      0.04516675247496428, 0.051072318732882566, 0.05535055805841556, 0.0558935568838549, 0.04634962481296094, 0.04165909758286173,
      0.04005425217587779, 0.03294725116277819, 0.03403165566679297, 0.03617519448198221, 0.03985476874302061, 0.04114517850795857,
      0.039868762273318516, 0.04024960885468834, 0.0398687622733184, 0.041145178507959415, 0.039854768743021705, 0.036175194481979485,
      0.03403165566679317, 0.03294725116278203, 0.04005425217582737, 0.041659097582824586, 0.04634962481310815, 0.055893556884128094,
      0.055350558058460356, 0.05107231873301875, 0.04516675247391822, 0.03978409586024558, 0.035041660544809554, 0.029912847633067657,
      0.026656541571348343, 0.018683249996524962, 0.01675074569507114, 0.017822301944921674, 0.015845655900260464, 0.013637829020599826,
      0.01132121078105293, 0.009921382156488235, 0.008911947574551106]
    - [0.014623163733656764, 0.015482753900360881, 0.016988482350134483, 0.019270944110576296, 0.020664684925596803, 0.020599006397030765,
      0.020972332963467857, 0.026011504968817677, 0.031098195934668643, 0.035101461783375934, 0.04057749478853713, 0.04603529275919486,
      0.0504927872971182, 0.05831724955563587, 0.05981742931050332, 0.0644565135805282, 0.06386816465957851, 0.058274404337805494,
      0.05668298043615824, 0.04794783994319613, 0.043517110590795015, 0.04708512323476802, 0.052792603460568584, 0.054262405946647156,
      0.054269393874794986, 0.054562962690461875, 0.0542693938747951, 0.05426240594664727, 0.05279260346056747, 0.04708512323476823,
      0.04351711059079956, 0.0479478399432047, 0.05668298043615726, 0.058274404337898864, 0.06386816466001624, 0.06445651358162326,
      0.05981742931211602, 0.05831724955391361, 0.050492787299341244, 0.04603529275684363, 0.04057749478169943, 0.03510146182665226,
      0.03109819590694333, 0.02601150494590647, 0.020972332990457886, 0.020599006497596186, 0.02066468521765249, 0.01927094455607313,
      0.016988482735803362, 0.015482753928837578, 0.01462316368454861]
    - [0.020186410354964657, 0.021546529255345413, 0.022211934296155186, 0.021881086667568612, 0.023908916371375533, 0.02421417114206155,
      0.024158492990866542, 0.031886976908442236, 0.03534000823539865, 0.040812967323735495, 0.04527569531794997, 0.05179574595750166,
      0.05647148688527935, 0.06512053175630565, 0.06582056487081639, 0.07156995286410862, 0.0815279518288983, 0.08217794560874227,
      0.07643515134190951, 0.07300958552284627, 0.06630224208252578, 0.060607801783285085, 0.05805898796262487, 0.0597980273060614,
      0.06036088571780472, 0.05990259223575344, 0.060360885717804603, 0.059798027306061215, 0.05805898796262393, 0.060607801783291296,
      0.0663022420825122, 0.07300958552278301, 0.07643515134187237, 0.08217794560902011, 0.08152795182913446, 0.07156995286383416,
      0.06582056487370737, 0.06512053175254141, 0.056471486891435614, 0.05179574594516861, 0.04527569535087366, 0.04081296725441941,
      0.03534000808561846, 0.031886977293925735, 0.02415849273138016, 0.024214171325871402, 0.023908915429009452, 0.02188108519653089,
      0.022211933314391304, 0.021546528624527054, 0.020186410485900044]
    - [0.024803348296784097, 0.025020315648476076, 0.0252167638740553, 0.02628161571032209, 0.028051157453885093, 0.0273390481968493,
      0.028249287010493285, 0.03645371378998571, 0.0399586522027598, 0.045339935536878324, 0.0503930505967918, 0.05686988452843472,
      0.06200864715842848, 0.0707240648621891, 0.07369116601039166, 0.07536491958704361, 0.08285749537880824, 0.09046445080749686,
      0.0908845438836073, 0.09307530353359614, 0.09223821462560583, 0.08563286533185666, 0.0787928717652002, 0.0773547424615284,
      0.07753957937245425, 0.07756931183300889, 0.0775395793724542, 0.07735474246152749, 0.07879287176520132, 0.08563286533187288,
      0.09223821462557698, 0.09307530353356634, 0.0908845438836609, 0.09046445080763967, 0.08285749537870823, 0.07536491958470538,
      0.07369116601319764, 0.07072406485798381, 0.06200864716627732, 0.056869884512502814, 0.05039305062397195, 0.04533993546893509,
      0.039958652456132795, 0.036453713714190095, 0.02824928387413045, 0.027339047026955283, 0.028051160182302273, 0.02628162038248195,
      0.025216766891112772, 0.02502031727255146, 0.02480334794364297]
    - [0.028830326384172204, 0.02902264386382969, 0.029276296588532702, 0.029780601958367688, 0.030043392338517334, 0.030210281401344876,
      0.03386029439869894, 0.039933389053840605, 0.04485840795800068, 0.04975328541017327, 0.055290533498758815, 0.06138665921978281,
      0.06668742224560884, 0.07357377658769845, 0.07938671128442817, 0.08262171966153917, 0.08327362898260682, 0.08994018492326222,
      0.0967789416421022, 0.10004871555639556, 0.10221824283215925, 0.10355176985573067, 0.10617342285509301, 0.10740215213417612,
      0.10788798134603562, 0.10888534350986218, 0.10788798134603611, 0.10740215213417506, 0.10617342285509293, 0.10355176985573615,
      0.10221824283212295, 0.10004871555650224, 0.09677894164209315, 0.08994018492223772, 0.08327362898253425, 0.08262171966207238,
      0.07938671128449255, 0.07357377658443652, 0.06668742225171412, 0.06138665921153548, 0.055290533520147934, 0.04975328538614671,
      0.044858407994149724, 0.03993338861594248, 0.03386029578886524, 0.030210286650645932, 0.030043386935514588, 0.02978058773209803,
      0.0292762855120674, 0.029022645791757874, 0.028830327242030003]
    - [0.032549325357445, 0.033047259747444935, 0.03322742650736419, 0.0335432777297941, 0.03365230262139988, 0.03261753275634978,
      0.038478185184092656, 0.04294408481076653, 0.04875663327270148, 0.05334293916390535, 0.058820420257955926, 0.06623451112924258,
      0.07265334616365039, 0.07799732457986831, 0.08366313997058802, 0.08952659756123034, 0.09156454736537321, 0.09391049950877829,
      0.09943614365749566, 0.10612003994312713, 0.11075895916205483, 0.11430556004807527, 0.11520476054984218, 0.11645537802044355,
      0.11858044885387174, 0.12016100367248057, 0.11858044885387219, 0.1164553780204429, 0.11520476054984585, 0.11430556004806121,
      0.11075895916209247, 0.1061200399431719, 0.09943614365662863, 0.0939104995077718, 0.09156454736659217, 0.08952659756358732,
      0.0836631399676688, 0.07799732458880103, 0.07265334615350573, 0.06623451113315137, 0.05882042024422788, 0.053342939156236294,
      0.04875663323791382, 0.0429440851654849, 0.03847818640635662, 0.03261752040880414, 0.03365230310889824, 0.033543325374817835,
      0.03322744606493953, 0.03304727494842953, 0.032549323594320057]
    - [0.03621306556243204, 0.03644180732304283, 0.036242957337320636, 0.036251663650729356, 0.03602511168163826, 0.03512099925074504,
      0.04222011225979906, 0.04628190586323454, 0.05314431430615547, 0.057845422893461035, 0.06208258778852102, 0.06918439463310937,
      0.07723074810305691, 0.08363034277971565, 0.0890153604353644, 0.09490328397941271, 0.09860663250859956, 0.10308041425794492,
      0.10602304831133695, 0.11125227484378188, 0.11748961364349561, 0.1218920758395138, 0.12004179221578146, 0.12000778396776686,
      0.12286209174936345, 0.12422669964253132, 0.12286209174936301, 0.12000778396776599, 0.12004179221578476, 0.12189207583951239,
      0.1174896136434983, 0.11125227484372575, 0.10602304831104624, 0.1030804142597496, 0.09860663251106032, 0.09490328398402235,
      0.08901536043085699, 0.08363034278920327, 0.07723074807666097, 0.0691843946997988, 0.06208258771113288, 0.05784542306159745,
      0.05314431415090216, 0.046281905703986916, 0.04222010940887351, 0.03512101180813826, 0.03602515022263238, 0.03625154104791349,
      0.03624287378525419, 0.036441758449916976, 0.036213069294983226]
    - [0.03933212220034478, 0.039639247210968655, 0.03929917585407318, 0.039240389970874624, 0.03902418881296726, 0.03764806468933517,
      0.04596068402969189, 0.049120601176238655, 0.05474163764217241, 0.06143763037371733, 0.06731713248617333, 0.07242426928819959,
      0.07982313451567855, 0.08746191105594919, 0.09188479482027562, 0.09984988929612672, 0.10678961828503894, 0.11185846019524487,
      0.11694682066842876, 0.12248940955561127, 0.1281811945150084, 0.13232695754297624, 0.1354544619362984, 0.13786209474267844,
      0.14102271832068247, 0.14356209763359357, 0.1410227183206823, 0.13786209474267888, 0.13545446193629357, 0.132326957542985,
      0.1281811945149721, 0.12248940955580309, 0.11694682066879156, 0.11185846019355694, 0.10678961827725611, 0.09984988929270816,
      0.09188479481600463, 0.08746191107001927, 0.07982313450279756, 0.07242426931086972, 0.06731713228651824, 0.06143763074757716,
      0.0547416366510023, 0.04912060379943919, 0.045960683349846154, 0.03764806307632177, 0.039024086604115146, 0.039240495345801506,
      0.03929979376418624, 0.03963921615234749, 0.039332115961536344]
    - [0.04243335847612633, 0.042413978436674646, 0.04211643553478025, 0.04191220160286324, 0.04123867664707869, 0.040145234630178175,
      0.048539507475395184, 0.05269655757346679, 0.057559980581238956, 0.064158417946576, 0.07102073100308312, 0.07719552299423539,
      0.08427917745841208, 0.09172429302556812, 0.09574989992310533, 0.1030273832591083, 0.11312986397562241, 0.11968331597303158,
      0.12699406063252927, 0.13354407410267907, 0.13826064256170126, 0.1412333342706388, 0.14567160242491817, 0.14930783364445946,
      0.1533951317446949, 0.15830879127025269, 0.1533951317446944, 0.1493078336444605, 0.1456716024249174, 0.14123333427066403,
      0.13826064256165785, 0.1335440741025418, 0.12699406063146987, 0.11968331597535822, 0.11312986399389421, 0.10302738327718754,
      0.09574989991533095, 0.09172429304117216, 0.08427917742976736, 0.07719552304122664, 0.07102073084755264, 0.0641584183597569,
      0.05755997969013462, 0.052696559624589315, 0.04853949221178046, 0.04014527367460001, 0.04123875305966686, 0.04191249496995276,
      0.04211458703051649, 0.04241211732729664, 0.042433356184940194]
    - [0.044292783141021766, 0.044205774544707886, 0.04393652928671815, 0.04352004853326944, 0.04256667950075256, 0.04233814108379245,
      0.04948819587781914, 0.05468126465513685, 0.05970369527440307, 0.06562900654987142, 0.0721083596023548, 0.07923855380568481,
      0.08715333459802471, 0.09450284112314138, 0.09964240720849972, 0.10608194992110029, 0.11610502208087135, 0.1245048847144104,
      0.13302862507968954, 0.13924660828741064, 0.14350952963018054, 0.1469078145887256, 0.15026604117211295, 0.15295839063125216,
      0.15680708914459957, 0.1609709472782196, 0.15680708914460045, 0.1529583906312512, 0.15026604117211725, 0.1469078145886741,
      0.14350952963028402, 0.13924660828753962, 0.1330286250810673, 0.1245048847127117, 0.11610502205325657, 0.10608194988690306,
      0.09964240723320945, 0.09450284108193144, 0.08715333466024468, 0.07923855373076047, 0.0721083598301397, 0.06562900598517288,
      0.059703696273869254, 0.05468126395740575, 0.049488204634178475, 0.042338131257150705, 0.04256672308488472, 0.043519183271023824,
      0.043939337334339836, 0.04421061417962126, 0.044292826530262924]
    - [0.04524297523218039, 0.0451505727785504, 0.04461250967111168, 0.04443423775481086, 0.043640443214722754, 0.04209295072054584,
      0.050904522929750104, 0.05520394437675, 0.06047468857933105, 0.06621280823309127, 0.07269565776611506, 0.07908893097189039,
      0.08813991677974718, 0.0945563499910292, 0.1012930854765278, 0.1081336429525329, 0.1185808134640273, 0.12670541696152285,
      0.13598871440093577, 0.14156011451240377, 0.1467539719721267, 0.1500847800993291, 0.15450724691304243, 0.15688207508325924,
      0.16010393316693577, 0.16192860941848522, 0.16010393316694643, 0.1568820750832156, 0.15450724691319348, 0.1500847800988667,
      0.14675397197336656, 0.14156011450961822, 0.13598871440481636, 0.1267054169727491, 0.11858081327920833, 0.10813364265765424,
      0.10129308580290583, 0.09455634952035871, 0.08813991760293896, 0.07908892939923637, 0.072695660964222, 0.06621280119867579,
      0.060474705985769185, 0.055203893880772216, 0.05090469504519478, 0.042092299468510244, 0.04364296683716009, 0.04442493018882349,
      0.044632317674762854, 0.045176931883057755, 0.04524018184947155]
  residuals:
    curvature_1_m: [null, null, null, null, null, -0.2072, 12.21, -4.806, -14.01, -23.0, -22.8, -13.46, -0.1425, 6.116, 10.24,
      16.99, 19.54, 3.598, -1.098, -0.4222, 0.177, 1.703, -0.1091, -0.5261, 0.5417, 3.869e-12, -0.5417, 0.5261, 0.1091, -1.703,
      -0.177, 0.4222, 1.098, -3.598, -19.54, -16.99, -10.24, -6.116, 0.1425, 13.46, 22.8, 23.0, 14.01, 4.806, -12.21, 0.2072,
      null, null, null, null, null, null, -1.083, 0.9574, 7.476, -0.3016, -15.6, -26.97, -30.93, -28.23, -17.75, -3.515, 3.293,
      5.103, 6.11, 11.03, 15.39, -0.7626, 0.7708, -0.6997, 0.389, -0.1224, -0.3255, 2.927, -8.283, -1.829, -2.54e-10, 1.829,
      8.283, -2.927, 0.3255, 0.1224, -0.389, 0.6997, -0.7708, 0.7626, -15.39, -11.03, -6.11, -5.103, -3.293, 3.515, 17.75,
      28.23, 30.93, 26.97, 15.6, 0.3016, -7.476, -0.9574, 1.083, null, 0.6712, 12.76, -14.21, -28.55, -33.2, -31.22, -27.82,
      -15.12, -4.229, 5.477, 5.78, 4.354, 3.455, 4.916, 8.158, 2.333, -3.905, 2.086, -0.6428, 0.3842, -0.1436, -0.1729, -0.2067,
      1.024, 1.859, -2.45e-10, -1.859, -1.024, 0.2067, 0.1729, 0.1436, -0.3842, 0.6428, -2.086, 3.905, -2.333, -8.158, -4.916,
      -3.455, -4.354, -5.78, -5.477, 4.229, 15.12, 27.82, 31.22, 33.2, 28.55, 14.21, -12.76, -0.6712, -18.71, -24.08, -28.86,
      -27.66, -22.46, -15.93, -11.09, 10.15, 12.36, 8.342, 4.57, 2.685, 0.2927, 1.847, 8.483, -6.54, -0.9492, 3.412, -0.6685,
      0.2343, 0.004159, 0.2861, -0.1971, -0.595, -0.8322, -3.69e-11, 0.8322, 0.595, 0.1971, -0.2861, -0.004159, -0.2343, 0.6685,
      -3.412, 0.9492, 6.54, -8.483, -1.847, -0.2927, -2.685, -4.57, -8.342, -12.36, -10.15, 11.09, 15.93, 22.46, 27.66, 28.86,
      24.08, 18.71, -24.15, -21.68, -17.31, -11.0, -7.184, -1.909, 13.77, 17.94, 10.07, 5.23, 2.85, 0.6297, -2.541, 0.8847,
      10.66, -3.048, 0.4459, 3.745, -0.5583, 0.368, -0.3386, -0.1526, 0.1627, 0.3233, 0.4038, 2.26e-10, -0.4038, -0.3233,
      -0.1627, 0.1526, 0.3386, -0.368, 0.5583, -3.745, -0.4459, 3.048, -10.66, -0.8847, 2.541, -0.6297, -2.85, -5.23, -10.07,
      -17.94, -13.77, 1.909, 7.184, 11.0, 17.31, 21.68, 24.15, -13.05, -7.433, -4.834, -1.239, -0.508, 10.15, 16.06, 9.172,
      3.231, 2.357, 0.4964, -1.409, -3.28, 0.7936, 10.79, -1.205, -0.6665, 2.134, -1.781, 0.4488, 0.06288, 0.1391, 0.03111,
      -0.2969, -0.1185, 4.171e-11, 0.1185, 0.2969, -0.03111, -0.1391, -0.06288, -0.4488, 1.781, -2.134, 0.6665, 1.205, -10.79,
      -0.7936, 3.28, 1.409, -0.4964, -2.357, -3.231, -9.172, -16.06, -10.15, 0.508, 1.239, 4.834, 7.433, 13.05, -4.496, -2.195,
      -1.573, 1.196, 2.963, 9.39, 9.194, 0.9291, -0.4753, -1.279, 0.01824, 0.3413, -2.026, 0.3138, 12.4, -0.8535, -0.5218,
      0.8062, 3.018, -0.6689, 0.2299, -0.2394, -0.06735, 0.1881, 0.04511, -7.306e-10, -0.04511, -0.1881, 0.06735, 0.2394,
      -0.2299, 0.6689, -3.018, -0.8062, 0.5218, 0.8535, -12.4, -0.3138, 2.026, -0.3413, -0.01824, 1.279, 0.4753, -0.9291,
      -9.194, -9.39, -2.963, -1.196, 1.573, 2.195, 4.496, -0.6288, -1.451, -1.972, -1.547, 3.054, 5.212, 1.222, -0.55, 0.04816,
      0.6382, -0.3093, 0.3221, -2.385, 0.526, 8.929, -2.981, -1.558, 0.5799, 1.405, -3.101, 0.6236, 0.1832, -0.0107, -0.09056,
      -0.02583, 8.493e-11, 0.02583, 0.09056, 0.0107, -0.1832, -0.6235, 3.101, -1.405, -0.5799, 1.558, 2.981, -8.929, -0.526,
      2.385, -0.3221, 0.3093, -0.6382, -0.04816, 0.55, -1.222, -5.212, -3.054, 1.547, 1.972, 1.451, 0.6288, -2.419, -2.762,
      3.159, 0.6583, 0.4154, 3.498, -0.6033, 0.2401, -0.4969, 0.3675, -0.3898, 0.3682, -3.435, 0.4475, 3.674, -0.792, 0.8875,
      -3.742, 0.2784, 2.169, -2.227, -0.4847, 0.2727, 0.03681, 0.0182, 2.479e-09, -0.0182, -0.03681, -0.2727, 0.4847, 2.227,
      -2.169, -0.2784, 3.742, -0.8875, 0.792, -3.674, -0.4475, 3.435, -0.3682, 0.3898, -0.3675, 0.4969, -0.2401, 0.6033, -3.498,
      -0.4154, -0.6583, -3.159, 2.762, 2.419, -2.249, 0.0112, 0.9059, -2.461, -0.04371, 1.087, -0.5664, 0.6693, -0.233, 0.3693,
      -0.4433, 0.5871, -2.635, 0.3226, -0.1052, 4.91, -6.587, 0.4831, 0.1774, -4.49, 0.9946, 2.691, -0.5464, 0.1075, -0.05245,
      1.315e-09, 0.05245, -0.1075, 0.5464, -2.691, -0.9946, 4.49, -0.1774, -0.4831, 6.587, -4.91, 0.1052, -0.3226, 2.635,
      -0.5871, 0.4433, -0.3693, 0.233, -0.6693, 0.5664, -1.087, 0.04371, 2.461, -0.9059, -0.0112, 2.249, -2.853, 0.2829, 0.324,
      1.101, -0.004524, -0.0381, 0.05582, -0.4026, -0.1769, 0.2312, -0.4404, 0.6434, -1.923, 1.063, -0.4261, -0.06399, 5.335,
      -4.631, 0.1066, 1.564, -1.009, -1.809, 0.03519, 0.009385, 0.004573, 1.493e-09, -0.004573, -0.009385, -0.03519, 1.809,
      1.009, -1.564, -0.1066, 4.631, -5.335, 0.06399, 0.4261, -1.063, 1.923, -0.6434, 0.4404, -0.2312, 0.1769, 0.4026, -0.05582,
      0.0381, 0.004523, -1.101, -0.324, -0.2829, 2.853, -0.324, -0.5978, 0.03887, -0.468, 1.036, -0.3141, 0.05675, 0.4454,
      0.02315, 0.03347, -0.03124, 0.2572, -1.886, 1.166, -0.2445, -0.6409, 0.04129, 5.506, -3.342, -0.2918, 1.134, 0.9934,
      0.4001, -0.07623, -0.01952, 2.313e-09, 0.01952, 0.07623, -0.4001, -0.9934, -1.134, 0.2918, 3.342, -5.506, -0.04129,
      0.6409, 0.2445, -1.166, 1.886, -0.2572, 0.03124, -0.03347, -0.02315, -0.4454, -0.05675, 0.3141, -1.036, 0.468, -0.03887,
      0.5978, 0.324, -0.992, -0.2579, 0.1991, 0.4984, 1.475, -0.1982, 0.1019, -0.4123, -0.1379, 0.3712, -0.5075, 0.2911, -1.599,
      0.9367, 0.3611, 0.6605, -0.698, -0.1583, 4.911, -0.7516, -2.49, -1.059, -0.2873, 0.2041, 0.07342, 3.975e-10, -0.07342,
      -0.2041, 0.2873, 1.059, 2.49, 0.7516, -4.911, 0.1583, 0.698, -0.6605, -0.3611, -0.9367, 1.599, -0.2911, 0.5075, -0.3712,
      0.1379, 0.4123, -0.1019, 0.1982, -1.475, -0.4985, -0.1991, 0.2579, 0.992, -1.213, -0.5608, 0.2464, 0.3339, 1.059, -0.2532,
      0.1301, 0.1983, -0.2102, 0.205, -0.1571, 0.7036, -1.148, 0.3294, -0.1718, -0.5266, 0.6039, -0.3093, -0.2732, 0.7396,
      1.075, 2.274, -0.3629, -0.1541, -0.1852, -8.651e-10, 0.1852, 0.1541, 0.3629, -2.274, -1.075, -0.7396, 0.2732, 0.3093,
      -0.6039, 0.5266, 0.1718, -0.3294, 1.148, -0.7036, 0.1571, -0.205, 0.2102, -0.1983, -0.1301, 0.2532, -1.059, -0.3338,
      -0.2464, 0.5609, 1.213, -0.6915, -0.1507, 0.3464, 0.1051, 0.6559, -0.2365, -0.0399, 0.1529, -0.1346, 0.2129, -0.5108,
      0.6466, -1.575, 1.158, 0.1235, 0.1038, -0.1442, 0.118, -0.04383, -0.3547, -0.7266, -0.4576, 0.2707, 0.2432, 0.1248,
      4.654e-10, -0.1248, -0.2432, -0.2707, 0.4576, 0.7266, 0.3547, 0.04383, -0.118, 0.1442, -0.1038, -0.1235, -1.158, 1.575,
      -0.6466, 0.5108, -0.2129, 0.1346, -0.1529, 0.0399, 0.2365, -0.6559, -0.1052, -0.3464, 0.1507, 0.6915, -0.4736, -0.07567,
      0.3528, 0.08141, 0.1727, -0.08694, -0.01834, 0.01278, -0.04811, 0.06285, -0.1196, 0.2931, -0.348, -0.247, 0.3046, -0.166,
      -0.02645, 0.07668, -0.03593, 0.09206, 0.2251, 0.09876, -0.09182, -0.1165, -0.04691, 1.409e-10, 0.04691, 0.1165, 0.09182,
      -0.09876, -0.2251, -0.09206, 0.03593, -0.07668, 0.02645, 0.166, -0.3046, 0.247, 0.348, -0.2931, 0.1196, -0.06285, 0.04811,
      -0.01278, 0.01834, 0.08694, -0.1727, -0.08139, -0.3528, 0.0757, 0.4737, -0.2535, 0.1207, 0.07621, -0.2306, 0.4211, -0.1693,
      0.03618, 0.03029, -0.04971, 0.09778, -0.1988, 0.3868, -0.5656, 0.6384, -0.5215, 0.403, -0.2621, 0.1681, -0.1228, 0.07438,
      -0.06419, 0.01461, -0.004293, 0.02409, -0.004248, -3.332e-11, 0.004248, -0.02409, 0.004293, -0.01461, 0.06419, -0.07438,
      0.1228, -0.1681, 0.2621, -0.403, 0.5215, -0.6384, 0.5656, -0.3868, 0.1988, -0.09777, 0.04968, -0.03024, -0.03625, 0.1691,
      -0.419, 0.2331, -0.1167, -0.08781, 0.2567]
    speed_m_s: [2.905e-06, -1.952e-06, 2.121e-06, -3.172e-07, 1.525e-06, 1.617e-05, -2.878e-06, -3.729e-06, 3.122e-05, -9.089e-05,
      0.0001772, -0.0001849, 0.0001475, -8.341e-05, 8.499e-05, -0.0001309, 0.001179, -0.0002077, 8.09e-05, 1.675e-05, -5.296e-05,
      0.0001245, -0.0001826, 0.000164, -9.026e-05, 3.093e-05, -9.026e-05, 0.000164, -0.0001826, 0.0001245, -5.296e-05, 1.675e-05,
      8.09e-05, -0.0002077, 0.001179, -0.0001309, 8.499e-05, -8.341e-05, 0.0001475, -0.0001849, 0.0001772, -9.089e-05, 3.122e-05,
      -3.729e-06, -2.878e-06, 1.617e-05, 1.525e-06, -3.172e-07, 2.121e-06, -1.952e-06, 2.905e-06, -1.086e-05, -5.251e-06,
      4.434e-05, -1.396e-05, -1.261e-05, 8.069e-07, -3.153e-05, -0.0001039, 0.0001704, 1.8e-05, -0.0001937, 9.877e-05, -3.001e-05,
      -8.55e-06, -0.0001368, 0.001961, -0.0007941, 0.0001732, -0.0001726, 0.0001346, -8.275e-05, 7.711e-05, -0.0001678, 0.0001839,
      2.042e-05, 3.46e-05, 2.042e-05, 0.0001839, -0.0001678, 7.711e-05, -8.275e-05, 0.0001346, -0.0001726, 0.0001732, -0.0007941,
      0.001961, -0.0001368, -8.55e-06, -3.001e-05, 9.877e-05, -0.0001937, 1.8e-05, 0.0001704, -0.0001039, -3.153e-05, 8.069e-07,
      -1.261e-05, -1.396e-05, 4.434e-05, -5.251e-06, -1.086e-05, 2.787e-05, 9.706e-06, -3.255e-05, -6.271e-05, 1.403e-05,
      2.742e-05, -4.56e-05, 0.000288, -0.0003276, -5.06e-05, 0.0001393, -8.26e-05, 7.084e-05, -0.0001743, 0.000511, 5.759e-05,
      -0.001174, 0.000702, -0.0002099, 0.0001442, -9.652e-05, 0.0001265, -3.213e-06, -0.0001179, -0.0001598, -2.003e-05, -0.0001598,
      -0.0001179, -3.213e-06, 0.0001265, -9.652e-05, 0.0001442, -0.0002099, 0.000702, -0.001174, 5.759e-05, 0.000511, -0.0001743,
      7.084e-05, -8.26e-05, 0.0001393, -5.06e-05, -0.0003276, 0.000288, -4.56e-05, 2.742e-05, 1.403e-05, -6.271e-05, -3.255e-05,
      9.706e-06, 2.787e-05, -2.944e-05, -5.611e-05, -1.78e-06, 0.0001098, 9.327e-05, -0.0001944, 0.0003113, -0.0001869, 3.479e-05,
      6.154e-05, 2.562e-05, -1.149e-05, 0.0001279, -0.000158, 0.001452, -0.001965, 6.17e-06, 0.001294, -0.000542, 0.0001373,
      -3.398e-05, -0.0001666, 3.752e-05, 5.002e-05, 0.0001698, 2.778e-06, 0.0001698, 5.002e-05, 3.752e-05, -0.0001666, -3.398e-05,
      0.0001373, -0.000542, 0.001294, 6.17e-06, -0.001965, 0.001452, -0.000158, 0.0001279, -1.149e-05, 2.562e-05, 6.154e-05,
      3.479e-05, -0.0001869, 0.0003113, -0.0001944, 9.327e-05, 0.0001098, -1.78e-06, -5.611e-05, -2.944e-05, 1.084e-05, 8.743e-05,
      4.313e-05, -7.282e-05, -0.0002311, 0.0002211, -1.722e-05, -0.0003837, 0.000201, -2.39e-05, 9.571e-06, -0.0001781, 7.681e-05,
      -0.0001277, 0.001137, -0.0005282, -3.717e-05, 0.00205, -0.001473, 0.000298, -0.0001292, 0.000321, 2.756e-05, -5.412e-05,
      -5.792e-05, 1.086e-05, -5.792e-05, -5.412e-05, 2.756e-05, 0.000321, -0.0001292, 0.000298, -0.001473, 0.00205, -3.717e-05,
      -0.0005282, 0.001137, -0.0001277, 7.681e-05, -0.0001781, 9.571e-06, -2.39e-05, 0.000201, -0.0003837, -1.722e-05, 0.0002211,
      -0.0002311, -7.282e-05, 4.313e-05, 8.743e-05, 1.084e-05, 2.597e-05, -7.957e-05, -6.583e-05, 5.165e-05, 0.00017, -1.864e-05,
      -0.0001491, 0.0002145, -2.331e-05, -0.0001275, -1.324e-05, 0.000217, -5.141e-05, -0.0001667, 0.0004488, 7.517e-05, -0.00167,
      0.002268, -0.004459, -1.768e-05, 0.0001328, -4.708e-05, -0.0003171, 0.004089, -5.433e-05, 6.312e-05, -5.433e-05, 0.004089,
      -0.0003171, -4.708e-05, 0.0001328, -1.768e-05, -0.004459, 0.002268, -0.00167, 7.517e-05, 0.0004488, -0.0001667, -5.141e-05,
      0.000217, -1.324e-05, -0.0001275, -2.331e-05, 0.0002145, -0.0001491, -1.864e-05, 0.00017, 5.165e-05, -6.583e-05, -7.957e-05,
      2.597e-05, -4.751e-05, 3.298e-05, 4.017e-05, -9.621e-05, -4.779e-05, 8.601e-05, -0.0002636, 0.0001841, -0.0001897, 0.0002747,
      -8.357e-05, -8.183e-05, -1.576e-05, 0.000172, -0.0003449, 0.0007854, -0.004998, 5.01e-05, 0.005209, -0.002574, 0.00015,
      -0.0003447, 0.0001462, -0.0006147, -0.0001476, -8.188e-05, -0.0001476, -0.0006147, 0.0001462, -0.0003447, 0.00015, -0.002574,
      0.005209, 5.01e-05, -0.004998, 0.0007854, -0.0003449, 0.000172, -1.576e-05, -8.183e-05, -8.357e-05, 0.0002747, -0.0001897,
      0.0001841, -0.0002636, 8.601e-05, -4.779e-05, -9.621e-05, 4.017e-05, 3.298e-05, -4.75e-05, 3.56e-05, -8.733e-05, 7.411e-05,
      0.0001104, -1.39e-05, -4.049e-05, 0.0001259, -5.287e-05, 5.523e-05, -0.0001628, 0.0001472, -4.197e-05, -4.702e-05, 0.0001222,
      -0.0002783, 0.00628, -0.01161, -0.00635, 0.0001856, -0.006775, -6.788e-05, 0.002081, 0.0009421, 0.0001792, 0.0002183,
      0.0002547, 0.0002183, 0.0001792, 0.0009421, 0.002081, -6.788e-05, -0.006775, 0.0001856, -0.00635, -0.01161, 0.00628,
      -0.0002783, 0.0001222, -4.702e-05, -4.197e-05, 0.0001472, -0.0001628, 5.523e-05, -5.287e-05, 0.0001259, -4.049e-05,
      -1.39e-05, 0.0001104, 7.411e-05, -8.733e-05, 3.56e-05, -6.543e-06, 0.0001502, -0.000128, -0.0001583, 0.0001901, -0.0004599,
      0.0001884, -0.0001758, 0.0003658, -0.0001748, 0.0001725, -0.0001534, 5.605e-05, 8.433e-05, -0.0002711, 0.0001936, 0.001347,
      0.00238, -0.006066, 0.000822, -0.009995, -0.002999, -0.0002162, 2.564e-05, -6.806e-05, -0.0001062, -6.806e-05, 2.564e-05,
      -0.0002162, -0.002999, -0.009995, 0.000822, -0.006066, 0.00238, 0.001347, 0.0001936, -0.0002711, 8.433e-05, 5.605e-05,
      -0.0001534, 0.0001725, -0.0001748, 0.0003658, -0.0001758, 0.0001884, -0.0004599, 0.0001901, -0.0001583, -0.000128, 0.0001502,
      -6.543e-06, -1.163e-05, -6.695e-05, 2.788e-05, 0.0001643, 5.414e-05, -0.0002961, 0.0002349, -0.0003178, 0.000107, -0.000184,
      0.0001735, -0.000175, 0.0001041, 7.687e-05, 1.963e-05, -0.002529, 0.0001632, -5.795e-05, -2.167e-05, 0.0005761, 0.002686,
      0.01052, -0.01127, -0.009759, -0.00982, -0.01005, -0.00982, -0.009759, -0.01127, 0.01052, 0.002686, 0.0005761, -2.167e-05,
      -5.795e-05, 0.0001632, -0.002529, 1.963e-05, 7.687e-05, 0.0001041, -0.000175, 0.0001735, -0.000184, 0.000107, -0.0003178,
      0.0002349, -0.0002961, 5.414e-05, 0.0001643, 2.788e-05, -6.695e-05, -1.163e-05, 2.784e-05, -2.567e-05, 1.203e-05, -0.0001828,
      6.375e-05, -3.386e-05, 4.199e-05, 8.023e-05, 0.0001201, -0.0001069, 0.0001923, -0.0001308, 0.0001279, -0.0002074, 0.0002998,
      -0.0001502, -0.00252, 0.0002634, -0.0001019, -0.0001888, 4.269e-06, -0.0002001, 0.001238, 0.001722, 0.001498, 0.001297,
      0.001498, 0.001722, 0.001238, -0.0002001, 4.269e-06, -0.0001888, -0.0001019, 0.0002634, -0.00252, -0.0001502, 0.0002998,
      -0.0002074, 0.0001279, -0.0001308, 0.0001923, -0.0001069, 0.0001201, 8.023e-05, 4.199e-05, -3.386e-05, 6.375e-05, -0.0001828,
      1.204e-05, -2.566e-05, 2.784e-05, -4.142e-05, 5.935e-05, -3.455e-05, 0.0002088, -0.0001213, 6.017e-05, -1.508e-05, -0.0001617,
      -3.588e-05, -1.556e-05, -2.665e-05, -0.0001314, 3.299e-05, -2.601e-06, -4.363e-05, 0.0004612, -6.07e-05, -0.001918,
      0.0007947, 3.791e-05, -0.0001189, 0.0001903, 0.0001299, 3.11e-05, -5.443e-05, 0.0001096, -5.443e-05, 3.11e-05, 0.0001299,
      0.0001903, -0.0001189, 3.791e-05, 0.0007947, -0.001918, -6.07e-05, 0.0004612, -4.363e-05, -2.601e-06, 3.299e-05, -0.0001314,
      -2.665e-05, -1.556e-05, -3.588e-05, -0.0001617, -1.508e-05, 6.017e-05, -0.0001213, 0.0002088, -3.456e-05, 5.934e-05,
      -4.142e-05, 4.019e-05, -2.967e-05, -3.42e-05, 1.608e-05, -0.0001301, 0.0001092, -5.079e-05, 0.0001408, 0.0001001, -0.0001513,
      0.000224, 2.563e-05, 0.0001479, -0.0004211, 0.0001219, -0.0002664, 0.0005925, 3.677e-05, -0.001036, 8.995e-05, 0.0001281,
      -0.0001303, -0.0002409, -1.198e-05, 5.589e-05, -1.808e-05, 5.589e-05, -1.198e-05, -0.0002409, -0.0001303, 0.0001281,
      8.995e-05, -0.001036, 3.677e-05, 0.0005925, -0.0002664, 0.0001219, -0.0004211, 0.0001479, 2.563e-05, 0.000224, -0.0001513,
      0.0001001, 0.0001408, -5.079e-05, 0.0001092, -0.0001301, 1.608e-05, -3.418e-05, -2.965e-05, 4.019e-05, -2.979e-05, 2.882e-05,
      -3.406e-05, 0.0001201, -0.0001257, 9.452e-05, -6.519e-05, -8.017e-05, 8.949e-05, -9.107e-05, -5.912e-05, -0.0001901,
      0.000154, -2.38e-05, 0.0001536, 8.386e-06, -0.0001925, 9.844e-05, 3.434e-05, -0.0001142, -0.0002201, 0.0003148, -0.0001205,
      -0.0007725, -0.001876, -0.002041, -0.001876, -0.0007725, -0.0001205, 0.0003148, -0.0002201, -0.0001142, 3.434e-05, 9.844e-05,
      -0.0001925, 8.386e-06, 0.0001536, -2.38e-05, 0.000154, -0.0001901, -5.912e-05, -9.107e-05, 8.949e-05, -8.017e-05, -6.519e-05,
      9.452e-05, -0.0001257, 0.0001201, -3.408e-05, 2.873e-05, -2.979e-05, 6.84e-06, -2.774e-06, -6.276e-05, 0.0001311, -0.0002045,
      0.0001624, -3.3e-05, -3.91e-05, 1.814e-05, -3.268e-05, 0.0002347, -0.0002285, 0.0001912, -0.0006577, -3.706e-05, 2.542e-05,
      0.0001228, -8.864e-05, 3.024e-08, 5.22e-05, 0.0001717, -0.0001614, 0.0001952, 0.0004386, 0.0007534, 0.003131, 0.0007534,
      0.0004386, 0.0001952, -0.0001614, 0.0001717, 5.22e-05, 3.024e-08, -8.864e-05, 0.0001228, 2.542e-05, -3.706e-05, -0.0006577,
      0.0001912, -0.0002285, 0.0002347, -3.268e-05, 1.814e-05, -3.91e-05, -3.3e-05, 0.0001624, -0.0002045, 0.0001311, -6.281e-05,
      -2.518e-06, 6.844e-06, 2.962e-06, 2.55e-05, -3.709e-05, 0.0001555, -0.0002565, 0.0001472, -1.698e-05, 8.575e-06, 3.334e-06,
      1.441e-05, -5.354e-05, 6.848e-05, -4.946e-05, 0.0001963, -0.0001244, 9.626e-06, 6.531e-05, -8.2e-05, 0.0001168, -3.665e-05,
      8.917e-07, 7.448e-06, -1.921e-05, -7.454e-05, -0.0002686, 0.0002238, -0.0002686, -7.454e-05, -1.921e-05, 7.448e-06,
      8.917e-07, -3.665e-05, 0.0001168, -8.2e-05, 6.531e-05, 9.626e-06, -0.0001244, 0.0001963, -4.946e-05, 6.848e-05, -5.354e-05,
      1.441e-05, 3.334e-06, 8.575e-06, -1.698e-05, 0.0001472, -0.0002565, 0.0001555, -3.702e-05, 2.524e-05, 2.954e-06, -3.682e-06,
      3.872e-06, -4.867e-05, 0.0001377, -0.00021, 0.0001507, -5.832e-05, 8.595e-06, -6.779e-06, -6.152e-06, 3.315e-05, -0.0001098,
      0.000166, -0.0002042, 0.0002008, -0.0008099, 0.0004826, -0.0002168, 0.0001678, -0.0001381, 9.08e-05, -8.753e-05, 6.718e-05,
      -4.636e-05, 1.356e-05, 3.593e-06, 1.356e-05, -4.636e-05, 6.718e-05, -8.753e-05, 9.08e-05, -0.0001381, 0.0001678, -0.0002168,
      0.0004826, -0.0008099, 0.0002008, -0.0002042, 0.000166, -0.0001098, 3.315e-05, -6.151e-06, -6.781e-06, 8.601e-06, -5.834e-05,
      0.0001508, -0.0002102, 0.0001383, -4.954e-05, 4.488e-06, -3.786e-06]
