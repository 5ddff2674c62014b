# Calibration table of the turning-radius lookup: robot tethered, substrate polymer, 160 Hz square. Written by `calibrate` (docs/calibration.md).
format: footpad_robot/calibration_table/1
robot: tethered
substrate: polymer
frequency_hz: 160.0
waveform: square
min_speed_m_s: 0.0006
provenance:
  command: calibrate --robot tethered --substrate polymer --freq 160 --seconds 6 --jobs 1 --out config/calibration/tethered_polymer_160.yaml
  vpp: [100.0, 125.0, 150.0, 175.0, 200.0, 225.0, 250.0, 275.0, 300.0, 325.0, 350.0, 375.0, 400.0, 425.0, 450.0, 475.0, 500.0]
  bias_v: [-250.0, -240.0, -230.0, -220.0, -210.0, -200.0, -190.0, -180.0, -170.0, -160.0, -150.0, -140.0, -130.0, -120.0,
    -110.0, -100.0, -90.0, -80.0, -70.0, -60.0, -50.0, -40.0, -30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0,
    70.0, 80.0, 90.0, 100.0, 110.0, 120.0, 130.0, 140.0, 150.0, 160.0, 170.0, 180.0, 190.0, 200.0, 210.0, 220.0, 230.0, 240.0,
    250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 1
  run_time_s: 27.4
  fit: grid resolution (robot_control.lookup_fit.grid_fit_options)
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 8.11979e-05, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -240.0, speed_m_s: 0.000114717, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -230.0, speed_m_s: 0.000179147, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -220.0, speed_m_s: 0.000306752, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -210.0, speed_m_s: 0.000511235, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.000710414, curvature_1_m: 92.1065, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -190.0, speed_m_s: 0.000835339, curvature_1_m: 84.5636, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -180.0, speed_m_s: 0.00174504, curvature_1_m: 39.6102, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -170.0, speed_m_s: 0.00299814, curvature_1_m: 18.9229, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -160.0, speed_m_s: 0.00459443, curvature_1_m: 12.0793, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.00631951, curvature_1_m: 15.5965, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -140.0, speed_m_s: 0.0077818, curvature_1_m: 27.8216, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -130.0, speed_m_s: 0.0120593, curvature_1_m: 36.8705, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -120.0, speed_m_s: 0.0164551, curvature_1_m: 41.4662, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -110.0, speed_m_s: 0.0195918, curvature_1_m: 47.6215, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0220917, curvature_1_m: 53.9841, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -90.0, speed_m_s: 0.0230858, curvature_1_m: 55.6848, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -80.0, speed_m_s: 0.0169335, curvature_1_m: 38.1225, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -70.0, speed_m_s: 0.0154986, curvature_1_m: 32.8393, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -60.0, speed_m_s: 0.0157562, curvature_1_m: 33.8033, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.0150366, curvature_1_m: 34.6763, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -40.0, speed_m_s: 0.0138015, curvature_1_m: 34.6572, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -30.0, speed_m_s: 0.0121662, curvature_1_m: 24.584, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -20.0, speed_m_s: 0.0144441, curvature_1_m: 8.71132, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -10.0, speed_m_s: 0.0138358, curvature_1_m: 5.42768, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.0134001, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 10.0, speed_m_s: 0.0138358, curvature_1_m: -5.42768, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 20.0, speed_m_s: 0.0144441, curvature_1_m: -8.71132, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 30.0, speed_m_s: 0.0121662, curvature_1_m: -24.584, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 40.0, speed_m_s: 0.0138015, curvature_1_m: -34.6572, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.0150366, curvature_1_m: -34.6763, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 60.0, speed_m_s: 0.0157562, curvature_1_m: -33.8033, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 70.0, speed_m_s: 0.0154986, curvature_1_m: -32.8393, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 80.0, speed_m_s: 0.0169335, curvature_1_m: -38.1225, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 90.0, speed_m_s: 0.0230858, curvature_1_m: -55.6848, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0220917, curvature_1_m: -53.9841, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 110.0, speed_m_s: 0.0195918, curvature_1_m: -47.6215, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 120.0, speed_m_s: 0.0164551, curvature_1_m: -41.4662, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 130.0, speed_m_s: 0.0120593, curvature_1_m: -36.8705, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 140.0, speed_m_s: 0.0077818, curvature_1_m: -27.8216, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.00631951, curvature_1_m: -15.5965, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 160.0, speed_m_s: 0.00459443, curvature_1_m: -12.0793, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 170.0, speed_m_s: 0.00299814, curvature_1_m: -18.9229, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 180.0, speed_m_s: 0.00174504, curvature_1_m: -39.6102, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 190.0, speed_m_s: 0.000835339, curvature_1_m: -84.5636, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.000710414, curvature_1_m: -92.1065, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 210.0, speed_m_s: 0.000511235, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 220.0, speed_m_s: 0.000306752, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 230.0, speed_m_s: 0.000179147, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 240.0, speed_m_s: 0.000114717, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 8.11979e-05, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.000499596, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -240.0, speed_m_s: 0.00080821, curvature_1_m: 94.0141, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -230.0, speed_m_s: 0.00106727, curvature_1_m: 93.3164, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -220.0, speed_m_s: 0.00108472, curvature_1_m: 90.5433, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -210.0, speed_m_s: 0.00155741, curvature_1_m: 64.4964, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00245159, curvature_1_m: 36.9632, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -190.0, speed_m_s: 0.00374965, curvature_1_m: 23.0146, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -180.0, speed_m_s: 0.00537446, curvature_1_m: 19.6226, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -170.0, speed_m_s: 0.00716674, curvature_1_m: 23.5791, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -160.0, speed_m_s: 0.00814005, curvature_1_m: 35.622, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0116067, curvature_1_m: 45.2975, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -140.0, speed_m_s: 0.0159647, curvature_1_m: 50.5642, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -130.0, speed_m_s: 0.0198123, curvature_1_m: 52.9546, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -120.0, speed_m_s: 0.0234544, curvature_1_m: 56.2779, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -110.0, speed_m_s: 0.0266593, curvature_1_m: 61.0228, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0285515, curvature_1_m: 62.1013, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -90.0, speed_m_s: 0.0219097, curvature_1_m: 40.8314, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -80.0, speed_m_s: 0.019988, curvature_1_m: 39.3387, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -70.0, speed_m_s: 0.0176561, curvature_1_m: 33.1984, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -60.0, speed_m_s: 0.0181115, curvature_1_m: 32.7502, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0176237, curvature_1_m: 32.2622, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -40.0, speed_m_s: 0.016591, curvature_1_m: 31.3716, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -30.0, speed_m_s: 0.0153477, curvature_1_m: 29.1626, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -20.0, speed_m_s: 0.0137727, curvature_1_m: 23.8595, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -10.0, speed_m_s: 0.0159355, curvature_1_m: 2.24443, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.0159168, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 10.0, speed_m_s: 0.0159355, curvature_1_m: -2.24443, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 20.0, speed_m_s: 0.0137727, curvature_1_m: -23.8595, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 30.0, speed_m_s: 0.0153477, curvature_1_m: -29.1626, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 40.0, speed_m_s: 0.016591, curvature_1_m: -31.3716, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0176237, curvature_1_m: -32.2622, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 60.0, speed_m_s: 0.0181115, curvature_1_m: -32.7502, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 70.0, speed_m_s: 0.0176561, curvature_1_m: -33.1984, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 80.0, speed_m_s: 0.019988, curvature_1_m: -39.3387, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 90.0, speed_m_s: 0.0219097, curvature_1_m: -40.8314, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0285515, curvature_1_m: -62.1013, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 110.0, speed_m_s: 0.0266593, curvature_1_m: -61.0228, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 120.0, speed_m_s: 0.0234544, curvature_1_m: -56.2779, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 130.0, speed_m_s: 0.0198123, curvature_1_m: -52.9546, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 140.0, speed_m_s: 0.0159647, curvature_1_m: -50.5642, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0116067, curvature_1_m: -45.2975, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 160.0, speed_m_s: 0.00814005, curvature_1_m: -35.622, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 170.0, speed_m_s: 0.00716674, curvature_1_m: -23.5791, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 180.0, speed_m_s: 0.00537446, curvature_1_m: -19.6226, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 190.0, speed_m_s: 0.00374965, curvature_1_m: -23.0146, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00245159, curvature_1_m: -36.9632, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 210.0, speed_m_s: 0.00155741, curvature_1_m: -64.4964, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 220.0, speed_m_s: 0.00108472, curvature_1_m: -90.5433, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 230.0, speed_m_s: 0.00106727, curvature_1_m: -93.3164, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 240.0, speed_m_s: 0.00080821, curvature_1_m: -94.0141, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.000499596, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00155085, curvature_1_m: 91.7674, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -240.0, speed_m_s: 0.0014489, curvature_1_m: 86.5591, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -230.0, speed_m_s: 0.00199812, curvature_1_m: 63.6443, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -220.0, speed_m_s: 0.00284368, curvature_1_m: 43.5904, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -210.0, speed_m_s: 0.00410381, curvature_1_m: 32.113, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.00568977, curvature_1_m: 30.3639, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -190.0, speed_m_s: 0.00739493, curvature_1_m: 34.1408, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -180.0, speed_m_s: 0.00904197, curvature_1_m: 41.3632, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -170.0, speed_m_s: 0.00993184, curvature_1_m: 55.2463, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -160.0, speed_m_s: 0.0142375, curvature_1_m: 61.2204, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0184303, curvature_1_m: 62.3998, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -140.0, speed_m_s: 0.0225636, curvature_1_m: 61.5873, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -130.0, speed_m_s: 0.0265935, curvature_1_m: 61.7095, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -120.0, speed_m_s: 0.0304746, curvature_1_m: 64.9356, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -110.0, speed_m_s: 0.0335403, curvature_1_m: 66.57, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0348265, curvature_1_m: 65.8798, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -90.0, speed_m_s: 0.0235998, curvature_1_m: 33.8085, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -80.0, speed_m_s: 0.0237116, curvature_1_m: 36.8055, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -70.0, speed_m_s: 0.0200976, curvature_1_m: 30.8949, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -60.0, speed_m_s: 0.020899, curvature_1_m: 29.5805, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.020755, curvature_1_m: 28.2171, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -40.0, speed_m_s: 0.0200375, curvature_1_m: 26.3856, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -30.0, speed_m_s: 0.0190094, curvature_1_m: 23.8443, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -20.0, speed_m_s: 0.0182558, curvature_1_m: 18.8858, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -10.0, speed_m_s: 0.0179895, curvature_1_m: 10.721, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0179885, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 10.0, speed_m_s: 0.0179895, curvature_1_m: -10.721, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 20.0, speed_m_s: 0.0182558, curvature_1_m: -18.8858, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 30.0, speed_m_s: 0.0190094, curvature_1_m: -23.8443, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 40.0, speed_m_s: 0.0200375, curvature_1_m: -26.3856, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.020755, curvature_1_m: -28.2171, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 60.0, speed_m_s: 0.020899, curvature_1_m: -29.5805, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 70.0, speed_m_s: 0.0200976, curvature_1_m: -30.8949, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 80.0, speed_m_s: 0.0237116, curvature_1_m: -36.8055, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 90.0, speed_m_s: 0.0235998, curvature_1_m: -33.8085, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0348265, curvature_1_m: -65.8798, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 110.0, speed_m_s: 0.0335403, curvature_1_m: -66.57, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 120.0, speed_m_s: 0.0304746, curvature_1_m: -64.9356, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 130.0, speed_m_s: 0.0265935, curvature_1_m: -61.7095, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 140.0, speed_m_s: 0.0225636, curvature_1_m: -61.5873, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0184303, curvature_1_m: -62.3998, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 160.0, speed_m_s: 0.0142375, curvature_1_m: -61.2204, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 170.0, speed_m_s: 0.00993184, curvature_1_m: -55.2463, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 180.0, speed_m_s: 0.00904197, curvature_1_m: -41.3632, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 190.0, speed_m_s: 0.00739493, curvature_1_m: -34.1408, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.00568977, curvature_1_m: -30.3639, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 210.0, speed_m_s: 0.00410381, curvature_1_m: -32.113, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 220.0, speed_m_s: 0.00284368, curvature_1_m: -43.5904, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 230.0, speed_m_s: 0.00199812, curvature_1_m: -63.6443, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 240.0, speed_m_s: 0.0014489, curvature_1_m: -86.5591, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00155085, curvature_1_m: -91.7674, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00225807, curvature_1_m: 64.4822, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -240.0, speed_m_s: 0.00304883, curvature_1_m: 48.4252, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -230.0, speed_m_s: 0.00420745, curvature_1_m: 44.2746, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -220.0, speed_m_s: 0.00571529, curvature_1_m: 43.0415, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -210.0, speed_m_s: 0.00730781, curvature_1_m: 46.4455, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.00900419, curvature_1_m: 51.557, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -190.0, speed_m_s: 0.0105714, curvature_1_m: 59.8572, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -180.0, speed_m_s: 0.0115736, curvature_1_m: 74.233, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -170.0, speed_m_s: 0.0158936, curvature_1_m: 74.2139, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -160.0, speed_m_s: 0.0203256, curvature_1_m: 71.7932, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0245937, curvature_1_m: 69.2582, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -140.0, speed_m_s: 0.0288428, curvature_1_m: 67.803, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -130.0, speed_m_s: 0.0332598, curvature_1_m: 66.5365, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -120.0, speed_m_s: 0.0374544, curvature_1_m: 69.0773, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -110.0, speed_m_s: 0.0401534, curvature_1_m: 69.3329, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0345313, curvature_1_m: 43.559, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -90.0, speed_m_s: 0.0280067, curvature_1_m: 31.6048, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -80.0, speed_m_s: 0.0282166, curvature_1_m: 33.6553, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -70.0, speed_m_s: 0.0227694, curvature_1_m: 27.4009, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -60.0, speed_m_s: 0.0241043, curvature_1_m: 25.589, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0244801, curvature_1_m: 23.7067, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -40.0, speed_m_s: 0.0243304, curvature_1_m: 21.2921, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -30.0, speed_m_s: 0.0239362, curvature_1_m: 18.1686, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -20.0, speed_m_s: 0.023608, curvature_1_m: 13.6164, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -10.0, speed_m_s: 0.023531, curvature_1_m: 6.96329, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0233965, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 10.0, speed_m_s: 0.023531, curvature_1_m: -6.96329, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 20.0, speed_m_s: 0.023608, curvature_1_m: -13.6164, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 30.0, speed_m_s: 0.0239362, curvature_1_m: -18.1686, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 40.0, speed_m_s: 0.0243304, curvature_1_m: -21.2921, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0244801, curvature_1_m: -23.7067, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 60.0, speed_m_s: 0.0241043, curvature_1_m: -25.589, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 70.0, speed_m_s: 0.0227694, curvature_1_m: -27.4009, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 80.0, speed_m_s: 0.0282166, curvature_1_m: -33.6553, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 90.0, speed_m_s: 0.0280067, curvature_1_m: -31.6048, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0345313, curvature_1_m: -43.559, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 110.0, speed_m_s: 0.0401534, curvature_1_m: -69.3329, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 120.0, speed_m_s: 0.0374544, curvature_1_m: -69.0773, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 130.0, speed_m_s: 0.0332598, curvature_1_m: -66.5365, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 140.0, speed_m_s: 0.0288428, curvature_1_m: -67.803, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0245937, curvature_1_m: -69.2582, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 160.0, speed_m_s: 0.0203256, curvature_1_m: -71.7932, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 170.0, speed_m_s: 0.0158936, curvature_1_m: -74.2139, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 180.0, speed_m_s: 0.0115736, curvature_1_m: -74.233, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 190.0, speed_m_s: 0.0105714, curvature_1_m: -59.8572, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.00900419, curvature_1_m: -51.557, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 210.0, speed_m_s: 0.00730781, curvature_1_m: -46.4455, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 220.0, speed_m_s: 0.00571529, curvature_1_m: -43.0415, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 230.0, speed_m_s: 0.00420745, curvature_1_m: -44.2746, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 240.0, speed_m_s: 0.00304883, curvature_1_m: -48.4252, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00225807, curvature_1_m: -64.4822, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.00417916, curvature_1_m: 54.1846, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -240.0, speed_m_s: 0.00557145, curvature_1_m: 53.2377, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -230.0, speed_m_s: 0.00709541, curvature_1_m: 59.8368, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -220.0, speed_m_s: 0.00877077, curvature_1_m: 64.1294, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -210.0, speed_m_s: 0.0106598, curvature_1_m: 68.0911, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.012531, curvature_1_m: 76.1378, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -190.0, speed_m_s: 0.0135735, curvature_1_m: 85.988, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -180.0, speed_m_s: 0.016959, curvature_1_m: 85.046, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -170.0, speed_m_s: 0.0216769, curvature_1_m: 80.1193, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -160.0, speed_m_s: 0.0260286, curvature_1_m: 76.3778, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.030376, curvature_1_m: 74.016, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -140.0, speed_m_s: 0.0349379, curvature_1_m: 71.1939, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -130.0, speed_m_s: 0.0396893, curvature_1_m: 69.2775, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -120.0, speed_m_s: 0.0441079, curvature_1_m: 71.2339, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -110.0, speed_m_s: 0.0465996, curvature_1_m: 70.6362, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0395608, curvature_1_m: 36.5175, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -90.0, speed_m_s: 0.0329081, curvature_1_m: 28.6596, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -80.0, speed_m_s: 0.0334227, curvature_1_m: 29.9341, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -70.0, speed_m_s: 0.025581, curvature_1_m: 23.5975, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -60.0, speed_m_s: 0.0276517, curvature_1_m: 21.5866, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.028751, curvature_1_m: 19.4912, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -40.0, speed_m_s: 0.0292472, curvature_1_m: 16.889, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -30.0, speed_m_s: 0.0294927, curvature_1_m: 13.5099, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -20.0, speed_m_s: 0.0297974, curvature_1_m: 9.03048, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -10.0, speed_m_s: 0.029563, curvature_1_m: 4.66183, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0294694, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 10.0, speed_m_s: 0.029563, curvature_1_m: -4.66183, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 20.0, speed_m_s: 0.0297974, curvature_1_m: -9.03048, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 30.0, speed_m_s: 0.0294927, curvature_1_m: -13.5099, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 40.0, speed_m_s: 0.0292472, curvature_1_m: -16.889, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.028751, curvature_1_m: -19.4912, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 60.0, speed_m_s: 0.0276517, curvature_1_m: -21.5866, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 70.0, speed_m_s: 0.025581, curvature_1_m: -23.5975, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 80.0, speed_m_s: 0.0334227, curvature_1_m: -29.9341, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 90.0, speed_m_s: 0.0329081, curvature_1_m: -28.6596, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0395608, curvature_1_m: -36.5175, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 110.0, speed_m_s: 0.0465996, curvature_1_m: -70.6362, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 120.0, speed_m_s: 0.0441079, curvature_1_m: -71.2339, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 130.0, speed_m_s: 0.0396893, curvature_1_m: -69.2775, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 140.0, speed_m_s: 0.0349379, curvature_1_m: -71.1939, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.030376, curvature_1_m: -74.016, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 160.0, speed_m_s: 0.0260286, curvature_1_m: -76.3778, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 170.0, speed_m_s: 0.0216769, curvature_1_m: -80.1193, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 180.0, speed_m_s: 0.016959, curvature_1_m: -85.046, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 190.0, speed_m_s: 0.0135735, curvature_1_m: -85.988, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.012531, curvature_1_m: -76.1378, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 210.0, speed_m_s: 0.0106598, curvature_1_m: -68.0911, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 220.0, speed_m_s: 0.00877077, curvature_1_m: -64.1294, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 230.0, speed_m_s: 0.00709541, curvature_1_m: -59.8368, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 240.0, speed_m_s: 0.00557145, curvature_1_m: -53.2377, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.00417916, curvature_1_m: -54.1846, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.00684543, curvature_1_m: 70.3657, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -240.0, speed_m_s: 0.00848613, curvature_1_m: 74.6959, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -230.0, speed_m_s: 0.0104785, curvature_1_m: 79.4507, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -220.0, speed_m_s: 0.0127678, curvature_1_m: 82.6852, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -210.0, speed_m_s: 0.0150123, curvature_1_m: 84.5609, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0159175, curvature_1_m: 92.3935, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -190.0, speed_m_s: 0.0174176, curvature_1_m: 94.9609, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -180.0, speed_m_s: 0.0225341, curvature_1_m: 87.8605, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -170.0, speed_m_s: 0.0269717, curvature_1_m: 83.1306, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -160.0, speed_m_s: 0.0313557, curvature_1_m: 80.011, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0359622, curvature_1_m: 76.5662, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -140.0, speed_m_s: 0.040852, curvature_1_m: 72.7807, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -130.0, speed_m_s: 0.0458812, curvature_1_m: 70.7179, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -120.0, speed_m_s: 0.050451, curvature_1_m: 72.2227, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -110.0, speed_m_s: 0.0529099, curvature_1_m: 71.0695, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0496573, curvature_1_m: 36.4693, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -90.0, speed_m_s: 0.0396577, curvature_1_m: 26.6826, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -80.0, speed_m_s: 0.0410804, curvature_1_m: 27.4572, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -70.0, speed_m_s: 0.0424357, curvature_1_m: 26.7461, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -60.0, speed_m_s: 0.0328615, curvature_1_m: 17.0645, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0348893, curvature_1_m: 14.8396, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -40.0, speed_m_s: 0.0365058, curvature_1_m: 12.3628, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -30.0, speed_m_s: 0.0377936, curvature_1_m: 9.21757, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -20.0, speed_m_s: 0.0383903, curvature_1_m: 6.14063, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -10.0, speed_m_s: 0.038364, curvature_1_m: 3.18445, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0383318, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 10.0, speed_m_s: 0.038364, curvature_1_m: -3.18445, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 20.0, speed_m_s: 0.0383903, curvature_1_m: -6.14063, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 30.0, speed_m_s: 0.0377936, curvature_1_m: -9.21757, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 40.0, speed_m_s: 0.0365058, curvature_1_m: -12.3628, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0348893, curvature_1_m: -14.8396, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 60.0, speed_m_s: 0.0328615, curvature_1_m: -17.0645, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 70.0, speed_m_s: 0.0424357, curvature_1_m: -26.7461, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 80.0, speed_m_s: 0.0410804, curvature_1_m: -27.4572, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 90.0, speed_m_s: 0.0396577, curvature_1_m: -26.6826, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0496573, curvature_1_m: -36.4693, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 110.0, speed_m_s: 0.0529099, curvature_1_m: -71.0695, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 120.0, speed_m_s: 0.050451, curvature_1_m: -72.2227, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 130.0, speed_m_s: 0.0458812, curvature_1_m: -70.7179, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 140.0, speed_m_s: 0.040852, curvature_1_m: -72.7807, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0359622, curvature_1_m: -76.5662, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 160.0, speed_m_s: 0.0313557, curvature_1_m: -80.011, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 170.0, speed_m_s: 0.0269717, curvature_1_m: -83.1306, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 180.0, speed_m_s: 0.0225341, curvature_1_m: -87.8605, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 190.0, speed_m_s: 0.0174176, curvature_1_m: -94.9609, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0159175, curvature_1_m: -92.3935, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 210.0, speed_m_s: 0.0150123, curvature_1_m: -84.5609, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 220.0, speed_m_s: 0.0127678, curvature_1_m: -82.6852, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 230.0, speed_m_s: 0.0104785, curvature_1_m: -79.4507, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 240.0, speed_m_s: 0.00848613, curvature_1_m: -74.6959, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.00684543, curvature_1_m: -70.3657, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0103491, curvature_1_m: 88.2208, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -240.0, speed_m_s: 0.0127083, curvature_1_m: 90.6755, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -230.0, speed_m_s: 0.015156, curvature_1_m: 91.6325, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -220.0, speed_m_s: 0.0173803, curvature_1_m: 91.0494, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -210.0, speed_m_s: 0.018435, curvature_1_m: 96.1509, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0194684, curvature_1_m: 98.8202, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -190.0, speed_m_s: 0.0227643, curvature_1_m: 95.5148, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -180.0, speed_m_s: 0.027491, curvature_1_m: 89.6549, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -170.0, speed_m_s: 0.0319135, curvature_1_m: 85.6946, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -160.0, speed_m_s: 0.0365275, curvature_1_m: 81.79, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0412268, curvature_1_m: 77.9449, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -140.0, speed_m_s: 0.0464552, curvature_1_m: 73.4911, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -130.0, speed_m_s: 0.0517963, curvature_1_m: 71.1823, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -120.0, speed_m_s: 0.0565315, curvature_1_m: 72.4079, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -110.0, speed_m_s: 0.0590975, curvature_1_m: 70.857, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0665066, curvature_1_m: 45.3301, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -90.0, speed_m_s: 0.0480832, curvature_1_m: 25.2879, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -80.0, speed_m_s: 0.0499692, curvature_1_m: 25.1964, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -70.0, speed_m_s: 0.0519443, curvature_1_m: 23.9868, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -60.0, speed_m_s: 0.0424545, curvature_1_m: 13.9771, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0456752, curvature_1_m: 11.6546, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -40.0, speed_m_s: 0.0482812, curvature_1_m: 8.99889, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -30.0, speed_m_s: 0.0503051, curvature_1_m: 6.29771, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -20.0, speed_m_s: 0.0507897, curvature_1_m: 4.37376, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -10.0, speed_m_s: 0.0509567, curvature_1_m: 2.24343, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.050963, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 10.0, speed_m_s: 0.0509567, curvature_1_m: -2.24343, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 20.0, speed_m_s: 0.0507897, curvature_1_m: -4.37376, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 30.0, speed_m_s: 0.0503051, curvature_1_m: -6.29771, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 40.0, speed_m_s: 0.0482812, curvature_1_m: -8.99889, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0456752, curvature_1_m: -11.6546, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 60.0, speed_m_s: 0.0424545, curvature_1_m: -13.9771, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 70.0, speed_m_s: 0.0519443, curvature_1_m: -23.9868, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 80.0, speed_m_s: 0.0499692, curvature_1_m: -25.1964, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 90.0, speed_m_s: 0.0480832, curvature_1_m: -25.2879, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0665066, curvature_1_m: -45.3301, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 110.0, speed_m_s: 0.0590975, curvature_1_m: -70.857, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 120.0, speed_m_s: 0.0565315, curvature_1_m: -72.4079, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 130.0, speed_m_s: 0.0517963, curvature_1_m: -71.1823, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 140.0, speed_m_s: 0.0464552, curvature_1_m: -73.4911, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0412268, curvature_1_m: -77.9449, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 160.0, speed_m_s: 0.0365275, curvature_1_m: -81.79, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 170.0, speed_m_s: 0.0319135, curvature_1_m: -85.6946, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 180.0, speed_m_s: 0.027491, curvature_1_m: -89.6549, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 190.0, speed_m_s: 0.0227643, curvature_1_m: -95.5148, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0194684, curvature_1_m: -98.8202, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 210.0, speed_m_s: 0.018435, curvature_1_m: -96.1509, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 220.0, speed_m_s: 0.0173803, curvature_1_m: -91.0494, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 230.0, speed_m_s: 0.015156, curvature_1_m: -91.6325, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 240.0, speed_m_s: 0.0127083, curvature_1_m: -90.6755, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0103491, curvature_1_m: -88.2208, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0153902, curvature_1_m: 97.2741, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -240.0, speed_m_s: 0.0176202, curvature_1_m: 96.7269, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -230.0, speed_m_s: 0.0197791, curvature_1_m: 95.6807, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -220.0, speed_m_s: 0.0210791, curvature_1_m: 98.2489, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -210.0, speed_m_s: 0.0219841, curvature_1_m: 100.675, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0228317, curvature_1_m: 102.099, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -190.0, speed_m_s: 0.02756, curvature_1_m: 96.0481, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -180.0, speed_m_s: 0.0321391, curvature_1_m: 90.9239, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -170.0, speed_m_s: 0.0365713, curvature_1_m: 87.2516, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -160.0, speed_m_s: 0.0412752, curvature_1_m: 82.9272, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0463499, curvature_1_m: 78.2739, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -140.0, speed_m_s: 0.051669, curvature_1_m: 73.7039, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -130.0, speed_m_s: 0.0573794, curvature_1_m: 70.9017, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -120.0, speed_m_s: 0.0623256, curvature_1_m: 72.0617, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -110.0, speed_m_s: 0.0651351, curvature_1_m: 70.2053, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.071549, curvature_1_m: 48.1568, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -90.0, speed_m_s: 0.07632, curvature_1_m: 33.8676, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -80.0, speed_m_s: 0.0765621, curvature_1_m: 21.926, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -70.0, speed_m_s: 0.0630915, curvature_1_m: 22.0192, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -60.0, speed_m_s: 0.0656085, curvature_1_m: 19.7808, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0537051, curvature_1_m: 8.67741, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -40.0, speed_m_s: 0.0573649, curvature_1_m: 6.38374, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -30.0, speed_m_s: 0.0590233, curvature_1_m: 4.81535, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -20.0, speed_m_s: 0.0597258, curvature_1_m: 3.34947, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -10.0, speed_m_s: 0.0599949, curvature_1_m: 1.71227, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0599911, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 10.0, speed_m_s: 0.0599949, curvature_1_m: -1.71227, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 20.0, speed_m_s: 0.0597258, curvature_1_m: -3.34947, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 30.0, speed_m_s: 0.0590233, curvature_1_m: -4.81535, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 40.0, speed_m_s: 0.0573649, curvature_1_m: -6.38374, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0537051, curvature_1_m: -8.67741, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 60.0, speed_m_s: 0.0656085, curvature_1_m: -19.7808, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 70.0, speed_m_s: 0.0630915, curvature_1_m: -22.0192, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 80.0, speed_m_s: 0.0765621, curvature_1_m: -21.926, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 90.0, speed_m_s: 0.07632, curvature_1_m: -33.8676, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.071549, curvature_1_m: -48.1568, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 110.0, speed_m_s: 0.0651351, curvature_1_m: -70.2053, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 120.0, speed_m_s: 0.0623256, curvature_1_m: -72.0617, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 130.0, speed_m_s: 0.0573794, curvature_1_m: -70.9017, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 140.0, speed_m_s: 0.051669, curvature_1_m: -73.7039, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0463499, curvature_1_m: -78.2739, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 160.0, speed_m_s: 0.0412752, curvature_1_m: -82.9272, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 170.0, speed_m_s: 0.0365713, curvature_1_m: -87.2516, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 180.0, speed_m_s: 0.0321391, curvature_1_m: -90.9239, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 190.0, speed_m_s: 0.02756, curvature_1_m: -96.0481, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0228317, curvature_1_m: -102.099, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 210.0, speed_m_s: 0.0219841, curvature_1_m: -100.675, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 220.0, speed_m_s: 0.0210791, curvature_1_m: -98.2489, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 230.0, speed_m_s: 0.0197791, curvature_1_m: -95.6807, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 240.0, speed_m_s: 0.0176202, curvature_1_m: -96.7269, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0153902, curvature_1_m: -97.2741, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0203225, curvature_1_m: 99.974, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -240.0, speed_m_s: 0.0222598, curvature_1_m: 98.87, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -230.0, speed_m_s: 0.0240901, curvature_1_m: 97.7402, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -220.0, speed_m_s: 0.0245966, curvature_1_m: 101.631, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -210.0, speed_m_s: 0.0252847, curvature_1_m: 103.1, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.026478, curvature_1_m: 103.2, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -190.0, speed_m_s: 0.0318938, curvature_1_m: 96.441, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -180.0, speed_m_s: 0.0363881, curvature_1_m: 92.264, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -170.0, speed_m_s: 0.0411022, curvature_1_m: 87.5529, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -160.0, speed_m_s: 0.0457388, curvature_1_m: 83.3743, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0511776, curvature_1_m: 78.1112, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -140.0, speed_m_s: 0.0565934, curvature_1_m: 73.4193, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -130.0, speed_m_s: 0.0626198, curvature_1_m: 69.9967, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -120.0, speed_m_s: 0.0678065, curvature_1_m: 71.2532, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -110.0, speed_m_s: 0.0710062, curvature_1_m: 69.1878, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0726182, curvature_1_m: 65.6242, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -90.0, speed_m_s: 0.0814168, curvature_1_m: 35.8101, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -80.0, speed_m_s: 0.0838109, curvature_1_m: 27.8996, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -70.0, speed_m_s: 0.0820467, curvature_1_m: 16.2781, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -60.0, speed_m_s: 0.0789944, curvature_1_m: 17.9365, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0822957, curvature_1_m: 15.0576, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -40.0, speed_m_s: 0.0633911, curvature_1_m: 4.34363, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -30.0, speed_m_s: 0.0650724, curvature_1_m: 3.4709, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -20.0, speed_m_s: 0.0659805, curvature_1_m: 2.43015, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -10.0, speed_m_s: 0.0662619, curvature_1_m: 1.24669, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0661752, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 10.0, speed_m_s: 0.0662619, curvature_1_m: -1.24669, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 20.0, speed_m_s: 0.0659805, curvature_1_m: -2.43015, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 30.0, speed_m_s: 0.0650724, curvature_1_m: -3.4709, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 40.0, speed_m_s: 0.0633911, curvature_1_m: -4.34363, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0822957, curvature_1_m: -15.0576, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 60.0, speed_m_s: 0.0789944, curvature_1_m: -17.9365, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 70.0, speed_m_s: 0.0820467, curvature_1_m: -16.2781, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 80.0, speed_m_s: 0.0838109, curvature_1_m: -27.8996, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 90.0, speed_m_s: 0.0814168, curvature_1_m: -35.8101, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0726182, curvature_1_m: -65.6242, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 110.0, speed_m_s: 0.0710062, curvature_1_m: -69.1878, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 120.0, speed_m_s: 0.0678065, curvature_1_m: -71.2532, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 130.0, speed_m_s: 0.0626198, curvature_1_m: -69.9967, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 140.0, speed_m_s: 0.0565934, curvature_1_m: -73.4193, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0511776, curvature_1_m: -78.1112, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 160.0, speed_m_s: 0.0457388, curvature_1_m: -83.3743, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 170.0, speed_m_s: 0.0411022, curvature_1_m: -87.5529, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 180.0, speed_m_s: 0.0363881, curvature_1_m: -92.264, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 190.0, speed_m_s: 0.0318938, curvature_1_m: -96.441, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.026478, curvature_1_m: -103.2, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 210.0, speed_m_s: 0.0252847, curvature_1_m: -103.1, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 220.0, speed_m_s: 0.0245966, curvature_1_m: -101.631, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 230.0, speed_m_s: 0.0240901, curvature_1_m: -97.7402, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 240.0, speed_m_s: 0.0222598, curvature_1_m: -98.87, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0203225, curvature_1_m: -99.974, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0248363, curvature_1_m: 101.122, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -240.0, speed_m_s: 0.0264985, curvature_1_m: 99.8478, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -230.0, speed_m_s: 0.0273549, curvature_1_m: 101.562, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -220.0, speed_m_s: 0.0278966, curvature_1_m: 103.495, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -210.0, speed_m_s: 0.0283558, curvature_1_m: 104.678, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0307646, curvature_1_m: 102.831, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -190.0, speed_m_s: 0.0358676, curvature_1_m: 97.1364, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -180.0, speed_m_s: 0.0403864, curvature_1_m: 92.6008, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -170.0, speed_m_s: 0.0452442, curvature_1_m: 87.6285, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -160.0, speed_m_s: 0.049946, curvature_1_m: 83.2839, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0556537, curvature_1_m: 77.6503, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -140.0, speed_m_s: 0.0612509, curvature_1_m: 72.7229, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -130.0, speed_m_s: 0.0674963, curvature_1_m: 68.5697, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -120.0, speed_m_s: 0.0729399, curvature_1_m: 69.9746, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -110.0, speed_m_s: 0.0766472, curvature_1_m: 67.8561, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.078874, curvature_1_m: 64.0307, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -90.0, speed_m_s: 0.0803474, curvature_1_m: 58.881, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -80.0, speed_m_s: 0.0886704, curvature_1_m: 24.9445, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -70.0, speed_m_s: 0.0909991, curvature_1_m: 22.3757, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -60.0, speed_m_s: 0.0930011, curvature_1_m: 19.4292, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0919977, curvature_1_m: 9.01828, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -40.0, speed_m_s: 0.094403, curvature_1_m: 7.12139, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -30.0, speed_m_s: 0.0954034, curvature_1_m: 5.56344, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -20.0, speed_m_s: 0.0961901, curvature_1_m: 3.73499, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -10.0, speed_m_s: 0.0968704, curvature_1_m: 1.82273, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0695114, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 10.0, speed_m_s: 0.0968704, curvature_1_m: -1.82273, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 20.0, speed_m_s: 0.0961901, curvature_1_m: -3.73499, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 30.0, speed_m_s: 0.0954034, curvature_1_m: -5.56344, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 40.0, speed_m_s: 0.094403, curvature_1_m: -7.12139, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0919977, curvature_1_m: -9.01828, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 60.0, speed_m_s: 0.0930011, curvature_1_m: -19.4292, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 70.0, speed_m_s: 0.0909991, curvature_1_m: -22.3757, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 80.0, speed_m_s: 0.0886704, curvature_1_m: -24.9445, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 90.0, speed_m_s: 0.0803474, curvature_1_m: -58.881, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.078874, curvature_1_m: -64.0307, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 110.0, speed_m_s: 0.0766472, curvature_1_m: -67.8561, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 120.0, speed_m_s: 0.0729399, curvature_1_m: -69.9746, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 130.0, speed_m_s: 0.0674963, curvature_1_m: -68.5697, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 140.0, speed_m_s: 0.0612509, curvature_1_m: -72.7229, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0556537, curvature_1_m: -77.6503, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 160.0, speed_m_s: 0.049946, curvature_1_m: -83.2839, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 170.0, speed_m_s: 0.0452442, curvature_1_m: -87.6285, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 180.0, speed_m_s: 0.0403864, curvature_1_m: -92.6008, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 190.0, speed_m_s: 0.0358676, curvature_1_m: -97.1364, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0307646, curvature_1_m: -102.831, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 210.0, speed_m_s: 0.0283558, curvature_1_m: -104.678, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 220.0, speed_m_s: 0.0278966, curvature_1_m: -103.495, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 230.0, speed_m_s: 0.0273549, curvature_1_m: -101.562, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 240.0, speed_m_s: 0.0264985, curvature_1_m: -99.8478, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0248363, curvature_1_m: -101.122, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0289859, curvature_1_m: 101.556, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -240.0, speed_m_s: 0.0298024, curvature_1_m: 103.843, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -230.0, speed_m_s: 0.0303771, curvature_1_m: 104.758, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -220.0, speed_m_s: 0.0308821, curvature_1_m: 105.272, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -210.0, speed_m_s: 0.0312743, curvature_1_m: 105.636, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0346249, curvature_1_m: 102.542, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -190.0, speed_m_s: 0.0393043, curvature_1_m: 97.9169, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -180.0, speed_m_s: 0.0442001, curvature_1_m: 92.3582, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -170.0, speed_m_s: 0.0490217, curvature_1_m: 87.4284, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -160.0, speed_m_s: 0.0538764, curvature_1_m: 82.8179, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0597628, curvature_1_m: 76.9671, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -140.0, speed_m_s: 0.0657105, curvature_1_m: 71.6217, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -130.0, speed_m_s: 0.0719629, curvature_1_m: 66.8431, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -120.0, speed_m_s: 0.0775704, curvature_1_m: 68.5812, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -110.0, speed_m_s: 0.0819587, curvature_1_m: 66.3091, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0849683, curvature_1_m: 62.2605, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -90.0, speed_m_s: 0.0871212, curvature_1_m: 57.013, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -80.0, speed_m_s: 0.0925042, curvature_1_m: 34.569, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -70.0, speed_m_s: 0.0965568, curvature_1_m: 24.6318, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -60.0, speed_m_s: 0.0997756, curvature_1_m: 16.7136, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.102588, curvature_1_m: 13.8536, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -40.0, speed_m_s: 0.105255, curvature_1_m: 10.7786, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -30.0, speed_m_s: 0.103936, curvature_1_m: 6.42949, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -20.0, speed_m_s: 0.100371, curvature_1_m: 2.88715, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -10.0, speed_m_s: 0.100517, curvature_1_m: 1.44685, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.100343, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 10.0, speed_m_s: 0.100517, curvature_1_m: -1.44685, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 20.0, speed_m_s: 0.100371, curvature_1_m: -2.88715, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 30.0, speed_m_s: 0.103936, curvature_1_m: -6.42949, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 40.0, speed_m_s: 0.105255, curvature_1_m: -10.7786, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.102588, curvature_1_m: -13.8536, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 60.0, speed_m_s: 0.0997756, curvature_1_m: -16.7136, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 70.0, speed_m_s: 0.0965568, curvature_1_m: -24.6318, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 80.0, speed_m_s: 0.0925042, curvature_1_m: -34.569, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 90.0, speed_m_s: 0.0871212, curvature_1_m: -57.013, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0849683, curvature_1_m: -62.2605, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 110.0, speed_m_s: 0.0819587, curvature_1_m: -66.3091, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 120.0, speed_m_s: 0.0775704, curvature_1_m: -68.5812, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 130.0, speed_m_s: 0.0719629, curvature_1_m: -66.8431, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 140.0, speed_m_s: 0.0657105, curvature_1_m: -71.6217, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0597628, curvature_1_m: -76.9671, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 160.0, speed_m_s: 0.0538764, curvature_1_m: -82.8179, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 170.0, speed_m_s: 0.0490217, curvature_1_m: -87.4284, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 180.0, speed_m_s: 0.0442001, curvature_1_m: -92.3582, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 190.0, speed_m_s: 0.0393043, curvature_1_m: -97.9169, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0346249, curvature_1_m: -102.542, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 210.0, speed_m_s: 0.0312743, curvature_1_m: -105.636, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 220.0, speed_m_s: 0.0308821, curvature_1_m: -105.272, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 230.0, speed_m_s: 0.0303771, curvature_1_m: -104.758, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 240.0, speed_m_s: 0.0298024, curvature_1_m: -103.843, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0289859, curvature_1_m: -101.556, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.032389, curvature_1_m: 105.237, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -240.0, speed_m_s: 0.0340642, curvature_1_m: 100.513, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -230.0, speed_m_s: 0.0338487, curvature_1_m: 103.953, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -220.0, speed_m_s: 0.033939, curvature_1_m: 105.312, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -210.0, speed_m_s: 0.0338644, curvature_1_m: 106.791, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0380062, curvature_1_m: 102.283, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -190.0, speed_m_s: 0.0425706, curvature_1_m: 98.1546, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -180.0, speed_m_s: 0.047666, curvature_1_m: 91.9685, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -170.0, speed_m_s: 0.0526149, curvature_1_m: 86.7943, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -160.0, speed_m_s: 0.0575946, curvature_1_m: 82.0225, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0634564, curvature_1_m: 76.1597, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -140.0, speed_m_s: 0.0699052, curvature_1_m: 70.2535, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -130.0, speed_m_s: 0.0762982, curvature_1_m: 65.0073, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -120.0, speed_m_s: 0.0818142, curvature_1_m: 66.7497, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -110.0, speed_m_s: 0.0870247, curvature_1_m: 64.319, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0909604, curvature_1_m: 60.1954, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -90.0, speed_m_s: 0.0940661, curvature_1_m: 54.6312, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -80.0, speed_m_s: 0.0967135, curvature_1_m: 48.5243, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -70.0, speed_m_s: 0.0996623, curvature_1_m: 41.5791, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -60.0, speed_m_s: 0.106579, curvature_1_m: 18.4961, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.110158, curvature_1_m: 14.9497, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -40.0, speed_m_s: 0.112376, curvature_1_m: 8.98407, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -30.0, speed_m_s: 0.113683, curvature_1_m: 6.79079, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -20.0, speed_m_s: 0.114753, curvature_1_m: 4.50684, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -10.0, speed_m_s: 0.115975, curvature_1_m: 2.19139, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.117402, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 10.0, speed_m_s: 0.115975, curvature_1_m: -2.19139, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 20.0, speed_m_s: 0.114753, curvature_1_m: -4.50684, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 30.0, speed_m_s: 0.113683, curvature_1_m: -6.79079, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 40.0, speed_m_s: 0.112376, curvature_1_m: -8.98407, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.110158, curvature_1_m: -14.9497, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 60.0, speed_m_s: 0.106579, curvature_1_m: -18.4961, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 70.0, speed_m_s: 0.0996623, curvature_1_m: -41.5791, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 80.0, speed_m_s: 0.0967135, curvature_1_m: -48.5243, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 90.0, speed_m_s: 0.0940661, curvature_1_m: -54.6312, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0909604, curvature_1_m: -60.1954, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 110.0, speed_m_s: 0.0870247, curvature_1_m: -64.319, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 120.0, speed_m_s: 0.0818142, curvature_1_m: -66.7497, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 130.0, speed_m_s: 0.0762982, curvature_1_m: -65.0073, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 140.0, speed_m_s: 0.0699052, curvature_1_m: -70.2535, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0634564, curvature_1_m: -76.1597, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 160.0, speed_m_s: 0.0575946, curvature_1_m: -82.0225, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 170.0, speed_m_s: 0.0526149, curvature_1_m: -86.7943, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 180.0, speed_m_s: 0.047666, curvature_1_m: -91.9685, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 190.0, speed_m_s: 0.0425706, curvature_1_m: -98.1546, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0380062, curvature_1_m: -102.283, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 210.0, speed_m_s: 0.0338644, curvature_1_m: -106.791, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 220.0, speed_m_s: 0.033939, curvature_1_m: -105.312, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 230.0, speed_m_s: 0.0338487, curvature_1_m: -103.953, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 240.0, speed_m_s: 0.0340642, curvature_1_m: -100.513, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.032389, curvature_1_m: -105.237, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0358414, curvature_1_m: 105.338, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -240.0, speed_m_s: 0.0362874, curvature_1_m: 106.145, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -230.0, speed_m_s: 0.0365261, curvature_1_m: 105.947, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -220.0, speed_m_s: 0.0363871, curvature_1_m: 107.134, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -210.0, speed_m_s: 0.0363267, curvature_1_m: 107.411, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0410067, curvature_1_m: 102.094, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -190.0, speed_m_s: 0.0455336, curvature_1_m: 97.9605, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -180.0, speed_m_s: 0.0507305, curvature_1_m: 91.5541, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -170.0, speed_m_s: 0.0558986, curvature_1_m: 86.0808, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -160.0, speed_m_s: 0.0609746, curvature_1_m: 80.9108, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0667685, curvature_1_m: 75.2881, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -140.0, speed_m_s: 0.0734646, curvature_1_m: 69.0178, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -130.0, speed_m_s: 0.0804339, curvature_1_m: 63.1705, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -120.0, speed_m_s: 0.0858638, curvature_1_m: 64.323, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -110.0, speed_m_s: 0.0915962, curvature_1_m: 62.0871, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0967264, curvature_1_m: 57.5696, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -90.0, speed_m_s: 0.100787, curvature_1_m: 52.2676, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -80.0, speed_m_s: 0.104579, curvature_1_m: 45.8564, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -70.0, speed_m_s: 0.108421, curvature_1_m: 39.0888, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -60.0, speed_m_s: 0.112698, curvature_1_m: 32.0274, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.117772, curvature_1_m: 16.2153, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -40.0, speed_m_s: 0.120168, curvature_1_m: 9.9259, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -30.0, speed_m_s: 0.121851, curvature_1_m: 7.42523, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -20.0, speed_m_s: 0.123326, curvature_1_m: 4.89844, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -10.0, speed_m_s: 0.125048, curvature_1_m: 2.34004, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.126457, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 10.0, speed_m_s: 0.125048, curvature_1_m: -2.34004, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 20.0, speed_m_s: 0.123326, curvature_1_m: -4.89844, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 30.0, speed_m_s: 0.121851, curvature_1_m: -7.42523, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 40.0, speed_m_s: 0.120168, curvature_1_m: -9.9259, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.117772, curvature_1_m: -16.2153, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 60.0, speed_m_s: 0.112698, curvature_1_m: -32.0274, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 70.0, speed_m_s: 0.108421, curvature_1_m: -39.0888, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 80.0, speed_m_s: 0.104579, curvature_1_m: -45.8564, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 90.0, speed_m_s: 0.100787, curvature_1_m: -52.2676, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0967264, curvature_1_m: -57.5696, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 110.0, speed_m_s: 0.0915962, curvature_1_m: -62.0871, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 120.0, speed_m_s: 0.0858638, curvature_1_m: -64.323, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 130.0, speed_m_s: 0.0804339, curvature_1_m: -63.1705, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 140.0, speed_m_s: 0.0734646, curvature_1_m: -69.0178, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0667685, curvature_1_m: -75.2881, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 160.0, speed_m_s: 0.0609746, curvature_1_m: -80.9108, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 170.0, speed_m_s: 0.0558986, curvature_1_m: -86.0808, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 180.0, speed_m_s: 0.0507305, curvature_1_m: -91.5541, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 190.0, speed_m_s: 0.0455336, curvature_1_m: -97.9605, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0410067, curvature_1_m: -102.094, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 210.0, speed_m_s: 0.0363267, curvature_1_m: -107.411, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 220.0, speed_m_s: 0.0363871, curvature_1_m: -107.134, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 230.0, speed_m_s: 0.0365261, curvature_1_m: -105.947, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 240.0, speed_m_s: 0.0362874, curvature_1_m: -106.145, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0358414, curvature_1_m: -105.338, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0391694, curvature_1_m: 105.461, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -240.0, speed_m_s: 0.039245, curvature_1_m: 106.24, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -230.0, speed_m_s: 0.039215, curvature_1_m: 107.033, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -220.0, speed_m_s: 0.0390638, curvature_1_m: 106.795, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -210.0, speed_m_s: 0.0386799, curvature_1_m: 107.47, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0436614, curvature_1_m: 101.69, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -190.0, speed_m_s: 0.0482541, curvature_1_m: 97.2484, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -180.0, speed_m_s: 0.0529002, curvature_1_m: 92.3164, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -170.0, speed_m_s: 0.0590811, curvature_1_m: 84.5821, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -160.0, speed_m_s: 0.064535, curvature_1_m: 79.1261, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0702127, curvature_1_m: 73.6491, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -140.0, speed_m_s: 0.076593, curvature_1_m: 67.7397, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -130.0, speed_m_s: 0.0837459, curvature_1_m: 61.6521, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -120.0, speed_m_s: 0.0897998, curvature_1_m: 61.4284, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -110.0, speed_m_s: 0.0956056, curvature_1_m: 59.7691, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.101836, curvature_1_m: 55.3273, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -90.0, speed_m_s: 0.107348, curvature_1_m: 49.4088, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -80.0, speed_m_s: 0.112146, curvature_1_m: 43.3787, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -70.0, speed_m_s: 0.117069, curvature_1_m: 36.6418, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -60.0, speed_m_s: 0.122687, curvature_1_m: 29.6085, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.128033, curvature_1_m: 23.1968, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -40.0, speed_m_s: 0.131706, curvature_1_m: 17.9124, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -30.0, speed_m_s: 0.135259, curvature_1_m: 12.9492, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -20.0, speed_m_s: 0.138343, curvature_1_m: 8.3854, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -10.0, speed_m_s: 0.134053, curvature_1_m: 2.47589, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.13615, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 10.0, speed_m_s: 0.134053, curvature_1_m: -2.47589, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 20.0, speed_m_s: 0.138343, curvature_1_m: -8.3854, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 30.0, speed_m_s: 0.135259, curvature_1_m: -12.9492, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 40.0, speed_m_s: 0.131706, curvature_1_m: -17.9124, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.128033, curvature_1_m: -23.1968, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 60.0, speed_m_s: 0.122687, curvature_1_m: -29.6085, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 70.0, speed_m_s: 0.117069, curvature_1_m: -36.6418, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 80.0, speed_m_s: 0.112146, curvature_1_m: -43.3787, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 90.0, speed_m_s: 0.107348, curvature_1_m: -49.4088, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.101836, curvature_1_m: -55.3273, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 110.0, speed_m_s: 0.0956056, curvature_1_m: -59.7691, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 120.0, speed_m_s: 0.0897998, curvature_1_m: -61.4284, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 130.0, speed_m_s: 0.0837459, curvature_1_m: -61.6521, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 140.0, speed_m_s: 0.076593, curvature_1_m: -67.7397, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0702127, curvature_1_m: -73.6491, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 160.0, speed_m_s: 0.064535, curvature_1_m: -79.1261, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 170.0, speed_m_s: 0.0590811, curvature_1_m: -84.5821, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 180.0, speed_m_s: 0.0529002, curvature_1_m: -92.3164, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 190.0, speed_m_s: 0.0482541, curvature_1_m: -97.2484, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0436614, curvature_1_m: -101.69, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 210.0, speed_m_s: 0.0386799, curvature_1_m: -107.47, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 220.0, speed_m_s: 0.0390638, curvature_1_m: -106.795, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 230.0, speed_m_s: 0.039215, curvature_1_m: -107.033, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 240.0, speed_m_s: 0.039245, curvature_1_m: -106.24, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0391694, curvature_1_m: -105.461, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0418307, curvature_1_m: 106.438, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -240.0, speed_m_s: 0.0419553, curvature_1_m: 106.552, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -230.0, speed_m_s: 0.0417504, curvature_1_m: 106.894, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -220.0, speed_m_s: 0.0414382, curvature_1_m: 106.961, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -210.0, speed_m_s: 0.0409618, curvature_1_m: 106.986, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0459404, curvature_1_m: 101.332, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -190.0, speed_m_s: 0.0507292, curvature_1_m: 96.395, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -180.0, speed_m_s: 0.0553799, curvature_1_m: 91.4094, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -170.0, speed_m_s: 0.0608702, curvature_1_m: 84.9687, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -160.0, speed_m_s: 0.067195, curvature_1_m: 77.9261, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0736366, curvature_1_m: 71.4366, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -140.0, speed_m_s: 0.0802089, curvature_1_m: 65.5418, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -130.0, speed_m_s: 0.0871071, curvature_1_m: 59.7105, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -120.0, speed_m_s: 0.0935981, curvature_1_m: 58.333, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -110.0, speed_m_s: 0.0991377, curvature_1_m: 57.5301, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.106364, curvature_1_m: 52.6499, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -90.0, speed_m_s: 0.113433, curvature_1_m: 46.655, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -80.0, speed_m_s: 0.119738, curvature_1_m: 40.4808, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -70.0, speed_m_s: 0.126097, curvature_1_m: 33.7915, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -60.0, speed_m_s: 0.13238, curvature_1_m: 27.3552, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.136947, curvature_1_m: 21.9764, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -40.0, speed_m_s: 0.1406, curvature_1_m: 17.139, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -30.0, speed_m_s: 0.144054, curvature_1_m: 12.4901, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -20.0, speed_m_s: 0.147099, curvature_1_m: 8.11752, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -10.0, speed_m_s: 0.150396, curvature_1_m: 3.91583, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.153957, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 10.0, speed_m_s: 0.150396, curvature_1_m: -3.91583, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 20.0, speed_m_s: 0.147099, curvature_1_m: -8.11752, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 30.0, speed_m_s: 0.144054, curvature_1_m: -12.4901, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 40.0, speed_m_s: 0.1406, curvature_1_m: -17.139, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.136947, curvature_1_m: -21.9764, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 60.0, speed_m_s: 0.13238, curvature_1_m: -27.3552, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 70.0, speed_m_s: 0.126097, curvature_1_m: -33.7915, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 80.0, speed_m_s: 0.119738, curvature_1_m: -40.4808, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 90.0, speed_m_s: 0.113433, curvature_1_m: -46.655, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.106364, curvature_1_m: -52.6499, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 110.0, speed_m_s: 0.0991377, curvature_1_m: -57.5301, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 120.0, speed_m_s: 0.0935981, curvature_1_m: -58.333, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 130.0, speed_m_s: 0.0871071, curvature_1_m: -59.7105, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 140.0, speed_m_s: 0.0802089, curvature_1_m: -65.5418, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0736366, curvature_1_m: -71.4366, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 160.0, speed_m_s: 0.067195, curvature_1_m: -77.9261, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 170.0, speed_m_s: 0.0608702, curvature_1_m: -84.9687, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 180.0, speed_m_s: 0.0553799, curvature_1_m: -91.4094, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 190.0, speed_m_s: 0.0507292, curvature_1_m: -96.395, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0459404, curvature_1_m: -101.332, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 210.0, speed_m_s: 0.0409618, curvature_1_m: -106.986, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 220.0, speed_m_s: 0.0414382, curvature_1_m: -106.961, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 230.0, speed_m_s: 0.0417504, curvature_1_m: -106.894, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 240.0, speed_m_s: 0.0419553, curvature_1_m: -106.552, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0418307, curvature_1_m: -106.438, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0447334, curvature_1_m: 106.038, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -240.0, speed_m_s: 0.0444716, curvature_1_m: 106.531, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -230.0, speed_m_s: 0.0441443, curvature_1_m: 106.797, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -220.0, speed_m_s: 0.0437288, curvature_1_m: 106.416, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -210.0, speed_m_s: 0.0431975, curvature_1_m: 105.958, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.048059, curvature_1_m: 100.608, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -190.0, speed_m_s: 0.0532075, curvature_1_m: 94.7977, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -180.0, speed_m_s: 0.0578533, curvature_1_m: 89.6285, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -170.0, speed_m_s: 0.0633486, curvature_1_m: 83.2526, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -160.0, speed_m_s: 0.0696291, curvature_1_m: 76.3443, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0764403, curvature_1_m: 69.5352, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -140.0, speed_m_s: 0.0832533, curvature_1_m: 63.4476, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -130.0, speed_m_s: 0.0909517, curvature_1_m: 57.0166, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -120.0, speed_m_s: 0.0973845, curvature_1_m: 54.8885, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -110.0, speed_m_s: 0.103244, curvature_1_m: 53.5354, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.110424, curvature_1_m: 49.5013, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -90.0, speed_m_s: 0.119115, curvature_1_m: 43.494, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -80.0, speed_m_s: 0.127314, curvature_1_m: 37.151, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -70.0, speed_m_s: 0.134974, curvature_1_m: 30.9712, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -60.0, speed_m_s: 0.140475, curvature_1_m: 25.7328, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.144953, curvature_1_m: 20.9282, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -40.0, speed_m_s: 0.148949, curvature_1_m: 16.3115, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -30.0, speed_m_s: 0.152386, curvature_1_m: 11.9432, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -20.0, speed_m_s: 0.155193, curvature_1_m: 7.82924, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -10.0, speed_m_s: 0.159117, curvature_1_m: 3.76735, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.161031, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 10.0, speed_m_s: 0.159117, curvature_1_m: -3.76735, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 20.0, speed_m_s: 0.155193, curvature_1_m: -7.82924, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 30.0, speed_m_s: 0.152386, curvature_1_m: -11.9432, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 40.0, speed_m_s: 0.148949, curvature_1_m: -16.3115, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.144953, curvature_1_m: -20.9282, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 60.0, speed_m_s: 0.140475, curvature_1_m: -25.7328, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 70.0, speed_m_s: 0.134974, curvature_1_m: -30.9712, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 80.0, speed_m_s: 0.127314, curvature_1_m: -37.151, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 90.0, speed_m_s: 0.119115, curvature_1_m: -43.494, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.110424, curvature_1_m: -49.5013, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 110.0, speed_m_s: 0.103244, curvature_1_m: -53.5354, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 120.0, speed_m_s: 0.0973845, curvature_1_m: -54.8885, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 130.0, speed_m_s: 0.0909517, curvature_1_m: -57.0166, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 140.0, speed_m_s: 0.0832533, curvature_1_m: -63.4476, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0764403, curvature_1_m: -69.5352, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 160.0, speed_m_s: 0.0696291, curvature_1_m: -76.3443, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 170.0, speed_m_s: 0.0633486, curvature_1_m: -83.2526, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 180.0, speed_m_s: 0.0578533, curvature_1_m: -89.6285, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 190.0, speed_m_s: 0.0532075, curvature_1_m: -94.7977, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.048059, curvature_1_m: -100.608, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 210.0, speed_m_s: 0.0431975, curvature_1_m: -105.958, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 220.0, speed_m_s: 0.0437288, curvature_1_m: -106.416, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 230.0, speed_m_s: 0.0441443, curvature_1_m: -106.797, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 240.0, speed_m_s: 0.0444716, curvature_1_m: -106.531, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0447334, curvature_1_m: -106.038, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0473013, curvature_1_m: 105.92, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -240.0, speed_m_s: 0.0468723, curvature_1_m: 106.284, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -230.0, speed_m_s: 0.0463753, curvature_1_m: 106.451, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -220.0, speed_m_s: 0.0458472, curvature_1_m: 105.816, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -210.0, speed_m_s: 0.0452946, curvature_1_m: 104.897, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0497008, curvature_1_m: 99.9797, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -190.0, speed_m_s: 0.0552072, curvature_1_m: 93.5816, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -180.0, speed_m_s: 0.0600818, curvature_1_m: 87.9198, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -170.0, speed_m_s: 0.0655117, curvature_1_m: 81.595, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -160.0, speed_m_s: 0.0715272, curvature_1_m: 75.0279, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0782368, curvature_1_m: 68.2735, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -140.0, speed_m_s: 0.0851475, curvature_1_m: 62.038, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -130.0, speed_m_s: 0.093247, curvature_1_m: 55.2071, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -120.0, speed_m_s: 0.101124, curvature_1_m: 51.1956, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -110.0, speed_m_s: 0.107539, curvature_1_m: 49.2922, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.114844, curvature_1_m: 45.818, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -90.0, speed_m_s: 0.124662, curvature_1_m: 39.7654, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -80.0, speed_m_s: 0.134669, curvature_1_m: 33.8531, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -70.0, speed_m_s: 0.142284, curvature_1_m: 28.6469, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -60.0, speed_m_s: 0.147539, curvature_1_m: 24.2648, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.152363, curvature_1_m: 19.8018, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -40.0, speed_m_s: 0.156323, curvature_1_m: 15.5733, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -30.0, speed_m_s: 0.160101, curvature_1_m: 11.4109, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -20.0, speed_m_s: 0.162921, curvature_1_m: 7.43443, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -10.0, speed_m_s: 0.165085, curvature_1_m: 3.56664, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.166213, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 10.0, speed_m_s: 0.165085, curvature_1_m: -3.56664, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 20.0, speed_m_s: 0.162921, curvature_1_m: -7.43443, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 30.0, speed_m_s: 0.160101, curvature_1_m: -11.4109, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 40.0, speed_m_s: 0.156323, curvature_1_m: -15.5733, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.152363, curvature_1_m: -19.8018, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 60.0, speed_m_s: 0.147539, curvature_1_m: -24.2648, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 70.0, speed_m_s: 0.142284, curvature_1_m: -28.6469, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 80.0, speed_m_s: 0.134669, curvature_1_m: -33.8531, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 90.0, speed_m_s: 0.124662, curvature_1_m: -39.7654, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.114844, curvature_1_m: -45.818, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 110.0, speed_m_s: 0.107539, curvature_1_m: -49.2922, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 120.0, speed_m_s: 0.101124, curvature_1_m: -51.1956, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 130.0, speed_m_s: 0.093247, curvature_1_m: -55.2071, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 140.0, speed_m_s: 0.0851475, curvature_1_m: -62.038, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0782368, curvature_1_m: -68.2735, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 160.0, speed_m_s: 0.0715272, curvature_1_m: -75.0279, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 170.0, speed_m_s: 0.0655117, curvature_1_m: -81.595, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 180.0, speed_m_s: 0.0600818, curvature_1_m: -87.9198, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 190.0, speed_m_s: 0.0552072, curvature_1_m: -93.5816, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0497008, curvature_1_m: -99.9797, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 210.0, speed_m_s: 0.0452946, curvature_1_m: -104.897, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 220.0, speed_m_s: 0.0458472, curvature_1_m: -105.816, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 230.0, speed_m_s: 0.0463697, curvature_1_m: -106.448, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 240.0, speed_m_s: 0.0468721, curvature_1_m: -106.3, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0472937, curvature_1_m: -105.942, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 5.98109, speed_m_s: 0.00160588}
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
    - [145.5376483417684, 145.3478903497877, 144.98631081148199, 139.1961983310592, 124.05665693938013, 103.42246233058, 90.3172686025678,
      68.9236439409127, 36.95792184271191, 36.95792184271191, 36.95792184271191, 36.95792184271191, 36.95792184271191, 36.95792184271191,
      36.95792184271191, 36.95792184271191, 36.95792184271191, 36.95792184271191, 34.34868495051691, 34.34868495051691, 34.34868495051691,
      34.34868495051691, 29.469255533881864, 6.19897939927975, 6.19897939927975, 2.1316282072803006e-13, -6.19897939928002,
      -6.19897939928002, -29.46925553388151, -34.34868495051681, -34.34868495051681, -34.34868495051681, -34.34868495051681,
      -36.957921842706924, -36.957921842706924, -36.957921842706924, -36.957921842706924, -36.957921842706924, -36.957921842706924,
      -36.957921842706924, -36.957921842706924, -36.957921842706924, -36.957921842706924, -68.92364394102366, -90.31726860271735,
      -103.42246233019, -124.05665693844583, -139.19619832990318, -144.9863108103216, -145.34789034877323, -145.53764834101898]
    - [128.41835771179325, 116.04600070296084, 116.04600070296084, 116.04600070296084, 103.79560225766991, 69.74334903789753,
      47.940744339430246, 43.73822535780633, 43.73822535780633, 43.73822535780633, 43.73822535780633, 43.73822535780633, 43.73822535780633,
      43.73822535780633, 43.73822535780633, 43.73822535780633, 41.83876749917886, 41.04738563716058, 34.812565620667506, 34.12701531529787,
      34.12701531529787, 34.12701531529787, 32.315471307378914, 25.011997461735525, 5.899876280821893, 1.4210854715202004e-13,
      -5.899876280823392, -25.011997461739355, -32.3154713073795, -34.127015315297626, -34.127015315297626, -34.127015315297626,
      -34.81256562066805, -41.047385637140735, -41.8387674991805, -43.73822535784959, -43.73822535784959, -43.73822535784959,
      -43.73822535784959, -43.73822535784959, -43.73822535784959, -43.73822535784959, -43.73822535784959, -43.73822535784959,
      -47.94074433934944, -69.74334903737108, -103.79560225705312, -116.04600070251347, -116.04600070251347, -116.04600070251347,
      -128.418357711539]
    - [111.47085103686703, 91.66397495298455, 85.55709694821132, 85.55709694821132, 74.73448764359853, 51.22375418803695,
      51.22375418803695, 51.22375418803695, 51.22375418803695, 51.22375418803695, 51.22375418803695, 51.22375418803695, 51.22375418803695,
      51.22375418803695, 51.22375418803695, 51.22375418803695, 42.61979015462073, 42.14653790676018, 33.86280501801202, 32.20884081686145,
      32.20884081686145, 31.463777770186283, 30.305795702929075, 28.29230847855537, 9.588021498858637, 1.6342482922482304e-13,
      -9.58802149885937, -28.292308478557516, -30.305795702930013, -31.463777770186624, -32.20884081686168, -32.20884081686168,
      -33.862805018011585, -42.14653790673586, -42.61979015466973, -51.223754188370265, -51.223754188370265, -51.223754188370265,
      -51.223754188370265, -51.223754188370265, -51.223754188370265, -51.223754188370265, -51.223754188370265, -51.223754188370265,
      -51.223754188370265, -51.223754188370265, -74.73448764372185, -85.55709694843942, -85.55709694843942, -91.6639749531894,
      -111.47085103699162]
    - [83.16548478978108, 74.83405387056526, 65.30013124505547, 61.81077161904173, 61.81077161904173, 61.81077161904173, 61.81077161904173,
      61.81077161904173, 61.81077161904173, 61.81077161904173, 61.81077161904173, 61.81077161904173, 61.81077161904173, 61.81077161904173,
      61.81077161904173, 61.81077161904173, 35.85928048056816, 35.85928048056816, 31.606408706953218, 28.324138234276372,
      27.75890613309191, 25.011598279754402, 22.221555329367234, 18.302581038674248, 11.705848391014314, -1.1368683772161603e-13,
      -11.705848391013724, -18.302581038672884, -22.22155532936553, -25.01159827975362, -27.7589061330916, -28.324138234275566,
      -31.60640870695518, -35.85928048057372, -35.85928048057372, -61.81077161965748, -61.81077161965748, -61.81077161965748,
      -61.81077161965748, -61.81077161965748, -61.81077161965748, -61.81077161965748, -61.81077161965748, -61.81077161965748,
      -61.81077161965748, -61.81077161965748, -61.81077161965748, -61.81077161965748, -65.30013124542785, -74.83405387081746,
      -83.16548478985528]
    - [70.06316093760185, 70.06316093760185, 70.06316093760185, 70.06316093760185, 70.06316093760185, 70.06316093760185, 70.06316093760185,
      70.06316093760185, 70.06316093760185, 70.06316093760185, 70.06316093760185, 70.06316093760185, 70.06316093760185, 70.06316093760185,
      70.06316093760185, 51.06373908328431, 27.88934634153241, 27.88934634153241, 26.985551513069886, 23.460932918677713,
      23.069598923688375, 19.75763457496633, 17.021812466252914, 11.585711855645645, 5.300639500094388, -3.197442310920451e-13,
      -5.300639500094906, -11.58571185564632, -17.021812466254378, -19.757634574967728, -23.069598923688705, -23.460932918679195,
      -26.985551513068025, -27.889346341523833, -27.889346341523833, -51.06373908320605, -70.06316093646791, -70.06316093646791,
      -70.06316093646791, -70.06316093646791, -70.06316093646791, -70.06316093646791, -70.06316093646791, -70.06316093646791,
      -70.06316093646791, -70.06316093646791, -70.06316093646791, -70.06316093646791, -70.06316093646791, -70.06316093646791,
      -70.06316093646791]
    - [80.18744672832915, 80.18744672832915, 80.18744672832915, 80.18744672832915, 80.18744672832915, 80.18744672832915, 80.18744672832915,
      80.18744672832915, 80.18744672832915, 80.18744672832915, 80.18744672832915, 74.62317917960134, 72.14126708021321, 72.14126708021321,
      72.14126708021321, 47.51089816722227, 27.17638922512301, 27.17638922512301, 27.17638922512301, 18.57472985208379, 17.17867194690089,
      15.011476690232406, 11.1731815767332, 7.242705758027881, 3.917522607472975, 5.329070518200751e-13, -3.9175226074717457,
      -7.242705758027476, -11.17318157673379, -15.011476690229614, -17.17867194690087, -18.574729852085873, -27.176389225117184,
      -27.176389225117184, -27.176389225117184, -47.51089816737738, -72.14126708100126, -72.14126708100126, -72.14126708100126,
      -74.62317918123578, -80.18744672329314, -80.18744672329314, -80.18744672329314, -80.18744672329314, -80.18744672329314,
      -80.18744672329314, -80.18744672329314, -80.18744672329314, -80.18744672329314, -80.18744672329314, -80.18744672329314]
    - [89.96022471912022, 89.96022471912022, 89.96022471912022, 89.96022471912022, 89.96022471912022, 89.96022471912022, 89.96022471912022,
      89.96022471912022, 89.96022471912022, 84.91553281280592, 80.04700971810531, 74.85852520343259, 72.202502639764, 72.202502639764,
      72.202502639764, 55.037309599093476, 25.877506637608207, 25.877506637608207, 25.877506637608207, 16.542224916099187,
      10.713904530704674, 10.713904530704674, 6.625825368604993, 4.604855704383375, 2.5308878744593315, -1.7053025658242404e-13,
      -2.5308878744598644, -4.604855704385038, -6.625825368603067, -10.713904530709677, -10.713904530709677, -16.54222491608389,
      -25.877506637627526, -25.877506637627526, -25.877506637627526, -55.03730959925686, -72.20250263984242, -72.20250263984242,
      -72.20250263984242, -74.8585251967355, -80.04700973426735, -84.91553280905289, -89.96022473709392, -89.96022473709392,
      -89.96022473709392, -89.96022473709392, -89.96022473709392, -89.96022473709392, -89.96022473709392, -89.96022473709392,
      -89.96022473709392]
    - [97.58194670078126, 97.58194670078126, 97.58194670078126, 97.58194670078126, 97.58194670078126, 97.58194670078126, 97.58194670078126,
      97.55420160189507, 88.71961764454053, 85.65042334204313, 81.58456798636003, 76.30274862135525, 72.13844419628103, 72.13844419628103,
      72.13844419628103, 63.12694892576913, 33.62670597483405, 22.381809770814993, 22.381809770814993, 22.381809770814993,
      10.547710672817072, 5.970118219752585, 5.534763690795501, 3.7183306118124477, 1.8401872361606166, 3.836930773104541e-13,
      -1.8401872361610287, -3.7183306118114814, -5.534763690793255, -5.9701182197566425, -10.547710672789052, -22.381809770825107,
      -22.381809770825107, -22.381809770825107, -33.626705975056346, -63.126948925099555, -72.13844419590484, -72.13844419590484,
      -72.13844419590484, -76.30274862849785, -81.58456798375958, -85.65042328581625, -88.7196176743546, -97.55420177492641,
      -97.58194665742012, -97.58194665742012, -97.58194665742012, -97.58194665742012, -97.58194665742012, -97.58194665742012,
      -97.58194665742012]
    - [100.9090059469029, 100.9090059469029, 100.9090059469029, 100.9090059469029, 100.9090059469029, 100.9090059469029, 100.9090059469029,
      95.01191476586688, 90.81720190962292, 86.59417110736877, 81.6410279659023, 76.05148282784884, 70.64709515723689, 70.64709515723689,
      70.64709515723689, 70.51413753259408, 51.84171702867559, 29.350536053911725, 19.2364899426235, 19.2364899426235, 15.465397848319832,
      2.6659984333790945, 2.464845512973767, 2.344692564576839, 1.0491395815596292, 3.197442310920451e-13, -1.0491395815588902,
      -2.3446925645764694, -2.4648455129773694, -2.6659984333841678, -15.465397848227923, -19.236489942695954, -19.236489942695954,
      -29.35053605412515, -51.8417170279355, -70.51413753087714, -70.64709515814566, -70.64709515814566, -70.64709515814566,
      -76.05148281833708, -81.64102794912905, -86.59417122772648, -90.81720197919586, -95.01191411904688, -100.90900587617324,
      -100.90900587617324, -100.90900587617324, -100.90900587617324, -100.90900587617324, -100.90900587617324, -100.90900587617324]
    - [103.1113760475906, 103.1113760475906, 103.1113760475906, 103.1113760475906, 103.1113760475906, 103.1113760475906, 103.1113760475906,
      95.53286324448761, 91.52584374783827, 86.17461784539347, 81.38582158749347, 75.75635592634501, 69.13283399937164, 69.13283399937164,
      69.13283399937164, 66.07801433737927, 64.64844460607193, 37.18038733155156, 20.73276883788448, 20.73276883788448, 12.593954930588176,
      6.860615616010065, 6.389250066611787, 4.040324599284702, 2.129493440380301, 2.4868995751603507e-13, -2.1294934403811325,
      -4.0403245992854835, -6.389250066606465, -6.860615616023736, -12.593954930543923, -20.732768837916062, -20.732768837916062,
      -37.180387330500416, -64.64844460343181, -66.07801433949311, -69.13283400080765, -69.13283400080765, -69.13283400080765,
      -75.75635591746644, -81.38582166273338, -86.17461765283754, -91.5258433306195, -95.53286440955145, -103.11137828956564,
      -103.11137828956564, -103.11137828956564, -103.11137828956564, -103.11137828956564, -103.11137828956564, -103.11137828956564]
    - [104.81206730811294, 104.81206730811294, 104.81206730811294, 104.81206730811294, 104.81206730811294, 104.81206730811294,
      102.84621925282305, 96.6905247950469, 90.3771869864856, 86.00398823188954, 80.47614088118743, 74.5716655832732, 67.92408651936468,
      67.92408651936468, 67.92408651936468, 62.2561237072528, 62.07714160423153, 48.02835300652366, 28.83766792313945, 14.505936223303259,
      14.505936223303259, 14.340790264788708, 8.207382240238772, 2.6576467484137964, 1.2274309411961468, 4.263256414560601e-14,
      -1.2274309411956992, -2.657646748410677, -8.207382240245586, -14.340790264799914, -14.505936223264989, -14.505936223264989,
      -28.837667923197053, -48.02835300629557, -62.07714160153405, -62.25612371202014, -67.92408650796273, -67.92408650796273,
      -67.92408650796273, -74.57166562789408, -80.47614075396538, -86.00398836838724, -90.37718821323986, -96.69052344882596,
      -102.84621196222881, -104.81205915815553, -104.81205915815553, -104.81205915815553, -104.81205915815553, -104.81205915815553,
      -104.81205915815553]
    - [105.35251935786178, 105.35251935786178, 105.35251935786178, 105.35251935786178, 105.35251935786178, 105.35251935786178,
      101.67431905782483, 97.1667775666949, 89.27240019239859, 85.7225153652742, 79.64526982306026, 73.85201049978804, 65.35863810397451,
      65.35863810397451, 65.35863810397451, 61.33510921281302, 55.448287808067874, 51.7833046505163, 46.16985217011562, 29.78590828586298,
      15.448387347874046, 4.850273007073632, 4.6313818489540495, 4.6313818489540495, 3.017322263563514, -5.684341886080802e-14,
      -3.0173222635644663, -4.631381848955236, -4.631381848955236, -4.850273007024207, -15.448387347866749, -29.785908287025038,
      -46.169852169144335, -51.78330465208755, -55.44828780822478, -61.33510921258015, -65.35863810922292, -65.35863810922292,
      -65.35863810922292, -73.85201056597485, -79.64526967639657, -85.72251582312919, -89.27239747691036, -97.16677773685501,
      -101.67433563477007, -105.35254970061064, -105.35254970061064, -105.35254970061064, -105.35254970061064, -105.35254970061064,
      -105.35254970061064]
    - [106.8249411243928, 106.8249411243928, 106.8249411243928, 106.8249411243928, 106.8249411243928, 106.8249411243928, 100.70017191240667,
      97.03319558412795, 89.80042839593601, 82.51457476139572, 77.79424057259229, 73.54381098612544, 63.17835562109446, 62.40366782162539,
      62.40366782162539, 58.877167272774244, 52.743855946483265, 45.59553725635148, 39.65722059441063, 34.648676446529805,
      24.240522472916656, 15.13485814596553, 11.9769939601914, 7.674873573703394, 1.1470924986563773, 5.684341886080802e-14,
      -1.1470924986579973, -7.674873573699358, -11.976993960183748, -15.134858146122411, -24.24052247260464, -34.6486764475638,
      -39.657220592651605, -45.59553725978511, -52.74385593931755, -58.87716727934397, -62.40366781141929, -62.40366781141929,
      -63.17835572114052, -73.5438107638032, -77.79424078321422, -82.51457464406796, -89.80043015616015, -97.03320390641748,
      -100.70013720949282, -106.82485427059885, -106.82485427059885, -106.82485427059885, -106.82485427059885, -106.82485427059885,
      -106.82485427059885]
    - [106.86726615478356, 106.86726615478356, 106.86726615478356, 106.86726615478356, 106.86726615478356, 106.86726615478356,
      100.0402431137677, 96.04797055769954, 90.88742516392611, 82.47989521325994, 75.36885391058986, 70.35437537889361, 62.34408914687653,
      59.33323377320198, 59.33323377320198, 57.020813158117946, 49.54079528105221, 44.255627350664, 36.575020955292075, 28.65256108046325,
      24.241469420013466, 20.051449612353707, 14.851695297406621, 9.94847558832275, 3.718485658024548, 6.679101716144942e-13,
      -3.718485658024676, -9.94847558832879, -14.851695297372288, -20.051449612480454, -24.241469419725128, -28.652561080981805,
      -36.57502095353616, -44.25562735481841, -49.54079527037852, -57.02081319126376, -59.33323373412024, -59.33323373412024,
      -62.34408934387495, -70.35437492987205, -75.36885521886853, -82.47989245468908, -90.88742668079902, -96.04795103611059,
      -100.04028087248548, -106.86754460849363, -106.86754460849363, -106.86754460849363, -106.86754460849363, -106.86754460849363,
      -106.86754460849363]
    - [106.74059110230263, 106.74059110230263, 106.74059110230263, 106.74059110230263, 106.74059110230263, 106.74059110230263,
      99.22501463468595, 93.65171891255902, 88.78333908607021, 81.96006326120227, 73.65841349494012, 67.42016030989517, 59.99723314413508,
      55.36499674159034, 55.36499674159034, 53.13800500231706, 46.12802252869274, 39.8343205760218, 33.0393613976884, 26.881599388617133,
      21.121850736856203, 15.740548720453546, 10.952672770412285, 7.283948909205954, 4.0855337798866245, -5.329070518200751e-13,
      -4.085533779888429, -7.283948909205428, -10.952672770418054, -15.740548720398358, -21.121850736976178, -26.881599388542632,
      -33.03936139790691, -39.834320577026894, -46.128022527146356, -53.13800499303676, -55.3649967048886, -55.3649967048886,
      -59.99723346083806, -67.4201595415219, -73.65841441623965, -81.96006051187811, -88.78335553392729, -93.65171635361766,
      -99.22504692764349, -106.73978306193888, -106.73978306193888, -106.73978306193888, -106.73978306193888, -106.73978306193888,
      -106.73978306193888]
    - [106.01310971320528, 106.01310971320528, 106.01310971320528, 106.01310971320528, 106.01310971320528, 105.89527438383573,
      98.70252289375377, 92.30058086136958, 86.51847680793608, 79.59230588359543, 72.4358074674592, 66.15161185666108, 58.64437545928922,
      52.51489426393454, 52.165614771434456, 49.62527883817907, 43.989954469212876, 37.11853207702963, 30.62054491259471,
      26.18164081745153, 22.093157243834924, 17.77398108610651, 13.433691919705012, 8.664930428127875, 3.847277990738263,
      -5.258016244624741e-13, -3.8472779907285286, -8.664930428165178, -13.433691919569341, -17.77398108663229, -22.093157242163144,
      -26.18164082207845, -30.620544900488753, -37.118532104184524, -43.98995440687379, -49.62527898153516, -52.16561459709425,
      -52.514894619885936, -58.64437462782977, -66.15161352966916, -72.43580514251921, -79.59231173915178, -86.518452369084,
      -92.30057041654622, -98.70254529618009, -105.89618632279902, -106.01443828049945, -106.01443828049945, -106.01443828049945,
      -106.01443828049945, -106.01443828049945]
    - [106.20662179615537, 106.20662179615537, 106.20662179615537, 106.20662179615537, 105.92150222088068, 105.33175290193418,
      98.66842625285825, 91.92055130040576, 86.3887281389282, 79.44201126979536, 72.38274707518099, 65.72832710106825, 58.902556397003494,
      51.76357579862696, 50.21807085056206, 48.33442216365242, 42.25068965332197, 35.58347277560532, 29.855589104399677, 25.37490515044533,
      20.692740727617704, 16.262842838434786, 11.902035909678432, 7.758693857942376, 3.647736725998911, -3.327471631564549e-11,
      -3.6477367258250553, -7.758693858626259, -11.902035907248731, -16.262842846111184, -20.692740705646465, -25.374905208017445,
      -29.85558896482599, -35.58347309166303, -42.25068897788219, -48.33442354099358, -50.218068136512926, -51.763581045468555,
      -58.90254628778588, -65.72834687237999, -72.38270698456034, -79.44209747812491, -86.38852783441735, -91.92105729215902,
      -98.66706348022434, -105.3354270390097, -105.91268947864089, -106.22016549426331, -106.22016549426331, -106.22016549426331,
      -106.22016549426331]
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
    - [7.713623799866091e-05, 6.217175879023239e-05, 0.00012459231418505187, 0.00017625879066838742, 0.00030393037191004703,
      0.000565401767197854, 0.0007347460520946841, 0.0007524742016357007, 0.0021302072833904798, 0.0033061708221183497, 0.005444202454125101,
      0.00661502426797312, 0.008795151442464455, 0.014924410101777304, 0.01825139114248947, 0.02135503795964659, 0.02353818561962593,
      0.018115987033326852, 0.014885823926183919, 0.016034898536097665, 0.015309200796143965, 0.014265024213960475, 0.01177100310336232,
      0.014699711423848322, 0.01391583135227556, 0.01313380517315263, 0.01391583135227582, 0.014699711423846136, 0.011771003103362064,
      0.01426502421396074, 0.01530920079614366, 0.016034898536097936, 0.014885823926184608, 0.018115987033326553, 0.023538185619625618,
      0.021355037959646838, 0.018251391142489082, 0.014924410101777575, 0.008795151442462951, 0.006615024267977632, 0.0054442024541263255,
      0.003306170822117105, 0.0021302072833909416, 0.0007524742016340006, 0.0007347460520926271, 0.0005654017671967658, 0.0003039303719295996,
      0.00017625879060405495, 0.0001245923144993192, 6.217175811964359e-05, 7.713623782829607e-05]
    - [-0.0002674003608061637, 0.00026949148990196346, 0.000679929004521389, 0.0008088461251954428, 0.0003410659613562999,
      0.00038307438896311753, 0.0007299626330827787, 0.0017003776890224516, 0.003797429277349899, 0.004757838532897133, 0.005328184465821559,
      0.009042499448433118, 0.013494685809702216, 0.01741395091339226, 0.020877874615912916, 0.024361131385019576, 0.02355119489364386,
      0.019720467756265455, 0.016510070031422092, 0.01647474593093809, 0.016208010883422552, 0.015051896139950822, 0.01353201637545442,
      0.012928497983180244, 0.014843169941831724, 0.01560447219395685, 0.014843169941832336, 0.012928497983179766, 0.013532016375453974,
      0.015051896139950897, 0.01620801088342287, 0.01647474593093803, 0.016510070031421534, 0.019720467756266, 0.0235511948936405,
      0.024361131385015306, 0.02087787461591027, 0.017413950913381954, 0.013494685809699734, 0.009042499448493823, 0.005328184465827295,
      0.004757838532836842, 0.003797429277250152, 0.0017003776888637908, 0.0007299626329885961, 0.0003830743891578175, 0.00034106596191777995,
      0.0008088461261115742, 0.0006799290055951806, 0.00026949148737169987, -0.00026740037979818985]
    - [0.0007906333397084651, 0.0006473982167828052, 0.0008580380656371968, 0.0010494668347430514, 0.0009239194429307412,
      0.0017110117788421992, 0.00291668747125964, 0.004716548380509713, 0.006623318558911876, 0.007540132162182688, 0.009557988322625818,
      0.01445960378357191, 0.01919885139227806, 0.022520571219939275, 0.02657416850715426, 0.029929473750332326, 0.025594569234457885,
      0.021168546811777142, 0.01783619508361628, 0.01850426602910975, 0.018293629695710748, 0.01712129398099246, 0.015701293095101505,
      0.013939778621330627, 0.015297407394043927, 0.015863275803524403, 0.015297407394043639, 0.013939778621330425, 0.015701293095101893,
      0.017121293980992283, 0.01829362969571067, 0.01850426602910972, 0.017836195083617314, 0.02116854681177705, 0.025594569234454252,
      0.029929473750327205, 0.026574168507152544, 0.022520571219940534, 0.019198851392294325, 0.014459603783550282, 0.009557988322508504,
      0.0075401321620946074, 0.006623318558926329, 0.004716548380716283, 0.002916687471501004, 0.0017110117786244246, 0.0009239194422266958,
      0.001049466833815907, 0.0008580380646457126, 0.0006473982186275334, 0.0007906333619072872]
    - [0.0017475912000471452, 0.001305572178073095, 0.001360990123813419, 0.0021490771852460677, 0.003538986549614063, 0.0050765582316990646,
      0.007096653368614137, 0.009079902293422315, 0.009908354993420066, 0.012578998590573763, 0.01782576866707, 0.02212258698477246,
      0.02636771422934862, 0.030233633126687285, 0.035343858042322374, 0.03604240384705881, 0.02748268869392319, 0.023208659236238847,
      0.02000809997303026, 0.021577906001406123, 0.02198361771347075, 0.02109979537565083, 0.020269251229639546, 0.01926591285351131,
      0.018821792034475496, 0.01861444134255027, 0.0188217920344754, 0.019265912853511143, 0.020269251229639452, 0.021099795375650796,
      0.02198361771347016, 0.021577906001406178, 0.02000809997302984, 0.02320865923623781, 0.027482688693922074, 0.03604240384706179,
      0.0353438580423421, 0.030233633126684246, 0.026367714229332526, 0.022122586984720985, 0.01782576866730392, 0.012578998590652861,
      0.009908354993625253, 0.009079902293105412, 0.0070966533681017015, 0.0050765582319795225, 0.0035389865505557195, 0.0021490771863752877,
      0.0013609901249904753, 0.0013055721763908378, 0.0017475911700209877]
    - [0.0025092936125428213, 0.0031672953971859027, 0.004076553121288464, 0.00556669370194039, 0.00708600123391444, 0.008942631240359421,
      0.010990890233928768, 0.011556320714782114, 0.014612152385104183, 0.02002678279087932, 0.024694845861809017, 0.028766485798707612,
      0.033688845816475105, 0.03831322237548264, 0.043189393815606804, 0.03996928429883969, 0.02945281477509629, 0.026731305499475864,
      0.023951922276498117, 0.024281427728789745, 0.02637312606733245, 0.026354934497590764, 0.025948264459921308, 0.026190709993876217,
      0.02611107591691987, 0.025998688442139012, 0.026111075916919694, 0.02619070999387622, 0.02594826445992107, 0.026354934497590122,
      0.026373126067333566, 0.02428142772879022, 0.0239519222764942, 0.026731305499471614, 0.029452814775099628, 0.03996928429883543,
      0.043189393815576106, 0.03831322237545371, 0.033688845816534675, 0.028766485798790764, 0.02469484586162983, 0.020026782790020514,
      0.01461215238592513, 0.011556320715519925, 0.010990890234644, 0.008942631240125279, 0.007086001232468154, 0.005566693699273416,
      0.004076553118767379, 0.003167295401040962, 0.0025092936747502666]
    - [0.005687166526619505, 0.005923650336727133, 0.00691913025176272, 0.008568320178920577, 0.010822558770359647, 0.013673315006604443,
      0.014508707664365478, 0.015511405119940744, 0.021764181397240505, 0.02644490520755432, 0.030694512807035078, 0.03550905358448189,
      0.04072028349698387, 0.045612158931289164, 0.05072268644109081, 0.04852834800792914, 0.038529520044812755, 0.03523699602910659,
      0.03352902940260742, 0.029584637629225818, 0.030188531302017402, 0.032014538234460876, 0.032710917573380224, 0.03319583849236635,
      0.03274164676926715, 0.03252679444541367, 0.032741646769267434, 0.0331958384923664, 0.032710917573380294, 0.03201453823446168,
      0.030188531302018897, 0.029584637629225204, 0.03352902940259881, 0.035236996029103206, 0.038529520044828, 0.048528348007918755,
      0.05072268644104309, 0.045612158931440806, 0.04072028349687166, 0.03550905358425559, 0.03069451280715157, 0.026444905209441406,
      0.02176418139713503, 0.015511405117412683, 0.01450870766699978, 0.01367331500398208, 0.01082255877050783, 0.008568320187016051,
      0.006919130258428097, 0.005923650324991409, 0.0056871663852557305]
    - [0.008693415349485818, 0.009693328390263089, 0.011137628934188567, 0.013923367110646203, 0.01684103814646346, 0.01782592768820137,
      0.018226721172801236, 0.022178465202405614, 0.02782780435320477, 0.03194293760503644, 0.03684236182177203, 0.0418108936985302,
      0.0474277301033596, 0.052868461064786945, 0.05716117988431485, 0.05960089679921782, 0.055964372889701706, 0.05146859914627428,
      0.048651809986662096, 0.04229320313482483, 0.040527809145062654, 0.04304325635749917, 0.04571637797201113, 0.04709229831532904,
      0.04779540121172797, 0.048153548425444684, 0.04779540121172913, 0.047092298315329975, 0.04571637797201096, 0.04304325635749666,
      0.040527809145060455, 0.04229320313482699, 0.04865180998665941, 0.05146859914628696, 0.05596437288973355, 0.05960089679918918,
      0.05716117988428912, 0.05286846106476261, 0.04742773010293553, 0.041810893699747075, 0.03684236182118728, 0.031942937602816954,
      0.027827804346990268, 0.022178465192832095, 0.018226721163426256, 0.017825927697476106, 0.016841038162172486, 0.013923367085112699,
      0.011137628918238114, 0.009693328410812583, 0.008693415695463577]
    - [0.014652189139288561, 0.015278733455341018, 0.017098059306143623, 0.01956339392106128, 0.02094512407858139, 0.021440947678118244,
      0.02230442278976689, 0.028581584096316358, 0.03275821066978789, 0.037420816053747294, 0.04247456663374727, 0.047821975008201976,
      0.05341994555220156, 0.059898964591104144, 0.06323075365532659, 0.06807793550349622, 0.07405402842131889, 0.07384691844204747,
      0.06791489495824134, 0.061472058041133426, 0.056941189790023314, 0.05479451760459135, 0.05659863384171431, 0.05835234089807404,
      0.05935478514793184, 0.05972368408670211, 0.05935478514793192, 0.05835234089807509, 0.05659863384171391, 0.054794517604590066,
      0.05694118979002904, 0.06147205804114766, 0.06791489495823291, 0.07384691844206596, 0.07405402842142472, 0.06807793550338258,
      0.06323075365484125, 0.059898964591541363, 0.053419945552692014, 0.04782197500764065, 0.042474566629978436, 0.03742081606337034,
      0.03275821068110788, 0.028581584126131102, 0.022304422798315286, 0.021440947704952203, 0.020945123990290113, 0.01956339396036551,
      0.017098059383481665, 0.01527873342961258, 0.014652188211915851]
    - [0.02043362581078933, 0.020985610562601127, 0.022671492582996892, 0.02463890301848098, 0.024708454978101358, 0.02521023757831371,
      0.026856391900290905, 0.033699135682654695, 0.03753874568027497, 0.04278790637508122, 0.04756060453468262, 0.05361895968164504,
      0.05904698989071126, 0.06620594265878399, 0.0697296634713598, 0.07231526575339055, 0.08017030049062229, 0.08643420741582938,
      0.08454745866560376, 0.08057116765896084, 0.07759825492198624, 0.07362759631033144, 0.07147224645251182, 0.0698165392827098,
      0.06759904515079267, 0.06588278500792201, 0.06759904515079151, 0.06981653928270672, 0.07147224645251248, 0.07362759631034188,
      0.07759825492199585, 0.08057116765896719, 0.08454745866558136, 0.08643420741582825, 0.0801703004908307, 0.07231526575361542,
      0.06972966347076842, 0.06620594265960217, 0.05904698988806335, 0.05361895968258618, 0.04756060454200799, 0.042787906370151,
      0.037538745616864246, 0.03369913565490806, 0.026856391763233765, 0.02521023745184865, 0.024708455188097268, 0.02463890322693096,
      0.022671492127946936, 0.020985610617032545, 0.020433628412511534]
    - [0.025540707242455718, 0.026366793438336044, 0.027217279856448298, 0.02788706402835308, 0.028448672566413112, 0.028495510618111817,
      0.031867815229166, 0.03797893981407811, 0.04224616932505427, 0.04744221197030858, 0.05237362322961474, 0.058813608529004406,
      0.06450236047145377, 0.07161278862074615, 0.0765188180849314, 0.0783681714826004, 0.08076541427764553, 0.08777774279405072,
      0.09244552061740735, 0.09411951904231933, 0.09493034152887352, 0.09624039117318452, 0.09447364004916917, 0.09006035972743068,
      0.08599146947908023, 0.08346090051678459, 0.08599146947908042, 0.09006035972742021, 0.09447364004916749, 0.0962403911732139,
      0.09493034152886107, 0.09411951904226909, 0.09244552061744757, 0.0877777427940957, 0.08076541427754669, 0.07836817148331003,
      0.07651881808610027, 0.07161278862053747, 0.06450236047212049, 0.058813608537924875, 0.052373623205682854, 0.0474422119709006,
      0.042246169452390486, 0.03797894004377539, 0.0318678152897025, 0.02849551080313814, 0.028448672506349026, 0.027887062403511215,
      0.027217281052726083, 0.026366794180911573, 0.025540700127971175]
    - [0.0302130764946738, 0.03053785133811101, 0.030810355655594077, 0.031380521504901324, 0.03184615027180293, 0.03165778466245188,
      0.03673110645878993, 0.041391242824799994, 0.0468016885615528, 0.05162379291457091, 0.05700558082264738, 0.0635369114628798,
      0.06981937502515727, 0.07629241772967726, 0.08176234284602407, 0.08614184364948624, 0.08754912105487933, 0.09150615584649371,
      0.09647869533892807, 0.1009590245164334, 0.10487500066936277, 0.10834190559197428, 0.10841154220708675, 0.10621120873350844,
      0.10570324808245939, 0.10645490221481084, 0.10570324808246176, 0.10621120873349768, 0.10841154220708912, 0.10834190559200783,
      0.10487500066933715, 0.1009590245164769, 0.09647869533894987, 0.09150615584617254, 0.08754912105406262, 0.08614184364764572,
      0.08176234284548196, 0.07629241772722085, 0.06981937502754358, 0.06353691144513947, 0.057005580839843056, 0.05162379299287432,
      0.046801688268357795, 0.04139124219052553, 0.03673110613440092, 0.031657784919326054, 0.031846149928056545, 0.031380526792736445,
      0.030810355737375335, 0.030537849453734337, 0.030213094571289578]
    - [0.03367888694760823, 0.03448044505732075, 0.0349837992181124, 0.03548530798809453, 0.03494338763196646, 0.03440421174363778,
      0.04071533808575528, 0.04492080828496831, 0.05096030618097326, 0.055537174990912014, 0.060850012139400285, 0.0675784012128591,
      0.07511614686018112, 0.08109384562318056, 0.08648239961458684, 0.09239840013800146, 0.09584473494842405, 0.09885223359566137,
      0.10192458250546298, 0.10713682536566373, 0.11230823514140871, 0.11451521235181461, 0.11670411602445357, 0.11877934532871334,
      0.12035303283484268, 0.12208487933143049, 0.12035303283484207, 0.11877934532871214, 0.11670411602445756, 0.1145152123517815,
      0.11230823514138129, 0.10713682536588029, 0.10192458250522612, 0.09885223359343574, 0.09584473495028607, 0.09239840013953522,
      0.08648239961840624, 0.08109384562423287, 0.07511614686579134, 0.06757840121754752, 0.06085001218386924, 0.05553717476572938,
      0.05096030656319595, 0.04492081001403677, 0.040715339047001385, 0.03440421101487481, 0.03494337987431218, 0.03548530166231828,
      0.03498377693190319, 0.03448042581186913, 0.033678844072718754]
    - [0.03805142669735279, 0.03791016010158748, 0.03781299099634196, 0.038060115607574684, 0.037704921131654266, 0.037317887450737705,
      0.04420581311903023, 0.04796810244447264, 0.05371848046528467, 0.05985345286434127, 0.0650409317874306, 0.0708171686810564,
      0.0786548913452188, 0.08572506178651737, 0.09110078077178899, 0.09777480827632282, 0.10310109875538401, 0.10775265217763343,
      0.1116110852458628, 0.11658839237157524, 0.12245950899158238, 0.12629554597869025, 0.1294709805518846, 0.13138134783971242,
      0.1308774226230861, 0.1314247935653144, 0.1308774226230849, 0.13138134783970923, 0.12947098055188952, 0.1262955459786769,
      0.12245950899170088, 0.11658839237121912, 0.11161108524628886, 0.1077526521761066, 0.10310109875884613, 0.09777480826625012,
      0.09110078077129848, 0.08572506177257928, 0.07865489135106055, 0.07081716864498269, 0.06504093177727581, 0.05985345293691411,
      0.05371848082857663, 0.047968098269988525, 0.04420581117683225, 0.037317885201598296, 0.03770493141967975, 0.03806014003533485,
      0.03781302699044041, 0.03791018408777917, 0.038051526318657776]
    - [0.04107650589566525, 0.04140352019856231, 0.04131989536487454, 0.04124468987121034, 0.040753036817302746, 0.040027261354371575,
      0.04687997956294232, 0.050972416133601234, 0.055808356027372004, 0.0623952897653964, 0.06907196990149038, 0.07536250794075955,
      0.08210447831129393, 0.0897850448669736, 0.09524272190057144, 0.1020561007355341, 0.10987350325321321, 0.11565829664610745,
      0.12152141287747714, 0.1289433107344761, 0.13447165307346207, 0.1379760600711654, 0.14177443231799952, 0.14502084431777412,
      0.14761970670530308, 0.1489006240330329, 0.14761970670530322, 0.14502084431776188, 0.1417744323180417, 0.13797606007107993,
      0.1344716530736153, 0.1289433107341587, 0.12152141287930278, 0.11565829664390687, 0.10987350325606098, 0.10205610073182479,
      0.0952427219483721, 0.08978504482024798, 0.0821044784131821, 0.07536250779689703, 0.06907197017748938, 0.06239528943979865,
      0.055808355101661856, 0.0509724094289594, 0.046880011206115776, 0.04002722744383464, 0.04075299113755171, 0.041244575765891994,
      0.04131985214017681, 0.04140346144366526, 0.041076261967473486]
    - [0.0442161542413035, 0.044244165446169964, 0.044072339115131476, 0.04384972480342652, 0.04321431130486274, 0.042767763256664246,
      0.04910885258285292, 0.05418592896283312, 0.058716356428789744, 0.06467798679327623, 0.07187242094974956, 0.07899361353556272,
      0.08632757877395277, 0.09432993017677067, 0.09968357528635025, 0.10602766658211588, 0.11527969220211129, 0.12372947470108617,
      0.13198400092032264, 0.13869979916063754, 0.14308423569137213, 0.14716023437280568, 0.15096761030560296, 0.15361770705256325,
      0.15905460203483457, 0.1619522753076543, 0.15905460203483754, 0.15361770705255082, 0.15096761030565528, 0.14716023437258405,
      0.14308423569194187, 0.1386997991596495, 0.13198400092015758, 0.12372947469686796, 0.11527969221378136, 0.1060276665562589,
      0.09968357536774002, 0.09432993004579096, 0.08632757890735215, 0.07899361320280202, 0.07187242151727016, 0.06467798538953548,
      0.05871636223261387, 0.05418593038696286, 0.04910884626217297, 0.0427676249534008, 0.04321426709515013, 0.043850254382376094,
      0.04407240037663814, 0.04424407727676979, 0.04421680210906517]
    - [0.04660307738641213, 0.04622417379152054, 0.04596281144884031, 0.04561563340739886, 0.044829335194797974, 0.04481372631317661,
      0.05034787323081837, 0.05586954518953467, 0.06078472904753097, 0.0667941386584079, 0.07354847188959181, 0.08056982472197714,
      0.08850765402259839, 0.09691663157097734, 0.10294646799177076, 0.10925434572889244, 0.11868832354794928, 0.12903659495571979,
      0.13829084558948207, 0.1442003915647582, 0.14873061644927887, 0.15339556113037858, 0.15711448268570616, 0.15924169710971142,
      0.16338712791967472, 0.16579013806356543, 0.16338712791967053, 0.15924169710973105, 0.15711448268563222, 0.1533955611306459,
      0.148730616448624, 0.14420039156668696, 0.13829084558012883, 0.12903659497264017, 0.1186883235150912, 0.10925434578482822,
      0.10294646785183803, 0.09691663178508325, 0.08850765342019166, 0.08056982581991787, 0.07354847005258944, 0.0667941424571397,
      0.060784717114069554, 0.05586955790449042, 0.05034781156479459, 0.04481415740024894, 0.04482951597402903, 0.04561465682899264,
      0.045962744332180096, 0.046224528002418844, 0.046602088145335334]
    - [0.047307228686635755, 0.04728801019960508, 0.04678065674789504, 0.046421506889992685, 0.04574485307471634, 0.04449852357707626,
      0.05103474487926658, 0.05657699514564968, 0.06140122915941082, 0.06734735942033722, 0.07390652174141951, 0.08101345400187476,
      0.0883763059732888, 0.09776680176922073, 0.1048716022897146, 0.11090132147504449, 0.12048237776257974, 0.1318965497490909,
      0.14101948393087177, 0.14631972932504367, 0.15162572153483803, 0.1556850447313114, 0.15987301901310166, 0.1628267799159282,
      0.16515807513628364, 0.16671303422890138, 0.16515807513618302, 0.16282677991635633, 0.15987301901157208, 0.15568504473617556,
      0.15162572152084433, 0.14631972936189316, 0.1410194838411451, 0.1318965499530536, 0.12048237732504317, 0.11090132237085723,
      0.10487160051690844, 0.09776680520835812, 0.08837629932143563, 0.08101346706632159, 0.07390649513650441, 0.0673474168074735,
      0.06140109590004448, 0.05657732827950978, 0.05103387573048329, 0.044500680276951164, 0.04574706994653493, 0.04641323425374941,
      0.046780662308571704, 0.04729075675391772, 0.0472996316914147]
  residuals:
    curvature_1_m: [null, null, null, null, null, -0.1345, 11.3, -8.248, -18.21, -24.88, -21.36, -9.136, -0.08744, 4.508,
      10.66, 17.03, 18.75, 2.122, -1.672, -0.5454, 0.3341, 1.584, -0.01072, -0.5072, 0.3907, -8.682e-14, -0.3907, 0.5072,
      0.01072, -1.584, -0.3341, 0.5454, 1.672, -2.122, -18.75, -17.03, -10.66, -4.508, 0.08744, 9.136, 21.36, 24.88, 18.21,
      8.248, -11.3, 0.1345, null, null, null, null, null, null, -1.29, 0.8017, 7.355, -0.1244, -16.45, -27.28, -30.15, -26.16,
      -14.12, -4.445, 0.8215, 3.212, 6.535, 11.4, 15.84, -0.8385, 0.8773, -0.6843, 0.2078, 0.06761, 0.02535, -0.157, 1.006,
      -7.253, 7.297e-14, 7.253, -1.006, 0.157, -0.02535, -0.06761, -0.2078, 0.6843, -0.8773, 0.8385, -15.84, -11.4, -6.535,
      -3.212, -0.8215, 4.445, 14.12, 26.16, 30.15, 27.28, 16.45, 0.1244, -7.355, -0.8017, 1.29, null, 0.4641, 12.5, -6.412,
      -22.97, -28.92, -28.68, -24.86, -17.64, -3.752, 2.222, 3.402, 2.589, 2.711, 5.962, 8.467, 16.77, -4.417, 1.462, -0.4944,
      0.2744, -0.05214, 0.05921, -0.04004, -0.3655, 0.5969, 2.923e-14, -0.5969, 0.3655, 0.04004, -0.05921, 0.05214, -0.2744,
      0.4944, -1.462, 4.417, -16.77, -8.467, -5.962, -2.711, -2.589, -3.402, -2.222, 3.752, 17.64, 24.86, 28.68, 28.92, 22.97,
      6.412, -12.5, -0.4641, -11.57, -21.17, -23.33, -24.19, -20.63, -15.47, -7.167, 7.209, 7.19, 4.779, 2.368, 1.057, -0.1621,
      2.592, 8.21, -1.831, -0.5888, 3.348, -0.4066, 0.2109, -0.252, -0.04219, -0.01097, 0.1136, -0.344, 1.468e-13, 0.344,
      -0.1136, 0.01097, 0.04219, 0.252, -0.2109, 0.4066, -3.348, 0.5888, 1.831, -8.21, -2.592, 0.1621, -1.057, -2.368, -4.779,
      -7.19, -7.209, 7.167, 15.47, 20.63, 24.19, 23.33, 21.17, 11.57, -21.42, -22.04, -15.34, -11.03, -7.066, 0.9809, 10.83,
      9.896, 5.034, 1.508, 0.7036, -0.3434, -1.677, 0.6942, 9.693, -4.56, 0.03083, 2.487, -1.525, 0.3793, 0.08592, 0.07274,
      0.1021, -0.06333, 0.1261, -1.133e-13, -0.1261, 0.06333, -0.1021, -0.07274, -0.08592, -0.3793, 1.525, -2.487, -0.03083,
      4.56, -9.693, -0.6942, 1.677, 0.3434, -0.7036, -1.508, -5.034, -9.896, -10.83, -0.9809, 7.066, 11.03, 15.34, 22.04,
      21.42, -13.45, -9.123, -4.368, -1.134, 0.7419, 8.574, 11.15, 4.22, 0.781, -0.2917, -0.1179, -0.4958, -1.409, 0.5341,
      9.019, -4.859, -1.073, 0.8664, 3.062, -0.562, 0.1741, -0.1877, -0.02203, 0.001058, -0.0138, -2.126e-13, 0.0138, -0.001058,
      0.02203, 0.1877, -0.1741, 0.562, -3.062, -0.8664, 1.073, 4.859, -9.019, -0.5341, 1.409, 0.4958, 0.1179, 0.2917, -0.781,
      -4.22, -11.15, -8.574, -0.7419, 1.134, 4.368, 9.123, 13.45, -3.482, -1.028, -0.07072, -0.6538, 4.448, 7.119, 4.033,
      0.07718, -0.4075, -0.25, 0.4806, -0.18, -1.049, 0.5118, 5.95, -0.09903, -3.015, 0.1754, 1.301, -2.712, 0.3606, 0.09007,
      -0.1365, 0.03815, -0.02166, 2.869e-14, 0.02166, -0.03815, 0.1365, -0.09007, -0.3606, 2.712, -1.301, -0.1754, 3.015,
      0.09903, -5.95, -0.5118, 1.049, 0.18, -0.4806, 0.25, 0.4075, -0.07718, -4.033, -7.119, -4.448, 0.6538, 0.07072, 1.028,
      3.482, -0.2439, -0.7911, -1.837, 0.7309, 3.157, 4.702, -0.002608, -0.4995, 0.3449, -0.0214, 0.02667, -0.1166, -0.9701,
      0.4133, 2.355, -4.518, 0.6485, -2.275, 0.2279, 1.61, -2.133, 0.2744, 0.1297, 0.03921, 0.04609, -1.759e-13, -0.04609,
      -0.03921, -0.1297, -0.2744, 2.133, -1.61, -0.2279, 2.275, -0.6485, 4.518, -2.355, -0.4133, 0.9701, 0.1166, -0.02667,
      0.0214, -0.3449, 0.4995, 0.002608, -4.702, -3.157, -0.7309, 1.837, 0.7911, 0.2439, -0.7475, -1.852, -2.981, 0.9093,
      2.378, 2.923, -0.3364, 0.2504, -0.1387, 0.103, -0.1479, 0.2395, -0.7461, 0.6486, -0.2501, 4.721, -7.335, 0.7617, -4.301,
      -0.2336, 3.304, -0.5107, -0.01099, -0.2129, -0.07969, -2.577e-13, 0.07969, 0.2129, 0.01099, 0.5107, -3.304, 0.2336,
      4.301, -0.7617, 7.335, -4.721, 0.2501, -0.6486, 0.7461, -0.2395, 0.1479, -0.103, 0.1387, -0.2504, 0.3364, -2.923, -2.378,
      -0.9093, 2.981, 1.852, 0.7475, -1.658, -2.932, -1.218, 0.715, 1.92, 0.8078, -0.2709, 0.1959, -0.2177, 0.2037, -0.2712,
      0.4024, -0.9033, 0.6674, -0.2139, -0.2145, 7.251, -7.288, 0.7061, 1.57, -3.069, 0.01603, 0.2886, 0.3255, 0.1291, -1.058e-13,
      -0.1291, -0.3255, -0.2886, -0.01603, 3.069, -1.57, -0.7061, 7.288, -7.251, 0.2145, 0.2139, -0.6674, 0.9033, -0.4024,
      0.2712, -0.2037, 0.2177, -0.1959, 0.2709, -0.8078, -1.92, -0.715, 1.218, 2.932, 1.658, -2.748, -0.4606, 0.4538, 0.968,
      1.476, -0.1616, -0.04159, 0.03238, -0.05922, 0.2173, -0.2152, 0.3283, -1.413, 0.5364, 0.3374, -0.704, 1.665, -4.757,
      -0.5524, -0.4473, 0.3437, 0.2412, -0.4181, -0.5466, -0.1184, -5.596e-14, 0.1184, 0.5466, 0.4181, -0.2412, -0.3437, 0.4473,
      0.5524, 4.757, -1.665, 0.704, -0.3374, -0.5364, 1.413, -0.3283, 0.2152, -0.2173, 0.05922, -0.03238, 0.04159, 0.1616,
      -1.476, -0.968, -0.4538, 0.4606, 2.748, 0.05957, -4.665, -1.224, 0.1342, 1.916, -0.2612, 0.1143, 0.008875, -0.134, 0.03409,
      -0.2189, 0.2902, -1.445, 0.5418, 0.1928, -0.003509, -0.2704, 2.354, 7.201, -3.789, 0.6302, -0.009728, 0.6769, 0.5962,
      0.1298, 8.047e-14, -0.1298, -0.5962, -0.6769, 0.009728, -0.6302, 3.789, -7.201, -2.354, 0.2704, 0.003509, -0.1928, -0.5418,
      1.445, -0.2902, 0.2189, -0.03409, 0.134, -0.008876, -0.1142, 0.2613, -1.916, -0.1342, 1.224, 4.665, -0.05956, -0.7405,
      0.0666, -0.1315, 1.056, 1.815, -0.138, 0.1442, -0.2384, 0.1982, 0.2494, -0.2237, 0.4032, -1.083, 0.512, 0.02253, -0.07603,
      0.09976, -0.7245, -0.1076, 3.206, -1.92, -0.8283, -0.6911, -0.705, 0.03612, 1.979e-13, -0.03612, 0.705, 0.6911, 0.8283,
      1.92, -3.206, 0.1076, 0.7245, -0.09976, 0.07603, -0.02253, -0.512, 1.083, -0.4032, 0.2237, -0.2494, -0.1982, 0.2384,
      -0.1442, 0.138, -1.815, -1.056, 0.1314, -0.06662, 0.7405, -1.32, -0.5411, 0.2519, 0.01364, 1.313, -0.2396, -0.1096,
      0.3995, -0.5577, 0.122, -0.2807, 0.5718, -0.5681, 0.2059, 0.013, -0.06773, 0.1258, 0.2553, -0.1291, -0.326, 0.6898,
      1.525, 0.7157, 0.6628, -0.2821, -2.304e-14, 0.2821, -0.6628, -0.7157, -1.525, -0.6898, 0.326, 0.1291, -0.2553, -0.1258,
      0.06773, -0.013, -0.2059, 0.5681, -0.5718, 0.2807, -0.122, 0.5577, -0.3995, 0.1096, 0.2396, -1.313, -0.01358, -0.2518,
      0.5411, 1.32, -0.3836, -0.2688, 0.07304, 0.1397, 0.8564, -0.09881, 0.01888, -0.02003, 0.1441, 0.211, -0.2707, 0.277,
      -0.3506, 0.02106, 0.4362, -0.2029, -0.005611, -0.04568, 0.1199, -0.03188, -0.3251, -0.4163, -0.4446, -0.3, 0.1667, -3.62e-14,
      -0.1667, 0.3, 0.4446, 0.4163, 0.3251, 0.03188, -0.1199, 0.04568, 0.005611, 0.2029, -0.4362, -0.02106, 0.3506, -0.277,
      0.2707, -0.211, -0.1441, 0.02003, -0.01887, 0.09881, -0.8564, -0.1398, -0.07313, 0.2687, 0.3835, -0.4594, 0.03353, 0.2995,
      -0.07665, 0.2165, -0.1171, -0.04625, 0.06064, -0.1308, 0.06687, -0.1773, 0.305, -0.3335, 0.07843, 0.02108, -0.04327,
      0.0386, -0.02533, -0.06359, 0.05379, 0.0787, 0.101, 0.1287, 0.0782, -0.05603, -1.511e-13, 0.05603, -0.0782, -0.1287,
      -0.101, -0.0787, -0.05379, 0.06359, 0.02533, -0.0386, 0.04327, -0.02108, -0.07843, 0.3335, -0.305, 0.1773, -0.06687,
      0.1308, -0.06064, 0.04626, 0.1171, -0.2165, 0.0767, -0.2994, -0.03343, 0.4595, -0.2871, 0.07716, 0.281, -0.1049, 0.07114,
      -0.006033, -0.04722, 0.06577, -0.05635, 0.08703, -0.1147, 0.1437, -0.1085, 0.04906, -0.02757, 0.07453, -0.0669, 0.04652,
      -0.03091, 0.02782, -0.02662, 0.001222, -0.01866, 0.000375, -0.003489, -6.787e-12, 0.003489, -0.000375, 0.01866, -0.001222,
      0.02662, -0.02782, 0.03091, -0.04652, 0.0669, -0.07453, 0.02757, -0.04906, 0.1085, -0.1437, 0.1147, -0.08702, 0.05633,
      -0.06572, 0.0471, 0.006244, -0.07117, 0.1028, -0.2674, -0.07957, 0.2779]
    speed_m_s: [4.062e-06, 5.513e-08, -2.839e-06, 2.923e-06, -3.322e-06, 2.26e-05, -1.203e-05, 8.176e-06, 1.896e-05, -4.531e-05,
      0.0001468, -0.000184, 6.982e-05, 3.501e-06, -5.64e-06, -2.229e-05, 0.001815, -0.0002876, 2.552e-05, 3.335e-05, -3.469e-05,
      7.505e-05, -0.0005711, 0.0002889, -4.901e-05, 5.637e-06, -4.901e-05, 0.0002889, -0.0005711, 7.505e-05, -3.469e-05, 3.335e-05,
      2.552e-05, -0.0002876, 0.001815, -2.229e-05, -5.64e-06, 3.501e-06, 6.982e-05, -0.000184, 0.0001468, -4.531e-05, 1.896e-05,
      8.176e-06, -1.203e-05, 2.26e-05, -3.322e-06, 2.923e-06, -2.839e-06, 5.513e-08, 4.062e-06, -2.401e-05, -2.567e-06, 4.082e-05,
      -1.153e-05, -9.023e-07, -5.217e-06, -4.372e-05, -4.954e-05, 0.000378, -0.0002878, -5.578e-05, 3.448e-05, -2.013e-05,
      -9.471e-06, -0.0001182, 0.001584, -0.001639, 8.596e-05, -0.0003299, 7.467e-05, -3.179e-05, 7.595e-06, 4.324e-05, -0.0008536,
      0.0005037, 2.469e-05, 0.0005037, -0.0008536, 4.324e-05, 7.595e-06, -3.179e-05, 7.467e-05, -0.0003299, 8.596e-05, -0.001639,
      0.001584, -0.0001182, -9.471e-06, -2.013e-05, 3.448e-05, -5.578e-05, -0.0002878, 0.000378, -4.954e-05, -4.372e-05, -5.217e-06,
      -9.023e-07, -1.153e-05, 4.082e-05, -2.567e-06, -2.401e-05, 5.787e-05, 8.484e-06, -2.404e-05, -4.744e-05, -3.019e-06,
      1.966e-06, 1.222e-05, 0.0001705, -0.0009242, 4.748e-05, 8.13e-05, -4.088e-05, 5.087e-05, -9.871e-05, 0.0001198, 0.003685,
      -0.002042, 0.001861, -9.765e-05, 0.0001029, -6.768e-05, 5.828e-06, -4.294e-05, 1.68e-05, -0.0002089, -0.0002548, -0.0002089,
      1.68e-05, -4.294e-05, 5.828e-06, -6.768e-05, 0.0001029, -9.765e-05, 0.001861, -0.002042, 0.003685, 0.0001198, -9.871e-05,
      5.087e-05, -4.088e-05, 8.13e-05, 4.748e-05, -0.0009242, 0.0001705, 1.222e-05, 1.966e-06, -3.019e-06, -4.744e-05, -2.404e-05,
      8.484e-06, 5.787e-05, -6.218e-05, -5.245e-05, -2.068e-05, 8.992e-05, 3.519e-05, -4.264e-05, 9.737e-05, -0.0008721, -1.032e-06,
      2.732e-05, -6.52e-06, -3.508e-05, 7.053e-05, -8.165e-05, 0.0009198, -4.522e-05, -5.94e-05, 0.003477, -0.0003551, 0.0003661,
      -3.008e-05, 2.843e-05, 6.349e-05, 1.057e-05, 0.0001414, 0.0001116, 0.0001414, 1.057e-05, 6.349e-05, 2.843e-05, -3.008e-05,
      0.0003661, -0.0003551, 0.003477, -5.94e-05, -4.522e-05, 0.0009198, -8.165e-05, 7.053e-05, -3.508e-05, -6.52e-06, 2.732e-05,
      -1.032e-06, -0.0008721, 9.737e-05, -4.264e-05, 3.519e-05, 8.992e-05, -2.068e-05, -5.245e-05, -6.218e-05, 3.417e-05,
      7.492e-05, 7.24e-05, -5.394e-05, -0.0001985, 0.00012, -0.0001086, -8.279e-06, 9.867e-05, -3.135e-05, 4.139e-06, -2.661e-05,
      2.592e-05, -9.555e-05, 0.001113, -0.000606, -0.0006149, 0.002858, -0.002918, -1.858e-05, 0.0001981, -1.49e-05, -5.249e-05,
      5.766e-05, -3.324e-05, -1.63e-05, -3.324e-05, 5.766e-05, -5.249e-05, -1.49e-05, 0.0001981, -1.858e-05, -0.002918, 0.002858,
      -0.0006149, -0.000606, 0.001113, -9.555e-05, 2.592e-05, -2.661e-05, 4.139e-06, -3.135e-05, 9.867e-05, -8.279e-06, -0.0001086,
      0.00012, -0.0001985, -5.394e-05, 7.24e-05, 7.492e-05, 3.417e-05, 1.195e-05, -6.503e-05, -7.721e-05, -4.087e-05, 0.0002696,
      1.993e-05, -0.0004438, 0.0002647, -5.704e-05, -2.833e-05, 2.867e-05, -3.781e-06, 1.905e-05, -6.117e-05, 0.000214, 4.982e-05,
      -0.004586, 3.745e-05, 0.004445, -0.002099, -9.015e-05, -4.703e-05, -6.14e-05, -0.0001721, -0.0003339, -0.000382, -0.0003339,
      -0.0001721, -6.14e-05, -4.703e-05, -9.015e-05, -0.002099, 0.004445, 3.745e-05, -0.004586, 4.982e-05, 0.000214, -6.117e-05,
      1.905e-05, -3.781e-06, 2.867e-05, -2.833e-05, -5.704e-05, 0.0002647, -0.0004438, 1.993e-05, 0.0002696, -4.087e-05, -7.721e-05,
      -6.503e-05, 1.195e-05, -4.114e-05, 5.983e-06, 4.124e-05, 9.551e-05, -6.506e-05, -2.09e-05, 2.024e-05, 2.59e-05, -3.657e-05,
      6.728e-05, -5.389e-05, 2.508e-05, -2.304e-05, 4.253e-05, -0.0007306, 0.005552, -0.01123, -0.006261, 7.229e-05, -0.004776,
      0.0001132, 0.001747, 0.00193, 0.001104, 0.000571, 0.0003215, 0.000571, 0.001104, 0.00193, 0.001747, 0.0001132, -0.004776,
      7.229e-05, -0.006261, -0.01123, 0.005552, -0.0007306, 4.253e-05, -2.304e-05, 2.508e-05, -5.389e-05, 6.728e-05, -3.657e-05,
      2.59e-05, 2.024e-05, -2.09e-05, -6.506e-05, 9.551e-05, 4.124e-05, 5.983e-06, -4.113e-05, 3.532e-05, 8.454e-06, -1.65e-05,
      -7.031e-05, 9.969e-05, -0.0003357, 8.511e-05, -2.955e-05, -5.599e-06, -8.609e-06, 8.228e-06, 3.484e-06, -4.197e-05,
      0.0001075, -0.0007701, 0.001277, 0.002776, 0.004012, -0.0049, 0.002534, -0.006037, -0.001029, 1.569e-05, -1.128e-05,
      3.048e-05, 5.616e-05, 3.048e-05, -1.128e-05, 1.569e-05, -0.001029, -0.006037, 0.002534, -0.0049, 0.004012, 0.002776,
      0.001277, -0.0007701, 0.0001075, -4.197e-05, 3.484e-06, 8.228e-06, -8.609e-06, -5.599e-06, -2.955e-05, 8.511e-05, -0.0003357,
      9.969e-05, -7.031e-05, -1.65e-05, 8.454e-06, 3.532e-05, 1.265e-06, -6.969e-05, 9.248e-05, -6.933e-05, 8.689e-05, -0.0005077,
      0.0001082, -9.113e-05, 8.781e-05, -7.999e-05, 6.618e-05, -4.293e-05, -8.735e-06, 5.789e-05, -4.942e-05, -0.002775, 0.0003655,
      8.663e-05, 3.972e-05, -8.847e-05, 0.005823, -0.01077, -0.007555, -0.005083, -0.00304, -0.002112, -0.00304, -0.005083,
      -0.007555, -0.01077, 0.005823, -8.847e-05, 3.972e-05, 8.663e-05, 0.0003655, -0.002775, -4.942e-05, 5.789e-05, -8.735e-06,
      -4.293e-05, 6.618e-05, -7.999e-05, 8.781e-05, -9.113e-05, 0.0001082, -0.0005077, 8.689e-05, -6.933e-05, 9.248e-05, -6.969e-05,
      1.265e-06, -1.723e-05, 9.028e-05, -6.771e-06, 4.097e-05, 6.658e-06, -8.691e-05, 0.0001169, -9.962e-05, 9.701e-05, -8.587e-05,
      9.505e-05, -7.919e-05, 5.649e-05, -4.437e-05, 0.0001849, -0.0004375, -0.003471, -2.174e-05, -5.014e-05, 0.001291, -1.795e-06,
      0.00262, 0.005447, 0.009336, 0.01292, -0.01302, 0.01292, 0.009336, 0.005447, 0.00262, -1.795e-06, 0.001291, -5.014e-05,
      -2.174e-05, -0.003471, -0.0004375, 0.0001849, -4.437e-05, 5.649e-05, -7.919e-05, 9.505e-05, -8.587e-05, 9.701e-05, -9.962e-05,
      0.0001169, -8.691e-05, 6.658e-06, 4.097e-05, -6.771e-06, 9.028e-05, -1.723e-05, 2.69e-05, -0.0001031, -0.0001028, 2.199e-05,
      -5.435e-05, 4.799e-05, -1.901e-05, 1.277e-06, 2.367e-05, -8.969e-05, 6.026e-05, -6.673e-05, 4.471e-05, -3.257e-05, -1.204e-06,
      0.0001535, -0.0007328, 0.0001706, 5.269e-05, -8.548e-05, -0.0001085, 0.0007435, -5.7e-06, -0.001565, -8.403e-05, 6.703e-05,
      -8.403e-05, -0.001565, -5.7e-06, 0.0007435, -0.0001085, -8.548e-05, 5.269e-05, 0.0001706, -0.0007328, 0.0001535, -1.204e-06,
      -3.257e-05, 4.471e-05, -6.673e-05, 6.026e-05, -8.969e-05, 2.367e-05, 1.277e-06, -1.901e-05, 4.799e-05, -5.435e-05, 2.199e-05,
      -0.0001028, -0.0001031, 2.69e-05, -1.646e-05, 0.0007281, 8.473e-05, 0.0001888, -0.0001879, 8.975e-05, -5.304e-05, -2.776e-06,
      2.378e-05, 3.819e-05, 4.676e-05, -4.044e-05, 3.467e-05, -5.18e-05, 2.961e-05, -3.823e-05, 6.834e-05, -0.0007447, -0.001833,
      0.0005325, 0.0001592, -7.536e-05, 3.695e-05, 0.0006285, 0.001183, 0.001918, 0.001183, 0.0006285, 3.695e-05, -7.536e-05,
      0.0001592, 0.0005325, -0.001833, -0.0007447, 6.834e-05, -3.823e-05, 2.961e-05, -5.18e-05, 3.467e-05, -4.044e-05, 4.676e-05,
      3.819e-05, 2.378e-05, -2.776e-06, -5.304e-05, 8.975e-05, -0.0001879, 0.0001888, 8.473e-05, 0.0007281, -1.644e-05, -1.457e-05,
      -9.563e-05, -9.413e-05, 1.626e-05, -0.0003027, 9.816e-05, -7.02e-05, 9.958e-05, -4.235e-05, -0.000115, 3.728e-06, -9.019e-06,
      0.0002298, -0.0001043, 6.043e-05, -4.484e-06, -2.323e-05, 0.0001384, 2.424e-05, -0.0006311, -0.0001065, -0.0007377,
      -0.00147, -0.001643, -0.0007416, 4.209e-05, -0.0007416, -0.001643, -0.00147, -0.0007377, -0.0001065, -0.0006311, 2.424e-05,
      0.0001384, -2.323e-05, -4.484e-06, 6.043e-05, -0.0001043, 0.0002298, -9.019e-06, 3.728e-06, -0.000115, -4.235e-05, 9.958e-05,
      -7.02e-05, 9.816e-05, -0.0003027, 1.626e-05, -9.414e-05, -9.564e-05, -1.459e-05, 3.739e-05, 5.839e-05, 2.166e-05, 0.0001716,
      -0.0004589, 9.855e-05, 4.642e-07, -0.0001325, 0.0003677, 8.237e-05, 7.408e-06, -0.0001254, 5.605e-05, -4.842e-06, -9.505e-06,
      2.044e-05, -2.983e-05, -1.04e-05, -2.632e-05, 2.883e-05, 0.0004704, 0.0005391, 0.001032, 0.001985, -0.003352, -0.001817,
      -0.003352, 0.001985, 0.001032, 0.0005391, 0.0004704, 2.883e-05, -2.632e-05, -1.04e-05, -2.983e-05, 2.044e-05, -9.505e-06,
      -4.842e-06, 5.605e-05, -0.0001254, 7.408e-06, 8.237e-05, 0.0003677, -0.0001325, 4.637e-07, 9.855e-05, -0.0004589, 0.0001716,
      2.168e-05, 5.839e-05, 3.743e-05, -3.99e-05, -1.689e-05, -5.734e-05, 5.737e-05, -0.0005727, 6.044e-05, -3.284e-05, 3.375e-05,
      -7.397e-05, -5.877e-05, 2.562e-05, 5.251e-05, -8.977e-05, 7.378e-05, -0.0002219, 5.93e-05, 1.138e-05, -2.415e-05, -6.932e-05,
      7.649e-05, -5.481e-05, -0.0001021, -6.505e-05, -1.877e-05, 0.0004602, 0.002704, 0.0004602, -1.877e-05, -6.505e-05, -0.0001021,
      -5.481e-05, 7.649e-05, -6.932e-05, -2.415e-05, 1.138e-05, 5.93e-05, -0.0002219, 7.378e-05, -8.977e-05, 5.251e-05, 2.562e-05,
      -5.877e-05, -7.397e-05, 3.375e-05, -3.285e-05, 6.045e-05, -0.0005726, 5.738e-05, -5.739e-05, -1.689e-05, -3.995e-05,
      2.148e-05, 1.803e-05, -6.478e-06, 9.603e-05, -0.000677, 5.78e-05, 4.619e-05, -3.792e-05, 5.451e-05, -1.947e-05, 7.285e-05,
      -0.0001083, 0.0001529, -2.181e-06, 2.698e-05, -6.514e-05, 6.975e-05, -3.269e-05, 0.0002188, -3.972e-05, 1.164e-05, 4.324e-05,
      0.0001005, -0.0001113, 1.302e-05, 2.239e-05, 1.302e-05, -0.0001113, 0.0001005, 4.324e-05, 1.164e-05, -3.972e-05, 0.0002188,
      -3.269e-05, 6.975e-05, -6.514e-05, 2.698e-05, -2.181e-06, 0.0001529, -0.0001083, 7.285e-05, -1.947e-05, 5.451e-05, -3.792e-05,
      4.619e-05, 5.779e-05, -0.0006771, 9.601e-05, -6.424e-06, 1.802e-05, 2.152e-05, -5.931e-06, 1.99e-06, -3.378e-05, 8.598e-05,
      -0.0001717, 4.778e-05, 1.513e-05, -3.583e-05, 2.881e-05, -4.67e-05, 5.106e-05, -5.215e-05, 3.861e-06, 2.023e-05, -5.004e-06,
      -3.714e-05, 8.707e-06, -6.426e-06, 1.792e-05, -5.136e-05, 3.144e-05, -4.437e-05, 1.368e-05, -1.163e-05, -2.028e-05,
      1.848e-05, -2.028e-05, -1.163e-05, 1.368e-05, -4.437e-05, 3.144e-05, -5.136e-05, 1.792e-05, -6.426e-06, 8.707e-06, -3.714e-05,
      -5.003e-06, 2.023e-05, 3.862e-06, -5.216e-05, 5.106e-05, -4.671e-05, 2.883e-05, -3.586e-05, 1.519e-05, 4.769e-05, -0.0001736,
      8.621e-05, -3.415e-05, 2.209e-06, -5.98e-06]
