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
  run_time_s: 35.6
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.000587997, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -225.0, speed_m_s: 0.00180585, curvature_1_m: 63.5416, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.00322398, curvature_1_m: 38.9065, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -175.0, speed_m_s: 0.00472018, curvature_1_m: 46.8769, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.011551, curvature_1_m: 60.0125, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -125.0, speed_m_s: 0.0122827, curvature_1_m: 74.7227, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0104468, curvature_1_m: 86.0709, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -75.0, speed_m_s: 0.0106516, curvature_1_m: 55.3206, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.0089246, curvature_1_m: 37.8439, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -25.0, speed_m_s: 0.00624867, curvature_1_m: 37.9941, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.0059088, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 25.0, speed_m_s: 0.00624867, curvature_1_m: -37.9941, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.0089246, curvature_1_m: -37.8439, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 75.0, speed_m_s: 0.0106516, curvature_1_m: -55.3206, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0104468, curvature_1_m: -86.0709, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 125.0, speed_m_s: 0.0122827, curvature_1_m: -74.7227, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.011551, curvature_1_m: -60.0125, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 175.0, speed_m_s: 0.00472018, curvature_1_m: -46.8769, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.00322398, curvature_1_m: -38.9065, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 225.0, speed_m_s: 0.00180585, curvature_1_m: -63.5416, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.000587997, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.00272786, curvature_1_m: 52.9842, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -225.0, speed_m_s: 0.00423626, curvature_1_m: 39.045, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00548997, curvature_1_m: 54.6655, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -175.0, speed_m_s: 0.0136348, curvature_1_m: 61.6674, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0157631, curvature_1_m: 81.9185, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -125.0, speed_m_s: 0.0149235, curvature_1_m: 91.6719, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0122371, curvature_1_m: 100.698, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -75.0, speed_m_s: 0.0135037, curvature_1_m: 44.323, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0100628, curvature_1_m: 38.9758, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -25.0, speed_m_s: 0.00783459, curvature_1_m: 33.2938, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.00907033, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 25.0, speed_m_s: 0.00783459, curvature_1_m: -33.2938, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0100628, curvature_1_m: -38.9758, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 75.0, speed_m_s: 0.0135037, curvature_1_m: -44.323, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0122371, curvature_1_m: -100.698, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 125.0, speed_m_s: 0.0149235, curvature_1_m: -91.6719, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0157631, curvature_1_m: -81.9185, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 175.0, speed_m_s: 0.0136348, curvature_1_m: -61.6674, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00548997, curvature_1_m: -54.6655, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 225.0, speed_m_s: 0.00423626, curvature_1_m: -39.045, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.00272786, curvature_1_m: -52.9842, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00520217, curvature_1_m: 40.939, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -225.0, speed_m_s: 0.00571251, curvature_1_m: 61.2529, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.0139702, curvature_1_m: 68.1705, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -175.0, speed_m_s: 0.0183456, curvature_1_m: 86.1843, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0194465, curvature_1_m: 95.4991, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -125.0, speed_m_s: 0.0175321, curvature_1_m: 102.836, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0157359, curvature_1_m: 76.7624, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -75.0, speed_m_s: 0.014421, curvature_1_m: 49.8285, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0120363, curvature_1_m: 42.8296, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -25.0, speed_m_s: 0.00950581, curvature_1_m: 29.8135, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0087817, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 25.0, speed_m_s: 0.00950581, curvature_1_m: -29.8135, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0120363, curvature_1_m: -42.8296, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 75.0, speed_m_s: 0.014421, curvature_1_m: -49.8285, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0157359, curvature_1_m: -76.7624, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 125.0, speed_m_s: 0.0175321, curvature_1_m: -102.836, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0194465, curvature_1_m: -95.4991, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 175.0, speed_m_s: 0.0183456, curvature_1_m: -86.1843, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.0139702, curvature_1_m: -68.1705, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 225.0, speed_m_s: 0.00571251, curvature_1_m: -61.2529, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00520217, curvature_1_m: -40.939, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00611564, curvature_1_m: 67.7282, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -225.0, speed_m_s: 0.0132098, curvature_1_m: 75.359, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0193675, curvature_1_m: 86.2024, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -175.0, speed_m_s: 0.0231878, curvature_1_m: 97.4708, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0232236, curvature_1_m: 103.698, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -125.0, speed_m_s: 0.0203993, curvature_1_m: 108.839, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0180002, curvature_1_m: 69.5214, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -75.0, speed_m_s: 0.0156822, curvature_1_m: 53.3181, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0131901, curvature_1_m: 44.6948, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -25.0, speed_m_s: 0.011352, curvature_1_m: 27.1699, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0107336, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 25.0, speed_m_s: 0.011352, curvature_1_m: -27.1699, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0131901, curvature_1_m: -44.6948, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 75.0, speed_m_s: 0.0156822, curvature_1_m: -53.3181, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0180002, curvature_1_m: -69.5214, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 125.0, speed_m_s: 0.0203993, curvature_1_m: -108.839, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0232236, curvature_1_m: -103.698, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 175.0, speed_m_s: 0.0231878, curvature_1_m: -97.4708, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0193675, curvature_1_m: -86.2024, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 225.0, speed_m_s: 0.0132098, curvature_1_m: -75.359, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00611564, curvature_1_m: -67.7282, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.010704, curvature_1_m: 87.0139, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -225.0, speed_m_s: 0.0199287, curvature_1_m: 82.0256, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0245801, curvature_1_m: 99.1175, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -175.0, speed_m_s: 0.0281084, curvature_1_m: 104.291, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0270636, curvature_1_m: 108.676, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -125.0, speed_m_s: 0.0235036, curvature_1_m: 111.934, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0198885, curvature_1_m: 69.5044, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -75.0, speed_m_s: 0.017831, curvature_1_m: 52.1346, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0143212, curvature_1_m: 46.4393, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -25.0, speed_m_s: 0.0133536, curvature_1_m: 29.8164, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0131028, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 25.0, speed_m_s: 0.0133536, curvature_1_m: -29.8164, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0143212, curvature_1_m: -46.4393, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 75.0, speed_m_s: 0.017831, curvature_1_m: -52.1346, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0198885, curvature_1_m: -69.5044, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 125.0, speed_m_s: 0.0235036, curvature_1_m: -111.934, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0270636, curvature_1_m: -108.676, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 175.0, speed_m_s: 0.0281084, curvature_1_m: -104.291, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0245801, curvature_1_m: -99.1175, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 225.0, speed_m_s: 0.0199287, curvature_1_m: -82.0256, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.010704, curvature_1_m: -87.0139, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.018394, curvature_1_m: 89.3098, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -225.0, speed_m_s: 0.0246227, curvature_1_m: 95.0318, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.030466, curvature_1_m: 105.062, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -175.0, speed_m_s: 0.0330131, curvature_1_m: 108.42, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.031216, curvature_1_m: 110.98, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -125.0, speed_m_s: 0.026797, curvature_1_m: 113.417, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0217552, curvature_1_m: 68.3349, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -75.0, speed_m_s: 0.0197715, curvature_1_m: 49.2679, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0163161, curvature_1_m: 44.3631, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -25.0, speed_m_s: 0.0146781, curvature_1_m: 28.0199, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0145031, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 25.0, speed_m_s: 0.0146781, curvature_1_m: -28.0199, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0163161, curvature_1_m: -44.3631, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 75.0, speed_m_s: 0.0197715, curvature_1_m: -49.2679, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0217552, curvature_1_m: -68.3349, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 125.0, speed_m_s: 0.026797, curvature_1_m: -113.417, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.031216, curvature_1_m: -110.98, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 175.0, speed_m_s: 0.0330131, curvature_1_m: -108.42, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.030466, curvature_1_m: -105.062, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 225.0, speed_m_s: 0.0246227, curvature_1_m: -95.0318, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.018394, curvature_1_m: -89.3098, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0239734, curvature_1_m: 94.1641, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -225.0, speed_m_s: 0.029827, curvature_1_m: 104.238, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0364814, curvature_1_m: 108.191, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -175.0, speed_m_s: 0.0382027, curvature_1_m: 110.345, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0354057, curvature_1_m: 112.49, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -125.0, speed_m_s: 0.0302672, curvature_1_m: 113.954, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0236815, curvature_1_m: 66.0691, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -75.0, speed_m_s: 0.0217478, curvature_1_m: 45.2431, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0191791, curvature_1_m: 40.4975, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -25.0, speed_m_s: 0.016797, curvature_1_m: 24.5906, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0165384, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 25.0, speed_m_s: 0.016797, curvature_1_m: -24.5906, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0191791, curvature_1_m: -40.4975, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 75.0, speed_m_s: 0.0217478, curvature_1_m: -45.2431, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0236815, curvature_1_m: -66.0691, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 125.0, speed_m_s: 0.0302672, curvature_1_m: -113.954, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0354057, curvature_1_m: -112.49, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 175.0, speed_m_s: 0.0382027, curvature_1_m: -110.345, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0364814, curvature_1_m: -108.191, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 225.0, speed_m_s: 0.029827, curvature_1_m: -104.238, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0239734, curvature_1_m: -94.1641, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0294581, curvature_1_m: 96.6608, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -225.0, speed_m_s: 0.0357932, curvature_1_m: 107.987, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0424366, curvature_1_m: 110.119, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -175.0, speed_m_s: 0.0433798, curvature_1_m: 111.664, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.039642, curvature_1_m: 113.41, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -125.0, speed_m_s: 0.0339276, curvature_1_m: 113.74, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0257261, curvature_1_m: 63.2815, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -75.0, speed_m_s: 0.0238505, curvature_1_m: 40.7638, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.021426, curvature_1_m: 35.6723, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -25.0, speed_m_s: 0.0201553, curvature_1_m: 20.9382, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0201003, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 25.0, speed_m_s: 0.0201553, curvature_1_m: -20.9382, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.021426, curvature_1_m: -35.6723, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 75.0, speed_m_s: 0.0238505, curvature_1_m: -40.7638, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0257261, curvature_1_m: -63.2815, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 125.0, speed_m_s: 0.0339276, curvature_1_m: -113.74, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.039642, curvature_1_m: -113.41, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 175.0, speed_m_s: 0.0433798, curvature_1_m: -111.664, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0424366, curvature_1_m: -110.119, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 225.0, speed_m_s: 0.0357932, curvature_1_m: -107.987, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0294581, curvature_1_m: -96.6608, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0343324, curvature_1_m: 102.442, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -225.0, speed_m_s: 0.0422073, curvature_1_m: 109.793, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0483974, curvature_1_m: 111.182, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -175.0, speed_m_s: 0.0484678, curvature_1_m: 112.502, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0441555, curvature_1_m: 113.452, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -125.0, speed_m_s: 0.0377354, curvature_1_m: 113.189, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0279419, curvature_1_m: 59.8115, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -75.0, speed_m_s: 0.0260878, curvature_1_m: 36.1639, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0238592, curvature_1_m: 30.1785, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -25.0, speed_m_s: 0.0232273, curvature_1_m: 16.7279, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0239095, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 25.0, speed_m_s: 0.0232273, curvature_1_m: -16.7279, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0238592, curvature_1_m: -30.1785, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 75.0, speed_m_s: 0.0260878, curvature_1_m: -36.1639, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0279419, curvature_1_m: -59.8115, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 125.0, speed_m_s: 0.0377354, curvature_1_m: -113.189, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0441555, curvature_1_m: -113.452, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 175.0, speed_m_s: 0.0484678, curvature_1_m: -112.502, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0483974, curvature_1_m: -111.182, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 225.0, speed_m_s: 0.0422073, curvature_1_m: -109.793, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0343324, curvature_1_m: -102.442, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0395648, curvature_1_m: 105.782, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -225.0, speed_m_s: 0.0484513, curvature_1_m: 110.86, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0541888, curvature_1_m: 111.861, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -175.0, speed_m_s: 0.0538148, curvature_1_m: 112.539, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.048748, curvature_1_m: 113.144, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -125.0, speed_m_s: 0.041702, curvature_1_m: 112.302, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0304548, curvature_1_m: 56.0275, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -75.0, speed_m_s: 0.0290261, curvature_1_m: 48.4406, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0269341, curvature_1_m: 24.2841, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -25.0, speed_m_s: 0.0266827, curvature_1_m: 12.8941, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0269371, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 25.0, speed_m_s: 0.0266827, curvature_1_m: -12.8941, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0269341, curvature_1_m: -24.2841, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 75.0, speed_m_s: 0.0290261, curvature_1_m: -48.4406, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0304548, curvature_1_m: -56.0275, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 125.0, speed_m_s: 0.041702, curvature_1_m: -112.302, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.048748, curvature_1_m: -113.144, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 175.0, speed_m_s: 0.0538148, curvature_1_m: -112.539, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0541888, curvature_1_m: -111.861, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 225.0, speed_m_s: 0.0484513, curvature_1_m: -110.86, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0395648, curvature_1_m: -105.782, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0449872, curvature_1_m: 108.043, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -225.0, speed_m_s: 0.0546619, curvature_1_m: 111.448, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0600807, curvature_1_m: 112.111, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -175.0, speed_m_s: 0.0588594, curvature_1_m: 112.838, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0533843, curvature_1_m: 112.759, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -125.0, speed_m_s: 0.0458302, curvature_1_m: 111.122, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0332828, curvature_1_m: 52.1796, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -75.0, speed_m_s: 0.032306, curvature_1_m: 43.6794, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0305609, curvature_1_m: 19.0333, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -25.0, speed_m_s: 0.0300695, curvature_1_m: 10.1497, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0300637, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 25.0, speed_m_s: 0.0300695, curvature_1_m: -10.1497, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0305609, curvature_1_m: -19.0333, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 75.0, speed_m_s: 0.032306, curvature_1_m: -43.6794, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0332828, curvature_1_m: -52.1796, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 125.0, speed_m_s: 0.0458302, curvature_1_m: -111.122, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0533843, curvature_1_m: -112.759, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 175.0, speed_m_s: 0.0588594, curvature_1_m: -112.838, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0600807, curvature_1_m: -112.111, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 225.0, speed_m_s: 0.0546619, curvature_1_m: -111.448, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0449872, curvature_1_m: -108.043, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0503963, curvature_1_m: 109.243, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -225.0, speed_m_s: 0.0607514, curvature_1_m: 111.856, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0657131, curvature_1_m: 112.148, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -175.0, speed_m_s: 0.0641816, curvature_1_m: 112.697, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0580574, curvature_1_m: 112.241, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -125.0, speed_m_s: 0.0500675, curvature_1_m: 109.807, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0399516, curvature_1_m: 58.7093, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -75.0, speed_m_s: 0.0358828, curvature_1_m: 39.3968, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.03579, curvature_1_m: 27.6958, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -25.0, speed_m_s: 0.0332264, curvature_1_m: 8.25769, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.0332238, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 25.0, speed_m_s: 0.0332264, curvature_1_m: -8.25769, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.03579, curvature_1_m: -27.6958, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 75.0, speed_m_s: 0.0358828, curvature_1_m: -39.3968, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0399516, curvature_1_m: -58.7093, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 125.0, speed_m_s: 0.0500675, curvature_1_m: -109.807, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0580574, curvature_1_m: -112.241, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 175.0, speed_m_s: 0.0641816, curvature_1_m: -112.697, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0657131, curvature_1_m: -112.148, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 225.0, speed_m_s: 0.0607514, curvature_1_m: -111.856, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0503963, curvature_1_m: -109.243, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0557785, curvature_1_m: 110.127, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -225.0, speed_m_s: 0.0665134, curvature_1_m: 112.004, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.071314, curvature_1_m: 112.247, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -175.0, speed_m_s: 0.0693716, curvature_1_m: 112.38, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.062734, curvature_1_m: 111.662, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -125.0, speed_m_s: 0.0544514, curvature_1_m: 108.34, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0454007, curvature_1_m: 54.8113, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -75.0, speed_m_s: 0.0399146, curvature_1_m: 35.4426, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.0401535, curvature_1_m: 24.2644, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -25.0, speed_m_s: 0.0410838, curvature_1_m: 12.159, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.041738, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 25.0, speed_m_s: 0.0410838, curvature_1_m: -12.159, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.0401535, curvature_1_m: -24.2644, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 75.0, speed_m_s: 0.0399146, curvature_1_m: -35.4426, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0454007, curvature_1_m: -54.8113, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 125.0, speed_m_s: 0.0544514, curvature_1_m: -108.34, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.062734, curvature_1_m: -111.662, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 175.0, speed_m_s: 0.0693716, curvature_1_m: -112.38, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.071314, curvature_1_m: -112.247, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 225.0, speed_m_s: 0.0665134, curvature_1_m: -112.004, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0557785, curvature_1_m: -110.127, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0611434, curvature_1_m: 110.821, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -225.0, speed_m_s: 0.0721918, curvature_1_m: 112.067, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0768109, curvature_1_m: 112.108, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -175.0, speed_m_s: 0.0744443, curvature_1_m: 112.006, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0673585, curvature_1_m: 110.96, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -125.0, speed_m_s: 0.0588605, curvature_1_m: 106.935, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0543145, curvature_1_m: 67.0096, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -75.0, speed_m_s: 0.0517892, curvature_1_m: 39.6537, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.0456511, curvature_1_m: 21.1433, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -25.0, speed_m_s: 0.0467202, curvature_1_m: 10.8749, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.047588, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 25.0, speed_m_s: 0.0467202, curvature_1_m: -10.8749, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.0456511, curvature_1_m: -21.1433, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 75.0, speed_m_s: 0.0517892, curvature_1_m: -39.6537, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0543145, curvature_1_m: -67.0096, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 125.0, speed_m_s: 0.0588605, curvature_1_m: -106.935, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0673585, curvature_1_m: -110.96, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 175.0, speed_m_s: 0.0744443, curvature_1_m: -112.006, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0768109, curvature_1_m: -112.108, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 225.0, speed_m_s: 0.0721918, curvature_1_m: -112.067, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0611434, curvature_1_m: -110.821, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0662713, curvature_1_m: 111.155, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -225.0, speed_m_s: 0.0776289, curvature_1_m: 112.024, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0819962, curvature_1_m: 111.95, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -175.0, speed_m_s: 0.079427, curvature_1_m: 111.594, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0721695, curvature_1_m: 109.817, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -125.0, speed_m_s: 0.0634436, curvature_1_m: 105.21, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.0566364, curvature_1_m: 94.234, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -75.0, speed_m_s: 0.0585944, curvature_1_m: 36.6129, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.0516541, curvature_1_m: 19.0472, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -25.0, speed_m_s: 0.0527683, curvature_1_m: 9.80415, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.0536741, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 25.0, speed_m_s: 0.0527683, curvature_1_m: -9.80415, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.0516541, curvature_1_m: -19.0472, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 75.0, speed_m_s: 0.0585944, curvature_1_m: -36.6129, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.0566364, curvature_1_m: -94.234, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 125.0, speed_m_s: 0.0634436, curvature_1_m: -105.21, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0721695, curvature_1_m: -109.817, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 175.0, speed_m_s: 0.079427, curvature_1_m: -111.594, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0819962, curvature_1_m: -111.95, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 225.0, speed_m_s: 0.0776289, curvature_1_m: -112.024, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0662713, curvature_1_m: -111.155, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0711377, curvature_1_m: 111.135, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -225.0, speed_m_s: 0.082797, curvature_1_m: 111.899, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0870363, curvature_1_m: 111.677, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -175.0, speed_m_s: 0.0843861, curvature_1_m: 111.037, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0770081, curvature_1_m: 108.856, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -125.0, speed_m_s: 0.0681163, curvature_1_m: 103.458, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.0612995, curvature_1_m: 91.7338, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -75.0, speed_m_s: 0.0660387, curvature_1_m: 46.617, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.0682123, curvature_1_m: 21.9116, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -25.0, speed_m_s: 0.0634331, curvature_1_m: 9.89641, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.0595421, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 25.0, speed_m_s: 0.0634331, curvature_1_m: -9.89641, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.0682123, curvature_1_m: -21.9116, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 75.0, speed_m_s: 0.0660387, curvature_1_m: -46.617, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.0612995, curvature_1_m: -91.7338, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 125.0, speed_m_s: 0.0681163, curvature_1_m: -103.458, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0770081, curvature_1_m: -108.856, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 175.0, speed_m_s: 0.0843861, curvature_1_m: -111.037, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0870363, curvature_1_m: -111.677, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 225.0, speed_m_s: 0.082797, curvature_1_m: -111.899, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0711377, curvature_1_m: -111.135, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0758858, curvature_1_m: 111.158, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -225.0, speed_m_s: 0.0876492, curvature_1_m: 111.708, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0919296, curvature_1_m: 111.375, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -175.0, speed_m_s: 0.0891146, curvature_1_m: 110.444, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0814573, curvature_1_m: 108.023, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -125.0, speed_m_s: 0.0728293, curvature_1_m: 101.591, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.0661223, curvature_1_m: 89.1719, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -75.0, speed_m_s: 0.064127, curvature_1_m: 68.3542, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.0762271, curvature_1_m: 25.6171, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -25.0, speed_m_s: 0.0784764, curvature_1_m: 10.1682, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.0800086, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 25.0, speed_m_s: 0.0784764, curvature_1_m: -10.1682, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.0762271, curvature_1_m: -25.6171, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 75.0, speed_m_s: 0.064127, curvature_1_m: -68.3542, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.0661223, curvature_1_m: -89.1719, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 125.0, speed_m_s: 0.0728293, curvature_1_m: -101.591, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0814573, curvature_1_m: -108.023, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 175.0, speed_m_s: 0.0890915, curvature_1_m: -110.455, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0918992, curvature_1_m: -111.35, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 225.0, speed_m_s: 0.0876409, curvature_1_m: -111.696, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0758889, curvature_1_m: -111.195, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 12.4413, speed_m_s: 0.0026128}
  curvature_1_m:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [60.233199057637584, 60.233199057637584, 60.233199057637584, 60.233199057637584, 34.558518544597966, -34.558518410754026,
      -60.23319532368741, -60.23319532368741, -60.23319532368741, -60.23319532368741]
    - [83.72277369453613, 83.72277369453613, 83.72277369453613, 83.72277369453613, 35.51128851338231, -35.51128151439477,
      -83.72279365033378, -83.72279365033378, -83.72279365033378, -83.72279365033378]
    - [107.49905792484587, 107.49905792484587, 107.49905792484587, 89.95456195463588, 25.84365460564246, -25.84364760698554,
      -89.95458616576224, -107.49909005623668, -107.49909005623668, -107.49909005623668]
    - [117.86480183867585, 117.86480183867585, 117.86480183867585, 78.179168969574, 11.672931534211493, -11.67295611154411,
      -78.1791487067003, -117.86466247244792, -117.86466247244792, -117.86466247244792]
    - [117.26788507132723, 117.26788507132723, 117.26788507132723, 79.64339063226618, 13.961048025269996, -13.961058701800624,
      -79.6432910461334, -117.26781046322601, -117.26781046322601, -117.26781046322601]
    - [114.99836536212088, 114.99836536212088, 114.99836536212088, 92.1799551635782, 25.92679512990239, -25.926665507646405,
      -92.17999671496831, -114.99988010530883, -114.99988010530883, -114.99988010530883]
  speed_m_s:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [-0.0029581098436123267, -0.0005416123268852692, 0.007222442090259976, 0.011686538830646534, 0.007603891485376421, 0.007603908516538485,
      0.011686579192231476, 0.0072224490024396515, -0.0005416429024126604, -0.0029580800298721274]
    - [0.0027470043753302295, 0.010976344175173888, 0.01863770078024248, 0.01618938515748456, 0.009071526581134933, 0.009071530945769478,
      0.01618932938594385, 0.018637539144569962, 0.010976172812401819, 0.002746882051688493]
    - [0.020709550444952124, 0.03300919731922167, 0.03778836587759272, 0.02462488258921272, 0.013659498050332106, 0.013659422219549711,
      0.02462470848125927, 0.03778834067556108, 0.03300934610575297, 0.020709439428670606]
    - [0.047364271523584814, 0.06194182568132624, 0.06233405121283196, 0.04102369387665735, 0.027657268569493826, 0.027657312754312928,
      0.04102414451490285, 0.062335118075143886, 0.06194306920203607, 0.04736471153117039]
    - [0.06840920928801039, 0.08230486206659601, 0.07972085273345261, 0.06040881708623343, 0.049898390820996605, 0.04989867634462321,
      0.060409088643301, 0.0797194906388044, 0.08230337452868702, 0.06840941529556578]
    - [0.08181584042990825, 0.09263555630419415, 0.08887657824154907, 0.07678511179131753, 0.07484774317105666, 0.07484788762935743,
      0.07678148930732778, 0.08886219292461826, 0.09262041681297549, 0.08181245627609389]
  residuals:
    curvature_1_m: [null, 3.308, -21.33, -13.36, 0.05315, 16.29, 31.53, 8.013, 1.892, 18.23, -1.419e-07, -18.23, -1.892, -8.013,
      -31.53, -16.29, -0.05315, 13.36, 21.33, -3.308, null, -19.29, -33.22, -17.56, -10.44, 10.41, 22.58, 37.36, -8.999, -0.1317,
      12.4, -1.418e-06, -12.4, 0.1317, 8.999, -37.36, -22.58, -10.41, 10.44, 17.56, 33.22, 19.29, -41.22, -20.88, -13.8, 4.649,
      15.19, 26.06, 7.493, -7.17, 2.136, 8.558, -2.115e-06, -8.558, -2.136, 7.17, -7.493, -26.06, -15.19, -4.649, 13.8, 20.88,
      41.22, -22.45, -14.77, -3.592, 8.579, 16.9, 26.84, -3.338, -5.467, 3.668, 6.152, -2.252e-06, -6.152, -3.668, 5.467,
      3.338, -26.84, -16.9, -8.579, 3.592, 14.77, 22.45, -9.609, -14.52, 3.113, 9.754, 17.25, 26.65, -5.127, -6.993, 6.02,
      9.479, -1.849e-06, -9.479, -6.02, 6.993, 5.127, -26.65, -17.25, -9.754, -3.113, 14.52, 9.609, -12.48, -6.652, 4.145,
      9.585, 16.34, 26.28, -6.776, -9.208, 5.175, 8.645, -9.245e-07, -8.645, -5.175, 9.208, 6.776, -26.28, -16.34, -9.585,
      -4.145, 6.652, 12.48, -11.8, -1.587, 3.358, 8.206, 15.62, 25.88, -8.736, -12.02, 2.86, 6.307, 4.887e-07, -6.307, -2.86,
      12.02, 8.736, -25.88, -15.62, -8.206, -3.358, 1.587, 11.8, -12.65, -1.152, 2.187, 7.004, 15.03, 25.36, -10.75, -15.0,
      -0.2943, 3.772, 2.216e-06, -3.772, 0.2943, 15.0, 10.75, -25.36, -15.03, -7.004, -2.187, 1.152, 12.65, -9.479, -1.927,
      0.8628, 5.984, 14.13, 24.93, -13.16, -17.98, -4.125, 0.6359, 3.99e-06, -0.6358, 4.125, 17.98, 13.16, -24.93, -14.13,
      -5.984, -0.8629, 1.927, 9.479, -8.105, -2.803, -0.232, 4.706, 13.3, 24.43, -15.8, -4.145, -8.491, -2.235, 5.543e-06,
      2.235, 8.491, 4.145, 15.8, -24.43, -13.3, -4.706, 0.232, 2.803, 8.105, -7.261, -3.612, -1.244, 4.113, 12.66, 23.71,
      -18.6, -7.57, -12.48, -4.197, 6.605e-06, 4.197, 12.48, 7.57, 18.6, -23.71, -12.66, -4.113, 1.244, 3.612, 7.261, -7.019,
      -4.149, -2.055, 3.384, 12.0, 22.76, -11.31, -10.91, -2.942, -5.556, 6.897e-06, 5.556, 2.942, 10.91, 11.31, -22.76, -12.0,
      -3.384, 2.055, 4.149, 7.019, -6.692, -4.55, -2.46, 2.684, 11.25, 21.35, -14.97, -14.54, -6.076, -1.474, 5.422e-06, 1.474,
      6.076, 14.54, 14.97, -21.35, -11.25, -2.684, 2.46, 4.55, 6.692, -6.153, -4.647, -2.783, 2.06, 10.18, 19.45, -3.36, -10.96,
      -9.743, -3.086, 7.237e-08, 3.086, 9.743, 10.96, 3.36, -19.45, -10.18, -2.06, 2.783, 4.647, 6.153, -5.57, -4.457, -2.822,
      1.461, 8.328, 16.43, 22.13, -15.89, -13.5, -5.156, -1.135e-05, 5.156, 13.5, 15.89, -22.13, -16.43, -8.328, -1.461, 2.822,
      4.457, 5.57, -4.933, -3.956, -2.689, 0.7102, 6.149, 12.34, 16.43, -9.363, -13.7, -6.894, -3.106e-05, 6.894, 13.7, 9.363,
      -16.43, -12.34, -6.149, -0.7096, 2.69, 3.956, 4.934, -3.84, -3.127, -2.319, -0.1522, 3.436, 6.82, 8.892, 6.974, -14.73,
      -9.446, -6.125e-05, 9.446, 14.73, -6.974, -8.892, -6.819, -3.435, 0.1423, 2.346, 3.141, 3.805]
    speed_m_s: [0.003546, 0.001802, -0.0001336, -0.001699, 0.002893, 0.002332, 0.0002062, 0.0009772, 0.0001672, -0.001775,
      -0.001865, -0.001775, 0.0001672, 0.0009772, 0.0002062, 0.002332, 0.002893, -0.001699, -0.0001336, 0.001802, 0.003546,
      0.002153, -0.001342, -0.00391, 0.001659, 0.002462, 0.001391, -0.0006121, 0.001954, -6.728e-05, -0.001269, 0.0003148,
      -0.001269, -6.728e-05, 0.001954, -0.0006121, 0.001391, 0.002462, 0.001659, -0.00391, -0.001342, 0.002153, 0.0005352,
      -0.00548, -0.001287, 0.001045, 0.001695, 0.0005285, 0.0002937, 0.0009314, 0.0004059, -0.0008431, -0.001135, -0.0008431,
      0.000406, 0.0009314, 0.0002938, 0.0005285, 0.001695, 0.001045, -0.001286, -0.00548, 0.0005353, -0.003072, -0.003603,
      -0.001573, 0.0007629, 0.001176, -3.542e-06, -5.132e-05, 0.0001608, -8.878e-05, -0.0004257, -0.000539, -0.0004256, -8.875e-05,
      0.0001608, -5.126e-05, -3.477e-06, 0.001176, 0.0007629, -0.001573, -0.003603, -0.003072, -0.0033, -0.002476, -0.001885,
      0.0007267, 0.0008358, -0.0002632, -0.0008211, 0.00016, -0.0007746, -5.246e-05, 0.0002644, -5.244e-05, -0.0007746, 0.0001601,
      -0.000821, -0.0002631, 0.0008358, 0.0007267, -0.001885, -0.002476, -0.0033, -0.0005926, -0.003312, -0.00138, 0.0008103,
      0.0008863, -0.0003357, -0.001694, -0.0001929, -0.0007857, -0.0005724, -0.0001262, -0.0005724, -0.0007856, -0.0001929,
      -0.001694, -0.0003357, 0.0008863, 0.0008102, -0.00138, -0.003312, -0.0005926, -3.728e-05, -0.003547, -0.000615, 0.001282,
      0.001014, -0.0002712, -0.002621, -0.0006822, -0.0001406, -0.0005335, -0.0001252, -0.0005335, -0.0001406, -0.0006822,
      -0.002621, -0.0002713, 0.001014, 0.001282, -0.0006152, -0.003547, -3.729e-05, 0.0004097, -0.002938, 0.0001898, 0.001806,
      0.001183, -0.000104, -0.003595, -0.00127, -0.0003777, 0.0004542, 0.001104, 0.0004542, -0.0003778, -0.00127, -0.003595,
      -0.0001042, 0.001183, 0.001805, 0.0001894, -0.002939, 0.0004096, 0.0001992, -0.001837, 0.001062, 0.002264, 0.001579,
      6.961e-05, -0.004624, -0.002015, -0.0007689, 0.0007867, 0.002201, 0.0007867, -0.000769, -0.002015, -0.004624, 6.939e-05,
      0.001579, 0.002263, 0.001061, -0.001838, 0.0001991, 0.0002655, -0.0008991, 0.001787, 0.002962, 0.001955, 0.0002074,
      -0.005643, -0.002421, -0.0009333, 0.001055, 0.002059, 0.001055, -0.0009333, -0.002421, -0.005643, 0.0002071, 0.001955,
      0.002961, 0.001786, -0.0008996, 0.0002653, 0.0004063, -2.357e-05, 0.002596, 0.003297, 0.002231, 0.0002585, -0.006695,
      -0.002915, -0.001035, 0.0007298, 0.001478, 0.0007297, -0.001035, -0.002915, -0.006696, 0.0002582, 0.00223, 0.003297,
      0.002596, -2.4e-05, 0.000406, 0.0003837, 0.0006648, 0.003091, 0.003808, 0.002351, 0.0001161, -0.004317, -0.003611, -9.99e-05,
      -0.000432, 0.0003113, -0.0004321, -0.0001, -0.003611, -0.004317, 0.0001159, 0.00235, 0.003807, 0.003091, 0.0006645,
      0.0003834, 0.0001319, 0.0009279, 0.003471, 0.004043, 0.002221, -0.0002694, -0.003687, -0.004502, -0.0007748, 0.002303,
      0.003675, 0.002303, -0.0007749, -0.004502, -0.003687, -0.0002694, 0.002221, 0.004043, 0.003471, 0.0009281, 0.0001317,
      -0.0004188, 0.0009869, 0.003647, 0.00398, 0.001705, -0.001158, -0.0003256, 0.001524, -0.001397, 0.001634, 0.003157,
      0.001634, -0.001398, 0.001524, -0.0003254, -0.001157, 0.001706, 0.003981, 0.003649, 0.0009882, -0.0004188, -0.00157,
      0.000662, 0.003399, 0.003606, 0.0009578, -0.002543, -0.004502, 0.00127, -0.002948, -0.000201, 0.001249, -0.000201, -0.002948,
      0.00127, -0.004502, -0.002541, 0.0009605, 0.003609, 0.003403, 0.0006653, -0.001569, -0.003427, -9.693e-05, 0.00288,
      0.002949, -0.0002634, -0.004651, -0.007497, 0.0001564, 0.004272, 0.0006085, -0.002912, 0.0006086, 0.004273, 0.0001575,
      -0.007495, -0.004648, -0.0002579, 0.002956, 0.002887, -9.028e-05, -0.003426, -0.00593, -0.001359, 0.002073, 0.001765,
      -0.002459, -0.007676, -0.0117, -0.0121, 0.000813, 0.003429, 0.00508, 0.00343, 0.000814, -0.0121, -0.0117, -0.007669,
      -0.002449, 0.001754, 0.002057, -0.001355, -0.005924]
