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
  bias_v: [-250.0, -240.0, -230.0, -220.0, -210.0, -200.0, -190.0, -180.0, -170.0, -160.0, -150.0, -140.0, -130.0, -120.0,
    -110.0, -100.0, -90.0, -80.0, -70.0, -60.0, -50.0, -40.0, -30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0,
    70.0, 80.0, 90.0, 100.0, 110.0, 120.0, 130.0, 140.0, 150.0, 160.0, 170.0, 180.0, 190.0, 200.0, 210.0, 220.0, 230.0, 240.0,
    250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 1
  run_time_s: 27.2
  fit: grid resolution (robot_control.lookup_fit.grid_fit_options)
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.000198116, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -240.0, speed_m_s: 0.000318671, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -230.0, speed_m_s: 0.000492378, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -220.0, speed_m_s: 0.00066069, curvature_1_m: 91.41, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -210.0, speed_m_s: 0.00105198, curvature_1_m: 70.6786, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.00202125, curvature_1_m: 33.1521, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -190.0, speed_m_s: 0.00324379, curvature_1_m: 16.7049, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -180.0, speed_m_s: 0.00472652, curvature_1_m: 10.0203, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -170.0, speed_m_s: 0.00601681, curvature_1_m: 12.7649, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -160.0, speed_m_s: 0.00762374, curvature_1_m: 20.4013, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.0113205, curvature_1_m: 29.1554, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -140.0, speed_m_s: 0.0160101, curvature_1_m: 34.3783, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -130.0, speed_m_s: 0.0196915, curvature_1_m: 39.6112, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -120.0, speed_m_s: 0.0215089, curvature_1_m: 49.0065, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -110.0, speed_m_s: 0.0224653, curvature_1_m: 53.1252, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0223501, curvature_1_m: 54.4506, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -90.0, speed_m_s: 0.0170046, curvature_1_m: 38.3568, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -80.0, speed_m_s: 0.0158021, curvature_1_m: 31.937, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -70.0, speed_m_s: 0.0154507, curvature_1_m: 34.333, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -60.0, speed_m_s: 0.0143735, curvature_1_m: 36.312, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.0128172, curvature_1_m: 37.3638, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -40.0, speed_m_s: 0.011331, curvature_1_m: 28.3669, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -30.0, speed_m_s: 0.0137424, curvature_1_m: 12.362, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -20.0, speed_m_s: 0.011945, curvature_1_m: 11.1339, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -10.0, speed_m_s: 0.00510709, curvature_1_m: 22.8029, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.00461346, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 10.0, speed_m_s: 0.00510709, curvature_1_m: -22.8029, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 20.0, speed_m_s: 0.011945, curvature_1_m: -11.1339, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 30.0, speed_m_s: 0.0137424, curvature_1_m: -12.362, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 40.0, speed_m_s: 0.011331, curvature_1_m: -28.3669, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.0128172, curvature_1_m: -37.3638, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 60.0, speed_m_s: 0.0143735, curvature_1_m: -36.312, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 70.0, speed_m_s: 0.0154507, curvature_1_m: -34.333, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 80.0, speed_m_s: 0.0158021, curvature_1_m: -31.937, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 90.0, speed_m_s: 0.0170046, curvature_1_m: -38.3568, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0223501, curvature_1_m: -54.4506, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 110.0, speed_m_s: 0.0224653, curvature_1_m: -53.1252, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 120.0, speed_m_s: 0.0215089, curvature_1_m: -49.0065, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 130.0, speed_m_s: 0.0196915, curvature_1_m: -39.6112, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 140.0, speed_m_s: 0.0160101, curvature_1_m: -34.3783, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.0113205, curvature_1_m: -29.1554, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 160.0, speed_m_s: 0.00762374, curvature_1_m: -20.4013, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 170.0, speed_m_s: 0.00601681, curvature_1_m: -12.7649, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 180.0, speed_m_s: 0.00472652, curvature_1_m: -10.0203, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 190.0, speed_m_s: 0.00324379, curvature_1_m: -16.7049, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.00202125, curvature_1_m: -33.1521, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 210.0, speed_m_s: 0.00105198, curvature_1_m: -70.6786, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 220.0, speed_m_s: 0.00066069, curvature_1_m: -91.41, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 230.0, speed_m_s: 0.000492378, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 240.0, speed_m_s: 0.000318671, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.000198116, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.00100417, curvature_1_m: 92.8885, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -240.0, speed_m_s: 0.00125461, curvature_1_m: 82.282, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -230.0, speed_m_s: 0.00204947, curvature_1_m: 47.0226, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -220.0, speed_m_s: 0.003101, curvature_1_m: 27.3339, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -210.0, speed_m_s: 0.00445842, curvature_1_m: 17.2822, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.0060511, curvature_1_m: 14.1273, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -190.0, speed_m_s: 0.00740958, curvature_1_m: 19.0726, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -180.0, speed_m_s: 0.00866816, curvature_1_m: 27.3434, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -170.0, speed_m_s: 0.0124981, curvature_1_m: 35.6745, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -160.0, speed_m_s: 0.0173921, curvature_1_m: 39.976, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0212153, curvature_1_m: 43.4408, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -140.0, speed_m_s: 0.0237439, curvature_1_m: 52.9505, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -130.0, speed_m_s: 0.0262734, curvature_1_m: 58.889, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -120.0, speed_m_s: 0.0277584, curvature_1_m: 61.1576, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -110.0, speed_m_s: 0.0279772, curvature_1_m: 61.5478, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.021352, curvature_1_m: 43.4916, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -90.0, speed_m_s: 0.019754, curvature_1_m: 41.1741, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -80.0, speed_m_s: 0.0179232, curvature_1_m: 33.5442, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -70.0, speed_m_s: 0.0175875, curvature_1_m: 34.6214, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -60.0, speed_m_s: 0.0165371, curvature_1_m: 35.3242, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.01523, curvature_1_m: 36.2493, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -40.0, speed_m_s: 0.0132398, curvature_1_m: 35.9393, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -30.0, speed_m_s: 0.0154984, curvature_1_m: 9.03059, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -20.0, speed_m_s: 0.0153563, curvature_1_m: 6.94288, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -10.0, speed_m_s: 0.0201631, curvature_1_m: 8.45499, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.0191271, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 10.0, speed_m_s: 0.0201631, curvature_1_m: -8.45499, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 20.0, speed_m_s: 0.0153563, curvature_1_m: -6.94288, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 30.0, speed_m_s: 0.0154984, curvature_1_m: -9.03059, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 40.0, speed_m_s: 0.0132398, curvature_1_m: -35.9393, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.01523, curvature_1_m: -36.2493, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 60.0, speed_m_s: 0.0165371, curvature_1_m: -35.3242, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 70.0, speed_m_s: 0.0175875, curvature_1_m: -34.6214, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 80.0, speed_m_s: 0.0179232, curvature_1_m: -33.5442, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 90.0, speed_m_s: 0.019754, curvature_1_m: -41.1741, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.021352, curvature_1_m: -43.4916, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 110.0, speed_m_s: 0.0279772, curvature_1_m: -61.5478, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 120.0, speed_m_s: 0.0277584, curvature_1_m: -61.1576, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 130.0, speed_m_s: 0.0262734, curvature_1_m: -58.889, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 140.0, speed_m_s: 0.0237439, curvature_1_m: -52.9505, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0212153, curvature_1_m: -43.4408, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 160.0, speed_m_s: 0.0173921, curvature_1_m: -39.976, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 170.0, speed_m_s: 0.0124981, curvature_1_m: -35.6745, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 180.0, speed_m_s: 0.00866816, curvature_1_m: -27.3434, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 190.0, speed_m_s: 0.00740958, curvature_1_m: -19.0726, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.0060511, curvature_1_m: -14.1273, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 210.0, speed_m_s: 0.00445842, curvature_1_m: -17.2822, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 220.0, speed_m_s: 0.003101, curvature_1_m: -27.3339, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 230.0, speed_m_s: 0.00204947, curvature_1_m: -47.0226, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 240.0, speed_m_s: 0.00125461, curvature_1_m: -82.282, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.00100417, curvature_1_m: -92.8885, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00274163, curvature_1_m: 44.1873, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -240.0, speed_m_s: 0.00385265, curvature_1_m: 29.7849, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -230.0, speed_m_s: 0.00526539, curvature_1_m: 22.2546, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -220.0, speed_m_s: 0.0068964, curvature_1_m: 20.8789, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -210.0, speed_m_s: 0.00860331, curvature_1_m: 24.79, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.0092648, curvature_1_m: 34.1431, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -190.0, speed_m_s: 0.0122809, curvature_1_m: 42.6312, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -180.0, speed_m_s: 0.0172557, curvature_1_m: 46.6099, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -170.0, speed_m_s: 0.0211403, curvature_1_m: 49.8586, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -160.0, speed_m_s: 0.0246542, curvature_1_m: 52.717, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0276659, curvature_1_m: 60.6252, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -140.0, speed_m_s: 0.0308484, curvature_1_m: 65.1806, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -130.0, speed_m_s: 0.0330217, curvature_1_m: 66.8515, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -120.0, speed_m_s: 0.0337846, curvature_1_m: 66.9506, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -110.0, speed_m_s: 0.0257277, curvature_1_m: 41.1382, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0229615, curvature_1_m: 38.5223, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -90.0, speed_m_s: 0.0198273, curvature_1_m: 32.3018, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -80.0, speed_m_s: 0.0204202, curvature_1_m: 32.348, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -70.0, speed_m_s: 0.0201705, curvature_1_m: 32.5573, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -60.0, speed_m_s: 0.0192407, curvature_1_m: 32.1178, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0179982, curvature_1_m: 32.2738, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -40.0, speed_m_s: 0.0164772, curvature_1_m: 31.9197, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -30.0, speed_m_s: 0.0147605, curvature_1_m: 29.4006, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -20.0, speed_m_s: 0.0165479, curvature_1_m: 3.52016, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -10.0, speed_m_s: 0.029431, curvature_1_m: 7.36098, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0281908, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 10.0, speed_m_s: 0.029431, curvature_1_m: -7.36098, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 20.0, speed_m_s: 0.0165479, curvature_1_m: -3.52016, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 30.0, speed_m_s: 0.0147605, curvature_1_m: -29.4006, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 40.0, speed_m_s: 0.0164772, curvature_1_m: -31.9197, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0179982, curvature_1_m: -32.2738, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 60.0, speed_m_s: 0.0192407, curvature_1_m: -32.1178, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 70.0, speed_m_s: 0.0201705, curvature_1_m: -32.5573, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 80.0, speed_m_s: 0.0204202, curvature_1_m: -32.348, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 90.0, speed_m_s: 0.0198273, curvature_1_m: -32.3018, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0229615, curvature_1_m: -38.5223, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 110.0, speed_m_s: 0.0257277, curvature_1_m: -41.1382, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 120.0, speed_m_s: 0.0337846, curvature_1_m: -66.9506, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 130.0, speed_m_s: 0.0330217, curvature_1_m: -66.8515, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 140.0, speed_m_s: 0.0308484, curvature_1_m: -65.1806, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0276659, curvature_1_m: -60.6252, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 160.0, speed_m_s: 0.0246542, curvature_1_m: -52.717, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 170.0, speed_m_s: 0.0211403, curvature_1_m: -49.8586, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 180.0, speed_m_s: 0.0172557, curvature_1_m: -46.6099, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 190.0, speed_m_s: 0.0122809, curvature_1_m: -42.6312, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.0092648, curvature_1_m: -34.1431, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 210.0, speed_m_s: 0.00860331, curvature_1_m: -24.79, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 220.0, speed_m_s: 0.0068964, curvature_1_m: -20.8789, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 230.0, speed_m_s: 0.00526539, curvature_1_m: -22.2546, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 240.0, speed_m_s: 0.00385265, curvature_1_m: -29.7849, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00274163, curvature_1_m: -44.1873, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00574082, curvature_1_m: 29.5835, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -240.0, speed_m_s: 0.00736802, curvature_1_m: 29.0438, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -230.0, speed_m_s: 0.00913, curvature_1_m: 31.9183, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -220.0, speed_m_s: 0.0101449, curvature_1_m: 40.083, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -210.0, speed_m_s: 0.0110382, curvature_1_m: 50.3601, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0158679, curvature_1_m: 54.6168, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -190.0, speed_m_s: 0.0199711, curvature_1_m: 57.8051, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -180.0, speed_m_s: 0.0239421, curvature_1_m: 58.7104, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -170.0, speed_m_s: 0.0277855, curvature_1_m: 59.4712, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -160.0, speed_m_s: 0.0313043, curvature_1_m: 64.4683, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0348616, curvature_1_m: 69.1764, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -140.0, speed_m_s: 0.0379317, curvature_1_m: 70.9131, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -130.0, speed_m_s: 0.039492, curvature_1_m: 71.0787, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -120.0, speed_m_s: 0.0398082, curvature_1_m: 70.0159, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -110.0, speed_m_s: 0.0306424, curvature_1_m: 40.9399, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.027069, curvature_1_m: 36.7448, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -90.0, speed_m_s: 0.0225318, curvature_1_m: 30.3222, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -80.0, speed_m_s: 0.0232925, curvature_1_m: 29.8251, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -70.0, speed_m_s: 0.0232217, curvature_1_m: 29.4254, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -60.0, speed_m_s: 0.0225188, curvature_1_m: 28.2191, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0214892, curvature_1_m: 27.5437, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -40.0, speed_m_s: 0.0201453, curvature_1_m: 26.643, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -30.0, speed_m_s: 0.0188997, curvature_1_m: 24.0428, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -20.0, speed_m_s: 0.0180071, curvature_1_m: 18.7614, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -10.0, speed_m_s: 0.0175626, curvature_1_m: 10.5655, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0175032, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 10.0, speed_m_s: 0.0175626, curvature_1_m: -10.5655, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 20.0, speed_m_s: 0.0180071, curvature_1_m: -18.7614, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 30.0, speed_m_s: 0.0188997, curvature_1_m: -24.0428, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 40.0, speed_m_s: 0.0201453, curvature_1_m: -26.643, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0214892, curvature_1_m: -27.5437, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 60.0, speed_m_s: 0.0225188, curvature_1_m: -28.2191, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 70.0, speed_m_s: 0.0232217, curvature_1_m: -29.4254, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 80.0, speed_m_s: 0.0232925, curvature_1_m: -29.8251, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 90.0, speed_m_s: 0.0225318, curvature_1_m: -30.3222, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.027069, curvature_1_m: -36.7448, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 110.0, speed_m_s: 0.0306424, curvature_1_m: -40.9399, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 120.0, speed_m_s: 0.0398082, curvature_1_m: -70.0159, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 130.0, speed_m_s: 0.039492, curvature_1_m: -71.0787, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 140.0, speed_m_s: 0.0379317, curvature_1_m: -70.9131, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0348616, curvature_1_m: -69.1764, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 160.0, speed_m_s: 0.0313043, curvature_1_m: -64.4683, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 170.0, speed_m_s: 0.0277855, curvature_1_m: -59.4712, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 180.0, speed_m_s: 0.0239421, curvature_1_m: -58.7104, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 190.0, speed_m_s: 0.0199711, curvature_1_m: -57.8051, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0158679, curvature_1_m: -54.6168, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 210.0, speed_m_s: 0.0110382, curvature_1_m: -50.3601, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 220.0, speed_m_s: 0.0101449, curvature_1_m: -40.083, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 230.0, speed_m_s: 0.00913, curvature_1_m: -31.9183, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 240.0, speed_m_s: 0.00736802, curvature_1_m: -29.0438, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00574082, curvature_1_m: -29.5835, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.00927098, curvature_1_m: 40.7526, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -240.0, speed_m_s: 0.0109685, curvature_1_m: 44.439, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -230.0, speed_m_s: 0.0115331, curvature_1_m: 55.7512, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -220.0, speed_m_s: 0.0131849, curvature_1_m: 64.9915, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -210.0, speed_m_s: 0.0179625, curvature_1_m: 67.084, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0221949, curvature_1_m: 66.9936, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -190.0, speed_m_s: 0.0263398, curvature_1_m: 65.915, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -180.0, speed_m_s: 0.0303258, curvature_1_m: 65.5871, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -170.0, speed_m_s: 0.0342921, curvature_1_m: 66.5148, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -160.0, speed_m_s: 0.0382605, curvature_1_m: 70.861, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0421084, curvature_1_m: 73.5584, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -140.0, speed_m_s: 0.0447439, curvature_1_m: 74.1031, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -130.0, speed_m_s: 0.0458767, curvature_1_m: 73.3985, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -120.0, speed_m_s: 0.0411834, curvature_1_m: 46.1939, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -110.0, speed_m_s: 0.031406, curvature_1_m: 33.0925, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0316819, curvature_1_m: 34.6124, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -90.0, speed_m_s: 0.0254603, curvature_1_m: 27.6122, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -80.0, speed_m_s: 0.0265184, curvature_1_m: 26.7763, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -70.0, speed_m_s: 0.0267495, curvature_1_m: 25.962, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -60.0, speed_m_s: 0.0271584, curvature_1_m: 24.5609, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0258212, curvature_1_m: 22.9617, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -40.0, speed_m_s: 0.0249424, curvature_1_m: 21.2864, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -30.0, speed_m_s: 0.0240477, curvature_1_m: 18.5729, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -20.0, speed_m_s: 0.023438, curvature_1_m: 14.0057, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -10.0, speed_m_s: 0.0232446, curvature_1_m: 7.2647, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0231095, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 10.0, speed_m_s: 0.0232446, curvature_1_m: -7.2647, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 20.0, speed_m_s: 0.023438, curvature_1_m: -14.0057, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 30.0, speed_m_s: 0.0240477, curvature_1_m: -18.5729, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 40.0, speed_m_s: 0.0249424, curvature_1_m: -21.2864, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0258212, curvature_1_m: -22.9617, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 60.0, speed_m_s: 0.0271584, curvature_1_m: -24.5609, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 70.0, speed_m_s: 0.0267495, curvature_1_m: -25.962, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 80.0, speed_m_s: 0.0265184, curvature_1_m: -26.7763, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 90.0, speed_m_s: 0.0254603, curvature_1_m: -27.6122, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0316819, curvature_1_m: -34.6124, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 110.0, speed_m_s: 0.031406, curvature_1_m: -33.0925, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 120.0, speed_m_s: 0.0411834, curvature_1_m: -46.1939, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 130.0, speed_m_s: 0.0458767, curvature_1_m: -73.3985, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 140.0, speed_m_s: 0.0447439, curvature_1_m: -74.1031, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0421084, curvature_1_m: -73.5584, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 160.0, speed_m_s: 0.0382605, curvature_1_m: -70.861, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 170.0, speed_m_s: 0.0342921, curvature_1_m: -66.5148, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 180.0, speed_m_s: 0.0303258, curvature_1_m: -65.5871, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 190.0, speed_m_s: 0.0263398, curvature_1_m: -65.915, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0221949, curvature_1_m: -66.9936, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 210.0, speed_m_s: 0.0179625, curvature_1_m: -67.084, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 220.0, speed_m_s: 0.0131849, curvature_1_m: -64.9915, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 230.0, speed_m_s: 0.0115331, curvature_1_m: -55.7512, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 240.0, speed_m_s: 0.0109685, curvature_1_m: -44.439, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.00927098, curvature_1_m: -40.7526, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.0126752, curvature_1_m: 57.1472, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -240.0, speed_m_s: 0.0130748, curvature_1_m: 70.5726, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -230.0, speed_m_s: 0.0145354, curvature_1_m: 79.9418, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -220.0, speed_m_s: 0.0195532, curvature_1_m: 77.2059, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -210.0, speed_m_s: 0.024036, curvature_1_m: 74.5702, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0282601, curvature_1_m: 72.3553, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -190.0, speed_m_s: 0.0323233, curvature_1_m: 71.4258, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -180.0, speed_m_s: 0.0365539, curvature_1_m: 70.586, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -170.0, speed_m_s: 0.0408826, curvature_1_m: 70.6053, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -160.0, speed_m_s: 0.0452767, curvature_1_m: 74.4626, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0491035, curvature_1_m: 76.0418, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -140.0, speed_m_s: 0.0513768, curvature_1_m: 75.9005, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -130.0, speed_m_s: 0.0522132, curvature_1_m: 74.6469, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -120.0, speed_m_s: 0.0465633, curvature_1_m: 40.3056, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -110.0, speed_m_s: 0.0373504, curvature_1_m: 31.2936, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0382898, curvature_1_m: 32.4035, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -90.0, speed_m_s: 0.0288066, curvature_1_m: 24.9919, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -80.0, speed_m_s: 0.0302604, curvature_1_m: 23.9314, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -70.0, speed_m_s: 0.0308795, curvature_1_m: 22.8323, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -60.0, speed_m_s: 0.0309569, curvature_1_m: 21.4594, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0359732, curvature_1_m: 18.8948, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -40.0, speed_m_s: 0.0319843, curvature_1_m: 17.0779, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -30.0, speed_m_s: 0.0316136, curvature_1_m: 14.0594, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -20.0, speed_m_s: 0.031619, curvature_1_m: 9.79803, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -10.0, speed_m_s: 0.0317081, curvature_1_m: 4.83209, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0316846, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 10.0, speed_m_s: 0.0317081, curvature_1_m: -4.83209, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 20.0, speed_m_s: 0.031619, curvature_1_m: -9.79803, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 30.0, speed_m_s: 0.0316136, curvature_1_m: -14.0594, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 40.0, speed_m_s: 0.0319843, curvature_1_m: -17.0779, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0359732, curvature_1_m: -18.8948, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 60.0, speed_m_s: 0.0309569, curvature_1_m: -21.4594, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 70.0, speed_m_s: 0.0308795, curvature_1_m: -22.8323, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 80.0, speed_m_s: 0.0302604, curvature_1_m: -23.9314, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 90.0, speed_m_s: 0.0288066, curvature_1_m: -24.9919, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0382898, curvature_1_m: -32.4035, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 110.0, speed_m_s: 0.0373504, curvature_1_m: -31.2936, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 120.0, speed_m_s: 0.0465633, curvature_1_m: -40.3056, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 130.0, speed_m_s: 0.0522132, curvature_1_m: -74.6469, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 140.0, speed_m_s: 0.0513768, curvature_1_m: -75.9005, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0491035, curvature_1_m: -76.0418, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 160.0, speed_m_s: 0.0452767, curvature_1_m: -74.4626, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 170.0, speed_m_s: 0.0408826, curvature_1_m: -70.6053, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 180.0, speed_m_s: 0.0365539, curvature_1_m: -70.586, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 190.0, speed_m_s: 0.0323233, curvature_1_m: -71.4258, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0282601, curvature_1_m: -72.3553, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 210.0, speed_m_s: 0.024036, curvature_1_m: -74.5702, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 220.0, speed_m_s: 0.0195532, curvature_1_m: -77.2059, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 230.0, speed_m_s: 0.0145354, curvature_1_m: -79.9418, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 240.0, speed_m_s: 0.0130748, curvature_1_m: -70.5726, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.0126752, curvature_1_m: -57.1472, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0151426, curvature_1_m: 82.8175, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -240.0, speed_m_s: 0.0164125, curvature_1_m: 89.4297, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -230.0, speed_m_s: 0.0206945, curvature_1_m: 85.9359, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -220.0, speed_m_s: 0.0254888, curvature_1_m: 81.2774, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -210.0, speed_m_s: 0.0297673, curvature_1_m: 78.2992, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0338771, curvature_1_m: 76.8472, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -190.0, speed_m_s: 0.0382135, curvature_1_m: 75.288, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -180.0, speed_m_s: 0.0425893, curvature_1_m: 73.608, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -170.0, speed_m_s: 0.0472203, curvature_1_m: 73.5189, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -160.0, speed_m_s: 0.0520601, curvature_1_m: 76.6107, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0558203, curvature_1_m: 77.4852, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -140.0, speed_m_s: 0.057855, curvature_1_m: 76.8644, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -130.0, speed_m_s: 0.0585197, curvature_1_m: 75.2008, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -120.0, speed_m_s: 0.05709, curvature_1_m: 42.0345, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -110.0, speed_m_s: 0.0451427, curvature_1_m: 30.3463, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.046346, curvature_1_m: 30.6306, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -90.0, speed_m_s: 0.0364084, curvature_1_m: 21.8641, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -80.0, speed_m_s: 0.0374841, curvature_1_m: 20.6421, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -70.0, speed_m_s: 0.038902, curvature_1_m: 19.3908, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -60.0, speed_m_s: 0.0396524, curvature_1_m: 17.8097, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0399548, curvature_1_m: 15.9857, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -40.0, speed_m_s: 0.0445416, curvature_1_m: 13.8248, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -30.0, speed_m_s: 0.0428434, curvature_1_m: 10.3441, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -20.0, speed_m_s: 0.0435129, curvature_1_m: 6.69786, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -10.0, speed_m_s: 0.0434542, curvature_1_m: 3.35232, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0434273, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 10.0, speed_m_s: 0.0434542, curvature_1_m: -3.35232, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 20.0, speed_m_s: 0.0435129, curvature_1_m: -6.69786, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 30.0, speed_m_s: 0.0428434, curvature_1_m: -10.3441, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 40.0, speed_m_s: 0.0445416, curvature_1_m: -13.8248, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0399548, curvature_1_m: -15.9857, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 60.0, speed_m_s: 0.0396524, curvature_1_m: -17.8097, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 70.0, speed_m_s: 0.038902, curvature_1_m: -19.3908, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 80.0, speed_m_s: 0.0374841, curvature_1_m: -20.6421, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 90.0, speed_m_s: 0.0364084, curvature_1_m: -21.8641, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.046346, curvature_1_m: -30.6306, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 110.0, speed_m_s: 0.0451427, curvature_1_m: -30.3463, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 120.0, speed_m_s: 0.05709, curvature_1_m: -42.0345, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 130.0, speed_m_s: 0.0585197, curvature_1_m: -75.2008, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 140.0, speed_m_s: 0.057855, curvature_1_m: -76.8644, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0558203, curvature_1_m: -77.4852, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 160.0, speed_m_s: 0.0520601, curvature_1_m: -76.6107, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 170.0, speed_m_s: 0.0472203, curvature_1_m: -73.5189, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 180.0, speed_m_s: 0.0425893, curvature_1_m: -73.608, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 190.0, speed_m_s: 0.0382135, curvature_1_m: -75.288, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0338771, curvature_1_m: -76.8472, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 210.0, speed_m_s: 0.0297673, curvature_1_m: -78.2992, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 220.0, speed_m_s: 0.0254888, curvature_1_m: -81.2774, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 230.0, speed_m_s: 0.0206945, curvature_1_m: -85.9359, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 240.0, speed_m_s: 0.0164125, curvature_1_m: -89.4297, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0151426, curvature_1_m: -82.8175, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0187437, curvature_1_m: 94.7547, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -240.0, speed_m_s: 0.02104, curvature_1_m: 94.9187, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -230.0, speed_m_s: 0.0265497, curvature_1_m: 87.4967, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -220.0, speed_m_s: 0.0309133, curvature_1_m: 83.877, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -210.0, speed_m_s: 0.035079, curvature_1_m: 81.8221, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0394202, curvature_1_m: 79.8847, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -190.0, speed_m_s: 0.0437848, curvature_1_m: 77.8541, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -180.0, speed_m_s: 0.0486589, curvature_1_m: 75.1074, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -170.0, speed_m_s: 0.0534621, curvature_1_m: 75.2254, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -160.0, speed_m_s: 0.0585639, curvature_1_m: 77.8299, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0622894, curvature_1_m: 78.2119, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -140.0, speed_m_s: 0.0642033, curvature_1_m: 77.2362, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -130.0, speed_m_s: 0.064798, curvature_1_m: 75.2733, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -120.0, speed_m_s: 0.0731774, curvature_1_m: 43.4159, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -110.0, speed_m_s: 0.0541196, curvature_1_m: 29.4668, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0557468, curvature_1_m: 29.4181, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -90.0, speed_m_s: 0.0571801, curvature_1_m: 28.5974, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -80.0, speed_m_s: 0.0459154, curvature_1_m: 18.4999, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -70.0, speed_m_s: 0.0478864, curvature_1_m: 16.8876, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -60.0, speed_m_s: 0.049228, curvature_1_m: 15.0472, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.050191, curvature_1_m: 13.1239, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -40.0, speed_m_s: 0.0509711, curvature_1_m: 10.8507, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -30.0, speed_m_s: 0.0518794, curvature_1_m: 7.95054, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -20.0, speed_m_s: 0.0543991, curvature_1_m: 5.54678, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -10.0, speed_m_s: 0.0535014, curvature_1_m: 2.67584, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0534402, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 10.0, speed_m_s: 0.0535014, curvature_1_m: -2.67584, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 20.0, speed_m_s: 0.0543991, curvature_1_m: -5.54678, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 30.0, speed_m_s: 0.0518794, curvature_1_m: -7.95054, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 40.0, speed_m_s: 0.0509711, curvature_1_m: -10.8507, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.050191, curvature_1_m: -13.1239, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 60.0, speed_m_s: 0.049228, curvature_1_m: -15.0472, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 70.0, speed_m_s: 0.0478864, curvature_1_m: -16.8876, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 80.0, speed_m_s: 0.0459154, curvature_1_m: -18.4999, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 90.0, speed_m_s: 0.0571801, curvature_1_m: -28.5974, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0557468, curvature_1_m: -29.4181, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 110.0, speed_m_s: 0.0541196, curvature_1_m: -29.4668, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 120.0, speed_m_s: 0.0731774, curvature_1_m: -43.4159, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 130.0, speed_m_s: 0.064798, curvature_1_m: -75.2733, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 140.0, speed_m_s: 0.0642033, curvature_1_m: -77.2362, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0622894, curvature_1_m: -78.2119, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 160.0, speed_m_s: 0.0585639, curvature_1_m: -77.8299, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 170.0, speed_m_s: 0.0534621, curvature_1_m: -75.2254, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 180.0, speed_m_s: 0.0486589, curvature_1_m: -75.1074, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 190.0, speed_m_s: 0.0437848, curvature_1_m: -77.8541, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0394202, curvature_1_m: -79.8847, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 210.0, speed_m_s: 0.035079, curvature_1_m: -81.8221, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 220.0, speed_m_s: 0.0309133, curvature_1_m: -83.877, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 230.0, speed_m_s: 0.0265497, curvature_1_m: -87.4967, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 240.0, speed_m_s: 0.02104, curvature_1_m: -94.9187, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0187437, curvature_1_m: -94.7547, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0223382, curvature_1_m: 100.0, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -240.0, speed_m_s: 0.0271191, curvature_1_m: 93.6034, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -230.0, speed_m_s: 0.0317227, curvature_1_m: 89.1818, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -220.0, speed_m_s: 0.0360041, curvature_1_m: 86.2989, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -210.0, speed_m_s: 0.0401901, curvature_1_m: 84.5017, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0446366, curvature_1_m: 81.955, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -190.0, speed_m_s: 0.0494707, curvature_1_m: 78.9192, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -180.0, speed_m_s: 0.0542264, curvature_1_m: 76.3027, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -170.0, speed_m_s: 0.0595577, curvature_1_m: 75.9922, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -160.0, speed_m_s: 0.0647952, curvature_1_m: 78.3409, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0685046, curvature_1_m: 78.4945, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -140.0, speed_m_s: 0.0704212, curvature_1_m: 77.2394, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -130.0, speed_m_s: 0.0710322, curvature_1_m: 75.0396, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -120.0, speed_m_s: 0.0790608, curvature_1_m: 38.221, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -110.0, speed_m_s: 0.0795911, curvature_1_m: 38.0419, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0778268, curvature_1_m: 25.2612, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -90.0, speed_m_s: 0.0682668, curvature_1_m: 27.6744, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -80.0, speed_m_s: 0.0529225, curvature_1_m: 16.4634, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -70.0, speed_m_s: 0.0556572, curvature_1_m: 14.7534, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -60.0, speed_m_s: 0.0577643, curvature_1_m: 12.9239, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0595056, curvature_1_m: 10.9491, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -40.0, speed_m_s: 0.0610697, curvature_1_m: 8.57575, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -30.0, speed_m_s: 0.0618691, curvature_1_m: 6.30471, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -20.0, speed_m_s: 0.0618671, curvature_1_m: 4.31304, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -10.0, speed_m_s: 0.061807, curvature_1_m: 2.18209, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0617661, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 10.0, speed_m_s: 0.061807, curvature_1_m: -2.18209, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 20.0, speed_m_s: 0.0618671, curvature_1_m: -4.31304, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 30.0, speed_m_s: 0.0618691, curvature_1_m: -6.30471, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 40.0, speed_m_s: 0.0610697, curvature_1_m: -8.57575, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0595056, curvature_1_m: -10.9491, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 60.0, speed_m_s: 0.0577643, curvature_1_m: -12.9239, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 70.0, speed_m_s: 0.0556572, curvature_1_m: -14.7534, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 80.0, speed_m_s: 0.0529225, curvature_1_m: -16.4634, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 90.0, speed_m_s: 0.0682668, curvature_1_m: -27.6744, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0778268, curvature_1_m: -25.2612, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 110.0, speed_m_s: 0.0795911, curvature_1_m: -38.0419, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 120.0, speed_m_s: 0.0790608, curvature_1_m: -38.221, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 130.0, speed_m_s: 0.0710322, curvature_1_m: -75.0396, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 140.0, speed_m_s: 0.0704212, curvature_1_m: -77.2394, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0685046, curvature_1_m: -78.4945, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 160.0, speed_m_s: 0.0647952, curvature_1_m: -78.3409, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 170.0, speed_m_s: 0.0595577, curvature_1_m: -75.9922, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 180.0, speed_m_s: 0.0542264, curvature_1_m: -76.3027, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 190.0, speed_m_s: 0.0494707, curvature_1_m: -78.9192, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0446366, curvature_1_m: -81.955, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 210.0, speed_m_s: 0.0401901, curvature_1_m: -84.5017, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 220.0, speed_m_s: 0.0360041, curvature_1_m: -86.2989, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 230.0, speed_m_s: 0.0317227, curvature_1_m: -89.1818, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 240.0, speed_m_s: 0.0271191, curvature_1_m: -93.6034, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0223382, curvature_1_m: -100.0, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0262142, curvature_1_m: 102.943, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -240.0, speed_m_s: 0.0321226, curvature_1_m: 94.5788, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -230.0, speed_m_s: 0.0365963, curvature_1_m: 90.599, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -220.0, speed_m_s: 0.040629, curvature_1_m: 89.0328, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -210.0, speed_m_s: 0.0453197, curvature_1_m: 85.6234, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0497069, curvature_1_m: 83.1073, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -190.0, speed_m_s: 0.0548064, curvature_1_m: 79.6267, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -180.0, speed_m_s: 0.0597089, curvature_1_m: 76.7578, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -170.0, speed_m_s: 0.0653447, curvature_1_m: 76.1525, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -160.0, speed_m_s: 0.0707282, curvature_1_m: 78.4108, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0745204, curvature_1_m: 78.3801, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -140.0, speed_m_s: 0.0765285, curvature_1_m: 76.8202, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -130.0, speed_m_s: 0.0772313, curvature_1_m: 74.4784, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -120.0, speed_m_s: 0.0834942, curvature_1_m: 43.0018, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -110.0, speed_m_s: 0.0847767, curvature_1_m: 34.8793, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0837277, curvature_1_m: 29.148, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -90.0, speed_m_s: 0.0806955, curvature_1_m: 27.1206, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -80.0, speed_m_s: 0.0824602, curvature_1_m: 25.1694, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -70.0, speed_m_s: 0.0620183, curvature_1_m: 12.5299, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -60.0, speed_m_s: 0.0649326, curvature_1_m: 10.7987, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.067559, curvature_1_m: 8.76611, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -40.0, speed_m_s: 0.0693798, curvature_1_m: 6.7162, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -30.0, speed_m_s: 0.0698949, curvature_1_m: 5.15065, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -20.0, speed_m_s: 0.0701033, curvature_1_m: 3.49771, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -10.0, speed_m_s: 0.0701481, curvature_1_m: 1.76547, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0701155, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 10.0, speed_m_s: 0.0701481, curvature_1_m: -1.76547, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 20.0, speed_m_s: 0.0701033, curvature_1_m: -3.49771, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 30.0, speed_m_s: 0.0698949, curvature_1_m: -5.15065, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 40.0, speed_m_s: 0.0693798, curvature_1_m: -6.7162, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.067559, curvature_1_m: -8.76611, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 60.0, speed_m_s: 0.0649326, curvature_1_m: -10.7987, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 70.0, speed_m_s: 0.0620183, curvature_1_m: -12.5299, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 80.0, speed_m_s: 0.0824602, curvature_1_m: -25.1694, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 90.0, speed_m_s: 0.0806955, curvature_1_m: -27.1206, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0837277, curvature_1_m: -29.148, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 110.0, speed_m_s: 0.0847767, curvature_1_m: -34.8793, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 120.0, speed_m_s: 0.0834942, curvature_1_m: -43.0018, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 130.0, speed_m_s: 0.0772313, curvature_1_m: -74.4784, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 140.0, speed_m_s: 0.0765285, curvature_1_m: -76.8202, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0745204, curvature_1_m: -78.3801, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 160.0, speed_m_s: 0.0707282, curvature_1_m: -78.4108, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 170.0, speed_m_s: 0.0653447, curvature_1_m: -76.1525, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 180.0, speed_m_s: 0.0597089, curvature_1_m: -76.7578, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 190.0, speed_m_s: 0.0548064, curvature_1_m: -79.6267, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0497069, curvature_1_m: -83.1073, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 210.0, speed_m_s: 0.0453197, curvature_1_m: -85.6234, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 220.0, speed_m_s: 0.040629, curvature_1_m: -89.0328, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 230.0, speed_m_s: 0.0365963, curvature_1_m: -90.599, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 240.0, speed_m_s: 0.0321226, curvature_1_m: -94.5788, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0262142, curvature_1_m: -102.943, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0317379, curvature_1_m: 100.762, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -240.0, speed_m_s: 0.0367347, curvature_1_m: 95.5955, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -230.0, speed_m_s: 0.0407831, curvature_1_m: 93.4411, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -220.0, speed_m_s: 0.0456256, curvature_1_m: 89.2765, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -210.0, speed_m_s: 0.0498401, curvature_1_m: 86.9412, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0548339, curvature_1_m: 83.3021, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -190.0, speed_m_s: 0.0597148, curvature_1_m: 80.1498, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -180.0, speed_m_s: 0.0650385, curvature_1_m: 76.7247, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -170.0, speed_m_s: 0.0707359, curvature_1_m: 75.8709, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -160.0, speed_m_s: 0.0763525, curvature_1_m: 78.0324, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0803769, curvature_1_m: 77.7468, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -140.0, speed_m_s: 0.0824286, curvature_1_m: 76.3527, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -130.0, speed_m_s: 0.0833778, curvature_1_m: 73.6602, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -120.0, speed_m_s: 0.0835199, curvature_1_m: 70.1557, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -110.0, speed_m_s: 0.0890504, curvature_1_m: 40.2193, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0898978, curvature_1_m: 31.7995, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -90.0, speed_m_s: 0.0885785, curvature_1_m: 25.4843, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -80.0, speed_m_s: 0.0869466, curvature_1_m: 17.9109, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -70.0, speed_m_s: 0.0877052, curvature_1_m: 16.2425, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -60.0, speed_m_s: 0.0709805, curvature_1_m: 8.30066, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0740812, curvature_1_m: 6.52467, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -40.0, speed_m_s: 0.0755314, curvature_1_m: 5.2962, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -30.0, speed_m_s: 0.0762993, curvature_1_m: 4.08873, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -20.0, speed_m_s: 0.0767275, curvature_1_m: 2.78194, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -10.0, speed_m_s: 0.0768606, curvature_1_m: 1.40238, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.07682, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 10.0, speed_m_s: 0.0768606, curvature_1_m: -1.40238, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 20.0, speed_m_s: 0.0767275, curvature_1_m: -2.78194, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 30.0, speed_m_s: 0.0762993, curvature_1_m: -4.08873, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 40.0, speed_m_s: 0.0755314, curvature_1_m: -5.2962, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0740812, curvature_1_m: -6.52467, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 60.0, speed_m_s: 0.0709805, curvature_1_m: -8.30066, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 70.0, speed_m_s: 0.0877052, curvature_1_m: -16.2425, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 80.0, speed_m_s: 0.0869466, curvature_1_m: -17.9109, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 90.0, speed_m_s: 0.0885785, curvature_1_m: -25.4843, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0898978, curvature_1_m: -31.7995, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 110.0, speed_m_s: 0.0890504, curvature_1_m: -40.2193, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 120.0, speed_m_s: 0.0835199, curvature_1_m: -70.1557, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 130.0, speed_m_s: 0.0833778, curvature_1_m: -73.6602, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 140.0, speed_m_s: 0.0824286, curvature_1_m: -76.3527, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0803769, curvature_1_m: -77.7468, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 160.0, speed_m_s: 0.0763525, curvature_1_m: -78.0324, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 170.0, speed_m_s: 0.0707359, curvature_1_m: -75.8709, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 180.0, speed_m_s: 0.0650385, curvature_1_m: -76.7247, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 190.0, speed_m_s: 0.0597148, curvature_1_m: -80.1498, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0548339, curvature_1_m: -83.3021, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 210.0, speed_m_s: 0.0498401, curvature_1_m: -86.9412, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 220.0, speed_m_s: 0.0456256, curvature_1_m: -89.2765, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 230.0, speed_m_s: 0.0407831, curvature_1_m: -93.4411, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 240.0, speed_m_s: 0.0367347, curvature_1_m: -95.5955, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0317379, curvature_1_m: -100.762, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0364627, curvature_1_m: 100.087, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -240.0, speed_m_s: 0.0409541, curvature_1_m: 96.8915, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -230.0, speed_m_s: 0.0449921, curvature_1_m: 94.7148, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -220.0, speed_m_s: 0.0500812, curvature_1_m: 90.1024, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -210.0, speed_m_s: 0.0542987, curvature_1_m: 87.5461, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0596657, curvature_1_m: 83.2778, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -190.0, speed_m_s: 0.0644386, curvature_1_m: 80.2369, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -180.0, speed_m_s: 0.0700692, curvature_1_m: 76.4495, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -170.0, speed_m_s: 0.0757025, curvature_1_m: 75.1992, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -160.0, speed_m_s: 0.0816168, curvature_1_m: 77.5631, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.085943, curvature_1_m: 77.0844, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -140.0, speed_m_s: 0.0882081, curvature_1_m: 75.5622, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -130.0, speed_m_s: 0.0893746, curvature_1_m: 72.7761, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -120.0, speed_m_s: 0.0898281, curvature_1_m: 69.059, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -110.0, speed_m_s: 0.0934608, curvature_1_m: 38.645, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0947209, curvature_1_m: 29.7327, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -90.0, speed_m_s: 0.0958771, curvature_1_m: 27.494, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -80.0, speed_m_s: 0.0965376, curvature_1_m: 25.1748, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -70.0, speed_m_s: 0.0937208, curvature_1_m: 13.4499, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -60.0, speed_m_s: 0.0954835, curvature_1_m: 11.726, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.0973953, curvature_1_m: 9.67153, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -40.0, speed_m_s: 0.0804788, curvature_1_m: 4.04296, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -30.0, speed_m_s: 0.081482, curvature_1_m: 3.14823, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -20.0, speed_m_s: 0.0820297, curvature_1_m: 2.15408, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -10.0, speed_m_s: 0.0821594, curvature_1_m: 1.08914, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.0820538, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 10.0, speed_m_s: 0.0821594, curvature_1_m: -1.08914, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 20.0, speed_m_s: 0.0820297, curvature_1_m: -2.15408, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 30.0, speed_m_s: 0.081482, curvature_1_m: -3.14823, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 40.0, speed_m_s: 0.0804788, curvature_1_m: -4.04296, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.0973953, curvature_1_m: -9.67153, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 60.0, speed_m_s: 0.0954835, curvature_1_m: -11.726, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 70.0, speed_m_s: 0.0937208, curvature_1_m: -13.4499, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 80.0, speed_m_s: 0.0965376, curvature_1_m: -25.1748, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 90.0, speed_m_s: 0.0958771, curvature_1_m: -27.494, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0947209, curvature_1_m: -29.7327, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 110.0, speed_m_s: 0.0934608, curvature_1_m: -38.645, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 120.0, speed_m_s: 0.0898281, curvature_1_m: -69.059, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 130.0, speed_m_s: 0.0893746, curvature_1_m: -72.7761, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 140.0, speed_m_s: 0.0882081, curvature_1_m: -75.5622, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.085943, curvature_1_m: -77.0844, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 160.0, speed_m_s: 0.0816168, curvature_1_m: -77.5631, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 170.0, speed_m_s: 0.0757025, curvature_1_m: -75.1992, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 180.0, speed_m_s: 0.0700692, curvature_1_m: -76.4495, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 190.0, speed_m_s: 0.0644386, curvature_1_m: -80.2369, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0596657, curvature_1_m: -83.2778, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 210.0, speed_m_s: 0.0542987, curvature_1_m: -87.5461, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 220.0, speed_m_s: 0.0500812, curvature_1_m: -90.1024, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 230.0, speed_m_s: 0.0449921, curvature_1_m: -94.7148, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 240.0, speed_m_s: 0.0409541, curvature_1_m: -96.8915, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0364627, curvature_1_m: -100.087, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0406627, curvature_1_m: 100.493, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -240.0, speed_m_s: 0.0447603, curvature_1_m: 98.1559, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -230.0, speed_m_s: 0.0498084, curvature_1_m: 93.4588, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -220.0, speed_m_s: 0.0539937, curvature_1_m: 90.8344, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -210.0, speed_m_s: 0.0587302, curvature_1_m: 87.3155, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0641419, curvature_1_m: 83.1113, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -190.0, speed_m_s: 0.0689688, curvature_1_m: 79.983, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -180.0, speed_m_s: 0.0747656, curvature_1_m: 76.0051, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -170.0, speed_m_s: 0.0803613, curvature_1_m: 74.0235, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -160.0, speed_m_s: 0.0865744, curvature_1_m: 76.4398, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.091208, curvature_1_m: 76.1673, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -140.0, speed_m_s: 0.0939477, curvature_1_m: 74.4121, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -130.0, speed_m_s: 0.0954438, curvature_1_m: 71.3756, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -120.0, speed_m_s: 0.0962591, curvature_1_m: 67.4955, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -110.0, speed_m_s: 0.0965123, curvature_1_m: 63.1532, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0999008, curvature_1_m: 33.9793, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -90.0, speed_m_s: 0.101158, curvature_1_m: 24.976, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -80.0, speed_m_s: 0.102913, curvature_1_m: 22.4818, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -70.0, speed_m_s: 0.104383, curvature_1_m: 19.9925, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -60.0, speed_m_s: 0.105948, curvature_1_m: 17.2525, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.103469, curvature_1_m: 7.95299, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -40.0, speed_m_s: 0.104374, curvature_1_m: 6.56132, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -30.0, speed_m_s: 0.105034, curvature_1_m: 4.91459, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -20.0, speed_m_s: 0.105672, curvature_1_m: 3.18752, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -10.0, speed_m_s: 0.105902, curvature_1_m: 1.57375, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.105805, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 10.0, speed_m_s: 0.105902, curvature_1_m: -1.57375, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 20.0, speed_m_s: 0.105672, curvature_1_m: -3.18752, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 30.0, speed_m_s: 0.105034, curvature_1_m: -4.91459, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 40.0, speed_m_s: 0.104374, curvature_1_m: -6.56132, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.103469, curvature_1_m: -7.95299, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 60.0, speed_m_s: 0.105948, curvature_1_m: -17.2525, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 70.0, speed_m_s: 0.104383, curvature_1_m: -19.9925, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 80.0, speed_m_s: 0.102913, curvature_1_m: -22.4818, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 90.0, speed_m_s: 0.101158, curvature_1_m: -24.976, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0999008, curvature_1_m: -33.9793, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 110.0, speed_m_s: 0.0965123, curvature_1_m: -63.1532, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 120.0, speed_m_s: 0.0962591, curvature_1_m: -67.4955, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 130.0, speed_m_s: 0.0954438, curvature_1_m: -71.3756, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 140.0, speed_m_s: 0.0939477, curvature_1_m: -74.4121, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.091208, curvature_1_m: -76.1673, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 160.0, speed_m_s: 0.0865744, curvature_1_m: -76.4398, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 170.0, speed_m_s: 0.0803613, curvature_1_m: -74.0235, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 180.0, speed_m_s: 0.0747656, curvature_1_m: -76.0051, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 190.0, speed_m_s: 0.0689688, curvature_1_m: -79.983, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0641419, curvature_1_m: -83.1113, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 210.0, speed_m_s: 0.0587302, curvature_1_m: -87.3155, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 220.0, speed_m_s: 0.0539937, curvature_1_m: -90.8344, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 230.0, speed_m_s: 0.0498084, curvature_1_m: -93.4588, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 240.0, speed_m_s: 0.0447603, curvature_1_m: -98.1559, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0406627, curvature_1_m: -100.493, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0444182, curvature_1_m: 101.187, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -240.0, speed_m_s: 0.0484184, curvature_1_m: 99.1137, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -230.0, speed_m_s: 0.0535947, curvature_1_m: 94.0865, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -220.0, speed_m_s: 0.0578378, curvature_1_m: 91.0743, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -210.0, speed_m_s: 0.0628722, curvature_1_m: 87.0682, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0683908, curvature_1_m: 82.8776, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -190.0, speed_m_s: 0.0733214, curvature_1_m: 79.4702, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -180.0, speed_m_s: 0.0791243, curvature_1_m: 75.4221, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -170.0, speed_m_s: 0.0851287, curvature_1_m: 72.1164, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -160.0, speed_m_s: 0.0911892, curvature_1_m: 75.1922, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0961049, curvature_1_m: 74.9, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -140.0, speed_m_s: 0.0994126, curvature_1_m: 72.8444, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -130.0, speed_m_s: 0.101379, curvature_1_m: 69.8941, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -120.0, speed_m_s: 0.102476, curvature_1_m: 66.1868, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -110.0, speed_m_s: 0.103291, curvature_1_m: 61.523, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.104053, curvature_1_m: 56.0644, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -90.0, speed_m_s: 0.107302, curvature_1_m: 28.4404, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -80.0, speed_m_s: 0.109628, curvature_1_m: 25.2126, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -70.0, speed_m_s: 0.111836, curvature_1_m: 17.466, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -60.0, speed_m_s: 0.113796, curvature_1_m: 14.9816, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.115619, curvature_1_m: 12.3114, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -40.0, speed_m_s: 0.117037, curvature_1_m: 9.62334, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -30.0, speed_m_s: 0.117916, curvature_1_m: 7.14094, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -20.0, speed_m_s: 0.118644, curvature_1_m: 4.68327, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -10.0, speed_m_s: 0.119407, curvature_1_m: 2.27741, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.120318, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 10.0, speed_m_s: 0.119407, curvature_1_m: -2.27741, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 20.0, speed_m_s: 0.118644, curvature_1_m: -4.68327, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 30.0, speed_m_s: 0.117916, curvature_1_m: -7.14094, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 40.0, speed_m_s: 0.117037, curvature_1_m: -9.62334, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.115619, curvature_1_m: -12.3114, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 60.0, speed_m_s: 0.113796, curvature_1_m: -14.9816, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 70.0, speed_m_s: 0.111836, curvature_1_m: -17.466, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 80.0, speed_m_s: 0.109628, curvature_1_m: -25.2126, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 90.0, speed_m_s: 0.107302, curvature_1_m: -28.4404, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.104053, curvature_1_m: -56.0644, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 110.0, speed_m_s: 0.103291, curvature_1_m: -61.523, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 120.0, speed_m_s: 0.102476, curvature_1_m: -66.1868, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 130.0, speed_m_s: 0.101379, curvature_1_m: -69.8941, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 140.0, speed_m_s: 0.0994126, curvature_1_m: -72.8444, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0961049, curvature_1_m: -74.9, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 160.0, speed_m_s: 0.0911892, curvature_1_m: -75.1922, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 170.0, speed_m_s: 0.0851287, curvature_1_m: -72.1164, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 180.0, speed_m_s: 0.0791243, curvature_1_m: -75.4221, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 190.0, speed_m_s: 0.0733214, curvature_1_m: -79.4702, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0683908, curvature_1_m: -82.8776, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 210.0, speed_m_s: 0.0628722, curvature_1_m: -87.0682, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 220.0, speed_m_s: 0.0578378, curvature_1_m: -91.0743, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 230.0, speed_m_s: 0.0535947, curvature_1_m: -94.0865, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 240.0, speed_m_s: 0.0484184, curvature_1_m: -99.1137, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0444182, curvature_1_m: -101.187, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0477035, curvature_1_m: 102.051, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -240.0, speed_m_s: 0.0521157, curvature_1_m: 98.9132, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -230.0, speed_m_s: 0.057383, curvature_1_m: 93.837, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -220.0, speed_m_s: 0.0615363, curvature_1_m: 90.926, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -210.0, speed_m_s: 0.0667044, curvature_1_m: 86.7218, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.072321, curvature_1_m: 82.4172, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -190.0, speed_m_s: 0.0774187, curvature_1_m: 78.7135, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -180.0, speed_m_s: 0.083179, curvature_1_m: 74.6976, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -170.0, speed_m_s: 0.0895664, curvature_1_m: 70.5487, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -160.0, speed_m_s: 0.0954827, curvature_1_m: 74.0535, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.1006, curvature_1_m: 74.3755, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -140.0, speed_m_s: 0.104374, curvature_1_m: 72.0419, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -130.0, speed_m_s: 0.107082, curvature_1_m: 68.3975, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -120.0, speed_m_s: 0.10872, curvature_1_m: 64.5477, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -110.0, speed_m_s: 0.11024, curvature_1_m: 59.5037, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.111526, curvature_1_m: 54.1306, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -90.0, speed_m_s: 0.112818, curvature_1_m: 48.3671, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -80.0, speed_m_s: 0.116409, curvature_1_m: 26.115, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -70.0, speed_m_s: 0.119089, curvature_1_m: 19.809, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -60.0, speed_m_s: 0.12111, curvature_1_m: 12.8462, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.123157, curvature_1_m: 10.4959, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -40.0, speed_m_s: 0.124167, curvature_1_m: 8.43482, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -30.0, speed_m_s: 0.124967, curvature_1_m: 6.32608, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -20.0, speed_m_s: 0.125705, curvature_1_m: 4.17308, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -10.0, speed_m_s: 0.126569, curvature_1_m: 2.04084, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.127692, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 10.0, speed_m_s: 0.126569, curvature_1_m: -2.04084, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 20.0, speed_m_s: 0.125705, curvature_1_m: -4.17308, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 30.0, speed_m_s: 0.124967, curvature_1_m: -6.32608, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 40.0, speed_m_s: 0.124167, curvature_1_m: -8.43482, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.123157, curvature_1_m: -10.4959, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 60.0, speed_m_s: 0.12111, curvature_1_m: -12.8462, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 70.0, speed_m_s: 0.119089, curvature_1_m: -19.809, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 80.0, speed_m_s: 0.116409, curvature_1_m: -26.115, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 90.0, speed_m_s: 0.112818, curvature_1_m: -48.3671, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.111526, curvature_1_m: -54.1306, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 110.0, speed_m_s: 0.11024, curvature_1_m: -59.5037, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 120.0, speed_m_s: 0.10872, curvature_1_m: -64.5477, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 130.0, speed_m_s: 0.107082, curvature_1_m: -68.3975, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 140.0, speed_m_s: 0.104374, curvature_1_m: -72.0419, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.1006, curvature_1_m: -74.3755, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 160.0, speed_m_s: 0.0954827, curvature_1_m: -74.0535, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 170.0, speed_m_s: 0.0895664, curvature_1_m: -70.5487, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 180.0, speed_m_s: 0.083179, curvature_1_m: -74.6976, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 190.0, speed_m_s: 0.0774187, curvature_1_m: -78.7135, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.072321, curvature_1_m: -82.4172, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 210.0, speed_m_s: 0.0667044, curvature_1_m: -86.7218, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 220.0, speed_m_s: 0.0615363, curvature_1_m: -90.926, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 230.0, speed_m_s: 0.057383, curvature_1_m: -93.837, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 240.0, speed_m_s: 0.0521157, curvature_1_m: -98.9132, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0477035, curvature_1_m: -102.051, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0510071, curvature_1_m: 102.256, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -240.0, speed_m_s: 0.0560437, curvature_1_m: 97.4157, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -230.0, speed_m_s: 0.0608703, curvature_1_m: 93.5281, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -220.0, speed_m_s: 0.0650628, curvature_1_m: 90.4918, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -210.0, speed_m_s: 0.0700411, curvature_1_m: 86.6614, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.075892, curvature_1_m: 81.901, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -190.0, speed_m_s: 0.0815155, curvature_1_m: 77.629, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -180.0, speed_m_s: 0.0870669, curvature_1_m: 73.7344, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -170.0, speed_m_s: 0.0934425, curvature_1_m: 69.4637, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -160.0, speed_m_s: 0.0995945, curvature_1_m: 71.8819, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.10497, curvature_1_m: 72.1394, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -140.0, speed_m_s: 0.109528, curvature_1_m: 69.6883, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -130.0, speed_m_s: 0.11245, curvature_1_m: 67.0213, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -120.0, speed_m_s: 0.115186, curvature_1_m: 62.2932, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -110.0, speed_m_s: 0.11707, curvature_1_m: 57.5556, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.119015, curvature_1_m: 52.1471, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -90.0, speed_m_s: 0.121046, curvature_1_m: 46.3426, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -80.0, speed_m_s: 0.123262, curvature_1_m: 40.3457, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -70.0, speed_m_s: 0.126781, curvature_1_m: 24.738, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -60.0, speed_m_s: 0.130111, curvature_1_m: 16.712, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.132044, curvature_1_m: 11.8113, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -40.0, speed_m_s: 0.133519, curvature_1_m: 9.38629, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -30.0, speed_m_s: 0.134578, curvature_1_m: 6.95607, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -20.0, speed_m_s: 0.132312, curvature_1_m: 3.68365, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -10.0, speed_m_s: 0.133079, curvature_1_m: 1.79529, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.135916, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 10.0, speed_m_s: 0.133079, curvature_1_m: -1.79529, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 20.0, speed_m_s: 0.132312, curvature_1_m: -3.68365, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 30.0, speed_m_s: 0.134578, curvature_1_m: -6.95607, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 40.0, speed_m_s: 0.133519, curvature_1_m: -9.38629, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.132044, curvature_1_m: -11.8113, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 60.0, speed_m_s: 0.130111, curvature_1_m: -16.712, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 70.0, speed_m_s: 0.126781, curvature_1_m: -24.738, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 80.0, speed_m_s: 0.123262, curvature_1_m: -40.3457, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 90.0, speed_m_s: 0.121046, curvature_1_m: -46.3426, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.119015, curvature_1_m: -52.1471, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 110.0, speed_m_s: 0.11707, curvature_1_m: -57.5556, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 120.0, speed_m_s: 0.115186, curvature_1_m: -62.2932, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 130.0, speed_m_s: 0.11245, curvature_1_m: -67.0213, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 140.0, speed_m_s: 0.109528, curvature_1_m: -69.6883, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.10497, curvature_1_m: -72.1394, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 160.0, speed_m_s: 0.0995945, curvature_1_m: -71.8819, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 170.0, speed_m_s: 0.0934425, curvature_1_m: -69.4637, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 180.0, speed_m_s: 0.0870669, curvature_1_m: -73.7344, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 190.0, speed_m_s: 0.0815155, curvature_1_m: -77.629, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.075892, curvature_1_m: -81.901, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 210.0, speed_m_s: 0.0700411, curvature_1_m: -86.6614, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 220.0, speed_m_s: 0.0650628, curvature_1_m: -90.4918, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 230.0, speed_m_s: 0.0608703, curvature_1_m: -93.5281, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 240.0, speed_m_s: 0.0560437, curvature_1_m: -97.4157, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0510071, curvature_1_m: -102.256, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0541782, curvature_1_m: 101.916, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -240.0, speed_m_s: 0.0593224, curvature_1_m: 96.9869, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -230.0, speed_m_s: 0.0641114, curvature_1_m: 93.0904, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -220.0, speed_m_s: 0.0684514, curvature_1_m: 89.7645, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -210.0, speed_m_s: 0.0734486, curvature_1_m: 85.9009, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0794153, curvature_1_m: 80.9051, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -190.0, speed_m_s: 0.0854241, curvature_1_m: 76.4719, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -180.0, speed_m_s: 0.0912181, curvature_1_m: 72.3428, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -170.0, speed_m_s: 0.0971518, curvature_1_m: 68.2531, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -160.0, speed_m_s: 0.103506, curvature_1_m: 69.7194, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.108456, curvature_1_m: 71.4414, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -140.0, speed_m_s: 0.114047, curvature_1_m: 68.3701, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -130.0, speed_m_s: 0.118273, curvature_1_m: 64.4586, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -120.0, speed_m_s: 0.121244, curvature_1_m: 60.3092, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -110.0, speed_m_s: 0.123831, curvature_1_m: 55.5398, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.12655, curvature_1_m: 50.0419, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -90.0, speed_m_s: 0.129354, curvature_1_m: 44.2378, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -80.0, speed_m_s: 0.13235, curvature_1_m: 38.3013, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -70.0, speed_m_s: 0.136336, curvature_1_m: 31.8932, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -60.0, speed_m_s: 0.140721, curvature_1_m: 25.8025, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.144088, curvature_1_m: 20.6124, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -40.0, speed_m_s: 0.142871, curvature_1_m: 9.47597, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -30.0, speed_m_s: 0.144323, curvature_1_m: 7.00747, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -20.0, speed_m_s: 0.143149, curvature_1_m: 4.02956, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -10.0, speed_m_s: 0.145306, curvature_1_m: 1.85862, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.146595, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 10.0, speed_m_s: 0.145306, curvature_1_m: -1.85862, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 20.0, speed_m_s: 0.143149, curvature_1_m: -4.02956, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 30.0, speed_m_s: 0.144323, curvature_1_m: -7.00747, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 40.0, speed_m_s: 0.142871, curvature_1_m: -9.47597, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.144088, curvature_1_m: -20.6124, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 60.0, speed_m_s: 0.140721, curvature_1_m: -25.8025, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 70.0, speed_m_s: 0.136336, curvature_1_m: -31.8932, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 80.0, speed_m_s: 0.13235, curvature_1_m: -38.3013, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 90.0, speed_m_s: 0.129354, curvature_1_m: -44.2378, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.12655, curvature_1_m: -50.0419, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 110.0, speed_m_s: 0.123831, curvature_1_m: -55.5398, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 120.0, speed_m_s: 0.121244, curvature_1_m: -60.3092, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 130.0, speed_m_s: 0.118273, curvature_1_m: -64.4586, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 140.0, speed_m_s: 0.114047, curvature_1_m: -68.3701, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.108456, curvature_1_m: -71.4414, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 160.0, speed_m_s: 0.103506, curvature_1_m: -69.7194, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 170.0, speed_m_s: 0.0971518, curvature_1_m: -68.2531, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 180.0, speed_m_s: 0.0912181, curvature_1_m: -72.3428, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 190.0, speed_m_s: 0.0854241, curvature_1_m: -76.4719, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0794153, curvature_1_m: -80.9051, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 210.0, speed_m_s: 0.0734486, curvature_1_m: -85.9009, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 220.0, speed_m_s: 0.0684514, curvature_1_m: -89.7645, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 230.0, speed_m_s: 0.0641114, curvature_1_m: -93.0904, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 240.0, speed_m_s: 0.0593224, curvature_1_m: -96.9869, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0541771, curvature_1_m: -101.916, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 6.43173, speed_m_s: 0.00152165}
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
    - [188.34858958840658, 153.3842376129361, 122.62404587426968, 101.9831729898579, 91.7040749512276, 66.86150382449392,
      34.5401314268276, 34.5401314268276, 34.5401314268276, 34.5401314268276, 34.5401314268276, 34.5401314268276, 34.5401314268276,
      34.5401314268276, 34.5401314268276, 34.5401314268276, 34.5401314268276, 34.5401314268276, 34.5401314268276, 34.5401314268276,
      34.5401314268276, 34.23610928480319, 11.141189700246443, 11.141189700246443, 11.141189700246443, -1.5063505998114124e-12,
      -11.141189700238812, -11.141189700238812, -11.141189700238812, -34.23610928487642, -34.540131427083836, -34.540131427083836,
      -34.540131427083836, -34.540131427083836, -34.540131427083836, -34.540131427083836, -34.540131427083836, -34.540131427083836,
      -34.540131427083836, -34.540131427083836, -34.540131427083836, -34.540131427083836, -34.540131427083836, -34.540131427083836,
      -34.540131427083836, -66.86150382570112, -91.70407494755815, -101.98317300052287, -122.62404591327879, -153.38423768154382,
      -188.34858968621788]
    - [133.48071430425216, 112.8500043067587, 86.02470052375287, 53.083470055135145, 39.02271198785861, 39.02271198785861,
      39.02271198785861, 39.02271198785861, 39.02271198785861, 39.02271198785861, 39.02271198785861, 39.02271198785861, 39.02271198785861,
      39.02271198785861, 39.02271198785861, 39.02271198785861, 39.02271198785861, 36.09050612127561, 36.09050612127561, 36.09050612127561,
      36.09050612127561, 36.09050612127561, 13.924011324296742, 4.74810950546923, 4.74810950546923, 5.242384304438019e-11,
      -4.748109506131911, -4.748109506131911, -13.924011322898224, -36.09050612576996, -36.09050612576996, -36.09050612576996,
      -36.09050612576996, -36.09050612576996, -39.02271199725305, -39.02271199725305, -39.02271199725305, -39.02271199725305,
      -39.02271199725305, -39.02271199725305, -39.02271199725305, -39.02271199725305, -39.02271199725305, -39.02271199725305,
      -39.02271199725305, -39.02271199725305, -39.02271199725305, -53.083470070963635, -86.02470054051943, -112.85000433022935,
      -133.48071434474235]
    - [74.60582443959025, 70.76732848872061, 55.320443133415566, 39.75064963852914, 39.75064963852914, 39.75064963852914,
      39.75064963852914, 39.75064963852914, 39.75064963852914, 39.75064963852914, 39.75064963852914, 39.75064963852914, 39.75064963852914,
      39.75064963852914, 39.75064963852914, 39.75064963852914, 39.75064963852914, 35.523051260680205, 35.523051260680205,
      35.523051260680205, 35.523051260680205, 35.523051260680205, 22.00613227794523, 3.9851118040687936, 3.9851118040687936,
      1.5403855968543212e-10, -3.985111804626989, -3.985111804626989, -22.006132273090437, -35.52305125310763, -35.52305125310763,
      -35.52305125310763, -35.52305125310763, -35.52305125310763, -39.75064964654002, -39.75064964654002, -39.75064964654002,
      -39.75064964654002, -39.75064964654002, -39.75064964654002, -39.75064964654002, -39.75064964654002, -39.75064964654002,
      -39.75064964654002, -39.75064964654002, -39.75064964654002, -39.75064964654002, -39.75064964654002, -55.32044311690232,
      -70.76732846501226, -74.60582442332078]
    - [48.28979615938493, 48.28979615938493, 48.28979615938493, 48.28979615938493, 48.28979615938493, 48.28979615938493, 48.28979615938493,
      48.28979615938493, 48.28979615938493, 48.28979615938493, 48.28979615938493, 48.28979615938493, 48.28979615938493, 48.28979615938493,
      48.28979615938493, 41.87944506872135, 31.913304099712672, 31.526584582223386, 31.526584582223386, 31.526584582223386,
      31.526584582223386, 31.526584582223386, 31.526584582223386, 16.4834849884415, 10.464059048547181, -1.2001066806988092e-11,
      -10.464059048789565, -16.483484984740947, -31.52658458951494, -31.52658458951494, -31.52658458951494, -31.52658458951494,
      -31.52658458951494, -31.52658458951494, -31.913304169867573, -41.879445054296845, -48.28979610589572, -48.28979610589572,
      -48.28979610589572, -48.28979610589572, -48.28979610589572, -48.28979610589572, -48.28979610589572, -48.28979610589572,
      -48.28979610589572, -48.28979610589572, -48.28979610589572, -48.28979610589572, -48.28979610589572, -48.28979610589572,
      -48.28979610589572]
    - [61.076592249040665, 61.076592249040665, 61.076592249040665, 61.076592249040665, 61.076592249040665, 61.076592249040665,
      61.076592249040665, 61.076592249040665, 61.076592249040665, 61.076592249040665, 61.076592249040665, 61.076592249040665,
      61.076592249040665, 61.076592249040665, 38.794250021990266, 38.542236240907904, 30.613430606816102, 28.223896039204206,
      28.223896039204206, 26.612891421704056, 25.303928275674714, 24.247387465479136, 22.6203534906582, 20.176628026438436,
      12.026677903588798, -5.630340638163034e-11, -12.026677904083744, -20.176628023548428, -22.620353491312894, -24.247387456954492,
      -25.303928266818552, -26.612891451337696, -28.223895991682895, -28.223895991682895, -30.613430558864835, -38.54223605553991,
      -38.79425035904415, -61.076592225358205, -61.076592225358205, -61.076592225358205, -61.076592225358205, -61.076592225358205,
      -61.076592225358205, -61.076592225358205, -61.076592225358205, -61.076592225358205, -61.076592225358205, -61.076592225358205,
      -61.076592225358205, -61.076592225358205, -61.076592225358205]
    - [71.90869868940995, 71.90869868940995, 71.90869868940995, 71.90869868940995, 71.90869868940995, 71.90869868940995, 71.90869868940995,
      71.90869868940995, 71.90869868940995, 71.90869868940995, 71.90869868940995, 71.90869868940995, 71.90869868940995, 57.17327070128095,
      30.131884689889127, 30.131884689889127, 27.180392043068217, 24.91047332526426, 24.91047332526426, 23.66546667951572,
      20.73383583236036, 18.978449551487397, 16.052416874524216, 11.167180141785536, 4.661924617756583, -7.608136343151273e-11,
      -4.661924617112742, -11.167180144222343, -16.05241687393609, -18.978449549052804, -20.73383586709074, -23.665466606024196,
      -24.910473359660976, -24.910473359660976, -27.18039247962009, -30.13188464923318, -30.13188464923318, -57.17327637404434,
      -71.90869879082787, -71.90869879082787, -71.90869879082787, -71.90869879082787, -71.90869879082787, -71.90869879082787,
      -71.90869879082787, -71.90869879082787, -71.90869879082787, -71.90869879082787, -71.90869879082787, -71.90869879082787,
      -71.90869879082787]
    - [84.39526245349586, 84.39526245349586, 84.39526245349586, 84.39526245349586, 82.39790781178503, 76.73666500519948, 75.86325669470072,
      75.86325669470072, 75.86325669470072, 75.86325669470072, 75.86325669470072, 75.86325669470072, 75.86325669470072, 55.53220730428404,
      30.029357453281314, 30.029357453281314, 26.14952266520492, 20.64557664544566, 20.64557664544566, 19.4019812020424, 16.90842342002812,
      15.474192599538355, 11.782055942927435, 7.507718695665623, 3.896581549996945, 1.6562751170567935e-10, -3.8965815499340977,
      -7.507718697672765, -11.782055932633206, -15.47419262524484, -16.908423364587442, -19.401981223648754, -20.645576856255268,
      -20.645576856255268, -26.14952102557897, -30.02935776896581, -30.02935776896581, -55.53221528186935, -75.86325700396175,
      -75.86325700396175, -75.86325700396175, -75.86325700396175, -75.86325700396175, -75.86325700396175, -75.86325700396175,
      -76.73666485494505, -82.39790780645338, -84.39526251806893, -84.39526251806893, -84.39526251806893, -84.39526251806893]
    - [94.97304953340917, 94.97304953340917, 94.97304953340917, 87.91889926753073, 81.72624169562194, 81.24213867641168, 78.59641297782612,
      77.7071529809892, 77.7071529809892, 77.7071529809892, 77.7071529809892, 77.7071529809892, 77.7071529809892, 56.58808122208745,
      28.903199721326214, 28.903199721326214, 28.903199721326214, 18.842912563062868, 16.76342353126912, 16.156056415577225,
      13.512119672516803, 11.833571914154632, 8.193106807693283, 5.74656572147569, 2.7352774894485066, 2.8747848546117893e-10,
      -2.7352774910440445, -5.746565717418719, -8.193106811442433, -11.833571932804766, -13.51211957369837, -16.156056801235046,
      -16.763422588341903, -18.842911720273854, -28.903198308230998, -28.903198308230998, -28.903198308230998, -56.58808294321615,
      -77.70715294687412, -77.70715294687412, -77.70715294687412, -77.70715294687412, -77.70715294687412, -77.70715294687412,
      -78.59641286893024, -81.24213868669662, -81.72624171220184, -87.91889924832695, -94.9730495610408, -94.9730495610408,
      -94.9730495610408]
    - [100.23138370819314, 97.96279913617606, 93.43500461920219, 87.57008111290436, 86.39354018116431, 84.77604152694983,
      81.86801389106938, 77.83106571649574, 77.83106571649574, 77.83106571649574, 77.83106571649574, 77.83106571649574, 77.83106571649574,
      58.35086695780022, 30.066129918834605, 30.042828214639535, 30.042828214639535, 22.28446866801945, 13.711751767384904,
      13.711751767384904, 11.77408547851278, 8.808690552520652, 6.329051318032775, 4.574049495408097, 2.279586018108297, -4.488143190428673e-10,
      -2.2795860174344753, -4.5740494916599985, -6.329051343318646, -8.808690471728944, -11.774085620537171, -13.71175156821176,
      -13.71175156821176, -22.284477111458237, -30.042835796763022, -30.042835796763022, -30.066129533845107, -58.350862977892724,
      -77.83106570961564, -77.83106570961564, -77.83106570961564, -77.83106570961564, -77.83106570961564, -77.83106570961564,
      -81.86801391890921, -84.77604154363739, -86.3935401737507, -87.57008110645216, -93.4350045954185, -97.96279915051585,
      -100.23138359585727]
    - [104.24142056228504, 98.10499085755563, 93.44382147933516, 90.5690323006994, 89.4460223940919, 85.08888572689004, 83.12861043479866,
      77.71244272431241, 77.71244272431241, 77.71244272431241, 77.71244272431241, 77.71244272431241, 77.71244272431241, 66.87283388901841,
      38.26519669694202, 28.917524300130964, 28.917524300130964, 25.002245768758613, 13.414827670794182, 10.007138169072334,
      8.784206250622532, 6.6706329320977815, 5.283805691238214, 3.507397877598301, 1.7743485613527454, -9.178080517813214e-11,
      -1.7743485598395097, -3.5073978850854246, -5.283805675936307, -6.6706329073444195, -8.78420654631131, -10.00713740044521,
      -13.414827659070873, -25.002246429366018, -28.91752178508883, -28.91752178508883, -38.26519655036682, -66.87283135033962,
      -77.71244272229733, -77.71244272229733, -77.71244272229733, -77.71244272229733, -77.71244272229733, -77.71244272229733,
      -83.12861043854204, -85.08888570912927, -89.44602237880102, -90.56903234510206, -93.44382147645837, -98.10499095215195,
      -104.24142087566793]
    - [99.34647208316335, 97.15978054480844, 96.05647448352227, 95.06101499425108, 88.3622558582617, 87.03935066338248, 82.98444922449033,
      78.50373510898777, 77.05999087010711, 77.05999087010711, 77.05999087010711, 77.05999087010711, 75.5523630275863, 75.5523630275863,
      53.00844840139271, 29.12868797280416, 27.44289412191705, 22.68931785524004, 15.832720982783151, 6.837387286359764, 6.1533480715174065,
      4.663123888469727, 3.926342648768127, 2.699791412358735, 1.3329038976573457, 3.8895819898243644e-10, -1.332903898878591,
      -2.699791412524995, -3.9263426238707737, -4.663124035296114, -6.15334761856289, -6.837387646785885, -15.832727796946486,
      -22.68932236689421, -27.44289179794722, -29.12868668370438, -53.008450161676365, -75.55236342719168, -75.55236342719168,
      -77.05999082898694, -77.05999082898694, -77.05999082898694, -77.05999082898694, -78.50373509837803, -82.98444923047165,
      -87.03935064954365, -88.36225594911718, -95.0610148833666, -96.05647445924262, -97.15978024685514, -99.34647128334558]
    - [100.29776903491704, 98.93551721766465, 97.58362626452724, 94.02036839517022, 89.98998696957955, 87.25689859718038,
      82.42151061435317, 78.73322021108298, 76.65662018097171, 76.65662018097171, 76.65662018097171, 76.65662018097171, 73.23039770224798,
      72.48757377437842, 62.94791295050895, 32.21631713707921, 24.01391465658819, 24.01391465658819, 21.007897445871286, 16.339301022894062,
      11.467963710272315, 3.0104092321395797, 2.311119211849743, 1.7954201752410057, 0.8860624288456904, 4.767031214214512e-10,
      -0.886062430376569, -1.7954201705806199, -2.311119224347628, -3.0104092668768914, -11.467962996493569, -16.339300650781155,
      -21.007899479561388, -24.01391547336894, -24.01391547336894, -32.21631834633699, -62.947913746435916, -72.48757364762386,
      -73.23039751035051, -76.6566201649841, -76.6566201649841, -76.6566201649841, -76.6566201649841, -78.73322021294638,
      -82.42151061198206, -87.25689861812637, -89.98998691371841, -94.02036809427679, -97.58362763127911, -98.93551608060397,
      -100.29777097924581]
    - [100.7852821358168, 100.7852821358168, 99.31935743722863, 92.32706483187282, 91.2264925416636, 86.27917711346718, 82.43696731425915,
      78.44183481249956, 74.82649436670735, 74.82649436670735, 74.82649436670735, 74.82649436670735, 72.37475836828854, 68.31318362284023,
      68.31318362284023, 54.91239460885778, 26.58489065909521, 22.21512731148458, 20.44095751506579, 18.9542273941288, 13.815773790462892,
      9.851950946072222, 8.115777537189892, 5.046248350689204, 2.3484597149826314, 3.3870861670948216e-10, -2.348459716286122,
      -5.046248348814835, -8.115777532728394, -9.851950963194646, -13.815773909880157, -18.954227052150095, -20.440956052816986,
      -22.215126460652968, -26.584890109930818, -54.912394826268844, -68.31318346732284, -68.31318346732284, -72.37475850367616,
      -74.82649437688517, -74.82649437688517, -74.82649437688517, -74.82649437688517, -78.44183481607462, -82.43696730149176,
      -86.27917712908402, -91.22649251158532, -92.3270653144209, -99.31935728178595, -100.7852771658061, -100.7852771658061]
    - [101.98832743634642, 101.98832743634642, 99.86016656966663, 93.32398671777105, 91.19435088096267, 85.78564591001589,
      81.87412810725233, 77.78556088915843, 74.23664621143925, 74.23664621143925, 74.23664621143925, 74.23664621143925, 71.30727910821939,
      66.63122604185804, 62.14067448078413, 60.808330596597045, 49.689814116466266, 32.326605800141785, 18.20131302294393,
      11.485357258631751, 10.854233087932698, 9.539852516483215, 6.772220298892712, 4.702252485083889, 2.4102899725356792,
      -3.802114179052296e-11, -2.4102899722410243, -4.702252484846412, -6.772220306554971, -9.539852472776502, -10.854233163801986,
      -11.485357372959157, -18.20131313389777, -32.32660706978485, -49.68981422088116, -60.80833049371037, -62.140674485010265,
      -66.63122612257645, -71.30727907638818, -74.23664619991852, -74.23664619991852, -74.23664619991852, -74.23664619991852,
      -77.785560888253, -81.87412811865161, -85.78564592807568, -91.19435075510093, -93.3239866687082, -99.86016336441386,
      -101.98834227557174, -101.98834227557174]
    - [102.41502474275983, 100.66852588798793, 97.25510144813961, 92.7910888130585, 90.41430244743597, 85.97894077072297,
      80.89480619784086, 77.05731407119725, 72.26344971991743, 72.26344971991743, 72.26344971991743, 72.26344971991743, 69.16675513138678,
      65.90588252620165, 59.23578392212257, 54.46246961940129, 50.835752939713714, 43.68115656637573, 26.807544047320807,
      15.286389757185795, 10.103505253370678, 8.386619059322136, 6.771053074551119, 3.3109204626653934, 1.699792913972189,
      1.1188205917278538e-10, -1.6997929142505441, -3.3109204616195385, -6.771053082538991, -8.386619057732212, -10.103505194195186,
      -15.286389664691384, -26.807544069626616, -43.68115688433381, -50.835752904571955, -54.46246968271027, -59.23578392229829,
      -65.90588250403633, -69.16675512201545, -72.26344972650449, -72.26344972650449, -72.26344972650449, -72.26344972650449,
      -77.05731406673033, -80.89480619993614, -85.9789407005654, -90.41430254013524, -92.79109038975746, -97.25509994979052,
      -100.66851996861286, -102.41497956482293]
    - [102.13462335717038, 99.47519150113732, 96.19322750544684, 93.08473965640532, 90.13331956200827, 85.97912286351516,
      80.38983138125957, 75.99276315577384, 70.20718383614448, 70.20718383614448, 70.20718383614448, 70.20718383614448, 67.15647353258291,
      63.92314954075452, 59.079152270601966, 52.37573578986803, 46.36019044563467, 45.31284591820271, 32.95422911518694, 21.783719044316513,
      15.896948144462812, 11.266324801762174, 8.607027081982842, 4.00038013447768, 1.735420531852995, -5.773159728050814e-11,
      -1.7354205327714922, -4.000380131658254, -8.60702707361046, -11.266324820130826, -15.89694820760387, -21.783719090396872,
      -32.95422903876394, -45.31284566101159, -46.360190205787326, -52.3757358109007, -59.079152258810424, -63.92314954437012,
      -67.15647354968067, -70.20718383347575, -70.20718383347575, -70.20718383347575, -70.20718383347575, -75.99276315138849,
      -80.38983140911155, -85.97912291666073, -90.13331929475007, -93.08473918956943, -96.19322024451704, -99.4752190671867,
      -102.13469481197872]
    - [101.91819481175305, 99.76522349843349, 96.68725190901742, 92.6918074510657, 89.47026378403142, 85.4305707478851, 79.50203946903969,
      75.90781614248075, 69.95206645959246, 69.95206645959246, 69.95206645959246, 69.95206645959246, 67.20719739857248, 62.15454425389409,
      58.182174904463054, 52.395170839003946, 46.45075198071874, 40.305893982084406, 34.25390188889411, 25.89082747460629,
      24.585496224998252, 8.719407222048929, 7.30003854715148, 4.256601019469969, 1.8041575271101777, 7.389644451905042e-13,
      -1.8041575271078756, -4.256601019514093, -7.300038547015319, -8.719407221915588, -24.585496225830553, -25.890827474948125,
      -34.253901890036715, -40.30589397726378, -46.45075198030526, -52.39517083955763, -58.18217490402812, -62.154544253922104,
      -67.2071973993477, -69.95206645845604, -69.95206645845604, -69.95206645845604, -69.95206645845604, -75.90781615893471,
      -79.50203936771496, -85.43057130841049, -89.47026096738145, -92.69182017828646, -96.68720093427063, -99.76532879678393,
      -101.91871269593258]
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
    - [0.00019681919036051523, 0.00017206930622002385, 0.00033313349961585845, 0.0005096194960815363, 0.0006283090102487138,
      0.001045001963056083, 0.0022481019750054364, 0.0035225086494198726, 0.005231532829337755, 0.00624453990930527, 0.008241133543172671,
      0.013301857599399634, 0.0182549408433726, 0.02111780325110159, 0.022016616597302686, 0.02332916662790572, 0.018667267783288435,
      0.0154445497956094, 0.015847721628978448, 0.014723989998891851, 0.013436700809909274, 0.010570013531537192, 0.01429391453646274,
      0.013418339324072104, 0.005530373757853073, 0.00402909266740277, 0.0055303737578531985, 0.01341833932407284, 0.014293914536463191,
      0.01057001353153772, 0.013436700809909496, 0.01472398999889242, 0.01584772162897932, 0.015444549795608973, 0.01866726778328788,
      0.023329166627905087, 0.022016616597303112, 0.021117803251101595, 0.01825494084337288, 0.013301857599399756, 0.008241133543172376,
      0.006244539909305369, 0.005231532829337571, 0.0035225086494204577, 0.0022481019750053228, 0.0010450019630558818, 0.000628309010251248,
      0.0005096194960706785, 0.0003331334996659217, 0.00017206930611225347, 0.0001968191903334304]
    - [0.000402260618812053, 0.0001270759648830445, 0.00014505070899564635, 0.00037471303526376244, 0.0008449503873444595,
      0.0024714799936763113, 0.0044875472180476595, 0.004464247972392534, 0.004495975371020844, 0.008595628741006427, 0.01447383805960576,
      0.018087770199383707, 0.020497543286128815, 0.02364956771330368, 0.02557802670844748, 0.023141335432569618, 0.019560927088134956,
      0.01691292723792108, 0.016211598635948347, 0.015430017278536207, 0.014040903435159074, 0.01190060546642451, 0.013038306714241882,
      0.014065227329309227, 0.01571367331008075, 0.015694789633014624, 0.015713673310080733, 0.014065227329309092, 0.0130383067142412,
      0.011900605466423785, 0.014040903435159296, 0.015430017278536089, 0.016211598635948236, 0.016912927237921215, 0.0195609270881355,
      0.02314133543256988, 0.025578026708448436, 0.023649567713303666, 0.020497543286128732, 0.018087770199383332, 0.01447383805960527,
      0.008595628741006877, 0.0044959753710197255, 0.004464247972386395, 0.00448754721803522, 0.0024714799936672465, 0.0008449503873476443,
      0.0003747130353229214, 0.00014505070911681751, 0.00012707596445620464, 0.00040226061574965405]
    - [0.0009088976997951091, 0.0009343428558824191, 0.0012093702242739976, 0.002233711540905843, 0.0037889081442969577, 0.005301326377245361,
      0.0065500339933287285, 0.00799539156461073, 0.010470320427231847, 0.01557982068130889, 0.02078825967231164, 0.023624673296451376,
      0.025803293940765807, 0.028782390855838544, 0.028920608607497275, 0.02342893232667871, 0.019423688937851596, 0.018208920074977757,
      0.01815243280321594, 0.01725489717801944, 0.016021648016761925, 0.013651375020582923, 0.01287286745581774, 0.01494213934058684,
      0.02161914720180034, 0.02347498191842056, 0.02161914720180011, 0.014942139340587225, 0.012872867455817888, 0.013651375020581993,
      0.01602164801676166, 0.017254897178020125, 0.018152432803216163, 0.018208920074977115, 0.019423688937850705, 0.023428932326679506,
      0.028920608607497324, 0.028782390855838526, 0.025803293940764957, 0.023624673296450273, 0.02078825967231283, 0.015579820681308037,
      0.010470320427231282, 0.007995391564611766, 0.006550033993332345, 0.005301326377250821, 0.003788908144296355, 0.002233711540864975,
      0.001209370224173103, 0.0009343428561941062, 0.0009088977033758241]
    - [0.0032622366953768966, 0.0036252459945858777, 0.004541341884177333, 0.0066141903190090326, 0.008322990381793738, 0.009379296576558945,
      0.011112180970133, 0.015599137129181146, 0.020994678416447726, 0.024912586671569776, 0.027480970558621826, 0.03092362230380437,
      0.03412410970442341, 0.03615365823437017, 0.03212505781758885, 0.02480783682048262, 0.020131926656354934, 0.020824853096635516,
      0.02130099245976407, 0.02008246806097336, 0.01912737870090693, 0.01768232393256597, 0.01521801741955942, 0.015414809502526938,
      0.020488286071160093, 0.02270290492548145, 0.020488286071160444, 0.01541480950252679, 0.015218017419559318, 0.01768232393256592,
      0.019127378700906653, 0.020082468060973212, 0.021300992459763593, 0.020824853096635513, 0.020131926656355128, 0.02480783682048296,
      0.032125057817588544, 0.03615365823437001, 0.034124109704423845, 0.030923622303805753, 0.027480970558622763, 0.024912586671565706,
      0.02099467841644704, 0.01559913712919011, 0.011112180970164778, 0.009379296576557332, 0.008322990381790374, 0.006614190319026481,
      0.0045413418843038116, 0.0036252459942900197, 0.0032622366905319606]
    - [0.007051129595837547, 0.008303067895546122, 0.009484018427041975, 0.010177467558179075, 0.011043035181039187, 0.014648438350965229,
      0.019726952492262688, 0.02417503043427915, 0.02781350201278861, 0.0315374891229708, 0.035642950981504586, 0.03962489237529678,
      0.042342983098568494, 0.04293459403761918, 0.03487534288563936, 0.02777253428494404, 0.023164785134659124, 0.02424644359015485,
      0.02515795798996848, 0.024389795926306176, 0.02326474706157514, 0.021942899869925526, 0.020868900233406023, 0.019276044815073654,
      0.019302251980291188, 0.019354306240422597, 0.01930225198029123, 0.019276044815073834, 0.02086890023340577, 0.02194289986992522,
      0.02326474706157507, 0.024389795926306326, 0.02515795798996824, 0.024246443590154577, 0.02316478513465935, 0.02777253428494397,
      0.03487534288563929, 0.04293459403761942, 0.04234298309856863, 0.039624892375295685, 0.03564295098150343, 0.03153748912297432,
      0.027813502012795185, 0.024175030434262144, 0.01972695249225163, 0.014648438350894768, 0.011043035181064014, 0.010177467558105585,
      0.00948401842675279, 0.008303067896202929, 0.0070511296058768085]
    - [0.011731378432632562, 0.011785284640413446, 0.011901647887952192, 0.012397052579575584, 0.01710107182317309, 0.02244962865554782,
      0.026684379322448444, 0.030730441105676003, 0.03516674555935661, 0.039501415221768726, 0.044153720665604745, 0.04746981061415424,
      0.050018600493335535, 0.04857124264857003, 0.03756103733134853, 0.03166541122752612, 0.027067365313759955, 0.026921150784764095,
      0.028587738260242128, 0.028467110997461707, 0.02888346677018177, 0.028046412251139952, 0.027077534226147434, 0.02677135405021574,
      0.02633220177767741, 0.026020611238921916, 0.026332201777677228, 0.026771354050215794, 0.02707753422614746, 0.028046412251139956,
      0.028883466770182012, 0.028467110997461575, 0.028587738260242322, 0.02692115078476407, 0.027067365313760385, 0.03166541122752776,
      0.03756103733135018, 0.04857124264856939, 0.05001860049333334, 0.047469810614156116, 0.044153720665608465, 0.0395014152217631,
      0.035166745559341024, 0.030730441105686374, 0.026684379322507442, 0.022449628655571822, 0.017101071823370933, 0.012397052579576138,
      0.0119016478884902, 0.011785284638792696, 0.011731378409814464]
    - [0.014130027260629964, 0.013519543954157318, 0.014584616761786545, 0.01902901568173566, 0.024836210728115815, 0.029009396794939288,
      0.033168538722367476, 0.037638083215634256, 0.04215089265169073, 0.04695420874413977, 0.052182887031512276, 0.05525834998026802,
      0.056896598851311944, 0.05617047146054906, 0.04771004628792789, 0.04143849682473067, 0.03592852147633218, 0.03301013978918913,
      0.03571080079814677, 0.036346145489389164, 0.03660417399101609, 0.03834249621270103, 0.03957193318877699, 0.040519227817159394,
      0.040294414604158196, 0.040436588640678436, 0.04029441460415812, 0.04051922781715928, 0.0395719331887768, 0.038342496212700874,
      0.03660417399101653, 0.03634614548938876, 0.0357108007981466, 0.03301013978918901, 0.03592852147633257, 0.04143849682473194,
      0.047710046287928264, 0.05617047146054712, 0.05689659885131362, 0.05525834998026983, 0.05218288703150153, 0.046954208744142543,
      0.042150892651728875, 0.03763808321564773, 0.033168538722223466, 0.029009396794809555, 0.024836210727959183, 0.019029015681061266,
      0.014584616760501226, 0.013519543958079892, 0.014130027316493519]
    - [0.018143061338033964, 0.017300118439815337, 0.020007508651616962, 0.026590679359235952, 0.03086154205691198, 0.03498838359503735,
      0.03953425980638242, 0.04414314861804128, 0.04923054573666946, 0.0542627723998679, 0.059752159222203845, 0.0627758536396275,
      0.06362425508316202, 0.06621836512184524, 0.06458827190336522, 0.05824675949013609, 0.05295033953388014, 0.04570767975400919,
      0.04552189940510865, 0.04862241452195312, 0.04873859771341819, 0.04895616692369272, 0.05070447718992297, 0.05346830162156154,
      0.05279874578273796, 0.05260493391421069, 0.05279874578273801, 0.05346830162156164, 0.05070447718992281, 0.04895616692369248,
      0.04873859771341775, 0.048622414521953025, 0.04552189940510874, 0.04570767975400915, 0.052950339533880404, 0.058246759490135476,
      0.06458827190336308, 0.06621836512184442, 0.0636242550831684, 0.06277585363961398, 0.05975215922222283, 0.05426277239988948,
      0.04923054573658103, 0.04414314861793743, 0.03953425980663853, 0.03498838359567296, 0.030861542057018198, 0.026590679360982923,
      0.020007508653546256, 0.017300118432270833, 0.018143061188295728]
    - [0.022310750140384316, 0.023923236755293786, 0.02756394430917675, 0.032401094893254004, 0.03642959454525181, 0.040945987688584026,
      0.0455543503238248, 0.05077775483058241, 0.055571111669309406, 0.06157883602494582, 0.0668292660858955, 0.06990173042330258,
      0.07061660425735838, 0.07534762033036198, 0.08069570036425101, 0.07799504582840623, 0.07294041174779631, 0.06249213657314759,
      0.05441653780233596, 0.05609363195082725, 0.059959694968771134, 0.06170375592479501, 0.062218442569838606, 0.06215574731802945,
      0.06161498895268559, 0.06167548673962414, 0.06161498895268525, 0.06215574731802904, 0.062218442569838814, 0.061703755924794684,
      0.059959694968770835, 0.05609363195082734, 0.05441653780233646, 0.062492136573147505, 0.0729404117477963, 0.07799504582840582,
      0.08069570036424938, 0.07534762033035598, 0.07061660425734802, 0.06990173042331194, 0.0668292660859163, 0.06157883602480912,
      0.05557111166948512, 0.05077775483095925, 0.04555435032355339, 0.04094598768646881, 0.036429594544035396, 0.03240109489175922,
      0.027563944297758006, 0.023923236786429675, 0.022310750560399106]
    - [0.026485034626050834, 0.02979741083387929, 0.033346011787109706, 0.03757956368908756, 0.04186062201388739, 0.04679724049950808,
      0.051392358566683935, 0.05689216757969109, 0.06186685043121832, 0.06833535615162749, 0.07357348948418907, 0.07690917981277093,
      0.07759803367798584, 0.08036035969347116, 0.08617987228677824, 0.08624899429583832, 0.08462055299645717, 0.08031214098199162,
      0.07042846320848084, 0.06434348709784736, 0.06700738751398155, 0.0702964935500954, 0.07152809533526584, 0.0715726520486621,
      0.07164128936248773, 0.0717538077767504, 0.07164128936248795, 0.07157265204866228, 0.07152809533526638, 0.0702964935500954,
      0.06700738751398184, 0.06434348709784768, 0.07042846320848097, 0.08031214098199174, 0.08462055299645697, 0.08624899429583766,
      0.08617987228677998, 0.08036035969347176, 0.07759803367796536, 0.07690917981281074, 0.07357348948408406, 0.06833535615184544,
      0.061866850431322715, 0.056892167578177194, 0.05139235856704073, 0.046797240503915885, 0.04186062202243661, 0.03757956368620866,
      0.03334601182262773, 0.02979741075419645, 0.02648503347822987]
    - [0.0336039021946442, 0.0355580686408158, 0.03814521583204547, 0.04203999150254823, 0.04788537611904415, 0.051658342416747174,
      0.057475848133939966, 0.06223250568262471, 0.06822697003976452, 0.074276673227647, 0.08022410452520123, 0.0834931125066957,
      0.08465934677675291, 0.08458172480520049, 0.08862913719870341, 0.09164494961104924, 0.09146575264767126, 0.09231145889698045,
      0.08824556852425948, 0.08200780110243419, 0.07862092701002511, 0.07620389896358983, 0.07665604267966553, 0.0774797854139135,
      0.07762159441364651, 0.07744832862316091, 0.07762159441364645, 0.07747978541391323, 0.07665604267966544, 0.07620389896358994,
      0.0786209270100249, 0.08200780110243394, 0.08824556852425972, 0.09231145889698075, 0.09146575264767236, 0.09164494961104833,
      0.08862913719870551, 0.08458172480521606, 0.08465934677673802, 0.08349311250672131, 0.08022410452514817, 0.07427667322787096,
      0.06822697003840385, 0.06223250568606134, 0.05747584813603098, 0.05165834240545712, 0.04788537609757978, 0.04203999148599537,
      0.03814521579802225, 0.035558068717161745, 0.033603905105393385]
    - [0.03827110679388962, 0.03996741682665501, 0.042837597974852176, 0.047499657957814356, 0.052516323977250305, 0.05682924734957809,
      0.0629639085364058, 0.06748264557605588, 0.07396708831532099, 0.07951006180394148, 0.08642379555935184, 0.08964064854719017,
      0.0917820355150912, 0.09214341001551546, 0.0931788714738859, 0.09621727807122875, 0.09772409322285278, 0.09941518315299847,
      0.09978768958464244, 0.1006166969562209, 0.09806602191732378, 0.0944934727444838, 0.09435522890081449, 0.09529922834948534,
      0.0953013229958487, 0.09472295094051014, 0.0953013229958473, 0.09529922834948479, 0.09435522890081474, 0.09449347274448344,
      0.09806602191732408, 0.1006166969562213, 0.09978768958464254, 0.0994151831529981, 0.09772409322285273, 0.09621727807122861,
      0.09317887147387764, 0.09214341001552533, 0.09178203551506901, 0.08964064854721325, 0.08642379555933316, 0.07951006180390656,
      0.07396708831596967, 0.06748264557686615, 0.0629639085163615, 0.05682924738632114, 0.05251632400361314, 0.047499658098304684,
      0.042837598304446334, 0.03996741608809343, 0.03827109990215202]
    - [0.04305220657428725, 0.04362791504452752, 0.047014410224260575, 0.052746625310918685, 0.05649288402674675, 0.06202965955965907,
      0.06787107954985636, 0.07258979024034215, 0.07916573860706258, 0.08495159398337955, 0.09189349345562522, 0.09588917511371801,
      0.09836044917348208, 0.09965728788247656, 0.09969359130828889, 0.10070492340940497, 0.10325066150981703, 0.10585725936250262,
      0.10813945208449798, 0.11091589809615442, 0.11244032498543377, 0.1140224854591963, 0.11518714597959634, 0.11606284830664651,
      0.11664551951340922, 0.11711285108526014, 0.11664551951340978, 0.11606284830664648, 0.11518714597959667, 0.11402248545919605,
      0.11244032498543402, 0.11091589809615435, 0.10813945208449748, 0.10585725936250213, 0.10325066150981783, 0.10070492340941184,
      0.09969359130827826, 0.0996572878824924, 0.09836044917346037, 0.09588917511377253, 0.09189349345552845, 0.08495159398343947,
      0.0791657386066218, 0.07258979023808895, 0.06787107957090394, 0.06202965958368468, 0.05649288374745289, 0.05274662543931843,
      0.0470144094427124, 0.04362791662386644, 0.043052222600579865]
    - [0.04677909027772621, 0.04760470132246139, 0.05116093640016256, 0.057008631236968046, 0.060807645158422616, 0.06674752623729494,
      0.0725721511813113, 0.07734145708902425, 0.08398806307057724, 0.090673797422624, 0.09657767298959626, 0.10127290581557102,
      0.10454458387930146, 0.10641304867053736, 0.10780915797384562, 0.10860795663913193, 0.11016754450920986, 0.11363400886802755,
      0.11656606447024814, 0.11802572389266415, 0.12038252310223237, 0.12272173301659575, 0.12354988974388262, 0.12412293403780086,
      0.1252100170074303, 0.1270463160267434, 0.12521001700742979, 0.1241229340378004, 0.12354988974388272, 0.12272173301659532,
      0.12038252310223192, 0.11802572389266419, 0.116566064470249, 0.11363400886802733, 0.110167544509207, 0.10860795663913717,
      0.10780915797383926, 0.10641304867055071, 0.1045445838792693, 0.10127290581561099, 0.0965776729894668, 0.09067379742319621,
      0.08398806307027216, 0.07734145709215814, 0.07257215116044764, 0.06674752615552039, 0.060807645464921276, 0.05700863233311963,
      0.0511609342036322, 0.04760470390114051, 0.04677905097270854]
    - [0.05051536666083845, 0.0520672258569291, 0.05582170751875867, 0.06102147237530635, 0.06491212283914856, 0.07040545052620974,
      0.07677097519677771, 0.08215635620451679, 0.08810062558656448, 0.0952616479699889, 0.10118884177937372, 0.10668587599720737,
      0.11039715771588375, 0.11299501231994132, 0.11549725422977519, 0.11714635173053616, 0.11900872115739086, 0.12077478580898736,
      0.12432158241660154, 0.12802464645215586, 0.12963885793210062, 0.13155702796425234, 0.1320290875040096, 0.1301512206694953,
      0.1309188489215431, 0.13330325015417616, 0.13091884892154246, 0.13015122066949533, 0.13202908750400932, 0.13155702796425253,
      0.1296388579321005, 0.128024646452156, 0.12432158241660139, 0.12077478580898786, 0.11900872115738893, 0.11714635173053634,
      0.11549725422977251, 0.11299501231994351, 0.11039715771588324, 0.10668587599727211, 0.10118884177931572, 0.09526164796969654,
      0.08810062558413582, 0.08215635620791148, 0.0767709752117649, 0.07040545071870537, 0.0649121224200183, 0.06102147026533728,
      0.055821703681076196, 0.05206724568442268, 0.05051547160261703]
    - [0.05301161066778272, 0.05508777597879627, 0.05870951487727513, 0.06329186188892823, 0.06750825027995308, 0.07280148066748132,
      0.0793702767130587, 0.08537440477882575, 0.09108510772424155, 0.09798052978966657, 0.1042833404479896, 0.11004088962507995,
      0.11442601137082002, 0.11757473779210705, 0.12037655883495577, 0.12258788039190589, 0.12530398993001093, 0.12686655051576573,
      0.1304546413852283, 0.1356388515577516, 0.13845607790155218, 0.1399260652932243, 0.13982824745743466, 0.13717199761108612,
      0.13804362327870454, 0.14004475047399056, 0.13804362327870495, 0.1371719976110862, 0.13982824745743452, 0.13992606529322432,
      0.1384560779015523, 0.13563885155775174, 0.13045464138522808, 0.12686655051576673, 0.12530398993001143, 0.1225878803919081,
      0.12037655883495421, 0.1175747377921113, 0.11442601137081154, 0.11004088962507166, 0.10428334044793301, 0.09798052979028905,
      0.09108510772723022, 0.08537440477794606, 0.0793702766672197, 0.07280148052531045, 0.06750825043212916, 0.06329186439576563,
      0.058709531692575374, 0.05508771534621439, 0.05301144905238345]
    - [0.05417802299339504, 0.056166077889428304, 0.059571035856328704, 0.06458556027985984, 0.06885245093707552, 0.07420083258725292,
      0.08073152769540931, 0.0869813508208469, 0.09274381030492189, 0.09936259623027954, 0.10577024988492069, 0.11054803265024828,
      0.11677604931363364, 0.11987135163386314, 0.12271837520054879, 0.12529484935461477, 0.12841490428777508, 0.1310373123447441,
      0.13499418586520665, 0.13957455664803814, 0.1445501605010009, 0.1440856288418287, 0.1448975288687462, 0.14230718345077528,
      0.1453357076370962, 0.14724037987852928, 0.14533570763709622, 0.1423071834507757, 0.14489752886874635, 0.14408562884182868,
      0.14455016050100136, 0.1395745566480388, 0.13499418586520576, 0.1310373123447472, 0.12841490428776944, 0.1252948493546261,
      0.12271837520052577, 0.11987135163390633, 0.1167760493135522, 0.11054803265037433, 0.10577024988512464, 0.0993625962294616,
      0.09274381031003522, 0.08698135078711793, 0.08073152790551408, 0.07420083139650956, 0.06885245699439405, 0.06458553273800233,
      0.059571146444750735, 0.056165849353591944, 0.054176904551418346]
  residuals:
    curvature_1_m: [null, null, null, 0.1235, 0.591, -10.6, -17.91, -24.52, -21.78, -14.14, -5.385, -0.1618, 5.071, 14.47,
      18.59, 19.91, 3.817, -2.603, -0.2071, 1.773, 2.941, 0.06162, -1.402, -0.006383, 13.75, -2.491e-13, -13.75, 0.006383,
      1.402, -0.06162, -2.941, -1.773, 0.2071, 2.603, -3.817, -19.91, -18.59, -14.47, -5.071, 0.1618, 5.385, 14.14, 21.78,
      24.52, 17.91, 10.6, -0.591, -0.1235, null, null, null, 0.2719, 14.76, -2.039, -14.38, -23.23, -26.33, -21.37, -13.09,
      -4.763, -0.4617, 3.003, 12.51, 18.45, 20.73, 21.45, 4.253, 3.837, -1.905, -0.6533, 0.04949, 0.9948, 4.565, -9.492, -0.4659,
      4.3, 2.683e-11, -4.3, 0.4659, 9.492, -4.565, -0.9948, -0.04949, 0.6533, 1.905, -3.837, -4.253, -21.45, -20.73, -18.45,
      -12.51, -3.003, 0.4617, 4.763, 13.09, 21.37, 26.33, 23.23, 14.38, 2.039, -14.76, -0.2719, -13.59, -22.41, -25.32, -25.61,
      -21.68, -12.33, -3.842, 0.1369, 3.386, 6.244, 14.15, 18.71, 20.42, 21.31, -1.926, 0.2647, -1.608, -0.309, 0.02974, -0.3147,
      -0.06801, 0.7826, 4.569, -10.32, -0.1884, 3.534e-11, 0.1884, 10.32, -4.569, -0.7826, 0.06801, 0.3147, -0.02974, 0.309,
      1.608, -0.2647, 1.926, -21.31, -20.42, -18.71, -14.15, -6.244, -3.386, -0.1369, 3.842, 12.33, 21.68, 25.61, 25.32, 22.41,
      13.59, -26.96, -27.35, -24.35, -16.16, -5.879, -1.623, 1.566, 2.471, 3.232, 8.229, 12.94, 14.69, 15.46, 20.92, -0.3382,
      0.7274, -0.4845, 0.2782, 0.2788, -0.1138, -0.02572, -0.1531, -0.1822, 1.068, 0.5435, 8.32e-11, -0.5435, -1.068, 0.1822,
      0.1531, 0.02572, 0.1138, -0.2788, -0.2782, 0.4845, -0.7274, 0.3382, -20.92, -15.46, -14.69, -12.94, -8.229, -3.232,
      -2.471, -1.566, 1.623, 5.879, 16.16, 24.35, 27.35, 26.96, -25.73, -22.05, -10.73, -1.45, 0.7285, 0.6796, -0.3936, -0.7215,
      0.2062, 4.552, 7.25, 8.013, 11.51, -1.081, -2.08, 2.564, -0.5982, 0.1134, -0.1054, -0.04287, 0.1093, 0.04437, -0.2013,
      -0.5057, -0.5411, 2.89e-11, 0.5411, 0.5057, 0.2013, -0.04437, -0.1093, 0.04287, 0.1054, -0.1134, 0.5982, -2.564, 2.08,
      1.081, -11.51, -8.013, -7.25, -4.552, -0.2062, 0.7215, 0.3936, -0.6796, -0.7285, 1.45, 10.73, 22.05, 25.73, -19.49,
      -6.06, 3.459, 1.534, 0.5514, -0.8535, -1.671, -2.507, -2.488, 1.369, 2.949, 3.288, 10.62, -4.026, 0.1471, 3.507, -0.6481,
      0.4606, -0.0103, 0.1851, -0.2098, 0.01007, 0.2035, 0.3125, 0.2672, -7.384e-11, -0.2672, -0.3125, -0.2035, -0.01007,
      0.2098, -0.1851, 0.0103, -0.4606, 0.6481, -3.507, -0.1471, 4.026, -10.62, -3.288, -2.949, -1.369, 2.488, 2.507, 1.671,
      0.8535, -0.5514, -1.534, -3.459, 6.06, 19.49, -4.074, 2.882, 1.243, -0.5121, -0.3396, 0.01444, -0.9769, -2.564, -2.652,
      0.4393, 1.314, 1.284, 10.04, -1.668, -0.06881, 2.119, -2.683, 0.1627, 0.006019, -0.128, 0.1141, 0.05342, -0.1318, -0.2294,
      -0.0909, -5.407e-11, 0.0909, 0.2294, 0.1318, -0.05342, -0.1141, 0.128, -0.006019, -0.1627, 2.683, -2.119, 0.06881, 1.668,
      -10.04, -1.284, -1.314, -0.4393, 2.652, 2.564, 0.9769, -0.01444, 0.3396, 0.5121, -1.243, -2.882, 4.074, -0.2813, 2.072,
      -0.6133, 0.06237, 0.1491, 0.2363, -0.1592, -2.429, -2.305, 0.2994, 0.6814, 0.3098, 9.019, -0.5793, -0.637, 0.4002, 3.306,
      -0.5863, 0.392, -0.1624, -0.005903, 0.004962, -0.004278, 0.1684, 0.006691, 7.898e-11, -0.006691, -0.1684, 0.004278,
      -0.004962, 0.005903, 0.1624, -0.392, 0.5863, -3.306, -0.4002, 0.637, 0.5793, -9.019, -0.3098, -0.6814, -0.2994, 2.305,
      2.429, 0.1592, -0.2363, -0.1491, -0.06237, 0.6133, -2.072, 0.2813, -0.02309, -0.3361, 0.1464, -0.08038, 0.04195, -0.02964,
      -0.04095, -1.502, -1.798, 0.5503, 0.7039, -0.01521, 7.342, -7.961, 6.693, -4.381, 1.041, -3.157, 0.3189, -0.01882, -0.03732,
      0.005739, -0.00592, -0.03507, -0.005614, 1.051e-10, 0.005614, 0.03507, 0.00592, -0.005739, 0.03732, 0.01882, -0.3189,
      3.157, -1.041, 4.381, -6.693, 7.961, -7.342, 0.01521, -0.7039, -0.5503, 1.798, 1.502, 0.04095, 0.02964, -0.04195, 0.08038,
      -0.1464, 0.3361, 0.02309, 0.1978, 0.1523, -0.2422, 0.4019, -0.2404, 0.02793, 0.2545, -0.9826, -1.516, 0.7432, 0.7186,
      -0.414, 3.64, -9.428, 0.08288, -0.2418, 0.1214, 4.625, -0.7724, 0.4523, 0.09447, -0.05118, -0.008365, -0.01106, -0.002472,
      -8.664e-11, 0.002472, 0.01106, 0.008365, 0.05118, -0.09447, -0.4523, 0.7724, -4.625, -0.1214, 0.2418, -0.08288, 9.428,
      -3.64, 0.414, -0.7186, -0.7432, 1.516, 0.9826, -0.2545, -0.02793, 0.2404, -0.4019, 0.2422, -0.1523, -0.1978, -0.1958,
      -0.1087, 0.1296, -0.3727, 0.2303, -0.2647, 0.4816, -0.8803, -1.374, 0.7932, 0.5495, -0.1495, -0.07292, 9.304, -0.4751,
      2.536, -0.5482, -2.814, 2.653, -0.3639, -0.3238, 0.135, 0.05044, 0.01572, 0.01566, -9.823e-11, -0.01566, -0.01572, -0.05044,
      -0.135, 0.3238, 0.3639, -2.653, 2.814, 0.5482, -2.536, 0.4751, -9.304, 0.07292, 0.1495, -0.5495, -0.7932, 1.374, 0.8803,
      -0.4816, 0.2647, -0.2303, 0.3727, -0.1296, 0.1087, 0.1958, 0.1131, -0.08585, 0.4605, -0.1816, 0.2843, -0.3, 0.4891,
      -0.95, -1.563, 0.8111, 0.4257, 0.2426, -0.7459, 3.085, -8.344, -0.3995, 2.558, 3.351, -3.564, -0.3365, 1.523, -0.2764,
      0.05864, -0.02152, -0.002812, -5.884e-11, 0.002812, 0.02152, -0.05864, 0.2764, -1.523, 0.3365, 3.564, -3.351, -2.558,
      0.3995, 8.344, -3.085, 0.7459, -0.2426, -0.4257, -0.8111, 1.563, 0.95, -0.4891, 0.3, -0.2843, 0.1816, -0.4605, 0.08585,
      -0.1131, -0.05344, 0.09532, -0.5081, 0.07671, 0.001524, -0.2217, 0.4112, -0.7053, -1.73, 0.7021, 0.5343, 0.3299, -0.1507,
      -0.1003, 7.823, -2.838, -0.62, 0.06909, 0.3798, 1.233, -3.219, -0.1703, -0.02804, -0.09829, -0.01507, -3.578e-11, 0.01507,
      0.09829, 0.02804, 0.1703, 3.219, -1.233, -0.3798, -0.06909, 0.62, 2.838, -7.823, 0.1003, 0.1507, -0.3299, -0.5343, -0.7021,
      1.73, 0.7053, -0.4112, 0.2217, -0.001524, -0.07671, 0.5081, -0.09532, 0.05344, -0.07142, 0.1585, 0.108, 0.1054, 0.0347,
      -0.0985, 0.2905, -0.4335, -2.547, 0.5486, 0.3531, -0.213, 0.08503, -0.4493, 0.3883, 8.194, -4.574, 0.7612, -1.296, -0.09425,
      0.3937, 0.4281, 0.1697, 0.1026, 0.04033, -1.698e-11, -0.04033, -0.1026, -0.1697, -0.4281, -0.3937, 0.09425, 1.296, -0.7612,
      4.574, -8.194, -0.3883, 0.4493, -0.08503, 0.213, -0.3531, -0.5486, 2.547, 0.4335, -0.2905, 0.0985, -0.0347, -0.1054,
      -0.108, -0.1585, 0.07142, 0.01295, 0.09359, -0.2098, 0.05325, -0.04601, -0.06425, 0.1519, -0.2985, -3.116, 0.4103, 0.8384,
      0.128, -0.08303, 0.356, -0.6549, 0.01891, 4.849, -4.584, 0.4884, -0.2245, -0.08638, -0.3299, -0.2084, -0.007724, -0.04144,
      -2.324e-11, 0.04144, 0.007724, 0.2084, 0.3299, 0.08638, 0.2245, -0.4884, 4.584, -4.849, -0.01891, 0.6549, -0.356, 0.08303,
      -0.128, -0.8384, -0.4103, 3.116, 0.2985, -0.1519, 0.06425, 0.04601, -0.05325, 0.2098, -0.09359, -0.01295, -0.01129,
      -0.03975, 0.02094, -0.0009119, 0.06322, -0.03962, -0.0409, 0.2693, -2.319, 0.1265, 0.4943, -0.2991, 0.1636, -0.1722,
      0.2664, -0.1443, -0.4648, 2.59, -0.5246, 0.2818, -0.08653, 0.1347, 0.1632, -0.1058, 0.05635, 4.972e-11, -0.05635, 0.1058,
      -0.1632, -0.1347, 0.08653, -0.2818, 0.5246, -2.59, 0.4648, 0.1443, -0.2664, 0.1722, -0.1636, 0.2991, -0.4943, -0.1265,
      2.319, -0.2693, 0.0409, 0.03962, -0.06322, 0.000912, -0.02094, 0.03975, 0.0113, -0.002299, 0.02324, -0.02155, 0.0003885,
      0.01109, 0.0207, -0.1312, 0.3612, -1.732, -0.2326, 1.588, 0.06166, -0.104, 0.06952, -0.04073, 0.03234, 0.007258, -0.06019,
      0.09886, -0.2578, 0.4233, -0.4423, 0.2569, -0.1076, 0.03103, -8.734e-13, -0.03103, 0.1076, -0.2569, 0.4423, -0.4233,
      0.2578, -0.09886, 0.06019, -0.007258, -0.03234, 0.04073, -0.06952, 0.104, -0.06166, -1.588, 0.2326, 1.732, -0.3612,
      0.1312, -0.0207, -0.01109, -0.0003873, 0.02155, -0.02324, 0.002297]
    speed_m_s: [1.297e-06, 4.796e-06, 4.384e-06, 1.279e-05, -4.238e-06, 6.633e-06, -4.824e-06, 1.522e-05, 4.869e-05, -4.014e-05,
      1.417e-05, -2.788e-06, 3.239e-05, -1.97e-06, -5.611e-05, 0.001085, -0.0005936, 4.691e-05, 1.318e-05, -2.593e-05, 7.984e-05,
      -0.0004828, 7.801e-05, 6.722e-05, -0.001305, 8.394e-05, -0.001305, 6.722e-05, 7.801e-05, -0.0004828, 7.984e-05, -2.593e-05,
      1.318e-05, 4.691e-05, -0.0005936, 0.001085, -5.611e-05, -1.97e-06, 3.239e-05, -2.788e-06, 1.417e-05, -4.014e-05, 4.869e-05,
      1.522e-05, -4.824e-06, 6.633e-06, -4.238e-06, 1.279e-05, 4.384e-06, 4.796e-06, 1.297e-06, 1.226e-05, -5.254e-06, 1.073e-05,
      -4.457e-05, -6.119e-05, 6.671e-05, 7.286e-05, -0.0004895, -0.000213, 3.716e-05, 6.783e-05, -6.364e-05, -5.048e-05, -1.919e-05,
      0.00205, -0.0006068, 0.0006323, -0.0001085, 6.431e-05, -5.56e-05, 7.814e-05, -0.0003832, 0.001922, -0.0001194, 0.001243,
      -0.001075, 0.001243, -0.0001194, 0.001922, -0.0003832, 7.814e-05, -5.56e-05, 6.431e-05, -0.0001085, 0.0006323, -0.0006068,
      0.00205, -1.919e-05, -5.048e-05, -6.364e-05, 6.783e-05, 3.716e-05, -0.000213, -0.0004895, 7.286e-05, 6.671e-05, -6.119e-05,
      -4.457e-05, 1.073e-05, -5.254e-06, 1.226e-05, -3.736e-05, -9.971e-06, -6.364e-05, 5.025e-05, 0.0003382, -0.0007774,
      -0.0007128, 0.0003627, 0.0001637, 3.261e-05, -0.000194, 8.582e-05, -4.26e-05, 0.001138, -0.00253, 3.715e-05, -0.0005337,
      7.962e-05, -1.906e-06, 1.381e-05, -2.216e-05, 8.22e-05, -0.0004734, 8.693e-06, 0.009094, 0.006156, 0.009094, 8.693e-06,
      -0.0004734, 8.22e-05, -2.216e-05, 1.381e-05, -1.906e-06, 7.962e-05, -0.0005337, 3.715e-05, -0.00253, 0.001138, -4.26e-05,
      8.582e-05, -0.000194, 3.261e-05, 0.0001637, 0.0003627, -0.0007128, -0.0007774, 0.0003382, 5.025e-05, -6.364e-05, -9.971e-06,
      -3.736e-05, 6.164e-05, -6.836e-05, 0.0004333, 2.021e-05, -0.001428, 7.432e-05, 0.0001494, -4.997e-05, -5.083e-05, -4.234e-05,
      4.2e-05, 3.356e-05, -0.0001077, 0.002779, -7.724e-05, 0.00206, -9.886e-05, 0.0001234, -0.0001156, -1.425e-05, 1.015e-05,
      7.578e-06, 9.916e-05, -0.0005372, -0.002384, -0.003187, -0.002384, -0.0005372, 9.916e-05, 7.578e-06, 1.015e-05, -1.425e-05,
      -0.0001156, 0.0001234, -9.886e-05, 0.00206, -7.724e-05, 0.002779, -0.0001077, 3.356e-05, 4.2e-05, -4.234e-05, -5.083e-05,
      -4.997e-05, 0.0001494, 7.432e-05, -0.001428, 2.021e-05, 0.0004333, -6.836e-05, 6.164e-05, -9.131e-05, 0.0004052, -3.675e-05,
      -0.000832, 7.102e-05, -2.154e-05, -4.259e-05, -2.392e-05, 3.284e-05, -3.658e-05, 7.719e-05, -0.0001518, 0.0001897, 8.237e-05,
      -0.002213, 0.003549, -0.0001484, 0.0004249, 3.921e-05, 0.0007359, -6.441e-05, -1.97e-05, 2.455e-05, 0.0001137, 0.0001116,
      2.681e-05, 0.0001116, 0.0001137, 2.455e-05, -1.97e-05, -6.441e-05, 0.0007359, 3.921e-05, 0.0004249, -0.0001484, 0.003549,
      -0.002213, 8.237e-05, 0.0001897, -0.0001518, 7.719e-05, -3.658e-05, 3.284e-05, -2.392e-05, -4.259e-05, -2.154e-05, 7.102e-05,
      -0.000832, -3.675e-05, 0.0004052, -9.131e-05, 0.000123, -2.429e-05, -0.0007366, 0.0001163, 5.078e-06, 1.405e-05, -6.579e-06,
      2.087e-05, 2.982e-05, -4.424e-05, 7.127e-05, -0.0001195, 0.0004553, -0.0001217, -0.00182, 0.004565, -0.00159, 4.632e-05,
      -0.0004897, -0.0007348, 0.004044, -5.999e-05, -0.0004406, -0.0004628, -0.0001573, -7.596e-05, -0.0001573, -0.0004628,
      -0.0004406, -5.999e-05, 0.004044, -0.0007348, -0.0004897, 4.632e-05, -0.00159, 0.004565, -0.00182, -0.0001217, 0.0004553,
      -0.0001195, 7.127e-05, -4.424e-05, 2.982e-05, 2.087e-05, -6.579e-06, 1.405e-05, 5.078e-06, 0.0001163, -0.0007366, -2.429e-05,
      0.000123, -0.0001046, -1.197e-05, 4.954e-05, 9.93e-06, -2.102e-05, -3.311e-05, 3.836e-05, -3.377e-05, -2.341e-05, 8.364e-06,
      1.5e-05, -1.796e-05, -1.705e-05, 0.001489, -0.004523, 0.002309, -0.00298, -1.861e-05, 0.0001951, -3.507e-05, -0.0002788,
      0.003304, 0.0003903, 8.901e-05, 8.883e-05, 0.0001161, 8.883e-05, 8.901e-05, 0.0003903, 0.003304, -0.0002788, -3.507e-05,
      0.0001951, -1.861e-05, -0.00298, 0.002309, -0.004523, 0.001489, -1.705e-05, -1.796e-05, 1.5e-05, 8.364e-06, -2.341e-05,
      -3.377e-05, 3.836e-05, -3.311e-05, -2.102e-05, 9.93e-06, 4.954e-05, -1.197e-05, -0.0001046, 6.243e-05, -0.0002527, 0.0001036,
      -4.82e-05, -4.634e-06, 5.629e-05, -8.092e-05, 8.695e-05, -5.015e-05, 2.948e-05, -1.486e-05, 5.064e-05, -0.001101, 0.006447,
      -0.009849, -0.003172, 0.004161, -0.00212, 0.0003996, 7.167e-05, 2.552e-05, -0.0001039, -0.0005887, 0.0006897, -5.684e-05,
      1.496e-05, -5.684e-05, 0.0006897, -0.0005887, -0.0001039, 2.552e-05, 7.167e-05, 0.0003996, -0.00212, 0.004161, -0.003172,
      -0.009849, 0.006447, -0.001101, 5.064e-05, -1.486e-05, 2.948e-05, -5.015e-05, 8.695e-05, -8.092e-05, 5.629e-05, -4.634e-06,
      -4.82e-05, 0.0001036, -0.0002527, 6.243e-05, 2.635e-05, 8.518e-05, -5.191e-05, 4.43e-05, -2.233e-05, -1.715e-05, 3.997e-05,
      -3.709e-05, -5.411e-06, 2.529e-05, -2.534e-05, 6.557e-05, -0.001753, 0.002479, 0.00215, 0.003664, 8.859e-05, -0.00762,
      -0.0006061, 0.000637, 3.596e-06, 1.395e-05, 1.408e-05, -0.0002583, -8.259e-05, -6.838e-05, -8.259e-05, -0.0002583, 1.408e-05,
      1.395e-05, 3.596e-06, 0.000637, -0.0006061, -0.00762, 8.859e-05, 0.003664, 0.00215, 0.002479, -0.001753, 6.557e-05,
      -2.534e-05, 2.529e-05, -5.411e-06, -3.709e-05, 3.997e-05, -1.715e-05, -2.233e-05, 4.43e-05, -5.191e-05, 8.518e-05, 2.635e-05,
      -7.781e-05, -5.646e-05, 8.415e-05, -0.0001268, 0.0001147, -8.874e-05, 7.039e-05, -4.302e-05, 1.02e-05, 2.11e-05, -4.655e-05,
      9.597e-05, -0.001117, 0.001252, -6.455e-05, -0.0001525, 9.849e-05, 0.008007, -0.005724, -0.0004546, 0.0004673, 0.0004326,
      8.398e-05, 0.0001274, 0.0001888, 0.0001333, 0.0001888, 0.0001274, 8.398e-05, 0.0004326, 0.0004673, -0.0004546, -0.005724,
      0.008007, 9.849e-05, -0.0001525, -6.455e-05, 0.001252, -0.001117, 9.597e-05, -4.655e-05, 2.11e-05, 1.02e-05, -4.302e-05,
      7.039e-05, -8.874e-05, 0.0001147, -0.0001268, 8.415e-05, -5.646e-05, -7.781e-05, 7.844e-05, 2.009e-05, -4.535e-05, 0.0001033,
      -7.83e-05, 4.935e-05, -3.242e-05, 1.215e-05, -2.066e-05, 1.958e-05, -1.811e-05, 4.446e-05, -4.702e-05, -0.00239, 8.622e-05,
      -2.474e-05, -0.0008054, 4.007e-05, 0.005928, -0.00668, -0.002124, -0.0002972, -9.604e-06, -5.052e-05, -4.142e-05, -4.454e-05,
      -4.142e-05, -5.052e-05, -9.604e-06, -0.0002972, -0.002124, -0.00668, 0.005928, 4.007e-05, -0.0008054, -2.474e-05, 8.622e-05,
      -0.00239, -4.702e-05, 4.446e-05, -1.811e-05, 1.958e-05, -2.066e-05, 1.215e-05, -3.242e-05, 4.935e-05, -7.83e-05, 0.0001033,
      -4.535e-05, 2.009e-05, 7.843e-05, -4.127e-05, 3.273e-05, -0.0002244, 0.0001037, -0.0001108, 9.825e-05, -7.496e-05, 6.661e-05,
      -3.984e-05, 3.301e-05, 4.736e-06, -4.4e-05, 0.0001386, -0.0006396, 0.0006139, -4.191e-05, 5.273e-05, 0.0004534, -0.0009658,
      0.002868, 0.007338, -0.007639, -0.006662, -0.006714, -0.006683, -0.006624, -0.006683, -0.006714, -0.006662, -0.007639,
      0.007338, 0.002868, -0.0009658, 0.0004534, 5.273e-05, -4.191e-05, 0.0006139, -0.0006396, 0.0001386, -4.4e-05, 4.736e-06,
      3.301e-05, -3.984e-05, 6.661e-05, -7.496e-05, 9.825e-05, -0.0001108, 0.0001037, -0.0002244, 3.273e-05, -4.126e-05, 2.062e-05,
      -3.975e-05, 0.0002266, -3.541e-05, -7.238e-06, 5.139e-05, -8.273e-05, 8.886e-05, -0.0001157, 5.966e-05, -9.877e-06,
      -2.902e-05, -8.565e-06, 5.377e-05, -0.0009271, 0.000582, -0.0001179, -9.191e-05, 1.296e-05, 0.0007017, -0.001317, 8.738e-05,
      0.0003057, 0.0002471, 0.0001668, 3.345e-05, 0.0001668, 0.0002471, 0.0003057, 8.738e-05, -0.001317, 0.0007017, 1.296e-05,
      -9.191e-05, -0.0001179, 0.000582, -0.0009271, 5.377e-05, -8.565e-06, -2.902e-05, -9.877e-06, 5.966e-05, -0.0001157,
      8.886e-05, -8.273e-05, 5.139e-05, -7.238e-06, -3.541e-05, 0.0002266, -3.975e-05, 2.061e-05, 1.124e-05, -3.298e-05, -1.677e-06,
      -3.352e-05, -1.56e-05, 3.474e-05, -3.3e-05, 3.934e-05, -2.039e-05, 1.445e-05, 1.098e-05, 3.712e-05, -1.674e-05, 2.356e-05,
      1.939e-05, -0.0006499, 0.0003069, 3.826e-05, -5.153e-05, -5.184e-05, 0.0001175, 0.0001059, 3.854e-05, 2.919e-05, 2.199e-05,
      0.0003486, 2.199e-05, 2.919e-05, 3.854e-05, 0.0001059, 0.0001175, -5.184e-05, -5.153e-05, 3.826e-05, 0.0003069, -0.0006499,
      1.939e-05, 2.356e-05, -1.674e-05, 3.712e-05, 1.098e-05, 1.445e-05, -2.039e-05, 3.934e-05, -3.3e-05, 3.474e-05, -1.56e-05,
      -3.352e-05, -1.677e-06, -3.298e-05, 1.125e-05, -1.035e-05, -6.198e-05, 7.506e-05, -4.326e-05, 1.615e-05, 2.286e-05,
      -4.363e-05, -1.873e-05, 3.321e-05, -3.438e-05, 2.506e-07, -7.389e-05, 5.784e-05, -0.0001009, 6.983e-05, 1.353e-05, -0.0007794,
      3.631e-05, 4.261e-05, -0.0001038, -7.764e-05, -0.0007604, -0.0005921, -1.763e-05, -9.897e-05, -3.236e-05, -9.897e-05,
      -1.763e-05, -0.0005921, -0.0007604, -7.764e-05, -0.0001038, 4.261e-05, 3.631e-05, -0.0007794, 1.353e-05, 6.983e-05,
      -0.0001009, 5.784e-05, -7.389e-05, 2.506e-07, -3.438e-05, 3.321e-05, -1.873e-05, -4.363e-05, 2.286e-05, 1.615e-05, -4.326e-05,
      7.506e-05, -6.198e-05, -1.036e-05, 2.296e-05, 9.225e-06, 3.244e-05, -6.281e-07, -2.165e-05, 1.296e-05, 5.545e-05, -3.936e-05,
      1.644e-05, 3.481e-05, -3.771e-05, 0.0001288, -0.0001072, 0.0001258, -5.68e-05, 2.721e-05, 0.0001096, -8.502e-05, 8.712e-06,
      0.0001251, -2.553e-05, 7.623e-05, 0.001199, -8.241e-05, -2.412e-05, 0.00164, -2.412e-05, -8.241e-05, 0.001199, 7.623e-05,
      -2.553e-05, 0.0001251, 8.712e-06, -8.502e-05, 0.0001096, 2.721e-05, -5.68e-05, 0.0001258, -0.0001072, 0.0001288, -3.771e-05,
      3.481e-05, 1.644e-05, -3.936e-05, 5.545e-05, 1.296e-05, -2.165e-05, -6.28e-07, 3.244e-05, 9.226e-06, 2.297e-05, 1.933e-07,
      -3.059e-05, 2.407e-05, -1.165e-05, -1.403e-05, 1.227e-05, -2.1e-05, 3.629e-05, -8.636e-05, 0.000115, -0.0002158, 8.276e-05,
      -4.88e-05, 1.645e-05, -2.125e-05, -6.788e-06, 6.345e-06, -2.699e-05, 1.907e-05, -6.423e-05, 9.36e-05, -0.001468, 0.0001212,
      -0.00013, 6.031e-05, -1.04e-05, 6.031e-05, -0.00013, 0.0001212, -0.001468, 9.36e-05, -6.423e-05, 1.907e-05, -2.699e-05,
      6.345e-06, -6.788e-06, -2.125e-05, 1.645e-05, -4.88e-05, 8.276e-05, -0.0002158, 0.000115, -8.636e-05, 3.629e-05, -2.1e-05,
      1.227e-05, -1.403e-05, -1.165e-05, 2.406e-05, -3.058e-05, 1.899e-07]
