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
  run_time_s: 58.9
  fit: grid resolution (robot_control.lookup_fit.grid_fit_options)
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.0020885, curvature_1_m: 54.2812, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -240.0, speed_m_s: 0.00263527, curvature_1_m: 45.6659, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -230.0, speed_m_s: 0.0030427, curvature_1_m: 38.6437, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -220.0, speed_m_s: 0.00315331, curvature_1_m: 35.2187, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -210.0, speed_m_s: 0.00367206, curvature_1_m: 31.921, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.0049102, curvature_1_m: 37.064, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -190.0, speed_m_s: 0.00734028, curvature_1_m: 45.4896, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -180.0, speed_m_s: 0.0104023, curvature_1_m: 48.2161, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -170.0, speed_m_s: 0.0118322, curvature_1_m: 55.2963, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -160.0, speed_m_s: 0.0122651, curvature_1_m: 61.7844, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.0124539, curvature_1_m: 65.2876, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -140.0, speed_m_s: 0.0123041, curvature_1_m: 67.9411, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -130.0, speed_m_s: 0.0118404, curvature_1_m: 70.6342, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -120.0, speed_m_s: 0.0110778, curvature_1_m: 74.0439, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -110.0, speed_m_s: 0.0100333, curvature_1_m: 79.4469, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.00905244, curvature_1_m: 83.8512, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -90.0, speed_m_s: 0.0108866, curvature_1_m: 50.5306, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -80.0, speed_m_s: 0.0112796, curvature_1_m: 37.2622, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -70.0, speed_m_s: 0.0101331, curvature_1_m: 38.186, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -60.0, speed_m_s: 0.00857709, curvature_1_m: 37.816, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.00740939, curvature_1_m: 40.9895, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -40.0, speed_m_s: 0.0063099, curvature_1_m: 44.6599, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -30.0, speed_m_s: 0.00620909, curvature_1_m: 29.9934, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -20.0, speed_m_s: 0.00532944, curvature_1_m: 24.5513, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -10.0, speed_m_s: 0.00480838, curvature_1_m: 14.0367, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.00463925, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 10.0, speed_m_s: 0.00480838, curvature_1_m: -14.0367, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 20.0, speed_m_s: 0.00532944, curvature_1_m: -24.5513, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 30.0, speed_m_s: 0.00620909, curvature_1_m: -29.9934, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 40.0, speed_m_s: 0.0063099, curvature_1_m: -44.6599, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.00740939, curvature_1_m: -40.9895, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 60.0, speed_m_s: 0.00857709, curvature_1_m: -37.816, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 70.0, speed_m_s: 0.0101331, curvature_1_m: -38.186, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 80.0, speed_m_s: 0.0112796, curvature_1_m: -37.2622, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 90.0, speed_m_s: 0.0108866, curvature_1_m: -50.5306, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.00905244, curvature_1_m: -83.8512, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 110.0, speed_m_s: 0.0100333, curvature_1_m: -79.4469, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 120.0, speed_m_s: 0.0110778, curvature_1_m: -74.0439, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 130.0, speed_m_s: 0.0118404, curvature_1_m: -70.6342, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 140.0, speed_m_s: 0.0123041, curvature_1_m: -67.9411, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.0124539, curvature_1_m: -65.2876, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 160.0, speed_m_s: 0.0122651, curvature_1_m: -61.7844, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 170.0, speed_m_s: 0.0118322, curvature_1_m: -55.2963, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 180.0, speed_m_s: 0.0104023, curvature_1_m: -48.2161, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 190.0, speed_m_s: 0.00734028, curvature_1_m: -45.4896, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.0049102, curvature_1_m: -37.064, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 210.0, speed_m_s: 0.00367206, curvature_1_m: -31.921, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 220.0, speed_m_s: 0.00315331, curvature_1_m: -35.2187, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 230.0, speed_m_s: 0.0030427, curvature_1_m: -38.6437, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 240.0, speed_m_s: 0.00263527, curvature_1_m: -45.6659, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.0020885, curvature_1_m: -54.2812, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.00416098, curvature_1_m: 35.0635, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -240.0, speed_m_s: 0.00446863, curvature_1_m: 35.3353, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -230.0, speed_m_s: 0.00565282, curvature_1_m: 39.8718, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -220.0, speed_m_s: 0.00763285, curvature_1_m: 49.0216, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -210.0, speed_m_s: 0.0113265, curvature_1_m: 52.1853, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.0141557, curvature_1_m: 54.2674, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -190.0, speed_m_s: 0.0148763, curvature_1_m: 66.6881, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -180.0, speed_m_s: 0.015607, curvature_1_m: 71.6769, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -170.0, speed_m_s: 0.0159466, curvature_1_m: 74.7047, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -160.0, speed_m_s: 0.0158915, curvature_1_m: 77.2383, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0154668, curvature_1_m: 79.8511, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -140.0, speed_m_s: 0.0145623, curvature_1_m: 84.401, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -130.0, speed_m_s: 0.0135298, curvature_1_m: 88.6174, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -120.0, speed_m_s: 0.012465, curvature_1_m: 92.2481, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -110.0, speed_m_s: 0.0134649, curvature_1_m: 64.8567, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0130717, curvature_1_m: 57.1292, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -90.0, speed_m_s: 0.0133878, curvature_1_m: 41.8165, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -80.0, speed_m_s: 0.0122854, curvature_1_m: 41.4939, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -70.0, speed_m_s: 0.0104926, curvature_1_m: 39.2957, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -60.0, speed_m_s: 0.00937143, curvature_1_m: 40.8433, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.00834951, curvature_1_m: 42.3582, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -40.0, speed_m_s: 0.00741387, curvature_1_m: 43.481, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -30.0, speed_m_s: 0.008739, curvature_1_m: 22.6977, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -20.0, speed_m_s: 0.0078982, curvature_1_m: 17.709, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -10.0, speed_m_s: 0.00737409, curvature_1_m: 9.80283, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.00719667, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 10.0, speed_m_s: 0.00737409, curvature_1_m: -9.80283, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 20.0, speed_m_s: 0.0078982, curvature_1_m: -17.709, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 30.0, speed_m_s: 0.008739, curvature_1_m: -22.6977, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 40.0, speed_m_s: 0.00741387, curvature_1_m: -43.481, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.00834951, curvature_1_m: -42.3582, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 60.0, speed_m_s: 0.00937143, curvature_1_m: -40.8433, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 70.0, speed_m_s: 0.0104926, curvature_1_m: -39.2957, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 80.0, speed_m_s: 0.0122854, curvature_1_m: -41.4939, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 90.0, speed_m_s: 0.0133878, curvature_1_m: -41.8165, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0130717, curvature_1_m: -57.1292, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 110.0, speed_m_s: 0.0134649, curvature_1_m: -64.8567, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 120.0, speed_m_s: 0.012465, curvature_1_m: -92.2481, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 130.0, speed_m_s: 0.0135298, curvature_1_m: -88.6174, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 140.0, speed_m_s: 0.0145623, curvature_1_m: -84.401, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0154668, curvature_1_m: -79.8511, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 160.0, speed_m_s: 0.0158915, curvature_1_m: -77.2383, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 170.0, speed_m_s: 0.0159466, curvature_1_m: -74.7047, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 180.0, speed_m_s: 0.015607, curvature_1_m: -71.6769, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 190.0, speed_m_s: 0.0148763, curvature_1_m: -66.6881, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.0141557, curvature_1_m: -54.2674, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 210.0, speed_m_s: 0.0113265, curvature_1_m: -52.1853, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 220.0, speed_m_s: 0.00763285, curvature_1_m: -49.0216, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 230.0, speed_m_s: 0.00565282, curvature_1_m: -39.8718, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 240.0, speed_m_s: 0.00446863, curvature_1_m: -35.3353, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.00416098, curvature_1_m: -35.0635, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00735142, curvature_1_m: 51.2978, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -240.0, speed_m_s: 0.0107261, curvature_1_m: 55.9096, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -230.0, speed_m_s: 0.0142966, curvature_1_m: 57.9879, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -220.0, speed_m_s: 0.0167443, curvature_1_m: 62.6684, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -210.0, speed_m_s: 0.0176729, curvature_1_m: 74.5287, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.0188147, curvature_1_m: 78.9485, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -190.0, speed_m_s: 0.0195099, curvature_1_m: 81.6723, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -180.0, speed_m_s: 0.0196603, curvature_1_m: 84.2946, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -170.0, speed_m_s: 0.0192962, curvature_1_m: 87.7014, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -160.0, speed_m_s: 0.0186174, curvature_1_m: 91.1697, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0176844, curvature_1_m: 94.4322, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -140.0, speed_m_s: 0.0165846, curvature_1_m: 97.451, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -130.0, speed_m_s: 0.0154315, curvature_1_m: 100.03, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -120.0, speed_m_s: 0.015599, curvature_1_m: 72.8913, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -110.0, speed_m_s: 0.014965, curvature_1_m: 65.8687, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.015137, curvature_1_m: 49.2593, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -90.0, speed_m_s: 0.0139288, curvature_1_m: 48.1863, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -80.0, speed_m_s: 0.012863, curvature_1_m: 47.1101, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -70.0, speed_m_s: 0.0119383, curvature_1_m: 46.1, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -60.0, speed_m_s: 0.0103709, curvature_1_m: 42.246, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.00943767, curvature_1_m: 42.5228, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -40.0, speed_m_s: 0.0086191, curvature_1_m: 41.8734, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -30.0, speed_m_s: 0.00791735, curvature_1_m: 38.5706, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -20.0, speed_m_s: 0.0103932, curvature_1_m: 13.927, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -10.0, speed_m_s: 0.00991621, curvature_1_m: 7.55586, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.00975237, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 10.0, speed_m_s: 0.00991621, curvature_1_m: -7.55586, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 20.0, speed_m_s: 0.0103932, curvature_1_m: -13.927, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 30.0, speed_m_s: 0.00791735, curvature_1_m: -38.5706, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 40.0, speed_m_s: 0.0086191, curvature_1_m: -41.8734, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.00943767, curvature_1_m: -42.5228, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 60.0, speed_m_s: 0.0103709, curvature_1_m: -42.246, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 70.0, speed_m_s: 0.0119383, curvature_1_m: -46.1, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 80.0, speed_m_s: 0.012863, curvature_1_m: -47.1101, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 90.0, speed_m_s: 0.0139288, curvature_1_m: -48.1863, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.015137, curvature_1_m: -49.2593, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 110.0, speed_m_s: 0.014965, curvature_1_m: -65.8687, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 120.0, speed_m_s: 0.015599, curvature_1_m: -72.8913, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 130.0, speed_m_s: 0.0154315, curvature_1_m: -100.03, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 140.0, speed_m_s: 0.0165846, curvature_1_m: -97.451, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0176844, curvature_1_m: -94.4322, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 160.0, speed_m_s: 0.0186174, curvature_1_m: -91.1697, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 170.0, speed_m_s: 0.0192962, curvature_1_m: -87.7014, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 180.0, speed_m_s: 0.0196603, curvature_1_m: -84.2946, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 190.0, speed_m_s: 0.0195099, curvature_1_m: -81.6723, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.0188147, curvature_1_m: -78.9485, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 210.0, speed_m_s: 0.0176729, curvature_1_m: -74.5287, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 220.0, speed_m_s: 0.0167443, curvature_1_m: -62.6684, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 230.0, speed_m_s: 0.0142966, curvature_1_m: -57.9879, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 240.0, speed_m_s: 0.0107261, curvature_1_m: -55.9096, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00735142, curvature_1_m: -51.2978, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.0165049, curvature_1_m: 63.395, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -240.0, speed_m_s: 0.0191762, curvature_1_m: 66.4427, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -230.0, speed_m_s: 0.0200522, curvature_1_m: 79.5926, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -220.0, speed_m_s: 0.0217423, curvature_1_m: 83.9412, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -210.0, speed_m_s: 0.0228968, curvature_1_m: 86.7761, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0234955, curvature_1_m: 89.2616, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -190.0, speed_m_s: 0.0234455, curvature_1_m: 92.7545, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -180.0, speed_m_s: 0.0230396, curvature_1_m: 95.7663, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -170.0, speed_m_s: 0.022262, curvature_1_m: 98.6404, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -160.0, speed_m_s: 0.0213128, curvature_1_m: 100.871, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0201047, curvature_1_m: 103.275, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -140.0, speed_m_s: 0.0188446, curvature_1_m: 105.175, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -130.0, speed_m_s: 0.0182275, curvature_1_m: 75.5212, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -120.0, speed_m_s: 0.0175803, curvature_1_m: 68.0691, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -110.0, speed_m_s: 0.017393, curvature_1_m: 51.9395, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.016112, curvature_1_m: 53.4786, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -90.0, speed_m_s: 0.0145592, curvature_1_m: 53.8303, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -80.0, speed_m_s: 0.0135473, curvature_1_m: 51.9415, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -70.0, speed_m_s: 0.0126632, curvature_1_m: 50.1624, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -60.0, speed_m_s: 0.0118846, curvature_1_m: 48.9288, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.010669, curvature_1_m: 42.3886, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -40.0, speed_m_s: 0.00986539, curvature_1_m: 40.7226, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -30.0, speed_m_s: 0.00923416, curvature_1_m: 36.4397, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -20.0, speed_m_s: 0.00874627, curvature_1_m: 28.6423, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -10.0, speed_m_s: 0.00844417, curvature_1_m: 16.4598, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.00835613, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 10.0, speed_m_s: 0.00844417, curvature_1_m: -16.4598, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 20.0, speed_m_s: 0.00874627, curvature_1_m: -28.6423, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 30.0, speed_m_s: 0.00923416, curvature_1_m: -36.4397, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 40.0, speed_m_s: 0.00986539, curvature_1_m: -40.7226, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.010669, curvature_1_m: -42.3886, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 60.0, speed_m_s: 0.0118846, curvature_1_m: -48.9288, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 70.0, speed_m_s: 0.0126632, curvature_1_m: -50.1624, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 80.0, speed_m_s: 0.0135473, curvature_1_m: -51.9415, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 90.0, speed_m_s: 0.0145592, curvature_1_m: -53.8303, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.016112, curvature_1_m: -53.4786, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 110.0, speed_m_s: 0.017393, curvature_1_m: -51.9395, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 120.0, speed_m_s: 0.0175803, curvature_1_m: -68.0691, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 130.0, speed_m_s: 0.0182275, curvature_1_m: -75.5212, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 140.0, speed_m_s: 0.0188446, curvature_1_m: -105.175, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0201047, curvature_1_m: -103.275, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 160.0, speed_m_s: 0.0213128, curvature_1_m: -100.871, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 170.0, speed_m_s: 0.022262, curvature_1_m: -98.6404, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 180.0, speed_m_s: 0.0230396, curvature_1_m: -95.7663, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 190.0, speed_m_s: 0.0234455, curvature_1_m: -92.7545, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0234955, curvature_1_m: -89.2616, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 210.0, speed_m_s: 0.0228968, curvature_1_m: -86.7761, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 220.0, speed_m_s: 0.0217423, curvature_1_m: -83.9412, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 230.0, speed_m_s: 0.0200522, curvature_1_m: -79.5926, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 240.0, speed_m_s: 0.0191762, curvature_1_m: -66.4427, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.0165049, curvature_1_m: -63.395, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.0220357, curvature_1_m: 82.118, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -240.0, speed_m_s: 0.0238484, curvature_1_m: 87.8524, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -230.0, speed_m_s: 0.0257108, curvature_1_m: 90.8137, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -220.0, speed_m_s: 0.0269113, curvature_1_m: 93.5545, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -210.0, speed_m_s: 0.027506, curvature_1_m: 96.407, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0275551, curvature_1_m: 99.0554, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -190.0, speed_m_s: 0.02725, curvature_1_m: 101.09, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -180.0, speed_m_s: 0.0265267, curvature_1_m: 103.051, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -170.0, speed_m_s: 0.0254745, curvature_1_m: 104.96, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -160.0, speed_m_s: 0.0241771, curvature_1_m: 106.843, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0227625, curvature_1_m: 108.447, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -140.0, speed_m_s: 0.0208513, curvature_1_m: 83.4729, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -130.0, speed_m_s: 0.020178, curvature_1_m: 67.7384, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -120.0, speed_m_s: 0.0192233, curvature_1_m: 69.5436, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -110.0, speed_m_s: 0.018883, curvature_1_m: 52.3961, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0177294, curvature_1_m: 54.0212, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -90.0, speed_m_s: 0.0159341, curvature_1_m: 54.9679, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -80.0, speed_m_s: 0.014392, curvature_1_m: 55.6512, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -70.0, speed_m_s: 0.0133929, curvature_1_m: 53.7845, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -60.0, speed_m_s: 0.0126742, curvature_1_m: 51.4614, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0120537, curvature_1_m: 49.3394, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -40.0, speed_m_s: 0.0115125, curvature_1_m: 46.2948, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -30.0, speed_m_s: 0.0111851, curvature_1_m: 32.9661, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -20.0, speed_m_s: 0.0107546, curvature_1_m: 25.3144, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -10.0, speed_m_s: 0.010501, curvature_1_m: 14.1309, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0104405, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 10.0, speed_m_s: 0.010501, curvature_1_m: -14.1309, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 20.0, speed_m_s: 0.0107546, curvature_1_m: -25.3144, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 30.0, speed_m_s: 0.0111851, curvature_1_m: -32.9661, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 40.0, speed_m_s: 0.0115125, curvature_1_m: -46.2948, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0120537, curvature_1_m: -49.3394, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 60.0, speed_m_s: 0.0126742, curvature_1_m: -51.4614, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 70.0, speed_m_s: 0.0133929, curvature_1_m: -53.7845, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 80.0, speed_m_s: 0.014392, curvature_1_m: -55.6512, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 90.0, speed_m_s: 0.0159341, curvature_1_m: -54.9679, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0177294, curvature_1_m: -54.0212, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 110.0, speed_m_s: 0.018883, curvature_1_m: -52.3961, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 120.0, speed_m_s: 0.0192233, curvature_1_m: -69.5436, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 130.0, speed_m_s: 0.020178, curvature_1_m: -67.7384, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 140.0, speed_m_s: 0.0208513, curvature_1_m: -83.4729, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0227625, curvature_1_m: -108.447, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 160.0, speed_m_s: 0.0241771, curvature_1_m: -106.843, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 170.0, speed_m_s: 0.0254745, curvature_1_m: -104.96, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 180.0, speed_m_s: 0.0265267, curvature_1_m: -103.051, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 190.0, speed_m_s: 0.02725, curvature_1_m: -101.09, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0275551, curvature_1_m: -99.0554, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 210.0, speed_m_s: 0.027506, curvature_1_m: -96.407, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 220.0, speed_m_s: 0.0269113, curvature_1_m: -93.5545, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 230.0, speed_m_s: 0.0257108, curvature_1_m: -90.8137, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 240.0, speed_m_s: 0.0238484, curvature_1_m: -87.8524, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.0220357, curvature_1_m: -82.118, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.02777, curvature_1_m: 93.5139, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -240.0, speed_m_s: 0.0297647, curvature_1_m: 96.2269, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -230.0, speed_m_s: 0.0309914, curvature_1_m: 99.2744, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -220.0, speed_m_s: 0.0318071, curvature_1_m: 101.391, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -210.0, speed_m_s: 0.0321169, curvature_1_m: 103.078, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0319446, curvature_1_m: 104.461, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -190.0, speed_m_s: 0.0311706, curvature_1_m: 106.256, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -180.0, speed_m_s: 0.0300947, curvature_1_m: 107.833, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -170.0, speed_m_s: 0.0288035, curvature_1_m: 108.984, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -160.0, speed_m_s: 0.0272097, curvature_1_m: 110.515, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0255844, curvature_1_m: 111.629, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -140.0, speed_m_s: 0.0226139, curvature_1_m: 78.3227, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -130.0, speed_m_s: 0.0218427, curvature_1_m: 68.3281, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -120.0, speed_m_s: 0.020891, curvature_1_m: 69.4888, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -110.0, speed_m_s: 0.0205016, curvature_1_m: 51.2369, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0194382, curvature_1_m: 53.0004, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -90.0, speed_m_s: 0.0178122, curvature_1_m: 53.7765, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -80.0, speed_m_s: 0.0161446, curvature_1_m: 54.079, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -70.0, speed_m_s: 0.0147093, curvature_1_m: 54.0091, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -60.0, speed_m_s: 0.0135071, curvature_1_m: 53.5742, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0128759, curvature_1_m: 50.5164, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -40.0, speed_m_s: 0.0124169, curvature_1_m: 46.2625, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -30.0, speed_m_s: 0.012043, curvature_1_m: 39.9549, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -20.0, speed_m_s: 0.0117749, curvature_1_m: 30.3478, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -10.0, speed_m_s: 0.0116295, curvature_1_m: 15.6017, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0116064, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 10.0, speed_m_s: 0.0116295, curvature_1_m: -15.6017, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 20.0, speed_m_s: 0.0117749, curvature_1_m: -30.3478, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 30.0, speed_m_s: 0.012043, curvature_1_m: -39.9549, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 40.0, speed_m_s: 0.0124169, curvature_1_m: -46.2625, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0128759, curvature_1_m: -50.5164, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 60.0, speed_m_s: 0.0135071, curvature_1_m: -53.5742, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 70.0, speed_m_s: 0.0147093, curvature_1_m: -54.0091, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 80.0, speed_m_s: 0.0161446, curvature_1_m: -54.079, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 90.0, speed_m_s: 0.0178122, curvature_1_m: -53.7765, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0194382, curvature_1_m: -53.0004, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 110.0, speed_m_s: 0.0205016, curvature_1_m: -51.2369, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 120.0, speed_m_s: 0.020891, curvature_1_m: -69.4888, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 130.0, speed_m_s: 0.0218427, curvature_1_m: -68.3281, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 140.0, speed_m_s: 0.0226139, curvature_1_m: -78.3227, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0255844, curvature_1_m: -111.629, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 160.0, speed_m_s: 0.0272097, curvature_1_m: -110.515, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 170.0, speed_m_s: 0.0288035, curvature_1_m: -108.984, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 180.0, speed_m_s: 0.0300947, curvature_1_m: -107.833, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 190.0, speed_m_s: 0.0311706, curvature_1_m: -106.256, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0319446, curvature_1_m: -104.461, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 210.0, speed_m_s: 0.0321169, curvature_1_m: -103.078, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 220.0, speed_m_s: 0.0318071, curvature_1_m: -101.391, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 230.0, speed_m_s: 0.0309914, curvature_1_m: -99.2744, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 240.0, speed_m_s: 0.0297647, curvature_1_m: -96.2269, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.02777, curvature_1_m: -93.5139, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0334932, curvature_1_m: 101.326, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -240.0, speed_m_s: 0.0354679, curvature_1_m: 102.573, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -230.0, speed_m_s: 0.0365376, curvature_1_m: 104.237, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -220.0, speed_m_s: 0.0369479, curvature_1_m: 105.846, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -210.0, speed_m_s: 0.0368995, curvature_1_m: 106.975, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0363891, curvature_1_m: 107.943, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -190.0, speed_m_s: 0.0352104, curvature_1_m: 109.536, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -180.0, speed_m_s: 0.0339203, curvature_1_m: 110.387, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -170.0, speed_m_s: 0.0322103, curvature_1_m: 111.697, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -160.0, speed_m_s: 0.0304291, curvature_1_m: 112.621, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.025341, curvature_1_m: 77.961, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -140.0, speed_m_s: 0.0243029, curvature_1_m: 67.2023, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -130.0, speed_m_s: 0.0235006, curvature_1_m: 67.9041, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -120.0, speed_m_s: 0.0226152, curvature_1_m: 68.3022, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -110.0, speed_m_s: 0.0222107, curvature_1_m: 49.0355, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.021125, curvature_1_m: 50.609, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -90.0, speed_m_s: 0.0200195, curvature_1_m: 51.6706, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -80.0, speed_m_s: 0.0182279, curvature_1_m: 51.6408, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -70.0, speed_m_s: 0.0166642, curvature_1_m: 51.1054, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -60.0, speed_m_s: 0.0153631, curvature_1_m: 50.1043, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0142874, curvature_1_m: 48.4666, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -40.0, speed_m_s: 0.0134501, curvature_1_m: 45.3592, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -30.0, speed_m_s: 0.012978, curvature_1_m: 38.9108, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -20.0, speed_m_s: 0.0127396, curvature_1_m: 28.5122, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -10.0, speed_m_s: 0.0126398, curvature_1_m: 13.6325, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0126919, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 10.0, speed_m_s: 0.0126398, curvature_1_m: -13.6325, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 20.0, speed_m_s: 0.0127396, curvature_1_m: -28.5122, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 30.0, speed_m_s: 0.012978, curvature_1_m: -38.9108, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 40.0, speed_m_s: 0.0134501, curvature_1_m: -45.3592, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0142874, curvature_1_m: -48.4666, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 60.0, speed_m_s: 0.0153631, curvature_1_m: -50.1043, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 70.0, speed_m_s: 0.0166642, curvature_1_m: -51.1054, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 80.0, speed_m_s: 0.0182279, curvature_1_m: -51.6408, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 90.0, speed_m_s: 0.0200195, curvature_1_m: -51.6706, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.021125, curvature_1_m: -50.609, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 110.0, speed_m_s: 0.0222107, curvature_1_m: -49.0355, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 120.0, speed_m_s: 0.0226152, curvature_1_m: -68.3022, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 130.0, speed_m_s: 0.0235006, curvature_1_m: -67.9041, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 140.0, speed_m_s: 0.0243029, curvature_1_m: -67.2023, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.025341, curvature_1_m: -77.961, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 160.0, speed_m_s: 0.0304291, curvature_1_m: -112.621, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 170.0, speed_m_s: 0.0322103, curvature_1_m: -111.697, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 180.0, speed_m_s: 0.0339203, curvature_1_m: -110.387, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 190.0, speed_m_s: 0.0352104, curvature_1_m: -109.536, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0363891, curvature_1_m: -107.943, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 210.0, speed_m_s: 0.0368995, curvature_1_m: -106.975, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 220.0, speed_m_s: 0.0369479, curvature_1_m: -105.846, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 230.0, speed_m_s: 0.0365376, curvature_1_m: -104.237, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 240.0, speed_m_s: 0.0354679, curvature_1_m: -102.573, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0334932, curvature_1_m: -101.326, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0397161, curvature_1_m: 105.422, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -240.0, speed_m_s: 0.0412838, curvature_1_m: 106.4, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -230.0, speed_m_s: 0.0421544, curvature_1_m: 107.275, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -220.0, speed_m_s: 0.0422787, curvature_1_m: 108.317, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -210.0, speed_m_s: 0.0416954, curvature_1_m: 109.625, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0407691, curvature_1_m: 110.571, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -190.0, speed_m_s: 0.0394606, curvature_1_m: 111.353, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -180.0, speed_m_s: 0.0378119, curvature_1_m: 112.078, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -170.0, speed_m_s: 0.0358145, curvature_1_m: 113.156, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -160.0, speed_m_s: 0.0337801, curvature_1_m: 113.825, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0273794, curvature_1_m: 77.1775, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -140.0, speed_m_s: 0.0260542, curvature_1_m: 66.315, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -130.0, speed_m_s: 0.0253309, curvature_1_m: 66.2616, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -120.0, speed_m_s: 0.0244727, curvature_1_m: 66.1702, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -110.0, speed_m_s: 0.0239744, curvature_1_m: 46.4144, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0229175, curvature_1_m: 47.5118, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -90.0, speed_m_s: 0.0217745, curvature_1_m: 48.4606, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -80.0, speed_m_s: 0.020671, curvature_1_m: 48.6625, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -70.0, speed_m_s: 0.0190589, curvature_1_m: 47.7198, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -60.0, speed_m_s: 0.0175695, curvature_1_m: 46.1647, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0163782, curvature_1_m: 43.8571, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -40.0, speed_m_s: 0.0154605, curvature_1_m: 40.2008, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -30.0, speed_m_s: 0.0148077, curvature_1_m: 34.0689, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -20.0, speed_m_s: 0.014432, curvature_1_m: 23.6838, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -10.0, speed_m_s: 0.0143009, curvature_1_m: 11.4965, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0143663, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 10.0, speed_m_s: 0.0143009, curvature_1_m: -11.4965, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 20.0, speed_m_s: 0.014432, curvature_1_m: -23.6838, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 30.0, speed_m_s: 0.0148077, curvature_1_m: -34.0689, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 40.0, speed_m_s: 0.0154605, curvature_1_m: -40.2008, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0163782, curvature_1_m: -43.8571, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 60.0, speed_m_s: 0.0175695, curvature_1_m: -46.1647, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 70.0, speed_m_s: 0.0190589, curvature_1_m: -47.7198, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 80.0, speed_m_s: 0.020671, curvature_1_m: -48.6625, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 90.0, speed_m_s: 0.0217745, curvature_1_m: -48.4606, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0229175, curvature_1_m: -47.5118, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 110.0, speed_m_s: 0.0239744, curvature_1_m: -46.4144, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 120.0, speed_m_s: 0.0244727, curvature_1_m: -66.1702, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 130.0, speed_m_s: 0.0253309, curvature_1_m: -66.2616, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 140.0, speed_m_s: 0.0260542, curvature_1_m: -66.315, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0273794, curvature_1_m: -77.1775, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 160.0, speed_m_s: 0.0337801, curvature_1_m: -113.825, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 170.0, speed_m_s: 0.0358145, curvature_1_m: -113.156, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 180.0, speed_m_s: 0.0378119, curvature_1_m: -112.078, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 190.0, speed_m_s: 0.0394606, curvature_1_m: -111.353, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0407691, curvature_1_m: -110.571, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 210.0, speed_m_s: 0.0416954, curvature_1_m: -109.625, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 220.0, speed_m_s: 0.0422787, curvature_1_m: -108.317, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 230.0, speed_m_s: 0.0421544, curvature_1_m: -107.275, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 240.0, speed_m_s: 0.0412838, curvature_1_m: -106.4, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0397161, curvature_1_m: -105.422, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0459968, curvature_1_m: 107.948, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -240.0, speed_m_s: 0.0471412, curvature_1_m: 108.786, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -230.0, speed_m_s: 0.0475831, curvature_1_m: 109.612, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -220.0, speed_m_s: 0.047436, curvature_1_m: 110.362, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -210.0, speed_m_s: 0.0466325, curvature_1_m: 111.207, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0453683, curvature_1_m: 111.969, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -190.0, speed_m_s: 0.0437057, curvature_1_m: 112.679, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -180.0, speed_m_s: 0.0417478, curvature_1_m: 113.324, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -170.0, speed_m_s: 0.0395642, curvature_1_m: 113.862, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -160.0, speed_m_s: 0.0323826, curvature_1_m: 89.0438, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0296035, curvature_1_m: 75.6194, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -140.0, speed_m_s: 0.0280712, curvature_1_m: 64.1726, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -130.0, speed_m_s: 0.0272859, curvature_1_m: 64.1758, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -120.0, speed_m_s: 0.026465, curvature_1_m: 63.6082, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -110.0, speed_m_s: 0.0258208, curvature_1_m: 43.5385, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0248206, curvature_1_m: 44.1379, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -90.0, speed_m_s: 0.0236656, curvature_1_m: 44.7411, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -80.0, speed_m_s: 0.0225093, curvature_1_m: 44.8461, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -70.0, speed_m_s: 0.0214426, curvature_1_m: 44.0437, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -60.0, speed_m_s: 0.0202035, curvature_1_m: 42.1655, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0189409, curvature_1_m: 39.1161, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -40.0, speed_m_s: 0.0180318, curvature_1_m: 34.6076, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -30.0, speed_m_s: 0.0174538, curvature_1_m: 27.753, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -20.0, speed_m_s: 0.0171483, curvature_1_m: 18.7829, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -10.0, speed_m_s: 0.0170939, curvature_1_m: 9.27023, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0172479, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 10.0, speed_m_s: 0.0170939, curvature_1_m: -9.27023, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 20.0, speed_m_s: 0.0171483, curvature_1_m: -18.7829, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 30.0, speed_m_s: 0.0174538, curvature_1_m: -27.753, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 40.0, speed_m_s: 0.0180318, curvature_1_m: -34.6076, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0189409, curvature_1_m: -39.1161, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 60.0, speed_m_s: 0.0202035, curvature_1_m: -42.1655, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 70.0, speed_m_s: 0.0214426, curvature_1_m: -44.0437, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 80.0, speed_m_s: 0.0225093, curvature_1_m: -44.8461, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 90.0, speed_m_s: 0.0236656, curvature_1_m: -44.7411, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0248206, curvature_1_m: -44.1379, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 110.0, speed_m_s: 0.0258208, curvature_1_m: -43.5385, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 120.0, speed_m_s: 0.026465, curvature_1_m: -63.6082, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 130.0, speed_m_s: 0.0272859, curvature_1_m: -64.1758, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 140.0, speed_m_s: 0.0280712, curvature_1_m: -64.1726, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0296035, curvature_1_m: -75.6194, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 160.0, speed_m_s: 0.0323826, curvature_1_m: -89.0438, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 170.0, speed_m_s: 0.0395642, curvature_1_m: -113.862, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 180.0, speed_m_s: 0.0417478, curvature_1_m: -113.324, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 190.0, speed_m_s: 0.0437057, curvature_1_m: -112.679, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0453683, curvature_1_m: -111.969, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 210.0, speed_m_s: 0.0466325, curvature_1_m: -111.207, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 220.0, speed_m_s: 0.047436, curvature_1_m: -110.362, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 230.0, speed_m_s: 0.0475831, curvature_1_m: -109.612, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 240.0, speed_m_s: 0.0471412, curvature_1_m: -108.786, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0459968, curvature_1_m: -107.948, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0523095, curvature_1_m: 109.463, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -240.0, speed_m_s: 0.0531265, curvature_1_m: 110.181, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -230.0, speed_m_s: 0.0532919, curvature_1_m: 110.822, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -220.0, speed_m_s: 0.0527142, curvature_1_m: 111.546, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -210.0, speed_m_s: 0.0515835, curvature_1_m: 112.267, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0501414, curvature_1_m: 112.674, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -190.0, speed_m_s: 0.0481935, curvature_1_m: 113.168, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -180.0, speed_m_s: 0.0458705, curvature_1_m: 113.745, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -170.0, speed_m_s: 0.0433788, curvature_1_m: 114.312, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -160.0, speed_m_s: 0.0345479, curvature_1_m: 82.2371, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0322311, curvature_1_m: 73.6892, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -140.0, speed_m_s: 0.0302515, curvature_1_m: 61.7881, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -130.0, speed_m_s: 0.0294905, curvature_1_m: 61.4908, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -120.0, speed_m_s: 0.0287199, curvature_1_m: 60.5766, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -110.0, speed_m_s: 0.0278113, curvature_1_m: 40.418, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.02688, curvature_1_m: 40.4949, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -90.0, speed_m_s: 0.0257193, curvature_1_m: 40.7887, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -80.0, speed_m_s: 0.0245109, curvature_1_m: 40.7646, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -70.0, speed_m_s: 0.023408, curvature_1_m: 39.7609, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -60.0, speed_m_s: 0.0224992, curvature_1_m: 37.6264, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0217998, curvature_1_m: 34.2924, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -40.0, speed_m_s: 0.0211154, curvature_1_m: 29.2389, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -30.0, speed_m_s: 0.0206115, curvature_1_m: 22.7158, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -20.0, speed_m_s: 0.0204134, curvature_1_m: 15.3206, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -10.0, speed_m_s: 0.0204788, curvature_1_m: 7.61839, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0207533, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 10.0, speed_m_s: 0.0204788, curvature_1_m: -7.61839, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 20.0, speed_m_s: 0.0204134, curvature_1_m: -15.3206, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 30.0, speed_m_s: 0.0206115, curvature_1_m: -22.7158, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 40.0, speed_m_s: 0.0211154, curvature_1_m: -29.2389, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0217998, curvature_1_m: -34.2924, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 60.0, speed_m_s: 0.0224992, curvature_1_m: -37.6264, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 70.0, speed_m_s: 0.023408, curvature_1_m: -39.7609, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 80.0, speed_m_s: 0.0245109, curvature_1_m: -40.7646, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 90.0, speed_m_s: 0.0257193, curvature_1_m: -40.7887, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.02688, curvature_1_m: -40.4949, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 110.0, speed_m_s: 0.0278113, curvature_1_m: -40.418, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 120.0, speed_m_s: 0.0287199, curvature_1_m: -60.5766, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 130.0, speed_m_s: 0.0294905, curvature_1_m: -61.4908, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 140.0, speed_m_s: 0.0302515, curvature_1_m: -61.7881, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0322311, curvature_1_m: -73.6892, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 160.0, speed_m_s: 0.0345479, curvature_1_m: -82.2371, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 170.0, speed_m_s: 0.0433788, curvature_1_m: -114.312, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 180.0, speed_m_s: 0.0458705, curvature_1_m: -113.745, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 190.0, speed_m_s: 0.0481935, curvature_1_m: -113.168, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0501414, curvature_1_m: -112.674, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 210.0, speed_m_s: 0.0515835, curvature_1_m: -112.267, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 220.0, speed_m_s: 0.0527142, curvature_1_m: -111.546, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 230.0, speed_m_s: 0.0532919, curvature_1_m: -110.822, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 240.0, speed_m_s: 0.0531265, curvature_1_m: -110.181, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0523095, curvature_1_m: -109.463, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0584673, curvature_1_m: 110.512, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -240.0, speed_m_s: 0.0590617, curvature_1_m: 111.156, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -230.0, speed_m_s: 0.0588955, curvature_1_m: 111.731, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -220.0, speed_m_s: 0.0580804, curvature_1_m: 112.236, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -210.0, speed_m_s: 0.0568812, curvature_1_m: 112.505, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0548855, curvature_1_m: 113.169, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -190.0, speed_m_s: 0.0525929, curvature_1_m: 113.713, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -180.0, speed_m_s: 0.0500148, curvature_1_m: 114.077, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -170.0, speed_m_s: 0.0473533, curvature_1_m: 114.284, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -160.0, speed_m_s: 0.0385494, curvature_1_m: 80.0533, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0353034, curvature_1_m: 71.5768, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -140.0, speed_m_s: 0.0327026, curvature_1_m: 59.2473, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -130.0, speed_m_s: 0.0320271, curvature_1_m: 58.5556, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -120.0, speed_m_s: 0.0313091, curvature_1_m: 57.4253, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -110.0, speed_m_s: 0.029932, curvature_1_m: 37.1953, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0291538, curvature_1_m: 36.7728, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -90.0, speed_m_s: 0.0280171, curvature_1_m: 36.7279, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -80.0, speed_m_s: 0.0268135, curvature_1_m: 36.3692, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -70.0, speed_m_s: 0.0257011, curvature_1_m: 35.2112, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -60.0, speed_m_s: 0.0248771, curvature_1_m: 32.7705, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0242935, curvature_1_m: 28.977, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -40.0, speed_m_s: 0.0239529, curvature_1_m: 24.1373, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -30.0, speed_m_s: 0.0238337, curvature_1_m: 18.7834, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -20.0, speed_m_s: 0.0239725, curvature_1_m: 12.7733, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -10.0, speed_m_s: 0.0242431, curvature_1_m: 6.39712, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0246358, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 10.0, speed_m_s: 0.0242431, curvature_1_m: -6.39712, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 20.0, speed_m_s: 0.0239725, curvature_1_m: -12.7733, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 30.0, speed_m_s: 0.0238337, curvature_1_m: -18.7834, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 40.0, speed_m_s: 0.0239529, curvature_1_m: -24.1373, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0242935, curvature_1_m: -28.977, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 60.0, speed_m_s: 0.0248771, curvature_1_m: -32.7705, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 70.0, speed_m_s: 0.0257011, curvature_1_m: -35.2112, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 80.0, speed_m_s: 0.0268135, curvature_1_m: -36.3692, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 90.0, speed_m_s: 0.0280171, curvature_1_m: -36.7279, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0291538, curvature_1_m: -36.7728, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 110.0, speed_m_s: 0.029932, curvature_1_m: -37.1953, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 120.0, speed_m_s: 0.0313091, curvature_1_m: -57.4253, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 130.0, speed_m_s: 0.0320271, curvature_1_m: -58.5556, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 140.0, speed_m_s: 0.0327026, curvature_1_m: -59.2473, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0353034, curvature_1_m: -71.5768, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 160.0, speed_m_s: 0.0385494, curvature_1_m: -80.0533, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 170.0, speed_m_s: 0.0473533, curvature_1_m: -114.284, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 180.0, speed_m_s: 0.0500148, curvature_1_m: -114.077, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 190.0, speed_m_s: 0.0525929, curvature_1_m: -113.713, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0548855, curvature_1_m: -113.169, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 210.0, speed_m_s: 0.0568812, curvature_1_m: -112.505, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 220.0, speed_m_s: 0.0580804, curvature_1_m: -112.236, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 230.0, speed_m_s: 0.0588955, curvature_1_m: -111.731, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 240.0, speed_m_s: 0.0590617, curvature_1_m: -111.156, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0584673, curvature_1_m: -110.512, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0646368, curvature_1_m: 111.322, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -240.0, speed_m_s: 0.0649918, curvature_1_m: 111.806, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -230.0, speed_m_s: 0.0646742, curvature_1_m: 111.987, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -220.0, speed_m_s: 0.0635266, curvature_1_m: 112.568, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -210.0, speed_m_s: 0.0618031, curvature_1_m: 113.128, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.059687, curvature_1_m: 113.266, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -190.0, speed_m_s: 0.0572229, curvature_1_m: 113.628, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -180.0, speed_m_s: 0.0543719, curvature_1_m: 113.969, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -170.0, speed_m_s: 0.0514443, curvature_1_m: 114.062, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -160.0, speed_m_s: 0.0432355, curvature_1_m: 77.7077, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0398181, curvature_1_m: 68.727, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -140.0, speed_m_s: 0.0354381, curvature_1_m: 56.6905, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -130.0, speed_m_s: 0.0348574, curvature_1_m: 55.7242, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -120.0, speed_m_s: 0.0340886, curvature_1_m: 54.5956, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -110.0, speed_m_s: 0.0333802, curvature_1_m: 52.9434, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0316073, curvature_1_m: 33.0194, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -90.0, speed_m_s: 0.030666, curvature_1_m: 32.3762, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -80.0, speed_m_s: 0.02961, curvature_1_m: 31.5899, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -70.0, speed_m_s: 0.0285696, curvature_1_m: 30.1825, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -60.0, speed_m_s: 0.0277782, curvature_1_m: 27.5906, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.0273347, curvature_1_m: 23.6736, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -40.0, speed_m_s: 0.0271137, curvature_1_m: 19.7231, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -30.0, speed_m_s: 0.0272049, curvature_1_m: 15.1123, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -20.0, speed_m_s: 0.0275705, curvature_1_m: 9.99651, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -10.0, speed_m_s: 0.0279955, curvature_1_m: 4.82187, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.0282103, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 10.0, speed_m_s: 0.0279955, curvature_1_m: -4.82187, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 20.0, speed_m_s: 0.0275705, curvature_1_m: -9.99651, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 30.0, speed_m_s: 0.0272049, curvature_1_m: -15.1123, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 40.0, speed_m_s: 0.0271137, curvature_1_m: -19.7231, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.0273347, curvature_1_m: -23.6736, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 60.0, speed_m_s: 0.0277782, curvature_1_m: -27.5906, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 70.0, speed_m_s: 0.0285696, curvature_1_m: -30.1825, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 80.0, speed_m_s: 0.02961, curvature_1_m: -31.5899, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 90.0, speed_m_s: 0.030666, curvature_1_m: -32.3762, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0316073, curvature_1_m: -33.0194, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 110.0, speed_m_s: 0.0333802, curvature_1_m: -52.9434, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 120.0, speed_m_s: 0.0340886, curvature_1_m: -54.5956, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 130.0, speed_m_s: 0.0348574, curvature_1_m: -55.7242, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 140.0, speed_m_s: 0.0354381, curvature_1_m: -56.6905, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0398181, curvature_1_m: -68.727, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 160.0, speed_m_s: 0.0432355, curvature_1_m: -77.7077, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 170.0, speed_m_s: 0.0514443, curvature_1_m: -114.062, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 180.0, speed_m_s: 0.0543719, curvature_1_m: -113.969, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 190.0, speed_m_s: 0.0572229, curvature_1_m: -113.628, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.059687, curvature_1_m: -113.266, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 210.0, speed_m_s: 0.0618031, curvature_1_m: -113.128, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 220.0, speed_m_s: 0.0635266, curvature_1_m: -112.568, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 230.0, speed_m_s: 0.0646742, curvature_1_m: -111.987, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 240.0, speed_m_s: 0.0649918, curvature_1_m: -111.806, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0646368, curvature_1_m: -111.322, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0707729, curvature_1_m: 111.829, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -240.0, speed_m_s: 0.0708407, curvature_1_m: 112.037, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -230.0, speed_m_s: 0.0702266, curvature_1_m: 112.542, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -220.0, speed_m_s: 0.0687416, curvature_1_m: 112.969, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -210.0, speed_m_s: 0.0670711, curvature_1_m: 113.037, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0644821, curvature_1_m: 113.547, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -190.0, speed_m_s: 0.0617756, curvature_1_m: 113.586, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -180.0, speed_m_s: 0.0587739, curvature_1_m: 113.669, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -170.0, speed_m_s: 0.0556379, curvature_1_m: 113.603, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -160.0, speed_m_s: 0.0482724, curvature_1_m: 75.5147, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0447288, curvature_1_m: 66.1068, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -140.0, speed_m_s: 0.0384747, curvature_1_m: 54.2303, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -130.0, speed_m_s: 0.0378838, curvature_1_m: 53.2424, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -120.0, speed_m_s: 0.0373616, curvature_1_m: 51.4991, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -110.0, speed_m_s: 0.0367505, curvature_1_m: 49.5386, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0362003, curvature_1_m: 47.1811, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -90.0, speed_m_s: 0.0337876, curvature_1_m: 27.9303, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -80.0, speed_m_s: 0.0330879, curvature_1_m: 26.4604, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -70.0, speed_m_s: 0.0322705, curvature_1_m: 24.6029, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -60.0, speed_m_s: 0.0315975, curvature_1_m: 21.8784, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.0312291, curvature_1_m: 18.9516, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -40.0, speed_m_s: 0.0312344, curvature_1_m: 15.4739, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -30.0, speed_m_s: 0.031417, curvature_1_m: 11.6593, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -20.0, speed_m_s: 0.0314989, curvature_1_m: 7.82365, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -10.0, speed_m_s: 0.0314631, curvature_1_m: 3.88105, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.0316355, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 10.0, speed_m_s: 0.0314631, curvature_1_m: -3.88105, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 20.0, speed_m_s: 0.0314989, curvature_1_m: -7.82365, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 30.0, speed_m_s: 0.031417, curvature_1_m: -11.6593, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 40.0, speed_m_s: 0.0312344, curvature_1_m: -15.4739, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.0312291, curvature_1_m: -18.9516, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 60.0, speed_m_s: 0.0315975, curvature_1_m: -21.8784, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 70.0, speed_m_s: 0.0322705, curvature_1_m: -24.6029, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 80.0, speed_m_s: 0.0330879, curvature_1_m: -26.4604, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 90.0, speed_m_s: 0.0337876, curvature_1_m: -27.9303, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0362003, curvature_1_m: -47.1811, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 110.0, speed_m_s: 0.0367505, curvature_1_m: -49.5386, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 120.0, speed_m_s: 0.0373616, curvature_1_m: -51.4991, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 130.0, speed_m_s: 0.0378838, curvature_1_m: -53.2424, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 140.0, speed_m_s: 0.0384747, curvature_1_m: -54.2303, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0447288, curvature_1_m: -66.1068, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 160.0, speed_m_s: 0.0482724, curvature_1_m: -75.5147, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 170.0, speed_m_s: 0.0556379, curvature_1_m: -113.603, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 180.0, speed_m_s: 0.0587739, curvature_1_m: -113.669, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 190.0, speed_m_s: 0.0617756, curvature_1_m: -113.586, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0644821, curvature_1_m: -113.547, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 210.0, speed_m_s: 0.0670711, curvature_1_m: -113.037, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 220.0, speed_m_s: 0.0687416, curvature_1_m: -112.969, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 230.0, speed_m_s: 0.0702266, curvature_1_m: -112.542, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 240.0, speed_m_s: 0.0708407, curvature_1_m: -112.037, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0707729, curvature_1_m: -111.829, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0767524, curvature_1_m: 112.022, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -240.0, speed_m_s: 0.0766826, curvature_1_m: 112.44, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -230.0, speed_m_s: 0.0756818, curvature_1_m: 112.776, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -220.0, speed_m_s: 0.0742546, curvature_1_m: 112.947, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -210.0, speed_m_s: 0.0720321, curvature_1_m: 113.181, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0695168, curvature_1_m: 113.329, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -190.0, speed_m_s: 0.0663534, curvature_1_m: 113.633, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -180.0, speed_m_s: 0.0632417, curvature_1_m: 113.335, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -170.0, speed_m_s: 0.0599217, curvature_1_m: 113.098, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -160.0, speed_m_s: 0.0550627, curvature_1_m: 79.8601, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0500566, curvature_1_m: 63.4139, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -140.0, speed_m_s: 0.0420719, curvature_1_m: 51.3427, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -130.0, speed_m_s: 0.0417517, curvature_1_m: 49.9689, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -120.0, speed_m_s: 0.0414882, curvature_1_m: 48.1745, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -110.0, speed_m_s: 0.0412216, curvature_1_m: 46.0597, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0410502, curvature_1_m: 43.4144, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -90.0, speed_m_s: 0.0408381, curvature_1_m: 40.4563, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -80.0, speed_m_s: 0.03668, curvature_1_m: 21.954, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -70.0, speed_m_s: 0.0363843, curvature_1_m: 19.4403, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -60.0, speed_m_s: 0.0360392, curvature_1_m: 17.0643, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.0356069, curvature_1_m: 14.8996, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -40.0, speed_m_s: 0.0353103, curvature_1_m: 12.3298, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -30.0, speed_m_s: 0.0351095, curvature_1_m: 9.46211, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -20.0, speed_m_s: 0.0349818, curvature_1_m: 6.37668, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -10.0, speed_m_s: 0.0349221, curvature_1_m: 3.17835, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.0350799, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 10.0, speed_m_s: 0.0349221, curvature_1_m: -3.17835, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 20.0, speed_m_s: 0.0349818, curvature_1_m: -6.37668, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 30.0, speed_m_s: 0.0351095, curvature_1_m: -9.46211, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 40.0, speed_m_s: 0.0353103, curvature_1_m: -12.3298, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.0356069, curvature_1_m: -14.8996, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 60.0, speed_m_s: 0.0360392, curvature_1_m: -17.0643, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 70.0, speed_m_s: 0.0363843, curvature_1_m: -19.4403, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 80.0, speed_m_s: 0.03668, curvature_1_m: -21.954, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 90.0, speed_m_s: 0.0408381, curvature_1_m: -40.4563, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0410502, curvature_1_m: -43.4144, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 110.0, speed_m_s: 0.0412216, curvature_1_m: -46.0597, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 120.0, speed_m_s: 0.0414882, curvature_1_m: -48.1745, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 130.0, speed_m_s: 0.0417517, curvature_1_m: -49.9689, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 140.0, speed_m_s: 0.0420719, curvature_1_m: -51.3427, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0500566, curvature_1_m: -63.4139, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 160.0, speed_m_s: 0.0550627, curvature_1_m: -79.8601, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 170.0, speed_m_s: 0.0599217, curvature_1_m: -113.098, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 180.0, speed_m_s: 0.0632417, curvature_1_m: -113.335, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 190.0, speed_m_s: 0.0663534, curvature_1_m: -113.633, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0695168, curvature_1_m: -113.329, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 210.0, speed_m_s: 0.0720321, curvature_1_m: -113.181, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 220.0, speed_m_s: 0.0742546, curvature_1_m: -112.947, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 230.0, speed_m_s: 0.0756818, curvature_1_m: -112.776, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 240.0, speed_m_s: 0.0766826, curvature_1_m: -112.44, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0767524, curvature_1_m: -112.022, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0827773, curvature_1_m: 112.265, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -240.0, speed_m_s: 0.0824664, curvature_1_m: 112.409, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -230.0, speed_m_s: 0.081379, curvature_1_m: 112.756, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -220.0, speed_m_s: 0.0797501, curvature_1_m: 112.715, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -210.0, speed_m_s: 0.0771844, curvature_1_m: 113.167, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0744958, curvature_1_m: 112.939, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -190.0, speed_m_s: 0.0710923, curvature_1_m: 113.181, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -180.0, speed_m_s: 0.0678097, curvature_1_m: 112.734, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -170.0, speed_m_s: 0.0643041, curvature_1_m: 112.418, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -160.0, speed_m_s: 0.0609274, curvature_1_m: 111.545, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0558347, curvature_1_m: 61.0267, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -140.0, speed_m_s: 0.0552988, curvature_1_m: 59.0237, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -130.0, speed_m_s: 0.0467949, curvature_1_m: 47.0821, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -120.0, speed_m_s: 0.0467315, curvature_1_m: 45.1072, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -110.0, speed_m_s: 0.0465573, curvature_1_m: 42.7887, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.0465344, curvature_1_m: 39.9769, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -90.0, speed_m_s: 0.0464918, curvature_1_m: 36.8501, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -80.0, speed_m_s: 0.0466748, curvature_1_m: 33.3063, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -70.0, speed_m_s: 0.039671, curvature_1_m: 16.1042, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -60.0, speed_m_s: 0.0393342, curvature_1_m: 14.3629, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.0390422, curvature_1_m: 12.4229, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -40.0, speed_m_s: 0.0388115, curvature_1_m: 10.2532, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -30.0, speed_m_s: 0.0386339, curvature_1_m: 7.87129, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -20.0, speed_m_s: 0.0385273, curvature_1_m: 5.31545, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -10.0, speed_m_s: 0.038473, curvature_1_m: 2.6632, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.0386792, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 10.0, speed_m_s: 0.038473, curvature_1_m: -2.6632, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 20.0, speed_m_s: 0.0385273, curvature_1_m: -5.31545, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 30.0, speed_m_s: 0.0386339, curvature_1_m: -7.87129, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 40.0, speed_m_s: 0.0388115, curvature_1_m: -10.2532, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.0390422, curvature_1_m: -12.4229, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 60.0, speed_m_s: 0.0393342, curvature_1_m: -14.3629, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 70.0, speed_m_s: 0.039671, curvature_1_m: -16.1042, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 80.0, speed_m_s: 0.0466748, curvature_1_m: -33.3063, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 90.0, speed_m_s: 0.0464918, curvature_1_m: -36.8501, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.0465344, curvature_1_m: -39.9769, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 110.0, speed_m_s: 0.0465573, curvature_1_m: -42.7887, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 120.0, speed_m_s: 0.0467315, curvature_1_m: -45.1072, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 130.0, speed_m_s: 0.0467949, curvature_1_m: -47.0821, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 140.0, speed_m_s: 0.0552988, curvature_1_m: -59.0237, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0558347, curvature_1_m: -61.0267, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 160.0, speed_m_s: 0.0609274, curvature_1_m: -111.545, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 170.0, speed_m_s: 0.0643041, curvature_1_m: -112.418, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 180.0, speed_m_s: 0.0678097, curvature_1_m: -112.734, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 190.0, speed_m_s: 0.0710923, curvature_1_m: -113.181, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0744958, curvature_1_m: -112.939, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 210.0, speed_m_s: 0.0771844, curvature_1_m: -113.167, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 220.0, speed_m_s: 0.0797501, curvature_1_m: -112.715, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 230.0, speed_m_s: 0.081379, curvature_1_m: -112.756, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 240.0, speed_m_s: 0.0824664, curvature_1_m: -112.409, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0827773, curvature_1_m: -112.265, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0886474, curvature_1_m: 112.166, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -240.0, speed_m_s: 0.0881762, curvature_1_m: 112.523, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -230.0, speed_m_s: 0.0868894, curvature_1_m: 112.599, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -220.0, speed_m_s: 0.0847538, curvature_1_m: 112.963, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -210.0, speed_m_s: 0.0823982, curvature_1_m: 112.894, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0794076, curvature_1_m: 112.667, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -190.0, speed_m_s: 0.075913, curvature_1_m: 112.745, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -180.0, speed_m_s: 0.0724431, curvature_1_m: 112.13, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -170.0, speed_m_s: 0.0687579, curvature_1_m: 111.656, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -160.0, speed_m_s: 0.0652641, curvature_1_m: 110.56, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.065387, curvature_1_m: 69.4489, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -140.0, speed_m_s: 0.0617027, curvature_1_m: 56.8239, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -130.0, speed_m_s: 0.0555786, curvature_1_m: 49.5051, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -120.0, speed_m_s: 0.0521241, curvature_1_m: 42.307, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -110.0, speed_m_s: 0.0521487, curvature_1_m: 39.816, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.0523003, curvature_1_m: 36.8458, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -90.0, speed_m_s: 0.0525433, curvature_1_m: 33.5804, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -80.0, speed_m_s: 0.0527801, curvature_1_m: 30.2138, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -70.0, speed_m_s: 0.0529694, curvature_1_m: 26.9728, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -60.0, speed_m_s: 0.0532282, curvature_1_m: 23.5596, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.0426284, curvature_1_m: 10.4002, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -40.0, speed_m_s: 0.0424526, curvature_1_m: 8.55929, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -30.0, speed_m_s: 0.0423233, curvature_1_m: 6.5552, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -20.0, speed_m_s: 0.0422364, curvature_1_m: 4.42974, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -10.0, speed_m_s: 0.0421768, curvature_1_m: 2.23392, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.0424245, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 10.0, speed_m_s: 0.0421768, curvature_1_m: -2.23392, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 20.0, speed_m_s: 0.0422364, curvature_1_m: -4.42974, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 30.0, speed_m_s: 0.0423233, curvature_1_m: -6.5552, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 40.0, speed_m_s: 0.0424526, curvature_1_m: -8.55929, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.0426284, curvature_1_m: -10.4002, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 60.0, speed_m_s: 0.0532282, curvature_1_m: -23.5596, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 70.0, speed_m_s: 0.0529694, curvature_1_m: -26.9728, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 80.0, speed_m_s: 0.0527801, curvature_1_m: -30.2138, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 90.0, speed_m_s: 0.0525433, curvature_1_m: -33.5804, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.0523003, curvature_1_m: -36.8458, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 110.0, speed_m_s: 0.0521487, curvature_1_m: -39.816, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 120.0, speed_m_s: 0.0521241, curvature_1_m: -42.307, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 130.0, speed_m_s: 0.0555786, curvature_1_m: -49.5051, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 140.0, speed_m_s: 0.0617027, curvature_1_m: -56.8239, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.065387, curvature_1_m: -69.4489, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 160.0, speed_m_s: 0.0652641, curvature_1_m: -110.56, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 170.0, speed_m_s: 0.0687579, curvature_1_m: -111.656, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 180.0, speed_m_s: 0.0724431, curvature_1_m: -112.13, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 190.0, speed_m_s: 0.075913, curvature_1_m: -112.745, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0794076, curvature_1_m: -112.667, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 210.0, speed_m_s: 0.0823982, curvature_1_m: -112.894, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 220.0, speed_m_s: 0.0847538, curvature_1_m: -112.963, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 230.0, speed_m_s: 0.0868894, curvature_1_m: -112.599, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 240.0, speed_m_s: 0.0881762, curvature_1_m: -112.523, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0886474, curvature_1_m: -112.166, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0944879, curvature_1_m: 112.318, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -240.0, speed_m_s: 0.093839, curvature_1_m: 112.373, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -230.0, speed_m_s: 0.0922227, curvature_1_m: 112.634, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -220.0, speed_m_s: 0.0902778, curvature_1_m: 112.636, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -210.0, speed_m_s: 0.0876308, curvature_1_m: 112.511, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0843211, curvature_1_m: 112.397, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -190.0, speed_m_s: 0.0807714, curvature_1_m: 112.25, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -180.0, speed_m_s: 0.0771344, curvature_1_m: 111.496, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -170.0, speed_m_s: 0.07329, curvature_1_m: 110.813, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -160.0, speed_m_s: 0.0697056, curvature_1_m: 109.467, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0663221, curvature_1_m: 107.651, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -140.0, speed_m_s: 0.0682708, curvature_1_m: 55.8543, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -130.0, speed_m_s: 0.0669782, curvature_1_m: 54.5532, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -120.0, speed_m_s: 0.0578433, curvature_1_m: 39.6514, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -110.0, speed_m_s: 0.0580472, curvature_1_m: 37.0236, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.0584059, curvature_1_m: 34.0301, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -90.0, speed_m_s: 0.0587843, curvature_1_m: 30.7997, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -80.0, speed_m_s: 0.0591271, curvature_1_m: 27.6706, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -70.0, speed_m_s: 0.0593669, curvature_1_m: 24.5814, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -60.0, speed_m_s: 0.0597637, curvature_1_m: 21.2385, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.0603562, curvature_1_m: 17.5929, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -40.0, speed_m_s: 0.0609264, curvature_1_m: 13.9811, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -30.0, speed_m_s: 0.0614375, curvature_1_m: 10.3691, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -20.0, speed_m_s: 0.0461402, curvature_1_m: 3.68815, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -10.0, speed_m_s: 0.0460202, curvature_1_m: 1.85826, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.0463164, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 10.0, speed_m_s: 0.0460202, curvature_1_m: -1.85826, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 20.0, speed_m_s: 0.0461402, curvature_1_m: -3.68815, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 30.0, speed_m_s: 0.0614375, curvature_1_m: -10.3691, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 40.0, speed_m_s: 0.0609264, curvature_1_m: -13.9811, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.0603562, curvature_1_m: -17.5929, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 60.0, speed_m_s: 0.0597637, curvature_1_m: -21.2385, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 70.0, speed_m_s: 0.0593669, curvature_1_m: -24.5814, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 80.0, speed_m_s: 0.0591271, curvature_1_m: -27.6706, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 90.0, speed_m_s: 0.0587843, curvature_1_m: -30.7997, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.0584059, curvature_1_m: -34.0301, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 110.0, speed_m_s: 0.0580472, curvature_1_m: -37.0236, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 120.0, speed_m_s: 0.0578433, curvature_1_m: -39.6514, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 130.0, speed_m_s: 0.0669782, curvature_1_m: -54.5532, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 140.0, speed_m_s: 0.0682708, curvature_1_m: -55.8543, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0663221, curvature_1_m: -107.651, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 160.0, speed_m_s: 0.0697056, curvature_1_m: -109.467, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 170.0, speed_m_s: 0.07329, curvature_1_m: -110.813, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 180.0, speed_m_s: 0.0771344, curvature_1_m: -111.496, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 190.0, speed_m_s: 0.0807714, curvature_1_m: -112.25, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0843211, curvature_1_m: -112.397, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 210.0, speed_m_s: 0.0876308, curvature_1_m: -112.511, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 220.0, speed_m_s: 0.0902778, curvature_1_m: -112.636, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 230.0, speed_m_s: 0.0922033, curvature_1_m: -112.629, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 240.0, speed_m_s: 0.0938047, curvature_1_m: -112.398, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0944771, curvature_1_m: -112.324, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 6.7998, speed_m_s: 0.000644834}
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
    - [55.11321279020696, 55.11321279020696, 55.11321279020696, 55.11321279020696, 55.11321279020696, 55.11321279020696, 55.11321279020696,
      55.11321279020696, 55.11321279020696, 55.11321279020696, 55.11321279020696, 55.11321279020696, 55.11321279020696, 55.11321279020696,
      55.11321279020696, 55.11321279020696, 55.11321279020696, 38.863686648289274, 38.863686648289274, 38.863686648289274,
      38.863686648289274, 38.863686648289274, 30.97926496374405, 25.71559512793997, 15.570986402791448, -2.4158453015843406e-13,
      -15.570986402790556, -25.715595127940848, -30.97926496374387, -38.863686648289246, -38.863686648289246, -38.863686648289246,
      -38.863686648289246, -38.863686648289246, -55.11321279021337, -55.11321279021337, -55.11321279021337, -55.11321279021337,
      -55.11321279021337, -55.11321279021337, -55.11321279021337, -55.11321279021337, -55.11321279021337, -55.11321279021337,
      -55.11321279021337, -55.11321279021337, -55.11321279021337, -55.11321279021337, -55.11321279021337, -55.11321279021337,
      -55.11321279021337]
    - [63.12173505886777, 63.12173505886777, 63.12173505886777, 63.12173505886777, 63.12173505886777, 63.12173505886777, 63.12173505886777,
      63.12173505886777, 63.12173505886777, 63.12173505886777, 63.12173505886777, 63.12173505886777, 63.12173505886777, 63.12173505886777,
      63.12173505886777, 63.12173505886777, 45.67222190358109, 39.090696931035204, 39.090696931035204, 39.090696931035204,
      39.090696931035204, 39.090696931035204, 23.490272777811803, 19.626360000808496, 16.559946523936603, 1.0231815394945443e-12,
      -16.5599465239383, -19.626360000804652, -23.490272777810027, -39.09069693102197, -39.09069693102197, -39.09069693102197,
      -39.09069693102197, -39.09069693102197, -45.67222190359377, -63.12173505887559, -63.12173505887559, -63.12173505887559,
      -63.12173505887559, -63.12173505887559, -63.12173505887559, -63.12173505887559, -63.12173505887559, -63.12173505887559,
      -63.12173505887559, -63.12173505887559, -63.12173505887559, -63.12173505887559, -63.12173505887559, -63.12173505887559,
      -63.12173505887559]
    - [72.76447272400776, 72.76447272400776, 72.76447272400776, 72.76447272400776, 72.76447272400776, 72.76447272400776, 72.76447272400776,
      72.76447272400776, 72.76447272400776, 72.76447272400776, 72.76447272400776, 72.76447272400776, 72.76447272400776, 72.76447272400776,
      72.76447272400776, 63.562920553820476, 41.60545345444406, 41.60545345444406, 41.60545345444406, 41.60545345444406, 41.60545345444406,
      41.60545345444406, 31.257031164360804, 13.587422250217731, 6.315509197003625, -7.389644451905042e-13, -6.315509197002434,
      -13.587422250218843, -31.25703116436411, -41.605453454462264, -41.605453454462264, -41.605453454462264, -41.605453454462264,
      -41.605453454462264, -41.605453454462264, -63.56292055395467, -72.76447272369356, -72.76447272369356, -72.76447272369356,
      -72.76447272369356, -72.76447272369356, -72.76447272369356, -72.76447272369356, -72.76447272369356, -72.76447272369356,
      -72.76447272369356, -72.76447272369356, -72.76447272369356, -72.76447272369356, -72.76447272369356, -72.76447272369356]
    - [83.28799089064414, 83.28799089064414, 83.28799089064414, 83.28799089064414, 83.28799089064414, 83.28799089064414, 83.28799089064414,
      83.28799089064414, 83.28799089064414, 83.28799089064414, 83.28799089064414, 83.28799089064414, 83.28799089064414, 83.28799089064414,
      68.43648643367447, 50.702444876477074, 49.91657395074948, 49.91657395074948, 47.74733494780594, 43.160623001126055,
      42.921041067486485, 42.921041067486485, 42.921041067486485, 23.89459028066367, 8.158950842323073, 6.394884621840902e-13,
      -8.15895084232406, -23.894590280673086, -42.921041067479976, -42.921041067479976, -42.921041067479976, -43.16062300111027,
      -47.747334947798265, -49.916573950710514, -49.916573950710514, -50.70244487651276, -68.43648643412573, -83.28799089083581,
      -83.28799089083581, -83.28799089083581, -83.28799089083581, -83.28799089083581, -83.28799089083581, -83.28799089083581,
      -83.28799089083581, -83.28799089083581, -83.28799089083581, -83.28799089083581, -83.28799089083581, -83.28799089083581,
      -83.28799089083581]
    - [94.32393953866736, 94.32393953866736, 94.32393953866736, 94.32393953866736, 94.32393953866736, 94.32393953866736, 94.32393953866736,
      94.32393953866736, 94.32393953866736, 94.32393953866736, 94.32393953866736, 94.32393953866736, 77.25888417658459, 68.03016886069402,
      54.68319877142023, 54.68319877142023, 54.68319877142023, 54.68319877142023, 54.1611835015438, 52.74626199623813, 44.234152244586994,
      42.050345892631476, 34.85081306670828, 28.067754482319067, 18.667219490840687, 1.9184653865522705e-13, -18.667219490841447,
      -28.067754482337122, -34.850813066707225, -42.05034589263209, -44.234152244591805, -52.74626199626042, -54.161183501560366,
      -54.683198771470025, -54.683198771470025, -54.683198771470025, -54.683198771470025, -68.03016885925578, -77.25888417938333,
      -94.3239395416195, -94.3239395416195, -94.3239395416195, -94.3239395416195, -94.3239395416195, -94.3239395416195, -94.3239395416195,
      -94.3239395416195, -94.3239395416195, -94.3239395416195, -94.3239395416195, -94.3239395416195]
    - [102.78386839945053, 102.78386839945053, 102.78386839945053, 102.78386839945053, 102.78386839945053, 102.78386839945053,
      102.78386839945053, 102.78386839945053, 102.78386839945053, 102.78386839945053, 102.78386839945053, 102.78386839945053,
      67.95144274190565, 67.95144274190565, 54.703758853333454, 54.703758853333454, 54.703758853333454, 54.703758853333454,
      54.703758853333454, 54.703758853333454, 53.514124754317564, 51.000553377614914, 38.190687646061285, 28.932184280556633,
      15.04325992986104, 6.004086117172847e-13, -15.043259929859474, -28.93218428055718, -38.190687646060894, -51.00055337761962,
      -53.5141247543254, -54.70375885328617, -54.70375885328617, -54.70375885328617, -54.70375885328617, -54.70375885328617,
      -54.70375885328617, -67.95144274392706, -67.95144274392706, -102.78386838766747, -102.78386838766747, -102.78386838766747,
      -102.78386838766747, -102.78386838766747, -102.78386838766747, -102.78386838766747, -102.78386838766747, -102.78386838766747,
      -102.78386838766747, -102.78386838766747, -102.78386838766747]
    - [106.46546713085645, 106.46546713085645, 106.46546713085645, 106.46546713085645, 106.46546713085645, 106.46546713085645,
      106.46546713085645, 106.46546713085645, 106.46546713085645, 106.46546713085645, 106.46546713085645, 69.68562041555037,
      69.39198110469877, 69.39198110469877, 53.765746768685055, 52.088560560234654, 52.088560560234654, 52.088560560234654,
      52.088560560234654, 52.088560560234654, 50.31585323473354, 47.131814199308316, 43.588116988406405, 34.652639284992844,
      15.868736596791905, -7.673861546209082e-13, -15.868736596790868, -34.65263928499232, -43.58811698840823, -47.13181419930679,
      -50.31585323469905, -52.088560560312274, -52.088560560312274, -52.088560560312274, -52.088560560312274, -52.088560560312274,
      -53.76574676573934, -69.39198110448744, -69.39198110448744, -69.68562042005009, -106.4654671287162, -106.4654671287162,
      -106.4654671287162, -106.4654671287162, -106.4654671287162, -106.4654671287162, -106.4654671287162, -106.4654671287162,
      -106.4654671287162, -106.4654671287162, -106.4654671287162]
    - [109.58762225895453, 109.58762225895453, 109.58762225895453, 109.58762225895453, 109.58762225895453, 109.58762225895453,
      109.58762225895453, 109.58762225895453, 109.58762225895453, 109.58762225895453, 99.88610091600442, 65.58783758125023,
      65.58783758125023, 65.58783758125023, 51.19113126276297, 48.52513104418588, 48.52513104418588, 48.52513104418588, 48.52513104418588,
      47.38027461267574, 45.27325094715621, 42.712243029465625, 36.83044075763958, 25.33570250415365, 11.405803468412024,
      -1.7053025658242404e-13, -11.405803468412373, -25.335702504153943, -36.83044075763151, -42.71224302946672, -45.27325094720731,
      -47.38027461265404, -48.525131044046866, -48.525131044046866, -48.525131044046866, -48.525131044046866, -51.19113125934823,
      -65.58783758125179, -65.58783758125179, -65.58783758125179, -99.88610091119682, -109.58762239404422, -109.58762239404422,
      -109.58762239404422, -109.58762239404422, -109.58762239404422, -109.58762239404422, -109.58762239404422, -109.58762239404422,
      -109.58762239404422, -109.58762239404422]
    - [111.07862322121433, 111.07862322121433, 111.07862322121433, 111.07862322121433, 111.07862322121433, 111.07862322121433,
      111.07862322121433, 111.07862322121433, 111.07862322121433, 111.07862322121433, 84.00011383311885, 65.35958153578987,
      65.35958153578987, 65.35958153578987, 48.60831350949694, 44.46606856438725, 44.46606856438725, 44.46606856438725, 44.46606856438725,
      43.25645360969751, 39.995957659700316, 35.77155130568056, 28.996199934010953, 19.426708997582807, 9.631173650916104,
      -2.1103119252074976e-12, -9.631173650911911, -19.426708997581912, -28.996199934027757, -35.77155130570992, -39.99595765959077,
      -43.256453609595994, -44.46606856467976, -44.46606856467976, -44.46606856467976, -44.46606856467976, -48.60831351695701,
      -65.3595815371027, -65.3595815371027, -65.3595815371027, -84.00011377227416, -111.07862245359125, -111.07862245359125,
      -111.07862245359125, -111.07862245359125, -111.07862245359125, -111.07862245359125, -111.07862245359125, -111.07862245359125,
      -111.07862245359125, -111.07862245359125]
    - [112.11985272368479, 112.11985272368479, 112.11985272368479, 112.11985272368479, 112.11985272368479, 112.11985272368479,
      112.11985272368479, 112.11985272368479, 112.11985272368479, 112.11985272368479, 77.69295633099836, 66.79562725665905,
      61.16039805436099, 61.16039805436099, 48.406628035200754, 39.74804490362573, 39.74804490362573, 39.74804490362573, 39.74804490362573,
      37.89381805596664, 34.83889271461006, 29.676989694611073, 22.795942675862264, 15.343993571824107, 7.645492433252663,
      3.126388037344441e-13, -7.645492433248357, -15.343993571859336, -22.795942675782463, -29.67698969461747, -34.83889271455267,
      -37.89381805688765, -39.74804490252575, -39.74804490252575, -39.74804490252575, -39.74804490252575, -48.406628083975065,
      -61.16039803350873, -61.16039803350873, -66.79562726036782, -77.69295660254507, -112.11985535493505, -112.11985535493505,
      -112.11985535493505, -112.11985535493505, -112.11985535493505, -112.11985535493505, -112.11985535493505, -112.11985535493505,
      -112.11985535493505, -112.11985535493505]
    - [112.68822084855057, 112.68822084855057, 112.68822084855057, 112.68822084855057, 112.68822084855057, 112.68822084855057,
      112.68822084855057, 112.68822084855057, 112.68822084855057, 112.68822084855057, 75.50350639471853, 64.50092280161115,
      57.190051050200005, 57.190051050200005, 55.314138780300034, 34.87947271997166, 34.87947271997166, 34.87947271997166,
      34.87947271997166, 32.52743400779965, 28.541889267536227, 23.598958433769198, 18.560177324973537, 12.726527409596244,
      6.2735851318827685, -2.5863755581667647e-12, -6.273585131881774, -12.72652740958894, -18.560177324901574, -23.598958434335678,
      -28.54188926667856, -32.52743400792417, -34.87947271801393, -34.87947271801393, -34.87947271801393, -34.87947271801393,
      -55.31413889847933, -57.19005108901298, -57.19005108901298, -64.50092360353527, -75.50350552883408, -112.68821364279798,
      -112.68821364279798, -112.68821364279798, -112.68821364279798, -112.68821364279798, -112.68821364279798, -112.68821364279798,
      -112.68821364279798, -112.68821364279798, -112.68821364279798]
    - [112.88642831105655, 112.88642831105655, 112.88642831105655, 112.88642831105655, 112.88642831105655, 112.88642831105655,
      112.88642831105655, 112.88642831105655, 112.88642831105655, 112.88642831105655, 72.2391816364656, 61.809268208327346,
      54.33013123654222, 54.33013123654222, 54.33013123654222, 47.39517420808496, 29.03985217412805, 29.03985217412805, 29.03985217412805,
      26.085602001863656, 21.86404893791704, 18.515321715599995, 14.075980946025467, 9.070866449537291, 4.211662752576444,
      3.922195901395753e-12, -4.211662752578448, -9.07086644956047, -14.075980946075646, -18.515321715198482, -21.864048936944997,
      -26.085602006820622, -29.039852172507437, -29.039852172507437, -29.039852172507437, -47.39517433790243, -54.33013109436969,
      -54.33013109436969, -54.33013109436969, -61.80926841011562, -72.23918165487251, -112.88644581601858, -112.88644581601858,
      -112.88644581601858, -112.88644581601858, -112.88644581601858, -112.88644581601858, -112.88644581601858, -112.88644581601858,
      -112.88644581601858, -112.88644581601858]
    - [113.06613013492645, 113.06613013492645, 113.06613013492645, 113.06613013492645, 113.06613013492645, 113.06613013492645,
      113.06613013492645, 113.06613013492645, 113.06613013492645, 113.06613013492645, 69.16026343565838, 55.4764887769268,
      50.371335768204716, 50.371335768204716, 48.8127657387176, 48.8127657387176, 42.121128489992415, 22.785302479775304,
      20.578232227928595, 20.578232227928595, 17.423354602907906, 13.732922443605723, 10.201063367582776, 7.167069695507749,
      3.636869121224464, 2.0889956431346945e-12, -3.636869121244942, -7.1670696954295465, -10.201063367617095, -13.73292244370758,
      -17.423354605973316, -20.578232220678423, -20.578232220678423, -22.785302495875037, -42.1211286228587, -48.8127656223301,
      -48.8127656223301, -50.371336692895525, -50.371336692895525, -55.47648584738066, -69.16025719820675, -113.06608872339996,
      -113.06608872339996, -113.06608872339996, -113.06608872339996, -113.06608872339996, -113.06608872339996, -113.06608872339996,
      -113.06608872339996, -113.06608872339996, -113.06608872339996]
    - [113.04019869171339, 113.04019869171339, 113.04019869171339, 113.04019869171339, 113.04019869171339, 113.04019869171339,
      113.04019869171339, 113.04019869171339, 113.04019869171339, 113.04019869171339, 80.73721162335144, 50.90228792963796,
      49.95558552704839, 45.60335851227464, 44.792154081280785, 41.454289527039705, 41.454289527039705, 35.89872522827577,
      14.134322184719565, 11.74921783776935, 11.74921783776935, 11.74921783776935, 8.767127138013059, 5.789006990892119, 2.861777500120411,
      -3.147704319417244e-12, -2.8617775001075145, -5.789006990873077, -8.767127138419994, -11.749217836491994, -11.749217836491994,
      -11.749217836491994, -14.134322205278039, -35.89872523842891, -41.45428945072635, -41.45428945072635, -44.79215495075552,
      -45.603356019448384, -49.95558493596796, -50.90228726496002, -80.73723214254144, -113.04030586910552, -113.04030586910552,
      -113.04030586910552, -113.04030586910552, -113.04030586910552, -113.04030586910552, -113.04030586910552, -113.04030586910552,
      -113.04030586910552, -113.04030586910552]
    - [112.75094476882262, 112.75094476882262, 112.75094476882262, 112.75094476882262, 112.75094476882262, 112.75094476882262,
      112.75094476882262, 112.75094476882262, 112.75094476882262, 112.75094476882262, 92.82253016924619, 53.35109618055449,
      53.35109618055449, 43.505293462770425, 41.307187691056185, 38.77656526264734, 33.83815084874588, 33.33868670769156,
      25.393099526448374, 25.18056706412242, 10.110529974610287, 7.8379921135895, 6.99187862715722, 4.601444201112564, 2.434119215840603,
      4.369837824924616e-12, -2.4341192158439, -4.601444201174452, -6.99187862667609, -7.837992114788243, -10.110529974240336,
      -25.18056707366207, -25.393099556908815, -33.338686678721636, -33.83815097367577, -38.77656490711254, -41.3071879411391,
      -43.50529297208117, -53.35110824095619, -53.35110824095619, -92.82249573154975, -112.75065567334148, -112.75065567334148,
      -112.75065567334148, -112.75065567334148, -112.75065567334148, -112.75065567334148, -112.75065567334148, -112.75065567334148,
      -112.75065567334148, -112.75065567334148]
    - [112.40960840281335, 112.40960840281335, 112.40960840281335, 112.40960840281335, 112.40960840281335, 112.40960840281335,
      112.40960840281335, 112.40960840281335, 112.40960840281335, 112.40960840281335, 99.37919703297223, 68.18017459616478,
      57.70587355094408, 44.87769724203544, 38.21129167814664, 37.114024557566765, 32.03909632931364, 31.875499510429762,
      31.875499510429762, 31.875499510429762, 13.07444685286535, 7.162991441220143, 6.976707697560485, 4.050231800022999,
      2.056956743535565, 7.560174708487466e-12, -2.0569567435618623, -4.050231799989199, -6.976707697491129, -7.162991442150968,
      -13.074446853427474, -31.87549946894891, -31.87549946894891, -31.87549946894891, -32.03909649836319, -37.11402439246092,
      -38.211292428381384, -44.87769650639892, -57.70585870109204, -68.18014885260735, -99.37930274156278, -112.41005723721352,
      -112.41005723721352, -112.41005723721352, -112.41005723721352, -112.41005723721352, -112.41005723721352, -112.41005723721352,
      -112.41005723721352, -112.41005723721352, -112.41005723721352]
    - [112.49378588742042, 112.49378588742042, 112.49378588742042, 112.49378588742042, 112.49378588742042, 112.49378588742042,
      112.38346028154488, 112.31465700727573, 111.07209235727228, 110.73671401881532, 110.73671401881532, 95.44798588874974,
      61.51733613702811, 44.605593654616264, 36.119923690833595, 36.119923690833595, 31.69806365441145, 28.78400021722633,
      25.512981009891, 22.284796030180466, 18.39303062174327, 14.19432491544056, 12.08628505493985, 2.872684696161002, 1.9972619405665881,
      5.788081125501776e-11, -1.9972619408616907, -2.8726846949689246, -12.086285059202766, -14.194324901871681, -18.39303066077096,
      -22.284795927725362, -25.512981256967358, -28.78399966355299, -31.698064766790154, -36.11992204665138, -36.11992204665138,
      -44.605603050046625, -61.517324472165214, -95.44784968998508, -110.73679693716845, -110.73679693716845, -111.07156807089717,
      -112.31609391461203, -112.38016824859936, -112.49914995073387, -112.49914995073387, -112.49914995073387, -112.49914995073387,
      -112.49914995073387, -112.49914995073387]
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
    - [0.0020840139112616777, 0.0021463595760534814, 0.0027267039757747063, 0.003102696909212961, 0.003068770452234507, 0.00369159435639118,
      0.005030035688425846, 0.008069068691841617, 0.01149097657042765, 0.012049460184229973, 0.012409603429317517, 0.012503083112863467,
      0.012183262162749217, 0.011532485315726121, 0.010629318100310758, 0.009155504931121012, 0.010352434657055428, 0.01175489194245604,
      0.010710300571290701, 0.008788491794750927, 0.007745642330207053, 0.006107082336309799, 0.006467079104011675, 0.005339893600029955,
      0.004732350092706075, 0.004591446128964366, 0.004732350092705735, 0.00533989360002983, 0.006467079104011453, 0.006107082336309683,
      0.007745642330206795, 0.008788491794750667, 0.010710300571290104, 0.01175489194245628, 0.010352434657055444, 0.009155504931120913,
      0.010629318100309874, 0.011532485315726258, 0.012183262162747156, 0.012503083112867108, 0.012409603429313359, 0.012049460184239729,
      0.01149097657043665, 0.008069068691832054, 0.005030035688466106, 0.003691594356120532, 0.00306877045240439, 0.0031026969089485595,
      0.002726703977467317, 0.0021463595719457326, 0.0020840139107661786]
    - [0.0025001306456240427, 0.0016837235169965027, 0.0013059637089659158, 0.001991838253816037, 0.004233812069740146, 0.007638912624864038,
      0.010468912480197871, 0.01183987992468909, 0.01317605517606929, 0.013901417188681662, 0.014173731422028785, 0.013918816598857867,
      0.012945172918473444, 0.011759298537351047, 0.01167698808235568, 0.011916521805734031, 0.012695174357380571, 0.012552138350521293,
      0.010462723910456351, 0.008946415587976977, 0.00790437489628643, 0.006954494982628822, 0.007566587333426336, 0.007162260359511729,
      0.005829778740168368, 0.0053962224752213276, 0.0058297787401686086, 0.0071622603595116385, 0.007566587333426302, 0.0069544949826276506,
      0.007904374896285595, 0.008946415587978884, 0.010462723910457657, 0.012552138350524147, 0.012695174357382042, 0.0119165218057108,
      0.0116769880822726, 0.011759298537231098, 0.012945172918518391, 0.01391881659881358, 0.01417373142240611, 0.013901417188933956,
      0.013176055177823241, 0.011839879921242245, 0.010468912483137045, 0.007638912625801674, 0.004233812045194875, 0.001991838223973613,
      0.0013059637095697064, 0.0016837235150583825, 0.002500130563514619]
    - [0.004066275937213169, 0.004143014625327058, 0.004577906046307523, 0.00664771231505288, 0.009778663899219936, 0.013192174687291783,
      0.015467187579228993, 0.016144185104233554, 0.016626332875247417, 0.016640031463120743, 0.01631752372947676, 0.01560224017506675,
      0.014218270957181341, 0.013160677816303163, 0.013546280448348609, 0.014005609338023046, 0.014096717578251369, 0.013113357185142633,
      0.01112109659750594, 0.009617725319535024, 0.008629454252149083, 0.007760153944479441, 0.008033255637259868, 0.008550783607753685,
      0.00797356016017462, 0.0077885441951874015, 0.007973560160174462, 0.008550783607753626, 0.008033255637261347, 0.007760153944481588,
      0.008629454252149714, 0.00961772531953504, 0.011121096597506866, 0.013113357185141667, 0.014096717578249509, 0.014005609338005104,
      0.013546280448266746, 0.0131606778162359, 0.014218270957331174, 0.015602240174739207, 0.016317523729841736, 0.016640031461493263,
      0.016626332876894464, 0.016144185097442282, 0.01546718759913103, 0.013192174726108473, 0.009778663842579138, 0.006647712230624828,
      0.004577906050562901, 0.004143014675563053, 0.0040662759452877615]
    - [0.009727128030302174, 0.01085067254516908, 0.012866769676347044, 0.01600705070994503, 0.0182939030294896, 0.01981516644841133,
      0.020475540728383323, 0.02085688428689725, 0.020728320719235496, 0.019963378148840118, 0.018996622549392918, 0.017755818186706133,
      0.016523954512690748, 0.016089625245491592, 0.016135241430143606, 0.01579756709073796, 0.014392749839956968, 0.01323980450806992,
      0.012610138315581118, 0.011283535422798509, 0.009842205961207806, 0.00882552595968306, 0.007759247589333926, 0.00867919687373268,
      0.009371215137578557, 0.009512496092412257, 0.009371215137578805, 0.00867919687373294, 0.007759247589335001, 0.008825525959685434,
      0.009842205961206446, 0.011283535422787363, 0.012610138315580112, 0.013239804508065061, 0.014392749839967843, 0.015797567090747762,
      0.01613524143009437, 0.01608962524557512, 0.016523954512906405, 0.01775581818638734, 0.018996622550309716, 0.01996337814740346,
      0.02072832072451563, 0.020856884279574713, 0.02047554074226532, 0.019815166444853757, 0.01829390291497661, 0.016007050599723436,
      0.012866769660539897, 0.010850672621314205, 0.009727128269881829]
    - [0.018764918985471196, 0.01900809425095033, 0.02079842648763228, 0.02309697065689218, 0.024384057488471667, 0.02517035079763226,
      0.02535003357496355, 0.025035131580923638, 0.024284843339948438, 0.023138210252965086, 0.022098872357382213, 0.020588730745854423,
      0.019452767744268185, 0.018833092393673093, 0.018295668801019453, 0.017641248780583485, 0.015366766164694538, 0.013876880387189103,
      0.01305429137948497, 0.01267637313103458, 0.011707156173271754, 0.010809433125554442, 0.009916021407490276, 0.009705458326690243,
      0.009578280031694867, 0.009504701538263593, 0.00957828003169504, 0.00970545832669025, 0.009916021407489553, 0.010809433125554593,
      0.01170715617326726, 0.012676373131025416, 0.013054291379501043, 0.01387688038719614, 0.01536676616469633, 0.017641248780535457,
      0.018295668800974333, 0.018833092393707354, 0.01945276774441683, 0.020588730745715805, 0.022098872357621376, 0.023138210252070003,
      0.024284843339919652, 0.025035131569450565, 0.025350033598547258, 0.025170350844503114, 0.024384057601632172, 0.0230969708110288,
      0.02079842643612366, 0.01900809419566028, 0.018764919231202666]
    - [0.02544292913334487, 0.02617656871854282, 0.027388648273528902, 0.02884044292686392, 0.029839231141385533, 0.03014192726855848,
      0.029939413004841618, 0.0292871637307882, 0.028273612476628247, 0.026893381906717785, 0.025677871037286616, 0.02321849946296088,
      0.02153764095285713, 0.02061368022188631, 0.019919249042703088, 0.01956133662394754, 0.01763382350285505, 0.015617959314014173,
      0.01409903614551859, 0.012986615774490555, 0.012491805686024884, 0.012339887401986356, 0.012005835612487744, 0.011625138689770846,
      0.011303182782197512, 0.01123080708816299, 0.011303182782197812, 0.011625138689770786, 0.012005835612488294, 0.012339887401985926,
      0.012491805686023929, 0.012986615774511172, 0.014099036145494386, 0.015617959313985106, 0.01763382350287558, 0.019561336624014523,
      0.019919249042811366, 0.020613680221548646, 0.02153764095308364, 0.02321849946176938, 0.025677871034498242, 0.026893381906927003,
      0.02827361247931605, 0.02928716374680253, 0.029939412993012268, 0.030141927164716503, 0.02983923092491275, 0.02884044268805313,
      0.027388648056619093, 0.026176568556576078, 0.025442928802956725]
    - [0.03166196214023045, 0.03287129969345005, 0.03400819911251323, 0.035026082744819706, 0.03547597709603754, 0.035620517048263134,
      0.03513497039134948, 0.033705871634881486, 0.03231283852635818, 0.030852857963483388, 0.02832810984664353, 0.0243201971363902,
      0.02338903415457039, 0.022432737609509444, 0.021903606224548625, 0.021275275986649942, 0.01988280927714526, 0.018244160917785794,
      0.016304845301557874, 0.014863981385649651, 0.013755204780723628, 0.012829074123407289, 0.012374430503652712, 0.0122296650512333,
      0.012185628842808513, 0.012307491978884354, 0.012185628842808752, 0.01222966505123351, 0.012374430503653422, 0.012829074123404493,
      0.013755204780728298, 0.014863981385649257, 0.01630484530153157, 0.01824416091795168, 0.019882809276926497, 0.021275275986755715,
      0.021903606224154652, 0.022432737608492858, 0.023389034155570483, 0.024320197135381024, 0.028328109848244472, 0.030852857968760656,
      0.03231283850891149, 0.033705871619389434, 0.03513497036484806, 0.035620517266788214, 0.03547597759341776, 0.035026083424990695,
      0.03400819955030873, 0.03287129990616991, 0.031661962791883914]
    - [0.03879347946243889, 0.03957685326103473, 0.04057243254084644, 0.04162466503164134, 0.04166283587858531, 0.04089131777179159,
      0.039958727992830685, 0.03844792611276636, 0.03690746549883994, 0.03503076499890045, 0.029892522235048583, 0.025702269893423165,
      0.02563790754161587, 0.02442914574375517, 0.0240002347035469, 0.023229595035261806, 0.021852715521372294, 0.020994825633533064,
      0.01921753090616741, 0.01744237041876162, 0.016116620047119563, 0.01508315141298903, 0.014330378042359784, 0.013871322158154523,
      0.013664273421278217, 0.013796877746887008, 0.013664273421278504, 0.013871322158154535, 0.014330378042359215, 0.015083151412992,
      0.016116620047122, 0.017442370418740392, 0.019217530906158905, 0.020994825634243607, 0.02185271552073062, 0.023229595036135524,
      0.024000234702037677, 0.02442914574551651, 0.025637907540979308, 0.025702269893060223, 0.029892522236794453, 0.03503076501447578,
      0.03690746557292895, 0.03844792610925145, 0.03995872810339527, 0.04089131740457545, 0.041662834451795396, 0.041624663010208826,
      0.040572431259184694, 0.039576852882839776, 0.038793477791447664]
    - [0.0459980459281291, 0.046586358685594256, 0.04720893257743405, 0.047668401525437464, 0.04748115246581161, 0.04646161118710936,
      0.0451105281764595, 0.04319767044857556, 0.04132089720818173, 0.03779235505304436, 0.03107271128209983, 0.02816076513817145,
      0.027844967984333675, 0.02668077867163678, 0.026120985528233553, 0.025368755600067308, 0.02398846834766238, 0.02285051064156631,
      0.021892507721026445, 0.020652986254511015, 0.01909330447164695, 0.017975559891246055, 0.017325351625347776, 0.016988107463583615,
      0.016896038859247668, 0.017196012853311873, 0.016896038859246836, 0.016988107463583948, 0.017325351625349202, 0.017975559891248497,
      0.019093304471620907, 0.020652986254595645, 0.0218925077208182, 0.022850510642112538, 0.0239884683466069, 0.025368755602106403,
      0.026120985524744348, 0.02668077867947344, 0.02784496796903456, 0.028160765159062764, 0.031072711264799588, 0.03779235492122369,
      0.041320897178159954, 0.04319767023320261, 0.0451105281980181, 0.046461611376598315, 0.047481157009321026, 0.047668407689512665,
      0.04720893631269873, 0.046586360498586936, 0.04599805060213308]
    - [0.05324272405035536, 0.053670872949643414, 0.05412744250996181, 0.0542076597453371, 0.05338552884706699, 0.052152958800961394,
      0.05054291976896947, 0.04831045349698114, 0.045979914161306645, 0.04110017119970948, 0.0341919438948914, 0.031182066312807056,
      0.029958028716552607, 0.029570848417936366, 0.028397098673000522, 0.02757470693483053, 0.026549978471324186, 0.0250885861042726,
      0.02384145290239692, 0.022955129675146967, 0.022390225913730265, 0.02174625811244871, 0.02112849873992405, 0.020850470532067122,
      0.02083475894605069, 0.021402969531667364, 0.020834758946051475, 0.020850470532069582, 0.021128498739916443, 0.021746258112458387,
      0.022390225913731163, 0.022955129675191255, 0.02384145290218886, 0.02508858610433589, 0.026549978470366175, 0.02757470693711408,
      0.02839709866766355, 0.02957084842646423, 0.029958028697558182, 0.03118206636127498, 0.034191943807842504, 0.04110017064445181,
      0.045979913665895336, 0.048310454717293824, 0.05054291929674263, 0.05215295874030104, 0.0533855155488003, 0.05420764181088353,
      0.05412743102156742, 0.05367086694390773, 0.05324271124725945]
    - [0.06018998106484366, 0.06059945684386773, 0.060841055457367677, 0.06058777848847455, 0.05960737297578504, 0.05817476847290881,
      0.05581151388332302, 0.05323816796512697, 0.05061665152232444, 0.045568693069792256, 0.0384644260748279, 0.03428439127227909,
      0.03260707591892295, 0.03281195055486491, 0.031219321237219246, 0.030084521682427933, 0.029024930506524983, 0.02792670391666585,
      0.026589970247729303, 0.025520426674502064, 0.024967741144602425, 0.024596751420836442, 0.024543351869834664, 0.024877491547071296,
      0.025352678754172516, 0.025975545050402296, 0.02535267875416585, 0.024877491547068812, 0.024543351869835642, 0.02459675142084535,
      0.02496774114454344, 0.02552042667450655, 0.02658997024794476, 0.0279267039171822, 0.02902493050725291, 0.03008452168169979,
      0.03121932123679975, 0.03281195055931959, 0.03260707591773976, 0.03428439129869223, 0.03846442603331214, 0.045568692839103295,
      0.050616651620165674, 0.053238168404390405, 0.05581150767740635, 0.0581747827283958, 0.05960740273523391, 0.06058782730274037,
      0.06084109311688021, 0.0605994660473857, 0.060190013638373493]
    - [0.06734138221476466, 0.06750615552862538, 0.06766361678261754, 0.0673172202587439, 0.06563041542906985, 0.06370875956977515,
      0.061241977711170695, 0.05859118132800373, 0.05557926552800288, 0.05091363578811368, 0.04401716927809933, 0.03879272298583331,
      0.035828041411495946, 0.035889417899620864, 0.03489855131325109, 0.033900714118410266, 0.03214641770020605, 0.030927364870622753,
      0.030171685745297994, 0.02928462238989308, 0.028606664964211048, 0.028474019835605633, 0.02874365815765698, 0.029214051862248163,
      0.02955335694741055, 0.029798006207198094, 0.029553356947438256, 0.029214051862240454, 0.028743658157706995, 0.028474019835633923,
      0.0286066649641582, 0.02928462239010615, 0.03017168574469605, 0.030927364869573076, 0.03214641769958488, 0.03390071411402101,
      0.03489855133069281, 0.03588941787872826, 0.03582804137139805, 0.03879272308147754, 0.044017169534295866, 0.05091363612614722,
      0.05557926542652857, 0.05859118066945276, 0.06124198422772645, 0.063708758687824, 0.06563036063236173, 0.06731708507557423,
      0.06766352380961285, 0.06750610380939857, 0.06734130463160062]
    - [0.07417212347367237, 0.07447827839242259, 0.07420887095518844, 0.07321121875611514, 0.07164357114837086, 0.0695357046899725,
      0.06683301352454143, 0.06346758738127249, 0.060572439604393694, 0.05663773394563454, 0.05051356759486688, 0.0446578561940826,
      0.03978857004838075, 0.03931354587659791, 0.039079527853406286, 0.038919993028012086, 0.03825688152125608, 0.03582896111833346,
      0.03405658968866691, 0.03401819941059587, 0.03395360056901593, 0.03392788626459943, 0.033720449945317615, 0.03351455300061558,
      0.033330820243916134, 0.03362822034044243, 0.03333082024383927, 0.033514553000604234, 0.03372044994495491, 0.03392788626448554,
      0.03395360056960337, 0.034018199410361674, 0.03405658968883886, 0.035828961121071354, 0.03825688151627479, 0.0389199930264969,
      0.039079527853149304, 0.03931354587500543, 0.03978857010165176, 0.04465785629503486, 0.050513567797587394, 0.056637734549565735,
      0.06057244042550181, 0.06346758653606528, 0.06683301183099497, 0.06953567254954875, 0.07164364150044701, 0.07321156118528227,
      0.07420916461109948, 0.07447843825908752, 0.07417230477162096]
    - [0.08110911554908423, 0.0813812373488102, 0.08090171268922816, 0.07982065489048078, 0.07827577864124374, 0.0753043614097887,
      0.07265073750649884, 0.06877833101853628, 0.06562488957295291, 0.062041027596765275, 0.057738681709405756, 0.05284004106181929,
      0.047314648624553084, 0.04483764694399327, 0.04502058740015756, 0.04484577469354759, 0.04515575064623402, 0.044297122475049,
      0.04115366152566355, 0.03890639775723992, 0.0378935648373679, 0.03787614080903739, 0.03782423456451496, 0.03763452287318079,
      0.037327607110887374, 0.03770054896671598, 0.03732760711095835, 0.037634522873628076, 0.037824234563516024, 0.03787614080979272,
      0.03789356483876264, 0.03890639775309941, 0.04115366152792195, 0.04429712249954642, 0.04515575063410617, 0.04484577472062413,
      0.04502058727310896, 0.04483764698427852, 0.047314649074790785, 0.05284004095242111, 0.0577386812378814, 0.06204102750528012,
      0.06562488891963164, 0.06877832975793664, 0.07265074639179739, 0.07530440069713579, 0.07827574327403626, 0.07981992637785469,
      0.08090044000497666, 0.08138099678698228, 0.08110866711766704]
    - [0.08783781830369575, 0.08776290889411721, 0.08748241921040631, 0.08616772546207022, 0.08382092889102874, 0.08128432973244644,
      0.07810722034797564, 0.07428124905935876, 0.07078199843835908, 0.066731572433032, 0.06398689006796082, 0.06163194206122108,
      0.05659745689776815, 0.05176208380279861, 0.05104366430435808, 0.051422665011974907, 0.05138456530379101, 0.05234215780703862,
      0.05119165463241951, 0.047200995638147246, 0.042436003831962714, 0.04023606266009194, 0.040462201168171626, 0.04132603575739518,
      0.0415663545110147, 0.0420765954441198, 0.04156635451105578, 0.041326035756645105, 0.04046220116601176, 0.04023606266028339,
      0.04243600383019337, 0.047200995624672955, 0.05119165461929535, 0.052342157823865094, 0.05138456525988488, 0.05142266505706981,
      0.05104366434276359, 0.05176208415991218, 0.056597457851032665, 0.061631942188282204, 0.0639868893445833, 0.06673157293467918,
      0.07078199922629472, 0.07428125334433956, 0.07810720152933728, 0.08128424826280518, 0.08382071357769488, 0.08616947173631836,
      0.08748616492306789, 0.08776564736518658, 0.08783903511419411]
    - [0.09220294887491227, 0.09213549138914218, 0.09172913762650974, 0.09012160434825373, 0.0875985480707788, 0.08522268285765915,
      0.08177851995251377, 0.07801402524516021, 0.07424441880954391, 0.0700193468602087, 0.06749938543294326, 0.06655405145322056,
      0.06333174952655671, 0.058073771457825524, 0.05546340164961248, 0.05572993328063493, 0.055898996212663615, 0.057013511943661714,
      0.05732373927960948, 0.05475352475173024, 0.05046073318064919, 0.047891209912984255, 0.04656272326994435, 0.04509763417210597,
      0.04435846319919002, 0.04468229349625374, 0.04435846319904894, 0.04509763417320484, 0.046562723273321935, 0.04789120991667323,
      0.05046073317612525, 0.05475352473967847, 0.05732373925842105, 0.05701351195737819, 0.055898996192960466, 0.055729933402246884,
      0.05546340136704985, 0.058073769897196634, 0.06333174882090167, 0.0665540543091087, 0.06749938801462717, 0.07001934427932394,
      0.07424442159105135, 0.07801400815773232, 0.08177857548994583, 0.08522272004300786, 0.08759907109584446, 0.09011906747819537,
      0.09172333866313126, 0.09212908063018008, 0.09220103961059169]
    - [0.09449651099214036, 0.09472447530460483, 0.09385039785059845, 0.0921344940888765, 0.09013827794422191, 0.0872453820614307,
      0.08360822299851636, 0.07989278087197146, 0.07609728174893822, 0.07193674012740198, 0.06820250890367016, 0.0678946005827952,
      0.06883466783724357, 0.06349357935316663, 0.057721323290074164, 0.05810916768167439, 0.058724139238189345, 0.059038647461220874,
      0.05927221878784778, 0.059694461167664546, 0.059928676203781776, 0.0616969946200733, 0.05841646280180932, 0.049293301329669297,
      0.04532246193260698, 0.0460653766840581, 0.04532246193130567, 0.04929330133595689, 0.05841646281908172, 0.0616969946383138,
      0.0599286761908815, 0.05969446118739604, 0.05927221874465071, 0.059038647556499416, 0.05872413904162559, 0.05810916802358404,
      0.057721323191328305, 0.06349357272116213, 0.06883466008857665, 0.06789461012540692, 0.068202525206409, 0.07193670934442338,
      0.07609735015310617, 0.07989259952794997, 0.08360877025910797, 0.08724359669633362, 0.09014415212241583, 0.09211664368680063,
      0.0938113872456866, 0.09469171930356869, 0.09448566781282294]
  residuals:
    curvature_1_m: [-0.832, -9.447, -16.47, -19.89, -23.19, -18.05, -9.624, -6.897, 0.1831, 6.671, 10.17, 12.83, 15.52, 18.93,
      24.33, 28.91, 1.851, -2.453, -0.6777, -1.048, 2.136, 7.835, -0.6505, 0.2812, -0.1113, 3.819e-14, 0.1113, -0.2812, 0.6505,
      -7.835, -2.136, 1.048, 0.6777, 2.453, -1.851, -28.91, -24.33, -18.93, -15.52, -12.83, -10.17, -6.671, -0.1831, 6.897,
      9.624, 18.05, 23.19, 19.89, 16.47, 9.447, 0.832, -35.45, -35.17, -30.64, -21.49, -18.32, -16.24, -3.822, 1.167, 4.194,
      6.728, 9.341, 13.89, 18.15, 22.67, -0.6502, 2.591, -2.028, -0.1802, -1.946, -0.07425, 1.509, 5.477, -5.361, 0.5568,
      0.5646, 4.607e-15, -0.5646, -0.5568, 5.361, -5.477, -1.509, 0.07425, 1.946, 0.1802, 2.028, -2.591, 0.6502, -22.67, -18.15,
      -13.89, -9.341, -6.728, -4.194, -1.167, 3.822, 16.24, 18.32, 21.49, 30.64, 35.17, 35.45, -29.39, -24.77, -22.69, -18.01,
      -6.154, -1.734, 0.9894, 3.612, 7.019, 10.49, 13.79, 17.44, 21.09, -0.8415, 3.127, -3.137, 0.255, 0.02378, 0.7647, -1.065,
      -0.07768, 0.4228, 3.648, -6.665, -1.086, -5.573e-14, 1.086, 6.665, -3.648, -0.4228, 0.07768, 1.065, -0.7647, -0.02378,
      -0.255, 3.137, -3.127, 0.8415, -21.09, -17.44, -13.79, -10.49, -7.019, -3.612, -0.9894, 1.734, 6.154, 18.01, 22.69,
      24.77, 29.39, -26.69, -23.64, -10.49, -6.144, -3.309, -0.8235, 2.669, 5.681, 8.555, 10.79, 13.58, 21.15, -0.9702, 0.6433,
      -5.527, 0.2594, 1.146, -0.293, -0.5282, 1.336, -1.713, -0.9713, 0.5193, 3.325, 3.117, -1.056e-13, -3.117, -3.325, -0.5193,
      0.9713, 1.713, -1.336, 0.5282, 0.293, -1.146, -0.2594, 5.527, -0.6433, 0.9702, -21.15, -13.58, -10.79, -8.555, -5.681,
      -2.669, 0.8235, 3.309, 6.144, 10.49, 23.64, 26.69, -16.28, -10.55, -7.587, -4.846, -1.994, 0.6547, 2.69, 4.65, 6.559,
      8.475, 11.38, -0.4886, -2.89, 7.597, -2.772, -0.5425, 0.4298, 1.224, -0.1992, -0.6025, 0.83, 2.102, -3.0, -1.799, -1.152,
      -2.882e-13, 1.152, 1.799, 3.0, -2.102, -0.83, 0.6025, 0.1992, -1.224, -0.4298, 0.5425, 2.772, -7.597, 2.89, 0.4886,
      -11.38, -8.475, -6.559, -4.65, -2.69, -0.6547, 1.994, 4.846, 7.587, 10.55, 16.28, -10.45, -7.738, -4.691, -2.574, -0.8867,
      0.4961, 2.291, 3.868, 5.023, 7.254, 17.06, 0.113, -0.398, 7.877, -3.163, -0.632, 0.1692, 0.4797, 0.4507, 0.5941, -0.6241,
      -0.7485, 0.8757, 1.315, 0.709, -2.035e-13, -0.709, -1.315, -0.8757, 0.7485, 0.6241, -0.5941, -0.4507, -0.4797, -0.1692,
      0.632, 3.163, -7.877, 0.398, -0.113, -17.06, -7.254, -5.023, -3.868, -2.291, -0.4961, 0.8867, 2.574, 4.691, 7.738, 10.45,
      -5.876, -4.629, -2.966, -1.357, -0.2279, 0.7402, 2.334, 3.185, 4.659, 8.765, -6.879, -2.549, 0.1274, 7.566, -3.558,
      -0.5884, 0.5409, 0.5131, 0.1056, -0.1091, 0.227, 0.3686, -0.4083, -0.4879, -0.5485, 2.408e-13, 0.5485, 0.4879, 0.4083,
      -0.3686, -0.227, 0.1091, -0.1056, -0.5131, -0.5409, 0.5884, 3.558, -7.566, -0.1274, 2.549, 6.879, -8.765, -4.659, -3.185,
      -2.334, -0.7402, 0.2279, 1.357, 2.966, 4.629, 5.876, -4.17, -3.191, -2.316, -1.275, 0.03325, 0.9792, 1.762, 2.487, 4.231,
      13.27, -2.08, -0.09637, 0.6573, 7.585, -3.573, -0.5551, 0.4984, 0.706, 0.1158, -0.1054, -0.06359, -0.1488, 0.1875, 0.1407,
      0.1754, 3.358e-13, -0.1754, -0.1407, -0.1875, 0.1488, 0.06359, 0.1054, -0.1158, -0.706, -0.4984, 0.5551, 3.573, -7.585,
      -0.6573, 0.09637, 2.08, -13.27, -4.231, -2.487, -1.762, -0.9792, -0.03325, 1.275, 2.316, 3.191, 4.17, -3.055, -2.218,
      -1.392, -0.6417, 0.2038, 0.9649, 1.676, 2.32, 4.189, -5.74, 1.256, -1.236, -0.1715, 6.607, -3.81, -0.3857, 0.3848, 0.4969,
      0.1408, -0.02743, 0.01539, 0.01102, -0.04222, -0.05982, -0.02142, 3.622e-13, 0.02142, 0.05982, 0.04222, -0.01102, -0.01539,
      0.02743, -0.1408, -0.4969, -0.3848, 0.3857, 3.81, -6.607, 0.1715, 1.236, -1.256, 5.74, -4.189, -2.32, -1.676, -0.9649,
      -0.2038, 0.6417, 1.392, 2.218, 3.055, -2.474, -1.756, -1.114, -0.3912, 0.3307, 0.7374, 1.232, 1.808, 4.104, -9.213,
      1.878, -2.146, -0.009014, 5.086, -5.121, -0.1464, 0.4679, 0.4535, 0.0468, -0.05724, 0.0673, 0.03413, -0.01483, -0.01654,
      -0.03918, -2.493e-13, 0.03918, 0.01654, 0.01483, -0.03413, -0.0673, 0.05724, -0.0468, -0.4535, -0.4679, 0.1464, 5.121,
      -5.086, 0.009014, 2.146, -1.878, 9.213, -4.104, -1.808, -1.232, -0.7374, -0.3307, 0.3913, 1.114, 1.756, 2.474, -2.007,
      -1.363, -0.7875, -0.283, -0.01398, 0.6502, 1.194, 1.559, 3.679, -9.918, 1.737, -2.253, 0.2915, 1.981, -8.83, -0.5631,
      0.6436, 0.3534, -0.04671, -0.02275, -0.02727, -0.09006, 0.01323, 0.05899, 0.06484, 5.142e-13, -0.06484, -0.05899, -0.01323,
      0.09006, 0.02727, 0.02275, 0.04671, -0.3534, -0.6436, 0.5631, 8.83, -1.981, -0.2915, 2.253, -1.737, 9.918, -3.679, -1.559,
      -1.194, -0.6502, 0.01397, 0.283, 0.7875, 1.363, 2.007, -1.486, -1.002, -0.8207, -0.24, 0.3195, 0.4581, 0.8202, 1.161,
      3.316, -10.86, 1.312, -2.152, 0.2436, -0.1027, 4.099, -5.38, 0.2425, 0.3914, -0.04764, 0.1473, 0.01604, 0.09093, 0.03509,
      -0.04582, -0.07859, -5.571e-13, 0.07859, 0.04582, -0.03509, -0.09093, -0.01604, -0.1473, 0.04764, -0.3914, -0.2425,
      5.38, -4.099, 0.1027, -0.2436, 2.152, -1.312, 10.86, -3.316, -1.161, -0.8202, -0.4581, -0.3194, 0.24, 0.8207, 1.002,
      1.486, -1.143, -0.9347, -0.4299, -0.002529, 0.06519, 0.5751, 0.6143, 0.6975, 2.831, -11.57, 2.002, -1.167, 0.792, -0.3542,
      -0.08513, 4.559, -4.557, 0.2241, 0.2383, -0.382, -0.0292, -0.02644, -0.0529, 0.01775, 0.04905, -8.684e-14, -0.04905,
      -0.01775, 0.0529, 0.02644, 0.0292, 0.382, -0.2383, -0.2241, 4.557, -4.559, 0.08513, 0.3542, -0.792, 1.167, -2.002, 11.57,
      -2.831, -0.6975, -0.6143, -0.5751, -0.0652, 0.002519, 0.4299, 0.9347, 1.143, -1.024, -0.6053, -0.2697, -0.09866, 0.1352,
      0.2831, 0.5876, 0.2895, 2.093, -8.778, 0.635, -0.8774, 0.4763, 0.1716, -0.5392, -0.3358, 4.193, -3.417, 0.7919, 0.2995,
      0.07187, -0.1123, 0.04561, 0.001814, -0.02782, 9.877e-13, 0.02782, -0.001814, -0.04561, 0.1123, -0.07187, -0.2995, -0.7919,
      3.417, -4.193, 0.3358, 0.5392, -0.1716, -0.4763, 0.8774, -0.635, 8.778, -2.093, -0.2895, -0.5876, -0.2831, -0.1352,
      0.09868, 0.2697, 0.6053, 1.024, -0.6838, -0.5393, -0.1923, -0.2335, 0.2182, -0.01023, 0.2322, -0.2149, 0.997, 17.6,
      -4.804, 7.217, -0.997, 0.3873, 0.1164, -0.3197, -0.2427, 4.759, -2.544, -0.848, 0.6409, 0.1172, -0.04491, 0.01813, 0.003005,
      -6.288e-13, -0.003005, -0.01813, 0.04491, -0.1172, -0.6409, 0.848, 2.544, -4.759, 0.2427, 0.3197, -0.1164, -0.3873,
      0.997, -7.217, 4.804, -17.6, -0.997, 0.2149, -0.2322, 0.0102, -0.2182, 0.2335, 0.1923, 0.5393, 0.6838, -0.4968, -0.1399,
      -0.0634, 0.3008, 0.2312, 0.004718, 0.08322, -0.5303, -0.01582, 10.83, -4.066, 0.3448, 0.3005, -0.3603, 0.1373, 0.1808,
      -0.236, -0.4825, 0.3232, 2.07, -1.266, 0.4059, -0.1158, 0.007255, 0.003183, -1.476e-12, -0.003183, -0.007255, 0.1158,
      -0.4059, 1.266, -2.07, -0.3232, 0.4825, 0.236, -0.1808, -0.1373, 0.3603, -0.3005, -0.3448, 4.066, -10.83, 0.01583, 0.5303,
      -0.08321, -0.004704, -0.2312, -0.3008, 0.06342, 0.14, 0.4968, -0.1755, -0.1211, 0.1403, 0.1421, 0.02793, -0.01163, 0.004971,
      0.02413, -0.05374, -0.604, 6.922, -20.83, 1.319, -1.235, 0.7181, -0.178, 0.08764, -0.04817, -0.02795, -0.06302, 0.063,
      -0.07763, 0.1931, -0.1965, 0.1063, 1.06e-11, -0.1063, 0.1965, -0.1931, 0.07763, -0.063, 0.06302, 0.02795, 0.04817, -0.08764,
      0.178, -0.7181, 1.235, -1.319, 20.83, -6.922, 0.604, 0.05361, -0.02397, -0.005127, 0.0112, -0.02343, -0.1368, -0.1298,
      0.1012, 0.1754]
    speed_m_s: [4.489e-06, 1.629e-05, 2.333e-05, 5.994e-06, 8.98e-06, 1.786e-06, -3.135e-05, 4.623e-05, -1.256e-05, -1.634e-06,
      5.929e-06, -4.362e-06, 7.525e-06, -4.744e-06, 3.123e-05, -0.0006802, 3.938e-05, -7.992e-06, 1.228e-05, -2.406e-05, 3.963e-05,
      -5.12e-05, 4.603e-05, -2.933e-05, 1.285e-05, 8.322e-07, 1.285e-05, -2.933e-05, 4.603e-05, -5.12e-05, 3.963e-05, -2.406e-05,
      1.228e-05, -7.992e-06, 3.938e-05, -0.0006802, 3.123e-05, -4.744e-06, 7.525e-06, -4.362e-06, 5.929e-06, -1.634e-06, -1.256e-05,
      4.623e-05, -3.135e-05, 1.786e-06, 8.98e-06, 5.994e-06, 2.333e-05, 1.629e-05, 4.489e-06, 1.789e-05, -3.821e-05, -0.0003903,
      -0.0008597, -3.144e-05, 0.0004873, -3.279e-05, -1.659e-05, -1.241e-05, -7.52e-06, 5.217e-06, 4.883e-06, 1.123e-05, -0.0006432,
      0.0001647, -0.0004427, 5.849e-05, 1.655e-05, -0.0001707, 2.769e-05, 1.108e-05, -0.0003317, 0.0008767, 5.753e-06, -5.367e-05,
      -1.456e-05, -5.367e-05, 5.753e-06, 0.0008767, -0.0003317, 1.108e-05, 2.769e-05, -0.0001707, 1.655e-05, 5.849e-05, -0.0004427,
      0.0001647, -0.0006432, 1.123e-05, 4.883e-06, 5.217e-06, -7.52e-06, -1.241e-05, -1.659e-05, -3.279e-05, 0.0004873, -3.144e-05,
      -0.0008597, -0.0003903, -3.821e-05, 1.789e-05, -0.001207, -3.523e-05, 0.001035, 0.001094, 3.045e-05, -0.0001025, 7.435e-06,
      4.236e-05, 1.759e-05, 2.787e-06, -6.218e-06, 1.687e-05, -0.0002543, 0.0001856, -0.0004261, 0.0002156, -2.448e-05, -3.566e-05,
      0.0001558, -0.0001797, 1.857e-05, 6.211e-05, -0.0003155, 0.001732, 0.001012, 0.0008047, 0.001012, 0.001732, -0.0003155,
      6.211e-05, 1.857e-05, -0.0001797, 0.0001558, -3.566e-05, -2.448e-05, 0.0002156, -0.0004261, 0.0001856, -0.0002543, 1.687e-05,
      -6.218e-06, 2.787e-06, 1.759e-05, 4.236e-05, 7.435e-06, -0.0001025, 3.045e-05, 0.001094, 0.001035, -3.523e-05, -0.001207,
      0.001195, 0.001546, 1.431e-05, -3.878e-05, 4.98e-06, 9.748e-05, 3.215e-06, -3.28e-05, -2.248e-05, 8.749e-06, 2.846e-06,
      -3.031e-05, 0.0001764, -3.982e-05, 0.0001816, -3.972e-05, -3.408e-05, 8.015e-05, -1.515e-05, 7.471e-05, -0.0001368,
      -4.037e-05, -5.305e-05, -0.0006268, -0.001082, -0.001203, -0.001082, -0.0006268, -5.305e-05, -4.037e-05, -0.0001368,
      7.471e-05, -1.515e-05, 8.015e-05, -3.408e-05, -3.972e-05, 0.0001816, -3.982e-05, 0.0001764, -3.031e-05, 2.846e-06, 8.749e-06,
      -2.248e-05, -3.28e-05, 3.215e-06, 9.748e-05, 4.98e-06, -3.878e-05, 1.431e-05, 0.001546, 0.001195, -9.54e-06, -7.261e-05,
      6.554e-06, 1.53e-05, -7.599e-06, -5.625e-05, -2.816e-06, 1.694e-05, 3.673e-05, -8.03e-05, 7.734e-05, -0.0002622, 8.946e-05,
      -0.0001983, 2.092e-05, 1.232e-05, 1.396e-05, -5.236e-05, -2.958e-05, 1.201e-05, 5.747e-05, 7.549e-05, 0.0002534, 0.0001057,
      2.852e-05, 2.868e-05, 2.852e-05, 0.0001057, 0.0002534, 7.549e-05, 5.747e-05, 1.201e-05, -2.958e-05, -5.236e-05, 1.396e-05,
      1.232e-05, 2.092e-05, -0.0001983, 8.946e-05, -0.0002622, 7.734e-05, -8.03e-05, 3.673e-05, 1.694e-05, -2.816e-06, -5.625e-05,
      -7.599e-06, 1.53e-05, 6.554e-06, -7.261e-05, -9.54e-06, 5.588e-06, 3.833e-05, -1.714e-05, -3.334e-06, -3.044e-06, 3.037e-05,
      3.882e-06, -8.768e-06, -1.503e-05, 9.359e-06, 0.0007438, -0.0002408, 8.392e-05, -0.0001202, 4.793e-05, -2.415e-05, 1.941e-06,
      2.45e-05, 4.187e-05, -0.0001034, -4.212e-05, -2.315e-05, -2.588e-05, -2.647e-05, -6.619e-06, -3.125e-06, -6.619e-06,
      -2.647e-05, -2.588e-05, -2.315e-05, -4.212e-05, -0.0001034, 4.187e-05, 2.45e-05, 1.941e-06, -2.415e-05, 4.793e-05, -0.0001202,
      8.392e-05, -0.0002408, 0.0007438, 9.359e-06, -1.503e-05, -8.768e-06, 3.882e-06, 3.037e-05, -3.044e-06, -3.334e-06, -1.714e-05,
      3.833e-05, 5.588e-06, -1.597e-05, -2.535e-05, 9.905e-06, -1.344e-05, 3.682e-07, 1.999e-05, -3.735e-05, 3.532e-05, -0.000119,
      0.000654, -0.001038, -2.475e-05, 5.292e-05, -9.5e-05, 7.814e-05, -5.852e-05, 0.0001769, -9.525e-05, -1.372e-05, 4.712e-05,
      2.418e-05, -1.799e-05, -1.908e-07, 1.302e-05, 7.58e-08, 1.538e-05, 7.58e-08, 1.302e-05, -1.908e-07, -1.799e-05, 2.418e-05,
      4.712e-05, -1.372e-05, -9.525e-05, 0.0001769, -5.852e-05, 7.814e-05, -9.5e-05, 5.292e-05, -2.475e-05, -0.001038, 0.000654,
      -0.000119, 3.532e-05, -3.735e-05, 1.999e-05, 3.683e-07, -1.344e-05, 9.906e-06, -2.535e-05, -1.597e-05, 1.39e-05, -6.912e-07,
      2.268e-05, 1.975e-05, -1.657e-05, -1.378e-05, 3.669e-05, -3.767e-05, 4.634e-05, 0.001867, -0.0004434, 2.393e-05, 3.119e-05,
      -5.161e-05, 5.36e-05, -2.972e-05, -1.122e-05, 8.762e-05, -1.545e-05, -3.834e-05, 1.542e-06, 2.106e-05, -5.59e-08, -1.126e-05,
      -1.917e-05, -1.197e-05, -1.917e-05, -1.126e-05, -5.59e-08, 2.106e-05, 1.542e-06, -3.834e-05, -1.545e-05, 8.762e-05,
      -1.122e-05, -2.972e-05, 5.36e-05, -5.161e-05, 3.119e-05, 2.393e-05, -0.0004434, 0.001867, 4.634e-05, -3.767e-05, 3.669e-05,
      -1.378e-05, -1.657e-05, 1.975e-05, 2.268e-05, -6.913e-07, 1.39e-05, -7.92e-06, -2.944e-06, -3.082e-05, -3.802e-06, 1.969e-05,
      -4.466e-06, -7.11e-06, -4.664e-05, 0.000734, -0.001472, -4.104e-05, 3.429e-05, 4.058e-07, -2.189e-05, 2.296e-05, -1.302e-05,
      1.078e-05, -3.867e-05, 3.489e-05, 3.255e-05, -2.947e-05, -2.033e-05, -2.49e-07, 1.147e-05, 6.112e-06, 2.287e-05, 6.112e-06,
      1.147e-05, -2.49e-07, -2.033e-05, -2.947e-05, 3.255e-05, 3.489e-05, -3.867e-05, 1.078e-05, -1.302e-05, 2.296e-05, -2.189e-05,
      4.058e-07, 3.429e-05, -4.104e-05, -0.001472, 0.000734, -4.664e-05, -7.11e-06, -4.466e-06, 1.969e-05, -3.803e-06, -3.082e-05,
      -2.945e-06, -7.921e-06, 5.534e-06, -2.542e-07, 3.664e-05, 7.23e-06, -4.499e-05, 1.772e-05, 2.166e-05, -1.15e-05, 0.001231,
      -0.002009, 5.61e-05, -1.403e-05, 2.378e-06, -3.829e-06, 4.555e-06, 4.445e-06, -8.089e-06, 6.233e-06, -1.46e-05, -1.983e-05,
      4.057e-05, 1.664e-05, -1.02e-05, -6.357e-06, -2.119e-05, 5.375e-06, -2.119e-05, -6.357e-06, -1.02e-05, 1.664e-05, 4.057e-05,
      -1.983e-05, -1.46e-05, 6.233e-06, -8.089e-06, 4.445e-06, 4.555e-06, -3.829e-06, 2.378e-06, -1.403e-05, 5.61e-05, -0.002009,
      0.001231, -1.15e-05, 2.166e-05, 1.772e-05, -4.499e-05, 7.234e-06, 3.664e-05, -2.514e-07, 5.538e-06, 5.143e-07, 1.063e-07,
      -2.65e-05, -2.723e-05, 9.307e-05, -1.605e-05, -2.843e-05, -3.088e-05, 0.00137, -0.001591, 2.806e-05, -7.695e-05, 4.161e-05,
      2.365e-05, -0.0002025, 4.731e-05, 1.104e-05, -1.038e-05, -7.379e-07, 1.75e-05, -2.522e-05, 9.394e-06, 3.114e-05, 3.4e-05,
      -2.201e-05, 4.789e-05, -2.201e-05, 3.4e-05, 3.114e-05, 9.394e-06, -2.522e-05, 1.75e-05, -7.379e-07, -1.038e-05, 1.104e-05,
      4.731e-05, -0.0002025, 2.365e-05, 4.161e-05, -7.695e-05, 2.806e-05, -0.001591, 0.00137, -3.089e-05, -2.843e-05, -1.605e-05,
      9.306e-05, -2.724e-05, -2.651e-05, 9.678e-08, 5.039e-07, -1.156e-05, -4.545e-06, 2.265e-05, 2.823e-05, -4.535e-05, 7.517e-06,
      3.504e-05, -2.559e-05, 0.001103, -0.001327, 0.0006169, -0.0004325, 0.0001362, -5.591e-05, 0.0002812, -0.0003394, -7.519e-06,
      4.906e-05, -2.744e-05, -2.477e-05, 2.693e-05, -3.166e-05, -7.841e-05, -4.638e-05, 1.678e-05, -1.465e-05, 1.678e-05,
      -4.638e-05, -7.841e-05, -3.166e-05, 2.693e-05, -2.477e-05, -2.744e-05, 4.906e-05, -7.519e-06, -0.0003394, 0.0002812,
      -5.591e-05, 0.0001362, -0.0004325, 0.0006169, -0.001327, 0.001103, -2.559e-05, 3.504e-05, 7.516e-06, -4.535e-05, 2.825e-05,
      2.268e-05, -4.519e-06, -1.154e-05, 2.06e-05, -1.023e-05, 3.324e-05, -5.459e-05, 0.0001759, -4.185e-05, 1.919e-05, -4.634e-05,
      0.0006061, -0.001385, 0.0006598, -0.001271, 5.475e-05, 1.303e-05, -2.229e-05, 0.0002435, -0.0008259, -1.636e-05, 0.000177,
      6.134e-06, -6.661e-05, 1.642e-05, 0.0001598, 0.0001396, -1.584e-05, 1.067e-05, -1.584e-05, 0.0001396, 0.0001598, 1.642e-05,
      -6.661e-05, 6.134e-06, 0.000177, -1.636e-05, -0.0008259, 0.0002435, -2.229e-05, 1.303e-05, 5.475e-05, -0.001271, 0.0006598,
      -0.001385, 0.0006061, -4.634e-05, 1.919e-05, -4.184e-05, 0.0001759, -5.461e-05, 3.316e-05, -1.029e-05, 2.056e-05, -2.364e-05,
      1.302e-05, -4.219e-05, 1.97e-05, -3.472e-05, 3.458e-05, -1.235e-05, -2.21e-05, 0.0001398, -0.0001126, 5.059e-05, -0.003039,
      -0.0004468, 2.874e-05, -6.793e-05, 1.066e-05, 0.0006545, -0.001717, -0.0002955, 0.0002376, 0.0001975, 4.138e-06, -7.735e-05,
      -4.423e-05, -1.049e-05, 2.109e-05, -1.049e-05, -4.423e-05, -7.735e-05, 4.138e-06, 0.0001975, 0.0002376, -0.0002955,
      -0.001717, 0.0006545, 1.066e-05, -6.793e-05, 2.874e-05, -0.0004468, -0.003039, 5.059e-05, -0.0001126, 0.0001398, -2.21e-05,
      -1.235e-05, 3.458e-05, -3.472e-05, 1.97e-05, -4.206e-05, 1.321e-05, -2.357e-05, 1.161e-06, -1.542e-05, -1.633e-05, 5.824e-05,
      -6.731e-05, 2.655e-05, -3.261e-05, 8.876e-06, -5.041e-05, 0.0002923, -0.0008592, 0.00315, -0.001471, 5.324e-05, 1.683e-05,
      -5.286e-05, 3.988e-06, 0.001276, -0.003445, -0.001421, -2.869e-05, 0.0003577, 0.0002071, 3.926e-05, -2.706e-05, 1.364e-06,
      -2.706e-05, 3.926e-05, 0.0002071, 0.0003577, -2.869e-05, -0.001421, -0.003445, 0.001276, 3.988e-06, -5.286e-05, 1.683e-05,
      5.324e-05, -0.001471, 0.00315, -0.0008592, 0.0002923, -5.041e-05, 8.876e-06, -3.261e-05, 2.655e-05, -6.729e-05, 5.826e-05,
      -1.647e-05, -1.586e-05, 1.048e-06, 1.109e-05, 2.852e-05, 3.564e-05, -4.43e-05, 4.649e-05, 1.541e-05, -1.031e-05, 4.215e-05,
      2.211e-05, -0.000333, 0.002211, 0.001835, 3.1e-06, -0.0005981, 4.33e-05, 5.206e-05, -5.977e-05, 5.301e-05, 0.001799,
      0.005331, -0.001925, -0.0003695, -4.614e-05, 3.486e-06, -1.274e-05, 5.466e-05, -1.274e-05, 3.486e-06, -4.614e-05, -0.0003695,
      -0.001925, 0.005331, 0.001799, 5.301e-05, -5.977e-05, 5.206e-05, 4.33e-05, -0.0005981, 3.1e-06, 0.001835, 0.002211,
      -0.000333, 2.211e-05, 4.215e-05, -1.031e-05, 1.541e-05, 4.649e-05, -4.433e-05, 3.573e-05, 2.893e-05, 1.118e-05, -8.631e-06,
      -4.116e-06, -1.261e-05, 1.914e-06, -3.312e-06, -6.834e-06, -7.073e-06, -2.639e-06, 1.509e-06, 5.729e-06, -0.001777,
      1.585e-05, 0.001047, -0.002983, -2.828e-05, 4.576e-05, -3.926e-05, 1.694e-05, -3.46e-05, 2.32e-05, -5.027e-05, 0.000257,
      0.004778, -0.003504, -2.706e-05, 0.0004986, -2.706e-05, -0.003504, 0.004778, 0.000257, -5.027e-05, 2.32e-05, -3.46e-05,
      1.694e-05, -3.926e-05, 4.576e-05, -2.828e-05, -0.002983, 0.001047, 1.584e-05, -0.001777, 5.731e-06, 1.502e-06, -2.62e-06,
      -7.131e-06, -6.667e-06, -3.718e-06, 2.451e-06, -1.284e-05, -4.321e-06, -8.604e-06]
