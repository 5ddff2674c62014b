# Calibration table of the turning-radius lookup: robot tethered, substrate paper, 160 Hz square. Written by `calibrate` (docs/calibration.md).
format: footpad_robot/calibration_table/1
robot: tethered
substrate: paper
frequency_hz: 160.0
waveform: square
min_speed_m_s: 0.0006
provenance:
  command: calibrate --robot tethered --substrate paper --freq 160 --seconds 6 --out config/calibration/tethered_paper_160.yaml
  vpp: [100.0, 125.0, 150.0, 175.0, 200.0, 225.0, 250.0, 275.0, 300.0, 325.0, 350.0, 375.0, 400.0, 425.0, 450.0, 475.0, 500.0]
  bias_v: [-250.0, -225.0, -200.0, -175.0, -150.0, -125.0, -100.0, -75.0, -50.0, -25.0, 0.0, 25.0, 50.0, 75.0, 100.0, 125.0,
    150.0, 175.0, 200.0, 225.0, 250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 2
  run_time_s: 10.2
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.000162265, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -225.0, speed_m_s: 0.000240533, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.000677628, curvature_1_m: -5.0217, direction: cw, source: sim}
- {vpp: 100.0, bias_v: -175.0, speed_m_s: 0.00319906, curvature_1_m: -2.21198, direction: cw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.0100489, curvature_1_m: 18.375, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -125.0, speed_m_s: 0.0184907, curvature_1_m: 37.3412, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0242012, curvature_1_m: 44.1248, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -75.0, speed_m_s: 0.0121752, curvature_1_m: 38.3227, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.0103007, curvature_1_m: 40.4357, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -25.0, speed_m_s: 0.00896962, curvature_1_m: 23.6006, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.0096713, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 25.0, speed_m_s: 0.00896962, curvature_1_m: -23.6006, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.0103007, curvature_1_m: -40.4357, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 75.0, speed_m_s: 0.0121752, curvature_1_m: -38.3227, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0242012, curvature_1_m: -44.1248, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 125.0, speed_m_s: 0.0184907, curvature_1_m: -37.3412, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.0100489, curvature_1_m: -18.375, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 175.0, speed_m_s: 0.00319906, curvature_1_m: 2.21198, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.000677628, curvature_1_m: 5.0217, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 225.0, speed_m_s: 0.000240533, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.000162265, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.000336588, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -225.0, speed_m_s: 0.000882092, curvature_1_m: -5.27594, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00319769, curvature_1_m: -1.15936, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -175.0, speed_m_s: 0.00950945, curvature_1_m: 21.0487, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0179548, curvature_1_m: 41.7775, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -125.0, speed_m_s: 0.0256086, curvature_1_m: 50.6099, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0253184, curvature_1_m: 45.149, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -75.0, speed_m_s: 0.0148214, curvature_1_m: 36.4907, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0126145, curvature_1_m: 34.3234, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -25.0, speed_m_s: 0.0149702, curvature_1_m: 4.92294, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.015747, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 25.0, speed_m_s: 0.0149702, curvature_1_m: -4.92294, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0126145, curvature_1_m: -34.3234, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 75.0, speed_m_s: 0.0148214, curvature_1_m: -36.4907, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0253184, curvature_1_m: -45.149, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 125.0, speed_m_s: 0.0256086, curvature_1_m: -50.6099, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0179548, curvature_1_m: -41.7775, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 175.0, speed_m_s: 0.00950945, curvature_1_m: -21.0487, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00319769, curvature_1_m: 1.15936, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 225.0, speed_m_s: 0.000882092, curvature_1_m: 5.27594, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.000336588, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.000921073, curvature_1_m: -0.710527, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -225.0, speed_m_s: 0.00284731, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.00821668, curvature_1_m: 23.3009, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -175.0, speed_m_s: 0.0162722, curvature_1_m: 45.9847, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0245261, curvature_1_m: 54.7191, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -125.0, speed_m_s: 0.0327702, curvature_1_m: 56.0241, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0232387, curvature_1_m: 39.2058, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -75.0, speed_m_s: 0.017641, curvature_1_m: 32.8093, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0220604, curvature_1_m: 21.8482, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -25.0, speed_m_s: 0.0253156, curvature_1_m: 3.03104, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0261326, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 25.0, speed_m_s: 0.0253156, curvature_1_m: -3.03104, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0220604, curvature_1_m: -21.8482, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 75.0, speed_m_s: 0.017641, curvature_1_m: -32.8093, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0232387, curvature_1_m: -39.2058, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 125.0, speed_m_s: 0.0327702, curvature_1_m: -56.0241, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0245261, curvature_1_m: -54.7191, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 175.0, speed_m_s: 0.0162722, curvature_1_m: -45.9847, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.00821668, curvature_1_m: -23.3009, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 225.0, speed_m_s: 0.00284731, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.000921073, curvature_1_m: 0.710527, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00238357, curvature_1_m: 1.11288, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -225.0, speed_m_s: 0.00663568, curvature_1_m: 25.4659, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0138642, curvature_1_m: 49.9769, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -175.0, speed_m_s: 0.0223515, curvature_1_m: 59.98, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0310128, curvature_1_m: 61.5463, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -125.0, speed_m_s: 0.039454, curvature_1_m: 58.8472, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0257844, curvature_1_m: 36.4818, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -75.0, speed_m_s: 0.0208899, curvature_1_m: 30.2156, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0249473, curvature_1_m: 21.3646, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -25.0, speed_m_s: 0.0177373, curvature_1_m: 11.8224, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.025801, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 25.0, speed_m_s: 0.0177373, curvature_1_m: -11.8224, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0249473, curvature_1_m: -21.3646, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 75.0, speed_m_s: 0.0208899, curvature_1_m: -30.2156, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0257844, curvature_1_m: -36.4818, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 125.0, speed_m_s: 0.039454, curvature_1_m: -58.8472, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0310128, curvature_1_m: -61.5463, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 175.0, speed_m_s: 0.0223515, curvature_1_m: -59.98, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0138642, curvature_1_m: -49.9769, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 225.0, speed_m_s: 0.00663568, curvature_1_m: -25.4659, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00238357, curvature_1_m: -1.11288, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.00510453, curvature_1_m: 27.7598, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -225.0, speed_m_s: 0.0112004, curvature_1_m: 54.0733, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0194569, curvature_1_m: 67.1401, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -175.0, speed_m_s: 0.028288, curvature_1_m: 66.5757, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.037424, curvature_1_m: 65.1424, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -125.0, speed_m_s: 0.0458692, curvature_1_m: 60.3546, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0311521, curvature_1_m: 35.2583, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -75.0, speed_m_s: 0.0245884, curvature_1_m: 27.6521, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0314147, curvature_1_m: 23.0138, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -25.0, speed_m_s: 0.0290089, curvature_1_m: 8.14087, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0280268, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 25.0, speed_m_s: 0.0290089, curvature_1_m: -8.14087, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0314147, curvature_1_m: -23.0138, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 75.0, speed_m_s: 0.0245884, curvature_1_m: -27.6521, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0311521, curvature_1_m: -35.2583, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 125.0, speed_m_s: 0.0458692, curvature_1_m: -60.3546, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.037424, curvature_1_m: -65.1424, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 175.0, speed_m_s: 0.028288, curvature_1_m: -66.5757, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0194569, curvature_1_m: -67.1401, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 225.0, speed_m_s: 0.0112004, curvature_1_m: -54.0733, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.00510453, curvature_1_m: -27.7598, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.00870342, curvature_1_m: 58.8276, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -225.0, speed_m_s: 0.016384, curvature_1_m: 74.7222, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0249977, curvature_1_m: 74.0515, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -175.0, speed_m_s: 0.0340537, curvature_1_m: 70.4449, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0436953, curvature_1_m: 67.0981, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -125.0, speed_m_s: 0.0521687, curvature_1_m: 61.0503, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0349659, curvature_1_m: 33.818, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -75.0, speed_m_s: 0.0286309, curvature_1_m: 24.5089, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0354461, curvature_1_m: 20.3789, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -25.0, speed_m_s: 0.0388958, curvature_1_m: 10.2395, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0390289, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 25.0, speed_m_s: 0.0388958, curvature_1_m: -10.2395, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0354461, curvature_1_m: -20.3789, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 75.0, speed_m_s: 0.0286309, curvature_1_m: -24.5089, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0349659, curvature_1_m: -33.818, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 125.0, speed_m_s: 0.0521687, curvature_1_m: -61.0503, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0436953, curvature_1_m: -67.0981, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 175.0, speed_m_s: 0.0340537, curvature_1_m: -70.4449, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0249977, curvature_1_m: -74.0515, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 225.0, speed_m_s: 0.016384, curvature_1_m: -74.7222, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.00870342, curvature_1_m: -58.8276, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0135114, curvature_1_m: 82.4529, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -225.0, speed_m_s: 0.0217159, curvature_1_m: 82.2558, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0303454, curvature_1_m: 77.4245, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -175.0, speed_m_s: 0.0396449, curvature_1_m: 72.6979, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0497762, curvature_1_m: 68.0981, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -125.0, speed_m_s: 0.0584179, curvature_1_m: 61.1983, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0452878, curvature_1_m: 34.9812, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -75.0, speed_m_s: 0.0330071, curvature_1_m: 21.4731, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0356064, curvature_1_m: 12.6964, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -25.0, speed_m_s: 0.0394209, curvature_1_m: 5.70141, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0409025, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 25.0, speed_m_s: 0.0394209, curvature_1_m: -5.70141, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0356064, curvature_1_m: -12.6964, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 75.0, speed_m_s: 0.0330071, curvature_1_m: -21.4731, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0452878, curvature_1_m: -34.9812, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 125.0, speed_m_s: 0.0584179, curvature_1_m: -61.1983, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0497762, curvature_1_m: -68.0981, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 175.0, speed_m_s: 0.0396449, curvature_1_m: -72.6979, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0303454, curvature_1_m: -77.4245, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 225.0, speed_m_s: 0.0217159, curvature_1_m: -82.2558, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0135114, curvature_1_m: -82.4529, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0187169, curvature_1_m: 90.1181, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -225.0, speed_m_s: 0.0267888, curvature_1_m: 85.7985, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0354698, curvature_1_m: 79.4914, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -175.0, speed_m_s: 0.0450522, curvature_1_m: 73.9844, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0556421, curvature_1_m: 68.492, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -125.0, speed_m_s: 0.0646333, curvature_1_m: 60.9556, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0590792, curvature_1_m: 38.8619, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -75.0, speed_m_s: 0.0379226, curvature_1_m: 18.693, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0436351, curvature_1_m: 13.3633, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -25.0, speed_m_s: 0.041632, curvature_1_m: 2.77664, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0424849, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 25.0, speed_m_s: 0.041632, curvature_1_m: -2.77664, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0436351, curvature_1_m: -13.3633, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 75.0, speed_m_s: 0.0379226, curvature_1_m: -18.693, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0590792, curvature_1_m: -38.8619, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 125.0, speed_m_s: 0.0646333, curvature_1_m: -60.9556, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0556421, curvature_1_m: -68.492, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 175.0, speed_m_s: 0.0450522, curvature_1_m: -73.9844, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0354698, curvature_1_m: -79.4914, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 225.0, speed_m_s: 0.0267888, curvature_1_m: -85.7985, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0187169, curvature_1_m: -90.1181, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0237413, curvature_1_m: 93.2368, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -225.0, speed_m_s: 0.0316007, curvature_1_m: 87.4816, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0403903, curvature_1_m: 80.7264, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -175.0, speed_m_s: 0.0502661, curvature_1_m: 74.6298, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0612856, curvature_1_m: 68.4651, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -125.0, speed_m_s: 0.0708113, curvature_1_m: 60.4139, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0658679, curvature_1_m: 38.3788, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -75.0, speed_m_s: 0.0542901, curvature_1_m: 21.7829, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0504072, curvature_1_m: 11.2353, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -25.0, speed_m_s: 0.0559643, curvature_1_m: 5.45193, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0490814, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 25.0, speed_m_s: 0.0559643, curvature_1_m: -5.45193, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0504072, curvature_1_m: -11.2353, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 75.0, speed_m_s: 0.0542901, curvature_1_m: -21.7829, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0658679, curvature_1_m: -38.3788, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 125.0, speed_m_s: 0.0708113, curvature_1_m: -60.4139, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0612856, curvature_1_m: -68.4651, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 175.0, speed_m_s: 0.0502661, curvature_1_m: -74.6298, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0403903, curvature_1_m: -80.7264, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 225.0, speed_m_s: 0.0316007, curvature_1_m: -87.4816, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0237413, curvature_1_m: -93.2368, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0284642, curvature_1_m: 94.7717, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -225.0, speed_m_s: 0.0361893, curvature_1_m: 88.4294, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0451018, curvature_1_m: 81.4032, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -175.0, speed_m_s: 0.055275, curvature_1_m: 74.8217, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0667065, curvature_1_m: 68.1233, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -125.0, speed_m_s: 0.0769265, curvature_1_m: 59.6409, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0735647, curvature_1_m: 39.9214, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -75.0, speed_m_s: 0.0703065, curvature_1_m: 24.8797, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0729969, curvature_1_m: 14.7881, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -25.0, speed_m_s: 0.0639848, curvature_1_m: 4.20651, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0657282, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 25.0, speed_m_s: 0.0639848, curvature_1_m: -4.20651, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0729969, curvature_1_m: -14.7881, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 75.0, speed_m_s: 0.0703065, curvature_1_m: -24.8797, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0735647, curvature_1_m: -39.9214, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 125.0, speed_m_s: 0.0769265, curvature_1_m: -59.6409, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0667065, curvature_1_m: -68.1233, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 175.0, speed_m_s: 0.055275, curvature_1_m: -74.8217, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0451018, curvature_1_m: -81.4032, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 225.0, speed_m_s: 0.0361893, curvature_1_m: -88.4294, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0284642, curvature_1_m: -94.7717, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0328657, curvature_1_m: 95.7442, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -225.0, speed_m_s: 0.0405556, curvature_1_m: 88.967, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0496065, curvature_1_m: 81.6863, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -175.0, speed_m_s: 0.0600716, curvature_1_m: 74.6762, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0719027, curvature_1_m: 67.5313, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -125.0, speed_m_s: 0.082949, curvature_1_m: 58.676, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0809828, curvature_1_m: 40.7257, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -75.0, speed_m_s: 0.0787592, curvature_1_m: 25.3479, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0804434, curvature_1_m: 13.9867, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -25.0, speed_m_s: 0.0864507, curvature_1_m: 6.08785, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0829561, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 25.0, speed_m_s: 0.0864507, curvature_1_m: -6.08785, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0804434, curvature_1_m: -13.9867, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 75.0, speed_m_s: 0.0787592, curvature_1_m: -25.3479, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0809828, curvature_1_m: -40.7257, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 125.0, speed_m_s: 0.082949, curvature_1_m: -58.676, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0719027, curvature_1_m: -67.5313, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 175.0, speed_m_s: 0.0600716, curvature_1_m: -74.6762, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0496065, curvature_1_m: -81.6863, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 225.0, speed_m_s: 0.0405556, curvature_1_m: -88.967, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0328657, curvature_1_m: -95.7442, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0370272, curvature_1_m: 96.002, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -225.0, speed_m_s: 0.0447111, curvature_1_m: 89.2161, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0539048, curvature_1_m: 81.6769, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -175.0, speed_m_s: 0.0646523, curvature_1_m: 74.2668, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0768744, curvature_1_m: 66.7257, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -125.0, speed_m_s: 0.0888418, curvature_1_m: 57.542, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0974496, curvature_1_m: 46.4466, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -75.0, speed_m_s: 0.086282, curvature_1_m: 24.9607, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.0900053, curvature_1_m: 14.1001, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -25.0, speed_m_s: 0.0901543, curvature_1_m: 4.62436, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.0908045, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 25.0, speed_m_s: 0.0901543, curvature_1_m: -4.62436, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.0900053, curvature_1_m: -14.1001, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 75.0, speed_m_s: 0.086282, curvature_1_m: -24.9607, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0974496, curvature_1_m: -46.4466, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 125.0, speed_m_s: 0.0888418, curvature_1_m: -57.542, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0768744, curvature_1_m: -66.7257, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 175.0, speed_m_s: 0.0646523, curvature_1_m: -74.2668, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0539048, curvature_1_m: -81.6769, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 225.0, speed_m_s: 0.0447111, curvature_1_m: -89.2161, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0370272, curvature_1_m: -96.002, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0409734, curvature_1_m: 96.0828, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -225.0, speed_m_s: 0.0486555, curvature_1_m: 89.2506, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0579958, curvature_1_m: 81.4397, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -175.0, speed_m_s: 0.0690176, curvature_1_m: 73.6414, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0816231, curvature_1_m: 65.7319, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -125.0, speed_m_s: 0.0945611, curvature_1_m: 56.264, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.104796, curvature_1_m: 45.0159, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -75.0, speed_m_s: 0.0954285, curvature_1_m: 25.14, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.099154, curvature_1_m: 13.5913, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -25.0, speed_m_s: 0.101308, curvature_1_m: 5.03466, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.102184, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 25.0, speed_m_s: 0.101308, curvature_1_m: -5.03466, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.099154, curvature_1_m: -13.5913, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 75.0, speed_m_s: 0.0954285, curvature_1_m: -25.14, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.104796, curvature_1_m: -45.0159, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 125.0, speed_m_s: 0.0945611, curvature_1_m: -56.264, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0816231, curvature_1_m: -65.7319, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 175.0, speed_m_s: 0.0690176, curvature_1_m: -73.6414, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0579958, curvature_1_m: -81.4397, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 225.0, speed_m_s: 0.0486555, curvature_1_m: -89.2506, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0409734, curvature_1_m: -96.0828, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0446979, curvature_1_m: 96.08, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -225.0, speed_m_s: 0.052391, curvature_1_m: 89.1159, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0618791, curvature_1_m: 81.0179, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -175.0, speed_m_s: 0.0731705, curvature_1_m: 72.8316, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0861541, curvature_1_m: 64.5659, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -125.0, speed_m_s: 0.100058, curvature_1_m: 54.8515, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.112036, curvature_1_m: 43.4924, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -75.0, speed_m_s: 0.122707, curvature_1_m: 31.11, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.108064, curvature_1_m: 12.8509, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -25.0, speed_m_s: 0.111446, curvature_1_m: 5.00417, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.112435, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 25.0, speed_m_s: 0.111446, curvature_1_m: -5.00417, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.108064, curvature_1_m: -12.8509, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 75.0, speed_m_s: 0.122707, curvature_1_m: -31.11, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.112036, curvature_1_m: -43.4924, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 125.0, speed_m_s: 0.100058, curvature_1_m: -54.8515, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0861541, curvature_1_m: -64.5659, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 175.0, speed_m_s: 0.0731705, curvature_1_m: -72.8316, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0618791, curvature_1_m: -81.0179, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 225.0, speed_m_s: 0.052391, curvature_1_m: -89.1159, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0446979, curvature_1_m: -96.08, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0482106, curvature_1_m: 95.9808, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -225.0, speed_m_s: 0.0559197, curvature_1_m: 88.8433, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.065555, curvature_1_m: 80.4415, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -175.0, speed_m_s: 0.077115, curvature_1_m: 71.8603, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0904753, curvature_1_m: 63.2415, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -125.0, speed_m_s: 0.105295, curvature_1_m: 53.3108, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.119076, curvature_1_m: 41.8816, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -75.0, speed_m_s: 0.131845, curvature_1_m: 29.6171, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.132034, curvature_1_m: 15.2601, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -25.0, speed_m_s: 0.124918, curvature_1_m: 5.16806, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.121602, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 25.0, speed_m_s: 0.124918, curvature_1_m: -5.16806, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.132034, curvature_1_m: -15.2601, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 75.0, speed_m_s: 0.131845, curvature_1_m: -29.6171, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.119076, curvature_1_m: -41.8816, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 125.0, speed_m_s: 0.105295, curvature_1_m: -53.3108, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0904753, curvature_1_m: -63.2415, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 175.0, speed_m_s: 0.077115, curvature_1_m: -71.8603, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.065555, curvature_1_m: -80.4415, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 225.0, speed_m_s: 0.0559197, curvature_1_m: -88.8433, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0482106, curvature_1_m: -95.9808, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0515159, curvature_1_m: 95.798, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -225.0, speed_m_s: 0.0592427, curvature_1_m: 88.4547, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0690246, curvature_1_m: 79.7312, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -175.0, speed_m_s: 0.0808552, curvature_1_m: 70.7448, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.094601, curvature_1_m: 61.7622, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -125.0, speed_m_s: 0.11024, curvature_1_m: 51.6447, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.125821, curvature_1_m: 40.1808, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -75.0, speed_m_s: 0.14078, curvature_1_m: 28.0594, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.156824, curvature_1_m: 16.4002, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -25.0, speed_m_s: 0.169673, curvature_1_m: 7.22073, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.173517, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 25.0, speed_m_s: 0.169673, curvature_1_m: -7.22073, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.156824, curvature_1_m: -16.4002, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 75.0, speed_m_s: 0.14078, curvature_1_m: -28.0594, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.125821, curvature_1_m: -40.1808, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 125.0, speed_m_s: 0.11024, curvature_1_m: -51.6447, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.094601, curvature_1_m: -61.7622, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 175.0, speed_m_s: 0.0808552, curvature_1_m: -70.7448, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0690246, curvature_1_m: -79.7312, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 225.0, speed_m_s: 0.0592427, curvature_1_m: -88.4547, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0515159, curvature_1_m: -95.798, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0546156, curvature_1_m: 95.5435, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -225.0, speed_m_s: 0.0623604, curvature_1_m: 87.9664, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0722885, curvature_1_m: 78.9025, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -175.0, speed_m_s: 0.0843946, curvature_1_m: 69.4986, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0985383, curvature_1_m: 60.1394, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -125.0, speed_m_s: 0.114874, curvature_1_m: 49.8553, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.13217, curvature_1_m: 38.3831, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -75.0, speed_m_s: 0.149389, curvature_1_m: 26.4291, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.16699, curvature_1_m: 15.3277, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -25.0, speed_m_s: 0.178026, curvature_1_m: 7.08588, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.18102, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 25.0, speed_m_s: 0.178026, curvature_1_m: -7.08588, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.16699, curvature_1_m: -15.3277, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 75.0, speed_m_s: 0.149389, curvature_1_m: -26.4291, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.13217, curvature_1_m: -38.3831, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 125.0, speed_m_s: 0.114874, curvature_1_m: -49.8553, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0985383, curvature_1_m: -60.1394, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 175.0, speed_m_s: 0.0843946, curvature_1_m: -69.4986, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0722885, curvature_1_m: -78.9025, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 225.0, speed_m_s: 0.0623604, curvature_1_m: -87.9664, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0546156, curvature_1_m: -95.5435, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 11.7876, speed_m_s: 0.005046}
  curvature_1_m:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [29.11634018863045, 29.11634018863045, 29.11634018863045, 29.11634018863045, 17.94769601465162, -17.94769601465258,
      -29.116340188631774, -29.116340188631774, -29.116340188631774, -29.116340188631774]
    - [53.64580900657056, 53.64580900657056, 53.64580900657056, 45.418216805600466, 15.984301996163552, -15.984301996165499,
      -45.41821680560281, -53.64580900657316, -53.64580900657316, -53.64580900657316]
    - [81.14700693959983, 81.14700693959983, 78.33595184424058, 47.74599258028023, 9.025872753464384, -9.0258727534642, -47.745992580280095,
      -78.33595184424058, -81.14700693960006, -81.14700693960006]
    - [98.65158520525603, 92.8198484899714, 81.78539149215679, 45.96175821283316, 6.709370234086229, -6.709370234086265, -45.961758212833075,
      -81.78539149215669, -92.81984848997128, -98.65158520525567]
    - [98.79588700452577, 90.40950304168385, 75.30099328399423, 45.032846904373564, 10.153022508855528, -10.153022508855848,
      -45.03284690437374, -75.30099328399423, -90.40950304168379, -98.79588700452572]
    - [96.31288190008365, 87.36946053650024, 70.20491599647306, 42.03586552969406, 11.68803483906946, -11.688034839069573,
      -42.03586552969404, -70.20491599647316, -87.36946053650058, -96.31288190008371]
  speed_m_s:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [-0.002965653567375503, -0.0036313830334307497, 0.0058792248069056, 0.0147323696690414, 0.010597073116967365, 0.01059707311696742,
      0.014732369669041151, 0.005879224806905725, -0.003631383033430337, -0.0029656535673754855]
    - [-0.002460936841925568, 0.003599789450454749, 0.01903425078597943, 0.0236255581743954, 0.015586958785776983, 0.015586958785776928,
      0.02362555817439535, 0.01903425078597907, 0.0035997894504551653, -0.0024609368419253735]
    - [0.010936892906082185, 0.020388286012622124, 0.04173723209882954, 0.04749737117969444, 0.03261387058482197, 0.032613870584822305,
      0.047497371179694166, 0.0417372320988297, 0.020388286012622076, 0.010936892906082341]
    - [0.03309722604614788, 0.04158800980172349, 0.06676665102450476, 0.08633209745233276, 0.07899051437883392, 0.0789905143788339,
      0.08633209745233322, 0.06676665102450484, 0.04158800980172341, 0.033097226046147794]
    - [0.047623139132518824, 0.054930511369951585, 0.08009288578518621, 0.11639961209054975, 0.13240084403180832, 0.1324008440318083,
      0.11639961209054983, 0.08009288578518628, 0.05493051136995138, 0.047623139132518894]
    - [0.054117467923117696, 0.060220483048865285, 0.082749973110844, 0.13188178512700385, 0.1797495082757838, 0.17974950827578368,
      0.1318817851270041, 0.08274997311084414, 0.06022048304886513, 0.054117467923117585]
  residuals:
    curvature_1_m: [null, null, -34.14, -31.33, -10.62, 9.01, 17.49, 14.92, 22.38, 13.55, 4.853e-13, -13.55, -22.38, -14.92,
      -17.49, -9.01, 10.62, 31.33, 34.14, null, null, null, -47.04, -42.63, -19.71, 2.391, 13.68, 12.22, 9.367, 14.76, -5.412,
      6.646e-13, 5.412, -14.76, -9.367, -12.22, -13.68, -2.391, 19.71, 42.63, 47.04, null, -53.23, -52.33, -28.33, -4.105,
      7.348, 12.86, 2.044, 3.461, 1.641, -7.244, 6.761e-13, 7.244, -1.641, -3.461, -2.044, -12.86, -7.348, 4.105, 28.33, 52.33,
      53.23, -60.38, -35.61, -9.897, 2.562, 8.214, 11.37, -3.289, -0.2077, 1.148, 1.854, 5.755e-13, -1.854, -1.148, 0.2077,
      3.289, -11.37, -8.214, -2.562, 9.897, 35.61, 60.38, -41.24, -14.17, 0.6858, 3.517, 7.486, 10.04, -5.921, -3.04, 3.204,
      -1.376, 4.141e-13, 1.376, -3.204, 3.04, 5.921, -10.04, -7.486, -3.517, -0.6858, 14.17, 41.24, -16.48, 0.6436, 2.413,
      3.122, 6.375, 8.953, -7.998, -5.991, 1.169, 1.216, 2.431e-13, -1.216, -1.169, 5.991, 7.998, -8.953, -6.375, -3.122,
      -2.413, -0.6436, 16.48, 1.775, 3.429, 1.741, 2.183, 5.194, 7.948, -7.108, -8.699, -5.93, -2.882, 1.122e-13, 2.882, 5.93,
      8.699, 7.108, -7.948, -5.194, -2.183, -1.741, -3.429, -1.775, 4.875, 3.165, 0.7387, 1.166, 4.094, 6.98, -3.322, -11.16,
      -4.786, -5.463, 3.466e-14, 5.463, 4.786, 11.16, 3.322, -6.98, -4.094, -1.166, -0.7387, -3.165, -4.875, 4.192, 1.897,
      -0.2286, 0.2883, 3.167, 6.073, -3.765, -7.782, -6.553, -2.54, -6.904e-16, 2.54, 6.553, 7.782, 3.765, -6.073, -3.167,
      -0.2883, 0.2286, -1.897, -4.192, 2.647, 0.6632, -0.9933, -0.3702, 2.428, 5.228, -2.086, -4.448, -2.763, -3.638, -4.51e-15,
      3.638, 2.763, 4.448, 2.086, -5.228, -2.428, 0.3702, 0.9933, -0.6632, -2.647, 1.219, -0.2959, -1.498, -0.8003, 1.852,
      4.421, -1.089, -3.817, -3.46, -1.71, 1.349e-14, 1.71, 3.46, 3.817, 1.089, -4.421, -1.852, 0.8003, 1.498, 0.2959, -1.219,
      -0.2884, -0.944, -1.746, -1.035, 1.384, 3.609, 4.84, -4.134, -3.383, -3.231, 4.181e-14, 3.231, 3.383, 4.134, -4.84,
      -3.609, -1.384, 1.035, 1.746, 0.944, 0.2884, -1.367, -1.268, -1.746, -1.091, 1.008, 2.801, 3.639, -3.962, -4.052, -2.971,
      7.244e-14, 2.971, 4.052, 3.962, -3.639, -2.801, -1.008, 1.091, 1.746, 1.268, 1.367, -1.94, -1.248, -1.473, -0.9371,
      0.7681, 2.063, 2.439, 1.995, -5.018, -3.213, 9.541e-14, 3.213, 5.018, -1.995, -2.439, -2.063, -0.7681, 0.9371, 1.473,
      1.248, 1.94, -2.03, -0.8719, -0.9106, -0.5438, 0.712, 1.462, 1.323, 0.5594, -2.842, -3.289, 1.049e-13, 3.289, 2.842,
      -0.5594, -1.323, -1.462, -0.712, 0.5438, 0.9106, 0.8719, 2.03, -1.64, -0.1397, -0.05269, 0.1115, 0.8781, 1.065, 0.3685,
      -0.7937, -1.882, -1.472, 9.359e-14, 1.472, 1.882, 0.7937, -0.3685, -1.065, -0.8781, -0.1115, 0.05269, 0.1397, 1.64,
      -0.7693, 0.9442, 1.102, 1.048, 1.313, 0.9366, -0.3544, -1.996, -3.022, -1.805, 5.251e-14, 1.805, 3.022, 1.996, 0.3544,
      -0.9366, -1.313, -1.048, -1.102, -0.9442, 0.7693]
    speed_m_s: [0.003128, 0.002184, -0.0007588, -0.002349, 0.0009619, 0.006899, 0.01146, -0.0003989, -0.001459, -0.002053,
      -0.001098, -0.002053, -0.001459, -0.0003989, 0.01146, 0.006899, 0.0009619, -0.002349, -0.0007588, 0.002184, 0.003128,
      0.002404, -0.0008981, -0.003669, -0.002233, 0.002653, 0.008267, 0.00751, -0.002128, -0.00293, 0.0005504, 0.001711, 0.0005504,
      -0.00293, -0.002128, 0.00751, 0.008267, 0.002653, -0.002233, -0.003669, -0.0008981, 0.002404, 0.001014, -0.003002, -0.00407,
      -0.001587, 0.00296, 0.009409, -0.0001117, -0.004292, 0.002047, 0.006778, 0.008097, 0.006778, 0.002047, -0.004292, -0.0001117,
      0.009409, 0.00296, -0.001587, -0.00407, -0.003002, 0.001014, -0.0003409, -0.003524, -0.003791, -0.001519, 0.003171,
      0.009864, -0.003518, -0.006583, -0.0001878, -0.005627, 0.003039, -0.005627, -0.0001878, -0.006583, -0.003518, 0.009864,
      0.003171, -0.001519, -0.003791, -0.003524, -0.0003409, -0.00105, -0.003406, -0.003472, -0.001462, 0.003336, 0.009898,
      -0.004448, -0.00893, 0.000534, 0.0001221, -0.0001828, 0.0001221, 0.000534, -0.00893, -0.004448, 0.009898, 0.003336,
      -0.001462, -0.003472, -0.003406, -0.00105, -0.001262, -0.002703, -0.003067, -0.001416, 0.00343, 0.009722, -0.007211,
      -0.01139, -0.001774, 0.003802, 0.004658, 0.003802, -0.001774, -0.01139, -0.007211, 0.009722, 0.00343, -0.001416, -0.003067,
      -0.002703, -0.001262, -0.0004258, -0.001787, -0.002678, -0.001358, 0.003437, 0.009456, -0.003687, -0.01392, -0.008522,
      -0.002557, -0.0003436, -0.002557, -0.008522, -0.01392, -0.003687, 0.009456, 0.003437, -0.001358, -0.002678, -0.001787,
      -0.0004258, 0.0007451, -0.001031, -0.002331, -0.001302, 0.003334, 0.009121, 0.003089, -0.01632, -0.008001, -0.00795,
      -0.006398, -0.00795, -0.008001, -0.01632, 0.003089, 0.009121, 0.003334, -0.001302, -0.002331, -0.001031, 0.0007451,
      0.001689, -0.0004479, -0.002029, -0.001282, 0.003088, 0.008686, 0.002608, -0.00775, -0.009402, -0.002021, -0.008281,
      -0.002021, -0.009402, -0.00775, 0.002608, 0.008686, 0.003088, -0.001282, -0.002029, -0.0004479, 0.001689, 0.002302,
      -9.395e-06, -0.001797, -0.001332, 0.002676, 0.008099, 0.002746, -4.711e-05, 0.004281, -0.003282, -0.001041, -0.003282,
      0.004281, -4.711e-05, 0.002746, 0.008099, 0.002676, -0.001332, -0.001797, -9.395e-06, 0.002302, 0.002579, 0.0002751,
      -0.001654, -0.001484, 0.00207, 0.007302, 0.002279, -0.0004791, 0.002022, 0.008947, 0.005772, 0.008947, 0.002022, -0.0004791,
      0.002279, 0.007302, 0.00207, -0.001484, -0.001654, 0.0002751, 0.002579, 0.002619, 0.0004075, -0.00162, -0.001764, 0.001247,
      0.006232, 0.0105, -0.002464, 0.001009, 0.001377, 0.002111, 0.001377, 0.001009, -0.002464, 0.0105, 0.006232, 0.001247,
      -0.001764, -0.00162, 0.0004075, 0.002619, 0.002467, 0.0004011, -0.001679, -0.002152, 0.0002197, 0.004831, 0.009176,
      -0.003578, -0.001485, -3.007e-05, 0.0006226, -3.007e-05, -0.001485, -0.003578, 0.009176, 0.004831, 0.0002197, -0.002152,
      -0.001679, 0.0004011, 0.002467, 0.002143, 0.0003076, -0.001759, -0.002563, -0.0009397, 0.003062, 0.007227, 0.01244,
      -0.005687, -0.004246, -0.003898, -0.004246, -0.005687, 0.01244, 0.007227, 0.003062, -0.0009397, -0.002563, -0.001759,
      0.0003076, 0.002143, 0.001686, 0.0001821, -0.001782, -0.002904, -0.002152, 0.0008989, 0.004456, 0.009052, 0.003282,
      -0.007452, -0.01198, -0.007452, 0.003282, 0.009052, 0.004456, 0.0008989, -0.002152, -0.002904, -0.001782, 0.0001821,
      0.001686, 0.001128, 7.823e-05, -0.001668, -0.003081, -0.003333, -0.001678, 0.0006686, 0.003943, 0.01077, 0.01777, 0.01965,
      0.01777, 0.01077, 0.003943, 0.0006686, -0.001678, -0.003333, -0.003081, -0.001668, 7.823e-05, 0.001128, 0.0004981, 4.956e-05,
      -0.001339, -0.003004, -0.004403, -0.004676, -0.004337, -0.003271, 0.0009008, 0.003203, 0.003265, 0.003203, 0.0009008,
      -0.003271, -0.004337, -0.004676, -0.004403, -0.003004, -0.001339, 4.956e-05, 0.0004981]
