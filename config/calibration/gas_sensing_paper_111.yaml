# Calibration table of the turning-radius lookup: robot gas_sensing, substrate paper, 111 Hz square. Written by `calibrate` (docs/calibration.md).
format: footpad_robot/calibration_table/1
robot: gas_sensing
substrate: paper
frequency_hz: 111.0
waveform: square
min_speed_m_s: 0.0006
provenance:
  command: calibrate --robot gas_sensing --substrate paper --freq 111 --seconds 6 --jobs 1 --out config/calibration/gas_sensing_paper_111.yaml
  vpp: [100.0, 125.0, 150.0, 175.0, 200.0, 225.0, 250.0, 275.0, 300.0, 325.0, 350.0, 375.0, 400.0, 425.0, 450.0, 475.0, 500.0]
  bias_v: [-250.0, -240.0, -230.0, -220.0, -210.0, -200.0, -190.0, -180.0, -170.0, -160.0, -150.0, -140.0, -130.0, -120.0,
    -110.0, -100.0, -90.0, -80.0, -70.0, -60.0, -50.0, -40.0, -30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0,
    70.0, 80.0, 90.0, 100.0, 110.0, 120.0, 130.0, 140.0, 150.0, 160.0, 170.0, 180.0, 190.0, 200.0, 210.0, 220.0, 230.0, 240.0,
    250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 1
  run_time_s: 82.4
  fit: grid resolution (robot_control.lookup_fit.grid_fit_options)
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.000587997, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -240.0, speed_m_s: 0.000942241, curvature_1_m: 89.4575, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -230.0, speed_m_s: 0.00149097, curvature_1_m: 73.8408, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -220.0, speed_m_s: 0.00214235, curvature_1_m: 54.711, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -210.0, speed_m_s: 0.00277628, curvature_1_m: 44.7301, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.00322398, curvature_1_m: 38.9065, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -190.0, speed_m_s: 0.00333279, curvature_1_m: 38.2071, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -180.0, speed_m_s: 0.00403777, curvature_1_m: 41.8458, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -170.0, speed_m_s: 0.00588336, curvature_1_m: 51.7829, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -160.0, speed_m_s: 0.00934821, curvature_1_m: 54.5604, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.011551, curvature_1_m: 60.0125, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -140.0, speed_m_s: 0.0121378, curvature_1_m: 68.6894, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -130.0, speed_m_s: 0.0123478, curvature_1_m: 72.9926, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -120.0, speed_m_s: 0.0121259, curvature_1_m: 76.3331, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -110.0, speed_m_s: 0.0114861, curvature_1_m: 80.1688, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0104468, curvature_1_m: 86.0709, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -90.0, speed_m_s: 0.00939271, curvature_1_m: 90.9072, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -80.0, speed_m_s: 0.0112816, curvature_1_m: 54.773, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -70.0, speed_m_s: 0.011614, curvature_1_m: 40.0853, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -60.0, speed_m_s: 0.0104338, curvature_1_m: 39.9494, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.0089246, curvature_1_m: 37.8439, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -40.0, speed_m_s: 0.00775078, curvature_1_m: 39.0365, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -30.0, speed_m_s: 0.00670088, curvature_1_m: 39.4268, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -20.0, speed_m_s: 0.0058576, curvature_1_m: 34.7409, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -10.0, speed_m_s: 0.00613351, curvature_1_m: 13.2579, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.0059088, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 10.0, speed_m_s: 0.00613351, curvature_1_m: -13.2579, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 20.0, speed_m_s: 0.0058576, curvature_1_m: -34.7409, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 30.0, speed_m_s: 0.00670088, curvature_1_m: -39.4268, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 40.0, speed_m_s: 0.00775078, curvature_1_m: -39.0365, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.0089246, curvature_1_m: -37.8439, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 60.0, speed_m_s: 0.0104338, curvature_1_m: -39.9494, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 70.0, speed_m_s: 0.011614, curvature_1_m: -40.0853, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 80.0, speed_m_s: 0.0112816, curvature_1_m: -54.773, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 90.0, speed_m_s: 0.00939271, curvature_1_m: -90.9072, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0104468, curvature_1_m: -86.0709, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 110.0, speed_m_s: 0.0114861, curvature_1_m: -80.1688, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 120.0, speed_m_s: 0.0121259, curvature_1_m: -76.3331, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 130.0, speed_m_s: 0.0123478, curvature_1_m: -72.9926, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 140.0, speed_m_s: 0.0121378, curvature_1_m: -68.6894, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.011551, curvature_1_m: -60.0125, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 160.0, speed_m_s: 0.00934821, curvature_1_m: -54.5604, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 170.0, speed_m_s: 0.00588336, curvature_1_m: -51.7829, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 180.0, speed_m_s: 0.00403777, curvature_1_m: -41.8458, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 190.0, speed_m_s: 0.00333279, curvature_1_m: -38.2071, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.00322398, curvature_1_m: -38.9065, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 210.0, speed_m_s: 0.00277628, curvature_1_m: -44.7301, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 220.0, speed_m_s: 0.00214235, curvature_1_m: -54.711, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 230.0, speed_m_s: 0.00149097, curvature_1_m: -73.8408, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 240.0, speed_m_s: 0.000942241, curvature_1_m: -89.4575, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.000587997, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.00272786, curvature_1_m: 52.9842, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -240.0, speed_m_s: 0.00345767, curvature_1_m: 44.0454, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -230.0, speed_m_s: 0.00422014, curvature_1_m: 37.0082, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -220.0, speed_m_s: 0.00425954, curvature_1_m: 40.6241, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -210.0, speed_m_s: 0.00435932, curvature_1_m: 45.5742, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00548997, curvature_1_m: 54.6655, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -190.0, speed_m_s: 0.00862189, curvature_1_m: 59.8616, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -180.0, speed_m_s: 0.0121301, curvature_1_m: 61.4198, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -170.0, speed_m_s: 0.0141037, curvature_1_m: 68.8223, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -160.0, speed_m_s: 0.0151488, curvature_1_m: 77.7429, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0157631, curvature_1_m: 81.9185, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -140.0, speed_m_s: 0.0158685, curvature_1_m: 84.963, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -130.0, speed_m_s: 0.0153157, curvature_1_m: 89.5557, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -120.0, speed_m_s: 0.0144731, curvature_1_m: 93.6103, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -110.0, speed_m_s: 0.0133883, curvature_1_m: 97.4768, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0122371, curvature_1_m: 100.698, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -90.0, speed_m_s: 0.0138336, curvature_1_m: 61.4048, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -80.0, speed_m_s: 0.0141513, curvature_1_m: 44.9983, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -70.0, speed_m_s: 0.012913, curvature_1_m: 43.612, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -60.0, speed_m_s: 0.0118615, curvature_1_m: 42.0314, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0100628, curvature_1_m: 38.9758, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -40.0, speed_m_s: 0.00905521, curvature_1_m: 38.0924, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -30.0, speed_m_s: 0.00819944, curvature_1_m: 35.6951, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -20.0, speed_m_s: 0.00750594, curvature_1_m: 29.6858, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -10.0, speed_m_s: 0.00929108, curvature_1_m: 9.02519, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.00907033, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 10.0, speed_m_s: 0.00929108, curvature_1_m: -9.02519, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 20.0, speed_m_s: 0.00750594, curvature_1_m: -29.6858, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 30.0, speed_m_s: 0.00819944, curvature_1_m: -35.6951, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 40.0, speed_m_s: 0.00905521, curvature_1_m: -38.0924, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0100628, curvature_1_m: -38.9758, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 60.0, speed_m_s: 0.0118615, curvature_1_m: -42.0314, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 70.0, speed_m_s: 0.012913, curvature_1_m: -43.612, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 80.0, speed_m_s: 0.0141513, curvature_1_m: -44.9983, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 90.0, speed_m_s: 0.0138336, curvature_1_m: -61.4048, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0122371, curvature_1_m: -100.698, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 110.0, speed_m_s: 0.0133883, curvature_1_m: -97.4768, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 120.0, speed_m_s: 0.0144731, curvature_1_m: -93.6103, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 130.0, speed_m_s: 0.0153157, curvature_1_m: -89.5557, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 140.0, speed_m_s: 0.0158685, curvature_1_m: -84.963, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0157631, curvature_1_m: -81.9185, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 160.0, speed_m_s: 0.0151488, curvature_1_m: -77.7429, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 170.0, speed_m_s: 0.0141037, curvature_1_m: -68.8223, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 180.0, speed_m_s: 0.0121301, curvature_1_m: -61.4198, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 190.0, speed_m_s: 0.00862189, curvature_1_m: -59.8616, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00548997, curvature_1_m: -54.6655, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 210.0, speed_m_s: 0.00435932, curvature_1_m: -45.5742, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 220.0, speed_m_s: 0.00425954, curvature_1_m: -40.6241, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 230.0, speed_m_s: 0.00422014, curvature_1_m: -37.0082, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 240.0, speed_m_s: 0.00345767, curvature_1_m: -44.0454, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.00272786, curvature_1_m: -52.9842, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00520217, curvature_1_m: 40.939, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -240.0, speed_m_s: 0.00519255, curvature_1_m: 47.8139, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -230.0, speed_m_s: 0.00523378, curvature_1_m: 56.4349, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -220.0, speed_m_s: 0.00653272, curvature_1_m: 66.5003, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -210.0, speed_m_s: 0.0103308, curvature_1_m: 67.7166, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.0139702, curvature_1_m: 68.1705, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -190.0, speed_m_s: 0.0164368, curvature_1_m: 71.969, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -180.0, speed_m_s: 0.0175567, curvature_1_m: 83.8381, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -170.0, speed_m_s: 0.0189079, curvature_1_m: 88.1234, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -160.0, speed_m_s: 0.0195647, curvature_1_m: 91.3725, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0194465, curvature_1_m: 95.4991, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -140.0, speed_m_s: 0.0189453, curvature_1_m: 98.6798, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -130.0, speed_m_s: 0.01808, curvature_1_m: 101.496, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -120.0, speed_m_s: 0.0169569, curvature_1_m: 103.984, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -110.0, speed_m_s: 0.0156789, curvature_1_m: 106.271, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0157359, curvature_1_m: 76.7624, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -90.0, speed_m_s: 0.0150178, curvature_1_m: 68.9227, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -80.0, speed_m_s: 0.0150503, curvature_1_m: 51.0603, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -70.0, speed_m_s: 0.013848, curvature_1_m: 48.5621, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -60.0, speed_m_s: 0.0128467, curvature_1_m: 45.8217, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0120363, curvature_1_m: 42.8296, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -40.0, speed_m_s: 0.010557, curvature_1_m: 36.4919, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -30.0, speed_m_s: 0.00981398, curvature_1_m: 32.6987, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -20.0, speed_m_s: 0.0092391, curvature_1_m: 25.9574, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -10.0, speed_m_s: 0.00889628, curvature_1_m: 13.8694, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0087817, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 10.0, speed_m_s: 0.00889628, curvature_1_m: -13.8694, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 20.0, speed_m_s: 0.0092391, curvature_1_m: -25.9574, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 30.0, speed_m_s: 0.00981398, curvature_1_m: -32.6987, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 40.0, speed_m_s: 0.010557, curvature_1_m: -36.4919, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0120363, curvature_1_m: -42.8296, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 60.0, speed_m_s: 0.0128467, curvature_1_m: -45.8217, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 70.0, speed_m_s: 0.013848, curvature_1_m: -48.5621, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 80.0, speed_m_s: 0.0150503, curvature_1_m: -51.0603, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 90.0, speed_m_s: 0.0150178, curvature_1_m: -68.9227, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0157359, curvature_1_m: -76.7624, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 110.0, speed_m_s: 0.0156789, curvature_1_m: -106.271, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 120.0, speed_m_s: 0.0169569, curvature_1_m: -103.984, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 130.0, speed_m_s: 0.01808, curvature_1_m: -101.496, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 140.0, speed_m_s: 0.0189453, curvature_1_m: -98.6798, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0194465, curvature_1_m: -95.4991, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 160.0, speed_m_s: 0.0195647, curvature_1_m: -91.3725, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 170.0, speed_m_s: 0.0189079, curvature_1_m: -88.1234, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 180.0, speed_m_s: 0.0175567, curvature_1_m: -83.8381, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 190.0, speed_m_s: 0.0164368, curvature_1_m: -71.969, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.0139702, curvature_1_m: -68.1705, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 210.0, speed_m_s: 0.0103308, curvature_1_m: -67.7166, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 220.0, speed_m_s: 0.00653272, curvature_1_m: -66.5003, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 230.0, speed_m_s: 0.00523378, curvature_1_m: -56.4349, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 240.0, speed_m_s: 0.00519255, curvature_1_m: -47.8139, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00520217, curvature_1_m: -40.939, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00611564, curvature_1_m: 67.7282, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -240.0, speed_m_s: 0.00712016, curvature_1_m: 77.5472, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -230.0, speed_m_s: 0.0110627, curvature_1_m: 76.2539, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -220.0, speed_m_s: 0.0149672, curvature_1_m: 75.2198, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -210.0, speed_m_s: 0.0179726, curvature_1_m: 75.5936, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0193675, curvature_1_m: 86.2024, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -190.0, speed_m_s: 0.0211929, curvature_1_m: 92.1972, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -180.0, speed_m_s: 0.0226786, curvature_1_m: 96.0427, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -170.0, speed_m_s: 0.0234304, curvature_1_m: 99.2288, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -160.0, speed_m_s: 0.0236256, curvature_1_m: 101.539, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0232236, curvature_1_m: 103.698, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -140.0, speed_m_s: 0.0223079, curvature_1_m: 105.987, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -130.0, speed_m_s: 0.0210946, curvature_1_m: 107.92, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -120.0, speed_m_s: 0.0196744, curvature_1_m: 109.671, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -110.0, speed_m_s: 0.0185515, curvature_1_m: 84.6184, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0180002, curvature_1_m: 69.5214, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -90.0, speed_m_s: 0.0166934, curvature_1_m: 70.8098, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -80.0, speed_m_s: 0.0166008, curvature_1_m: 53.2909, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -70.0, speed_m_s: 0.0148957, curvature_1_m: 52.8015, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -60.0, speed_m_s: 0.0139243, curvature_1_m: 48.9646, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0131901, curvature_1_m: 44.6948, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -40.0, speed_m_s: 0.0126064, curvature_1_m: 40.2938, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -30.0, speed_m_s: 0.0121434, curvature_1_m: 35.0564, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -20.0, speed_m_s: 0.0111183, curvature_1_m: 23.1782, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -10.0, speed_m_s: 0.0108249, curvature_1_m: 11.9028, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0107336, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 10.0, speed_m_s: 0.0108249, curvature_1_m: -11.9028, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 20.0, speed_m_s: 0.0111183, curvature_1_m: -23.1782, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 30.0, speed_m_s: 0.0121434, curvature_1_m: -35.0564, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 40.0, speed_m_s: 0.0126064, curvature_1_m: -40.2938, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0131901, curvature_1_m: -44.6948, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 60.0, speed_m_s: 0.0139243, curvature_1_m: -48.9646, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 70.0, speed_m_s: 0.0148957, curvature_1_m: -52.8015, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 80.0, speed_m_s: 0.0166008, curvature_1_m: -53.2909, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 90.0, speed_m_s: 0.0166934, curvature_1_m: -70.8098, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0180002, curvature_1_m: -69.5214, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 110.0, speed_m_s: 0.0185515, curvature_1_m: -84.6184, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 120.0, speed_m_s: 0.0196744, curvature_1_m: -109.671, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 130.0, speed_m_s: 0.0210946, curvature_1_m: -107.92, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 140.0, speed_m_s: 0.0223079, curvature_1_m: -105.987, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0232236, curvature_1_m: -103.698, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 160.0, speed_m_s: 0.0236256, curvature_1_m: -101.539, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 170.0, speed_m_s: 0.0234304, curvature_1_m: -99.2288, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 180.0, speed_m_s: 0.0226786, curvature_1_m: -96.0427, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 190.0, speed_m_s: 0.0211929, curvature_1_m: -92.1972, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0193675, curvature_1_m: -86.2024, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 210.0, speed_m_s: 0.0179726, curvature_1_m: -75.5936, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 220.0, speed_m_s: 0.0149672, curvature_1_m: -75.2198, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 230.0, speed_m_s: 0.0110627, curvature_1_m: -76.2539, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 240.0, speed_m_s: 0.00712016, curvature_1_m: -77.5472, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00611564, curvature_1_m: -67.7282, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.010704, curvature_1_m: 87.0139, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -240.0, speed_m_s: 0.0152631, curvature_1_m: 82.6967, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -230.0, speed_m_s: 0.0184816, curvature_1_m: 82.0621, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -220.0, speed_m_s: 0.021447, curvature_1_m: 81.2027, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -210.0, speed_m_s: 0.0225783, curvature_1_m: 93.6136, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0245801, curvature_1_m: 99.1175, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -190.0, speed_m_s: 0.0266105, curvature_1_m: 101.324, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -180.0, speed_m_s: 0.0277521, curvature_1_m: 103.627, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -170.0, speed_m_s: 0.0282208, curvature_1_m: 105.124, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -160.0, speed_m_s: 0.0279221, curvature_1_m: 106.932, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0270636, curvature_1_m: 108.676, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -140.0, speed_m_s: 0.0258783, curvature_1_m: 109.945, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -130.0, speed_m_s: 0.0243514, curvature_1_m: 111.258, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -120.0, speed_m_s: 0.0226625, curvature_1_m: 112.37, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -110.0, speed_m_s: 0.0206272, curvature_1_m: 79.6635, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0198885, curvature_1_m: 69.5044, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -90.0, speed_m_s: 0.0187422, curvature_1_m: 70.1688, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -80.0, speed_m_s: 0.0184357, curvature_1_m: 52.0701, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -70.0, speed_m_s: 0.0169294, curvature_1_m: 51.7181, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -60.0, speed_m_s: 0.0153215, curvature_1_m: 50.3731, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0143212, curvature_1_m: 46.4393, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -40.0, speed_m_s: 0.0137984, curvature_1_m: 40.6375, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -30.0, speed_m_s: 0.0134723, curvature_1_m: 33.8991, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -20.0, speed_m_s: 0.0132884, curvature_1_m: 24.7578, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -10.0, speed_m_s: 0.0131833, curvature_1_m: 12.211, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0131028, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 10.0, speed_m_s: 0.0131833, curvature_1_m: -12.211, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 20.0, speed_m_s: 0.0132884, curvature_1_m: -24.7578, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 30.0, speed_m_s: 0.0134723, curvature_1_m: -33.8991, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 40.0, speed_m_s: 0.0137984, curvature_1_m: -40.6375, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0143212, curvature_1_m: -46.4393, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 60.0, speed_m_s: 0.0153215, curvature_1_m: -50.3731, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 70.0, speed_m_s: 0.0169294, curvature_1_m: -51.7181, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 80.0, speed_m_s: 0.0184357, curvature_1_m: -52.0701, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 90.0, speed_m_s: 0.0187422, curvature_1_m: -70.1688, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0198885, curvature_1_m: -69.5044, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 110.0, speed_m_s: 0.0206272, curvature_1_m: -79.6635, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 120.0, speed_m_s: 0.0226625, curvature_1_m: -112.37, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 130.0, speed_m_s: 0.0243514, curvature_1_m: -111.258, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 140.0, speed_m_s: 0.0258783, curvature_1_m: -109.945, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0270636, curvature_1_m: -108.676, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 160.0, speed_m_s: 0.0279221, curvature_1_m: -106.932, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 170.0, speed_m_s: 0.0282208, curvature_1_m: -105.124, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 180.0, speed_m_s: 0.0277521, curvature_1_m: -103.627, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 190.0, speed_m_s: 0.0266105, curvature_1_m: -101.324, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0245801, curvature_1_m: -99.1175, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 210.0, speed_m_s: 0.0225783, curvature_1_m: -93.6136, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 220.0, speed_m_s: 0.021447, curvature_1_m: -81.2027, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 230.0, speed_m_s: 0.0184816, curvature_1_m: -82.0621, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 240.0, speed_m_s: 0.0152631, curvature_1_m: -82.6967, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.010704, curvature_1_m: -87.0139, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.018394, curvature_1_m: 89.3098, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -240.0, speed_m_s: 0.0214108, curvature_1_m: 88.435, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -230.0, speed_m_s: 0.0241413, curvature_1_m: 88.6162, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -220.0, speed_m_s: 0.0255135, curvature_1_m: 99.4218, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -210.0, speed_m_s: 0.0280845, curvature_1_m: 103.134, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.030466, curvature_1_m: 105.062, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -190.0, speed_m_s: 0.0321007, curvature_1_m: 106.563, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -180.0, speed_m_s: 0.0329856, curvature_1_m: 107.602, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -170.0, speed_m_s: 0.0330056, curvature_1_m: 108.773, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -160.0, speed_m_s: 0.0322997, curvature_1_m: 110.171, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.031216, curvature_1_m: 110.98, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -140.0, speed_m_s: 0.0295431, curvature_1_m: 112.4, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -130.0, speed_m_s: 0.0277674, curvature_1_m: 113.068, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -120.0, speed_m_s: 0.0244157, curvature_1_m: 96.0869, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -110.0, speed_m_s: 0.0226178, curvature_1_m: 68.2776, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0217552, curvature_1_m: 68.3349, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -90.0, speed_m_s: 0.0207686, curvature_1_m: 67.9785, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -80.0, speed_m_s: 0.0203071, curvature_1_m: 49.1366, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -70.0, speed_m_s: 0.0192478, curvature_1_m: 49.1005, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -60.0, speed_m_s: 0.0177711, curvature_1_m: 47.3584, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0163161, curvature_1_m: 44.3631, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -40.0, speed_m_s: 0.0152843, curvature_1_m: 39.8562, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -30.0, speed_m_s: 0.014756, curvature_1_m: 32.8523, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -20.0, speed_m_s: 0.0146205, curvature_1_m: 22.5604, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -10.0, speed_m_s: 0.014497, curvature_1_m: 11.2772, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0145031, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 10.0, speed_m_s: 0.014497, curvature_1_m: -11.2772, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 20.0, speed_m_s: 0.0146205, curvature_1_m: -22.5604, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 30.0, speed_m_s: 0.014756, curvature_1_m: -32.8523, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 40.0, speed_m_s: 0.0152843, curvature_1_m: -39.8562, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0163161, curvature_1_m: -44.3631, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 60.0, speed_m_s: 0.0177711, curvature_1_m: -47.3584, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 70.0, speed_m_s: 0.0192478, curvature_1_m: -49.1005, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 80.0, speed_m_s: 0.0203071, curvature_1_m: -49.1366, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 90.0, speed_m_s: 0.0207686, curvature_1_m: -67.9785, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0217552, curvature_1_m: -68.3349, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 110.0, speed_m_s: 0.0226178, curvature_1_m: -68.2776, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 120.0, speed_m_s: 0.0244157, curvature_1_m: -96.0869, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 130.0, speed_m_s: 0.0277674, curvature_1_m: -113.068, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 140.0, speed_m_s: 0.0295431, curvature_1_m: -112.4, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.031216, curvature_1_m: -110.98, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 160.0, speed_m_s: 0.0322997, curvature_1_m: -110.171, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 170.0, speed_m_s: 0.0330056, curvature_1_m: -108.773, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 180.0, speed_m_s: 0.0329856, curvature_1_m: -107.602, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 190.0, speed_m_s: 0.0321007, curvature_1_m: -106.563, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.030466, curvature_1_m: -105.062, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 210.0, speed_m_s: 0.0280845, curvature_1_m: -103.134, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 220.0, speed_m_s: 0.0255135, curvature_1_m: -99.4218, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 230.0, speed_m_s: 0.0241413, curvature_1_m: -88.6162, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 240.0, speed_m_s: 0.0214108, curvature_1_m: -88.435, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.018394, curvature_1_m: -89.3098, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0239734, curvature_1_m: 94.1641, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -240.0, speed_m_s: 0.0267911, curvature_1_m: 93.3754, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -230.0, speed_m_s: 0.0285556, curvature_1_m: 101.681, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -220.0, speed_m_s: 0.0312446, curvature_1_m: 105.714, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -210.0, speed_m_s: 0.0341726, curvature_1_m: 107.402, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0364814, curvature_1_m: 108.191, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -190.0, speed_m_s: 0.0377261, curvature_1_m: 109.211, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -180.0, speed_m_s: 0.0381537, curvature_1_m: 110.204, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -170.0, speed_m_s: 0.0378366, curvature_1_m: 111.068, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -160.0, speed_m_s: 0.036887, curvature_1_m: 111.83, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0354057, curvature_1_m: 112.49, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -140.0, speed_m_s: 0.0335196, curvature_1_m: 113.132, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -130.0, speed_m_s: 0.0313426, curvature_1_m: 113.846, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -120.0, speed_m_s: 0.0260725, curvature_1_m: 85.7796, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -110.0, speed_m_s: 0.024458, curvature_1_m: 66.7503, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0236815, curvature_1_m: 66.0691, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -90.0, speed_m_s: 0.0227769, curvature_1_m: 65.091, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -80.0, speed_m_s: 0.0222779, curvature_1_m: 45.217, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -70.0, speed_m_s: 0.0212168, curvature_1_m: 45.0011, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -60.0, speed_m_s: 0.0202268, curvature_1_m: 43.5687, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0191791, curvature_1_m: 40.4975, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -40.0, speed_m_s: 0.017928, curvature_1_m: 35.5477, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -30.0, speed_m_s: 0.0171124, curvature_1_m: 28.6748, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -20.0, speed_m_s: 0.0165897, curvature_1_m: 20.0565, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -10.0, speed_m_s: 0.0164235, curvature_1_m: 10.2275, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0165384, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 10.0, speed_m_s: 0.0164235, curvature_1_m: -10.2275, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 20.0, speed_m_s: 0.0165897, curvature_1_m: -20.0565, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 30.0, speed_m_s: 0.0171124, curvature_1_m: -28.6748, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 40.0, speed_m_s: 0.017928, curvature_1_m: -35.5477, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0191791, curvature_1_m: -40.4975, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 60.0, speed_m_s: 0.0202268, curvature_1_m: -43.5687, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 70.0, speed_m_s: 0.0212168, curvature_1_m: -45.0011, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 80.0, speed_m_s: 0.0222779, curvature_1_m: -45.217, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 90.0, speed_m_s: 0.0227769, curvature_1_m: -65.091, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0236815, curvature_1_m: -66.0691, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 110.0, speed_m_s: 0.024458, curvature_1_m: -66.7503, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 120.0, speed_m_s: 0.0260725, curvature_1_m: -85.7796, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 130.0, speed_m_s: 0.0313426, curvature_1_m: -113.846, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 140.0, speed_m_s: 0.0335196, curvature_1_m: -113.132, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0354057, curvature_1_m: -112.49, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 160.0, speed_m_s: 0.036887, curvature_1_m: -111.83, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 170.0, speed_m_s: 0.0378366, curvature_1_m: -111.068, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 180.0, speed_m_s: 0.0381537, curvature_1_m: -110.204, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 190.0, speed_m_s: 0.0377261, curvature_1_m: -109.211, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0364814, curvature_1_m: -108.191, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 210.0, speed_m_s: 0.0341726, curvature_1_m: -107.402, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 220.0, speed_m_s: 0.0312446, curvature_1_m: -105.714, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 230.0, speed_m_s: 0.0285556, curvature_1_m: -101.681, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 240.0, speed_m_s: 0.0267911, curvature_1_m: -93.3754, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0239734, curvature_1_m: -94.1641, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0294581, curvature_1_m: 96.6608, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -240.0, speed_m_s: 0.03153, curvature_1_m: 102.656, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -230.0, speed_m_s: 0.0342754, curvature_1_m: 106.905, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -220.0, speed_m_s: 0.0375885, curvature_1_m: 108.589, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -210.0, speed_m_s: 0.0403782, curvature_1_m: 109.534, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0424366, curvature_1_m: 110.119, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -190.0, speed_m_s: 0.0433835, curvature_1_m: 110.834, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -180.0, speed_m_s: 0.0435029, curvature_1_m: 111.552, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -170.0, speed_m_s: 0.0428193, curvature_1_m: 112.181, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -160.0, speed_m_s: 0.0415213, curvature_1_m: 112.77, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.039642, curvature_1_m: 113.41, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -140.0, speed_m_s: 0.0374653, curvature_1_m: 113.783, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -130.0, speed_m_s: 0.0351311, curvature_1_m: 113.823, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -120.0, speed_m_s: 0.0284771, curvature_1_m: 84.2132, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -110.0, speed_m_s: 0.0264044, curvature_1_m: 64.5041, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0257261, curvature_1_m: 63.2815, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -90.0, speed_m_s: 0.0249061, curvature_1_m: 61.56, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -80.0, speed_m_s: 0.0243325, curvature_1_m: 41.0603, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -70.0, speed_m_s: 0.0232977, curvature_1_m: 40.4374, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -60.0, speed_m_s: 0.0222802, curvature_1_m: 38.8116, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.021426, curvature_1_m: 35.6723, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -40.0, speed_m_s: 0.0208423, curvature_1_m: 30.7231, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -30.0, speed_m_s: 0.0204127, curvature_1_m: 24.6548, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -20.0, speed_m_s: 0.0199912, curvature_1_m: 16.9638, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -10.0, speed_m_s: 0.0199269, curvature_1_m: 8.57857, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0201003, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 10.0, speed_m_s: 0.0199269, curvature_1_m: -8.57857, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 20.0, speed_m_s: 0.0199912, curvature_1_m: -16.9638, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 30.0, speed_m_s: 0.0204127, curvature_1_m: -24.6548, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 40.0, speed_m_s: 0.0208423, curvature_1_m: -30.7231, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.021426, curvature_1_m: -35.6723, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 60.0, speed_m_s: 0.0222802, curvature_1_m: -38.8116, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 70.0, speed_m_s: 0.0232977, curvature_1_m: -40.4374, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 80.0, speed_m_s: 0.0243325, curvature_1_m: -41.0603, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 90.0, speed_m_s: 0.0249061, curvature_1_m: -61.56, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0257261, curvature_1_m: -63.2815, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 110.0, speed_m_s: 0.0264044, curvature_1_m: -64.5041, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 120.0, speed_m_s: 0.0284771, curvature_1_m: -84.2132, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 130.0, speed_m_s: 0.0351311, curvature_1_m: -113.823, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 140.0, speed_m_s: 0.0374653, curvature_1_m: -113.783, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.039642, curvature_1_m: -113.41, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 160.0, speed_m_s: 0.0415213, curvature_1_m: -112.77, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 170.0, speed_m_s: 0.0428193, curvature_1_m: -112.181, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 180.0, speed_m_s: 0.0435029, curvature_1_m: -111.552, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 190.0, speed_m_s: 0.0433835, curvature_1_m: -110.834, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0424366, curvature_1_m: -110.119, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 210.0, speed_m_s: 0.0403782, curvature_1_m: -109.534, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 220.0, speed_m_s: 0.0375885, curvature_1_m: -108.589, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 230.0, speed_m_s: 0.0342754, curvature_1_m: -106.905, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 240.0, speed_m_s: 0.03153, curvature_1_m: -102.656, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0294581, curvature_1_m: -96.6608, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0343324, curvature_1_m: 102.442, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -240.0, speed_m_s: 0.0370451, curvature_1_m: 106.851, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -230.0, speed_m_s: 0.0402677, curvature_1_m: 109.24, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -220.0, speed_m_s: 0.0439117, curvature_1_m: 110.215, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -210.0, speed_m_s: 0.0466186, curvature_1_m: 110.788, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0483974, curvature_1_m: 111.182, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -190.0, speed_m_s: 0.0490112, curvature_1_m: 111.781, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -180.0, speed_m_s: 0.0490582, curvature_1_m: 111.878, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -170.0, speed_m_s: 0.048014, curvature_1_m: 112.528, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -160.0, speed_m_s: 0.0463303, curvature_1_m: 113.066, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0441555, curvature_1_m: 113.452, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -140.0, speed_m_s: 0.0416741, curvature_1_m: 113.568, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -130.0, speed_m_s: 0.0390552, curvature_1_m: 113.411, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -120.0, speed_m_s: 0.0312779, curvature_1_m: 81.7033, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -110.0, speed_m_s: 0.0293556, curvature_1_m: 72.6106, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0279419, curvature_1_m: 59.8115, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -90.0, speed_m_s: 0.0272254, curvature_1_m: 57.7232, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -80.0, speed_m_s: 0.0265117, curvature_1_m: 54.916, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -70.0, speed_m_s: 0.0255653, curvature_1_m: 35.58, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -60.0, speed_m_s: 0.0245745, curvature_1_m: 33.7179, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0238592, curvature_1_m: 30.1785, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -40.0, speed_m_s: 0.0233984, curvature_1_m: 25.4043, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -30.0, speed_m_s: 0.0232127, curvature_1_m: 19.8449, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -20.0, speed_m_s: 0.0233186, curvature_1_m: 13.4305, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -10.0, speed_m_s: 0.0236155, curvature_1_m: 6.5994, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0239095, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 10.0, speed_m_s: 0.0236155, curvature_1_m: -6.5994, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 20.0, speed_m_s: 0.0233186, curvature_1_m: -13.4305, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 30.0, speed_m_s: 0.0232127, curvature_1_m: -19.8449, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 40.0, speed_m_s: 0.0233984, curvature_1_m: -25.4043, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0238592, curvature_1_m: -30.1785, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 60.0, speed_m_s: 0.0245745, curvature_1_m: -33.7179, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 70.0, speed_m_s: 0.0255653, curvature_1_m: -35.58, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 80.0, speed_m_s: 0.0265117, curvature_1_m: -54.916, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 90.0, speed_m_s: 0.0272254, curvature_1_m: -57.7232, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0279419, curvature_1_m: -59.8115, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 110.0, speed_m_s: 0.0293556, curvature_1_m: -72.6106, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 120.0, speed_m_s: 0.0312779, curvature_1_m: -81.7033, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 130.0, speed_m_s: 0.0390552, curvature_1_m: -113.411, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 140.0, speed_m_s: 0.0416741, curvature_1_m: -113.568, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0441555, curvature_1_m: -113.452, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 160.0, speed_m_s: 0.0463303, curvature_1_m: -113.066, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 170.0, speed_m_s: 0.048014, curvature_1_m: -112.528, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 180.0, speed_m_s: 0.0490582, curvature_1_m: -111.878, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 190.0, speed_m_s: 0.0490112, curvature_1_m: -111.781, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0483974, curvature_1_m: -111.182, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 210.0, speed_m_s: 0.0466186, curvature_1_m: -110.788, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 220.0, speed_m_s: 0.0439117, curvature_1_m: -110.215, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 230.0, speed_m_s: 0.0402677, curvature_1_m: -109.24, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 240.0, speed_m_s: 0.0370451, curvature_1_m: -106.851, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0343324, curvature_1_m: -102.442, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0395648, curvature_1_m: 105.782, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -240.0, speed_m_s: 0.0428175, curvature_1_m: 108.727, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -230.0, speed_m_s: 0.0466171, curvature_1_m: 110.492, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -220.0, speed_m_s: 0.05015, curvature_1_m: 111.156, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -210.0, speed_m_s: 0.052722, curvature_1_m: 111.478, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0541888, curvature_1_m: 111.861, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -190.0, speed_m_s: 0.0548088, curvature_1_m: 112.021, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -180.0, speed_m_s: 0.0543047, curvature_1_m: 112.526, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -170.0, speed_m_s: 0.0529239, curvature_1_m: 113.04, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -160.0, speed_m_s: 0.0512506, curvature_1_m: 112.879, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.048748, curvature_1_m: 113.144, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -140.0, speed_m_s: 0.0459714, curvature_1_m: 113.179, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -130.0, speed_m_s: 0.0431118, curvature_1_m: 112.739, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -120.0, speed_m_s: 0.0352003, curvature_1_m: 83.4016, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -110.0, speed_m_s: 0.0322585, curvature_1_m: 69.3739, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0304548, curvature_1_m: 56.0275, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -90.0, speed_m_s: 0.0298619, curvature_1_m: 53.5653, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -80.0, speed_m_s: 0.0293544, curvature_1_m: 50.1656, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -70.0, speed_m_s: 0.0288419, curvature_1_m: 46.2006, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -60.0, speed_m_s: 0.0274637, curvature_1_m: 27.8779, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0269341, curvature_1_m: 24.2841, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -40.0, speed_m_s: 0.0266022, curvature_1_m: 20.2962, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -30.0, speed_m_s: 0.0266152, curvature_1_m: 15.4459, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -20.0, speed_m_s: 0.0267443, curvature_1_m: 10.2927, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -10.0, speed_m_s: 0.0268516, curvature_1_m: 5.09234, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0269371, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 10.0, speed_m_s: 0.0268516, curvature_1_m: -5.09234, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 20.0, speed_m_s: 0.0267443, curvature_1_m: -10.2927, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 30.0, speed_m_s: 0.0266152, curvature_1_m: -15.4459, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 40.0, speed_m_s: 0.0266022, curvature_1_m: -20.2962, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0269341, curvature_1_m: -24.2841, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 60.0, speed_m_s: 0.0274637, curvature_1_m: -27.8779, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 70.0, speed_m_s: 0.0288419, curvature_1_m: -46.2006, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 80.0, speed_m_s: 0.0293544, curvature_1_m: -50.1656, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 90.0, speed_m_s: 0.0298619, curvature_1_m: -53.5653, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0304548, curvature_1_m: -56.0275, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 110.0, speed_m_s: 0.0322585, curvature_1_m: -69.3739, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 120.0, speed_m_s: 0.0352003, curvature_1_m: -83.4016, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 130.0, speed_m_s: 0.0431118, curvature_1_m: -112.739, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 140.0, speed_m_s: 0.0459714, curvature_1_m: -113.179, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.048748, curvature_1_m: -113.144, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 160.0, speed_m_s: 0.0512506, curvature_1_m: -112.879, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 170.0, speed_m_s: 0.0529239, curvature_1_m: -113.04, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 180.0, speed_m_s: 0.0543047, curvature_1_m: -112.526, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 190.0, speed_m_s: 0.0548088, curvature_1_m: -112.021, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0541888, curvature_1_m: -111.861, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 210.0, speed_m_s: 0.052722, curvature_1_m: -111.478, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 220.0, speed_m_s: 0.05015, curvature_1_m: -111.156, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 230.0, speed_m_s: 0.0466171, curvature_1_m: -110.492, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 240.0, speed_m_s: 0.0428175, curvature_1_m: -108.727, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0395648, curvature_1_m: -105.782, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0449872, curvature_1_m: 108.043, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -240.0, speed_m_s: 0.0486667, curvature_1_m: 110.101, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -230.0, speed_m_s: 0.0527722, curvature_1_m: 111.245, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -220.0, speed_m_s: 0.0562218, curvature_1_m: 111.727, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -210.0, speed_m_s: 0.0587189, curvature_1_m: 111.935, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0600807, curvature_1_m: 112.111, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -190.0, speed_m_s: 0.0602706, curvature_1_m: 112.475, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -180.0, speed_m_s: 0.0596926, curvature_1_m: 112.485, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -170.0, speed_m_s: 0.0581243, curvature_1_m: 112.907, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -160.0, speed_m_s: 0.055934, curvature_1_m: 112.908, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0533843, curvature_1_m: 112.759, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -140.0, speed_m_s: 0.0503502, curvature_1_m: 112.597, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -130.0, speed_m_s: 0.0472849, curvature_1_m: 111.86, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -120.0, speed_m_s: 0.0444009, curvature_1_m: 110.244, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -110.0, speed_m_s: 0.0357304, curvature_1_m: 65.7933, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0332828, curvature_1_m: 52.1796, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -90.0, speed_m_s: 0.0328863, curvature_1_m: 49.3267, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -80.0, speed_m_s: 0.0323974, curvature_1_m: 45.9535, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -70.0, speed_m_s: 0.0321375, curvature_1_m: 41.5231, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -60.0, speed_m_s: 0.0319659, curvature_1_m: 36.6321, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0305609, curvature_1_m: 19.0333, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -40.0, speed_m_s: 0.0302657, curvature_1_m: 15.7585, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -30.0, speed_m_s: 0.0301219, curvature_1_m: 12.075, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -20.0, speed_m_s: 0.0299961, curvature_1_m: 8.17312, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -10.0, speed_m_s: 0.0299062, curvature_1_m: 4.10069, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0300637, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 10.0, speed_m_s: 0.0299062, curvature_1_m: -4.10069, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 20.0, speed_m_s: 0.0299961, curvature_1_m: -8.17312, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 30.0, speed_m_s: 0.0301219, curvature_1_m: -12.075, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 40.0, speed_m_s: 0.0302657, curvature_1_m: -15.7585, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0305609, curvature_1_m: -19.0333, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 60.0, speed_m_s: 0.0319659, curvature_1_m: -36.6321, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 70.0, speed_m_s: 0.0321375, curvature_1_m: -41.5231, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 80.0, speed_m_s: 0.0323974, curvature_1_m: -45.9535, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 90.0, speed_m_s: 0.0328863, curvature_1_m: -49.3267, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0332828, curvature_1_m: -52.1796, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 110.0, speed_m_s: 0.0357304, curvature_1_m: -65.7933, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 120.0, speed_m_s: 0.0444009, curvature_1_m: -110.244, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 130.0, speed_m_s: 0.0472849, curvature_1_m: -111.86, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 140.0, speed_m_s: 0.0503502, curvature_1_m: -112.597, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0533843, curvature_1_m: -112.759, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 160.0, speed_m_s: 0.055934, curvature_1_m: -112.908, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 170.0, speed_m_s: 0.0581243, curvature_1_m: -112.907, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 180.0, speed_m_s: 0.0596926, curvature_1_m: -112.485, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 190.0, speed_m_s: 0.0602706, curvature_1_m: -112.475, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0600807, curvature_1_m: -112.111, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 210.0, speed_m_s: 0.0587189, curvature_1_m: -111.935, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 220.0, speed_m_s: 0.0562218, curvature_1_m: -111.727, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 230.0, speed_m_s: 0.0527722, curvature_1_m: -111.245, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 240.0, speed_m_s: 0.0486667, curvature_1_m: -110.101, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0449872, curvature_1_m: -108.043, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0503963, curvature_1_m: 109.243, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -240.0, speed_m_s: 0.054517, curvature_1_m: 110.943, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -230.0, speed_m_s: 0.0588096, curvature_1_m: 111.651, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -220.0, speed_m_s: 0.0622643, curvature_1_m: 112.007, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -210.0, speed_m_s: 0.0646444, curvature_1_m: 112.108, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0657131, curvature_1_m: 112.148, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -190.0, speed_m_s: 0.0658424, curvature_1_m: 112.411, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -180.0, speed_m_s: 0.0648327, curvature_1_m: 112.628, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -170.0, speed_m_s: 0.0632347, curvature_1_m: 112.639, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -160.0, speed_m_s: 0.0607699, curvature_1_m: 112.637, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0580574, curvature_1_m: 112.241, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -140.0, speed_m_s: 0.0547783, curvature_1_m: 111.881, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -130.0, speed_m_s: 0.0516436, curvature_1_m: 110.602, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -120.0, speed_m_s: 0.0485944, curvature_1_m: 108.699, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -110.0, speed_m_s: 0.0428587, curvature_1_m: 69.5229, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0399516, curvature_1_m: 58.7093, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -90.0, speed_m_s: 0.0361153, curvature_1_m: 45.4313, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -80.0, speed_m_s: 0.0359904, curvature_1_m: 41.501, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -70.0, speed_m_s: 0.0359285, curvature_1_m: 37.0181, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -60.0, speed_m_s: 0.0357809, curvature_1_m: 32.5648, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.03579, curvature_1_m: 27.6958, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -40.0, speed_m_s: 0.0360489, curvature_1_m: 22.1923, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -30.0, speed_m_s: 0.0332809, curvature_1_m: 9.79612, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -20.0, speed_m_s: 0.0331674, curvature_1_m: 6.66228, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -10.0, speed_m_s: 0.0330769, curvature_1_m: 3.34978, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.0332238, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 10.0, speed_m_s: 0.0330769, curvature_1_m: -3.34978, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 20.0, speed_m_s: 0.0331674, curvature_1_m: -6.66228, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 30.0, speed_m_s: 0.0332809, curvature_1_m: -9.79612, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 40.0, speed_m_s: 0.0360489, curvature_1_m: -22.1923, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.03579, curvature_1_m: -27.6958, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 60.0, speed_m_s: 0.0357809, curvature_1_m: -32.5648, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 70.0, speed_m_s: 0.0359285, curvature_1_m: -37.0181, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 80.0, speed_m_s: 0.0359904, curvature_1_m: -41.501, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 90.0, speed_m_s: 0.0361153, curvature_1_m: -45.4313, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0399516, curvature_1_m: -58.7093, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 110.0, speed_m_s: 0.0428587, curvature_1_m: -69.5229, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 120.0, speed_m_s: 0.0485944, curvature_1_m: -108.699, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 130.0, speed_m_s: 0.0516436, curvature_1_m: -110.602, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 140.0, speed_m_s: 0.0547783, curvature_1_m: -111.881, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0580574, curvature_1_m: -112.241, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 160.0, speed_m_s: 0.0607699, curvature_1_m: -112.637, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 170.0, speed_m_s: 0.0632347, curvature_1_m: -112.639, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 180.0, speed_m_s: 0.0648327, curvature_1_m: -112.628, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 190.0, speed_m_s: 0.0658424, curvature_1_m: -112.411, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0657131, curvature_1_m: -112.148, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 210.0, speed_m_s: 0.0646444, curvature_1_m: -112.108, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 220.0, speed_m_s: 0.0622643, curvature_1_m: -112.007, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 230.0, speed_m_s: 0.0588096, curvature_1_m: -111.651, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 240.0, speed_m_s: 0.054517, curvature_1_m: -110.943, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0503963, curvature_1_m: -109.243, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0557785, curvature_1_m: 110.127, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -240.0, speed_m_s: 0.060177, curvature_1_m: 111.292, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -230.0, speed_m_s: 0.0647343, curvature_1_m: 111.856, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -220.0, speed_m_s: 0.0680426, curvature_1_m: 112.096, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -210.0, speed_m_s: 0.0702807, curvature_1_m: 112.285, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.071314, curvature_1_m: 112.247, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -190.0, speed_m_s: 0.0712813, curvature_1_m: 112.257, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -180.0, speed_m_s: 0.0701794, curvature_1_m: 112.443, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -170.0, speed_m_s: 0.0683686, curvature_1_m: 112.23, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -160.0, speed_m_s: 0.0656932, curvature_1_m: 112.11, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.062734, curvature_1_m: 111.662, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -140.0, speed_m_s: 0.059437, curvature_1_m: 110.686, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -130.0, speed_m_s: 0.0560584, curvature_1_m: 109.331, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -120.0, speed_m_s: 0.0528646, curvature_1_m: 107.224, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -110.0, speed_m_s: 0.0500948, curvature_1_m: 103.783, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0454007, curvature_1_m: 54.8113, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -90.0, speed_m_s: 0.0453068, curvature_1_m: 50.5604, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -80.0, speed_m_s: 0.0399044, curvature_1_m: 37.4636, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -70.0, speed_m_s: 0.0399517, curvature_1_m: 33.356, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -60.0, speed_m_s: 0.0399616, curvature_1_m: 29.0508, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.0401535, curvature_1_m: 24.2644, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -40.0, speed_m_s: 0.0405808, curvature_1_m: 19.2987, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -30.0, speed_m_s: 0.0408732, curvature_1_m: 14.5875, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -20.0, speed_m_s: 0.0412286, curvature_1_m: 9.76967, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -10.0, speed_m_s: 0.041528, curvature_1_m: 4.92381, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.041738, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 10.0, speed_m_s: 0.041528, curvature_1_m: -4.92381, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 20.0, speed_m_s: 0.0412286, curvature_1_m: -9.76967, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 30.0, speed_m_s: 0.0408732, curvature_1_m: -14.5875, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 40.0, speed_m_s: 0.0405808, curvature_1_m: -19.2987, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.0401535, curvature_1_m: -24.2644, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 60.0, speed_m_s: 0.0399616, curvature_1_m: -29.0508, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 70.0, speed_m_s: 0.0399517, curvature_1_m: -33.356, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 80.0, speed_m_s: 0.0399044, curvature_1_m: -37.4636, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 90.0, speed_m_s: 0.0453068, curvature_1_m: -50.5604, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0454007, curvature_1_m: -54.8113, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 110.0, speed_m_s: 0.0500948, curvature_1_m: -103.783, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 120.0, speed_m_s: 0.0528646, curvature_1_m: -107.224, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 130.0, speed_m_s: 0.0560584, curvature_1_m: -109.331, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 140.0, speed_m_s: 0.059437, curvature_1_m: -110.686, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.062734, curvature_1_m: -111.662, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 160.0, speed_m_s: 0.0656932, curvature_1_m: -112.11, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 170.0, speed_m_s: 0.0683686, curvature_1_m: -112.23, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 180.0, speed_m_s: 0.0701794, curvature_1_m: -112.443, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 190.0, speed_m_s: 0.0712813, curvature_1_m: -112.257, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.071314, curvature_1_m: -112.247, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 210.0, speed_m_s: 0.0702807, curvature_1_m: -112.285, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 220.0, speed_m_s: 0.0680426, curvature_1_m: -112.096, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 230.0, speed_m_s: 0.0647343, curvature_1_m: -111.856, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 240.0, speed_m_s: 0.060177, curvature_1_m: -111.292, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0557785, curvature_1_m: -110.127, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0611434, curvature_1_m: 110.821, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -240.0, speed_m_s: 0.0657705, curvature_1_m: 111.574, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -230.0, speed_m_s: 0.0702858, curvature_1_m: 111.919, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -220.0, speed_m_s: 0.0737906, curvature_1_m: 112.128, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -210.0, speed_m_s: 0.0758568, curvature_1_m: 112.13, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0768109, curvature_1_m: 112.108, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -190.0, speed_m_s: 0.0763985, curvature_1_m: 112.205, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -180.0, speed_m_s: 0.075346, curvature_1_m: 112.118, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -170.0, speed_m_s: 0.0733652, curvature_1_m: 111.818, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -160.0, speed_m_s: 0.07064, curvature_1_m: 111.337, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0673585, curvature_1_m: 110.96, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -140.0, speed_m_s: 0.0640701, curvature_1_m: 109.603, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -130.0, speed_m_s: 0.0605578, curvature_1_m: 108.031, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -120.0, speed_m_s: 0.0573051, curvature_1_m: 105.431, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -110.0, speed_m_s: 0.0544306, curvature_1_m: 101.826, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0543145, curvature_1_m: 67.0096, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -90.0, speed_m_s: 0.0514416, curvature_1_m: 46.768, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -80.0, speed_m_s: 0.0516639, curvature_1_m: 42.043, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -70.0, speed_m_s: 0.044654, curvature_1_m: 29.8528, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -60.0, speed_m_s: 0.0451145, curvature_1_m: 25.5973, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.0456511, curvature_1_m: 21.1433, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -40.0, speed_m_s: 0.046106, curvature_1_m: 17.1459, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -30.0, speed_m_s: 0.0464736, curvature_1_m: 13.0142, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -20.0, speed_m_s: 0.0469523, curvature_1_m: 8.7207, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -10.0, speed_m_s: 0.0471922, curvature_1_m: 4.4108, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.047588, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 10.0, speed_m_s: 0.0471922, curvature_1_m: -4.4108, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 20.0, speed_m_s: 0.0469523, curvature_1_m: -8.7207, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 30.0, speed_m_s: 0.0464736, curvature_1_m: -13.0142, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 40.0, speed_m_s: 0.046106, curvature_1_m: -17.1459, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.0456511, curvature_1_m: -21.1433, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 60.0, speed_m_s: 0.0451145, curvature_1_m: -25.5973, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 70.0, speed_m_s: 0.044654, curvature_1_m: -29.8528, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 80.0, speed_m_s: 0.0516639, curvature_1_m: -42.043, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 90.0, speed_m_s: 0.0514416, curvature_1_m: -46.768, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0543145, curvature_1_m: -67.0096, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 110.0, speed_m_s: 0.0544306, curvature_1_m: -101.826, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 120.0, speed_m_s: 0.0573051, curvature_1_m: -105.431, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 130.0, speed_m_s: 0.0605578, curvature_1_m: -108.031, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 140.0, speed_m_s: 0.0640701, curvature_1_m: -109.603, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0673585, curvature_1_m: -110.96, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 160.0, speed_m_s: 0.07064, curvature_1_m: -111.337, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 170.0, speed_m_s: 0.0733652, curvature_1_m: -111.818, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 180.0, speed_m_s: 0.075346, curvature_1_m: -112.118, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 190.0, speed_m_s: 0.0763985, curvature_1_m: -112.205, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0768109, curvature_1_m: -112.108, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 210.0, speed_m_s: 0.0758568, curvature_1_m: -112.13, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 220.0, speed_m_s: 0.0737906, curvature_1_m: -112.128, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 230.0, speed_m_s: 0.0702858, curvature_1_m: -111.919, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 240.0, speed_m_s: 0.0657705, curvature_1_m: -111.574, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0611434, curvature_1_m: -110.821, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0662713, curvature_1_m: 111.155, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -240.0, speed_m_s: 0.0711387, curvature_1_m: 111.638, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -230.0, speed_m_s: 0.0757704, curvature_1_m: 111.946, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -220.0, speed_m_s: 0.0791093, curvature_1_m: 112.031, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -210.0, speed_m_s: 0.081211, curvature_1_m: 111.985, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0819962, curvature_1_m: 111.95, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -190.0, speed_m_s: 0.0816204, curvature_1_m: 111.953, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -180.0, speed_m_s: 0.0804426, curvature_1_m: 111.703, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -170.0, speed_m_s: 0.0783022, curvature_1_m: 111.358, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -160.0, speed_m_s: 0.0755902, curvature_1_m: 110.599, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0721695, curvature_1_m: 109.817, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -140.0, speed_m_s: 0.0685692, curvature_1_m: 108.746, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -130.0, speed_m_s: 0.065113, curvature_1_m: 106.571, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -120.0, speed_m_s: 0.0618313, curvature_1_m: 103.681, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -110.0, speed_m_s: 0.0589443, curvature_1_m: 99.6291, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.0566364, curvature_1_m: 94.234, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -90.0, speed_m_s: 0.0594554, curvature_1_m: 60.1943, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -80.0, speed_m_s: 0.0583862, curvature_1_m: 38.9402, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -70.0, speed_m_s: 0.0588797, curvature_1_m: 34.1682, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -60.0, speed_m_s: 0.0596388, curvature_1_m: 29.0599, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.0516541, curvature_1_m: 19.0472, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -40.0, speed_m_s: 0.0521114, curvature_1_m: 15.4277, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -30.0, speed_m_s: 0.0525587, curvature_1_m: 11.7069, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -20.0, speed_m_s: 0.0529145, curvature_1_m: 7.88422, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -10.0, speed_m_s: 0.0532627, curvature_1_m: 3.94615, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.0536741, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 10.0, speed_m_s: 0.0532627, curvature_1_m: -3.94615, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 20.0, speed_m_s: 0.0529145, curvature_1_m: -7.88422, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 30.0, speed_m_s: 0.0525587, curvature_1_m: -11.7069, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 40.0, speed_m_s: 0.0521114, curvature_1_m: -15.4277, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.0516541, curvature_1_m: -19.0472, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 60.0, speed_m_s: 0.0596388, curvature_1_m: -29.0599, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 70.0, speed_m_s: 0.0588797, curvature_1_m: -34.1682, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 80.0, speed_m_s: 0.0583862, curvature_1_m: -38.9402, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 90.0, speed_m_s: 0.0594554, curvature_1_m: -60.1943, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.0566364, curvature_1_m: -94.234, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 110.0, speed_m_s: 0.0589443, curvature_1_m: -99.6291, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 120.0, speed_m_s: 0.0618313, curvature_1_m: -103.681, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 130.0, speed_m_s: 0.065113, curvature_1_m: -106.571, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 140.0, speed_m_s: 0.0685692, curvature_1_m: -108.746, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0721695, curvature_1_m: -109.817, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 160.0, speed_m_s: 0.0755902, curvature_1_m: -110.599, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 170.0, speed_m_s: 0.0783022, curvature_1_m: -111.358, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 180.0, speed_m_s: 0.0804426, curvature_1_m: -111.703, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 190.0, speed_m_s: 0.0816204, curvature_1_m: -111.953, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0819962, curvature_1_m: -111.95, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 210.0, speed_m_s: 0.081211, curvature_1_m: -111.985, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 220.0, speed_m_s: 0.0791093, curvature_1_m: -112.031, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 230.0, speed_m_s: 0.0757704, curvature_1_m: -111.946, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 240.0, speed_m_s: 0.0711387, curvature_1_m: -111.638, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0662713, curvature_1_m: -111.155, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0711377, curvature_1_m: 111.135, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -240.0, speed_m_s: 0.0761619, curvature_1_m: 111.636, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -230.0, speed_m_s: 0.0809523, curvature_1_m: 111.843, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -220.0, speed_m_s: 0.0842325, curvature_1_m: 111.859, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -210.0, speed_m_s: 0.0863626, curvature_1_m: 111.735, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0870363, curvature_1_m: 111.677, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -190.0, speed_m_s: 0.0867406, curvature_1_m: 111.553, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -180.0, speed_m_s: 0.085368, curvature_1_m: 111.252, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -170.0, speed_m_s: 0.0831439, curvature_1_m: 110.801, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -160.0, speed_m_s: 0.0802606, curvature_1_m: 109.998, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0770081, curvature_1_m: 108.856, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -140.0, speed_m_s: 0.0734339, curvature_1_m: 107.198, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -130.0, speed_m_s: 0.069834, curvature_1_m: 104.962, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -120.0, speed_m_s: 0.066488, curvature_1_m: 101.696, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -110.0, speed_m_s: 0.0635802, curvature_1_m: 97.3886, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.0612995, curvature_1_m: 91.7338, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -90.0, speed_m_s: 0.0597336, curvature_1_m: 84.6207, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -80.0, speed_m_s: 0.058935, curvature_1_m: 76.145, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -70.0, speed_m_s: 0.0668608, curvature_1_m: 38.9231, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -60.0, speed_m_s: 0.0672316, curvature_1_m: 26.582, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.0682123, curvature_1_m: 21.9116, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -40.0, speed_m_s: 0.0690993, curvature_1_m: 17.4645, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -30.0, speed_m_s: 0.0644868, curvature_1_m: 12.2369, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -20.0, speed_m_s: 0.0590552, curvature_1_m: 7.15031, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -10.0, speed_m_s: 0.05937, curvature_1_m: 3.56124, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.0595421, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 10.0, speed_m_s: 0.05937, curvature_1_m: -3.56124, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 20.0, speed_m_s: 0.0590552, curvature_1_m: -7.15031, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 30.0, speed_m_s: 0.0644868, curvature_1_m: -12.2369, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 40.0, speed_m_s: 0.0690993, curvature_1_m: -17.4645, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.0682123, curvature_1_m: -21.9116, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 60.0, speed_m_s: 0.0672316, curvature_1_m: -26.582, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 70.0, speed_m_s: 0.0668608, curvature_1_m: -38.9231, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 80.0, speed_m_s: 0.058935, curvature_1_m: -76.145, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 90.0, speed_m_s: 0.0597336, curvature_1_m: -84.6207, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.0612995, curvature_1_m: -91.7338, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 110.0, speed_m_s: 0.0635802, curvature_1_m: -97.3886, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 120.0, speed_m_s: 0.066488, curvature_1_m: -101.696, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 130.0, speed_m_s: 0.069834, curvature_1_m: -104.962, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 140.0, speed_m_s: 0.0734339, curvature_1_m: -107.198, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0770081, curvature_1_m: -108.856, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 160.0, speed_m_s: 0.0802606, curvature_1_m: -109.998, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 170.0, speed_m_s: 0.0831439, curvature_1_m: -110.801, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 180.0, speed_m_s: 0.085368, curvature_1_m: -111.252, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 190.0, speed_m_s: 0.0867406, curvature_1_m: -111.553, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0870363, curvature_1_m: -111.677, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 210.0, speed_m_s: 0.0863626, curvature_1_m: -111.735, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 220.0, speed_m_s: 0.0842325, curvature_1_m: -111.859, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 230.0, speed_m_s: 0.0809523, curvature_1_m: -111.843, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 240.0, speed_m_s: 0.0761619, curvature_1_m: -111.636, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0711377, curvature_1_m: -111.135, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0758858, curvature_1_m: 111.158, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -240.0, speed_m_s: 0.0810024, curvature_1_m: 111.602, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -230.0, speed_m_s: 0.0857767, curvature_1_m: 111.676, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -220.0, speed_m_s: 0.0890957, curvature_1_m: 111.735, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -210.0, speed_m_s: 0.0911908, curvature_1_m: 111.583, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0919296, curvature_1_m: 111.375, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -190.0, speed_m_s: 0.0915206, curvature_1_m: 111.124, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -180.0, speed_m_s: 0.0901805, curvature_1_m: 110.718, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -170.0, speed_m_s: 0.0878695, curvature_1_m: 110.152, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -160.0, speed_m_s: 0.0849339, curvature_1_m: 109.307, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0814573, curvature_1_m: 108.023, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -140.0, speed_m_s: 0.0778842, curvature_1_m: 106.138, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -130.0, speed_m_s: 0.0745295, curvature_1_m: 103.223, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -120.0, speed_m_s: 0.0711957, curvature_1_m: 99.7736, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -110.0, speed_m_s: 0.0683053, curvature_1_m: 95.1668, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.0661223, curvature_1_m: 89.1719, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -90.0, speed_m_s: 0.06469, curvature_1_m: 81.8034, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -80.0, speed_m_s: 0.0640832, curvature_1_m: 73.1406, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -70.0, speed_m_s: 0.0643467, curvature_1_m: 63.4014, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -60.0, speed_m_s: 0.0655317, curvature_1_m: 52.8491, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.0762271, curvature_1_m: 25.6171, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -40.0, speed_m_s: 0.0771286, curvature_1_m: 16.4134, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -30.0, speed_m_s: 0.0780858, curvature_1_m: 12.2414, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -20.0, speed_m_s: 0.0788417, curvature_1_m: 8.11808, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -10.0, speed_m_s: 0.0795621, curvature_1_m: 4.04905, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.0800086, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 10.0, speed_m_s: 0.0795621, curvature_1_m: -4.04905, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 20.0, speed_m_s: 0.0788417, curvature_1_m: -8.11808, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 30.0, speed_m_s: 0.0780858, curvature_1_m: -12.2414, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 40.0, speed_m_s: 0.0771286, curvature_1_m: -16.4134, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.0762271, curvature_1_m: -25.6171, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 60.0, speed_m_s: 0.0655317, curvature_1_m: -52.8491, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 70.0, speed_m_s: 0.0643467, curvature_1_m: -63.4014, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 80.0, speed_m_s: 0.0640832, curvature_1_m: -73.1406, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 90.0, speed_m_s: 0.06469, curvature_1_m: -81.8034, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.0661223, curvature_1_m: -89.1719, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 110.0, speed_m_s: 0.0683053, curvature_1_m: -95.1668, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 120.0, speed_m_s: 0.0711957, curvature_1_m: -99.7736, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 130.0, speed_m_s: 0.0745295, curvature_1_m: -103.223, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 140.0, speed_m_s: 0.0778842, curvature_1_m: -106.138, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0814573, curvature_1_m: -108.023, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 160.0, speed_m_s: 0.0849339, curvature_1_m: -109.307, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 170.0, speed_m_s: 0.0878695, curvature_1_m: -110.152, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 180.0, speed_m_s: 0.0901805, curvature_1_m: -110.718, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 190.0, speed_m_s: 0.0915206, curvature_1_m: -111.124, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0919296, curvature_1_m: -111.375, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 210.0, speed_m_s: 0.0911908, curvature_1_m: -111.583, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 220.0, speed_m_s: 0.0890957, curvature_1_m: -111.735, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 230.0, speed_m_s: 0.0858295, curvature_1_m: -111.679, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 240.0, speed_m_s: 0.0810098, curvature_1_m: -111.592, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0758889, curvature_1_m: -111.195, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 7.79135, speed_m_s: 0.000600058}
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
    - [92.33988946273745, 92.33988946273745, 92.33988946273745, 70.25381520129643, 59.525189125432604, 59.525189125432604,
      59.525189125432604, 59.525189125432604, 59.525189125432604, 59.525189125432604, 59.525189125432604, 59.525189125432604,
      59.525189125432604, 59.525189125432604, 59.525189125432604, 59.525189125432604, 59.525189125432604, 59.525189125432604,
      40.60622484049935, 39.12031184250286, 39.12031184250286, 39.12031184250286, 39.12031184250286, 39.12031184250286, 12.146653287588123,
      6.892264536872972e-13, -12.146653287588876, -39.120311842503384, -39.120311842503384, -39.120311842503384, -39.120311842503384,
      -39.120311842503384, -40.606224840502904, -59.52518912541762, -59.52518912541762, -59.52518912541762, -59.52518912541762,
      -59.52518912541762, -59.52518912541762, -59.52518912541762, -59.52518912541762, -59.52518912541762, -59.52518912541762,
      -59.52518912541762, -59.52518912541762, -59.52518912541762, -59.52518912541762, -70.25381520129949, -92.33988946273271,
      -92.33988946273271, -92.33988946273271]
    - [63.07130017424099, 63.07130017424099, 63.07130017424099, 63.07130017424099, 63.07130017424099, 63.07130017424099, 63.07130017424099,
      63.07130017424099, 63.07130017424099, 63.07130017424099, 63.07130017424099, 63.07130017424099, 63.07130017424099, 63.07130017424099,
      63.07130017424099, 63.07130017424099, 63.07130017424099, 46.250178788674724, 40.28001139761981, 40.28001139761981, 39.3192270228382,
      39.3192270228382, 39.3192270228382, 35.084766529500875, 5.230323645672318, -7.993605777301127e-13, -5.230323645670413,
      -35.08476652949966, -39.31922702285825, -39.31922702285825, -39.31922702285825, -40.28001139771986, -40.28001139771986,
      -46.25017878875454, -63.071300174020145, -63.071300174020145, -63.071300174020145, -63.071300174020145, -63.071300174020145,
      -63.071300174020145, -63.071300174020145, -63.071300174020145, -63.071300174020145, -63.071300174020145, -63.071300174020145,
      -63.071300174020145, -63.071300174020145, -63.071300174020145, -63.071300174020145, -63.071300174020145, -63.071300174020145]
    - [70.1877877499873, 70.1877877499873, 70.1877877499873, 70.1877877499873, 70.1877877499873, 70.1877877499873, 70.1877877499873,
      70.1877877499873, 70.1877877499873, 70.1877877499873, 70.1877877499873, 70.1877877499873, 70.1877877499873, 70.1877877499873,
      70.1877877499873, 70.1877877499873, 70.1877877499873, 46.08740685422184, 43.05527800894404, 43.05527800894404, 39.41201369584025,
      36.61769271071763, 35.11038015819018, 34.26345782110758, 8.624526412560272, 2.6290081223123707e-13, -8.624526412560378,
      -34.26345782110684, -35.11038015818272, -36.61769271070794, -39.41201369581628, -43.055278008815684, -43.055278008815684,
      -46.08740685441463, -70.1877877499804, -70.1877877499804, -70.1877877499804, -70.1877877499804, -70.1877877499804, -70.1877877499804,
      -70.1877877499804, -70.1877877499804, -70.1877877499804, -70.1877877499804, -70.1877877499804, -70.1877877499804, -70.1877877499804,
      -70.1877877499804, -70.1877877499804, -70.1877877499804, -70.1877877499804]
    - [85.23887534893511, 85.23887534893511, 85.23887534893511, 85.23887534893511, 85.23887534893511, 85.23887534893511, 85.23887534893511,
      85.23887534893511, 85.23887534893511, 85.23887534893511, 85.23887534893511, 85.23887534893511, 85.23887534893511, 85.23887534893511,
      85.23887534893511, 82.62078839780507, 82.62078839780507, 55.2286060158357, 49.89068024066594, 49.10668289105074, 44.90424373993142,
      37.515957567518036, 33.16560665733413, 25.692904775342804, 15.691142578973633, 3.481659405224491e-13, -15.691142578975672,
      -25.69290477534478, -33.16560665733055, -37.51595756751997, -44.90424373996274, -49.1066828911876, -49.89068024077546,
      -55.228606016121084, -82.62078839736878, -82.62078839736878, -85.23887535000605, -85.23887535000605, -85.23887535000605,
      -85.23887535000605, -85.23887535000605, -85.23887535000605, -85.23887535000605, -85.23887535000605, -85.23887535000605,
      -85.23887535000605, -85.23887535000605, -85.23887535000605, -85.23887535000605, -85.23887535000605, -85.23887535000605]
    - [98.22951638902079, 98.22951638902079, 98.22951638902079, 98.22951638902079, 98.22951638902079, 98.22951638902079, 98.22951638902079,
      98.22951638902079, 98.22951638902079, 98.22951638902079, 98.22951638902079, 98.22951638902079, 98.22951638902079, 98.22951638902079,
      98.22951638902079, 69.94562171011309, 69.94562171011309, 54.54126004860576, 52.970578233149034, 52.970578233149034,
      46.97367586245888, 42.43958699994582, 38.31421703838153, 24.45732206534651, 11.392692745178458, -9.237055564881302e-13,
      -11.39269274517926, -24.45732206533475, -38.3142170384056, -42.43958699994111, -46.97367586242609, -52.97057823290777,
      -52.97057823290777, -54.54126004801479, -69.94562170923574, -69.94562170923574, -98.22951639376322, -98.22951639376322,
      -98.22951639376322, -98.22951639376322, -98.22951639376322, -98.22951639376322, -98.22951639376322, -98.22951639376322,
      -98.22951639376322, -98.22951639376322, -98.22951639376322, -98.22951639376322, -98.22951639376322, -98.22951639376322,
      -98.22951639376322]
    - [105.78770626132221, 105.78770626132221, 105.78770626132221, 105.78770626132221, 105.78770626132221, 105.78770626132221,
      105.78770626132221, 105.78770626132221, 105.78770626132221, 105.78770626132221, 105.78770626132221, 105.78770626132221,
      105.78770626132221, 105.78770626132221, 83.67360896388263, 68.46616800922348, 68.46616800922348, 51.67567126275616,
      50.134587596937486, 50.134587596937486, 47.76741542065306, 42.17263399731384, 35.1490765970413, 26.288696138882855,
      13.007376498822211, -2.1458390619955026e-12, -13.00737649881502, -26.288696138902836, -35.14907659703415, -42.17263399721723,
      -47.76741542084377, -50.13458759722764, -50.13458759722764, -51.67567126523473, -68.46616800768417, -68.46616800768417,
      -83.67360896543099, -105.78770624516524, -105.78770624516524, -105.78770624516524, -105.78770624516524, -105.78770624516524,
      -105.78770624516524, -105.78770624516524, -105.78770624516524, -105.78770624516524, -105.78770624516524, -105.78770624516524,
      -105.78770624516524, -105.78770624516524, -105.78770624516524]
    - [108.44319828007946, 108.44319828007946, 108.44319828007946, 108.44319828007946, 108.44319828007946, 108.44319828007946,
      108.44319828007946, 108.44319828007946, 108.44319828007946, 108.44319828007946, 108.44319828007946, 108.44319828007946,
      108.44319828007946, 108.44319828007946, 67.13956540965442, 67.13956540965442, 67.13956540965442, 46.40494656099754,
      45.96886042876013, 45.96886042876013, 42.703074299267996, 38.78752544787669, 31.96336807111461, 21.454347509028807,
      10.705751290588395, -5.897504706808832e-13, -10.705751290583393, -21.454347509064476, -31.963368070962275, -38.78752544828991,
      -42.703074298809746, -45.96886042823644, -45.96886042823644, -46.404946555418476, -67.13956541589837, -67.13956541589837,
      -67.13956541589837, -108.44319825472738, -108.44319825472738, -108.44319825472738, -108.44319825472738, -108.44319825472738,
      -108.44319825472738, -108.44319825472738, -108.44319825472738, -108.44319825472738, -108.44319825472738, -108.44319825472738,
      -108.44319825472738, -108.44319825472738, -108.44319825472738]
    - [110.66709377974398, 110.66709377974398, 110.66709377974398, 110.66709377974398, 110.66709377974398, 110.66709377974398,
      110.66709377974398, 110.66709377974398, 110.66709377974398, 110.66709377974398, 110.66709377974398, 110.66709377974398,
      110.66709377974398, 102.89506323392168, 62.90813647416455, 62.90813647416455, 62.90813647416455, 48.091085748645305,
      39.404208213687404, 39.404208213687404, 38.77007015307563, 31.944827736640185, 26.41989760006871, 18.707133018680608,
      9.616758215663367, 9.592326932761353e-13, -9.61675821566621, -18.707133018683656, -26.41989760001578, -31.944827737059512,
      -38.77007015105522, -39.4042082185578, -39.4042082185578, -48.09108571790537, -62.90813646158347, -62.90813646158347,
      -62.90813646158347, -102.8950630448013, -110.66709403800527, -110.66709403800527, -110.66709403800527, -110.66709403800527,
      -110.66709403800527, -110.66709403800527, -110.66709403800527, -110.66709403800527, -110.66709403800527, -110.66709403800527,
      -110.66709403800527, -110.66709403800527, -110.66709403800527]
    - [111.62294267785109, 111.62294267785109, 111.62294267785109, 111.62294267785109, 111.62294267785109, 111.62294267785109,
      111.62294267785109, 111.62294267785109, 111.62294267785109, 111.62294267785109, 111.62294267785109, 111.62294267785109,
      111.62294267785109, 103.67080377128465, 69.88269402007236, 62.7400585025199, 59.54233292638858, 59.54233292638858, 40.11327696192682,
      31.811785682144375, 31.811785682144375, 27.336013449371414, 20.56019980495755, 13.616641148403453, 6.5414528486705095,
      1.7692514120426495e-12, -6.541452848675888, -13.616641148376615, -20.56019980505262, -27.336013448992247, -31.811785683241354,
      -31.811785683241354, -40.11327693194069, -59.5423329509408, -59.5423329509408, -62.74005851935698, -69.88269394430638,
      -103.67080471242542, -111.62294166874561, -111.62294166874561, -111.62294166874561, -111.62294166874561, -111.62294166874561,
      -111.62294166874561, -111.62294166874561, -111.62294166874561, -111.62294166874561, -111.62294166874561, -111.62294166874561,
      -111.62294166874561, -111.62294166874561]
    - [112.01099708236035, 112.01099708236035, 112.01099708236035, 112.01099708236035, 112.01099708236035, 112.01099708236035,
      112.01099708236035, 112.01099708236035, 112.01099708236035, 112.01099708236035, 112.01099708236035, 112.01099708236035,
      112.01099708236035, 112.01099708236035, 77.10716929359694, 56.133458377309104, 52.19102119902558, 52.19102119902558,
      50.4523068054415, 33.473468209943505, 20.68377499647461, 18.89626345400771, 16.172145791148907, 10.760083533577117,
      5.15393787480663, 9.734435479913373e-13, -5.153937874811426, -10.760083533539976, -16.172145791313746, -18.896263453539333,
      -20.68377499724655, -33.47346820914334, -50.45230674394069, -52.19102125084316, -52.19102125084316, -56.13345796778851,
      -77.10716961314748, -112.01099982185576, -112.01099982185576, -112.01099982185576, -112.01099982185576, -112.01099982185576,
      -112.01099982185576, -112.01099982185576, -112.01099982185576, -112.01099982185576, -112.01099982185576, -112.01099982185576,
      -112.01099982185576, -112.01099982185576, -112.01099982185576]
    - [112.23005385001089, 112.23005385001089, 112.23005385001089, 112.23005385001089, 112.23005385001089, 112.23005385001089,
      112.23005385001089, 112.23005385001089, 112.23005385001089, 112.23005385001089, 112.23005385001089, 112.23005385001089,
      112.23005385001089, 112.23005385001089, 84.1991143601212, 49.02480970533378, 48.80237036620514, 44.95148723274208, 41.88376840742332,
      39.87510976573445, 24.03854966642406, 15.944673647438961, 9.051097139551487, 6.8867337442361105, 3.546890031064933,
      3.808509063674137e-12, -3.5468900310765434, -6.88673374422045, -9.051097139542179, -15.94467364752255, -24.038549665894074,
      -39.87510977849633, -41.883768411408916, -44.95148726430272, -48.80237018352831, -49.02481004699217, -84.199115768578,
      -112.2300471658865, -112.2300471658865, -112.2300471658865, -112.2300471658865, -112.2300471658865, -112.2300471658865,
      -112.2300471658865, -112.2300471658865, -112.2300471658865, -112.2300471658865, -112.2300471658865, -112.2300471658865,
      -112.2300471658865, -112.2300471658865]
    - [111.87046957851264, 111.87046957851264, 111.87046957851264, 111.87046957851264, 111.87046957851264, 111.87046957851264,
      111.87046957851264, 111.87046957851264, 111.87046957851264, 111.87046957851264, 111.87046957851264, 111.87046957851264,
      111.36760825122602, 111.36760825122602, 104.2788696696881, 66.93971865373638, 48.24902059270793, 40.49952669368042,
      35.502049148572, 33.01098972661557, 30.87344450126877, 26.288160570274577, 11.486182573480157, 7.452495116829411, 4.06833946215562,
      1.5063505998114124e-12, -4.068339462160665, -7.452495116819932, -11.486182573425637, -26.28816057096668, -30.87344449972594,
      -33.01098972252701, -35.502049149312946, -40.49952667028885, -48.24902061951304, -66.93971965220248, -104.27887231281531,
      -111.36760832210518, -111.36760832210518, -111.87048751349462, -111.87048751349462, -111.87048751349462, -111.87048751349462,
      -111.87048751349462, -111.87048751349462, -111.87048751349462, -111.87048751349462, -111.87048751349462, -111.87048751349462,
      -111.87048751349462, -111.87048751349462]
    - [111.93583160529336, 111.93583160529336, 111.93583160529336, 111.93583160529336, 111.93583160529336, 111.93583160529336,
      111.93583160529336, 111.93583160529336, 111.93583160529336, 111.93583160529336, 111.93583160529336, 111.322561935906,
      108.40275864145839, 108.40275864145839, 108.40275864145839, 78.43174593902923, 42.93621246764599, 40.85720602695367,
      31.418613750770255, 25.251487437280296, 21.149576566609582, 18.005441551293053, 16.20703692546794, 11.65953101832266,
      5.643534532474817, -1.8047785488306545e-12, -5.643534532465779, -11.659531018355011, -16.207036925420063, -18.00544155092463,
      -21.149576568052545, -25.251487438087935, -31.41861374963294, -40.85720603726487, -42.9362125195418, -78.431745882893,
      -108.40275717568147, -108.40275717568147, -108.40275717568147, -111.32256689471052, -111.93578391815343, -111.93578391815343,
      -111.93578391815343, -111.93578391815343, -111.93578391815343, -111.93578391815343, -111.93578391815343, -111.93578391815343,
      -111.93578391815343, -111.93578391815343, -111.93578391815343]
    - [111.83727763575556, 111.83727763575556, 111.83727763575556, 111.83727763575556, 111.83727763575556, 111.83727763575556,
      111.83727763575556, 111.83727763575556, 111.83727763575556, 111.45862656714228, 110.30713298786198, 110.01998000962632,
      108.8981879259584, 104.67699406627078, 104.67699406627078, 97.75242964113713, 58.307109496333545, 36.45892340260163,
      31.647861376556463, 31.647861376556463, 20.28616888981555, 14.73801791213252, 11.557322724721637, 7.380978261949231,
      3.810684556756165, -1.4779288903810084e-12, -3.810684556751383, -7.380978261947519, -11.557322724769719, -14.738017912155286,
      -20.28616888947723, -31.647861375104775, -31.647861375104775, -36.458923454918214, -58.30710945127401, -97.75242916723383,
      -104.67699468395588, -104.67699468395588, -108.89818936555488, -110.01997589850009, -110.3071738029903, -111.45860973733626,
      -111.83741945532279, -111.83741945532279, -111.83741945532279, -111.83741945532279, -111.83741945532279, -111.83741945532279,
      -111.83741945532279, -111.83741945532279, -111.83741945532279]
    - [111.69523383330672, 111.69523383330672, 111.69523383330672, 111.69523383330672, 111.69523383330672, 111.69523383330672,
      111.69523383330672, 111.69523383330672, 111.33616728544914, 110.7137669796359, 109.7334421072399, 108.39640118387553,
      106.87316629678216, 104.05544230458054, 99.17708473623995, 96.54904065943452, 89.88087565244976, 74.16998481162861,
      39.844044384140005, 25.356602701422453, 21.292084840865236, 17.749916616277524, 12.865537540751774, 7.698578806294293,
      4.126716267826453, 2.7426949600339867e-12, -4.126716267838027, -7.698578806266717, -12.865537540733776, -17.749916616395204,
      -21.292084840753297, -25.356602701942812, -39.844044400692844, -74.16998468524946, -89.88087571906247, -96.54904034256218,
      -99.17708538016434, -104.05544013781655, -106.87316964668696, -108.39638835284333, -109.73344171176662, -110.71372609234946,
      -111.3361299340045, -111.69480339185326, -111.69480339185326, -111.69480339185326, -111.69480339185326, -111.69480339185326,
      -111.69480339185326, -111.69480339185326, -111.69480339185326]
    - [111.52646523890607, 111.52646523890607, 111.52646523890607, 111.52646523890607, 111.52646523890607, 111.52646523890607,
      111.52646523890607, 111.24446551158888, 110.75250728602931, 110.29161052578607, 109.39300436011877, 107.54069124148764,
      105.26256594701702, 102.94737668134331, 97.0733044963992, 94.58306076317052, 94.58306076317052, 93.55072874435379, 53.45720813679799,
      28.690234358820724, 24.1506868147355, 20.486537221481093, 13.511909028982451, 6.70298025504929, 3.098283429239963, 1.9895196601282805e-13,
      -3.098283429217979, -6.70298025520399, -13.511909028383137, -20.486537223632382, -24.150686807832024, -28.690234376059287,
      -53.45720809055077, -93.55072881060485, -94.58306095668273, -94.58306095668273, -97.07330405347653, -102.94737746640325,
      -105.2625656398137, -107.54070242726357, -109.39300141065993, -110.29165217360222, -110.75254830753714, -111.24495063822523,
      -111.52717117231919, -111.52717117231919, -111.52717117231919, -111.52717117231919, -111.52717117231919, -111.52717117231919,
      -111.52717117231919]
    - [111.55233833465196, 111.55233833465196, 111.55233833465196, 111.55233833465196, 111.55233833465196, 111.55233833465196,
      111.35180591329288, 111.06972112040617, 110.58620060031998, 109.99835173085226, 108.91649889691445, 107.55864242597642,
      104.98648732040006, 101.7781502820612, 97.55967406444995, 92.40832442267593, 84.28796342085069, 78.00630220432188, 63.2763726723568,
      63.12992858015615, 26.59160390911749, 15.481354794650038, 13.252097021590899, 8.298812965458623, 4.240113542377053,
      -1.242028702108655e-10, -4.240113541737479, -8.298812968026688, -13.252097012425807, -15.481354823777899, -26.59160382540466,
      -63.12992880037282, -63.276372136594205, -78.00630342158082, -84.28796080990276, -92.40832977763938, -97.55966346347174,
      -101.7781708486295, -104.98644756531084, -107.55872043991243, -108.91634073419058, -109.99869014246468, -110.58543410796511,
      -111.07152275359029, -111.34778717546575, -111.55885965130435, -111.55885965130435, -111.55885965130435, -111.55885965130435,
      -111.55885965130435, -111.55885965130435]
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
    - [0.0005831019085134903, 0.0006212458975018566, 0.0009531206202735478, 0.0015282492419825388, 0.0022234255354529647,
      0.0029125349353728387, 0.003300153301619966, 0.0032766029438840213, 0.004137140896248722, 0.006641515292133308, 0.010997200112022175,
      0.012021257487019085, 0.0122827557969193, 0.01241834775961504, 0.011854507530311323, 0.011067666809052103, 0.009412824225994687,
      0.010850064866795319, 0.01212307916895046, 0.010896448956410343, 0.009126171338725564, 0.007898482390904182, 0.00686042715976945,
      0.005583313375256291, 0.006288781542838753, 0.005800978431163884, 0.006288781542838715, 0.0055833133752562075, 0.006860427159769429,
      0.007898482390904304, 0.00912617133872562, 0.010896448956410636, 0.01212307916895079, 0.010850064866795274, 0.009412824225994718,
      0.011067666809051942, 0.011854507530311809, 0.012418347759612938, 0.012282755796924734, 0.01202125748701798, 0.010997200112029683,
      0.006641515292094134, 0.004137140896287526, 0.003276602943814385, 0.003300153301769317, 0.0029125349356414324, 0.00222342553526315,
      0.0015282492419146025, 0.0009531206205504563, 0.0006212458986937302, 0.0005831019084247611]
    - [0.0012080869228099983, 0.0018728558428913224, 0.002797083650099149, 0.003629487681799731, 0.0026859883562785625, 0.001298092842468891,
      0.002242333090280536, 0.005593905745435103, 0.009253409702150255, 0.01119821163713097, 0.012771092791610233, 0.013878026179402534,
      0.013952961701216121, 0.013452096918629744, 0.012521020582940296, 0.011271083779096584, 0.01195431379810642, 0.013570529678427085,
      0.012895471809760927, 0.011598195333113615, 0.00956325696497266, 0.008248204847359587, 0.007388220833355018, 0.006798625296075272,
      0.008448450493929787, 0.009326692278877058, 0.00844845049392989, 0.006798625296074444, 0.00738822083335548, 0.008248204847359178,
      0.009563256964971798, 0.011598195333113535, 0.012895471809762029, 0.013570529678428202, 0.011954313798105074, 0.011271083779086305,
      0.012521020582909407, 0.013452096918692195, 0.013952961701469209, 0.013878026179500978, 0.012771092790939628, 0.011198211635958308,
      0.009253409702539623, 0.005593905745942256, 0.002242333099030658, 0.0012980928601835236, 0.0026859883483037333, 0.0036294876837060413,
      0.0027970836806418715, 0.0018728558602726744, 0.0012080869071226146]
    - [0.003325037945880618, 0.0032198994431704535, 0.003690602288449328, 0.004236196452011734, 0.004110309016227202, 0.00431361764112538,
      0.0069754791125807404, 0.010912403841033244, 0.014337305840580157, 0.01572819663820755, 0.016213249145984772, 0.016524293983972038,
      0.01619772847629264, 0.015396570001773446, 0.014098145548387788, 0.012941667724027774, 0.01377472243221898, 0.015050132324370729,
      0.01357439627224251, 0.012364472135019443, 0.010893906496097377, 0.009210554888008501, 0.00826449843317252, 0.007737126045698224,
      0.008741909127294797, 0.009323498410788025, 0.008741909127295623, 0.00773712604569794, 0.008264498433171985, 0.009210554888008449,
      0.010893906496098355, 0.012364472135019995, 0.01357439627224113, 0.01505013232436904, 0.013774722432220656, 0.012941667724037332,
      0.014098145548393231, 0.015396570001776185, 0.016197728476072384, 0.016524293983661377, 0.016213249146384195, 0.015728196639725762,
      0.014337305841973574, 0.010912403836761437, 0.006975479086372435, 0.004313617630409289, 0.004110309015221568, 0.004236196441303908,
      0.0036906022536371506, 0.0032198994227629644, 0.0033250379491655676]
    - [0.0049298517039007275, 0.004978905965602745, 0.005149389163225488, 0.006159196424407405, 0.009476573768519254, 0.012855544243543588,
      0.01614875938020805, 0.018092866669010152, 0.01945404867867316, 0.020487478696866727, 0.020843235864407162, 0.020288096458137353,
      0.019366338029334865, 0.018285462715277593, 0.01679152384974359, 0.016427083170531622, 0.015684308706969435, 0.015620067707197573,
      0.014250506181042644, 0.013209878364588208, 0.012915132598964095, 0.011407525033256344, 0.010453759691305088, 0.0094805877051548,
      0.008639496035528433, 0.008383608080789452, 0.008639496035528995, 0.009480587705154236, 0.010453759691305128, 0.011407525033258028,
      0.012915132598964874, 0.013209878364586992, 0.014250506181042892, 0.01562006770719758, 0.015684308706969664, 0.016427083170540428,
      0.016791523849763672, 0.01828546271523999, 0.019366338029395063, 0.02028809645886394, 0.020843235864489777, 0.020487478694738336,
      0.019454048674905952, 0.018092866676274712, 0.01614875929675925, 0.012855544214471475, 0.009476573831284094, 0.006159196459393913,
      0.005149389165557423, 0.004978905986310093, 0.004929851742655115]
    - [0.006485429179823437, 0.00913367078524233, 0.01130009663291174, 0.014809447479087374, 0.018635476187751798, 0.02029733579534109,
      0.022141013408908203, 0.023922144242455923, 0.02518946404591789, 0.025601876110877976, 0.025350645620546522, 0.024515708963454664,
      0.02323042623829186, 0.02189375646162049, 0.019958082838064002, 0.019457970442049385, 0.017891505100953557, 0.017556154296438673,
      0.0160716289710354, 0.01425226411696422, 0.013597039565957288, 0.013452558336011762, 0.013214710296560999, 0.01233627568430228,
      0.012127775752096377, 0.012112536218212323, 0.012127775752095477, 0.012336275684301153, 0.013214710296560855, 0.013452558336010209,
      0.01359703956595563, 0.01425226411696841, 0.016071628971041356, 0.017556154296449324, 0.017891505100950167, 0.019457970442040964,
      0.019958082838055145, 0.021893756461628503, 0.023230426238437737, 0.02451570896222141, 0.025350645618811254, 0.0256018761155134,
      0.025189464052599624, 0.02392214425217072, 0.022141013393408886, 0.020297336003483223, 0.018635476269719883, 0.014809447513562224,
      0.011300096862222024, 0.009133670943551877, 0.006485429143141458]
    - [0.014723254586460875, 0.016550652640854837, 0.019586485018545388, 0.02293169676863018, 0.02416145825535595, 0.025616641920878036,
      0.028279281600123895, 0.030215677163557844, 0.031090764925357686, 0.03095485770836699, 0.030116766102943608, 0.028784322664172718,
      0.027347704480425995, 0.025180860870668533, 0.022060729342335134, 0.02148280916359577, 0.01999462813852256, 0.019791353399264834,
      0.018999641406989915, 0.016894033836489387, 0.015067436200356402, 0.014125508047251004, 0.013867620991802018, 0.014181791694452401,
      0.014189766248495439, 0.014079225944737985, 0.014189766248495387, 0.014181791694453818, 0.013867620991802486, 0.014125508047251286,
      0.01506743620036305, 0.016894033836481172, 0.018999641406976894, 0.01979135339926863, 0.01999462813852971, 0.02148280916360703,
      0.022060729342327206, 0.025180860870699866, 0.02734770448002403, 0.028784322665392048, 0.03011676610820991, 0.030954857703367387,
      0.031090764901280626, 0.03021567714694449, 0.02827928165006719, 0.025616642393977287, 0.02416145785685161, 0.022931696412805236,
      0.01958648468220593, 0.016550652416319502, 0.014723254627065651]
    - [0.0225450945944822, 0.023838416879657917, 0.02567781964463793, 0.027252211341618985, 0.029404625072990846, 0.03294156445169118,
      0.035461707423678344, 0.036424603982601424, 0.0368000055631104, 0.036267767559547186, 0.03524178891255329, 0.03354647417003503,
      0.031686318850459395, 0.027616129822407857, 0.0238470660159711, 0.02374514782146399, 0.02226965589956303, 0.021945191350778725,
      0.021059452052504923, 0.02000278809271801, 0.018895342481045324, 0.01710800229248351, 0.015949686401670042, 0.01536978514649865,
      0.015107783646944527, 0.01532525546926565, 0.015107783646945013, 0.015369785146495145, 0.015949686401667898, 0.017108002292484957,
      0.01889534248103688, 0.020002788092712092, 0.021059452052565198, 0.021945191350723592, 0.02226965589959493, 0.023745147821410035,
      0.023847066015953357, 0.02761612982356984, 0.03168631885219052, 0.03354647417364759, 0.0352417888990604, 0.03626776755813474,
      0.036800005621907106, 0.03642460404723364, 0.0354617072606016, 0.032941564109530336, 0.029404623909699508, 0.027252211952866246,
      0.02567782041215096, 0.02383841710636579, 0.02254509477103862]
    - [0.02885821201316374, 0.029418741061609, 0.030666017425247355, 0.03334858290391066, 0.037183680559619445, 0.04009057762159347,
      0.04210646453888778, 0.042741797163350845, 0.04272685908611283, 0.041774108627942855, 0.040268461497368124, 0.038101011658337576,
      0.03605247632788926, 0.030666567492027924, 0.02586120293041645, 0.02574576954351732, 0.024721147333340375, 0.02436083869957188,
      0.023307223991561248, 0.022124273644426654, 0.021315366965533048, 0.020622326944268195, 0.020217823107784645, 0.01948321545332236,
      0.01923790772664485, 0.019589162679433902, 0.019237907726641565, 0.019483215453331034, 0.020217823107795095, 0.02062232694426624,
      0.02131536696552301, 0.022124273644456613, 0.02330722399162783, 0.024360838699523307, 0.02472114733350325, 0.02574576954328963,
      0.02586120293055942, 0.03066656749418303, 0.03605247633045865, 0.03810101164872593, 0.040268461508393395, 0.04177410867630169,
      0.04272685895202133, 0.04274179695920948, 0.04210646471449783, 0.04009057863398263, 0.03718368255550993, 0.0333485855261724,
      0.03066601889866992, 0.02941874165265301, 0.02885821158719984]
    - [0.03424043514668049, 0.03514107589931086, 0.03692211190105371, 0.04044430458765995, 0.044618109761861494, 0.047173729142746736,
      0.04879523841161115, 0.04921028081991893, 0.0491519829472085, 0.04759142181552255, 0.0457030727530391, 0.04305985530275824,
      0.040735227078283115, 0.03504175785990111, 0.029335351151018922, 0.02829314226666779, 0.027430362186409957, 0.026633224136985937,
      0.025731379223047492, 0.02447940027392566, 0.02373638820343585, 0.023286416919743147, 0.02304022462366421, 0.023221993866267474,
      0.023738076642813508, 0.02425644252402779, 0.023738076642822598, 0.023221993866259807, 0.023040224623617534, 0.02328641691975737,
      0.02373638820343002, 0.024479400273871264, 0.02573137922271803, 0.026633224137066366, 0.0274303621863289, 0.02829314226667712,
      0.029335351151574134, 0.03504175785543467, 0.0407352270701944, 0.04305985531305424, 0.04570307276887336, 0.04759142168192576,
      0.04915198307405451, 0.04921028162220545, 0.04879523823109994, 0.04717372668121997, 0.044618104143324164, 0.04044429683083286,
      0.03692210675500257, 0.03514107478453101, 0.034240436280785075]
    - [0.04028590666260923, 0.04127697054878914, 0.04376129890847208, 0.04794310866791075, 0.051638173313523564, 0.05407053519332779,
      0.0554244735956385, 0.05580530009271733, 0.05485006665520869, 0.053095072370049255, 0.051344381669101845, 0.04813095168141543,
      0.04557326828201276, 0.040984000308948075, 0.0336937292839634, 0.030539526317123693, 0.03036381284967503, 0.029961444004755308,
      0.029579425049373352, 0.02837831498176139, 0.027163950299115943, 0.02682445832870143, 0.027068486874284873, 0.027344064545080222,
      0.027319454897011757, 0.027436449893047502, 0.027319454897001782, 0.02734406454506213, 0.027068486874388266, 0.026824458328762527,
      0.02716395029914087, 0.028378314982175724, 0.02957942505026144, 0.02996144400538399, 0.030363812848261697, 0.030539526318282148,
      0.03369372928132053, 0.04098400029683584, 0.04557326828777184, 0.0481309516860526, 0.05134438160830739, 0.053095072546052655,
      0.05485006687069585, 0.055805298020747386, 0.055424472549092614, 0.054070541711307665, 0.051638188331026444, 0.04794313071995063,
      0.04376131480033625, 0.041276974665330236, 0.04028590365495599]
    - [0.04656098913976049, 0.04765108865788027, 0.05050798363042297, 0.054967336224143876, 0.058534644645481894, 0.0610399078700615,
      0.06200936657287819, 0.06190137079887843, 0.061002373263396165, 0.058947901757534955, 0.056427386427857544, 0.053448753475142774,
      0.050197538328734914, 0.04745295152556862, 0.0406041447337094, 0.03490131916311748, 0.033608698118827274, 0.03309587376712152,
      0.033105125191896394, 0.033499348394831326, 0.032493012113250536, 0.03145393414710982, 0.030856493091382216, 0.030577033644616926,
      0.030386712238580617, 0.030685430811916922, 0.030386712238572106, 0.03057703364470634, 0.030856493091458898, 0.031453934146388536,
      0.03249301211261115, 0.033499348394648576, 0.03310512519144347, 0.03309587376500971, 0.033608698120035294, 0.034901319172777376,
      0.04060414473004129, 0.04745295149387945, 0.05019753837005264, 0.053448753411768316, 0.05642738654855356, 0.058947901629472,
      0.06100237244608611, 0.061901373383055645, 0.062009374150369896, 0.06103989265489374, 0.05853460573308976, 0.05496727904166218,
      0.05050794169340831, 0.047651063149043986, 0.04656099662481541]
    - [0.05268558117785107, 0.05403065463536265, 0.05722334225785608, 0.062005068047483874, 0.06535017920295937, 0.06758349693191157,
      0.06843054031543572, 0.06827719767416549, 0.06681254306151127, 0.06481873489788641, 0.061860483829658114, 0.058916347585946036,
      0.05490071460250287, 0.0522227268411749, 0.048280432913881684, 0.043344018789297764, 0.04024537929021565, 0.03771486102422142,
      0.036532166738929575, 0.037095444004344544, 0.03787455969866682, 0.03814694916651374, 0.03744628344043719, 0.036835686933043836,
      0.03665039727757709, 0.03679430872033044, 0.03665039727766182, 0.03683568693256585, 0.037446283439009825, 0.038146949166068714,
      0.03787455969994039, 0.037095444004380966, 0.03653216673828608, 0.03771486102577033, 0.04024537929330214, 0.04334401880018433,
      0.04828043295121757, 0.052222726789585866, 0.054900714673936805, 0.05891634745525196, 0.061860484088256756, 0.06481873427122481,
      0.06681254534101003, 0.06827719910698209, 0.06843051711151407, 0.06758351515431277, 0.06535028910380503, 0.06200518803198525,
      0.05722348336100911, 0.05403069207632713, 0.052685563467528854]
    - [0.05887537309320208, 0.060343301082546055, 0.06359153101258581, 0.0685249774829921, 0.07195692168900715, 0.07394756059626184,
      0.07479980027797144, 0.07415144000297161, 0.07287604416944005, 0.07057397493768211, 0.06730022618335485, 0.06413289383160836,
      0.06056522073965294, 0.05685312039059006, 0.053909454657915495, 0.051035936634062834, 0.049173137323192624, 0.0473224535526909,
      0.044137206418945495, 0.042233047410263104, 0.04185835237513657, 0.043071017710564916, 0.04413225531204049, 0.0446597361448174,
      0.04484797991156353, 0.045147372811596136, 0.04484797991182027, 0.0446597361444462, 0.044132255311552085, 0.043071017712773996,
      0.041858352373224564, 0.04223304741026124, 0.04413720643166592, 0.047322453576734945, 0.04917313732072013, 0.051035936586851204,
      0.053909454721145895, 0.05685312031169148, 0.060565220865602475, 0.06413289363287966, 0.06730022655820687, 0.07057397415741508,
      0.07287604462160382, 0.07415143392493562, 0.07479983075604862, 0.07394759736327063, 0.07195662839956984, 0.0685246873275027,
      0.06359117500505784, 0.06034318136538133, 0.05887541375181703]
    - [0.0649264043543197, 0.06661183300790466, 0.06999958202156446, 0.07487080406655232, 0.07829201389785373, 0.08026818689251644,
      0.08080765357824823, 0.0800111302649249, 0.0786916538780801, 0.07622925228729092, 0.07314481608719209, 0.06919679682898372,
      0.06562865812444024, 0.06204139417377753, 0.05865884962054287, 0.056228241769407064, 0.05616395954692112, 0.057502308389327954,
      0.05742693462073618, 0.05543584940121827, 0.05186808950669032, 0.05033376685158222, 0.050173340744580984, 0.050991342088538366,
      0.0517476057796254, 0.052273355614932265, 0.05174760577944562, 0.050991342088576634, 0.050173340746170386, 0.05033376684996076,
      0.051868089486739606, 0.05543584938756107, 0.057426934633107184, 0.05750230839443171, 0.05616395952562264, 0.056228241681374545,
      0.05865884970530135, 0.06204139404926645, 0.06562865833130066, 0.06919679643419904, 0.07314481673367279, 0.07622925135208099,
      0.07869165777029964, 0.08001112543099714, 0.08080764987486572, 0.0802680115105858, 0.07829247926478615, 0.07487205840855232,
      0.06999997573866068, 0.06661255751963402, 0.0649263020008998]
    - [0.07048062073968894, 0.07207258038476574, 0.07580259665559166, 0.08091102307902553, 0.08405667665171912, 0.08611118414889787,
      0.08650470760185693, 0.08602965692023451, 0.08430522896532817, 0.08166363314224967, 0.07856878161974629, 0.07487574280043337,
      0.07100253991100439, 0.06735803047651322, 0.06409585900042788, 0.06118387946508116, 0.05959417862059121, 0.06122425971595306,
      0.06574852749619922, 0.06788190465767416, 0.06605626669565742, 0.06349779312861394, 0.06074791754213715, 0.05789888842178168,
      0.05688235161373214, 0.057162271175317726, 0.05688235161294474, 0.05789888842133375, 0.060747917544333806, 0.06349779312908609,
      0.06605626667211192, 0.06788190462676034, 0.06574852749717397, 0.061224259692543206, 0.05959417862466333, 0.06118387942308654,
      0.06409585908348318, 0.06735803032385874, 0.07100254020322531, 0.0748757423039801, 0.07856878277588562, 0.08166363017319439,
      0.08430523112191303, 0.08602964436699498, 0.08650477716458266, 0.08611129026634955, 0.08405684052442185, 0.08090595885881566,
      0.07580125728506003, 0.0720741935790218, 0.07048092313735403]
    - [0.07400731813109906, 0.07578815394955493, 0.07954829671443951, 0.08455017637742822, 0.08788151084355308, 0.08990944618605576,
      0.09028471542420832, 0.08972066866739178, 0.08788729720271482, 0.08517252610360851, 0.08197087523846118, 0.07854833158458231,
      0.07472803077425504, 0.07095033526052918, 0.06773074634184832, 0.06479205331932482, 0.0621016909430081, 0.062439361074876625,
      0.06657097789829103, 0.07079466209634028, 0.07344928146084892, 0.07336839271529969, 0.07085099487156468, 0.06723485555882246,
      0.06557833927941233, 0.06561377732626616, 0.06557833927846546, 0.06723485555736256, 0.0708509948703525, 0.07336839272524757,
      0.07344928151515764, 0.07079466214739571, 0.06657097787010345, 0.0624393610892234, 0.06210169089527597, 0.06479205345160988,
      0.0677307461180708, 0.07095033568732427, 0.07472802994881571, 0.07854833307668867, 0.0819708720682523, 0.08517253332825293,
      0.08788728741265563, 0.08972070603399006, 0.09028454772931584, 0.0899095803813493, 0.08788022948665772, 0.08455917197122143,
      0.07955089370921764, 0.07578212497047825, 0.07400677820469878]
    - [0.07588573227404619, 0.07773183999622892, 0.08127645419995835, 0.08641143655575506, 0.08963597590111556, 0.09167507405910456,
      0.09212072299175988, 0.0914450370904216, 0.08978016106126001, 0.08703718197236508, 0.08379752550968304, 0.07989678767961246,
      0.07631869520510848, 0.07286109735705543, 0.06937110718179966, 0.06689749937686493, 0.0648454007265313, 0.06431619736127916,
      0.06341746944185454, 0.06605866091260001, 0.07420528187634921, 0.07732203559908624, 0.07797906700329488, 0.0787724748481732,
      0.07954913682143755, 0.08019245073664642, 0.07954913682048773, 0.07877247485035495, 0.07797906700272438, 0.07732203557082803,
      0.07420528209984774, 0.06605866125676738, 0.06341746916913948, 0.06431619773368819, 0.06484540003053373, 0.06689750075706527,
      0.06937110447265127, 0.07286110260166914, 0.07631868506712909, 0.07989680760576973, 0.08379748477950269, 0.08703727100267941,
      0.08977994577308153, 0.09144563067572815, 0.0921188559232349, 0.09168149428674514, 0.0896134620102436, 0.08648586119357371,
      0.08129033378719752, 0.07769710644680881, 0.07588857726843246]
  residuals:
    curvature_1_m: [null, 0.3744, 0.348, -7.323, -14.8, -20.62, -21.32, -17.68, -7.742, -4.965, 0.4873, 9.164, 13.47, 16.81,
      20.64, 26.55, 31.53, 2.198, -1.195, 0.7204, -1.276, -0.08378, 0.3142, 1.278, -0.5893, -3.135e-13, 0.5893, -1.278, -0.3142,
      0.08378, 1.276, -0.7204, 1.195, -2.198, -31.53, -26.55, -20.64, -16.81, -13.47, -9.164, -0.4873, 4.965, 7.742, 17.68,
      21.32, 20.62, 14.8, 7.323, -0.348, -0.3744, null, -16.42, -25.35, -32.36, -28.72, -23.77, -14.68, -9.481, -7.922, -0.5198,
      8.401, 12.58, 15.62, 20.21, 24.27, 28.27, 31.87, 1.043, -1.74, 0.5451, 0.1401, -0.5912, 0.5246, -0.179, 1.043, -1.401,
      1.671e-14, 1.401, -1.043, 0.179, -0.5246, 0.5912, -0.1401, -0.5451, 1.74, -1.043, -31.87, -28.27, -24.27, -20.21, -15.62,
      -12.58, -8.401, 0.5198, 7.922, 9.481, 14.68, 23.77, 28.72, 32.36, 25.35, 16.42, -40.4, -33.53, -24.91, -14.84, -13.63,
      -13.17, -9.374, 2.495, 6.781, 10.03, 14.16, 17.34, 20.15, 22.71, 26.56, -0.8468, 1.291, -0.9518, 0.5442, -0.3581, 0.8001,
      -0.7721, -0.4878, 0.05745, 0.9587, 9.154e-14, -0.9587, -0.05745, 0.4878, 0.7721, -0.8001, 0.3581, -0.5442, 0.9518, -1.291,
      0.8468, -26.56, -22.71, -20.15, -17.34, -14.16, -10.03, -6.781, -2.495, 9.374, 13.17, 13.63, 14.84, 24.91, 33.53, 40.4,
      -25.39, -15.57, -16.86, -17.9, -17.53, -6.916, -0.9216, 2.924, 6.11, 8.42, 10.58, 12.87, 14.82, 17.31, 0.2391, -5.818,
      3.941, -1.265, 1.192, -0.6851, -0.2332, 0.4334, 1.028, -0.849, -0.5426, 4.868e-13, 0.5426, 0.849, -1.028, -0.4334, 0.2332,
      0.6851, -1.192, 1.265, -3.941, 5.818, -0.2391, -17.31, -14.82, -12.87, -10.58, -8.42, -6.11, -2.924, 0.9216, 6.916,
      17.53, 17.9, 16.86, 15.57, 25.39, -14.78, -19.1, -19.73, -20.59, -8.18, -2.676, -0.4693, 1.834, 3.33, 5.139, 6.883,
      8.152, 9.733, 16.52, -1.5, -0.5149, 7.244, -1.213, 0.237, 0.2926, 0.3148, -0.5516, -0.6615, 0.7374, 0.3389, 4.839e-13,
      -0.3389, -0.7374, 0.6615, 0.5516, -0.3148, -0.2926, -0.237, 1.213, -7.244, 0.5149, 1.5, -16.52, -9.733, -8.152, -6.883,
      -5.139, -3.33, -1.834, 0.4693, 2.676, 8.18, 20.59, 19.73, 19.1, 14.78, -17.27, -18.15, -17.96, -7.158, -3.446, -1.518,
      -0.01716, 1.022, 2.193, 3.591, 4.4, 5.821, 7.203, 3.82, -5.726, 0.2367, 7.278, -1.057, 0.5412, -0.2393, -0.1217, 0.3919,
      0.4143, -0.3576, -0.2727, 1.681e-15, 0.2727, 0.3576, -0.4143, -0.3919, 0.1217, 0.2393, -0.5412, 1.057, -7.278, -0.2367,
      5.726, -3.82, -7.203, -5.821, -4.4, -3.591, -2.193, -1.022, 0.01716, 1.518, 3.446, 7.158, 17.96, 18.15, 17.27, -14.8,
      -15.59, -7.284, -3.251, -1.563, -0.775, 0.2454, 1.239, 2.102, 2.865, 3.525, 4.239, 7.078, -1.587, -0.8872, 0.3432, 6.575,
      -1.935, 0.6423, 0.1573, -0.08085, -0.1153, -0.2464, 0.09567, 0.152, -2.886e-13, -0.152, -0.09567, 0.2464, 0.1153, 0.08085,
      -0.1573, -0.6423, 1.935, -6.575, -0.3432, 0.8872, 1.587, -7.078, -4.239, -3.525, -2.865, -2.102, -1.239, -0.2454, 0.775,
      1.563, 3.251, 7.284, 15.59, 14.8, -13.98, -7.989, -3.74, -2.056, -1.111, -0.5254, 0.1889, 0.9071, 1.536, 2.125, 2.766,
      3.342, 7.661, -0.8642, -0.878, 0.3311, 3.766, -6.384, 0.1566, 0.5813, -0.2595, 0.06376, 0.157, -0.01813, -0.0408, -2.092e-13,
      0.0408, 0.01813, -0.157, -0.06376, 0.2595, -0.5813, -0.1566, 6.384, -3.766, -0.3311, 0.878, 0.8642, -7.661, -3.342,
      -2.766, -2.125, -1.536, -0.9071, -0.1889, 0.5254, 1.111, 2.056, 3.74, 7.989, 13.98, -9.087, -4.677, -2.288, -1.313,
      -0.7407, -0.346, 0.2529, 0.3495, 1.0, 1.538, 1.923, 2.233, 6.101, -6.252, 5.459, -0.9402, -0.1848, 3.814, -4.212, 0.4575,
      0.1337, -0.2044, -0.03749, 0.06021, -0.001089, -1.8e-13, 0.001089, -0.06021, 0.03749, 0.2044, -0.1337, -0.4575, 4.212,
      -3.814, 0.1848, 0.9402, -5.459, 6.252, -6.101, -2.233, -1.923, -1.538, -1.0, -0.3495, -0.2529, 0.346, 0.7407, 1.313,
      2.288, 4.677, 9.087, -6.162, -3.217, -1.452, -0.787, -0.4653, -0.08235, 0.07779, 0.5827, 1.097, 0.9355, 1.201, 1.29,
      2.557, -9.922, 1.018, -0.1385, 0.08716, -0.6758, 3.295, -3.741, 0.6249, 0.4985, -0.177, -0.2181, -0.05755, -2.738e-14,
      0.05755, 0.2181, 0.177, -0.4985, -0.6249, 3.741, -3.295, 0.6758, -0.08716, 0.1385, -1.018, 9.922, -2.557, -1.29, -1.201,
      -0.9355, -1.097, -0.5827, -0.07779, 0.08235, 0.4653, 0.787, 1.452, 3.217, 6.162, -4.091, -2.033, -0.8892, -0.4068, -0.1994,
      -0.02365, 0.3405, 0.3507, 0.7731, 0.7735, 0.6266, 0.4829, 0.4449, 12.67, -4.342, -0.3088, 0.5203, -0.08176, -0.4384,
      3.108, -3.963, -0.8652, 0.6604, 0.4293, 0.1714, -3.277e-13, -0.1714, -0.4293, -0.6604, 0.8652, 3.963, -3.108, 0.4384,
      0.08176, -0.5203, 0.3088, 4.342, -12.67, -0.4449, -0.4829, -0.6266, -0.7735, -0.7731, -0.3507, -0.3405, 0.02365, 0.1994,
      0.4068, 0.8892, 2.033, 4.091, -2.775, -1.075, -0.3663, -0.01008, 0.09019, 0.1301, 0.3931, 0.6107, 0.6213, 0.621, 0.2522,
      0.104, -0.6406, 5.228, -10.57, 2.353, -1.007, 0.4244, -0.3619, -0.6283, 1.056, 2.687, -1.429, -0.4636, -0.3622, -3.351e-13,
      0.3622, 0.4636, 1.429, -2.687, -1.056, 0.6283, 0.3619, -0.4244, 1.007, -2.353, 10.57, -5.228, 0.6406, -0.104, -0.2522,
      -0.621, -0.6213, -0.6107, -0.3931, -0.1301, -0.09019, 0.01008, 0.3663, 1.075, 2.775, -1.782, -0.6162, -0.05237, 0.1879,
      0.3765, 0.3386, 0.3489, 0.5352, 0.3278, 0.2365, 0.01698, 0.01427, -0.4741, -0.0622, 13.28, -7.646, 5.597, -0.8694, 0.7491,
      0.4514, -0.7468, -0.8484, 0.9526, 0.7389, 0.3326, -2.242e-13, -0.3326, -0.7389, -0.9526, 0.8484, 0.7468, -0.4514, -0.7491,
      0.8694, -5.597, 7.646, -13.28, 0.0622, 0.4741, -0.01427, -0.01698, -0.2365, -0.3278, -0.5352, -0.3489, -0.3386, -0.3765,
      -0.1879, 0.05236, 0.6162, 1.782, -1.071, -0.318, 0.02757, 0.2358, 0.2384, 0.2162, 0.3137, 0.2376, 0.05298, -0.09384,
      0.03185, -0.01367, 0.1708, -1.065, 5.149, -4.079, -0.3577, 4.94, -1.116, -0.6251, 0.537, 0.448, -0.4259, -0.5677, -0.2436,
      -9.026e-14, 0.2436, 0.5677, 0.4259, -0.448, -0.537, 0.6251, 1.116, -4.94, 0.3577, 4.079, -5.149, 1.065, -0.1708, 0.01367,
      -0.03186, 0.09382, -0.05299, -0.2376, -0.3137, -0.2161, -0.2384, -0.2358, -0.02755, 0.318, 1.071, -0.6431, -0.1602,
      0.1481, 0.2323, 0.1869, 0.1515, 0.1632, 0.008117, -0.0008413, -0.01662, -0.01147, -0.002871, 0.1585, -0.2512, 0.07528,
      10.39, -0.9188, -5.49, 0.7249, 2.14, -1.007, -0.03536, 0.04825, 0.3035, 0.1149, 1.174e-13, -0.1149, -0.3035, -0.04825,
      0.03536, 1.007, -2.14, -0.7249, 5.49, 0.9188, -10.39, -0.07528, 0.2512, -0.1585, 0.00287, 0.01148, 0.01662, 0.0008528,
      -0.008092, -0.1633, -0.1516, -0.187, -0.2323, -0.1481, 0.1602, 0.6431, -0.5164, -0.01583, 0.1911, 0.2079, 0.08392, 0.03488,
      -0.002404, -0.02429, 0.00576, -0.005218, 0.03757, -0.06275, -0.04815, 0.228, -0.2881, -0.8446, 0.9669, 10.98, -1.307,
      -0.3314, 0.3723, 0.1182, -0.0116, -0.1428, 0.002276, -1.302e-12, -0.002276, 0.1428, 0.0116, -0.1182, -0.3723, 0.3314,
      1.307, -10.98, -0.9669, 0.8446, 0.2881, -0.228, 0.04816, 0.06275, -0.03758, 0.005217, -0.005761, 0.02428, 0.002388,
      -0.03485, -0.08387, -0.2079, -0.1911, 0.01588, 0.5165, -0.3943, 0.04919, 0.1238, 0.1822, 0.05041, -0.009737, 0.001381,
      0.004093, -0.007886, 0.01717, -0.0326, 0.05531, -0.05927, 0.0612, -0.05681, 0.09896, -0.2378, 0.211, -0.608, 1.092,
      -0.9342, 0.4133, -0.1072, 0.02788, 0.005293, -2.379e-11, -0.005293, -0.02788, 0.1072, -0.4133, 0.9342, -1.092, 0.608,
      -0.211, 0.2378, -0.09896, 0.0568, -0.06119, 0.05926, -0.0553, 0.03257, -0.01713, 0.007807, -0.003943, -0.001552, 0.009208,
      -0.04493, -0.1757, -0.1202, -0.03363, 0.3637]
    speed_m_s: [4.895e-06, -2.376e-06, -6.851e-06, 3.001e-06, 3.791e-06, 3.683e-05, -1.32e-05, 3.608e-05, -6.276e-05, 5.022e-05,
      2.315e-06, -1.541e-05, 1.324e-05, -1.274e-06, -3.345e-06, 3.93e-05, -0.0006713, 4.645e-05, -8.139e-06, 7.876e-07, -2.588e-06,
      -1.87e-07, 2.029e-05, -3.935e-05, 4.018e-05, -5.478e-05, 4.018e-05, -3.935e-05, 2.029e-05, -1.87e-07, -2.588e-06, 7.876e-07,
      -8.139e-06, 4.645e-05, -0.0006713, 3.93e-05, -3.345e-06, -1.274e-06, 1.324e-05, -1.541e-05, 2.315e-06, 5.022e-05, -6.276e-05,
      3.608e-05, -1.32e-05, 3.683e-05, 3.791e-06, 3.001e-06, -6.851e-06, -2.376e-06, 4.895e-06, -2.574e-05, -1.115e-05, 0.0001382,
      4.909e-05, -5.379e-05, -0.000532, -0.0003513, 5.55e-05, -2.478e-06, -2.81e-05, -1.188e-05, 2.911e-05, -4.135e-05, 2.458e-05,
      6.442e-06, -0.0008098, 3.703e-05, 7.034e-05, -0.0001489, 6.764e-05, -0.0002795, 2.629e-05, 3.741e-05, -0.0003842, 0.0007092,
      5.434e-05, 0.0007092, -0.0003842, 3.741e-05, 2.629e-05, -0.0002795, 6.764e-05, -0.0001489, 7.034e-05, 3.703e-05, -0.0008098,
      6.442e-06, 2.458e-05, -4.135e-05, 2.911e-05, -1.188e-05, -2.81e-05, -2.478e-06, 5.55e-05, -0.0003513, -0.000532, -5.379e-05,
      4.909e-05, 0.0001382, -1.115e-05, -2.574e-05, 0.0006811, 3.913e-05, -0.0009951, -0.001606, -3.664e-05, 0.0009647, 0.0008927,
      -3.363e-05, -1.154e-05, 5.244e-05, -2.777e-05, 3.737e-06, -2.775e-06, 3.99e-05, -0.000227, 0.0003112, -0.0003461, 2.196e-05,
      -8.96e-06, -2.93e-05, 7.883e-05, -0.0002044, -4.468e-05, 5.175e-05, -5.58e-05, -0.0001533, -5.58e-05, 5.175e-05, -4.468e-05,
      -0.0002044, 7.883e-05, -2.93e-05, -8.96e-06, 2.196e-05, -0.0003461, 0.0003112, -0.000227, 3.99e-05, -2.775e-06, 3.737e-06,
      -2.777e-05, 5.244e-05, -1.154e-05, -3.363e-05, 0.0008927, 0.0009647, -3.664e-05, -0.001606, -0.0009951, 3.913e-05, 0.0006811,
      -5.792e-05, -0.001976, -0.000472, 0.0004301, 0.0009211, 3.8e-05, -5.855e-05, 3.711e-05, -2.082e-05, -1.784e-05, 1.609e-05,
      1.869e-05, -3.107e-05, -6.539e-06, -8.476e-06, 0.000226, -0.0003286, 0.0002615, -0.0001206, 6.305e-05, -1.098e-05, 4.278e-05,
      0.0001864, -0.0001355, -1.275e-05, 1.349e-05, -1.275e-05, -0.0001355, 0.0001864, 4.278e-05, -1.098e-05, 6.305e-05, -0.0001206,
      0.0002615, -0.0003286, 0.000226, -8.476e-06, -6.539e-06, -3.107e-05, 1.869e-05, 1.609e-05, -1.784e-05, -2.082e-05, 3.711e-05,
      -5.855e-05, 3.8e-05, 0.0009211, 0.0004301, -0.000472, -0.001976, -5.792e-05, -3.087e-05, 4.151e-05, 7.243e-05, 0.0005368,
      -0.0001771, -0.0001622, 3.377e-05, -2.987e-05, 2.465e-05, 1.186e-05, -1.59e-05, -3.643e-06, 6.515e-06, 0.0003456, -0.0001666,
      6.023e-05, -0.000154, 0.0001714, -2.598e-05, -5.535e-05, -1.282e-05, 4.469e-06, -1.607e-05, 4.975e-05, 7.192e-05, 3.831e-05,
      7.192e-05, 4.975e-05, -1.607e-05, 4.469e-06, -1.282e-05, -5.535e-05, -2.598e-05, 0.0001714, -0.000154, 6.023e-05, -0.0001666,
      0.0003456, 6.515e-06, -3.643e-06, -1.59e-05, 1.186e-05, 2.465e-05, -2.987e-05, 3.377e-05, -0.0001622, -0.0001771, 0.0005368,
      7.243e-05, 4.151e-05, -3.087e-05, 0.0007678, -4.505e-05, 5.87e-05, -0.0004835, -1.645e-05, 5.7e-05, -9.025e-06, 1.44e-05,
      6.712e-06, -4.522e-05, 5.311e-05, -0.0001064, 0.0003356, -8.812e-05, -5.298e-06, 3.61e-05, -4.358e-05, 2.005e-05, 2.615e-05,
      4.299e-05, -4.29e-05, -2.191e-05, -1.657e-05, 4.529e-06, -4.021e-05, -3.126e-05, -4.021e-05, 4.529e-06, -1.657e-05,
      -2.191e-05, -4.29e-05, 4.299e-05, 2.615e-05, 2.005e-05, -4.358e-05, 3.61e-05, -5.298e-06, -8.812e-05, 0.0003356, -0.0001064,
      5.311e-05, -4.522e-05, 6.712e-06, 1.44e-05, -9.025e-06, 5.7e-05, -1.645e-05, -0.0004835, 5.87e-05, -4.505e-05, 0.0007678,
      -4.143e-05, 0.0001261, -0.0002578, -3.19e-05, 4.728e-05, -5.847e-06, -1.32e-05, -4.477e-06, 5.869e-06, 7.263e-06, 1.527e-05,
      -1.988e-05, 0.0008651, -0.0004857, 5.244e-05, 1.843e-05, -3.965e-05, 4.193e-05, -7.603e-05, 1.039e-05, 7.994e-05, -8.968e-06,
      -1.98e-05, -3.697e-05, -2.287e-05, 1.309e-05, -2.287e-05, -3.697e-05, -1.98e-05, -8.968e-06, 7.994e-05, 1.039e-05, -7.603e-05,
      4.193e-05, -3.965e-05, 1.843e-05, 5.244e-05, -0.0004857, 0.0008651, -1.988e-05, 1.527e-05, 7.263e-06, 5.869e-06, -4.477e-06,
      -1.32e-05, -5.847e-06, 4.728e-05, -3.19e-05, -0.0002578, 0.0001261, -4.143e-05, 3.088e-05, -6.152e-05, 2.282e-05, 5.575e-05,
      -3.63e-05, 2.15e-06, 1.215e-05, -8.787e-06, -2.081e-05, 6.317e-06, -1.25e-05, -3.648e-05, 0.00127, -0.0006251, -3.138e-05,
      3.466e-05, -3.822e-05, 5.22e-05, 9.438e-06, 6.967e-06, -4.72e-05, 2.351e-05, 6.867e-05, 3.148e-05, 5.069e-06, 8.434e-06,
      5.069e-06, 3.148e-05, 6.867e-05, 2.351e-05, -4.72e-05, 6.967e-06, 9.438e-06, 5.22e-05, -3.822e-05, 3.466e-05, -3.138e-05,
      -0.0006251, 0.00127, -3.648e-05, -1.25e-05, 6.317e-06, -2.081e-05, -8.787e-06, 1.215e-05, 2.15e-06, -3.63e-05, 5.575e-05,
      2.282e-05, -6.152e-05, 3.088e-05, -1.853e-05, 1.962e-05, -3.528e-05, 1.096e-05, -1.414e-05, 4.4e-05, -6.303e-05, 5.396e-05,
      2.078e-05, -1.592e-05, 1.024e-05, -1.965e-05, 0.001199, -0.001307, 0.0002777, -8.914e-06, -8.951e-06, -1.688e-05, -3.556e-05,
      7.558e-06, 1.834e-05, -3.108e-05, -6.064e-05, -2.424e-05, -4.788e-06, 4.211e-05, -4.788e-06, -2.424e-05, -6.064e-05,
      -3.108e-05, 1.834e-05, 7.558e-06, -3.556e-05, -1.688e-05, -8.951e-06, -8.914e-06, 0.0002777, -0.001307, 0.001199, -1.965e-05,
      1.024e-05, -1.592e-05, 2.078e-05, 5.396e-05, -6.303e-05, 4.4e-05, -1.414e-05, 1.096e-05, -3.528e-05, 1.962e-05, -1.853e-05,
      8.691e-06, -1.347e-05, 2.282e-05, 8.977e-06, 9.786e-06, -3.7e-05, 4.458e-05, -2.346e-05, -6.745e-05, 5.351e-05, -1.947e-06,
      -5.472e-05, 0.0006722, -0.001825, -3.245e-05, 5.64e-05, 1.44e-05, -2.143e-05, 0.0001047, -0.0003033, 1.977e-05, 4.508e-05,
      3.598e-05, 2.17e-05, 6.455e-06, -3.172e-05, 6.455e-06, 2.17e-05, 3.598e-05, 4.508e-05, 1.977e-05, -0.0003033, 0.0001047,
      -2.143e-05, 1.44e-05, 5.64e-05, -3.245e-05, -0.001825, 0.0006722, -5.472e-05, -1.947e-06, 5.351e-05, -6.745e-05, -2.346e-05,
      4.458e-05, -3.701e-05, 9.784e-06, 8.973e-06, 2.281e-05, -1.348e-05, 8.691e-06, 4.937e-06, -2.367e-05, 1.622e-05, -2.287e-05,
      -1.772e-05, 3.651e-05, -3.911e-05, 4.985e-05, 3.588e-05, -4.117e-05, 4.326e-05, -4.559e-05, 5.486e-05, 0.001983, -0.00119,
      -0.0005343, 5.02e-05, 2.271e-05, -5.323e-05, 0.0001391, -0.0004829, -0.0001629, 7.108e-06, 2.894e-05, -4.948e-07, 6.63e-05,
      -4.948e-07, 2.894e-05, 7.108e-06, -0.0001629, -0.0004829, 0.0001391, -5.323e-05, 2.271e-05, 5.02e-05, -0.0005343, -0.00119,
      0.001983, 5.486e-05, -4.559e-05, 4.326e-05, -4.117e-05, 3.588e-05, 4.985e-05, -3.911e-05, 3.651e-05, -1.772e-05, -2.286e-05,
      1.623e-05, -2.365e-05, 4.935e-06, 6.097e-06, -9.612e-07, -5.434e-06, 1.805e-05, 4.146e-05, -3.425e-05, 1.909e-05, -9.821e-05,
      1.71e-05, -4.566e-05, 4.014e-05, -3.459e-05, -5.868e-05, 0.0006787, -0.0002428, 0.0005809, -0.001193, -1.132e-05, 0.0003349,
      1.179e-05, 5.263e-05, 0.0005942, -0.00169, -0.001431, -0.001396, -0.001326, -0.001396, -0.001431, -0.00169, 0.0005942,
      5.263e-05, 1.179e-05, 0.0003349, -1.132e-05, -0.001193, 0.0005809, -0.0002428, 0.0006787, -5.868e-05, -3.459e-05, 4.014e-05,
      -4.566e-05, 1.71e-05, -9.821e-05, 1.909e-05, -3.425e-05, 4.145e-05, 1.802e-05, -5.47e-06, -9.943e-07, 6.103e-06, -4.253e-07,
      -3.476e-05, 6.073e-05, -4.85e-05, -1.492e-05, -1.521e-05, 5.38e-05, 7.249e-06, 4.206e-05, -6.694e-06, 1.371e-05, 2.811e-05,
      -2.456e-05, 1.892e-05, 0.0007723, -0.000817, 0.001326, -0.002067, -0.0004904, 1.567e-05, 1.194e-05, -1.559e-05, 0.0001199,
      0.0004729, 0.0007245, 0.0008225, 0.0007245, 0.0004729, 0.0001199, -1.559e-05, 1.194e-05, 1.567e-05, -0.0004904, -0.002067,
      0.001326, -0.000817, 0.0007723, 1.892e-05, -2.456e-05, 2.811e-05, 1.371e-05, -6.693e-06, 4.206e-05, 7.249e-06, 5.38e-05,
      -1.522e-05, -1.492e-05, -4.844e-05, 6.08e-05, -3.469e-05, -4.343e-07, 8.931e-06, -1.398e-05, -2.44e-05, 4.706e-05, -9.152e-06,
      4.224e-05, -6.714e-05, 3.373e-06, -2.841e-05, 8.131e-06, -5.48e-05, 5.131e-05, -1.233e-05, -1.753e-05, -3.995e-05, 0.001849,
      -5.229e-05, 0.001197, -0.00415, -0.002022, -0.0003945, 4.754e-05, -1.671e-05, -3.399e-05, -0.0001893, -3.432e-05, -0.0001893,
      -3.399e-05, -1.671e-05, 4.754e-05, -0.0003945, -0.002022, -0.00415, 0.001197, -5.229e-05, 0.001849, -3.995e-05, -1.753e-05,
      -1.233e-05, 5.131e-05, -5.48e-05, 8.131e-06, -2.841e-05, 3.373e-06, -6.714e-05, 4.224e-05, -9.131e-06, 4.697e-05, -2.459e-05,
      -1.406e-05, 8.947e-06, -8.028e-06, -1.821e-05, 1.823e-05, -3.16e-05, -1.583e-05, -6.509e-06, -1.102e-05, 2.651e-05,
      -3.545e-05, 3.884e-05, -1.195e-05, -4.141e-05, -9.84e-06, 2.193e-05, -1.957e-05, -0.0006332, 0.002169, 5.129e-05, 4.848e-05,
      0.001983, -0.003812, -0.001865, -0.0006044, 5.764e-05, 0.0002764, 0.0004591, 0.0002764, 5.764e-05, -0.0006044, -0.001865,
      -0.003812, 0.001983, 4.848e-05, 5.129e-05, 0.002169, -0.0006332, -1.957e-05, 2.193e-05, -9.84e-06, -4.141e-05, -1.195e-05,
      3.884e-05, -3.545e-05, 2.651e-05, -1.102e-05, -6.502e-06, -1.587e-05, -3.161e-05, 1.876e-05, -1.823e-05, -8.061e-06,
      2.512e-05, -2.5e-05, 6.128e-05, -1.149e-05, 4.371e-05, -1.042e-05, 3.081e-05, -9.945e-07, 2.445e-05, -1.25e-05, 2.522e-05,
      2.742e-05, 1.308e-05, -3.709e-06, 3.629e-05, 4.11e-05, -0.0009303, -0.003678, 0.001182, 2.9e-05, 0.001532, 0.004029,
      0.001691, -0.001533, -0.0002398, -2.06e-05, -0.0002398, -0.001533, 0.001691, 0.004029, 0.001532, 2.9e-05, 0.001182,
      -0.003678, -0.0009303, 4.11e-05, 3.629e-05, -3.709e-06, 1.308e-05, 2.742e-05, 2.522e-05, -1.25e-05, 2.445e-05, -9.955e-07,
      3.082e-05, -1.044e-05, 4.374e-05, -1.144e-05, 6.078e-05, -2.491e-05, 2.516e-05, 8.939e-08, -3.45e-05, 2.407e-05, -1.818e-05,
      1.631e-07, -4.198e-06, -1.166e-05, 4.904e-06, -1.353e-05, 2.827e-06, -4.349e-06, -1.698e-05, 7.301e-06, -8.182e-06,
      -1.313e-05, 1.419e-05, -2.853e-05, 5.466e-05, -5.07e-05, -0.002873, 0.001831, -5.565e-05, -3.992e-06, 9.236e-06, 6.917e-06,
      3.055e-05, 6.917e-06, 9.236e-06, -3.992e-06, -5.565e-05, 0.001831, -0.002873, -5.07e-05, 5.466e-05, -2.853e-05, 1.419e-05,
      -1.313e-05, -8.184e-06, 7.303e-06, -1.699e-05, -4.343e-06, 2.816e-06, -1.351e-05, 4.836e-06, -1.144e-05, -4.856e-06,
      1.963e-06, -2.155e-05, 2.772e-05, -3.625e-05, 3.347e-07]
