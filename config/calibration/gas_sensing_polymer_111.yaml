# Calibration table of the turning-radius lookup: robot gas_sensing, substrate polymer, 111 Hz square. Written by `calibrate` (docs/calibration.md).
format: footpad_robot/calibration_table/1
robot: gas_sensing
substrate: polymer
frequency_hz: 111.0
waveform: square
min_speed_m_s: 0.0006
provenance:
  command: calibrate --robot gas_sensing --substrate polymer --freq 111 --seconds 6 --jobs 1 --out config/calibration/gas_sensing_polymer_111.yaml
  vpp: [100.0, 125.0, 150.0, 175.0, 200.0, 225.0, 250.0, 275.0, 300.0, 325.0, 350.0, 375.0, 400.0, 425.0, 450.0, 475.0, 500.0]
  bias_v: [-250.0, -225.0, -200.0, -175.0, -150.0, -125.0, -100.0, -75.0, -50.0, -25.0, 0.0, 25.0, 50.0, 75.0, 100.0, 125.0,
    150.0, 175.0, 200.0, 225.0, 250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 1
  run_time_s: 28.1
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.000937694, curvature_1_m: 97.7723, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -225.0, speed_m_s: 0.00202213, curvature_1_m: 66.1193, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.00331188, curvature_1_m: 40.2075, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -175.0, speed_m_s: 0.00515232, curvature_1_m: 43.4819, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.0118516, curvature_1_m: 55.4413, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -125.0, speed_m_s: 0.0122569, curvature_1_m: 68.4245, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0103181, curvature_1_m: 79.1466, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -75.0, speed_m_s: 0.011901, curvature_1_m: 37.9813, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.00861386, curvature_1_m: 36.8551, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -25.0, speed_m_s: 0.00594559, curvature_1_m: 37.8096, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.00545589, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 25.0, speed_m_s: 0.00594559, curvature_1_m: -37.8096, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.00861386, curvature_1_m: -36.8551, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 75.0, speed_m_s: 0.011901, curvature_1_m: -37.9813, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0103181, curvature_1_m: -79.1466, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 125.0, speed_m_s: 0.0122569, curvature_1_m: -68.4245, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.0118516, curvature_1_m: -55.4413, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 175.0, speed_m_s: 0.00515232, curvature_1_m: -43.4819, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.00331188, curvature_1_m: -40.2075, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 225.0, speed_m_s: 0.00202213, curvature_1_m: -66.1193, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.000937694, curvature_1_m: -97.7723, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.00299211, curvature_1_m: 57.9245, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -225.0, speed_m_s: 0.00441932, curvature_1_m: 39.0577, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00609569, curvature_1_m: 49.7517, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -175.0, speed_m_s: 0.0138715, curvature_1_m: 59.0246, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0156857, curvature_1_m: 75.5622, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -125.0, speed_m_s: 0.0145243, curvature_1_m: 85.358, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0132712, curvature_1_m: 70.6289, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -75.0, speed_m_s: 0.0132014, curvature_1_m: 41.4934, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.00975702, curvature_1_m: 37.7992, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -25.0, speed_m_s: 0.00751559, curvature_1_m: 33.0326, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.0084672, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 25.0, speed_m_s: 0.00751559, curvature_1_m: -33.0326, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.00975702, curvature_1_m: -37.7992, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 75.0, speed_m_s: 0.0132014, curvature_1_m: -41.4934, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0132712, curvature_1_m: -70.6289, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 125.0, speed_m_s: 0.0145243, curvature_1_m: -85.358, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0156857, curvature_1_m: -75.5622, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 175.0, speed_m_s: 0.0138715, curvature_1_m: -59.0246, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00609569, curvature_1_m: -49.7517, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 225.0, speed_m_s: 0.00441932, curvature_1_m: -39.0577, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.00299211, curvature_1_m: -57.9245, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00547427, curvature_1_m: 39.9643, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -225.0, speed_m_s: 0.00639921, curvature_1_m: 55.2803, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.014457, curvature_1_m: 64.3405, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -175.0, speed_m_s: 0.0183557, curvature_1_m: 80.229, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0188462, curvature_1_m: 89.5559, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -125.0, speed_m_s: 0.0168342, curvature_1_m: 96.4718, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0156585, curvature_1_m: 63.762, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -75.0, speed_m_s: 0.0140819, curvature_1_m: 46.4747, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0111949, curvature_1_m: 37.1723, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -25.0, speed_m_s: 0.00920014, curvature_1_m: 29.2837, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0114324, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 25.0, speed_m_s: 0.00920014, curvature_1_m: -29.2837, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0111949, curvature_1_m: -37.1723, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 75.0, speed_m_s: 0.0140819, curvature_1_m: -46.4747, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0156585, curvature_1_m: -63.762, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 125.0, speed_m_s: 0.0168342, curvature_1_m: -96.4718, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0188462, curvature_1_m: -89.5559, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 175.0, speed_m_s: 0.0183557, curvature_1_m: -80.229, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.014457, curvature_1_m: -64.3405, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 225.0, speed_m_s: 0.00639921, curvature_1_m: -55.2803, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00547427, curvature_1_m: -39.9643, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00652316, curvature_1_m: 60.2442, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -225.0, speed_m_s: 0.0139768, curvature_1_m: 70.4056, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0195593, curvature_1_m: 80.9385, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -175.0, speed_m_s: 0.0224782, curvature_1_m: 92.3668, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0220096, curvature_1_m: 98.4572, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -125.0, speed_m_s: 0.0193513, curvature_1_m: 102.838, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0173831, curvature_1_m: 66.2687, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -75.0, speed_m_s: 0.0150975, curvature_1_m: 50.6209, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0129979, curvature_1_m: 42.2002, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -25.0, speed_m_s: 0.0110271, curvature_1_m: 26.5981, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0104165, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 25.0, speed_m_s: 0.0110271, curvature_1_m: -26.5981, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0129979, curvature_1_m: -42.2002, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 75.0, speed_m_s: 0.0150975, curvature_1_m: -50.6209, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0173831, curvature_1_m: -66.2687, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 125.0, speed_m_s: 0.0193513, curvature_1_m: -102.838, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0220096, curvature_1_m: -98.4572, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 175.0, speed_m_s: 0.0224782, curvature_1_m: -92.3668, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0195593, curvature_1_m: -80.9385, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 225.0, speed_m_s: 0.0139768, curvature_1_m: -70.4056, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00652316, curvature_1_m: -60.2442, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.0121529, curvature_1_m: 78.6115, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -225.0, speed_m_s: 0.0202471, curvature_1_m: 77.9435, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.024256, curvature_1_m: 94.2143, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -175.0, speed_m_s: 0.0266579, curvature_1_m: 99.6532, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0253319, curvature_1_m: 103.671, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -125.0, speed_m_s: 0.0213648, curvature_1_m: 85.2838, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0192088, curvature_1_m: 66.4645, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -75.0, speed_m_s: 0.0170456, curvature_1_m: 50.0885, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0141348, curvature_1_m: 43.5097, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -25.0, speed_m_s: 0.0131677, curvature_1_m: 29.0656, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0131833, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 25.0, speed_m_s: 0.0131677, curvature_1_m: -29.0656, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0141348, curvature_1_m: -43.5097, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 75.0, speed_m_s: 0.0170456, curvature_1_m: -50.0885, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0192088, curvature_1_m: -66.4645, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 125.0, speed_m_s: 0.0213648, curvature_1_m: -85.2838, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0253319, curvature_1_m: -103.671, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 175.0, speed_m_s: 0.0266579, curvature_1_m: -99.6532, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.024256, curvature_1_m: -94.2143, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 225.0, speed_m_s: 0.0202471, curvature_1_m: -77.9435, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.0121529, curvature_1_m: -78.6115, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.0188729, curvature_1_m: 84.6183, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -225.0, speed_m_s: 0.0246249, curvature_1_m: 90.1253, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0294493, curvature_1_m: 100.518, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -175.0, speed_m_s: 0.030873, curvature_1_m: 104.079, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0288261, curvature_1_m: 106.678, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -125.0, speed_m_s: 0.0231192, curvature_1_m: 75.4399, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0210554, curvature_1_m: 65.4349, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -75.0, speed_m_s: 0.0191614, curvature_1_m: 47.8104, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0157734, curvature_1_m: 42.8645, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -25.0, speed_m_s: 0.0145823, curvature_1_m: 27.2863, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0143897, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 25.0, speed_m_s: 0.0145823, curvature_1_m: -27.2863, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0157734, curvature_1_m: -42.8645, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 75.0, speed_m_s: 0.0191614, curvature_1_m: -47.8104, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0210554, curvature_1_m: -65.4349, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 125.0, speed_m_s: 0.0231192, curvature_1_m: -75.4399, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0288261, curvature_1_m: -106.678, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 175.0, speed_m_s: 0.030873, curvature_1_m: -104.079, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0294493, curvature_1_m: -100.518, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 225.0, speed_m_s: 0.0246249, curvature_1_m: -90.1253, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.0188729, curvature_1_m: -84.6183, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0240028, curvature_1_m: 90.7893, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -225.0, speed_m_s: 0.0292809, curvature_1_m: 99.6236, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0346078, curvature_1_m: 104.203, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -175.0, speed_m_s: 0.0352037, curvature_1_m: 106.684, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0324492, curvature_1_m: 108.434, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -125.0, speed_m_s: 0.0250507, curvature_1_m: 75.0988, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.02297, curvature_1_m: 63.4251, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -75.0, speed_m_s: 0.0210878, curvature_1_m: 44.2656, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0184068, curvature_1_m: 39.2754, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -25.0, speed_m_s: 0.0164345, curvature_1_m: 24.301, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0160111, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 25.0, speed_m_s: 0.0164345, curvature_1_m: -24.301, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0184068, curvature_1_m: -39.2754, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 75.0, speed_m_s: 0.0210878, curvature_1_m: -44.2656, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.02297, curvature_1_m: -63.4251, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 125.0, speed_m_s: 0.0250507, curvature_1_m: -75.0988, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0324492, curvature_1_m: -108.434, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 175.0, speed_m_s: 0.0352037, curvature_1_m: -106.684, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0346078, curvature_1_m: -104.203, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 225.0, speed_m_s: 0.0292809, curvature_1_m: -99.6236, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0240028, curvature_1_m: -90.7893, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0290794, curvature_1_m: 94.3345, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -225.0, speed_m_s: 0.034631, curvature_1_m: 103.97, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0397398, curvature_1_m: 106.452, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -175.0, speed_m_s: 0.0396002, curvature_1_m: 108.259, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0361863, curvature_1_m: 109.391, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -125.0, speed_m_s: 0.027189, curvature_1_m: 73.5793, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0249719, curvature_1_m: 60.832, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -75.0, speed_m_s: 0.0231181, curvature_1_m: 40.218, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0209323, curvature_1_m: 35.0808, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -25.0, speed_m_s: 0.0195134, curvature_1_m: 20.5272, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0194299, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 25.0, speed_m_s: 0.0195134, curvature_1_m: -20.5272, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0209323, curvature_1_m: -35.0808, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 75.0, speed_m_s: 0.0231181, curvature_1_m: -40.218, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0249719, curvature_1_m: -60.832, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 125.0, speed_m_s: 0.027189, curvature_1_m: -73.5793, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0361863, curvature_1_m: -109.391, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 175.0, speed_m_s: 0.0396002, curvature_1_m: -108.259, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0397398, curvature_1_m: -106.452, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 225.0, speed_m_s: 0.034631, curvature_1_m: -103.97, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0290794, curvature_1_m: -94.3345, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0337761, curvature_1_m: 98.6014, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -225.0, speed_m_s: 0.0403101, curvature_1_m: 106.177, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0448034, curvature_1_m: 107.966, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -175.0, speed_m_s: 0.0440453, curvature_1_m: 109.203, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0400737, curvature_1_m: 109.679, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -125.0, speed_m_s: 0.0295767, curvature_1_m: 71.2094, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.027184, curvature_1_m: 57.6571, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -75.0, speed_m_s: 0.0253479, curvature_1_m: 35.8689, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0232546, curvature_1_m: 30.1291, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -25.0, speed_m_s: 0.0227584, curvature_1_m: 16.6845, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0233277, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 25.0, speed_m_s: 0.0227584, curvature_1_m: -16.6845, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0232546, curvature_1_m: -30.1291, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 75.0, speed_m_s: 0.0253479, curvature_1_m: -35.8689, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.027184, curvature_1_m: -57.6571, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 125.0, speed_m_s: 0.0295767, curvature_1_m: -71.2094, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0400737, curvature_1_m: -109.679, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 175.0, speed_m_s: 0.0440453, curvature_1_m: -109.203, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0448034, curvature_1_m: -107.966, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 225.0, speed_m_s: 0.0403101, curvature_1_m: -106.177, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0337761, curvature_1_m: -98.6014, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0384902, curvature_1_m: 101.619, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -225.0, speed_m_s: 0.0459818, curvature_1_m: 107.552, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0498859, curvature_1_m: 108.844, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -175.0, speed_m_s: 0.0485961, curvature_1_m: 109.632, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0440941, curvature_1_m: 109.549, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -125.0, speed_m_s: 0.0322819, curvature_1_m: 68.5566, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0297108, curvature_1_m: 53.9755, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -75.0, speed_m_s: 0.0277679, curvature_1_m: 31.4457, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0261717, curvature_1_m: 24.703, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -25.0, speed_m_s: 0.0259716, curvature_1_m: 13.0826, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0262525, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 25.0, speed_m_s: 0.0259716, curvature_1_m: -13.0826, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0261717, curvature_1_m: -24.703, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 75.0, speed_m_s: 0.0277679, curvature_1_m: -31.4457, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0297108, curvature_1_m: -53.9755, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 125.0, speed_m_s: 0.0322819, curvature_1_m: -68.5566, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0440941, curvature_1_m: -109.549, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 175.0, speed_m_s: 0.0485961, curvature_1_m: -109.632, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0498859, curvature_1_m: -108.844, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 225.0, speed_m_s: 0.0459818, curvature_1_m: -107.552, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0384902, curvature_1_m: -101.619, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0432428, curvature_1_m: 103.793, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -225.0, speed_m_s: 0.05145, curvature_1_m: 108.475, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0548944, curvature_1_m: 109.4, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -175.0, speed_m_s: 0.0531631, curvature_1_m: 109.755, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0481937, curvature_1_m: 109.165, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -125.0, speed_m_s: 0.0353386, curvature_1_m: 65.8817, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0325154, curvature_1_m: 50.3111, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -75.0, speed_m_s: 0.0304819, curvature_1_m: 26.8891, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0296551, curvature_1_m: 19.5045, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -25.0, speed_m_s: 0.0292922, curvature_1_m: 10.1561, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0292463, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 25.0, speed_m_s: 0.0292922, curvature_1_m: -10.1561, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0296551, curvature_1_m: -19.5045, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 75.0, speed_m_s: 0.0304819, curvature_1_m: -26.8891, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0325154, curvature_1_m: -50.3111, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 125.0, speed_m_s: 0.0353386, curvature_1_m: -65.8817, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0481937, curvature_1_m: -109.165, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 175.0, speed_m_s: 0.0531631, curvature_1_m: -109.755, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0548944, curvature_1_m: -109.4, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 225.0, speed_m_s: 0.05145, curvature_1_m: -108.475, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0432428, curvature_1_m: -103.793, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0480483, curvature_1_m: 105.308, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -225.0, speed_m_s: 0.0568433, curvature_1_m: 108.932, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0599154, curvature_1_m: 109.61, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -175.0, speed_m_s: 0.0576802, curvature_1_m: 109.741, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0523935, curvature_1_m: 108.563, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -125.0, speed_m_s: 0.0391829, curvature_1_m: 62.5656, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0355734, curvature_1_m: 46.7057, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -75.0, speed_m_s: 0.0349955, curvature_1_m: 38.2065, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.0330859, curvature_1_m: 15.4389, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -25.0, speed_m_s: 0.0325231, curvature_1_m: 8.15873, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.0323879, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 25.0, speed_m_s: 0.0325231, curvature_1_m: -8.15873, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.0330859, curvature_1_m: -15.4389, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 75.0, speed_m_s: 0.0349955, curvature_1_m: -38.2065, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0355734, curvature_1_m: -46.7057, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 125.0, speed_m_s: 0.0391829, curvature_1_m: -62.5656, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0523935, curvature_1_m: -108.563, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 175.0, speed_m_s: 0.0576802, curvature_1_m: -109.741, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0599154, curvature_1_m: -109.61, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 225.0, speed_m_s: 0.0568433, curvature_1_m: -108.932, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0480483, curvature_1_m: -105.308, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0528154, curvature_1_m: 106.352, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -225.0, speed_m_s: 0.0620865, curvature_1_m: 109.289, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0648749, curvature_1_m: 109.68, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -175.0, speed_m_s: 0.0622745, curvature_1_m: 109.496, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0566568, curvature_1_m: 107.809, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -125.0, speed_m_s: 0.0470361, curvature_1_m: 67.0711, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0389354, curvature_1_m: 43.1937, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -75.0, speed_m_s: 0.0389457, curvature_1_m: 34.2485, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.0361358, curvature_1_m: 12.5761, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -25.0, speed_m_s: 0.0357797, curvature_1_m: 6.66369, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.0356064, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 25.0, speed_m_s: 0.0357797, curvature_1_m: -6.66369, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.0361358, curvature_1_m: -12.5761, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 75.0, speed_m_s: 0.0389457, curvature_1_m: -34.2485, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0389354, curvature_1_m: -43.1937, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 125.0, speed_m_s: 0.0470361, curvature_1_m: -67.0711, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0566568, curvature_1_m: -107.809, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 175.0, speed_m_s: 0.0622745, curvature_1_m: -109.496, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0648749, curvature_1_m: -109.68, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 225.0, speed_m_s: 0.0620865, curvature_1_m: -109.289, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0528154, curvature_1_m: -106.352, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0575045, curvature_1_m: 107.001, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -225.0, speed_m_s: 0.067173, curvature_1_m: 109.34, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0696534, curvature_1_m: 109.653, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -175.0, speed_m_s: 0.0668697, curvature_1_m: 109.068, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0610104, curvature_1_m: 106.903, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -125.0, speed_m_s: 0.0544559, curvature_1_m: 101.644, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.042784, curvature_1_m: 39.4604, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -75.0, speed_m_s: 0.0434657, curvature_1_m: 30.7177, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.0442238, curvature_1_m: 20.8047, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -25.0, speed_m_s: 0.0454334, curvature_1_m: 10.3916, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.0388881, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 25.0, speed_m_s: 0.0454334, curvature_1_m: -10.3916, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.0442238, curvature_1_m: -20.8047, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 75.0, speed_m_s: 0.0434657, curvature_1_m: -30.7177, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.042784, curvature_1_m: -39.4604, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 125.0, speed_m_s: 0.0544559, curvature_1_m: -101.644, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0610104, curvature_1_m: -106.903, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 175.0, speed_m_s: 0.0668697, curvature_1_m: -109.068, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0696534, curvature_1_m: -109.653, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 225.0, speed_m_s: 0.067173, curvature_1_m: -109.34, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0575045, curvature_1_m: -107.001, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0620615, curvature_1_m: 107.381, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -225.0, speed_m_s: 0.0720378, curvature_1_m: 109.465, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0744345, curvature_1_m: 109.439, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -175.0, speed_m_s: 0.0714585, curvature_1_m: 108.537, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0654782, curvature_1_m: 105.817, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -125.0, speed_m_s: 0.0588017, curvature_1_m: 99.8569, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.0556938, curvature_1_m: 45.4147, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -75.0, speed_m_s: 0.0489453, curvature_1_m: 27.6362, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.0503637, curvature_1_m: 18.1884, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -25.0, speed_m_s: 0.0515747, curvature_1_m: 9.30997, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.0522418, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 25.0, speed_m_s: 0.0515747, curvature_1_m: -9.30997, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.0503637, curvature_1_m: -18.1884, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 75.0, speed_m_s: 0.0489453, curvature_1_m: -27.6362, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.0556938, curvature_1_m: -45.4147, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 125.0, speed_m_s: 0.0588017, curvature_1_m: -99.8569, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0654782, curvature_1_m: -105.817, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 175.0, speed_m_s: 0.0714585, curvature_1_m: -108.537, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0744345, curvature_1_m: -109.439, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 225.0, speed_m_s: 0.0720378, curvature_1_m: -109.465, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0620615, curvature_1_m: -107.381, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0664607, curvature_1_m: 107.556, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -225.0, speed_m_s: 0.0767523, curvature_1_m: 109.338, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0791044, curvature_1_m: 109.135, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -175.0, speed_m_s: 0.0760982, curvature_1_m: 107.796, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0698835, curvature_1_m: 104.756, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -125.0, speed_m_s: 0.0632426, curvature_1_m: 98.0584, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.0624817, curvature_1_m: 42.5163, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -75.0, speed_m_s: 0.0548316, curvature_1_m: 24.9966, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.0565774, curvature_1_m: 16.4328, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -25.0, speed_m_s: 0.0577976, curvature_1_m: 8.45175, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.0584835, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 25.0, speed_m_s: 0.0577976, curvature_1_m: -8.45175, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.0565774, curvature_1_m: -16.4328, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 75.0, speed_m_s: 0.0548316, curvature_1_m: -24.9966, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.0624817, curvature_1_m: -42.5163, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 125.0, speed_m_s: 0.0632426, curvature_1_m: -98.0584, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0698835, curvature_1_m: -104.756, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 175.0, speed_m_s: 0.0760982, curvature_1_m: -107.796, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0791044, curvature_1_m: -109.135, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 225.0, speed_m_s: 0.0767523, curvature_1_m: -109.338, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0664607, curvature_1_m: -107.556, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0706892, curvature_1_m: 107.563, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -225.0, speed_m_s: 0.0813501, curvature_1_m: 109.203, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0836556, curvature_1_m: 108.765, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -175.0, speed_m_s: 0.0805624, curvature_1_m: 107.155, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0744264, curvature_1_m: 103.483, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -125.0, speed_m_s: 0.0678067, curvature_1_m: 96.1321, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.0633744, curvature_1_m: 82.9049, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -75.0, speed_m_s: 0.0714276, curvature_1_m: 29.9162, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.062924, curvature_1_m: 15.0194, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -25.0, speed_m_s: 0.0641529, curvature_1_m: 7.74219, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.0648009, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 25.0, speed_m_s: 0.0641529, curvature_1_m: -7.74219, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.062924, curvature_1_m: -15.0194, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 75.0, speed_m_s: 0.0714276, curvature_1_m: -29.9162, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.0633744, curvature_1_m: -82.9049, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 125.0, speed_m_s: 0.0678067, curvature_1_m: -96.1321, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0744264, curvature_1_m: -103.483, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 175.0, speed_m_s: 0.0805624, curvature_1_m: -107.155, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0836521, curvature_1_m: -108.773, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 225.0, speed_m_s: 0.0813233, curvature_1_m: -109.204, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0706892, curvature_1_m: -107.563, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 11.4172, speed_m_s: 0.00212108}
  curvature_1_m:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [58.92315098079769, 58.499862518371025, 58.499862518371025, 58.499862518371025, 30.403026309258514, -30.403025262205524,
      -58.49985881526834, -58.49985881526834, -58.49985881526834, -58.92314697362512]
    - [78.18671547595135, 78.18671547595135, 78.18671547595135, 78.18671547595135, 34.61668708434148, -34.616681107058525,
      -78.18673393786625, -78.18673393786625, -78.18673393786625, -78.18673393786625]
    - [101.73061653914431, 101.73061653914431, 101.73061653914431, 77.05313044625848, 26.47774995008438, -26.477746288652384,
      -77.05314924722637, -101.73064357196654, -101.73064357196654, -101.73064357196654]
    - [113.227472195792, 113.227472195792, 113.227472195792, 58.12983391563888, 9.248874390312096, -9.248891281574714, -58.12981282221728,
      -113.2273412389772, -113.2273412389772, -113.2273412389772]
    - [113.82336501718035, 113.82336501718035, 113.82336501718035, 57.402460260241945, 6.637887938508683, -6.637886627153115,
      -57.4024140666076, -113.82330374167057, -113.82330374167057, -113.82330374167057]
    - [112.92258385377022, 112.92258385377022, 112.92258385377022, 71.82437069823973, 13.695468015357186, -13.695384352422366,
      -71.8246059335138, -112.92395738684655, -112.92395738684655, -112.92395738684655]
  speed_m_s:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [-0.002986308521834322, 1.89854800857793e-05, 0.00790920443570084, 0.012085559667386683, 0.007352252948703869, 0.007352248622314719,
      0.012085568046476924, 0.007909221936218055, 1.897472209431289e-05, -0.0029862953999353625]
    - [0.0037174397250338345, 0.0118002714822628, 0.01849341821076876, 0.015811927155360995, 0.00914613286873122, 0.00914615915265532,
      0.015811972849580275, 0.01849338472069749, 0.011800095975605294, 0.0037171026947325353]
    - [0.021276219673421824, 0.03203078345223015, 0.03447209524959115, 0.02211699362108952, 0.014148219619342612, 0.014148245044369815,
      0.0221169541488649, 0.034471976842146444, 0.0320307743092312, 0.02127613478944579]
    - [0.04568911422061414, 0.05781845073620892, 0.055663411729030055, 0.035959231924055035, 0.027078218323739803, 0.02707813034236625,
      0.035959018584914446, 0.055663600599563025, 0.057819495056638484, 0.04569070538359823]
    - [0.0642231037738724, 0.0760376024978901, 0.07228617974026327, 0.05421138240416353, 0.04590803982702259, 0.04590801955795115,
      0.05421156454430302, 0.07228664616075611, 0.0760373840060781, 0.06422198871690117]
    - [0.07583043817679891, 0.08520706872045675, 0.08134527956313063, 0.06935763697314683, 0.0641763541215803, 0.0641770166238054,
      0.06935935110970126, 0.08134417630721966, 0.08519674025279905, 0.07581374144630898]
  residuals:
    curvature_1_m: [38.85, 7.503, -18.3, -15.02, -2.759, 11.9, 26.88, -6.599, 3.661, 19.86, -5.789e-07, -19.86, -3.661, 6.599,
      -26.88, -11.9, 2.759, 15.02, 18.3, -7.503, -38.85, -11.07, -29.76, -18.95, -9.506, 7.693, 19.92, 10.82, -8.654, 1.19,
      13.55, -1.397e-06, -13.55, -1.19, 8.654, -10.82, -19.92, -7.693, 9.506, 18.95, 29.76, 11.07, -37.66, -22.23, -12.92,
      3.581, 14.39, 24.9, -0.7236, -6.742, -1.045, 9.206, -1.745e-06, -9.206, 1.045, 6.742, 0.7237, -24.9, -14.39, -3.581,
      12.92, 22.23, 37.66, -24.7, -14.45, -3.44, 9.255, 17.99, 27.42, -0.569, -3.651, 3.828, 6.68, -1.672e-06, -6.68, -3.828,
      3.651, 0.569, -27.42, -17.99, -9.255, 3.44, 14.45, 24.7, -12.5, -13.05, 3.977, 11.47, 19.51, 7.817, -0.9363, -3.705,
      6.079, 9.872, -1.227e-06, -9.872, -6.079, 3.705, 0.9363, -7.817, -19.51, -11.47, -3.977, 13.05, 12.5, -11.63, -5.972,
      5.494, 11.97, 20.07, -2.776, -1.276, -4.455, 7.118, 9.196, -4.586e-07, -9.196, -7.118, 4.455, 1.276, 2.776, -20.07,
      -11.97, -5.494, 5.972, 11.63, -9.716, -0.683, 5.283, 11.53, 20.25, -3.038, -1.861, -5.886, 5.61, 7.514, 5.767e-07, -7.514,
      -5.61, 5.886, 1.861, 3.038, -20.25, -11.53, -5.283, 0.683, 9.716, -9.645, 0.2309, 4.398, 10.78, 20.26, -3.945, -2.615,
      -7.526, 3.68, 5.128, 1.736e-06, -5.128, -3.68, 7.526, 2.615, 3.945, -20.26, -10.78, -4.398, -0.2309, 9.645, -8.161,
      -0.3048, 3.442, 9.995, 20.1, -5.35, -3.728, -9.346, 1.042, 2.686, 2.822e-06, -2.686, -1.042, 9.346, 3.728, 5.35, -20.1,
      -9.995, -3.442, 0.3048, 8.161, -7.32, -1.073, 2.421, 9.184, 19.86, -6.863, -5.312, -11.29, -2.152, 0.4251, 3.634e-06,
      -0.4251, 2.153, 11.29, 5.312, 6.863, -19.86, -9.184, -2.421, 1.072, 7.32, -6.806, -1.78, 1.552, 8.438, 19.56, -8.399,
      -7.035, -13.6, -5.332, -1.289, 3.974e-06, 1.289, 5.332, 13.6, 7.035, 8.399, -19.56, -8.439, -1.552, 1.78, 6.806, -6.519,
      -2.528, 0.7163, 7.812, 19.09, -10.76, -9.044, -0.4224, -7.724, -2.277, 3.638e-06, 2.277, 7.724, 0.4224, 9.044, 10.76,
      -19.09, -7.812, -0.7163, 2.528, 6.519, -6.335, -3.017, 0.04315, 7.099, 18.35, -5.703, -11.56, -3.159, -9.44, -3.061,
      2.126e-06, 3.061, 9.44, 3.159, 11.56, 5.703, -18.35, -7.099, -0.04322, 3.017, 6.335, -6.203, -3.479, -0.4762, 6.239,
      17.12, 28.71, -15.25, -6.439, -0.8487, 0.9373, -1.518e-06, -0.9373, 0.8487, 6.439, 15.25, -28.71, -17.12, -6.239, 0.4762,
      3.479, 6.203, -6.019, -3.563, -0.9776, 5.203, 15.17, 25.74, -10.57, -10.58, -4.152, -0.4569, -8.288e-06, 0.4569, 4.152,
      10.58, 10.57, -25.74, -15.17, -5.203, 0.9778, 3.563, 6.019, -5.743, -3.617, -1.414, 3.776, 12.5, 21.42, -16.43, -15.94,
      -7.909, -2.354, -1.918e-05, 2.354, 7.909, 15.94, 16.43, -21.42, -12.5, -3.775, 1.415, 3.618, 5.744, -5.359, -3.426,
      -1.808, 2.16, 8.661, 15.34, 18.96, -15.74, -12.9, -4.974, -3.519e-05, 4.973, 12.9, 15.74, -18.96, -15.34, -8.66, -2.159,
      1.802, 3.426, 5.361]
    speed_m_s: [0.003924, 0.001603, -0.0006343, -0.001871, 0.002643, 0.001862, -0.0002124, 0.002121, -7.709e-05, -0.001894,
      -0.002094, -0.001894, -7.709e-05, 0.002121, -0.0002124, 0.001862, 0.002643, -0.001871, -0.0006343, 0.001603, 0.003924,
      0.002004, -0.001634, -0.003667, 0.001694, 0.002304, 0.0009899, 0.0004654, 0.001719, -0.0002961, -0.001507, -0.0002072,
      -0.001507, -0.0002962, 0.001719, 0.0004653, 0.0009899, 0.002304, 0.001695, -0.003667, -0.001634, 0.002005, 0.0001696,
      -0.005133, -0.0007772, 0.001381, 0.001577, 0.0003386, 0.0006445, 0.0008737, -0.0003126, -0.00114, 0.001486, -0.00114,
      -0.0003126, 0.0008737, 0.0006445, 0.0003386, 0.001577, 0.001381, -0.0007771, -0.005133, 0.0001698, -0.003347, -0.002888,
      -0.0008539, 0.0009928, 0.001071, 1.361e-05, 0.0001823, 0.0001067, -7.648e-05, -0.0007766, -0.00096, -0.0007766, -7.649e-05,
      0.0001067, 0.0001823, 1.362e-05, 0.001071, 0.0009929, -0.0008538, -0.002887, -0.003347, -0.002436, -0.001809, -0.001098,
      0.0008827, 0.0008748, -0.0007544, -0.0002035, 0.0001833, -0.0006391, -0.0002576, 0.0002104, -0.0002576, -0.0006391,
      0.0001833, -0.0002035, -0.0007543, 0.0008748, 0.0008827, -0.001098, -0.001809, -0.002436, -0.0004933, -0.002491, -0.00066,
      0.0009604, 0.0009335, -0.00178, -0.000639, 0.0003064, -0.000853, -0.0006352, -0.000356, -0.0006352, -0.000853, 0.0003064,
      -0.0006389, -0.00178, 0.0009335, 0.0009604, -0.00066, -0.002491, -0.0004934, -0.0001111, -0.002769, -0.0001252, 0.00124,
      0.001138, -0.002685, -0.001123, 8.531e-05, -0.0002475, -0.0007607, -0.0006962, -0.0007606, -0.0002475, 8.534e-05, -0.001123,
      -0.002684, 0.001138, 0.00124, -0.0001253, -0.002769, -0.0001114, 0.0002612, -0.002257, 0.0004683, 0.001617, 0.001416,
      -0.003496, -0.001692, -0.0002376, 2.725e-05, 0.0001101, 0.000528, 0.0001101, 2.728e-05, -0.0002376, -0.001692, -0.003496,
      0.001416, 0.001617, 0.0004681, -0.002257, 0.0002607, 0.0002629, -0.001357, 0.001036, 0.00203, 0.001755, -0.004226, -0.00228,
      -0.0006285, -0.0001876, 0.0008521, 0.001934, 0.0008521, -0.0001876, -0.0006285, -0.00228, -0.004226, 0.001755, 0.00203,
      0.001036, -0.001358, 0.0002623, 0.0002564, -0.0004465, 0.001623, 0.002488, 0.002086, -0.004863, -0.002844, -0.001159,
      -0.0001577, 0.001203, 0.002004, 0.001203, -0.0001577, -0.001159, -0.002844, -0.004863, 0.002086, 0.002488, 0.001623,
      -0.0004471, 0.0002557, 0.0002277, 0.00024, 0.002095, 0.002858, 0.002306, -0.005426, -0.003479, -0.001787, 2.452e-05,
      0.001237, 0.001716, 0.001237, 2.457e-05, -0.001787, -0.003479, -0.005426, 0.002306, 0.002858, 0.002094, 0.0002394, 0.0002269,
      0.0001558, 0.0007919, 0.002494, 0.003027, 0.002384, -0.005536, -0.00427, -0.001071, -0.0003245, 0.000691, 0.001081,
      0.0006911, -0.0003244, -0.00107, -0.00427, -0.005536, 0.002384, 0.003026, 0.002494, 0.0007914, 0.0001552, -9.875e-05,
      0.001103, 0.002719, 0.003082, 0.002229, -0.002047, -0.00526, -0.001483, -0.001656, -0.0004491, -0.0001021, -0.0004491,
      -0.001656, -0.001483, -0.00526, -0.002048, 0.002229, 0.003082, 0.002718, 0.001103, -9.87e-05, -0.000644, 0.001149, 0.002638,
      0.002917, 0.001801, 0.0004906, -0.006417, -0.002075, 0.001237, 0.003957, -0.002085, 0.003957, 0.001237, -0.002075, -0.006417,
      0.0004904, 0.001801, 0.002917, 0.002638, 0.00115, -0.0006424, -0.001604, 0.0008486, 0.002427, 0.002494, 0.001057, -0.0006731,
      0.0006821, -0.00265, 0.001146, 0.003762, 0.004896, 0.003762, 0.001146, -0.00265, 0.0006817, -0.0006734, 0.001057, 0.002495,
      0.002429, 0.0008512, -0.0016, -0.003076, 0.0002562, 0.001964, 0.001841, -0.0002457, -0.002479, 0.0006989, -0.003951,
      -0.0001253, 0.00232, 0.003413, 0.00232, -0.0001257, -0.003951, 0.0006982, -0.00248, -0.0002456, 0.001843, 0.001967,
      0.0002621, -0.003066, -0.005141, -0.0006109, 0.001232, 0.0007016, -0.001973, -0.00501, -0.006293, 0.004134, -0.00274,
      -0.0005568, 0.0004083, -0.0005573, -0.002741, 0.004133, -0.006294, -0.005011, -0.001973, 0.0007041, 0.001234, -0.0006269,
      -0.005125]
