# Calibration table of the turning-radius lookup: robot gas_sensing, substrate metal, 111 Hz square. Written by `calibrate` (docs/calibration.md).
format: footpad_robot/calibration_table/1
robot: gas_sensing
substrate: metal
frequency_hz: 111.0
waveform: square
min_speed_m_s: 0.0006
provenance:
  command: calibrate --robot gas_sensing --substrate metal --freq 111 --seconds 6 --jobs 1 --out config/calibration/gas_sensing_metal_111.yaml
  vpp: [100.0, 125.0, 150.0, 175.0, 200.0, 225.0, 250.0, 275.0, 300.0, 325.0, 350.0, 375.0, 400.0, 425.0, 450.0, 475.0, 500.0]
  bias_v: [-250.0, -240.0, -230.0, -220.0, -210.0, -200.0, -190.0, -180.0, -170.0, -160.0, -150.0, -140.0, -130.0, -120.0,
    -110.0, -100.0, -90.0, -80.0, -70.0, -60.0, -50.0, -40.0, -30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0,
    70.0, 80.0, 90.0, 100.0, 110.0, 120.0, 130.0, 140.0, 150.0, 160.0, 170.0, 180.0, 190.0, 200.0, 210.0, 220.0, 230.0, 240.0,
    250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 1
  run_time_s: 25.3
  fit: grid resolution (robot_control.lookup_fit.grid_fit_options)
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.00199912, curvature_1_m: 47.1488, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -240.0, speed_m_s: 0.00261827, curvature_1_m: 37.9806, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -230.0, speed_m_s: 0.00297388, curvature_1_m: 35.2899, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -220.0, speed_m_s: 0.00337261, curvature_1_m: 33.0654, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -210.0, speed_m_s: 0.00412585, curvature_1_m: 35.4987, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.0055232, curvature_1_m: 42.3637, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -190.0, speed_m_s: 0.00776072, curvature_1_m: 49.0995, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -180.0, speed_m_s: 0.0105642, curvature_1_m: 52.5157, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -170.0, speed_m_s: 0.0119289, curvature_1_m: 59.7197, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -160.0, speed_m_s: 0.0125501, curvature_1_m: 65.4044, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.0128899, curvature_1_m: 68.5241, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -140.0, speed_m_s: 0.0128293, curvature_1_m: 70.9786, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -130.0, speed_m_s: 0.0124049, curvature_1_m: 73.5777, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -120.0, speed_m_s: 0.011657, curvature_1_m: 76.8956, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -110.0, speed_m_s: 0.0105772, curvature_1_m: 82.4416, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.00951259, curvature_1_m: 87.248, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -90.0, speed_m_s: 0.0113501, curvature_1_m: 52.2095, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -80.0, speed_m_s: 0.0117603, curvature_1_m: 38.1005, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -70.0, speed_m_s: 0.0105775, curvature_1_m: 38.9189, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -60.0, speed_m_s: 0.00889309, curvature_1_m: 38.4282, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.00770923, curvature_1_m: 41.2933, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -40.0, speed_m_s: 0.00661398, curvature_1_m: 44.4994, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -30.0, speed_m_s: 0.00564828, curvature_1_m: 44.8693, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -20.0, speed_m_s: 0.00584295, curvature_1_m: 23.5476, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -10.0, speed_m_s: 0.00528947, curvature_1_m: 13.4553, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.0051031, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 10.0, speed_m_s: 0.00528947, curvature_1_m: -13.4553, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 20.0, speed_m_s: 0.00584295, curvature_1_m: -23.5476, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 30.0, speed_m_s: 0.00564828, curvature_1_m: -44.8693, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 40.0, speed_m_s: 0.00661398, curvature_1_m: -44.4994, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.00770923, curvature_1_m: -41.2933, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 60.0, speed_m_s: 0.00889309, curvature_1_m: -38.4282, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 70.0, speed_m_s: 0.0105775, curvature_1_m: -38.9189, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 80.0, speed_m_s: 0.0117603, curvature_1_m: -38.1005, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 90.0, speed_m_s: 0.0113501, curvature_1_m: -52.2095, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.00951259, curvature_1_m: -87.248, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 110.0, speed_m_s: 0.0105772, curvature_1_m: -82.4416, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 120.0, speed_m_s: 0.011657, curvature_1_m: -76.8956, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 130.0, speed_m_s: 0.0124049, curvature_1_m: -73.5777, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 140.0, speed_m_s: 0.0128293, curvature_1_m: -70.9786, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.0128899, curvature_1_m: -68.5241, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 160.0, speed_m_s: 0.0125501, curvature_1_m: -65.4044, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 170.0, speed_m_s: 0.0119289, curvature_1_m: -59.7197, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 180.0, speed_m_s: 0.0105642, curvature_1_m: -52.5157, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 190.0, speed_m_s: 0.00776072, curvature_1_m: -49.0995, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.0055232, curvature_1_m: -42.3637, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 210.0, speed_m_s: 0.00412585, curvature_1_m: -35.4987, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 220.0, speed_m_s: 0.00337261, curvature_1_m: -33.0654, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 230.0, speed_m_s: 0.00297388, curvature_1_m: -35.2899, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 240.0, speed_m_s: 0.00261827, curvature_1_m: -37.9806, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.00199912, curvature_1_m: -47.1488, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.00427815, curvature_1_m: 34.6394, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -240.0, speed_m_s: 0.00490535, curvature_1_m: 37.118, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -230.0, speed_m_s: 0.00623206, curvature_1_m: 44.059, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -220.0, speed_m_s: 0.00827082, curvature_1_m: 51.2529, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -210.0, speed_m_s: 0.0115857, curvature_1_m: 55.1206, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.0142467, curvature_1_m: 59.6456, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -190.0, speed_m_s: 0.0152408, curvature_1_m: 70.0376, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -180.0, speed_m_s: 0.0161703, curvature_1_m: 74.54, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -170.0, speed_m_s: 0.0166548, curvature_1_m: 77.4427, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -160.0, speed_m_s: 0.0166919, curvature_1_m: 79.9217, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0163159, curvature_1_m: 82.5219, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -140.0, speed_m_s: 0.015447, curvature_1_m: 86.9023, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -130.0, speed_m_s: 0.0143976, curvature_1_m: 91.0626, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -120.0, speed_m_s: 0.0132515, curvature_1_m: 94.8698, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -110.0, speed_m_s: 0.0132883, curvature_1_m: 77.1872, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0134895, curvature_1_m: 59.9084, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -90.0, speed_m_s: 0.0137553, curvature_1_m: 43.8467, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -80.0, speed_m_s: 0.0126173, curvature_1_m: 43.3895, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -70.0, speed_m_s: 0.0115781, curvature_1_m: 42.9503, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -60.0, speed_m_s: 0.00968191, curvature_1_m: 41.496, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.00865322, curvature_1_m: 42.6683, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -40.0, speed_m_s: 0.00772057, curvature_1_m: 43.4519, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -30.0, speed_m_s: 0.00933567, curvature_1_m: 22.2288, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -20.0, speed_m_s: 0.00847328, curvature_1_m: 17.3501, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -10.0, speed_m_s: 0.00794699, curvature_1_m: 9.59362, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.00776997, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 10.0, speed_m_s: 0.00794699, curvature_1_m: -9.59362, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 20.0, speed_m_s: 0.00847328, curvature_1_m: -17.3501, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 30.0, speed_m_s: 0.00933567, curvature_1_m: -22.2288, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 40.0, speed_m_s: 0.00772057, curvature_1_m: -43.4519, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.00865322, curvature_1_m: -42.6683, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 60.0, speed_m_s: 0.00968191, curvature_1_m: -41.496, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 70.0, speed_m_s: 0.0115781, curvature_1_m: -42.9503, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 80.0, speed_m_s: 0.0126173, curvature_1_m: -43.3895, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 90.0, speed_m_s: 0.0137553, curvature_1_m: -43.8467, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0134895, curvature_1_m: -59.9084, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 110.0, speed_m_s: 0.0132883, curvature_1_m: -77.1872, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 120.0, speed_m_s: 0.0132515, curvature_1_m: -94.8698, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 130.0, speed_m_s: 0.0143976, curvature_1_m: -91.0626, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 140.0, speed_m_s: 0.015447, curvature_1_m: -86.9023, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0163159, curvature_1_m: -82.5219, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 160.0, speed_m_s: 0.0166919, curvature_1_m: -79.9217, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 170.0, speed_m_s: 0.0166548, curvature_1_m: -77.4427, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 180.0, speed_m_s: 0.0161703, curvature_1_m: -74.54, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 190.0, speed_m_s: 0.0152408, curvature_1_m: -70.0376, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.0142467, curvature_1_m: -59.6456, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 210.0, speed_m_s: 0.0115857, curvature_1_m: -55.1206, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 220.0, speed_m_s: 0.00827082, curvature_1_m: -51.2529, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 230.0, speed_m_s: 0.00623206, curvature_1_m: -44.059, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 240.0, speed_m_s: 0.00490535, curvature_1_m: -37.118, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.00427815, curvature_1_m: -34.6394, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00808916, curvature_1_m: 52.9419, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -240.0, speed_m_s: 0.0109093, curvature_1_m: 58.1092, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -230.0, speed_m_s: 0.0146239, curvature_1_m: 60.1996, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -220.0, speed_m_s: 0.0169388, curvature_1_m: 67.368, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -210.0, speed_m_s: 0.0183351, curvature_1_m: 76.7962, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.0196329, curvature_1_m: 80.9972, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -190.0, speed_m_s: 0.0204357, curvature_1_m: 83.9262, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -180.0, speed_m_s: 0.0207405, curvature_1_m: 86.4528, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -170.0, speed_m_s: 0.0204882, curvature_1_m: 89.7003, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -160.0, speed_m_s: 0.0198048, curvature_1_m: 93.4296, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0188689, curvature_1_m: 96.6937, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -140.0, speed_m_s: 0.0177424, curvature_1_m: 99.662, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -130.0, speed_m_s: 0.0164952, curvature_1_m: 102.381, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -120.0, speed_m_s: 0.0160573, curvature_1_m: 80.6172, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -110.0, speed_m_s: 0.0156033, curvature_1_m: 67.8639, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0155494, curvature_1_m: 51.7068, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -90.0, speed_m_s: 0.0142738, curvature_1_m: 50.7314, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -80.0, speed_m_s: 0.0131652, curvature_1_m: 49.4736, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -70.0, speed_m_s: 0.0122071, curvature_1_m: 48.1271, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -60.0, speed_m_s: 0.0107266, curvature_1_m: 42.9069, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.00970208, curvature_1_m: 43.3499, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -40.0, speed_m_s: 0.00888734, curvature_1_m: 42.4331, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -30.0, speed_m_s: 0.00819191, curvature_1_m: 39.0284, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -20.0, speed_m_s: 0.00764403, curvature_1_m: 31.427, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -10.0, speed_m_s: 0.0105955, curvature_1_m: 7.38692, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0104335, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 10.0, speed_m_s: 0.0105955, curvature_1_m: -7.38692, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 20.0, speed_m_s: 0.00764403, curvature_1_m: -31.427, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 30.0, speed_m_s: 0.00819191, curvature_1_m: -39.0284, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 40.0, speed_m_s: 0.00888734, curvature_1_m: -42.4331, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.00970208, curvature_1_m: -43.3499, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 60.0, speed_m_s: 0.0107266, curvature_1_m: -42.9069, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 70.0, speed_m_s: 0.0122071, curvature_1_m: -48.1271, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 80.0, speed_m_s: 0.0131652, curvature_1_m: -49.4736, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 90.0, speed_m_s: 0.0142738, curvature_1_m: -50.7314, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0155494, curvature_1_m: -51.7068, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 110.0, speed_m_s: 0.0156033, curvature_1_m: -67.8639, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 120.0, speed_m_s: 0.0160573, curvature_1_m: -80.6172, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 130.0, speed_m_s: 0.0164952, curvature_1_m: -102.381, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 140.0, speed_m_s: 0.0177424, curvature_1_m: -99.662, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0188689, curvature_1_m: -96.6937, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 160.0, speed_m_s: 0.0198048, curvature_1_m: -93.4296, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 170.0, speed_m_s: 0.0204882, curvature_1_m: -89.7003, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 180.0, speed_m_s: 0.0207405, curvature_1_m: -86.4528, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 190.0, speed_m_s: 0.0204357, curvature_1_m: -83.9262, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.0196329, curvature_1_m: -80.9972, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 210.0, speed_m_s: 0.0183351, curvature_1_m: -76.7962, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 220.0, speed_m_s: 0.0169388, curvature_1_m: -67.368, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 230.0, speed_m_s: 0.0146239, curvature_1_m: -60.1996, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 240.0, speed_m_s: 0.0109093, curvature_1_m: -58.1092, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00808916, curvature_1_m: -52.9419, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.0168869, curvature_1_m: 64.9725, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -240.0, speed_m_s: 0.0193718, curvature_1_m: 70.974, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -230.0, speed_m_s: 0.0209116, curvature_1_m: 81.1941, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -220.0, speed_m_s: 0.0226944, curvature_1_m: 85.5493, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -210.0, speed_m_s: 0.0240037, curvature_1_m: 88.5677, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0247757, curvature_1_m: 91.1016, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -190.0, speed_m_s: 0.0248622, curvature_1_m: 94.6386, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -180.0, speed_m_s: 0.0245597, curvature_1_m: 97.6719, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -170.0, speed_m_s: 0.0238771, curvature_1_m: 100.329, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -160.0, speed_m_s: 0.0228817, curvature_1_m: 102.749, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0216508, curvature_1_m: 105.007, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -140.0, speed_m_s: 0.0202632, curvature_1_m: 107.121, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -130.0, speed_m_s: 0.0188811, curvature_1_m: 87.6362, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -120.0, speed_m_s: 0.0182943, curvature_1_m: 69.454, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -110.0, speed_m_s: 0.0169172, curvature_1_m: 71.5564, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0168121, curvature_1_m: 54.4787, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -90.0, speed_m_s: 0.0151138, curvature_1_m: 55.5424, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -80.0, speed_m_s: 0.0138218, curvature_1_m: 54.7689, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -70.0, speed_m_s: 0.0128843, curvature_1_m: 52.6019, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -60.0, speed_m_s: 0.0121114, curvature_1_m: 50.6623, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0114355, curvature_1_m: 49.2393, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -40.0, speed_m_s: 0.0101771, curvature_1_m: 41.289, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -30.0, speed_m_s: 0.00953528, curvature_1_m: 36.9967, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -20.0, speed_m_s: 0.00907544, curvature_1_m: 28.9695, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -10.0, speed_m_s: 0.00877377, curvature_1_m: 16.5351, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.00869817, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 10.0, speed_m_s: 0.00877377, curvature_1_m: -16.5351, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 20.0, speed_m_s: 0.00907544, curvature_1_m: -28.9695, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 30.0, speed_m_s: 0.00953528, curvature_1_m: -36.9967, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 40.0, speed_m_s: 0.0101771, curvature_1_m: -41.289, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0114355, curvature_1_m: -49.2393, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 60.0, speed_m_s: 0.0121114, curvature_1_m: -50.6623, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 70.0, speed_m_s: 0.0128843, curvature_1_m: -52.6019, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 80.0, speed_m_s: 0.0138218, curvature_1_m: -54.7689, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 90.0, speed_m_s: 0.0151138, curvature_1_m: -55.5424, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0168121, curvature_1_m: -54.4787, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 110.0, speed_m_s: 0.0169172, curvature_1_m: -71.5564, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 120.0, speed_m_s: 0.0182943, curvature_1_m: -69.454, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 130.0, speed_m_s: 0.0188811, curvature_1_m: -87.6362, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 140.0, speed_m_s: 0.0202632, curvature_1_m: -107.121, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0216508, curvature_1_m: -105.007, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 160.0, speed_m_s: 0.0228817, curvature_1_m: -102.749, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 170.0, speed_m_s: 0.0238771, curvature_1_m: -100.329, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 180.0, speed_m_s: 0.0245597, curvature_1_m: -97.6719, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 190.0, speed_m_s: 0.0248622, curvature_1_m: -94.6386, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0247757, curvature_1_m: -91.1016, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 210.0, speed_m_s: 0.0240037, curvature_1_m: -88.5677, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 220.0, speed_m_s: 0.0226944, curvature_1_m: -85.5493, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 230.0, speed_m_s: 0.0209116, curvature_1_m: -81.1941, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 240.0, speed_m_s: 0.0193718, curvature_1_m: -70.974, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.0168869, curvature_1_m: -64.9725, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.0229078, curvature_1_m: 83.6031, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -240.0, speed_m_s: 0.0250641, curvature_1_m: 88.7054, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -230.0, speed_m_s: 0.0270162, curvature_1_m: 91.8968, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -220.0, speed_m_s: 0.0284067, curvature_1_m: 94.6818, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -210.0, speed_m_s: 0.0291151, curvature_1_m: 97.9251, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0293947, curvature_1_m: 100.475, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -190.0, speed_m_s: 0.0291788, curvature_1_m: 102.679, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -180.0, speed_m_s: 0.0285172, curvature_1_m: 104.667, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -170.0, speed_m_s: 0.0274841, curvature_1_m: 106.511, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -160.0, speed_m_s: 0.0261593, curvature_1_m: 108.266, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0246271, curvature_1_m: 109.954, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -140.0, speed_m_s: 0.0229838, curvature_1_m: 111.509, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -130.0, speed_m_s: 0.0208058, curvature_1_m: 79.5178, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -120.0, speed_m_s: 0.0199708, curvature_1_m: 70.6829, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -110.0, speed_m_s: 0.0185338, curvature_1_m: 72.3283, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0184196, curvature_1_m: 54.7005, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -90.0, speed_m_s: 0.0166831, curvature_1_m: 55.7399, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -80.0, speed_m_s: 0.0150343, curvature_1_m: 56.4959, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -70.0, speed_m_s: 0.0136873, curvature_1_m: 56.2143, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -60.0, speed_m_s: 0.0128633, curvature_1_m: 53.6662, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0122576, curvature_1_m: 50.8649, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -40.0, speed_m_s: 0.0117505, curvature_1_m: 47.3624, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -30.0, speed_m_s: 0.0113192, curvature_1_m: 41.6968, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -20.0, speed_m_s: 0.0111529, curvature_1_m: 25.6605, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -10.0, speed_m_s: 0.0109235, curvature_1_m: 14.0476, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0108583, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 10.0, speed_m_s: 0.0109235, curvature_1_m: -14.0476, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 20.0, speed_m_s: 0.0111529, curvature_1_m: -25.6605, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 30.0, speed_m_s: 0.0113192, curvature_1_m: -41.6968, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 40.0, speed_m_s: 0.0117505, curvature_1_m: -47.3624, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0122576, curvature_1_m: -50.8649, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 60.0, speed_m_s: 0.0128633, curvature_1_m: -53.6662, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 70.0, speed_m_s: 0.0136873, curvature_1_m: -56.2143, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 80.0, speed_m_s: 0.0150343, curvature_1_m: -56.4959, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 90.0, speed_m_s: 0.0166831, curvature_1_m: -55.7399, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0184196, curvature_1_m: -54.7005, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 110.0, speed_m_s: 0.0185338, curvature_1_m: -72.3283, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 120.0, speed_m_s: 0.0199708, curvature_1_m: -70.6829, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 130.0, speed_m_s: 0.0208058, curvature_1_m: -79.5178, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 140.0, speed_m_s: 0.0229838, curvature_1_m: -111.509, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0246271, curvature_1_m: -109.954, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 160.0, speed_m_s: 0.0261593, curvature_1_m: -108.266, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 170.0, speed_m_s: 0.0274841, curvature_1_m: -106.511, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 180.0, speed_m_s: 0.0285172, curvature_1_m: -104.667, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 190.0, speed_m_s: 0.0291788, curvature_1_m: -102.679, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0293947, curvature_1_m: -100.475, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 210.0, speed_m_s: 0.0291151, curvature_1_m: -97.9251, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 220.0, speed_m_s: 0.0284067, curvature_1_m: -94.6818, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 230.0, speed_m_s: 0.0270162, curvature_1_m: -91.8968, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 240.0, speed_m_s: 0.0250641, curvature_1_m: -88.7054, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.0229078, curvature_1_m: -83.6031, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.0291164, curvature_1_m: 94.2207, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -240.0, speed_m_s: 0.0312366, curvature_1_m: 97.2756, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -230.0, speed_m_s: 0.0327761, curvature_1_m: 100.157, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -220.0, speed_m_s: 0.033845, curvature_1_m: 102.354, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -210.0, speed_m_s: 0.0343382, curvature_1_m: 104.214, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0342599, curvature_1_m: 105.88, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -190.0, speed_m_s: 0.0336716, curvature_1_m: 107.407, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -180.0, speed_m_s: 0.0326437, curvature_1_m: 108.843, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -170.0, speed_m_s: 0.0312577, curvature_1_m: 110.228, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -160.0, speed_m_s: 0.0296026, curvature_1_m: 111.582, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.027775, curvature_1_m: 112.887, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -140.0, speed_m_s: 0.0236526, curvature_1_m: 78.9554, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -130.0, speed_m_s: 0.0226344, curvature_1_m: 68.9607, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -120.0, speed_m_s: 0.0216917, curvature_1_m: 70.2121, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -110.0, speed_m_s: 0.0210828, curvature_1_m: 51.5207, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0200726, curvature_1_m: 53.2432, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -90.0, speed_m_s: 0.0186602, curvature_1_m: 54.2746, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -80.0, speed_m_s: 0.0168693, curvature_1_m: 54.6793, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -70.0, speed_m_s: 0.0153414, curvature_1_m: 54.5905, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -60.0, speed_m_s: 0.0140588, curvature_1_m: 53.9062, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0130958, curvature_1_m: 52.1426, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -40.0, speed_m_s: 0.0126039, curvature_1_m: 47.6224, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -30.0, speed_m_s: 0.0122751, curvature_1_m: 40.8054, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -20.0, speed_m_s: 0.0120314, curvature_1_m: 30.7579, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -10.0, speed_m_s: 0.0119067, curvature_1_m: 15.3537, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0118949, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 10.0, speed_m_s: 0.0119067, curvature_1_m: -15.3537, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 20.0, speed_m_s: 0.0120314, curvature_1_m: -30.7579, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 30.0, speed_m_s: 0.0122751, curvature_1_m: -40.8054, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 40.0, speed_m_s: 0.0126039, curvature_1_m: -47.6224, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0130958, curvature_1_m: -52.1426, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 60.0, speed_m_s: 0.0140588, curvature_1_m: -53.9062, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 70.0, speed_m_s: 0.0153414, curvature_1_m: -54.5905, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 80.0, speed_m_s: 0.0168693, curvature_1_m: -54.6793, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 90.0, speed_m_s: 0.0186602, curvature_1_m: -54.2746, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0200726, curvature_1_m: -53.2432, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 110.0, speed_m_s: 0.0210828, curvature_1_m: -51.5207, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 120.0, speed_m_s: 0.0216917, curvature_1_m: -70.2121, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 130.0, speed_m_s: 0.0226344, curvature_1_m: -68.9607, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 140.0, speed_m_s: 0.0236526, curvature_1_m: -78.9554, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.027775, curvature_1_m: -112.887, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 160.0, speed_m_s: 0.0296026, curvature_1_m: -111.582, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 170.0, speed_m_s: 0.0312577, curvature_1_m: -110.228, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 180.0, speed_m_s: 0.0326437, curvature_1_m: -108.843, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 190.0, speed_m_s: 0.0336716, curvature_1_m: -107.407, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0342599, curvature_1_m: -105.88, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 210.0, speed_m_s: 0.0343382, curvature_1_m: -104.214, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 220.0, speed_m_s: 0.033845, curvature_1_m: -102.354, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 230.0, speed_m_s: 0.0327761, curvature_1_m: -100.157, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 240.0, speed_m_s: 0.0312366, curvature_1_m: -97.2756, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.0291164, curvature_1_m: -94.2207, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.035335, curvature_1_m: 101.748, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -240.0, speed_m_s: 0.0373639, curvature_1_m: 103.671, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -230.0, speed_m_s: 0.0388047, curvature_1_m: 105.234, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -220.0, speed_m_s: 0.0395698, curvature_1_m: 106.645, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -210.0, speed_m_s: 0.0397046, curvature_1_m: 107.935, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0392602, curvature_1_m: 109.134, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -190.0, speed_m_s: 0.038301, curvature_1_m: 110.275, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -180.0, speed_m_s: 0.0369074, curvature_1_m: 111.383, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -170.0, speed_m_s: 0.035172, curvature_1_m: 112.474, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -160.0, speed_m_s: 0.0331944, curvature_1_m: 113.547, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0310877, curvature_1_m: 114.535, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -140.0, speed_m_s: 0.0256036, curvature_1_m: 78.5123, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -130.0, speed_m_s: 0.0244212, curvature_1_m: 67.9457, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -120.0, speed_m_s: 0.023488, curvature_1_m: 68.6056, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -110.0, speed_m_s: 0.0227632, curvature_1_m: 49.2693, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0217686, curvature_1_m: 50.6657, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -90.0, speed_m_s: 0.0206551, curvature_1_m: 51.7407, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -80.0, speed_m_s: 0.0190801, curvature_1_m: 51.9278, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -70.0, speed_m_s: 0.0174068, curvature_1_m: 51.3949, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -60.0, speed_m_s: 0.0160133, curvature_1_m: 50.2022, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.01487, curvature_1_m: 48.2674, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -40.0, speed_m_s: 0.0139856, curvature_1_m: 44.913, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -30.0, speed_m_s: 0.013361, curvature_1_m: 38.863, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -20.0, speed_m_s: 0.0129962, curvature_1_m: 28.176, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -10.0, speed_m_s: 0.0128855, curvature_1_m: 13.6332, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0128883, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 10.0, speed_m_s: 0.0128855, curvature_1_m: -13.6332, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 20.0, speed_m_s: 0.0129962, curvature_1_m: -28.176, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 30.0, speed_m_s: 0.013361, curvature_1_m: -38.863, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 40.0, speed_m_s: 0.0139856, curvature_1_m: -44.913, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.01487, curvature_1_m: -48.2674, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 60.0, speed_m_s: 0.0160133, curvature_1_m: -50.2022, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 70.0, speed_m_s: 0.0174068, curvature_1_m: -51.3949, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 80.0, speed_m_s: 0.0190801, curvature_1_m: -51.9278, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 90.0, speed_m_s: 0.0206551, curvature_1_m: -51.7407, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0217686, curvature_1_m: -50.6657, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 110.0, speed_m_s: 0.0227632, curvature_1_m: -49.2693, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 120.0, speed_m_s: 0.023488, curvature_1_m: -68.6056, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 130.0, speed_m_s: 0.0244212, curvature_1_m: -67.9457, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 140.0, speed_m_s: 0.0256036, curvature_1_m: -78.5123, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0310877, curvature_1_m: -114.535, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 160.0, speed_m_s: 0.0331944, curvature_1_m: -113.547, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 170.0, speed_m_s: 0.035172, curvature_1_m: -112.474, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 180.0, speed_m_s: 0.0369074, curvature_1_m: -111.383, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 190.0, speed_m_s: 0.038301, curvature_1_m: -110.275, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0392602, curvature_1_m: -109.134, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 210.0, speed_m_s: 0.0397046, curvature_1_m: -107.935, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 220.0, speed_m_s: 0.0395698, curvature_1_m: -106.645, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 230.0, speed_m_s: 0.0388047, curvature_1_m: -105.234, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 240.0, speed_m_s: 0.0373639, curvature_1_m: -103.671, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.035335, curvature_1_m: -101.748, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0419811, curvature_1_m: 105.989, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -240.0, speed_m_s: 0.0438282, curvature_1_m: 107.154, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -230.0, speed_m_s: 0.0449523, curvature_1_m: 108.239, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -220.0, speed_m_s: 0.0453868, curvature_1_m: 109.252, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -210.0, speed_m_s: 0.0451722, curvature_1_m: 110.212, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0443644, curvature_1_m: 111.134, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -190.0, speed_m_s: 0.0430386, curvature_1_m: 112.034, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -180.0, speed_m_s: 0.0412873, curvature_1_m: 112.921, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -170.0, speed_m_s: 0.0392138, curvature_1_m: 113.796, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -160.0, speed_m_s: 0.036928, curvature_1_m: 114.636, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0297049, curvature_1_m: 84.334, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -140.0, speed_m_s: 0.0278054, curvature_1_m: 76.9403, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -130.0, speed_m_s: 0.0263531, curvature_1_m: 65.9852, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -120.0, speed_m_s: 0.0254333, curvature_1_m: 66.1647, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -110.0, speed_m_s: 0.0245566, curvature_1_m: 46.4069, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0235738, curvature_1_m: 47.4223, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -90.0, speed_m_s: 0.0224645, curvature_1_m: 48.2794, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -80.0, speed_m_s: 0.021298, curvature_1_m: 48.5526, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -70.0, speed_m_s: 0.0198259, curvature_1_m: 47.7728, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -60.0, speed_m_s: 0.0183093, curvature_1_m: 46.0465, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0170723, curvature_1_m: 43.4262, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -40.0, speed_m_s: 0.0161353, curvature_1_m: 39.3756, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -30.0, speed_m_s: 0.0154796, curvature_1_m: 32.874, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -20.0, speed_m_s: 0.0151062, curvature_1_m: 22.6161, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -10.0, speed_m_s: 0.0149497, curvature_1_m: 11.2311, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.014935, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 10.0, speed_m_s: 0.0149497, curvature_1_m: -11.2311, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 20.0, speed_m_s: 0.0151062, curvature_1_m: -22.6161, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 30.0, speed_m_s: 0.0154796, curvature_1_m: -32.874, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 40.0, speed_m_s: 0.0161353, curvature_1_m: -39.3756, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0170723, curvature_1_m: -43.4262, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 60.0, speed_m_s: 0.0183093, curvature_1_m: -46.0465, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 70.0, speed_m_s: 0.0198259, curvature_1_m: -47.7728, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 80.0, speed_m_s: 0.021298, curvature_1_m: -48.5526, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 90.0, speed_m_s: 0.0224645, curvature_1_m: -48.2794, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0235738, curvature_1_m: -47.4223, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 110.0, speed_m_s: 0.0245566, curvature_1_m: -46.4069, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 120.0, speed_m_s: 0.0254333, curvature_1_m: -66.1647, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 130.0, speed_m_s: 0.0263531, curvature_1_m: -65.9852, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 140.0, speed_m_s: 0.0278054, curvature_1_m: -76.9403, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0297049, curvature_1_m: -84.334, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 160.0, speed_m_s: 0.036928, curvature_1_m: -114.636, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 170.0, speed_m_s: 0.0392138, curvature_1_m: -113.796, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 180.0, speed_m_s: 0.0412873, curvature_1_m: -112.921, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 190.0, speed_m_s: 0.0430386, curvature_1_m: -112.034, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0443644, curvature_1_m: -111.134, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 210.0, speed_m_s: 0.0451722, curvature_1_m: -110.212, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 220.0, speed_m_s: 0.0453868, curvature_1_m: -109.252, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 230.0, speed_m_s: 0.0449523, curvature_1_m: -108.239, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 240.0, speed_m_s: 0.0438282, curvature_1_m: -107.154, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0419811, curvature_1_m: -105.989, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0487552, curvature_1_m: 108.457, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -240.0, speed_m_s: 0.0503289, curvature_1_m: 109.291, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -230.0, speed_m_s: 0.0511564, curvature_1_m: 110.094, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -220.0, speed_m_s: 0.0512683, curvature_1_m: 110.87, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -210.0, speed_m_s: 0.0507095, curvature_1_m: 111.626, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0495462, curvature_1_m: 112.369, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -190.0, speed_m_s: 0.0478658, curvature_1_m: 113.099, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -180.0, speed_m_s: 0.0457717, curvature_1_m: 113.815, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -170.0, speed_m_s: 0.0433767, curvature_1_m: 114.505, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -160.0, speed_m_s: 0.0408014, curvature_1_m: 115.128, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0326142, curvature_1_m: 82.9389, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -140.0, speed_m_s: 0.0303607, curvature_1_m: 74.7781, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -130.0, speed_m_s: 0.0285109, curvature_1_m: 63.3394, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -120.0, speed_m_s: 0.027612, curvature_1_m: 63.1331, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -110.0, speed_m_s: 0.026642, curvature_1_m: 62.5061, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0255541, curvature_1_m: 43.7124, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -90.0, speed_m_s: 0.0244186, curvature_1_m: 44.342, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -80.0, speed_m_s: 0.0232483, curvature_1_m: 44.4358, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -70.0, speed_m_s: 0.0221044, curvature_1_m: 43.6678, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -60.0, speed_m_s: 0.0209152, curvature_1_m: 41.7341, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0197106, curvature_1_m: 38.4346, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -40.0, speed_m_s: 0.0187995, curvature_1_m: 33.5955, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -30.0, speed_m_s: 0.01822, curvature_1_m: 26.5861, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -20.0, speed_m_s: 0.0179213, curvature_1_m: 18.1283, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -10.0, speed_m_s: 0.017851, curvature_1_m: 9.10426, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0178724, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 10.0, speed_m_s: 0.017851, curvature_1_m: -9.10426, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 20.0, speed_m_s: 0.0179213, curvature_1_m: -18.1283, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 30.0, speed_m_s: 0.01822, curvature_1_m: -26.5861, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 40.0, speed_m_s: 0.0187995, curvature_1_m: -33.5955, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0197106, curvature_1_m: -38.4346, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 60.0, speed_m_s: 0.0209152, curvature_1_m: -41.7341, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 70.0, speed_m_s: 0.0221044, curvature_1_m: -43.6678, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 80.0, speed_m_s: 0.0232483, curvature_1_m: -44.4358, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 90.0, speed_m_s: 0.0244186, curvature_1_m: -44.342, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0255541, curvature_1_m: -43.7124, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 110.0, speed_m_s: 0.026642, curvature_1_m: -62.5061, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 120.0, speed_m_s: 0.027612, curvature_1_m: -63.1331, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 130.0, speed_m_s: 0.0285109, curvature_1_m: -63.3394, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 140.0, speed_m_s: 0.0303607, curvature_1_m: -74.7781, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0326142, curvature_1_m: -82.9389, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 160.0, speed_m_s: 0.0408014, curvature_1_m: -115.128, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 170.0, speed_m_s: 0.0433767, curvature_1_m: -114.505, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 180.0, speed_m_s: 0.0457717, curvature_1_m: -113.815, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 190.0, speed_m_s: 0.0478658, curvature_1_m: -113.099, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0495462, curvature_1_m: -112.369, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 210.0, speed_m_s: 0.0507095, curvature_1_m: -111.626, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 220.0, speed_m_s: 0.0512683, curvature_1_m: -110.87, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 230.0, speed_m_s: 0.0511564, curvature_1_m: -110.094, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 240.0, speed_m_s: 0.0503289, curvature_1_m: -109.291, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0487552, curvature_1_m: -108.457, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0555298, curvature_1_m: 109.995, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -240.0, speed_m_s: 0.0568464, curvature_1_m: 110.629, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -230.0, speed_m_s: 0.0573861, curvature_1_m: 111.258, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -220.0, speed_m_s: 0.0571833, curvature_1_m: 111.884, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -210.0, speed_m_s: 0.0562915, curvature_1_m: 112.503, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.054788, curvature_1_m: 113.113, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -190.0, speed_m_s: 0.052771, curvature_1_m: 113.707, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -180.0, speed_m_s: 0.0503538, curvature_1_m: 114.274, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -170.0, speed_m_s: 0.047657, curvature_1_m: 114.791, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -160.0, speed_m_s: 0.0448125, curvature_1_m: 115.2, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0344147, curvature_1_m: 72.8728, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -140.0, speed_m_s: 0.0333654, curvature_1_m: 72.6411, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -130.0, speed_m_s: 0.0309663, curvature_1_m: 60.337, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -120.0, speed_m_s: 0.030121, curvature_1_m: 59.7857, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -110.0, speed_m_s: 0.029234, curvature_1_m: 58.7781, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0277411, curvature_1_m: 39.7171, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -90.0, speed_m_s: 0.0266286, curvature_1_m: 40.001, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -80.0, speed_m_s: 0.0254076, curvature_1_m: 39.9674, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -70.0, speed_m_s: 0.0242589, curvature_1_m: 39.0151, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -60.0, speed_m_s: 0.0232939, curvature_1_m: 36.8213, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0225103, curvature_1_m: 33.2607, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -40.0, speed_m_s: 0.0218764, curvature_1_m: 28.0113, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -30.0, speed_m_s: 0.0214199, curvature_1_m: 21.895, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -20.0, speed_m_s: 0.0212461, curvature_1_m: 14.847, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -10.0, speed_m_s: 0.0213024, curvature_1_m: 7.42594, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0213802, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 10.0, speed_m_s: 0.0213024, curvature_1_m: -7.42594, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 20.0, speed_m_s: 0.0212461, curvature_1_m: -14.847, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 30.0, speed_m_s: 0.0214199, curvature_1_m: -21.895, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 40.0, speed_m_s: 0.0218764, curvature_1_m: -28.0113, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0225103, curvature_1_m: -33.2607, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 60.0, speed_m_s: 0.0232939, curvature_1_m: -36.8213, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 70.0, speed_m_s: 0.0242589, curvature_1_m: -39.0151, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 80.0, speed_m_s: 0.0254076, curvature_1_m: -39.9674, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 90.0, speed_m_s: 0.0266286, curvature_1_m: -40.001, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0277411, curvature_1_m: -39.7171, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 110.0, speed_m_s: 0.029234, curvature_1_m: -58.7781, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 120.0, speed_m_s: 0.030121, curvature_1_m: -59.7857, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 130.0, speed_m_s: 0.0309663, curvature_1_m: -60.337, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 140.0, speed_m_s: 0.0333654, curvature_1_m: -72.6411, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0344147, curvature_1_m: -72.8728, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 160.0, speed_m_s: 0.0448125, curvature_1_m: -115.2, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 170.0, speed_m_s: 0.047657, curvature_1_m: -114.791, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 180.0, speed_m_s: 0.0503538, curvature_1_m: -114.274, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 190.0, speed_m_s: 0.052771, curvature_1_m: -113.707, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.054788, curvature_1_m: -113.113, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 210.0, speed_m_s: 0.0562915, curvature_1_m: -112.503, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 220.0, speed_m_s: 0.0571833, curvature_1_m: -111.884, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 230.0, speed_m_s: 0.0573861, curvature_1_m: -111.258, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 240.0, speed_m_s: 0.0568464, curvature_1_m: -110.629, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0555298, curvature_1_m: -109.995, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0622798, curvature_1_m: 110.968, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -240.0, speed_m_s: 0.063349, curvature_1_m: 111.474, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -230.0, speed_m_s: 0.0636111, curvature_1_m: 111.991, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -220.0, speed_m_s: 0.063107, curvature_1_m: 112.511, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -210.0, speed_m_s: 0.0619, curvature_1_m: 113.026, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0600774, curvature_1_m: 113.527, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -190.0, speed_m_s: 0.0577463, curvature_1_m: 114.0, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -180.0, speed_m_s: 0.0550286, curvature_1_m: 114.426, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -170.0, speed_m_s: 0.0520513, curvature_1_m: 114.772, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -160.0, speed_m_s: 0.0489577, curvature_1_m: 114.967, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0385096, curvature_1_m: 70.3402, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -140.0, speed_m_s: 0.0376353, curvature_1_m: 69.6571, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -130.0, speed_m_s: 0.0337446, curvature_1_m: 57.4071, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -120.0, speed_m_s: 0.0329555, curvature_1_m: 56.569, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -110.0, speed_m_s: 0.0321331, curvature_1_m: 55.266, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0301556, curvature_1_m: 35.5856, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -90.0, speed_m_s: 0.0291611, curvature_1_m: 35.3725, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -80.0, speed_m_s: 0.0279894, curvature_1_m: 35.0274, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -70.0, speed_m_s: 0.0268508, curvature_1_m: 33.912, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -60.0, speed_m_s: 0.0259167, curvature_1_m: 31.5502, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0252481, curvature_1_m: 27.7188, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -40.0, speed_m_s: 0.0248331, curvature_1_m: 23.2787, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -30.0, speed_m_s: 0.0246638, curvature_1_m: 18.1457, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -20.0, speed_m_s: 0.0247457, curvature_1_m: 12.3177, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -10.0, speed_m_s: 0.0249707, curvature_1_m: 6.16588, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0250891, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 10.0, speed_m_s: 0.0249707, curvature_1_m: -6.16588, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 20.0, speed_m_s: 0.0247457, curvature_1_m: -12.3177, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 30.0, speed_m_s: 0.0246638, curvature_1_m: -18.1457, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 40.0, speed_m_s: 0.0248331, curvature_1_m: -23.2787, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0252481, curvature_1_m: -27.7188, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 60.0, speed_m_s: 0.0259167, curvature_1_m: -31.5502, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 70.0, speed_m_s: 0.0268508, curvature_1_m: -33.912, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 80.0, speed_m_s: 0.0279894, curvature_1_m: -35.0274, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 90.0, speed_m_s: 0.0291611, curvature_1_m: -35.3725, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0301556, curvature_1_m: -35.5856, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 110.0, speed_m_s: 0.0321331, curvature_1_m: -55.266, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 120.0, speed_m_s: 0.0329555, curvature_1_m: -56.569, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 130.0, speed_m_s: 0.0337446, curvature_1_m: -57.4071, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 140.0, speed_m_s: 0.0376353, curvature_1_m: -69.6571, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0385096, curvature_1_m: -70.3402, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 160.0, speed_m_s: 0.0489577, curvature_1_m: -114.967, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 170.0, speed_m_s: 0.0520513, curvature_1_m: -114.772, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 180.0, speed_m_s: 0.0550286, curvature_1_m: -114.426, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 190.0, speed_m_s: 0.0577463, curvature_1_m: -114.0, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0600774, curvature_1_m: -113.527, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 210.0, speed_m_s: 0.0619, curvature_1_m: -113.026, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 220.0, speed_m_s: 0.063107, curvature_1_m: -112.511, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 230.0, speed_m_s: 0.0636111, curvature_1_m: -111.991, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 240.0, speed_m_s: 0.063349, curvature_1_m: -111.474, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0622798, curvature_1_m: -110.968, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0689743, curvature_1_m: 111.585, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -240.0, speed_m_s: 0.0698077, curvature_1_m: 112.006, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -230.0, speed_m_s: 0.0698072, curvature_1_m: 112.441, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -220.0, speed_m_s: 0.0690215, curvature_1_m: 112.879, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -210.0, speed_m_s: 0.0675225, curvature_1_m: 113.306, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0654051, curvature_1_m: 113.709, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -190.0, speed_m_s: 0.0627851, curvature_1_m: 114.066, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -180.0, speed_m_s: 0.0597905, curvature_1_m: 114.352, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -170.0, speed_m_s: 0.056555, curvature_1_m: 114.528, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -160.0, speed_m_s: 0.0532311, curvature_1_m: 114.509, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0463346, curvature_1_m: 75.6751, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -140.0, speed_m_s: 0.0426774, curvature_1_m: 66.5546, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -130.0, speed_m_s: 0.0368172, curvature_1_m: 54.7529, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -120.0, speed_m_s: 0.0361008, curvature_1_m: 53.6293, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -110.0, speed_m_s: 0.0353659, curvature_1_m: 52.0235, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0346372, curvature_1_m: 49.9539, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -90.0, speed_m_s: 0.0320933, curvature_1_m: 30.6251, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -80.0, speed_m_s: 0.0311318, curvature_1_m: 29.7297, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -70.0, speed_m_s: 0.0300957, curvature_1_m: 28.3208, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -60.0, speed_m_s: 0.0292395, curvature_1_m: 25.7832, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.0286755, curvature_1_m: 22.4537, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -40.0, speed_m_s: 0.0283348, curvature_1_m: 18.8687, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -30.0, speed_m_s: 0.0283086, curvature_1_m: 14.5454, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -20.0, speed_m_s: 0.0285257, curvature_1_m: 9.76337, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -10.0, speed_m_s: 0.028752, curvature_1_m: 4.85809, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.0288014, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 10.0, speed_m_s: 0.028752, curvature_1_m: -4.85809, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 20.0, speed_m_s: 0.0285257, curvature_1_m: -9.76337, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 30.0, speed_m_s: 0.0283086, curvature_1_m: -14.5454, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 40.0, speed_m_s: 0.0283348, curvature_1_m: -18.8687, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.0286755, curvature_1_m: -22.4537, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 60.0, speed_m_s: 0.0292395, curvature_1_m: -25.7832, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 70.0, speed_m_s: 0.0300957, curvature_1_m: -28.3208, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 80.0, speed_m_s: 0.0311318, curvature_1_m: -29.7297, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 90.0, speed_m_s: 0.0320933, curvature_1_m: -30.6251, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0346372, curvature_1_m: -49.9539, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 110.0, speed_m_s: 0.0353659, curvature_1_m: -52.0235, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 120.0, speed_m_s: 0.0361008, curvature_1_m: -53.6293, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 130.0, speed_m_s: 0.0368172, curvature_1_m: -54.7529, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 140.0, speed_m_s: 0.0426774, curvature_1_m: -66.5546, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0463346, curvature_1_m: -75.6751, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 160.0, speed_m_s: 0.0532311, curvature_1_m: -114.509, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 170.0, speed_m_s: 0.056555, curvature_1_m: -114.528, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 180.0, speed_m_s: 0.0597905, curvature_1_m: -114.352, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 190.0, speed_m_s: 0.0627851, curvature_1_m: -114.066, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0654051, curvature_1_m: -113.709, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 210.0, speed_m_s: 0.0675225, curvature_1_m: -113.306, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 220.0, speed_m_s: 0.0690215, curvature_1_m: -112.879, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 230.0, speed_m_s: 0.0698072, curvature_1_m: -112.441, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 240.0, speed_m_s: 0.0698077, curvature_1_m: -112.006, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0689743, curvature_1_m: -111.585, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.075586, curvature_1_m: 111.971, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -240.0, speed_m_s: 0.0761997, curvature_1_m: 112.329, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -230.0, speed_m_s: 0.075957, curvature_1_m: 112.698, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -220.0, speed_m_s: 0.0749136, curvature_1_m: 113.064, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -210.0, speed_m_s: 0.0731482, curvature_1_m: 113.411, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0707629, curvature_1_m: 113.719, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -190.0, speed_m_s: 0.0678797, curvature_1_m: 113.962, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -180.0, speed_m_s: 0.0646321, curvature_1_m: 114.109, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -170.0, speed_m_s: 0.0611608, curvature_1_m: 114.113, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -160.0, speed_m_s: 0.0576258, curvature_1_m: 113.881, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0520819, curvature_1_m: 73.3128, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -140.0, speed_m_s: 0.0481149, curvature_1_m: 63.5458, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -130.0, speed_m_s: 0.0403044, curvature_1_m: 51.5614, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -120.0, speed_m_s: 0.0397914, curvature_1_m: 50.2299, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -110.0, speed_m_s: 0.0393741, curvature_1_m: 48.4124, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0389635, curvature_1_m: 46.1086, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -90.0, speed_m_s: 0.038573, curvature_1_m: 43.3413, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -80.0, speed_m_s: 0.0348257, curvature_1_m: 24.4786, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -70.0, speed_m_s: 0.0341226, curvature_1_m: 22.5028, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -60.0, speed_m_s: 0.0335008, curvature_1_m: 19.9378, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.0329421, curvature_1_m: 17.6691, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -40.0, speed_m_s: 0.0326918, curvature_1_m: 14.7267, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -30.0, speed_m_s: 0.0326662, curvature_1_m: 11.2898, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -20.0, speed_m_s: 0.0326743, curvature_1_m: 7.59857, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -10.0, speed_m_s: 0.0326206, curvature_1_m: 3.81093, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.0325893, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 10.0, speed_m_s: 0.0326206, curvature_1_m: -3.81093, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 20.0, speed_m_s: 0.0326743, curvature_1_m: -7.59857, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 30.0, speed_m_s: 0.0326662, curvature_1_m: -11.2898, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 40.0, speed_m_s: 0.0326918, curvature_1_m: -14.7267, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.0329421, curvature_1_m: -17.6691, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 60.0, speed_m_s: 0.0335008, curvature_1_m: -19.9378, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 70.0, speed_m_s: 0.0341226, curvature_1_m: -22.5028, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 80.0, speed_m_s: 0.0348257, curvature_1_m: -24.4786, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 90.0, speed_m_s: 0.038573, curvature_1_m: -43.3413, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0389635, curvature_1_m: -46.1086, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 110.0, speed_m_s: 0.0393741, curvature_1_m: -48.4124, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 120.0, speed_m_s: 0.0397914, curvature_1_m: -50.2299, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 130.0, speed_m_s: 0.0403044, curvature_1_m: -51.5614, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 140.0, speed_m_s: 0.0481149, curvature_1_m: -63.5458, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0520819, curvature_1_m: -73.3128, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 160.0, speed_m_s: 0.0576258, curvature_1_m: -113.881, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 170.0, speed_m_s: 0.0611608, curvature_1_m: -114.113, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 180.0, speed_m_s: 0.0646321, curvature_1_m: -114.109, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 190.0, speed_m_s: 0.0678797, curvature_1_m: -113.962, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0707629, curvature_1_m: -113.719, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 210.0, speed_m_s: 0.0731482, curvature_1_m: -113.411, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 220.0, speed_m_s: 0.0749136, curvature_1_m: -113.064, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 230.0, speed_m_s: 0.075957, curvature_1_m: -112.698, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 240.0, speed_m_s: 0.0761997, curvature_1_m: -112.329, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.075586, curvature_1_m: -111.971, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0820942, curvature_1_m: 112.199, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -240.0, speed_m_s: 0.0825079, curvature_1_m: 112.505, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -230.0, speed_m_s: 0.0820469, curvature_1_m: 112.816, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -220.0, speed_m_s: 0.0807722, curvature_1_m: 113.116, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -210.0, speed_m_s: 0.078768, curvature_1_m: 113.384, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0761421, curvature_1_m: 113.599, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -190.0, speed_m_s: 0.0730217, curvature_1_m: 113.727, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -180.0, speed_m_s: 0.0695462, curvature_1_m: 113.733, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -170.0, speed_m_s: 0.0658613, curvature_1_m: 113.564, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -160.0, speed_m_s: 0.062133, curvature_1_m: 113.122, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0594319, curvature_1_m: 78.1734, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -140.0, speed_m_s: 0.0541492, curvature_1_m: 60.8399, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -130.0, speed_m_s: 0.0533446, curvature_1_m: 58.7019, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -120.0, speed_m_s: 0.0451461, curvature_1_m: 46.9609, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -110.0, speed_m_s: 0.044834, curvature_1_m: 44.8968, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0445407, curvature_1_m: 42.3606, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -90.0, speed_m_s: 0.044305, curvature_1_m: 39.3765, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -80.0, speed_m_s: 0.0442036, curvature_1_m: 35.9576, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -70.0, speed_m_s: 0.0381747, curvature_1_m: 17.6252, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -60.0, speed_m_s: 0.0377532, curvature_1_m: 15.8016, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.0373356, curvature_1_m: 13.8496, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -40.0, speed_m_s: 0.0369993, curvature_1_m: 11.5479, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -30.0, speed_m_s: 0.036746, curvature_1_m: 8.91973, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -20.0, speed_m_s: 0.0365709, curvature_1_m: 6.04451, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -10.0, speed_m_s: 0.0364746, curvature_1_m: 3.04019, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.0364442, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 10.0, speed_m_s: 0.0364746, curvature_1_m: -3.04019, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 20.0, speed_m_s: 0.0365709, curvature_1_m: -6.04451, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 30.0, speed_m_s: 0.036746, curvature_1_m: -8.91973, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 40.0, speed_m_s: 0.0369993, curvature_1_m: -11.5479, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.0373356, curvature_1_m: -13.8496, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 60.0, speed_m_s: 0.0377532, curvature_1_m: -15.8016, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 70.0, speed_m_s: 0.0381747, curvature_1_m: -17.6252, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 80.0, speed_m_s: 0.0442036, curvature_1_m: -35.9576, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 90.0, speed_m_s: 0.044305, curvature_1_m: -39.3765, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0445407, curvature_1_m: -42.3606, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 110.0, speed_m_s: 0.044834, curvature_1_m: -44.8968, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 120.0, speed_m_s: 0.0451461, curvature_1_m: -46.9609, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 130.0, speed_m_s: 0.0533446, curvature_1_m: -58.7019, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 140.0, speed_m_s: 0.0541492, curvature_1_m: -60.8399, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0594319, curvature_1_m: -78.1734, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 160.0, speed_m_s: 0.062133, curvature_1_m: -113.122, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 170.0, speed_m_s: 0.0658613, curvature_1_m: -113.564, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 180.0, speed_m_s: 0.0695462, curvature_1_m: -113.733, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 190.0, speed_m_s: 0.0730217, curvature_1_m: -113.727, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0761421, curvature_1_m: -113.599, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 210.0, speed_m_s: 0.078768, curvature_1_m: -113.384, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 220.0, speed_m_s: 0.0807722, curvature_1_m: -113.116, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 230.0, speed_m_s: 0.0820469, curvature_1_m: -112.816, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 240.0, speed_m_s: 0.0825079, curvature_1_m: -112.505, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0820942, curvature_1_m: -112.199, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0884835, curvature_1_m: 112.313, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -240.0, speed_m_s: 0.0887204, curvature_1_m: 112.572, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -230.0, speed_m_s: 0.0880664, curvature_1_m: 112.828, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -220.0, speed_m_s: 0.0865874, curvature_1_m: 113.064, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -210.0, speed_m_s: 0.0843721, curvature_1_m: 113.255, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.081533, curvature_1_m: 113.374, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -190.0, speed_m_s: 0.0782008, curvature_1_m: 113.388, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -180.0, speed_m_s: 0.0745207, curvature_1_m: 113.253, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -170.0, speed_m_s: 0.0706456, curvature_1_m: 112.909, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -160.0, speed_m_s: 0.066743, curvature_1_m: 112.26, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0630291, curvature_1_m: 111.112, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -140.0, speed_m_s: 0.0607787, curvature_1_m: 58.5871, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -130.0, speed_m_s: 0.059982, curvature_1_m: 56.188, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -120.0, speed_m_s: 0.050737, curvature_1_m: 43.9148, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -110.0, speed_m_s: 0.0505748, curvature_1_m: 41.6428, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.0504538, curvature_1_m: 38.9212, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -90.0, speed_m_s: 0.0504339, curvature_1_m: 35.7845, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -80.0, speed_m_s: 0.0505596, curvature_1_m: 32.2893, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -70.0, speed_m_s: 0.0505786, curvature_1_m: 28.9359, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -60.0, speed_m_s: 0.0506625, curvature_1_m: 25.4404, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.0410698, curvature_1_m: 11.3038, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -40.0, speed_m_s: 0.0408182, curvature_1_m: 9.35857, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -30.0, speed_m_s: 0.0406291, curvature_1_m: 7.19485, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -20.0, speed_m_s: 0.0405066, curvature_1_m: 4.86659, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -10.0, speed_m_s: 0.0404347, curvature_1_m: 2.45153, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.0404043, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 10.0, speed_m_s: 0.0404347, curvature_1_m: -2.45153, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 20.0, speed_m_s: 0.0405066, curvature_1_m: -4.86659, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 30.0, speed_m_s: 0.0406291, curvature_1_m: -7.19485, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 40.0, speed_m_s: 0.0408182, curvature_1_m: -9.35857, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.0410698, curvature_1_m: -11.3038, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 60.0, speed_m_s: 0.0506625, curvature_1_m: -25.4404, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 70.0, speed_m_s: 0.0505786, curvature_1_m: -28.9359, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 80.0, speed_m_s: 0.0505596, curvature_1_m: -32.2893, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 90.0, speed_m_s: 0.0504339, curvature_1_m: -35.7845, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.0504538, curvature_1_m: -38.9212, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 110.0, speed_m_s: 0.0505748, curvature_1_m: -41.6428, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 120.0, speed_m_s: 0.050737, curvature_1_m: -43.9148, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 130.0, speed_m_s: 0.059982, curvature_1_m: -56.188, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 140.0, speed_m_s: 0.0607787, curvature_1_m: -58.5871, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0630291, curvature_1_m: -111.112, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 160.0, speed_m_s: 0.066743, curvature_1_m: -112.26, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 170.0, speed_m_s: 0.0706456, curvature_1_m: -112.909, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 180.0, speed_m_s: 0.0745207, curvature_1_m: -113.253, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 190.0, speed_m_s: 0.0782008, curvature_1_m: -113.388, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.081533, curvature_1_m: -113.374, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 210.0, speed_m_s: 0.0843721, curvature_1_m: -113.255, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 220.0, speed_m_s: 0.0865874, curvature_1_m: -113.064, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 230.0, speed_m_s: 0.0880664, curvature_1_m: -112.828, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 240.0, speed_m_s: 0.0887204, curvature_1_m: -112.572, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0884835, curvature_1_m: -112.313, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0947407, curvature_1_m: 112.342, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -240.0, speed_m_s: 0.0948256, curvature_1_m: 112.556, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -230.0, speed_m_s: 0.094005, curvature_1_m: 112.758, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -220.0, speed_m_s: 0.0923485, curvature_1_m: 112.928, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -210.0, speed_m_s: 0.0899497, curvature_1_m: 113.04, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0869221, curvature_1_m: 113.066, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -190.0, speed_m_s: 0.0834059, curvature_1_m: 112.963, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -180.0, speed_m_s: 0.0795456, curvature_1_m: 112.685, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -170.0, speed_m_s: 0.0755028, curvature_1_m: 112.167, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -160.0, speed_m_s: 0.0714468, curvature_1_m: 111.313, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0675942, curvature_1_m: 109.937, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -140.0, speed_m_s: 0.0699017, curvature_1_m: 71.0144, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -130.0, speed_m_s: 0.0660116, curvature_1_m: 57.1226, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -120.0, speed_m_s: 0.0646618, curvature_1_m: 54.9737, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -110.0, speed_m_s: 0.0566771, curvature_1_m: 38.6357, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.0567618, curvature_1_m: 35.7899, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -90.0, speed_m_s: 0.0569829, curvature_1_m: 32.5711, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -80.0, speed_m_s: 0.0571594, curvature_1_m: 29.332, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -70.0, speed_m_s: 0.0572657, curvature_1_m: 26.1456, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -60.0, speed_m_s: 0.0574851, curvature_1_m: 22.7396, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.0578689, curvature_1_m: 19.0389, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -40.0, speed_m_s: 0.0583544, curvature_1_m: 15.1672, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -30.0, speed_m_s: 0.0588004, curvature_1_m: 11.3163, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -20.0, speed_m_s: 0.0592154, curvature_1_m: 7.45902, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -10.0, speed_m_s: 0.0455899, curvature_1_m: 1.99793, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.0455585, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 10.0, speed_m_s: 0.0455899, curvature_1_m: -1.99793, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 20.0, speed_m_s: 0.0592154, curvature_1_m: -7.45902, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 30.0, speed_m_s: 0.0588004, curvature_1_m: -11.3163, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 40.0, speed_m_s: 0.0583544, curvature_1_m: -15.1672, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.0578689, curvature_1_m: -19.0389, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 60.0, speed_m_s: 0.0574851, curvature_1_m: -22.7396, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 70.0, speed_m_s: 0.0572657, curvature_1_m: -26.1456, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 80.0, speed_m_s: 0.0571594, curvature_1_m: -29.332, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 90.0, speed_m_s: 0.0569829, curvature_1_m: -32.5711, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.0567618, curvature_1_m: -35.7899, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 110.0, speed_m_s: 0.0566771, curvature_1_m: -38.6357, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 120.0, speed_m_s: 0.0646618, curvature_1_m: -54.9737, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 130.0, speed_m_s: 0.0660116, curvature_1_m: -57.1226, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 140.0, speed_m_s: 0.0699017, curvature_1_m: -71.0144, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0675942, curvature_1_m: -109.937, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 160.0, speed_m_s: 0.0714468, curvature_1_m: -111.313, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 170.0, speed_m_s: 0.0755028, curvature_1_m: -112.167, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 180.0, speed_m_s: 0.0795456, curvature_1_m: -112.685, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 190.0, speed_m_s: 0.0834059, curvature_1_m: -112.963, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0869221, curvature_1_m: -113.066, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 210.0, speed_m_s: 0.0899497, curvature_1_m: -113.04, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 220.0, speed_m_s: 0.0923485, curvature_1_m: -112.928, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 230.0, speed_m_s: 0.094005, curvature_1_m: -112.758, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 240.0, speed_m_s: 0.0948256, curvature_1_m: -112.556, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0947407, curvature_1_m: -112.342, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.100856, curvature_1_m: 112.303, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -240.0, speed_m_s: 0.100813, curvature_1_m: 112.471, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -230.0, speed_m_s: 0.0998512, curvature_1_m: 112.619, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -220.0, speed_m_s: 0.0980454, curvature_1_m: 112.723, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -210.0, speed_m_s: 0.0954871, curvature_1_m: 112.758, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0922998, curvature_1_m: 112.686, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -190.0, speed_m_s: 0.0886226, curvature_1_m: 112.465, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -180.0, speed_m_s: 0.0846081, curvature_1_m: 112.044, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -170.0, speed_m_s: 0.0804203, curvature_1_m: 111.352, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -160.0, speed_m_s: 0.0762343, curvature_1_m: 110.291, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0722607, curvature_1_m: 108.694, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -140.0, speed_m_s: 0.0686797, curvature_1_m: 106.362, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -130.0, speed_m_s: 0.0791344, curvature_1_m: 67.2448, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -120.0, speed_m_s: 0.0716724, curvature_1_m: 54.9312, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -110.0, speed_m_s: 0.0663922, curvature_1_m: 46.5206, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.0635029, curvature_1_m: 32.9631, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -90.0, speed_m_s: 0.063878, curvature_1_m: 29.8638, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -80.0, speed_m_s: 0.0640693, curvature_1_m: 26.9307, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -70.0, speed_m_s: 0.0643251, curvature_1_m: 23.8264, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -60.0, speed_m_s: 0.0647109, curvature_1_m: 20.4938, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.065259, curvature_1_m: 16.9507, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -40.0, speed_m_s: 0.0657042, curvature_1_m: 13.6104, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -30.0, speed_m_s: 0.0661663, curvature_1_m: 10.1931, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -20.0, speed_m_s: 0.066583, curvature_1_m: 6.77173, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -10.0, speed_m_s: 0.0668931, curvature_1_m: 3.38745, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.0670046, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 10.0, speed_m_s: 0.0668931, curvature_1_m: -3.38745, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 20.0, speed_m_s: 0.066583, curvature_1_m: -6.77173, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 30.0, speed_m_s: 0.0661663, curvature_1_m: -10.1931, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 40.0, speed_m_s: 0.0657042, curvature_1_m: -13.6104, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.065259, curvature_1_m: -16.9507, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 60.0, speed_m_s: 0.0647109, curvature_1_m: -20.4938, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 70.0, speed_m_s: 0.0643251, curvature_1_m: -23.8264, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 80.0, speed_m_s: 0.0640693, curvature_1_m: -26.9307, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 90.0, speed_m_s: 0.063878, curvature_1_m: -29.8638, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.0635029, curvature_1_m: -32.9631, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 110.0, speed_m_s: 0.0663922, curvature_1_m: -46.5206, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 120.0, speed_m_s: 0.0716724, curvature_1_m: -54.9312, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 130.0, speed_m_s: 0.0791344, curvature_1_m: -67.2448, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 140.0, speed_m_s: 0.0686797, curvature_1_m: -106.362, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0722607, curvature_1_m: -108.694, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 160.0, speed_m_s: 0.0762343, curvature_1_m: -110.291, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 170.0, speed_m_s: 0.0804203, curvature_1_m: -111.352, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 180.0, speed_m_s: 0.0846081, curvature_1_m: -112.044, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 190.0, speed_m_s: 0.0886226, curvature_1_m: -112.465, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0922998, curvature_1_m: -112.686, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 210.0, speed_m_s: 0.0954871, curvature_1_m: -112.758, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 220.0, speed_m_s: 0.0980454, curvature_1_m: -112.723, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 230.0, speed_m_s: 0.0998512, curvature_1_m: -112.619, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 240.0, speed_m_s: 0.100813, curvature_1_m: -112.471, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.100856, curvature_1_m: -112.303, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 7.10077, speed_m_s: 0.000993217}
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
    - [58.46999152016482, 58.46999152016482, 58.46999152016482, 58.46999152016482, 58.46999152016482, 58.46999152016482, 58.46999152016482,
      58.46999152016482, 58.46999152016482, 58.46999152016482, 58.46999152016482, 58.46999152016482, 58.46999152016482, 58.46999152016482,
      58.46999152016482, 58.46999152016482, 58.46999152016482, 40.1005528980824, 40.1005528980824, 40.1005528980824, 40.1005528980824,
      40.1005528980824, 40.1005528980824, 24.244688007114796, 14.404958936010765, -1.2079226507921703e-13, -14.404958936010253,
      -24.244688007115435, -40.10055289808278, -40.10055289808278, -40.10055289808278, -40.10055289808278, -40.10055289808278,
      -40.10055289808278, -58.469991520164555, -58.469991520164555, -58.469991520164555, -58.469991520164555, -58.469991520164555,
      -58.469991520164555, -58.469991520164555, -58.469991520164555, -58.469991520164555, -58.469991520164555, -58.469991520164555,
      -58.469991520164555, -58.469991520164555, -58.469991520164555, -58.469991520164555, -58.469991520164555, -58.469991520164555]
    - [68.06061551152685, 68.06061551152685, 68.06061551152685, 68.06061551152685, 68.06061551152685, 68.06061551152685, 68.06061551152685,
      68.06061551152685, 68.06061551152685, 68.06061551152685, 68.06061551152685, 68.06061551152685, 68.06061551152685, 68.06061551152685,
      68.06061551152685, 68.06061551152685, 46.8211687292645, 40.73505464962486, 40.73505464962486, 40.73505464962486, 40.73505464962486,
      40.73505464962486, 18.869404465305188, 8.683555125883622, 8.683555125883622, -4.227729277772596e-13, -8.683555125883487,
      -8.683555125883487, -18.869404465306467, -40.73505464962551, -40.73505464962551, -40.73505464962551, -40.73505464962551,
      -40.73505464962551, -46.82116872926711, -68.0606155115282, -68.0606155115282, -68.0606155115282, -68.0606155115282,
      -68.0606155115282, -68.0606155115282, -68.0606155115282, -68.0606155115282, -68.0606155115282, -68.0606155115282, -68.0606155115282,
      -68.0606155115282, -68.0606155115282, -68.0606155115282, -68.0606155115282, -68.0606155115282]
    - [76.1169219507207, 76.1169219507207, 76.1169219507207, 76.1169219507207, 76.1169219507207, 76.1169219507207, 76.1169219507207,
      76.1169219507207, 76.1169219507207, 76.1169219507207, 76.1169219507207, 76.1169219507207, 76.1169219507207, 76.1169219507207,
      76.1169219507207, 71.29112857646967, 43.30171355821531, 43.02720419197519, 43.02720419197519, 43.02720419197519, 43.02720419197519,
      43.02720419197519, 29.537039481969188, 20.815190617816434, 8.395146709370664, 3.055333763768431e-13, -8.39514670937097,
      -20.815190617817102, -29.537039481970044, -43.02720419197476, -43.02720419197476, -43.02720419197476, -43.02720419197476,
      -43.02720419197476, -43.301713558216704, -71.29112857646834, -76.11692195072041, -76.11692195072041, -76.11692195072041,
      -76.11692195072041, -76.11692195072041, -76.11692195072041, -76.11692195072041, -76.11692195072041, -76.11692195072041,
      -76.11692195072041, -76.11692195072041, -76.11692195072041, -76.11692195072041, -76.11692195072041, -76.11692195072041]
    - [86.58393814653977, 86.58393814653977, 86.58393814653977, 86.58393814653977, 86.58393814653977, 86.58393814653977, 86.58393814653977,
      86.58393814653977, 86.58393814653977, 86.58393814653977, 86.58393814653977, 86.58393814653977, 86.58393814653977, 86.58393814653977,
      78.51894661416654, 51.7726026702569, 51.7726026702569, 51.7726026702569, 51.7726026702569, 43.08852397619175, 43.08852397619175,
      43.08852397619175, 43.08852397619175, 41.59268052464668, 14.258648096868576, -3.268496584496461e-13, -14.258648096869187,
      -41.59268052464583, -43.08852397619154, -43.08852397619154, -43.08852397619154, -43.08852397619154, -51.77260267025693,
      -51.77260267025693, -51.77260267025693, -51.77260267025693, -78.51894661416654, -86.58393814653988, -86.58393814653988,
      -86.58393814653988, -86.58393814653988, -86.58393814653988, -86.58393814653988, -86.58393814653988, -86.58393814653988,
      -86.58393814653988, -86.58393814653988, -86.58393814653988, -86.58393814653988, -86.58393814653988, -86.58393814653988]
    - [97.68768973705554, 97.68768973705554, 97.68768973705554, 97.68768973705554, 97.68768973705554, 97.68768973705554, 97.68768973705554,
      97.68768973705554, 97.68768973705554, 97.68768973705554, 97.68768973705554, 97.68768973705554, 97.68768973705554, 78.54466699003622,
      75.44133169528224, 56.93682148475912, 56.93682148475912, 56.93682148475912, 56.93682148475912, 54.52817272672724, 54.13056990489142,
      42.87710873902006, 37.356330385816904, 24.092154027093613, 17.141412567488146, 3.126388037344441e-13, -17.141412567487734,
      -24.092154027094395, -37.356330385816946, -42.87710873901956, -54.13056990489177, -54.52817272672648, -56.93682148475909,
      -56.93682148475909, -56.93682148475909, -56.93682148475909, -75.44133169528348, -78.544666990036, -97.68768973705562,
      -97.68768973705562, -97.68768973705562, -97.68768973705562, -97.68768973705562, -97.68768973705562, -97.68768973705562,
      -97.68768973705562, -97.68768973705562, -97.68768973705562, -97.68768973705562, -97.68768973705562, -97.68768973705562]
    - [104.12163859054513, 104.12163859054513, 104.12163859054513, 104.12163859054513, 104.12163859054513, 104.12163859054513,
      104.12163859054513, 104.12163859054513, 104.12163859054513, 104.12163859054513, 104.12163859054513, 104.12163859054513,
      75.46162036586728, 67.19339576198942, 64.93942052139715, 55.25945860866698, 55.25945860866698, 55.25945860866698, 55.25945860866698,
      55.25945860866698, 53.198873860730934, 51.28282947257786, 46.80209693953354, 30.176155151051226, 14.998187352849158,
      -4.334310688136611e-13, -14.998187352849769, -30.176155151052313, -46.80209693953507, -51.28282947257855, -53.19887386073169,
      -55.25945860866778, -55.25945860866778, -55.25945860866778, -55.25945860866778, -55.25945860866778, -64.9394205213961,
      -67.19339576198817, -75.46162036586844, -104.12163859054593, -104.12163859054593, -104.12163859054593, -104.12163859054593,
      -104.12163859054593, -104.12163859054593, -104.12163859054593, -104.12163859054593, -104.12163859054593, -104.12163859054593,
      -104.12163859054593, -104.12163859054593]
    - [108.26706123712191, 108.26706123712191, 108.26706123712191, 108.26706123712191, 108.26706123712191, 108.26706123712191,
      108.26706123712191, 108.26706123712191, 108.26706123712191, 108.26706123712191, 108.26706123712191, 99.5982514996862,
      66.0389875443656, 66.0389875443656, 55.377815780689225, 52.20152690230181, 52.20152690230181, 52.20152690230181, 52.20152690230181,
      52.20152690230181, 51.41943661350996, 47.17747659141209, 41.455782905208004, 33.86657292851663, 15.939260276234787,
      4.618527782440651e-13, -15.939260276234194, -33.86657292851588, -41.455782905207215, -47.17747659141187, -51.41943661350919,
      -52.2015269023013, -52.2015269023013, -52.2015269023013, -52.2015269023013, -52.2015269023013, -55.37781578068604, -66.03898754436582,
      -66.03898754436582, -99.59825149968648, -108.26706123712245, -108.26706123712245, -108.26706123712245, -108.26706123712245,
      -108.26706123712245, -108.26706123712245, -108.26706123712245, -108.26706123712245, -108.26706123712245, -108.26706123712245,
      -108.26706123712245]
    - [110.37740398766972, 110.37740398766972, 110.37740398766972, 110.37740398766972, 110.37740398766972, 110.37740398766972,
      110.37740398766972, 110.37740398766972, 110.37740398766972, 110.37740398766972, 110.37740398766972, 84.42025422286841,
      68.29639106463824, 68.29639106463824, 59.22408108041662, 48.275030443666516, 48.275030443666516, 48.275030443666516,
      48.275030443666516, 47.644721982715, 44.427551736313205, 41.833747068941214, 36.13336948993183, 24.2398950421884, 11.21104732204818,
      -5.258016244624741e-13, -11.211047322049126, -24.239895042189133, -36.13336948993232, -41.83374706894169, -44.4275517363138,
      -47.6447219827152, -48.27503044366665, -48.27503044366665, -48.27503044366665, -48.27503044366665, -59.22408108041424,
      -68.29639106463752, -68.29639106463752, -84.42025422286723, -110.37740398766925, -110.37740398766925, -110.37740398766925,
      -110.37740398766925, -110.37740398766925, -110.37740398766925, -110.37740398766925, -110.37740398766925, -110.37740398766925,
      -110.37740398766925, -110.37740398766925]
    - [111.83702926693906, 111.83702926693906, 111.83702926693906, 111.83702926693906, 111.83702926693906, 111.83702926693906,
      111.83702926693906, 111.83702926693906, 111.83702926693906, 111.83702926693906, 111.83702926693906, 78.24752331900126,
      66.1992617196859, 63.92058438619779, 63.92058438619779, 44.37645462748107, 44.37645462748107, 44.37645462748107, 44.37645462748107,
      42.800746141599745, 39.59005598889428, 34.79246465312687, 27.45269839690809, 18.534780097351046, 9.590644523234616,
      -1.9895196601282805e-13, -9.59064452323507, -18.5347800973516, -27.452698396908502, -34.792464653127766, -39.5900559888954,
      -42.80074614160084, -44.37645462748236, -44.37645462748236, -44.37645462748236, -44.37645462748236, -63.92058438619935,
      -63.92058438619935, -66.19926171968788, -78.24752331900132, -111.83702926693928, -111.83702926693928, -111.83702926693928,
      -111.83702926693928, -111.83702926693928, -111.83702926693928, -111.83702926693928, -111.83702926693928, -111.83702926693928,
      -111.83702926693928, -111.83702926693928]
    - [112.8286328594345, 112.8286328594345, 112.8286328594345, 112.8286328594345, 112.8286328594345, 112.8286328594345, 112.8286328594345,
      112.8286328594345, 112.8286328594345, 112.8286328594345, 112.8286328594345, 77.64939225967014, 63.32545555379839, 59.44728816686036,
      59.44728816686036, 43.70305729311424, 38.81842420463205, 38.81842420463205, 38.81842420463205, 37.31271220432224, 33.81377602238386,
      28.29102574692142, 21.954611789054283, 14.979940609285364, 7.402154580352473, 4.121147867408581e-13, -7.402154580351578,
      -14.97994060928481, -21.95461178905333, -28.29102574692081, -33.813776022383806, -37.31271220432173, -38.81842420463181,
      -38.81842420463181, -38.81842420463181, -43.70305729311329, -59.447288166859366, -59.447288166859366, -63.32545555379789,
      -77.64939225966774, -112.8286328594338, -112.8286328594338, -112.8286328594338, -112.8286328594338, -112.8286328594338,
      -112.8286328594338, -112.8286328594338, -112.8286328594338, -112.8286328594338, -112.8286328594338, -112.8286328594338]
    - [113.2153804884096, 113.2153804884096, 113.2153804884096, 113.2153804884096, 113.2153804884096, 113.2153804884096, 113.2153804884096,
      113.2153804884096, 113.2153804884096, 113.2153804884096, 113.2153804884096, 75.07606716554253, 60.36214686022603, 55.56021318331452,
      55.56021318331452, 52.34611929599362, 32.850861303415726, 32.850861303415726, 32.850861303415726, 31.24030711978697,
      26.508529405638306, 22.87893122185718, 18.16247867129554, 12.286637453036732, 6.081410772236609, -2.2026824808563106e-13,
      -6.081410772237049, -12.286637453037692, -18.162478671296277, -22.87893122185779, -26.50852940563871, -31.2403071197881,
      -32.8508613034164, -32.8508613034164, -32.8508613034164, -52.346119295994306, -55.56021318331609, -55.56021318331609,
      -60.3621468602272, -75.07606716554324, -113.2153804884098, -113.2153804884098, -113.2153804884098, -113.2153804884098,
      -113.2153804884098, -113.2153804884098, -113.2153804884098, -113.2153804884098, -113.2153804884098, -113.2153804884098,
      -113.2153804884098]
    - [113.36750832634348, 113.36750832634348, 113.36750832634348, 113.36750832634348, 113.36750832634348, 113.36750832634348,
      113.36750832634348, 113.36750832634348, 113.36750832634348, 113.36750832634348, 113.36750832634348, 68.99961217491149,
      58.2223513090844, 51.459818541108056, 51.459818541108056, 51.459818541108056, 43.48890315612015, 25.548912289162672,
      25.548912289162672, 25.46573854674078, 21.468650428747495, 17.43107024938034, 12.97629148609515, 8.794966573618822,
      4.366177527015196, 1.0089706847793423e-12, -4.366177527013022, -8.79496657361743, -12.976291486093757, -17.43107024937953,
      -21.468650428747026, -25.4657385467399, -25.548912289162217, -25.548912289162217, -43.48890315611843, -51.45981854110746,
      -51.45981854110746, -51.45981854110746, -58.22235130908238, -68.9996121749108, -113.3675083263428, -113.3675083263428,
      -113.3675083263428, -113.3675083263428, -113.3675083263428, -113.3675083263428, -113.3675083263428, -113.3675083263428,
      -113.3675083263428, -113.3675083263428, -113.3675083263428]
    - [113.31224507335348, 113.31224507335348, 113.31224507335348, 113.31224507335348, 113.31224507335348, 113.31224507335348,
      113.31224507335348, 113.31224507335348, 113.31224507335348, 113.31224507335348, 111.57798393565075, 58.840848375302045,
      58.840848375302045, 49.44978215030795, 45.791096050858016, 45.57027886802189, 45.57027886802189, 37.77315207753496,
      16.753142545337198, 14.233382684086678, 14.233382684086678, 14.233382684086678, 11.025937388496672, 7.1565928492158974,
      3.5807216432195332, 1.9895196601282805e-13, -3.580721643219647, -7.156592849216196, -11.025937388496885, -14.233382684086664,
      -14.233382684086664, -14.233382684086664, -16.75314254533761, -37.77315207753577, -45.57027886802225, -45.57027886802225,
      -45.79109605085828, -49.4497821503084, -58.84084837530246, -58.84084837530246, -111.57798393565156, -113.31224507335381,
      -113.31224507335381, -113.31224507335381, -113.31224507335381, -113.31224507335381, -113.31224507335381, -113.31224507335381,
      -113.31224507335381, -113.31224507335381, -113.31224507335381]
    - [113.22449433109884, 113.22449433109884, 113.22449433109884, 113.22449433109884, 113.22449433109884, 113.22449433109884,
      113.22449433109884, 113.22449433109884, 113.22449433109884, 113.22449433109884, 113.22449433109884, 70.90051687485743,
      56.50061384176257, 53.10452022962841, 41.076645953947285, 41.076645953947285, 36.77315784342755, 36.77315784342755,
      30.383943502875276, 24.64253282123181, 9.466482910218495, 6.987401986647491, 6.209988270572765, 4.254301979466533, 2.718265971728499,
      7.602807272633072e-13, -2.718265971727355, -4.25430197946492, -6.209988270572559, -6.9874019866472565, -9.46648291021819,
      -24.64253282123191, -30.3839435028746, -36.77315784342633, -36.77315784342633, -41.07664595394607, -41.07664595394607,
      -53.10452022962737, -56.50061384176221, -70.90051687485607, -113.22449433109787, -113.22449433109787, -113.22449433109787,
      -113.22449433109787, -113.22449433109787, -113.22449433109787, -113.22449433109787, -113.22449433109787, -113.22449433109787,
      -113.22449433109787, -113.22449433109787]
    - [112.91325078127902, 112.91325078127902, 112.91325078127902, 112.91325078127902, 112.91325078127902, 112.91325078127902,
      112.91325078127902, 112.91325078127902, 112.91325078127902, 112.91325078127902, 112.91325078127902, 89.04711315999182,
      54.27591982184069, 54.27591982184069, 41.05412477970444, 35.78321338705238, 35.1409529548197, 29.979035002744126, 29.43008855222334,
      28.234490985707026, 18.536715046798463, 13.866043147180115, 10.225919508162164, 7.322336106706807, 1.1837131893741528,
      -4.760636329592671e-13, -1.183713189375169, -7.322336106707823, -10.225919508162931, -13.866043147180775, -18.5367150467995,
      -28.23449098570819, -29.430088552224262, -29.979035002744922, -35.140952954820705, -35.783213387053195, -41.05412477970437,
      -54.27591982184113, -54.27591982184113, -89.0471131599922, -112.9132507812798, -112.9132507812798, -112.9132507812798,
      -112.9132507812798, -112.9132507812798, -112.9132507812798, -112.9132507812798, -112.9132507812798, -112.9132507812798,
      -112.9132507812798, -112.9132507812798]
    - [112.52948292166262, 112.52948292166262, 112.52948292166262, 112.52948292166262, 112.52948292166262, 112.52948292166262,
      112.52948292166262, 112.52948292166262, 112.02145126276871, 112.02145126276871, 112.02145126276871, 96.5784668648362,
      63.236114264308775, 60.74042233232245, 47.24979675223108, 33.16908596574828, 32.481242317506286, 28.071851795980947,
      22.284709470558823, 21.32426982270251, 21.32426982270251, 21.32426982270251, 15.70756531927087, 10.163516185984001,
      1.9746565470411994, 4.547473508864641e-13, -1.9746565470403183, -10.163516185983042, -15.707565319269861, -21.324269822701552,
      -21.324269822701552, -21.324269822701552, -22.2847094705577, -28.07185179598011, -32.481242317505064, -33.16908596574724,
      -47.24979675223002, -60.74042233232124, -63.23611426430811, -96.57846686483498, -112.0214512627676, -112.0214512627676,
      -112.0214512627676, -112.52948292166134, -112.52948292166134, -112.52948292166134, -112.52948292166134, -112.52948292166134,
      -112.52948292166134, -112.52948292166134, -112.52948292166134]
    - [112.5934582977221, 112.5934582977221, 112.5934582977221, 112.5934582977221, 112.5934582977221, 112.5934582977221, 112.5934582977221,
      112.42746770370678, 112.05128169979427, 110.80124572769253, 110.21695344864256, 110.21695344864256, 84.8708039071798,
      54.12028225497207, 54.12028225497207, 36.04933008973875, 29.130888332493292, 28.898388443566184, 24.31637950994473,
      21.57437136021538, 17.576091082578685, 14.26341696670191, 10.640383924995078, 7.0731117749970025, 3.512314992400846,
      -3.836930773104541e-13, -3.5123149924015706, -7.073111774997841, -10.640383924995533, -14.263416966702465, -17.576091082579183,
      -21.57437136021585, -24.316379509945108, -28.89838844356646, -29.130888332493612, -36.0493300897389, -54.12028225497231,
      -54.12028225497231, -84.87080390718094, -110.21695344864276, -110.21695344864276, -110.80124572769253, -112.05128169979449,
      -112.42746770370684, -112.593458297722, -112.593458297722, -112.593458297722, -112.593458297722, -112.593458297722,
      -112.593458297722, -112.593458297722]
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
    - [0.0019933879169980583, 0.0021970512425812105, 0.0027012789441689658, 0.002971011502652915, 0.003357979492260652, 0.004183623111310365,
      0.005727464931858682, 0.008397006620993859, 0.011397388636803785, 0.01222940711018114, 0.01275489304993857, 0.013012716120493123,
      0.012708130607481168, 0.012162437957354232, 0.011119309068510913, 0.009802761102262844, 0.010851827550810142, 0.012192693048690587,
      0.011224715817630918, 0.009138218685885546, 0.007914439178517668, 0.006797021860745878, 0.005618387433810934, 0.006032618942063389,
      0.005237984648058691, 0.00501330876462968, 0.005237984648058788, 0.006032618942063736, 0.005618387433810629, 0.0067970218607456626,
      0.007914439178518137, 0.009138218685885657, 0.011224715817630758, 0.012192693048690514, 0.010851827550810156, 0.00980276110226262,
      0.011119309068511276, 0.012162437957353892, 0.012708130607481306, 0.01301271612049328, 0.012754893049938407, 0.012229407110181445,
      0.011397388636803415, 0.00839700662099353, 0.00572746493185864, 0.0041836231113106135, 0.0033579794922607153, 0.002971011502652552,
      0.0027012789441692065, 0.0021970512425812396, 0.0019933879169981004]
    - [0.002254743818084791, 0.0020061458639181783, 0.0021619306453625614, 0.0032798187983724917, 0.005306138447983874, 0.007929245563182316,
      0.010395125928059662, 0.011962765383163081, 0.01345533864932665, 0.014341184057265319, 0.014775241197992941, 0.01456363181815552,
      0.013707291811159289, 0.012503989028765665, 0.011638725939924564, 0.011786168891443084, 0.012623362727932356, 0.012605642039076015,
      0.01158859183404044, 0.009604890599396511, 0.008163567678192906, 0.007280771101306503, 0.007464295121837701, 0.00777937272084099,
      0.007113547085230539, 0.006549589299015083, 0.00711354708523065, 0.0077793727208406785, 0.007464295121836955, 0.007280771101306269,
      0.008163567678192866, 0.00960489059939621, 0.011588591834040742, 0.01260564203907604, 0.012623362727932666, 0.011786168891442725,
      0.011638725939924733, 0.012503989028766966, 0.013707291811159455, 0.014563631818155296, 0.014775241197993368, 0.014341184057265168,
      0.013455338649326385, 0.011962765383163562, 0.010395125928060037, 0.007929245563183, 0.005306138447983847, 0.0032798187983723156,
      0.002161930645362899, 0.0020061458639180855, 0.002254743818084601]
    - [0.004332999764620546, 0.004612636915328461, 0.005435131827522434, 0.00784716880234586, 0.010709658285756197, 0.013496818530713522,
      0.015622564670474563, 0.016629281818608507, 0.01733688496828987, 0.01749127023977147, 0.01721346378697476, 0.01647996551810895,
      0.01525432776452149, 0.014047833866454388, 0.013497469013446046, 0.013903621066967957, 0.014075147368594984, 0.013090479035409767,
      0.012175927289603313, 0.010171340248998786, 0.008693374591367492, 0.007930268599422734, 0.00791349925842216, 0.008199878829739467,
      0.008396501821819816, 0.008233617431161234, 0.008396501821820114, 0.008199878829739198, 0.00791349925842162, 0.0079302685994225,
      0.008693374591367332, 0.010171340248998748, 0.012175927289603218, 0.01309047903540954, 0.014075147368594975, 0.013903621066967969,
      0.013497469013446292, 0.014047833866453883, 0.015254327764521057, 0.01647996551810918, 0.01721346378697519, 0.017491270239771397,
      0.017336884968289917, 0.016629281818608593, 0.01562256467047446, 0.013496818530713012, 0.010709658285756386, 0.007847168802345766,
      0.005435131827522493, 0.004612636915328051, 0.004332999764620718]
    - [0.010381026265427315, 0.011329853555834919, 0.013296246088223402, 0.016475327086050078, 0.018819165582486006, 0.020553352888821073,
      0.02147293474247564, 0.022005491124907427, 0.021970617083868417, 0.021335916863699872, 0.020219244832566527, 0.019086031828728922,
      0.01770825808696352, 0.016795039409819103, 0.01638840853805577, 0.016220817640224042, 0.015073828435291864, 0.013413262568737977,
      0.012820932576369567, 0.01149467453870331, 0.010256394025117278, 0.009240623839389369, 0.008089113429111013, 0.0077652067173434435,
      0.008835282193532927, 0.009338237615279518, 0.008835282193533262, 0.0077652067173434825, 0.008089113429110928, 0.00924062383938956,
      0.010256394025117419, 0.011494674538702905, 0.012820932576369548, 0.013413262568738309, 0.015073828435291719, 0.01622081764022445,
      0.016388408538055652, 0.01679503940981932, 0.01770825808696339, 0.019086031828729103, 0.020219244832566586, 0.02133591686369978,
      0.0219706170838682, 0.02200549112490769, 0.02147293474247532, 0.02055335288882093, 0.018819165582485812, 0.01647532708604955,
      0.013296246088223529, 0.01132985355583461, 0.010381026265427295]
    - [0.019312252595213825, 0.01985041795968911, 0.021775440360761483, 0.024150179013598283, 0.02558224755421664, 0.02649439306511997,
      0.02690150871152549, 0.02664627259312912, 0.025984494005092965, 0.02502196741148647, 0.023733223640475736, 0.022471704528153315,
      0.020583471154776583, 0.019273299029019118, 0.01861614959141999, 0.018062406807547712, 0.016354539714505522, 0.014352085403049813,
      0.013296768691009951, 0.012593764183984656, 0.012164712766492492, 0.011242314805788961, 0.010415090227129845, 0.009868727740689896,
      0.009981934080371235, 0.010038545652600298, 0.009981934080371029, 0.009868727740689743, 0.010415090227129898, 0.011242314805789137,
      0.012164712766492412, 0.012593764183984384, 0.013296768691010302, 0.014352085403050012, 0.016354539714505966, 0.018062406807548097,
      0.018616149591420106, 0.019273299029018864, 0.02058347115477642, 0.022471704528153405, 0.02373322364047593, 0.025021967411486455,
      0.02598449400509297, 0.026646272593129624, 0.0269015087115253, 0.02649439306511984, 0.025582247554217008, 0.024150179013598155,
      0.021775440360761636, 0.01985041795968916, 0.01931225259521384]
    - [0.026580145477785696, 0.02741132771635177, 0.028790352828581535, 0.030429504455701556, 0.03166024504702262, 0.03211393671504466,
      0.032113726556722524, 0.03158542274408605, 0.030601896182795855, 0.02910798713133917, 0.027605025525187513, 0.025517534437843832,
      0.022622680637675748, 0.021148577397187354, 0.020669984170769762, 0.019974864059419933, 0.01850476048470063, 0.01645567448022779,
      0.014687154098636888, 0.01337713648885098, 0.012599678956356853, 0.012209362823792841, 0.012117037840465849, 0.011936426988912277,
      0.011755566319867388, 0.011663022307237205, 0.011755566319867586, 0.011936426988912376, 0.01211703784046568, 0.01220936282379289,
      0.01259967895635683, 0.013377136488851108, 0.014687154098637382, 0.016455674480227785, 0.01850476048470069, 0.01997486405941965,
      0.020669984170769772, 0.02114857739718735, 0.022622680637675908, 0.025517534437844023, 0.027605025525187593, 0.029107987131338924,
      0.030601896182796073, 0.03158542274408603, 0.03211372655672229, 0.03211393671504476, 0.03166024504702228, 0.03042950445570131,
      0.028790352828581247, 0.027411327716351803, 0.026580145477785727]
    - [0.033385649812035956, 0.03440234387161414, 0.0356458434277834, 0.03720624299873519, 0.038059517594931834, 0.038246889641510906,
      0.03776888896758446, 0.03674740014988698, 0.03521742169650993, 0.03349984871966678, 0.03154163370906103, 0.02760171677969132,
      0.024375940154238482, 0.02324446351972914, 0.02264651054808297, 0.021749617634739864, 0.02070691023107921, 0.019104916604615097,
      0.01709269573106527, 0.015574973663180744, 0.014344332161019657, 0.013364023106196433, 0.012698052629559827, 0.012299589238788489,
      0.012223938639691291, 0.012297849137182487, 0.012223938639691399, 0.01229958923878849, 0.012698052629559859, 0.013364023106196301,
      0.014344332161019845, 0.01557497366318083, 0.01709269573106522, 0.019104916604615083, 0.02070691023107955, 0.021749617634740037,
      0.022646510548083018, 0.023244463519729204, 0.0243759401542387, 0.027601716779691456, 0.031541633709060976, 0.03349984871966706,
      0.03521742169650982, 0.03674740014988686, 0.037768888967584346, 0.03824688964151072, 0.03805951759493196, 0.03720624299873488,
      0.03564584342778314, 0.03440234387161397, 0.03338564981203582]
    - [0.040982414305201005, 0.041848290970768906, 0.043015757379341435, 0.04428031208854472, 0.044673976230316235, 0.044380887368568336,
      0.04346736350310064, 0.042025072500459115, 0.0400943229034737, 0.038059479322395444, 0.03449919120335163, 0.028992021017587626,
      0.02636746002669745, 0.02557133200296436, 0.02462200868070958, 0.023701765946442358, 0.022600551832220803, 0.021552280435547033,
      0.020025180908585894, 0.018224408240972847, 0.016797425817119033, 0.015771442576389044, 0.015000822870777168, 0.014547504373832726,
      0.014360817736805087, 0.014355005440242598, 0.01436081773680501, 0.014547504373832761, 0.01500082287077719, 0.015771442576388992,
      0.016797425817119304, 0.018224408240973104, 0.02002518090858599, 0.02155228043554682, 0.02260055183222061, 0.02370176594644228,
      0.024622008680709868, 0.02557133200296445, 0.026367460026697216, 0.028992021017587775, 0.0344991912033513, 0.03805947932239525,
      0.04009432290347376, 0.04202507250045886, 0.043467363503100605, 0.04438088736856804, 0.04467397623031582, 0.04428031208854461,
      0.043015757379341484, 0.04184829097076867, 0.04098241430520091]
    - [0.04876207770280361, 0.049527045601363236, 0.050482053460649955, 0.051316224854809994, 0.05134198973015082, 0.050653071107740866,
      0.049321178684915666, 0.0474159417926267, 0.04513331063335223, 0.042705498557919774, 0.03773376429083359, 0.03161306752882217,
      0.028917618073207318, 0.027948878891148006, 0.02707016902911781, 0.02592454846614045, 0.02480946016349402, 0.0235759962860124,
      0.022461429972758858, 0.021317073051908334, 0.019899867504519626, 0.018777125258128326, 0.018118484915548485, 0.017793062185412278,
      0.017718947578077526, 0.017770157951818664, 0.017718947578077612, 0.017793062185412295, 0.018118484915548592, 0.018777125258128528,
      0.01989986750451989, 0.021317073051908487, 0.022461429972758584, 0.023575996286012476, 0.024809460163493828, 0.025924548466140687,
      0.02707016902911775, 0.027948878891148287, 0.02891761807320723, 0.031613067528822016, 0.03773376429083376, 0.04270549855791944,
      0.045133310633352394, 0.04741594179262614, 0.04932117868491531, 0.05065307110774067, 0.05134198973015054, 0.051316224854809966,
      0.0504820534606501, 0.049527045601363014, 0.048762077702803316]
    - [0.0565010569917237, 0.0571765972762925, 0.057915046407472415, 0.05842956141935274, 0.058074854388998134, 0.0569737077058598,
      0.05523621107227291, 0.05292856390489767, 0.05027465051026494, 0.047511039277329005, 0.042119842545500566, 0.03564369307156375,
      0.031865513299958084, 0.030506646422395707, 0.03034573391528843, 0.028585913918495156, 0.027225783390937928, 0.026135522911433895,
      0.0247562188416241, 0.023722684205483135, 0.02301172667659004, 0.022434578304336674, 0.0219136914642392, 0.021674892949743015,
      0.02177337698502436, 0.021913612172079027, 0.021773376985024517, 0.021674892949742973, 0.02191369146423913, 0.022434578304336553,
      0.023011726676590356, 0.023722684205483256, 0.024756218841624003, 0.026135522911433708, 0.02722578339093815, 0.02858591391849547,
      0.030345733915288393, 0.030506646422395846, 0.03186551329995772, 0.03564369307156396, 0.04211984254550126, 0.04751103927732885,
      0.05027465051026474, 0.05292856390489762, 0.05523621107227267, 0.0569737077058597, 0.05807485438899822, 0.05842956141935266,
      0.05791504640747255, 0.05717659727629252, 0.05650105699172373]
    - [0.06421103603179233, 0.06479610055081911, 0.06533635536569848, 0.06551765624459611, 0.06479827336508898, 0.06332921384008477,
      0.0612090996506983, 0.05855357539150603, 0.05551695174490812, 0.052424505170612326, 0.04737959273296882, 0.04105319082780687,
      0.03621128785512869, 0.033747138943055116, 0.03366487332089917, 0.0321430070020519, 0.03022842372765526, 0.028877730134098417,
      0.02786951749371868, 0.026804298752396136, 0.025985949575600267, 0.02554369519325875, 0.02540521290174043, 0.025623085741478552,
      0.02605516692479745, 0.026239779651633672, 0.02605516692479742, 0.025623085741478698, 0.025405212901740443, 0.02554369519325873,
      0.025985949575600478, 0.02680429875239621, 0.027869517493718486, 0.028877730134098323, 0.030228423727655062, 0.032143007002051784,
      0.03366487332089915, 0.03374713894305541, 0.03621128785512857, 0.04105319082780661, 0.047379592732968843, 0.05242450517061233,
      0.055516951744907936, 0.058553575391505804, 0.06120909965069814, 0.06332921384008502, 0.06479827336508874, 0.06551765624459613,
      0.06533635536569861, 0.06479610055081933, 0.06421103603179226]
    - [0.07184831653572767, 0.07234345994872295, 0.07270029103301619, 0.0725778129271065, 0.07152274442823131, 0.0697182378167746,
      0.06724697852426964, 0.06427980735211124, 0.060888263974718554, 0.05749053272813069, 0.053110282310463226, 0.04728834980479311,
      0.04174584226889531, 0.03761732827937929, 0.03685382671155084, 0.03650973582729248, 0.0351466658161778, 0.03292796992579534,
      0.03140551817140956, 0.030758008559884618, 0.030349206450423265, 0.02996918475681167, 0.02996538563701462, 0.030270764275663786,
      0.030376944179982105, 0.03030929557528519, 0.030376944179982067, 0.030270764275663678, 0.029965385637014553, 0.029969184756811585,
      0.030349206450423133, 0.030758008559884788, 0.031405518171409255, 0.032927969925795296, 0.03514666581617761, 0.03650973582729259,
      0.0368538267115509, 0.03761732827937943, 0.041745842268894995, 0.04728834980479309, 0.05311028231046331, 0.05749053272813062,
      0.060888263974718256, 0.06427980735211099, 0.06724697852426927, 0.06971823781677464, 0.07152274442823144, 0.07257781292710667,
      0.07270029103301638, 0.0723434599487229, 0.07184831653572765]
    - [0.07932578033280145, 0.07976970335127284, 0.07991079903386412, 0.07953714357168008, 0.07818612735526174, 0.07607729850662562,
      0.07330338500247136, 0.07004502902962578, 0.06637018325180047, 0.0626350929503381, 0.058852345233241926, 0.05406809571641442,
      0.048999552011334026, 0.0439884456604008, 0.04176381715388187, 0.04199310773915607, 0.042013081043392846, 0.04063264195387921,
      0.03815477951682027, 0.036340152574710655, 0.035122507556061895, 0.034451224962092054, 0.03476918114225936, 0.035016804065674714,
      0.03495135655055106, 0.03489767132839149, 0.03495135655055111, 0.03501680406567433, 0.03476918114225932, 0.034451224962091964,
      0.035122507556061854, 0.036340152574710696, 0.038154779516820204, 0.04063264195387947, 0.04201308104339288, 0.04199310773915608,
      0.04176381715388186, 0.04398844566040123, 0.04899955201133407, 0.054068095716414445, 0.05885234523324194, 0.06263509295033827,
      0.06637018325180036, 0.07004502902962574, 0.0733033850024711, 0.0760772985066256, 0.0781861273552614, 0.0795371435716806,
      0.0799107990338638, 0.07976970335127312, 0.0793257803328016]
    - [0.08673506542372977, 0.08715145392657477, 0.08711083177069188, 0.08646478012977357, 0.08486601594214846, 0.08249012518682537,
      0.07945312023862668, 0.07590986226944184, 0.0720305579092877, 0.06795741312670939, 0.06397029220286625, 0.060712692932647555,
      0.05782324039473872, 0.053034718997611204, 0.04887484266440383, 0.04844819489891463, 0.049000387366761995, 0.049102105833883934,
      0.04826678282744322, 0.046347350017298755, 0.04322017961326038, 0.04081230387898031, 0.03991361102414967, 0.0391983774579252,
      0.03882434440835708, 0.03903038085287372, 0.038824344408357504, 0.03919837745792525, 0.039913611024149705, 0.04081230387898052,
      0.04322017961326036, 0.04634735001729863, 0.048266782827442956, 0.04910210583388403, 0.04900038736676178, 0.048448194898914686,
      0.048874842664403784, 0.053034718997611446, 0.05782324039473869, 0.06071269293264765, 0.06397029220286625, 0.06795741312670917,
      0.07203055790928826, 0.07590986226944162, 0.07945312023862633, 0.08249012518682532, 0.0848660159421484, 0.0864647801297735,
      0.08711083177069195, 0.08715145392657492, 0.0867350654237297]
    - [0.09385380444879379, 0.09404136842278753, 0.0940931166691498, 0.09322154462583157, 0.09139194404497786, 0.08879439642843137,
      0.08553235009760306, 0.08175497906703533, 0.07769941630065842, 0.07341175068505562, 0.06903946081073334, 0.06678901406539192,
      0.06577252268485147, 0.06204659647166339, 0.05710163055630481, 0.05536119741577339, 0.05582567676960935, 0.056188241186009534,
      0.056550832873685425, 0.05626352656691331, 0.054112330162396687, 0.0514999617882052, 0.049311360690116955, 0.04685282999397421,
      0.044296940567033205, 0.04349208913829498, 0.044296940567032914, 0.04685282999397383, 0.04931136069011676, 0.051499961788205685,
      0.05411233016239748, 0.0562635265669134, 0.05655083287368528, 0.05618824118600962, 0.05582567676960941, 0.055361197415773535,
      0.05710163055630467, 0.062046596471663516, 0.0657725226848511, 0.06678901406539171, 0.06903946081073292, 0.07341175068505545,
      0.07769941630065846, 0.08175497906703535, 0.08553235009760288, 0.08879439642843129, 0.091391944044978, 0.09322154462583164,
      0.0940931166691497, 0.0940413684227875, 0.0938538044487941]
    - [0.09854405663452682, 0.09866125458700217, 0.09863216867248498, 0.09766766084565728, 0.09572255292268972, 0.09299101384169861,
      0.08959543320100362, 0.0856926760619646, 0.08147897380698775, 0.07705142082567917, 0.07272836870318417, 0.07068241505389429,
      0.07069301913462608, 0.06869718186783906, 0.06405944950117697, 0.06091008325658703, 0.06065331140858386, 0.060943349483220645,
      0.06140947118198689, 0.06195287758948724, 0.0615722235698405, 0.060350746288718365, 0.05875960534595888, 0.056611986361022784,
      0.05412082391680995, 0.05309873685816595, 0.05412082391680984, 0.05661198636102228, 0.05875960534595881, 0.06035074628871877,
      0.061572223569841274, 0.06195287758948788, 0.06140947118198673, 0.0609433494832207, 0.060653311408583835, 0.06091008325658679,
      0.06405944950117719, 0.06869718186783891, 0.07069301913462561, 0.07068241505389439, 0.07272836870318405, 0.077051420825679,
      0.08147897380698772, 0.08569267606196455, 0.08959543320100326, 0.09299101384169842, 0.09572255292268955, 0.09766766084565721,
      0.09863216867248496, 0.09866125458700188, 0.09854405663452696]
    - [0.10086464307059097, 0.10120921940505559, 0.10087358429226735, 0.09991100195893801, 0.09790012466704846, 0.09511264026648135,
      0.09165641197053034, 0.08770761607429668, 0.08341296304218712, 0.07904609643285092, 0.0744993480236037, 0.07168582590914098,
      0.07362046235539854, 0.07434047697075066, 0.06902874524293744, 0.06368609271428745, 0.063450476904518, 0.06406541714348943,
      0.06421475235692016, 0.0645547761217027, 0.06518747377723234, 0.06563885993033008, 0.0661184402728657, 0.06657048012376683,
      0.06691112275426951, 0.06703241472963595, 0.0669111227542692, 0.0665704801237669, 0.06611844027286569, 0.06563885993032985,
      0.06518747377723261, 0.0645547761217026, 0.06421475235692002, 0.06406541714348933, 0.06345047690451722, 0.06368609271428619,
      0.06902874524293708, 0.07434047697075111, 0.07362046235539846, 0.07168582590914098, 0.07449934802360397, 0.07904609643285089,
      0.08341296304218697, 0.08770761607429664, 0.09165641197053004, 0.0951126402664812, 0.0979001246670484, 0.0999110019589378,
      0.10087358429226745, 0.1012092194050555, 0.1008646430705908]
  residuals:
    curvature_1_m: [-11.32, -20.49, -23.18, -25.4, -22.97, -16.11, -9.371, -5.954, 1.25, 6.934, 10.05, 12.51, 15.11, 18.43,
      23.97, 28.97, 1.012, -2.963, -1.182, -1.672, 1.193, 4.41, 8.471, -0.6903, 0.2997, 1.91e-14, -0.2997, 0.6903, -8.471,
      -4.41, -1.193, 1.672, 1.182, 2.963, -1.012, -28.97, -23.97, -18.43, -15.11, -12.51, -10.05, -6.934, -1.25, 5.954, 9.371,
      16.11, 22.97, 25.4, 23.18, 20.49, 11.32, -39.78, -37.3, -30.36, -23.16, -19.29, -14.77, -4.377, 0.1251, 3.028, 5.507,
      8.107, 12.49, 16.67, 20.99, 6.497, 1.325, -1.729, 0.08199, 0.08756, -0.7963, 0.4668, 5.084, -4.807, -0.5802, 0.7167,
      6.056e-14, -0.7167, 0.5802, 4.807, -5.084, -0.4668, 0.7963, -0.08756, -0.08199, 1.729, -1.325, -6.497, -20.99, -16.67,
      -12.49, -8.107, -5.507, -3.028, -0.1251, 4.377, 14.77, 19.29, 23.16, 30.36, 37.3, 39.78, -31.07, -25.9, -23.81, -16.64,
      -7.211, -3.011, -0.08154, 2.445, 5.693, 9.422, 12.69, 15.69, 19.19, 0.7771, -0.9391, -3.536, 0.9294, 0.1495, 0.6355,
      -1.348, -0.258, 0.5277, 1.24, 1.542, -5.964, 1.506e-13, 5.964, -1.542, -1.24, -0.5277, 0.258, 1.348, -0.6355, -0.1495,
      -0.9294, 3.536, 0.9391, -0.7771, -19.19, -15.69, -12.69, -9.422, -5.693, -2.445, 0.08154, 3.011, 7.211, 16.64, 23.81,
      25.9, 31.07, -28.37, -22.37, -12.15, -7.79, -4.772, -2.238, 1.299, 4.333, 6.99, 9.41, 11.71, 14.74, 1.178, -9.238, 4.864,
      -1.122, 0.8398, 0.1045, -0.4665, 0.5183, 1.406, -1.767, -1.309, -0.1938, 1.395, 1.492e-14, -1.395, 0.1938, 1.309, 1.767,
      -1.406, -0.5183, 0.4665, -0.1045, -0.8398, 1.122, -4.864, 9.238, -1.178, -14.74, -11.71, -9.41, -6.99, -4.333, -1.299,
      2.238, 4.772, 7.79, 12.15, 22.37, 28.37, -17.16, -12.05, -8.863, -6.078, -2.835, -0.2845, 1.92, 3.908, 5.752, 7.514,
      9.818, 19.18, -0.06164, -0.9427, 8.616, -1.735, -0.1869, 0.5764, 0.7438, -0.6373, -0.8108, 1.009, 2.44, -1.376, -0.6795,
      7.935e-14, 0.6795, 1.376, -2.44, -1.009, 0.8108, 0.6373, -0.7438, -0.5764, 0.1869, 1.735, -8.616, 0.9427, 0.06164, -19.18,
      -9.818, -7.514, -5.752, -3.908, -1.92, 0.2845, 2.835, 6.078, 8.863, 12.05, 17.16, -11.34, -8.29, -5.408, -3.212, -1.351,
      0.3153, 1.842, 3.278, 4.663, 6.178, 10.49, -6.841, -1.245, 5.781, -6.761, -1.074, 0.2257, 0.6309, 0.5821, 0.4251, 0.4873,
      -0.6133, -0.9588, 1.084, 0.4714, 7.257e-14, -0.4714, -1.084, 0.9588, 0.6133, -0.4873, -0.4251, -0.5821, -0.6309, -0.2257,
      1.074, 6.761, -5.781, 1.245, 6.841, -10.49, -6.178, -4.663, -3.278, -1.842, -0.3153, 1.351, 3.212, 5.408, 8.29, 11.34,
      -6.902, -4.979, -3.416, -2.005, -0.7152, 0.4842, 1.625, 2.733, 3.824, 5.49, 14.68, -1.666, 0.5486, 6.506, -5.507, -0.7137,
      0.5818, 0.77, 0.3106, -0.2491, -0.1649, 0.2714, 0.3459, -0.2102, -0.4243, -3.694e-14, 0.4243, 0.2102, -0.3459, -0.2714,
      0.1649, 0.2491, -0.3106, -0.77, -0.5818, 0.7137, 5.507, -6.506, -0.5486, 1.666, -14.68, -5.49, -3.824, -2.733, -1.625,
      -0.4842, 0.7152, 2.005, 3.416, 4.979, 6.902, -4.498, -3.333, -2.248, -1.235, -0.2753, 0.6469, 1.547, 2.434, 3.309, 5.277,
      -10.69, 1.256, -1.434, 2.813, -8.193, -0.8049, 0.489, 0.7666, 0.2585, -0.09501, 0.05685, -0.1354, 0.009946, -0.09379,
      0.145, 3.537e-13, -0.145, 0.09379, -0.009946, 0.1354, -0.05685, 0.09501, -0.2585, -0.7666, -0.489, 0.8049, 8.193, -2.813,
      1.434, -1.256, 10.69, -5.277, -3.309, -2.434, -1.547, -0.6469, 0.2753, 1.235, 2.248, 3.333, 4.498, -3.302, -2.468, -1.665,
      -0.8887, -0.1326, 0.6095, 1.34, 2.056, 2.746, 4.793, -9.624, 2.345, -1.821, 0.2335, 8.035, -1.485, 0.2066, 0.3436, 0.05604,
      -0.03837, 0.02454, 0.05039, -0.05734, 0.02679, 0.002696, 1.685e-13, -0.002696, -0.02679, 0.05734, -0.05039, -0.02454,
      0.03837, -0.05604, -0.3436, -0.2066, 1.485, -8.035, -0.2335, 1.821, -2.345, 9.624, -4.793, -2.746, -2.056, -1.34, -0.6095,
      0.1326, 0.8887, 1.665, 2.468, 3.302, -2.642, -2.008, -1.379, -0.7535, -0.1343, 0.4755, 1.07, 1.637, 2.154, 4.097, -19.08,
      2.279, -1.737, -0.0883, 5.721, -3.38, 0.2998, 0.5089, 0.08046, -0.1031, 0.05943, -0.0671, 0.04373, 0.002347, -0.03209,
      -1.897e-13, 0.03209, -0.002347, -0.04373, 0.0671, -0.05943, 0.1031, -0.08046, -0.5089, -0.2998, 3.38, -5.721, 0.0883,
      1.737, -2.279, 19.08, -4.097, -2.154, -1.637, -1.07, -0.4755, 0.1343, 0.7535, 1.379, 2.008, 2.642, -2.133, -1.626, -1.11,
      -0.5901, -0.07475, 0.4262, 0.8997, 1.325, 1.672, 3.51, -20.62, 1.587, -1.627, 0.07038, 2.123, -8.224, -0.2504, 0.7214,
      0.1775, 0.007453, 0.07898, -0.02392, -0.03614, -0.01365, 0.01548, -6.028e-14, -0.01548, 0.01365, 0.03614, 0.02392, -0.07898,
      -0.007453, -0.1775, -0.7214, 0.2504, 8.224, -2.123, -0.07038, 1.627, -1.587, 20.62, -3.51, -1.672, -1.325, -0.8997,
      -0.4262, 0.07475, 0.5901, 1.11, 1.626, 2.133, -1.715, -1.294, -0.8589, -0.4213, 0.006133, 0.4086, 0.7662, 1.052, 1.232,
      3.093, -12.9, 1.557, -1.485, 0.5051, -0.08992, 3.699, -5.15, 0.442, 0.3399, -0.3971, -0.1236, 0.1068, 0.128, 0.03484,
      0.003515, -4.841e-13, -0.003515, -0.03484, -0.128, -0.1068, 0.1236, 0.3971, -0.3399, -0.442, 5.15, -3.699, 0.08992,
      -0.5051, 1.485, -1.557, 12.9, -3.093, -1.232, -1.052, -0.7662, -0.4086, -0.006133, 0.4213, 0.8589, 1.294, 1.715, -1.364,
      -1.006, -0.6368, -0.2705, 0.07643, 0.3841, 0.6275, 0.7739, 0.8212, 3.154, -11.29, 1.94, -2.951, 0.4032, -0.119, -0.3706,
      3.99, -4.208, 0.7635, 0.3776, 0.2043, -0.2918, -0.2098, -0.07285, -0.02147, -5.537e-13, 0.02147, 0.07285, 0.2098, 0.2918,
      -0.2043, -0.3776, -0.7635, 4.208, -3.99, 0.3706, 0.119, -0.4032, 2.951, -1.94, 11.29, -3.154, -0.8212, -0.7739, -0.6275,
      -0.3841, -0.07643, 0.2705, 0.6368, 1.006, 1.364, -1.077, -0.7714, -0.4602, -0.1603, 0.1083, 0.3225, 0.451, 0.4571, 0.338,
      2.522, -6.339, -0.4334, 4.411, -0.8656, 0.6964, -0.6571, -0.4821, 4.098, -4.632, -1.468, 0.9867, 0.549, 0.2049, 0.1632,
      -0.01514, -3.729e-13, 0.01514, -0.1632, -0.2049, -0.549, -0.9867, 1.468, 4.632, -4.098, 0.4821, 0.6571, -0.6964, 0.8656,
      -4.411, 0.4334, 6.339, -2.522, -0.338, -0.4571, -0.451, -0.3225, -0.1083, 0.1603, 0.4602, 0.7714, 1.077, -0.8171, -0.5584,
      -0.3022, -0.06677, 0.1242, 0.2434, 0.2578, 0.1239, -0.2129, 0.8292, 20.17, -6.888, 1.521, -3.63, 0.6968, 0.3888, -0.2937,
      -0.4319, 0.9169, 3.958, -1.593, -0.1644, -0.3017, -0.2286, 0.1227, -2.8e-13, -0.1227, 0.2286, 0.3017, 0.1644, 1.593,
      -3.958, -0.9169, 0.4319, 0.2937, -0.3888, -0.6968, 3.63, -1.521, 6.888, -20.17, -0.8292, 0.2129, -0.1239, -0.2578, -0.2434,
      -0.1242, 0.06677, 0.3022, 0.5584, 0.8171, -0.47, -0.2567, -0.05459, 0.1155, 0.2282, 0.2538, 0.1638, -0.007841, -0.4644,
      -0.3156, 11.63, -1.562, -0.2183, 5.047, -1.444, 0.5594, -0.1206, 0.1712, -0.4806, -0.6205, 0.7425, 0.2074, 0.0237, 0.3255,
      -0.2682, 2.721e-14, 0.2682, -0.3255, -0.0237, -0.2074, -0.7425, 0.6205, 0.4806, -0.1712, 0.1206, -0.5594, 1.444, -5.047,
      0.2183, 1.562, -11.63, 0.3156, 0.4644, 0.007841, -0.1638, -0.2538, -0.2282, -0.1155, 0.05459, 0.2567, 0.47, -0.2903,
      -0.1225, 0.02535, 0.13, 0.1646, 0.1067, 0.01374, -0.05787, 0.1211, -0.1666, -0.6169, 10.86, -2.257, 0.4234, 0.7221,
      -0.7916, 0.5583, -0.2835, 0.1679, -0.03063, -0.02096, -0.04271, -0.02555, -0.01736, 0.008482, 3.825e-13, -0.008482,
      0.01736, 0.02555, 0.04271, 0.02096, 0.03063, -0.1679, 0.2835, -0.5583, 0.7916, -0.7221, -0.4234, 2.257, -10.86, 0.6169,
      0.1666, -0.1211, 0.05787, -0.01374, -0.1067, -0.1646, -0.13, -0.02535, 0.1225, 0.2903]
    speed_m_s: [5.731e-06, 1.9e-05, 9.274e-06, 1.121e-05, 3.087e-06, 7.483e-06, -2.24e-05, 0.0001406, -6.334e-06, -1.585e-06,
      3.423e-06, 2.148e-06, -3.416e-06, 1.192e-05, 1.162e-05, -0.0007981, 2.077e-05, 4.436e-06, 3.424e-06, -1.478e-05, 9.284e-06,
      1.05e-05, -0.0002004, 3.074e-05, -2.358e-05, 1.49e-05, -2.358e-05, 3.074e-05, -0.0002004, 1.05e-05, 9.284e-06, -1.478e-05,
      3.424e-06, 4.436e-06, 2.077e-05, -0.0007981, 1.162e-05, 1.192e-05, -3.416e-06, 2.148e-06, 3.423e-06, -1.585e-06, -6.334e-06,
      0.0001406, -2.24e-05, 7.483e-06, 3.087e-06, 1.121e-05, 9.274e-06, 1.9e-05, 5.731e-06, 6.092e-06, -0.0003493, -0.0008587,
      -0.001139, -0.0002544, 0.0003347, -3.23e-05, -1.529e-05, -1.594e-05, -8.931e-06, 1.313e-05, -1.138e-05, 1.679e-05, -0.0002745,
      -8.214e-06, -1.362e-05, 0.0003876, -2.811e-05, 0.0001377, -0.0001275, 8.767e-05, -0.0001883, 0.001503, 0.0005063, 7.279e-07,
      -6.445e-05, 7.279e-07, 0.0005063, 0.001503, -0.0001883, 8.767e-05, -0.0001275, 0.0001377, -2.811e-05, 0.0003876, -1.362e-05,
      -8.214e-06, -0.0002745, 1.679e-05, -1.138e-05, 1.313e-05, -8.931e-06, -1.594e-05, -1.529e-05, -3.23e-05, 0.0003347,
      -0.0002544, -0.001139, -0.0008587, -0.0003493, 6.092e-06, -0.0009902, -0.0004474, 0.000654, 0.0005837, 2.292e-05, -3.357e-05,
      1.723e-05, 5.662e-05, 2.448e-05, 3.797e-06, -1.076e-05, 1.287e-05, -0.000111, 0.0001714, -1.276e-05, 0.0002841, -1.44e-05,
      -1.131e-05, 2.636e-05, -0.0001393, -3.216e-05, 3.118e-05, -5.662e-05, -0.0005758, 0.001882, 0.00149, 0.001882, -0.0005758,
      -5.662e-05, 3.118e-05, -3.216e-05, -0.0001393, 2.636e-05, -1.131e-05, -1.44e-05, 0.0002841, -1.276e-05, 0.0001714, -0.000111,
      1.287e-05, -1.076e-05, 3.797e-06, 2.448e-05, 5.662e-05, 1.723e-05, -3.357e-05, 2.292e-05, 0.0005837, 0.000654, -0.0004474,
      -0.0009902, 0.0009662, 0.0009741, 3.032e-05, -3.196e-05, 2.043e-05, 9.223e-05, 3.498e-07, -2.588e-05, -2.543e-05, 1.179e-05,
      -2.255e-05, 2.178e-05, -1.637e-05, 0.0002238, -0.0006652, 6.746e-05, -0.0001189, 6.708e-06, 1.141e-05, 0.0001154, 0.0002445,
      -0.0001335, -4.012e-06, -0.0001831, -0.0007811, -0.001036, -0.0007811, -0.0001831, -4.012e-06, -0.0001335, 0.0002445,
      0.0001154, 1.141e-05, 6.708e-06, -0.0001189, 6.746e-05, -0.0006652, 0.0002238, -1.637e-05, 2.178e-05, -2.255e-05, 1.179e-05,
      -2.543e-05, -2.588e-05, 3.498e-07, 9.223e-05, 2.043e-05, -3.196e-05, 3.032e-05, 0.0009741, 0.0009662, 5.922e-06, -1.916e-05,
      -4.974e-06, 2.796e-05, -3.305e-05, -2.585e-05, -7.234e-06, 8.35e-06, 2.349e-05, -8.369e-06, 3.123e-06, 0.0003335, -9.567e-05,
      2.114e-05, -0.0008159, 6.859e-05, -2.776e-05, 1.153e-05, -8.351e-05, -2.266e-05, 1.617e-05, 9.979e-05, 0.0001199, 0.0002418,
      6.813e-05, 7.157e-06, 6.813e-05, 0.0002418, 0.0001199, 9.979e-05, 1.617e-05, -2.266e-05, -8.351e-05, 1.153e-05, -2.776e-05,
      6.859e-05, -0.0008159, 2.114e-05, -9.567e-05, 0.0003335, 3.123e-06, -8.369e-06, 2.349e-05, 8.35e-06, -7.234e-06, -2.585e-05,
      -3.305e-05, 2.796e-05, -4.974e-06, -1.916e-05, 5.922e-06, -3.983e-06, 1.469e-05, -1.497e-05, -1.81e-05, 1.504e-05, 1.747e-05,
      3.146e-06, -1.468e-06, -3.635e-06, -3.209e-05, 0.0004104, -0.0009768, 3.825e-06, -9.952e-06, 2.878e-05, -1.606e-05,
      2.393e-05, -1.715e-05, 6.015e-05, -7.78e-06, -0.0001129, -2.934e-05, -3.369e-06, 1.246e-06, -1.153e-06, 1.514e-05, -1.153e-06,
      1.246e-06, -3.369e-06, -2.934e-05, -0.0001129, -7.78e-06, 6.015e-05, -1.715e-05, 2.393e-05, -1.606e-05, 2.878e-05, -9.952e-06,
      3.825e-06, -0.0009768, 0.0004104, -3.209e-05, -3.635e-06, -1.468e-06, 3.146e-06, 1.747e-05, 1.504e-05, -1.81e-05, -1.497e-05,
      1.469e-05, -3.983e-06, -5.914e-06, -3.23e-05, 2.256e-05, 6.785e-06, -4.496e-06, -6.792e-06, -5.787e-06, 1.169e-05, -2.263e-05,
      0.0001901, 0.001434, -0.0006895, 3.055e-05, -2.278e-05, 2.193e-05, -3.459e-05, 3.954e-05, -1.399e-05, -2.591e-05, 2.088e-05,
      2.494e-05, 6.095e-06, -1.736e-05, -2.769e-05, -1.747e-05, -1.503e-05, -1.747e-05, -2.769e-05, -1.736e-05, 6.095e-06,
      2.494e-05, 2.088e-05, -2.591e-05, -1.399e-05, 3.954e-05, -3.459e-05, 2.193e-05, -2.278e-05, 3.055e-05, -0.0006895, 0.001434,
      0.0001901, -2.263e-05, 1.169e-05, -5.787e-06, -6.792e-06, -4.496e-06, 6.785e-06, 2.256e-05, -3.23e-05, -5.914e-06, 5.789e-06,
      8.604e-06, 1.127e-06, -5.018e-06, 1.336e-06, 2.131e-06, 1.056e-06, 2.941e-06, -2.002e-05, 0.0007454, -0.002024, -0.0002282,
      2.578e-05, -1.038e-05, 6.857e-06, 8.199e-06, -2.706e-05, 3.273e-05, 1.09e-05, -3.063e-05, -7.746e-06, 7.342e-06, 1.197e-05,
      1.828e-05, 7.637e-06, 6.76e-06, 7.637e-06, 1.828e-05, 1.197e-05, 7.342e-06, -7.746e-06, -3.063e-05, 1.09e-05, 3.273e-05,
      -2.706e-05, 8.199e-06, 6.857e-06, -1.038e-05, 2.578e-05, -0.0002282, -0.002024, 0.0007454, -2.002e-05, 2.941e-06, 1.056e-06,
      2.131e-06, 1.336e-06, -5.018e-06, 1.127e-06, 8.604e-06, 5.789e-06, -8.159e-08, -4.995e-06, 3.09e-06, -1.789e-07, 1.248e-06,
      -2.003e-06, 4.583e-06, -9.028e-06, -3.408e-06, 0.001219, -0.001767, 1.655e-05, 9.819e-06, 5.753e-06, -2.14e-05, 1.608e-05,
      4.1e-07, -2.164e-05, 1.312e-05, 2.903e-05, -1.258e-05, -1.748e-05, -8.2e-06, -7.533e-06, -4.064e-06, -2.907e-07, -4.064e-06,
      -7.533e-06, -8.2e-06, -1.748e-05, -1.258e-05, 2.903e-05, 1.312e-05, -2.164e-05, 4.1e-07, 1.608e-05, -2.14e-05, 5.753e-06,
      9.819e-06, 1.655e-05, -0.001767, 0.001219, -3.408e-06, -9.028e-06, 4.583e-06, -2.003e-06, 1.248e-06, -1.789e-07, 3.09e-06,
      -4.995e-06, -8.159e-08, -6.2e-07, -3.937e-06, 4.238e-06, -1.389e-06, 4.978e-07, -2.922e-06, 6.142e-06, -1.172e-05, -2.813e-06,
      0.001321, -0.003516, 5.396e-06, -3.062e-05, 1.053e-05, 2.522e-05, -7.693e-05, 4.617e-05, -1.513e-05, -1.786e-05, -2.934e-06,
      2.394e-05, 2.371e-05, 4.828e-06, 1.821e-06, 9.367e-07, 5.29e-06, 9.367e-07, 1.821e-06, 4.828e-06, 2.371e-05, 2.394e-05,
      -2.934e-06, -1.786e-05, -1.513e-05, 4.617e-05, -7.693e-05, 2.522e-05, 1.053e-05, -3.062e-05, 5.396e-06, -0.003516, 0.001321,
      -2.813e-06, -1.172e-05, 6.142e-06, -2.922e-06, 4.978e-07, -1.389e-06, 4.238e-06, -3.937e-06, -6.2e-07, 1.466e-06, -1.088e-06,
      4.769e-06, -3.457e-07, 1.775e-06, -3.899e-07, 4.356e-06, -4.299e-06, -8.208e-06, 0.001089, -0.003839, 0.0003277, -0.0003998,
      2.423e-05, 1.508e-05, -0.0004751, 8.238e-06, 6.698e-05, 5.603e-06, -1.883e-05, -1.894e-05, -7.373e-06, 1.018e-05, 7.013e-06,
      -1.365e-06, -7.235e-07, -1.365e-06, 7.013e-06, 1.018e-05, -7.373e-06, -1.894e-05, -1.883e-05, 5.603e-06, 6.698e-05,
      8.238e-06, -0.0004751, 1.508e-05, 2.423e-05, -0.0003998, 0.0003277, -0.003839, 0.001089, -8.208e-06, -4.299e-06, 4.356e-06,
      -3.899e-07, 1.775e-06, -3.457e-07, 4.769e-06, -1.088e-06, 1.466e-06, -2.875e-06, -4.139e-06, 3.827e-07, -2.918e-06,
      -1.505e-06, -1.926e-06, -2.721e-06, 2.661e-06, -2.063e-05, 0.0006683, -0.001052, 0.000564, -0.001226, 2.578e-05, 9.746e-06,
      0.0003523, -0.0006371, -3.133e-05, 9.233e-05, 1.669e-05, 6.303e-07, -1.758e-05, -3.308e-05, -2.615e-05, 1.224e-05, 1.101e-05,
      1.224e-05, -2.615e-05, -3.308e-05, -1.758e-05, 6.303e-07, 1.669e-05, 9.233e-05, -3.133e-05, -0.0006371, 0.0003523, 9.746e-06,
      2.578e-05, -0.001226, 0.000564, -0.001052, 0.0006683, -2.063e-05, 2.661e-06, -2.721e-06, -1.926e-06, -1.505e-06, -2.918e-06,
      3.827e-07, -4.139e-06, -2.875e-06, 3.727e-06, 4.113e-06, 6.366e-06, 1.911e-06, 3.351e-06, 4.107e-06, -8.535e-07, 1.232e-05,
      -2.067e-05, 0.0002372, -0.0007063, 0.0003442, -0.002865, -0.0004864, -7.91e-06, -3.037e-05, 0.000629, -0.001414, -0.0004926,
      3.881e-06, 0.0002147, 0.0003522, 0.0002419, 6.89e-05, -2.177e-05, -3.219e-05, -2.177e-05, 6.89e-05, 0.0002419, 0.0003522,
      0.0002147, 3.881e-06, -0.0004926, -0.001414, 0.000629, -3.037e-05, -7.91e-06, -0.0004864, -0.002865, 0.0003442, -0.0007063,
      0.0002372, -2.067e-05, 1.232e-05, -8.535e-07, 4.107e-06, 3.351e-06, 1.911e-06, 6.366e-06, 4.113e-06, 3.727e-06, -4.694e-06,
      -8.694e-06, 1.908e-06, -4.023e-06, -2.43e-06, -1.685e-06, -4.794e-06, 5.014e-06, -1.114e-05, -9.649e-07, 0.001207, -3.664e-05,
      0.003483, -0.001021, 0.000248, 1.302e-05, 1.011e-05, 0.0009892, -0.003387, -0.00204, -0.0007613, -3.486e-05, 1.024e-05,
      6.448e-07, 4.741e-05, 2.655e-05, 4.741e-05, 6.448e-07, 1.024e-05, -3.486e-05, -0.0007613, -0.00204, -0.003387, 0.0009892,
      1.011e-05, 1.302e-05, 0.000248, -0.001021, 0.003483, -3.664e-05, 0.001207, -9.649e-07, -1.114e-05, 5.014e-06, -4.794e-06,
      -1.685e-06, -2.43e-06, -4.023e-06, 1.908e-06, -8.694e-06, -4.694e-06, -1.065e-05, -1.679e-05, -7.044e-06, -9.741e-06,
      -8.929e-06, -8.954e-06, -7.84e-06, -1.233e-05, -2.644e-06, -1.26e-05, -0.0004126, 6.382e-06, 0.002586, -0.002569, -0.0002073,
      5.779e-06, -0.0002686, 4.001e-06, 0.000817, 0.002582, -0.004631, -0.002893, -0.001804, -0.0008044, -2.341e-05, 0.0001647,
      -2.341e-05, -0.0008044, -0.001804, -0.002893, -0.004631, 0.002582, 0.000817, 4.001e-06, -0.0002686, 5.779e-06, -0.0002073,
      -0.002569, 0.002586, 6.382e-06, -0.0004126, -1.26e-05, -2.644e-06, -1.233e-05, -7.84e-06, -8.954e-06, -8.929e-06, -9.741e-06,
      -7.044e-06, -1.679e-05, -1.065e-05, 1.68e-05, 3.392e-05, 1.455e-05, 1.487e-05, 1.63e-05, 1.377e-05, 1.752e-05, 6.441e-06,
      2.868e-05, 2.333e-05, -0.0008865, 0.002941, 0.001136, 0.003523, -0.001167, 3.081e-05, 9.025e-05, -7.124e-06, -3.681e-06,
      0.0008087, 0.002783, 0.005171, 0.007473, 0.009943, -0.001792, -0.001119, -0.001792, 0.009943, 0.007473, 0.005171, 0.002783,
      0.0008087, -3.681e-06, -7.124e-06, 9.025e-05, 3.081e-05, -0.001167, 0.003523, 0.001136, 0.002941, -0.0008865, 2.333e-05,
      2.868e-05, 6.441e-06, 1.752e-05, 1.377e-05, 1.63e-05, 1.487e-05, 1.455e-05, 3.392e-05, 1.68e-05, -8.306e-06, -1.298e-05,
      -6.852e-07, -7.555e-06, -4.995e-06, -4.918e-06, -6.291e-06, -1.588e-06, -1.34e-05, 2.375e-05, -0.00074, -0.004121, 0.005303,
      2.352e-05, -0.0003574, -0.0002819, 0.0001726, -2.053e-05, 2.192e-06, -1.676e-05, -3.302e-06, -1.417e-05, -3.25e-06,
      -3.054e-07, 9.451e-06, 1.259e-05, 9.451e-06, -3.054e-07, -3.25e-06, -1.417e-05, -3.302e-06, -1.676e-05, 2.192e-06, -2.053e-05,
      0.0001726, -0.0002819, -0.0003574, 2.352e-05, 0.005303, -0.004121, -0.00074, 2.375e-05, -1.34e-05, -1.588e-06, -6.291e-06,
      -4.918e-06, -4.995e-06, -7.555e-06, -6.852e-07, -1.298e-05, -8.306e-06]
