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
  run_time_s: 22.6
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.000637321, curvature_1_m: 85.3409, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -225.0, speed_m_s: 0.0019196, curvature_1_m: 59.0073, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.00339928, curvature_1_m: 35.329, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -175.0, speed_m_s: 0.00513984, curvature_1_m: 43.3627, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.0121728, curvature_1_m: 55.2612, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -125.0, speed_m_s: 0.0127135, curvature_1_m: 69.1719, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0107451, curvature_1_m: 80.0356, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -75.0, speed_m_s: 0.0122601, curvature_1_m: 38.3606, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.00882786, curvature_1_m: 37.0293, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -25.0, speed_m_s: 0.00611445, curvature_1_m: 37.8251, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.00570618, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 25.0, speed_m_s: 0.00611445, curvature_1_m: -37.8251, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.00882786, curvature_1_m: -37.0293, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 75.0, speed_m_s: 0.0122601, curvature_1_m: -38.3606, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0107451, curvature_1_m: -80.0356, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 125.0, speed_m_s: 0.0127135, curvature_1_m: -69.1719, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.0121728, curvature_1_m: -55.2612, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 175.0, speed_m_s: 0.00513984, curvature_1_m: -43.3627, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.00339928, curvature_1_m: -35.329, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 225.0, speed_m_s: 0.0019196, curvature_1_m: -59.0073, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.000637321, curvature_1_m: -85.3409, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.00287926, curvature_1_m: 48.8522, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -225.0, speed_m_s: 0.00447383, curvature_1_m: 35.5213, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00606865, curvature_1_m: 50.1047, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -175.0, speed_m_s: 0.0140836, curvature_1_m: 59.318, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0162125, curvature_1_m: 76.2794, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -125.0, speed_m_s: 0.0151404, curvature_1_m: 86.0758, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0134879, curvature_1_m: 75.1686, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -75.0, speed_m_s: 0.0134785, curvature_1_m: 42.4226, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0100021, curvature_1_m: 37.9391, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -25.0, speed_m_s: 0.00771845, curvature_1_m: 33.03, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.00877188, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 25.0, speed_m_s: 0.00771845, curvature_1_m: -33.03, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0100021, curvature_1_m: -37.9391, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 75.0, speed_m_s: 0.0134785, curvature_1_m: -42.4226, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0134879, curvature_1_m: -75.1686, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 125.0, speed_m_s: 0.0151404, curvature_1_m: -86.0758, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0162125, curvature_1_m: -76.2794, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 175.0, speed_m_s: 0.0140836, curvature_1_m: -59.318, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00606865, curvature_1_m: -50.1047, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 225.0, speed_m_s: 0.00447383, curvature_1_m: -35.5213, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.00287926, curvature_1_m: -48.8522, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00552996, curvature_1_m: 36.8143, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -225.0, speed_m_s: 0.00636045, curvature_1_m: 55.5635, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.0145675, curvature_1_m: 65.2539, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -175.0, speed_m_s: 0.018849, curvature_1_m: 80.7161, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0196251, curvature_1_m: 90.0756, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -125.0, speed_m_s: 0.0175881, curvature_1_m: 97.1373, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0161799, curvature_1_m: 63.9931, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -75.0, speed_m_s: 0.0143918, curvature_1_m: 47.568, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0115421, curvature_1_m: 37.1363, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -25.0, speed_m_s: 0.00943612, curvature_1_m: 29.4377, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.00866655, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 25.0, speed_m_s: 0.00943612, curvature_1_m: -29.4377, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0115421, curvature_1_m: -37.1363, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 75.0, speed_m_s: 0.0143918, curvature_1_m: -47.568, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0161799, curvature_1_m: -63.9931, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 125.0, speed_m_s: 0.0175881, curvature_1_m: -97.1373, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0196251, curvature_1_m: -90.0756, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 175.0, speed_m_s: 0.018849, curvature_1_m: -80.7161, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.0145675, curvature_1_m: -65.2539, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 225.0, speed_m_s: 0.00636045, curvature_1_m: -55.5635, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00552996, curvature_1_m: -36.8143, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00655163, curvature_1_m: 61.8895, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -225.0, speed_m_s: 0.014001, curvature_1_m: 71.5365, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0200931, curvature_1_m: 80.6997, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -175.0, speed_m_s: 0.0232218, curvature_1_m: 93.0038, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.022991, curvature_1_m: 98.896, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -125.0, speed_m_s: 0.0202618, curvature_1_m: 103.364, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0179527, curvature_1_m: 66.3012, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -75.0, speed_m_s: 0.0155779, curvature_1_m: 51.1484, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0132333, curvature_1_m: 42.9995, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -25.0, speed_m_s: 0.0113776, curvature_1_m: 26.6167, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0107522, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 25.0, speed_m_s: 0.0113776, curvature_1_m: -26.6167, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0132333, curvature_1_m: -42.9995, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 75.0, speed_m_s: 0.0155779, curvature_1_m: -51.1484, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0179527, curvature_1_m: -66.3012, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 125.0, speed_m_s: 0.0202618, curvature_1_m: -103.364, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.022991, curvature_1_m: -98.896, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 175.0, speed_m_s: 0.0232218, curvature_1_m: -93.0038, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0200931, curvature_1_m: -80.6997, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 225.0, speed_m_s: 0.014001, curvature_1_m: -71.5365, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00655163, curvature_1_m: -61.8895, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.0119174, curvature_1_m: 80.6709, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -225.0, speed_m_s: 0.0205367, curvature_1_m: 79.1262, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0248597, curvature_1_m: 94.5957, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -175.0, speed_m_s: 0.0277297, curvature_1_m: 100.011, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0265026, curvature_1_m: 104.137, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -125.0, speed_m_s: 0.0231603, curvature_1_m: 106.724, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0198068, curvature_1_m: 66.4862, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -75.0, speed_m_s: 0.0177515, curvature_1_m: 49.9552, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0143876, curvature_1_m: 44.48, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -25.0, speed_m_s: 0.013437, curvature_1_m: 29.3113, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0131547, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 25.0, speed_m_s: 0.013437, curvature_1_m: -29.3113, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0143876, curvature_1_m: -44.48, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 75.0, speed_m_s: 0.0177515, curvature_1_m: -49.9552, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0198068, curvature_1_m: -66.4862, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 125.0, speed_m_s: 0.0231603, curvature_1_m: -106.724, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0265026, curvature_1_m: -104.137, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 175.0, speed_m_s: 0.0277297, curvature_1_m: -100.011, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0248597, curvature_1_m: -94.5957, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 225.0, speed_m_s: 0.0205367, curvature_1_m: -79.1262, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.0119174, curvature_1_m: -80.6709, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.01914, curvature_1_m: 85.7637, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -225.0, speed_m_s: 0.0252799, curvature_1_m: 90.3571, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0302334, curvature_1_m: 101.117, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -175.0, speed_m_s: 0.0322418, curvature_1_m: 104.266, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0302726, curvature_1_m: 106.831, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -125.0, speed_m_s: 0.0238582, curvature_1_m: 77.7493, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0217303, curvature_1_m: 65.1745, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -75.0, speed_m_s: 0.0197628, curvature_1_m: 47.2641, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0163721, curvature_1_m: 42.6319, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -25.0, speed_m_s: 0.0148394, curvature_1_m: 27.5757, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0146262, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 25.0, speed_m_s: 0.0148394, curvature_1_m: -27.5757, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0163721, curvature_1_m: -42.6319, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 75.0, speed_m_s: 0.0197628, curvature_1_m: -47.2641, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0217303, curvature_1_m: -65.1745, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 125.0, speed_m_s: 0.0238582, curvature_1_m: -77.7493, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0302726, curvature_1_m: -106.831, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 175.0, speed_m_s: 0.0322418, curvature_1_m: -104.266, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0302334, curvature_1_m: -101.117, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 225.0, speed_m_s: 0.0252799, curvature_1_m: -90.3571, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.01914, curvature_1_m: -85.7637, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0244997, curvature_1_m: 91.7858, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -225.0, speed_m_s: 0.0301369, curvature_1_m: 100.139, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0357934, curvature_1_m: 104.497, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -175.0, speed_m_s: 0.0368105, curvature_1_m: 106.88, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0341113, curvature_1_m: 108.572, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -125.0, speed_m_s: 0.0258444, curvature_1_m: 74.9964, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0236582, curvature_1_m: 63.2319, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -75.0, speed_m_s: 0.0217854, curvature_1_m: 43.3992, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0192489, curvature_1_m: 38.9221, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -25.0, speed_m_s: 0.0170142, curvature_1_m: 23.9258, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0166728, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 25.0, speed_m_s: 0.0170142, curvature_1_m: -23.9258, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0192489, curvature_1_m: -38.9221, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 75.0, speed_m_s: 0.0217854, curvature_1_m: -43.3992, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0236582, curvature_1_m: -63.2319, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 125.0, speed_m_s: 0.0258444, curvature_1_m: -74.9964, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0341113, curvature_1_m: -108.572, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 175.0, speed_m_s: 0.0368105, curvature_1_m: -106.88, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0357934, curvature_1_m: -104.497, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 225.0, speed_m_s: 0.0301369, curvature_1_m: -100.139, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0244997, curvature_1_m: -91.7858, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0299114, curvature_1_m: 94.6358, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -225.0, speed_m_s: 0.0357296, curvature_1_m: 104.353, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.041188, curvature_1_m: 106.771, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -175.0, speed_m_s: 0.0414629, curvature_1_m: 108.437, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.037978, curvature_1_m: 109.716, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -125.0, speed_m_s: 0.0279838, curvature_1_m: 73.3209, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.025716, curvature_1_m: 60.5601, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -75.0, speed_m_s: 0.0238993, curvature_1_m: 39.2236, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.021581, curvature_1_m: 34.3495, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -25.0, speed_m_s: 0.0204216, curvature_1_m: 20.117, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0203985, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 25.0, speed_m_s: 0.0204216, curvature_1_m: -20.117, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.021581, curvature_1_m: -34.3495, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 75.0, speed_m_s: 0.0238993, curvature_1_m: -39.2236, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.025716, curvature_1_m: -60.5601, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 125.0, speed_m_s: 0.0279838, curvature_1_m: -73.3209, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.037978, curvature_1_m: -109.716, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 175.0, speed_m_s: 0.0414629, curvature_1_m: -108.437, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.041188, curvature_1_m: -106.771, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 225.0, speed_m_s: 0.0357296, curvature_1_m: -104.353, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0299114, curvature_1_m: -94.6358, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0348474, curvature_1_m: 98.9054, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -225.0, speed_m_s: 0.0416627, curvature_1_m: 106.466, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0465145, curvature_1_m: 108.228, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -175.0, speed_m_s: 0.0460827, curvature_1_m: 109.501, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0421664, curvature_1_m: 109.767, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -125.0, speed_m_s: 0.0305064, curvature_1_m: 70.8201, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0280329, curvature_1_m: 57.1532, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -75.0, speed_m_s: 0.0261982, curvature_1_m: 34.8446, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0240938, curvature_1_m: 29.1483, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -25.0, speed_m_s: 0.0236103, curvature_1_m: 16.0208, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0241925, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 25.0, speed_m_s: 0.0236103, curvature_1_m: -16.0208, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0240938, curvature_1_m: -29.1483, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 75.0, speed_m_s: 0.0261982, curvature_1_m: -34.8446, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0280329, curvature_1_m: -57.1532, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 125.0, speed_m_s: 0.0305064, curvature_1_m: -70.8201, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0421664, curvature_1_m: -109.767, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 175.0, speed_m_s: 0.0460827, curvature_1_m: -109.501, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0465145, curvature_1_m: -108.228, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 225.0, speed_m_s: 0.0416627, curvature_1_m: -106.466, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0348474, curvature_1_m: -98.9054, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0397894, curvature_1_m: 102.299, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -225.0, speed_m_s: 0.0474312, curvature_1_m: 107.901, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0519519, curvature_1_m: 108.971, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -175.0, speed_m_s: 0.0509733, curvature_1_m: 109.732, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0464342, curvature_1_m: 109.589, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -125.0, speed_m_s: 0.0334694, curvature_1_m: 68.0548, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0306373, curvature_1_m: 53.4644, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -75.0, speed_m_s: 0.0287178, curvature_1_m: 30.3369, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0273119, curvature_1_m: 23.2257, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -25.0, speed_m_s: 0.0270129, curvature_1_m: 12.3853, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.027202, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 25.0, speed_m_s: 0.0270129, curvature_1_m: -12.3853, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0273119, curvature_1_m: -23.2257, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 75.0, speed_m_s: 0.0287178, curvature_1_m: -30.3369, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0306373, curvature_1_m: -53.4644, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 125.0, speed_m_s: 0.0334694, curvature_1_m: -68.0548, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0464342, curvature_1_m: -109.589, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 175.0, speed_m_s: 0.0509733, curvature_1_m: -109.732, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0519519, curvature_1_m: -108.971, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 225.0, speed_m_s: 0.0474312, curvature_1_m: -107.901, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0397894, curvature_1_m: -102.299, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0448637, curvature_1_m: 104.769, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -225.0, speed_m_s: 0.0531315, curvature_1_m: 108.891, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0571356, curvature_1_m: 109.608, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -175.0, speed_m_s: 0.0558291, curvature_1_m: 109.659, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0507646, curvature_1_m: 109.139, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -125.0, speed_m_s: 0.0368571, curvature_1_m: 65.1942, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0335995, curvature_1_m: 49.7359, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -75.0, speed_m_s: 0.0315571, curvature_1_m: 25.7055, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0309115, curvature_1_m: 18.1688, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -25.0, speed_m_s: 0.0303582, curvature_1_m: 9.76801, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.030338, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 25.0, speed_m_s: 0.0303582, curvature_1_m: -9.76801, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0309115, curvature_1_m: -18.1688, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 75.0, speed_m_s: 0.0315571, curvature_1_m: -25.7055, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0335995, curvature_1_m: -49.7359, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 125.0, speed_m_s: 0.0368571, curvature_1_m: -65.1942, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0507646, curvature_1_m: -109.139, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 175.0, speed_m_s: 0.0558291, curvature_1_m: -109.659, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0571356, curvature_1_m: -109.608, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 225.0, speed_m_s: 0.0531315, curvature_1_m: -108.891, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0448637, curvature_1_m: -104.769, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0500105, curvature_1_m: 106.372, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -225.0, speed_m_s: 0.058642, curvature_1_m: 109.36, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0624792, curvature_1_m: 109.753, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -175.0, speed_m_s: 0.0604743, curvature_1_m: 109.901, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0551397, curvature_1_m: 108.67, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -125.0, speed_m_s: 0.0441165, curvature_1_m: 69.6616, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0368111, curvature_1_m: 46.1015, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -75.0, speed_m_s: 0.036319, curvature_1_m: 37.6733, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.0340539, curvature_1_m: 14.7321, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -25.0, speed_m_s: 0.0335139, curvature_1_m: 7.95811, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.033588, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 25.0, speed_m_s: 0.0335139, curvature_1_m: -7.95811, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.0340539, curvature_1_m: -14.7321, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 75.0, speed_m_s: 0.036319, curvature_1_m: -37.6733, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0368111, curvature_1_m: -46.1015, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 125.0, speed_m_s: 0.0441165, curvature_1_m: -69.6616, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0551397, curvature_1_m: -108.67, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 175.0, speed_m_s: 0.0604743, curvature_1_m: -109.901, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0624792, curvature_1_m: -109.753, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 225.0, speed_m_s: 0.058642, curvature_1_m: -109.36, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0500105, curvature_1_m: -106.372, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0551174, curvature_1_m: 107.394, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -225.0, speed_m_s: 0.0641099, curvature_1_m: 109.746, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0675567, curvature_1_m: 109.843, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -175.0, speed_m_s: 0.0652579, curvature_1_m: 109.634, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0595482, curvature_1_m: 108.036, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -125.0, speed_m_s: 0.0511262, curvature_1_m: 77.593, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0404064, curvature_1_m: 42.4737, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -75.0, speed_m_s: 0.0405809, curvature_1_m: 33.6017, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.040862, curvature_1_m: 23.2159, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -25.0, speed_m_s: 0.0368706, curvature_1_m: 6.46208, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.0369729, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 25.0, speed_m_s: 0.0368706, curvature_1_m: -6.46208, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.040862, curvature_1_m: -23.2159, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 75.0, speed_m_s: 0.0405809, curvature_1_m: -33.6017, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0404064, curvature_1_m: -42.4737, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 125.0, speed_m_s: 0.0511262, curvature_1_m: -77.593, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0595482, curvature_1_m: -108.036, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 175.0, speed_m_s: 0.0652579, curvature_1_m: -109.634, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0675567, curvature_1_m: -109.843, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 225.0, speed_m_s: 0.0641099, curvature_1_m: -109.746, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0551174, curvature_1_m: -107.394, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0601893, curvature_1_m: 108.028, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -225.0, speed_m_s: 0.0694309, curvature_1_m: 109.8, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0725933, curvature_1_m: 109.803, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -175.0, speed_m_s: 0.0700152, curvature_1_m: 109.203, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.064104, curvature_1_m: 107.031, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -125.0, speed_m_s: 0.0571774, curvature_1_m: 101.916, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0520247, curvature_1_m: 48.3014, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -75.0, speed_m_s: 0.0454174, curvature_1_m: 30.0797, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.0465122, curvature_1_m: 20.2861, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -25.0, speed_m_s: 0.0477856, curvature_1_m: 10.1769, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.0487887, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 25.0, speed_m_s: 0.0477856, curvature_1_m: -10.1769, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.0465122, curvature_1_m: -20.2861, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 75.0, speed_m_s: 0.0454174, curvature_1_m: -30.0797, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0520247, curvature_1_m: -48.3014, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 125.0, speed_m_s: 0.0571774, curvature_1_m: -101.916, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.064104, curvature_1_m: -107.031, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 175.0, speed_m_s: 0.0700152, curvature_1_m: -109.203, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0725933, curvature_1_m: -109.803, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 225.0, speed_m_s: 0.0694309, curvature_1_m: -109.8, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0601893, curvature_1_m: -108.028, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0650137, curvature_1_m: 108.362, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -225.0, speed_m_s: 0.0744514, curvature_1_m: 109.797, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0776397, curvature_1_m: 109.62, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -175.0, speed_m_s: 0.0748255, curvature_1_m: 108.733, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.068894, curvature_1_m: 105.8, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -125.0, speed_m_s: 0.0616992, curvature_1_m: 100.165, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.0586566, curvature_1_m: 45.1484, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -75.0, speed_m_s: 0.0512582, curvature_1_m: 27.18, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.0528401, curvature_1_m: 17.7834, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -25.0, speed_m_s: 0.0541041, curvature_1_m: 9.13198, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.0551481, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 25.0, speed_m_s: 0.0541041, curvature_1_m: -9.13198, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.0528401, curvature_1_m: -17.7834, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 75.0, speed_m_s: 0.0512582, curvature_1_m: -27.18, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.0586566, curvature_1_m: -45.1484, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 125.0, speed_m_s: 0.0616992, curvature_1_m: -100.165, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.068894, curvature_1_m: -105.8, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 175.0, speed_m_s: 0.0748255, curvature_1_m: -108.733, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0776397, curvature_1_m: -109.62, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 225.0, speed_m_s: 0.0744514, curvature_1_m: -109.797, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0650137, curvature_1_m: -108.362, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.069713, curvature_1_m: 108.543, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -225.0, speed_m_s: 0.0794056, curvature_1_m: 109.7, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0824919, curvature_1_m: 109.238, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -175.0, speed_m_s: 0.0798079, curvature_1_m: 107.835, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0733252, curvature_1_m: 105.048, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -125.0, speed_m_s: 0.0663561, curvature_1_m: 98.3423, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.0680566, curvature_1_m: 50.6152, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -75.0, speed_m_s: 0.067294, curvature_1_m: 31.9021, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.0592142, curvature_1_m: 16.1158, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -25.0, speed_m_s: 0.0605266, curvature_1_m: 8.29605, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.0613231, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 25.0, speed_m_s: 0.0605266, curvature_1_m: -8.29605, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.0592142, curvature_1_m: -16.1158, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 75.0, speed_m_s: 0.067294, curvature_1_m: -31.9021, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.0680566, curvature_1_m: -50.6152, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 125.0, speed_m_s: 0.0663561, curvature_1_m: -98.3423, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0733252, curvature_1_m: -105.048, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 175.0, speed_m_s: 0.0798079, curvature_1_m: -107.835, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0824919, curvature_1_m: -109.238, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 225.0, speed_m_s: 0.0794056, curvature_1_m: -109.7, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.069713, curvature_1_m: -108.543, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0742893, curvature_1_m: 108.645, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -225.0, speed_m_s: 0.0841162, curvature_1_m: 109.574, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0871515, curvature_1_m: 108.851, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -175.0, speed_m_s: 0.0844259, curvature_1_m: 107.248, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0782133, curvature_1_m: 103.489, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -125.0, speed_m_s: 0.0711156, curvature_1_m: 96.412, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.0662467, curvature_1_m: 83.3323, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -75.0, speed_m_s: 0.0750314, curvature_1_m: 30.0663, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.0715413, curvature_1_m: 17.8345, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -25.0, speed_m_s: 0.0670291, curvature_1_m: 7.59664, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.0678468, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 25.0, speed_m_s: 0.0670291, curvature_1_m: -7.59664, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.0715413, curvature_1_m: -17.8345, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 75.0, speed_m_s: 0.0750314, curvature_1_m: -30.0663, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.0662467, curvature_1_m: -83.3323, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 125.0, speed_m_s: 0.0711156, curvature_1_m: -96.412, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0782133, curvature_1_m: -103.489, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 175.0, speed_m_s: 0.084422, curvature_1_m: -107.245, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0871552, curvature_1_m: -108.87, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 225.0, speed_m_s: 0.0841069, curvature_1_m: -109.614, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0742829, curvature_1_m: -108.59, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 11.4811, speed_m_s: 0.00222958}
  curvature_1_m:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [57.517995296912716, 57.517995296912716, 57.517995296912716, 57.517995296912716, 30.51576014009803, -30.51575907871139,
      -57.517994529021706, -57.517994529021706, -57.517994529021706, -57.517994529021706]
    - [78.9037490998965, 78.9037490998965, 78.9037490998965, 78.9037490998965, 34.96670320264463, -34.966701560497405, -78.90375260534904,
      -78.90375260534904, -78.90375260534904, -78.90375260534904]
    - [102.33623538175698, 102.33623538175698, 102.33623538175698, 76.69756122953463, 25.821088156886123, -25.821093206156796,
      -76.69756594585203, -102.33624099740916, -102.33624099740916, -102.33624099740916]
    - [113.63471963103787, 113.63471963103787, 113.63471963103787, 58.7142785979497, 8.985499049398193, -8.985500924305349,
      -58.714254834874275, -113.63470085423444, -113.63470085423444, -113.63470085423444]
    - [114.4281926081808, 114.4281926081808, 114.4281926081808, 59.86934118586353, 7.649105294881373, -7.649079981888555,
      -59.86933459069374, -114.42817743508948, -114.42817743508948, -114.42817743508948]
    - [113.18454853812531, 113.18454853812531, 113.18454853812531, 73.50168613761745, 14.888624087649099, -14.88862001759292,
      -73.50205652013392, -113.18473627115647, -113.18473627115647, -113.18473627115647]
  speed_m_s:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [-0.0030573086897860333, -0.00019716630874934762, 0.008053378010749304, 0.012518870103007604, 0.007503469058101793,
      0.00750346947767247, 0.01251887418759444, 0.008053382626133601, -0.0001971645030797997, -0.0030572872794587813]
    - [0.003310666599990353, 0.011792942679335686, 0.019162036565807193, 0.01643411611209873, 0.009101522023285437, 0.00910152644990108,
      0.016434121149765123, 0.019162020453456857, 0.011792893419209971, 0.0033105864867736118]
    - [0.021541092595615055, 0.0329110837201049, 0.03602807327646601, 0.022954882377574863, 0.014324543793214408, 0.014324540752487333,
      0.02295486281777074, 0.03602803914692225, 0.03291105607083961, 0.021541019989765646]
    - [0.04744273078222531, 0.05994358725087741, 0.058350378545950446, 0.03775203499921258, 0.028127473534207817, 0.028127462107020246,
      0.037752044618972816, 0.05835050619341754, 0.05994385331282496, 0.04744305570130078]
    - [0.06690922642806314, 0.07885968721174638, 0.07580840676707483, 0.058022164964096075, 0.04922203281077896, 0.04922204412685058,
      0.058022246767952416, 0.07580857318130516, 0.07885973918258346, 0.06690933898732457]
    - [0.07824041808628879, 0.08809594482656682, 0.08526959759656758, 0.07490985563709437, 0.06920364526376066, 0.06920368788453043,
      0.07490972642539713, 0.08526872408578075, 0.08809342842705811, 0.07823721914180677]
  residuals:
    curvature_1_m: [27.82, 1.489, -22.19, -14.15, -1.969, 13.55, 28.5, -5.741, 4.053, 19.93, -5.246e-07, -19.93, -4.053, 5.741,
      -28.5, -13.55, 1.969, 14.15, 22.19, -1.489, -27.82, -19.71, -33.03, -18.39, -9.004, 8.624, 20.84, 15.51, -7.67, 1.304,
      13.5, -4.602e-07, -13.5, -1.304, 7.67, -15.51, -20.84, -8.624, 9.004, 18.39, 33.03, 19.71, -40.98, -22.2, -12.28, 3.816,
      14.69, 25.39, -0.6372, -5.775, -1.184, 9.299, -1.324e-07, -9.299, 1.184, 5.775, 0.6372, -25.39, -14.69, -3.816, 12.28,
      22.2, 40.98, -23.55, -13.84, -4.192, 9.418, 18.02, 27.64, -0.7562, -3.258, 4.56, 6.675, 3.417e-07, -6.675, -4.56, 3.258,
      0.7562, -27.64, -18.02, -9.418, 4.192, 13.84, 23.55, -11.05, -12.48, 3.765, 11.3, 19.55, 28.96, -1.08, -3.885, 7.08,
      10.16, 8.446e-07, -10.16, -7.08, 3.885, 1.08, -28.96, -19.55, -11.3, -3.765, 12.48, 11.05, -11.1, -6.348, 5.512, 11.64,
      19.84, -0.6973, -1.606, -4.936, 7.022, 9.595, 1.259e-06, -9.595, -7.022, 4.936, 1.606, 0.6973, -19.84, -11.64, -5.512,
      6.348, 11.1, -9.296, -0.7411, 5.031, 11.25, 20.04, -3.325, -2.069, -6.622, 5.458, 7.29, 1.471e-06, -7.29, -5.458, 6.622,
      2.069, 3.325, -20.04, -11.25, -5.031, 0.7411, 9.296, -9.888, 0.07263, 4.199, 10.5, 20.25, -4.399, -2.916, -8.396, 3.154,
      4.876, 1.394e-06, -4.876, -3.154, 8.396, 2.916, 4.399, -20.25, -10.5, -4.199, -0.07263, 9.888, -8.373, -0.5295, 3.206,
      9.836, 19.81, -6.003, -4.344, -10.32, 0.2137, 2.154, 9.636e-07, -2.154, -0.2137, 10.32, 4.344, 6.003, -19.81, -9.836,
      -3.206, 0.5295, 8.373, -7.136, -1.219, 2.057, 8.805, 19.45, -7.75, -6.085, -12.49, -3.585, -0.1973, 1.139e-07, 0.1972,
      3.585, 12.49, 6.085, 7.75, -19.45, -8.805, -2.057, 1.219, 7.136, -6.317, -1.853, 1.262, 7.818, 18.98, -9.647, -8.083,
      -15.08, -6.782, -1.69, -1.221e-06, 1.69, 6.782, 15.08, 8.083, 9.647, -18.98, -7.818, -1.262, 1.853, 6.317, -5.949, -2.598,
      0.3357, 7.377, 18.49, -4.447, -10.39, -1.517, -8.755, -2.606, -3.098e-06, 2.606, 8.755, 1.517, 10.39, 4.447, -18.49,
      -7.377, -0.3357, 2.598, 5.949, -5.802, -3.075, -0.3544, 6.557, 17.7, 3.781, -13.33, -4.668, 0.6336, -3.529, -5.155e-06,
      3.529, -0.6336, 4.668, 13.33, -3.781, -17.7, -6.557, 0.3544, 3.075, 5.802, -5.69, -3.543, -0.91, 5.625, 16.23, 27.72,
      -7.737, -8.224, -2.173, 0.3175, -6.372e-06, -0.3175, 2.173, 8.224, 7.737, -27.72, -16.23, -5.625, 0.91, 3.543, 5.69,
      -5.527, -3.73, -1.369, 4.63, 14.06, 24.64, -12.36, -12.4, -5.562, -1.162, -5.674e-06, 1.162, 5.562, 12.4, 12.36, -24.64,
      -14.06, -4.63, 1.369, 3.73, 5.527, -5.168, -3.678, -1.811, 3.106, 11.73, 20.31, -9.894, -10.5, -9.35, -3.122, -1.986e-06,
      3.122, 9.35, 10.5, 9.894, -20.31, -11.73, -3.106, 1.811, 3.678, 5.168, -4.54, -3.327, -2.065, 1.719, 7.809, 14.42, 17.99,
      -16.97, -11.21, -5.761, 5.766e-06, 5.761, 11.21, 16.97, -17.99, -14.42, -7.808, -1.715, 2.046, 3.287, 4.594]
    speed_m_s: [0.003695, 0.00162, -0.0005233, -0.002006, 0.002719, 0.001998, -0.0001211, 0.002185, -9.403e-05, -0.001905,
      -0.002006, -0.001905, -9.403e-05, 0.002185, -0.0001211, 0.001998, 0.002719, -0.002006, -0.0005233, 0.00162, 0.003695,
      0.002085, -0.001549, -0.003863, 0.001565, 0.002389, 0.00114, 0.0002641, 0.00168, -0.0002536, -0.001424, 6.376e-06, -0.001424,
      -0.0002536, 0.00168, 0.0002641, 0.00114, 0.002389, 0.001565, -0.003863, -0.001549, 0.002085, 0.0004219, -0.005284, -0.001044,
      0.001315, 0.001726, 0.0004878, 0.0006614, 0.0008248, -0.0001769, -0.001012, -0.001353, -0.001012, -0.0001769, 0.0008248,
      0.0006614, 0.0004878, 0.001726, 0.001315, -0.001044, -0.005284, 0.0004219, -0.003213, -0.003159, -0.0009179, 0.0009628,
      0.001241, 0.0001827, 0.0001535, 0.0001656, -9.481e-05, -0.0005646, -0.0007238, -0.0005646, -9.481e-05, 0.0001656, 0.0001535,
      0.0001828, 0.001241, 0.0009628, -0.0009179, -0.003159, -0.003213, -0.002729, -0.002028, -0.001319, 0.0009673, 0.001054,
      0.0001608, -0.0003082, 0.0003847, -0.0007117, -0.0001929, 1.782e-05, -0.0001929, -0.0007117, 0.0003848, -0.0003082,
      0.0001608, 0.001054, 0.0009673, -0.001319, -0.002028, -0.002729, -0.0004943, -0.002575, -0.0009316, 0.00113, 0.001208,
      -0.002067, -0.0007848, 0.0003003, -0.0006765, -0.0006776, -0.0003776, -0.0006776, -0.0006765, 0.0003003, -0.0007848,
      -0.002067, 0.001208, 0.00113, -0.0009316, -0.002575, -0.0004943, -0.0001189, -0.00289, -0.0002248, 0.001436, 0.001442,
      -0.003074, -0.001391, 5.189e-05, 5.336e-05, -0.0005979, -0.0004096, -0.0005979, 5.336e-05, 5.189e-05, -0.001391, -0.003074,
      0.001442, 0.001436, -0.0002248, -0.00289, -0.0001189, 0.0003375, -0.002374, 0.000404, 0.001856, 0.001656, -0.004059,
      -0.002063, -0.0003383, -1.217e-05, 0.000456, 0.0009766, 0.000456, -1.217e-05, -0.0003383, -0.002063, -0.004059, 0.001656,
      0.001856, 0.000404, -0.002374, 0.0003374, 0.0003169, -0.001459, 0.001009, 0.002225, 0.002087, -0.004854, -0.00274, -0.0008492,
      -0.0002235, 0.0009558, 0.002093, 0.0009558, -0.0002235, -0.0008492, -0.00274, -0.004854, 0.002087, 0.002225, 0.001009,
      -0.001459, 0.0003168, 0.0002697, -0.0006894, 0.001725, 0.002799, 0.002438, -0.005465, -0.003463, -0.001518, -0.0001315,
      0.001257, 0.002009, 0.001257, -0.0001315, -0.001518, -0.003463, -0.005465, 0.002438, 0.002799, 0.001725, -0.0006896,
      0.0002695, 0.0002909, -6.766e-06, 0.002144, 0.003222, 0.002636, -0.00597, -0.004228, -0.002319, -0.0001361, 0.00101,
      0.001557, 0.00101, -0.0001361, -0.002319, -0.004228, -0.00597, 0.002636, 0.003222, 0.002144, -6.926e-06, 0.0002907,
      0.0002894, 0.0004293, 0.002638, 0.003271, 0.002608, -0.002984, -0.005216, -0.001724, -0.001152, 5.774e-06, 0.0006458,
      5.773e-06, -0.001152, -0.001724, -0.005216, -0.002984, 0.002608, 0.003271, 0.002638, 0.0004291, 0.0002892, 0.0001179,
      0.0007411, 0.002751, 0.003252, 0.002281, -0.0007137, -0.006395, -0.002275, 0.0008084, -0.001507, -0.0008466, -0.001507,
      0.0008084, -0.002275, -0.006395, -0.0007138, 0.002281, 0.003252, 0.002751, 0.0007409, 0.0001177, -0.0002599, 0.0008195,
      0.002705, 0.002971, 0.001699, 1.645e-05, -0.0002868, -0.003095, 0.0007012, 0.003591, 0.005132, 0.003591, 0.0007012,
      -0.003095, -0.0002868, 1.641e-05, 0.001699, 0.002971, 0.002705, 0.0008196, -0.0002598, -0.001098, 0.0005081, 0.002545,
      0.002477, 0.0008759, -0.001484, -6.583e-05, -0.003955, 0.0001322, 0.002899, 0.004444, 0.002899, 0.0001322, -0.003955,
      -6.583e-05, -0.001484, 0.0008759, 0.002477, 0.002545, 0.0005086, -0.001097, -0.002315, 3.814e-05, 0.002065, 0.001858,
      -0.0008523, -0.003671, 0.001858, 0.004133, -0.00176, 0.0008713, 0.002108, 0.0008713, -0.00176, 0.004133, 0.001858, -0.003671,
      -0.000852, 0.001859, 0.002066, 3.941e-05, -0.002314, -0.003951, -0.0007707, 0.001264, 0.0005487, -0.002742, -0.006695,
      -0.008659, 0.002474, 0.0007033, -0.002762, -0.001595, -0.002762, 0.0007033, 0.002474, -0.008659, -0.006695, -0.002741,
      0.0005459, 0.00127, -0.0007775, -0.003954]
