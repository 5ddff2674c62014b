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
  bias_v: [-250.0, -225.0, -200.0, -175.0, -150.0, -125.0, -100.0, -75.0, -50.0, -25.0, 0.0, 25.0, 50.0, 75.0, 100.0, 125.0,
    150.0, 175.0, 200.0, 225.0, 250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 1
  run_time_s: 120.7
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.00085367, curvature_1_m: 98.0455, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -225.0, speed_m_s: 0.00185272, curvature_1_m: 73.7867, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.003146, curvature_1_m: 44.3692, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -175.0, speed_m_s: 0.00452327, curvature_1_m: 47.3204, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.0110548, curvature_1_m: 60.8709, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -125.0, speed_m_s: 0.0117501, curvature_1_m: 75.4147, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0100041, curvature_1_m: 86.7144, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -75.0, speed_m_s: 0.0103164, curvature_1_m: 55.614, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.00879162, curvature_1_m: 37.7503, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -25.0, speed_m_s: 0.00615345, curvature_1_m: 37.8583, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.0057407, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 25.0, speed_m_s: 0.00615345, curvature_1_m: -37.8583, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.00879162, curvature_1_m: -37.7503, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 75.0, speed_m_s: 0.0103164, curvature_1_m: -55.614, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0100041, curvature_1_m: -86.7144, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 125.0, speed_m_s: 0.0117501, curvature_1_m: -75.4147, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.0110548, curvature_1_m: -60.8709, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 175.0, speed_m_s: 0.00452327, curvature_1_m: -47.3204, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.003146, curvature_1_m: -44.3692, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 225.0, speed_m_s: 0.00185272, curvature_1_m: -73.7867, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.00085367, curvature_1_m: -98.0455, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.0027638, curvature_1_m: 65.1016, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -225.0, speed_m_s: 0.00418987, curvature_1_m: 43.1877, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00525194, curvature_1_m: 54.6921, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -175.0, speed_m_s: 0.0130772, curvature_1_m: 62.4315, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0151292, curvature_1_m: 82.6167, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -125.0, speed_m_s: 0.0143084, curvature_1_m: 92.3849, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0117194, curvature_1_m: 101.708, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -75.0, speed_m_s: 0.0132864, curvature_1_m: 43.9007, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.00990532, curvature_1_m: 38.9414, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -25.0, speed_m_s: 0.00770827, curvature_1_m: 33.2254, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.00889747, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 25.0, speed_m_s: 0.00770827, curvature_1_m: -33.2254, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.00990532, curvature_1_m: -38.9414, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 75.0, speed_m_s: 0.0132864, curvature_1_m: -43.9007, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0117194, curvature_1_m: -101.708, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 125.0, speed_m_s: 0.0143084, curvature_1_m: -92.3849, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0151292, curvature_1_m: -82.6167, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 175.0, speed_m_s: 0.0130772, curvature_1_m: -62.4315, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00525194, curvature_1_m: -54.6921, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 225.0, speed_m_s: 0.00418987, curvature_1_m: -43.1877, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.0027638, curvature_1_m: -65.1016, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00519245, curvature_1_m: 43.8139, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -225.0, speed_m_s: 0.00549373, curvature_1_m: 61.4069, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.0134439, curvature_1_m: 68.2388, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -175.0, speed_m_s: 0.0176456, curvature_1_m: 87.0136, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0187058, curvature_1_m: 96.1164, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -125.0, speed_m_s: 0.016849, curvature_1_m: 103.623, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0152639, curvature_1_m: 77.2849, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -75.0, speed_m_s: 0.014194, curvature_1_m: 49.3075, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0118716, curvature_1_m: 42.4297, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -25.0, speed_m_s: 0.00938015, curvature_1_m: 29.5208, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.00868489, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 25.0, speed_m_s: 0.00938015, curvature_1_m: -29.5208, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0118716, curvature_1_m: -42.4297, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 75.0, speed_m_s: 0.014194, curvature_1_m: -49.3075, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0152639, curvature_1_m: -77.2849, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 125.0, speed_m_s: 0.016849, curvature_1_m: -103.623, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0187058, curvature_1_m: -96.1164, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 175.0, speed_m_s: 0.0176456, curvature_1_m: -87.0136, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.0134439, curvature_1_m: -68.2388, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 225.0, speed_m_s: 0.00549373, curvature_1_m: -61.4069, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00519245, curvature_1_m: -43.8139, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00590056, curvature_1_m: 66.8816, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -225.0, speed_m_s: 0.0126446, curvature_1_m: 75.5381, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0185511, curvature_1_m: 87.0918, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -175.0, speed_m_s: 0.0223035, curvature_1_m: 98.3763, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0223019, curvature_1_m: 104.715, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -125.0, speed_m_s: 0.0196158, curvature_1_m: 109.734, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0175126, curvature_1_m: 70.2874, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -75.0, speed_m_s: 0.0152623, curvature_1_m: 53.6974, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0130145, curvature_1_m: 44.2192, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -25.0, speed_m_s: 0.0111062, curvature_1_m: 27.0539, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0105035, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 25.0, speed_m_s: 0.0111062, curvature_1_m: -27.0539, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0130145, curvature_1_m: -44.2192, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 75.0, speed_m_s: 0.0152623, curvature_1_m: -53.6974, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0175126, curvature_1_m: -70.2874, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 125.0, speed_m_s: 0.0196158, curvature_1_m: -109.734, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0223019, curvature_1_m: -104.715, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 175.0, speed_m_s: 0.0223035, curvature_1_m: -98.3763, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0185511, curvature_1_m: -87.0918, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 225.0, speed_m_s: 0.0126446, curvature_1_m: -75.5381, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00590056, curvature_1_m: -66.8816, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.010115, curvature_1_m: 87.5005, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -225.0, speed_m_s: 0.0191645, curvature_1_m: 82.0377, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0237106, curvature_1_m: 99.7804, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -175.0, speed_m_s: 0.027054, curvature_1_m: 105.248, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.026114, curvature_1_m: 109.36, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -125.0, speed_m_s: 0.0226074, curvature_1_m: 112.947, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0193603, curvature_1_m: 70.3841, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -75.0, speed_m_s: 0.0173118, curvature_1_m: 52.7014, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0141379, curvature_1_m: 45.8483, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -25.0, speed_m_s: 0.0132164, curvature_1_m: 29.3259, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0130203, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 25.0, speed_m_s: 0.0132164, curvature_1_m: -29.3259, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0141379, curvature_1_m: -45.8483, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 75.0, speed_m_s: 0.0173118, curvature_1_m: -52.7014, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0193603, curvature_1_m: -70.3841, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 125.0, speed_m_s: 0.0226074, curvature_1_m: -112.947, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.026114, curvature_1_m: -109.36, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 175.0, speed_m_s: 0.027054, curvature_1_m: -105.248, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0237106, curvature_1_m: -99.7804, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 225.0, speed_m_s: 0.0191645, curvature_1_m: -82.0377, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.010115, curvature_1_m: -87.5005, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.0175533, curvature_1_m: 89.7243, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -225.0, speed_m_s: 0.0236712, curvature_1_m: 94.8868, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.029437, curvature_1_m: 105.793, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -175.0, speed_m_s: 0.0319418, curvature_1_m: 108.998, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0300672, curvature_1_m: 111.998, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -125.0, speed_m_s: 0.0257993, curvature_1_m: 114.463, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0212184, curvature_1_m: 69.1466, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -75.0, speed_m_s: 0.0192693, curvature_1_m: 50.2001, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0158656, curvature_1_m: 44.8165, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -25.0, speed_m_s: 0.0145507, curvature_1_m: 27.4987, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0143857, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 25.0, speed_m_s: 0.0145507, curvature_1_m: -27.4987, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0158656, curvature_1_m: -44.8165, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 75.0, speed_m_s: 0.0192693, curvature_1_m: -50.2001, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0212184, curvature_1_m: -69.1466, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 125.0, speed_m_s: 0.0257993, curvature_1_m: -114.463, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0300672, curvature_1_m: -111.998, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 175.0, speed_m_s: 0.0319418, curvature_1_m: -108.998, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.029437, curvature_1_m: -105.793, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 225.0, speed_m_s: 0.0236712, curvature_1_m: -94.8868, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.0175533, curvature_1_m: -89.7243, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0229525, curvature_1_m: 94.4276, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -225.0, speed_m_s: 0.0285966, curvature_1_m: 104.284, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0353139, curvature_1_m: 108.852, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -175.0, speed_m_s: 0.0369056, curvature_1_m: 111.194, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0341703, curvature_1_m: 113.389, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -125.0, speed_m_s: 0.0291695, curvature_1_m: 114.958, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0230795, curvature_1_m: 67.1276, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -75.0, speed_m_s: 0.0211575, curvature_1_m: 46.3995, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0185383, curvature_1_m: 41.0774, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -25.0, speed_m_s: 0.0163297, curvature_1_m: 24.878, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0159621, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 25.0, speed_m_s: 0.0163297, curvature_1_m: -24.878, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0185383, curvature_1_m: -41.0774, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 75.0, speed_m_s: 0.0211575, curvature_1_m: -46.3995, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0230795, curvature_1_m: -67.1276, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 125.0, speed_m_s: 0.0291695, curvature_1_m: -114.958, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0341703, curvature_1_m: -113.389, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 175.0, speed_m_s: 0.0369056, curvature_1_m: -111.194, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0353139, curvature_1_m: -108.852, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 225.0, speed_m_s: 0.0285966, curvature_1_m: -104.284, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0229525, curvature_1_m: -94.4276, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0279678, curvature_1_m: 98.1809, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -225.0, speed_m_s: 0.0343494, curvature_1_m: 108.266, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0411795, curvature_1_m: 110.563, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -175.0, speed_m_s: 0.0419361, curvature_1_m: 112.409, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0384033, curvature_1_m: 113.997, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -125.0, speed_m_s: 0.0327188, curvature_1_m: 114.742, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0250377, curvature_1_m: 64.3975, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -75.0, speed_m_s: 0.023166, curvature_1_m: 42.0249, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0208655, curvature_1_m: 36.5311, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -25.0, speed_m_s: 0.0194044, curvature_1_m: 21.4032, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.019308, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 25.0, speed_m_s: 0.0194044, curvature_1_m: -21.4032, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0208655, curvature_1_m: -36.5311, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 75.0, speed_m_s: 0.023166, curvature_1_m: -42.0249, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0250377, curvature_1_m: -64.3975, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 125.0, speed_m_s: 0.0327188, curvature_1_m: -114.742, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0384033, curvature_1_m: -113.997, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 175.0, speed_m_s: 0.0419361, curvature_1_m: -112.409, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0411795, curvature_1_m: -110.563, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 225.0, speed_m_s: 0.0343494, curvature_1_m: -108.266, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0279678, curvature_1_m: -98.1809, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0327863, curvature_1_m: 102.59, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -225.0, speed_m_s: 0.0403846, curvature_1_m: 110.354, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0469828, curvature_1_m: 111.622, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -175.0, speed_m_s: 0.0470571, curvature_1_m: 112.987, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0427462, curvature_1_m: 114.144, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -125.0, speed_m_s: 0.0364136, curvature_1_m: 114.161, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0271593, curvature_1_m: 61.0585, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -75.0, speed_m_s: 0.0253467, curvature_1_m: 37.3446, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0231247, curvature_1_m: 31.1913, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -25.0, speed_m_s: 0.0224626, curvature_1_m: 17.3695, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0231061, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 25.0, speed_m_s: 0.0224626, curvature_1_m: -17.3695, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0231247, curvature_1_m: -31.1913, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 75.0, speed_m_s: 0.0253467, curvature_1_m: -37.3446, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0271593, curvature_1_m: -61.0585, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 125.0, speed_m_s: 0.0364136, curvature_1_m: -114.161, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0427462, curvature_1_m: -114.144, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 175.0, speed_m_s: 0.0470571, curvature_1_m: -112.987, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0469828, curvature_1_m: -111.622, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 225.0, speed_m_s: 0.0403846, curvature_1_m: -110.354, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0327863, curvature_1_m: -102.59, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0376652, curvature_1_m: 105.603, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -225.0, speed_m_s: 0.0466141, curvature_1_m: 111.325, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0527325, curvature_1_m: 112.224, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -175.0, speed_m_s: 0.0521399, curvature_1_m: 113.331, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0471342, curvature_1_m: 114.039, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -125.0, speed_m_s: 0.0402592, curvature_1_m: 113.24, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0295402, curvature_1_m: 57.3032, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -75.0, speed_m_s: 0.0281729, curvature_1_m: 49.2611, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0259207, curvature_1_m: 25.68, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -25.0, speed_m_s: 0.025659, curvature_1_m: 13.63, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0260676, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 25.0, speed_m_s: 0.025659, curvature_1_m: -13.63, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0259207, curvature_1_m: -25.68, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 75.0, speed_m_s: 0.0281729, curvature_1_m: -49.2611, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0295402, curvature_1_m: -57.3032, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 125.0, speed_m_s: 0.0402592, curvature_1_m: -113.24, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0471342, curvature_1_m: -114.039, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 175.0, speed_m_s: 0.0521399, curvature_1_m: -113.331, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0527325, curvature_1_m: -112.224, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 225.0, speed_m_s: 0.0466141, curvature_1_m: -111.325, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0376652, curvature_1_m: -105.603, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0426474, curvature_1_m: 107.659, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -225.0, speed_m_s: 0.0527208, curvature_1_m: 111.875, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0583583, curvature_1_m: 112.615, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -175.0, speed_m_s: 0.0572564, curvature_1_m: 113.314, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0516187, curvature_1_m: 113.676, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -125.0, speed_m_s: 0.0442359, curvature_1_m: 112.127, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0336005, curvature_1_m: 64.5123, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -75.0, speed_m_s: 0.0311463, curvature_1_m: 44.852, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0293714, curvature_1_m: 20.4127, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -25.0, speed_m_s: 0.0290572, curvature_1_m: 10.5387, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0290513, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 25.0, speed_m_s: 0.0290572, curvature_1_m: -10.5387, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0293714, curvature_1_m: -20.4127, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 75.0, speed_m_s: 0.0311463, curvature_1_m: -44.852, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0336005, curvature_1_m: -64.5123, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 125.0, speed_m_s: 0.0442359, curvature_1_m: -112.127, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0516187, curvature_1_m: -113.676, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 175.0, speed_m_s: 0.0572564, curvature_1_m: -113.314, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0583583, curvature_1_m: -112.615, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 225.0, speed_m_s: 0.0527208, curvature_1_m: -111.875, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0426474, curvature_1_m: -107.659, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0476825, curvature_1_m: 109.059, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -225.0, speed_m_s: 0.0586744, curvature_1_m: 112.129, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0639742, curvature_1_m: 112.674, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -175.0, speed_m_s: 0.0623321, curvature_1_m: 113.177, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0561669, curvature_1_m: 113.101, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -125.0, speed_m_s: 0.0483464, curvature_1_m: 110.814, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0379103, curvature_1_m: 60.1683, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -75.0, speed_m_s: 0.0346253, curvature_1_m: 40.2825, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.0344125, curvature_1_m: 28.4229, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -25.0, speed_m_s: 0.0322676, curvature_1_m: 8.45357, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.0321108, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 25.0, speed_m_s: 0.0322676, curvature_1_m: -8.45357, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.0344125, curvature_1_m: -28.4229, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 75.0, speed_m_s: 0.0346253, curvature_1_m: -40.2825, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0379103, curvature_1_m: -60.1683, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 125.0, speed_m_s: 0.0483464, curvature_1_m: -110.814, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0561669, curvature_1_m: -113.101, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 175.0, speed_m_s: 0.0623321, curvature_1_m: -113.177, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0639742, curvature_1_m: -112.674, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 225.0, speed_m_s: 0.0586744, curvature_1_m: -112.129, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0476825, curvature_1_m: -109.059, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0526805, curvature_1_m: 109.955, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -225.0, speed_m_s: 0.0644091, curvature_1_m: 112.297, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0694069, curvature_1_m: 112.659, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -175.0, speed_m_s: 0.0673762, curvature_1_m: 112.902, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0607657, curvature_1_m: 112.395, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -125.0, speed_m_s: 0.0525588, curvature_1_m: 109.372, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0444576, curvature_1_m: 60.4991, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -75.0, speed_m_s: 0.0383723, curvature_1_m: 36.3601, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.0386541, curvature_1_m: 24.8199, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -25.0, speed_m_s: 0.0392954, curvature_1_m: 12.5373, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.0399199, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 25.0, speed_m_s: 0.0392954, curvature_1_m: -12.5373, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.0386541, curvature_1_m: -24.8199, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 75.0, speed_m_s: 0.0383723, curvature_1_m: -36.3601, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0444576, curvature_1_m: -60.4991, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 125.0, speed_m_s: 0.0525588, curvature_1_m: -109.372, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0607657, curvature_1_m: -112.395, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 175.0, speed_m_s: 0.0673762, curvature_1_m: -112.902, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0694069, curvature_1_m: -112.659, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 225.0, speed_m_s: 0.0644091, curvature_1_m: -112.297, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0526805, curvature_1_m: -109.955, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0575569, curvature_1_m: 110.51, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -225.0, speed_m_s: 0.0699235, curvature_1_m: 112.286, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0746583, curvature_1_m: 112.583, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -175.0, speed_m_s: 0.0723086, curvature_1_m: 112.615, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0654024, curvature_1_m: 111.53, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -125.0, speed_m_s: 0.0568663, curvature_1_m: 107.862, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0501072, curvature_1_m: 97.932, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -75.0, speed_m_s: 0.0490453, curvature_1_m: 40.6643, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.0433986, curvature_1_m: 21.8647, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -25.0, speed_m_s: 0.0443333, curvature_1_m: 11.2218, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.0449299, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 25.0, speed_m_s: 0.0443333, curvature_1_m: -11.2218, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.0433986, curvature_1_m: -21.8647, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 75.0, speed_m_s: 0.0490453, curvature_1_m: -40.6643, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0501072, curvature_1_m: -97.932, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 125.0, speed_m_s: 0.0568663, curvature_1_m: -107.862, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0654024, curvature_1_m: -111.53, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 175.0, speed_m_s: 0.0723086, curvature_1_m: -112.615, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0746583, curvature_1_m: -112.583, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 225.0, speed_m_s: 0.0699235, curvature_1_m: -112.286, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0575569, curvature_1_m: -110.51, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0622751, curvature_1_m: 110.808, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -225.0, speed_m_s: 0.0750697, curvature_1_m: 112.295, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0797754, curvature_1_m: 112.414, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -175.0, speed_m_s: 0.0771962, curvature_1_m: 112.151, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.069962, curvature_1_m: 110.673, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -125.0, speed_m_s: 0.0612626, curvature_1_m: 106.224, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.0544442, curvature_1_m: 95.4486, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -75.0, speed_m_s: 0.0554643, curvature_1_m: 37.4509, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.0491177, curvature_1_m: 19.6781, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -25.0, speed_m_s: 0.0501142, curvature_1_m: 10.1281, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.0506833, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 25.0, speed_m_s: 0.0501142, curvature_1_m: -10.1281, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.0491177, curvature_1_m: -19.6781, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 75.0, speed_m_s: 0.0554643, curvature_1_m: -37.4509, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.0544442, curvature_1_m: -95.4486, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 125.0, speed_m_s: 0.0612626, curvature_1_m: -106.224, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.069962, curvature_1_m: -110.673, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 175.0, speed_m_s: 0.0771962, curvature_1_m: -112.151, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0797754, curvature_1_m: -112.414, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 225.0, speed_m_s: 0.0750697, curvature_1_m: -112.295, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0622751, curvature_1_m: -110.808, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0667974, curvature_1_m: 110.928, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -225.0, speed_m_s: 0.0801302, curvature_1_m: 112.187, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0847456, curvature_1_m: 112.129, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -175.0, speed_m_s: 0.0820167, curvature_1_m: 111.537, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.074538, curvature_1_m: 109.738, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -125.0, speed_m_s: 0.0656991, curvature_1_m: 104.571, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.0589187, curvature_1_m: 92.9424, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -75.0, speed_m_s: 0.0563517, curvature_1_m: 72.553, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.0644885, curvature_1_m: 22.4945, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -25.0, speed_m_s: 0.062425, curvature_1_m: 10.6154, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.0565646, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 25.0, speed_m_s: 0.062425, curvature_1_m: -10.6154, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.0644885, curvature_1_m: -22.4945, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 75.0, speed_m_s: 0.0563517, curvature_1_m: -72.553, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.0589187, curvature_1_m: -92.9424, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 125.0, speed_m_s: 0.0656991, curvature_1_m: -104.571, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.074538, curvature_1_m: -109.738, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 175.0, speed_m_s: 0.0820167, curvature_1_m: -111.537, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0847456, curvature_1_m: -112.129, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 225.0, speed_m_s: 0.0801302, curvature_1_m: -112.187, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0667974, curvature_1_m: -110.928, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0711079, curvature_1_m: 110.896, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -225.0, speed_m_s: 0.0847984, curvature_1_m: 111.989, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0895042, curvature_1_m: 111.789, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -175.0, speed_m_s: 0.0866117, curvature_1_m: 110.984, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0791194, curvature_1_m: 108.622, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -125.0, speed_m_s: 0.0702225, curvature_1_m: 102.749, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.0635635, curvature_1_m: 90.3163, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -75.0, speed_m_s: 0.0614297, curvature_1_m: 69.3933, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.0720948, curvature_1_m: 27.3307, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -25.0, speed_m_s: 0.0741633, curvature_1_m: 10.4677, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.0755354, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 25.0, speed_m_s: 0.0741633, curvature_1_m: -10.4677, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.0720948, curvature_1_m: -27.3307, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 75.0, speed_m_s: 0.0614297, curvature_1_m: -69.3933, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.0635635, curvature_1_m: -90.3163, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 125.0, speed_m_s: 0.0702225, curvature_1_m: -102.749, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0791194, curvature_1_m: -108.622, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 175.0, speed_m_s: 0.0866117, curvature_1_m: -110.984, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0895111, curvature_1_m: -111.792, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 225.0, speed_m_s: 0.0848215, curvature_1_m: -112.051, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0711079, curvature_1_m: -110.896, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 12.5397, speed_m_s: 0.00254789}
  curvature_1_m:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [67.85041127777758, 65.49148170863307, 65.49148170863307, 65.49148170863307, 34.950620181088055, -34.950623323488756,
      -65.49144695935733, -65.49144695935733, -65.49144695935733, -67.85037177225506]
    - [84.69477129053814, 84.69477129053814, 84.69477129053814, 84.69477129053814, 35.00610003215661, -35.006048955804644,
      -84.69489501840789, -84.69489501840789, -84.69489501840789, -84.69489501840789]
    - [107.53707977871042, 107.53707977871042, 107.53707977871042, 90.9165989019485, 25.698768219859296, -25.698715056696813,
      -90.91678162504043, -107.53729194522201, -107.53729194522201, -107.53729194522201]
    - [118.13918290560429, 118.13918290560429, 118.13918290560429, 82.14222235966369, 13.008088454362635, -13.008260412365331,
      -82.14216657980616, -118.13824237135576, -118.13824237135576, -118.13824237135576]
    - [117.55533790649513, 117.55533790649513, 117.55533790649513, 86.44861991732577, 17.413774095305445, -17.41380664195225,
      -86.44782056387261, -117.55486590357735, -117.55486590357735, -117.55486590357735]
    - [114.87329687095247, 114.87329687095247, 114.87329687095247, 95.90278578373373, 28.75740818933627, -28.756573375838713,
      -95.90185930517598, -114.88360420424664, -114.88360420424664, -114.88360420424664]
  speed_m_s:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [-0.0025239234516967204, -0.00047012964771877067, 0.006847634507201147, 0.01122790592827888, 0.007476805728372324, 0.007476805516701518,
      0.011227894730503375, 0.006847627582614729, -0.0004701049949405213, -0.002523927355580567]
    - [0.00276137902625255, 0.0105205204958429, 0.01783165706094403, 0.015666173562755254, 0.009057721439922279, 0.009057700271477738,
      0.015666146483093765, 0.017831699481884247, 0.010520664411084374, 0.0027616728232249116]
    - [0.019763489296619002, 0.03185229233237657, 0.036528599288903285, 0.023875312859728416, 0.013469080903221235, 0.01346907926728461,
      0.023875364616646695, 0.03652865132385631, 0.03185218430861125, 0.019763546264406465]
    - [0.04488681706671332, 0.05997350818254316, 0.06051558822656537, 0.03948393693159953, 0.02664060677103578, 0.026640681495229933,
      0.039484072230993886, 0.060515373928928445, 0.059972507217232615, 0.04488539723674444]
    - [0.06478561787740555, 0.07981884633303322, 0.07742983183009923, 0.057604498033105106, 0.04727955375404891, 0.04727946372219454,
      0.05760425295457995, 0.07742993693819356, 0.07981959820779187, 0.06478654912307845]
    - [0.07802065690807568, 0.09004219777654185, 0.08649680322703313, 0.07326039588489709, 0.07068951530474274, 0.07068884102578307,
      0.07325897709842122, 0.08649915057162433, 0.09005284169679487, 0.07803514138342477]
  residuals:
    curvature_1_m: [30.2, 7.647, -21.19, -18.17, -4.295, 12.07, 27.99, 5.311, 0.091, 17.4, 7.818e-07, -17.4, -0.091, -5.311,
      -27.99, -12.07, 4.295, 18.17, 21.19, -7.647, -30.2, -11.66, -32.65, -20.79, -12.91, 7.894, 20.27, 35.83, -11.18, -1.093,
      12.0, -9.608e-06, -12.0, 1.093, 11.18, -35.83, -20.27, -7.894, 12.91, 20.79, 32.65, 11.66, -40.78, -22.74, -15.62, 3.582,
      13.89, 25.02, 6.493, -8.693, 1.271, 8.141, -1.542e-05, -8.141, -1.271, 8.693, -6.493, -25.02, -13.89, -3.582, 15.62,
      22.74, 40.78, -24.51, -15.66, -3.75, 8.389, 16.75, 26.56, -3.569, -5.724, 2.935, 5.996, -1.687e-05, -5.996, -2.935,
      5.724, 3.569, -26.56, -16.75, -8.388, 3.75, 15.66, 24.51, -9.722, -15.09, 3.172, 10.02, 17.1, 26.74, -5.09, -6.991,
      5.184, 8.939, -1.419e-05, -8.939, -5.184, 6.991, 5.09, -26.74, -17.1, -10.02, -3.172, 15.09, 9.722, -12.42, -7.155,
      4.466, 9.614, 16.59, 26.37, -6.902, -8.966, 5.265, 8.003, -7.599e-06, -8.003, -5.265, 8.967, 6.902, -26.37, -16.59,
      -9.614, -4.466, 7.155, 12.42, -11.79, -1.802, 3.688, 8.53, 15.68, 25.77, -8.841, -11.79, 2.887, 6.367, 2.573e-06, -6.367,
      -2.887, 11.79, 8.841, -25.77, -15.68, -8.53, -3.688, 1.802, 11.79, -11.33, -1.085, 2.323, 7.189, 14.64, 25.0, -11.1,
      -14.96, -0.2264, 3.877, 1.489e-05, -3.877, 0.2264, 14.96, 11.1, -25.0, -14.64, -7.189, -2.324, 1.085, 11.33, -9.516,
      -1.569, 0.9814, 5.827, 13.65, 24.24, -13.76, -18.39, -4.188, 0.7612, 2.72e-05, -0.7611, 4.188, 18.39, 13.76, -24.24,
      -13.65, -5.827, -0.9817, 1.569, 9.515, -8.481, -2.556, -0.2328, 4.739, 12.78, 23.33, -16.81, -5.334, -8.503, -2.198,
      3.734e-05, 2.199, 8.503, 5.334, 16.81, -23.33, -12.78, -4.74, 0.2323, 2.555, 8.48, -7.866, -3.431, -1.161, 3.691, 11.89,
      22.27, -9.041, -8.883, -12.88, -4.717, 4.313e-05, 4.717, 12.88, 8.883, 9.041, -22.27, -11.89, -3.691, 1.16, 3.431, 7.865,
      -7.448, -4.151, -2.011, 2.817, 10.88, 20.87, -13.16, -13.04, -4.423, -6.505, 4.234e-05, 6.505, 4.423, 13.04, 13.16,
      -20.87, -10.88, -2.818, 2.011, 4.15, 7.448, -7.121, -4.55, -2.58, 2.025, 9.72, 19.06, -13.12, -17.17, -8.159, -2.486,
      2.857e-05, 2.486, 8.159, 17.17, 13.12, -19.06, -9.721, -2.026, 2.579, 4.549, 7.12, -6.706, -4.707, -2.85, 1.416, 8.312,
      16.76, 23.34, -13.89, -12.01, -4.338, -1.106e-05, 4.338, 12.01, 13.89, -23.34, -16.76, -8.312, -1.416, 2.85, 4.707,
      6.706, -6.099, -4.406, -2.846, 0.8016, 6.751, 13.79, 19.03, -19.14, -16.04, -6.55, -8.997e-05, 6.55, 16.03, 19.14, -19.03,
      -13.79, -6.75, -0.8001, 2.848, 4.408, 6.101, -5.205, -3.768, -2.586, 0.1909, 4.883, 10.15, 13.67, 12.71, -16.18, -7.876,
      -0.0002216, 7.876, 16.18, -12.71, -13.67, -10.15, -4.88, -0.1868, 2.591, 3.774, 5.21, -3.978, -2.749, -2.0, -0.2287,
      2.534, 5.54, 6.98, 4.895, -15.61, -10.64, -0.0004193, 10.64, 15.61, -4.896, -6.979, -5.537, -2.528, 0.2368, 2.006, 2.697,
      3.988]
    speed_m_s: [0.003378, 0.001746, -7.488e-05, -0.001601, 0.002779, 0.002206, 0.0001386, 0.000945, 0.0002553, -0.001709,
      -0.001892, -0.001709, 0.0002553, 0.000945, 0.0001386, 0.002206, 0.002779, -0.001601, -7.489e-05, 0.001746, 0.003378,
      0.001997, -0.001233, -0.003771, 0.001596, 0.002358, 0.001277, -0.00071, 0.002047, -2.245e-05, -0.001268, 0.0002433,
      -0.001268, -2.244e-05, 0.002048, -0.00071, 0.001277, 0.002358, 0.001596, -0.003771, -0.001233, 0.001997, 0.0005867,
      -0.005305, -0.001225, 0.001014, 0.001616, 0.0004371, 0.0002979, 0.001045, 0.0004552, -0.0008409, -0.001133, -0.0008409,
      0.0004552, 0.001045, 0.0002979, 0.0004371, 0.001616, 0.001014, -0.001225, -0.005305, 0.0005865, -0.002963, -0.003551,
      -0.001615, 0.0007005, 0.001038, -0.0001029, 5.805e-06, 0.0001322, -1.095e-05, -0.0005109, -0.0006398, -0.0005109, -1.094e-05,
      0.0001322, 5.801e-06, -0.000103, 0.001038, 0.0007004, -0.001615, -0.003552, -0.002963, -0.003296, -0.002415, -0.001813,
      0.0006331, 0.0007854, -0.0003793, -0.0007233, 0.0001032, -0.00064, 3.168e-05, 0.0003708, 3.168e-05, -0.00064, 0.0001032,
      -0.0007233, -0.0003794, 0.0007854, 0.0006331, -0.001813, -0.002415, -0.003296, -0.0005648, -0.003239, -0.001311, 0.0008298,
      0.0007501, -0.0004512, -0.00151, -0.0001429, -0.0008315, -0.0003933, 2.977e-05, -0.0003933, -0.0008315, -0.0001429,
      -0.00151, -0.0004513, 0.0007501, 0.0008299, -0.001311, -0.003239, -0.0005648, 8.942e-05, -0.003559, -0.0005367, 0.001202,
      0.0009065, -0.0003759, -0.002393, -0.0006127, -0.00027, -0.0005881, -0.0003221, -0.0005881, -0.00027, -0.0006127, -0.002393,
      -0.0003759, 0.0009065, 0.001202, -0.0005365, -0.003558, 8.967e-05, 0.0003498, -0.002974, 0.0003228, 0.001706, 0.001195,
      -0.0001966, -0.003328, -0.001166, -0.0002975, 0.0002458, 0.0008207, 0.0002458, -0.0002975, -0.001166, -0.003328, -0.0001966,
      0.001195, 0.001706, 0.0003231, -0.002973, 0.0003502, 0.0003706, -0.002064, 0.001179, 0.002326, 0.00155, 2.983e-06, -0.004303,
      -0.001814, -0.0007046, 0.0007245, 0.002068, 0.0007245, -0.0007047, -0.001814, -0.004303, 2.957e-06, 0.00155, 0.002326,
      0.00118, -0.002064, 0.0003712, 0.0003755, -0.0009541, 0.002004, 0.002894, 0.001865, 0.0001783, -0.005279, -0.002146,
      -0.0009551, 0.0009307, 0.002058, 0.0009307, -0.0009552, -0.002146, -0.005279, 0.0001783, 0.001865, 0.002894, 0.002005,
      -0.0009536, 0.0003762, 0.0003736, 3.956e-06, 0.002691, 0.003441, 0.002145, 0.0002597, -0.004894, -0.002724, -0.0009997,
      0.000856, 0.001576, 0.000856, -0.0009997, -0.002724, -0.004894, 0.0002597, 0.002145, 0.003442, 0.002691, 4.441e-06,
      0.0003742, 0.0002805, 0.0007441, 0.003315, 0.003855, 0.002315, 0.000199, -0.004633, -0.003254, 2.747e-05, 3.673e-05,
      0.0005997, 3.673e-05, 2.746e-05, -0.003254, -0.004633, 0.000199, 0.002315, 0.003855, 0.003315, 0.0007445, 0.000281,
      -5.189e-05, 0.001166, 0.003673, 0.004102, 0.002299, -0.0001214, -0.002626, -0.004117, -0.000434, 0.002291, 0.003611,
      0.002291, -0.000434, -0.004117, -0.002626, -0.0001213, 0.002299, 0.004102, 0.003673, 0.001166, -5.19e-05, -0.0008038,
      0.001238, 0.003747, 0.004058, 0.002, -0.0008496, -0.00221, 0.001074, -0.001407, 0.001448, 0.002685, 0.001448, -0.001407,
      0.001075, -0.00221, -0.0008496, 0.002, 0.004057, 0.003746, 0.001237, -0.0008051, -0.002111, 0.0007796, 0.003562, 0.003745,
      0.001212, -0.002138, -0.004012, 0.0008614, -0.00276, -0.0001376, 0.0009731, -0.0001375, -0.00276, 0.0008617, -0.004012,
      -0.002138, 0.001212, 0.003744, 0.003561, 0.0007768, -0.002114, -0.004109, 4.28e-05, 0.003087, 0.003096, -5.833e-05,
      -0.00418, -0.006795, -0.006314, 0.003847, 0.002943, -0.002532, 0.002943, 0.003847, -0.006313, -0.006794, -0.00418, -5.897e-05,
      0.003094, 0.003084, 3.697e-05, -0.004117, -0.006913, -0.00131, 0.002237, 0.001908, -0.001912, -0.007076, -0.01074, -0.01101,
      0.0006575, 0.003209, 0.004739, 0.00321, 0.0006583, -0.01101, -0.01074, -0.007076, -0.001913, 0.001905, 0.002237, -0.001298,
      -0.006927]
