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
  bias_v: [-250.0, -225.0, -200.0, -175.0, -150.0, -125.0, -100.0, -75.0, -50.0, -25.0, 0.0, 25.0, 50.0, 75.0, 100.0, 125.0,
    150.0, 175.0, 200.0, 225.0, 250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 1
  run_time_s: 38.0
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.00232073, curvature_1_m: 54.7826, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -225.0, speed_m_s: 0.00310032, curvature_1_m: 38.8381, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.00520495, curvature_1_m: 39.344, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -175.0, speed_m_s: 0.0112571, curvature_1_m: 52.7342, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.0119471, curvature_1_m: 65.2935, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -125.0, speed_m_s: 0.0108909, curvature_1_m: 72.1321, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.00854249, curvature_1_m: 83.7029, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -75.0, speed_m_s: 0.0102614, curvature_1_m: 37.5712, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.00712468, curvature_1_m: 41.4901, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -25.0, speed_m_s: 0.00541156, curvature_1_m: 28.4256, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.00436595, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 25.0, speed_m_s: 0.00541156, curvature_1_m: -28.4256, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.00712468, curvature_1_m: -41.4901, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 75.0, speed_m_s: 0.0102614, curvature_1_m: -37.5712, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.00854249, curvature_1_m: -83.7029, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 125.0, speed_m_s: 0.0108909, curvature_1_m: -72.1321, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.0119471, curvature_1_m: -65.2935, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 175.0, speed_m_s: 0.0112571, curvature_1_m: -52.7342, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.00520495, curvature_1_m: -39.344, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 225.0, speed_m_s: 0.00310032, curvature_1_m: -38.8381, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.00232073, curvature_1_m: -54.7826, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.00422736, curvature_1_m: 35.788, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -225.0, speed_m_s: 0.00686324, curvature_1_m: 46.9112, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.0138774, curvature_1_m: 58.9214, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -175.0, speed_m_s: 0.0152782, curvature_1_m: 73.5009, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0146833, curvature_1_m: 79.9256, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -125.0, speed_m_s: 0.0122491, curvature_1_m: 90.6191, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0131265, curvature_1_m: 49.8279, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -75.0, speed_m_s: 0.0114043, curvature_1_m: 40.711, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.00803079, curvature_1_m: 42.8803, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -25.0, speed_m_s: 0.00787963, curvature_1_m: 20.9006, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.00685659, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 25.0, speed_m_s: 0.00787963, curvature_1_m: -20.9006, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.00803079, curvature_1_m: -42.8803, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 75.0, speed_m_s: 0.0114043, curvature_1_m: -40.711, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0131265, curvature_1_m: -49.8279, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 125.0, speed_m_s: 0.0122491, curvature_1_m: -90.6191, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0146833, curvature_1_m: -79.9256, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 175.0, speed_m_s: 0.0152782, curvature_1_m: -73.5009, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.0138774, curvature_1_m: -58.9214, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 225.0, speed_m_s: 0.00686324, curvature_1_m: -46.9112, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.00422736, curvature_1_m: -35.788, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00785194, curvature_1_m: 52.7086, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -225.0, speed_m_s: 0.0160963, curvature_1_m: 59.742, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.0183919, curvature_1_m: 79.2985, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -175.0, speed_m_s: 0.0187024, curvature_1_m: 85.7699, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0166831, curvature_1_m: 94.7177, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -125.0, speed_m_s: 0.0150609, curvature_1_m: 77.4336, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0146098, curvature_1_m: 47.9682, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -75.0, speed_m_s: 0.0120197, curvature_1_m: 45.7644, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.00909715, curvature_1_m: 42.789, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -25.0, speed_m_s: 0.0102435, curvature_1_m: 16.744, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.00929183, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 25.0, speed_m_s: 0.0102435, curvature_1_m: -16.744, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.00909715, curvature_1_m: -42.789, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 75.0, speed_m_s: 0.0120197, curvature_1_m: -45.7644, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0146098, curvature_1_m: -47.9682, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 125.0, speed_m_s: 0.0150609, curvature_1_m: -77.4336, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0166831, curvature_1_m: -94.7177, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 175.0, speed_m_s: 0.0187024, curvature_1_m: -85.7699, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.0183919, curvature_1_m: -79.2985, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 225.0, speed_m_s: 0.0160963, curvature_1_m: -59.742, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00785194, curvature_1_m: -52.7086, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.017201, curvature_1_m: 62.604, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -225.0, speed_m_s: 0.0208087, curvature_1_m: 83.001, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0226266, curvature_1_m: 89.7069, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -175.0, speed_m_s: 0.0215321, curvature_1_m: 97.4893, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0189205, curvature_1_m: 103.586, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -125.0, speed_m_s: 0.0173042, curvature_1_m: 67.6111, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0152228, curvature_1_m: 53.8713, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -75.0, speed_m_s: 0.0126925, curvature_1_m: 50.11, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0101853, curvature_1_m: 43.0177, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -25.0, speed_m_s: 0.00859122, curvature_1_m: 33.2946, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.00797648, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 25.0, speed_m_s: 0.00859122, curvature_1_m: -33.2946, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0101853, curvature_1_m: -43.0177, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 75.0, speed_m_s: 0.0126925, curvature_1_m: -50.11, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0152228, curvature_1_m: -53.8713, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 125.0, speed_m_s: 0.0173042, curvature_1_m: -67.6111, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0189205, curvature_1_m: -103.586, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 175.0, speed_m_s: 0.0215321, curvature_1_m: -97.4893, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0226266, curvature_1_m: -89.7069, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 225.0, speed_m_s: 0.0208087, curvature_1_m: -83.001, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.017201, curvature_1_m: -62.604, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.0219389, curvature_1_m: 84.7114, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -225.0, speed_m_s: 0.0259232, curvature_1_m: 92.2345, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0263802, curvature_1_m: 99.3679, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -175.0, speed_m_s: 0.0245587, curvature_1_m: 104.56, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0213644, curvature_1_m: 108.938, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -125.0, speed_m_s: 0.0188779, curvature_1_m: 69.5922, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0166671, curvature_1_m: 54.7491, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -75.0, speed_m_s: 0.0133588, curvature_1_m: 54.04, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0116665, curvature_1_m: 49.4537, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -25.0, speed_m_s: 0.0103153, curvature_1_m: 30.2221, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.00983112, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 25.0, speed_m_s: 0.0103153, curvature_1_m: -30.2221, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0116665, curvature_1_m: -49.4537, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 75.0, speed_m_s: 0.0133588, curvature_1_m: -54.04, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0166671, curvature_1_m: -54.7491, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 125.0, speed_m_s: 0.0188779, curvature_1_m: -69.5922, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0213644, curvature_1_m: -108.938, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 175.0, speed_m_s: 0.0245587, curvature_1_m: -104.56, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0263802, curvature_1_m: -99.3679, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 225.0, speed_m_s: 0.0259232, curvature_1_m: -92.2345, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.0219389, curvature_1_m: -84.7114, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.0277506, curvature_1_m: 94.0772, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -225.0, speed_m_s: 0.0306056, curvature_1_m: 100.501, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0303445, curvature_1_m: 105.078, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -175.0, speed_m_s: 0.0277474, curvature_1_m: 108.917, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0227184, curvature_1_m: 84.8302, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -125.0, speed_m_s: 0.0205025, curvature_1_m: 69.8371, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0184805, curvature_1_m: 54.1764, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -75.0, speed_m_s: 0.0144998, curvature_1_m: 55.244, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0124871, curvature_1_m: 50.4046, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -25.0, speed_m_s: 0.0115022, curvature_1_m: 35.852, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0112005, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 25.0, speed_m_s: 0.0115022, curvature_1_m: -35.852, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0124871, curvature_1_m: -50.4046, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 75.0, speed_m_s: 0.0144998, curvature_1_m: -55.244, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0184805, curvature_1_m: -54.1764, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 125.0, speed_m_s: 0.0205025, curvature_1_m: -69.8371, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0227184, curvature_1_m: -84.8302, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 175.0, speed_m_s: 0.0277474, curvature_1_m: -108.917, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0303445, curvature_1_m: -105.078, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 225.0, speed_m_s: 0.0306056, curvature_1_m: -100.501, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.0277506, curvature_1_m: -94.0772, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.033305, curvature_1_m: 101.318, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -225.0, speed_m_s: 0.0355045, curvature_1_m: 105.409, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0344349, curvature_1_m: 108.656, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -175.0, speed_m_s: 0.031059, curvature_1_m: 111.682, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0243232, curvature_1_m: 78.6618, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -125.0, speed_m_s: 0.0221477, curvature_1_m: 69.0078, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0201735, curvature_1_m: 52.3627, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -75.0, speed_m_s: 0.0163222, curvature_1_m: 52.7378, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0134633, curvature_1_m: 50.3008, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -25.0, speed_m_s: 0.0124222, curvature_1_m: 34.6079, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0122126, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 25.0, speed_m_s: 0.0124222, curvature_1_m: -34.6079, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0134633, curvature_1_m: -50.3008, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 75.0, speed_m_s: 0.0163222, curvature_1_m: -52.7378, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0201735, curvature_1_m: -52.3627, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 125.0, speed_m_s: 0.0221477, curvature_1_m: -69.0078, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0243232, curvature_1_m: -78.6618, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 175.0, speed_m_s: 0.031059, curvature_1_m: -111.682, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0344349, curvature_1_m: -108.656, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 225.0, speed_m_s: 0.0355045, curvature_1_m: -105.409, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.033305, curvature_1_m: -101.318, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0391383, curvature_1_m: 105.498, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -225.0, speed_m_s: 0.0404927, curvature_1_m: 108.469, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0386145, curvature_1_m: 110.974, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -175.0, speed_m_s: 0.0345045, curvature_1_m: 113.362, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.026243, curvature_1_m: 78.0599, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -125.0, speed_m_s: 0.0238935, curvature_1_m: 67.3213, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0218526, curvature_1_m: 49.5451, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -75.0, speed_m_s: 0.0184971, curvature_1_m: 49.7332, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0153514, curvature_1_m: 45.7514, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -25.0, speed_m_s: 0.0136809, curvature_1_m: 31.5586, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0133447, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 25.0, speed_m_s: 0.0136809, curvature_1_m: -31.5586, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0153514, curvature_1_m: -45.7514, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 75.0, speed_m_s: 0.0184971, curvature_1_m: -49.7332, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0218526, curvature_1_m: -49.5451, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 125.0, speed_m_s: 0.0238935, curvature_1_m: -67.3213, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.026243, curvature_1_m: -78.0599, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 175.0, speed_m_s: 0.0345045, curvature_1_m: -113.362, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0386145, curvature_1_m: -110.974, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 225.0, speed_m_s: 0.0404927, curvature_1_m: -108.469, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0391383, curvature_1_m: -105.498, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0449827, curvature_1_m: 108.122, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -225.0, speed_m_s: 0.0455683, curvature_1_m: 110.382, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0428954, curvature_1_m: 112.406, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -175.0, speed_m_s: 0.0380741, curvature_1_m: 114.348, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0276744, curvature_1_m: 65.3176, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -125.0, speed_m_s: 0.025784, curvature_1_m: 64.9603, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0236494, curvature_1_m: 46.2143, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -75.0, speed_m_s: 0.0209147, curvature_1_m: 46.406, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0176071, curvature_1_m: 41.0458, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -25.0, speed_m_s: 0.0160246, curvature_1_m: 25.2709, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0159598, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 25.0, speed_m_s: 0.0160246, curvature_1_m: -25.2709, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0176071, curvature_1_m: -41.0458, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 75.0, speed_m_s: 0.0209147, curvature_1_m: -46.406, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0236494, curvature_1_m: -46.2143, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 125.0, speed_m_s: 0.025784, curvature_1_m: -64.9603, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0276744, curvature_1_m: -65.3176, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 175.0, speed_m_s: 0.0380741, curvature_1_m: -114.348, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0428954, curvature_1_m: -112.406, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 225.0, speed_m_s: 0.0455683, curvature_1_m: -110.382, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0449827, curvature_1_m: -108.122, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0508296, curvature_1_m: 109.9, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -225.0, speed_m_s: 0.0506841, curvature_1_m: 111.62, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0472636, curvature_1_m: 113.26, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -175.0, speed_m_s: 0.0417523, curvature_1_m: 114.827, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0297643, curvature_1_m: 63.1658, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -125.0, speed_m_s: 0.0278662, curvature_1_m: 62.2249, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0256151, curvature_1_m: 42.5662, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -75.0, speed_m_s: 0.0227178, curvature_1_m: 42.4697, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0203557, curvature_1_m: 36.2419, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -25.0, speed_m_s: 0.0189051, curvature_1_m: 20.4715, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0190082, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 25.0, speed_m_s: 0.0189051, curvature_1_m: -20.4715, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0203557, curvature_1_m: -36.2419, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 75.0, speed_m_s: 0.0227178, curvature_1_m: -42.4697, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0256151, curvature_1_m: -42.5662, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 125.0, speed_m_s: 0.0278662, curvature_1_m: -62.2249, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0297643, curvature_1_m: -63.1658, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 175.0, speed_m_s: 0.0417523, curvature_1_m: -114.827, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0472636, curvature_1_m: -113.26, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 225.0, speed_m_s: 0.0506841, curvature_1_m: -111.62, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0508296, curvature_1_m: -109.9, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0566679, curvature_1_m: 111.072, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -225.0, speed_m_s: 0.055852, curvature_1_m: 112.437, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0516564, curvature_1_m: 113.854, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -175.0, speed_m_s: 0.0455582, curvature_1_m: 114.926, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0320462, curvature_1_m: 60.8206, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -125.0, speed_m_s: 0.0302927, curvature_1_m: 59.1399, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0277314, curvature_1_m: 38.8546, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -75.0, speed_m_s: 0.0247681, curvature_1_m: 38.284, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0228964, curvature_1_m: 31.181, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -25.0, speed_m_s: 0.0222022, curvature_1_m: 17.0417, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0226915, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 25.0, speed_m_s: 0.0222022, curvature_1_m: -17.0417, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0228964, curvature_1_m: -31.181, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 75.0, speed_m_s: 0.0247681, curvature_1_m: -38.284, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0277314, curvature_1_m: -38.8546, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 125.0, speed_m_s: 0.0302927, curvature_1_m: -59.1399, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0320462, curvature_1_m: -60.8206, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 175.0, speed_m_s: 0.0455582, curvature_1_m: -114.926, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0516564, curvature_1_m: -113.854, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 225.0, speed_m_s: 0.055852, curvature_1_m: -112.437, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0566679, curvature_1_m: -111.072, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0625333, curvature_1_m: 111.784, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -225.0, speed_m_s: 0.0610638, curvature_1_m: 112.88, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0561671, curvature_1_m: 114.043, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -175.0, speed_m_s: 0.0494613, curvature_1_m: 114.812, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0346107, curvature_1_m: 58.3669, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -125.0, speed_m_s: 0.0329627, curvature_1_m: 56.2069, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0300753, curvature_1_m: 35.034, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -75.0, speed_m_s: 0.0272202, curvature_1_m: 33.7152, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.0255239, curvature_1_m: 26.038, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -25.0, speed_m_s: 0.0253528, curvature_1_m: 13.9776, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.0263074, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 25.0, speed_m_s: 0.0253528, curvature_1_m: -13.9776, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.0255239, curvature_1_m: -26.038, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 75.0, speed_m_s: 0.0272202, curvature_1_m: -33.7152, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0300753, curvature_1_m: -35.034, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 125.0, speed_m_s: 0.0329627, curvature_1_m: -56.2069, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0346107, curvature_1_m: -58.3669, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 175.0, speed_m_s: 0.0494613, curvature_1_m: -114.812, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0561671, curvature_1_m: -114.043, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 225.0, speed_m_s: 0.0610638, curvature_1_m: -112.88, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0625333, curvature_1_m: -111.784, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.068365, curvature_1_m: 112.182, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -225.0, speed_m_s: 0.066195, curvature_1_m: 113.264, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0607045, curvature_1_m: 114.15, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -175.0, speed_m_s: 0.0534765, curvature_1_m: 114.438, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0373397, curvature_1_m: 56.2703, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -125.0, speed_m_s: 0.0358094, curvature_1_m: 53.5621, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0326761, curvature_1_m: 31.204, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -75.0, speed_m_s: 0.0303091, curvature_1_m: 28.6223, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.0287748, curvature_1_m: 21.4962, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -25.0, speed_m_s: 0.0291006, curvature_1_m: 11.0586, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.0297576, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 25.0, speed_m_s: 0.0291006, curvature_1_m: -11.0586, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.0287748, curvature_1_m: -21.4962, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 75.0, speed_m_s: 0.0303091, curvature_1_m: -28.6223, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0326761, curvature_1_m: -31.204, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 125.0, speed_m_s: 0.0358094, curvature_1_m: -53.5621, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0373397, curvature_1_m: -56.2703, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 175.0, speed_m_s: 0.0534765, curvature_1_m: -114.438, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0607045, curvature_1_m: -114.15, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 225.0, speed_m_s: 0.066195, curvature_1_m: -113.264, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.068365, curvature_1_m: -112.182, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0741295, curvature_1_m: 112.503, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -225.0, speed_m_s: 0.0714391, curvature_1_m: 113.32, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0653122, curvature_1_m: 114.008, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -175.0, speed_m_s: 0.0575809, curvature_1_m: 113.979, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.047274, curvature_1_m: 64.2482, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -125.0, speed_m_s: 0.039399, curvature_1_m: 50.3446, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0384517, curvature_1_m: 44.7116, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -75.0, speed_m_s: 0.0341876, curvature_1_m: 23.2538, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.0329572, curvature_1_m: 17.0716, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -25.0, speed_m_s: 0.0331251, curvature_1_m: 8.65353, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.0331028, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 25.0, speed_m_s: 0.0331251, curvature_1_m: -8.65353, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.0329572, curvature_1_m: -17.0716, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 75.0, speed_m_s: 0.0341876, curvature_1_m: -23.2538, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0384517, curvature_1_m: -44.7116, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 125.0, speed_m_s: 0.039399, curvature_1_m: -50.3446, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.047274, curvature_1_m: -64.2482, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 175.0, speed_m_s: 0.0575809, curvature_1_m: -113.979, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0653122, curvature_1_m: -114.008, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 225.0, speed_m_s: 0.0714391, curvature_1_m: -113.32, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0741295, curvature_1_m: -112.503, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0797771, curvature_1_m: 112.715, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -225.0, speed_m_s: 0.076568, curvature_1_m: 113.385, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0699796, curvature_1_m: 113.78, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -175.0, speed_m_s: 0.0617826, curvature_1_m: 113.377, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0526553, curvature_1_m: 61.7327, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -125.0, speed_m_s: 0.0442142, curvature_1_m: 47.1674, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.0437741, curvature_1_m: 41.0297, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -75.0, speed_m_s: 0.0379591, curvature_1_m: 18.7828, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.0371371, curvature_1_m: 13.5773, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -25.0, speed_m_s: 0.036633, curvature_1_m: 7.08798, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.0365497, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 25.0, speed_m_s: 0.036633, curvature_1_m: -7.08798, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.0371371, curvature_1_m: -13.5773, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 75.0, speed_m_s: 0.0379591, curvature_1_m: -18.7828, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.0437741, curvature_1_m: -41.0297, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 125.0, speed_m_s: 0.0442142, curvature_1_m: -47.1674, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0526553, curvature_1_m: -61.7327, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 175.0, speed_m_s: 0.0617826, curvature_1_m: -113.377, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0699796, curvature_1_m: -113.78, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 225.0, speed_m_s: 0.076568, curvature_1_m: -113.385, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0797771, curvature_1_m: -112.715, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0854583, curvature_1_m: 112.74, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -225.0, speed_m_s: 0.0817896, curvature_1_m: 113.26, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0746962, curvature_1_m: 113.442, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -175.0, speed_m_s: 0.0660783, curvature_1_m: 112.631, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0586374, curvature_1_m: 59.4799, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -125.0, speed_m_s: 0.0494074, curvature_1_m: 44.2877, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.0493109, curvature_1_m: 37.7857, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -75.0, speed_m_s: 0.0496605, curvature_1_m: 29.5726, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.0405976, curvature_1_m: 11.2997, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -25.0, speed_m_s: 0.0402343, curvature_1_m: 5.93515, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.0401434, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 25.0, speed_m_s: 0.0402343, curvature_1_m: -5.93515, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.0405976, curvature_1_m: -11.2997, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 75.0, speed_m_s: 0.0496605, curvature_1_m: -29.5726, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.0493109, curvature_1_m: -37.7857, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 125.0, speed_m_s: 0.0494074, curvature_1_m: -44.2877, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0586374, curvature_1_m: -59.4799, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 175.0, speed_m_s: 0.0660783, curvature_1_m: -112.631, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0746962, curvature_1_m: -113.442, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 225.0, speed_m_s: 0.0817896, curvature_1_m: -113.26, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0854583, curvature_1_m: -112.74, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.091087, curvature_1_m: 112.713, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -225.0, speed_m_s: 0.0869477, curvature_1_m: 113.07, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0794654, curvature_1_m: 112.996, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -175.0, speed_m_s: 0.0704454, curvature_1_m: 111.84, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0657562, curvature_1_m: 61.9615, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -125.0, speed_m_s: 0.0548607, curvature_1_m: 41.6236, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.0551875, curvature_1_m: 34.8202, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -75.0, speed_m_s: 0.0557926, curvature_1_m: 26.9481, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.0441614, curvature_1_m: 9.45092, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -25.0, speed_m_s: 0.0439614, curvature_1_m: 4.98786, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.0438148, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 25.0, speed_m_s: 0.0439614, curvature_1_m: -4.98786, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.0441614, curvature_1_m: -9.45092, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 75.0, speed_m_s: 0.0557926, curvature_1_m: -26.9481, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.0551875, curvature_1_m: -34.8202, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 125.0, speed_m_s: 0.0548607, curvature_1_m: -41.6236, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0657562, curvature_1_m: -61.9615, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 175.0, speed_m_s: 0.0704454, curvature_1_m: -111.84, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0794654, curvature_1_m: -112.996, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 225.0, speed_m_s: 0.0869477, curvature_1_m: -113.07, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0910893, curvature_1_m: -112.705, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 11.2281, speed_m_s: 0.00186453}
  curvature_1_m:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [56.095123015509074, 56.095123015509074, 56.095123015509074, 56.095123015509074, 28.861152768595183, -28.861151335410504,
      -56.09512430187655, -56.09512430187655, -56.09512430187655, -56.09512430187655]
    - [82.98279509774272, 82.98279509774272, 82.98279509774272, 72.106373583385, 34.411051086965266, -34.4110546551906, -72.10637530146244,
      -82.98276206358403, -82.98276206358403, -82.98276206358403]
    - [105.8742975017679, 105.8742975017679, 105.5330894831928, 68.96639512834705, 35.29613291925664, -35.29614171838203,
      -68.96639130023038, -105.53306074336567, -105.87427341779112, -105.87427341779112]
    - [119.18793580192722, 119.18793580192722, 100.24524164866996, 45.74881561812244, 20.159024242374137, -20.159021805790942,
      -45.74879149835759, -100.24528864184086, -119.1881560994274, -119.1881560994274]
    - [120.53687444248385, 120.53687444248385, 92.46187864534087, 34.76066002309552, 7.863638713673602, -7.86361945922377,
      -34.76067743497346, -92.46197837140188, -120.53689296171896, -120.53689296171896]
    - [119.07500343860622, 119.07500343860622, 89.82267625655595, 35.86389305938643, 6.2111914715769245, -6.2111790934942945,
      -35.86408667640831, -89.8225748598731, -119.07274477216791, -119.07274477216791]
  speed_m_s:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [-0.003980080702334587, 0.0038537294366629456, 0.010863398264364804, 0.011029136334985923, 0.00640156502102239, 0.006401565020693306,
      0.011029136334849643, 0.010863398265529008, 0.00385372943479681, -0.003980080713391461]
    - [0.010410158640287069, 0.017564271851897885, 0.018903257053664108, 0.013907442227667561, 0.007698043161137938, 0.007698043161158533,
      0.0139074422288854, 0.018903257056346722, 0.01756427185081137, 0.010410158624713735]
    - [0.03206155658004303, 0.03607283799810928, 0.029616262356815068, 0.017810111633895506, 0.01044182311324543, 0.010441823114251746,
      0.017810111634956546, 0.029616262354015994, 0.0360728379995045, 0.03206155658971924]
    - [0.059440191043400176, 0.05827749425861738, 0.0445229885912152, 0.027309905461424474, 0.02127060214950655, 0.02127060214979475,
      0.02730990545659904, 0.04452298857268565, 0.05827749425366131, 0.05944019111725402]
    - [0.08151543734868463, 0.07573776256470327, 0.05950211385219316, 0.04137675779116056, 0.0348153484658333, 0.03481534846505743,
      0.04137675779312833, 0.05950211385326974, 0.07573776252151108, 0.08151543721842108]
    - [0.09657506899774822, 0.08736674753902794, 0.07175632245157605, 0.05503802564597385, 0.044455997430946526, 0.04445599743240905,
      0.055038025676735915, 0.07175632254272568, 0.0873667474508805, 0.09657506811399415]
  residuals:
    curvature_1_m: [-1.312, -17.26, -16.75, -3.36, 9.489, 17.95, 33.65, -5.05, 9.82, 11.33, -6.599e-07, -11.33, -9.82, 5.05,
      -33.65, -17.95, -9.489, 3.36, 16.75, 17.26, 1.312, -33.88, -22.71, -10.37, 5.074, 13.31, 27.52, -7.212, -7.103, 7.726,
      2.038, 5.632e-07, -2.038, -7.726, 7.103, 7.212, -27.52, -13.31, -5.074, 10.37, 22.71, 33.88, -27.75, -20.59, -0.3236,
      7.952, 20.27, 8.334, -13.42, -5.138, 5.578, -3.174, 1.517e-06, 3.174, -5.578, 5.138, 13.42, -8.334, -20.27, -7.952,
      0.3235, 20.59, 27.75, -26.33, -5.695, 2.192, 12.79, 23.85, -5.041, -9.671, -2.119, 4.963, 12.93, 2.187e-06, -12.93,
      -4.963, 2.119, 9.671, 5.041, -23.85, -12.79, -2.192, 5.695, 26.33, -10.86, -2.928, 5.967, 15.08, 26.0, -4.638, -9.196,
      1.905, 11.55, 9.933, 2.561e-06, -9.933, -11.55, -1.905, 9.196, 4.638, -26.0, -15.08, -5.967, 2.928, 10.86, -6.76, 0.3108,
      7.366, 16.32, 0.321, -4.468, -8.861, 4.279, 13.45, 16.06, 2.622e-06, -16.06, -13.45, -4.279, 8.861, 4.468, -0.321, -16.32,
      -7.366, -0.3108, 6.76, -3.87, 1.192, 7.793, 17.22, -6.222, -4.327, -8.883, 3.687, 14.86, 15.64, 2.36e-06, -15.64, -14.86,
      -3.687, 8.883, 4.327, 6.222, -17.22, -7.793, -1.192, 3.87, -3.341, 1.001, 7.875, 18.01, -6.289, -4.286, -9.287, 3.133,
      12.27, 13.67, 1.788e-06, -13.67, -12.27, -3.133, 9.287, 4.285, 6.289, -18.01, -7.875, -1.001, 3.341, -3.736, 0.3481,
      7.848, 18.93, -17.77, -4.338, -9.741, 2.662, 9.87, 8.678, 9.337e-07, -8.678, -9.87, -2.662, 9.741, 4.338, 17.77, -18.93,
      -7.848, -0.348, 3.736, -4.409, -0.3817, 7.889, 19.97, -18.13, -4.361, -10.2, 1.861, 7.618, 5.33, -1.732e-07, -5.33,
      -7.618, -1.861, 10.2, 4.361, 18.13, -19.97, -7.889, 0.3818, 4.409, -5.185, -1.019, 8.181, 21.1, -18.33, -4.505, -10.57,
      0.959, 5.264, 3.459, -1.504e-06, -3.459, -5.264, -0.959, 10.57, 4.505, 18.33, -21.1, -8.181, 1.02, 5.185, -5.979, -1.606,
      8.446, 22.3, -18.48, -4.445, -11.05, -0.3048, 2.886, 2.01, -3.026e-06, -2.01, -2.886, 0.3048, 11.05, 4.445, 18.48, -22.3,
      -8.446, 1.606, 5.98, -6.684, -1.882, 8.906, 23.38, -18.26, -4.219, -11.7, -2.227, 1.047, 0.6907, -4.553e-06, -0.6907,
      -1.047, 2.227, 11.71, 4.219, 18.26, -23.38, -8.906, 1.882, 6.685, -7.057, -2.126, 9.344, 24.43, -8.123, -4.865, 4.609,
      -4.754, -0.9062, -0.2268, -5.654e-06, 0.2268, 0.9062, 4.755, -4.609, 4.865, 8.123, -24.43, -9.344, 2.126, 7.057, -7.117,
      -2.009, 9.879, 25.29, -8.758, -5.943, 3.17, -6.913, -2.329, -0.5183, -5.879e-06, 0.5183, 2.329, 6.914, -3.17, 5.944,
      8.758, -25.29, -9.879, 2.008, 7.117, -6.934, -1.735, 10.44, 25.86, -9.553, -7.374, 1.408, 5.46, -3.105, -0.7114, -4.777e-06,
      0.7114, 3.105, -5.46, -1.408, 7.374, 9.553, -25.86, -10.44, 1.734, 6.933, -6.362, -1.185, 10.98, 26.16, -6.174, -9.413,
      -1.035, 3.492, -4.194, -1.114, -1.897e-06, 1.114, 4.194, -3.492, 1.035, 9.413, 6.174, -26.16, -10.98, 1.183, 6.368]
    speed_m_s: [0.006301, 0.0003341, -0.001796, 0.001864, 0.001441, 0.0002672, -0.001442, 0.001377, -0.0005909, -0.001466,
      -0.002228, -0.001466, -0.0005909, 0.001377, -0.001442, 0.0002672, 0.001441, 0.001864, -0.001796, 0.0003341, 0.006301,
      0.000471, -0.002822, 0.001192, 0.00151, 0.0009261, -0.000728, 0.001454, 0.001277, -0.0006561, 0.0001767, -0.0005147,
      0.0001767, -0.0006561, 0.001277, 0.001454, -0.000728, 0.0009261, 0.00151, 0.001192, -0.002822, 0.000471, -0.002996,
      0.0001966, 0.0006403, 0.001033, 1.672e-05, -4.121e-05, 0.001381, 0.0007053, -0.0005633, 0.001678, 0.001094, 0.001678,
      -0.0005633, 0.0007053, 0.001381, -4.121e-05, 1.672e-05, 0.001033, 0.0006403, 0.0001966, -0.002996, -0.0002021, -0.0007248,
      0.0003099, 0.0003372, -0.0003975, 0.0002339, 0.0005109, 0.000193, -0.0004977, -0.0009175, -0.001138, -0.0009175, -0.0004977,
      0.000193, 0.0005109, 0.0002339, -0.0003975, 0.0003372, 0.0003099, -0.0007248, -0.0002021, -0.001589, -0.0007878, -0.0001175,
      0.0001125, -0.0004321, -7.522e-05, 0.0004824, -0.000376, -0.0001349, -0.0002606, -0.0003342, -0.0002606, -0.0001349,
      -0.000376, 0.0004824, -7.522e-05, -0.0004321, 0.0001125, -0.0001175, -0.0007878, -0.001589, -0.00158, -0.000951, -6.667e-05,
      0.0002247, -0.001468, -0.0003195, 0.0007728, -0.0005733, -0.0005754, -0.0003081, -0.000191, -0.0003081, -0.0005754,
      -0.0005733, 0.0007728, -0.0003195, -0.001468, 0.0002247, -6.667e-05, -0.000951, -0.00158, -0.001612, -0.000687, 0.0002634,
      0.0005366, -0.002247, -0.0005999, 0.0008323, -0.0002442, -0.001049, -0.0008319, -0.0006213, -0.0008319, -0.001049, -0.0002442,
      0.0008323, -0.0005999, -0.002247, 0.0005366, 0.0002634, -0.000687, -0.001612, -0.001232, -0.00021, 0.0007544, 0.0009855,
      -0.002772, -0.0008954, 0.0007163, 0.0002396, -0.0008344, -0.001256, -0.001176, -0.001256, -0.0008344, 0.0002396, 0.0007163,
      -0.0008954, -0.002772, 0.0009855, 0.0007544, -0.00021, -0.001232, -0.0007814, 0.0004135, 0.001358, 0.001504, -0.003901,
      -0.001214, 0.0005106, 0.0007314, -0.000504, -0.000857, -0.0005125, -0.000857, -0.000504, 0.0007314, 0.0005106, -0.001214,
      -0.003901, 0.001504, 0.001358, 0.0004135, -0.0007814, -0.0003394, 0.001072, 0.001999, 0.002018, -0.004543, -0.00156,
      0.000221, 0.0003373, 3.949e-05, -0.000204, 0.0003005, -0.000204, 3.949e-05, 0.0003373, 0.000221, -0.00156, -0.004543,
      0.002018, 0.001999, 0.001072, -0.0003394, 1.143e-05, 0.001712, 0.002556, 0.00249, -0.005219, -0.001832, -0.0002163,
      -0.0001179, 6.736e-05, 0.0005607, 0.001445, 0.0005607, 6.736e-05, -0.0001179, -0.0002163, -0.001832, -0.005219, 0.00249,
      0.002556, 0.001712, 1.143e-05, 0.0002351, 0.002263, 0.00306, 0.002831, -0.005895, -0.002184, -0.0007705, -0.0005168,
      -0.0001543, 0.0008522, 0.002197, 0.0008522, -0.0001543, -0.0005168, -0.0007705, -0.002184, -0.005895, 0.002831, 0.00306,
      0.002263, 0.0002351, 0.0001806, 0.002518, 0.003339, 0.002968, -0.006782, -0.002776, -0.001497, -0.0006933, -0.0001396,
      0.001376, 0.002427, 0.001376, -0.0001396, -0.0006933, -0.001497, -0.002776, -0.006782, 0.002968, 0.003339, 0.002518,
      0.0001806, -0.0003045, 0.002569, 0.003325, 0.002746, -0.0009881, -0.003196, 0.0003768, -0.0006125, 0.0003332, 0.001748,
      0.00214, 0.001748, 0.0003332, -0.0006125, 0.0003768, -0.003196, -0.0009881, 0.002746, 0.003325, 0.002569, -0.0003045,
      -0.001391, 0.002081, 0.002889, 0.002035, -0.0004263, -0.003124, 0.001073, -0.001293, 0.0002411, 0.001112, 0.001486,
      0.001112, 0.0002411, -0.001293, 0.001073, -0.003124, -0.0004263, 0.002035, 0.002889, 0.002081, -0.001391, -0.00305,
      0.001158, 0.001906, 0.0006956, -9.714e-05, -0.003568, 0.001109, 0.00518, -0.001222, 1.236e-05, 0.0004539, 1.236e-05,
      -0.001222, 0.00518, 0.001109, -0.003568, -9.714e-05, 0.0006956, 0.001906, 0.001158, -0.00305, -0.005488, -0.000462,
      0.0002636, -0.001432, 0.0003806, -0.004806, 0.0004604, 0.005186, -0.003322, -0.001584, -0.001082, -0.001584, -0.003322,
      0.005186, 0.0004604, -0.004806, 0.0003806, -0.001432, 0.0002636, -0.000462, -0.005486]
