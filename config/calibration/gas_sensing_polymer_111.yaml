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
  run_time_s: 35.2
  fit: grid resolution (robot_control.lookup_fit.grid_fit_options)
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.000677116, curvature_1_m: 94.7053, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -240.0, speed_m_s: 0.001004, curvature_1_m: 86.6754, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -230.0, speed_m_s: 0.00157244, curvature_1_m: 60.9273, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -220.0, speed_m_s: 0.00225871, curvature_1_m: 43.3498, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -210.0, speed_m_s: 0.00294495, curvature_1_m: 35.7832, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.00333251, curvature_1_m: 35.204, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -190.0, speed_m_s: 0.0038767, curvature_1_m: 37.4238, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -180.0, speed_m_s: 0.00507415, curvature_1_m: 44.6794, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -170.0, speed_m_s: 0.00723022, curvature_1_m: 52.0682, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -160.0, speed_m_s: 0.01027, curvature_1_m: 55.3531, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.0122976, curvature_1_m: 59.5963, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -140.0, speed_m_s: 0.012927, curvature_1_m: 65.8221, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -130.0, speed_m_s: 0.0130995, curvature_1_m: 69.4388, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -120.0, speed_m_s: 0.0128324, curvature_1_m: 72.4197, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -110.0, speed_m_s: 0.0120894, curvature_1_m: 76.5505, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0110498, curvature_1_m: 81.6128, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -90.0, speed_m_s: 0.00997029, curvature_1_m: 85.7702, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -80.0, speed_m_s: 0.0116438, curvature_1_m: 52.7859, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -70.0, speed_m_s: 0.0119022, curvature_1_m: 38.8159, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -60.0, speed_m_s: 0.010659, curvature_1_m: 38.9527, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.00899713, curvature_1_m: 37.3198, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -40.0, speed_m_s: 0.00779272, curvature_1_m: 38.7075, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -30.0, speed_m_s: 0.00673945, curvature_1_m: 39.0361, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -20.0, speed_m_s: 0.00589366, curvature_1_m: 34.5287, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -10.0, speed_m_s: 0.00625566, curvature_1_m: 12.7763, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.00603579, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 10.0, speed_m_s: 0.00625566, curvature_1_m: -12.7763, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 20.0, speed_m_s: 0.00589366, curvature_1_m: -34.5287, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 30.0, speed_m_s: 0.00673945, curvature_1_m: -39.0361, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 40.0, speed_m_s: 0.00779272, curvature_1_m: -38.7075, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.00899713, curvature_1_m: -37.3198, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 60.0, speed_m_s: 0.010659, curvature_1_m: -38.9527, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 70.0, speed_m_s: 0.0119022, curvature_1_m: -38.8159, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 80.0, speed_m_s: 0.0116438, curvature_1_m: -52.7859, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 90.0, speed_m_s: 0.00997029, curvature_1_m: -85.7702, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0110498, curvature_1_m: -81.6128, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 110.0, speed_m_s: 0.0120894, curvature_1_m: -76.5505, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 120.0, speed_m_s: 0.0128324, curvature_1_m: -72.4197, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 130.0, speed_m_s: 0.0130995, curvature_1_m: -69.4388, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 140.0, speed_m_s: 0.012927, curvature_1_m: -65.8221, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.0122976, curvature_1_m: -59.5963, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 160.0, speed_m_s: 0.01027, curvature_1_m: -55.3531, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 170.0, speed_m_s: 0.00723022, curvature_1_m: -52.0682, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 180.0, speed_m_s: 0.00507415, curvature_1_m: -44.6794, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 190.0, speed_m_s: 0.0038767, curvature_1_m: -37.4238, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.00333251, curvature_1_m: -35.204, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 210.0, speed_m_s: 0.00294495, curvature_1_m: -35.7832, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 220.0, speed_m_s: 0.00225871, curvature_1_m: -43.3498, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 230.0, speed_m_s: 0.00157244, curvature_1_m: -60.9273, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 240.0, speed_m_s: 0.001004, curvature_1_m: -86.6754, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.000677116, curvature_1_m: -94.7053, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.00283149, curvature_1_m: 46.8333, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -240.0, speed_m_s: 0.00363222, curvature_1_m: 37.9031, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -230.0, speed_m_s: 0.00417531, curvature_1_m: 36.7934, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -220.0, speed_m_s: 0.0045938, curvature_1_m: 38.6305, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -210.0, speed_m_s: 0.00533643, curvature_1_m: 44.8456, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00703318, curvature_1_m: 53.4471, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -190.0, speed_m_s: 0.010004, curvature_1_m: 58.5966, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -180.0, speed_m_s: 0.0133382, curvature_1_m: 60.8284, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -170.0, speed_m_s: 0.0152735, curvature_1_m: 67.3399, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -160.0, speed_m_s: 0.0161784, curvature_1_m: 74.1425, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0167087, curvature_1_m: 77.7234, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -140.0, speed_m_s: 0.0166861, curvature_1_m: 80.8678, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -130.0, speed_m_s: 0.0160381, curvature_1_m: 85.4514, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -120.0, speed_m_s: 0.0151329, curvature_1_m: 89.2868, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -110.0, speed_m_s: 0.0140411, curvature_1_m: 92.6452, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.012853, curvature_1_m: 95.5307, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -90.0, speed_m_s: 0.0140882, curvature_1_m: 59.7231, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -80.0, speed_m_s: 0.0142763, curvature_1_m: 44.0896, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -70.0, speed_m_s: 0.0130753, curvature_1_m: 42.8148, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -60.0, speed_m_s: 0.0119886, curvature_1_m: 41.386, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0101744, curvature_1_m: 38.215, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -40.0, speed_m_s: 0.00914194, curvature_1_m: 37.4796, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -30.0, speed_m_s: 0.00826343, curvature_1_m: 35.2663, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -20.0, speed_m_s: 0.00994864, curvature_1_m: 15.86, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -10.0, speed_m_s: 0.00933141, curvature_1_m: 8.86304, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.00912395, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 10.0, speed_m_s: 0.00933141, curvature_1_m: -8.86304, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 20.0, speed_m_s: 0.00994864, curvature_1_m: -15.86, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 30.0, speed_m_s: 0.00826343, curvature_1_m: -35.2663, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 40.0, speed_m_s: 0.00914194, curvature_1_m: -37.4796, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0101744, curvature_1_m: -38.215, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 60.0, speed_m_s: 0.0119886, curvature_1_m: -41.386, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 70.0, speed_m_s: 0.0130753, curvature_1_m: -42.8148, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 80.0, speed_m_s: 0.0142763, curvature_1_m: -44.0896, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 90.0, speed_m_s: 0.0140882, curvature_1_m: -59.7231, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.012853, curvature_1_m: -95.5307, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 110.0, speed_m_s: 0.0140411, curvature_1_m: -92.6452, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 120.0, speed_m_s: 0.0151329, curvature_1_m: -89.2868, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 130.0, speed_m_s: 0.0160381, curvature_1_m: -85.4514, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 140.0, speed_m_s: 0.0166861, curvature_1_m: -80.8678, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0167087, curvature_1_m: -77.7234, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 160.0, speed_m_s: 0.0161784, curvature_1_m: -74.1425, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 170.0, speed_m_s: 0.0152735, curvature_1_m: -67.3399, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 180.0, speed_m_s: 0.0133382, curvature_1_m: -60.8284, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 190.0, speed_m_s: 0.010004, curvature_1_m: -58.5966, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00703318, curvature_1_m: -53.4471, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 210.0, speed_m_s: 0.00533643, curvature_1_m: -44.8456, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 220.0, speed_m_s: 0.0045938, curvature_1_m: -38.6305, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 230.0, speed_m_s: 0.00417531, curvature_1_m: -36.7934, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 240.0, speed_m_s: 0.00363222, curvature_1_m: -37.9031, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.00283149, curvature_1_m: -46.8333, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.0052777, curvature_1_m: 40.513, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -240.0, speed_m_s: 0.00569441, curvature_1_m: 45.1742, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -230.0, speed_m_s: 0.00645438, curvature_1_m: 53.7601, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -220.0, speed_m_s: 0.00846755, curvature_1_m: 61.7752, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -210.0, speed_m_s: 0.011975, curvature_1_m: 64.7661, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.0154365, curvature_1_m: 66.2317, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -190.0, speed_m_s: 0.0176692, curvature_1_m: 71.5978, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -180.0, speed_m_s: 0.0189598, curvature_1_m: 79.8463, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -170.0, speed_m_s: 0.0200773, curvature_1_m: 83.6025, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -160.0, speed_m_s: 0.0204478, curvature_1_m: 87.5316, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0202726, curvature_1_m: 91.2321, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -140.0, speed_m_s: 0.0196849, curvature_1_m: 94.291, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -130.0, speed_m_s: 0.0187678, curvature_1_m: 96.9361, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -120.0, speed_m_s: 0.0176232, curvature_1_m: 99.2184, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -110.0, speed_m_s: 0.0163407, curvature_1_m: 101.122, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0165064, curvature_1_m: 65.1788, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -90.0, speed_m_s: 0.0152561, curvature_1_m: 66.6011, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -80.0, speed_m_s: 0.0151595, curvature_1_m: 49.9308, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -70.0, speed_m_s: 0.0139581, curvature_1_m: 47.7261, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -60.0, speed_m_s: 0.0129715, curvature_1_m: 45.1337, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0121385, curvature_1_m: 42.2997, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -40.0, speed_m_s: 0.0106691, curvature_1_m: 35.9537, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -30.0, speed_m_s: 0.00989905, curvature_1_m: 32.4185, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -20.0, speed_m_s: 0.00931528, curvature_1_m: 25.8992, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -10.0, speed_m_s: 0.00895715, curvature_1_m: 14.2584, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.00886018, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 10.0, speed_m_s: 0.00895715, curvature_1_m: -14.2584, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 20.0, speed_m_s: 0.00931528, curvature_1_m: -25.8992, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 30.0, speed_m_s: 0.00989905, curvature_1_m: -32.4185, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 40.0, speed_m_s: 0.0106691, curvature_1_m: -35.9537, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0121385, curvature_1_m: -42.2997, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 60.0, speed_m_s: 0.0129715, curvature_1_m: -45.1337, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 70.0, speed_m_s: 0.0139581, curvature_1_m: -47.7261, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 80.0, speed_m_s: 0.0151595, curvature_1_m: -49.9308, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 90.0, speed_m_s: 0.0152561, curvature_1_m: -66.6011, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0165064, curvature_1_m: -65.1788, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 110.0, speed_m_s: 0.0163407, curvature_1_m: -101.122, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 120.0, speed_m_s: 0.0176232, curvature_1_m: -99.2184, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 130.0, speed_m_s: 0.0187678, curvature_1_m: -96.9361, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 140.0, speed_m_s: 0.0196849, curvature_1_m: -94.291, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0202726, curvature_1_m: -91.2321, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 160.0, speed_m_s: 0.0204478, curvature_1_m: -87.5316, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 170.0, speed_m_s: 0.0200773, curvature_1_m: -83.6025, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 180.0, speed_m_s: 0.0189598, curvature_1_m: -79.8463, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 190.0, speed_m_s: 0.0176692, curvature_1_m: -71.5978, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.0154365, curvature_1_m: -66.2317, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 210.0, speed_m_s: 0.011975, curvature_1_m: -64.7661, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 220.0, speed_m_s: 0.00846755, curvature_1_m: -61.7752, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 230.0, speed_m_s: 0.00645438, curvature_1_m: -53.7601, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 240.0, speed_m_s: 0.00569441, curvature_1_m: -45.1742, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.0052777, curvature_1_m: -40.513, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00722105, curvature_1_m: 62.7433, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -240.0, speed_m_s: 0.0093176, curvature_1_m: 69.8277, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -230.0, speed_m_s: 0.0130723, curvature_1_m: 71.2444, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -220.0, speed_m_s: 0.0166963, curvature_1_m: 71.7868, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -210.0, speed_m_s: 0.0195828, curvature_1_m: 73.1521, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0209666, curvature_1_m: 83.1059, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -190.0, speed_m_s: 0.0227166, curvature_1_m: 87.7684, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -180.0, speed_m_s: 0.0238012, curvature_1_m: 91.9054, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -170.0, speed_m_s: 0.0243553, curvature_1_m: 95.0202, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -160.0, speed_m_s: 0.0243444, curvature_1_m: 97.563, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.023827, curvature_1_m: 99.7724, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -140.0, speed_m_s: 0.0229148, curvature_1_m: 101.706, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -130.0, speed_m_s: 0.0217144, curvature_1_m: 103.386, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -120.0, speed_m_s: 0.0203297, curvature_1_m: 104.768, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -110.0, speed_m_s: 0.0190628, curvature_1_m: 75.4483, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0182768, curvature_1_m: 67.438, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -90.0, speed_m_s: 0.0178943, curvature_1_m: 51.0278, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -80.0, speed_m_s: 0.0167188, curvature_1_m: 51.7886, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -70.0, speed_m_s: 0.01507, curvature_1_m: 51.3328, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -60.0, speed_m_s: 0.0140015, curvature_1_m: 48.2847, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0132851, curvature_1_m: 44.1437, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -40.0, speed_m_s: 0.0127154, curvature_1_m: 39.9223, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -30.0, speed_m_s: 0.0118431, curvature_1_m: 29.7609, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -20.0, speed_m_s: 0.0112715, curvature_1_m: 23.1556, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -10.0, speed_m_s: 0.0109807, curvature_1_m: 12.1945, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0109, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 10.0, speed_m_s: 0.0109807, curvature_1_m: -12.1945, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 20.0, speed_m_s: 0.0112715, curvature_1_m: -23.1556, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 30.0, speed_m_s: 0.0118431, curvature_1_m: -29.7609, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 40.0, speed_m_s: 0.0127154, curvature_1_m: -39.9223, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0132851, curvature_1_m: -44.1437, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 60.0, speed_m_s: 0.0140015, curvature_1_m: -48.2847, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 70.0, speed_m_s: 0.01507, curvature_1_m: -51.3328, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 80.0, speed_m_s: 0.0167188, curvature_1_m: -51.7886, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 90.0, speed_m_s: 0.0178943, curvature_1_m: -51.0278, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0182768, curvature_1_m: -67.438, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 110.0, speed_m_s: 0.0190628, curvature_1_m: -75.4483, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 120.0, speed_m_s: 0.0203297, curvature_1_m: -104.768, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 130.0, speed_m_s: 0.0217144, curvature_1_m: -103.386, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 140.0, speed_m_s: 0.0229148, curvature_1_m: -101.706, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.023827, curvature_1_m: -99.7724, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 160.0, speed_m_s: 0.0243444, curvature_1_m: -97.563, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 170.0, speed_m_s: 0.0243553, curvature_1_m: -95.0202, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 180.0, speed_m_s: 0.0238012, curvature_1_m: -91.9054, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 190.0, speed_m_s: 0.0227166, curvature_1_m: -87.7684, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0209666, curvature_1_m: -83.1059, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 210.0, speed_m_s: 0.0195828, curvature_1_m: -73.1521, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 220.0, speed_m_s: 0.0166963, curvature_1_m: -71.7868, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 230.0, speed_m_s: 0.0130723, curvature_1_m: -71.2444, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 240.0, speed_m_s: 0.0093176, curvature_1_m: -69.8277, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00722105, curvature_1_m: -62.7433, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.0132852, curvature_1_m: 78.5947, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -240.0, speed_m_s: 0.0172479, curvature_1_m: 77.7764, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -230.0, speed_m_s: 0.0203556, curvature_1_m: 78.1959, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -220.0, speed_m_s: 0.0227502, curvature_1_m: 81.4975, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -210.0, speed_m_s: 0.024275, curvature_1_m: 90.4043, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0261439, curvature_1_m: 94.8611, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -190.0, speed_m_s: 0.0276785, curvature_1_m: 97.6048, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -180.0, speed_m_s: 0.0285718, curvature_1_m: 99.726, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -170.0, speed_m_s: 0.028779, curvature_1_m: 101.588, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -160.0, speed_m_s: 0.0284064, curvature_1_m: 103.225, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0275578, curvature_1_m: 104.668, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -140.0, speed_m_s: 0.0263413, curvature_1_m: 105.931, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -130.0, speed_m_s: 0.0248676, curvature_1_m: 106.989, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -120.0, speed_m_s: 0.0221267, curvature_1_m: 82.2185, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -110.0, speed_m_s: 0.0210947, curvature_1_m: 66.3844, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0201486, curvature_1_m: 67.3602, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -90.0, speed_m_s: 0.0196295, curvature_1_m: 49.812, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -80.0, speed_m_s: 0.0186112, curvature_1_m: 50.6409, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -70.0, speed_m_s: 0.0170903, curvature_1_m: 50.3081, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -60.0, speed_m_s: 0.0155171, curvature_1_m: 48.9985, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0144268, curvature_1_m: 45.7435, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -40.0, speed_m_s: 0.0139372, curvature_1_m: 40.1554, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -30.0, speed_m_s: 0.0136136, curvature_1_m: 33.7392, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -20.0, speed_m_s: 0.0134037, curvature_1_m: 25.1829, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -10.0, speed_m_s: 0.013295, curvature_1_m: 12.626, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.013267, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 10.0, speed_m_s: 0.013295, curvature_1_m: -12.626, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 20.0, speed_m_s: 0.0134037, curvature_1_m: -25.1829, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 30.0, speed_m_s: 0.0136136, curvature_1_m: -33.7392, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 40.0, speed_m_s: 0.0139372, curvature_1_m: -40.1554, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0144268, curvature_1_m: -45.7435, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 60.0, speed_m_s: 0.0155171, curvature_1_m: -48.9985, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 70.0, speed_m_s: 0.0170903, curvature_1_m: -50.3081, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 80.0, speed_m_s: 0.0186112, curvature_1_m: -50.6409, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 90.0, speed_m_s: 0.0196295, curvature_1_m: -49.812, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0201486, curvature_1_m: -67.3602, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 110.0, speed_m_s: 0.0210947, curvature_1_m: -66.3844, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 120.0, speed_m_s: 0.0221267, curvature_1_m: -82.2185, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 130.0, speed_m_s: 0.0248676, curvature_1_m: -106.989, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 140.0, speed_m_s: 0.0263413, curvature_1_m: -105.931, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0275578, curvature_1_m: -104.668, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 160.0, speed_m_s: 0.0284064, curvature_1_m: -103.225, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 170.0, speed_m_s: 0.028779, curvature_1_m: -101.588, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 180.0, speed_m_s: 0.0285718, curvature_1_m: -99.726, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 190.0, speed_m_s: 0.0276785, curvature_1_m: -97.6048, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0261439, curvature_1_m: -94.8611, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 210.0, speed_m_s: 0.024275, curvature_1_m: -90.4043, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 220.0, speed_m_s: 0.0227502, curvature_1_m: -81.4975, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 230.0, speed_m_s: 0.0203556, curvature_1_m: -78.1959, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 240.0, speed_m_s: 0.0172479, curvature_1_m: -77.7764, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.0132852, curvature_1_m: -78.5947, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.0204976, curvature_1_m: 84.0315, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -240.0, speed_m_s: 0.0234644, curvature_1_m: 83.9844, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -230.0, speed_m_s: 0.0255572, curvature_1_m: 88.6353, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -220.0, speed_m_s: 0.0272886, curvature_1_m: 96.1528, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -210.0, speed_m_s: 0.0295887, curvature_1_m: 99.4067, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0316287, curvature_1_m: 101.259, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -190.0, speed_m_s: 0.0329114, curvature_1_m: 102.807, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -180.0, speed_m_s: 0.0334417, curvature_1_m: 104.195, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -170.0, speed_m_s: 0.0333096, curvature_1_m: 105.432, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -160.0, speed_m_s: 0.0326109, curvature_1_m: 106.527, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0314513, curvature_1_m: 107.485, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -140.0, speed_m_s: 0.0299461, curvature_1_m: 108.288, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -130.0, speed_m_s: 0.0282139, curvature_1_m: 108.878, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -120.0, speed_m_s: 0.0240169, curvature_1_m: 75.9837, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -110.0, speed_m_s: 0.0229561, curvature_1_m: 65.7295, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0220604, curvature_1_m: 65.9192, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -90.0, speed_m_s: 0.0214414, curvature_1_m: 47.3851, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -80.0, speed_m_s: 0.0204857, curvature_1_m: 47.88, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -70.0, speed_m_s: 0.0194359, curvature_1_m: 47.6702, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -60.0, speed_m_s: 0.017928, curvature_1_m: 46.0618, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0165341, curvature_1_m: 43.1941, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -40.0, speed_m_s: 0.0155585, curvature_1_m: 38.8264, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -30.0, speed_m_s: 0.0149994, curvature_1_m: 32.4154, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -20.0, speed_m_s: 0.0148271, curvature_1_m: 22.723, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -10.0, speed_m_s: 0.0147433, curvature_1_m: 11.3468, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0147453, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 10.0, speed_m_s: 0.0147433, curvature_1_m: -11.3468, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 20.0, speed_m_s: 0.0148271, curvature_1_m: -22.723, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 30.0, speed_m_s: 0.0149994, curvature_1_m: -32.4154, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 40.0, speed_m_s: 0.0155585, curvature_1_m: -38.8264, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0165341, curvature_1_m: -43.1941, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 60.0, speed_m_s: 0.017928, curvature_1_m: -46.0618, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 70.0, speed_m_s: 0.0194359, curvature_1_m: -47.6702, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 80.0, speed_m_s: 0.0204857, curvature_1_m: -47.88, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 90.0, speed_m_s: 0.0214414, curvature_1_m: -47.3851, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0220604, curvature_1_m: -65.9192, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 110.0, speed_m_s: 0.0229561, curvature_1_m: -65.7295, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 120.0, speed_m_s: 0.0240169, curvature_1_m: -75.9837, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 130.0, speed_m_s: 0.0282139, curvature_1_m: -108.878, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 140.0, speed_m_s: 0.0299461, curvature_1_m: -108.288, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0314513, curvature_1_m: -107.485, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 160.0, speed_m_s: 0.0326109, curvature_1_m: -106.527, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 170.0, speed_m_s: 0.0333096, curvature_1_m: -105.432, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 180.0, speed_m_s: 0.0334417, curvature_1_m: -104.195, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 190.0, speed_m_s: 0.0329114, curvature_1_m: -102.807, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0316287, curvature_1_m: -101.259, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 210.0, speed_m_s: 0.0295887, curvature_1_m: -99.4067, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 220.0, speed_m_s: 0.0272886, curvature_1_m: -96.1528, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 230.0, speed_m_s: 0.0255572, curvature_1_m: -88.6353, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 240.0, speed_m_s: 0.0234644, curvature_1_m: -83.9844, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.0204976, curvature_1_m: -84.0315, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0260613, curvature_1_m: 89.856, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -240.0, speed_m_s: 0.0283244, curvature_1_m: 93.1235, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -230.0, speed_m_s: 0.0303332, curvature_1_m: 99.3727, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -220.0, speed_m_s: 0.0329135, curvature_1_m: 102.234, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -210.0, speed_m_s: 0.035408, curvature_1_m: 103.72, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0371932, curvature_1_m: 104.865, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -190.0, speed_m_s: 0.0381629, curvature_1_m: 105.91, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -180.0, speed_m_s: 0.0383846, curvature_1_m: 106.858, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -170.0, speed_m_s: 0.0379441, curvature_1_m: 107.702, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -160.0, speed_m_s: 0.036941, curvature_1_m: 108.438, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.03549, curvature_1_m: 109.046, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -140.0, speed_m_s: 0.0337155, curvature_1_m: 109.488, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -130.0, speed_m_s: 0.0317439, curvature_1_m: 109.68, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -120.0, speed_m_s: 0.0261376, curvature_1_m: 74.7811, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -110.0, speed_m_s: 0.0249104, curvature_1_m: 63.9638, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0240687, curvature_1_m: 63.563, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -90.0, speed_m_s: 0.0233165, curvature_1_m: 44.3194, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -80.0, speed_m_s: 0.0224271, curvature_1_m: 44.3156, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -70.0, speed_m_s: 0.0214452, curvature_1_m: 43.8, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -60.0, speed_m_s: 0.0204612, curvature_1_m: 42.3324, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0193179, curvature_1_m: 39.317, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -40.0, speed_m_s: 0.0181911, curvature_1_m: 34.5772, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -30.0, speed_m_s: 0.0174782, curvature_1_m: 27.9148, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -20.0, speed_m_s: 0.0170165, curvature_1_m: 19.5058, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -10.0, speed_m_s: 0.0168181, curvature_1_m: 9.99127, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0167837, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 10.0, speed_m_s: 0.0168181, curvature_1_m: -9.99127, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 20.0, speed_m_s: 0.0170165, curvature_1_m: -19.5058, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 30.0, speed_m_s: 0.0174782, curvature_1_m: -27.9148, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 40.0, speed_m_s: 0.0181911, curvature_1_m: -34.5772, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0193179, curvature_1_m: -39.317, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 60.0, speed_m_s: 0.0204612, curvature_1_m: -42.3324, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 70.0, speed_m_s: 0.0214452, curvature_1_m: -43.8, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 80.0, speed_m_s: 0.0224271, curvature_1_m: -44.3156, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 90.0, speed_m_s: 0.0233165, curvature_1_m: -44.3194, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0240687, curvature_1_m: -63.563, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 110.0, speed_m_s: 0.0249104, curvature_1_m: -63.9638, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 120.0, speed_m_s: 0.0261376, curvature_1_m: -74.7811, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 130.0, speed_m_s: 0.0317439, curvature_1_m: -109.68, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 140.0, speed_m_s: 0.0337155, curvature_1_m: -109.488, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.03549, curvature_1_m: -109.046, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 160.0, speed_m_s: 0.036941, curvature_1_m: -108.438, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 170.0, speed_m_s: 0.0379441, curvature_1_m: -107.702, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 180.0, speed_m_s: 0.0383846, curvature_1_m: -106.858, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 190.0, speed_m_s: 0.0381629, curvature_1_m: -105.91, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0371932, curvature_1_m: -104.865, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 210.0, speed_m_s: 0.035408, curvature_1_m: -103.72, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 220.0, speed_m_s: 0.0329135, curvature_1_m: -102.234, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 230.0, speed_m_s: 0.0303332, curvature_1_m: -99.3727, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 240.0, speed_m_s: 0.0283244, curvature_1_m: -93.1235, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0260613, curvature_1_m: -89.856, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0311463, curvature_1_m: 95.5004, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -240.0, speed_m_s: 0.0332943, curvature_1_m: 100.956, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -230.0, speed_m_s: 0.0359756, curvature_1_m: 103.868, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -220.0, speed_m_s: 0.0388348, curvature_1_m: 105.376, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -210.0, speed_m_s: 0.0412116, curvature_1_m: 106.268, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0427441, curvature_1_m: 107.053, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -190.0, speed_m_s: 0.043445, curvature_1_m: 107.783, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -180.0, speed_m_s: 0.0433882, curvature_1_m: 108.443, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -170.0, speed_m_s: 0.0426636, curvature_1_m: 109.017, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -160.0, speed_m_s: 0.0413794, curvature_1_m: 109.483, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0396605, curvature_1_m: 109.809, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -140.0, speed_m_s: 0.0376396, curvature_1_m: 109.935, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -130.0, speed_m_s: 0.030307, curvature_1_m: 80.3888, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -120.0, speed_m_s: 0.0285258, curvature_1_m: 72.5713, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -110.0, speed_m_s: 0.0270472, curvature_1_m: 61.3462, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0262591, curvature_1_m: 60.4779, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -90.0, speed_m_s: 0.0253139, curvature_1_m: 40.7979, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -80.0, speed_m_s: 0.0245211, curvature_1_m: 40.2605, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -70.0, speed_m_s: 0.0235521, curvature_1_m: 39.4666, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -60.0, speed_m_s: 0.0226074, curvature_1_m: 37.7239, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0218015, curvature_1_m: 34.6235, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -40.0, speed_m_s: 0.0212214, curvature_1_m: 29.8697, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -30.0, speed_m_s: 0.020716, curvature_1_m: 23.5955, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -20.0, speed_m_s: 0.0203319, curvature_1_m: 16.2804, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -10.0, speed_m_s: 0.0202121, curvature_1_m: 8.2666, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0202126, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 10.0, speed_m_s: 0.0202121, curvature_1_m: -8.2666, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 20.0, speed_m_s: 0.0203319, curvature_1_m: -16.2804, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 30.0, speed_m_s: 0.020716, curvature_1_m: -23.5955, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 40.0, speed_m_s: 0.0212214, curvature_1_m: -29.8697, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0218015, curvature_1_m: -34.6235, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 60.0, speed_m_s: 0.0226074, curvature_1_m: -37.7239, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 70.0, speed_m_s: 0.0235521, curvature_1_m: -39.4666, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 80.0, speed_m_s: 0.0245211, curvature_1_m: -40.2605, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 90.0, speed_m_s: 0.0253139, curvature_1_m: -40.7979, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0262591, curvature_1_m: -60.4779, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 110.0, speed_m_s: 0.0270472, curvature_1_m: -61.3462, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 120.0, speed_m_s: 0.0285258, curvature_1_m: -72.5713, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 130.0, speed_m_s: 0.030307, curvature_1_m: -80.3888, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 140.0, speed_m_s: 0.0376396, curvature_1_m: -109.935, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0396605, curvature_1_m: -109.809, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 160.0, speed_m_s: 0.0413794, curvature_1_m: -109.483, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 170.0, speed_m_s: 0.0426636, curvature_1_m: -109.017, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 180.0, speed_m_s: 0.0433882, curvature_1_m: -108.443, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 190.0, speed_m_s: 0.043445, curvature_1_m: -107.783, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0427441, curvature_1_m: -107.053, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 210.0, speed_m_s: 0.0412116, curvature_1_m: -106.268, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 220.0, speed_m_s: 0.0388348, curvature_1_m: -105.376, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 230.0, speed_m_s: 0.0359756, curvature_1_m: -103.868, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 240.0, speed_m_s: 0.0332943, curvature_1_m: -100.956, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0311463, curvature_1_m: -95.5004, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0360988, curvature_1_m: 101.341, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -240.0, speed_m_s: 0.0387727, curvature_1_m: 104.514, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -230.0, speed_m_s: 0.0418033, curvature_1_m: 106.347, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -220.0, speed_m_s: 0.0447536, curvature_1_m: 107.228, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -210.0, speed_m_s: 0.0469665, curvature_1_m: 107.83, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0482788, curvature_1_m: 108.388, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -190.0, speed_m_s: 0.0487411, curvature_1_m: 108.904, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -180.0, speed_m_s: 0.0484324, curvature_1_m: 109.357, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -170.0, speed_m_s: 0.0474499, curvature_1_m: 109.721, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -160.0, speed_m_s: 0.0459116, curvature_1_m: 109.964, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0439515, curvature_1_m: 110.038, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -140.0, speed_m_s: 0.04171, curvature_1_m: 109.87, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -130.0, speed_m_s: 0.0334053, curvature_1_m: 78.0779, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -120.0, speed_m_s: 0.0312453, curvature_1_m: 69.7508, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -110.0, speed_m_s: 0.0294169, curvature_1_m: 58.0613, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0287198, curvature_1_m: 56.8251, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -90.0, speed_m_s: 0.0279743, curvature_1_m: 54.9066, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -80.0, speed_m_s: 0.0268221, curvature_1_m: 35.8668, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -70.0, speed_m_s: 0.0259449, curvature_1_m: 34.6716, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -60.0, speed_m_s: 0.0250607, curvature_1_m: 32.6935, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0243714, curvature_1_m: 29.3084, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -40.0, speed_m_s: 0.0239454, curvature_1_m: 24.4973, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -30.0, speed_m_s: 0.0237155, curvature_1_m: 19.2968, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -20.0, speed_m_s: 0.02372, curvature_1_m: 13.263, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -10.0, speed_m_s: 0.0238392, curvature_1_m: 6.73019, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0238991, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 10.0, speed_m_s: 0.0238392, curvature_1_m: -6.73019, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 20.0, speed_m_s: 0.02372, curvature_1_m: -13.263, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 30.0, speed_m_s: 0.0237155, curvature_1_m: -19.2968, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 40.0, speed_m_s: 0.0239454, curvature_1_m: -24.4973, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0243714, curvature_1_m: -29.3084, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 60.0, speed_m_s: 0.0250607, curvature_1_m: -32.6935, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 70.0, speed_m_s: 0.0259449, curvature_1_m: -34.6716, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 80.0, speed_m_s: 0.0268221, curvature_1_m: -35.8668, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 90.0, speed_m_s: 0.0279743, curvature_1_m: -54.9066, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0287198, curvature_1_m: -56.8251, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 110.0, speed_m_s: 0.0294169, curvature_1_m: -58.0613, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 120.0, speed_m_s: 0.0312453, curvature_1_m: -69.7508, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 130.0, speed_m_s: 0.0334053, curvature_1_m: -78.0779, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 140.0, speed_m_s: 0.04171, curvature_1_m: -109.87, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0439515, curvature_1_m: -110.038, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 160.0, speed_m_s: 0.0459116, curvature_1_m: -109.964, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 170.0, speed_m_s: 0.0474499, curvature_1_m: -109.721, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 180.0, speed_m_s: 0.0484324, curvature_1_m: -109.357, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 190.0, speed_m_s: 0.0487411, curvature_1_m: -108.904, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0482788, curvature_1_m: -108.388, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 210.0, speed_m_s: 0.0469665, curvature_1_m: -107.83, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 220.0, speed_m_s: 0.0447536, curvature_1_m: -107.228, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 230.0, speed_m_s: 0.0418033, curvature_1_m: -106.347, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 240.0, speed_m_s: 0.0387727, curvature_1_m: -104.514, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0360988, curvature_1_m: -101.341, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0413554, curvature_1_m: 104.311, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -240.0, speed_m_s: 0.0443799, curvature_1_m: 106.556, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -230.0, speed_m_s: 0.0476616, curvature_1_m: 107.791, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -220.0, speed_m_s: 0.050601, curvature_1_m: 108.359, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -210.0, speed_m_s: 0.0526576, curvature_1_m: 108.786, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0537787, curvature_1_m: 109.184, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -190.0, speed_m_s: 0.0540304, curvature_1_m: 109.541, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -180.0, speed_m_s: 0.0534981, curvature_1_m: 109.83, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -170.0, speed_m_s: 0.0522871, curvature_1_m: 110.016, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -160.0, speed_m_s: 0.0505242, curvature_1_m: 110.058, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0483518, curvature_1_m: 109.894, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -140.0, speed_m_s: 0.0459172, curvature_1_m: 109.443, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -130.0, speed_m_s: 0.0379926, curvature_1_m: 81.7126, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -120.0, speed_m_s: 0.0343641, curvature_1_m: 66.8422, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -110.0, speed_m_s: 0.0320859, curvature_1_m: 54.5185, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0315244, curvature_1_m: 52.917, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -90.0, speed_m_s: 0.0309201, curvature_1_m: 50.6493, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -80.0, speed_m_s: 0.0303461, curvature_1_m: 47.6471, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -70.0, speed_m_s: 0.0287438, curvature_1_m: 29.4807, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -60.0, speed_m_s: 0.0280974, curvature_1_m: 27.055, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0276171, curvature_1_m: 23.3748, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -40.0, speed_m_s: 0.0272209, curvature_1_m: 19.7243, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -30.0, speed_m_s: 0.027073, curvature_1_m: 15.3219, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -20.0, speed_m_s: 0.027094, curvature_1_m: 10.3887, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -10.0, speed_m_s: 0.0271229, curvature_1_m: 5.22938, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0271119, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 10.0, speed_m_s: 0.0271229, curvature_1_m: -5.22938, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 20.0, speed_m_s: 0.027094, curvature_1_m: -10.3887, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 30.0, speed_m_s: 0.027073, curvature_1_m: -15.3219, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 40.0, speed_m_s: 0.0272209, curvature_1_m: -19.7243, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0276171, curvature_1_m: -23.3748, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 60.0, speed_m_s: 0.0280974, curvature_1_m: -27.055, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 70.0, speed_m_s: 0.0287438, curvature_1_m: -29.4807, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 80.0, speed_m_s: 0.0303461, curvature_1_m: -47.6471, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 90.0, speed_m_s: 0.0309201, curvature_1_m: -50.6493, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0315244, curvature_1_m: -52.917, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 110.0, speed_m_s: 0.0320859, curvature_1_m: -54.5185, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 120.0, speed_m_s: 0.0343641, curvature_1_m: -66.8422, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 130.0, speed_m_s: 0.0379926, curvature_1_m: -81.7126, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 140.0, speed_m_s: 0.0459172, curvature_1_m: -109.443, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0483518, curvature_1_m: -109.894, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 160.0, speed_m_s: 0.0505242, curvature_1_m: -110.058, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 170.0, speed_m_s: 0.0522871, curvature_1_m: -110.016, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 180.0, speed_m_s: 0.0534981, curvature_1_m: -109.83, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 190.0, speed_m_s: 0.0540304, curvature_1_m: -109.541, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0537787, curvature_1_m: -109.184, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 210.0, speed_m_s: 0.0526576, curvature_1_m: -108.786, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 220.0, speed_m_s: 0.050601, curvature_1_m: -108.359, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 230.0, speed_m_s: 0.0476616, curvature_1_m: -107.791, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 240.0, speed_m_s: 0.0443799, curvature_1_m: -106.556, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0413554, curvature_1_m: -104.311, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0467052, curvature_1_m: 106.019, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -240.0, speed_m_s: 0.0500046, curvature_1_m: 107.771, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -230.0, speed_m_s: 0.0534529, curvature_1_m: 108.652, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -220.0, speed_m_s: 0.0563434, curvature_1_m: 109.045, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -210.0, speed_m_s: 0.0582651, curvature_1_m: 109.35, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0592232, curvature_1_m: 109.626, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -190.0, speed_m_s: 0.0592935, curvature_1_m: 109.853, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -180.0, speed_m_s: 0.0585681, curvature_1_m: 109.999, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -170.0, speed_m_s: 0.0571599, curvature_1_m: 110.023, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -160.0, speed_m_s: 0.0552035, curvature_1_m: 109.873, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0528489, curvature_1_m: 109.48, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -140.0, speed_m_s: 0.0502502, curvature_1_m: 108.752, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -130.0, speed_m_s: 0.0475614, curvature_1_m: 107.555, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -120.0, speed_m_s: 0.0380715, curvature_1_m: 63.7222, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -110.0, speed_m_s: 0.0350389, curvature_1_m: 51.0045, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0346129, curvature_1_m: 49.1553, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -90.0, speed_m_s: 0.0341434, curvature_1_m: 46.5991, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -80.0, speed_m_s: 0.0337179, curvature_1_m: 43.2836, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -70.0, speed_m_s: 0.0319517, curvature_1_m: 24.2591, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -60.0, speed_m_s: 0.0316855, curvature_1_m: 21.21, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0313004, curvature_1_m: 18.3677, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -40.0, speed_m_s: 0.0309626, curvature_1_m: 15.4149, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -30.0, speed_m_s: 0.0307582, curvature_1_m: 11.9446, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -20.0, speed_m_s: 0.0306159, curvature_1_m: 8.13133, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -10.0, speed_m_s: 0.0305104, curvature_1_m: 4.10913, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0304708, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 10.0, speed_m_s: 0.0305104, curvature_1_m: -4.10913, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 20.0, speed_m_s: 0.0306159, curvature_1_m: -8.13133, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 30.0, speed_m_s: 0.0307582, curvature_1_m: -11.9446, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 40.0, speed_m_s: 0.0309626, curvature_1_m: -15.4149, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0313004, curvature_1_m: -18.3677, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 60.0, speed_m_s: 0.0316855, curvature_1_m: -21.21, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 70.0, speed_m_s: 0.0319517, curvature_1_m: -24.2591, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 80.0, speed_m_s: 0.0337179, curvature_1_m: -43.2836, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 90.0, speed_m_s: 0.0341434, curvature_1_m: -46.5991, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0346129, curvature_1_m: -49.1553, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 110.0, speed_m_s: 0.0350389, curvature_1_m: -51.0045, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 120.0, speed_m_s: 0.0380715, curvature_1_m: -63.7222, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 130.0, speed_m_s: 0.0475614, curvature_1_m: -107.555, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 140.0, speed_m_s: 0.0502502, curvature_1_m: -108.752, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0528489, curvature_1_m: -109.48, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 160.0, speed_m_s: 0.0552035, curvature_1_m: -109.873, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 170.0, speed_m_s: 0.0571599, curvature_1_m: -110.023, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 180.0, speed_m_s: 0.0585681, curvature_1_m: -109.999, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 190.0, speed_m_s: 0.0592935, curvature_1_m: -109.853, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0592232, curvature_1_m: -109.626, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 210.0, speed_m_s: 0.0582651, curvature_1_m: -109.35, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 220.0, speed_m_s: 0.0563434, curvature_1_m: -109.045, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 230.0, speed_m_s: 0.0534529, curvature_1_m: -108.652, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 240.0, speed_m_s: 0.0500046, curvature_1_m: -107.771, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0467052, curvature_1_m: -106.019, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.052028, curvature_1_m: 107.075, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -240.0, speed_m_s: 0.0555612, curvature_1_m: 108.494, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -230.0, speed_m_s: 0.0591176, curvature_1_m: 109.159, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -220.0, speed_m_s: 0.0619562, curvature_1_m: 109.44, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -210.0, speed_m_s: 0.0637686, curvature_1_m: 109.649, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0645927, curvature_1_m: 109.822, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -190.0, speed_m_s: 0.0645123, curvature_1_m: 109.933, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -180.0, speed_m_s: 0.0636258, curvature_1_m: 109.947, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -170.0, speed_m_s: 0.0620529, curvature_1_m: 109.816, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -160.0, speed_m_s: 0.0599354, curvature_1_m: 109.48, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0574296, curvature_1_m: 108.862, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -140.0, speed_m_s: 0.0546964, curvature_1_m: 107.862, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -130.0, speed_m_s: 0.0518949, curvature_1_m: 106.342, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -120.0, speed_m_s: 0.0439457, curvature_1_m: 62.8757, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -110.0, speed_m_s: 0.0426307, curvature_1_m: 58.0407, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0379927, curvature_1_m: 45.4952, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -90.0, speed_m_s: 0.0377099, curvature_1_m: 42.6668, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -80.0, speed_m_s: 0.0375084, curvature_1_m: 39.0956, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -70.0, speed_m_s: 0.0374789, curvature_1_m: 34.8398, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -60.0, speed_m_s: 0.0373874, curvature_1_m: 30.613, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.0347581, curvature_1_m: 14.6492, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -40.0, speed_m_s: 0.0344658, curvature_1_m: 12.2072, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -30.0, speed_m_s: 0.0342329, curvature_1_m: 9.45703, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -20.0, speed_m_s: 0.0340676, curvature_1_m: 6.43822, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -10.0, speed_m_s: 0.0339668, curvature_1_m: 3.25232, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.0339276, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 10.0, speed_m_s: 0.0339668, curvature_1_m: -3.25232, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 20.0, speed_m_s: 0.0340676, curvature_1_m: -6.43822, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 30.0, speed_m_s: 0.0342329, curvature_1_m: -9.45703, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 40.0, speed_m_s: 0.0344658, curvature_1_m: -12.2072, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.0347581, curvature_1_m: -14.6492, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 60.0, speed_m_s: 0.0373874, curvature_1_m: -30.613, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 70.0, speed_m_s: 0.0374789, curvature_1_m: -34.8398, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 80.0, speed_m_s: 0.0375084, curvature_1_m: -39.0956, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 90.0, speed_m_s: 0.0377099, curvature_1_m: -42.6668, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0379927, curvature_1_m: -45.4952, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 110.0, speed_m_s: 0.0426307, curvature_1_m: -58.0407, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 120.0, speed_m_s: 0.0439457, curvature_1_m: -62.8757, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 130.0, speed_m_s: 0.0518949, curvature_1_m: -106.342, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 140.0, speed_m_s: 0.0546964, curvature_1_m: -107.862, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0574296, curvature_1_m: -108.862, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 160.0, speed_m_s: 0.0599354, curvature_1_m: -109.48, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 170.0, speed_m_s: 0.0620529, curvature_1_m: -109.816, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 180.0, speed_m_s: 0.0636258, curvature_1_m: -109.947, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 190.0, speed_m_s: 0.0645123, curvature_1_m: -109.933, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0645927, curvature_1_m: -109.822, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 210.0, speed_m_s: 0.0637686, curvature_1_m: -109.649, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 220.0, speed_m_s: 0.0619562, curvature_1_m: -109.44, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 230.0, speed_m_s: 0.0591176, curvature_1_m: -109.159, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 240.0, speed_m_s: 0.0555612, curvature_1_m: -108.494, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.052028, curvature_1_m: -107.075, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0572418, curvature_1_m: 107.749, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -240.0, speed_m_s: 0.0609847, curvature_1_m: 108.912, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -230.0, speed_m_s: 0.0646186, curvature_1_m: 109.436, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -220.0, speed_m_s: 0.0674189, curvature_1_m: 109.633, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -210.0, speed_m_s: 0.0691495, curvature_1_m: 109.759, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0698696, curvature_1_m: 109.838, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -190.0, speed_m_s: 0.06967, curvature_1_m: 109.841, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -180.0, speed_m_s: 0.0686548, curvature_1_m: 109.728, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -170.0, speed_m_s: 0.0669502, curvature_1_m: 109.445, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -160.0, speed_m_s: 0.0647039, curvature_1_m: 108.926, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0620785, curvature_1_m: 108.085, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -140.0, speed_m_s: 0.0592417, curvature_1_m: 106.816, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -130.0, speed_m_s: 0.0563572, curvature_1_m: 104.982, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -120.0, speed_m_s: 0.052646, curvature_1_m: 70.471, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -110.0, speed_m_s: 0.0483126, curvature_1_m: 54.5882, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.048101, curvature_1_m: 51.2533, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -90.0, speed_m_s: 0.0417527, curvature_1_m: 38.7778, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -80.0, speed_m_s: 0.0418427, curvature_1_m: 35.0727, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -70.0, speed_m_s: 0.0419428, curvature_1_m: 31.1525, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -60.0, speed_m_s: 0.0420576, curvature_1_m: 27.1393, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.0423021, curvature_1_m: 22.7941, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -40.0, speed_m_s: 0.0427478, curvature_1_m: 18.0691, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -30.0, speed_m_s: 0.043183, curvature_1_m: 13.5844, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -20.0, speed_m_s: 0.0375848, curvature_1_m: 5.10744, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -10.0, speed_m_s: 0.0375002, curvature_1_m: 2.57959, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.0374555, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 10.0, speed_m_s: 0.0375002, curvature_1_m: -2.57959, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 20.0, speed_m_s: 0.0375848, curvature_1_m: -5.10744, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 30.0, speed_m_s: 0.043183, curvature_1_m: -13.5844, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 40.0, speed_m_s: 0.0427478, curvature_1_m: -18.0691, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.0423021, curvature_1_m: -22.7941, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 60.0, speed_m_s: 0.0420576, curvature_1_m: -27.1393, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 70.0, speed_m_s: 0.0419428, curvature_1_m: -31.1525, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 80.0, speed_m_s: 0.0418427, curvature_1_m: -35.0727, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 90.0, speed_m_s: 0.0417527, curvature_1_m: -38.7778, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.048101, curvature_1_m: -51.2533, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 110.0, speed_m_s: 0.0483126, curvature_1_m: -54.5882, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 120.0, speed_m_s: 0.052646, curvature_1_m: -70.471, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 130.0, speed_m_s: 0.0563572, curvature_1_m: -104.982, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 140.0, speed_m_s: 0.0592417, curvature_1_m: -106.816, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0620785, curvature_1_m: -108.085, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 160.0, speed_m_s: 0.0647039, curvature_1_m: -108.926, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 170.0, speed_m_s: 0.0669502, curvature_1_m: -109.445, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 180.0, speed_m_s: 0.0686548, curvature_1_m: -109.728, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 190.0, speed_m_s: 0.06967, curvature_1_m: -109.841, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0698696, curvature_1_m: -109.838, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 210.0, speed_m_s: 0.0691495, curvature_1_m: -109.759, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 220.0, speed_m_s: 0.0674189, curvature_1_m: -109.633, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 230.0, speed_m_s: 0.0646186, curvature_1_m: -109.436, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 240.0, speed_m_s: 0.0609847, curvature_1_m: -108.912, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0572418, curvature_1_m: -107.749, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0622901, curvature_1_m: 108.179, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -240.0, speed_m_s: 0.0662291, curvature_1_m: 109.128, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -230.0, speed_m_s: 0.0699299, curvature_1_m: 109.554, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -220.0, speed_m_s: 0.0727134, curvature_1_m: 109.679, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -210.0, speed_m_s: 0.0743911, curvature_1_m: 109.727, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0750375, curvature_1_m: 109.715, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -190.0, speed_m_s: 0.0747503, curvature_1_m: 109.613, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -180.0, speed_m_s: 0.0736388, curvature_1_m: 109.374, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -170.0, speed_m_s: 0.0718348, curvature_1_m: 108.941, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -160.0, speed_m_s: 0.0694923, curvature_1_m: 108.238, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0667804, curvature_1_m: 107.177, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -140.0, speed_m_s: 0.0638715, curvature_1_m: 105.645, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -130.0, speed_m_s: 0.0609352, curvature_1_m: 103.504, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -120.0, speed_m_s: 0.058152, curvature_1_m: 100.564, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -110.0, speed_m_s: 0.0574472, curvature_1_m: 58.5097, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0543785, curvature_1_m: 47.8552, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -90.0, speed_m_s: 0.0465873, curvature_1_m: 34.7705, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -80.0, speed_m_s: 0.0470973, curvature_1_m: 31.2915, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -70.0, speed_m_s: 0.0474547, curvature_1_m: 27.8308, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -60.0, speed_m_s: 0.04787, curvature_1_m: 24.0289, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.0484243, curvature_1_m: 19.8746, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -40.0, speed_m_s: 0.0489716, curvature_1_m: 15.8635, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -30.0, speed_m_s: 0.0494457, curvature_1_m: 12.0042, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -20.0, speed_m_s: 0.0498679, curvature_1_m: 8.06917, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -10.0, speed_m_s: 0.0502271, curvature_1_m: 4.08281, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.0503446, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 10.0, speed_m_s: 0.0502271, curvature_1_m: -4.08281, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 20.0, speed_m_s: 0.0498679, curvature_1_m: -8.06917, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 30.0, speed_m_s: 0.0494457, curvature_1_m: -12.0042, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 40.0, speed_m_s: 0.0489716, curvature_1_m: -15.8635, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.0484243, curvature_1_m: -19.8746, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 60.0, speed_m_s: 0.04787, curvature_1_m: -24.0289, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 70.0, speed_m_s: 0.0474547, curvature_1_m: -27.8308, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 80.0, speed_m_s: 0.0470973, curvature_1_m: -31.2915, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 90.0, speed_m_s: 0.0465873, curvature_1_m: -34.7705, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0543785, curvature_1_m: -47.8552, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 110.0, speed_m_s: 0.0574472, curvature_1_m: -58.5097, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 120.0, speed_m_s: 0.058152, curvature_1_m: -100.564, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 130.0, speed_m_s: 0.0609352, curvature_1_m: -103.504, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 140.0, speed_m_s: 0.0638715, curvature_1_m: -105.645, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0667804, curvature_1_m: -107.177, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 160.0, speed_m_s: 0.0694923, curvature_1_m: -108.238, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 170.0, speed_m_s: 0.0718348, curvature_1_m: -108.941, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 180.0, speed_m_s: 0.0736388, curvature_1_m: -109.374, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 190.0, speed_m_s: 0.0747503, curvature_1_m: -109.613, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0750375, curvature_1_m: -109.715, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 210.0, speed_m_s: 0.0743911, curvature_1_m: -109.727, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 220.0, speed_m_s: 0.0727134, curvature_1_m: -109.679, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 230.0, speed_m_s: 0.0699299, curvature_1_m: -109.554, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 240.0, speed_m_s: 0.0662291, curvature_1_m: -109.128, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0622901, curvature_1_m: -108.179, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0671404, curvature_1_m: 108.433, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -240.0, speed_m_s: 0.0712633, curvature_1_m: 109.2, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -230.0, speed_m_s: 0.0750315, curvature_1_m: 109.552, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -220.0, speed_m_s: 0.0778234, curvature_1_m: 109.61, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -210.0, speed_m_s: 0.0794775, curvature_1_m: 109.582, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0800805, curvature_1_m: 109.48, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -190.0, speed_m_s: 0.079736, curvature_1_m: 109.273, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -180.0, speed_m_s: 0.0785605, curvature_1_m: 108.908, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -170.0, speed_m_s: 0.0766899, curvature_1_m: 108.323, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -160.0, speed_m_s: 0.074284, curvature_1_m: 107.439, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0715178, curvature_1_m: 106.158, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -140.0, speed_m_s: 0.0685704, curvature_1_m: 104.366, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -130.0, speed_m_s: 0.0656158, curvature_1_m: 101.924, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -120.0, speed_m_s: 0.0628311, curvature_1_m: 98.664, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -110.0, speed_m_s: 0.060434, curvature_1_m: 94.3427, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.062646, curvature_1_m: 48.3682, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -90.0, speed_m_s: 0.0616983, curvature_1_m: 40.6464, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -80.0, speed_m_s: 0.0577501, curvature_1_m: 33.7173, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -70.0, speed_m_s: 0.0536053, curvature_1_m: 24.9899, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -60.0, speed_m_s: 0.0542317, curvature_1_m: 21.2914, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.0549074, curvature_1_m: 17.5219, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -40.0, speed_m_s: 0.055409, curvature_1_m: 14.2042, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -30.0, speed_m_s: 0.0559453, curvature_1_m: 10.7582, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -20.0, speed_m_s: 0.0563533, curvature_1_m: 7.25266, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -10.0, speed_m_s: 0.0566994, curvature_1_m: 3.65729, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.0567968, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 10.0, speed_m_s: 0.0566994, curvature_1_m: -3.65729, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 20.0, speed_m_s: 0.0563533, curvature_1_m: -7.25266, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 30.0, speed_m_s: 0.0559453, curvature_1_m: -10.7582, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 40.0, speed_m_s: 0.055409, curvature_1_m: -14.2042, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.0549074, curvature_1_m: -17.5219, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 60.0, speed_m_s: 0.0542317, curvature_1_m: -21.2914, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 70.0, speed_m_s: 0.0536053, curvature_1_m: -24.9899, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 80.0, speed_m_s: 0.0577501, curvature_1_m: -33.7173, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 90.0, speed_m_s: 0.0616983, curvature_1_m: -40.6464, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.062646, curvature_1_m: -48.3682, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 110.0, speed_m_s: 0.060434, curvature_1_m: -94.3427, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 120.0, speed_m_s: 0.0628311, curvature_1_m: -98.664, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 130.0, speed_m_s: 0.0656158, curvature_1_m: -101.924, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 140.0, speed_m_s: 0.0685704, curvature_1_m: -104.366, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0715178, curvature_1_m: -106.158, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 160.0, speed_m_s: 0.074284, curvature_1_m: -107.439, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 170.0, speed_m_s: 0.0766899, curvature_1_m: -108.323, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 180.0, speed_m_s: 0.0785605, curvature_1_m: -108.908, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 190.0, speed_m_s: 0.079736, curvature_1_m: -109.273, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0800805, curvature_1_m: -109.48, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 210.0, speed_m_s: 0.0794775, curvature_1_m: -109.582, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 220.0, speed_m_s: 0.0778234, curvature_1_m: -109.61, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 230.0, speed_m_s: 0.0750315, curvature_1_m: -109.552, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 240.0, speed_m_s: 0.0712633, curvature_1_m: -109.2, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0671404, curvature_1_m: -108.433, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0717822, curvature_1_m: 108.536, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -240.0, speed_m_s: 0.0760664, curvature_1_m: 109.161, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -230.0, speed_m_s: 0.0799067, curvature_1_m: 109.455, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -220.0, speed_m_s: 0.0827337, curvature_1_m: 109.448, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -210.0, speed_m_s: 0.0843938, curvature_1_m: 109.342, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0849822, curvature_1_m: 109.151, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -190.0, speed_m_s: 0.0846114, curvature_1_m: 108.836, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -180.0, speed_m_s: 0.0834027, curvature_1_m: 108.344, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -170.0, speed_m_s: 0.0814982, curvature_1_m: 107.606, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -160.0, speed_m_s: 0.0790626, curvature_1_m: 106.537, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0762762, curvature_1_m: 105.038, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -140.0, speed_m_s: 0.0733243, curvature_1_m: 102.988, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -130.0, speed_m_s: 0.0703855, curvature_1_m: 100.256, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -120.0, speed_m_s: 0.0676371, curvature_1_m: 96.6828, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -110.0, speed_m_s: 0.0652822, curvature_1_m: 92.0744, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.0635189, curvature_1_m: 86.244, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -90.0, speed_m_s: 0.0703885, curvature_1_m: 46.664, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -80.0, speed_m_s: 0.0698327, curvature_1_m: 33.8546, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -70.0, speed_m_s: 0.070527, curvature_1_m: 29.5345, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -60.0, speed_m_s: 0.0609272, curvature_1_m: 18.8313, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.0615043, curvature_1_m: 15.8795, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -40.0, speed_m_s: 0.0620459, curvature_1_m: 12.8704, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -30.0, speed_m_s: 0.0625598, curvature_1_m: 9.76285, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -20.0, speed_m_s: 0.0630155, curvature_1_m: 6.5733, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -10.0, speed_m_s: 0.0632656, curvature_1_m: 3.3012, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.0633479, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 10.0, speed_m_s: 0.0632656, curvature_1_m: -3.3012, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 20.0, speed_m_s: 0.0630155, curvature_1_m: -6.5733, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 30.0, speed_m_s: 0.0625598, curvature_1_m: -9.76285, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 40.0, speed_m_s: 0.0620459, curvature_1_m: -12.8704, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.0615043, curvature_1_m: -15.8795, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 60.0, speed_m_s: 0.0609272, curvature_1_m: -18.8313, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 70.0, speed_m_s: 0.070527, curvature_1_m: -29.5345, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 80.0, speed_m_s: 0.0698327, curvature_1_m: -33.8546, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 90.0, speed_m_s: 0.0703885, curvature_1_m: -46.664, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.0635189, curvature_1_m: -86.244, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 110.0, speed_m_s: 0.0652822, curvature_1_m: -92.0744, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 120.0, speed_m_s: 0.0676371, curvature_1_m: -96.6828, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 130.0, speed_m_s: 0.0703855, curvature_1_m: -100.256, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 140.0, speed_m_s: 0.0733243, curvature_1_m: -102.988, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0762762, curvature_1_m: -105.038, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 160.0, speed_m_s: 0.0790626, curvature_1_m: -106.537, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 170.0, speed_m_s: 0.0814982, curvature_1_m: -107.606, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 180.0, speed_m_s: 0.0834027, curvature_1_m: -108.344, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 190.0, speed_m_s: 0.0846114, curvature_1_m: -108.836, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0849822, curvature_1_m: -109.151, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 210.0, speed_m_s: 0.0843938, curvature_1_m: -109.342, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 220.0, speed_m_s: 0.0827337, curvature_1_m: -109.448, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 230.0, speed_m_s: 0.0799067, curvature_1_m: -109.455, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 240.0, speed_m_s: 0.0760664, curvature_1_m: -109.161, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0717822, curvature_1_m: -108.536, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0762111, curvature_1_m: 108.504, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -240.0, speed_m_s: 0.0806245, curvature_1_m: 109.029, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -230.0, speed_m_s: 0.0845406, curvature_1_m: 109.279, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -220.0, speed_m_s: 0.0874306, curvature_1_m: 109.206, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -210.0, speed_m_s: 0.0891249, curvature_1_m: 109.021, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0897279, curvature_1_m: 108.736, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -190.0, speed_m_s: 0.0893598, curvature_1_m: 108.312, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -180.0, speed_m_s: 0.0881485, curvature_1_m: 107.69, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -170.0, speed_m_s: 0.0862422, curvature_1_m: 106.796, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -160.0, speed_m_s: 0.0838112, curvature_1_m: 105.542, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0810403, curvature_1_m: 103.823, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -140.0, speed_m_s: 0.0781197, curvature_1_m: 101.52, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -130.0, speed_m_s: 0.0752331, curvature_1_m: 98.5007, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -120.0, speed_m_s: 0.0725582, curvature_1_m: 94.6267, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -110.0, speed_m_s: 0.0702871, curvature_1_m: 89.7385, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.0686223, curvature_1_m: 83.6843, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -90.0, speed_m_s: 0.0676756, curvature_1_m: 76.4454, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -80.0, speed_m_s: 0.0783085, curvature_1_m: 40.615, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -70.0, speed_m_s: 0.0781867, curvature_1_m: 28.2893, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -60.0, speed_m_s: 0.0793295, curvature_1_m: 23.7348, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.0804994, curvature_1_m: 19.4215, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -40.0, speed_m_s: 0.0748512, curvature_1_m: 14.3802, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -30.0, speed_m_s: 0.0693556, curvature_1_m: 8.93743, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -20.0, speed_m_s: 0.069705, curvature_1_m: 6.00377, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -10.0, speed_m_s: 0.0699976, curvature_1_m: 3.00859, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.0700761, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 10.0, speed_m_s: 0.0699976, curvature_1_m: -3.00859, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 20.0, speed_m_s: 0.069705, curvature_1_m: -6.00377, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 30.0, speed_m_s: 0.0693556, curvature_1_m: -8.93743, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 40.0, speed_m_s: 0.0748512, curvature_1_m: -14.3802, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.0804994, curvature_1_m: -19.4215, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 60.0, speed_m_s: 0.0793295, curvature_1_m: -23.7348, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 70.0, speed_m_s: 0.0781867, curvature_1_m: -28.2893, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 80.0, speed_m_s: 0.0783085, curvature_1_m: -40.615, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 90.0, speed_m_s: 0.0676756, curvature_1_m: -76.4454, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.0686223, curvature_1_m: -83.6843, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 110.0, speed_m_s: 0.0702871, curvature_1_m: -89.7385, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 120.0, speed_m_s: 0.0725582, curvature_1_m: -94.6267, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 130.0, speed_m_s: 0.0752331, curvature_1_m: -98.5007, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 140.0, speed_m_s: 0.0781197, curvature_1_m: -101.52, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0810403, curvature_1_m: -103.823, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 160.0, speed_m_s: 0.0838112, curvature_1_m: -105.542, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 170.0, speed_m_s: 0.0862422, curvature_1_m: -106.796, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 180.0, speed_m_s: 0.0881485, curvature_1_m: -107.69, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 190.0, speed_m_s: 0.0893598, curvature_1_m: -108.312, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0897279, curvature_1_m: -108.736, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 210.0, speed_m_s: 0.0891249, curvature_1_m: -109.021, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 220.0, speed_m_s: 0.0874306, curvature_1_m: -109.206, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 230.0, speed_m_s: 0.0845406, curvature_1_m: -109.279, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 240.0, speed_m_s: 0.0806245, curvature_1_m: -109.029, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0762111, curvature_1_m: -108.504, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 7.6309, speed_m_s: 0.000763868}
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
    - [94.8340466304679, 94.8340466304679, 88.61115018074636, 56.60751653136877, 56.60751653136877, 56.60751653136877, 56.60751653136877,
      56.60751653136877, 56.60751653136877, 56.60751653136877, 56.60751653136877, 56.60751653136877, 56.60751653136877, 56.60751653136877,
      56.60751653136877, 56.60751653136877, 56.60751653136877, 56.60751653136877, 38.963886574657195, 38.58959655479798, 38.58959655479798,
      38.58959655479798, 38.58959655479798, 38.58959655479798, 11.569901788027849, -6.110667527536862e-13, -11.569901788027842,
      -38.58959655479823, -38.58959655479823, -38.58959655479823, -38.58959655479823, -38.58959655479823, -38.963886574656975,
      -56.607516531368965, -56.607516531368965, -56.607516531368965, -56.607516531368965, -56.607516531368965, -56.607516531368965,
      -56.607516531368965, -56.607516531368965, -56.607516531368965, -56.607516531368965, -56.607516531368965, -56.607516531368965,
      -56.607516531368965, -56.607516531368965, -56.607516531368965, -88.61115018074688, -94.83404663046849, -94.83404663046849]
    - [62.060015478906735, 62.060015478906735, 62.060015478906735, 62.060015478906735, 62.060015478906735, 62.060015478906735,
      62.060015478906735, 62.060015478906735, 62.060015478906735, 62.060015478906735, 62.060015478906735, 62.060015478906735,
      62.060015478906735, 62.060015478906735, 62.060015478906735, 62.060015478906735, 62.060015478906735, 46.57737319419668,
      39.5555706291135, 39.5555706291135, 37.9150359559731, 37.9150359559731, 37.9150359559731, 17.025108245839164, 3.3956033874297162,
      -2.913225216616411e-13, -3.3956033874288423, -17.025108245838467, -37.91503595597277, -37.91503595597277, -37.91503595597277,
      -39.555570629113944, -39.555570629113944, -46.577373194195474, -62.06001547890584, -62.06001547890584, -62.06001547890584,
      -62.06001547890584, -62.06001547890584, -62.06001547890584, -62.06001547890584, -62.06001547890584, -62.06001547890584,
      -62.06001547890584, -62.06001547890584, -62.06001547890584, -62.06001547890584, -62.06001547890584, -62.06001547890584,
      -62.06001547890584, -62.06001547890584]
    - [68.22937370574519, 68.22937370574519, 68.22937370574519, 68.22937370574519, 68.22937370574519, 68.22937370574519, 68.22937370574519,
      68.22937370574519, 68.22937370574519, 68.22937370574519, 68.22937370574519, 68.22937370574519, 68.22937370574519, 68.22937370574519,
      68.22937370574519, 68.22937370574519, 68.22937370574519, 47.931110062725324, 42.201386528917595, 42.201386528917595,
      38.3811029027121, 38.06834261399313, 38.06834261399313, 22.158820562991984, 10.55584134358137, -4.973799150320701e-13,
      -10.555841343581804, -22.158820562991863, -38.068342613993394, -38.068342613993394, -38.381102902712286, -42.20138652891783,
      -42.20138652891783, -47.93111006272599, -68.22937370574584, -68.22937370574584, -68.22937370574584, -68.22937370574584,
      -68.22937370574584, -68.22937370574584, -68.22937370574584, -68.22937370574584, -68.22937370574584, -68.22937370574584,
      -68.22937370574584, -68.22937370574584, -68.22937370574584, -68.22937370574584, -68.22937370574584, -68.22937370574584,
      -68.22937370574584]
    - [81.0448255307768, 81.0448255307768, 81.0448255307768, 81.0448255307768, 81.0448255307768, 81.0448255307768, 81.0448255307768,
      81.0448255307768, 81.0448255307768, 81.0448255307768, 81.0448255307768, 81.0448255307768, 81.0448255307768, 81.0448255307768,
      81.0448255307768, 78.89418188194321, 64.85782066377199, 51.940915234105375, 50.66841595229528, 48.099081000756314, 44.3455731953245,
      36.69055272118021, 30.77458687389781, 28.735119944982465, 17.20401373472162, 2.3447910280083306e-13, -17.204013734720355,
      -28.735119944982024, -30.77458687389747, -36.69055272117962, -44.34557319532449, -48.09908100075614, -50.66841595229484,
      -51.94091523410582, -64.85782066377297, -78.89418188194313, -81.04482553077803, -81.04482553077803, -81.04482553077803,
      -81.04482553077803, -81.04482553077803, -81.04482553077803, -81.04482553077803, -81.04482553077803, -81.04482553077803,
      -81.04482553077803, -81.04482553077803, -81.04482553077803, -81.04482553077803, -81.04482553077803, -81.04482553077803]
    - [92.9717621617987, 92.9717621617987, 92.9717621617987, 92.9717621617987, 92.9717621617987, 92.9717621617987, 92.9717621617987,
      92.9717621617987, 92.9717621617987, 92.9717621617987, 92.9717621617987, 92.9717621617987, 92.9717621617987, 92.9717621617987,
      76.16198345967877, 71.11473496458703, 51.43965797081441, 51.43965797081441, 51.43965797081441, 51.43965797081441, 46.57583082094568,
      43.900765173711704, 30.852513907941823, 23.79186504843414, 11.425672119179815, -1.2789769243681803e-13, -11.425672119179787,
      -23.791865048434452, -30.85251390794206, -43.900765173712244, -46.575830820945946, -51.43965797081485, -51.43965797081485,
      -51.43965797081485, -51.43965797081485, -71.11473496458711, -76.16198345967902, -92.97176216179929, -92.97176216179929,
      -92.97176216179929, -92.97176216179929, -92.97176216179929, -92.97176216179929, -92.97176216179929, -92.97176216179929,
      -92.97176216179929, -92.97176216179929, -92.97176216179929, -92.97176216179929, -92.97176216179929, -92.97176216179929]
    - [100.88343948571233, 100.88343948571233, 100.88343948571233, 100.88343948571233, 100.88343948571233, 100.88343948571233,
      100.88343948571233, 100.88343948571233, 100.88343948571233, 100.88343948571233, 100.88343948571233, 100.88343948571233,
      100.88343948571233, 96.8990423760455, 64.54724625114909, 64.54724625114909, 49.032449846875565, 49.032449846875565,
      49.032449846875565, 49.032449846875565, 46.11507339986274, 41.458433906837676, 37.24100266323824, 28.175360384641742,
      13.459340486606642, 4.725109192804666e-13, -13.459340486606205, -28.175360384641394, -37.24100266323788, -41.4584339068375,
      -46.115073399862695, -49.03244984687577, -49.03244984687577, -49.03244984687577, -49.03244984687577, -64.54724625114969,
      -64.54724625114969, -96.899042376045, -100.88343948571315, -100.88343948571315, -100.88343948571315, -100.88343948571315,
      -100.88343948571315, -100.88343948571315, -100.88343948571315, -100.88343948571315, -100.88343948571315, -100.88343948571315,
      -100.88343948571315, -100.88343948571315, -100.88343948571315]
    - [105.29671036804103, 105.29671036804103, 105.29671036804103, 105.29671036804103, 105.29671036804103, 105.29671036804103,
      105.29671036804103, 105.29671036804103, 105.29671036804103, 105.29671036804103, 105.29671036804103, 105.29671036804103,
      105.29671036804103, 89.25072215868279, 64.43745012481902, 64.43745012481902, 46.23245950307053, 45.1554707406506, 45.1554707406506,
      44.82880359495553, 41.438127405612704, 37.31657401208366, 30.31783308568721, 20.483943631841917, 10.39128788431146,
      -1.8474111129762605e-13, -10.39128788431183, -20.483943631842365, -30.317833085687703, -37.31657401208409, -41.43812740561292,
      -44.828803594955765, -45.15547074065068, -45.15547074065068, -46.23245950307065, -64.43745012481907, -64.43745012481907,
      -89.25072215868278, -105.29671036804116, -105.29671036804116, -105.29671036804116, -105.29671036804116, -105.29671036804116,
      -105.29671036804116, -105.29671036804116, -105.29671036804116, -105.29671036804116, -105.29671036804116, -105.29671036804116,
      -105.29671036804116, -105.29671036804116]
    - [107.0853916439917, 107.0853916439917, 107.0853916439917, 107.0853916439917, 107.0853916439917, 107.0853916439917, 107.0853916439917,
      107.0853916439917, 107.0853916439917, 107.0853916439917, 107.0853916439917, 107.0853916439917, 107.0853916439917, 79.24077274425878,
      62.60185378619088, 62.60185378619088, 49.41162544036701, 39.39272729836247, 39.39272729836247, 39.39272729836247, 36.48766794802485,
      32.1102861155185, 25.48127819082675, 17.762519495093485, 9.15970084581361, -1.7053025658242404e-13, -9.15970084581408,
      -17.762519495094026, -25.481278190827425, -32.110286115518704, -36.48766794802529, -39.39272729836303, -39.39272729836303,
      -39.39272729836303, -49.41162544036736, -62.60185378619167, -62.60185378619167, -79.24077274425986, -107.08539164399275,
      -107.08539164399275, -107.08539164399275, -107.08539164399275, -107.08539164399275, -107.08539164399275, -107.08539164399275,
      -107.08539164399275, -107.08539164399275, -107.08539164399275, -107.08539164399275, -107.08539164399275, -107.08539164399275]
    - [108.57745339537917, 108.57745339537917, 108.57745339537917, 108.57745339537917, 108.57745339537917, 108.57745339537917,
      108.57745339537917, 108.57745339537917, 108.57745339537917, 108.57745339537917, 108.57745339537917, 108.57745339537917,
      106.25404905815893, 74.65033632587638, 60.337285791551025, 57.737945091373845, 57.737945091373845, 40.96170683782881,
      34.08661296915994, 34.08661296915994, 31.034368081612676, 24.699029205700207, 19.80972933442451, 13.777461612867775,
      7.000348696597882, 4.831690603168681e-13, -7.00034869659666, -13.777461612866716, -19.809729334423068, -24.69902920569929,
      -31.034368081611817, -34.08661296915872, -34.08661296915872, -40.96170683782634, -57.737945091372794, -57.737945091372794,
      -60.337285791550144, -74.65033632587563, -106.25404905815687, -108.5774533953783, -108.5774533953783, -108.5774533953783,
      -108.5774533953783, -108.5774533953783, -108.5774533953783, -108.5774533953783, -108.5774533953783, -108.5774533953783,
      -108.5774533953783, -108.5774533953783, -108.5774533953783]
    - [109.13793261171608, 109.13793261171608, 109.13793261171608, 109.13793261171608, 109.13793261171608, 109.13793261171608,
      109.13793261171608, 109.13793261171608, 109.13793261171608, 109.13793261171608, 109.13793261171608, 109.13793261171608,
      109.13793261171608, 73.96104309971933, 54.647684154215824, 52.324018727126024, 52.324018727126024, 52.324018727126024,
      29.53626198435183, 23.941881090852398, 23.941881090852398, 20.84173876875638, 15.932544445303158, 10.263558134984464,
      4.928621849784662, -6.039613253960852e-13, -4.928621849786111, -10.26355813498602, -15.932544445304337, -20.841738768757587,
      -23.94188109085318, -23.94188109085318, -29.53626198435311, -52.32401872712692, -52.32401872712692, -52.32401872712692,
      -54.6476841542159, -73.96104309971949, -109.13793261171637, -109.13793261171637, -109.13793261171637, -109.13793261171637,
      -109.13793261171637, -109.13793261171637, -109.13793261171637, -109.13793261171637, -109.13793261171637, -109.13793261171637,
      -109.13793261171637, -109.13793261171637, -109.13793261171637]
    - [109.4326309508796, 109.4326309508796, 109.4326309508796, 109.4326309508796, 109.4326309508796, 109.4326309508796, 109.4326309508796,
      109.4326309508796, 109.4326309508796, 109.4326309508796, 109.4326309508796, 109.4326309508796, 109.4326309508796, 78.31220155989774,
      48.21684068235875, 48.21684068235875, 45.390327841941655, 45.390327841941655, 33.741295962098505, 20.993267687419575,
      14.971049593015877, 12.093776314401396, 10.00763985320804, 8.30272261463196, 4.560334858443667, 5.684341886080802e-14,
      -4.560334858443021, -8.302722614631591, -10.007639853207863, -12.093776314400984, -14.971049593015891, -20.993267687419674,
      -33.74129596209872, -45.39032784194171, -45.39032784194171, -48.21684068235902, -48.21684068235902, -78.31220155989806,
      -109.43263095087957, -109.43263095087957, -109.43263095087957, -109.43263095087957, -109.43263095087957, -109.43263095087957,
      -109.43263095087957, -109.43263095087957, -109.43263095087957, -109.43263095087957, -109.43263095087957, -109.43263095087957,
      -109.43263095087957]
    - [109.32809730666825, 109.32809730666825, 109.32809730666825, 109.32809730666825, 109.32809730666825, 109.32809730666825,
      109.32809730666825, 109.32809730666825, 109.32809730666825, 109.32809730666825, 109.19523678356597, 109.06057928373846,
      109.06057928373846, 86.1009611887739, 49.21664987809329, 49.21664987809329, 42.73007148538106, 39.107585484770084, 38.087217679406734,
      34.74154352786829, 21.65882013021337, 13.828788439544688, 11.831473390085733, 3.9443768752268724, 2.154982755948403,
      2.3447910280083306e-13, -2.1549827559483745, -3.944376875226709, -11.831473390085932, -13.828788439545256, -21.65882013021428,
      -34.741543527868885, -38.08721767940776, -39.107585484771235, -42.730071485382325, -49.216649878094216, -49.216649878094216,
      -86.10096118877597, -109.06057928373966, -109.06057928373966, -109.19523678356614, -109.32809730666827, -109.32809730666827,
      -109.32809730666827, -109.32809730666827, -109.32809730666827, -109.32809730666827, -109.32809730666827, -109.32809730666827,
      -109.32809730666827, -109.32809730666827]
    - [109.4387499065044, 109.4387499065044, 109.4387499065044, 109.4387499065044, 109.4387499065044, 109.4387499065044, 109.4387499065044,
      109.4387499065044, 109.4387499065044, 109.4387499065044, 108.18105863318486, 106.67645664320405, 106.67645664320405,
      102.96651263051467, 65.35393212669031, 48.678187674076725, 36.87131019158765, 30.77430650583151, 28.430053106169503,
      25.644086339141275, 23.900403770146916, 20.567149871122282, 16.499444477257576, 6.801305758737854, 3.6211971419104287,
      -1.8474111129762605e-13, -3.6211971419105637, -6.801305758738209, -16.499444477257796, -20.567149871122872, -23.90040377014798,
      -25.64408633914163, -28.430053106170284, -30.774306505831795, -36.871310191588265, -48.67818767407783, -65.35393212669155,
      -102.9665126305167, -106.67645664320449, -106.67645664320449, -108.1810586331858, -109.43874990650481, -109.43874990650481,
      -109.43874990650481, -109.43874990650481, -109.43874990650481, -109.43874990650481, -109.43874990650481, -109.43874990650481,
      -109.43874990650481, -109.43874990650481]
    - [109.32651672425634, 109.32651672425634, 109.32651672425634, 109.32651672425634, 109.32651672425634, 109.32651672425634,
      109.32651672425634, 109.32651672425634, 109.16106179265591, 108.14538517563905, 107.5988431883534, 105.68869135549666,
      103.87615013859819, 103.87615013859819, 97.49143109087797, 61.377318198361635, 35.88025646448922, 35.88025646448922,
      26.601370546740014, 21.70441851907752, 18.68187356666035, 13.244025572697865, 10.181231905069005, 8.574633064642818,
      4.743169976705339, 4.334310688136611e-13, -4.74316997670487, -8.574633064642114, -10.181231905068373, -13.244025572697417,
      -18.68187356665961, -21.704418519078416, -26.601370546741734, -35.88025646448928, -35.88025646448928, -61.37731819836162,
      -97.49143109087817, -103.87615013859806, -103.87615013859806, -105.68869135549772, -107.5988431883521, -108.14538517563957,
      -109.16106179265529, -109.32651672425612, -109.32651672425612, -109.32651672425612, -109.32651672425612, -109.32651672425612,
      -109.32651672425612, -109.32651672425612, -109.32651672425612]
    - [109.23755183817012, 109.23755183817012, 109.23755183817012, 109.23755183817012, 109.23755183817012, 109.23755183817012,
      109.23755183817012, 108.95837378231579, 108.27492087717184, 107.48650519955005, 106.25872184918289, 104.61655074420811,
      101.66144204166947, 98.5834554009474, 98.5834554009474, 88.67684370810635, 51.47058483574601, 33.231988526854565, 32.13367913102471,
      19.200121368258237, 15.94174773785825, 14.798378148648226, 10.886779294300965, 6.692743698267066, 2.895638449709523,
      -1.4210854715202004e-14, -2.895638449709786, -6.692743698267108, -10.886779294300986, -14.79837814864917, -15.941747737857625,
      -19.200121368258856, -32.133679131025154, -33.23198852685406, -51.470584835745555, -88.67684370810636, -98.58345540094675,
      -98.58345540094675, -101.66144204166913, -104.61655074420658, -106.25872184918299, -107.4865051995495, -108.27492087717005,
      -108.9583737823151, -109.23755183816917, -109.23755183816917, -109.23755183816917, -109.23755183816917, -109.23755183816917,
      -109.23755183816917, -109.23755183816917]
    - [109.07399783941739, 109.07399783941739, 109.07399783941739, 109.07399783941739, 109.07399783941739, 109.07399783941739,
      109.03345467239322, 108.35841145989843, 107.77446538533711, 106.89956903100062, 105.38832326931919, 103.87015523204346,
      101.71889889254659, 95.10118546423082, 94.3213085941347, 94.3213085941347, 64.75057678268085, 34.90174856510204, 33.71027581532209,
      21.561127972083035, 14.655901844290831, 12.476999871040505, 9.074991495871288, 6.514715802029279, 3.611581780079952,
      -2.7000623958883807e-13, -3.611581780080485, -6.514715802029954, -9.074991495871672, -12.476999871040988, -14.655901844291392,
      -21.561127972083526, -33.71027581532137, -34.90174856510279, -64.75057678268075, -94.32130859413479, -94.32130859413479,
      -95.10118546423077, -101.71889889254632, -103.87015523204296, -105.38832326931835, -106.89956903099984, -107.7744653853371,
      -108.35841145989866, -109.03345467239251, -109.07399783941719, -109.07399783941719, -109.07399783941719, -109.07399783941719,
      -109.07399783941719, -109.07399783941719]
    - [109.01233733677188, 109.01233733677188, 109.01233733677188, 109.01233733677188, 109.01233733677188, 109.01233733677188,
      108.69836701081991, 108.20190079292684, 107.52986755563501, 106.46154201914527, 105.11608652521389, 102.91485144682011,
      100.65576571864969, 96.32833718853894, 93.2423851914836, 84.64593654529432, 84.64593654529432, 47.24845191075192, 27.028398332710644,
      25.439013179913104, 20.197313403273, 15.65265585112374, 8.825627260734976, 6.274273529851428, 3.1663765806949584, 1.9895196601282805e-13,
      -3.1663765806942408, -6.274273529850696, -8.825627260734628, -15.652655851123221, -20.19731340327246, -25.43901317991272,
      -27.02839833271051, -47.248451910751385, -84.64593654529429, -84.64593654529429, -93.2423851914836, -96.32833718853917,
      -100.65576571864942, -102.9148514468205, -105.11608652521349, -106.46154201914536, -107.52986755563511, -108.20190079292664,
      -108.69836701081957, -109.0123373367716, -109.0123373367716, -109.0123373367716, -109.0123373367716, -109.0123373367716,
      -109.0123373367716]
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
    - [0.0006741007946419952, 0.0007019927921088798, 0.0010054007277835947, 0.0015966192217843412, 0.0023482532511775924,
      0.0030982932991940595, 0.003339042903120366, 0.003969772077100013, 0.0053669226905995095, 0.008073702640902437, 0.011621571497275045,
      0.01282646953301161, 0.01307104656024714, 0.013132554377345507, 0.012571860102549695, 0.011483398806736322, 0.010332311220536745,
      0.011300932389105102, 0.01235357075384421, 0.011208712900934156, 0.009185165350971553, 0.007948895465323791, 0.006842899017032833,
      0.005812714313114142, 0.0063320211434137325, 0.006218798659628169, 0.006332021143413413, 0.005812714313114356, 0.006842899017033388,
      0.007948895465323562, 0.009185165350971435, 0.011208712900934168, 0.012353570753844294, 0.011300932389104684, 0.010332311220537039,
      0.011483398806736381, 0.012571860102549409, 0.013132554377345442, 0.013071046560247278, 0.012826469533011383, 0.011621571497275078,
      0.008073702640902259, 0.005366922690599201, 0.003969772077100269, 0.0033390429031203454, 0.0030982932991940187, 0.0023482532511777945,
      0.0015966192217844323, 0.0010054007277836168, 0.0007019927921088696, 0.000674100794642514]
    - [0.001511534893686801, 0.0020995845731922804, 0.0025778292724910378, 0.0025868028939314367, 0.002367641563295262, 0.003110851799879297,
      0.004899672975466965, 0.007320411134884155, 0.010106652265415317, 0.01243034587904106, 0.01384562583961753, 0.014774199969997273,
      0.014761280676880428, 0.014158547790720675, 0.013056949548297165, 0.012081750146328995, 0.012473189707670564, 0.013256148790150092,
      0.012899341070251138, 0.011763539609009308, 0.00989428404587145, 0.008248456618305552, 0.0072812227342895575, 0.007664662245814369,
      0.008532590392799763, 0.008857157059924679, 0.00853259039279914, 0.007664662245813804, 0.007281222734289623, 0.008248456618305646,
      0.009894284045871499, 0.011763539609009452, 0.0128993410702515, 0.013256148790150444, 0.01247318970767037, 0.012081750146329083,
      0.013056949548297024, 0.014158547790720604, 0.01476128067688004, 0.014774199969998238, 0.013845625839617546, 0.012430345879040872,
      0.010106652265415435, 0.00732041113488442, 0.004899672975467245, 0.0031108517998797106, 0.0023676415632949933, 0.002586802893931173,
      0.002577829272491248, 0.002099584573192322, 0.0015115348936870748]
    - [0.0031783830071717067, 0.0034272549296138523, 0.003793446515673057, 0.004076485868824544, 0.004637733352874699, 0.006693238542742696,
      0.009845992221585399, 0.01276272963546565, 0.01536125962619338, 0.01697910669878496, 0.017235315259880594, 0.017460943390849075,
      0.016954566555572433, 0.016007614134793374, 0.01465915965177314, 0.013815044320914953, 0.014390192454715784, 0.014641359768185454,
      0.013559797536066197, 0.012517876927700095, 0.011147550256012311, 0.009421884619475974, 0.00826498622394561, 0.008501223451771503,
      0.009102372980194043, 0.009364734113505337, 0.009102372980193597, 0.008501223451770993, 0.008264986223945631, 0.009421884619476089,
      0.011147550256012556, 0.01251787692769997, 0.013559797536065812, 0.014641359768185242, 0.014390192454715922, 0.013815044320915211,
      0.014659159651773382, 0.016007614134793017, 0.016954566555572467, 0.0174609433908493, 0.0172353152598807, 0.016979106698784947,
      0.015361259626193323, 0.012762729635465474, 0.009845992221584974, 0.006693238542742789, 0.004637733352874788, 0.004076485868824162,
      0.003793446515673012, 0.003427254929613497, 0.0031783830071715554]
    - [0.005453815354645063, 0.005854463353961774, 0.0064544120111802526, 0.008090262247347046, 0.010909247135038522, 0.014355709147171328,
      0.017685239676750775, 0.019654536116038387, 0.020847258711146403, 0.021592672684866417, 0.02154415256766076, 0.021043894846048412,
      0.020069824996132534, 0.018984043286331888, 0.01767706829377006, 0.016847448377733148, 0.016649741280202978, 0.01594201907103052,
      0.01436884831744949, 0.0133237422158161, 0.012835646524380427, 0.011641041743034118, 0.010355963168784626, 0.009524651827918989,
      0.009236477737135767, 0.00919701907381345, 0.009236477737135563, 0.009524651827919041, 0.010355963168784642, 0.011641041743033825,
      0.012835646524380503, 0.013323742215816302, 0.014368848317449672, 0.01594201907103064, 0.01664974128020305, 0.016847448377733314,
      0.017677068293770276, 0.01898404328633217, 0.020069824996132742, 0.021043894846048312, 0.021544152567660936, 0.02159267268486637,
      0.020847258711146517, 0.01965453611603851, 0.01768523967675066, 0.014355709147170924, 0.010909247135038927, 0.008090262247347144,
      0.006454412011180086, 0.005854463353961174, 0.0054538153546447535]
    - [0.009296346664845476, 0.011455470938591793, 0.013453478232417295, 0.01622657899008715, 0.019322140488252645, 0.0218236739017039,
      0.023908755408913265, 0.025245935640929994, 0.02606944054244851, 0.026274168610734713, 0.025934297621826193, 0.025006117804131006,
      0.023839501056747668, 0.022345891384175767, 0.020636879176610386, 0.019364703951333072, 0.018933343424711216, 0.018152600063348914,
      0.016230118066713106, 0.014481550966208413, 0.013689522464941888, 0.013454665549695025, 0.01292042224835396, 0.012326761762651411,
      0.011986511750363919, 0.011881169156163789, 0.011986511750363938, 0.01232676176265151, 0.01292042224835393, 0.013454665549694806,
      0.013689522464941704, 0.014481550966208411, 0.016230118066713064, 0.018152600063348574, 0.018933343424711032, 0.019364703951333096,
      0.02063687917661062, 0.022345891384175573, 0.023839501056747807, 0.025006117804130878, 0.025934297621826086, 0.026274168610734682,
      0.02606944054244862, 0.025245935640929817, 0.023908755408913046, 0.02182367390170369, 0.019322140488252624, 0.016226578990087327,
      0.013453478232417167, 0.011455470938591781, 0.009296346664845367]
    - [0.017141992115246786, 0.019095940832572426, 0.02156255180003452, 0.023856182905672457, 0.025565062857916387, 0.02753909461406545,
      0.02964879735672389, 0.03097007060948326, 0.03152949641277966, 0.03131564854400273, 0.030504846147018615, 0.029199275840267998,
      0.02784665960414776, 0.025216502467712638, 0.022604326520772135, 0.021363047711332277, 0.020913320209220425, 0.02015750511091606,
      0.018900466455939135, 0.017116213721680668, 0.015327867588160021, 0.014463321930136448, 0.014203518713599301, 0.01417587668921265,
      0.014192932271848153, 0.014234687536170541, 0.014192932271848088, 0.014175876689212275, 0.014203518713599041, 0.014463321930136427,
      0.015327867588160252, 0.017116213721680765, 0.018900466455939142, 0.02015750511091601, 0.020913320209220203, 0.021363047711332274,
      0.02260432652077223, 0.02521650246771252, 0.027846659604147644, 0.0291992758402682, 0.03050484614701858, 0.0313156485440027,
      0.03152949641277963, 0.03097007060948333, 0.029648797356723884, 0.027539094614065632, 0.025565062857916526, 0.0238561829056721,
      0.021562551800034812, 0.01909594083257258, 0.017141992115246765]
    - [0.024769439557038468, 0.025578131836275997, 0.027165269525912066, 0.029094722937539175, 0.031377398377844805, 0.03414370143123158,
      0.03609814196903618, 0.03694771566262455, 0.037016785074937095, 0.0364442928920753, 0.0352224916858017, 0.03377542737125287,
      0.03169109816910593, 0.02755568391324581, 0.024639041853817444, 0.023720123138191447, 0.023072856206339976, 0.022176306346291558,
      0.0211696987828152, 0.020270689791741486, 0.018877452418500983, 0.017304875327906945, 0.01637384507165793, 0.015870376628373335,
      0.015655720371701144, 0.015643178106445957, 0.01565572037170131, 0.015870376628373293, 0.01637384507165777, 0.0173048753279069,
      0.018877452418500664, 0.02027068979174139, 0.021169698782815258, 0.022176306346291464, 0.02307285620634001, 0.023720123138191457,
      0.024639041853817486, 0.027555683913245758, 0.03169109816910615, 0.033775427371253164, 0.035222491685801785, 0.03644429289207515,
      0.03701678507493695, 0.03694771566262473, 0.03609814196903626, 0.03414370143123161, 0.031377398377844694, 0.029094722937539366,
      0.027165269525912132, 0.025578131836276236, 0.024769439557038784]
    - [0.030474551581724796, 0.031014062598421904, 0.03240692766313554, 0.03520973343230075, 0.03842811068620364, 0.04093288272049092,
      0.04231354261786398, 0.04286287969753612, 0.042643756895785104, 0.04170424359695429, 0.04019255855730794, 0.03840245607007915,
      0.03459556198720878, 0.02933080607645292, 0.026881870012902633, 0.026249545954407996, 0.025265191649509456, 0.024416379248844468,
      0.02347069836837094, 0.022462837872051264, 0.021594145416775977, 0.020969329926931287, 0.020396966842627862, 0.019807504097015687,
      0.019583255125341176, 0.019587811645653888, 0.01958325512534152, 0.01980750409701559, 0.020396966842627696, 0.02096932992693131,
      0.021594145416775935, 0.022462837872050924, 0.023470698368370797, 0.024416379248844506, 0.02526519164950935, 0.026249545954408003,
      0.026881870012902973, 0.029330806076453098, 0.03459556198720916, 0.03840245607007915, 0.04019255855730797, 0.04170424359695439,
      0.042643756895785034, 0.04286287969753572, 0.04231354261786393, 0.04093288272049097, 0.03842811068620355, 0.03520973343230078,
      0.03240692766313544, 0.03101406259842182, 0.03047455158172476]
    - [0.036007215477801266, 0.03689850555519119, 0.0387970184111387, 0.042087286163607185, 0.04528464011442798, 0.04741433249830618,
      0.04859443551389705, 0.0488720566638635, 0.04833113720266671, 0.04704480509455965, 0.04530784157889436, 0.04317014560252676,
      0.03817219255938595, 0.03221127731167994, 0.029579642698586837, 0.029012681337071293, 0.028274185713770925, 0.02717951794041449,
      0.02604019478669045, 0.025098396218164183, 0.02428730634970387, 0.023827341298641377, 0.02359866677784499, 0.023685715949202775,
      0.023955558958193273, 0.024071937612756084, 0.02395555895819332, 0.023685715949202678, 0.023598666777844904, 0.023827341298641443,
      0.02428730634970384, 0.025098396218164305, 0.02604019478669048, 0.027179517940414514, 0.02827418571377092, 0.029012681337071577,
      0.029579642698586577, 0.032211277311680095, 0.03817219255938639, 0.04317014560252699, 0.04530784157889435, 0.04704480509455965,
      0.04833113720266693, 0.048872056663863093, 0.048594435513896854, 0.04741433249830607, 0.04528464011442783, 0.04208728616360688,
      0.038797018411138626, 0.03689850555519095, 0.03600721547780155]
    - [0.04210808724937986, 0.04307966854810401, 0.04530120174588034, 0.048848291126854244, 0.05194899428432316, 0.05389388723518444,
      0.05484888688316294, 0.054855265900795515, 0.05404312711170606, 0.05251681453501669, 0.05044941067178492, 0.04813976948813255,
      0.04354348930751937, 0.03677936639692079, 0.03248918110366595, 0.03158897847003704, 0.03154464300229671, 0.031129219721681364,
      0.02955754587022303, 0.02843827940989858, 0.028057005873152165, 0.027651428651323192, 0.02747968965932618, 0.02759826142540988,
      0.02763627915830812, 0.027581805482669617, 0.027636279158308092, 0.027598261425409713, 0.027479689659325967, 0.027651428651323137,
      0.028057005873151998, 0.028438279409898473, 0.029557545870222964, 0.031129219721681357, 0.03154464300229664, 0.0315889784700371,
      0.03248918110366599, 0.036779366396920955, 0.04354348930751945, 0.04813976948813248, 0.05044941067178491, 0.052516814535016734,
      0.05404312711170579, 0.05485526590079536, 0.054848886883162994, 0.053893887235184124, 0.051948994284323056, 0.04884829112685396,
      0.04530120174588038, 0.04307966854810408, 0.042108087249380005]
    - [0.04823890385348501, 0.049329814174570254, 0.05176310376999996, 0.05550311915099714, 0.05848392703322774, 0.06025702980427111,
      0.06101395276568368, 0.06081482903091706, 0.05976494981069915, 0.058044581162559394, 0.05567263221067093, 0.05322142206215729,
      0.050015768905896416, 0.04389157868895614, 0.03823801957872186, 0.03559996843684927, 0.03483497818443898, 0.035029005872055985,
      0.03426254085376596, 0.03306653925353743, 0.03225586425566273, 0.0318502706384329, 0.03168435963796574, 0.031373241191177216,
      0.031019880200750395, 0.030948118493287664, 0.031019880200750492, 0.031373241191177396, 0.031684359637965814, 0.03185027063843276,
      0.03225586425566276, 0.033066539253537565, 0.03426254085376586, 0.035029005872056256, 0.03483497818443896, 0.035599968436849184,
      0.038238019578721874, 0.0438915786889563, 0.05001576890589664, 0.05322142206215722, 0.05567263221067084, 0.058044581162559596,
      0.05976494981069911, 0.060814829030917, 0.06101395276568366, 0.060257029804271174, 0.058483927033227884, 0.055503119150997045,
      0.05176310376999958, 0.049329814174570594, 0.04823890385348517]
    - [0.05431268574987569, 0.05552721675287402, 0.0581203056967389, 0.06196736732535048, 0.06484184478609142, 0.06649382390502624,
      0.06709987189265698, 0.06672956970868801, 0.0654983614191336, 0.06358427669057838, 0.06109070250736745, 0.05827347222896635,
      0.05560304282600586, 0.05149710526832634, 0.04666219006398887, 0.04294390827641233, 0.039869269643438406, 0.03873823623636688,
      0.03911533950663533, 0.039071048857291034, 0.03867488598896181, 0.038481445336249205, 0.0380137825374335, 0.03656112957268088,
      0.03549276288760101, 0.035308199085836746, 0.03549276288760104, 0.036561129572681005, 0.03801378253743329, 0.038481445336249025,
      0.03867488598896167, 0.0390710488572913, 0.03911533950663534, 0.03873823623636698, 0.03986926964343834, 0.04294390827641233,
      0.04666219006398898, 0.05149710526832623, 0.05560304282600579, 0.058273472228966075, 0.061090702507367124, 0.06358427669057838,
      0.06549836141913347, 0.06672956970868799, 0.0670998718926568, 0.06649382390502637, 0.06484184478609119, 0.06196736732535042,
      0.058120305696738504, 0.05552721675287384, 0.05431268574987581]
    - [0.06017624619354472, 0.061536412102152264, 0.06422034587738665, 0.06815437568656381, 0.0709730811751759, 0.07254037335095723,
      0.07303425149848086, 0.07253393941117764, 0.07117693370629753, 0.06909738098071602, 0.06653301362430093, 0.06352099561107499,
      0.060514980468154005, 0.05757471443580758, 0.05464177425478969, 0.052210923085404815, 0.04858181752427293, 0.045307305203877435,
      0.04440169524688993, 0.04496604212048601, 0.04575847306203262, 0.04639605925073944, 0.04669373656320906, 0.04573956464248785,
      0.044951677795111375, 0.04477419877730333, 0.044951677795111125, 0.045739564642487504, 0.04669373656320875, 0.04639605925073948,
      0.045758473062032824, 0.04496604212048614, 0.04440169524689028, 0.04530730520387744, 0.04858181752427262, 0.05221092308540464,
      0.05464177425478978, 0.05757471443580737, 0.06051498046815365, 0.06352099561107466, 0.06653301362430121, 0.06909738098071579,
      0.07117693370629735, 0.0725339394111772, 0.0730342514984808, 0.07254037335095713, 0.07097308117517609, 0.06815437568656378,
      0.06422034587738663, 0.061536412102151675, 0.06017624619354463]
    - [0.06583931132474499, 0.06736169747426947, 0.07014381829203968, 0.07413550276948713, 0.07693256883874364, 0.07845265448063751,
      0.07888242821773182, 0.07829349483551022, 0.07684601659497058, 0.0746704076393762, 0.07199845331166531, 0.06898635810831721,
      0.06584392653828305, 0.06275315274389154, 0.06035968703246859, 0.05970172165166454, 0.05865490846765658, 0.05606685945299916,
      0.053065033421748946, 0.05188131006972456, 0.05250448701923782, 0.053594254931193096, 0.05433079849598165, 0.05466807030992664,
      0.0550578884169662, 0.0552134223911998, 0.05505788841696608, 0.054668070309926486, 0.05433079849598151, 0.05359425493119298,
      0.0525044870192378, 0.051881310069724317, 0.053065033421748876, 0.056066859452999517, 0.058654908467656766, 0.05970172165166429,
      0.060359687032468544, 0.06275315274389136, 0.06584392653828276, 0.06898635810831698, 0.07199845331166534, 0.07467040763937612,
      0.07684601659497035, 0.07829349483551061, 0.07888242821773181, 0.07845265448063753, 0.07693256883874339, 0.07413550276948683,
      0.07014381829204014, 0.06736169747426914, 0.06583931132474474]
    - [0.07116551640859234, 0.07265388890502507, 0.07566063420660521, 0.0797135718567582, 0.0825754999371612, 0.08407086660891752,
      0.08446903773412051, 0.08384418766351365, 0.08234598041983433, 0.08013283356269761, 0.07741053150670874, 0.07435050678403606,
      0.07130766653760093, 0.06809747194488625, 0.06488879091785277, 0.06414759354887865, 0.06562877748703948, 0.06577324473599488,
      0.06322745922279169, 0.06020273641087218, 0.05924171463763538, 0.060114773185383476, 0.06125361754452099, 0.06208649444037807,
      0.06246790851861013, 0.06256846097495528, 0.06246790851861036, 0.06208649444037825, 0.06125361754452112, 0.06011477318538347,
      0.05924171463763556, 0.060202736410872204, 0.06322745922279137, 0.06577324473599468, 0.06562877748703966, 0.06414759354887895,
      0.06488879091785284, 0.06809747194488619, 0.07130766653760093, 0.07435050678403596, 0.07741053150670885, 0.08013283356269758,
      0.08234598041983451, 0.08384418766351331, 0.08446903773412007, 0.08407086660891762, 0.08257549993716129, 0.07971357185675797,
      0.07566063420660557, 0.07265388890502499, 0.07116551640859244]
    - [0.0745186009386971, 0.07619379532893555, 0.07925291539309649, 0.08321766843211216, 0.08616445165394665, 0.08771430182843175,
      0.0881105310942781, 0.08747975704715674, 0.08596941688409125, 0.08375205245106426, 0.08103095339667088, 0.07798419427281493,
      0.0749279793554567, 0.07174690970650456, 0.0684513751471609, 0.06699738692875072, 0.06868559375898542, 0.07112422056348625,
      0.07138209468087361, 0.0696520362057808, 0.06810307795158028, 0.06728930526029654, 0.06690026335737033, 0.06697322916761596,
      0.06711985958774637, 0.0671420841528293, 0.06711985958774613, 0.0669732291676158, 0.06690026335737051, 0.06728930526029665,
      0.06810307795158035, 0.06965203620578077, 0.07138209468087311, 0.07112422056348572, 0.06868559375898523, 0.0669973869287509,
      0.06845137514716142, 0.07174690970650473, 0.07492797935545654, 0.0779841942728146, 0.08103095339667074, 0.08375205245106421,
      0.08596941688409132, 0.087479757047157, 0.08811053109427848, 0.0877143018284318, 0.0861644516539466, 0.08321766843211205,
      0.07925291539309637, 0.07619379532893461, 0.0745186009386969]
    - [0.07621256409140499, 0.07795970260596964, 0.08084591390057451, 0.08502876741817084, 0.08794169627698803, 0.08949133300238386,
      0.08990523737826007, 0.08928156560503604, 0.08778026004436211, 0.08556911851159317, 0.08285736222219496, 0.0798434329576504,
      0.076774352832603, 0.07379013513417838, 0.07122575374720116, 0.06876759567722987, 0.0691489761879995, 0.07398338656118342,
      0.07789787883890281, 0.07951673036349767, 0.07933322462383362, 0.07571654235806079, 0.0709587918140033, 0.06935936931418457,
      0.07008185914402297, 0.07010596524808632, 0.070081859144023, 0.06935936931418461, 0.0709587918140037, 0.07571654235806075,
      0.07933322462383371, 0.07951673036349771, 0.0778978788389028, 0.07398338656118304, 0.06914897618799884, 0.06876759567722955,
      0.07122575374720146, 0.0737901351341787, 0.07677435283260282, 0.07984343295765042, 0.08285736222219496, 0.08556911851159292,
      0.08778026004436161, 0.08928156560503614, 0.08990523737826046, 0.0894913330023842, 0.08794169627698793, 0.08502876741817049,
      0.0808459139005747, 0.07795970260596896, 0.07621256409140532]
  residuals:
    curvature_1_m: [-0.1288, 1.034, -2.392, -13.27, -20.82, -21.4, -19.18, -11.93, -4.539, -1.254, 2.989, 9.215, 12.83, 15.81,
      19.94, 25.01, 29.3, 2.655, -1.119, 0.3358, -1.27, 0.1179, 0.4543, 1.606, -0.6089, 4.254e-13, 0.6089, -1.606, -0.4543,
      -0.1179, 1.27, -0.3358, 1.119, -2.655, -29.3, -25.01, -19.94, -15.81, -12.83, -9.215, -2.989, 1.254, 4.539, 11.93, 19.18,
      21.4, 20.82, 13.27, 2.392, -1.034, 0.1288, -20.71, -29.62, -30.69, -28.84, -22.62, -14.02, -8.869, -6.637, -0.1257,
      6.677, 10.26, 13.4, 17.99, 21.83, 25.31, 29.15, 1.064, -2.662, 0.359, 0.3903, -0.6366, -0.3014, 1.746, -4.757, -0.08995,
      2.074e-13, 0.08995, 4.757, -1.746, 0.3014, 0.6366, -0.3903, -0.359, 2.662, -1.064, -29.15, -25.31, -21.83, -17.99, -13.4,
      -10.26, -6.677, 0.1257, 6.637, 8.869, 14.02, 22.62, 28.84, 30.69, 29.62, 20.71, -37.27, -32.61, -24.03, -16.01, -13.02,
      -11.56, -6.19, 2.059, 5.815, 9.744, 13.44, 16.5, 19.18, 22.03, 25.38, -5.421, 6.9, -0.4827, 0.08823, -0.2247, 0.7838,
      -0.9961, 0.4004, 1.174, 0.6349, -6.761e-14, -0.6349, -1.174, -0.4004, 0.9961, -0.7838, 0.2247, -0.08823, 0.4827, -6.9,
      5.421, -25.38, -22.03, -19.18, -16.5, -13.44, -9.744, -5.815, -2.059, 6.19, 11.56, 13.02, 16.01, 24.03, 32.61, 37.27,
      -25.58, -18.5, -17.08, -16.54, -15.18, -5.222, -0.5596, 3.577, 6.692, 9.235, 11.44, 13.38, 15.39, 21.81, -0.5246, 0.7124,
      -4.439, 0.2093, 0.7068, -0.3628, -0.4705, 1.093, -1.268, -0.9026, -0.8071, -9.058e-14, 0.8071, 0.9026, 1.268, -1.093,
      0.4705, 0.3628, -0.7068, -0.2093, 4.439, -0.7124, 0.5246, -21.81, -15.39, -13.38, -11.44, -9.235, -6.692, -3.577, 0.5596,
      5.222, 15.18, 16.54, 17.08, 18.5, 25.58, -18.18, -18.99, -18.58, -15.27, -6.367, -1.91, 0.8337, 2.955, 4.817, 6.454,
      7.897, 9.226, 11.94, -0.6405, -3.404, 6.741, -1.296, 0.4699, 0.2019, 0.1291, 0.2898, -0.4488, 0.7324, 1.038, 0.4901,
      -1.304e-13, -0.4901, -1.038, -0.7324, 0.4488, -0.2898, -0.1291, -0.2019, -0.4699, 1.296, -6.741, 3.404, 0.6405, -11.94,
      -9.226, -7.897, -6.454, -4.817, -2.955, -0.8337, 1.91, 6.367, 15.27, 18.58, 18.99, 18.18, -18.34, -18.39, -13.74, -6.22,
      -2.966, -1.114, 0.4336, 1.822, 3.059, 4.154, 5.112, 6.173, 11.72, -3.897, 0.265, 8.281, -1.16, 0.3514, 0.2237, -0.3198,
      -0.01892, 0.0478, -0.186, -0.6549, -0.3756, -1.156e-13, 0.3756, 0.6549, 0.186, -0.0478, 0.01892, 0.3198, -0.2237, -0.3514,
      1.16, -8.281, -0.265, 3.897, -11.72, -6.173, -5.112, -4.154, -3.059, -1.822, -0.4336, 1.114, 2.966, 6.22, 13.74, 18.39,
      18.34, -15.7, -12.44, -6.186, -3.324, -1.838, -0.6939, 0.3511, 1.299, 2.144, 2.879, 3.488, 4.488, 14.42, -1.23, -0.3222,
      6.725, -2.329, 0.5197, 0.2949, -0.06004, 0.07829, -0.04595, 0.02931, 0.2598, 0.2295, 1.616e-13, -0.2295, -0.2598, -0.02931,
      0.04595, -0.07829, 0.06004, -0.2949, -0.5197, 2.329, -6.725, 0.3222, 1.23, -14.42, -4.488, -3.488, -2.879, -2.144, -1.299,
      -0.3511, 0.6939, 1.838, 3.324, 6.186, 12.44, 15.7, -11.74, -6.283, -3.37, -1.863, -0.9708, -0.1851, 0.545, 1.205, 1.778,
      2.245, 2.59, 3.798, -11.79, 0.9136, -0.9908, 3.436, -6.475, -0.108, 0.6084, -0.07984, -0.006689, 0.07631, -0.02986,
      -0.0747, -0.102, 3.641e-14, 0.102, 0.0747, 0.02986, -0.07631, 0.006689, 0.07984, -0.6084, 0.108, 6.475, -3.436, 0.9908,
      -0.9136, 11.79, -3.798, -2.59, -2.245, -1.778, -1.205, -0.545, 0.1851, 0.9708, 1.863, 3.37, 6.283, 11.74, -7.081, -3.908,
      -2.075, -1.194, -0.5923, -0.03433, 0.4818, 0.9345, 1.299, 1.542, 1.671, 3.216, -12.2, 1.284, -1.164, 0.1747, 4.517,
      -4.32, 0.2625, 0.1407, -0.1074, 0.007484, 0.06004, 0.03064, 0.02148, -1.995e-13, -0.02148, -0.03064, -0.06004, -0.007484,
      0.1074, -0.1407, -0.2625, 4.32, -4.517, -0.1747, 1.164, -1.284, 12.2, -3.216, -1.671, -1.542, -1.299, -0.9345, -0.4818,
      0.03433, 0.5923, 1.194, 2.075, 3.908, 7.081, -4.727, -2.482, -1.247, -0.6792, -0.252, 0.1463, 0.5033, 0.7917, 0.9783,
      1.02, 0.8757, 1.695, -8.887, 0.8544, -0.3492, -0.1278, -0.4842, 5.128, -0.9864, 1.114, -0.2658, -0.2457, -0.1475, -0.02363,
      0.04888, 2.887e-13, -0.04888, 0.02363, 0.1475, 0.2457, 0.2658, -1.114, 0.9864, -5.128, 0.4842, 0.1278, 0.3492, -0.8544,
      8.887, -1.695, -0.8757, -1.02, -0.9783, -0.7917, -0.5033, -0.1463, 0.252, 0.6792, 1.247, 2.482, 4.727, -3.311, -1.559,
      -0.6786, -0.2852, 0.01992, 0.2958, 0.5229, 0.6687, 0.6932, 0.5488, 0.1646, 0.3749, 15.28, -1.329, 0.2325, 0.4555, -0.6866,
      1.483, -6.025, -0.9885, 0.6066, 0.8539, 0.3725, -0.07508, -0.1651, 1.087e-13, 0.1651, 0.07508, -0.3725, -0.8539, -0.6066,
      0.9885, 6.025, -1.483, 0.6866, -0.4555, -0.2325, 1.329, -15.28, -0.3749, -0.1646, -0.5488, -0.6932, -0.6687, -0.5229,
      -0.2958, -0.01992, 0.2852, 0.6786, 1.559, 3.311, -2.298, -0.8782, -0.2135, 0.0676, 0.2765, 0.4492, 0.561, 0.5747, 0.4504,
      0.1891, -0.3092, -0.5054, 11.18, -4.772, 7.913, -1.123, -0.2617, -0.3524, 1.043, 4.318, -3.683, -1.266, -0.8385, 0.4327,
      0.2635, -1.301e-13, -0.2635, -0.4327, 0.8385, 1.266, 3.683, -4.318, -1.043, 0.3524, 0.2617, 1.123, -7.913, 4.772, -11.18,
      0.5054, 0.3092, -0.1891, -0.4504, -0.5747, -0.561, -0.4492, -0.2765, -0.0676, 0.2135, 0.8782, 2.298, -1.635, -0.4712,
      0.05318, 0.2502, 0.376, 0.4546, 0.4581, 0.3484, 0.1142, 0.01213, -0.1275, -0.6374, 4.933, -6.391, -0.3014, 5.776, 0.3934,
      0.42, -0.9591, -0.6471, 1.213, 1.298, 1.229, -0.963, -0.2012, -1.32e-14, 0.2012, 0.963, -1.229, -1.298, -1.213, 0.6471,
      0.9591, -0.42, -0.3934, -5.776, 0.3014, 6.391, -4.933, 0.6374, 0.1275, -0.01213, -0.1142, -0.3484, -0.4581, -0.4546,
      -0.376, -0.2502, -0.05318, 0.4712, 1.635, -1.209, -0.2598, 0.1659, 0.2913, 0.3392, 0.3278, 0.2321, 0.06187, -0.0643,
      -0.03559, 0.1464, -0.2448, 0.007552, 10.36, -8.981, 0.2776, -1.333, -0.199, 0.6653, 0.2241, -0.7839, -0.9627, -0.664,
      0.5652, 0.3315, -6.505e-14, -0.3315, -0.5652, 0.664, 0.9627, 0.7839, -0.2241, -0.6653, 0.199, 1.333, -0.2776, 8.981,
      -10.36, -0.007552, 0.2448, -0.1464, 0.03559, 0.0643, -0.06187, -0.2321, -0.3278, -0.3392, -0.2913, -0.1659, 0.2598,
      1.209, -0.8722, -0.105, 0.246, 0.3049, 0.2766, 0.1828, 0.05271, -0.04294, 0.01905, -0.02259, 0.04412, 0.07652, -0.6845,
      0.183, 11.0, -9.69, 0.9882, 1.015, -1.407, 0.5108, 0.2114, 0.4523, 0.2283, -0.1957, -0.2141, -1.899e-13, 0.2141, 0.1957,
      -0.2283, -0.4523, -0.2114, -0.5108, 1.407, -1.015, -0.9882, 9.69, -11.0, -0.183, 0.6845, -0.07652, -0.04412, 0.02259,
      -0.01905, 0.04294, -0.05271, -0.1828, -0.2766, -0.3049, -0.246, 0.105, 0.8722, -0.653, -0.02806, 0.2656, 0.2589, 0.1545,
      0.004851, -0.02843, -0.001387, 0.006471, 0.006695, -0.04682, -0.002511, 0.3561, -0.7005, -0.1833, 12.61, -1.19, -0.5255,
      1.334, -0.941, 0.2617, -0.1932, -0.03996, 0.03322, 0.06165, 8.717e-14, -0.06165, -0.03322, 0.03996, 0.1932, -0.2617,
      0.941, -1.334, 0.5255, 1.19, -12.61, 0.1833, 0.7005, -0.3561, 0.002511, 0.04682, -0.006695, -0.006471, 0.001387, 0.02843,
      -0.004851, -0.1545, -0.2589, -0.2656, 0.02806, 0.653, -0.5086, 0.01676, 0.2667, 0.1941, 0.03954, -0.009231, 0.003942,
      -0.0032, 0.009378, -0.01846, 0.0391, -0.06879, 0.1042, -0.1479, 0.3178, -0.8722, 6.763, -1.165, 0.5603, -0.1806, 0.07673,
      0.04244, -0.0675, 0.05036, -0.02251, -2.47e-13, 0.02251, -0.05036, 0.0675, -0.04244, -0.07673, 0.1806, -0.5603, 1.165,
      -6.763, 0.8722, -0.3178, 0.1479, -0.1042, 0.06879, -0.0391, 0.01846, -0.009378, 0.0032, -0.003942, 0.009231, -0.03954,
      -0.1941, -0.2667, -0.01676, 0.5086]
    speed_m_s: [3.016e-06, -3.27e-06, 2.287e-06, 7.873e-07, 1.697e-05, 9.014e-06, 1.329e-06, 1.416e-05, -2.854e-05, 2.148e-05,
      1.268e-05, -1.741e-05, 1.446e-05, -6.701e-06, 1.279e-05, 6.481e-06, -0.000804, 1.367e-05, 9.136e-06, -1.567e-06, -8.141e-06,
      7.859e-06, 1.112e-05, -0.0001616, 2.143e-05, -0.0002207, 2.143e-05, -0.0001616, 1.112e-05, 7.859e-06, -8.141e-06, -1.567e-06,
      9.136e-06, 1.367e-05, -0.000804, 6.481e-06, 1.279e-05, -6.701e-06, 1.446e-05, -1.741e-05, 1.268e-05, 2.148e-05, -2.854e-05,
      1.416e-05, 1.329e-06, 9.014e-06, 1.697e-05, 7.873e-07, 2.287e-06, -3.27e-06, 3.016e-06, -9.248e-06, 4.658e-05, 0.000181,
      -1.302e-05, -0.0007585, -0.001393, -0.000954, -1.852e-05, 2.825e-05, -8.508e-05, -9.246e-06, 1.914e-05, -2.999e-05,
      5.509e-05, -2.498e-05, -0.0009004, 2.199e-05, 0.0003291, -2.514e-05, 2.435e-05, -0.0003737, 1.144e-05, -5.033e-05, 0.00153,
      0.0004611, 4.605e-05, 0.0004611, 0.00153, -5.033e-05, 1.144e-05, -0.0003737, 2.435e-05, -2.514e-05, 0.0003291, 2.199e-05,
      -0.0009004, -2.498e-05, 5.509e-05, -2.999e-05, 1.914e-05, -9.246e-06, -8.508e-05, 2.825e-05, -1.852e-05, -0.000954,
      -0.001393, -0.0007585, -1.302e-05, 0.000181, 4.658e-05, -9.248e-06, 0.0002831, -0.0004159, -0.0009323, -0.0008705, -1.314e-05,
      0.000541, 0.0004129, 2.024e-06, 8.417e-06, 1.059e-05, 3.077e-06, -5.523e-06, -2.121e-06, 2.772e-08, -0.0002253, 0.0004122,
      -0.0006555, -6.701e-06, 1.769e-06, -5.593e-06, 8.599e-05, -0.0002102, 6.463e-06, -0.0001379, -0.0004388, -0.0005595,
      -0.0004388, -0.0001379, 6.463e-06, -0.0002102, 8.599e-05, -5.593e-06, 1.769e-06, -6.701e-06, -0.0006555, 0.0004122,
      -0.0002253, 2.772e-08, -2.121e-06, -5.523e-06, 3.077e-06, 1.059e-05, 8.417e-06, 2.024e-06, 0.0004129, 0.000541, -1.314e-05,
      -0.0008705, -0.0009323, -0.0004159, 0.0002831, -0.000811, -0.001524, -1.791e-05, 0.0009533, 0.001115, 2.84e-05, 6.092e-06,
      -7.091e-06, -8.391e-06, -9.266e-06, 6.218e-06, 6.003e-06, -2.986e-06, 1.659e-05, 3.156e-05, -9.167e-06, 0.0001222, 6.443e-06,
      -0.000115, 8.176e-06, 1.736e-05, 0.0001264, -8.121e-06, -4.531e-06, -6.076e-06, -9.514e-06, -6.076e-06, -4.531e-06,
      -8.121e-06, 0.0001264, 1.736e-05, 8.176e-06, -0.000115, 6.443e-06, 0.0001222, -9.167e-06, 3.156e-05, 1.659e-05, -2.986e-06,
      6.003e-06, 6.218e-06, -9.266e-06, -8.391e-06, -7.091e-06, 6.092e-06, 2.84e-05, 0.001115, 0.0009533, -1.791e-05, -0.001524,
      -0.000811, -1.282e-05, 1.443e-05, 0.000587, 0.0006651, -9.23e-06, -0.0001481, -6.882e-05, 4.987e-06, 8.519e-06, -2.686e-07,
      9.427e-06, -3.641e-05, 0.0001238, -0.0006122, 1.036e-06, -6.13e-05, 6.552e-06, 8.038e-06, 9.852e-06, -5.228e-05, -8.032e-05,
      9.401e-06, 8.736e-05, 0.0001679, 0.0002137, 0.0002251, 0.0002137, 0.0001679, 8.736e-05, 9.401e-06, -8.032e-05, -5.228e-05,
      9.852e-06, 8.038e-06, 6.552e-06, -6.13e-05, 1.036e-06, -0.0006122, 0.0001238, -3.641e-05, 9.427e-06, -2.686e-07, 8.519e-06,
      4.987e-06, -6.882e-05, -0.0001481, -9.23e-06, 0.0006651, 0.000587, 1.443e-05, -1.282e-05, 0.0005211, 0.0001728, 2.159e-05,
      -0.0002436, -6.742e-05, 2.097e-05, 1.82e-05, 2.411e-06, -8.508e-06, 4.378e-06, -5.188e-06, -7.126e-06, 0.0006243, -0.0007978,
      1.744e-05, -7.482e-06, 1.869e-05, -3.263e-05, 0.0001147, 6.537e-06, -1.19e-05, -2.294e-05, -7.457e-05, -1.021e-05, -5.689e-06,
      3.171e-06, -5.689e-06, -1.021e-05, -7.457e-05, -2.294e-05, -1.19e-05, 6.537e-06, 0.0001147, -3.263e-05, 1.869e-05, -7.482e-06,
      1.744e-05, -0.0007978, 0.0006243, -7.126e-06, -5.188e-06, 4.378e-06, -8.508e-06, 2.411e-06, 1.82e-05, 2.097e-05, -6.742e-05,
      -0.0002436, 2.159e-05, 0.0001728, 0.0005211, 1.191e-06, -1.156e-05, -0.0002148, -1.84e-05, 5.838e-05, 9.718e-08, -1.166e-05,
      -8.875e-07, -1.114e-06, 1.126e-05, -2.483e-05, 0.0002936, 0.001669, -0.0005799, 1.191e-05, -3.092e-06, 1.194e-05, 2.513e-06,
      -2.357e-05, 2.88e-05, 6.076e-05, -7.455e-06, -1.237e-06, -1.807e-05, -2.292e-05, -2.64e-05, -2.292e-05, -1.807e-05,
      -1.237e-06, -7.455e-06, 6.076e-05, 2.88e-05, -2.357e-05, 2.513e-06, 1.194e-05, -3.092e-06, 1.191e-05, -0.0005799, 0.001669,
      0.0002936, -2.483e-05, 1.126e-05, -1.114e-06, -8.875e-07, -1.166e-05, 9.718e-08, 5.838e-05, -1.84e-05, -0.0002148, -1.156e-05,
      1.191e-06, -8.086e-07, -2.416e-05, 9.206e-06, 1.969e-05, -1.892e-06, -6.051e-06, 4.101e-06, 6.216e-07, 1.773e-06, -3.1e-06,
      -9.843e-06, 0.0008776, -0.002092, -0.0001671, 1.069e-05, 2.355e-06, -8.862e-05, 2.442e-05, 2.975e-06, -2.074e-05, -7.871e-06,
      5.357e-05, 4.797e-05, 1.4e-05, 1.17e-05, 1.405e-05, 1.17e-05, 1.4e-05, 4.797e-05, 5.357e-05, -7.871e-06, -2.074e-05,
      2.975e-06, 2.442e-05, -8.862e-05, 2.355e-06, 1.069e-05, -0.0001671, -0.002092, 0.0008776, -9.843e-06, -3.1e-06, 1.773e-06,
      6.216e-07, 4.101e-06, -6.051e-06, -1.892e-06, 1.969e-05, 9.206e-06, -2.416e-05, -8.086e-07, -3.103e-06, 2.421e-06, 4.24e-06,
      -5.449e-07, -3.685e-06, 1.921e-06, 1.348e-06, -3.191e-06, 6.74e-06, -1.302e-05, 2.534e-06, 0.00123, -0.002007, 1.995e-05,
      1.535e-05, 7.825e-06, 9.055e-06, -0.0001664, 8.756e-06, 7.027e-06, -2.299e-05, -1.881e-05, -2.303e-05, -5.302e-06, 7.896e-06,
      1.259e-05, 7.896e-06, -5.302e-06, -2.303e-05, -1.881e-05, -2.299e-05, 7.027e-06, 8.756e-06, -0.0001664, 9.055e-06, 7.825e-06,
      1.535e-05, 1.995e-05, -0.002007, 0.00123, 2.534e-06, -1.302e-05, 6.74e-06, -3.191e-06, 1.348e-06, 1.921e-06, -3.685e-06,
      -5.449e-07, 4.24e-06, 2.421e-06, -3.103e-06, 6.408e-06, -1.101e-05, 2.549e-06, 2.484e-06, -2.61e-07, 2.46e-07, -5.458e-07,
      -1.402e-06, 2.643e-06, -4.481e-06, -9.442e-06, 0.001015, -0.001643, -0.0002981, -9.005e-06, 0.0001891, -1.888e-05, 0.0002014,
      -0.0002232, 1.906e-05, 5.688e-05, 1.164e-05, 6.459e-06, -1.964e-06, -9.621e-06, -2.021e-05, -9.621e-06, -1.964e-06,
      6.459e-06, 1.164e-05, 5.688e-05, 1.906e-05, -0.0002232, 0.0002014, -1.888e-05, 0.0001891, -9.005e-06, -0.0002981, -0.001643,
      0.001015, -9.442e-06, -4.481e-06, 2.643e-06, -1.402e-06, -5.458e-07, 2.46e-07, -2.61e-07, 2.484e-06, 2.549e-06, -1.101e-05,
      6.408e-06, 2.975e-06, -1.083e-05, 9.463e-06, 2.945e-06, -2.089e-07, 1.093e-06, 6.451e-07, 2.265e-06, -2.929e-06, 1.221e-05,
      -2.884e-05, 0.0004151, 0.002462, -0.001687, -0.001115, -1.359e-06, 2.25e-05, 2.354e-05, -0.0008352, -0.0002021, -6.877e-06,
      4.169e-07, 1.289e-05, 0.0001128, 0.0002333, 0.0002702, 0.0002333, 0.0001128, 1.289e-05, 4.169e-07, -6.877e-06, -0.0002021,
      -0.0008352, 2.354e-05, 2.25e-05, -1.359e-06, -0.001115, -0.001687, 0.002462, 0.0004151, -2.884e-05, 1.221e-05, -2.929e-06,
      2.265e-06, 6.451e-07, 1.093e-06, -2.089e-07, 2.945e-06, 9.463e-06, -1.083e-05, 2.975e-06, 2.022e-06, -1.356e-05, 7.074e-06,
      -2.154e-06, -2.593e-06, -1.165e-06, -2.475e-06, 9.19e-08, -6.518e-06, 8.571e-06, -1.6e-05, 2.732e-06, 0.001004, -0.002234,
      0.0004653, -0.001498, -0.0002584, 6.735e-05, 0.0003222, 0.0006847, -0.00153, -0.001545, -0.001332, -0.000688, -0.0001477,
      -8.167e-06, -0.0001477, -0.000688, -0.001332, -0.001545, -0.00153, 0.0006847, 0.0003222, 6.735e-05, -0.0002584, -0.001498,
      0.0004653, -0.002234, 0.001004, 2.732e-06, -1.6e-05, 8.571e-06, -6.518e-06, 9.19e-08, -2.475e-06, -1.165e-06, -2.593e-06,
      -2.154e-06, 7.074e-06, -1.356e-05, 2.022e-06, 5.849e-06, -8.593e-06, 1.41e-05, 2.405e-06, 2.481e-06, 3.38e-06, 2.474e-06,
      3.565e-06, 2.143e-06, 1.37e-06, 1.196e-05, -4.67e-05, 0.0001799, 1.914e-05, -0.0009786, 0.001817, -0.001862, -0.0003195,
      1.598e-05, -2.363e-05, 3.013e-05, 0.0003384, 0.001063, -0.003607, -0.002938, -0.00277, -0.002938, -0.003607, 0.001063,
      0.0003384, 3.013e-05, -2.363e-05, 1.598e-05, -0.0003195, -0.001862, 0.001817, -0.0009786, 1.914e-05, 0.0001799, -4.67e-05,
      1.196e-05, 1.37e-06, 2.143e-06, 3.565e-06, 2.474e-06, 3.38e-06, 2.481e-06, 2.405e-06, 1.41e-05, -8.593e-06, 5.849e-06,
      1.323e-06, -1.946e-05, 9.03e-06, -3.584e-06, -2.658e-06, -2.532e-06, -2.306e-06, -2.996e-06, -1.817e-08, -7.518e-06,
      5.924e-06, 5.398e-08, -1.616e-05, -1.15e-05, 0.00152, 0.0005025, -0.004756, -0.001932, -0.000391, 3.576e-05, -1.743e-05,
      -0.0001265, 9.156e-05, 0.000813, 0.001444, 0.001629, 0.001444, 0.000813, 9.156e-05, -0.0001265, -1.743e-05, 3.576e-05,
      -0.000391, -0.001932, -0.004756, 0.0005025, 0.00152, -1.15e-05, -1.616e-05, 5.398e-08, 5.924e-06, -7.518e-06, -1.817e-08,
      -2.996e-06, -2.306e-06, -2.532e-06, -2.658e-06, -3.584e-06, 9.03e-06, -1.946e-05, 1.323e-06, -5.971e-06, -2.114e-05,
      5.263e-06, -1.02e-05, -7.407e-06, -6.675e-06, -7.295e-06, -8.279e-06, -5.931e-06, -9.704e-06, -7.212e-06, -1.191e-05,
      8.228e-06, -2.323e-05, -0.0006797, 0.002217, 0.002223, 0.0002421, -0.001724, -6.614e-06, 0.0004331, 0.0001044, -6.967e-05,
      -7.459e-05, 3.006e-06, 8.68e-07, 3.006e-06, -7.459e-05, -6.967e-05, 0.0001044, 0.0004331, -6.614e-06, -0.001724, 0.0002421,
      0.002223, 0.002217, -0.0006797, -2.323e-05, 8.228e-06, -1.191e-05, -7.212e-06, -9.704e-06, -5.931e-06, -8.279e-06, -7.295e-06,
      -6.675e-06, -7.407e-06, -1.02e-05, 5.263e-06, -2.114e-05, -5.971e-06, 2.11e-05, -1.601e-06, 3.991e-05, 1.605e-05, 1.101e-05,
      1.345e-05, 1.328e-05, 1.308e-05, 1.354e-05, 1.182e-05, 1.851e-05, -4.872e-07, 6.089e-05, 0.0003102, -2.879e-05, -0.001727,
      0.004263, 0.003877, 0.006236, -0.001576, -0.0003129, -8.884e-06, 1.617e-05, 2.53e-05, 1.991e-06, 2.061e-06, 1.991e-06,
      2.53e-05, 1.617e-05, -8.884e-06, -0.0003129, -0.001576, 0.006236, 0.003877, 0.004263, -0.001727, -2.879e-05, 0.0003102,
      6.089e-05, -4.872e-07, 1.851e-05, 1.182e-05, 1.354e-05, 1.308e-05, 1.328e-05, 1.345e-05, 1.101e-05, 1.605e-05, 3.991e-05,
      -1.601e-06, 2.11e-05, -1.45e-06, -2.66e-05, 1.133e-05, -6.38e-06, -5.341e-06, -4.487e-06, -4.843e-06, -4.749e-06, -4.4e-06,
      -5.297e-06, -3.544e-06, -6.733e-06, -8.83e-07, -1.279e-05, 9.951e-05, -0.0004475, -0.003401, 0.003133, -1.505e-05, -3.42e-06,
      0.002184, 6.466e-06, -0.001771, -1.343e-05, 1.778e-05, -2.184e-05, 1.778e-05, -1.343e-05, -0.001771, 6.466e-06, 0.002184,
      -3.42e-06, -1.505e-05, 0.003133, -0.003401, -0.0004475, 9.951e-05, -1.279e-05, -8.83e-07, -6.733e-06, -3.544e-06, -5.297e-06,
      -4.4e-06, -4.749e-06, -4.843e-06, -4.487e-06, -5.341e-06, -6.38e-06, 1.133e-05, -2.66e-05, -1.45e-06]
