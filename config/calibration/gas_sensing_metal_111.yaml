# Calibration table of the turning-radius lookup: robot gas_sensing, substrate metal, 111 Hz square. Written by `calibrate` (docs/calibration.md).
format: footpad_robot/calibration_table/1
robot: gas_sensing
substrate: metal
frequency_hz: 111.0
waveform: square
min_speed_m_s: 0.0006
provenance:
  command: calibrate --robot gas_sensing --substrate metal --freq 111 --seconds 6 --jobs 1 --out config/calibration/gas_sensing_metal_111.yaml
  vpp: [100.0, 125.0, 150.0, 175.0, 200.0, 225.0, 250.0, 275.0, 300.0, 325.0, 350.0, 375.0, 400.0, 425.0, 450.0, 475.0, 500.0]
  bias_v: [-250.0, -240.0, -230.0, -220.0, -210.0, -200.0, -190.0, -180.0, -170.0, -160.0, -150.0, -140.0, -130.0, -120.0,
    -110.0, -100.0, -90.0, -80.0, -70.0, -60.0, -50.0, -40.0, -30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0,
    70.0, 80.0, 90.0, 100.0, 110.0, 120.0, 130.0, 140.0, 150.0, 160.0, 170.0, 180.0, 190.0, 200.0, 210.0, 220.0, 230.0, 240.0,
    250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 1
  run_time_s: 25.0
  fit: grid resolution (robot_control.lookup_fit.grid_fit_options)
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.00208243, curvature_1_m: 44.7023, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -240.0, speed_m_s: 0.00266057, curvature_1_m: 37.2404, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -230.0, speed_m_s: 0.00298569, curvature_1_m: 34.6433, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -220.0, speed_m_s: 0.00341103, curvature_1_m: 32.7888, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -210.0, speed_m_s: 0.0042301, curvature_1_m: 35.8245, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.00567378, curvature_1_m: 42.7205, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -190.0, speed_m_s: 0.00797714, curvature_1_m: 49.0129, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -180.0, speed_m_s: 0.0106371, curvature_1_m: 52.1784, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -170.0, speed_m_s: 0.0118885, curvature_1_m: 58.8585, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -160.0, speed_m_s: 0.0124538, curvature_1_m: 64.0763, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.0127231, curvature_1_m: 67.0624, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -140.0, speed_m_s: 0.012617, curvature_1_m: 69.4605, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -130.0, speed_m_s: 0.0121691, curvature_1_m: 72.0272, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -120.0, speed_m_s: 0.0114165, curvature_1_m: 75.3099, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -110.0, speed_m_s: 0.0103545, curvature_1_m: 80.7295, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0093175, curvature_1_m: 85.3617, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -90.0, speed_m_s: 0.0111605, curvature_1_m: 51.2739, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -80.0, speed_m_s: 0.0115603, curvature_1_m: 37.6432, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -70.0, speed_m_s: 0.0103738, curvature_1_m: 38.5942, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -60.0, speed_m_s: 0.00873539, curvature_1_m: 38.1588, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.00755486, curvature_1_m: 41.2148, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -40.0, speed_m_s: 0.0064615, curvature_1_m: 44.5909, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -30.0, speed_m_s: 0.00550562, curvature_1_m: 44.8993, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -20.0, speed_m_s: 0.00564022, curvature_1_m: 23.7235, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -10.0, speed_m_s: 0.00510362, curvature_1_m: 13.5426, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.00492322, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 10.0, speed_m_s: 0.00510362, curvature_1_m: -13.5426, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 20.0, speed_m_s: 0.00564022, curvature_1_m: -23.7235, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 30.0, speed_m_s: 0.00550562, curvature_1_m: -44.8993, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 40.0, speed_m_s: 0.0064615, curvature_1_m: -44.5909, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.00755486, curvature_1_m: -41.2148, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 60.0, speed_m_s: 0.00873539, curvature_1_m: -38.1588, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 70.0, speed_m_s: 0.0103738, curvature_1_m: -38.5942, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 80.0, speed_m_s: 0.0115603, curvature_1_m: -37.6432, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 90.0, speed_m_s: 0.0111605, curvature_1_m: -51.2739, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0093175, curvature_1_m: -85.3617, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 110.0, speed_m_s: 0.0103545, curvature_1_m: -80.7295, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 120.0, speed_m_s: 0.0114165, curvature_1_m: -75.3099, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 130.0, speed_m_s: 0.0121691, curvature_1_m: -72.0272, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 140.0, speed_m_s: 0.012617, curvature_1_m: -69.4605, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.0127231, curvature_1_m: -67.0624, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 160.0, speed_m_s: 0.0124538, curvature_1_m: -64.0763, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 170.0, speed_m_s: 0.0118885, curvature_1_m: -58.8585, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 180.0, speed_m_s: 0.0106371, curvature_1_m: -52.1784, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 190.0, speed_m_s: 0.00797714, curvature_1_m: -49.0129, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.00567378, curvature_1_m: -42.7205, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 210.0, speed_m_s: 0.0042301, curvature_1_m: -35.8245, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 220.0, speed_m_s: 0.00341103, curvature_1_m: -32.7888, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 230.0, speed_m_s: 0.00298569, curvature_1_m: -34.6433, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 240.0, speed_m_s: 0.00266057, curvature_1_m: -37.2404, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.00208243, curvature_1_m: -44.7023, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.00432035, curvature_1_m: 34.213, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -240.0, speed_m_s: 0.00502806, curvature_1_m: 37.307, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -230.0, speed_m_s: 0.00644218, curvature_1_m: 44.326, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -220.0, speed_m_s: 0.00857727, curvature_1_m: 51.173, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -210.0, speed_m_s: 0.0118432, curvature_1_m: 54.742, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.0142646, curvature_1_m: 59.6952, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -190.0, speed_m_s: 0.0152012, curvature_1_m: 68.9985, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -180.0, speed_m_s: 0.016012, curvature_1_m: 73.2108, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -170.0, speed_m_s: 0.0164067, curvature_1_m: 75.9875, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -160.0, speed_m_s: 0.0163803, curvature_1_m: 78.4023, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0159637, curvature_1_m: 80.9774, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -140.0, speed_m_s: 0.0150708, curvature_1_m: 85.4082, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -130.0, speed_m_s: 0.0140286, curvature_1_m: 89.5203, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -120.0, speed_m_s: 0.0129061, curvature_1_m: 93.2747, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -110.0, speed_m_s: 0.0137163, curvature_1_m: 66.3717, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0132695, curvature_1_m: 58.5651, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -90.0, speed_m_s: 0.0135753, curvature_1_m: 42.8388, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -80.0, speed_m_s: 0.0124442, curvature_1_m: 42.4636, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -70.0, speed_m_s: 0.0113911, curvature_1_m: 42.2196, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -60.0, speed_m_s: 0.00952469, curvature_1_m: 41.155, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.00849551, curvature_1_m: 42.5142, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -40.0, speed_m_s: 0.00756268, curvature_1_m: 43.4608, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -30.0, speed_m_s: 0.00902648, curvature_1_m: 22.3841, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -20.0, speed_m_s: 0.00818847, curvature_1_m: 17.4401, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -10.0, speed_m_s: 0.00767568, curvature_1_m: 9.63206, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.0075024, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 10.0, speed_m_s: 0.00767568, curvature_1_m: -9.63206, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 20.0, speed_m_s: 0.00818847, curvature_1_m: -17.4401, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 30.0, speed_m_s: 0.00902648, curvature_1_m: -22.3841, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 40.0, speed_m_s: 0.00756268, curvature_1_m: -43.4608, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.00849551, curvature_1_m: -42.5142, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 60.0, speed_m_s: 0.00952469, curvature_1_m: -41.155, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 70.0, speed_m_s: 0.0113911, curvature_1_m: -42.2196, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 80.0, speed_m_s: 0.0124442, curvature_1_m: -42.4636, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 90.0, speed_m_s: 0.0135753, curvature_1_m: -42.8388, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0132695, curvature_1_m: -58.5651, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 110.0, speed_m_s: 0.0137163, curvature_1_m: -66.3717, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 120.0, speed_m_s: 0.0129061, curvature_1_m: -93.2747, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 130.0, speed_m_s: 0.0140286, curvature_1_m: -89.5203, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 140.0, speed_m_s: 0.0150708, curvature_1_m: -85.4082, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0159637, curvature_1_m: -80.9774, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 160.0, speed_m_s: 0.0163803, curvature_1_m: -78.4023, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 170.0, speed_m_s: 0.0164067, curvature_1_m: -75.9875, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 180.0, speed_m_s: 0.016012, curvature_1_m: -73.2108, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 190.0, speed_m_s: 0.0152012, curvature_1_m: -68.9985, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.0142646, curvature_1_m: -59.6952, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 210.0, speed_m_s: 0.0118432, curvature_1_m: -54.742, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 220.0, speed_m_s: 0.00857727, curvature_1_m: -51.173, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 230.0, speed_m_s: 0.00644218, curvature_1_m: -44.326, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 240.0, speed_m_s: 0.00502806, curvature_1_m: -37.307, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.00432035, curvature_1_m: -34.213, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00839575, curvature_1_m: 52.884, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -240.0, speed_m_s: 0.0113938, curvature_1_m: 57.5113, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -230.0, speed_m_s: 0.0149104, curvature_1_m: 59.6924, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -220.0, speed_m_s: 0.0169687, curvature_1_m: 67.588, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -210.0, speed_m_s: 0.0182987, curvature_1_m: 75.8466, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.0194513, curvature_1_m: 79.7748, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -190.0, speed_m_s: 0.0201315, curvature_1_m: 82.5737, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -180.0, speed_m_s: 0.0203406, curvature_1_m: 85.0298, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -170.0, speed_m_s: 0.0200024, curvature_1_m: 88.3794, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -160.0, speed_m_s: 0.019286, curvature_1_m: 92.0414, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0183422, curvature_1_m: 95.2641, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -140.0, speed_m_s: 0.0172314, curvature_1_m: 98.187, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -130.0, speed_m_s: 0.0160168, curvature_1_m: 100.849, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -120.0, speed_m_s: 0.0159782, curvature_1_m: 73.9688, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -110.0, speed_m_s: 0.0152626, curvature_1_m: 66.9091, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0152944, curvature_1_m: 50.6189, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -90.0, speed_m_s: 0.0140763, curvature_1_m: 49.4833, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -80.0, speed_m_s: 0.0129843, curvature_1_m: 48.3748, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -70.0, speed_m_s: 0.0120318, curvature_1_m: 47.2167, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -60.0, speed_m_s: 0.0105147, curvature_1_m: 42.6817, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.00955329, curvature_1_m: 42.971, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -40.0, speed_m_s: 0.00872803, curvature_1_m: 42.2286, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -30.0, speed_m_s: 0.0080298, curvature_1_m: 38.8963, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -20.0, speed_m_s: 0.010711, curvature_1_m: 13.7301, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -10.0, speed_m_s: 0.0102416, curvature_1_m: 7.44317, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0100842, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 10.0, speed_m_s: 0.0102416, curvature_1_m: -7.44317, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 20.0, speed_m_s: 0.010711, curvature_1_m: -13.7301, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 30.0, speed_m_s: 0.0080298, curvature_1_m: -38.8963, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 40.0, speed_m_s: 0.00872803, curvature_1_m: -42.2286, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.00955329, curvature_1_m: -42.971, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 60.0, speed_m_s: 0.0105147, curvature_1_m: -42.6817, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 70.0, speed_m_s: 0.0120318, curvature_1_m: -47.2167, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 80.0, speed_m_s: 0.0129843, curvature_1_m: -48.3748, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 90.0, speed_m_s: 0.0140763, curvature_1_m: -49.4833, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0152944, curvature_1_m: -50.6189, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 110.0, speed_m_s: 0.0152626, curvature_1_m: -66.9091, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 120.0, speed_m_s: 0.0159782, curvature_1_m: -73.9688, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 130.0, speed_m_s: 0.0160168, curvature_1_m: -100.849, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 140.0, speed_m_s: 0.0172314, curvature_1_m: -98.187, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0183422, curvature_1_m: -95.2641, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 160.0, speed_m_s: 0.019286, curvature_1_m: -92.0414, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 170.0, speed_m_s: 0.0200024, curvature_1_m: -88.3794, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 180.0, speed_m_s: 0.0203406, curvature_1_m: -85.0298, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 190.0, speed_m_s: 0.0201315, curvature_1_m: -82.5737, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.0194513, curvature_1_m: -79.7748, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 210.0, speed_m_s: 0.0182987, curvature_1_m: -75.8466, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 220.0, speed_m_s: 0.0169687, curvature_1_m: -67.588, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 230.0, speed_m_s: 0.0149104, curvature_1_m: -59.6924, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 240.0, speed_m_s: 0.0113938, curvature_1_m: -57.5113, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00839575, curvature_1_m: -52.884, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.01723, curvature_1_m: 64.3222, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -240.0, speed_m_s: 0.0193562, curvature_1_m: 71.7602, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -230.0, speed_m_s: 0.0209314, curvature_1_m: 80.4262, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -220.0, speed_m_s: 0.0225485, curvature_1_m: 84.4614, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -210.0, speed_m_s: 0.0236898, curvature_1_m: 87.3388, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.024309, curvature_1_m: 89.8591, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -190.0, speed_m_s: 0.0242707, curvature_1_m: 93.4368, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -180.0, speed_m_s: 0.0238884, curvature_1_m: 96.4348, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -170.0, speed_m_s: 0.0231604, curvature_1_m: 99.0808, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -160.0, speed_m_s: 0.0221558, curvature_1_m: 101.487, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0209463, curvature_1_m: 103.717, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -140.0, speed_m_s: 0.019605, curvature_1_m: 105.773, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -130.0, speed_m_s: 0.0186582, curvature_1_m: 76.5772, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -120.0, speed_m_s: 0.0179281, curvature_1_m: 69.0474, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -110.0, speed_m_s: 0.0164838, curvature_1_m: 70.9783, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0163978, curvature_1_m: 54.1325, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -90.0, speed_m_s: 0.0147716, curvature_1_m: 54.8669, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -80.0, speed_m_s: 0.0136157, curvature_1_m: 53.5031, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -70.0, speed_m_s: 0.0127142, curvature_1_m: 51.534, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -60.0, speed_m_s: 0.011954, curvature_1_m: 49.9232, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0108647, curvature_1_m: 42.4815, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -40.0, speed_m_s: 0.0100069, curvature_1_m: 41.1094, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -30.0, speed_m_s: 0.00939533, curvature_1_m: 36.7308, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -20.0, speed_m_s: 0.00893633, curvature_1_m: 28.7926, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -10.0, speed_m_s: 0.00863332, curvature_1_m: 16.5746, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.00855106, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 10.0, speed_m_s: 0.00863332, curvature_1_m: -16.5746, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 20.0, speed_m_s: 0.00893633, curvature_1_m: -28.7926, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 30.0, speed_m_s: 0.00939533, curvature_1_m: -36.7308, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 40.0, speed_m_s: 0.0100069, curvature_1_m: -41.1094, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0108647, curvature_1_m: -42.4815, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 60.0, speed_m_s: 0.011954, curvature_1_m: -49.9232, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 70.0, speed_m_s: 0.0127142, curvature_1_m: -51.534, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 80.0, speed_m_s: 0.0136157, curvature_1_m: -53.5031, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 90.0, speed_m_s: 0.0147716, curvature_1_m: -54.8669, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0163978, curvature_1_m: -54.1325, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 110.0, speed_m_s: 0.0164838, curvature_1_m: -70.9783, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 120.0, speed_m_s: 0.0179281, curvature_1_m: -69.0474, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 130.0, speed_m_s: 0.0186582, curvature_1_m: -76.5772, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 140.0, speed_m_s: 0.019605, curvature_1_m: -105.773, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0209463, curvature_1_m: -103.717, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 160.0, speed_m_s: 0.0221558, curvature_1_m: -101.487, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 170.0, speed_m_s: 0.0231604, curvature_1_m: -99.0808, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 180.0, speed_m_s: 0.0238884, curvature_1_m: -96.4348, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 190.0, speed_m_s: 0.0242707, curvature_1_m: -93.4368, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.024309, curvature_1_m: -89.8591, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 210.0, speed_m_s: 0.0236898, curvature_1_m: -87.3388, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 220.0, speed_m_s: 0.0225485, curvature_1_m: -84.4614, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 230.0, speed_m_s: 0.0209314, curvature_1_m: -80.4262, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 240.0, speed_m_s: 0.0193562, curvature_1_m: -71.7602, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.01723, curvature_1_m: -64.3222, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.0229755, curvature_1_m: 83.186, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -240.0, speed_m_s: 0.0250196, curvature_1_m: 87.786, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -230.0, speed_m_s: 0.0267717, curvature_1_m: 90.7957, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -220.0, speed_m_s: 0.0279366, curvature_1_m: 93.6547, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -210.0, speed_m_s: 0.0284747, curvature_1_m: 96.8505, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0286127, curvature_1_m: 99.379, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -190.0, speed_m_s: 0.0282917, curvature_1_m: 101.588, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -180.0, speed_m_s: 0.0275709, curvature_1_m: 103.582, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -170.0, speed_m_s: 0.0265215, curvature_1_m: 105.428, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -160.0, speed_m_s: 0.0252178, curvature_1_m: 107.17, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0237379, curvature_1_m: 108.822, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -140.0, speed_m_s: 0.0214732, curvature_1_m: 86.6709, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -130.0, speed_m_s: 0.0205657, curvature_1_m: 68.6057, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -120.0, speed_m_s: 0.0195584, curvature_1_m: 70.4701, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -110.0, speed_m_s: 0.0191457, curvature_1_m: 53.0981, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0179746, curvature_1_m: 54.6231, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -90.0, speed_m_s: 0.016218, curvature_1_m: 55.5695, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -80.0, speed_m_s: 0.0146422, curvature_1_m: 56.2024, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -70.0, speed_m_s: 0.0134397, curvature_1_m: 55.318, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -60.0, speed_m_s: 0.0126914, curvature_1_m: 52.791, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0120991, curvature_1_m: 50.3189, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -40.0, speed_m_s: 0.011579, curvature_1_m: 47.0903, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -30.0, speed_m_s: 0.0113918, curvature_1_m: 33.291, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -20.0, speed_m_s: 0.0109888, curvature_1_m: 25.5183, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -10.0, speed_m_s: 0.0107504, curvature_1_m: 14.2539, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0106958, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 10.0, speed_m_s: 0.0107504, curvature_1_m: -14.2539, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 20.0, speed_m_s: 0.0109888, curvature_1_m: -25.5183, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 30.0, speed_m_s: 0.0113918, curvature_1_m: -33.291, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 40.0, speed_m_s: 0.011579, curvature_1_m: -47.0903, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0120991, curvature_1_m: -50.3189, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 60.0, speed_m_s: 0.0126914, curvature_1_m: -52.791, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 70.0, speed_m_s: 0.0134397, curvature_1_m: -55.318, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 80.0, speed_m_s: 0.0146422, curvature_1_m: -56.2024, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 90.0, speed_m_s: 0.016218, curvature_1_m: -55.5695, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0179746, curvature_1_m: -54.6231, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 110.0, speed_m_s: 0.0191457, curvature_1_m: -53.0981, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 120.0, speed_m_s: 0.0195584, curvature_1_m: -70.4701, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 130.0, speed_m_s: 0.0205657, curvature_1_m: -68.6057, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 140.0, speed_m_s: 0.0214732, curvature_1_m: -86.6709, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0237379, curvature_1_m: -108.822, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 160.0, speed_m_s: 0.0252178, curvature_1_m: -107.17, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 170.0, speed_m_s: 0.0265215, curvature_1_m: -105.428, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 180.0, speed_m_s: 0.0275709, curvature_1_m: -103.582, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 190.0, speed_m_s: 0.0282917, curvature_1_m: -101.588, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0286127, curvature_1_m: -99.379, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 210.0, speed_m_s: 0.0284747, curvature_1_m: -96.8505, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 220.0, speed_m_s: 0.0279366, curvature_1_m: -93.6547, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 230.0, speed_m_s: 0.0267717, curvature_1_m: -90.7957, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 240.0, speed_m_s: 0.0250196, curvature_1_m: -87.786, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.0229755, curvature_1_m: -83.186, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.0290213, curvature_1_m: 93.2794, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -240.0, speed_m_s: 0.0308795, curvature_1_m: 96.3744, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -230.0, speed_m_s: 0.0321874, curvature_1_m: 99.1979, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -220.0, speed_m_s: 0.0330448, curvature_1_m: 101.38, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -210.0, speed_m_s: 0.0333542, curvature_1_m: 103.258, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0331434, curvature_1_m: 104.941, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -190.0, speed_m_s: 0.0324743, curvature_1_m: 106.481, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -180.0, speed_m_s: 0.0314156, curvature_1_m: 107.923, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -170.0, speed_m_s: 0.0300441, curvature_1_m: 109.303, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -160.0, speed_m_s: 0.028442, curvature_1_m: 110.636, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0266995, curvature_1_m: 111.883, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -140.0, speed_m_s: 0.0231774, curvature_1_m: 78.6738, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -130.0, speed_m_s: 0.0222489, curvature_1_m: 68.9112, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -120.0, speed_m_s: 0.0212563, curvature_1_m: 70.0895, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -110.0, speed_m_s: 0.0207248, curvature_1_m: 51.9892, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0196838, curvature_1_m: 53.5067, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -90.0, speed_m_s: 0.0180996, curvature_1_m: 54.2906, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -80.0, speed_m_s: 0.0163833, curvature_1_m: 54.6595, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -70.0, speed_m_s: 0.0149219, curvature_1_m: 54.5563, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -60.0, speed_m_s: 0.0137105, curvature_1_m: 53.8976, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0128947, curvature_1_m: 51.699, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -40.0, speed_m_s: 0.0124453, curvature_1_m: 47.2171, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -30.0, speed_m_s: 0.012092, curvature_1_m: 40.676, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -20.0, speed_m_s: 0.0118329, curvature_1_m: 30.8627, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -10.0, speed_m_s: 0.0116917, curvature_1_m: 15.7069, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0116767, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 10.0, speed_m_s: 0.0116917, curvature_1_m: -15.7069, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 20.0, speed_m_s: 0.0118329, curvature_1_m: -30.8627, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 30.0, speed_m_s: 0.012092, curvature_1_m: -40.676, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 40.0, speed_m_s: 0.0124453, curvature_1_m: -47.2171, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0128947, curvature_1_m: -51.699, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 60.0, speed_m_s: 0.0137105, curvature_1_m: -53.8976, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 70.0, speed_m_s: 0.0149219, curvature_1_m: -54.5563, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 80.0, speed_m_s: 0.0163833, curvature_1_m: -54.6595, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 90.0, speed_m_s: 0.0180996, curvature_1_m: -54.2906, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0196838, curvature_1_m: -53.5067, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 110.0, speed_m_s: 0.0207248, curvature_1_m: -51.9892, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 120.0, speed_m_s: 0.0212563, curvature_1_m: -70.0895, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 130.0, speed_m_s: 0.0222489, curvature_1_m: -68.9112, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 140.0, speed_m_s: 0.0231774, curvature_1_m: -78.6738, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0266995, curvature_1_m: -111.883, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 160.0, speed_m_s: 0.028442, curvature_1_m: -110.636, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 170.0, speed_m_s: 0.0300441, curvature_1_m: -109.303, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 180.0, speed_m_s: 0.0314156, curvature_1_m: -107.923, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 190.0, speed_m_s: 0.0324743, curvature_1_m: -106.481, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0331434, curvature_1_m: -104.941, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 210.0, speed_m_s: 0.0333542, curvature_1_m: -103.258, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 220.0, speed_m_s: 0.0330448, curvature_1_m: -101.38, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 230.0, speed_m_s: 0.0321874, curvature_1_m: -99.1979, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 240.0, speed_m_s: 0.0308795, curvature_1_m: -96.3744, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.0290213, curvature_1_m: -93.2794, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0349319, curvature_1_m: 100.877, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -240.0, speed_m_s: 0.0366846, curvature_1_m: 102.785, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -230.0, speed_m_s: 0.0378524, curvature_1_m: 104.382, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -220.0, speed_m_s: 0.0383944, curvature_1_m: 105.822, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -210.0, speed_m_s: 0.0383604, curvature_1_m: 107.134, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.037804, curvature_1_m: 108.348, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -190.0, speed_m_s: 0.0367899, curvature_1_m: 109.496, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -180.0, speed_m_s: 0.0353954, curvature_1_m: 110.602, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -170.0, speed_m_s: 0.0337063, curvature_1_m: 111.679, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -160.0, speed_m_s: 0.0318138, curvature_1_m: 112.716, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0266066, curvature_1_m: 84.9327, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -140.0, speed_m_s: 0.0248332, curvature_1_m: 67.2714, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -130.0, speed_m_s: 0.0239978, curvature_1_m: 68.0104, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -120.0, speed_m_s: 0.0230293, curvature_1_m: 68.6, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -110.0, speed_m_s: 0.0223777, curvature_1_m: 49.9281, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0213575, curvature_1_m: 51.1842, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -90.0, speed_m_s: 0.0201993, curvature_1_m: 52.043, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -80.0, speed_m_s: 0.0184911, curvature_1_m: 52.0484, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -70.0, speed_m_s: 0.0169076, curvature_1_m: 51.5176, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -60.0, speed_m_s: 0.015575, curvature_1_m: 50.4037, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0144894, curvature_1_m: 48.6075, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -40.0, speed_m_s: 0.0136545, curvature_1_m: 45.336, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -30.0, speed_m_s: 0.0130856, curvature_1_m: 39.2441, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -20.0, speed_m_s: 0.0127888, curvature_1_m: 28.7346, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -10.0, speed_m_s: 0.0127032, curvature_1_m: 13.79, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0127096, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 10.0, speed_m_s: 0.0127032, curvature_1_m: -13.79, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 20.0, speed_m_s: 0.0127888, curvature_1_m: -28.7346, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 30.0, speed_m_s: 0.0130856, curvature_1_m: -39.2441, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 40.0, speed_m_s: 0.0136545, curvature_1_m: -45.336, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0144894, curvature_1_m: -48.6075, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 60.0, speed_m_s: 0.015575, curvature_1_m: -50.4037, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 70.0, speed_m_s: 0.0169076, curvature_1_m: -51.5176, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 80.0, speed_m_s: 0.0184911, curvature_1_m: -52.0484, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 90.0, speed_m_s: 0.0201993, curvature_1_m: -52.043, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0213575, curvature_1_m: -51.1842, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 110.0, speed_m_s: 0.0223777, curvature_1_m: -49.9281, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 120.0, speed_m_s: 0.0230293, curvature_1_m: -68.6, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 130.0, speed_m_s: 0.0239978, curvature_1_m: -68.0104, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 140.0, speed_m_s: 0.0248332, curvature_1_m: -67.2714, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0266066, curvature_1_m: -84.9327, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 160.0, speed_m_s: 0.0318138, curvature_1_m: -112.716, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 170.0, speed_m_s: 0.0337063, curvature_1_m: -111.679, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 180.0, speed_m_s: 0.0353954, curvature_1_m: -110.602, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 190.0, speed_m_s: 0.0367899, curvature_1_m: -109.496, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.037804, curvature_1_m: -108.348, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 210.0, speed_m_s: 0.0383604, curvature_1_m: -107.134, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 220.0, speed_m_s: 0.0383944, curvature_1_m: -105.822, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 230.0, speed_m_s: 0.0378524, curvature_1_m: -104.382, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 240.0, speed_m_s: 0.0366846, curvature_1_m: -102.785, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0349319, curvature_1_m: -100.877, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0412341, curvature_1_m: 105.196, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -240.0, speed_m_s: 0.0427598, curvature_1_m: 106.409, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -230.0, speed_m_s: 0.0436136, curvature_1_m: 107.53, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -220.0, speed_m_s: 0.0438342, curvature_1_m: 108.569, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -210.0, speed_m_s: 0.0434664, curvature_1_m: 109.545, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0425685, curvature_1_m: 110.475, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -190.0, speed_m_s: 0.0412149, curvature_1_m: 111.373, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -180.0, speed_m_s: 0.0394927, curvature_1_m: 112.247, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -170.0, speed_m_s: 0.0374966, curvature_1_m: 113.095, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -160.0, speed_m_s: 0.0353282, curvature_1_m: 113.884, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0282386, curvature_1_m: 76.7164, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -140.0, speed_m_s: 0.0267253, curvature_1_m: 65.8744, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -130.0, speed_m_s: 0.0258786, curvature_1_m: 66.2024, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -120.0, speed_m_s: 0.0249315, curvature_1_m: 66.2689, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -110.0, speed_m_s: 0.0241376, curvature_1_m: 47.2235, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0231179, curvature_1_m: 48.1716, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -90.0, speed_m_s: 0.0220117, curvature_1_m: 48.8544, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -80.0, speed_m_s: 0.0208066, curvature_1_m: 48.929, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -70.0, speed_m_s: 0.0192236, curvature_1_m: 47.9984, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -60.0, speed_m_s: 0.0177783, curvature_1_m: 46.3336, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0166073, curvature_1_m: 43.8522, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -40.0, speed_m_s: 0.015711, curvature_1_m: 39.9708, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -30.0, speed_m_s: 0.0150685, curvature_1_m: 33.686, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -20.0, speed_m_s: 0.014688, curvature_1_m: 23.3456, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -10.0, speed_m_s: 0.0145221, curvature_1_m: 11.5109, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0145022, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 10.0, speed_m_s: 0.0145221, curvature_1_m: -11.5109, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 20.0, speed_m_s: 0.014688, curvature_1_m: -23.3456, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 30.0, speed_m_s: 0.0150685, curvature_1_m: -33.686, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 40.0, speed_m_s: 0.015711, curvature_1_m: -39.9708, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0166073, curvature_1_m: -43.8522, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 60.0, speed_m_s: 0.0177783, curvature_1_m: -46.3336, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 70.0, speed_m_s: 0.0192236, curvature_1_m: -47.9984, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 80.0, speed_m_s: 0.0208066, curvature_1_m: -48.929, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 90.0, speed_m_s: 0.0220117, curvature_1_m: -48.8544, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0231179, curvature_1_m: -48.1716, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 110.0, speed_m_s: 0.0241376, curvature_1_m: -47.2235, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 120.0, speed_m_s: 0.0249315, curvature_1_m: -66.2689, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 130.0, speed_m_s: 0.0258786, curvature_1_m: -66.2024, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 140.0, speed_m_s: 0.0267253, curvature_1_m: -65.8744, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0282386, curvature_1_m: -76.7164, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 160.0, speed_m_s: 0.0353282, curvature_1_m: -113.884, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 170.0, speed_m_s: 0.0374966, curvature_1_m: -113.095, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 180.0, speed_m_s: 0.0394927, curvature_1_m: -112.247, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 190.0, speed_m_s: 0.0412149, curvature_1_m: -111.373, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0425685, curvature_1_m: -110.475, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 210.0, speed_m_s: 0.0434664, curvature_1_m: -109.545, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 220.0, speed_m_s: 0.0438342, curvature_1_m: -108.569, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 230.0, speed_m_s: 0.0436136, curvature_1_m: -107.53, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 240.0, speed_m_s: 0.0427598, curvature_1_m: -106.409, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0412341, curvature_1_m: -105.196, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0476232, curvature_1_m: 107.798, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -240.0, speed_m_s: 0.0488727, curvature_1_m: 108.674, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -230.0, speed_m_s: 0.0494335, curvature_1_m: 109.507, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -220.0, speed_m_s: 0.0493415, curvature_1_m: 110.302, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -210.0, speed_m_s: 0.0486463, curvature_1_m: 111.066, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0474155, curvature_1_m: 111.806, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -190.0, speed_m_s: 0.0457338, curvature_1_m: 112.524, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -180.0, speed_m_s: 0.0436979, curvature_1_m: 113.217, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -170.0, speed_m_s: 0.0414102, curvature_1_m: 113.869, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -160.0, speed_m_s: 0.0389839, curvature_1_m: 114.425, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0306717, curvature_1_m: 74.9814, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -140.0, speed_m_s: 0.0288066, curvature_1_m: 63.7456, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -130.0, speed_m_s: 0.0279681, curvature_1_m: 63.7309, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -120.0, speed_m_s: 0.0270448, curvature_1_m: 63.3777, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -110.0, speed_m_s: 0.0260418, curvature_1_m: 44.0884, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0250397, curvature_1_m: 44.6778, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -90.0, speed_m_s: 0.023902, curvature_1_m: 45.1771, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -80.0, speed_m_s: 0.0227592, curvature_1_m: 45.0951, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -70.0, speed_m_s: 0.0216215, curvature_1_m: 44.1846, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -60.0, speed_m_s: 0.0203349, curvature_1_m: 42.1355, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0191429, curvature_1_m: 38.936, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -40.0, speed_m_s: 0.0182633, curvature_1_m: 34.2828, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -30.0, speed_m_s: 0.017695, curvature_1_m: 27.3493, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -20.0, speed_m_s: 0.0173912, curvature_1_m: 18.598, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -10.0, speed_m_s: 0.0173013, curvature_1_m: 9.30513, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0173133, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 10.0, speed_m_s: 0.0173013, curvature_1_m: -9.30513, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 20.0, speed_m_s: 0.0173912, curvature_1_m: -18.598, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 30.0, speed_m_s: 0.017695, curvature_1_m: -27.3493, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 40.0, speed_m_s: 0.0182633, curvature_1_m: -34.2828, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0191429, curvature_1_m: -38.936, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 60.0, speed_m_s: 0.0203349, curvature_1_m: -42.1355, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 70.0, speed_m_s: 0.0216215, curvature_1_m: -44.1846, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 80.0, speed_m_s: 0.0227592, curvature_1_m: -45.0951, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 90.0, speed_m_s: 0.023902, curvature_1_m: -45.1771, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0250397, curvature_1_m: -44.6778, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 110.0, speed_m_s: 0.0260418, curvature_1_m: -44.0884, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 120.0, speed_m_s: 0.0270448, curvature_1_m: -63.3777, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 130.0, speed_m_s: 0.0279681, curvature_1_m: -63.7309, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 140.0, speed_m_s: 0.0288066, curvature_1_m: -63.7456, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0306717, curvature_1_m: -74.9814, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 160.0, speed_m_s: 0.0389839, curvature_1_m: -114.425, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 170.0, speed_m_s: 0.0414102, curvature_1_m: -113.869, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 180.0, speed_m_s: 0.0436979, curvature_1_m: -113.217, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 190.0, speed_m_s: 0.0457338, curvature_1_m: -112.524, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0474155, curvature_1_m: -111.806, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 210.0, speed_m_s: 0.0486463, curvature_1_m: -111.066, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 220.0, speed_m_s: 0.0493415, curvature_1_m: -110.302, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 230.0, speed_m_s: 0.0494335, curvature_1_m: -109.507, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 240.0, speed_m_s: 0.0488727, curvature_1_m: -108.674, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0476232, curvature_1_m: -107.798, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0540189, curvature_1_m: 109.449, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -240.0, speed_m_s: 0.0550093, curvature_1_m: 110.116, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -230.0, speed_m_s: 0.0552866, curvature_1_m: 110.768, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -220.0, speed_m_s: 0.0548907, curvature_1_m: 111.403, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -210.0, speed_m_s: 0.0538794, curvature_1_m: 112.02, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0523303, curvature_1_m: 112.618, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -190.0, speed_m_s: 0.0503375, curvature_1_m: 113.191, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -180.0, speed_m_s: 0.0480055, curvature_1_m: 113.724, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -170.0, speed_m_s: 0.0454445, curvature_1_m: 114.193, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -160.0, speed_m_s: 0.0378108, curvature_1_m: 90.41, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0334296, curvature_1_m: 73.0755, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -140.0, speed_m_s: 0.0311304, curvature_1_m: 61.1694, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -130.0, speed_m_s: 0.0303288, curvature_1_m: 60.8355, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -120.0, speed_m_s: 0.0294578, curvature_1_m: 60.1295, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -110.0, speed_m_s: 0.0281133, curvature_1_m: 40.7072, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0271681, curvature_1_m: 40.866, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -90.0, speed_m_s: 0.026022, curvature_1_m: 41.1155, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -80.0, speed_m_s: 0.024827, curvature_1_m: 40.9247, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -70.0, speed_m_s: 0.023723, curvature_1_m: 39.7993, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -60.0, speed_m_s: 0.0227829, curvature_1_m: 37.5356, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0219695, curvature_1_m: 33.9906, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -40.0, speed_m_s: 0.0212689, curvature_1_m: 28.7664, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -30.0, speed_m_s: 0.0207946, curvature_1_m: 22.396, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -20.0, speed_m_s: 0.0205925, curvature_1_m: 15.1739, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -10.0, speed_m_s: 0.0206154, curvature_1_m: 7.59444, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0206763, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 10.0, speed_m_s: 0.0206154, curvature_1_m: -7.59444, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 20.0, speed_m_s: 0.0205925, curvature_1_m: -15.1739, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 30.0, speed_m_s: 0.0207946, curvature_1_m: -22.396, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 40.0, speed_m_s: 0.0212689, curvature_1_m: -28.7664, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0219695, curvature_1_m: -33.9906, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 60.0, speed_m_s: 0.0227829, curvature_1_m: -37.5356, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 70.0, speed_m_s: 0.023723, curvature_1_m: -39.7993, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 80.0, speed_m_s: 0.024827, curvature_1_m: -40.9247, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 90.0, speed_m_s: 0.026022, curvature_1_m: -41.1155, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0271681, curvature_1_m: -40.866, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 110.0, speed_m_s: 0.0281133, curvature_1_m: -40.7072, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 120.0, speed_m_s: 0.0294578, curvature_1_m: -60.1295, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 130.0, speed_m_s: 0.0303288, curvature_1_m: -60.8355, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 140.0, speed_m_s: 0.0311304, curvature_1_m: -61.1694, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0334296, curvature_1_m: -73.0755, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 160.0, speed_m_s: 0.0378108, curvature_1_m: -90.41, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 170.0, speed_m_s: 0.0454445, curvature_1_m: -114.193, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 180.0, speed_m_s: 0.0480055, curvature_1_m: -113.724, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 190.0, speed_m_s: 0.0503375, curvature_1_m: -113.191, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0523303, curvature_1_m: -112.618, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 210.0, speed_m_s: 0.0538794, curvature_1_m: -112.02, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 220.0, speed_m_s: 0.0548907, curvature_1_m: -111.403, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 230.0, speed_m_s: 0.0552866, curvature_1_m: -110.768, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 240.0, speed_m_s: 0.0550093, curvature_1_m: -110.116, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0540189, curvature_1_m: -109.449, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0604012, curvature_1_m: 110.511, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -240.0, speed_m_s: 0.0611432, curvature_1_m: 111.043, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -230.0, speed_m_s: 0.0611479, curvature_1_m: 111.573, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -220.0, speed_m_s: 0.0604617, curvature_1_m: 112.093, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -210.0, speed_m_s: 0.0591511, curvature_1_m: 112.599, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0573031, curvature_1_m: 113.079, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -190.0, speed_m_s: 0.0550194, curvature_1_m: 113.52, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -180.0, speed_m_s: 0.052412, curvature_1_m: 113.903, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -170.0, speed_m_s: 0.0495969, curvature_1_m: 114.191, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -160.0, speed_m_s: 0.0418024, curvature_1_m: 85.371, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0368696, curvature_1_m: 70.8757, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -140.0, speed_m_s: 0.0337533, curvature_1_m: 58.4833, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -130.0, speed_m_s: 0.0330131, curvature_1_m: 57.8863, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -120.0, speed_m_s: 0.0322087, curvature_1_m: 56.9048, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -110.0, speed_m_s: 0.0313772, curvature_1_m: 55.5227, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.029521, curvature_1_m: 36.8893, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -90.0, speed_m_s: 0.0284479, curvature_1_m: 36.7426, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -80.0, speed_m_s: 0.0272591, curvature_1_m: 36.3293, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -70.0, speed_m_s: 0.026159, curvature_1_m: 35.0409, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -60.0, speed_m_s: 0.0252693, curvature_1_m: 32.5682, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0246244, curvature_1_m: 28.7241, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -40.0, speed_m_s: 0.0242251, curvature_1_m: 23.9848, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -30.0, speed_m_s: 0.0240322, curvature_1_m: 18.6771, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -20.0, speed_m_s: 0.0240623, curvature_1_m: 12.6681, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -10.0, speed_m_s: 0.0242368, curvature_1_m: 6.34494, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0243383, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 10.0, speed_m_s: 0.0242368, curvature_1_m: -6.34494, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 20.0, speed_m_s: 0.0240623, curvature_1_m: -12.6681, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 30.0, speed_m_s: 0.0240322, curvature_1_m: -18.6771, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 40.0, speed_m_s: 0.0242251, curvature_1_m: -23.9848, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0246244, curvature_1_m: -28.7241, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 60.0, speed_m_s: 0.0252693, curvature_1_m: -32.5682, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 70.0, speed_m_s: 0.026159, curvature_1_m: -35.0409, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 80.0, speed_m_s: 0.0272591, curvature_1_m: -36.3293, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 90.0, speed_m_s: 0.0284479, curvature_1_m: -36.7426, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.029521, curvature_1_m: -36.8893, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 110.0, speed_m_s: 0.0313772, curvature_1_m: -55.5227, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 120.0, speed_m_s: 0.0322087, curvature_1_m: -56.9048, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 130.0, speed_m_s: 0.0330131, curvature_1_m: -57.8863, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 140.0, speed_m_s: 0.0337533, curvature_1_m: -58.4833, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0368696, curvature_1_m: -70.8757, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 160.0, speed_m_s: 0.0418024, curvature_1_m: -85.371, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 170.0, speed_m_s: 0.0495969, curvature_1_m: -114.191, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 180.0, speed_m_s: 0.052412, curvature_1_m: -113.903, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 190.0, speed_m_s: 0.0550194, curvature_1_m: -113.52, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0573031, curvature_1_m: -113.079, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 210.0, speed_m_s: 0.0591511, curvature_1_m: -112.599, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 220.0, speed_m_s: 0.0604617, curvature_1_m: -112.093, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 230.0, speed_m_s: 0.0611479, curvature_1_m: -111.573, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 240.0, speed_m_s: 0.0611432, curvature_1_m: -111.043, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0604012, curvature_1_m: -110.511, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0667442, curvature_1_m: 111.196, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -240.0, speed_m_s: 0.0672501, curvature_1_m: 111.635, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -230.0, speed_m_s: 0.0669971, curvature_1_m: 112.075, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -220.0, speed_m_s: 0.0660393, curvature_1_m: 112.506, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -210.0, speed_m_s: 0.0644509, curvature_1_m: 112.915, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0623261, curvature_1_m: 113.288, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -190.0, speed_m_s: 0.0597744, curvature_1_m: 113.605, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -180.0, speed_m_s: 0.0569127, curvature_1_m: 113.84, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -170.0, speed_m_s: 0.0538636, curvature_1_m: 113.948, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -160.0, speed_m_s: 0.0466362, curvature_1_m: 83.2525, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0416785, curvature_1_m: 68.1816, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -140.0, speed_m_s: 0.0366214, curvature_1_m: 56.0283, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -130.0, speed_m_s: 0.0359435, curvature_1_m: 55.1865, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -120.0, speed_m_s: 0.0352119, curvature_1_m: 53.937, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -110.0, speed_m_s: 0.0344669, curvature_1_m: 52.2711, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0321339, curvature_1_m: 32.853, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -90.0, speed_m_s: 0.0312548, curvature_1_m: 32.1623, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -80.0, speed_m_s: 0.0302059, curvature_1_m: 31.3331, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -70.0, speed_m_s: 0.029169, curvature_1_m: 29.8331, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -60.0, speed_m_s: 0.0283406, curvature_1_m: 27.2011, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.027812, curvature_1_m: 23.4952, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -40.0, speed_m_s: 0.0274819, curvature_1_m: 19.717, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -30.0, speed_m_s: 0.027445, curvature_1_m: 15.1997, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -20.0, speed_m_s: 0.0276452, curvature_1_m: 10.2172, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -10.0, speed_m_s: 0.0278948, curvature_1_m: 5.08923, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.0279725, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 10.0, speed_m_s: 0.0278948, curvature_1_m: -5.08923, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 20.0, speed_m_s: 0.0276452, curvature_1_m: -10.2172, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 30.0, speed_m_s: 0.027445, curvature_1_m: -15.1997, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 40.0, speed_m_s: 0.0274819, curvature_1_m: -19.717, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.027812, curvature_1_m: -23.4952, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 60.0, speed_m_s: 0.0283406, curvature_1_m: -27.2011, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 70.0, speed_m_s: 0.029169, curvature_1_m: -29.8331, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 80.0, speed_m_s: 0.0302059, curvature_1_m: -31.3331, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 90.0, speed_m_s: 0.0312548, curvature_1_m: -32.1623, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0321339, curvature_1_m: -32.853, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 110.0, speed_m_s: 0.0344669, curvature_1_m: -52.2711, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 120.0, speed_m_s: 0.0352119, curvature_1_m: -53.937, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 130.0, speed_m_s: 0.0359435, curvature_1_m: -55.1865, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 140.0, speed_m_s: 0.0366214, curvature_1_m: -56.0283, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0416785, curvature_1_m: -68.1816, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 160.0, speed_m_s: 0.0466362, curvature_1_m: -83.2525, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 170.0, speed_m_s: 0.0538636, curvature_1_m: -113.948, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 180.0, speed_m_s: 0.0569127, curvature_1_m: -113.84, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 190.0, speed_m_s: 0.0597744, curvature_1_m: -113.605, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0623261, curvature_1_m: -113.288, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 210.0, speed_m_s: 0.0644509, curvature_1_m: -112.915, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 220.0, speed_m_s: 0.0660393, curvature_1_m: -112.506, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 230.0, speed_m_s: 0.0669971, curvature_1_m: -112.075, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 240.0, speed_m_s: 0.0672501, curvature_1_m: -111.635, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0667442, curvature_1_m: -111.196, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0730247, curvature_1_m: 111.632, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -240.0, speed_m_s: 0.0733104, curvature_1_m: 112.001, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -230.0, speed_m_s: 0.0728193, curvature_1_m: 112.368, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -220.0, speed_m_s: 0.0716121, curvature_1_m: 112.72, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -210.0, speed_m_s: 0.0697698, curvature_1_m: 113.041, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0673928, curvature_1_m: 113.312, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -190.0, speed_m_s: 0.064596, curvature_1_m: 113.506, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -180.0, speed_m_s: 0.0615017, curvature_1_m: 113.593, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -170.0, speed_m_s: 0.0582385, curvature_1_m: 113.521, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -160.0, speed_m_s: 0.0549626, curvature_1_m: 113.175, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0468791, curvature_1_m: 65.4075, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -140.0, speed_m_s: 0.0426004, curvature_1_m: 57.6945, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -130.0, speed_m_s: 0.0392458, curvature_1_m: 52.4334, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -120.0, speed_m_s: 0.0386579, curvature_1_m: 50.9382, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -110.0, speed_m_s: 0.0381058, curvature_1_m: 48.983, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0375833, curvature_1_m: 46.6018, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -90.0, speed_m_s: 0.0344694, curvature_1_m: 27.6367, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -80.0, speed_m_s: 0.0337207, curvature_1_m: 26.2138, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -70.0, speed_m_s: 0.0328971, curvature_1_m: 24.3361, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -60.0, speed_m_s: 0.0322561, curvature_1_m: 21.5166, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.031741, curvature_1_m: 18.904, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -40.0, speed_m_s: 0.0315181, curvature_1_m: 15.7093, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -30.0, speed_m_s: 0.0315578, curvature_1_m: 11.9995, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -20.0, speed_m_s: 0.0316794, curvature_1_m: 8.03764, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -10.0, speed_m_s: 0.0317017, curvature_1_m: 4.01989, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.031683, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 10.0, speed_m_s: 0.0317017, curvature_1_m: -4.01989, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 20.0, speed_m_s: 0.0316794, curvature_1_m: -8.03764, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 30.0, speed_m_s: 0.0315578, curvature_1_m: -11.9995, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 40.0, speed_m_s: 0.0315181, curvature_1_m: -15.7093, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.031741, curvature_1_m: -18.904, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 60.0, speed_m_s: 0.0322561, curvature_1_m: -21.5166, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 70.0, speed_m_s: 0.0328971, curvature_1_m: -24.3361, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 80.0, speed_m_s: 0.0337207, curvature_1_m: -26.2138, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 90.0, speed_m_s: 0.0344694, curvature_1_m: -27.6367, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0375833, curvature_1_m: -46.6018, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 110.0, speed_m_s: 0.0381058, curvature_1_m: -48.983, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 120.0, speed_m_s: 0.0386579, curvature_1_m: -50.9382, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 130.0, speed_m_s: 0.0392458, curvature_1_m: -52.4334, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 140.0, speed_m_s: 0.0426004, curvature_1_m: -57.6945, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0468791, curvature_1_m: -65.4075, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 160.0, speed_m_s: 0.0549626, curvature_1_m: -113.175, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 170.0, speed_m_s: 0.0582385, curvature_1_m: -113.521, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 180.0, speed_m_s: 0.0615017, curvature_1_m: -113.593, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 190.0, speed_m_s: 0.064596, curvature_1_m: -113.506, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0673928, curvature_1_m: -113.312, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 210.0, speed_m_s: 0.0697698, curvature_1_m: -113.041, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 220.0, speed_m_s: 0.0716121, curvature_1_m: -112.72, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 230.0, speed_m_s: 0.0728193, curvature_1_m: -112.368, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 240.0, speed_m_s: 0.0733104, curvature_1_m: -112.001, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0730247, curvature_1_m: -111.632, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0792243, curvature_1_m: 111.896, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -240.0, speed_m_s: 0.0793095, curvature_1_m: 112.206, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -230.0, speed_m_s: 0.0786031, curvature_1_m: 112.508, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -220.0, speed_m_s: 0.0771712, curvature_1_m: 112.787, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -210.0, speed_m_s: 0.0751, curvature_1_m: 113.023, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0724952, curvature_1_m: 113.193, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -190.0, speed_m_s: 0.069477, curvature_1_m: 113.266, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -180.0, speed_m_s: 0.0661728, curvature_1_m: 113.204, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -170.0, speed_m_s: 0.0627156, curvature_1_m: 112.95, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -160.0, speed_m_s: 0.0592675, curvature_1_m: 112.389, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0524044, curvature_1_m: 62.8756, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -140.0, speed_m_s: 0.0517558, curvature_1_m: 61.0891, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -130.0, speed_m_s: 0.0435277, curvature_1_m: 49.3216, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -120.0, speed_m_s: 0.0432972, curvature_1_m: 47.6294, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -110.0, speed_m_s: 0.0430488, curvature_1_m: 45.4893, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0428293, curvature_1_m: 42.9016, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -90.0, speed_m_s: 0.0426147, curvature_1_m: 39.9303, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -80.0, speed_m_s: 0.0374462, curvature_1_m: 21.618, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -70.0, speed_m_s: 0.0370881, curvature_1_m: 19.1314, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -60.0, speed_m_s: 0.0366308, curvature_1_m: 16.9944, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.0362059, curvature_1_m: 14.873, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -40.0, speed_m_s: 0.035923, curvature_1_m: 12.346, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -30.0, speed_m_s: 0.0357325, curvature_1_m: 9.48994, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -20.0, speed_m_s: 0.0355817, curvature_1_m: 6.41903, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -10.0, speed_m_s: 0.0354871, curvature_1_m: 3.22442, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.0354569, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 10.0, speed_m_s: 0.0354871, curvature_1_m: -3.22442, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 20.0, speed_m_s: 0.0355817, curvature_1_m: -6.41903, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 30.0, speed_m_s: 0.0357325, curvature_1_m: -9.48994, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 40.0, speed_m_s: 0.035923, curvature_1_m: -12.346, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.0362059, curvature_1_m: -14.873, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 60.0, speed_m_s: 0.0366308, curvature_1_m: -16.9944, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 70.0, speed_m_s: 0.0370881, curvature_1_m: -19.1314, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 80.0, speed_m_s: 0.0374462, curvature_1_m: -21.618, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 90.0, speed_m_s: 0.0426147, curvature_1_m: -39.9303, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0428293, curvature_1_m: -42.9016, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 110.0, speed_m_s: 0.0430488, curvature_1_m: -45.4893, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 120.0, speed_m_s: 0.0432972, curvature_1_m: -47.6294, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 130.0, speed_m_s: 0.0435277, curvature_1_m: -49.3216, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 140.0, speed_m_s: 0.0517558, curvature_1_m: -61.0891, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0524044, curvature_1_m: -62.8756, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 160.0, speed_m_s: 0.0592675, curvature_1_m: -112.389, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 170.0, speed_m_s: 0.0627156, curvature_1_m: -112.95, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 180.0, speed_m_s: 0.0661728, curvature_1_m: -113.204, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 190.0, speed_m_s: 0.069477, curvature_1_m: -113.266, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0724952, curvature_1_m: -113.193, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 210.0, speed_m_s: 0.0751, curvature_1_m: -113.023, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 220.0, speed_m_s: 0.0771712, curvature_1_m: -112.787, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 230.0, speed_m_s: 0.0786031, curvature_1_m: -112.508, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 240.0, speed_m_s: 0.0793095, curvature_1_m: -112.206, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0792243, curvature_1_m: -111.896, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0853289, curvature_1_m: 112.034, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -240.0, speed_m_s: 0.0852358, curvature_1_m: 112.291, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -230.0, speed_m_s: 0.0843387, curvature_1_m: 112.533, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -220.0, speed_m_s: 0.0827072, curvature_1_m: 112.741, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -210.0, speed_m_s: 0.0804324, curvature_1_m: 112.893, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0776253, curvature_1_m: 112.961, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -190.0, speed_m_s: 0.0744092, curvature_1_m: 112.911, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -180.0, speed_m_s: 0.0709157, curvature_1_m: 112.701, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -170.0, speed_m_s: 0.0672855, curvature_1_m: 112.266, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -160.0, speed_m_s: 0.0636813, curvature_1_m: 111.494, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0620249, curvature_1_m: 69.8298, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -140.0, speed_m_s: 0.0579091, curvature_1_m: 58.6723, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -130.0, speed_m_s: 0.0487721, curvature_1_m: 46.5072, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -120.0, speed_m_s: 0.0486295, curvature_1_m: 44.6345, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -110.0, speed_m_s: 0.0485517, curvature_1_m: 42.2723, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.0484816, curvature_1_m: 39.5028, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -90.0, speed_m_s: 0.0484793, curvature_1_m: 36.3609, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -80.0, speed_m_s: 0.0486323, curvature_1_m: 32.8505, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -70.0, speed_m_s: 0.0486938, curvature_1_m: 29.4311, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -60.0, speed_m_s: 0.0403727, curvature_1_m: 13.9943, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.0400417, curvature_1_m: 12.1444, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -40.0, speed_m_s: 0.0397664, curvature_1_m: 10.0458, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -30.0, speed_m_s: 0.0395585, curvature_1_m: 7.71695, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -20.0, speed_m_s: 0.0394228, curvature_1_m: 5.21219, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -10.0, speed_m_s: 0.0393477, curvature_1_m: 2.62153, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.0393196, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 10.0, speed_m_s: 0.0393477, curvature_1_m: -2.62153, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 20.0, speed_m_s: 0.0394228, curvature_1_m: -5.21219, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 30.0, speed_m_s: 0.0395585, curvature_1_m: -7.71695, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 40.0, speed_m_s: 0.0397664, curvature_1_m: -10.0458, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.0400417, curvature_1_m: -12.1444, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 60.0, speed_m_s: 0.0403727, curvature_1_m: -13.9943, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 70.0, speed_m_s: 0.0486938, curvature_1_m: -29.4311, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 80.0, speed_m_s: 0.0486323, curvature_1_m: -32.8505, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 90.0, speed_m_s: 0.0484793, curvature_1_m: -36.3609, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.0484816, curvature_1_m: -39.5028, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 110.0, speed_m_s: 0.0485517, curvature_1_m: -42.2723, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 120.0, speed_m_s: 0.0486295, curvature_1_m: -44.6345, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 130.0, speed_m_s: 0.0487721, curvature_1_m: -46.5072, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 140.0, speed_m_s: 0.0579091, curvature_1_m: -58.6723, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0620249, curvature_1_m: -69.8298, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 160.0, speed_m_s: 0.0636813, curvature_1_m: -111.494, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 170.0, speed_m_s: 0.0672855, curvature_1_m: -112.266, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 180.0, speed_m_s: 0.0709157, curvature_1_m: -112.701, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 190.0, speed_m_s: 0.0744092, curvature_1_m: -112.911, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0776253, curvature_1_m: -112.961, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 210.0, speed_m_s: 0.0804324, curvature_1_m: -112.893, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 220.0, speed_m_s: 0.0827072, curvature_1_m: -112.741, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 230.0, speed_m_s: 0.0843387, curvature_1_m: -112.533, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 240.0, speed_m_s: 0.0852358, curvature_1_m: -112.291, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0853289, curvature_1_m: -112.034, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0913282, curvature_1_m: 112.078, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -240.0, speed_m_s: 0.0910796, curvature_1_m: 112.284, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -230.0, speed_m_s: 0.0900165, curvature_1_m: 112.466, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -220.0, speed_m_s: 0.0882103, curvature_1_m: 112.604, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -210.0, speed_m_s: 0.085758, curvature_1_m: 112.672, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0827715, curvature_1_m: 112.638, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -190.0, speed_m_s: 0.0793818, curvature_1_m: 112.465, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -180.0, speed_m_s: 0.075722, curvature_1_m: 112.105, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -170.0, speed_m_s: 0.0719389, curvature_1_m: 111.49, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -160.0, speed_m_s: 0.0681964, curvature_1_m: 110.509, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0676936, curvature_1_m: 90.5582, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -140.0, speed_m_s: 0.0646251, curvature_1_m: 56.7428, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -130.0, speed_m_s: 0.0636024, curvature_1_m: 55.0635, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -120.0, speed_m_s: 0.0543086, curvature_1_m: 41.7816, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -110.0, speed_m_s: 0.0543418, curvature_1_m: 39.2936, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.0544588, curvature_1_m: 36.4125, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -90.0, speed_m_s: 0.0546829, curvature_1_m: 33.1716, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -80.0, speed_m_s: 0.0549708, curvature_1_m: 29.8082, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -70.0, speed_m_s: 0.0551118, curvature_1_m: 26.6008, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -60.0, speed_m_s: 0.0553398, curvature_1_m: 23.2089, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.0557094, curvature_1_m: 19.5368, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -40.0, speed_m_s: 0.0435962, curvature_1_m: 8.25192, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -30.0, speed_m_s: 0.0434565, curvature_1_m: 6.31236, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -20.0, speed_m_s: 0.0433787, curvature_1_m: 4.25906, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -10.0, speed_m_s: 0.0433035, curvature_1_m: 2.1459, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.043271, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 10.0, speed_m_s: 0.0433035, curvature_1_m: -2.1459, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 20.0, speed_m_s: 0.0433787, curvature_1_m: -4.25906, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 30.0, speed_m_s: 0.0434565, curvature_1_m: -6.31236, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 40.0, speed_m_s: 0.0435962, curvature_1_m: -8.25192, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.0557094, curvature_1_m: -19.5368, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 60.0, speed_m_s: 0.0553398, curvature_1_m: -23.2089, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 70.0, speed_m_s: 0.0551118, curvature_1_m: -26.6008, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 80.0, speed_m_s: 0.0549708, curvature_1_m: -29.8082, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 90.0, speed_m_s: 0.0546829, curvature_1_m: -33.1716, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.0544588, curvature_1_m: -36.4125, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 110.0, speed_m_s: 0.0543418, curvature_1_m: -39.2936, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 120.0, speed_m_s: 0.0543086, curvature_1_m: -41.7816, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 130.0, speed_m_s: 0.0636024, curvature_1_m: -55.0635, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 140.0, speed_m_s: 0.0646251, curvature_1_m: -56.7428, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0676936, curvature_1_m: -90.5582, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 160.0, speed_m_s: 0.0681964, curvature_1_m: -110.509, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 170.0, speed_m_s: 0.0719389, curvature_1_m: -111.49, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 180.0, speed_m_s: 0.075722, curvature_1_m: -112.105, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 190.0, speed_m_s: 0.0793818, curvature_1_m: -112.465, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0827715, curvature_1_m: -112.638, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 210.0, speed_m_s: 0.085758, curvature_1_m: -112.672, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 220.0, speed_m_s: 0.0882103, curvature_1_m: -112.604, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 230.0, speed_m_s: 0.0900165, curvature_1_m: -112.466, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 240.0, speed_m_s: 0.0910796, curvature_1_m: -112.284, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0913282, curvature_1_m: -112.078, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0972119, curvature_1_m: 112.046, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -240.0, speed_m_s: 0.0968314, curvature_1_m: 112.202, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -230.0, speed_m_s: 0.0956262, curvature_1_m: 112.324, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -220.0, speed_m_s: 0.0936711, curvature_1_m: 112.392, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -210.0, speed_m_s: 0.0910643, curvature_1_m: 112.375, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0879253, curvature_1_m: 112.238, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -190.0, speed_m_s: 0.0843832, curvature_1_m: 111.941, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -180.0, speed_m_s: 0.0805804, curvature_1_m: 111.43, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -170.0, speed_m_s: 0.0766649, curvature_1_m: 110.636, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -160.0, speed_m_s: 0.0728032, curvature_1_m: 109.45, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0691951, curvature_1_m: 107.688, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -140.0, speed_m_s: 0.0733247, curvature_1_m: 69.3932, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -130.0, speed_m_s: 0.0696706, curvature_1_m: 55.9195, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -120.0, speed_m_s: 0.0640994, curvature_1_m: 49.1152, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -110.0, speed_m_s: 0.0604902, curvature_1_m: 36.5485, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.0608267, curvature_1_m: 33.5811, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -90.0, speed_m_s: 0.0612751, curvature_1_m: 30.3782, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -80.0, speed_m_s: 0.0615175, curvature_1_m: 27.3536, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -70.0, speed_m_s: 0.0617758, curvature_1_m: 24.2403, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -60.0, speed_m_s: 0.0621975, curvature_1_m: 20.9052, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.0627529, curvature_1_m: 17.3168, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -40.0, speed_m_s: 0.0632845, curvature_1_m: 13.835, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -30.0, speed_m_s: 0.0637381, curvature_1_m: 10.3322, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -20.0, speed_m_s: 0.0642002, curvature_1_m: 6.83367, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -10.0, speed_m_s: 0.0645297, curvature_1_m: 3.40737, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.0646555, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 10.0, speed_m_s: 0.0645297, curvature_1_m: -3.40737, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 20.0, speed_m_s: 0.0642002, curvature_1_m: -6.83367, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 30.0, speed_m_s: 0.0637381, curvature_1_m: -10.3322, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 40.0, speed_m_s: 0.0632845, curvature_1_m: -13.835, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.0627529, curvature_1_m: -17.3168, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 60.0, speed_m_s: 0.0621975, curvature_1_m: -20.9052, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 70.0, speed_m_s: 0.0617758, curvature_1_m: -24.2403, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 80.0, speed_m_s: 0.0615175, curvature_1_m: -27.3536, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 90.0, speed_m_s: 0.0612751, curvature_1_m: -30.3782, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.0608267, curvature_1_m: -33.5811, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 110.0, speed_m_s: 0.0604902, curvature_1_m: -36.5485, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 120.0, speed_m_s: 0.0640994, curvature_1_m: -49.1152, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 130.0, speed_m_s: 0.0696706, curvature_1_m: -55.9195, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 140.0, speed_m_s: 0.0733247, curvature_1_m: -69.3932, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0691951, curvature_1_m: -107.688, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 160.0, speed_m_s: 0.0728032, curvature_1_m: -109.45, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 170.0, speed_m_s: 0.0766649, curvature_1_m: -110.636, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 180.0, speed_m_s: 0.0805804, curvature_1_m: -111.43, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 190.0, speed_m_s: 0.0843832, curvature_1_m: -111.941, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0879253, curvature_1_m: -112.238, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 210.0, speed_m_s: 0.0910643, curvature_1_m: -112.375, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 220.0, speed_m_s: 0.0936711, curvature_1_m: -112.392, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 230.0, speed_m_s: 0.0956262, curvature_1_m: -112.324, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 240.0, speed_m_s: 0.0968314, curvature_1_m: -112.202, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0972119, curvature_1_m: -112.046, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 6.6768, speed_m_s: 0.000687002}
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
    - [57.511309943607145, 57.511309943607145, 57.511309943607145, 57.511309943607145, 57.511309943607145, 57.511309943607145,
      57.511309943607145, 57.511309943607145, 57.511309943607145, 57.511309943607145, 57.511309943607145, 57.511309943607145,
      57.511309943607145, 57.511309943607145, 57.511309943607145, 57.511309943607145, 57.511309943607145, 39.84832006690453,
      39.84832006690453, 39.84832006690453, 39.84832006690453, 39.84832006690453, 39.84832006690453, 24.586918770048285, 14.551861773527868,
      1.3656631381309126e-11, -14.55186177365048, -24.586918769900343, -39.84832006689423, -39.84832006689423, -39.84832006689423,
      -39.84832006689423, -39.84832006689423, -39.84832006689423, -57.51130994361298, -57.51130994361298, -57.51130994361298,
      -57.51130994361298, -57.51130994361298, -57.51130994361298, -57.51130994361298, -57.51130994361298, -57.51130994361298,
      -57.51130994361298, -57.51130994361298, -57.51130994361298, -57.51130994361298, -57.51130994361298, -57.51130994361298,
      -57.51130994361298, -57.51130994361298]
    - [65.01387228977306, 65.01387228977306, 65.01387228977306, 65.01387228977306, 65.01387228977306, 65.01387228977306, 65.01387228977306,
      65.01387228977306, 65.01387228977306, 65.01387228977306, 65.01387228977306, 65.01387228977306, 65.01387228977306, 65.01387228977306,
      65.01387228977306, 65.01387228977306, 47.00530569131125, 40.141436066958676, 40.141436066958676, 40.141436066958676,
      40.141436066958676, 40.141436066958676, 24.88757227512916, 19.48485991988911, 16.401363944080877, -2.797630571649279e-09,
      -16.401363946322736, -19.484859912307673, -24.887572273343256, -40.14143606690454, -40.14143606690454, -40.14143606690454,
      -40.14143606690454, -40.14143606690454, -47.005305691215455, -65.0138722897875, -65.0138722897875, -65.0138722897875,
      -65.0138722897875, -65.0138722897875, -65.0138722897875, -65.0138722897875, -65.0138722897875, -65.0138722897875, -65.0138722897875,
      -65.0138722897875, -65.0138722897875, -65.0138722897875, -65.0138722897875, -65.0138722897875, -65.0138722897875]
    - [73.72305357181293, 73.72305357181293, 73.72305357181293, 73.72305357181293, 73.72305357181293, 73.72305357181293, 73.72305357181293,
      73.72305357181293, 73.72305357181293, 73.72305357181293, 73.72305357181293, 73.72305357181293, 73.72305357181293, 73.72305357181293,
      73.72305357181293, 63.589409485323344, 42.63109358527714, 42.63109358527714, 42.63109358527714, 42.63109358527714, 42.63109358527714,
      42.63109358527714, 31.078857097109562, 12.857119849413877, 6.01638376544598, 2.1034196606706246e-10, -6.016383759500506,
      -12.857119850223889, -31.078857101433712, -42.631093585366706, -42.631093585366706, -42.631093585366706, -42.631093585366706,
      -42.631093585366706, -42.631093585366706, -63.58940948512738, -73.72305357170667, -73.72305357170667, -73.72305357170667,
      -73.72305357170667, -73.72305357170667, -73.72305357170667, -73.72305357170667, -73.72305357170667, -73.72305357170667,
      -73.72305357170667, -73.72305357170667, -73.72305357170667, -73.72305357170667, -73.72305357170667, -73.72305357170667]
    - [84.0203336684243, 84.0203336684243, 84.0203336684243, 84.0203336684243, 84.0203336684243, 84.0203336684243, 84.0203336684243,
      84.0203336684243, 84.0203336684243, 84.0203336684243, 84.0203336684243, 84.0203336684243, 84.0203336684243, 80.02297802352777,
      74.16986371369191, 54.56318943653068, 50.79009971475705, 50.79009971475705, 49.86589898503222, 42.99579197731258, 42.94169056643878,
      42.94169056643878, 42.94169056643878, 23.80360987862808, 8.208615492878565, 1.0469562994330772e-09, -8.20861549362261,
      -23.80360991338255, -42.94169056631497, -42.94169056631497, -42.94169056631497, -42.99579197716837, -49.86589898506247,
      -50.7900997146661, -50.7900997146661, -54.563189436282485, -74.16986371426131, -80.02297802431312, -84.02033366850812,
      -84.02033366850812, -84.02033366850812, -84.02033366850812, -84.02033366850812, -84.02033366850812, -84.02033366850812,
      -84.02033366850812, -84.02033366850812, -84.02033366850812, -84.02033366850812, -84.02033366850812, -84.02033366850812]
    - [95.09757968575036, 95.09757968575036, 95.09757968575036, 95.09757968575036, 95.09757968575036, 95.09757968575036, 95.09757968575036,
      95.09757968575036, 95.09757968575036, 95.09757968575036, 95.09757968575036, 95.09757968575036, 84.32790005172284, 64.98235142594359,
      64.98235142594359, 55.882464086126106, 55.882464086126106, 55.882464086126106, 55.882464086126106, 55.06186967093463,
      44.65459626706212, 42.72687920393112, 35.25351383973445, 28.423011708634235, 19.19457100282049, 1.7264198959310306e-09,
      -19.19457101090996, -28.42301176123921, -35.25351382510607, -42.7268792040079, -44.65459626867552, -55.061869670487354,
      -55.882464086238286, -55.882464086238286, -55.882464086238286, -55.882464086238286, -64.98235142529211, -64.98235142529211,
      -84.3279000514597, -95.09757968567374, -95.09757968567374, -95.09757968567374, -95.09757968567374, -95.09757968567374,
      -95.09757968567374, -95.09757968567374, -95.09757968567374, -95.09757968567374, -95.09757968567374, -95.09757968567374,
      -95.09757968567374]
    - [103.14884024687916, 103.14884024687916, 103.14884024687916, 103.14884024687916, 103.14884024687916, 103.14884024687916,
      103.14884024687916, 103.14884024687916, 103.14884024687916, 103.14884024687916, 103.14884024687916, 103.14884024687916,
      69.65742872594214, 69.0827193352643, 56.24387336854841, 55.078406352453754, 55.078406352453754, 55.078406352453754,
      55.078406352453754, 55.078406352453754, 55.0661185152712, 52.97565218030922, 38.963835024930866, 29.268550044482645,
      14.90325051975027, 1.3956480415799888e-10, -14.903250511386648, -29.268550054082596, -38.963835022610056, -52.97565217985391,
      -55.066118514785884, -55.07840635248397, -55.07840635248397, -55.07840635248397, -55.07840635248397, -55.07840635248397,
      -56.24387335175985, -69.08271933219021, -69.65742872746284, -103.14884024672472, -103.14884024672472, -103.14884024672472,
      -103.14884024672472, -103.14884024672472, -103.14884024672472, -103.14884024672472, -103.14884024672472, -103.14884024672472,
      -103.14884024672472, -103.14884024672472, -103.14884024672472]
    - [106.81186028500099, 106.81186028500099, 106.81186028500099, 106.81186028500099, 106.81186028500099, 106.81186028500099,
      106.81186028500099, 106.81186028500099, 106.81186028500099, 106.81186028500099, 106.81186028500099, 69.75057383401989,
      69.16804343762374, 69.16804343762374, 53.42120918989921, 52.53042205372481, 52.53042205372481, 52.53042205372481, 52.53042205372481,
      52.53042205372481, 50.53455910703334, 47.05360653838283, 44.25488357661448, 35.391851360758665, 16.142147664875296,
      -1.3320544667294598e-09, -16.142147666240845, -35.39185135608494, -44.25488357684793, -47.05360653921238, -50.534559107051194,
      -52.53042205378662, -52.53042205378662, -52.53042205378662, -52.53042205378662, -52.53042205378662, -53.42120916812462,
      -69.168043438064, -69.168043438064, -69.75057383338711, -106.81186028507463, -106.81186028507463, -106.81186028507463,
      -106.81186028507463, -106.81186028507463, -106.81186028507463, -106.81186028507463, -106.81186028507463, -106.81186028507463,
      -106.81186028507463, -106.81186028507463]
    - [109.57947452216001, 109.57947452216001, 109.57947452216001, 109.57947452216001, 109.57947452216001, 109.57947452216001,
      109.57947452216001, 109.57947452216001, 109.57947452216001, 109.57947452216001, 109.03446694082368, 65.64370565979286,
      65.64370565979286, 65.64370565979286, 51.61546495927397, 48.97944981442136, 48.97944981442136, 48.97944981442136, 48.97944981442136,
      47.55397344806682, 45.357608024657274, 42.36803015499636, 36.35812853882227, 24.681163445992134, 11.426368920486844,
      7.344311825363548e-10, -11.426368920646865, -24.681163447202408, -36.35812853925047, -42.3680301545585, -45.35760802462906,
      -47.553973447998814, -48.97944981449713, -48.97944981449713, -48.97944981449713, -48.97944981449713, -51.61546494591394,
      -65.64370565985075, -65.64370565985075, -65.64370565985075, -109.03446694151054, -109.57947452215592, -109.57947452215592,
      -109.57947452215592, -109.57947452215592, -109.57947452215592, -109.57947452215592, -109.57947452215592, -109.57947452215592,
      -109.57947452215592, -109.57947452215592]
    - [111.34865550584365, 111.34865550584365, 111.34865550584365, 111.34865550584365, 111.34865550584365, 111.34865550584365,
      111.34865550584365, 111.34865550584365, 111.34865550584365, 111.34865550584365, 98.10616804324559, 63.95224741047018,
      63.95224741047018, 63.95224741047018, 51.611828465355856, 44.76488595683104, 44.76488595683104, 44.76488595683104, 44.76488595683104,
      43.130082906824136, 39.8894954262171, 35.49924417284659, 28.520617626875875, 19.22013484300755, 9.809419533689343, -2.042384039668832e-10,
      -9.80941953359551, -19.220134842711794, -28.520617626648864, -35.49924417293878, -39.889495426300506, -43.13008290679199,
      -44.76488595687125, -44.76488595687125, -44.76488595687125, -44.76488595687125, -51.611828462958705, -63.95224741051167,
      -63.95224741051167, -63.95224741051167, -98.10616804360694, -111.34865550584395, -111.34865550584395, -111.34865550584395,
      -111.34865550584395, -111.34865550584395, -111.34865550584395, -111.34865550584395, -111.34865550584395, -111.34865550584395,
      -111.34865550584395]
    - [111.95443404047178, 111.95443404047178, 111.95443404047178, 111.95443404047178, 111.95443404047178, 111.95443404047178,
      111.95443404047178, 111.95443404047178, 111.95443404047178, 111.95443404047178, 79.10044546863666, 63.20771806066743,
      60.62247223024126, 60.62247223024126, 57.42363952203618, 40.00914445641571, 40.00914445641571, 40.00914445641571, 40.00914445641571,
      37.89811037097976, 34.62165004302471, 29.01848168904197, 22.425895596816993, 15.201906410228041, 7.5525386743696075,
      3.0823343877273146e-11, -7.5525386743783045, -15.201906410307515, -22.425895596894392, -29.01848168903897, -34.62165004298912,
      -37.89811037097634, -40.00914445641867, -40.00914445641867, -40.00914445641867, -40.00914445641867, -57.423639523450774,
      -60.622472230342154, -60.622472230342154, -63.207718060548544, -79.10044546864708, -111.95443404047191, -111.95443404047191,
      -111.95443404047191, -111.95443404047191, -111.95443404047191, -111.95443404047191, -111.95443404047191, -111.95443404047191,
      -111.95443404047191, -111.95443404047191]
    - [112.54573139230267, 112.54573139230267, 112.54573139230267, 112.54573139230267, 112.54573139230267, 112.54573139230267,
      112.54573139230267, 112.54573139230267, 112.54573139230267, 112.54573139230267, 71.71870963350213, 61.87900043576629,
      56.78789584833548, 56.78789584833548, 56.78789584833548, 37.696349575142605, 34.708173889776866, 34.708173889776866,
      34.708173889776866, 31.832101876960692, 28.232157155937102, 23.650388073319156, 18.53002579256109, 12.58699577409736,
      6.278428935525042, -1.4210854715202004e-13, -6.2784289355257386, -12.586995774075135, -18.530025792535554, -23.650388073311774,
      -28.232157155947874, -31.8321018769674, -34.70817388977096, -34.70817388977096, -34.70817388977096, -37.69634957492681,
      -56.78789584820831, -56.78789584820831, -56.78789584820831, -61.879000435849534, -71.71870963351138, -112.54573139230267,
      -112.54573139230267, -112.54573139230267, -112.54573139230267, -112.54573139230267, -112.54573139230267, -112.54573139230267,
      -112.54573139230267, -112.54573139230267, -112.54573139230267]
    - [112.91172496356069, 112.91172496356069, 112.91172496356069, 112.91172496356069, 112.91172496356069, 112.91172496356069,
      112.91172496356069, 112.91172496356069, 112.91172496356069, 112.91172496356069, 81.6209754931862, 56.1416326240383,
      53.56622875442299, 53.56622875442299, 53.56622875442299, 48.367652923161245, 28.922086442938934, 28.922086442938934,
      28.922086442938934, 26.612797431703235, 21.54612453354138, 18.298321611932025, 14.341186406694014, 9.550035265277373,
      4.673117117958796, -8.881784197001252e-13, -4.673117117959443, -9.550035265283235, -14.341186406702526, -18.29832161193618,
      -21.54612453353881, -26.612797431699242, -28.92208644294302, -28.92208644294302, -28.92208644294302, -48.36765292305629,
      -53.56622875446143, -53.56622875446143, -53.56622875446143, -56.141632624067746, -81.6209754930943, -112.91172496356003,
      -112.91172496356003, -112.91172496356003, -112.91172496356003, -112.91172496356003, -112.91172496356003, -112.91172496356003,
      -112.91172496356003, -112.91172496356003, -112.91172496356003]
    - [113.09349203411769, 113.09349203411769, 113.09349203411769, 113.09349203411769, 113.09349203411769, 113.09349203411769,
      113.09349203411769, 113.09349203411769, 113.09349203411769, 113.09349203411769, 101.31229317429684, 59.692475829021674,
      56.52796146430303, 48.1489954644066, 48.1489954644066, 48.1489954644066, 42.01203572596226, 22.066322186486147, 18.126308519212714,
      18.126308519212714, 18.126308519212714, 14.794255374741624, 10.44050600888761, 7.105105869907874, 3.6706555768807334,
      7.389644451905042e-13, -3.670655576878744, -7.105105869905302, -10.440506008883816, -14.794255374739095, -18.126308519213126,
      -18.126308519213126, -18.126308519213126, -22.066322186483603, -42.01203572596225, -48.148995464407136, -48.148995464407136,
      -48.148995464407136, -56.52796146429279, -59.692475828923705, -101.3122931740879, -113.0934920341173, -113.0934920341173,
      -113.0934920341173, -113.0934920341173, -113.0934920341173, -113.0934920341173, -113.0934920341173, -113.0934920341173,
      -113.0934920341173, -113.0934920341173]
    - [112.73164991024728, 112.73164991024728, 112.73164991024728, 112.73164991024728, 112.73164991024728, 112.73164991024728,
      112.73164991024728, 112.73164991024728, 112.73164991024728, 112.73164991024728, 109.88126275849596, 62.97129431069975,
      50.053623983663414, 44.375069534889334, 44.375069534889334, 40.729704846496745, 40.729704846496745, 35.627261333526235,
      27.78736246647513, 11.218032486314328, 9.727919141231723, 9.727919141231723, 9.279027920513144, 5.737323864079386, 2.896462965304707,
      2.4158453015843406e-13, -2.8964629653048064, -5.737323864079741, -9.279027920514352, -9.727919141232036, -9.727919141232036,
      -11.218032486312438, -27.7873624664752, -35.627261333525695, -40.72970484650038, -40.72970484650038, -44.375069534885355,
      -44.375069534885355, -50.05362398367434, -62.971294310636054, -109.88126275831601, -112.73164991024909, -112.73164991024909,
      -112.73164991024909, -112.73164991024909, -112.73164991024909, -112.73164991024909, -112.73164991024909, -112.73164991024909,
      -112.73164991024909, -112.73164991024909]
    - [112.45704198444241, 112.45704198444241, 112.45704198444241, 112.45704198444241, 112.45704198444241, 112.45704198444241,
      112.45704198444241, 112.45704198444241, 112.45704198444241, 112.45704198444241, 112.45704198444241, 71.51123179397455,
      49.90694789429132, 44.26631475529279, 39.79347791644813, 38.65748755003095, 34.051809213445594, 32.62890175375212, 31.234145482396443,
      22.03256595593998, 21.394173239155613, 7.602226361191839, 5.636303331146635, 4.568745667678698, 2.054365709616178, 7.105427357601002e-13,
      -2.0543657096149843, -4.568745667676694, -5.636303331145541, -7.602226361191015, -21.394173239154725, -22.032565955938338,
      -31.234145482396272, -32.62890175375155, -34.05180921344261, -38.65748755002976, -39.79347791644855, -44.266314755288334,
      -49.90694789433635, -71.5112317939977, -112.45704198443995, -112.45704198443995, -112.45704198443995, -112.45704198443995,
      -112.45704198443995, -112.45704198443995, -112.45704198443995, -112.45704198443995, -112.45704198443995, -112.45704198443995,
      -112.45704198443995]
    - [112.36789288392485, 112.36789288392485, 112.36789288392485, 112.36789288392485, 112.36789288392485, 112.36789288392485,
      112.36789288392485, 112.29880633013877, 111.18059175726916, 111.18059175726916, 111.18059175726916, 82.50584436098642,
      56.94684777482642, 48.28096848850137, 37.39432394246954, 36.34907211657632, 32.26579151624189, 26.787588001912255, 26.787588001912255,
      26.787588001912255, 26.787588001912255, 10.060405560923542, 5.28231062243232, 4.5645476471001984, 2.2066999172475192,
      -7.034373084024992e-13, -2.206699917248862, -4.564547647101847, -5.282310622433627, -10.060405560924238, -26.787588001913818,
      -26.787588001913818, -26.787588001913818, -26.787588001913818, -32.26579151624384, -36.3490721165779, -37.394323942468574,
      -48.280968488509856, -56.94684777486013, -82.5058443610112, -111.18059175728438, -111.18059175728438, -111.18059175728438,
      -112.298806330138, -112.36789288392725, -112.36789288392725, -112.36789288392725, -112.36789288392725, -112.36789288392725,
      -112.36789288392725, -112.36789288392725]
    - [112.26668455859541, 112.26668455859541, 112.26668455859541, 112.26668455859541, 112.26668455859541, 112.26668455859541,
      112.23758494762465, 112.01926456582382, 110.92482187328447, 110.80796630846937, 110.80796630846937, 91.86464583870378,
      55.35212324269069, 55.35212324269069, 40.83133911363504, 32.66482104171467, 32.66482104171467, 27.78398589850648, 25.41997132572709,
      21.771388013194525, 18.156678382815485, 14.35688424871536, 10.767743942313274, 7.1005491951474795, 3.5427637338158178,
      1.8474111129762605e-13, -3.5427637338153914, -7.100549195147096, -10.76774394231279, -14.356884248714607, -18.15667838281498,
      -21.771388013193942, -25.419971325726443, -27.78398589850616, -32.66482104171425, -32.66482104171425, -40.83133911363422,
      -55.35212324269033, -55.35212324269033, -91.8646458387098, -110.80796630846908, -110.80796630846908, -110.92482187328443,
      -112.01926456582348, -112.2375849476245, -112.26668455859507, -112.26668455859507, -112.26668455859507, -112.26668455859507,
      -112.26668455859507, -112.26668455859507]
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
    - [0.002076583686156199, 0.002268287223120023, 0.0027401372040163595, 0.0029693552595087985, 0.003399279982889427, 0.004300565623112552,
      0.0058867089401379614, 0.008656232022202504, 0.011439630131996226, 0.012147676357510628, 0.012647890313617252, 0.01280802727770295,
      0.012485723611207387, 0.01191353732437802, 0.010885519824177304, 0.00960219292168387, 0.010663476297278505, 0.01200498950926878,
      0.010997939623249997, 0.008982208636831964, 0.007758763041594709, 0.0066523626536370145, 0.005444912918945888, 0.0058151539263816,
      0.005051240695369441, 0.004835791999740241, 0.00505124069536933, 0.005815153926381322, 0.00544491291894654, 0.00665236265363707,
      0.007758763041595118, 0.008982208636832245, 0.010997939623250186, 0.012004989509268753, 0.010663476297278433, 0.00960219292168357,
      0.010885519824177613, 0.011913537324377908, 0.012485723611207693, 0.012808027277702838, 0.012647890313617152, 0.012147676357510767,
      0.011439630131995785, 0.00865623202220249, 0.005886708940138063, 0.004300565623112238, 0.0033992799828896367, 0.0029693552595088366,
      0.0027401372040157545, 0.0022682872231204534, 0.002076583686155999]
    - [0.0022851259013786374, 0.0021169828301447016, 0.0023219117712182987, 0.003458650063762128, 0.0054899161073044805, 0.008104508052229209,
      0.010552619377658407, 0.012062729065999856, 0.01341048846722722, 0.014207939950609113, 0.014564688055935101, 0.014331822033808294,
      0.013333965791581793, 0.012241702533587357, 0.011994617498314382, 0.012004667443391504, 0.012442698149302562, 0.012418383516034586,
      0.011414810665380434, 0.009447272068761163, 0.008018519258310026, 0.007201337651402866, 0.007418858338145478, 0.007454407945600552,
      0.0064287358415021055, 0.00595965051616128, 0.0064287358415010985, 0.007454407945601045, 0.007418858338145869, 0.007201337651403754,
      0.00801851925831002, 0.009447272068761671, 0.011414810665380947, 0.012418383516034186, 0.012442698149303585, 0.012004667443392297,
      0.011994617498314942, 0.012241702533587575, 0.013333965791581701, 0.014331822033808145, 0.014564688055935136, 0.014207939950608772,
      0.013410488467226684, 0.012062729065999537, 0.010552619377658709, 0.008104508052228693, 0.005489916107304256, 0.0034586500637618046,
      0.002321911771217183, 0.0021169828301443893, 0.002285125901378665]
    - [0.004372854319287991, 0.004762863625047814, 0.005655482255239313, 0.008091486434909577, 0.010920835809974497, 0.013621620205225523,
      0.015643992121440676, 0.016528678990845643, 0.017101807229473517, 0.01718085193551614, 0.01683762359771591, 0.016109378637430578,
      0.01475762762791685, 0.013727612676752488, 0.013742053100878589, 0.01395856233126714, 0.013876319690730898, 0.01292299158869279,
      0.011970881520342529, 0.010051296671570155, 0.008681063416891387, 0.007845275602982541, 0.00819032112774797, 0.00879696614694487,
      0.008247151925719273, 0.007924688057985935, 0.008247151925718855, 0.008796966146945117, 0.008190321127747695, 0.007845275602982392,
      0.008681063416891233, 0.01005129667157032, 0.011970881520342544, 0.012922991588692796, 0.013876319690730736, 0.013958562331267311,
      0.013742053100878747, 0.013727612676752451, 0.014757627627916674, 0.01610937863743025, 0.016837623597715772, 0.017180851935516196,
      0.01710180722947373, 0.01652867899084552, 0.015643992121441058, 0.013621620205225355, 0.010920835809974399, 0.0080914864349093,
      0.0056554822552384995, 0.004762863625047415, 0.004372854319288152]
    - [0.01047840319382347, 0.011513596692257367, 0.013508066577272599, 0.016640379356658883, 0.018874000592053443, 0.020447615324834,
      0.021196127041046786, 0.021586340599294818, 0.021484913230237143, 0.020752665946329588, 0.01965706559038589, 0.018491765138408597,
      0.017249603729071566, 0.01668088978524971, 0.01604773677904751, 0.01576359544128393, 0.014819851052194207, 0.013303342391911057,
      0.012623953588327018, 0.011354501600770986, 0.010042886444621509, 0.008886194016950141, 0.008283378190699839, 0.00910799240359735,
      0.009507688938656876, 0.009510399167114042, 0.009507688938656396, 0.009107992403597262, 0.00828337819069987, 0.008886194016950195,
      0.010042886444621793, 0.011354501600771085, 0.012623953588327063, 0.01330334239191099, 0.0148198510521938, 0.015763595441283872,
      0.016047736779047382, 0.016680889785249658, 0.017249603729071843, 0.018491765138408795, 0.019657065590385804, 0.020752665946329893,
      0.021484913230236928, 0.0215863405992946, 0.021196127041046623, 0.020447615324834148, 0.01887400059205374, 0.016640379356658793,
      0.0135080665772722, 0.011513596692256938, 0.010478403193823118]
    - [0.01942450219016359, 0.020018772810906624, 0.02191133974987056, 0.02408966540344837, 0.02527335123309682, 0.026016348414540272,
      0.026270585033788617, 0.02589629164640559, 0.02519177986378523, 0.024119961102408122, 0.02302150150883685, 0.02153392492385982,
      0.020069880072218972, 0.01932649695629647, 0.018386171441615598, 0.017754360161477425, 0.015858997015477137, 0.014061695130215612,
      0.013113077861897625, 0.012529829136449103, 0.011762306563716171, 0.010845108788518843, 0.010137190460741068, 0.010091388095364414,
      0.01003882234341692, 0.009968944486509444, 0.01003882234341675, 0.010091388095364293, 0.010137190460741121, 0.010845108788518893,
      0.011762306563716038, 0.012529829136449353, 0.013113077861897754, 0.014061695130215403, 0.01585899701547693, 0.017754360161477502,
      0.01838617144161564, 0.019326496956296284, 0.020069880072218833, 0.021533924923860116, 0.02302150150883706, 0.024119961102408095,
      0.025191779863785284, 0.02589629164640579, 0.026270585033789113, 0.02601634841454037, 0.02527335123309693, 0.02408966540344858,
      0.021911339749870418, 0.020018772810906967, 0.01942450219016362]
    - [0.0266201573542103, 0.027348451548028695, 0.02857354105440428, 0.029977604327042846, 0.030973479222712073, 0.03125290461154902,
      0.03110932978736784, 0.030514932929087125, 0.02944999627437723, 0.02808511324701767, 0.02679687619507283, 0.02405638453830399,
      0.021917051257818895, 0.02092957748549453, 0.020301747595364135, 0.019754867148456794, 0.017910615741094323, 0.01591564997015415,
      0.014319100567666788, 0.013138001365470902, 0.012479640716178471, 0.012186794387578312, 0.011964876454534035, 0.011678070858989888,
      0.011396480857868693, 0.011340387808636013, 0.011396480857868993, 0.011678070858989675, 0.011964876454534047, 0.012186794387578173,
      0.012479640716177857, 0.013138001365470567, 0.014319100567666793, 0.01591564997015422, 0.017910615741094066, 0.019754867148457006,
      0.020301747595363948, 0.020929577485494257, 0.021917051257818777, 0.024056384538303895, 0.026796876195072702, 0.028085113247017547,
      0.0294499962743779, 0.030514932929087444, 0.031109329787367777, 0.03125290461154927, 0.030973479222711903, 0.02997760432704273,
      0.02857354105440444, 0.02734845154802878, 0.026620157354210052]
    - [0.03308705964252358, 0.034008129116737375, 0.035057309433805806, 0.03633784903914078, 0.03696865102241497, 0.03697191208579205,
      0.036380115535843534, 0.03531851412214823, 0.033748129338125786, 0.03218690815711543, 0.02967669328593179, 0.025362490416911354,
      0.02357007082260551, 0.0228039065366264, 0.022168481149794278, 0.021427752511027555, 0.020178165150520063, 0.0184781104435706,
      0.01659718180514097, 0.015139401609804853, 0.013958359786666688, 0.013057044432878315, 0.012461874729986335, 0.012180024313500667,
      0.012167583345298081, 0.012245908821761405, 0.01216758334529804, 0.012180024313500567, 0.012461874729986581, 0.013057044432878442,
      0.01395835978666651, 0.015139401609804776, 0.016597181805140845, 0.01847811044357065, 0.020178165150520292, 0.021427752511027763,
      0.02216848114979417, 0.022803906536626343, 0.023570070822605316, 0.025362490416911354, 0.02967669328593186, 0.03218690815711537,
      0.03374812933812596, 0.03531851412214838, 0.03638011553584352, 0.03697191208579166, 0.03696865102241496, 0.03633784903914111,
      0.03505730943380542, 0.034008129116737486, 0.03308705964252354]
    - [0.040295394231928267, 0.04103761195517376, 0.04199262612450422, 0.04296544208263889, 0.04313846728044595, 0.04268885569535251,
      0.0417123258757634, 0.040198318788165585, 0.038404268605892744, 0.03657703139082166, 0.03198203421099519, 0.026948530436541048,
      0.02581872437035051, 0.02505798401178781, 0.024220546113696666, 0.023323737423017746, 0.022157329417161937, 0.02107260368515048,
      0.019346573650923314, 0.017647062049786985, 0.016356621841314107, 0.01536391038452986, 0.014602408772066162, 0.01414468142371548,
      0.013939876047356265, 0.013922924122149991, 0.013939876047356338, 0.014144681423715501, 0.014602408772066209, 0.015363910384529835,
      0.01635662184131437, 0.017647062049787037, 0.01934657365092324, 0.021072603685150307, 0.022157329417162107, 0.02332373742301781,
      0.024220546113696586, 0.025057984011787406, 0.025818724370350498, 0.026948530436540923, 0.03198203421099505, 0.03657703139082146,
      0.038404268605892744, 0.04019831878816568, 0.04171232587576349, 0.04268885569535255, 0.04313846728044594, 0.04296544208263894,
      0.04199262612450427, 0.041037611955173775, 0.04029539423192839]
    - [0.04762962036916238, 0.04826159115063024, 0.04900074624652224, 0.04956074596506144, 0.049381055120327734, 0.04855806027382907,
      0.047181774945909784, 0.04524064137110655, 0.043199793503769984, 0.04030733773326891, 0.03395331247635406, 0.02915527482253736,
      0.028347425426035005, 0.027549791101848135, 0.026373886558450247, 0.025463609118740627, 0.024286055038048367, 0.023090849850911414,
      0.022078628646981922, 0.020725560264020844, 0.01926864759646867, 0.018220246032169148, 0.017592946975235255, 0.01725840997025617,
      0.01716081102898312, 0.017201482582296666, 0.017160811028982953, 0.017258409970256197, 0.01759294697523536, 0.018220246032169176,
      0.01926864759646883, 0.020725560264020726, 0.022078628646981523, 0.023090849850911293, 0.024286055038048374, 0.025463609118740665,
      0.02637388655845016, 0.027549791101848013, 0.028347425426035137, 0.029155274822537363, 0.03395331247635399, 0.040307337733268736,
      0.043199793503769894, 0.045240641371106165, 0.04718177494590988, 0.048558060273829015, 0.049381055120327595, 0.04956074596506162,
      0.04900074624652224, 0.04826159115063017, 0.047629620369162136]
    - [0.054933586101194046, 0.05547560406223005, 0.05600213328025973, 0.0562432921817974, 0.055693407554850395, 0.05448974666608726,
      0.05270237287371275, 0.05047300823819761, 0.04808667736679409, 0.04341168618884495, 0.036033491917659095, 0.031763013662788074,
      0.03095095144124776, 0.03038866628154671, 0.02903207199581434, 0.027807440818734618, 0.026798698033081166, 0.025455424410086337,
      0.024169840203749716, 0.023281286573300905, 0.022549016252031217, 0.0218231016160916, 0.021261383620537366, 0.021004355690000365,
      0.021062834213901135, 0.021179954627903095, 0.021062834213900837, 0.02100435569000035, 0.021261383620537515, 0.021823101616091484,
      0.02254901625203142, 0.023281286573300957, 0.0241698402037497, 0.025455424410086483, 0.02679869803308155, 0.027807440818734704,
      0.02903207199581448, 0.030388666281546697, 0.03095095144124757, 0.03176301366278796, 0.03603349191765892, 0.04341168618884504,
      0.04808667736679405, 0.05047300823819726, 0.052702372873712655, 0.05448974666608726, 0.055693407554850125, 0.05624329218179693,
      0.0560021332802599, 0.05547560406222972, 0.054933586101194254]
    - [0.06222698405830377, 0.06267480887659646, 0.06300312712178788, 0.0629177718656567, 0.06201878675060617, 0.06046499106344354,
      0.05832622757988346, 0.05575707596430596, 0.05304745415351356, 0.04808122938667887, 0.0407256401846456, 0.035542099454551744,
      0.0336158194375674, 0.03351282698724474, 0.03267674122099205, 0.030802342207255324, 0.029237737013203313, 0.028363944268801948,
      0.027172276642044895, 0.026025183925046574, 0.025321971104277044, 0.024973743834562384, 0.024844384463121497, 0.0249646985812001,
      0.025291263270147225, 0.025452590556307997, 0.025291263270147604, 0.02496469858119999, 0.02484438446312126, 0.024973743834562155,
      0.02532197110427727, 0.026025183925046227, 0.02717227664204509, 0.02836394426880204, 0.02923773701320362, 0.03080234220725554,
      0.03267674122099201, 0.03351282698724464, 0.03361581943756719, 0.035542099454551335, 0.04072564018464586, 0.04808122938667888,
      0.053047454153513654, 0.05575707596430593, 0.05832622757988342, 0.06046499106344331, 0.06201878675060613, 0.06291777186565643,
      0.06300312712178792, 0.06267480887659628, 0.06222698405830348]
    - [0.06946839398984972, 0.06982567176900877, 0.06997113606693106, 0.06958738831879228, 0.06836686429146902, 0.06648447417706445,
      0.06405107013037996, 0.06110734096141454, 0.058118323819858514, 0.05425650211212972, 0.04753107335371142, 0.040942936238265594,
      0.03723601549879293, 0.036556354763890075, 0.036274689620722875, 0.03498765884482075, 0.03298687886035416, 0.031471530762475566,
      0.030603188972887514, 0.029897818788127566, 0.02933079805447923, 0.0288740415814879, 0.028847827403701135, 0.029218801043803862,
      0.029508295675386955, 0.029526582724100747, 0.02950829567538708, 0.0292188010438038, 0.02884782740370125, 0.02887404158148801,
      0.029330798054479346, 0.02989781878812767, 0.03060318897288774, 0.031471530762475, 0.03298687886035401, 0.034987658844821176,
      0.036274689620723, 0.036556354763889916, 0.03723601549879273, 0.040942936238265365, 0.047531073353711505, 0.05425650211212981,
      0.05811832381985848, 0.06110734096141433, 0.06405107013037975, 0.06648447417706439, 0.06836686429146888, 0.06958738831879284,
      0.06997113606693156, 0.06982567176900892, 0.06946839398984979]
    - [0.07658134327841556, 0.07688417485810424, 0.0768163012695196, 0.07618475302963373, 0.07467859618005075, 0.0725041366766446,
      0.06978719194491621, 0.06659547842768607, 0.06318039977573409, 0.059908669382170716, 0.05498000209964858, 0.04887855892991791,
      0.043647743159545435, 0.04077327314968587, 0.040620535149944265, 0.04073028008832985, 0.03961923855705003, 0.037240785908726,
      0.03538295166244748, 0.03444263325423327, 0.034179689517964205, 0.03409571724064122, 0.03422275311410735, 0.0340589087310958,
      0.03388924420058246, 0.03381934863651314, 0.03388924420058253, 0.03405890873109542, 0.034222753114107586, 0.03409571724064116,
      0.03417968951796391, 0.03444263325423328, 0.035382951662447565, 0.037240785908725975, 0.03961923855704978, 0.040730280088329913,
      0.04062053514994406, 0.04077327314968544, 0.04364774315954541, 0.048878558929918006, 0.05498000209964842, 0.05990866938217088,
      0.06318039977573471, 0.06659547842768601, 0.06978719194491587, 0.07250413667664418, 0.07467859618005075, 0.0761847530296337,
      0.07681630126951984, 0.07688417485810406, 0.07658134327841563]
    - [0.0836519896568604, 0.08392506015092842, 0.0836764811156038, 0.08277628809005382, 0.08102772132156247, 0.0786050254124227,
      0.07560599044287547, 0.07223555469168308, 0.06848384101162922, 0.06471469221782442, 0.062038134917297705, 0.05874538772639665,
      0.05284133002615546, 0.047515913795527914, 0.04664531740675072, 0.04712504174844469, 0.0470528300347526, 0.046411818410883425,
      0.04478710372355518, 0.041919589691027596, 0.03957370990749694, 0.038323721640008516, 0.03841969817080937, 0.03830132512041164,
      0.03816531662011345, 0.03813529521239005, 0.03816531662011354, 0.038301325120411685, 0.03841969817080969, 0.03832372164000855,
      0.039573709907496826, 0.04191958969102804, 0.04478710372355556, 0.04641181841088363, 0.047052830034752614, 0.0471250417484451,
      0.04664531740675087, 0.0475159137955281, 0.05284133002615595, 0.05874538772639717, 0.06203813491729814, 0.06471469221782454,
      0.06848384101162901, 0.07223555469168338, 0.07560599044287598, 0.07860502541242259, 0.08102772132156255, 0.08277628809005409,
      0.08367648111560413, 0.08392506015092797, 0.08365198965686037]
    - [0.09047235737639805, 0.09051982857585555, 0.09035559031026656, 0.08923239815558101, 0.08725432904243269, 0.08462285461399902,
      0.0814011920107024, 0.07783672217588966, 0.07392896420240841, 0.06979267654462243, 0.06786887282149841, 0.0664771686768657,
      0.06161151745225342, 0.055594735225866214, 0.053151432058222904, 0.05334000670086716, 0.05361139561709907, 0.054250553904324504,
      0.05417006933650743, 0.05162042764043904, 0.04765986639039768, 0.043935943161982884, 0.04254019255795918, 0.042464463751036526,
      0.04259084768592112, 0.04262552068734187, 0.04259084768592135, 0.04246446375103639, 0.04254019255795936, 0.04393594316198331,
      0.04765986639039811, 0.05162042764043949, 0.05417006933650764, 0.05425055390432457, 0.05361139561709919, 0.05334000670086731,
      0.05315143205822278, 0.055594735225866145, 0.06161151745225383, 0.06647716867686605, 0.0678688728214984, 0.06979267654462257,
      0.07392896420240819, 0.07783672217588973, 0.0814011920107024, 0.08462285461399882, 0.08725432904243288, 0.08923239815558053,
      0.09035559031026646, 0.09051982857585535, 0.09047235737639757]
    - [0.0949842143562805, 0.0949511751076956, 0.09470572840537822, 0.09349812648245545, 0.09140341741230992, 0.08863868737807255,
      0.08530100792013329, 0.08157221207479408, 0.07753171540434702, 0.07340989157689705, 0.07119837377472275, 0.07058686217031147,
      0.06772152759161947, 0.06225346678708937, 0.05832107072541899, 0.057744147396915385, 0.05816876802343079, 0.05888297105307859,
      0.059415700968995566, 0.05841819234730551, 0.05582955477303661, 0.05273446075512208, 0.051107104506523726, 0.05096605740548486,
      0.05125003955825078, 0.05138456078682204, 0.05125003955825086, 0.05096605740548445, 0.05110710450652367, 0.05273446075512226,
      0.055829554773036506, 0.05841819234730487, 0.05941570096899486, 0.0588829710530783, 0.058168768023430836, 0.05774414739691541,
      0.05832107072541902, 0.06225346678708937, 0.06772152759161984, 0.07058686217031049, 0.07119837377472152, 0.07340989157689669,
      0.07753171540434678, 0.08157221207479386, 0.08530100792013301, 0.0886386873780726, 0.09140341741230977, 0.0934981264824552,
      0.09470572840537823, 0.09495117510769585, 0.09498421435628072]
    - [0.09722010625550481, 0.09741206541746238, 0.09687016556410906, 0.09565184042503597, 0.09349603690284097, 0.0906711127842345,
      0.08729588695695739, 0.08347824890122806, 0.07950755028691148, 0.07522447590991913, 0.07175058811432192, 0.07270124869150976,
      0.07277149288856445, 0.06697948367390151, 0.06103068885424671, 0.06041874560434391, 0.06124877618983894, 0.061441952582096566,
      0.061672808513226485, 0.062047928121290584, 0.06264103342015204, 0.06321990321684401, 0.06365860905795973, 0.06417501103166065,
      0.06454581584795471, 0.06469118344080074, 0.06454581584795471, 0.06417501103166062, 0.06365860905795988, 0.06321990321684424,
      0.06264103342015219, 0.06204792812129068, 0.061672808513226235, 0.061441952582096754, 0.06124877618983892, 0.06041874560434394,
      0.06103068885424742, 0.06697948367390229, 0.07277149288856379, 0.0727012486915075, 0.07175058811431997, 0.07522447590991899,
      0.07950755028691134, 0.08347824890122799, 0.0872958869569569, 0.09067111278423447, 0.09349603690284068, 0.09565184042503559,
      0.09687016556410907, 0.09741206541746184, 0.09722010625550455]
  residuals:
    curvature_1_m: [-12.81, -20.27, -22.87, -24.72, -21.69, -14.79, -8.498, -5.333, 1.347, 6.565, 9.551, 11.95, 14.52, 17.8,
      23.22, 28.04, 0.7556, -3.131, -1.254, -1.689, 1.366, 4.753, 8.614, -0.7385, 0.2388, 1.135e-11, -0.2388, 0.7385, -8.614,
      -4.753, -1.366, 1.689, 1.254, 3.131, -0.7556, -28.04, -23.22, -17.8, -14.52, -11.95, -9.551, -6.565, -1.347, 5.333,
      8.498, 14.79, 21.69, 24.72, 22.87, 20.27, 12.81, -37.56, -34.47, -27.45, -20.6, -17.03, -12.08, -2.777, 1.436, 4.212,
      6.627, 9.202, 13.65, 17.99, 22.39, -0.6073, 2.885, -2.086, -0.283, -0.08405, -0.6891, 0.7452, 4.666, -5.945, 0.5771,
      0.6016, 1.197e-10, -0.6016, -0.5771, 5.945, -4.666, -0.7452, 0.6891, 0.08405, 0.283, 2.086, -2.885, 0.6073, -22.39,
      -17.99, -13.65, -9.202, -6.627, -4.212, -1.436, 2.777, 12.08, 17.03, 20.6, 27.45, 34.47, 37.56, -28.61, -23.98, -21.8,
      -13.91, -5.647, -1.719, 1.08, 3.536, 6.886, 10.55, 13.8, 17.22, 22.14, -1.021, 0.7822, -3.67, 0.5339, 0.05797, 0.6465,
      -1.111, -0.003867, 0.4959, 3.997, -6.683, -1.143, -6.836e-10, 1.143, 6.683, -3.997, -0.4959, 0.003867, 1.111, -0.6465,
      -0.05797, -0.5339, 3.67, -0.7822, 1.021, -22.14, -17.22, -13.8, -10.55, -6.886, -3.536, -1.08, 1.719, 5.647, 13.91,
      21.8, 23.98, 28.61, -26.51, -19.07, -10.4, -6.366, -3.489, -0.9683, 2.609, 5.607, 8.253, 10.66, 13.15, 19.29, -0.6708,
      -0.8322, 8.459, -1.009, 1.09, -0.05043, -0.7264, 1.337, -2.056, -0.9858, 0.5477, 3.268, 3.006, -1.899e-10, -3.006, -3.268,
      -0.5477, 0.9858, 2.056, -1.337, 0.7264, 0.05043, -1.09, 1.009, -8.459, 0.8322, 0.6708, -19.29, -13.15, -10.66, -8.253,
      -5.607, -2.609, 0.9683, 3.489, 6.366, 10.4, 19.07, 26.51, -15.78, -11.18, -8.173, -5.314, -2.118, 0.4103, 2.619, 4.614,
      6.459, 8.235, 11.06, 0.3088, -3.648, 6.197, -5.407, -0.9358, 0.2449, 0.8912, 0.2148, -0.444, 0.7402, 1.839, -3.277,
      -1.938, -1.208, -6.067e-10, 1.208, 1.938, 3.277, -1.839, -0.7402, 0.444, -0.2148, -0.8912, -0.2449, 0.9358, 5.407, -6.197,
      3.648, -0.3088, -11.06, -8.235, -6.459, -4.614, -2.619, -0.4103, 2.118, 5.314, 8.173, 11.18, 15.78, -11.06, -7.962,
      -5.138, -2.956, -1.078, 0.6049, 2.145, 3.587, 4.968, 6.964, 16.94, -0.2573, -0.5815, 7.71, -3.207, -0.5866, 0.2475,
      0.6167, 0.5332, 0.2899, -0.3967, -0.7681, 0.8994, 1.404, 0.7068, -3.733e-10, -0.7068, -1.404, -0.8994, 0.7681, 0.3967,
      -0.2899, -0.5332, -0.6167, -0.2475, 0.5866, 3.207, -7.71, 0.5815, 0.2573, -16.94, -6.964, -4.968, -3.587, -2.145, -0.6049,
      1.078, 2.956, 5.138, 7.962, 11.06, -6.562, -4.653, -3.056, -1.616, -0.3047, 0.91, 2.058, 3.164, 4.251, 6.994, -1.262,
      -2.557, 0.2543, 7.859, -2.885, -0.4394, 0.4725, 0.4804, 0.1077, -0.1413, 0.1729, 0.2499, -0.3398, -0.5184, -0.5401,
      4.326e-10, 0.5401, 0.5184, 0.3398, -0.2499, -0.1729, 0.1413, -0.1077, -0.4804, -0.4725, 0.4394, 2.885, -7.859, -0.2543,
      2.557, 1.262, -6.994, -4.251, -3.164, -2.058, -0.91, 0.3047, 1.616, 3.056, 4.653, 6.562, -4.493, -3.28, -2.159, -1.119,
      -0.1437, 0.786, 1.684, 2.558, 3.59, 8.074, -6.245, -0.3669, 0.8887, 7.398, -3.434, -0.3306, 0.476, 0.5579, 0.07445,
      -0.06485, -0.0294, -0.1034, 0.1559, 0.08893, 0.1906, -1.488e-10, -0.1906, -0.08893, -0.1559, 0.1034, 0.0294, 0.06485,
      -0.07445, -0.5579, -0.476, 0.3306, 3.434, -7.398, -0.8887, 0.3669, 6.245, -8.074, -3.59, -2.558, -1.684, -0.786, 0.1437,
      1.119, 2.159, 3.28, 4.493, -3.357, -2.48, -1.648, -0.8531, -0.08899, 0.6508, 1.369, 2.062, 3.469, 13.39, -3.154, -0.5932,
      0.3039, 5.227, -5.219, -0.2815, 0.5024, 0.4296, 0.08966, -0.01764, -0.002147, 0.03762, -0.04455, -0.02907, -0.01765,
      2.098e-14, 0.01765, 0.02907, 0.04455, -0.03762, 0.002147, 0.01764, -0.08966, -0.4296, -0.5024, 0.2815, 5.219, -5.227,
      -0.3039, 0.5932, 3.154, -13.39, -3.469, -2.062, -1.369, -0.6508, 0.08899, 0.8531, 1.648, 2.48, 3.357, -2.428, -1.76,
      -1.109, -0.4741, 0.1437, 0.7416, 1.314, 1.848, 3.841, -3.031, 1.301, -1.115, -0.07059, 1.852, -8.541, -0.412, 0.5583,
      0.3935, -0.02567, -0.03662, 0.03982, -0.01264, -0.009388, -0.009335, -0.02799, 1.588e-11, 0.02799, 0.009335, 0.009388,
      0.01264, -0.03982, 0.03662, 0.02567, -0.3935, -0.5583, 0.412, 8.541, -1.852, 0.07059, 1.115, -1.301, 3.031, -3.841,
      -1.848, -1.314, -0.7416, -0.1437, 0.4741, 1.109, 1.76, 2.428, -1.871, -1.339, -0.8094, -0.2887, 0.2167, 0.6969, 1.138,
      1.521, 3.778, -3.75, 3.232, -1.359, 0.04657, -0.05547, 6.778, -1.577, 0.6051, 0.3455, -0.06629, 0.1029, -0.01572, -0.06095,
      0.02815, 0.03172, 0.02258, -5.515e-12, -0.02258, -0.03172, -0.02815, 0.06095, 0.01572, -0.1029, 0.06629, -0.3455, -0.6051,
      1.577, -6.778, 0.05547, -0.04657, 1.359, -3.232, 3.75, -3.778, -1.521, -1.138, -0.6969, -0.2167, 0.2887, 0.8094, 1.339,
      1.871, -1.569, -1.13, -0.6896, -0.2593, 0.15, 0.5232, 0.84, 1.075, 2.981, -7.922, 0.8805, -0.9132, 0.265, -0.5519, 2.616,
      -6.377, 0.09698, 0.3186, -0.2192, -0.08866, 0.03393, 0.1152, -0.0105, -0.03299, -0.01271, 2.78e-13, 0.01271, 0.03299,
      0.0105, -0.1152, -0.03393, 0.08866, 0.2192, -0.3186, -0.09698, 6.377, -2.616, 0.5519, -0.265, 0.9132, -0.8805, 7.922,
      -2.981, -1.075, -0.84, -0.5232, -0.15, 0.2593, 0.6896, 1.13, 1.569, -1.355, -0.9865, -0.6195, -0.2673, 0.05374, 0.3243,
      0.5191, 0.6057, 1.662, 14.66, -6.993, 0.9405, -0.4749, 0.04992, -0.339, 3.957, -4.621, 0.5711, 0.8836, -0.1332, -0.1847,
      -0.1033, 0.03583, 0.01974, 0.0006212, -5.115e-14, -0.0006212, -0.01974, -0.03583, 0.1033, 0.1847, 0.1332, -0.8836, -0.5711,
      4.621, -3.957, 0.339, -0.04992, 0.4749, -0.9405, 6.993, -14.66, -1.662, -0.6057, -0.5191, -0.3243, -0.05374, 0.2673,
      0.6195, 0.9865, 1.355, -1.041, -0.7307, -0.4282, -0.1491, 0.08696, 0.2562, 0.3294, 0.2672, 0.4808, 6.72, -16.23, 3.639,
      -1.008, 0.6838, -0.4843, -0.3444, 4.06, -4.918, -1.43, 0.9984, 0.452, -0.002243, -0.111, 0.01417, -0.008363, -4.845e-13,
      0.008363, -0.01417, 0.111, 0.002243, -0.452, -0.9984, 1.43, 4.918, -4.06, 0.3444, 0.4843, -0.6838, 1.008, -3.639, 16.23,
      -6.72, -0.4808, -0.2672, -0.3294, -0.2562, -0.08696, 0.1491, 0.4282, 0.7307, 1.041, -0.6351, -0.3783, -0.1367, 0.07137,
      0.2239, 0.2919, 0.2424, 0.03441, -0.2638, 2.331, -14.12, 0.8918, -1.203, 0.6246, 0.2607, -0.3162, -0.3934, 0.9845, 5.317,
      -1.761, -0.6806, 0.4861, 0.01677, -0.02278, 0.03103, -3.502e-13, -0.03103, 0.02278, -0.01677, -0.4861, 0.6806, 1.761,
      -5.317, -0.9845, 0.3934, 0.3162, -0.2607, -0.6246, 1.203, -0.8918, 14.12, -2.331, 0.2638, -0.03441, -0.2424, -0.2919,
      -0.2239, -0.07137, 0.1367, 0.3783, 0.6351, -0.3781, -0.1719, 0.01026, 0.1483, 0.2157, 0.1846, 0.05497, -0.0649, -0.5311,
      0.2936, 1.038, -6.039, 5.841, -1.031, 0.3397, -0.009258, 0.1419, -0.6274, -0.4776, 0.4052, 1.28, -1.056, 0.3538, -0.07875,
      -0.01401, -1.284e-13, 0.01401, 0.07875, -0.3538, 1.056, -1.28, -0.4052, 0.4776, 0.6274, -0.1419, 0.009258, -0.3397,
      1.031, -5.841, 6.039, -1.038, -0.2936, 0.5311, 0.0649, -0.05497, -0.1846, -0.2157, -0.1483, -0.01026, 0.1719, 0.3781,
      -0.2209, -0.06501, 0.05775, 0.1249, 0.1108, 0.01111, -0.06583, 0.1413, -0.221, -0.5315, 9.08, -2.844, 0.2347, 0.9563,
      -0.9915, 0.6744, -0.3358, 0.2012, -0.07826, -0.000743, -0.06438, 0.03165, 0.01333, 0.003541, 0.004106, -1.883e-13, -0.004106,
      -0.003541, -0.01333, -0.03165, 0.06438, 0.000743, 0.07826, -0.2012, 0.3358, -0.6744, 0.9915, -0.9563, -0.2347, 2.844,
      -9.08, 0.5315, 0.221, -0.1413, 0.06583, -0.01111, -0.1108, -0.1249, -0.05775, 0.06501, 0.2209]
    speed_m_s: [5.846e-06, 1.931e-05, 8.66e-06, 9.745e-06, 5.766e-06, 2.406e-06, -1.815e-05, 0.0001059, -1.037e-05, 2.484e-06,
      9.883e-08, 3.629e-06, -3.824e-06, 1.185e-05, 7.82e-06, -0.0007966, 2.01e-05, 6.144e-06, 1.128e-07, -1.143e-05, 7.523e-06,
      1.124e-05, -0.0001626, 3.333e-05, -1.988e-05, 1.562e-05, -1.988e-05, 3.333e-05, -0.0001626, 1.124e-05, 7.523e-06, -1.143e-05,
      1.128e-07, 6.144e-06, 2.01e-05, -0.0007966, 7.82e-06, 1.185e-05, -3.824e-06, 3.629e-06, 9.883e-08, 2.484e-06, -1.037e-05,
      0.0001059, -1.815e-05, 2.406e-06, 5.766e-06, 9.745e-06, 8.66e-06, 1.931e-05, 5.846e-06, 5.256e-06, -0.0004102, -0.0008539,
      -0.001015, -0.000123, 0.000302, -2.912e-05, -1.748e-05, -1.391e-05, -6.502e-06, 6.695e-06, 9.308e-06, -5.637e-06, -0.0005759,
      0.0002944, -0.0001868, 0.0003833, -2.264e-05, 0.0001226, -0.0001615, 2.492e-05, -0.000305, 0.001024, 1.93e-05, -9.274e-05,
      -1.403e-05, -9.274e-05, 1.93e-05, 0.001024, -0.000305, 2.492e-05, -0.0001615, 0.0001226, -2.264e-05, 0.0003833, -0.0001868,
      0.0002944, -0.0005759, -5.637e-06, 9.308e-06, 6.695e-06, -6.502e-06, -1.391e-05, -1.748e-05, -2.912e-05, 0.000302, -0.000123,
      -0.001015, -0.0008539, -0.0004102, 5.256e-06, -0.0007637, -0.0001563, 0.0007715, 0.0005282, 2.409e-05, -3.951e-05, 1.782e-05,
      5.95e-05, 2.269e-05, 7.499e-07, -7.611e-06, -3.523e-07, -0.0002723, 0.0002594, -0.0001445, 0.0002936, -1.263e-06, -2.454e-05,
      2.238e-05, -0.0002064, 9.646e-06, 1.423e-05, -0.0005479, 0.001714, 0.001134, 0.001018, 0.001134, 0.001714, -0.0005479,
      1.423e-05, 9.646e-06, -0.0002064, 2.238e-05, -2.454e-05, -1.263e-06, 0.0002936, -0.0001445, 0.0002594, -0.0002723, -3.523e-07,
      -7.611e-06, 7.499e-07, 2.269e-05, 5.95e-05, 1.782e-05, -3.951e-05, 2.409e-05, 0.0005282, 0.0007715, -0.0001563, -0.0007637,
      0.001207, 0.0008227, 3.017e-05, -2.874e-05, 1.957e-05, 9.024e-05, -1.121e-06, -3.009e-05, -8.745e-06, -6.42e-06, 1.028e-05,
      -8.506e-06, 2.891e-05, 1.819e-05, -0.000791, 2.588e-05, -0.0001309, 2.548e-05, 8.54e-06, 0.0001323, -1.825e-05, -1.978e-05,
      -0.0002027, -0.0008021, -0.001209, -0.001287, -0.001209, -0.0008021, -0.0002027, -1.978e-05, -1.825e-05, 0.0001323,
      8.54e-06, 2.548e-05, -0.0001309, 2.588e-05, -0.000791, 1.819e-05, 2.891e-05, -8.506e-06, 1.028e-05, -6.42e-06, -8.745e-06,
      -3.009e-05, -1.121e-06, 9.024e-05, 1.957e-05, -2.874e-05, 3.017e-05, 0.0008227, 0.001207, 4.842e-06, -1.166e-05, -3.107e-06,
      2.031e-05, -3.292e-05, -2.389e-05, -8.114e-06, 1.272e-05, 1.669e-05, -7.973e-05, 0.00012, -0.0003158, 2.32e-05, -0.0001856,
      8.158e-05, 7.199e-06, -1.679e-05, -1.081e-05, -8.472e-05, 4.273e-06, 9.786e-05, 0.0001457, 0.0003502, 0.0001268, 1.629e-05,
      1.23e-05, 1.629e-05, 0.0001268, 0.0003502, 0.0001457, 9.786e-05, 4.273e-06, -8.472e-05, -1.081e-05, -1.679e-05, 7.199e-06,
      8.158e-05, -0.0001856, 2.32e-05, -0.0003158, 0.00012, -7.973e-05, 1.669e-05, 1.272e-05, -8.114e-06, -2.389e-05, -3.292e-05,
      2.031e-05, -3.107e-06, -1.166e-05, 4.842e-06, -8.344e-07, 5.779e-06, -1.723e-05, -1.212e-05, 1.554e-05, 1.725e-05, -1.198e-06,
      9.589e-06, -2.663e-05, 3.023e-05, 0.0008329, -0.0002724, 0.0001505, -8.668e-05, 1.426e-05, -7.789e-06, 1.248e-05, 5.159e-06,
      2.964e-05, -5.845e-05, -9.189e-05, -1.508e-05, 1.876e-07, -3.538e-06, -2.553e-06, 7.994e-06, -2.553e-06, -3.538e-06,
      1.876e-07, -1.508e-05, -9.189e-05, -5.845e-05, 2.964e-05, 5.159e-06, 1.248e-05, -7.789e-06, 1.426e-05, -8.668e-05, 0.0001505,
      -0.0002724, 0.0008329, 3.023e-05, -2.663e-05, 9.589e-06, -1.198e-06, 1.725e-05, 1.554e-05, -1.212e-05, -1.723e-05, 5.779e-06,
      -8.344e-07, -9.735e-06, -2.402e-05, 2.251e-05, 4.037e-06, -4.644e-06, -8.007e-06, -3.174e-06, 1.122e-05, -4.336e-05,
      0.0005591, -0.001034, -0.0001123, 0.0002115, -2.992e-05, 3.383e-05, -3.422e-05, 0.000109, -4.394e-05, -5.649e-06, 2.955e-05,
      1.774e-05, -8.807e-06, -2.093e-05, -1.273e-05, -2.437e-06, -1.014e-06, -2.437e-06, -1.273e-05, -2.093e-05, -8.807e-06,
      1.774e-05, 2.955e-05, -5.649e-06, -4.394e-05, 0.000109, -3.422e-05, 3.383e-05, -2.992e-05, 0.0002115, -0.0001123, -0.001034,
      0.0005591, -4.336e-05, 1.122e-05, -3.174e-06, -8.007e-06, -4.644e-06, 4.037e-06, 2.251e-05, -2.402e-05, -9.735e-06,
      7.876e-06, 6.034e-06, -1.17e-07, -4.287e-06, 2.748e-06, -1.955e-06, 1.308e-05, -2.35e-05, 1.538e-05, 0.001443, -0.001149,
      -9.752e-07, 0.0001093, -3.239e-05, 2.86e-05, -1.868e-05, -7.44e-07, 7.068e-05, -1.703e-05, -2.169e-05, 5.0e-07, 1.398e-05,
      1.185e-05, 5.609e-06, -7.057e-06, -7.148e-06, -7.057e-06, 5.609e-06, 1.185e-05, 1.398e-05, 5.0e-07, -2.169e-05, -1.703e-05,
      7.068e-05, -7.44e-07, -1.868e-05, 2.86e-05, -3.239e-05, 0.0001093, -9.752e-07, -0.001149, 0.001443, 1.538e-05, -2.35e-05,
      1.308e-05, -1.955e-06, 2.748e-06, -4.287e-06, -1.17e-07, 6.034e-06, 7.876e-06, -1.417e-06, -3.809e-06, 2.73e-06, 1.285e-08,
      1.083e-06, -3.652e-06, 1.264e-05, -3.331e-05, 0.0004173, 0.002729, -0.0006059, 8.922e-06, 6.693e-06, -5.164e-06, 3.432e-06,
      8.45e-06, -1.337e-05, -1.321e-05, 3.265e-05, 7.9e-06, -1.814e-05, -1.363e-05, -3.617e-06, 1.809e-06, 5.55e-06, 9.786e-06,
      5.55e-06, 1.809e-06, -3.617e-06, -1.363e-05, -1.814e-05, 7.9e-06, 3.265e-05, -1.321e-05, -1.337e-05, 8.45e-06, 3.432e-06,
      -5.164e-06, 6.693e-06, 8.922e-06, -0.0006059, 0.002729, 0.0004173, -3.331e-05, 1.264e-05, -3.652e-06, 1.083e-06, 1.285e-08,
      2.73e-06, -3.809e-06, -1.417e-06, -5.258e-07, -2.939e-06, 3.425e-06, -1.045e-06, -7.66e-07, 1.445e-06, -3.619e-06, -1.245e-05,
      0.001035, -0.0009153, -9.355e-05, 2.5e-05, 4.012e-07, 1.034e-05, -0.0001613, 2.271e-05, 3.594e-06, -9.618e-06, -1.115e-05,
      6.66e-06, 2.678e-05, 8.071e-06, -4.61e-06, -8.841e-06, -8.268e-06, -4.761e-06, -8.268e-06, -8.841e-06, -4.61e-06, 8.071e-06,
      2.678e-05, 6.66e-06, -1.115e-05, -9.618e-06, 3.594e-06, 2.271e-05, -0.0001613, 1.034e-05, 4.012e-07, 2.5e-05, -9.355e-05,
      -0.0009153, 0.001035, -1.245e-05, -3.619e-06, 1.445e-06, -7.66e-07, -1.045e-06, 3.425e-06, -2.939e-06, -5.258e-07, 1.254e-06,
      -4.982e-07, 3.847e-06, 4.26e-08, 3.072e-07, 4.435e-06, -7.109e-06, -3.108e-06, 0.001184, -0.0006211, 1.43e-05, -9.856e-05,
      0.0001368, -2.841e-05, 0.0003442, -6.151e-05, 9.8e-05, -3.786e-06, -1.668e-05, -5.367e-06, -1.429e-05, 7.357e-06, 2.049e-05,
      1.881e-05, 1.209e-05, 1.272e-05, 1.209e-05, 1.881e-05, 2.049e-05, 7.357e-06, -1.429e-05, -5.367e-06, -1.668e-05, -3.786e-06,
      9.8e-05, -6.151e-05, 0.0003442, -2.841e-05, 0.0001368, -9.856e-05, 1.43e-05, -0.0006211, 0.001184, -3.108e-06, -7.109e-06,
      4.435e-06, 3.072e-07, 4.26e-08, 3.847e-06, -4.982e-07, 1.254e-06, -3.012e-06, -3.141e-06, -2.009e-07, -2.437e-06, -1.646e-06,
      -2.449e-06, 3.372e-06, -2.67e-05, 0.000705, -0.0008947, 0.0001318, -0.0008293, 0.0001763, 9.851e-06, 0.0001879, -0.000639,
      -1.259e-05, 0.0001087, 3.332e-05, -1.69e-05, 1.277e-06, -1.268e-05, -2.553e-05, -3.257e-05, -1.045e-05, -9.287e-06,
      -1.045e-05, -3.257e-05, -2.553e-05, -1.268e-05, 1.277e-06, -1.69e-05, 3.332e-05, 0.0001087, -1.259e-05, -0.000639, 0.0001879,
      9.851e-06, 0.0001763, -0.0008293, 0.0001318, -0.0008947, 0.000705, -2.67e-05, 3.372e-06, -2.449e-06, -1.646e-06, -2.437e-06,
      -2.009e-07, -3.141e-06, -3.012e-06, 3.406e-06, 4.589e-06, 5.257e-06, 1.76e-06, 4.102e-06, -8.083e-07, 1.458e-05, -2.425e-05,
      0.0001495, 0.001653, -0.0006877, -1.647e-05, -0.0004531, 2.597e-06, -0.0001079, 0.0003259, -0.001215, -0.0003556, -8.322e-06,
      9.099e-05, 5.452e-07, -1.48e-05, 7.193e-07, 4.082e-05, 1.484e-05, -2.29e-06, 1.484e-05, 4.082e-05, 7.193e-07, -1.48e-05,
      5.452e-07, 9.099e-05, -8.322e-06, -0.0003556, -0.001215, 0.0003259, -0.0001079, 2.597e-06, -0.0004531, -1.647e-05, -0.0006877,
      0.001653, 0.0001495, -2.425e-05, 1.458e-05, -8.083e-07, 4.102e-06, 1.76e-06, 5.257e-06, 4.589e-06, 3.406e-06, -4.664e-06,
      -7.441e-06, 1.337e-06, -3.779e-06, -1.579e-06, -3.859e-06, 6.498e-07, 1.257e-06, -5.361e-05, 0.000242, -0.002192, 0.002119,
      -0.001815, 1.339e-05, 1.712e-06, 7.484e-06, 0.0008081, -0.002809, -0.001532, -0.0005249, 2.956e-05, 0.0001868, 2.405e-05,
      -3.074e-05, -1.33e-05, 6.563e-08, -1.33e-05, -3.074e-05, 2.405e-05, 0.0001868, 2.956e-05, -0.0005249, -0.001532, -0.002809,
      0.0008081, 7.484e-06, 1.712e-06, 1.339e-05, -0.001815, 0.002119, -0.002192, 0.000242, -5.361e-05, 1.257e-06, 6.498e-07,
      -3.859e-06, -1.579e-06, -3.779e-06, 1.337e-06, -7.441e-06, -4.664e-06, -1.047e-05, -1.569e-05, -7.503e-06, -9.159e-06,
      -9.254e-06, -5.7e-06, -1.771e-05, 8.672e-06, -1.624e-05, -0.0006581, 0.0004454, 0.0005087, -0.003538, -0.0004946, 4.141e-05,
      -0.0001538, -3.967e-06, 0.0007737, 0.002394, -0.003476, -0.00143, -0.000173, 7.381e-05, 6.129e-05, 3.738e-05, 2.3e-05,
      3.738e-05, 6.129e-05, 7.381e-05, -0.000173, -0.00143, -0.003476, 0.002394, 0.0007737, -3.967e-06, -0.0001538, 4.141e-05,
      -0.0004946, -0.003538, 0.0005087, 0.0004454, -0.0006581, -1.624e-05, 8.672e-06, -1.771e-05, -5.7e-06, -9.254e-06, -9.159e-06,
      -7.503e-06, -1.569e-05, -1.047e-05, 1.576e-05, 3.484e-05, 1.281e-05, 1.442e-05, 1.461e-05, 1.713e-05, 5.553e-06, 3.016e-05,
      1.732e-05, -0.001011, 0.0001884, 2.719e-05, 0.003743, -0.001527, 1.817e-05, 0.0001185, -9.287e-06, 2.369e-06, 0.000826,
      0.00327, 0.006682, -0.002829, -0.001806, -0.001702, -0.001874, -0.001959, -0.001874, -0.001702, -0.001806, -0.002829,
      0.006682, 0.00327, 0.000826, 2.369e-06, -9.287e-06, 0.0001185, 1.817e-05, -0.001527, 0.003743, 2.719e-05, 0.0001884,
      -0.001011, 1.732e-05, 3.016e-05, 5.553e-06, 1.713e-05, 1.461e-05, 1.442e-05, 1.281e-05, 3.484e-05, 1.576e-05, -8.195e-06,
      -1.145e-05, -1.404e-06, -7.331e-06, -4.016e-06, -7.174e-06, 9.325e-07, -1.89e-05, 2.917e-05, -0.0003976, -0.003141,
      0.0007682, 2.267e-05, -0.0001193, -0.0004479, 3.086e-05, -1.572e-05, -1.137e-06, -1.181e-05, -8.639e-06, -2.461e-06,
      8.184e-06, 8.741e-06, 1.441e-05, 1.133e-05, 1.276e-05, 1.133e-05, 1.441e-05, 8.741e-06, 8.184e-06, -2.461e-06, -8.639e-06,
      -1.181e-05, -1.137e-06, -1.572e-05, 3.086e-05, -0.0004479, -0.0001193, 2.267e-05, 0.0007682, -0.003141, -0.0003976,
      2.917e-05, -1.89e-05, 9.325e-07, -7.174e-06, -4.016e-06, -7.331e-06, -1.404e-06, -1.145e-05, -8.195e-06]
