# Calibration table of the turning-radius lookup: robot tethered, substrate paper, 160 Hz square. Written by `calibrate` (docs/calibration.md).
format: footpad_robot/calibration_table/1
robot: tethered
substrate: paper
frequency_hz: 160.0
waveform: square
min_speed_m_s: 0.0006
provenance:
  command: calibrate --robot tethered --substrate paper --freq 160 --seconds 6 --jobs 1 --out config/calibration/tethered_paper_160.yaml
  vpp: [100.0, 125.0, 150.0, 175.0, 200.0, 225.0, 250.0, 275.0, 300.0, 325.0, 350.0, 375.0, 400.0, 425.0, 450.0, 475.0, 500.0]
  bias_v: [-250.0, -225.0, -200.0, -175.0, -150.0, -125.0, -100.0, -75.0, -50.0, -25.0, 0.0, 25.0, 50.0, 75.0, 100.0, 125.0,
    150.0, 175.0, 200.0, 225.0, 250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 1
  run_time_s: 33.5
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 7.10299e-05, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -225.0, speed_m_s: 0.000260466, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.000654731, curvature_1_m: 90.7703, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -175.0, speed_m_s: 0.00218934, curvature_1_m: 35.0613, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.00588547, curvature_1_m: 14.1238, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -125.0, speed_m_s: 0.0126334, curvature_1_m: 40.6907, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.020291, curvature_1_m: 57.3584, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -75.0, speed_m_s: 0.0163605, curvature_1_m: 41.858, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.0147462, curvature_1_m: 35.006, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -25.0, speed_m_s: 0.0142677, curvature_1_m: 10.2004, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.0126283, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 25.0, speed_m_s: 0.0142677, curvature_1_m: -10.2004, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.0147462, curvature_1_m: -35.006, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 75.0, speed_m_s: 0.0163605, curvature_1_m: -41.858, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.020291, curvature_1_m: -57.3584, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 125.0, speed_m_s: 0.0126334, curvature_1_m: -40.6907, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.00588547, curvature_1_m: -14.1238, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 175.0, speed_m_s: 0.00218934, curvature_1_m: -35.0613, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.000654731, curvature_1_m: -90.7703, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 225.0, speed_m_s: 0.000260466, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 7.10299e-05, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.000418442, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -225.0, speed_m_s: 0.00099746, curvature_1_m: 90.0998, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00236267, curvature_1_m: 39.9113, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -175.0, speed_m_s: 0.00596077, curvature_1_m: 19.8876, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.00893239, curvature_1_m: 48.422, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -125.0, speed_m_s: 0.0197087, curvature_1_m: 54.8736, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0267649, curvature_1_m: 65.6399, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -75.0, speed_m_s: 0.0190362, curvature_1_m: 43.252, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0173086, curvature_1_m: 32.7961, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -25.0, speed_m_s: 0.0141951, curvature_1_m: 27.3526, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.0157731, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 25.0, speed_m_s: 0.0141951, curvature_1_m: -27.3526, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0173086, curvature_1_m: -32.7961, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 75.0, speed_m_s: 0.0190362, curvature_1_m: -43.252, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0267649, curvature_1_m: -65.6399, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 125.0, speed_m_s: 0.0197087, curvature_1_m: -54.8736, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.00893239, curvature_1_m: -48.422, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 175.0, speed_m_s: 0.00596077, curvature_1_m: -19.8876, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00236267, curvature_1_m: -39.9113, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 225.0, speed_m_s: 0.00099746, curvature_1_m: -90.0998, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.000418442, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00136696, curvature_1_m: 89.4004, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -225.0, speed_m_s: 0.00228809, curvature_1_m: 51.7522, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.00544401, curvature_1_m: 29.1671, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -175.0, speed_m_s: 0.00891015, curvature_1_m: 47.2986, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0159498, curvature_1_m: 67.2347, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -125.0, speed_m_s: 0.0262593, curvature_1_m: 64.1755, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0328806, curvature_1_m: 69.9403, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -75.0, speed_m_s: 0.0222548, curvature_1_m: 40.8477, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0202037, curvature_1_m: 29.3646, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -25.0, speed_m_s: 0.0179348, curvature_1_m: 22.118, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0178926, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 25.0, speed_m_s: 0.0179348, curvature_1_m: -22.118, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0202037, curvature_1_m: -29.3646, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 75.0, speed_m_s: 0.0222548, curvature_1_m: -40.8477, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0328806, curvature_1_m: -69.9403, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 125.0, speed_m_s: 0.0262593, curvature_1_m: -64.1755, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0159498, curvature_1_m: -67.2347, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 175.0, speed_m_s: 0.00891015, curvature_1_m: -47.2986, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.00544401, curvature_1_m: -29.1671, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 225.0, speed_m_s: 0.00228809, curvature_1_m: -51.7522, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00136696, curvature_1_m: -89.4004, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00212571, curvature_1_m: 68.7971, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -225.0, speed_m_s: 0.00473004, curvature_1_m: 41.4116, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0087002, curvature_1_m: 51.3069, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -175.0, speed_m_s: 0.0109244, curvature_1_m: 83.9097, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0221239, curvature_1_m: 72.5947, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -125.0, speed_m_s: 0.0327911, curvature_1_m: 69.3155, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0388466, curvature_1_m: 72.5113, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -75.0, speed_m_s: 0.0262509, curvature_1_m: 36.9555, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0236267, curvature_1_m: 24.8822, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -25.0, speed_m_s: 0.0228194, curvature_1_m: 16.1864, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0227334, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 25.0, speed_m_s: 0.0228194, curvature_1_m: -16.1864, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0236267, curvature_1_m: -24.8822, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 75.0, speed_m_s: 0.0262509, curvature_1_m: -36.9555, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0388466, curvature_1_m: -72.5113, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 125.0, speed_m_s: 0.0327911, curvature_1_m: -69.3155, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0221239, curvature_1_m: -72.5947, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 175.0, speed_m_s: 0.0109244, curvature_1_m: -83.9097, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0087002, curvature_1_m: -51.3069, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 225.0, speed_m_s: 0.00473004, curvature_1_m: -41.4116, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00212571, curvature_1_m: -68.7971, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.00401127, curvature_1_m: 54.9988, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -225.0, speed_m_s: 0.00772895, curvature_1_m: 61.0522, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0118443, curvature_1_m: 77.7657, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -175.0, speed_m_s: 0.0162011, curvature_1_m: 90.8164, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.02774, curvature_1_m: 77.4389, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -125.0, speed_m_s: 0.0393359, curvature_1_m: 73.2337, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0449811, curvature_1_m: 73.0232, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -75.0, speed_m_s: 0.0309534, curvature_1_m: 33.3082, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0276465, curvature_1_m: 20.3115, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -25.0, speed_m_s: 0.028809, curvature_1_m: 11.3404, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0282376, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 25.0, speed_m_s: 0.028809, curvature_1_m: -11.3404, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0276465, curvature_1_m: -20.3115, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 75.0, speed_m_s: 0.0309534, curvature_1_m: -33.3082, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0449811, curvature_1_m: -73.0232, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 125.0, speed_m_s: 0.0393359, curvature_1_m: -73.2337, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.02774, curvature_1_m: -77.4389, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 175.0, speed_m_s: 0.0162011, curvature_1_m: -90.8164, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0118443, curvature_1_m: -77.7657, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 225.0, speed_m_s: 0.00772895, curvature_1_m: -61.0522, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.00401127, curvature_1_m: -54.9988, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.00674494, curvature_1_m: 75.2473, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -225.0, speed_m_s: 0.0111746, curvature_1_m: 79.3036, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.015043, curvature_1_m: 95.5801, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -175.0, speed_m_s: 0.0218336, curvature_1_m: 91.3229, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0328245, curvature_1_m: 80.9286, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -125.0, speed_m_s: 0.0457194, curvature_1_m: 74.7416, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0511138, curvature_1_m: 72.7735, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -75.0, speed_m_s: 0.0374002, curvature_1_m: 29.3155, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0317378, curvature_1_m: 16.5999, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -25.0, speed_m_s: 0.034066, curvature_1_m: 8.21365, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0339223, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 25.0, speed_m_s: 0.034066, curvature_1_m: -8.21365, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0317378, curvature_1_m: -16.5999, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 75.0, speed_m_s: 0.0374002, curvature_1_m: -29.3155, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0511138, curvature_1_m: -72.7735, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 125.0, speed_m_s: 0.0457194, curvature_1_m: -74.7416, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0328245, curvature_1_m: -80.9286, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 175.0, speed_m_s: 0.0218336, curvature_1_m: -91.3229, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.015043, curvature_1_m: -95.5801, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 225.0, speed_m_s: 0.0111746, curvature_1_m: -79.3036, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.00674494, curvature_1_m: -75.2473, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0102336, curvature_1_m: 89.1684, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -225.0, speed_m_s: 0.0157919, curvature_1_m: 90.7037, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0184109, curvature_1_m: 102.019, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -175.0, speed_m_s: 0.0267372, curvature_1_m: 92.5227, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.038314, curvature_1_m: 81.3263, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -125.0, speed_m_s: 0.0512049, curvature_1_m: 76.1904, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0570959, curvature_1_m: 72.4599, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -75.0, speed_m_s: 0.0454186, curvature_1_m: 26.5087, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.037157, curvature_1_m: 12.262, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -25.0, speed_m_s: 0.040939, curvature_1_m: 5.91793, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0412377, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 25.0, speed_m_s: 0.040939, curvature_1_m: -5.91793, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.037157, curvature_1_m: -12.262, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 75.0, speed_m_s: 0.0454186, curvature_1_m: -26.5087, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0570959, curvature_1_m: -72.4599, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 125.0, speed_m_s: 0.0512049, curvature_1_m: -76.1904, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.038314, curvature_1_m: -81.3263, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 175.0, speed_m_s: 0.0267372, curvature_1_m: -92.5227, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0184109, curvature_1_m: -102.019, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 225.0, speed_m_s: 0.0157919, curvature_1_m: -90.7037, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0102336, curvature_1_m: -89.1684, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0151311, curvature_1_m: 97.8169, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -225.0, speed_m_s: 0.0202196, curvature_1_m: 95.4754, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.021664, curvature_1_m: 104.823, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -175.0, speed_m_s: 0.030975, curvature_1_m: 95.208, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0433402, curvature_1_m: 81.6165, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -125.0, speed_m_s: 0.0566374, curvature_1_m: 75.8665, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0629187, curvature_1_m: 71.9667, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -75.0, speed_m_s: 0.0547205, curvature_1_m: 24.0521, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.060937, curvature_1_m: 17.7448, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -25.0, speed_m_s: 0.0525734, curvature_1_m: 4.43801, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0531627, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 25.0, speed_m_s: 0.0525734, curvature_1_m: -4.43801, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.060937, curvature_1_m: -17.7448, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 75.0, speed_m_s: 0.0547205, curvature_1_m: -24.0521, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0629187, curvature_1_m: -71.9667, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 125.0, speed_m_s: 0.0566374, curvature_1_m: -75.8665, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0433402, curvature_1_m: -81.6165, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 175.0, speed_m_s: 0.030975, curvature_1_m: -95.208, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.021664, curvature_1_m: -104.823, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 225.0, speed_m_s: 0.0202196, curvature_1_m: -95.4754, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0151311, curvature_1_m: -97.8169, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0199872, curvature_1_m: 100.671, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -225.0, speed_m_s: 0.0233345, curvature_1_m: 102.475, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0246393, curvature_1_m: 106.676, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -175.0, speed_m_s: 0.0357506, curvature_1_m: 93.9408, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0477857, curvature_1_m: 81.7225, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -125.0, speed_m_s: 0.0616358, curvature_1_m: 75.4009, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0687783, curvature_1_m: 70.7282, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -75.0, speed_m_s: 0.0802688, curvature_1_m: 30.7314, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0731871, curvature_1_m: 15.5581, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -25.0, speed_m_s: 0.0600773, curvature_1_m: 3.38596, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0602649, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 25.0, speed_m_s: 0.0600773, curvature_1_m: -3.38596, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0731871, curvature_1_m: -15.5581, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 75.0, speed_m_s: 0.0802688, curvature_1_m: -30.7314, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0687783, curvature_1_m: -70.7282, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 125.0, speed_m_s: 0.0616358, curvature_1_m: -75.4009, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0477857, curvature_1_m: -81.7225, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 175.0, speed_m_s: 0.0357506, curvature_1_m: -93.9408, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0246393, curvature_1_m: -106.676, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 225.0, speed_m_s: 0.0233345, curvature_1_m: -102.475, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0199872, curvature_1_m: -100.671, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0244363, curvature_1_m: 102.623, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -225.0, speed_m_s: 0.026528, curvature_1_m: 105.47, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.027219, curvature_1_m: 108.782, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -175.0, speed_m_s: 0.0397481, curvature_1_m: 94.1974, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0520942, curvature_1_m: 81.2538, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -125.0, speed_m_s: 0.0668545, curvature_1_m: 74.2327, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0744223, curvature_1_m: 69.5971, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -75.0, speed_m_s: 0.0855753, curvature_1_m: 31.3576, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0904274, curvature_1_m: 14.2724, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -25.0, speed_m_s: 0.0922253, curvature_1_m: 6.77309, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0949631, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 25.0, speed_m_s: 0.0922253, curvature_1_m: -6.77309, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0904274, curvature_1_m: -14.2724, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 75.0, speed_m_s: 0.0855753, curvature_1_m: -31.3576, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0744223, curvature_1_m: -69.5971, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 125.0, speed_m_s: 0.0668545, curvature_1_m: -74.2327, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0520942, curvature_1_m: -81.2538, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 175.0, speed_m_s: 0.0397481, curvature_1_m: -94.1974, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.027219, curvature_1_m: -108.782, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 225.0, speed_m_s: 0.026528, curvature_1_m: -105.47, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0244363, curvature_1_m: -102.623, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.027884, curvature_1_m: 106.297, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -225.0, speed_m_s: 0.030093, curvature_1_m: 104.364, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0302626, curvature_1_m: 108.537, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -175.0, speed_m_s: 0.0434763, curvature_1_m: 93.7124, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0562289, curvature_1_m: 80.276, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -125.0, speed_m_s: 0.0706574, curvature_1_m: 71.7646, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0799912, curvature_1_m: 67.7845, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -75.0, speed_m_s: 0.0837178, curvature_1_m: 51.6602, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.098784, curvature_1_m: 14.8746, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -25.0, speed_m_s: 0.102844, curvature_1_m: 7.05705, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.103096, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 25.0, speed_m_s: 0.102844, curvature_1_m: -7.05705, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.098784, curvature_1_m: -14.8746, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 75.0, speed_m_s: 0.0837178, curvature_1_m: -51.6602, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0799912, curvature_1_m: -67.7845, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 125.0, speed_m_s: 0.0706574, curvature_1_m: -71.7646, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0562289, curvature_1_m: -80.276, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 175.0, speed_m_s: 0.0434763, curvature_1_m: -93.7124, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0302626, curvature_1_m: -108.537, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 225.0, speed_m_s: 0.030093, curvature_1_m: -104.364, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.027884, curvature_1_m: -106.297, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0316749, curvature_1_m: 106.269, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -225.0, speed_m_s: 0.0325478, curvature_1_m: 107.673, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0336815, curvature_1_m: 107.78, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -175.0, speed_m_s: 0.0468919, curvature_1_m: 93.1816, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0600591, curvature_1_m: 79.0678, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -125.0, speed_m_s: 0.0749837, curvature_1_m: 69.7186, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0855514, curvature_1_m: 65.3343, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -75.0, speed_m_s: 0.0910488, curvature_1_m: 49.4267, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.104043, curvature_1_m: 18.5413, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -25.0, speed_m_s: 0.109283, curvature_1_m: 6.27972, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.112198, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 25.0, speed_m_s: 0.109283, curvature_1_m: -6.27972, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.104043, curvature_1_m: -18.5413, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 75.0, speed_m_s: 0.0910488, curvature_1_m: -49.4267, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0855514, curvature_1_m: -65.3343, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 125.0, speed_m_s: 0.0749837, curvature_1_m: -69.7186, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0600591, curvature_1_m: -79.0678, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 175.0, speed_m_s: 0.0468919, curvature_1_m: -93.1816, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0336815, curvature_1_m: -107.78, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 225.0, speed_m_s: 0.0325478, curvature_1_m: -107.673, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0316749, curvature_1_m: -106.269, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0349574, curvature_1_m: 106.505, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -225.0, speed_m_s: 0.0353703, curvature_1_m: 107.942, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0371145, curvature_1_m: 106.834, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -175.0, speed_m_s: 0.0502012, curvature_1_m: 92.037, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0630604, curvature_1_m: 78.4019, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -125.0, speed_m_s: 0.0787863, curvature_1_m: 68.5327, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0913648, curvature_1_m: 62.3489, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -75.0, speed_m_s: 0.0987109, curvature_1_m: 46.6036, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.108588, curvature_1_m: 27.1008, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -25.0, speed_m_s: 0.116063, curvature_1_m: 8.94476, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.119665, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 25.0, speed_m_s: 0.116063, curvature_1_m: -8.94476, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.108588, curvature_1_m: -27.1008, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 75.0, speed_m_s: 0.0987109, curvature_1_m: -46.6036, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0913648, curvature_1_m: -62.3489, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 125.0, speed_m_s: 0.0787863, curvature_1_m: -68.5327, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0630604, curvature_1_m: -78.4019, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 175.0, speed_m_s: 0.0502012, curvature_1_m: -92.037, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0371145, curvature_1_m: -106.834, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 225.0, speed_m_s: 0.0353703, curvature_1_m: -107.942, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0349574, curvature_1_m: -106.505, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0380092, curvature_1_m: 106.522, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -225.0, speed_m_s: 0.0379829, curvature_1_m: 108.031, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0399585, curvature_1_m: 106.115, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -175.0, speed_m_s: 0.0532372, curvature_1_m: 90.745, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0660487, curvature_1_m: 76.9457, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -125.0, speed_m_s: 0.0818776, curvature_1_m: 65.8501, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0952926, curvature_1_m: 60.6478, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -75.0, speed_m_s: 0.106246, curvature_1_m: 43.7524, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.117469, curvature_1_m: 25.5752, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -25.0, speed_m_s: 0.124709, curvature_1_m: 11.7812, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.131149, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 25.0, speed_m_s: 0.124709, curvature_1_m: -11.7812, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.117469, curvature_1_m: -25.5752, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 75.0, speed_m_s: 0.106246, curvature_1_m: -43.7524, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0952926, curvature_1_m: -60.6478, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 125.0, speed_m_s: 0.0818776, curvature_1_m: -65.8501, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0660487, curvature_1_m: -76.9457, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 175.0, speed_m_s: 0.0532372, curvature_1_m: -90.745, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0399585, curvature_1_m: -106.115, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 225.0, speed_m_s: 0.0379829, curvature_1_m: -108.031, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0380092, curvature_1_m: -106.522, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0408532, curvature_1_m: 106.75, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -225.0, speed_m_s: 0.0403912, curvature_1_m: 108.006, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0424921, curvature_1_m: 105.219, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -175.0, speed_m_s: 0.0555733, curvature_1_m: 89.9993, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0687812, curvature_1_m: 75.3713, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -125.0, speed_m_s: 0.0854046, curvature_1_m: 63.1745, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.101062, curvature_1_m: 56.4639, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -75.0, speed_m_s: 0.113682, curvature_1_m: 40.9331, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.125553, curvature_1_m: 24.2955, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -25.0, speed_m_s: 0.13307, curvature_1_m: 11.2582, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.142573, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 25.0, speed_m_s: 0.13307, curvature_1_m: -11.2582, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.125553, curvature_1_m: -24.2955, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 75.0, speed_m_s: 0.113682, curvature_1_m: -40.9331, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.101062, curvature_1_m: -56.4639, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 125.0, speed_m_s: 0.0854046, curvature_1_m: -63.1745, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0687812, curvature_1_m: -75.3713, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 175.0, speed_m_s: 0.0555733, curvature_1_m: -89.9993, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0424921, curvature_1_m: -105.219, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 225.0, speed_m_s: 0.0403912, curvature_1_m: -108.006, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0408532, curvature_1_m: -106.75, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0435544, curvature_1_m: 106.783, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -225.0, speed_m_s: 0.0427094, curvature_1_m: 107.538, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0446331, curvature_1_m: 104.442, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -175.0, speed_m_s: 0.0575019, curvature_1_m: 89.2899, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0722998, curvature_1_m: 72.4446, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -125.0, speed_m_s: 0.0881608, curvature_1_m: 60.9478, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.103827, curvature_1_m: 53.5277, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -75.0, speed_m_s: 0.122134, curvature_1_m: 37.1849, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.132987, curvature_1_m: 23.1256, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -25.0, speed_m_s: 0.140001, curvature_1_m: 10.9651, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.146073, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 25.0, speed_m_s: 0.140001, curvature_1_m: -10.9651, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.132987, curvature_1_m: -23.1256, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 75.0, speed_m_s: 0.122134, curvature_1_m: -37.1849, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.103827, curvature_1_m: -53.5277, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 125.0, speed_m_s: 0.0881608, curvature_1_m: -60.9478, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0722998, curvature_1_m: -72.4446, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 175.0, speed_m_s: 0.0575019, curvature_1_m: -89.2899, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0446331, curvature_1_m: -104.442, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 225.0, speed_m_s: 0.0427094, curvature_1_m: -107.538, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0435544, curvature_1_m: -106.783, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0460285, curvature_1_m: 106.745, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -225.0, speed_m_s: 0.0448128, curvature_1_m: 107.238, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0463885, curvature_1_m: 103.671, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -175.0, speed_m_s: 0.0594561, curvature_1_m: 87.9653, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.07426, curvature_1_m: 70.7453, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -125.0, speed_m_s: 0.0918065, curvature_1_m: 56.4683, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.106813, curvature_1_m: 50.1345, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -75.0, speed_m_s: 0.128748, curvature_1_m: 34.7982, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.139604, curvature_1_m: 22.0015, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -25.0, speed_m_s: 0.146684, curvature_1_m: 10.4916, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.152636, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 25.0, speed_m_s: 0.146684, curvature_1_m: -10.4916, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.139604, curvature_1_m: -22.0015, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 75.0, speed_m_s: 0.128748, curvature_1_m: -34.7982, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.106813, curvature_1_m: -50.1345, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 125.0, speed_m_s: 0.0918065, curvature_1_m: -56.4683, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0742447, curvature_1_m: -70.7681, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 175.0, speed_m_s: 0.0594561, curvature_1_m: -87.9653, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0464252, curvature_1_m: -103.552, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 225.0, speed_m_s: 0.0448244, curvature_1_m: -107.126, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0460223, curvature_1_m: -106.761, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 10.3768, speed_m_s: 0.00455842}
  curvature_1_m:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [48.46687509329539, 45.36672662887838, 45.36672662887838, 45.36672662887838, 25.447718865714513, -25.4477049961256,
      -45.36672633014709, -45.36672633014709, -45.36672633014709, -48.46652089584611]
    - [68.14255923429462, 68.14255923429462, 68.14255923429462, 63.04137460069911, 21.98180625068474, -21.981941792844175,
      -63.04142765827615, -68.14173657337292, -68.14173657337292, -68.14173657337292]
    - [94.4150508882856, 94.4150508882856, 94.4150508882856, 68.48469027246416, 13.66845162873705, -13.668558540770327, -68.4843041273623,
      -94.41436620354017, -94.41436620354017, -94.41436620354017]
    - [110.45779159492119, 110.45779159492119, 102.55307286814927, 66.38448121436001, 14.215392331993904, -14.215016717570244,
      -66.38385337110552, -102.55474184169975, -110.46177281058246, -110.46177281058246]
    - [111.79834444058355, 111.79834444058355, 94.09707205694116, 59.52343890820112, 18.05485789300255, -18.054370002173734,
      -59.52477003090123, -94.09896589199755, -111.79950491111302, -111.79950491111302]
    - [109.82913018809279, 109.82913018809279, 87.53596823105337, 51.026426109313384, 16.24362390874461, -16.244822521599282,
      -51.03127969991116, -87.51613142554208, -109.78912214086938, -109.78912214086938]
  speed_m_s:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [-0.0018920370782954414, -0.0030520104139033447, 0.0029121634614446973, 0.013845374455517812, 0.013308170578733736,
      0.013308167379901314, 0.013845361511416465, 0.002912155728419366, -0.0030520044560988294, -0.0018920446778710465]
    - [-0.0016769790583476447, 0.0003091375839250135, 0.01180484921315348, 0.023554969560352162, 0.012922949402347735, 0.012922935772168437,
      0.023554959004401563, 0.011804889192721602, 0.00030920343999616524, -0.0016769731442522057]
    - [0.009196614598404824, 0.010521620917995682, 0.027425252050052567, 0.04996788267183939, 0.04486552786759598, 0.04486553723415849,
      0.049967956181191056, 0.027425311875010752, 0.010521584537473018, 0.009196654657581122]
    - [0.028296382294488994, 0.025069078615511744, 0.04418210433529082, 0.08286280386997423, 0.10440984970654979, 0.10440996286158606,
      0.08286304606819628, 0.04418191900313166, 0.02506847439667295, 0.028296402628415634]
    - [0.04025428736332298, 0.03519734307830047, 0.053441146267919654, 0.09910201413894759, 0.13945355304509027, 0.13945368856684856,
      0.09910196312637468, 0.05344096937481437, 0.03519764845415924, 0.04025414941885108]
    - [0.044753490747854965, 0.03968130757798964, 0.0570476886369629, 0.10530992948305581, 0.15201510317333777, 0.15201479215395663,
      0.10530748467344647, 0.057048828559576346, 0.039688894772268696, 0.04475266864324437]
  residuals:
    curvature_1_m: [null, null, 45.32, -10.31, -31.03, -3.275, 16.41, 6.478, 8.244, -4.46, -6.652e-06, 4.46, -8.244, -6.478,
      -16.41, 3.275, 31.03, 10.31, -45.32, null, null, null, 32.47, -17.14, -36.65, -7.011, 2.119, 18.14, 4.101, 4.722, 12.62,
      2.57e-05, -12.62, -4.722, -4.101, -18.14, -2.119, 7.011, 36.65, 17.14, -32.47, null, 21.42, -15.62, -37.62, -18.42,
      3.679, 4.835, 17.86, -0.6669, 0.7421, 7.599, 4.231e-05, -7.599, -0.7421, 0.6669, -17.86, -4.835, -3.679, 18.42, 37.62,
      15.62, -21.42, -7.136, -34.21, -23.57, 10.75, 2.751, 5.207, 17.41, -5.837, -3.735, 2.061, 4.516e-05, -2.061, 3.735,
      5.837, -17.41, -5.207, -2.751, -10.75, 23.57, 34.21, 7.135, -27.82, -21.53, -3.783, 11.71, 2.819, 5.79, 16.09, -9.998,
      -7.957, -2.307, 3.625e-05, 2.307, 7.957, 9.998, -16.09, -5.791, -2.82, -11.71, 3.783, 21.53, 27.82, -13.49, -9.122,
      8.564, 7.505, 2.724, 5.013, 14.79, -14.06, -11.19, -4.969, 1.757e-05, 4.969, 11.19, 14.06, -14.79, -5.013, -2.724, -7.505,
      -8.564, 9.122, 13.49, -4.639, -2.642, 10.53, 4.983, 0.4186, 4.859, 13.85, -16.8, -15.1, -6.905, -8.824e-06, 6.905, 15.1,
      16.8, -13.85, -4.86, -0.4188, -4.983, -10.53, 2.642, 4.639, -0.2747, -1.972, 9.729, 4.808, -1.26, 3.454, 13.0, -19.15,
      -9.332, -8.156, -4.048e-05, 8.155, 9.332, 19.15, -13.0, -3.454, 1.26, -4.808, -9.729, 1.973, 0.2757, -0.9866, 1.68,
      8.788, 1.484, -2.435, 2.4, 11.67, -12.34, -11.33, -9.091, -7.463e-05, 9.091, 11.33, 12.34, -11.67, -2.4, 2.436, -1.483,
      -8.787, -1.679, 0.9881, -1.943, 2.02, 8.847, 0.4293, -3.542, 1.109, 10.69, -11.52, -12.52, -5.681, -0.0001085, 5.68,
      12.52, 11.52, -10.69, -1.109, 3.543, -0.4285, -8.846, -2.019, 1.945, -0.5813, -1.111, 7.24, -0.6771, -4.559, -1.043,
      9.281, 9.038, -11.87, -5.448, -0.0001394, 5.448, 11.87, -9.038, -9.281, 1.043, 4.559, 0.6782, -7.238, 1.113, 0.5837,
      -2.387, 0.741, 5.745, -1.196, -5.251, -2.359, 7.476, 7.14, -8.193, -6.332, -0.0001643, 6.331, 8.193, -7.14, -7.476,
      2.36, 5.251, 1.197, -5.743, -0.7387, 2.39, -3.428, 0.08438, 4.644, -1.729, -4.857, -2.385, 5.424, 4.798, 0.4127, -3.784,
      -0.0001688, 3.783, -0.4128, -4.798, -5.424, 2.386, 4.858, 1.73, -4.642, -0.08277, 3.429, -4.179, -0.2196, 4.346, -1.809,
      -4.676, -3.395, 5.069, 2.718, -0.8965, -0.9918, -0.0001208, 0.9916, 0.8966, -2.718, -5.068, 3.395, 4.676, 1.809, -4.347,
      0.2184, 4.177, -4.196, -0.1011, 4.443, -0.7375, -3.995, -3.797, 2.774, 1.113, -1.65, -1.4, 1.346e-05, 1.4, 1.65, -1.112,
      -2.773, 3.797, 3.993, 0.734, -4.449, 0.09347, 4.188, -3.877, 0.1167, 5.227, 0.9791, -4.007, -3.06, 2.401, -0.827, -1.842,
      -1.332, 0.0002676, 1.333, 1.843, 0.8285, -2.4, 3.059, 4.002, -0.9887, -5.241, -0.1357, 3.857, -3.084, 1.049, 6.579,
      2.693, -2.095, -3.799, 2.376, -0.6587, -1.397, -1.112, 0.0006755, 1.114, 1.399, 0.6612, -2.375, 3.796, 2.061, -2.713,
      -6.49, -0.9744, 3.028]
    speed_m_s: [0.001963, 0.002012, 0.000201, -0.001553, -0.001349, 0.002323, 0.007893, 0.003067, 0.0013, 0.0009043, -0.0007022,
      0.0009043, 0.0013, 0.003067, 0.007893, 0.002323, -0.001349, -0.001553, 0.000201, 0.002012, 0.001963, 0.00167, 0.000642,
      -0.001517, -0.00224, -0.003379, 0.004207, 0.009649, 0.001997, 0.001204, -0.001033, 0.0008464, -0.001033, 0.001204, 0.001997,
      0.009649, 0.004207, -0.003379, -0.00224, -0.001517, 0.000642, 0.00167, 0.001065, -0.0005644, -0.001967, -0.003782, -0.001595,
      0.005096, 0.01007, -0.000139, -0.000777, -0.001799, -0.001413, -0.001799, -0.000777, -0.000139, 0.01007, 0.005096, -0.001595,
      -0.003782, -0.001967, -0.0005644, 0.001065, -0.0004551, -0.0009141, -0.002295, -0.006243, -0.0007253, 0.005647, 0.009617,
      -0.002749, -0.003989, -0.00353, -0.003181, -0.00353, -0.003989, -0.002749, 0.009617, 0.005647, -0.0007253, -0.006243,
      -0.002295, -0.0009141, -0.0004551, -0.001385, -0.0009058, -0.002735, -0.005371, -0.000398, 0.006045, 0.00885, -0.005547,
      -0.007904, -0.005736, -0.00596, -0.005736, -0.007904, -0.005547, 0.00885, 0.006045, -0.000398, -0.005371, -0.002735,
      -0.0009058, -0.001385, -0.001817, -0.0005542, -0.003068, -0.004021, -0.0005002, 0.006268, 0.007845, -0.00714, -0.01259,
      -0.009725, -0.009679, -0.009725, -0.01259, -0.00714, 0.007845, 0.006268, -0.0005003, -0.004021, -0.003068, -0.0005542,
      -0.001817, -0.001662, 0.0009566, -0.003129, -0.003231, -1.362e-05, 0.005724, 0.006691, -0.007356, -0.01634, -0.01264,
      -0.01236, -0.01264, -0.01634, -0.007356, 0.006691, 0.005724, -1.366e-05, -0.003231, -0.003129, 0.0009567, -0.001662,
      -0.0001793, 0.0023, -0.003192, -0.002926, 0.0002215, 0.005322, 0.005491, -0.006311, -0.001893, -0.01106, -0.01073, -0.01106,
      -0.001893, -0.006311, 0.005491, 0.005322, 0.0002215, -0.002926, -0.003192, 0.0023, -0.0001793, 0.001207, 0.002352, -0.003433,
      -0.001918, 8.105e-05, 0.004688, 0.004474, 0.01102, 0.0009461, -0.01377, -0.01411, -0.01377, 0.0009461, 0.01102, 0.004474,
      0.004688, 8.103e-05, -0.001918, -0.003433, 0.002353, 0.001207, 0.002157, 0.002503, -0.003983, -0.001536, 1.437e-06,
      0.004486, 0.00342, 0.008216, 0.008793, 0.008121, 0.01004, 0.008121, 0.008793, 0.008216, 0.00342, 0.004486, 1.439e-06,
      -0.001535, -0.003983, 0.002503, 0.002157, 0.002104, 0.003042, -0.003997, -0.001285, -6.146e-05, 0.003088, 0.002502,
      -0.001588, 0.007865, 0.008546, 0.007671, 0.008546, 0.007865, -0.001588, 0.002502, 0.003087, -6.144e-05, -0.001285, -0.003997,
      0.003043, 0.002104, 0.002418, 0.002488, -0.003576, -0.001225, -0.0002456, 0.002439, 0.001817, -0.001975, 0.004039, 0.004969,
      0.006442, 0.004969, 0.004039, -0.001975, 0.001817, 0.002439, -0.0002455, -0.001225, -0.003576, 0.002488, 0.002418, 0.002282,
      0.002329, -0.003082, -0.001149, -0.001071, 0.001511, 0.001666, -0.001735, -0.0002011, 0.00203, 0.003876, 0.00203, -0.0002012,
      -0.001735, 0.001666, 0.001511, -0.001071, -0.001149, -0.003082, 0.002329, 0.002282, 0.002024, 0.002019, -0.003094, -0.001204,
      -0.001702, 0.0001425, -4.128e-05, -0.001245, 0.0003058, 0.00139, 0.005767, 0.00139, 0.0003058, -0.001245, -4.118e-05,
      0.0001426, -0.001702, -0.001204, -0.003095, 0.002019, 0.002024, 0.001718, 0.001596, -0.003309, -0.001794, -0.002358,
      -0.0004895, 0.0004702, -0.0003998, 0.0005404, 0.001036, 0.008184, 0.001036, 0.0005405, -0.0003995, 0.0004705, -0.0004892,
      -0.002358, -0.001794, -0.00331, 0.001595, 0.001718, 0.001479, 0.001207, -0.003783, -0.002604, -0.001975, -0.001562,
      -0.001598, 0.001998, 0.0007627, -4.202e-05, 0.003407, -4.184e-05, 0.0007631, 0.001999, -0.001597, -0.001562, -0.001975,
      -0.002605, -0.003786, 0.001205, 0.00148, 0.001275, 0.000761, -0.004486, -0.003179, -0.002876, -0.001386, -0.002971,
      0.003173, 0.0009175, -0.0005239, 0.002567, -0.0005236, 0.0009184, 0.003175, -0.002969, -0.001385, -0.002891, -0.003181,
      -0.004453, 0.0007684, 0.00127]
