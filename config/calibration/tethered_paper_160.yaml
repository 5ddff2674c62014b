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
  run_time_s: 147.7
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 1.78083e-05, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -225.0, speed_m_s: 0.000111048, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.000953429, curvature_1_m: 94.6656, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -175.0, speed_m_s: 0.00219363, curvature_1_m: 47.4622, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.00582625, curvature_1_m: 14.9373, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -125.0, speed_m_s: 0.0123069, curvature_1_m: 40.4708, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0196871, curvature_1_m: 57.2656, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -75.0, speed_m_s: 0.016057, curvature_1_m: 42.2906, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.0144268, curvature_1_m: 35.6706, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -25.0, speed_m_s: 0.0109383, curvature_1_m: 23.5868, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.0122156, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 25.0, speed_m_s: 0.0109383, curvature_1_m: -23.5868, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.0144268, curvature_1_m: -35.6706, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 75.0, speed_m_s: 0.016057, curvature_1_m: -42.2906, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0196871, curvature_1_m: -57.2656, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 125.0, speed_m_s: 0.0123069, curvature_1_m: -40.4708, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.00582625, curvature_1_m: -14.9373, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 175.0, speed_m_s: 0.00219363, curvature_1_m: -47.4622, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.000953429, curvature_1_m: -94.6656, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 225.0, speed_m_s: 0.000111048, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 1.78083e-05, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.000336382, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -225.0, speed_m_s: 0.00149954, curvature_1_m: 94.021, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00245114, curvature_1_m: 59.3123, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -175.0, speed_m_s: 0.00585003, curvature_1_m: 23.4985, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.00866448, curvature_1_m: 49.075, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -125.0, speed_m_s: 0.0190645, curvature_1_m: 55.1053, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0258152, curvature_1_m: 66.3636, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -75.0, speed_m_s: 0.0186479, curvature_1_m: 43.9662, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0168774, curvature_1_m: 33.4086, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -25.0, speed_m_s: 0.0136499, curvature_1_m: 27.717, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.0155929, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 25.0, speed_m_s: 0.0136499, curvature_1_m: -27.717, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0168774, curvature_1_m: -33.4086, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 75.0, speed_m_s: 0.0186479, curvature_1_m: -43.9662, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0258152, curvature_1_m: -66.3636, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 125.0, speed_m_s: 0.0190645, curvature_1_m: -55.1053, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.00866448, curvature_1_m: -49.075, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 175.0, speed_m_s: 0.00585003, curvature_1_m: -23.4985, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00245114, curvature_1_m: -59.3123, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 225.0, speed_m_s: 0.00149954, curvature_1_m: -94.021, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.000336382, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.0020402, curvature_1_m: 94.4802, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -225.0, speed_m_s: 0.0025696, curvature_1_m: 71.1772, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.00541178, curvature_1_m: 33.9264, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -175.0, speed_m_s: 0.0086017, curvature_1_m: 49.166, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0154668, curvature_1_m: 66.8883, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -125.0, speed_m_s: 0.0253882, curvature_1_m: 64.7341, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0317596, curvature_1_m: 70.5749, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -75.0, speed_m_s: 0.0216538, curvature_1_m: 41.7575, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.019786, curvature_1_m: 29.7998, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -25.0, speed_m_s: 0.0173457, curvature_1_m: 22.6114, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0172267, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 25.0, speed_m_s: 0.0173457, curvature_1_m: -22.6114, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.019786, curvature_1_m: -29.7998, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 75.0, speed_m_s: 0.0216538, curvature_1_m: -41.7575, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0317596, curvature_1_m: -70.5749, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 125.0, speed_m_s: 0.0253882, curvature_1_m: -64.7341, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0154668, curvature_1_m: -66.8883, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 175.0, speed_m_s: 0.0086017, curvature_1_m: -49.166, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.00541178, curvature_1_m: -33.9264, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 225.0, speed_m_s: 0.0025696, curvature_1_m: -71.1772, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.0020402, curvature_1_m: -94.4802, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00274438, curvature_1_m: 88.7263, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -225.0, speed_m_s: 0.00478219, curvature_1_m: 48.749, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.00854674, curvature_1_m: 52.6027, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -175.0, speed_m_s: 0.0105216, curvature_1_m: 85.3928, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0214482, curvature_1_m: 72.3781, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -125.0, speed_m_s: 0.031679, curvature_1_m: 69.9839, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0376055, curvature_1_m: 72.9054, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -75.0, speed_m_s: 0.0253602, curvature_1_m: 38.0144, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0229996, curvature_1_m: 25.3876, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -25.0, speed_m_s: 0.0219684, curvature_1_m: 16.7177, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0218618, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 25.0, speed_m_s: 0.0219684, curvature_1_m: -16.7177, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0229996, curvature_1_m: -25.3876, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 75.0, speed_m_s: 0.0253602, curvature_1_m: -38.0144, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0376055, curvature_1_m: -72.9054, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 125.0, speed_m_s: 0.031679, curvature_1_m: -69.9839, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0214482, curvature_1_m: -72.3781, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 175.0, speed_m_s: 0.0105216, curvature_1_m: -85.3928, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.00854674, curvature_1_m: -52.6027, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 225.0, speed_m_s: 0.00478219, curvature_1_m: -48.749, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00274438, curvature_1_m: -88.7263, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.00417148, curvature_1_m: 65.4848, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -225.0, speed_m_s: 0.00766573, curvature_1_m: 63.8094, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0114134, curvature_1_m: 79.8161, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -175.0, speed_m_s: 0.0155043, curvature_1_m: 91.9879, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0267913, curvature_1_m: 77.885, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -125.0, speed_m_s: 0.037956, curvature_1_m: 73.3865, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0433716, curvature_1_m: 74.2333, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -75.0, speed_m_s: 0.0298117, curvature_1_m: 34.4658, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0267462, curvature_1_m: 20.9628, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -25.0, speed_m_s: 0.0275678, curvature_1_m: 11.7565, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0271474, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 25.0, speed_m_s: 0.0275678, curvature_1_m: -11.7565, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0267462, curvature_1_m: -20.9628, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 75.0, speed_m_s: 0.0298117, curvature_1_m: -34.4658, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0433716, curvature_1_m: -74.2333, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 125.0, speed_m_s: 0.037956, curvature_1_m: -73.3865, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0267913, curvature_1_m: -77.885, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 175.0, speed_m_s: 0.0155043, curvature_1_m: -91.9879, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0114134, curvature_1_m: -79.8161, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 225.0, speed_m_s: 0.00766573, curvature_1_m: -63.8094, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.00417148, curvature_1_m: -65.4848, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.00681067, curvature_1_m: 76.0115, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -225.0, speed_m_s: 0.0110003, curvature_1_m: 80.6719, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0145228, curvature_1_m: 96.8648, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -175.0, speed_m_s: 0.020993, curvature_1_m: 91.7123, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0319586, curvature_1_m: 80.7148, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -125.0, speed_m_s: 0.0440395, curvature_1_m: 75.3371, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0493248, curvature_1_m: 73.8683, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -75.0, speed_m_s: 0.0355682, curvature_1_m: 30.1529, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.030901, curvature_1_m: 16.9273, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -25.0, speed_m_s: 0.0328943, curvature_1_m: 8.40725, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0325952, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 25.0, speed_m_s: 0.0328943, curvature_1_m: -8.40725, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.030901, curvature_1_m: -16.9273, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 75.0, speed_m_s: 0.0355682, curvature_1_m: -30.1529, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0493248, curvature_1_m: -73.8683, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 125.0, speed_m_s: 0.0440395, curvature_1_m: -75.3371, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0319586, curvature_1_m: -80.7148, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 175.0, speed_m_s: 0.020993, curvature_1_m: -91.7123, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0145228, curvature_1_m: -96.8648, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 225.0, speed_m_s: 0.0110003, curvature_1_m: -80.6719, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.00681067, curvature_1_m: -76.0115, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0101408, curvature_1_m: 90.9035, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -225.0, speed_m_s: 0.0153938, curvature_1_m: 91.0724, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0178443, curvature_1_m: 102.248, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -175.0, speed_m_s: 0.0257542, curvature_1_m: 92.6755, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0370465, curvature_1_m: 81.806, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -125.0, speed_m_s: 0.0496914, curvature_1_m: 76.4718, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0550545, curvature_1_m: 73.7679, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -75.0, speed_m_s: 0.0432759, curvature_1_m: 27.0049, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0355109, curvature_1_m: 13.2185, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -25.0, speed_m_s: 0.0387186, curvature_1_m: 6.2903, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0386766, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 25.0, speed_m_s: 0.0387186, curvature_1_m: -6.2903, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0355109, curvature_1_m: -13.2185, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 75.0, speed_m_s: 0.0432759, curvature_1_m: -27.0049, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0550545, curvature_1_m: -73.7679, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 125.0, speed_m_s: 0.0496914, curvature_1_m: -76.4718, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0370465, curvature_1_m: -81.806, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 175.0, speed_m_s: 0.0257542, curvature_1_m: -92.6755, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0178443, curvature_1_m: -102.248, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 225.0, speed_m_s: 0.0153938, curvature_1_m: -91.0724, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0101408, curvature_1_m: -90.9035, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0147369, curvature_1_m: 97.888, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -225.0, speed_m_s: 0.0195784, curvature_1_m: 96.3299, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0208248, curvature_1_m: 106.271, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -175.0, speed_m_s: 0.0302551, curvature_1_m: 94.1406, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0415073, curvature_1_m: 82.7728, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -125.0, speed_m_s: 0.0550112, curvature_1_m: 77.3452, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0609344, curvature_1_m: 72.4715, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -75.0, speed_m_s: 0.0520305, curvature_1_m: 24.4395, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0578649, curvature_1_m: 17.9957, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -25.0, speed_m_s: 0.0487081, curvature_1_m: 4.65768, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0489453, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 25.0, speed_m_s: 0.0487081, curvature_1_m: -4.65768, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0578649, curvature_1_m: -17.9957, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 75.0, speed_m_s: 0.0520305, curvature_1_m: -24.4395, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0609344, curvature_1_m: -72.4715, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 125.0, speed_m_s: 0.0550112, curvature_1_m: -77.3452, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0415073, curvature_1_m: -82.7728, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 175.0, speed_m_s: 0.0302551, curvature_1_m: -94.1406, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0208248, curvature_1_m: -106.271, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 225.0, speed_m_s: 0.0195784, curvature_1_m: -96.3299, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0147369, curvature_1_m: -97.888, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0193754, curvature_1_m: 100.402, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -225.0, speed_m_s: 0.0228405, curvature_1_m: 101.731, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0236597, curvature_1_m: 108.069, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -175.0, speed_m_s: 0.0342761, curvature_1_m: 95.265, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0459231, curvature_1_m: 82.713, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -125.0, speed_m_s: 0.0597792, curvature_1_m: 75.8938, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0663454, curvature_1_m: 72.0506, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -75.0, speed_m_s: 0.0778787, curvature_1_m: 31.7709, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0696053, curvature_1_m: 15.7447, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -25.0, speed_m_s: 0.0568382, curvature_1_m: 3.46154, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.056734, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 25.0, speed_m_s: 0.0568382, curvature_1_m: -3.46154, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0696053, curvature_1_m: -15.7447, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 75.0, speed_m_s: 0.0778787, curvature_1_m: -31.7709, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0663454, curvature_1_m: -72.0506, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 125.0, speed_m_s: 0.0597792, curvature_1_m: -75.8938, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0459231, curvature_1_m: -82.713, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 175.0, speed_m_s: 0.0342761, curvature_1_m: -95.265, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0236597, curvature_1_m: -108.069, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 225.0, speed_m_s: 0.0228405, curvature_1_m: -101.731, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0193754, curvature_1_m: -100.402, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0237374, curvature_1_m: 101.584, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -225.0, speed_m_s: 0.025919, curvature_1_m: 103.911, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0263934, curvature_1_m: 108.401, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -175.0, speed_m_s: 0.0383527, curvature_1_m: 94.5272, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0500643, curvature_1_m: 82.2195, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -125.0, speed_m_s: 0.0645848, curvature_1_m: 76.0434, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0719649, curvature_1_m: 70.3252, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -75.0, speed_m_s: 0.0828633, curvature_1_m: 32.4309, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0880555, curvature_1_m: 14.9755, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -25.0, speed_m_s: 0.0877736, curvature_1_m: 6.85295, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0898471, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 25.0, speed_m_s: 0.0877736, curvature_1_m: -6.85295, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0880555, curvature_1_m: -14.9755, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 75.0, speed_m_s: 0.0828633, curvature_1_m: -32.4309, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0719649, curvature_1_m: -70.3252, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 125.0, speed_m_s: 0.0645848, curvature_1_m: -76.0434, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0500643, curvature_1_m: -82.2195, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 175.0, speed_m_s: 0.0383527, curvature_1_m: -94.5272, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0263934, curvature_1_m: -108.401, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 225.0, speed_m_s: 0.025919, curvature_1_m: -103.911, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0237374, curvature_1_m: -101.584, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.027571, curvature_1_m: 101.845, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -225.0, speed_m_s: 0.0288754, curvature_1_m: 106.036, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.029188, curvature_1_m: 108.97, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -175.0, speed_m_s: 0.04151, curvature_1_m: 95.3279, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0538578, curvature_1_m: 81.4886, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -125.0, speed_m_s: 0.0684848, curvature_1_m: 72.7487, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0774054, curvature_1_m: 68.476, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -75.0, speed_m_s: 0.080571, curvature_1_m: 52.377, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0959116, curvature_1_m: 15.1815, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -25.0, speed_m_s: 0.0997707, curvature_1_m: 7.20473, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.099926, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 25.0, speed_m_s: 0.0997707, curvature_1_m: -7.20473, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0959116, curvature_1_m: -15.1815, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 75.0, speed_m_s: 0.080571, curvature_1_m: -52.377, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0774054, curvature_1_m: -68.476, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 125.0, speed_m_s: 0.0684848, curvature_1_m: -72.7487, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0538578, curvature_1_m: -81.4886, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 175.0, speed_m_s: 0.04151, curvature_1_m: -95.3279, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.029188, curvature_1_m: -108.97, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 225.0, speed_m_s: 0.0288754, curvature_1_m: -106.036, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.027571, curvature_1_m: -101.845, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.030747, curvature_1_m: 105.283, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -225.0, speed_m_s: 0.0314704, curvature_1_m: 108.026, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0320913, curvature_1_m: 108.595, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -175.0, speed_m_s: 0.0447321, curvature_1_m: 94.8401, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0578805, curvature_1_m: 79.8095, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -125.0, speed_m_s: 0.0721969, curvature_1_m: 71.32, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0825714, curvature_1_m: 66.6234, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -75.0, speed_m_s: 0.0875143, curvature_1_m: 50.2713, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.100616, curvature_1_m: 18.9737, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -25.0, speed_m_s: 0.10609, curvature_1_m: 6.5502, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.109381, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 25.0, speed_m_s: 0.10609, curvature_1_m: -6.5502, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.100616, curvature_1_m: -18.9737, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 75.0, speed_m_s: 0.0875143, curvature_1_m: -50.2713, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0825714, curvature_1_m: -66.6234, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 125.0, speed_m_s: 0.0721969, curvature_1_m: -71.32, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0578805, curvature_1_m: -79.8095, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 175.0, speed_m_s: 0.0447321, curvature_1_m: -94.8401, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0320913, curvature_1_m: -108.595, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 225.0, speed_m_s: 0.0314704, curvature_1_m: -108.026, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.030747, curvature_1_m: -105.283, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0340282, curvature_1_m: 105.242, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -225.0, speed_m_s: 0.0344145, curvature_1_m: 107.278, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0351371, curvature_1_m: 107.58, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -175.0, speed_m_s: 0.0482603, curvature_1_m: 92.9867, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0611383, curvature_1_m: 78.5213, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -125.0, speed_m_s: 0.0759848, curvature_1_m: 68.4012, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0877503, curvature_1_m: 63.8061, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -75.0, speed_m_s: 0.0949886, curvature_1_m: 47.2379, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.103932, curvature_1_m: 27.7141, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -25.0, speed_m_s: 0.111, curvature_1_m: 12.4003, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.116607, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 25.0, speed_m_s: 0.111, curvature_1_m: -12.4003, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.103932, curvature_1_m: -27.7141, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 75.0, speed_m_s: 0.0949886, curvature_1_m: -47.2379, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0877503, curvature_1_m: -63.8061, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 125.0, speed_m_s: 0.0759848, curvature_1_m: -68.4012, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0611383, curvature_1_m: -78.5213, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 175.0, speed_m_s: 0.0482603, curvature_1_m: -92.9867, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0351371, curvature_1_m: -107.58, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 225.0, speed_m_s: 0.0344145, curvature_1_m: -107.278, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0340282, curvature_1_m: -105.242, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0369696, curvature_1_m: 105.788, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -225.0, speed_m_s: 0.0368203, curvature_1_m: 107.796, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0377911, curvature_1_m: 106.843, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -175.0, speed_m_s: 0.0509408, curvature_1_m: 92.0897, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0642143, curvature_1_m: 76.8645, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -125.0, speed_m_s: 0.079203, curvature_1_m: 65.5016, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0924631, curvature_1_m: 61.1667, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -75.0, speed_m_s: 0.101914, curvature_1_m: 44.803, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.112498, curvature_1_m: 26.1021, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -25.0, speed_m_s: 0.119288, curvature_1_m: 11.9764, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.125931, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 25.0, speed_m_s: 0.119288, curvature_1_m: -11.9764, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.112498, curvature_1_m: -26.1021, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 75.0, speed_m_s: 0.101914, curvature_1_m: -44.803, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0924631, curvature_1_m: -61.1667, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 125.0, speed_m_s: 0.079203, curvature_1_m: -65.5016, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0642143, curvature_1_m: -76.8645, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 175.0, speed_m_s: 0.0509408, curvature_1_m: -92.0897, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0377911, curvature_1_m: -106.843, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 225.0, speed_m_s: 0.0368203, curvature_1_m: -107.796, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0369696, curvature_1_m: -105.788, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0397452, curvature_1_m: 106.269, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -225.0, speed_m_s: 0.0391622, curvature_1_m: 107.819, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0400432, curvature_1_m: 106.109, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -175.0, speed_m_s: 0.0534349, curvature_1_m: 90.6722, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0665109, curvature_1_m: 75.7161, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -125.0, speed_m_s: 0.0823416, curvature_1_m: 62.4396, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.0967408, curvature_1_m: 58.0055, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -75.0, speed_m_s: 0.109549, curvature_1_m: 41.3685, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.120034, curvature_1_m: 24.9589, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -25.0, speed_m_s: 0.127061, curvature_1_m: 11.5128, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.135381, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 25.0, speed_m_s: 0.127061, curvature_1_m: -11.5128, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.120034, curvature_1_m: -24.9589, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 75.0, speed_m_s: 0.109549, curvature_1_m: -41.3685, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.0967408, curvature_1_m: -58.0055, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 125.0, speed_m_s: 0.0823416, curvature_1_m: -62.4396, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0665109, curvature_1_m: -75.7161, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 175.0, speed_m_s: 0.0534349, curvature_1_m: -90.6722, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0400432, curvature_1_m: -106.109, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 225.0, speed_m_s: 0.0391622, curvature_1_m: -107.819, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0397452, curvature_1_m: -106.269, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0423329, curvature_1_m: 106.33, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -225.0, speed_m_s: 0.0413452, curvature_1_m: 107.569, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0419736, curvature_1_m: 105.43, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -175.0, speed_m_s: 0.0557797, curvature_1_m: 89.0707, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0696036, curvature_1_m: 73.0594, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -125.0, speed_m_s: 0.0857929, curvature_1_m: 58.054, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.0996029, curvature_1_m: 54.2544, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -75.0, speed_m_s: 0.117091, curvature_1_m: 38.0335, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.127086, curvature_1_m: 23.8144, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -25.0, speed_m_s: 0.133741, curvature_1_m: 11.1689, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.142595, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 25.0, speed_m_s: 0.133741, curvature_1_m: -11.1689, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.127086, curvature_1_m: -23.8144, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 75.0, speed_m_s: 0.117091, curvature_1_m: -38.0335, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.0996029, curvature_1_m: -54.2544, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 125.0, speed_m_s: 0.0857929, curvature_1_m: -58.054, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0696036, curvature_1_m: -73.0594, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 175.0, speed_m_s: 0.0557797, curvature_1_m: -89.0707, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0419736, curvature_1_m: -105.43, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 225.0, speed_m_s: 0.0413452, curvature_1_m: -107.569, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0423329, curvature_1_m: -106.33, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0447502, curvature_1_m: 106.117, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -225.0, speed_m_s: 0.0432973, curvature_1_m: 107.399, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.043418, curvature_1_m: 104.546, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -175.0, speed_m_s: 0.0574794, curvature_1_m: 87.7759, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0721385, curvature_1_m: 70.5561, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -125.0, speed_m_s: 0.0889845, curvature_1_m: 54.3434, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.102991, curvature_1_m: 50.7307, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -75.0, speed_m_s: 0.123353, curvature_1_m: 35.4597, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.133701, curvature_1_m: 22.4425, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -25.0, speed_m_s: 0.140061, curvature_1_m: 10.6859, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.147673, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 25.0, speed_m_s: 0.140061, curvature_1_m: -10.6859, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.133701, curvature_1_m: -22.4425, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 75.0, speed_m_s: 0.123353, curvature_1_m: -35.4597, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.102991, curvature_1_m: -50.7307, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 125.0, speed_m_s: 0.0889845, curvature_1_m: -54.3434, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0721385, curvature_1_m: -70.5561, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 175.0, speed_m_s: 0.0574794, curvature_1_m: -87.7759, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0434205, curvature_1_m: -104.548, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 225.0, speed_m_s: 0.0432967, curvature_1_m: -107.42, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0447511, curvature_1_m: -106.186, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 9.99702, speed_m_s: 0.00458567}
  curvature_1_m:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [72.43465281959189, 57.8623477676531, 49.453573191373486, 49.453573191373486, 27.67963698054521, -27.679652730488336,
      -49.45352571396081, -49.45352571396081, -57.86248930299779, -72.43523216270266]
    - [79.18074075539975, 73.95019619354262, 73.95019619354262, 63.109737632764315, 21.899685728040602, -21.899654743932174,
      -63.10968531582387, -73.95047739326586, -73.95047739326586, -79.1814569999208]
    - [95.64111366517591, 95.64111366517591, 95.64111366517591, 68.13036480596341, 13.783923663902463, -13.783865800744238,
      -68.13047040166359, -95.6413992177824, -95.6413992177824, -95.6413992177824]
    - [108.93514481908393, 108.93514481908393, 103.0881056522285, 67.56329965237262, 15.059016331374465, -15.059056972109744,
      -67.56377949817193, -103.08782393295957, -108.93267885915606, -108.93267885915606]
    - [111.22826776740789, 111.22826776740789, 94.71552006301512, 60.35173723473419, 18.783927843863296, -18.784142266205535,
      -60.35153406430793, -94.71428188448554, -111.22795687986019, -111.22795687986019]
    - [110.04223538196673, 110.04223538196673, 87.33330910408577, 50.65855144766496, 16.527508905076992, -16.527725456427625,
      -50.656015723772015, -87.3340927669012, -110.06751223321282, -110.06751223321282]
  speed_m_s:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [-0.0017978156224662217, -0.0027789742648293807, 0.003030834930192225, 0.013527347496542691, 0.012239483614719326, 0.012239483982458499,
      0.013527348263279226, 0.003030835135760652, -0.002778974813390171, -0.0017978162776659812]
    - [-0.001158553950630357, 0.0005287694467782864, 0.011519351205134122, 0.022990015465001016, 0.012609964281650399, 0.012609964300542786,
      0.022990014260006048, 0.011519348515692262, 0.0005287685722058257, -0.0011585482253692048]
    - [0.009218738991234241, 0.01026620816066989, 0.026474746227898024, 0.04829970977979779, 0.04294669910891644, 0.04294669740817525,
      0.048299705273351, 0.026474744569881692, 0.010266211181632852, 0.009218742589326666]
    - [0.02757286795992337, 0.024033714027894518, 0.04244351400337894, 0.07996530864609906, 0.10014493462195216, 0.100144931443269,
      0.07996530710997853, 0.04244352849372999, 0.02403372747033971, 0.02757283089263556]
    - [0.03912774997615375, 0.03367105805501995, 0.05138512825990575, 0.09549581946147212, 0.13359136162760474, 0.133591362195725,
      0.095495828639259, 0.05138512974281378, 0.033671038875187354, 0.03912774714879524]
    - [0.043454453842735406, 0.03827217400771519, 0.05528385464035146, 0.1015078187479476, 0.1455871832745221, 0.14558719553311478,
      0.10150783767393742, 0.055283730645526455, 0.03827196178086534, 0.04345484992092156]
  residuals:
    curvature_1_m: [null, null, 40.43, -3.793, -34.74, -7.485, 12.64, 3.749, 6.531, 7.63, 6.558e-06, -7.63, -6.531, -3.749,
      -12.64, 7.485, 34.74, 3.793, -40.43, null, null, null, 25.63, -4.838, -38.2, -10.21, -0.5806, 16.59, 3.057, 4.067, 12.3,
      -4.269e-06, -12.3, -4.067, -3.057, -16.59, 0.5806, 10.21, 38.2, 4.839, -25.63, null, 14.01, -4.098, -38.47, -20.89,
      0.1652, 3.282, 17.17, -0.6155, 0.6059, 7.785, -1.16e-05, -7.785, -0.606, 0.6155, -17.17, -3.282, -0.1651, 20.89, 38.47,
      4.098, -14.01, 4.101, -32.56, -26.58, 8.745, 0.02564, 4.375, 17.06, -5.134, -3.431, 2.482, -1.569e-05, -2.482, 3.431,
      5.134, -17.06, -4.375, -0.0255, -8.745, 26.58, 32.56, -4.101, -23.21, -22.76, -4.923, 10.21, 1.352, 4.872, 16.86, -8.988,
      -7.374, -1.936, -1.678e-05, 1.936, 7.374, 8.988, -16.86, -4.872, -1.352, -10.21, 4.923, 22.76, 23.21, -16.52, -10.43,
      7.593, 5.937, 1.091, 4.813, 15.56, -13.35, -10.94, -4.835, -1.509e-05, 4.835, 10.94, 13.35, -15.56, -4.813, -1.091,
      -5.936, -7.593, 10.43, 16.52, -5.124, -3.919, 9.257, 3.748, -0.1625, 4.495, 14.83, -16.5, -14.31, -6.641, -1.089e-05,
      6.641, 14.31, 16.5, -14.83, -4.495, 0.1626, -3.748, -9.257, 3.919, 5.123, -1.24, -1.95, 10.27, 2.765, -0.9393, 4.34,
      13.11, -19.08, -9.346, -8.102, -4.335e-06, 8.102, 9.346, 19.08, -13.11, -4.34, 0.9393, -2.766, -10.27, 1.949, 1.24,
      -1.444, 0.7193, 9.709, 2.114, -2.158, 2.284, 12.49, -11.74, -11.52, -9.243, 4.429e-06, 9.243, 11.52, 11.74, -12.49,
      -2.283, 2.158, -2.115, -9.709, -0.7202, 1.443, -2.605, 0.6794, 8.301, 0.2429, -3.239, 2.255, 10.8, -11.02, -12.3, -5.886,
      1.527e-05, 5.886, 12.3, 11.02, -10.8, -2.255, 3.239, -0.2432, -8.301, -0.6805, 2.604, -4.324, 1.055, 7.701, 0.5211,
      -4.001, -0.7902, 9.243, 9.067, -12.14, -5.635, 2.804e-05, 5.635, 12.14, -9.067, -9.243, 0.7903, 4.001, -0.5215, -7.702,
      -1.056, 4.323, -2.513, 1.723, 6.684, 0.09227, -5.169, -1.538, 7.962, 7.22, -8.393, -6.429, 4.259e-05, 6.429, 8.393,
      -7.22, -7.961, 1.538, 5.168, -0.09282, -6.685, -1.724, 2.511, -3.824, 0.06175, 5.535, -1.126, -5.384, -3.299, 6.063,
      4.647, 0.3757, -0.7069, 5.749e-05, 0.707, -0.3756, -4.647, -6.063, 3.298, 5.384, 1.126, -5.536, -0.06257, 3.823, -4.165,
      0.09554, 5.191, -0.7797, -5.339, -4.451, 4.838, 3.038, -0.9839, -1.158, 6.934e-05, 1.158, 0.9839, -3.038, -4.838, 4.451,
      5.339, 0.7795, -5.191, -0.09464, 4.166, -4.16, 0.08831, 5.399, -0.3089, -4.084, -5.059, 3.743, 0.9659, -1.497, -1.455,
      7.458e-05, 1.455, 1.497, -0.9661, -3.743, 5.059, 4.083, 0.3097, -5.396, -0.08366, 4.166, -4.138, 0.2842, 6.23, 0.6586,
      -3.562, -6.166, 2.864, -0.3, -1.48, -1.344, 6.963e-05, 1.345, 1.48, 0.2993, -2.865, 6.166, 3.562, -0.656, -6.223, -0.2729,
      4.152, -3.925, 1.062, 7.449, 2.649, -2.04, -5.656, 3.176, 0.07323, -1.006, -0.9928, 5.094e-05, 0.9928, 1.006, -0.0744,
      -3.178, 5.655, 2.041, -2.644, -7.438, -1.061, 3.881]
    speed_m_s: [0.001816, 0.001665, 0.0003302, -0.001616, -0.001342, 0.002228, 0.00772, 0.003416, 0.001836, -0.001434, -7.753e-05,
      -0.001434, 0.001836, 0.003416, 0.00772, 0.002228, -0.001342, -0.001616, 0.0003302, 0.001665, 0.001816, 0.001322, 0.0009601,
      -0.001477, -0.002245, -0.003396, 0.003948, 0.009207, 0.002228, 0.001482, -0.0008127, 0.001451, -0.0008127, 0.001482,
      0.002228, 0.009207, 0.003948, -0.003396, -0.002245, -0.001477, 0.0009601, 0.001322, 0.001415, -0.000405, -0.00191, -0.003804,
      -0.001625, 0.004808, 0.009627, -5.362e-06, -0.0004271, -0.001604, -0.00129, -0.001604, -0.0004271, -5.361e-06, 0.009627,
      0.004808, -0.001625, -0.003804, -0.00191, -0.000405, 0.001415, -0.0001279, -0.000885, -0.00221, -0.006172, -0.0007342,
      0.005348, 0.009286, -0.002678, -0.003634, -0.003391, -0.00306, -0.003391, -0.003634, -0.002678, 0.009286, 0.005348,
      -0.0007342, -0.006172, -0.00221, -0.000885, -0.0001279, -0.001423, -0.0008669, -0.002771, -0.005406, -0.0004613, 0.005727,
      0.008427, -0.005425, -0.007498, -0.005652, -0.005718, -0.005652, -0.007498, -0.005425, 0.008427, 0.005727, -0.0004613,
      -0.005406, -0.002771, -0.0008669, -0.001423, -0.001819, -0.000486, -0.003033, -0.004015, -0.0002634, 0.005904, 0.00754,
      -0.007366, -0.01173, -0.009163, -0.009256, -0.009163, -0.01173, -0.007366, 0.00754, 0.005904, -0.0002634, -0.004015,
      -0.003033, -0.000486, -0.001819, -0.001683, 0.0009457, -0.002983, -0.003187, 3.154e-05, 0.005775, 0.006428, -0.007546,
      -0.0159, -0.0127, -0.01273, -0.0127, -0.0159, -0.007546, 0.006428, 0.005775, 3.154e-05, -0.003187, -0.002983, 0.0009457,
      -0.001683, -0.0003633, 0.002191, -0.003163, -0.002446, -9.845e-05, 0.005497, 0.00557, -0.006709, -0.002494, -0.01234,
      -0.01232, -0.01234, -0.002494, -0.006709, 0.00557, 0.005497, -9.845e-05, -0.002446, -0.003163, 0.002191, -0.0003633,
      0.0009428, 0.002533, -0.003393, -0.002025, -7.783e-05, 0.00486, 0.00438, 0.01126, 0.0002215, -0.014, -0.01458, -0.014,
      0.0002215, 0.01126, 0.00438, 0.00486, -7.783e-05, -0.002025, -0.003393, 0.002533, 0.0009428, 0.001941, 0.00271, -0.003642,
      -0.001405, -0.0001429, 0.004462, 0.003568, 0.008455, 0.009661, 0.007097, 0.008413, 0.007097, 0.009661, 0.008455, 0.003568,
      0.004462, -0.0001429, -0.001405, -0.003642, 0.00271, 0.001941, 0.002406, 0.00278, -0.003762, -0.001575, -0.000374, 0.00337,
      0.002782, -0.001461, 0.008613, 0.009321, 0.008426, 0.009321, 0.008613, -0.001461, 0.002782, 0.00337, -0.000374, -0.001575,
      -0.003762, 0.00278, 0.002406, 0.002232, 0.002502, -0.00372, -0.001565, -0.000201, 0.002309, 0.001958, -0.001917, 0.004611,
      0.006045, 0.007985, 0.006045, 0.004611, -0.001917, 0.001958, 0.002309, -0.000201, -0.001565, -0.00372, 0.002502, 0.002232,
      0.002217, 0.002592, -0.003488, -0.001139, -0.0006181, 0.001557, 0.00142, -0.001551, -0.0004818, 0.001654, 0.005611,
      0.001654, -0.0004818, -0.001551, 0.00142, 0.001557, -0.0006181, -0.001139, -0.003488, 0.002592, 0.002217, 0.001966,
      0.002185, -0.003588, -0.001445, -0.001032, 0.0004882, 0.0007299, -0.001371, 7.455e-05, 0.001063, 0.005764, 0.001063,
      7.454e-05, -0.001371, 0.0007298, 0.0004882, -0.001032, -0.001445, -0.003588, 0.002185, 0.001966, 0.001703, 0.001777,
      -0.004021, -0.001811, -0.00203, -0.000387, -4.046e-05, -4.44e-05, 0.0001049, 0.0005077, 0.006607, 0.0005077, 0.0001049,
      -4.44e-05, -4.046e-05, -0.000387, -0.00203, -0.001811, -0.004021, 0.001777, 0.001703, 0.001457, 0.001297, -0.004696,
      -0.002192, -0.002024, -0.000656, -0.00183, 0.001697, 0.0002607, -0.0004637, 0.005915, -0.0004637, 0.0002607, 0.001697,
      -0.00183, -0.000656, -0.002024, -0.002192, -0.004695, 0.001297, 0.001457, 0.001296, 0.0006928, -0.005764, -0.003075,
      -0.002358, -0.0008705, -0.002657, 0.002738, 0.0006942, -0.0009898, 0.003922, -0.0009898, 0.0006942, 0.002738, -0.002657,
      -0.0008705, -0.002357, -0.003074, -0.005761, 0.0006922, 0.001296]
