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
  run_time_s: 31.2
  fit: grid resolution (robot_control.lookup_fit.grid_fit_options)
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.000655741, curvature_1_m: 95.4984, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -240.0, speed_m_s: 0.000955971, curvature_1_m: 90.0982, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -230.0, speed_m_s: 0.0015084, curvature_1_m: 64.9606, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -220.0, speed_m_s: 0.0021834, curvature_1_m: 46.3621, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -210.0, speed_m_s: 0.00285681, curvature_1_m: 38.3778, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.00321584, curvature_1_m: 37.8703, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -190.0, speed_m_s: 0.00370739, curvature_1_m: 40.3615, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -180.0, speed_m_s: 0.00483528, curvature_1_m: 48.0247, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -170.0, speed_m_s: 0.00704491, curvature_1_m: 55.3241, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -160.0, speed_m_s: 0.010193, curvature_1_m: 58.1953, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.0119143, curvature_1_m: 65.5984, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -140.0, speed_m_s: 0.0126309, curvature_1_m: 72.1948, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -130.0, speed_m_s: 0.0129001, curvature_1_m: 75.837, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -120.0, speed_m_s: 0.0126879, curvature_1_m: 78.9496, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -110.0, speed_m_s: 0.0120042, curvature_1_m: 82.9775, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0109443, curvature_1_m: 88.6949, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -90.0, speed_m_s: 0.00982789, curvature_1_m: 93.6172, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -80.0, speed_m_s: 0.0109041, curvature_1_m: 64.8034, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -70.0, speed_m_s: 0.0119789, curvature_1_m: 40.7527, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -60.0, speed_m_s: 0.0107833, curvature_1_m: 40.5719, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.00912522, curvature_1_m: 38.5759, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -40.0, speed_m_s: 0.00794076, curvature_1_m: 39.7123, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -30.0, speed_m_s: 0.00690112, curvature_1_m: 39.7341, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -20.0, speed_m_s: 0.00605922, curvature_1_m: 34.9926, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -10.0, speed_m_s: 0.00553448, curvature_1_m: 21.2761, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.00531108, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 10.0, speed_m_s: 0.00553448, curvature_1_m: -21.2761, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 20.0, speed_m_s: 0.00605922, curvature_1_m: -34.9926, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 30.0, speed_m_s: 0.00690112, curvature_1_m: -39.7341, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 40.0, speed_m_s: 0.00794076, curvature_1_m: -39.7123, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.00912522, curvature_1_m: -38.5759, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 60.0, speed_m_s: 0.0107833, curvature_1_m: -40.5719, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 70.0, speed_m_s: 0.0119789, curvature_1_m: -40.7527, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 80.0, speed_m_s: 0.0109041, curvature_1_m: -64.8034, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 90.0, speed_m_s: 0.00982789, curvature_1_m: -93.6172, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0109443, curvature_1_m: -88.6949, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 110.0, speed_m_s: 0.0120042, curvature_1_m: -82.9775, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 120.0, speed_m_s: 0.0126879, curvature_1_m: -78.9496, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 130.0, speed_m_s: 0.0129001, curvature_1_m: -75.837, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 140.0, speed_m_s: 0.0126309, curvature_1_m: -72.1948, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.0119143, curvature_1_m: -65.5984, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 160.0, speed_m_s: 0.010193, curvature_1_m: -58.1953, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 170.0, speed_m_s: 0.00704491, curvature_1_m: -55.3241, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 180.0, speed_m_s: 0.00483528, curvature_1_m: -48.0247, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 190.0, speed_m_s: 0.00370739, curvature_1_m: -40.3615, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.00321584, curvature_1_m: -37.8703, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 210.0, speed_m_s: 0.00285681, curvature_1_m: -38.3778, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 220.0, speed_m_s: 0.0021834, curvature_1_m: -46.3621, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 230.0, speed_m_s: 0.0015084, curvature_1_m: -64.9606, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 240.0, speed_m_s: 0.000955971, curvature_1_m: -90.0982, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.000655741, curvature_1_m: -95.4984, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.00272994, curvature_1_m: 50.6366, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -240.0, speed_m_s: 0.00351112, curvature_1_m: 41.0341, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -230.0, speed_m_s: 0.00402853, curvature_1_m: 39.7924, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -220.0, speed_m_s: 0.00439055, curvature_1_m: 42.0194, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -210.0, speed_m_s: 0.00501263, curvature_1_m: 48.9282, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00663387, curvature_1_m: 57.7183, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -190.0, speed_m_s: 0.00973885, curvature_1_m: 62.0404, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -180.0, speed_m_s: 0.0131732, curvature_1_m: 63.8218, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -170.0, speed_m_s: 0.0148319, curvature_1_m: 74.1956, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -160.0, speed_m_s: 0.0159852, curvature_1_m: 80.5631, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0166458, curvature_1_m: 84.1569, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -140.0, speed_m_s: 0.0167349, curvature_1_m: 87.1631, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -130.0, speed_m_s: 0.0161576, curvature_1_m: 91.7772, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -120.0, speed_m_s: 0.0152625, curvature_1_m: 95.864, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -110.0, speed_m_s: 0.0141478, curvature_1_m: 99.501, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0129065, curvature_1_m: 102.782, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -90.0, speed_m_s: 0.0135409, curvature_1_m: 72.779, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -80.0, speed_m_s: 0.0128933, curvature_1_m: 63.5263, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -70.0, speed_m_s: 0.0131345, curvature_1_m: 45.3429, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -60.0, speed_m_s: 0.012068, curvature_1_m: 43.6019, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0102557, curvature_1_m: 39.7602, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -40.0, speed_m_s: 0.00924819, curvature_1_m: 38.7316, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -30.0, speed_m_s: 0.00839083, curvature_1_m: 36.1675, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -20.0, speed_m_s: 0.00770857, curvature_1_m: 30.0007, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -10.0, speed_m_s: 0.00976942, curvature_1_m: 8.88489, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.00955485, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 10.0, speed_m_s: 0.00976942, curvature_1_m: -8.88489, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 20.0, speed_m_s: 0.00770857, curvature_1_m: -30.0007, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 30.0, speed_m_s: 0.00839083, curvature_1_m: -36.1675, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 40.0, speed_m_s: 0.00924819, curvature_1_m: -38.7316, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0102557, curvature_1_m: -39.7602, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 60.0, speed_m_s: 0.012068, curvature_1_m: -43.6019, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 70.0, speed_m_s: 0.0131345, curvature_1_m: -45.3429, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 80.0, speed_m_s: 0.0128933, curvature_1_m: -63.5263, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 90.0, speed_m_s: 0.0135409, curvature_1_m: -72.779, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0129065, curvature_1_m: -102.782, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 110.0, speed_m_s: 0.0141478, curvature_1_m: -99.501, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 120.0, speed_m_s: 0.0152625, curvature_1_m: -95.864, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 130.0, speed_m_s: 0.0161576, curvature_1_m: -91.7772, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 140.0, speed_m_s: 0.0167349, curvature_1_m: -87.1631, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0166458, curvature_1_m: -84.1569, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 160.0, speed_m_s: 0.0159852, curvature_1_m: -80.5631, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 170.0, speed_m_s: 0.0148319, curvature_1_m: -74.1956, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 180.0, speed_m_s: 0.0131732, curvature_1_m: -63.8218, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 190.0, speed_m_s: 0.00973885, curvature_1_m: -62.0404, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00663387, curvature_1_m: -57.7183, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 210.0, speed_m_s: 0.00501263, curvature_1_m: -48.9282, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 220.0, speed_m_s: 0.00439055, curvature_1_m: -42.0194, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 230.0, speed_m_s: 0.00402853, curvature_1_m: -39.7924, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 240.0, speed_m_s: 0.00351112, curvature_1_m: -41.0341, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.00272994, curvature_1_m: -50.6366, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00506514, curvature_1_m: 43.9854, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -240.0, speed_m_s: 0.0053813, curvature_1_m: 49.7049, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -230.0, speed_m_s: 0.00598951, curvature_1_m: 59.127, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -220.0, speed_m_s: 0.0079218, curvature_1_m: 66.853, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -210.0, speed_m_s: 0.0116011, curvature_1_m: 68.4986, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.0152398, curvature_1_m: 69.2874, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -190.0, speed_m_s: 0.017163, curvature_1_m: 78.7476, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -180.0, speed_m_s: 0.0188362, curvature_1_m: 86.0531, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -170.0, speed_m_s: 0.0201432, curvature_1_m: 89.7565, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -160.0, speed_m_s: 0.0207381, curvature_1_m: 93.2362, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0206595, curvature_1_m: 97.1305, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -140.0, speed_m_s: 0.0201242, curvature_1_m: 100.32, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -130.0, speed_m_s: 0.0191951, curvature_1_m: 103.152, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -120.0, speed_m_s: 0.0179885, curvature_1_m: 105.712, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -110.0, speed_m_s: 0.0166154, curvature_1_m: 107.988, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0163286, curvature_1_m: 78.5773, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -90.0, speed_m_s: 0.0154702, curvature_1_m: 70.5862, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -80.0, speed_m_s: 0.0152952, curvature_1_m: 53.0764, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -70.0, speed_m_s: 0.0140292, curvature_1_m: 50.7045, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -60.0, speed_m_s: 0.0130013, curvature_1_m: 47.8115, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0121898, curvature_1_m: 44.4776, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -40.0, speed_m_s: 0.0107226, curvature_1_m: 37.456, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -30.0, speed_m_s: 0.00996225, curvature_1_m: 33.5799, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -20.0, speed_m_s: 0.00940558, curvature_1_m: 26.559, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -10.0, speed_m_s: 0.00907393, curvature_1_m: 14.2515, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.00898462, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 10.0, speed_m_s: 0.00907393, curvature_1_m: -14.2515, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 20.0, speed_m_s: 0.00940558, curvature_1_m: -26.559, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 30.0, speed_m_s: 0.00996225, curvature_1_m: -33.5799, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 40.0, speed_m_s: 0.0107226, curvature_1_m: -37.456, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0121898, curvature_1_m: -44.4776, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 60.0, speed_m_s: 0.0130013, curvature_1_m: -47.8115, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 70.0, speed_m_s: 0.0140292, curvature_1_m: -50.7045, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 80.0, speed_m_s: 0.0152952, curvature_1_m: -53.0764, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 90.0, speed_m_s: 0.0154702, curvature_1_m: -70.5862, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0163286, curvature_1_m: -78.5773, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 110.0, speed_m_s: 0.0166154, curvature_1_m: -107.988, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 120.0, speed_m_s: 0.0179885, curvature_1_m: -105.712, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 130.0, speed_m_s: 0.0191951, curvature_1_m: -103.152, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 140.0, speed_m_s: 0.0201242, curvature_1_m: -100.32, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0206595, curvature_1_m: -97.1305, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 160.0, speed_m_s: 0.0207381, curvature_1_m: -93.2362, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 170.0, speed_m_s: 0.0201432, curvature_1_m: -89.7565, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 180.0, speed_m_s: 0.0188362, curvature_1_m: -86.0531, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 190.0, speed_m_s: 0.017163, curvature_1_m: -78.7476, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.0152398, curvature_1_m: -69.2874, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 210.0, speed_m_s: 0.0116011, curvature_1_m: -68.4986, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 220.0, speed_m_s: 0.0079218, curvature_1_m: -66.853, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 230.0, speed_m_s: 0.00598951, curvature_1_m: -59.127, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 240.0, speed_m_s: 0.0053813, curvature_1_m: -49.7049, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00506514, curvature_1_m: -43.9854, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00670369, curvature_1_m: 69.0354, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -240.0, speed_m_s: 0.00864023, curvature_1_m: 75.7122, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -230.0, speed_m_s: 0.0125774, curvature_1_m: 75.4595, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -220.0, speed_m_s: 0.0164511, curvature_1_m: 75.033, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -210.0, speed_m_s: 0.0192897, curvature_1_m: 77.5972, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0208078, curvature_1_m: 89.1817, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -190.0, speed_m_s: 0.0228643, curvature_1_m: 93.4691, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -180.0, speed_m_s: 0.0242661, curvature_1_m: 97.2062, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -170.0, speed_m_s: 0.0250167, curvature_1_m: 100.415, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -160.0, speed_m_s: 0.0251654, curvature_1_m: 102.967, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0247185, curvature_1_m: 105.224, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -140.0, speed_m_s: 0.0237898, curvature_1_m: 107.275, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -130.0, speed_m_s: 0.0224985, curvature_1_m: 109.174, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -120.0, speed_m_s: 0.020968, curvature_1_m: 110.915, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -110.0, speed_m_s: 0.0193282, curvature_1_m: 112.346, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0185561, curvature_1_m: 70.9472, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -90.0, speed_m_s: 0.0171772, curvature_1_m: 72.3414, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -80.0, speed_m_s: 0.0169674, curvature_1_m: 54.3016, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -70.0, speed_m_s: 0.0152518, curvature_1_m: 54.094, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -60.0, speed_m_s: 0.0140268, curvature_1_m: 51.3451, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.013248, curvature_1_m: 46.7886, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -40.0, speed_m_s: 0.012697, curvature_1_m: 41.8638, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -30.0, speed_m_s: 0.0122652, curvature_1_m: 36.2195, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -20.0, speed_m_s: 0.0119476, curvature_1_m: 27.9974, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -10.0, speed_m_s: 0.0109914, curvature_1_m: 12.2834, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0109143, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 10.0, speed_m_s: 0.0109914, curvature_1_m: -12.2834, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 20.0, speed_m_s: 0.0119476, curvature_1_m: -27.9974, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 30.0, speed_m_s: 0.0122652, curvature_1_m: -36.2195, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 40.0, speed_m_s: 0.012697, curvature_1_m: -41.8638, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.013248, curvature_1_m: -46.7886, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 60.0, speed_m_s: 0.0140268, curvature_1_m: -51.3451, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 70.0, speed_m_s: 0.0152518, curvature_1_m: -54.094, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 80.0, speed_m_s: 0.0169674, curvature_1_m: -54.3016, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 90.0, speed_m_s: 0.0171772, curvature_1_m: -72.3414, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0185561, curvature_1_m: -70.9472, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 110.0, speed_m_s: 0.0193282, curvature_1_m: -112.346, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 120.0, speed_m_s: 0.020968, curvature_1_m: -110.915, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 130.0, speed_m_s: 0.0224985, curvature_1_m: -109.174, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 140.0, speed_m_s: 0.0237898, curvature_1_m: -107.275, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0247185, curvature_1_m: -105.224, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 160.0, speed_m_s: 0.0251654, curvature_1_m: -102.967, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 170.0, speed_m_s: 0.0250167, curvature_1_m: -100.415, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 180.0, speed_m_s: 0.0242661, curvature_1_m: -97.2062, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 190.0, speed_m_s: 0.0228643, curvature_1_m: -93.4691, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0208078, curvature_1_m: -89.1817, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 210.0, speed_m_s: 0.0192897, curvature_1_m: -77.5972, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 220.0, speed_m_s: 0.0164511, curvature_1_m: -75.033, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 230.0, speed_m_s: 0.0125774, curvature_1_m: -75.4595, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 240.0, speed_m_s: 0.00864023, curvature_1_m: -75.7122, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00670369, curvature_1_m: -69.0354, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.012654, curvature_1_m: 83.5903, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -240.0, speed_m_s: 0.0169335, curvature_1_m: 81.3445, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -230.0, speed_m_s: 0.0202129, curvature_1_m: 81.2461, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -220.0, speed_m_s: 0.022275, curvature_1_m: 88.3426, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -210.0, speed_m_s: 0.0244103, curvature_1_m: 95.5355, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0266434, curvature_1_m: 99.7774, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -190.0, speed_m_s: 0.0284869, curvature_1_m: 102.542, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -180.0, speed_m_s: 0.0296807, curvature_1_m: 104.602, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -170.0, speed_m_s: 0.0301044, curvature_1_m: 106.421, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -160.0, speed_m_s: 0.0298409, curvature_1_m: 108.067, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0289913, curvature_1_m: 109.588, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -140.0, speed_m_s: 0.0276747, curvature_1_m: 111.02, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -130.0, speed_m_s: 0.0260231, curvature_1_m: 112.362, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -120.0, speed_m_s: 0.0241734, curvature_1_m: 113.548, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -110.0, speed_m_s: 0.0214021, curvature_1_m: 80.5455, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0204488, curvature_1_m: 70.6292, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -90.0, speed_m_s: 0.0192081, curvature_1_m: 71.4537, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -80.0, speed_m_s: 0.0188308, curvature_1_m: 52.8203, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -70.0, speed_m_s: 0.0173498, curvature_1_m: 52.632, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -60.0, speed_m_s: 0.015691, curvature_1_m: 51.3573, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0144317, curvature_1_m: 48.4159, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -40.0, speed_m_s: 0.0138322, curvature_1_m: 42.513, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -30.0, speed_m_s: 0.0135329, curvature_1_m: 35.2245, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -20.0, speed_m_s: 0.0133752, curvature_1_m: 25.4883, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -10.0, speed_m_s: 0.0132674, curvature_1_m: 12.6866, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0132534, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 10.0, speed_m_s: 0.0132674, curvature_1_m: -12.6866, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 20.0, speed_m_s: 0.0133752, curvature_1_m: -25.4883, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 30.0, speed_m_s: 0.0135329, curvature_1_m: -35.2245, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 40.0, speed_m_s: 0.0138322, curvature_1_m: -42.513, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0144317, curvature_1_m: -48.4159, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 60.0, speed_m_s: 0.015691, curvature_1_m: -51.3573, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 70.0, speed_m_s: 0.0173498, curvature_1_m: -52.632, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 80.0, speed_m_s: 0.0188308, curvature_1_m: -52.8203, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 90.0, speed_m_s: 0.0192081, curvature_1_m: -71.4537, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0204488, curvature_1_m: -70.6292, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 110.0, speed_m_s: 0.0214021, curvature_1_m: -80.5455, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 120.0, speed_m_s: 0.0241734, curvature_1_m: -113.548, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 130.0, speed_m_s: 0.0260231, curvature_1_m: -112.362, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 140.0, speed_m_s: 0.0276747, curvature_1_m: -111.02, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0289913, curvature_1_m: -109.588, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 160.0, speed_m_s: 0.0298409, curvature_1_m: -108.067, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 170.0, speed_m_s: 0.0301044, curvature_1_m: -106.421, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 180.0, speed_m_s: 0.0296807, curvature_1_m: -104.602, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 190.0, speed_m_s: 0.0284869, curvature_1_m: -102.542, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0266434, curvature_1_m: -99.7774, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 210.0, speed_m_s: 0.0244103, curvature_1_m: -95.5355, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 220.0, speed_m_s: 0.022275, curvature_1_m: -88.3426, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 230.0, speed_m_s: 0.0202129, curvature_1_m: -81.2461, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 240.0, speed_m_s: 0.0169335, curvature_1_m: -81.3445, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.012654, curvature_1_m: -83.5903, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.0202918, curvature_1_m: 87.2972, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -240.0, speed_m_s: 0.0234065, curvature_1_m: 86.8823, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -230.0, speed_m_s: 0.0254008, curvature_1_m: 94.2696, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -220.0, speed_m_s: 0.0276395, curvature_1_m: 100.797, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -210.0, speed_m_s: 0.0303264, curvature_1_m: 103.988, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0327914, curvature_1_m: 105.738, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -190.0, speed_m_s: 0.0344701, curvature_1_m: 107.168, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -180.0, speed_m_s: 0.0352972, curvature_1_m: 108.486, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -170.0, speed_m_s: 0.0353391, curvature_1_m: 109.71, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -160.0, speed_m_s: 0.0346819, curvature_1_m: 110.863, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0334378, curvature_1_m: 111.96, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -140.0, speed_m_s: 0.031742, curvature_1_m: 112.997, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -130.0, speed_m_s: 0.0297414, curvature_1_m: 113.939, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -120.0, speed_m_s: 0.0275886, curvature_1_m: 114.666, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -110.0, speed_m_s: 0.0234093, curvature_1_m: 79.8875, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0223554, curvature_1_m: 68.9606, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -90.0, speed_m_s: 0.0212927, curvature_1_m: 68.964, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -80.0, speed_m_s: 0.0206853, curvature_1_m: 49.6954, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -70.0, speed_m_s: 0.0196233, curvature_1_m: 49.6451, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -60.0, speed_m_s: 0.0181465, curvature_1_m: 48.1145, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0166555, curvature_1_m: 45.1509, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -40.0, speed_m_s: 0.0155694, curvature_1_m: 40.5451, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -30.0, speed_m_s: 0.0149092, curvature_1_m: 33.6852, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -20.0, speed_m_s: 0.0146196, curvature_1_m: 23.4646, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -10.0, speed_m_s: 0.0145516, curvature_1_m: 11.8215, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0145626, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 10.0, speed_m_s: 0.0145516, curvature_1_m: -11.8215, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 20.0, speed_m_s: 0.0146196, curvature_1_m: -23.4646, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 30.0, speed_m_s: 0.0149092, curvature_1_m: -33.6852, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 40.0, speed_m_s: 0.0155694, curvature_1_m: -40.5451, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0166555, curvature_1_m: -45.1509, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 60.0, speed_m_s: 0.0181465, curvature_1_m: -48.1145, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 70.0, speed_m_s: 0.0196233, curvature_1_m: -49.6451, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 80.0, speed_m_s: 0.0206853, curvature_1_m: -49.6954, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 90.0, speed_m_s: 0.0212927, curvature_1_m: -68.964, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0223554, curvature_1_m: -68.9606, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 110.0, speed_m_s: 0.0234093, curvature_1_m: -79.8875, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 120.0, speed_m_s: 0.0275886, curvature_1_m: -114.666, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 130.0, speed_m_s: 0.0297414, curvature_1_m: -113.939, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 140.0, speed_m_s: 0.031742, curvature_1_m: -112.997, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0334378, curvature_1_m: -111.96, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 160.0, speed_m_s: 0.0346819, curvature_1_m: -110.863, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 170.0, speed_m_s: 0.0353391, curvature_1_m: -109.71, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 180.0, speed_m_s: 0.0352972, curvature_1_m: -108.486, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 190.0, speed_m_s: 0.0344701, curvature_1_m: -107.168, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0327914, curvature_1_m: -105.738, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 210.0, speed_m_s: 0.0303264, curvature_1_m: -103.988, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 220.0, speed_m_s: 0.0276395, curvature_1_m: -100.797, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 230.0, speed_m_s: 0.0254008, curvature_1_m: -94.2696, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 240.0, speed_m_s: 0.0234065, curvature_1_m: -86.8823, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.0202918, curvature_1_m: -87.2972, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0261956, curvature_1_m: 92.1113, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -240.0, speed_m_s: 0.0282656, curvature_1_m: 98.4627, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -230.0, speed_m_s: 0.0307981, curvature_1_m: 103.762, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -220.0, speed_m_s: 0.0338519, curvature_1_m: 106.454, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -210.0, speed_m_s: 0.0368689, curvature_1_m: 107.781, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0391514, curvature_1_m: 108.779, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -190.0, speed_m_s: 0.0405203, curvature_1_m: 109.731, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -180.0, speed_m_s: 0.0410091, curvature_1_m: 110.65, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -170.0, speed_m_s: 0.040686, curvature_1_m: 111.536, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -160.0, speed_m_s: 0.0396483, curvature_1_m: 112.389, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0380251, curvature_1_m: 113.198, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -140.0, speed_m_s: 0.0359683, curvature_1_m: 113.936, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -130.0, speed_m_s: 0.0336382, curvature_1_m: 114.536, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -120.0, speed_m_s: 0.031204, curvature_1_m: 114.839, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -110.0, speed_m_s: 0.0255728, curvature_1_m: 77.9389, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0243424, curvature_1_m: 66.3299, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -90.0, speed_m_s: 0.023375, curvature_1_m: 65.539, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -80.0, speed_m_s: 0.022614, curvature_1_m: 45.7242, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -70.0, speed_m_s: 0.0215965, curvature_1_m: 45.3892, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -60.0, speed_m_s: 0.0205722, curvature_1_m: 43.9866, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0194465, curvature_1_m: 40.9548, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -40.0, speed_m_s: 0.0182177, curvature_1_m: 35.9268, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -30.0, speed_m_s: 0.0174124, curvature_1_m: 28.8379, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -20.0, speed_m_s: 0.016942, curvature_1_m: 20.1725, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -10.0, speed_m_s: 0.0167601, curvature_1_m: 10.345, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.016734, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 10.0, speed_m_s: 0.0167601, curvature_1_m: -10.345, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 20.0, speed_m_s: 0.016942, curvature_1_m: -20.1725, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 30.0, speed_m_s: 0.0174124, curvature_1_m: -28.8379, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 40.0, speed_m_s: 0.0182177, curvature_1_m: -35.9268, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0194465, curvature_1_m: -40.9548, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 60.0, speed_m_s: 0.0205722, curvature_1_m: -43.9866, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 70.0, speed_m_s: 0.0215965, curvature_1_m: -45.3892, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 80.0, speed_m_s: 0.022614, curvature_1_m: -45.7242, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 90.0, speed_m_s: 0.023375, curvature_1_m: -65.539, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0243424, curvature_1_m: -66.3299, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 110.0, speed_m_s: 0.0255728, curvature_1_m: -77.9389, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 120.0, speed_m_s: 0.031204, curvature_1_m: -114.839, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 130.0, speed_m_s: 0.0336382, curvature_1_m: -114.536, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 140.0, speed_m_s: 0.0359683, curvature_1_m: -113.936, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0380251, curvature_1_m: -113.198, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 160.0, speed_m_s: 0.0396483, curvature_1_m: -112.389, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 170.0, speed_m_s: 0.040686, curvature_1_m: -111.536, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 180.0, speed_m_s: 0.0410091, curvature_1_m: -110.65, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 190.0, speed_m_s: 0.0405203, curvature_1_m: -109.731, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0391514, curvature_1_m: -108.779, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 210.0, speed_m_s: 0.0368689, curvature_1_m: -107.781, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 220.0, speed_m_s: 0.0338519, curvature_1_m: -106.454, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 230.0, speed_m_s: 0.0307981, curvature_1_m: -103.762, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 240.0, speed_m_s: 0.0282656, curvature_1_m: -98.4627, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0261956, curvature_1_m: -92.1113, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0311978, curvature_1_m: 100.179, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -240.0, speed_m_s: 0.0338437, curvature_1_m: 105.129, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -230.0, speed_m_s: 0.0370548, curvature_1_m: 107.769, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -220.0, speed_m_s: 0.0404927, curvature_1_m: 109.1, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -210.0, speed_m_s: 0.043468, curvature_1_m: 109.826, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0455195, curvature_1_m: 110.495, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -190.0, speed_m_s: 0.046606, curvature_1_m: 111.176, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -180.0, speed_m_s: 0.0467754, curvature_1_m: 111.858, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -170.0, speed_m_s: 0.0461053, curvature_1_m: 112.529, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -160.0, speed_m_s: 0.0447084, curvature_1_m: 113.169, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0427304, curvature_1_m: 113.752, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -140.0, speed_m_s: 0.0403376, curvature_1_m: 114.226, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -130.0, speed_m_s: 0.0377028, curvature_1_m: 114.505, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -120.0, speed_m_s: 0.0308391, curvature_1_m: 90.0515, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -110.0, speed_m_s: 0.0279948, curvature_1_m: 75.0062, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0265088, curvature_1_m: 62.9176, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -90.0, speed_m_s: 0.0256281, curvature_1_m: 61.5255, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -80.0, speed_m_s: 0.0247081, curvature_1_m: 59.3838, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -70.0, speed_m_s: 0.0236966, curvature_1_m: 40.5827, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -60.0, speed_m_s: 0.0226925, curvature_1_m: 38.9225, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.02182, curvature_1_m: 35.7412, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -40.0, speed_m_s: 0.0211783, curvature_1_m: 30.6476, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -30.0, speed_m_s: 0.0206272, curvature_1_m: 24.5332, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -20.0, speed_m_s: 0.0202661, curvature_1_m: 16.9212, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -10.0, speed_m_s: 0.020176, curvature_1_m: 8.56683, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0201958, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 10.0, speed_m_s: 0.020176, curvature_1_m: -8.56683, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 20.0, speed_m_s: 0.0202661, curvature_1_m: -16.9212, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 30.0, speed_m_s: 0.0206272, curvature_1_m: -24.5332, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 40.0, speed_m_s: 0.0211783, curvature_1_m: -30.6476, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.02182, curvature_1_m: -35.7412, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 60.0, speed_m_s: 0.0226925, curvature_1_m: -38.9225, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 70.0, speed_m_s: 0.0236966, curvature_1_m: -40.5827, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 80.0, speed_m_s: 0.0247081, curvature_1_m: -59.3838, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 90.0, speed_m_s: 0.0256281, curvature_1_m: -61.5255, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0265088, curvature_1_m: -62.9176, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 110.0, speed_m_s: 0.0279948, curvature_1_m: -75.0062, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 120.0, speed_m_s: 0.0308391, curvature_1_m: -90.0515, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 130.0, speed_m_s: 0.0377028, curvature_1_m: -114.505, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 140.0, speed_m_s: 0.0403376, curvature_1_m: -114.226, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0427304, curvature_1_m: -113.752, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 160.0, speed_m_s: 0.0447084, curvature_1_m: -113.169, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 170.0, speed_m_s: 0.0461053, curvature_1_m: -112.529, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 180.0, speed_m_s: 0.0467754, curvature_1_m: -111.858, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 190.0, speed_m_s: 0.046606, curvature_1_m: -111.176, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0455195, curvature_1_m: -110.495, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 210.0, speed_m_s: 0.043468, curvature_1_m: -109.826, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 220.0, speed_m_s: 0.0404927, curvature_1_m: -109.1, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 230.0, speed_m_s: 0.0370548, curvature_1_m: -107.769, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 240.0, speed_m_s: 0.0338437, curvature_1_m: -105.129, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0311978, curvature_1_m: -100.179, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0366647, curvature_1_m: 105.464, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -240.0, speed_m_s: 0.039905, curvature_1_m: 108.208, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -230.0, speed_m_s: 0.0435472, curvature_1_m: 109.822, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -220.0, speed_m_s: 0.0471668, curvature_1_m: 110.526, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -210.0, speed_m_s: 0.0500245, curvature_1_m: 110.986, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0518603, curvature_1_m: 111.469, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -190.0, speed_m_s: 0.0526848, curvature_1_m: 111.983, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -180.0, speed_m_s: 0.0525563, curvature_1_m: 112.508, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -170.0, speed_m_s: 0.0515649, curvature_1_m: 113.019, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -160.0, speed_m_s: 0.0498379, curvature_1_m: 113.486, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0475355, curvature_1_m: 113.864, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -140.0, speed_m_s: 0.0448366, curvature_1_m: 114.088, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -130.0, speed_m_s: 0.0419247, curvature_1_m: 114.053, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -120.0, speed_m_s: 0.0389978, curvature_1_m: 113.549, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -110.0, speed_m_s: 0.0308159, curvature_1_m: 71.6408, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0289518, curvature_1_m: 58.9189, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -90.0, speed_m_s: 0.0281758, curvature_1_m: 57.0664, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -80.0, speed_m_s: 0.0274136, curvature_1_m: 54.3584, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -70.0, speed_m_s: 0.0260957, curvature_1_m: 35.2501, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -60.0, speed_m_s: 0.0251531, curvature_1_m: 33.3286, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0243947, curvature_1_m: 29.8142, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -40.0, speed_m_s: 0.0238384, curvature_1_m: 25.3147, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -30.0, speed_m_s: 0.0235723, curvature_1_m: 19.9429, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -20.0, speed_m_s: 0.02359, curvature_1_m: 13.6658, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -10.0, speed_m_s: 0.023751, curvature_1_m: 6.89697, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0238342, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 10.0, speed_m_s: 0.023751, curvature_1_m: -6.89697, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 20.0, speed_m_s: 0.02359, curvature_1_m: -13.6658, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 30.0, speed_m_s: 0.0235723, curvature_1_m: -19.9429, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 40.0, speed_m_s: 0.0238384, curvature_1_m: -25.3147, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0243947, curvature_1_m: -29.8142, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 60.0, speed_m_s: 0.0251531, curvature_1_m: -33.3286, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 70.0, speed_m_s: 0.0260957, curvature_1_m: -35.2501, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 80.0, speed_m_s: 0.0274136, curvature_1_m: -54.3584, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 90.0, speed_m_s: 0.0281758, curvature_1_m: -57.0664, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0289518, curvature_1_m: -58.9189, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 110.0, speed_m_s: 0.0308159, curvature_1_m: -71.6408, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 120.0, speed_m_s: 0.0389978, curvature_1_m: -113.549, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 130.0, speed_m_s: 0.0419247, curvature_1_m: -114.053, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 140.0, speed_m_s: 0.0448366, curvature_1_m: -114.088, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0475355, curvature_1_m: -113.864, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 160.0, speed_m_s: 0.0498379, curvature_1_m: -113.486, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 170.0, speed_m_s: 0.0515649, curvature_1_m: -113.019, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 180.0, speed_m_s: 0.0525563, curvature_1_m: -112.508, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 190.0, speed_m_s: 0.0526848, curvature_1_m: -111.983, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0518603, curvature_1_m: -111.469, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 210.0, speed_m_s: 0.0500245, curvature_1_m: -110.986, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 220.0, speed_m_s: 0.0471668, curvature_1_m: -110.526, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 230.0, speed_m_s: 0.0435472, curvature_1_m: -109.822, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 240.0, speed_m_s: 0.039905, curvature_1_m: -108.208, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0366647, curvature_1_m: -105.464, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0424609, curvature_1_m: 107.945, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -240.0, speed_m_s: 0.0461103, curvature_1_m: 109.885, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -230.0, speed_m_s: 0.0500837, curvature_1_m: 110.916, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -220.0, speed_m_s: 0.0537658, curvature_1_m: 111.321, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -210.0, speed_m_s: 0.0564933, curvature_1_m: 111.641, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0581322, curvature_1_m: 112.007, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -190.0, speed_m_s: 0.0587179, curvature_1_m: 112.406, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -180.0, speed_m_s: 0.0583194, curvature_1_m: 112.81, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -170.0, speed_m_s: 0.0570389, curvature_1_m: 113.187, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -160.0, speed_m_s: 0.0550163, curvature_1_m: 113.495, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0524234, curvature_1_m: 113.677, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -140.0, speed_m_s: 0.0494507, curvature_1_m: 113.654, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -130.0, speed_m_s: 0.0462913, curvature_1_m: 113.307, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -120.0, speed_m_s: 0.0431538, curvature_1_m: 112.416, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -110.0, speed_m_s: 0.034176, curvature_1_m: 68.3547, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0317547, curvature_1_m: 54.7358, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -90.0, speed_m_s: 0.0311217, curvature_1_m: 52.5192, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -80.0, speed_m_s: 0.0305042, curvature_1_m: 49.4445, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -70.0, speed_m_s: 0.0299444, curvature_1_m: 45.4835, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -60.0, speed_m_s: 0.0282471, curvature_1_m: 27.0053, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0276355, curvature_1_m: 23.7525, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -40.0, speed_m_s: 0.0271795, curvature_1_m: 20.1771, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -30.0, speed_m_s: 0.0270263, curvature_1_m: 15.681, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -20.0, speed_m_s: 0.0270792, curvature_1_m: 10.6005, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -10.0, speed_m_s: 0.0271381, curvature_1_m: 5.30941, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0271286, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 10.0, speed_m_s: 0.0271381, curvature_1_m: -5.30941, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 20.0, speed_m_s: 0.0270792, curvature_1_m: -10.6005, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 30.0, speed_m_s: 0.0270263, curvature_1_m: -15.681, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 40.0, speed_m_s: 0.0271795, curvature_1_m: -20.1771, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0276355, curvature_1_m: -23.7525, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 60.0, speed_m_s: 0.0282471, curvature_1_m: -27.0053, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 70.0, speed_m_s: 0.0299444, curvature_1_m: -45.4835, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 80.0, speed_m_s: 0.0305042, curvature_1_m: -49.4445, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 90.0, speed_m_s: 0.0311217, curvature_1_m: -52.5192, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0317547, curvature_1_m: -54.7358, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 110.0, speed_m_s: 0.034176, curvature_1_m: -68.3547, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 120.0, speed_m_s: 0.0431538, curvature_1_m: -112.416, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 130.0, speed_m_s: 0.0462913, curvature_1_m: -113.307, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 140.0, speed_m_s: 0.0494507, curvature_1_m: -113.654, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0524234, curvature_1_m: -113.677, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 160.0, speed_m_s: 0.0550163, curvature_1_m: -113.495, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 170.0, speed_m_s: 0.0570389, curvature_1_m: -113.187, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 180.0, speed_m_s: 0.0583194, curvature_1_m: -112.81, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 190.0, speed_m_s: 0.0587179, curvature_1_m: -112.406, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0581322, curvature_1_m: -112.007, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 210.0, speed_m_s: 0.0564933, curvature_1_m: -111.641, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 220.0, speed_m_s: 0.0537658, curvature_1_m: -111.321, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 230.0, speed_m_s: 0.0500837, curvature_1_m: -110.916, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 240.0, speed_m_s: 0.0461103, curvature_1_m: -109.885, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0424609, curvature_1_m: -107.945, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0483409, curvature_1_m: 109.328, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -240.0, speed_m_s: 0.0523284, curvature_1_m: 110.808, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -230.0, speed_m_s: 0.0565405, curvature_1_m: 111.504, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -220.0, speed_m_s: 0.0602277, curvature_1_m: 111.759, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -210.0, speed_m_s: 0.0628338, curvature_1_m: 111.993, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0642984, curvature_1_m: 112.275, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -190.0, speed_m_s: 0.0646736, curvature_1_m: 112.582, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -180.0, speed_m_s: 0.0640386, curvature_1_m: 112.882, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -170.0, speed_m_s: 0.0625052, curvature_1_m: 113.135, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -160.0, speed_m_s: 0.0602236, curvature_1_m: 113.289, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0573765, curvature_1_m: 113.277, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -140.0, speed_m_s: 0.0541637, curvature_1_m: 113.008, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -130.0, speed_m_s: 0.0507879, curvature_1_m: 112.35, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -120.0, speed_m_s: 0.0474655, curvature_1_m: 111.081, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -110.0, speed_m_s: 0.0410776, curvature_1_m: 72.1418, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0378466, curvature_1_m: 61.7175, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -90.0, speed_m_s: 0.0343566, curvature_1_m: 48.2304, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -80.0, speed_m_s: 0.0339004, curvature_1_m: 44.8121, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -70.0, speed_m_s: 0.0335983, curvature_1_m: 40.5063, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -60.0, speed_m_s: 0.0333425, curvature_1_m: 35.8529, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0331692, curvature_1_m: 30.8847, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -40.0, speed_m_s: 0.0310697, curvature_1_m: 15.4944, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -30.0, speed_m_s: 0.0308529, curvature_1_m: 12.0264, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -20.0, speed_m_s: 0.0306998, curvature_1_m: 8.179, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -10.0, speed_m_s: 0.0305844, curvature_1_m: 4.12391, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0305403, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 10.0, speed_m_s: 0.0305844, curvature_1_m: -4.12391, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 20.0, speed_m_s: 0.0306998, curvature_1_m: -8.179, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 30.0, speed_m_s: 0.0308529, curvature_1_m: -12.0264, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 40.0, speed_m_s: 0.0310697, curvature_1_m: -15.4944, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0331692, curvature_1_m: -30.8847, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 60.0, speed_m_s: 0.0333425, curvature_1_m: -35.8529, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 70.0, speed_m_s: 0.0335983, curvature_1_m: -40.5063, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 80.0, speed_m_s: 0.0339004, curvature_1_m: -44.8121, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 90.0, speed_m_s: 0.0343566, curvature_1_m: -48.2304, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0378466, curvature_1_m: -61.7175, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 110.0, speed_m_s: 0.0410776, curvature_1_m: -72.1418, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 120.0, speed_m_s: 0.0474655, curvature_1_m: -111.081, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 130.0, speed_m_s: 0.0507879, curvature_1_m: -112.35, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 140.0, speed_m_s: 0.0541637, curvature_1_m: -113.008, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0573765, curvature_1_m: -113.277, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 160.0, speed_m_s: 0.0602236, curvature_1_m: -113.289, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 170.0, speed_m_s: 0.0625052, curvature_1_m: -113.135, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 180.0, speed_m_s: 0.0640386, curvature_1_m: -112.882, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 190.0, speed_m_s: 0.0646736, curvature_1_m: -112.582, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0642984, curvature_1_m: -112.275, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 210.0, speed_m_s: 0.0628338, curvature_1_m: -111.993, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 220.0, speed_m_s: 0.0602277, curvature_1_m: -111.759, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 230.0, speed_m_s: 0.0565405, curvature_1_m: -111.504, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 240.0, speed_m_s: 0.0523284, curvature_1_m: -110.808, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0483409, curvature_1_m: -109.328, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0541747, curvature_1_m: 110.142, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -240.0, speed_m_s: 0.0584519, curvature_1_m: 111.31, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -230.0, speed_m_s: 0.0628354, curvature_1_m: 111.809, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -220.0, speed_m_s: 0.0665094, curvature_1_m: 111.98, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -210.0, speed_m_s: 0.0690122, curvature_1_m: 112.152, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0703294, curvature_1_m: 112.365, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -190.0, speed_m_s: 0.0705264, curvature_1_m: 112.591, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -180.0, speed_m_s: 0.0696906, curvature_1_m: 112.792, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -170.0, speed_m_s: 0.0679421, curvature_1_m: 112.922, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -160.0, speed_m_s: 0.0654398, curvature_1_m: 112.923, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0623749, curvature_1_m: 112.717, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -140.0, speed_m_s: 0.0589569, curvature_1_m: 112.201, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -130.0, speed_m_s: 0.0553978, curvature_1_m: 111.234, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -120.0, speed_m_s: 0.0519191, curvature_1_m: 109.595, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -110.0, speed_m_s: 0.0487881, curvature_1_m: 106.893, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0434217, curvature_1_m: 57.4848, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -90.0, speed_m_s: 0.0429555, curvature_1_m: 53.6069, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -80.0, speed_m_s: 0.0378124, curvature_1_m: 40.3682, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -70.0, speed_m_s: 0.0377103, curvature_1_m: 36.1093, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -60.0, speed_m_s: 0.037584, curvature_1_m: 31.7218, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.03761, curvature_1_m: 26.8813, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -40.0, speed_m_s: 0.0378542, curvature_1_m: 21.5166, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -30.0, speed_m_s: 0.0381502, curvature_1_m: 16.1813, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -20.0, speed_m_s: 0.0384711, curvature_1_m: 10.7856, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -10.0, speed_m_s: 0.0387501, curvature_1_m: 5.41643, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.038864, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 10.0, speed_m_s: 0.0387501, curvature_1_m: -5.41643, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 20.0, speed_m_s: 0.0384711, curvature_1_m: -10.7856, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 30.0, speed_m_s: 0.0381502, curvature_1_m: -16.1813, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 40.0, speed_m_s: 0.0378542, curvature_1_m: -21.5166, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.03761, curvature_1_m: -26.8813, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 60.0, speed_m_s: 0.037584, curvature_1_m: -31.7218, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 70.0, speed_m_s: 0.0377103, curvature_1_m: -36.1093, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 80.0, speed_m_s: 0.0378124, curvature_1_m: -40.3682, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 90.0, speed_m_s: 0.0429555, curvature_1_m: -53.6069, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0434217, curvature_1_m: -57.4848, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 110.0, speed_m_s: 0.0487881, curvature_1_m: -106.893, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 120.0, speed_m_s: 0.0519191, curvature_1_m: -109.595, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 130.0, speed_m_s: 0.0553978, curvature_1_m: -111.234, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 140.0, speed_m_s: 0.0589569, curvature_1_m: -112.201, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0623749, curvature_1_m: -112.717, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 160.0, speed_m_s: 0.0654398, curvature_1_m: -112.923, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 170.0, speed_m_s: 0.0679421, curvature_1_m: -112.922, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 180.0, speed_m_s: 0.0696906, curvature_1_m: -112.792, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 190.0, speed_m_s: 0.0705264, curvature_1_m: -112.591, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0703294, curvature_1_m: -112.365, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 210.0, speed_m_s: 0.0690122, curvature_1_m: -112.152, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 220.0, speed_m_s: 0.0665094, curvature_1_m: -111.98, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 230.0, speed_m_s: 0.0628354, curvature_1_m: -111.809, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 240.0, speed_m_s: 0.0584519, curvature_1_m: -111.31, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0541747, curvature_1_m: -110.142, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0598586, curvature_1_m: 110.648, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -240.0, speed_m_s: 0.0643987, curvature_1_m: 111.57, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -230.0, speed_m_s: 0.0689137, curvature_1_m: 111.948, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -220.0, speed_m_s: 0.0725774, curvature_1_m: 112.06, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -210.0, speed_m_s: 0.0750009, curvature_1_m: 112.18, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0762009, curvature_1_m: 112.329, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -190.0, speed_m_s: 0.0762535, curvature_1_m: 112.475, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -180.0, speed_m_s: 0.0752534, curvature_1_m: 112.578, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -170.0, speed_m_s: 0.0733279, curvature_1_m: 112.586, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -160.0, speed_m_s: 0.0706429, curvature_1_m: 112.433, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0673974, curvature_1_m: 112.031, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -140.0, speed_m_s: 0.0638111, curvature_1_m: 111.267, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -130.0, speed_m_s: 0.0601031, curvature_1_m: 109.992, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -120.0, speed_m_s: 0.0565003, curvature_1_m: 107.991, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -110.0, speed_m_s: 0.0532677, curvature_1_m: 104.91, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0520092, curvature_1_m: 60.9036, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -90.0, speed_m_s: 0.0492481, curvature_1_m: 49.4073, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -80.0, speed_m_s: 0.0491986, curvature_1_m: 44.6526, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -70.0, speed_m_s: 0.0423301, curvature_1_m: 32.1025, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -60.0, speed_m_s: 0.0425534, curvature_1_m: 27.9579, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.0429227, curvature_1_m: 23.371, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -40.0, speed_m_s: 0.0433313, curvature_1_m: 18.7567, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -30.0, speed_m_s: 0.0437154, curvature_1_m: 14.2187, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -20.0, speed_m_s: 0.0441117, curvature_1_m: 9.55762, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -10.0, speed_m_s: 0.0444202, curvature_1_m: 4.82834, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.0445269, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 10.0, speed_m_s: 0.0444202, curvature_1_m: -4.82834, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 20.0, speed_m_s: 0.0441117, curvature_1_m: -9.55762, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 30.0, speed_m_s: 0.0437154, curvature_1_m: -14.2187, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 40.0, speed_m_s: 0.0433313, curvature_1_m: -18.7567, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.0429227, curvature_1_m: -23.371, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 60.0, speed_m_s: 0.0425534, curvature_1_m: -27.9579, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 70.0, speed_m_s: 0.0423301, curvature_1_m: -32.1025, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 80.0, speed_m_s: 0.0491986, curvature_1_m: -44.6526, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 90.0, speed_m_s: 0.0492481, curvature_1_m: -49.4073, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0520092, curvature_1_m: -60.9036, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 110.0, speed_m_s: 0.0532677, curvature_1_m: -104.91, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 120.0, speed_m_s: 0.0565003, curvature_1_m: -107.991, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 130.0, speed_m_s: 0.0601031, curvature_1_m: -109.992, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 140.0, speed_m_s: 0.0638111, curvature_1_m: -111.267, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0673974, curvature_1_m: -112.031, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 160.0, speed_m_s: 0.0706429, curvature_1_m: -112.433, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 170.0, speed_m_s: 0.0733279, curvature_1_m: -112.586, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 180.0, speed_m_s: 0.0752534, curvature_1_m: -112.578, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 190.0, speed_m_s: 0.0762535, curvature_1_m: -112.475, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0762009, curvature_1_m: -112.329, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 210.0, speed_m_s: 0.0750009, curvature_1_m: -112.18, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 220.0, speed_m_s: 0.0725774, curvature_1_m: -112.06, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 230.0, speed_m_s: 0.0689137, curvature_1_m: -111.948, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 240.0, speed_m_s: 0.0643987, curvature_1_m: -111.57, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0598586, curvature_1_m: -110.648, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0653203, curvature_1_m: 110.977, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -240.0, speed_m_s: 0.0701108, curvature_1_m: 111.684, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -230.0, speed_m_s: 0.0747379, curvature_1_m: 111.978, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -220.0, speed_m_s: 0.0784061, curvature_1_m: 112.044, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -210.0, speed_m_s: 0.0807774, curvature_1_m: 112.112, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0818915, curvature_1_m: 112.197, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -190.0, speed_m_s: 0.0818341, curvature_1_m: 112.263, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -180.0, speed_m_s: 0.080706, curvature_1_m: 112.267, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -170.0, speed_m_s: 0.0786404, curvature_1_m: 112.15, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -160.0, speed_m_s: 0.0758102, curvature_1_m: 111.84, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0724224, curvature_1_m: 111.24, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -140.0, speed_m_s: 0.0687044, curvature_1_m: 110.227, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -130.0, speed_m_s: 0.0648856, curvature_1_m: 108.646, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -120.0, speed_m_s: 0.0611945, curvature_1_m: 106.287, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -110.0, speed_m_s: 0.0578917, curvature_1_m: 102.836, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0552036, curvature_1_m: 97.949, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -90.0, speed_m_s: 0.0583529, curvature_1_m: 52.9692, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -80.0, speed_m_s: 0.056179, curvature_1_m: 41.1139, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -70.0, speed_m_s: 0.0563266, curvature_1_m: 36.3657, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -60.0, speed_m_s: 0.0488799, curvature_1_m: 24.6638, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.0493663, curvature_1_m: 20.4483, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -40.0, speed_m_s: 0.0497217, curvature_1_m: 16.6185, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -30.0, speed_m_s: 0.0501142, curvature_1_m: 12.6134, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -20.0, speed_m_s: 0.0504877, curvature_1_m: 8.49431, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -10.0, speed_m_s: 0.0507404, curvature_1_m: 4.27553, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.0508383, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 10.0, speed_m_s: 0.0507404, curvature_1_m: -4.27553, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 20.0, speed_m_s: 0.0504877, curvature_1_m: -8.49431, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 30.0, speed_m_s: 0.0501142, curvature_1_m: -12.6134, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 40.0, speed_m_s: 0.0497217, curvature_1_m: -16.6185, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.0493663, curvature_1_m: -20.4483, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 60.0, speed_m_s: 0.0488799, curvature_1_m: -24.6638, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 70.0, speed_m_s: 0.0563266, curvature_1_m: -36.3657, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 80.0, speed_m_s: 0.056179, curvature_1_m: -41.1139, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 90.0, speed_m_s: 0.0583529, curvature_1_m: -52.9692, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0552036, curvature_1_m: -97.949, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 110.0, speed_m_s: 0.0578917, curvature_1_m: -102.836, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 120.0, speed_m_s: 0.0611945, curvature_1_m: -106.287, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 130.0, speed_m_s: 0.0648856, curvature_1_m: -108.646, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 140.0, speed_m_s: 0.0687044, curvature_1_m: -110.227, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0724224, curvature_1_m: -111.24, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 160.0, speed_m_s: 0.0758102, curvature_1_m: -111.84, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 170.0, speed_m_s: 0.0786404, curvature_1_m: -112.15, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 180.0, speed_m_s: 0.080706, curvature_1_m: -112.267, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 190.0, speed_m_s: 0.0818341, curvature_1_m: -112.263, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0818915, curvature_1_m: -112.197, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 210.0, speed_m_s: 0.0807774, curvature_1_m: -112.112, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 220.0, speed_m_s: 0.0784061, curvature_1_m: -112.044, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 230.0, speed_m_s: 0.0747379, curvature_1_m: -111.978, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 240.0, speed_m_s: 0.0701108, curvature_1_m: -111.684, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0653203, curvature_1_m: -110.977, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0705274, curvature_1_m: 111.176, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -240.0, speed_m_s: 0.0755513, curvature_1_m: 111.699, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -230.0, speed_m_s: 0.0802809, curvature_1_m: 111.932, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -220.0, speed_m_s: 0.0839743, curvature_1_m: 111.954, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -210.0, speed_m_s: 0.086322, curvature_1_m: 111.969, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0873817, curvature_1_m: 111.987, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -190.0, speed_m_s: 0.087247, curvature_1_m: 111.971, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -180.0, speed_m_s: 0.0860262, curvature_1_m: 111.872, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -170.0, speed_m_s: 0.083857, curvature_1_m: 111.628, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -160.0, speed_m_s: 0.0809187, curvature_1_m: 111.158, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0774272, curvature_1_m: 110.356, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -140.0, speed_m_s: 0.0736176, curvature_1_m: 109.093, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -130.0, speed_m_s: 0.0697268, curvature_1_m: 107.205, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -120.0, speed_m_s: 0.0659879, curvature_1_m: 104.493, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -110.0, speed_m_s: 0.0626527, curvature_1_m: 100.678, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.059965, curvature_1_m: 95.4483, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -90.0, speed_m_s: 0.058024, curvature_1_m: 88.6677, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -80.0, speed_m_s: 0.0638897, curvature_1_m: 52.0452, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -70.0, speed_m_s: 0.0640826, curvature_1_m: 33.4439, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -60.0, speed_m_s: 0.0647391, curvature_1_m: 28.3892, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.0656074, curvature_1_m: 23.2833, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -40.0, speed_m_s: 0.0563283, curvature_1_m: 14.9135, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -30.0, speed_m_s: 0.0567295, curvature_1_m: 11.3212, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -20.0, speed_m_s: 0.0570693, curvature_1_m: 7.61264, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -10.0, speed_m_s: 0.0573019, curvature_1_m: 3.82289, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.0573948, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 10.0, speed_m_s: 0.0573019, curvature_1_m: -3.82289, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 20.0, speed_m_s: 0.0570693, curvature_1_m: -7.61264, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 30.0, speed_m_s: 0.0567295, curvature_1_m: -11.3212, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 40.0, speed_m_s: 0.0563283, curvature_1_m: -14.9135, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.0656074, curvature_1_m: -23.2833, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 60.0, speed_m_s: 0.0647391, curvature_1_m: -28.3892, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 70.0, speed_m_s: 0.0640826, curvature_1_m: -33.4439, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 80.0, speed_m_s: 0.0638897, curvature_1_m: -52.0452, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 90.0, speed_m_s: 0.058024, curvature_1_m: -88.6677, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.059965, curvature_1_m: -95.4483, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 110.0, speed_m_s: 0.0626527, curvature_1_m: -100.678, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 120.0, speed_m_s: 0.0659879, curvature_1_m: -104.493, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 130.0, speed_m_s: 0.0697268, curvature_1_m: -107.205, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 140.0, speed_m_s: 0.0736176, curvature_1_m: -109.093, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0774272, curvature_1_m: -110.356, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 160.0, speed_m_s: 0.0809187, curvature_1_m: -111.158, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 170.0, speed_m_s: 0.083857, curvature_1_m: -111.628, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 180.0, speed_m_s: 0.0860262, curvature_1_m: -111.872, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 190.0, speed_m_s: 0.087247, curvature_1_m: -111.971, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0873817, curvature_1_m: -111.987, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 210.0, speed_m_s: 0.086322, curvature_1_m: -111.969, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 220.0, speed_m_s: 0.0839743, curvature_1_m: -111.954, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 230.0, speed_m_s: 0.0802809, curvature_1_m: -111.932, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 240.0, speed_m_s: 0.0755513, curvature_1_m: -111.699, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0705274, curvature_1_m: -111.176, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0754817, curvature_1_m: 111.243, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -240.0, speed_m_s: 0.0806976, curvature_1_m: 111.635, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -230.0, speed_m_s: 0.0855223, curvature_1_m: 111.826, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -220.0, speed_m_s: 0.0892634, curvature_1_m: 111.804, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -210.0, speed_m_s: 0.0916171, curvature_1_m: 111.763, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0926522, curvature_1_m: 111.711, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -190.0, speed_m_s: 0.0924728, curvature_1_m: 111.609, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -180.0, speed_m_s: 0.0911923, curvature_1_m: 111.404, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -170.0, speed_m_s: 0.0889551, curvature_1_m: 111.027, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -160.0, speed_m_s: 0.0859472, curvature_1_m: 110.392, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0823911, curvature_1_m: 109.385, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -140.0, speed_m_s: 0.0785299, curvature_1_m: 107.868, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -130.0, speed_m_s: 0.074609, curvature_1_m: 105.677, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -120.0, speed_m_s: 0.0708661, curvature_1_m: 102.611, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -110.0, speed_m_s: 0.0675431, curvature_1_m: 98.436, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.0648911, curvature_1_m: 92.8779, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -90.0, speed_m_s: 0.0630488, curvature_1_m: 85.8035, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -80.0, speed_m_s: 0.0620564, curvature_1_m: 77.2818, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -70.0, speed_m_s: 0.0619439, curvature_1_m: 67.519, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -60.0, speed_m_s: 0.0726523, curvature_1_m: 33.5828, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.0726689, curvature_1_m: 22.5476, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -40.0, speed_m_s: 0.0737322, curvature_1_m: 17.843, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -30.0, speed_m_s: 0.0753679, curvature_1_m: 12.9763, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -20.0, speed_m_s: 0.076594, curvature_1_m: 8.49089, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -10.0, speed_m_s: 0.0772261, curvature_1_m: 4.23495, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.0774807, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 10.0, speed_m_s: 0.0772261, curvature_1_m: -4.23495, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 20.0, speed_m_s: 0.076594, curvature_1_m: -8.49089, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 30.0, speed_m_s: 0.0753679, curvature_1_m: -12.9763, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 40.0, speed_m_s: 0.0737322, curvature_1_m: -17.843, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.0726689, curvature_1_m: -22.5476, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 60.0, speed_m_s: 0.0726523, curvature_1_m: -33.5828, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 70.0, speed_m_s: 0.0619439, curvature_1_m: -67.519, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 80.0, speed_m_s: 0.0620564, curvature_1_m: -77.2818, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 90.0, speed_m_s: 0.0630488, curvature_1_m: -85.8035, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.0648911, curvature_1_m: -92.8779, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 110.0, speed_m_s: 0.0675431, curvature_1_m: -98.436, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 120.0, speed_m_s: 0.0708661, curvature_1_m: -102.611, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 130.0, speed_m_s: 0.074609, curvature_1_m: -105.677, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 140.0, speed_m_s: 0.0785299, curvature_1_m: -107.868, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0823911, curvature_1_m: -109.385, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 160.0, speed_m_s: 0.0859472, curvature_1_m: -110.392, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 170.0, speed_m_s: 0.0889551, curvature_1_m: -111.027, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 180.0, speed_m_s: 0.0911923, curvature_1_m: -111.404, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 190.0, speed_m_s: 0.0924728, curvature_1_m: -111.609, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0926522, curvature_1_m: -111.711, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 210.0, speed_m_s: 0.0916171, curvature_1_m: -111.763, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 220.0, speed_m_s: 0.0892634, curvature_1_m: -111.804, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 230.0, speed_m_s: 0.0855223, curvature_1_m: -111.826, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 240.0, speed_m_s: 0.0806976, curvature_1_m: -111.635, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0754817, curvature_1_m: -111.243, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0801773, curvature_1_m: 111.193, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -240.0, speed_m_s: 0.0855358, curvature_1_m: 111.505, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -230.0, speed_m_s: 0.0904452, curvature_1_m: 111.67, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -220.0, speed_m_s: 0.0942564, curvature_1_m: 111.602, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -210.0, speed_m_s: 0.0966451, curvature_1_m: 111.5, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0976857, curvature_1_m: 111.373, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -190.0, speed_m_s: 0.097491, curvature_1_m: 111.181, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -180.0, speed_m_s: 0.0961825, curvature_1_m: 110.865, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -170.0, speed_m_s: 0.093912, curvature_1_m: 110.352, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -160.0, speed_m_s: 0.090872, curvature_1_m: 109.546, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0872926, curvature_1_m: 108.329, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -140.0, speed_m_s: 0.0834226, curvature_1_m: 106.556, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -130.0, speed_m_s: 0.0795172, curvature_1_m: 104.056, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -120.0, speed_m_s: 0.0758153, curvature_1_m: 100.645, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -110.0, speed_m_s: 0.0725554, curvature_1_m: 96.1097, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.0699834, curvature_1_m: 90.2299, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -90.0, speed_m_s: 0.0682764, curvature_1_m: 82.8844, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -80.0, speed_m_s: 0.0674979, curvature_1_m: 74.1532, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -70.0, speed_m_s: 0.0676835, curvature_1_m: 64.2634, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -60.0, speed_m_s: 0.0688816, curvature_1_m: 53.5028, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.0703476, curvature_1_m: 43.4589, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -40.0, speed_m_s: 0.0838548, curvature_1_m: 21.2199, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -30.0, speed_m_s: 0.0867957, curvature_1_m: 14.1048, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -20.0, speed_m_s: 0.0878615, curvature_1_m: 9.32839, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -10.0, speed_m_s: 0.0854367, curvature_1_m: 4.08218, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.085677, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 10.0, speed_m_s: 0.0854367, curvature_1_m: -4.08218, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 20.0, speed_m_s: 0.0878615, curvature_1_m: -9.32839, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 30.0, speed_m_s: 0.0867957, curvature_1_m: -14.1048, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 40.0, speed_m_s: 0.0838548, curvature_1_m: -21.2199, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.0703476, curvature_1_m: -43.4589, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 60.0, speed_m_s: 0.0688816, curvature_1_m: -53.5028, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 70.0, speed_m_s: 0.0676835, curvature_1_m: -64.2634, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 80.0, speed_m_s: 0.0674979, curvature_1_m: -74.1532, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 90.0, speed_m_s: 0.0682764, curvature_1_m: -82.8844, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.0699834, curvature_1_m: -90.2299, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 110.0, speed_m_s: 0.0725554, curvature_1_m: -96.1097, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 120.0, speed_m_s: 0.0758153, curvature_1_m: -100.645, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 130.0, speed_m_s: 0.0795172, curvature_1_m: -104.056, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 140.0, speed_m_s: 0.0834226, curvature_1_m: -106.556, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0872926, curvature_1_m: -108.329, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 160.0, speed_m_s: 0.090872, curvature_1_m: -109.546, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 170.0, speed_m_s: 0.093912, curvature_1_m: -110.352, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 180.0, speed_m_s: 0.0961825, curvature_1_m: -110.865, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 190.0, speed_m_s: 0.097491, curvature_1_m: -111.181, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0976857, curvature_1_m: -111.373, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 210.0, speed_m_s: 0.0966451, curvature_1_m: -111.5, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 220.0, speed_m_s: 0.0942564, curvature_1_m: -111.602, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 230.0, speed_m_s: 0.0904452, curvature_1_m: -111.67, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 240.0, speed_m_s: 0.0855358, curvature_1_m: -111.505, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0801773, curvature_1_m: -111.193, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 8.20952, speed_m_s: 0.000961988}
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
    - [95.69464343718158, 95.69464343718158, 92.61722942964307, 62.20020912915187, 62.20020912915187, 62.20020912915187, 62.20020912915187,
      62.20020912915187, 62.20020912915187, 62.20020912915187, 62.20020912915187, 62.20020912915187, 62.20020912915187, 62.20020912915187,
      62.20020912915187, 62.20020912915187, 62.20020912915187, 62.20020912915187, 41.45796081745041, 39.53404903995737, 39.53404903995737,
      39.53404903995737, 39.53404903995737, 38.05424429040285, 23.34596623774489, -1.1723955140041653e-12, -23.345966237745316,
      -38.05424429040102, -39.53404903995739, -39.53404903995739, -39.53404903995739, -39.53404903995739, -41.45796081744896,
      -62.20020912915941, -62.20020912915941, -62.20020912915941, -62.20020912915941, -62.20020912915941, -62.20020912915941,
      -62.20020912915941, -62.20020912915941, -62.20020912915941, -62.20020912915941, -62.20020912915941, -62.20020912915941,
      -62.20020912915941, -62.20020912915941, -62.20020912915941, -92.61722942964249, -95.69464343718136, -95.69464343718136]
    - [69.29806566412122, 69.29806566412122, 69.29806566412122, 69.29806566412122, 69.29806566412122, 69.29806566412122, 69.29806566412122,
      69.29806566412122, 69.29806566412122, 69.29806566412122, 69.29806566412122, 69.29806566412122, 69.29806566412122, 69.29806566412122,
      69.29806566412122, 69.29806566412122, 69.29806566412122, 69.29806566412122, 45.967658661595785, 39.80753099888871, 39.80753099888871,
      39.80753099888871, 39.80753099888871, 36.4097807753287, 7.078366495402381, -7.460698725481052e-13, -7.078366495403827,
      -36.40978077532654, -39.80753099888874, -39.80753099888874, -39.80753099888874, -39.80753099888874, -45.96765866159442,
      -69.29806566412284, -69.29806566412284, -69.29806566412284, -69.29806566412284, -69.29806566412284, -69.29806566412284,
      -69.29806566412284, -69.29806566412284, -69.29806566412284, -69.29806566412284, -69.29806566412284, -69.29806566412284,
      -69.29806566412284, -69.29806566412284, -69.29806566412284, -69.29806566412284, -69.29806566412284, -69.29806566412284]
    - [75.16505408825276, 75.16505408825276, 75.16505408825276, 75.16505408825276, 75.16505408825276, 75.16505408825276, 75.16505408825276,
      75.16505408825276, 75.16505408825276, 75.16505408825276, 75.16505408825276, 75.16505408825276, 75.16505408825276, 75.16505408825276,
      75.16505408825276, 75.16505408825276, 75.16505408825276, 74.32955642858701, 46.45583244901858, 43.30336971491998, 41.12068105779228,
      37.14067105456351, 35.68203177608244, 32.80362800949359, 7.1099074043381485, 8.526512829121202e-13, -7.109907404337942,
      -32.80362800949472, -35.68203177608277, -37.140671054563306, -41.12068105779136, -43.30336971491933, -46.45583244901684,
      -74.32955642858353, -75.16505408825265, -75.16505408825265, -75.16505408825265, -75.16505408825265, -75.16505408825265,
      -75.16505408825265, -75.16505408825265, -75.16505408825265, -75.16505408825265, -75.16505408825265, -75.16505408825265,
      -75.16505408825265, -75.16505408825265, -75.16505408825265, -75.16505408825265, -75.16505408825265, -75.16505408825265]
    - [88.17599691302695, 88.17599691302695, 88.17599691302695, 88.17599691302695, 88.17599691302695, 88.17599691302695, 88.17599691302695,
      88.17599691302695, 88.17599691302695, 88.17599691302695, 88.17599691302695, 88.17599691302695, 88.17599691302695, 88.17599691302695,
      88.17599691302695, 87.89251255086424, 76.21294216201193, 55.00372144673872, 51.07595020668744, 51.07595020668744, 47.468237037216994,
      38.3430455818418, 33.36045127979063, 29.30854590439629, 16.11994945073213, -4.973799150320701e-13, -16.11994945073308,
      -29.308545904396517, -33.3604512797909, -38.34304558184194, -47.468237037216134, -51.07595020668679, -51.07595020668679,
      -55.00372144673573, -76.21294216201314, -87.8925125508614, -88.1759969130249, -88.1759969130249, -88.1759969130249,
      -88.1759969130249, -88.1759969130249, -88.1759969130249, -88.1759969130249, -88.1759969130249, -88.1759969130249, -88.1759969130249,
      -88.1759969130249, -88.1759969130249, -88.1759969130249, -88.1759969130249, -88.1759969130249]
    - [100.02238855799297, 100.02238855799297, 100.02238855799297, 100.02238855799297, 100.02238855799297, 100.02238855799297,
      100.02238855799297, 100.02238855799297, 100.02238855799297, 100.02238855799297, 100.02238855799297, 100.02238855799297,
      100.02238855799297, 100.02238855799297, 100.02238855799297, 72.78963869204024, 72.78963869204024, 55.488187508321715,
      54.57214682076315, 54.57214682076315, 49.67804518213771, 44.96627305323467, 38.970769982322494, 30.241978590181994,
      11.41412878404956, 3.126388037344441e-13, -11.414128784049709, -30.24197859018254, -38.97076998232225, -44.96627305323574,
      -49.678045182138746, -54.57214682076405, -54.57214682076405, -55.488187508323094, -72.78963869204121, -72.78963869204121,
      -100.02238855799322, -100.02238855799322, -100.02238855799322, -100.02238855799322, -100.02238855799322, -100.02238855799322,
      -100.02238855799322, -100.02238855799322, -100.02238855799322, -100.02238855799322, -100.02238855799322, -100.02238855799322,
      -100.02238855799322, -100.02238855799322, -100.02238855799322]
    - [106.45239029033395, 106.45239029033395, 106.45239029033395, 106.45239029033395, 106.45239029033395, 106.45239029033395,
      106.45239029033395, 106.45239029033395, 106.45239029033395, 106.45239029033395, 106.45239029033395, 106.45239029033395,
      106.45239029033395, 106.45239029033395, 94.11744897615498, 68.13101799687598, 68.13101799687598, 50.92236405652476,
      50.609665121795665, 50.609665121795665, 48.906484488390454, 43.660543423190944, 36.11401627700019, 25.64674721368076,
      13.325999571236558, -3.126388037344441e-13, -13.32599957123675, -25.646747213680655, -36.11401627700036, -43.66054342319046,
      -48.90648448838902, -50.60966512179487, -50.60966512179487, -50.922364056523286, -68.13101799687527, -68.13101799687527,
      -94.11744897615282, -106.45239029033304, -106.45239029033304, -106.45239029033304, -106.45239029033304, -106.45239029033304,
      -106.45239029033304, -106.45239029033304, -106.45239029033304, -106.45239029033304, -106.45239029033304, -106.45239029033304,
      -106.45239029033304, -106.45239029033304, -106.45239029033304]
    - [109.70845031211482, 109.70845031211482, 109.70845031211482, 109.70845031211482, 109.70845031211482, 109.70845031211482,
      109.70845031211482, 109.70845031211482, 109.70845031211482, 109.70845031211482, 109.70845031211482, 109.70845031211482,
      109.70845031211482, 109.70845031211482, 90.94217874893519, 67.52833471771233, 67.52833471771233, 51.156908108490455,
      45.76569295104923, 45.76569295104923, 43.39700626169321, 38.81889513267338, 32.56542370226999, 22.43775976177615, 11.406403220032715,
      -1.2789769243681803e-13, -11.406403220033056, -22.437759761776633, -32.56542370227032, -38.81889513267349, -43.397006261693605,
      -45.76569295104976, -45.76569295104976, -51.15690810849078, -67.52833471771278, -67.52833471771278, -90.94217874893457,
      -109.70845031211525, -109.70845031211525, -109.70845031211525, -109.70845031211525, -109.70845031211525, -109.70845031211525,
      -109.70845031211525, -109.70845031211525, -109.70845031211525, -109.70845031211525, -109.70845031211525, -109.70845031211525,
      -109.70845031211525, -109.70845031211525]
    - [110.88069734770855, 110.88069734770855, 110.88069734770855, 110.88069734770855, 110.88069734770855, 110.88069734770855,
      110.88069734770855, 110.88069734770855, 110.88069734770855, 110.88069734770855, 110.88069734770855, 110.88069734770855,
      110.88069734770855, 110.88069734770855, 81.3790177001049, 63.48440606738153, 63.48440606738153, 63.48440606738153, 40.63341800889984,
      39.74905543395138, 39.442833714016885, 32.05464512096279, 25.767338178810185, 17.989073365600966, 9.16573061980359,
      2.984279490192421e-13, -9.165730619803824, -17.989073365601143, -25.767338178810235, -32.0546451209628, -39.44283371401751,
      -39.749055433950915, -40.63341800889914, -63.48440606738103, -63.48440606738103, -63.48440606738103, -81.3790177001046,
      -110.88069734770828, -110.88069734770828, -110.88069734770828, -110.88069734770828, -110.88069734770828, -110.88069734770828,
      -110.88069734770828, -110.88069734770828, -110.88069734770828, -110.88069734770828, -110.88069734770828, -110.88069734770828,
      -110.88069734770828, -110.88069734770828]
    - [112.22774298326804, 112.22774298326804, 112.22774298326804, 112.22774298326804, 112.22774298326804, 112.22774298326804,
      112.22774298326804, 112.22774298326804, 112.22774298326804, 112.22774298326804, 112.22774298326804, 112.22774298326804,
      112.22774298326804, 112.22774298326804, 83.34508514202562, 57.985460391653255, 57.985460391653255, 57.985460391653255,
      42.796937599580936, 30.53523340759387, 30.421417903513152, 27.041218659120688, 21.522697754472745, 14.52448063847477,
      7.320260311206063, -4.263256414560601e-14, -7.320260311204919, -14.524480638474301, -21.52269775447202, -27.04121865911999,
      -30.42141790351269, -30.535233407593893, -42.79693759958383, -57.9854603916537, -57.9854603916537, -57.9854603916537,
      -83.34508514202585, -112.22774298326809, -112.22774298326809, -112.22774298326809, -112.22774298326809, -112.22774298326809,
      -112.22774298326809, -112.22774298326809, -112.22774298326809, -112.22774298326809, -112.22774298326809, -112.22774298326809,
      -112.22774298326809, -112.22774298326809, -112.22774298326809]
    - [112.51283168845357, 112.51283168845357, 112.51283168845357, 112.51283168845357, 112.51283168845357, 112.51283168845357,
      112.51283168845357, 112.51283168845357, 112.51283168845357, 112.51283168845357, 112.51283168845357, 112.51283168845357,
      112.51283168845357, 112.51283168845357, 87.85494837652067, 50.7366487169758, 50.7366487169758, 50.7366487169758, 50.7366487169758,
      31.153206873200872, 21.979742114656148, 17.907315614329328, 14.817936223385907, 10.024421093395844, 4.907879163324765,
      5.826450433232822e-13, -4.907879163324608, -10.024421093395205, -14.817936223385402, -17.907315614329832, -21.979742114656602,
      -31.153206873202663, -50.73664871697571, -50.73664871697571, -50.73664871697571, -50.73664871697571, -87.85494837652088,
      -112.51283168845266, -112.51283168845266, -112.51283168845266, -112.51283168845266, -112.51283168845266, -112.51283168845266,
      -112.51283168845266, -112.51283168845266, -112.51283168845266, -112.51283168845266, -112.51283168845266, -112.51283168845266,
      -112.51283168845266, -112.51283168845266]
    - [112.31321319049499, 112.31321319049499, 112.31321319049499, 112.31321319049499, 112.31321319049499, 112.31321319049499,
      112.31321319049499, 112.31321319049499, 112.31321319049499, 112.31321319049499, 112.31321319049499, 112.31321319049499,
      112.31321319049499, 112.31321319049499, 105.52148688662307, 68.91992575514065, 51.77560793247018, 41.806652907374556,
      40.119897962371155, 39.51721183524542, 36.448494546219834, 17.556753676669416, 11.125083119746549, 8.283047756738526,
      4.096048724096008, -4.263256414560601e-14, -4.0960487240956525, -8.2830477567379, -11.125083119746606, -17.556753676670823,
      -36.44849454622028, -39.517211835245426, -40.11989796237177, -41.80665290737499, -51.77560793247113, -68.91992575514308,
      -105.52148688662504, -112.31321319049496, -112.31321319049496, -112.31321319049496, -112.31321319049496, -112.31321319049496,
      -112.31321319049496, -112.31321319049496, -112.31321319049496, -112.31321319049496, -112.31321319049496, -112.31321319049496,
      -112.31321319049496, -112.31321319049496, -112.31321319049496]
    - [112.12665860615772, 112.12665860615772, 112.12665860615772, 112.12665860615772, 112.12665860615772, 112.12665860615772,
      112.12665860615772, 112.12665860615772, 112.12665860615772, 112.12665860615772, 112.12665860615772, 112.12665860615772,
      111.58599276466549, 111.58599276466549, 111.58599276466549, 79.7346158942154, 46.10515204632786, 45.483423937656895,
      33.78311104056267, 28.961179116360853, 26.326118414699636, 23.657426098043814, 19.362564073072292, 12.619569127961135,
      6.340123132164017, 1.4210854715202004e-13, -6.340123132163377, -12.619569127960993, -19.362564073071262, -23.657426098043366,
      -26.326118414698996, -28.961179116360768, -33.783111040562076, -45.4834239376564, -46.10515204632597, -79.73461589421316,
      -111.58599276466468, -111.58599276466468, -111.58599276466468, -112.1266586061573, -112.1266586061573, -112.1266586061573,
      -112.1266586061573, -112.1266586061573, -112.1266586061573, -112.1266586061573, -112.1266586061573, -112.1266586061573,
      -112.1266586061573, -112.1266586061573, -112.1266586061573]
    - [112.03430420219809, 112.03430420219809, 112.03430420219809, 112.03430420219809, 112.03430420219809, 112.03430420219809,
      112.03430420219809, 112.03430420219809, 112.03430420219809, 112.03430420219809, 112.03430420219809, 111.78109199383175,
      110.01991456668063, 107.35489259013681, 107.35489259013681, 99.23885290044583, 55.364451323457686, 40.16246279689753,
      36.767155709831755, 26.563225785771607, 19.99336864414507, 16.81105947009825, 12.859213968821038, 8.386955356783922,
      4.308448057130029, 2.1316282072803006e-13, -4.308448057129226, -8.386955356783076, -12.859213968820256, -16.81105947009719,
      -19.99336864414471, -26.563225785770904, -36.767155709832075, -40.16246279689733, -55.364451323457516, -99.23885290044483,
      -107.35489259013697, -107.35489259013697, -110.01991456668166, -111.78109199383215, -112.03430420219814, -112.03430420219814,
      -112.03430420219814, -112.03430420219814, -112.03430420219814, -112.03430420219814, -112.03430420219814, -112.03430420219814,
      -112.03430420219814, -112.03430420219814, -112.03430420219814]
    - [111.8644363731954, 111.8644363731954, 111.8644363731954, 111.8644363731954, 111.8644363731954, 111.8644363731954, 111.8644363731954,
      111.8644363731954, 111.8644363731954, 111.8644363731954, 111.29712383291178, 110.04459662218294, 109.20093678271611,
      106.4488154445333, 103.40031071729602, 103.40031071729602, 90.11525587888195, 48.32639362303206, 27.864212329516064,
      25.578142297788304, 25.578142297788304, 15.490878766871717, 11.315946542323317, 8.387724644613108, 4.084825707285596,
      1.8474111129762605e-13, -4.08482570728566, -8.387724644612533, -11.315946542324056, -15.490878766872001, -25.578142297788574,
      -25.578142297788574, -27.86421232951473, -48.326393623032146, -90.11525587888018, -103.40031071729571, -103.40031071729571,
      -106.44881544453115, -109.2009367827152, -110.04459662218113, -111.2971238329109, -111.86443637319435, -111.86443637319435,
      -111.86443637319435, -111.86443637319435, -111.86443637319435, -111.86443637319435, -111.86443637319435, -111.86443637319435,
      -111.86443637319435, -111.86443637319435]
    - [111.6774072989387, 111.6774072989387, 111.6774072989387, 111.6774072989387, 111.6774072989387, 111.6774072989387, 111.6774072989387,
      111.6774072989387, 111.65607792531124, 110.97582746492456, 110.2597592383949, 109.11397805012922, 107.19832565784588,
      104.79547385984868, 99.97703977897365, 95.17362048345018, 92.28257177912113, 81.34941226954192, 65.21197692414121, 33.16544550619369,
      21.45444531723976, 17.42477037179207, 12.32038792086933, 7.838107347874953, 3.97892948652769, 1.1368683772161603e-13,
      -3.978929486527612, -7.838107347875784, -12.320387920869173, -17.424770371792114, -21.454445317239674, -33.165445506193706,
      -65.21197692413978, -81.34941226954227, -92.28257177912026, -95.17362048345024, -99.97703977897272, -104.79547385984822,
      -107.19832565784507, -109.11397805012909, -110.25975923839462, -110.97582746492517, -111.65607792531227, -111.67740729893973,
      -111.67740729893973, -111.67740729893973, -111.67740729893973, -111.67740729893973, -111.67740729893973, -111.67740729893973,
      -111.67740729893973]
    - [111.5793072828978, 111.5793072828978, 111.5793072828978, 111.5793072828978, 111.5793072828978, 111.5793072828978, 111.5793072828978,
      111.37453476588546, 110.8841990320898, 110.40103770581534, 109.63490339298787, 108.31084509531176, 106.10764847399759,
      103.83234661601296, 100.45373277384448, 92.16413664428842, 88.58515086895689, 88.58515086895689, 86.36612247052061,
      46.28656594261555, 24.012894312340705, 20.30201103112197, 15.97706200978768, 10.265496089081878, 5.00021562437054, -6.821210263296962e-13,
      -5.00021562437184, -10.26549608908227, -15.977062009788831, -20.30201103112305, -24.012894312341437, -46.28656594261637,
      -86.36612247052153, -88.58515086895761, -88.58515086895761, -92.16413664428865, -100.45373277384508, -103.83234661601234,
      -106.10764847399776, -108.3108450953113, -109.63490339298798, -110.40103770581524, -110.88419903209025, -111.37453476588571,
      -111.57930728289796, -111.57930728289796, -111.57930728289796, -111.57930728289796, -111.57930728289796, -111.57930728289796,
      -111.57930728289796]
    - [111.49573912350561, 111.49573912350561, 111.49573912350561, 111.49573912350561, 111.49573912350561, 111.49573912350561,
      111.35565752019505, 111.14029641741558, 110.77642937380844, 110.17829645160673, 109.23204121896204, 107.76880319196525,
      105.677338959735, 102.61192606724443, 98.66341520446653, 92.97917664669497, 86.28189087432436, 76.98317340270428, 68.68212692050265,
      53.81754591631845, 50.98031615023042, 20.761560496924204, 13.804865583176849, 10.28990406145192, 3.8835681422590085,
      5.826450433232822e-13, -3.8835681422579427, -10.289904061450727, -13.804865583176138, -20.76156049692335, -50.9803161502293,
      -53.817545916317414, -68.68212692050227, -76.98317340270316, -86.28189087432366, -92.97917664669416, -98.66341520446595,
      -102.61192606724333, -105.67733895973501, -107.76880319196417, -109.23204121896178, -110.1782964516061, -110.7764293738075,
      -111.1402964174152, -111.35565752019409, -111.4957391235049, -111.4957391235049, -111.4957391235049, -111.4957391235049,
      -111.4957391235049, -111.4957391235049]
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
    - [0.0006533187070174997, 0.0006776853268885807, 0.0009528017740750312, 0.0015323884091916987, 0.002272957231272803, 0.0030080414748221438,
      0.0032217492298561978, 0.003781538556511566, 0.005096296475005913, 0.007949576227795518, 0.011305222174035887, 0.012401517664251606,
      0.01285239747711353, 0.01297849086462656, 0.012405566068611526, 0.011550985136807933, 0.009978866530589894, 0.010196921349122923,
      0.012178779050016797, 0.011395764327303298, 0.009292695307784787, 0.008097174954370553, 0.006998925711577323, 0.0060516221561372485,
      0.005505807463671429, 0.005227612375833749, 0.0055058074636711585, 0.006051622156137415, 0.006998925711577411, 0.008097174954370491,
      0.009292695307784805, 0.01139576432730352, 0.01217877905001663, 0.010196921349123008, 0.009978866530590397, 0.011550985136807721,
      0.012405566068611222, 0.012978490864626593, 0.012852397477114148, 0.012401517664251769, 0.011305222174035554, 0.007949576227795704,
      0.005096296475005766, 0.0037815385565116147, 0.003221749229856095, 0.0030080414748221425, 0.002272957231272813, 0.0015323884091916424,
      0.0009528017740747972, 0.0006776853268889814, 0.0006533187070175396]
    - [0.001549418084639174, 0.002098471439967933, 0.0026185077659660796, 0.002650315570003007, 0.002288741938640322, 0.002798395922634223,
      0.004630883026136523, 0.0073059571329129325, 0.009858583725492429, 0.011721845210064181, 0.01343254797789432, 0.01452345125366465,
      0.014643300876075849, 0.014103279057129946, 0.013178032295583975, 0.012079507676512127, 0.011878820938196689, 0.012180599285575166,
      0.012734154274513602, 0.011989176383950051, 0.009921137048665358, 0.008427914934860179, 0.007571599562133963, 0.006835781604386893,
      0.007305205554414285, 0.0077092542807654695, 0.007305205554414847, 0.006835781604386956, 0.007571599562133872, 0.008427914934859866,
      0.009921137048664713, 0.01198917638394963, 0.012734154274513389, 0.012180599285575182, 0.011878820938196442, 0.012079507676512233,
      0.013178032295583954, 0.014103279057129652, 0.014643300876075929, 0.014523451253664664, 0.01343254797789482, 0.011721845210063914,
      0.00985858372549256, 0.00730595713291289, 0.004630883026135772, 0.0027983959226337667, 0.0022887419386403876, 0.0026503155700034722,
      0.0026185077659659816, 0.002098471439967653, 0.0015494180846388713]
    - [0.0030816098789513448, 0.003210839048527674, 0.0035721999397365476, 0.003893038323241562, 0.00439293254256655, 0.006256107122112902,
      0.009469066810763638, 0.0126572192423088, 0.01505039450691413, 0.016436607199309117, 0.017177449152276876, 0.01749779713851162,
      0.017090643153615793, 0.016203460999320816, 0.014937424224659065, 0.01378231814550103, 0.01384558515730315, 0.01391694774253267,
      0.013608603167869134, 0.012693315702500691, 0.011079843890594002, 0.0094761687819637, 0.008490000141723483, 0.007687184787601223,
      0.008141187041299852, 0.008562102387911217, 0.008141187041300011, 0.007687184787601719, 0.008490000141723639, 0.009476168781963838,
      0.011079843890593908, 0.012693315702500537, 0.013608603167869344, 0.013916947742532843, 0.013845585157303287, 0.013782318145501016,
      0.014937424224659145, 0.016203460999320924, 0.017090643153615883, 0.0174977971385116, 0.017177449152276977, 0.016436607199309353,
      0.0150503945069144, 0.012657219242308847, 0.009469066810762905, 0.006256107122112441, 0.004392932542566429, 0.003893038323241654,
      0.0035721999397365554, 0.003210839048527299, 0.0030816098789514003]
    - [0.004880192667759271, 0.005332487381382692, 0.005865742380071879, 0.007483103588166887, 0.010494368629619156, 0.013962084855062272,
      0.017304876082271242, 0.019519783900017976, 0.020828804749644395, 0.021913088232843984, 0.022077613090865637, 0.021566575639951263,
      0.020625180546066234, 0.01950067660423235, 0.01785212620368057, 0.016726682085260198, 0.01614028996536315, 0.015837539660123537,
      0.014579874476455035, 0.01329709277054042, 0.012808449073029369, 0.01162133925376494, 0.010632499735548905, 0.009898201075546268,
      0.009140300023811493, 0.00903657361067603, 0.00914030002381142, 0.009898201075546169, 0.010632499735548709, 0.011621339253765505,
      0.012808449073029183, 0.013297092770540152, 0.014579874476454627, 0.01583753966012385, 0.016140289965362844, 0.01672668208526021,
      0.017852126203680613, 0.019500676604232547, 0.020625180546066147, 0.02156657563995136, 0.022077613090865433, 0.021913088232843658,
      0.020828804749644086, 0.01951978390001808, 0.017304876082270843, 0.013962084855062791, 0.010494368629619196, 0.007483103588166936,
      0.005865742380072241, 0.005332487381382967, 0.004880192667760016]
    - [0.008344010942357, 0.011005304513162216, 0.01307458485641873, 0.01573342169409405, 0.019082653180204752, 0.021670880662525035,
      0.023834090026231734, 0.02570952485775949, 0.02690093740869067, 0.027279734625660437, 0.02699046056759292, 0.026200759077044243,
      0.024786482379664593, 0.02326846492018415, 0.021223775012455703, 0.019671458716015465, 0.018455923988412015, 0.017984570490870988,
      0.01654780100156214, 0.014535787450095157, 0.013652751571658626, 0.013254475394584297, 0.013128405050887679, 0.012981337771995142,
      0.012132063689946689, 0.011977503955272525, 0.012132063689946715, 0.012981337771995055, 0.013128405050887812, 0.013254475394584303,
      0.013652751571658486, 0.014535787450095051, 0.01654780100156209, 0.017984570490871, 0.018455923988411903, 0.01967145871601554,
      0.021223775012455637, 0.023268464920183966, 0.024786482379664822, 0.026200759077044368, 0.026990460567592932, 0.027279734625660603,
      0.026900937408690793, 0.025709524857759413, 0.0238340900262317, 0.021670880662525375, 0.01908265318020509, 0.01573342169409394,
      0.013074584856418605, 0.011005304513162579, 0.008344010942357276]
    - [0.016807752745979548, 0.018842260592358485, 0.021280640421664325, 0.023508958697535266, 0.0256331051538311, 0.02800942638199066,
      0.030528228132806083, 0.032284266760506185, 0.033131944158525925, 0.03309293974429833, 0.03232078121506257, 0.03098292391847302,
      0.029082263724149324, 0.027226291787706636, 0.024388409875836438, 0.02204809344310067, 0.020572012373801605, 0.02016385157551212,
      0.01933829254897907, 0.017394249731183687, 0.01549859440060877, 0.014410391249860311, 0.013931296926609986, 0.01390714091986287,
      0.01391295176659134, 0.013985429355178828, 0.01391295176659163, 0.01390714091986305, 0.013931296926609818, 0.014410391249860273,
      0.01549859440060886, 0.017394249731183895, 0.019338292548979258, 0.020163851575512155, 0.020572012373801588, 0.02204809344310064,
      0.024388409875836282, 0.027226291787706417, 0.02908226372414943, 0.030982923918473366, 0.032320781215062905, 0.03309293974429846,
      0.03313194415852559, 0.032284266760506226, 0.03052822813280592, 0.028009426381990433, 0.0256331051538313, 0.02350895869753523,
      0.021280640421664644, 0.0188422605923582, 0.01680775274597927]
    - [0.025063766785406286, 0.025344627334045116, 0.02679973388669915, 0.029128954950413635, 0.032189833456976555, 0.03550889850515088,
      0.03793695053512024, 0.039186956991126176, 0.039513786826957775, 0.03900022536051995, 0.03780302582866989, 0.0359198224077376,
      0.03382582466961557, 0.03140398962965885, 0.027037949511440455, 0.024121372755078637, 0.022943502813242863, 0.02231870447478624,
      0.021441351424363028, 0.020388801246961626, 0.01904262936467451, 0.017426941908222346, 0.01631662998946634, 0.015742865603773394,
      0.015570126605263556, 0.015568678793462071, 0.015570126605263619, 0.0157428656037732, 0.016316629989466556, 0.017426941908222197,
      0.01904262936467466, 0.020388801246961706, 0.021441351424363077, 0.022318704474786434, 0.022943502813242887, 0.02412137275507857,
      0.027037949511440465, 0.03140398962965905, 0.03382582466961542, 0.03591982240773779, 0.037803025828669685, 0.039000225360519794,
      0.03951378682695772, 0.039186956991126336, 0.03793695053512048, 0.035508898505150654, 0.03218983345697636, 0.02912895495041383,
      0.026799733886699487, 0.025344627334044908, 0.025063766785406318]
    - [0.03034130195423066, 0.031158169699679793, 0.032867207120712706, 0.03624512799130426, 0.04006324579863582, 0.04317725190913005,
      0.04508438377685928, 0.04601342686851372, 0.045999819463129796, 0.04505163435668689, 0.043432387636138214, 0.041075231075376153,
      0.03873257866251247, 0.03536351886056332, 0.0294911695595826, 0.02629874517909138, 0.025603437486459886, 0.02462254150080681,
      0.023488971023174692, 0.022549555252849268, 0.02166715069193586, 0.02097205702662626, 0.020341921675740275, 0.019779031054344875,
      0.019588784704671066, 0.019610793004417214, 0.019588784704671226, 0.019779031054344916, 0.02034192167574028, 0.02097205702662614,
      0.021667150691935776, 0.022549555252849185, 0.02348897102317487, 0.024622541500806585, 0.025603437486459983, 0.02629874517909164,
      0.02949116955958284, 0.03536351886056357, 0.03873257866251261, 0.04107523107537604, 0.043432387636137645, 0.04505163435668655,
      0.04599981946312974, 0.04601342686851372, 0.0450843837768592, 0.043177251909129986, 0.040063245798635724, 0.03624512799130419,
      0.03286720712071255, 0.031158169699679748, 0.03034130195423058]
    - [0.036566668653284604, 0.0376501924836668, 0.03995817389791135, 0.043873599779941284, 0.047778563015156296, 0.050600832607103526,
      0.05230845792913514, 0.05292272438129571, 0.052512762109617854, 0.05116509801839378, 0.04914549423355506, 0.04640685632018171,
      0.04375646008656055, 0.040311040238768185, 0.033610548872898875, 0.02884442242218749, 0.028206326604093005, 0.027824445586516186,
      0.02647508635476641, 0.025040635882470446, 0.024237020637883213, 0.02372731934382311, 0.023453051285600643, 0.023551047283428404,
      0.023883904340796853, 0.024046558152348668, 0.023883904340797076, 0.02355104728342835, 0.0234530512856007, 0.023727319343822988,
      0.024237020637882935, 0.025040635882470373, 0.026475086354766406, 0.02782444558651604, 0.028206326604093255, 0.028844422422187606,
      0.03361054887289891, 0.04031104023876887, 0.043756460086560804, 0.046406856320181496, 0.049145494233554916, 0.051165098018393626,
      0.052512762109617576, 0.05292272438129548, 0.05230845792913505, 0.05060083260710331, 0.047778563015156504, 0.043873599779941264,
      0.039958173897911176, 0.03765019248366654, 0.03656666865328456]
    - [0.04330067487179456, 0.04447082576138468, 0.04713087498599776, 0.05141356945613551, 0.055342613303803696, 0.05797941281937462,
      0.05943870063016999, 0.0597443012591039, 0.05900706944251732, 0.057326217223558615, 0.05493233017382414, 0.05190180635056674,
      0.048696482499731034, 0.04536987026884514, 0.03925344542334088, 0.033338333191000415, 0.03133381250381582, 0.030984276266341624,
      0.030579029364814887, 0.02931458665803222, 0.028162467909930846, 0.027327536730732186, 0.027168823031904387, 0.02729436814803896,
      0.027307952681737475, 0.027224803365206707, 0.02730795268173787, 0.027294368148039178, 0.02716882303190453, 0.027327536730732096,
      0.028162467909930666, 0.029314586658032504, 0.03057902936481487, 0.030984276266341267, 0.03133381250381582, 0.03333833319100027,
      0.039253445423340874, 0.04536987026884512, 0.04869648249973071, 0.051901806350566786, 0.05493233017382404, 0.05732621722355849,
      0.05900706944251727, 0.05974430125910367, 0.05943870063017009, 0.05797941281937455, 0.05534261330380322, 0.05141356945613538,
      0.047130874985998036, 0.04447082576138433, 0.043300674871794155]
    - [0.05002268637081069, 0.051352421374407556, 0.05427977896696573, 0.058844963187551315, 0.06270234507406211, 0.06516853018141075,
      0.06641652028001294, 0.06647412995714114, 0.0654505033256493, 0.06348390272298692, 0.06075082342021212, 0.0575345207986377,
      0.05387610088889021, 0.05051947818528171, 0.04610621078382661, 0.04074628905139485, 0.0372074670147037, 0.03510129135877557,
      0.03434067980598592, 0.0341356317115348, 0.034105766222123066, 0.03354576230036604, 0.033212542491049726, 0.033201685471270115,
      0.033228309206972395, 0.03321117759748796, 0.03322830920697235, 0.03320168547127004, 0.033212542491049636, 0.033545762300365975,
      0.034105766222122844, 0.034135631711535074, 0.03434067980598595, 0.03510129135877554, 0.03720746701470349, 0.040746289051394484,
      0.046106210783826644, 0.0505194781852817, 0.053876100888890235, 0.05753452079863774, 0.06075082342021186, 0.06348390272298671,
      0.06545050332564915, 0.0664741299571413, 0.06641652028001326, 0.06516853018141094, 0.06270234507406196, 0.05884496318755113,
      0.05427977896696592, 0.05135242137440757, 0.05002268637081071]
    - [0.05668028445790485, 0.058138784673465296, 0.06127326724753751, 0.06602282924667069, 0.06981219934354467, 0.07215558260555224,
      0.07323136289688623, 0.0730823415138014, 0.07182488451392936, 0.06962019243588335, 0.06662966113993947, 0.06317073270592716,
      0.05931888998219284, 0.055611821448419904, 0.0522803743827425, 0.04858273823488833, 0.045737112748546124, 0.043671993033374476,
      0.041188634023444574, 0.03929286703678968, 0.03921217355481017, 0.040042727732335325, 0.040626068378771446, 0.040884911789784914,
      0.04117617486111815, 0.041312507965387255, 0.04117617486111812, 0.04088491178978478, 0.04062606837877129, 0.040042727732335345,
      0.03921217355480998, 0.039292867036789685, 0.04118863402344447, 0.04367199303337457, 0.04573711274854607, 0.04858273823488831,
      0.05228037438274233, 0.05561182144841995, 0.0593188899821928, 0.06317073270592705, 0.06662966113993929, 0.06962019243588344,
      0.07182488451392958, 0.07308234151380144, 0.07323136289688638, 0.07215558260555242, 0.06981219934354481, 0.0660228292466706,
      0.06127326724753766, 0.05813878467346514, 0.05668028445790477]
    - [0.06304812308331953, 0.06467611932887816, 0.06794649421677873, 0.07284517276090599, 0.07660148601756513, 0.0788551195959349,
      0.07980021234414698, 0.07949306653457944, 0.07805876238486134, 0.0756557736724916, 0.07248604942014011, 0.06879704932742782,
      0.06487244987836456, 0.06083721350324624, 0.05713425958632286, 0.05427301383653001, 0.0533735297518528, 0.05399826109035698,
      0.05263267095422086, 0.04921685251483382, 0.0468028527588065, 0.046213448246144456, 0.046614221650877065, 0.047330800950627264,
      0.04770112264378059, 0.04782008653068843, 0.04770112264378063, 0.04733080095062719, 0.04661422165087732, 0.04621344824614457,
      0.04680285275880623, 0.04921685251483353, 0.052632670954220556, 0.053998261090356686, 0.053373529751852736, 0.05427301383652969,
      0.0571342595863224, 0.06083721350324609, 0.06487244987836452, 0.0687970493274276, 0.07248604942014023, 0.07565577367249164,
      0.07805876238486126, 0.07949306653457916, 0.07980021234414687, 0.07885511959593544, 0.0766014860175654, 0.07284517276090563,
      0.0679464942167789, 0.06467611932887839, 0.06304812308331958]
    - [0.0691398423877359, 0.07095903206047405, 0.07436833438978893, 0.07937015287004995, 0.08312451846230141, 0.08532933289157851,
      0.08619374172810351, 0.08577151503590366, 0.08420783395677843, 0.08165486652530714, 0.07834762128922368, 0.07450433378604213,
      0.07046019318091988, 0.06641486511098525, 0.06264644249085544, 0.059285735521301335, 0.05820110021354711, 0.06040349701829214,
      0.062299075644050184, 0.061739813129154456, 0.05950566824444096, 0.05659994234525521, 0.05522011980276532, 0.0554247349839533,
      0.05565971976154891, 0.055731139899535403, 0.055659719761549, 0.05542473498395315, 0.05522011980276513, 0.056599942345254936,
      0.05950566824444007, 0.061739813129153574, 0.06229907564404934, 0.060403497018291695, 0.058201100213547186, 0.059285735521301244,
      0.0626464424908556, 0.06641486511098539, 0.07046019318091969, 0.07450433378604214, 0.07834762128922329, 0.08165486652530703,
      0.08420783395677821, 0.0857715150359038, 0.08619374172810333, 0.08532933289157836, 0.08312451846230173, 0.07937015287004978,
      0.07436833438978846, 0.07095903206047367, 0.06913984238773621]
    - [0.07483195704591371, 0.07661315715861768, 0.08028611915908038, 0.08539833619068699, 0.08921613349095653, 0.09139347248052254,
      0.09221097262103267, 0.09172797746215193, 0.09008334487635525, 0.08744209605558212, 0.08404097959151609, 0.0801247002995419,
      0.07601378901899034, 0.07186869454244135, 0.06828224648333503, 0.06487746626317899, 0.06207558217052902, 0.06251801459858465,
      0.06571258858820392, 0.06934678322467824, 0.07065351373056317, 0.0692958971362151, 0.06791459528075401, 0.06744319494920287,
      0.06737094499966677, 0.06735588142748183, 0.06737094499966671, 0.06744319494920295, 0.06791459528075376, 0.06929589713621445,
      0.07065351373056221, 0.06934678322467736, 0.06571258858820322, 0.06251801459858436, 0.06207558217052908, 0.0648774662631786,
      0.06828224648333471, 0.07186869454244181, 0.0760137890189903, 0.0801247002995419, 0.08404097959151584, 0.08744209605558205,
      0.0900833448763552, 0.09172797746215187, 0.09221097262103248, 0.09139347248052265, 0.08921613349095645, 0.08539833619068712,
      0.08028611915908028, 0.07661315715861794, 0.07483195704591389]
    - [0.0783847155768521, 0.0803884570160343, 0.08412815469979042, 0.08913638407734194, 0.09304000032301868, 0.09527922083187625,
      0.09608705939901002, 0.09558139767160462, 0.09390340244916555, 0.09122971524807019, 0.08779273861535514, 0.08385999773875677,
      0.0797403868159463, 0.07562623490651668, 0.07200493413947452, 0.06871629247227849, 0.06558765399726449, 0.064530564007829,
      0.06651768652755329, 0.07071601912248807, 0.07498681945524409, 0.07788628894427801, 0.07905628347052232, 0.07901346388489731,
      0.07829560497013306, 0.0779138452510299, 0.078295604970133, 0.07901346388489716, 0.07905628347052182, 0.07788628894427706,
      0.07498681945524306, 0.07071601912248744, 0.06651768652755306, 0.06453056400782885, 0.06558765399726461, 0.06871629247227848,
      0.0720049341394746, 0.07562623490651675, 0.07974038681594635, 0.08385999773875681, 0.08779273861535491, 0.09122971524807012,
      0.09390340244916563, 0.09558139767160448, 0.09608705939900995, 0.09527922083187619, 0.09304000032301876, 0.08913638407734213,
      0.0841281546997903, 0.08038845701603468, 0.07838471557685224]
    - [0.08017818079515666, 0.08224951704584485, 0.08578928930378953, 0.09102639338582624, 0.09491840086938574, 0.09714825404460437,
      0.09796999046533954, 0.09746374877556861, 0.09578311608666311, 0.0931054417982343, 0.08966572925238024, 0.08573968015725134,
      0.08161015817293642, 0.07757841084639307, 0.07386946682735743, 0.07083023235418708, 0.06861024499330533, 0.0675461232271776,
      0.06720143407636411, 0.0684923296796401, 0.07419390932636596, 0.08263124780602367, 0.08724378681387075, 0.08841978606248257,
      0.0863620866323689, 0.08533872555686728, 0.08636208663236913, 0.08841978606248263, 0.08724378681387027, 0.08263124780602277,
      0.07419390932636477, 0.06849232967963954, 0.06720143407636432, 0.06754612322717742, 0.0686102449933052, 0.07083023235418684,
      0.07386946682735718, 0.07757841084639311, 0.08161015817293635, 0.08573968015725159, 0.08966572925238048, 0.09310544179823459,
      0.09578311608666325, 0.09746374877556872, 0.09796999046533962, 0.09714825404460446, 0.09491840086938558, 0.09102639338582609,
      0.08578928930378919, 0.0822495170458453, 0.08017818079515637]
  residuals:
    curvature_1_m: [-0.1962, 1.101, -3.618, -15.85, -23.82, -24.33, -21.84, -14.18, -6.876, -4.005, 3.398, 9.995, 13.64, 16.75,
      20.78, 26.49, 31.58, 10.22, -1.344, 0.8971, -0.9581, 0.1793, 0.5495, -0.1674, 0.1377, 8.917e-13, -0.1377, 0.1674, -0.5495,
      -0.1793, 0.9581, -0.8971, 1.344, -10.22, -31.58, -26.49, -20.78, -16.75, -13.64, -9.995, -3.398, 4.005, 6.876, 14.18,
      21.84, 24.33, 23.82, 15.85, 3.618, -1.101, 0.1962, -23.96, -33.55, -34.75, -32.51, -25.6, -16.81, -12.49, -10.71, -0.3314,
      6.036, 9.63, 12.64, 17.25, 21.34, 25.01, 28.87, 0.8285, 1.678, -1.603, 0.8816, -0.8426, 0.5494, -0.1155, 1.253, -1.495,
      7.661e-15, 1.495, -1.253, 0.1155, -0.5494, 0.8426, -0.8816, 1.603, -1.678, -0.8285, -28.87, -25.01, -21.34, -17.25,
      -12.64, -9.63, -6.036, 0.3314, 10.71, 12.49, 16.81, 25.6, 32.51, 34.75, 33.55, 23.96, -40.87, -35.15, -25.73, -18.0,
      -16.35, -15.56, -6.105, 1.201, 4.904, 8.384, 12.28, 15.47, 18.3, 20.9, 24.19, -1.068, 0.4697, -4.685, 0.5041, -0.0786,
      0.6396, -0.6723, -0.4344, -0.7741, 1.157, 1.223e-13, -1.157, 0.7741, 0.4344, 0.6723, -0.6396, 0.0786, -0.5041, 4.685,
      -0.4697, 1.068, -24.19, -20.9, -18.3, -15.47, -12.28, -8.384, -4.904, -1.201, 6.105, 15.56, 16.35, 18.0, 25.73, 35.15,
      40.87, -26.31, -19.64, -19.89, -20.32, -17.75, -6.168, -1.88, 1.857, 5.065, 7.618, 9.875, 11.93, 13.84, 16.11, 24.93,
      -6.093, 5.58, -1.1, 1.026, -0.2476, -0.4149, 0.4698, 0.6008, 0.8334, -0.9609, 1.206e-13, 0.9609, -0.8334, -0.6008, -0.4698,
      0.4149, 0.2476, -1.026, 1.1, -5.58, 6.093, -24.93, -16.11, -13.84, -11.93, -9.875, -7.618, -5.065, -1.857, 1.88, 6.168,
      17.75, 20.32, 19.89, 19.64, 26.31, -19.47, -21.71, -21.81, -14.72, -7.523, -3.281, -0.5162, 1.543, 3.363, 5.008, 6.529,
      7.961, 9.452, 14.02, -4.563, -0.7808, 7.787, -1.0, 0.1781, -0.02686, 0.4492, -0.3194, -0.6714, -0.3652, 0.313, 6.086e-14,
      -0.313, 0.3652, 0.6714, 0.3194, -0.4492, 0.02686, -0.1781, 1.0, -7.787, 0.7808, 4.563, -14.02, -9.452, -7.961, -6.529,
      -5.008, -3.363, -1.543, 0.5162, 3.281, 7.523, 14.72, 21.81, 21.71, 19.47, -20.23, -20.64, -13.26, -6.729, -3.538, -1.788,
      -0.3579, 0.9599, 2.184, 3.337, 4.434, 5.471, 6.753, 14.65, -2.17, 0.2013, 7.567, -1.555, 0.7415, 0.02675, -0.2656, 0.172,
      0.5603, 0.1732, -0.06812, 2.015e-13, 0.06812, -0.1732, -0.5603, -0.172, 0.2656, -0.02675, -0.7415, 1.555, -7.567, -0.2013,
      2.17, -14.65, -6.753, -5.471, -4.434, -3.337, -2.184, -0.9599, 0.3579, 1.788, 3.538, 6.729, 13.26, 20.64, 20.23, -17.74,
      -11.39, -6.094, -3.401, -2.075, -1.077, -0.1247, 0.7941, 1.68, 2.533, 3.343, 4.08, 5.19, 15.92, -0.8811, -0.6089, 3.795,
      -6.03, 0.3621, 0.3238, -0.1194, 0.03175, -0.3311, -0.1036, 0.01351, 7.116e-14, -0.01351, 0.1036, 0.3311, -0.03175, 0.1194,
      -0.3238, -0.3621, 6.03, -3.795, 0.6089, 0.8811, -15.92, -5.19, -4.08, -3.343, -2.533, -1.68, -0.7941, 0.1247, 1.077,
      2.075, 3.401, 6.094, 11.39, 17.74, -10.89, -5.939, -3.299, -1.968, -1.242, -0.573, 0.1079, 0.79, 1.46, 2.101, 2.683,
      3.157, 4.097, -6.988, 0.4975, -0.4269, -0.2364, 5.504, -1.146, 0.5922, -0.3022, 0.0002932, 0.1543, 0.05847, -0.009878,
      -1.118e-13, 0.009878, -0.05847, -0.1543, -0.0002932, 0.3022, -0.5922, 1.146, -5.504, 0.2364, 0.4269, -0.4975, 6.988,
      -4.097, -3.157, -2.683, -2.101, -1.46, -0.79, -0.1079, 0.573, 1.242, 1.968, 3.299, 5.939, 10.89, -6.587, -3.842, -2.229,
      -1.524, -1.065, -0.5817, -0.06757, 0.4572, 0.9685, 1.435, 1.813, 2.037, 2.665, 15.7, -1.09, 0.2864, -0.519, 1.841, -5.448,
      0.8314, 0.3443, -0.09354, -0.1858, -0.06863, -0.02508, -1.918e-13, 0.02508, 0.06863, 0.1858, 0.09354, -0.3443, -0.8314,
      5.448, -1.841, 0.519, -0.2864, 1.09, -15.7, -2.665, -2.037, -1.813, -1.435, -0.9685, -0.4572, 0.06757, 0.5817, 1.065,
      1.524, 2.229, 3.842, 6.587, -4.478, -2.538, -1.507, -1.101, -0.7815, -0.4157, -0.0168, 0.3876, 0.7647, 1.072, 1.255,
      1.232, 1.439, 12.1, -5.472, -0.154, 0.3381, -0.5952, 2.923, -4.103, -0.7968, 0.6444, 0.4216, 0.1996, 0.1195, -3.03e-13,
      -0.1195, -0.1996, -0.4216, -0.6444, 0.7968, 4.103, -2.923, 0.5952, -0.3381, 0.154, 5.472, -12.1, -1.439, -1.232, -1.255,
      -1.072, -0.7647, -0.3876, 0.0168, 0.4157, 0.7815, 1.101, 1.507, 2.538, 4.478, -3.035, -1.555, -0.8591, -0.6038, -0.3699,
      -0.08795, 0.2197, 0.5196, 0.7721, 0.9262, 0.916, 0.6655, 0.3058, 5.248, -11.79, 2.019, -0.9496, 0.3018, -0.2805, 0.8013,
      3.011, -2.563, -0.5878, -0.4873, -0.2306, -1.565e-13, 0.2306, 0.4873, 0.5878, 2.563, -3.011, -0.8013, 0.2805, -0.3018,
      0.9496, -2.019, 11.79, -5.248, -0.3058, -0.6655, -0.916, -0.9262, -0.7721, -0.5196, -0.2197, 0.08795, 0.3699, 0.6038,
      0.8591, 1.555, 3.035, -2.059, -0.8906, -0.3911, -0.2208, -0.04855, 0.1641, 0.39, 0.5912, 0.7215, 0.7232, 0.5358, 0.2154,
      -0.4689, -0.09749, 13.34, -8.048, 5.648, -1.052, 0.2735, -0.6574, -0.8285, 1.037, 1.008, 0.5498, 0.2797, -1.293e-13,
      -0.2797, -0.5498, -1.008, -1.037, 0.8285, 0.6574, -0.2735, 1.052, -5.648, 8.048, -13.34, 0.09749, 0.4689, -0.2154, -0.5358,
      -0.7232, -0.7215, -0.5912, -0.39, -0.1641, 0.04855, 0.2208, 0.3911, 0.8906, 2.059, -1.433, -0.5104, -0.1332, -0.02034,
      0.09919, 0.2477, 0.3945, 0.4976, 0.5062, 0.3657, 0.08704, -0.00716, -0.1376, -1.041, 5.24, -13.0, -0.3312, 4.146, -1.124,
      0.8639, 0.4755, -0.5789, -0.8791, -0.4901, -0.214, -2.23e-13, 0.214, 0.4901, 0.8791, 0.5789, -0.4755, -0.8639, 1.124,
      -4.146, 0.3312, 13.0, -5.24, 1.041, 0.1376, 0.00716, -0.08704, -0.3657, -0.5062, -0.4976, -0.3945, -0.2477, -0.09919,
      0.02034, 0.1332, 0.5104, 1.433, -0.9904, -0.283, 0.01055, 0.0765, 0.1449, 0.2296, 0.2961, 0.3, 0.1993, 0.04737, -0.07022,
      -0.05217, 0.2508, -0.2014, -0.0002605, 11.09, -7.486, -0.253, 4.745, -0.9697, -0.6805, 0.5163, 0.5697, 0.3197, 0.1547,
      -1.991e-13, -0.1547, -0.3197, -0.5697, -0.5163, 0.6805, 0.9697, -4.745, 0.253, 7.486, -11.09, 0.0002605, 0.2014, -0.2508,
      0.05217, 0.07022, -0.04737, -0.1993, -0.3, -0.2961, -0.2296, -0.1449, -0.0765, -0.01055, 0.283, 0.9904, -0.641, -0.118,
      0.1154, 0.1372, 0.1528, 0.1707, 0.1559, 0.07553, -0.01255, -0.03831, 0.03846, -0.03329, 0.0005116, 0.1308, -0.8817,
      0.3728, 11.84, -1.192, -3.915, 0.7087, 1.223, -0.9028, -0.1163, -0.1978, -0.09708, -1.068e-13, 0.09708, 0.1978, 0.1163,
      0.9028, -1.223, -0.7087, 3.915, 1.192, -11.84, -0.3728, 0.8817, -0.1308, -0.0005116, 0.03329, -0.03846, 0.03831, 0.01255,
      -0.07553, -0.1559, -0.1707, -0.1528, -0.1372, -0.1154, 0.118, 0.641, -0.4199, -0.02819, 0.1628, 0.1406, 0.09935, 0.05375,
      0.008968, -0.03186, -0.003408, 0.003417, -0.006227, 0.02257, -0.06199, 0.01412, 0.3533, -0.4067, -0.8532, 0.9963, 9.017,
      -1.306, -0.2038, 0.3798, 0.04762, 0.0418, 0.0502, 1.824e-13, -0.0502, -0.0418, -0.04762, -0.3798, 0.2038, 1.306, -9.017,
      -0.9963, 0.8532, 0.4067, -0.3533, -0.01412, 0.06199, -0.02257, 0.006227, -0.003417, 0.003408, 0.03186, -0.008968, -0.05375,
      -0.09935, -0.1406, -0.1628, 0.02819, 0.4199, -0.3031, 0.00891, 0.1738, 0.1061, 0.01771, -0.003941, -0.0002461, 0.001885,
      0.001826, -0.00103, 0.003133, -0.004074, 0.01165, -0.01873, 0.01256, -0.006192, 0.05596, -0.1901, 0.1077, -0.4507, 0.8279,
      -0.7288, 0.3317, -0.07398, -0.01805, -5.597e-13, 0.01805, 0.07398, -0.3317, 0.7288, -0.8279, 0.4507, -0.1077, 0.1901,
      -0.05596, 0.006192, -0.01256, 0.01873, -0.01165, 0.004074, -0.003133, 0.00103, -0.001826, -0.001885, 0.0002461, 0.003941,
      -0.01771, -0.1061, -0.1738, -0.00891, 0.3031]
    speed_m_s: [2.422e-06, -4.943e-06, 1.468e-06, -1.149e-07, 1.789e-05, 7.992e-06, 4.165e-06, 8.645e-06, -2.634e-05, 0.0001907,
      -1.396e-06, -4.435e-06, 4.495e-06, 5.957e-06, -6.912e-06, 2.892e-05, -0.0003214, -4.348e-06, 0.0001962, -1.325e-05,
      -5.941e-06, 9.597e-06, -1.394e-06, -8.694e-07, 3.3e-07, -9.263e-06, 3.3e-07, -8.694e-07, -1.394e-06, 9.597e-06, -5.941e-06,
      -1.325e-05, 0.0001962, -4.348e-06, -0.0003214, 2.892e-05, -6.912e-06, 5.957e-06, 4.495e-06, -4.435e-06, -1.396e-06,
      0.0001907, -2.634e-05, 8.645e-06, 4.165e-06, 7.992e-06, 1.789e-05, -1.149e-07, 1.468e-06, -4.943e-06, 2.422e-06, -8.335e-06,
      9.264e-05, 0.0001912, -4.801e-06, -0.0007466, -0.001463, -0.001048, 2.815e-05, -2.172e-05, -1.444e-05, -1.543e-05, 2.245e-05,
      -2.856e-05, 1.484e-05, -9.205e-06, -0.0005979, 9.138e-05, -0.0005698, 3.085e-05, 8.149e-06, -0.0003142, -2.275e-06,
      6.095e-05, -9.031e-05, 0.001797, 0.001365, 0.001797, -9.031e-05, 6.095e-05, -2.275e-06, -0.0003142, 8.149e-06, 3.085e-05,
      -0.0005698, 9.138e-05, -0.0005979, -9.205e-06, 1.484e-05, -2.856e-05, 2.245e-05, -1.543e-05, -1.444e-05, -2.172e-05,
      2.815e-05, -0.001048, -0.001463, -0.0007466, -4.801e-06, 0.0001912, 9.264e-05, -8.335e-06, 0.0005188, -0.0002821, -0.0009502,
      -0.001037, -1.105e-05, 0.0006875, 7.281e-05, -6.757e-05, 1.886e-05, 3.332e-05, -8.356e-06, 1.364e-06, -1.471e-05, 2.845e-05,
      -5.032e-05, 0.000478, -3.011e-05, 0.0002743, -2.204e-05, -2.231e-06, 0.0001611, -0.0002131, -9.993e-05, -1.683e-05,
      -2.308e-05, -8.489e-05, -2.308e-05, -1.683e-05, -9.993e-05, -0.0002131, 0.0001611, -2.231e-06, -2.204e-05, 0.0002743,
      -3.011e-05, 0.000478, -5.032e-05, 2.845e-05, -1.471e-05, 1.364e-06, -8.356e-06, 3.332e-05, 1.886e-05, -6.757e-05, 7.281e-05,
      0.0006875, -1.105e-05, -0.001037, -0.0009502, -0.0002821, 0.0005188, -0.0005595, -0.00173, -2.851e-05, 0.001051, 0.00106,
      1.316e-05, 9.073e-06, 1.801e-05, -1.568e-05, -1.18e-05, -6.223e-06, 2.02e-05, -1.11e-05, 2.199e-05, -2.699e-05, 0.0003757,
      -0.0002771, 0.0002615, -0.0001015, 1.245e-06, 2.677e-05, 0.0001318, 0.000172, 0.0003138, -7.756e-05, 1.59e-05, -7.756e-05,
      0.0003138, 0.000172, 0.0001318, 2.677e-05, 1.245e-06, -0.0001015, 0.0002615, -0.0002771, 0.0003757, -2.699e-05, 2.199e-05,
      -1.11e-05, 2.02e-05, -6.223e-06, -1.18e-05, -1.568e-05, 1.801e-05, 9.073e-06, 1.316e-05, 0.00106, 0.001051, -2.851e-05,
      -0.00173, -0.0005595, -2.167e-05, 5.276e-05, 0.0007983, 0.0003153, -6.621e-06, -3.606e-05, -3.0e-05, -4.154e-06, 4.25e-06,
      1.161e-05, -7.823e-06, 1.092e-05, -2.548e-05, 0.0001093, -0.0005551, 0.0001059, -0.0001817, 0.0001581, -3.049e-06, -2.526e-05,
      -9.783e-05, -1.893e-05, -6.883e-06, 3.155e-05, 0.0002181, 0.0002864, 0.0002181, 3.155e-05, -6.883e-06, -1.893e-05, -9.783e-05,
      -2.526e-05, -3.049e-06, 0.0001581, -0.0001817, 0.0001059, -0.0005551, 0.0001093, -2.548e-05, 1.092e-05, -7.823e-06,
      1.161e-05, 4.25e-06, -4.154e-06, -3.0e-05, -3.606e-05, -6.621e-06, 0.0003153, 0.0007983, 5.276e-05, -2.167e-05, 0.0004227,
      0.0003917, 8.219e-06, -0.0001801, -7.145e-05, 2.879e-05, 2.547e-05, 3.257e-06, -2.31e-06, -4.41e-06, 3.362e-07, 7.529e-06,
      -2.332e-05, 0.0004555, -0.0008734, 2.491e-05, -3.458e-05, 1.599e-05, 1.241e-05, 2.39e-05, -1.129e-05, 7.682e-06, -1.794e-05,
      -4.375e-05, -1.978e-05, -9.718e-06, -1.978e-05, -4.375e-05, -1.794e-05, 7.682e-06, -1.129e-05, 2.39e-05, 1.241e-05,
      1.599e-05, -3.458e-05, 2.491e-05, -0.0008734, 0.0004555, -2.332e-05, 7.529e-06, 3.362e-07, -4.41e-06, -2.31e-06, 3.257e-06,
      2.547e-05, 2.879e-05, -7.145e-05, -0.0001801, 8.219e-06, 0.0003917, 0.0004227, 1.942e-05, -3.225e-05, -7.908e-05, -4.723e-06,
      3.237e-05, -6.714e-06, -1.385e-05, -4.624e-06, 5.043e-06, -5.83e-06, 1.537e-05, -2.89e-05, 2.698e-05, 0.001113, -0.0008423,
      1.386e-05, -6.311e-06, 2.535e-05, -4.437e-05, 9.506e-06, 7.334e-05, -2.176e-05, -3.41e-06, 1.748e-06, -7.846e-06, -1.529e-05,
      -7.846e-06, 1.748e-06, -3.41e-06, -2.176e-05, 7.334e-05, 9.506e-06, -4.437e-05, 2.535e-05, -6.311e-06, 1.386e-05, -0.0008423,
      0.001113, 2.698e-05, -2.89e-05, 1.537e-05, -5.83e-06, 5.043e-06, -4.624e-06, -1.385e-05, -6.714e-06, 3.237e-05, -4.723e-06,
      -7.908e-05, -3.225e-05, 1.942e-05, -2.766e-05, -1.137e-05, 2.238e-05, 1.102e-05, -4.964e-06, -3.62e-06, 5.998e-06, 9.081e-08,
      4.724e-06, -1.051e-05, 1.87e-05, -6.055e-05, 0.0001133, -0.002404, -0.0007518, 4.446e-05, -1.162e-06, -2.696e-05, 2.257e-05,
      2.28e-06, -2.584e-05, 3.024e-05, 2.532e-05, 5.733e-06, 3.356e-07, 4.545e-06, 3.356e-07, 5.733e-06, 2.532e-05, 3.024e-05,
      -2.584e-05, 2.28e-06, 2.257e-05, -2.696e-05, -1.162e-06, 4.446e-05, -0.0007518, -0.002404, 0.0001133, -6.055e-05, 1.87e-05,
      -1.051e-05, 4.724e-06, 9.081e-08, 5.998e-06, -3.62e-06, -4.964e-06, 1.102e-05, 2.238e-05, -1.137e-05, -2.766e-05, 1.325e-05,
      -2.608e-06, -1.678e-06, 5.383e-07, -1.067e-06, 1.414e-06, 1.007e-06, -2.868e-06, 4.808e-06, -9.108e-06, 1.833e-05, -6.957e-05,
      4.178e-05, 0.00181, -0.001089, -8.977e-06, 4.134e-05, 2.639e-06, -0.0001863, -8.207e-06, 2.648e-05, -7.405e-06, -1.548e-05,
      2.403e-06, 2.223e-05, 2.998e-05, 2.223e-05, 2.403e-06, -1.548e-05, -7.405e-06, 2.648e-05, -8.207e-06, -0.0001863, 2.639e-06,
      4.134e-05, -8.977e-06, -0.001089, 0.00181, 4.178e-05, -6.957e-05, 1.833e-05, -9.108e-06, 4.808e-06, -2.868e-06, 1.007e-06,
      1.414e-06, -1.067e-06, 5.383e-07, -1.678e-06, -2.608e-06, 1.325e-05, 3.124e-06, -1.184e-05, 3.393e-06, 3.822e-06, -5.547e-07,
      -1.689e-07, -3.159e-07, -1.444e-06, 2.705e-06, -6.349e-06, 1.216e-05, -2.1e-05, -5.176e-07, 0.001371, -0.002119, -0.0007548,
      1.539e-05, 3.065e-05, 0.0002797, -0.0003864, -0.0001357, -9.471e-06, 1.43e-05, 5.64e-06, -3.667e-06, -1.799e-05, -3.667e-06,
      5.64e-06, 1.43e-05, -9.471e-06, -0.0001357, -0.0003864, 0.0002797, 3.065e-05, 1.539e-05, -0.0007548, -0.002119, 0.001371,
      -5.176e-07, -2.1e-05, 1.216e-05, -6.349e-06, 2.705e-06, -1.444e-06, -3.159e-07, -1.689e-07, -5.547e-07, 3.822e-06, 3.393e-06,
      -1.184e-05, 3.124e-06, 3.322e-06, -1.183e-05, 9.963e-06, 3.457e-06, -4.593e-07, 1.346e-06, 1.233e-06, 1.053e-06, 1.351e-06,
      8.139e-07, -1.542e-06, 1.213e-05, -2.649e-05, 0.0006248, -0.0009062, 1.165e-05, -0.00109, -0.0002816, 0.0001591, 0.000461,
      0.0007258, -0.000947, -0.0009873, -0.001158, -0.001302, -0.001339, -0.001302, -0.001158, -0.0009873, -0.000947, 0.0007258,
      0.000461, 0.0001591, -0.0002816, -0.00109, 1.165e-05, -0.0009062, 0.0006248, -2.649e-05, 1.213e-05, -1.542e-06, 8.139e-07,
      1.351e-06, 1.053e-06, 1.233e-06, 1.346e-06, -4.593e-07, 3.457e-06, 9.963e-06, -1.183e-05, 3.322e-06, 3.403e-06, -1.566e-05,
      7.087e-06, -1.279e-06, -2.856e-06, -1.43e-06, -2.225e-06, -1.469e-06, -3.102e-06, 1.544e-06, -9.419e-06, 1.252e-05,
      -2.489e-05, 5.214e-05, 0.0007918, -0.0009834, 0.001086, -0.002215, -0.0007987, -1.462e-05, 0.0001466, 0.000226, 0.0003339,
      0.000485, 0.0006084, 0.0006599, 0.0006084, 0.000485, 0.0003339, 0.000226, 0.0001466, -1.462e-05, -0.0007987, -0.002215,
      0.001086, -0.0009834, 0.0007918, 5.214e-05, -2.489e-05, 1.252e-05, -9.419e-06, 1.544e-06, -3.102e-06, -1.469e-06, -2.225e-06,
      -1.43e-06, -2.856e-06, -1.279e-06, 7.087e-06, -1.566e-05, 3.403e-06, 6.215e-06, -1.031e-05, 1.516e-05, 3.428e-06, 2.465e-06,
      3.732e-06, 2.974e-06, 3.776e-06, 2.021e-06, 5.05e-06, -2.604e-07, 6.029e-06, 5.759e-06, -4.614e-05, 1.026e-05, 0.001332,
      -2.611e-05, 0.001055, -0.003881, -0.001656, -0.000362, 1.363e-05, 9.814e-06, -1.114e-05, 5.762e-06, 5.687e-06, 5.762e-06,
      -1.114e-05, 9.814e-06, 1.363e-05, -0.000362, -0.001656, -0.003881, 0.001055, -2.611e-05, 0.001332, 1.026e-05, -4.614e-05,
      5.759e-06, 6.029e-06, -2.604e-07, 5.05e-06, 2.021e-06, 3.776e-06, 2.974e-06, 3.732e-06, 2.465e-06, 3.428e-06, 1.516e-05,
      -1.031e-05, 6.215e-06, 2.565e-06, -2.241e-05, 1.009e-05, -2.993e-06, -3.413e-06, -2.732e-06, -2.963e-06, -2.49e-06,
      -2.581e-06, -2.744e-06, -8.056e-07, -6.851e-06, 4.347e-06, 1.596e-05, -2.076e-05, -0.0005957, 0.002794, 7.428e-05, 0.0009294,
      -0.004561, -0.002168, -0.0006415, -1.859e-05, 1.803e-05, -9.513e-06, -4.983e-06, -9.513e-06, 1.803e-05, -1.859e-05,
      -0.0006415, -0.002168, -0.004561, 0.0009294, 7.428e-05, 0.002794, -0.0005957, -2.076e-05, 1.596e-05, 4.347e-06, -6.851e-06,
      -8.056e-07, -2.744e-06, -2.581e-06, -2.49e-06, -2.963e-06, -2.732e-06, -3.413e-06, -2.993e-06, 1.009e-05, -2.241e-05,
      2.565e-06, -6.386e-06, -2.27e-05, 4.844e-06, -9.621e-06, -8.009e-06, -6.571e-06, -7.728e-06, -7.586e-06, -7.055e-06,
      -9.188e-06, -5.464e-06, -1.038e-05, -8.173e-06, -1.872e-05, 2.279e-05, -0.000208, -0.001773, 0.002573, 0.001314, 0.00185,
      0.003978, -0.003508, -0.00211, -0.001677, -0.001549, -0.001499, -0.001549, -0.001677, -0.00211, -0.003508, 0.003978,
      0.00185, 0.001314, 0.002573, -0.001773, -0.000208, 2.279e-05, -1.872e-05, -8.173e-06, -1.038e-05, -5.464e-06, -9.188e-06,
      -7.055e-06, -7.586e-06, -7.728e-06, -6.571e-06, -8.009e-06, -9.621e-06, 4.844e-06, -2.27e-05, -6.386e-06, 2.408e-05,
      -6.719e-06, 3.38e-05, 1.75e-05, 1.159e-05, 1.423e-05, 1.396e-05, 1.385e-05, 1.427e-05, 1.318e-05, 1.478e-05, 9.683e-06,
      2.477e-05, -6.965e-06, 2.964e-05, 0.0003115, -2.55e-05, -0.001917, -0.004656, 0.00331, 0.001899, 0.002924, 0.004913,
      0.006403, 0.007266, 0.007625, 0.007266, 0.006403, 0.004913, 0.002924, 0.001899, 0.00331, -0.004656, -0.001917, -2.55e-05,
      0.0003115, 2.964e-05, -6.965e-06, 2.477e-05, 9.683e-06, 1.478e-05, 1.318e-05, 1.427e-05, 1.385e-05, 1.396e-05, 1.423e-05,
      1.159e-05, 1.75e-05, 3.38e-05, -6.719e-06, 2.408e-05, -8.341e-07, -3.043e-05, 1.237e-05, -5.784e-06, -6.163e-06, -4.729e-06,
      -5.274e-06, -4.873e-06, -4.959e-06, -4.813e-06, -5.026e-06, -4.503e-06, -5.806e-06, -2.776e-06, -8.047e-06, -6.102e-07,
      -6.892e-06, 1.543e-05, 2.717e-06, -0.001308, -0.005762, 0.0008657, -0.0001979, 2.592e-05, -0.001037, -2.829e-06, -0.001037,
      2.592e-05, -0.0001979, 0.0008657, -0.005762, -0.001308, 2.717e-06, 1.543e-05, -6.892e-06, -6.102e-07, -8.047e-06, -2.776e-06,
      -5.806e-06, -4.503e-06, -5.026e-06, -4.813e-06, -4.959e-06, -4.873e-06, -5.274e-06, -4.729e-06, -6.163e-06, -5.784e-06,
      1.237e-05, -3.043e-05, -8.341e-07]
