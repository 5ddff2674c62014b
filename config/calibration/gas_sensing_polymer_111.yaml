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
  bias_v: [-250.0, -240.0, -230.0, -220.0, -210.0, -200.0, -190.0, -180.0, -170.0, -160.0, -150.0, -140.0, -130.0, -120.0,
    -110.0, -100.0, -90.0, -80.0, -70.0, -60.0, -50.0, -40.0, -30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0,
    70.0, 80.0, 90.0, 100.0, 110.0, 120.0, 130.0, 140.0, 150.0, 160.0, 170.0, 180.0, 190.0, 200.0, 210.0, 220.0, 230.0, 240.0,
    250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 1
  run_time_s: 25.6
  fit: grid resolution (robot_control.lookup_fit.grid_fit_options)
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.000674035, curvature_1_m: 94.8209, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -240.0, speed_m_s: 0.000988769, curvature_1_m: 88.1571, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -230.0, speed_m_s: 0.00155528, curvature_1_m: 62.3292, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -220.0, speed_m_s: 0.00224754, curvature_1_m: 43.9658, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -210.0, speed_m_s: 0.00296718, curvature_1_m: 35.5415, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.00337688, curvature_1_m: 34.8132, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -190.0, speed_m_s: 0.00391646, curvature_1_m: 36.8144, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -180.0, speed_m_s: 0.00511123, curvature_1_m: 44.0632, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -170.0, speed_m_s: 0.00726322, curvature_1_m: 51.7348, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -160.0, speed_m_s: 0.010384, curvature_1_m: 55.2529, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.012511, curvature_1_m: 59.6067, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -140.0, speed_m_s: 0.0131767, curvature_1_m: 66.1107, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -130.0, speed_m_s: 0.0133819, curvature_1_m: 69.7792, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -120.0, speed_m_s: 0.0131291, curvature_1_m: 72.7716, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -110.0, speed_m_s: 0.0123707, curvature_1_m: 77.0178, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0113149, curvature_1_m: 82.0622, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -90.0, speed_m_s: 0.0102117, curvature_1_m: 86.2168, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -80.0, speed_m_s: 0.0118385, curvature_1_m: 53.0642, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -70.0, speed_m_s: 0.012074, curvature_1_m: 38.9351, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -60.0, speed_m_s: 0.0108289, curvature_1_m: 39.0184, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.00911249, curvature_1_m: 37.4385, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -40.0, speed_m_s: 0.00790273, curvature_1_m: 38.7316, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -30.0, speed_m_s: 0.00684668, curvature_1_m: 38.9574, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -20.0, speed_m_s: 0.00599441, curvature_1_m: 34.5099, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -10.0, speed_m_s: 0.00640525, curvature_1_m: 12.6733, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.00618087, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 10.0, speed_m_s: 0.00640525, curvature_1_m: -12.6733, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 20.0, speed_m_s: 0.00599441, curvature_1_m: -34.5099, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 30.0, speed_m_s: 0.00684668, curvature_1_m: -38.9574, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 40.0, speed_m_s: 0.00790273, curvature_1_m: -38.7316, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.00911249, curvature_1_m: -37.4385, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 60.0, speed_m_s: 0.0108289, curvature_1_m: -39.0184, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 70.0, speed_m_s: 0.012074, curvature_1_m: -38.9351, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 80.0, speed_m_s: 0.0118385, curvature_1_m: -53.0642, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 90.0, speed_m_s: 0.0102117, curvature_1_m: -86.2168, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0113149, curvature_1_m: -82.0622, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 110.0, speed_m_s: 0.0123707, curvature_1_m: -77.0178, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 120.0, speed_m_s: 0.0131291, curvature_1_m: -72.7716, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 130.0, speed_m_s: 0.0133819, curvature_1_m: -69.7792, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 140.0, speed_m_s: 0.0131767, curvature_1_m: -66.1107, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.012511, curvature_1_m: -59.6067, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 160.0, speed_m_s: 0.010384, curvature_1_m: -55.2529, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 170.0, speed_m_s: 0.00726322, curvature_1_m: -51.7348, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 180.0, speed_m_s: 0.00511123, curvature_1_m: -44.0632, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 190.0, speed_m_s: 0.00391646, curvature_1_m: -36.8144, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.00337688, curvature_1_m: -34.8132, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 210.0, speed_m_s: 0.00296718, curvature_1_m: -35.5415, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 220.0, speed_m_s: 0.00224754, curvature_1_m: -43.9658, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 230.0, speed_m_s: 0.00155528, curvature_1_m: -62.3292, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 240.0, speed_m_s: 0.000988769, curvature_1_m: -88.1571, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.000674035, curvature_1_m: -94.8209, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.00281309, curvature_1_m: 47.7013, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -240.0, speed_m_s: 0.00362953, curvature_1_m: 38.1291, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -230.0, speed_m_s: 0.00423094, curvature_1_m: 36.4673, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -220.0, speed_m_s: 0.00464653, curvature_1_m: 38.1719, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -210.0, speed_m_s: 0.00536896, curvature_1_m: 44.2277, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00705916, curvature_1_m: 53.0168, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -190.0, speed_m_s: 0.0100214, curvature_1_m: 58.4973, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -180.0, speed_m_s: 0.0134634, curvature_1_m: 60.8021, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -170.0, speed_m_s: 0.0155024, curvature_1_m: 67.3174, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -160.0, speed_m_s: 0.0164662, curvature_1_m: 74.3907, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0170549, curvature_1_m: 78.0202, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -140.0, speed_m_s: 0.0170606, curvature_1_m: 81.2309, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -130.0, speed_m_s: 0.0164241, curvature_1_m: 85.8047, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -120.0, speed_m_s: 0.0155141, curvature_1_m: 89.6149, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -110.0, speed_m_s: 0.0144038, curvature_1_m: 92.947, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0131867, curvature_1_m: 95.8217, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -90.0, speed_m_s: 0.0142609, curvature_1_m: 60.4194, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -80.0, speed_m_s: 0.0144221, curvature_1_m: 44.6568, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -70.0, speed_m_s: 0.0132193, curvature_1_m: 43.3287, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -60.0, speed_m_s: 0.0121475, curvature_1_m: 41.8032, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0102979, curvature_1_m: 38.357, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -40.0, speed_m_s: 0.00926317, curvature_1_m: 37.5466, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -30.0, speed_m_s: 0.00838259, curvature_1_m: 35.2651, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -20.0, speed_m_s: 0.010176, curvature_1_m: 15.774, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -10.0, speed_m_s: 0.00954633, curvature_1_m: 8.823, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.0093347, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 10.0, speed_m_s: 0.00954633, curvature_1_m: -8.823, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 20.0, speed_m_s: 0.010176, curvature_1_m: -15.774, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 30.0, speed_m_s: 0.00838259, curvature_1_m: -35.2651, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 40.0, speed_m_s: 0.00926317, curvature_1_m: -37.5466, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0102979, curvature_1_m: -38.357, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 60.0, speed_m_s: 0.0121475, curvature_1_m: -41.8032, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 70.0, speed_m_s: 0.0132193, curvature_1_m: -43.3287, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 80.0, speed_m_s: 0.0144221, curvature_1_m: -44.6568, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 90.0, speed_m_s: 0.0142609, curvature_1_m: -60.4194, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0131867, curvature_1_m: -95.8217, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 110.0, speed_m_s: 0.0144038, curvature_1_m: -92.947, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 120.0, speed_m_s: 0.0155141, curvature_1_m: -89.6149, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 130.0, speed_m_s: 0.0164241, curvature_1_m: -85.8047, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 140.0, speed_m_s: 0.0170606, curvature_1_m: -81.2309, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0170549, curvature_1_m: -78.0202, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 160.0, speed_m_s: 0.0164662, curvature_1_m: -74.3907, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 170.0, speed_m_s: 0.0155024, curvature_1_m: -67.3174, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 180.0, speed_m_s: 0.0134634, curvature_1_m: -60.8021, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 190.0, speed_m_s: 0.0100214, curvature_1_m: -58.4973, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00705916, curvature_1_m: -53.0168, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 210.0, speed_m_s: 0.00536896, curvature_1_m: -44.2277, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 220.0, speed_m_s: 0.00464653, curvature_1_m: -38.1719, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 230.0, speed_m_s: 0.00423094, curvature_1_m: -36.4673, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 240.0, speed_m_s: 0.00362953, curvature_1_m: -38.1291, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.00281309, curvature_1_m: -47.7013, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00534628, curvature_1_m: 40.1151, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -240.0, speed_m_s: 0.00575872, curvature_1_m: 44.63, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -230.0, speed_m_s: 0.00647534, curvature_1_m: 53.2088, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -220.0, speed_m_s: 0.0084704, curvature_1_m: 61.5193, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -210.0, speed_m_s: 0.0119731, curvature_1_m: 64.8181, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.015558, curvature_1_m: 66.2746, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -190.0, speed_m_s: 0.0179211, curvature_1_m: 71.2943, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -180.0, speed_m_s: 0.0192477, curvature_1_m: 80.0028, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -170.0, speed_m_s: 0.0204528, curvature_1_m: 83.8308, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -160.0, speed_m_s: 0.0208828, curvature_1_m: 87.8075, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0207475, curvature_1_m: 91.5027, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -140.0, speed_m_s: 0.0201756, curvature_1_m: 94.5521, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -130.0, speed_m_s: 0.0192533, curvature_1_m: 97.1887, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -120.0, speed_m_s: 0.0180883, curvature_1_m: 99.4646, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -110.0, speed_m_s: 0.0167759, curvature_1_m: 101.361, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0167662, curvature_1_m: 65.1841, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -90.0, speed_m_s: 0.0155402, curvature_1_m: 66.8441, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -80.0, speed_m_s: 0.0153572, curvature_1_m: 50.464, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -70.0, speed_m_s: 0.0141115, curvature_1_m: 48.3475, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -60.0, speed_m_s: 0.0131178, curvature_1_m: 45.6676, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0123024, curvature_1_m: 42.6616, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -40.0, speed_m_s: 0.0108069, curvature_1_m: 36.0912, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -30.0, speed_m_s: 0.0100242, curvature_1_m: 32.5602, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -20.0, speed_m_s: 0.00944577, curvature_1_m: 25.9821, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -10.0, speed_m_s: 0.00908672, curvature_1_m: 14.2902, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.00899049, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 10.0, speed_m_s: 0.00908672, curvature_1_m: -14.2902, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 20.0, speed_m_s: 0.00944577, curvature_1_m: -25.9821, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 30.0, speed_m_s: 0.0100242, curvature_1_m: -32.5602, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 40.0, speed_m_s: 0.0108069, curvature_1_m: -36.0912, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0123024, curvature_1_m: -42.6616, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 60.0, speed_m_s: 0.0131178, curvature_1_m: -45.6676, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 70.0, speed_m_s: 0.0141115, curvature_1_m: -48.3475, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 80.0, speed_m_s: 0.0153572, curvature_1_m: -50.464, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 90.0, speed_m_s: 0.0155402, curvature_1_m: -66.8441, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0167662, curvature_1_m: -65.1841, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 110.0, speed_m_s: 0.0167759, curvature_1_m: -101.361, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 120.0, speed_m_s: 0.0180883, curvature_1_m: -99.4646, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 130.0, speed_m_s: 0.0192533, curvature_1_m: -97.1887, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 140.0, speed_m_s: 0.0201756, curvature_1_m: -94.5521, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0207475, curvature_1_m: -91.5027, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 160.0, speed_m_s: 0.0208828, curvature_1_m: -87.8075, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 170.0, speed_m_s: 0.0204528, curvature_1_m: -83.8308, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 180.0, speed_m_s: 0.0192477, curvature_1_m: -80.0028, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 190.0, speed_m_s: 0.0179211, curvature_1_m: -71.2943, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.015558, curvature_1_m: -66.2746, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 210.0, speed_m_s: 0.0119731, curvature_1_m: -64.8181, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 220.0, speed_m_s: 0.0084704, curvature_1_m: -61.5193, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 230.0, speed_m_s: 0.00647534, curvature_1_m: -53.2088, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 240.0, speed_m_s: 0.00575872, curvature_1_m: -44.63, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00534628, curvature_1_m: -40.1151, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00724695, curvature_1_m: 62.2734, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -240.0, speed_m_s: 0.00929175, curvature_1_m: 69.7284, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -230.0, speed_m_s: 0.0130306, curvature_1_m: 71.4573, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -220.0, speed_m_s: 0.0167952, curvature_1_m: 71.9205, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -210.0, speed_m_s: 0.0197839, curvature_1_m: 73.1762, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0212345, curvature_1_m: 83.0684, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -190.0, speed_m_s: 0.023063, curvature_1_m: 87.9381, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -180.0, speed_m_s: 0.0242486, curvature_1_m: 92.1087, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -170.0, speed_m_s: 0.0248842, curvature_1_m: 95.2233, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -160.0, speed_m_s: 0.0249277, curvature_1_m: 97.7558, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0244355, curvature_1_m: 99.9547, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -140.0, speed_m_s: 0.0235236, curvature_1_m: 101.88, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -130.0, speed_m_s: 0.0223033, curvature_1_m: 103.557, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -120.0, speed_m_s: 0.0208835, curvature_1_m: 104.948, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -110.0, speed_m_s: 0.0193768, curvature_1_m: 75.3457, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0185765, curvature_1_m: 67.2622, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -90.0, speed_m_s: 0.0181311, curvature_1_m: 50.6568, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -80.0, speed_m_s: 0.0170233, curvature_1_m: 51.7091, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -70.0, speed_m_s: 0.0153397, curvature_1_m: 51.53, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -60.0, speed_m_s: 0.0141601, curvature_1_m: 48.8971, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0134229, curvature_1_m: 44.6341, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -40.0, speed_m_s: 0.0128628, curvature_1_m: 40.2115, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -30.0, speed_m_s: 0.0120512, curvature_1_m: 29.6516, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -20.0, speed_m_s: 0.0114223, curvature_1_m: 23.1851, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -10.0, speed_m_s: 0.0111046, curvature_1_m: 12.2226, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0110209, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 10.0, speed_m_s: 0.0111046, curvature_1_m: -12.2226, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 20.0, speed_m_s: 0.0114223, curvature_1_m: -23.1851, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 30.0, speed_m_s: 0.0120512, curvature_1_m: -29.6516, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 40.0, speed_m_s: 0.0128628, curvature_1_m: -40.2115, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0134229, curvature_1_m: -44.6341, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 60.0, speed_m_s: 0.0141601, curvature_1_m: -48.8971, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 70.0, speed_m_s: 0.0153397, curvature_1_m: -51.53, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 80.0, speed_m_s: 0.0170233, curvature_1_m: -51.7091, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 90.0, speed_m_s: 0.0181311, curvature_1_m: -50.6568, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0185765, curvature_1_m: -67.2622, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 110.0, speed_m_s: 0.0193768, curvature_1_m: -75.3457, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 120.0, speed_m_s: 0.0208835, curvature_1_m: -104.948, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 130.0, speed_m_s: 0.0223033, curvature_1_m: -103.557, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 140.0, speed_m_s: 0.0235236, curvature_1_m: -101.88, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0244355, curvature_1_m: -99.9547, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 160.0, speed_m_s: 0.0249277, curvature_1_m: -97.7558, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 170.0, speed_m_s: 0.0248842, curvature_1_m: -95.2233, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 180.0, speed_m_s: 0.0242486, curvature_1_m: -92.1087, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 190.0, speed_m_s: 0.023063, curvature_1_m: -87.9381, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0212345, curvature_1_m: -83.0684, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 210.0, speed_m_s: 0.0197839, curvature_1_m: -73.1762, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 220.0, speed_m_s: 0.0167952, curvature_1_m: -71.9205, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 230.0, speed_m_s: 0.0130306, curvature_1_m: -71.4573, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 240.0, speed_m_s: 0.00929175, curvature_1_m: -69.7284, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00724695, curvature_1_m: -62.2734, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.0131822, curvature_1_m: 79.0169, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -240.0, speed_m_s: 0.0173087, curvature_1_m: 78.013, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -230.0, speed_m_s: 0.020509, curvature_1_m: 78.4064, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -220.0, speed_m_s: 0.0230985, curvature_1_m: 80.8556, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -210.0, speed_m_s: 0.0245795, curvature_1_m: 90.3946, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0265301, curvature_1_m: 95.0063, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -190.0, speed_m_s: 0.0281882, curvature_1_m: 97.7652, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -180.0, speed_m_s: 0.0291886, curvature_1_m: 99.8733, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -170.0, speed_m_s: 0.0294685, curvature_1_m: 101.724, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -160.0, speed_m_s: 0.0291365, curvature_1_m: 103.35, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0282997, curvature_1_m: 104.784, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -140.0, speed_m_s: 0.0270699, curvature_1_m: 106.041, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -130.0, speed_m_s: 0.0255632, curvature_1_m: 107.101, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -120.0, speed_m_s: 0.0224867, curvature_1_m: 82.1264, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -110.0, speed_m_s: 0.0213653, curvature_1_m: 66.0467, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0204652, curvature_1_m: 67.0683, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -90.0, speed_m_s: 0.0198936, curvature_1_m: 49.2385, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -80.0, speed_m_s: 0.0188946, curvature_1_m: 50.2786, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -70.0, speed_m_s: 0.017466, curvature_1_m: 50.148, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -60.0, speed_m_s: 0.0158345, curvature_1_m: 48.9367, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0146327, curvature_1_m: 46.0821, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -40.0, speed_m_s: 0.0140915, curvature_1_m: 40.5294, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -30.0, speed_m_s: 0.0137766, curvature_1_m: 33.9311, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -20.0, speed_m_s: 0.0135735, curvature_1_m: 25.2458, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -10.0, speed_m_s: 0.0134656, curvature_1_m: 12.6388, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0134402, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 10.0, speed_m_s: 0.0134656, curvature_1_m: -12.6388, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 20.0, speed_m_s: 0.0135735, curvature_1_m: -25.2458, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 30.0, speed_m_s: 0.0137766, curvature_1_m: -33.9311, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 40.0, speed_m_s: 0.0140915, curvature_1_m: -40.5294, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0146327, curvature_1_m: -46.0821, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 60.0, speed_m_s: 0.0158345, curvature_1_m: -48.9367, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 70.0, speed_m_s: 0.017466, curvature_1_m: -50.148, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 80.0, speed_m_s: 0.0188946, curvature_1_m: -50.2786, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 90.0, speed_m_s: 0.0198936, curvature_1_m: -49.2385, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0204652, curvature_1_m: -67.0683, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 110.0, speed_m_s: 0.0213653, curvature_1_m: -66.0467, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 120.0, speed_m_s: 0.0224867, curvature_1_m: -82.1264, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 130.0, speed_m_s: 0.0255632, curvature_1_m: -107.101, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 140.0, speed_m_s: 0.0270699, curvature_1_m: -106.041, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0282997, curvature_1_m: -104.784, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 160.0, speed_m_s: 0.0291365, curvature_1_m: -103.35, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 170.0, speed_m_s: 0.0294685, curvature_1_m: -101.724, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 180.0, speed_m_s: 0.0291886, curvature_1_m: -99.8733, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 190.0, speed_m_s: 0.0281882, curvature_1_m: -97.7652, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0265301, curvature_1_m: -95.0063, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 210.0, speed_m_s: 0.0245795, curvature_1_m: -90.3946, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 220.0, speed_m_s: 0.0230985, curvature_1_m: -80.8556, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 230.0, speed_m_s: 0.020509, curvature_1_m: -78.4064, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 240.0, speed_m_s: 0.0173087, curvature_1_m: -78.013, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.0131822, curvature_1_m: -79.0169, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.0206129, curvature_1_m: 84.3244, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -240.0, speed_m_s: 0.0236565, curvature_1_m: 84.2562, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -230.0, speed_m_s: 0.0259384, curvature_1_m: 87.9962, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -220.0, speed_m_s: 0.0276306, curvature_1_m: 96.082, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -210.0, speed_m_s: 0.0300019, curvature_1_m: 99.5076, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0321829, curvature_1_m: 101.381, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -190.0, speed_m_s: 0.0335986, curvature_1_m: 102.912, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -180.0, speed_m_s: 0.034226, curvature_1_m: 104.289, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -170.0, speed_m_s: 0.034156, curvature_1_m: 105.516, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -160.0, speed_m_s: 0.0334865, curvature_1_m: 106.602, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0323265, curvature_1_m: 107.554, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -140.0, speed_m_s: 0.0307958, curvature_1_m: 108.355, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -130.0, speed_m_s: 0.0290187, curvature_1_m: 108.952, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -120.0, speed_m_s: 0.0243463, curvature_1_m: 75.5687, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -110.0, speed_m_s: 0.0232445, curvature_1_m: 65.2775, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0223941, curvature_1_m: 65.5589, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -90.0, speed_m_s: 0.0217123, curvature_1_m: 46.6774, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -80.0, speed_m_s: 0.0207843, curvature_1_m: 47.2861, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -70.0, speed_m_s: 0.0197501, curvature_1_m: 47.2502, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -60.0, speed_m_s: 0.0183437, curvature_1_m: 45.8287, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0168915, curvature_1_m: 43.0122, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -40.0, speed_m_s: 0.0158623, curvature_1_m: 38.6766, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -30.0, speed_m_s: 0.0152369, curvature_1_m: 32.3739, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -20.0, speed_m_s: 0.0149908, curvature_1_m: 22.7947, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -10.0, speed_m_s: 0.0149107, curvature_1_m: 11.4049, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0149152, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 10.0, speed_m_s: 0.0149107, curvature_1_m: -11.4049, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 20.0, speed_m_s: 0.0149908, curvature_1_m: -22.7947, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 30.0, speed_m_s: 0.0152369, curvature_1_m: -32.3739, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 40.0, speed_m_s: 0.0158623, curvature_1_m: -38.6766, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0168915, curvature_1_m: -43.0122, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 60.0, speed_m_s: 0.0183437, curvature_1_m: -45.8287, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 70.0, speed_m_s: 0.0197501, curvature_1_m: -47.2502, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 80.0, speed_m_s: 0.0207843, curvature_1_m: -47.2861, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 90.0, speed_m_s: 0.0217123, curvature_1_m: -46.6774, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0223941, curvature_1_m: -65.5589, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 110.0, speed_m_s: 0.0232445, curvature_1_m: -65.2775, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 120.0, speed_m_s: 0.0243463, curvature_1_m: -75.5687, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 130.0, speed_m_s: 0.0290187, curvature_1_m: -108.952, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 140.0, speed_m_s: 0.0307958, curvature_1_m: -108.355, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0323265, curvature_1_m: -107.554, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 160.0, speed_m_s: 0.0334865, curvature_1_m: -106.602, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 170.0, speed_m_s: 0.034156, curvature_1_m: -105.516, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 180.0, speed_m_s: 0.034226, curvature_1_m: -104.289, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 190.0, speed_m_s: 0.0335986, curvature_1_m: -102.912, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0321829, curvature_1_m: -101.381, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 210.0, speed_m_s: 0.0300019, curvature_1_m: -99.5076, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 220.0, speed_m_s: 0.0276306, curvature_1_m: -96.082, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 230.0, speed_m_s: 0.0259384, curvature_1_m: -87.9962, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 240.0, speed_m_s: 0.0236565, curvature_1_m: -84.2562, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.0206129, curvature_1_m: -84.3244, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0262867, curvature_1_m: 90.1654, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -240.0, speed_m_s: 0.0287346, curvature_1_m: 92.5193, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -230.0, speed_m_s: 0.0307178, curvature_1_m: 99.2121, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -220.0, speed_m_s: 0.0333481, curvature_1_m: 102.261, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -210.0, speed_m_s: 0.0359777, curvature_1_m: 103.809, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0379231, curvature_1_m: 104.941, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -190.0, speed_m_s: 0.03902, curvature_1_m: 105.973, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -180.0, speed_m_s: 0.0393315, curvature_1_m: 106.911, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -170.0, speed_m_s: 0.0389444, curvature_1_m: 107.748, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -160.0, speed_m_s: 0.0379606, curvature_1_m: 108.478, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0364984, curvature_1_m: 109.084, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -140.0, speed_m_s: 0.0346874, curvature_1_m: 109.528, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -130.0, speed_m_s: 0.0326604, curvature_1_m: 109.73, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -120.0, speed_m_s: 0.0265244, curvature_1_m: 74.1702, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -110.0, speed_m_s: 0.0252337, curvature_1_m: 63.3625, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0244319, curvature_1_m: 63.0866, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -90.0, speed_m_s: 0.0236033, curvature_1_m: 43.4867, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -80.0, speed_m_s: 0.0227537, curvature_1_m: 43.5468, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -70.0, speed_m_s: 0.0217731, curvature_1_m: 43.181, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -60.0, speed_m_s: 0.0207868, curvature_1_m: 41.8374, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0197455, curvature_1_m: 39.0122, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -40.0, speed_m_s: 0.0185914, curvature_1_m: 34.2907, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -30.0, speed_m_s: 0.0178537, curvature_1_m: 27.5838, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -20.0, speed_m_s: 0.0173832, curvature_1_m: 19.2886, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -10.0, speed_m_s: 0.0171894, curvature_1_m: 9.88229, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0171589, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 10.0, speed_m_s: 0.0171894, curvature_1_m: -9.88229, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 20.0, speed_m_s: 0.0173832, curvature_1_m: -19.2886, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 30.0, speed_m_s: 0.0178537, curvature_1_m: -27.5838, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 40.0, speed_m_s: 0.0185914, curvature_1_m: -34.2907, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0197455, curvature_1_m: -39.0122, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 60.0, speed_m_s: 0.0207868, curvature_1_m: -41.8374, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 70.0, speed_m_s: 0.0217731, curvature_1_m: -43.181, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 80.0, speed_m_s: 0.0227537, curvature_1_m: -43.5468, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 90.0, speed_m_s: 0.0236033, curvature_1_m: -43.4867, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0244319, curvature_1_m: -63.0866, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 110.0, speed_m_s: 0.0252337, curvature_1_m: -63.3625, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 120.0, speed_m_s: 0.0265244, curvature_1_m: -74.1702, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 130.0, speed_m_s: 0.0326604, curvature_1_m: -109.73, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 140.0, speed_m_s: 0.0346874, curvature_1_m: -109.528, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0364984, curvature_1_m: -109.084, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 160.0, speed_m_s: 0.0379606, curvature_1_m: -108.478, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 170.0, speed_m_s: 0.0389444, curvature_1_m: -107.748, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 180.0, speed_m_s: 0.0393315, curvature_1_m: -106.911, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 190.0, speed_m_s: 0.03902, curvature_1_m: -105.973, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0379231, curvature_1_m: -104.941, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 210.0, speed_m_s: 0.0359777, curvature_1_m: -103.809, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 220.0, speed_m_s: 0.0333481, curvature_1_m: -102.261, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 230.0, speed_m_s: 0.0307178, curvature_1_m: -99.2121, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 240.0, speed_m_s: 0.0287346, curvature_1_m: -92.5193, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0262867, curvature_1_m: -90.1654, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0315297, curvature_1_m: 95.2752, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -240.0, speed_m_s: 0.0337204, curvature_1_m: 100.707, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -230.0, speed_m_s: 0.0364348, curvature_1_m: 103.789, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -220.0, speed_m_s: 0.0393927, curvature_1_m: 105.421, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -210.0, speed_m_s: 0.0419467, curvature_1_m: 106.323, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0436413, curvature_1_m: 107.095, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -190.0, speed_m_s: 0.0444655, curvature_1_m: 107.815, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -180.0, speed_m_s: 0.0444929, curvature_1_m: 108.468, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -170.0, speed_m_s: 0.0438144, curvature_1_m: 109.038, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -160.0, speed_m_s: 0.0425409, curvature_1_m: 109.502, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0408014, curvature_1_m: 109.828, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -140.0, speed_m_s: 0.0387346, curvature_1_m: 109.96, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -130.0, speed_m_s: 0.0322053, curvature_1_m: 87.6231, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -120.0, speed_m_s: 0.0289958, curvature_1_m: 71.7758, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -110.0, speed_m_s: 0.0274208, curvature_1_m: 60.5293, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0266754, curvature_1_m: 59.8323, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -90.0, speed_m_s: 0.0258513, curvature_1_m: 58.463, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -80.0, speed_m_s: 0.0248906, curvature_1_m: 39.3232, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -70.0, speed_m_s: 0.0239381, curvature_1_m: 38.6343, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -60.0, speed_m_s: 0.0229748, curvature_1_m: 37.0456, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0221607, curvature_1_m: 34.0362, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -40.0, speed_m_s: 0.0215985, curvature_1_m: 29.3093, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -30.0, speed_m_s: 0.0211754, curvature_1_m: 23.2236, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -20.0, speed_m_s: 0.020837, curvature_1_m: 16.0481, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -10.0, speed_m_s: 0.0207342, curvature_1_m: 8.14061, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0207425, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 10.0, speed_m_s: 0.0207342, curvature_1_m: -8.14061, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 20.0, speed_m_s: 0.020837, curvature_1_m: -16.0481, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 30.0, speed_m_s: 0.0211754, curvature_1_m: -23.2236, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 40.0, speed_m_s: 0.0215985, curvature_1_m: -29.3093, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0221607, curvature_1_m: -34.0362, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 60.0, speed_m_s: 0.0229748, curvature_1_m: -37.0456, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 70.0, speed_m_s: 0.0239381, curvature_1_m: -38.6343, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 80.0, speed_m_s: 0.0248906, curvature_1_m: -39.3232, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 90.0, speed_m_s: 0.0258513, curvature_1_m: -58.463, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0266754, curvature_1_m: -59.8323, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 110.0, speed_m_s: 0.0274208, curvature_1_m: -60.5293, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 120.0, speed_m_s: 0.0289958, curvature_1_m: -71.7758, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 130.0, speed_m_s: 0.0322053, curvature_1_m: -87.6231, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 140.0, speed_m_s: 0.0387346, curvature_1_m: -109.96, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0408014, curvature_1_m: -109.828, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 160.0, speed_m_s: 0.0425409, curvature_1_m: -109.502, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 170.0, speed_m_s: 0.0438144, curvature_1_m: -109.038, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 180.0, speed_m_s: 0.0444929, curvature_1_m: -108.468, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 190.0, speed_m_s: 0.0444655, curvature_1_m: -107.815, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0436413, curvature_1_m: -107.095, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 210.0, speed_m_s: 0.0419467, curvature_1_m: -106.323, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 220.0, speed_m_s: 0.0393927, curvature_1_m: -105.421, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 230.0, speed_m_s: 0.0364348, curvature_1_m: -103.789, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 240.0, speed_m_s: 0.0337204, curvature_1_m: -100.707, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0315297, curvature_1_m: -95.2752, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0365722, curvature_1_m: 100.958, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -240.0, speed_m_s: 0.039262, curvature_1_m: 104.331, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -230.0, speed_m_s: 0.0423485, curvature_1_m: 106.307, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -220.0, speed_m_s: 0.0454521, curvature_1_m: 107.261, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -210.0, speed_m_s: 0.0478603, curvature_1_m: 107.858, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.049335, curvature_1_m: 108.405, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -190.0, speed_m_s: 0.0499181, curvature_1_m: 108.914, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -180.0, speed_m_s: 0.0496893, curvature_1_m: 109.363, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -170.0, speed_m_s: 0.0487471, curvature_1_m: 109.726, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -160.0, speed_m_s: 0.0472122, curvature_1_m: 109.97, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0452236, curvature_1_m: 110.047, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -140.0, speed_m_s: 0.0429283, curvature_1_m: 109.887, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -130.0, speed_m_s: 0.035161, curvature_1_m: 83.1785, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -120.0, speed_m_s: 0.0318727, curvature_1_m: 68.8389, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -110.0, speed_m_s: 0.0298702, curvature_1_m: 57.0916, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0292167, curvature_1_m: 56.0122, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -90.0, speed_m_s: 0.0285004, curvature_1_m: 54.2266, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -80.0, speed_m_s: 0.0272371, curvature_1_m: 34.7886, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -70.0, speed_m_s: 0.0264163, curvature_1_m: 33.6078, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -60.0, speed_m_s: 0.0255433, curvature_1_m: 31.7401, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0248504, curvature_1_m: 28.47, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -40.0, speed_m_s: 0.0244149, curvature_1_m: 23.8159, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -30.0, speed_m_s: 0.0241856, curvature_1_m: 18.7644, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -20.0, speed_m_s: 0.0241991, curvature_1_m: 12.8783, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -10.0, speed_m_s: 0.0243209, curvature_1_m: 6.51959, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0243751, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 10.0, speed_m_s: 0.0243209, curvature_1_m: -6.51959, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 20.0, speed_m_s: 0.0241991, curvature_1_m: -12.8783, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 30.0, speed_m_s: 0.0241856, curvature_1_m: -18.7644, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 40.0, speed_m_s: 0.0244149, curvature_1_m: -23.8159, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0248504, curvature_1_m: -28.47, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 60.0, speed_m_s: 0.0255433, curvature_1_m: -31.7401, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 70.0, speed_m_s: 0.0264163, curvature_1_m: -33.6078, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 80.0, speed_m_s: 0.0272371, curvature_1_m: -34.7886, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 90.0, speed_m_s: 0.0285004, curvature_1_m: -54.2266, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0292167, curvature_1_m: -56.0122, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 110.0, speed_m_s: 0.0298702, curvature_1_m: -57.0916, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 120.0, speed_m_s: 0.0318727, curvature_1_m: -68.8389, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 130.0, speed_m_s: 0.035161, curvature_1_m: -83.1785, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 140.0, speed_m_s: 0.0429283, curvature_1_m: -109.887, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0452236, curvature_1_m: -110.047, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 160.0, speed_m_s: 0.0472122, curvature_1_m: -109.97, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 170.0, speed_m_s: 0.0487471, curvature_1_m: -109.726, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 180.0, speed_m_s: 0.0496893, curvature_1_m: -109.363, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 190.0, speed_m_s: 0.0499181, curvature_1_m: -108.914, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.049335, curvature_1_m: -108.405, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 210.0, speed_m_s: 0.0478603, curvature_1_m: -107.858, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 220.0, speed_m_s: 0.0454521, curvature_1_m: -107.261, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 230.0, speed_m_s: 0.0423485, curvature_1_m: -106.307, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 240.0, speed_m_s: 0.039262, curvature_1_m: -104.331, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0365722, curvature_1_m: -100.958, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0418797, curvature_1_m: 104.009, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -240.0, speed_m_s: 0.0449385, curvature_1_m: 106.398, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -230.0, speed_m_s: 0.0483049, curvature_1_m: 107.766, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -220.0, speed_m_s: 0.0514398, curvature_1_m: 108.374, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -210.0, speed_m_s: 0.0537007, curvature_1_m: 108.793, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.054985, curvature_1_m: 109.184, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -190.0, speed_m_s: 0.0553563, curvature_1_m: 109.537, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -180.0, speed_m_s: 0.0549009, curvature_1_m: 109.824, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -170.0, speed_m_s: 0.0537257, curvature_1_m: 110.012, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -160.0, speed_m_s: 0.0519605, curvature_1_m: 110.057, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0497533, curvature_1_m: 109.901, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -140.0, speed_m_s: 0.0472585, curvature_1_m: 109.46, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -130.0, speed_m_s: 0.0415033, curvature_1_m: 92.4298, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -120.0, speed_m_s: 0.0351898, curvature_1_m: 65.9764, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -110.0, speed_m_s: 0.0326446, curvature_1_m: 53.423, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0321253, curvature_1_m: 52.011, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -90.0, speed_m_s: 0.0315404, curvature_1_m: 49.8964, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -80.0, speed_m_s: 0.0309776, curvature_1_m: 46.9848, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -70.0, speed_m_s: 0.0293198, curvature_1_m: 28.2383, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -60.0, speed_m_s: 0.028742, curvature_1_m: 25.8178, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0282822, curvature_1_m: 22.2624, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -40.0, speed_m_s: 0.0278709, curvature_1_m: 18.8719, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -30.0, speed_m_s: 0.0277077, curvature_1_m: 14.6934, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -20.0, speed_m_s: 0.0276979, curvature_1_m: 9.98375, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -10.0, speed_m_s: 0.0276864, curvature_1_m: 5.03635, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0276618, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 10.0, speed_m_s: 0.0276864, curvature_1_m: -5.03635, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 20.0, speed_m_s: 0.0276979, curvature_1_m: -9.98375, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 30.0, speed_m_s: 0.0277077, curvature_1_m: -14.6934, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 40.0, speed_m_s: 0.0278709, curvature_1_m: -18.8719, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0282822, curvature_1_m: -22.2624, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 60.0, speed_m_s: 0.028742, curvature_1_m: -25.8178, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 70.0, speed_m_s: 0.0293198, curvature_1_m: -28.2383, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 80.0, speed_m_s: 0.0309776, curvature_1_m: -46.9848, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 90.0, speed_m_s: 0.0315404, curvature_1_m: -49.8964, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0321253, curvature_1_m: -52.011, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 110.0, speed_m_s: 0.0326446, curvature_1_m: -53.423, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 120.0, speed_m_s: 0.0351898, curvature_1_m: -65.9764, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 130.0, speed_m_s: 0.0415033, curvature_1_m: -92.4298, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 140.0, speed_m_s: 0.0472585, curvature_1_m: -109.46, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0497533, curvature_1_m: -109.901, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 160.0, speed_m_s: 0.0519605, curvature_1_m: -110.057, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 170.0, speed_m_s: 0.0537257, curvature_1_m: -110.012, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 180.0, speed_m_s: 0.0549009, curvature_1_m: -109.824, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 190.0, speed_m_s: 0.0553563, curvature_1_m: -109.537, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.054985, curvature_1_m: -109.184, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 210.0, speed_m_s: 0.0537007, curvature_1_m: -108.793, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 220.0, speed_m_s: 0.0514398, curvature_1_m: -108.374, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 230.0, speed_m_s: 0.0483049, curvature_1_m: -107.766, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 240.0, speed_m_s: 0.0449385, curvature_1_m: -106.398, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0418797, curvature_1_m: -104.009, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0472868, curvature_1_m: 105.753, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -240.0, speed_m_s: 0.0506334, curvature_1_m: 107.628, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -230.0, speed_m_s: 0.0542001, curvature_1_m: 108.627, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -220.0, speed_m_s: 0.0573146, curvature_1_m: 109.045, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -210.0, speed_m_s: 0.059447, curvature_1_m: 109.344, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.06057, curvature_1_m: 109.614, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -190.0, speed_m_s: 0.0607598, curvature_1_m: 109.839, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -180.0, speed_m_s: 0.0601097, curvature_1_m: 109.987, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -170.0, speed_m_s: 0.0587342, curvature_1_m: 110.015, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -160.0, speed_m_s: 0.0567715, curvature_1_m: 109.872, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0543774, curvature_1_m: 109.488, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -140.0, speed_m_s: 0.0517134, curvature_1_m: 108.773, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -130.0, speed_m_s: 0.048941, curvature_1_m: 107.595, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -120.0, speed_m_s: 0.0394623, curvature_1_m: 62.5826, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -110.0, speed_m_s: 0.0388751, curvature_1_m: 60.7201, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0353111, curvature_1_m: 48.1924, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -90.0, speed_m_s: 0.0348722, curvature_1_m: 45.7738, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -80.0, speed_m_s: 0.0344701, curvature_1_m: 42.5525, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -70.0, speed_m_s: 0.0341849, curvature_1_m: 38.5527, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -60.0, speed_m_s: 0.0324121, curvature_1_m: 19.8994, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0320408, curvature_1_m: 17.2985, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -40.0, speed_m_s: 0.03168, curvature_1_m: 14.573, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -30.0, speed_m_s: 0.0314257, curvature_1_m: 11.3546, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -20.0, speed_m_s: 0.0312444, curvature_1_m: 7.75768, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -10.0, speed_m_s: 0.0311292, curvature_1_m: 3.92656, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0310888, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 10.0, speed_m_s: 0.0311292, curvature_1_m: -3.92656, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 20.0, speed_m_s: 0.0312444, curvature_1_m: -7.75768, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 30.0, speed_m_s: 0.0314257, curvature_1_m: -11.3546, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 40.0, speed_m_s: 0.03168, curvature_1_m: -14.573, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0320408, curvature_1_m: -17.2985, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 60.0, speed_m_s: 0.0324121, curvature_1_m: -19.8994, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 70.0, speed_m_s: 0.0341849, curvature_1_m: -38.5527, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 80.0, speed_m_s: 0.0344701, curvature_1_m: -42.5525, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 90.0, speed_m_s: 0.0348722, curvature_1_m: -45.7738, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0353111, curvature_1_m: -48.1924, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 110.0, speed_m_s: 0.0388751, curvature_1_m: -60.7201, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 120.0, speed_m_s: 0.0394623, curvature_1_m: -62.5826, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 130.0, speed_m_s: 0.048941, curvature_1_m: -107.595, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 140.0, speed_m_s: 0.0517134, curvature_1_m: -108.773, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0543774, curvature_1_m: -109.488, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 160.0, speed_m_s: 0.0567715, curvature_1_m: -109.872, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 170.0, speed_m_s: 0.0587342, curvature_1_m: -110.015, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 180.0, speed_m_s: 0.0601097, curvature_1_m: -109.987, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 190.0, speed_m_s: 0.0607598, curvature_1_m: -109.839, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.06057, curvature_1_m: -109.614, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 210.0, speed_m_s: 0.059447, curvature_1_m: -109.344, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 220.0, speed_m_s: 0.0573146, curvature_1_m: -109.045, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 230.0, speed_m_s: 0.0542001, curvature_1_m: -108.627, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 240.0, speed_m_s: 0.0506334, curvature_1_m: -107.628, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0472868, curvature_1_m: -105.753, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0526594, curvature_1_m: 106.842, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -240.0, speed_m_s: 0.0562594, curvature_1_m: 108.359, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -230.0, speed_m_s: 0.0599665, curvature_1_m: 109.131, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -220.0, speed_m_s: 0.0630491, curvature_1_m: 109.429, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -210.0, speed_m_s: 0.0650781, curvature_1_m: 109.633, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0660699, curvature_1_m: 109.802, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -190.0, speed_m_s: 0.06611, curvature_1_m: 109.914, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -180.0, speed_m_s: 0.0652983, curvature_1_m: 109.932, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -170.0, speed_m_s: 0.0637565, curvature_1_m: 109.808, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -160.0, speed_m_s: 0.06163, curvature_1_m: 109.481, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0590815, curvature_1_m: 108.875, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -140.0, speed_m_s: 0.0562795, curvature_1_m: 107.89, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -130.0, speed_m_s: 0.0533915, curvature_1_m: 106.39, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -120.0, speed_m_s: 0.0477693, curvature_1_m: 67.0515, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -110.0, speed_m_s: 0.0443493, curvature_1_m: 57.0629, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0388727, curvature_1_m: 44.4972, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -90.0, speed_m_s: 0.0386236, curvature_1_m: 41.7932, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -80.0, speed_m_s: 0.0384616, curvature_1_m: 38.3246, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -70.0, speed_m_s: 0.0384592, curvature_1_m: 34.1735, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -60.0, speed_m_s: 0.0383793, curvature_1_m: 30.0398, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.0384117, curvature_1_m: 25.5958, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -40.0, speed_m_s: 0.0351348, curvature_1_m: 11.4909, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -30.0, speed_m_s: 0.0349143, curvature_1_m: 8.91587, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -20.0, speed_m_s: 0.034759, curvature_1_m: 6.07818, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -10.0, speed_m_s: 0.0346619, curvature_1_m: 3.07503, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.034621, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 10.0, speed_m_s: 0.0346619, curvature_1_m: -3.07503, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 20.0, speed_m_s: 0.034759, curvature_1_m: -6.07818, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 30.0, speed_m_s: 0.0349143, curvature_1_m: -8.91587, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 40.0, speed_m_s: 0.0351348, curvature_1_m: -11.4909, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.0384117, curvature_1_m: -25.5958, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 60.0, speed_m_s: 0.0383793, curvature_1_m: -30.0398, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 70.0, speed_m_s: 0.0384592, curvature_1_m: -34.1735, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 80.0, speed_m_s: 0.0384616, curvature_1_m: -38.3246, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 90.0, speed_m_s: 0.0386236, curvature_1_m: -41.7932, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0388727, curvature_1_m: -44.4972, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 110.0, speed_m_s: 0.0443493, curvature_1_m: -57.0629, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 120.0, speed_m_s: 0.0477693, curvature_1_m: -67.0515, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 130.0, speed_m_s: 0.0533915, curvature_1_m: -106.39, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 140.0, speed_m_s: 0.0562795, curvature_1_m: -107.89, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0590815, curvature_1_m: -108.875, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 160.0, speed_m_s: 0.06163, curvature_1_m: -109.481, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 170.0, speed_m_s: 0.0637565, curvature_1_m: -109.808, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 180.0, speed_m_s: 0.0652983, curvature_1_m: -109.932, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 190.0, speed_m_s: 0.06611, curvature_1_m: -109.914, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0660699, curvature_1_m: -109.802, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 210.0, speed_m_s: 0.0650781, curvature_1_m: -109.633, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 220.0, speed_m_s: 0.0630491, curvature_1_m: -109.429, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 230.0, speed_m_s: 0.0599665, curvature_1_m: -109.131, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 240.0, speed_m_s: 0.0562594, curvature_1_m: -108.359, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0526594, curvature_1_m: -106.842, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0579084, curvature_1_m: 107.559, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -240.0, speed_m_s: 0.0617491, curvature_1_m: 108.782, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -230.0, speed_m_s: 0.0655615, curvature_1_m: 109.402, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -220.0, speed_m_s: 0.0686213, curvature_1_m: 109.614, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -210.0, speed_m_s: 0.0705749, curvature_1_m: 109.737, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0714664, curvature_1_m: 109.814, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -190.0, speed_m_s: 0.0713894, curvature_1_m: 109.82, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -180.0, speed_m_s: 0.0704499, curvature_1_m: 109.712, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -170.0, speed_m_s: 0.068776, curvature_1_m: 109.438, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -160.0, speed_m_s: 0.0665195, curvature_1_m: 108.931, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0638497, curvature_1_m: 108.105, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -140.0, speed_m_s: 0.0609425, curvature_1_m: 106.853, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -130.0, speed_m_s: 0.0579694, curvature_1_m: 105.04, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -120.0, speed_m_s: 0.0551192, curvature_1_m: 102.461, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -110.0, speed_m_s: 0.0503843, curvature_1_m: 53.5823, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0500949, curvature_1_m: 50.3777, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -90.0, speed_m_s: 0.0429271, curvature_1_m: 37.5635, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -80.0, speed_m_s: 0.0430761, curvature_1_m: 34.0097, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -70.0, speed_m_s: 0.0432198, curvature_1_m: 30.3208, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -60.0, speed_m_s: 0.0434423, curvature_1_m: 26.4871, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.0437836, curvature_1_m: 22.2852, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -40.0, speed_m_s: 0.0443111, curvature_1_m: 17.6535, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -30.0, speed_m_s: 0.044757, curvature_1_m: 13.3183, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -20.0, speed_m_s: 0.0451928, curvature_1_m: 8.90876, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -10.0, speed_m_s: 0.0382734, curvature_1_m: 2.40206, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.0382248, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 10.0, speed_m_s: 0.0382734, curvature_1_m: -2.40206, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 20.0, speed_m_s: 0.0451928, curvature_1_m: -8.90876, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 30.0, speed_m_s: 0.044757, curvature_1_m: -13.3183, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 40.0, speed_m_s: 0.0443111, curvature_1_m: -17.6535, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.0437836, curvature_1_m: -22.2852, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 60.0, speed_m_s: 0.0434423, curvature_1_m: -26.4871, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 70.0, speed_m_s: 0.0432198, curvature_1_m: -30.3208, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 80.0, speed_m_s: 0.0430761, curvature_1_m: -34.0097, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 90.0, speed_m_s: 0.0429271, curvature_1_m: -37.5635, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0500949, curvature_1_m: -50.3777, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 110.0, speed_m_s: 0.0503843, curvature_1_m: -53.5823, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 120.0, speed_m_s: 0.0551192, curvature_1_m: -102.461, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 130.0, speed_m_s: 0.0579694, curvature_1_m: -105.04, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 140.0, speed_m_s: 0.0609425, curvature_1_m: -106.853, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0638497, curvature_1_m: -108.105, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 160.0, speed_m_s: 0.0665195, curvature_1_m: -108.931, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 170.0, speed_m_s: 0.068776, curvature_1_m: -109.438, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 180.0, speed_m_s: 0.0704499, curvature_1_m: -109.712, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 190.0, speed_m_s: 0.0713894, curvature_1_m: -109.82, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0714664, curvature_1_m: -109.814, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 210.0, speed_m_s: 0.0705749, curvature_1_m: -109.737, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 220.0, speed_m_s: 0.0686213, curvature_1_m: -109.614, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 230.0, speed_m_s: 0.0655615, curvature_1_m: -109.402, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 240.0, speed_m_s: 0.0617491, curvature_1_m: -108.782, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0579084, curvature_1_m: -107.559, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0629784, curvature_1_m: 108.037, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -240.0, speed_m_s: 0.0670542, curvature_1_m: 108.999, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -230.0, speed_m_s: 0.0709561, curvature_1_m: 109.514, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -220.0, speed_m_s: 0.0740123, curvature_1_m: 109.654, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -210.0, speed_m_s: 0.0759201, curvature_1_m: 109.701, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0767427, curvature_1_m: 109.689, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -190.0, speed_m_s: 0.0765812, curvature_1_m: 109.591, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -180.0, speed_m_s: 0.0755472, curvature_1_m: 109.36, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -170.0, speed_m_s: 0.0737749, curvature_1_m: 108.938, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -160.0, speed_m_s: 0.0714225, curvature_1_m: 108.25, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.068666, curvature_1_m: 107.205, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -140.0, speed_m_s: 0.065686, curvature_1_m: 105.691, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -130.0, speed_m_s: 0.0626611, curvature_1_m: 103.571, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -120.0, speed_m_s: 0.059778, curvature_1_m: 100.658, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -110.0, speed_m_s: 0.0600443, curvature_1_m: 57.8731, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.056882, curvature_1_m: 47.0036, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -90.0, speed_m_s: 0.0569599, curvature_1_m: 43.0034, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -80.0, speed_m_s: 0.0491665, curvature_1_m: 30.4637, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -70.0, speed_m_s: 0.0494818, curvature_1_m: 27.1114, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -60.0, speed_m_s: 0.0498649, curvature_1_m: 23.4011, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.0503854, curvature_1_m: 19.3329, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -40.0, speed_m_s: 0.0509022, curvature_1_m: 15.466, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -30.0, speed_m_s: 0.0513567, curvature_1_m: 11.7198, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -20.0, speed_m_s: 0.0517875, curvature_1_m: 7.88535, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -10.0, speed_m_s: 0.0521148, curvature_1_m: 3.99159, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.0522205, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 10.0, speed_m_s: 0.0521148, curvature_1_m: -3.99159, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 20.0, speed_m_s: 0.0517875, curvature_1_m: -7.88535, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 30.0, speed_m_s: 0.0513567, curvature_1_m: -11.7198, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 40.0, speed_m_s: 0.0509022, curvature_1_m: -15.466, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.0503854, curvature_1_m: -19.3329, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 60.0, speed_m_s: 0.0498649, curvature_1_m: -23.4011, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 70.0, speed_m_s: 0.0494818, curvature_1_m: -27.1114, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 80.0, speed_m_s: 0.0491665, curvature_1_m: -30.4637, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 90.0, speed_m_s: 0.0569599, curvature_1_m: -43.0034, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.056882, curvature_1_m: -47.0036, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 110.0, speed_m_s: 0.0600443, curvature_1_m: -57.8731, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 120.0, speed_m_s: 0.059778, curvature_1_m: -100.658, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 130.0, speed_m_s: 0.0626611, curvature_1_m: -103.571, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 140.0, speed_m_s: 0.065686, curvature_1_m: -105.691, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.068666, curvature_1_m: -107.205, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 160.0, speed_m_s: 0.0714225, curvature_1_m: -108.25, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 170.0, speed_m_s: 0.0737749, curvature_1_m: -108.938, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 180.0, speed_m_s: 0.0755472, curvature_1_m: -109.36, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 190.0, speed_m_s: 0.0765812, curvature_1_m: -109.591, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0767427, curvature_1_m: -109.689, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 210.0, speed_m_s: 0.0759201, curvature_1_m: -109.701, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 220.0, speed_m_s: 0.0740123, curvature_1_m: -109.654, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 230.0, speed_m_s: 0.0709561, curvature_1_m: -109.514, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 240.0, speed_m_s: 0.0670542, curvature_1_m: -108.999, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0629784, curvature_1_m: -108.037, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0678552, curvature_1_m: 108.314, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -240.0, speed_m_s: 0.0721427, curvature_1_m: 109.069, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -230.0, speed_m_s: 0.0761282, curvature_1_m: 109.507, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -220.0, speed_m_s: 0.0792052, curvature_1_m: 109.582, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -210.0, speed_m_s: 0.0810976, curvature_1_m: 109.553, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0818823, curvature_1_m: 109.454, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -190.0, speed_m_s: 0.0816676, curvature_1_m: 109.251, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -180.0, speed_m_s: 0.0805725, curvature_1_m: 108.896, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -170.0, speed_m_s: 0.0787359, curvature_1_m: 108.324, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -160.0, speed_m_s: 0.0763216, curvature_1_m: 107.456, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.073512, curvature_1_m: 106.194, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -140.0, speed_m_s: 0.0704947, curvature_1_m: 104.421, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -130.0, speed_m_s: 0.0674532, curvature_1_m: 102.0, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -120.0, speed_m_s: 0.0645709, curvature_1_m: 98.7638, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -110.0, speed_m_s: 0.0620717, curvature_1_m: 94.4739, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.0663764, curvature_1_m: 53.0962, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -90.0, speed_m_s: 0.0646282, curvature_1_m: 39.9113, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -80.0, speed_m_s: 0.0649593, curvature_1_m: 35.6906, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -70.0, speed_m_s: 0.0559822, curvature_1_m: 24.2525, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -60.0, speed_m_s: 0.0565864, curvature_1_m: 20.655, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.0572431, curvature_1_m: 17.0208, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -40.0, speed_m_s: 0.0577164, curvature_1_m: 13.8143, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -30.0, speed_m_s: 0.0581913, curvature_1_m: 10.4852, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -20.0, speed_m_s: 0.0586123, curvature_1_m: 7.06881, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -10.0, speed_m_s: 0.0588901, curvature_1_m: 3.56347, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.058985, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 10.0, speed_m_s: 0.0588901, curvature_1_m: -3.56347, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 20.0, speed_m_s: 0.0586123, curvature_1_m: -7.06881, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 30.0, speed_m_s: 0.0581913, curvature_1_m: -10.4852, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 40.0, speed_m_s: 0.0577164, curvature_1_m: -13.8143, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.0572431, curvature_1_m: -17.0208, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 60.0, speed_m_s: 0.0565864, curvature_1_m: -20.655, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 70.0, speed_m_s: 0.0559822, curvature_1_m: -24.2525, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 80.0, speed_m_s: 0.0649593, curvature_1_m: -35.6906, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 90.0, speed_m_s: 0.0646282, curvature_1_m: -39.9113, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.0663764, curvature_1_m: -53.0962, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 110.0, speed_m_s: 0.0620717, curvature_1_m: -94.4739, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 120.0, speed_m_s: 0.0645709, curvature_1_m: -98.7638, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 130.0, speed_m_s: 0.0674532, curvature_1_m: -102.0, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 140.0, speed_m_s: 0.0704947, curvature_1_m: -104.421, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.073512, curvature_1_m: -106.194, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 160.0, speed_m_s: 0.0763216, curvature_1_m: -107.456, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 170.0, speed_m_s: 0.0787359, curvature_1_m: -108.324, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 180.0, speed_m_s: 0.0805725, curvature_1_m: -108.896, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 190.0, speed_m_s: 0.0816676, curvature_1_m: -109.251, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0818823, curvature_1_m: -109.454, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 210.0, speed_m_s: 0.0810976, curvature_1_m: -109.553, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 220.0, speed_m_s: 0.0792052, curvature_1_m: -109.582, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 230.0, speed_m_s: 0.0761282, curvature_1_m: -109.507, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 240.0, speed_m_s: 0.0721427, curvature_1_m: -109.069, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0678552, curvature_1_m: -108.314, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0725322, curvature_1_m: 108.418, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -240.0, speed_m_s: 0.0769937, curvature_1_m: 109.025, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -230.0, speed_m_s: 0.0810606, curvature_1_m: 109.406, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -220.0, speed_m_s: 0.0841846, curvature_1_m: 109.417, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -210.0, speed_m_s: 0.0860918, curvature_1_m: 109.313, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0868685, curvature_1_m: 109.124, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -190.0, speed_m_s: 0.0866323, curvature_1_m: 108.816, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -180.0, speed_m_s: 0.085508, curvature_1_m: 108.335, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -170.0, speed_m_s: 0.0836408, curvature_1_m: 107.612, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -160.0, speed_m_s: 0.0812, curvature_1_m: 106.561, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0783729, curvature_1_m: 105.081, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -140.0, speed_m_s: 0.0753536, curvature_1_m: 103.052, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -130.0, speed_m_s: 0.0723314, curvature_1_m: 100.339, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -120.0, speed_m_s: 0.0694897, curvature_1_m: 96.7864, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -110.0, speed_m_s: 0.0670375, curvature_1_m: 92.2026, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.0651866, curvature_1_m: 86.395, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -90.0, speed_m_s: 0.0734091, curvature_1_m: 47.5516, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -80.0, speed_m_s: 0.072768, curvature_1_m: 33.912, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -70.0, speed_m_s: 0.0730492, curvature_1_m: 29.8387, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -60.0, speed_m_s: 0.0681997, curvature_1_m: 23.2278, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.0642461, curvature_1_m: 15.3933, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -40.0, speed_m_s: 0.0647536, curvature_1_m: 12.4953, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -30.0, speed_m_s: 0.0652312, curvature_1_m: 9.49263, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -20.0, speed_m_s: 0.0656195, curvature_1_m: 6.39345, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -10.0, speed_m_s: 0.0658637, curvature_1_m: 3.21029, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.0659536, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 10.0, speed_m_s: 0.0658637, curvature_1_m: -3.21029, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 20.0, speed_m_s: 0.0656195, curvature_1_m: -6.39345, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 30.0, speed_m_s: 0.0652312, curvature_1_m: -9.49263, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 40.0, speed_m_s: 0.0647536, curvature_1_m: -12.4953, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.0642461, curvature_1_m: -15.3933, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 60.0, speed_m_s: 0.0681997, curvature_1_m: -23.2278, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 70.0, speed_m_s: 0.0730492, curvature_1_m: -29.8387, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 80.0, speed_m_s: 0.072768, curvature_1_m: -33.912, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 90.0, speed_m_s: 0.0734091, curvature_1_m: -47.5516, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.0651866, curvature_1_m: -86.395, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 110.0, speed_m_s: 0.0670375, curvature_1_m: -92.2026, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 120.0, speed_m_s: 0.0694897, curvature_1_m: -96.7864, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 130.0, speed_m_s: 0.0723314, curvature_1_m: -100.339, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 140.0, speed_m_s: 0.0753536, curvature_1_m: -103.052, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0783729, curvature_1_m: -105.081, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 160.0, speed_m_s: 0.0812, curvature_1_m: -106.561, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 170.0, speed_m_s: 0.0836408, curvature_1_m: -107.612, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 180.0, speed_m_s: 0.085508, curvature_1_m: -108.335, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 190.0, speed_m_s: 0.0866323, curvature_1_m: -108.816, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0868685, curvature_1_m: -109.124, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 210.0, speed_m_s: 0.0860918, curvature_1_m: -109.313, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 220.0, speed_m_s: 0.0841846, curvature_1_m: -109.417, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 230.0, speed_m_s: 0.0810606, curvature_1_m: -109.406, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 240.0, speed_m_s: 0.0769937, curvature_1_m: -109.025, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0725322, curvature_1_m: -108.418, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.076998, curvature_1_m: 108.375, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -240.0, speed_m_s: 0.0815943, curvature_1_m: 108.883, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -230.0, speed_m_s: 0.0857379, curvature_1_m: 109.226, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -220.0, speed_m_s: 0.0889357, curvature_1_m: 109.174, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -210.0, speed_m_s: 0.0908876, curvature_1_m: 108.991, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.091686, curvature_1_m: 108.71, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -190.0, speed_m_s: 0.0914583, curvature_1_m: 108.294, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -180.0, speed_m_s: 0.0903364, curvature_1_m: 107.684, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -170.0, speed_m_s: 0.0884719, curvature_1_m: 106.806, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -160.0, speed_m_s: 0.0860399, curvature_1_m: 105.572, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0832325, curvature_1_m: 103.873, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -140.0, speed_m_s: 0.0802489, curvature_1_m: 101.59, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -130.0, speed_m_s: 0.0772829, curvature_1_m: 98.5904, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -120.0, speed_m_s: 0.0745206, curvature_1_m: 94.7342, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -110.0, speed_m_s: 0.0721597, curvature_1_m: 89.8637, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.0704122, curvature_1_m: 83.8257, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -90.0, speed_m_s: 0.069407, curvature_1_m: 76.5892, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -80.0, speed_m_s: 0.082154, curvature_1_m: 43.4024, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -70.0, speed_m_s: 0.0811521, curvature_1_m: 28.8485, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -60.0, speed_m_s: 0.0821889, curvature_1_m: 24.1408, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.0831712, curvature_1_m: 19.7907, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -40.0, speed_m_s: 0.0842947, curvature_1_m: 15.6796, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -30.0, speed_m_s: 0.0788009, curvature_1_m: 10.6798, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -20.0, speed_m_s: 0.0728619, curvature_1_m: 5.83951, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -10.0, speed_m_s: 0.0731084, curvature_1_m: 2.92344, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.0732033, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 10.0, speed_m_s: 0.0731084, curvature_1_m: -2.92344, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 20.0, speed_m_s: 0.0728619, curvature_1_m: -5.83951, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 30.0, speed_m_s: 0.0788009, curvature_1_m: -10.6798, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 40.0, speed_m_s: 0.0842947, curvature_1_m: -15.6796, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.0831712, curvature_1_m: -19.7907, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 60.0, speed_m_s: 0.0821889, curvature_1_m: -24.1408, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 70.0, speed_m_s: 0.0811521, curvature_1_m: -28.8485, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 80.0, speed_m_s: 0.082154, curvature_1_m: -43.4024, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 90.0, speed_m_s: 0.069407, curvature_1_m: -76.5892, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.0704122, curvature_1_m: -83.8257, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 110.0, speed_m_s: 0.0721597, curvature_1_m: -89.8637, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 120.0, speed_m_s: 0.0745206, curvature_1_m: -94.7342, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 130.0, speed_m_s: 0.0772829, curvature_1_m: -98.5904, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 140.0, speed_m_s: 0.0802489, curvature_1_m: -101.59, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0832325, curvature_1_m: -103.873, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 160.0, speed_m_s: 0.0860399, curvature_1_m: -105.572, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 170.0, speed_m_s: 0.0884719, curvature_1_m: -106.806, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 180.0, speed_m_s: 0.0903364, curvature_1_m: -107.684, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 190.0, speed_m_s: 0.0914583, curvature_1_m: -108.294, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.091686, curvature_1_m: -108.71, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 210.0, speed_m_s: 0.0908876, curvature_1_m: -108.991, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 220.0, speed_m_s: 0.0889357, curvature_1_m: -109.174, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 230.0, speed_m_s: 0.0857379, curvature_1_m: -109.226, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 240.0, speed_m_s: 0.0815943, curvature_1_m: -108.883, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.076998, curvature_1_m: -108.375, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 7.68959, speed_m_s: 0.000705791}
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
    - [94.98100311640191, 94.98100311640191, 90.9856087626184, 56.88411532503538, 56.88411532503538, 56.88411532503538, 56.88411532503538,
      56.88411532503538, 56.88411532503538, 56.88411532503538, 56.88411532503538, 56.88411532503538, 56.88411532503538, 56.88411532503538,
      56.88411532503538, 56.88411532503538, 56.88411532503538, 56.88411532503538, 39.07895469941795, 38.61017593218699, 38.61017593218699,
      38.61017593218699, 38.61017593218699, 38.61017593218699, 11.388193889402089, -4.760636329592671e-13, -11.388193889401585,
      -38.61017593218702, -38.61017593218702, -38.61017593218702, -38.61017593218702, -38.61017593218702, -39.07895469941815,
      -56.88411532503895, -56.88411532503895, -56.88411532503895, -56.88411532503895, -56.88411532503895, -56.88411532503895,
      -56.88411532503895, -56.88411532503895, -56.88411532503895, -56.88411532503895, -56.88411532503895, -56.88411532503895,
      -56.88411532503895, -56.88411532503895, -56.88411532503895, -90.98560876261844, -94.9810031164019, -94.9810031164019]
    - [62.27372930552957, 62.27372930552957, 62.27372930552957, 62.27372930552957, 62.27372930552957, 62.27372930552957, 62.27372930552957,
      62.27372930552957, 62.27372930552957, 62.27372930552957, 62.27372930552957, 62.27372930552957, 62.27372930552957, 62.27372930552957,
      62.27372930552957, 62.27372930552957, 62.27372930552957, 48.10836827582007, 39.94785688809539, 39.94785688809539, 37.916847808131976,
      37.916847808131976, 37.916847808131976, 17.37114995062715, 3.2948630162074153, -4.263256414560601e-14, -3.29486301620544,
      -17.37114995062546, -37.916847808131465, -37.916847808131465, -37.916847808131465, -39.94785688809485, -39.94785688809485,
      -48.108368275820666, -62.27372930553021, -62.27372930553021, -62.27372930553021, -62.27372930553021, -62.27372930553021,
      -62.27372930553021, -62.27372930553021, -62.27372930553021, -62.27372930553021, -62.27372930553021, -62.27372930553021,
      -62.27372930553021, -62.27372930553021, -62.27372930553021, -62.27372930553021, -62.27372930553021, -62.27372930553021]
    - [68.27236666889263, 68.27236666889263, 68.27236666889263, 68.27236666889263, 68.27236666889263, 68.27236666889263, 68.27236666889263,
      68.27236666889263, 68.27236666889263, 68.27236666889263, 68.27236666889263, 68.27236666889263, 68.27236666889263, 68.27236666889263,
      68.27236666889263, 68.27236666889263, 68.27236666889263, 49.55382226613092, 42.74694266522482, 42.74694266522482, 38.51515651828396,
      38.136602592044696, 38.136602592044696, 22.5578167344638, 10.459668025727225, -8.526512829121202e-14, -10.459668025727808,
      -22.557816734462577, -38.13660259204447, -38.13660259204447, -38.51515651828409, -42.74694266522477, -42.74694266522477,
      -49.553822266130666, -68.27236666889273, -68.27236666889273, -68.27236666889273, -68.27236666889273, -68.27236666889273,
      -68.27236666889273, -68.27236666889273, -68.27236666889273, -68.27236666889273, -68.27236666889273, -68.27236666889273,
      -68.27236666889273, -68.27236666889273, -68.27236666889273, -68.27236666889273, -68.27236666889273, -68.27236666889273]
    - [81.06688424139344, 81.06688424139344, 81.06688424139344, 81.06688424139344, 81.06688424139344, 81.06688424139344, 81.06688424139344,
      81.06688424139344, 81.06688424139344, 81.06688424139344, 81.06688424139344, 81.06688424139344, 81.06688424139344, 81.06688424139344,
      81.06688424139344, 78.67194535350565, 64.93928121050142, 52.016838309151154, 51.199196119086906, 49.07880559314357,
      44.84085522784251, 36.76697723026097, 30.82710411277359, 28.78578020859102, 17.269450408721823, -5.471179065352771e-13,
      -17.269450408722463, -28.785780208591866, -30.827104112774286, -36.76697723026122, -44.8408552278429, -49.078805593144025,
      -51.19919611908712, -52.01683830915154, -64.93928121050226, -78.67194535350603, -81.06688424139368, -81.06688424139368,
      -81.06688424139368, -81.06688424139368, -81.06688424139368, -81.06688424139368, -81.06688424139368, -81.06688424139368,
      -81.06688424139368, -81.06688424139368, -81.06688424139368, -81.06688424139368, -81.06688424139368, -81.06688424139368,
      -81.06688424139368]
    - [93.15818837680249, 93.15818837680249, 93.15818837680249, 93.15818837680249, 93.15818837680249, 93.15818837680249, 93.15818837680249,
      93.15818837680249, 93.15818837680249, 93.15818837680249, 93.15818837680249, 93.15818837680249, 93.15818837680249, 93.15818837680249,
      76.20952242091505, 70.79209299776846, 51.3465240584297, 51.3465240584297, 51.3465240584297, 51.3465240584297, 47.40538828666096,
      44.50309459301892, 31.01279069844066, 23.71706754584043, 11.395007994686571, 2.1316282072803006e-13, -11.395007994686353,
      -23.71706754584016, -31.01279069843995, -44.5030945930187, -47.405388286660305, -51.346524058429324, -51.346524058429324,
      -51.346524058429324, -51.346524058429324, -70.79209299776835, -76.20952242091475, -93.1581883768025, -93.1581883768025,
      -93.1581883768025, -93.1581883768025, -93.1581883768025, -93.1581883768025, -93.1581883768025, -93.1581883768025, -93.1581883768025,
      -93.1581883768025, -93.1581883768025, -93.1581883768025, -93.1581883768025, -93.1581883768025]
    - [101.03380356102548, 101.03380356102548, 101.03380356102548, 101.03380356102548, 101.03380356102548, 101.03380356102548,
      101.03380356102548, 101.03380356102548, 101.03380356102548, 101.03380356102548, 101.03380356102548, 101.03380356102548,
      101.03380356102548, 96.47886521694863, 64.19971129120344, 64.19971129120344, 48.596083736079564, 48.596083736079564,
      48.596083736079564, 48.596083736079564, 46.146456043673425, 41.46983992918801, 37.43547328029058, 28.437158854988468,
      13.591366925166653, 6.039613253960852e-14, -13.591366925166643, -28.437158854988482, -37.4354732802908, -41.46983992918818,
      -46.14645604367371, -48.596083736079585, -48.596083736079585, -48.596083736079585, -48.596083736079585, -64.19971129120353,
      -64.19971129120353, -96.47886521694835, -101.03380356102562, -101.03380356102562, -101.03380356102562, -101.03380356102562,
      -101.03380356102562, -101.03380356102562, -101.03380356102562, -101.03380356102562, -101.03380356102562, -101.03380356102562,
      -101.03380356102562, -101.03380356102562, -101.03380356102562]
    - [105.35646397794724, 105.35646397794724, 105.35646397794724, 105.35646397794724, 105.35646397794724, 105.35646397794724,
      105.35646397794724, 105.35646397794724, 105.35646397794724, 105.35646397794724, 105.35646397794724, 105.35646397794724,
      105.35646397794724, 88.61369224907622, 63.807094341629835, 63.807094341629835, 51.125332522384014, 44.10601064126418,
      44.10601064126418, 44.10601064126418, 41.259531434614104, 37.06001315477966, 29.929446888458166, 20.229508487378695,
      10.293890741229774, -3.339550858072471e-13, -10.293890741229568, -20.229508487378794, -29.929446888458017, -37.06001315477968,
      -41.25953143461385, -44.106010641264376, -44.106010641264376, -44.106010641264376, -51.12533252238375, -63.807094341629856,
      -63.807094341629856, -88.61369224907654, -105.35646397794744, -105.35646397794744, -105.35646397794744, -105.35646397794744,
      -105.35646397794744, -105.35646397794744, -105.35646397794744, -105.35646397794744, -105.35646397794744, -105.35646397794744,
      -105.35646397794744, -105.35646397794744, -105.35646397794744]
    - [107.15894194363783, 107.15894194363783, 107.15894194363783, 107.15894194363783, 107.15894194363783, 107.15894194363783,
      107.15894194363783, 107.15894194363783, 107.15894194363783, 107.15894194363783, 107.15894194363783, 107.15894194363783,
      107.15894194363783, 78.80746142395927, 61.45296098173605, 61.45296098173605, 61.45296098173605, 39.06426929487282, 39.06426929487282,
      39.06426929487282, 35.90058395154626, 31.31489094042, 25.175104365785145, 17.61713071979512, 9.06177828822252, -8.526512829121202e-14,
      -9.061778288223039, -17.617130719795426, -25.17510436578584, -31.31489094042051, -35.90058395154686, -39.06426929487328,
      -39.06426929487328, -39.06426929487328, -61.452960981736375, -61.452960981736375, -61.452960981736375, -78.80746142395958,
      -107.15894194363784, -107.15894194363784, -107.15894194363784, -107.15894194363784, -107.15894194363784, -107.15894194363784,
      -107.15894194363784, -107.15894194363784, -107.15894194363784, -107.15894194363784, -107.15894194363784, -107.15894194363784,
      -107.15894194363784]
    - [108.5564678713813, 108.5564678713813, 108.5564678713813, 108.5564678713813, 108.5564678713813, 108.5564678713813, 108.5564678713813,
      108.5564678713813, 108.5564678713813, 108.5564678713813, 108.5564678713813, 108.5564678713813, 108.5564678713813, 74.88450647641554,
      58.21958479512303, 56.809184796043176, 56.809184796043176, 42.80089558613828, 31.773716504234827, 31.773716504234827,
      31.177111860966633, 24.360233994057907, 19.062894353644893, 13.225895593882491, 6.651971758226132, 1.9895196601282805e-13,
      -6.651971758226139, -13.225895593882285, -19.06289435364495, -24.360233994057694, -31.177111860966768, -31.773716504234848,
      -31.773716504234848, -42.80089558613849, -56.809184796043226, -56.809184796043226, -58.21958479512321, -74.88450647641557,
      -108.55646787138141, -108.55646787138141, -108.55646787138141, -108.55646787138141, -108.55646787138141, -108.55646787138141,
      -108.55646787138141, -108.55646787138141, -108.55646787138141, -108.55646787138141, -108.55646787138141, -108.55646787138141,
      -108.55646787138141]
    - [109.2710878339195, 109.2710878339195, 109.2710878339195, 109.2710878339195, 109.2710878339195, 109.2710878339195, 109.2710878339195,
      109.2710878339195, 109.2710878339195, 109.2710878339195, 109.2710878339195, 109.2710878339195, 109.2710878339195, 76.45795282468683,
      51.12956450376918, 50.979551704319654, 50.979551704319654, 50.979551704319654, 34.83350439615585, 22.910964502422964,
      20.004136213961864, 19.407614873053575, 15.706327741617272, 10.196795293560378, 4.986323253493005, -5.329070518200751e-13,
      -4.9863232534944615, -10.19679529356128, -15.706327741618097, -19.407614873054463, -20.004136213963072, -22.910964502423646,
      -34.83350439615571, -50.979551704320194, -50.979551704320194, -50.979551704320194, -51.12956450376959, -76.45795282468742,
      -109.27108783392002, -109.27108783392002, -109.27108783392002, -109.27108783392002, -109.27108783392002, -109.27108783392002,
      -109.27108783392002, -109.27108783392002, -109.27108783392002, -109.27108783392002, -109.27108783392002, -109.27108783392002,
      -109.27108783392002]
    - [109.37613602499763, 109.37613602499763, 109.37613602499763, 109.37613602499763, 109.37613602499763, 109.37613602499763,
      109.37613602499763, 109.37613602499763, 109.37613602499763, 109.37613602499763, 109.37613602499763, 109.37613602499763,
      109.37613602499763, 88.05062294994396, 57.726186603671536, 50.62936854845153, 43.633561037300574, 43.633561037300574,
      42.193345747312485, 28.157775531097315, 17.186112964996866, 11.340004911160634, 8.980679126021933, 6.540522942905163,
      4.111270427212979, 3.765876499528531e-13, -4.111270427211906, -6.540522942904289, -8.980679126021556, -11.340004911160392,
      -17.18611296499595, -28.157775531095943, -42.193345747311675, -43.63356103730026, -43.63356103730026, -50.62936854845082,
      -57.72618660367012, -88.05062294994246, -109.37613602499636, -109.37613602499636, -109.37613602499636, -109.37613602499636,
      -109.37613602499636, -109.37613602499636, -109.37613602499636, -109.37613602499636, -109.37613602499636, -109.37613602499636,
      -109.37613602499636, -109.37613602499636, -109.37613602499636]
    - [109.33725615029012, 109.33725615029012, 109.33725615029012, 109.33725615029012, 109.33725615029012, 109.33725615029012,
      109.33725615029012, 109.33725615029012, 109.33725615029012, 109.33725615029012, 109.33725615029012, 108.40383454438664,
      108.40383454438664, 103.56885300254577, 64.99447203102287, 44.602814659608356, 40.39599126081063, 36.41407347692121,
      33.44868922910953, 32.14709981069664, 29.68381501576166, 16.03133818532372, 10.05276446162533, 7.567117331755064, 1.5208132465680606,
      -4.050093593832571e-13, -1.5208132465695599, -7.567117331756307, -10.052764461626523, -16.031338185324543, -29.683815015763315,
      -32.14709981069815, -33.44868922911108, -36.414073476922255, -40.39599126081178, -44.60281465960925, -64.99447203102407,
      -103.5688530025472, -108.40383454438773, -108.40383454438773, -109.33725615029067, -109.33725615029067, -109.33725615029067,
      -109.33725615029067, -109.33725615029067, -109.33725615029067, -109.33725615029067, -109.33725615029067, -109.33725615029067,
      -109.33725615029067, -109.33725615029067]
    - [109.37621128353761, 109.37621128353761, 109.37621128353761, 109.37621128353761, 109.37621128353761, 109.37621128353761,
      109.37621128353761, 109.37621128353761, 109.37621128353761, 109.37621128353761, 108.47983834271464, 106.31449976587608,
      106.31449976587608, 106.31449976587608, 77.91941429842714, 43.058627555504344, 42.36854966572291, 32.023291238790655,
      28.347276652040726, 25.466319055969677, 20.287195626854043, 18.38431933626986, 15.519297406693163, 10.736912612536251,
      3.1235445716575683, 1.8474111129762605e-13, -3.123544571656936, -10.7369126125366, -15.5192974066927, -18.384319336270124,
      -20.287195626853574, -25.466319055969322, -28.347276652040193, -32.02329123879019, -42.368549665722384, -43.058627555503165,
      -77.9194142984274, -106.31449976587513, -106.31449976587513, -106.31449976587513, -108.47983834271395, -109.37621128353695,
      -109.37621128353695, -109.37621128353695, -109.37621128353695, -109.37621128353695, -109.37621128353695, -109.37621128353695,
      -109.37621128353695, -109.37621128353695, -109.37621128353695]
    - [109.26740973414, 109.26740973414, 109.26740973414, 109.26740973414, 109.26740973414, 109.26740973414, 109.26740973414,
      109.26740973414, 109.2056499133677, 108.16574080136347, 107.41662870790712, 106.35053023474038, 102.84964927764074,
      102.84964927764074, 97.71290904032067, 58.54836323833495, 38.342721022874706, 36.121483955330426, 24.567595834084337,
      20.348358065493265, 18.418518772121153, 14.406404052007154, 9.823231118780477, 6.6628934636989285, 4.303434203192786,
      -4.121147867408581e-13, -4.303434203193227, -6.662893463698744, -9.823231118781003, -14.406404052006984, -18.41851877212178,
      -20.348358065493166, -24.567595834085047, -36.12148395533048, -38.34272102287508, -58.54836323833575, -97.71290904032065,
      -102.84964927764065, -102.84964927764065, -106.35053023474, -107.41662870790702, -108.16574080136276, -109.20564991336732,
      -109.26740973413942, -109.26740973413942, -109.26740973413942, -109.26740973413942, -109.26740973413942, -109.26740973413942,
      -109.26740973413942, -109.26740973413942]
    - [109.16898274076695, 109.16898274076695, 109.16898274076695, 109.16898274076695, 109.16898274076695, 109.16898274076695,
      109.16898274076695, 108.99594868207541, 108.23051543909672, 107.53650784284055, 106.21661232747641, 104.6593695026556,
      102.58338060022749, 98.5156192575532, 98.5156192575532, 87.9398045401626, 49.64458984537761, 32.3832122778954, 29.953951832621733,
      24.231683585440706, 14.847365555674635, 12.913640715084284, 10.878924832444461, 7.229718175233046, 3.3966524963364293,
      9.947598300641403e-14, -3.3966524963375946, -7.229718175234304, -10.878924832446437, -12.913640715085755, -14.847365555676056,
      -24.231683585442184, -29.953951832623204, -32.383212277896874, -49.644589845379045, -87.93980454016388, -98.51561925755429,
      -98.51561925755429, -102.58338060022851, -104.65936950265606, -106.21661232747786, -107.53650784284153, -108.23051543909719,
      -108.99594868207564, -109.16898274076758, -109.16898274076758, -109.16898274076758, -109.16898274076758, -109.16898274076758,
      -109.16898274076758, -109.16898274076758]
    - [109.00147655656362, 109.00147655656362, 109.00147655656362, 109.00147655656362, 109.00147655656362, 109.00147655656362,
      109.00147655656362, 108.34644309565965, 107.74023036587757, 106.94702948904539, 105.51674586415747, 103.57334984357254,
      101.45938889810782, 95.3317251531223, 95.3317251531223, 95.3317251531223, 67.86557430234733, 37.97872762917889, 33.65193082312905,
      29.440612668715673, 16.60172599994572, 11.920912818848663, 9.125521018024592, 5.820080654939794, 2.9445503672776496,
      -4.121147867408581e-13, -2.9445503672773228, -5.8200806549389625, -9.12552101802369, -11.920912818847839, -16.60172599994476,
      -29.440612668715254, -33.651930823127934, -37.97872762917793, -67.86557430234612, -95.33172515312174, -95.33172515312174,
      -95.33172515312174, -101.45938889810694, -103.5733498435724, -105.51674586415609, -106.94702948904467, -107.74023036587693,
      -108.34644309565988, -109.00147655656278, -109.00147655656278, -109.00147655656278, -109.00147655656278, -109.00147655656278,
      -109.00147655656278, -109.00147655656278]
    - [108.9315920725756, 108.9315920725756, 108.9315920725756, 108.9315920725756, 108.9315920725756, 108.9315920725756, 108.703948535928,
      108.17128711606469, 107.53459797128703, 106.47331573343835, 105.15695399235094, 102.9723510245991, 100.72573490109116,
      96.4294348180751, 93.36964152680295, 84.7768801108549, 84.7768801108549, 51.417201256706804, 27.599790654239783, 25.819734675062485,
      20.376924364613224, 16.636799029590236, 11.3944322703519, 5.681816281382318, 3.0882598247711073, 2.842170943040401e-14,
      -3.0882598247711357, -5.681816281382005, -11.39443227035185, -16.636799029590087, -20.37692436461313, -25.819734675062207,
      -27.599790654239527, -51.41720125670646, -84.77688011085462, -84.77688011085462, -93.36964152680271, -96.42943481807512,
      -100.72573490109056, -102.97235102459892, -105.15695399235089, -106.47331573343762, -107.5345979712869, -108.17128711606436,
      -108.7039485359273, -108.93159207257504, -108.93159207257504, -108.93159207257504, -108.93159207257504, -108.93159207257504,
      -108.93159207257504]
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
    - [0.0006709897975790944, 0.0006980187477642164, 0.0009887353035846307, 0.001579916155761076, 0.002333788894762722, 0.003130268959834844,
      0.003386353120455283, 0.004007257720478042, 0.00540104149649716, 0.00809664458626561, 0.011788942181490854, 0.013072977701836307,
      0.013324384955875658, 0.013445123247705696, 0.012848243657735958, 0.011781928516359508, 0.010538819404069248, 0.01150177240295679,
      0.012521025118950098, 0.011398894027684278, 0.009300819301047536, 0.008050705235622763, 0.006971136406757172, 0.005849191645497409,
      0.006504664159577761, 0.006347591262967342, 0.0065046641595777124, 0.005849191645497187, 0.006971136406757339, 0.00805070523562347,
      0.009300819301046714, 0.011398894027684958, 0.012521025118950202, 0.011501772402957574, 0.01053881940406924, 0.011781928516359647,
      0.012848243657735618, 0.01344512324770571, 0.013324384955875953, 0.01307297770183632, 0.011788942181491206, 0.008096644586265463,
      0.0054010414964972145, 0.004007257720478213, 0.0033863531204553496, 0.003130268959834899, 0.002333788894762572, 0.001579916155761042,
      0.0009887353035846207, 0.0006980187477643338, 0.0006709897975792304]
    - [0.0015008624485191246, 0.0021799486264580063, 0.0027910013625028875, 0.0028692510533066436, 0.002473201418751093, 0.0028552507486268273,
      0.0045577883349178765, 0.007179999549805933, 0.010203819231989295, 0.01257376244809313, 0.014043914111469852, 0.015076555934984543,
      0.015071149697526504, 0.01450897503174782, 0.01344683319575276, 0.012347773701452559, 0.01261677427875362, 0.01342854510020431,
      0.013065999687386096, 0.011934608608420105, 0.010010799433178797, 0.008355114329869772, 0.007372896501416884, 0.007877378339163946,
      0.00886732619620225, 0.00919433832323171, 0.00886732619620221, 0.007877378339164012, 0.0073728965014172795, 0.008355114329869752,
      0.010010799433178213, 0.011934608608419892, 0.013065999687385952, 0.013428545100204466, 0.012616774278753486, 0.012347773701452399,
      0.013446833195752536, 0.01450897503174791, 0.015071149697526582, 0.015076555934985048, 0.01404391411146907, 0.012573762448093244,
      0.010203819231989255, 0.007179999549805323, 0.004557788334917895, 0.00285525074862687, 0.0024732014187514467, 0.0028692510533063994,
      0.0027910013625027106, 0.0021799486264577595, 0.0015008624485193258]
    - [0.0031817316911786006, 0.003336007070622733, 0.003767117117653245, 0.00418550074734082, 0.004668000556460093, 0.0064197391410903,
      0.009597590794238187, 0.012749693087902591, 0.015579990934992797, 0.017252743478581092, 0.017545647165126133, 0.017865059584267647,
      0.01733303471118716, 0.016412695900471067, 0.01509698266632095, 0.014108108031028419, 0.014546410299919715, 0.014778965760285034,
      0.01367593860650733, 0.012679430204704288, 0.011315856222867394, 0.009548241704968884, 0.008317718656488868, 0.008637836958665327,
      0.009309283166525954, 0.009560001896206795, 0.009309283166526123, 0.00863783695866515, 0.008317718656488733, 0.009548241704968844,
      0.011315856222867357, 0.012679430204704255, 0.013675938606507329, 0.014778965760285203, 0.01454641029991981, 0.014108108031028528,
      0.015096982666321132, 0.01641269590047162, 0.01733303471118697, 0.017865059584267783, 0.017545647165125623, 0.01725274347858145,
      0.015579990934993076, 0.012749693087902622, 0.009597590794238515, 0.006419739141090739, 0.004668000556459917, 0.0041855007473402955,
      0.0037671171176527356, 0.0033360070706221403, 0.003181731691178343]
    - [0.005317994763668251, 0.005471935142101544, 0.006003213719455348, 0.007867396371940845, 0.010928655461850248, 0.014428382796471727,
      0.0178956667687599, 0.019944321500240843, 0.02120851959476513, 0.022034421324105057, 0.022042387754891857, 0.02157610559987891,
      0.0205757549679764, 0.019531154099179285, 0.018105522732982157, 0.017172796008854442, 0.016972555477561744, 0.01621514002323623,
      0.01453028259494132, 0.013427290910935469, 0.013020931675093418, 0.011810447644789859, 0.010518996178431828, 0.009581093782117987,
      0.009252482730453909, 0.009209919226583917, 0.009252482730453877, 0.009581093782118097, 0.010518996178431815, 0.011810447644789541,
      0.013020931675093045, 0.013427290910935358, 0.014530282594941482, 0.01621514002323609, 0.016972555477561553, 0.017172796008854425,
      0.018105522732982368, 0.01953115409917938, 0.02057575496797655, 0.021576105599878798, 0.022042387754891996, 0.02203442132410539,
      0.021208519594765253, 0.019944321500240773, 0.0178956667687599, 0.014428382796471325, 0.010928655461850144, 0.007867396371940475,
      0.006003213719455564, 0.0054719351421015135, 0.0053179947636678845]
    - [0.009023859109513237, 0.01118074254713225, 0.013256788293865918, 0.016336241263209508, 0.019647206602662667, 0.022113801758514615,
      0.02423117660165137, 0.025654249261865124, 0.026623640080406977, 0.026893915897888893, 0.026602754255836292, 0.025666062386978432,
      0.024501070017547113, 0.022982570354239625, 0.02095261563436012, 0.019597959819780176, 0.019232152892250137, 0.018460612533527154,
      0.016571622117348434, 0.014667951925430777, 0.013774695583183678, 0.013530203393275198, 0.01320198556696778, 0.012553113333167066,
      0.012174468741364833, 0.012078998726402666, 0.012174468741364469, 0.012553113333166938, 0.013201985566967752, 0.01353020339327516,
      0.013774695583183642, 0.014667951925430668, 0.01657162211734857, 0.018460612533527165, 0.01923215289224993, 0.019597959819780224,
      0.0209526156343603, 0.022982570354239684, 0.02450107001754734, 0.02566606238697832, 0.026602754255836348, 0.026893915897888587,
      0.026623640080407275, 0.02565424926186525, 0.024231176601651545, 0.022113801758514812, 0.019647206602662712, 0.016336241263209268,
      0.013256788293865795, 0.011180742547132397, 0.009023859109512727]
    - [0.017197864745796904, 0.01925605896274472, 0.021899619219339653, 0.024278276339697605, 0.025886298373480325, 0.027832723982185954,
      0.030142993294839972, 0.031606690648969434, 0.03228325213770268, 0.03211424417312012, 0.03132978776628709, 0.03000717252313317,
      0.02865865951627316, 0.025741867142544065, 0.022793810419583536, 0.021690382015036785, 0.021204184561726222, 0.02034965181331797,
      0.019347578106449055, 0.017631537531794216, 0.015680039289347573, 0.014662350809740975, 0.01437102280385369, 0.014251145238331117,
      0.014277908545173149, 0.014332634323518788, 0.014277908545173263, 0.01425114523833106, 0.014371022803853202, 0.014662350809740855,
      0.015680039289347747, 0.017631537531794254, 0.019347578106449034, 0.020349651813317913, 0.02120418456172636, 0.021690382015037132,
      0.02279381041958357, 0.02574186714254344, 0.0286586595162731, 0.03000717252313323, 0.03132978776628725, 0.032114244173119984,
      0.03228325213770318, 0.03160669064896952, 0.030142993294840412, 0.027832723982186017, 0.025886298373480235, 0.024278276339697827,
      0.02189961921933926, 0.019256058962744554, 0.01719786474579713]
    - [0.024948428257147374, 0.02595429731593549, 0.027622325382034737, 0.02946887635333336, 0.03174531508657708, 0.0346890858483247,
      0.03683596974203197, 0.03779625346849276, 0.03794172718817351, 0.03742048293156042, 0.03619739896555125, 0.034761307492302856,
      0.03260818358930915, 0.02797266183298198, 0.024887655256765166, 0.024126857362035372, 0.023321792307589878, 0.022426556459168488,
      0.02151594115525469, 0.020574032694784614, 0.019292160424275954, 0.0177720768291498, 0.016723238779209296, 0.016148682099747715,
      0.015944806815058443, 0.015934025026921754, 0.0159448068150583, 0.0161486820997479, 0.0167232387792092, 0.017772076829149754,
      0.019292160424276027, 0.020574032694784517, 0.021515941155254743, 0.022426556459168762, 0.023321792307589843, 0.024126857362035348,
      0.024887655256765208, 0.027972661832981586, 0.032608183589309093, 0.03476130749230299, 0.036197398965551374, 0.0374204829315608,
      0.037941727188173936, 0.03779625346849307, 0.03683596974203208, 0.03468908584832419, 0.03174531508657702, 0.02946887635333386,
      0.02762232538203469, 0.025954297315935758, 0.024948428257147406]
    - [0.03084923080319405, 0.03142259754793626, 0.03281468922184197, 0.03563105135821313, 0.03896935391257089, 0.04169040275317969,
      0.043218548660630136, 0.043892143809867196, 0.043749269302360415, 0.042853565578885075, 0.04132930415054961, 0.039531302960006794,
      0.03553419271649199, 0.02959479765157139, 0.02713954791573552, 0.026668263858199346, 0.025749166836608307, 0.024800118496367856,
      0.023824554268431653, 0.022809128468765687, 0.02189915433053775, 0.021319110143166623, 0.020869524115684563, 0.02036832228065742,
      0.02017129846240632, 0.02018449645058928, 0.02017129846240645, 0.02036832228065754, 0.020869524115684206, 0.021319110143166703,
      0.021899154330537584, 0.022809128468765802, 0.023824554268432108, 0.024800118496368047, 0.025749166836608436, 0.026668263858199436,
      0.027139547915735626, 0.02959479765157116, 0.035534192716491546, 0.039531302960006814, 0.04132930415054984, 0.04285356557888535,
      0.04374926930236019, 0.04389214380986735, 0.04321854866063011, 0.041690402753179416, 0.03896935391257071, 0.03563105135821309,
      0.03281468922184187, 0.031422597547936575, 0.030849230803193975]
    - [0.03649313418834939, 0.037376571936847965, 0.03927519658833674, 0.042621692190405125, 0.046001048236669555, 0.04834925292505664,
      0.04968737312807289, 0.05008725257379945, 0.04960338555207566, 0.04837199436612672, 0.04657904276705254, 0.044446151030335966,
      0.039612860751035, 0.032886036031612706, 0.029803539110448883, 0.02937117142164101, 0.028853900197789866, 0.02766759754476405,
      0.02644089533034774, 0.025545493270706553, 0.02478561825500885, 0.02428714139947197, 0.024061537839170845, 0.024129305059296266,
      0.024391570667906693, 0.02450585517789348, 0.024391570667906922, 0.02412930505929601, 0.02406153783917052, 0.024287141399471735,
      0.024785618255008558, 0.02554549327070632, 0.026440895330347918, 0.027667597544764024, 0.02885390019779001, 0.029371171421641248,
      0.029803539110448852, 0.03288603603161253, 0.03961286075103496, 0.044446151030335924, 0.0465790427670524, 0.04837199436612662,
      0.04960338555207581, 0.05008725257379962, 0.049687373128072934, 0.04834925292505685, 0.04600104823666961, 0.04262169219040534,
      0.03927519658833653, 0.03737657193684811, 0.036493134188349576]
    - [0.04263455205572524, 0.04362568324673223, 0.04586073691652606, 0.049492307027896185, 0.052841148368262786, 0.055000478101789194,
      0.05611237582597459, 0.05623776474702781, 0.055479335815737316, 0.05401266163099305, 0.0518419436182565, 0.04958438652234734,
      0.04576679767079537, 0.0388228018114907, 0.03389310992768764, 0.032444220610053386, 0.032174937249536684, 0.03175035385590416,
      0.030523291885587143, 0.02908889076118111, 0.02854251356133923, 0.028328621719307463, 0.028180148600627, 0.0282166779825769,
      0.028231630940850707, 0.028172700322951365, 0.028231630940850922, 0.028216677982576946, 0.028180148600627154, 0.028328621719307508,
      0.028542513561339397, 0.02908889076118106, 0.030523291885587063, 0.03175035385590418, 0.03217493724953673, 0.032444220610053406,
      0.03389310992768787, 0.03882280181149101, 0.04576679767079537, 0.049584386522347486, 0.051841943618256725, 0.054012661630993185,
      0.05547933581573735, 0.05623776474702797, 0.05611237582597462, 0.05500047810178935, 0.05284114836826284, 0.049492307027896296,
      0.04586073691652611, 0.04362568324673237, 0.04263455205572541]
    - [0.04883975978836595, 0.049935873835041486, 0.05240133215600988, 0.05627399851953202, 0.05953338393322074, 0.0615180092501239,
      0.062437587763499475, 0.062353957828786055, 0.061365215845294405, 0.05967003930697957, 0.057272017085524776, 0.05472285834868007,
      0.051981572553250505, 0.046460621099683644, 0.04097053438891762, 0.03724896300264988, 0.035331498563070385, 0.035424516636626754,
      0.03571594418431993, 0.03469438069985659, 0.033456730203974425, 0.03254338370467965, 0.03220853239854303, 0.032060288243633286,
      0.03165880313647144, 0.03136632651003501, 0.03165880313647155, 0.0320602882436332, 0.03220853239854308, 0.03254338370467987,
      0.03345673020397452, 0.03469438069985683, 0.03571594418432014, 0.0354245166366267, 0.035331498563070676, 0.037248963002650064,
      0.04097053438891808, 0.046460621099683366, 0.05198157255325011, 0.05472285834868019, 0.05727201708552471, 0.05967003930697956,
      0.0613652158452946, 0.06235395782878606, 0.0624375877634997, 0.06151800925012404, 0.05953338393322089, 0.056273998519532256,
      0.05240133215601008, 0.049935873835041555, 0.048839759788365994]
    - [0.054965022754090556, 0.05618848853256547, 0.058838574039697174, 0.06285886045455136, 0.06602915682848398, 0.06789681946882467,
      0.06867059433113794, 0.06841276317845181, 0.06725230285780763, 0.06533670423783178, 0.06287309814041332, 0.05986924586819982,
      0.05713372121499633, 0.05363656112272563, 0.049026057322865975, 0.04486158588167734, 0.0413442730299663, 0.03982039375038668,
      0.03994791094837162, 0.04034539972054736, 0.04027200183887647, 0.03978530956431814, 0.03945056158847567, 0.03869619390615584,
      0.03683561131406549, 0.035875266257233474, 0.036835611314065306, 0.038696193906155724, 0.039450561588475715, 0.03978530956431815,
      0.04027200183887651, 0.04034539972054712, 0.03994791094837183, 0.039820393750386665, 0.04134427302996638, 0.044861585881677095,
      0.04902605732286564, 0.05363656112272534, 0.05713372121499603, 0.059869245868199875, 0.06287309814041338, 0.06533670423783151,
      0.06725230285780746, 0.06841276317845185, 0.06867059433113813, 0.06789681946882478, 0.06602915682848369, 0.06285886045455111,
      0.05883857403969737, 0.05618848853256551, 0.05496502275409013]
    - [0.060856660093789886, 0.062247578176125806, 0.0650154888127576, 0.0691530295172186, 0.07228153396633244, 0.07406931478055494,
      0.07473626239364922, 0.07435073763793593, 0.07306523891123878, 0.07099219925570993, 0.0684120607930066, 0.06535935618026603,
      0.062215733376630854, 0.05920444926478688, 0.05629844230700324, 0.05435439329274102, 0.05208099771598549, 0.048582151385590515,
      0.04594533262373093, 0.04614161202324911, 0.047353943208849114, 0.04802331047614407, 0.048453160839912815, 0.04849301361705529,
      0.04713389753607667, 0.04637079933653857, 0.04713389753607661, 0.04849301361705515, 0.0484531608399129, 0.04802331047614389,
      0.047353943208849156, 0.04614161202324902, 0.04594533262373085, 0.048582151385590536, 0.05208099771598548, 0.05435439329274098,
      0.05629844230700287, 0.059204449264786886, 0.06221573337663131, 0.06535935618026589, 0.06841206079300632, 0.07099219925571008,
      0.07306523891123887, 0.07435073763793629, 0.07473626239364935, 0.07406931478055503, 0.07228153396633223, 0.06915302951721862,
      0.06501548881275764, 0.062247578176125584, 0.06085666009378983]
    - [0.06654199856041196, 0.06811907931292743, 0.07100660361316333, 0.07521914990472278, 0.07834373340866811, 0.08009408213100029,
      0.08070145442211266, 0.08023325543033702, 0.0788549219128711, 0.0766996769384738, 0.07399836251642401, 0.07092152980897706,
      0.06773040511986168, 0.06442213795408924, 0.06192303534901294, 0.06232633068481283, 0.06360713903066488, 0.0616386534948799,
      0.057248152603603525, 0.05491982097242805, 0.05498024591061459, 0.05563816280042317, 0.056457007511750694, 0.05696598380144209,
      0.057136308059605206, 0.05726511800211923, 0.057136308059605165, 0.0569659838014418, 0.0564570075117506, 0.0556381628004232,
      0.05498024591061445, 0.05491982097242819, 0.05724815260360355, 0.06163865349487963, 0.06360713903066513, 0.062326330684812976,
      0.06192303534901312, 0.06442213795408935, 0.06773040511986157, 0.07092152980897708, 0.07399836251642403, 0.07669967693847368,
      0.07885492191287118, 0.08023325543033706, 0.0807014544221128, 0.08009408213100024, 0.0783437334086683, 0.07521914990472295,
      0.07100660361316358, 0.06811907931292709, 0.06654199856041144]
    - [0.07191080455009174, 0.07344765099476931, 0.07657962862514027, 0.0808827536017154, 0.08406664090273083, 0.08580656139132396,
      0.08638724601221295, 0.08588895526321864, 0.0844640753962959, 0.08227136414837857, 0.07953789426189659, 0.07639634860022707,
      0.07330926092314419, 0.07004545354857507, 0.066750003099328, 0.06697770693679565, 0.07052427392172592, 0.07202929479927854,
      0.069607981546206, 0.06606121300587822, 0.06326916479701013, 0.062448426781711155, 0.06331140660683322, 0.06432932935200966,
      0.06491413851087241, 0.06510516220913075, 0.0649141385108723, 0.06432932935200962, 0.06331140660683325, 0.06244842678171116,
      0.06326916479701024, 0.06606121300587817, 0.06960798154620575, 0.07202929479927811, 0.07052427392172607, 0.06697770693679578,
      0.06675000309932833, 0.0700454535485752, 0.07330926092314412, 0.076396348600227, 0.07953789426189628, 0.08227136414837859,
      0.08446407539629616, 0.08588895526321869, 0.08638724601221266, 0.08580656139132413, 0.0840666409027311, 0.08088275360171582,
      0.07657962862514008, 0.07344765099476946, 0.07191080455009172]
    - [0.07528875429323445, 0.07701874842520366, 0.08021193519830631, 0.08443394604598614, 0.08769599663355276, 0.089501919054759,
      0.09008731165574116, 0.08958708306156832, 0.08815379777211334, 0.08595892815168783, 0.0832258812108806, 0.08011284995020979,
      0.07699337901919583, 0.0737664665204017, 0.07042369386943279, 0.06952626671032465, 0.07257657311850098, 0.07637093240186706,
      0.07726418450626632, 0.07543935605567345, 0.07292319181850546, 0.07143147791010697, 0.07070105560489595, 0.07020330845594785,
      0.07003517335564519, 0.07006995924428464, 0.0700351733556453, 0.07020330845594787, 0.07070105560489602, 0.07143147791010739,
      0.07292319181850619, 0.07543935605567423, 0.07726418450626633, 0.0763709324018665, 0.07257657311850052, 0.06952626671032426,
      0.07042369386943313, 0.0737664665204019, 0.07699337901919559, 0.08011284995020965, 0.0832258812108806, 0.08595892815168785,
      0.08815379777211324, 0.0895870830615685, 0.0900873116557412, 0.08950191905475913, 0.08769599663355276, 0.08443394604598604,
      0.08021193519830602, 0.07701874842520377, 0.0752887542932344]
    - [0.0769993055361479, 0.0788120647501795, 0.08181309641112484, 0.08623098846418976, 0.08949968639282387, 0.09130076415786206,
      0.0919069606982067, 0.09141607373458742, 0.08999405107678599, 0.08780965686946332, 0.08508366139016235, 0.08201302125432708,
      0.07887698269465779, 0.0757863125905216, 0.07315309704408313, 0.07071039567399466, 0.07153356958638882, 0.07728859377551879,
      0.08116481597660281, 0.08185442471287599, 0.08319792233912521, 0.08350034647207293, 0.07957034235158894, 0.07432556648559417,
      0.07278344775308718, 0.07337219878594106, 0.07278344775308712, 0.0743255664855945, 0.07957034235158893, 0.08350034647207251,
      0.08319792233912529, 0.08185442471287618, 0.08116481597660279, 0.07728859377551849, 0.071533569586388, 0.07071039567399437,
      0.0731530970440832, 0.07578631259052152, 0.07887698269465754, 0.08201302125432679, 0.08508366139016198, 0.08780965686946318,
      0.08999405107678558, 0.09141607373458738, 0.09190696069820642, 0.09130076415786188, 0.08949968639282391, 0.08623098846418963,
      0.08181309641112489, 0.07881206475017939, 0.07699930553614816]
  residuals:
    curvature_1_m: [-0.1601, 1.077, -1.706, -12.93, -21.34, -22.07, -20.07, -12.82, -5.149, -1.631, 2.723, 9.227, 12.9, 15.89,
      20.13, 25.18, 29.47, 2.716, -1.093, 0.3739, -1.172, 0.1214, 0.3551, 1.609, -0.5942, 2.522e-13, 0.5942, -1.609, -0.3551,
      -0.1214, 1.172, -0.3739, 1.093, -2.716, -29.47, -25.18, -20.13, -15.89, -12.9, -9.227, -2.723, 1.631, 5.149, 12.82,
      20.07, 22.07, 21.34, 12.93, 1.706, -1.077, 0.1601, -19.94, -29.5, -31.11, -29.4, -23.34, -14.55, -9.07, -6.765, -0.2495,
      6.824, 10.45, 13.66, 18.24, 22.05, 25.52, 29.34, 1.143, -3.102, 0.3109, 0.4002, -0.634, -0.2877, 1.632, -5.057, -0.1271,
      4.402e-14, 0.1271, 5.057, -1.632, 0.2877, 0.634, -0.4002, -0.3109, 3.102, -1.143, -29.34, -25.52, -22.05, -18.24, -13.66,
      -10.45, -6.824, 0.2495, 6.765, 9.07, 14.55, 23.34, 29.4, 31.11, 29.5, 19.94, -37.71, -33.2, -24.62, -16.31, -13.01,
      -11.55, -6.534, 2.174, 6.002, 9.979, 13.67, 16.72, 19.39, 22.25, 25.67, -5.369, 6.897, -0.4565, 0.1229, -0.3232, 0.7946,
      -0.9863, 0.4517, 1.146, 0.6394, 3.474e-13, -0.6394, -1.146, -0.4517, 0.9863, -0.7946, 0.3232, -0.1229, 0.4565, -6.897,
      5.369, -25.67, -22.25, -19.39, -16.72, -13.67, -9.979, -6.002, -2.174, 6.534, 11.55, 13.01, 16.31, 24.62, 33.2, 37.71,
      -26.17, -18.72, -16.99, -16.53, -15.27, -5.378, -0.5081, 3.663, 6.777, 9.31, 11.51, 13.44, 15.46, 21.93, -0.5167, 0.7023,
      -4.769, 0.09121, 0.7061, -0.1655, -0.5259, 1.052, -1.494, -0.8867, -0.7871, 1.116e-13, 0.7871, 0.8867, 1.494, -1.052,
      0.5259, 0.1655, -0.7061, -0.09121, 4.769, -0.7023, 0.5167, -21.93, -15.46, -13.44, -11.51, -9.31, -6.777, -3.663, 0.5081,
      5.378, 15.27, 16.53, 16.99, 18.72, 26.17, -17.92, -18.92, -18.53, -16.08, -6.54, -1.928, 0.831, 2.939, 4.789, 6.416,
      7.85, 9.181, 12.04, -0.5959, -3.506, 6.703, -1.662, 0.3715, 0.2989, 0.1097, 0.3031, -0.345, 0.7649, 1.014, 0.4585, -7.144e-14,
      -0.4585, -1.014, -0.7649, 0.345, -0.3031, -0.1097, -0.2989, -0.3715, 1.662, -6.703, 3.506, 0.5959, -12.04, -9.181, -7.85,
      -6.416, -4.789, -2.939, -0.831, 1.928, 6.54, 16.08, 18.53, 18.92, 17.92, -18.16, -18.23, -14.49, -6.406, -2.98, -1.107,
      0.4244, 1.801, 3.028, 4.114, 5.066, 6.143, 11.99, -3.859, 0.2395, 7.446, -2.598, 0.2927, 0.4234, -0.1664, -0.117, -0.03808,
      -0.1994, -0.6101, -0.3446, 6.601e-14, 0.3446, 0.6101, 0.1994, 0.03808, 0.117, 0.1664, -0.4234, -0.2927, 2.598, -7.446,
      -0.2395, 3.859, -11.99, -6.143, -5.066, -4.114, -3.028, -1.801, -0.4244, 1.107, 2.98, 6.406, 14.49, 18.23, 18.16, -15.46,
      -13.11, -6.417, -3.368, -1.82, -0.6878, 0.3437, 1.282, 2.12, 2.85, 3.456, 4.473, 14.73, -1.193, -0.2605, 3.901, -6.608,
      0.131, 0.3889, -0.048, 0.1228, 0.04167, -0.001773, 0.2235, 0.2023, 1.742e-13, -0.2023, -0.2235, 0.001773, -0.04167,
      -0.1228, 0.048, -0.3889, -0.131, 6.608, -3.901, 0.2605, 1.193, -14.73, -4.473, -3.456, -2.85, -2.12, -1.282, -0.3437,
      0.6878, 1.82, 3.368, 6.417, 13.11, 15.46, -12.01, -6.582, -3.499, -1.867, -0.9652, -0.193, 0.5269, 1.18, 1.749, 2.214,
      2.54, 3.5, -4.662, 0.8855, -0.7761, 0.005419, 6.62, -1.212, 0.5774, -0.06027, -0.1107, 0.06431, 0.002462, -0.05229,
      -0.08623, 9.795e-14, 0.08623, 0.05229, -0.002462, -0.06431, 0.1107, 0.06027, -0.5774, 1.212, -6.62, -0.005419, 0.7761,
      -0.8855, 4.662, -3.5, -2.54, -2.214, -1.749, -1.18, -0.5269, 0.193, 0.9652, 1.867, 3.499, 6.582, 12.01, -7.485, -4.112,
      -2.136, -1.182, -0.585, -0.03786, 0.4713, 0.9204, 1.283, 1.527, 1.605, 2.4, -8.027, 1.13, -0.5793, -0.4946, 2.868, -5.742,
      0.1622, 0.5337, -0.2096, -0.07333, 0.07265, 0.03842, 0.02924, 4.732e-14, -0.02924, -0.03842, -0.07265, 0.07333, 0.2096,
      -0.5337, -0.1622, 5.742, -2.868, 0.4946, 0.5793, -1.13, 8.027, -2.4, -1.605, -1.527, -1.283, -0.9204, -0.4713, 0.03786,
      0.585, 1.182, 2.136, 4.112, 7.485, -5.105, -2.716, -1.348, -0.7396, -0.32, 0.0705, 0.4233, 0.7107, 0.8986, 0.9439, 0.7872,
      1.275, 0.2168, -0.5644, -0.2498, 0.01486, -0.2611, 3.514, -4.349, 0.5609, 0.4109, -0.05198, -0.2784, -0.1071, -0.02649,
      3.198e-13, 0.02649, 0.1071, 0.2784, 0.05198, -0.4109, -0.5609, 4.349, -3.514, 0.2611, -0.01486, 0.2498, 0.5644, -0.2168,
      -1.275, -0.7872, -0.9439, -0.8986, -0.7107, -0.4233, -0.0705, 0.32, 0.7396, 1.348, 2.716, 5.105, -3.586, -1.71, -0.7107,
      -0.2933, 0.005463, 0.2759, 0.5011, 0.6485, 0.6767, 0.5363, 0.1878, 0.1963, 11.28, -9.115, 6.42, -0.3993, -0.00762, -0.5573,
      3.174, -5.368, -1.006, 0.6466, 0.6059, 0.2808, -0.02198, -3.143e-14, 0.02198, -0.2808, -0.6059, -0.6466, 1.006, 5.368,
      -3.174, 0.5573, 0.00762, 0.3993, -6.42, 9.115, -11.28, -0.1963, -0.1878, -0.5363, -0.6767, -0.6485, -0.5011, -0.2759,
      -0.005463, 0.2933, 0.7107, 1.71, 3.586, -2.512, -0.9942, -0.2232, 0.07513, 0.2793, 0.4486, 0.5607, 0.5783, 0.4562, 0.176,
      -0.09526, -0.4971, 4.388, -13.34, 0.6716, -0.8435, 0.7676, -0.09618, -0.4847, 1.233, 3.678, -2.646, -0.8759, -0.5902,
      0.236, 1.163e-13, -0.236, 0.5902, 0.8759, 2.646, -3.678, -1.233, 0.4847, 0.09618, -0.7676, 0.8435, -0.6716, 13.34, -4.388,
      0.4971, 0.09526, -0.176, -0.4562, -0.5783, -0.5607, -0.4486, -0.2793, -0.07513, 0.2232, 0.9942, 2.512, -1.796, -0.5737,
      0.04696, 0.2586, 0.3815, 0.4588, 0.4644, 0.3594, 0.1215, -0.06668, 0.08177, -0.428, -0.07769, 14.28, -6.568, 6.424,
      -1.166, 0.4731, -0.07377, -1.065, -0.5554, 1.003, 1.017, 0.7895, -0.5285, 1.419e-13, 0.5285, -0.7895, -1.017, -1.003,
      0.5554, 1.065, 0.07377, -0.4731, 1.166, -6.424, 6.568, -14.28, 0.07769, 0.428, -0.08177, 0.06668, -0.1215, -0.3594,
      -0.4644, -0.4588, -0.3815, -0.2586, -0.04696, 0.5737, 1.796, -1.292, -0.3306, 0.1846, 0.3245, 0.3711, 0.3598, 0.2647,
      0.07877, -0.05111, -0.07063, 0.1364, 0.04405, -0.8706, 5.917, -11.74, -0.09354, 4.653, -1.232, 0.7823, 0.6568, 0.04946,
      -0.5594, -0.7428, -0.4554, 0.323, 4.048e-14, -0.323, 0.4554, 0.7428, 0.5594, -0.04946, -0.6568, -0.7823, 1.232, -4.653,
      0.09354, 11.74, -5.917, 0.8706, -0.04405, -0.1364, 0.07063, 0.05111, -0.07877, -0.2647, -0.3598, -0.3711, -0.3245, -0.1846,
      0.3306, 1.292, -0.9287, -0.1736, 0.2641, 0.3384, 0.3102, 0.2153, 0.06793, -0.05158, 0.009013, 0.02608, -0.07535, 0.161,
      -0.2659, 0.07053, 11.64, -4.282, -0.3685, 3.624, -1.238, -0.2249, 0.1289, 0.2347, 0.3184, 0.1699, -0.1012, 2.445e-13,
      0.1012, -0.1699, -0.3184, -0.2347, -0.1289, 0.2249, 1.238, -3.624, 0.3685, 4.282, -11.64, -0.07053, 0.2659, -0.161,
      0.07535, -0.02608, -0.009013, 0.05158, -0.06793, -0.2153, -0.3102, -0.3384, -0.2641, 0.1736, 0.9287, -0.7025, -0.09547,
      0.2859, 0.2968, 0.1921, 0.03099, -0.03475, 0.002494, -0.003032, 0.01172, -0.01159, -0.08107, 0.3318, -0.7237, -0.08033,
      12.77, -0.7558, -0.3937, 0.6637, 0.2673, -0.4199, 0.1191, -0.1344, -0.02666, 0.00703, 1.903e-13, -0.00703, 0.02666,
      0.1344, -0.1191, 0.4199, -0.2673, -0.6637, 0.3937, 0.7558, -12.77, 0.08033, 0.7237, -0.3318, 0.08107, 0.01159, -0.01172,
      0.003032, -0.002494, 0.03475, -0.03099, -0.1921, -0.2968, -0.2859, 0.09547, 0.7025, -0.5563, -0.04856, 0.2943, 0.2424,
      0.0814, -0.01356, 0.002801, -0.002125, 0.009193, -0.01914, 0.03839, -0.06356, 0.1075, -0.1536, 0.3148, -0.9047, 5.205,
      -1.014, 0.3896, -0.1086, 0.01848, 0.03026, 0.02341, -0.03958, 0.03165, -9.104e-15, -0.03165, 0.03958, -0.02341, -0.03026,
      -0.01848, 0.1086, -0.3896, 1.014, -5.205, 0.9047, -0.3148, 0.1536, -0.1075, 0.06356, -0.03839, 0.01914, -0.009193, 0.002125,
      -0.002801, 0.01356, -0.0814, -0.2424, -0.2943, 0.04856, 0.5563]
    speed_m_s: [3.045e-06, -5.402e-06, 1.528e-06, -6.741e-07, 1.77e-05, 1.133e-05, 8.321e-07, 1.664e-05, -3.017e-05, 2.18e-05,
      1.451e-05, -1.858e-05, 1.397e-05, -4.091e-06, 7.913e-06, 1.308e-05, -0.0007706, 1.929e-05, 3.975e-06, 2.981e-06, -1.089e-05,
      7.933e-06, 1.448e-05, -0.0001378, 2.668e-05, -0.0002191, 2.668e-05, -0.0001378, 1.448e-05, 7.933e-06, -1.089e-05, 2.981e-06,
      3.975e-06, 1.929e-05, -0.0007706, 1.308e-05, 7.913e-06, -4.091e-06, 1.397e-05, -1.858e-05, 1.451e-05, 2.18e-05, -3.017e-05,
      1.664e-05, 8.321e-07, 1.133e-05, 1.77e-05, -6.741e-07, 1.528e-06, -5.402e-06, 3.045e-06, -1.051e-05, 3.603e-05, 0.0001395,
      -1.571e-06, -0.000571, -0.001156, -0.0008646, -1.458e-05, 2.989e-05, -7.44e-05, -5.734e-06, 1.927e-05, -3.004e-05, 2.922e-05,
      -1.939e-05, -0.0008089, 2.145e-05, 0.000319, -2.84e-05, 2.824e-05, -0.0003948, 1.739e-05, -3.282e-05, 0.001596, 0.0004578,
      3.013e-05, 0.0004578, 0.001596, -3.282e-05, 1.739e-05, -0.0003948, 2.824e-05, -2.84e-05, 0.000319, 2.145e-05, -0.0008089,
      -1.939e-05, 2.922e-05, -3.004e-05, 1.927e-05, -5.734e-06, -7.44e-05, 2.989e-05, -1.458e-05, -0.0008646, -0.001156, -0.000571,
      -1.571e-06, 0.0001395, 3.603e-05, -1.051e-05, 0.000453, -8.865e-05, -0.0007931, -0.0008725, -1.946e-05, 0.000606, 0.0004944,
      4.961e-08, 7.809e-06, 1.36e-05, 5.387e-07, -2.093e-06, -7.599e-06, 1.1e-06, -0.000163, 0.000377, -0.0006268, -1.666e-05,
      1.452e-06, -3.338e-06, 8.78e-05, -0.0002204, 3.615e-06, -0.000106, -0.0003983, -0.0005152, -0.0003983, -0.000106, 3.615e-06,
      -0.0002204, 8.78e-05, -3.338e-06, 1.452e-06, -1.666e-05, -0.0006268, 0.000377, -0.000163, 1.1e-06, -7.599e-06, -2.093e-06,
      5.387e-07, 1.36e-05, 7.809e-06, 4.961e-08, 0.0004944, 0.000606, -1.946e-05, -0.0008725, -0.0007931, -8.865e-05, 0.000453,
      -0.0005828, -0.001307, -2.141e-05, 0.000901, 0.001109, 3.216e-05, 4.508e-06, -7.092e-06, -8.749e-06, -9.617e-06, 6.577e-06,
      7.614e-06, -7.453e-06, 9.265e-05, 1.9e-05, -3.475e-07, 6.128e-05, 2.842e-05, -8.249e-05, 1.8e-06, 2.098e-05, 0.0001255,
      2.399e-06, -7.664e-06, -3.877e-06, -7.184e-06, -3.877e-06, -7.664e-06, 2.399e-06, 0.0001255, 2.098e-05, 1.8e-06, -8.249e-05,
      2.842e-05, 6.128e-05, -3.475e-07, 1.9e-05, 9.265e-05, -7.453e-06, 7.614e-06, 6.577e-06, -9.617e-06, -8.749e-06, -7.092e-06,
      4.508e-06, 3.216e-05, 0.001109, 0.000901, -2.141e-05, -0.001307, -0.0005828, -1.288e-05, 1.419e-05, 0.0005146, 0.0007125,
      -1.551e-05, -0.000149, -5.749e-05, 8.896e-06, 8.022e-06, -8.172e-07, 1.184e-05, -3.867e-05, 0.000173, -0.0006779, -6.606e-06,
      -3.17e-05, -7.065e-06, -1.18e-05, 2.091e-05, -4.453e-05, -8.511e-05, -9.629e-06, 5.111e-05, 0.0001796, 0.0002429, 0.0002539,
      0.0002429, 0.0001796, 5.111e-05, -9.629e-06, -8.511e-05, -4.453e-05, 2.091e-05, -1.18e-05, -7.065e-06, -3.17e-05, -6.606e-06,
      -0.0006779, 0.000173, -3.867e-05, 1.184e-05, -8.172e-07, 8.022e-06, 8.896e-06, -5.749e-05, -0.000149, -1.551e-05, 0.0007125,
      0.0005146, 1.419e-05, -1.288e-05, 0.0005421, 3.461e-05, 2.43e-05, -0.0002612, -5.647e-05, 3.054e-05, 2.278e-05, 1.706e-06,
      -9.842e-06, 5.886e-06, -6.735e-06, -7.8e-06, 0.0007737, -0.000835, 1.803e-05, 9.731e-06, 3.017e-05, -2.474e-05, 3.366e-05,
      2.291e-05, -6.453e-06, -1.331e-05, -7.181e-05, -2.523e-05, -1.351e-05, -7.334e-06, -1.351e-05, -2.523e-05, -7.181e-05,
      -1.331e-05, -6.453e-06, 2.291e-05, 3.366e-05, -2.474e-05, 3.017e-05, 9.731e-06, 1.803e-05, -0.000835, 0.0007737, -7.8e-06,
      -6.735e-06, 5.886e-06, -9.842e-06, 1.706e-06, 2.278e-05, 3.054e-05, -5.647e-05, -0.0002612, 2.43e-05, 3.461e-05, 0.0005421,
      -6.244e-06, -1.125e-05, -0.000235, -1.742e-05, 6.016e-05, -3.307e-06, -1.497e-05, -5.049e-07, -1.58e-06, 1.378e-05,
      -3.073e-05, 0.0003174, 0.001947, -0.0005228, 1.352e-05, -5.468e-06, -1.699e-05, 1.376e-05, -3.946e-05, 6.805e-06, 0.0001061,
      -5.751e-06, -2.826e-07, -1.102e-05, -1.945e-05, -2.363e-05, -1.945e-05, -1.102e-05, -2.826e-07, -5.751e-06, 0.0001061,
      6.805e-06, -3.946e-05, 1.376e-05, -1.699e-05, -5.468e-06, 1.352e-05, -0.0005228, 0.001947, 0.0003174, -3.073e-05, 1.378e-05,
      -1.58e-06, -5.049e-07, -1.497e-05, -3.307e-06, 6.016e-05, -1.742e-05, -0.000235, -1.125e-05, -6.244e-06, 3.461e-06,
      -2.752e-05, 1.266e-05, 1.825e-05, -2.98e-06, -5.72e-06, 4.663e-06, 2.259e-06, -5.775e-07, -1.624e-07, -1.478e-05, 0.0008951,
      -0.0008993, -3.159e-05, 6.018e-05, -1.094e-05, 6.33e-06, 6.635e-06, 2.257e-05, -1.799e-05, -1.927e-05, 2.678e-05, 4.796e-05,
      1.969e-05, 1.661e-05, 2.161e-05, 1.661e-05, 1.969e-05, 4.796e-05, 2.678e-05, -1.927e-05, -1.799e-05, 2.257e-05, 6.635e-06,
      6.33e-06, -1.094e-05, 6.018e-05, -3.159e-05, -0.0008993, 0.0008951, -1.478e-05, -1.624e-07, -5.775e-07, 2.259e-06, 4.663e-06,
      -5.72e-06, -2.98e-06, 1.825e-05, 1.266e-05, -2.752e-05, 3.461e-06, -3.873e-06, 4.412e-06, 3.195e-06, -6.541e-07, -2.989e-06,
      2.283e-06, 1.938e-07, -7.637e-07, 1.335e-06, -3.875e-06, -8.51e-06, 0.001075, -0.001389, -4.804e-06, 1.738e-05, 3.77e-06,
      -3.094e-07, -0.0002462, 4.118e-07, 2.376e-05, -1.193e-05, -3.251e-05, -5.127e-05, -1.905e-05, 1.151e-06, 1.232e-06,
      1.151e-06, -1.905e-05, -5.127e-05, -3.251e-05, -1.193e-05, 2.376e-05, 4.118e-07, -0.0002462, -3.094e-07, 3.77e-06, 1.738e-05,
      -4.804e-06, -0.001389, 0.001075, -8.51e-06, -3.875e-06, 1.335e-06, -7.637e-07, 1.938e-07, 2.283e-06, -2.989e-06, -6.541e-07,
      3.195e-06, 4.412e-06, -3.873e-06, 5.519e-06, -1.031e-05, 4.397e-07, 3.738e-06, -3.271e-07, 4.395e-07, -1.656e-06, 1.448e-06,
      -4.445e-06, 1.128e-05, -3.112e-05, 0.0006267, 2.177e-07, -0.001003, -0.000532, 4.275e-05, 1.159e-06, 0.000149, -0.0004541,
      -1.633e-05, 0.0001245, 4.069e-05, 2.547e-05, 1.66e-05, -6.808e-06, -1.422e-05, -6.808e-06, 1.66e-05, 2.547e-05, 4.069e-05,
      0.0001245, -1.633e-05, -0.0004541, 0.000149, 1.159e-06, 4.275e-05, -0.000532, -0.001003, 2.177e-07, 0.0006267, -3.112e-05,
      1.128e-05, -4.445e-06, 1.448e-06, -1.656e-06, 4.395e-07, -3.271e-07, 3.738e-06, 4.397e-07, -1.031e-05, 5.519e-06, 3.79e-06,
      -1.049e-05, 8.049e-06, 4.262e-06, -6.873e-07, 1.379e-06, 1.493e-07, 3.749e-06, -6.078e-06, 1.823e-05, -3.351e-05, 9.125e-05,
      0.001656, -0.002598, 0.0008432, -0.0004047, 0.0001393, -1.533e-05, 0.0001786, -0.0006737, -0.0002156, -1.709e-05, -1.89e-06,
      1.002e-05, 0.0002002, 0.0003414, 0.0002002, 1.002e-05, -1.89e-06, -1.709e-05, -0.0002156, -0.0006737, 0.0001786, -1.533e-05,
      0.0001393, -0.0004047, 0.0008432, -0.002598, 0.001656, 9.125e-05, -3.351e-05, 1.823e-05, -6.078e-06, 3.749e-06, 1.493e-07,
      1.379e-06, -6.873e-07, 4.262e-06, 8.049e-06, -1.049e-05, 3.79e-06, 1.542e-06, -1.323e-05, 5.864e-06, -8.704e-07, -3.008e-06,
      -1.054e-06, -2.515e-06, -3.992e-07, -4.571e-06, 1.333e-06, 2.836e-06, -8.148e-05, 0.0004872, -0.0007628, 2.68e-05, -0.002173,
      -0.0004296, 3.178e-05, 0.0001058, 0.000286, 0.000799, -0.001984, -0.001844, -0.001403, -0.0005123, -4.47e-05, -0.0005123,
      -0.001403, -0.001844, -0.001984, 0.000799, 0.000286, 0.0001058, 3.178e-05, -0.0004296, -0.002173, 2.68e-05, -0.0007628,
      0.0004872, -8.148e-05, 2.836e-06, 1.333e-06, -4.571e-06, -3.992e-07, -2.515e-06, -1.054e-06, -3.008e-06, -8.704e-07,
      5.864e-06, -1.323e-05, 1.542e-06, 6.691e-06, -8.571e-06, 1.281e-05, 3.562e-06, 2.177e-06, 3.41e-06, 2.933e-06, 2.401e-06,
      5.459e-06, -5.229e-06, 2.144e-05, -2.422e-05, 2.208e-05, 0.0005449, -0.0009345, 0.001584, -0.003044, -0.0009624, -2.885e-05,
      -1.286e-05, -2.519e-05, 0.000393, 0.0008742, 0.001841, -0.003885, -0.003308, -0.003885, 0.001841, 0.0008742, 0.000393,
      -2.519e-05, -1.286e-05, -2.885e-05, -0.0009624, -0.003044, 0.001584, -0.0009345, 0.0005449, 2.208e-05, -2.422e-05, 2.144e-05,
      -5.229e-06, 5.459e-06, 2.401e-06, 2.933e-06, 3.41e-06, 2.177e-06, 3.562e-06, 1.281e-05, -8.571e-06, 6.691e-06, 9.229e-07,
      -1.948e-05, 8.508e-06, -2.344e-06, -3.187e-06, -2.591e-06, -2.002e-06, -3.929e-06, 1.133e-06, -7.771e-06, 1.896e-06,
      1.503e-06, -9.719e-06, -6.019e-05, 0.002132, -1.534e-05, 0.001647, -0.003422, -0.0008478, 1.989e-05, 2.796e-05, -2.849e-05,
      -3.1e-05, 0.0003652, 0.001227, 0.001639, 0.001227, 0.0003652, -3.1e-05, -2.849e-05, 2.796e-05, 1.989e-05, -0.0008478,
      -0.003422, 0.001647, -1.534e-05, 0.002132, -6.019e-05, -9.719e-06, 1.503e-06, 1.896e-06, -7.771e-06, 1.133e-06, -3.929e-06,
      -2.002e-06, -2.591e-06, -3.187e-06, -2.344e-06, 8.508e-06, -1.948e-05, 9.229e-07, -5.909e-06, -2.057e-05, 2.921e-06,
      -8.757e-06, -7.951e-06, -6.754e-06, -7.221e-06, -8.497e-06, -6.067e-06, -1.005e-05, -4.247e-06, -1.867e-05, 1.639e-05,
      -1.667e-05, -0.001191, 0.002396, 0.000112, 0.002215, -0.003794, -0.001241, 8.768e-06, 0.0002266, 3.382e-05, -7.847e-05,
      -2.169e-05, 4.072e-06, -2.169e-05, -7.847e-05, 3.382e-05, 0.0002266, 8.768e-06, -0.001241, -0.003794, 0.002215, 0.000112,
      0.002396, -0.001191, -1.667e-05, 1.639e-05, -1.867e-05, -4.247e-06, -1.005e-05, -6.067e-06, -8.497e-06, -7.221e-06,
      -6.754e-06, -7.951e-06, -8.757e-06, 2.921e-06, -2.057e-05, -5.909e-06, 2.17e-05, -2.512e-06, 2.827e-05, 1.71e-05, 1.115e-05,
      1.363e-05, 1.345e-05, 1.322e-05, 1.443e-05, 1.014e-05, 2.248e-05, -5.069e-06, 3.192e-05, 0.0002401, -0.0005478, -0.003527,
      0.002315, 0.001013, 0.002968, 0.0005837, -0.001485, -0.0003005, -1.245e-05, 2.225e-05, 1.507e-05, 3.108e-06, 1.507e-05,
      2.225e-05, -1.245e-05, -0.0003005, -0.001485, 0.0005837, 0.002968, 0.001013, 0.002315, -0.003527, -0.0005478, 0.0002401,
      3.192e-05, -5.069e-06, 2.248e-05, 1.014e-05, 1.443e-05, 1.322e-05, 1.345e-05, 1.363e-05, 1.115e-05, 1.71e-05, 2.827e-05,
      -2.512e-06, 2.17e-05, -1.34e-06, -2.642e-05, 9.528e-06, -4.715e-06, -5.962e-06, -4.47e-06, -4.917e-06, -4.947e-06, -4.245e-06,
      -5.853e-06, -2.777e-06, -8.35e-06, 1.47e-06, -1.599e-05, 2.944e-05, -0.0007976, -0.004399, 0.003741, -9.963e-06, -3.342e-05,
      7.307e-06, 0.001842, 8.183e-06, -0.001821, -1.284e-05, 2.737e-05, -1.284e-05, -0.001821, 8.183e-06, 0.001842, 7.307e-06,
      -3.342e-05, -9.963e-06, 0.003741, -0.004399, -0.0007976, 2.944e-05, -1.599e-05, 1.47e-06, -8.35e-06, -2.777e-06, -5.853e-06,
      -4.245e-06, -4.947e-06, -4.917e-06, -4.47e-06, -5.962e-06, -4.715e-06, 9.528e-06, -2.642e-05, -1.34e-06]
