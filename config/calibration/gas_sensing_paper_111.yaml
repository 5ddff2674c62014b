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
  bias_v: [-250.0, -240.0, -230.0, -220.0, -210.0, -200.0, -190.0, -180.0, -170.0, -160.0, -150.0, -140.0, -130.0, -120.0,
    -110.0, -100.0, -90.0, -80.0, -70.0, -60.0, -50.0, -40.0, -30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0,
    70.0, 80.0, 90.0, 100.0, 110.0, 120.0, 130.0, 140.0, 150.0, 160.0, 170.0, 180.0, 190.0, 200.0, 210.0, 220.0, 230.0, 240.0,
    250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 1
  run_time_s: 25.8
  fit: grid resolution (robot_control.lookup_fit.grid_fit_options)
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.000640213, curvature_1_m: 95.5425, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -240.0, speed_m_s: 0.000930465, curvature_1_m: 90.4479, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -230.0, speed_m_s: 0.00146972, curvature_1_m: 65.7678, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -220.0, speed_m_s: 0.00213211, curvature_1_m: 46.9788, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -210.0, speed_m_s: 0.00279401, curvature_1_m: 38.8394, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.00314849, curvature_1_m: 38.3775, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -190.0, speed_m_s: 0.00361807, curvature_1_m: 40.8025, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -180.0, speed_m_s: 0.00468456, curvature_1_m: 48.2718, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -170.0, speed_m_s: 0.00680812, curvature_1_m: 55.5262, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -160.0, speed_m_s: 0.00989015, curvature_1_m: 58.327, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.011667, curvature_1_m: 65.0293, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -140.0, speed_m_s: 0.0123619, curvature_1_m: 71.7629, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -130.0, speed_m_s: 0.0126229, curvature_1_m: 75.4723, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -120.0, speed_m_s: 0.0124184, curvature_1_m: 78.5992, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -110.0, speed_m_s: 0.0117694, curvature_1_m: 82.4465, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.010729, curvature_1_m: 88.2363, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -90.0, speed_m_s: 0.00963855, curvature_1_m: 93.1796, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -80.0, speed_m_s: 0.0107564, curvature_1_m: 64.5263, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -70.0, speed_m_s: 0.0118635, curvature_1_m: 40.7186, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -60.0, speed_m_s: 0.0106678, curvature_1_m: 40.5276, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.00907071, curvature_1_m: 38.3319, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -40.0, speed_m_s: 0.00788279, curvature_1_m: 39.5194, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -30.0, speed_m_s: 0.00684476, curvature_1_m: 39.5916, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -20.0, speed_m_s: 0.00600518, curvature_1_m: 34.8313, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -10.0, speed_m_s: 0.0054857, curvature_1_m: 21.1229, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.0062218, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 10.0, speed_m_s: 0.0054857, curvature_1_m: -21.1229, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 20.0, speed_m_s: 0.00600518, curvature_1_m: -34.8313, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 30.0, speed_m_s: 0.00684476, curvature_1_m: -39.5916, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 40.0, speed_m_s: 0.00788279, curvature_1_m: -39.5194, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.00907071, curvature_1_m: -38.3319, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 60.0, speed_m_s: 0.0106678, curvature_1_m: -40.5276, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 70.0, speed_m_s: 0.0118635, curvature_1_m: -40.7186, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 80.0, speed_m_s: 0.0107564, curvature_1_m: -64.5263, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 90.0, speed_m_s: 0.00963855, curvature_1_m: -93.1796, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.010729, curvature_1_m: -88.2363, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 110.0, speed_m_s: 0.0117694, curvature_1_m: -82.4465, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 120.0, speed_m_s: 0.0124184, curvature_1_m: -78.5992, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 130.0, speed_m_s: 0.0126229, curvature_1_m: -75.4723, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 140.0, speed_m_s: 0.0123619, curvature_1_m: -71.7629, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.011667, curvature_1_m: -65.0293, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 160.0, speed_m_s: 0.00989015, curvature_1_m: -58.327, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 170.0, speed_m_s: 0.00680812, curvature_1_m: -55.5262, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 180.0, speed_m_s: 0.00468456, curvature_1_m: -48.2718, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 190.0, speed_m_s: 0.00361807, curvature_1_m: -40.8025, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.00314849, curvature_1_m: -38.3775, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 210.0, speed_m_s: 0.00279401, curvature_1_m: -38.8394, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 220.0, speed_m_s: 0.00213211, curvature_1_m: -46.9788, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 230.0, speed_m_s: 0.00146972, curvature_1_m: -65.7678, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 240.0, speed_m_s: 0.000930465, curvature_1_m: -90.4479, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.000640213, curvature_1_m: -95.5425, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.00267437, curvature_1_m: 51.0865, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -240.0, speed_m_s: 0.0034397, curvature_1_m: 41.419, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -230.0, speed_m_s: 0.00395194, curvature_1_m: 40.1615, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -220.0, speed_m_s: 0.00430456, curvature_1_m: 42.3735, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -210.0, speed_m_s: 0.00489392, curvature_1_m: 49.11, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00643295, curvature_1_m: 57.8459, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -190.0, speed_m_s: 0.00942583, curvature_1_m: 62.2345, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -180.0, speed_m_s: 0.0128168, curvature_1_m: 63.9033, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -170.0, speed_m_s: 0.0145316, curvature_1_m: 73.5483, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -160.0, speed_m_s: 0.0156347, curvature_1_m: 80.171, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0162783, curvature_1_m: 83.8247, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -140.0, speed_m_s: 0.0163686, curvature_1_m: 86.8391, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -130.0, speed_m_s: 0.0158142, curvature_1_m: 91.3798, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -120.0, speed_m_s: 0.01494, curvature_1_m: 95.5049, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -110.0, speed_m_s: 0.0138519, curvature_1_m: 99.1747, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0126404, curvature_1_m: 102.487, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -90.0, speed_m_s: 0.013394, curvature_1_m: 72.1522, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -80.0, speed_m_s: 0.012771, curvature_1_m: 62.9457, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -70.0, speed_m_s: 0.0130578, curvature_1_m: 44.8881, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -60.0, speed_m_s: 0.0119795, curvature_1_m: 43.1815, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0102061, curvature_1_m: 39.4699, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -40.0, speed_m_s: 0.00919353, curvature_1_m: 38.4911, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -30.0, speed_m_s: 0.00833322, curvature_1_m: 35.9586, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -20.0, speed_m_s: 0.00765243, curvature_1_m: 29.815, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -10.0, speed_m_s: 0.00961753, curvature_1_m: 8.89561, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.00940564, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 10.0, speed_m_s: 0.00961753, curvature_1_m: -8.89561, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 20.0, speed_m_s: 0.00765243, curvature_1_m: -29.815, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 30.0, speed_m_s: 0.00833322, curvature_1_m: -35.9586, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 40.0, speed_m_s: 0.00919353, curvature_1_m: -38.4911, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0102061, curvature_1_m: -39.4699, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 60.0, speed_m_s: 0.0119795, curvature_1_m: -43.1815, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 70.0, speed_m_s: 0.0130578, curvature_1_m: -44.8881, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 80.0, speed_m_s: 0.012771, curvature_1_m: -62.9457, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 90.0, speed_m_s: 0.013394, curvature_1_m: -72.1522, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0126404, curvature_1_m: -102.487, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 110.0, speed_m_s: 0.0138519, curvature_1_m: -99.1747, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 120.0, speed_m_s: 0.01494, curvature_1_m: -95.5049, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 130.0, speed_m_s: 0.0158142, curvature_1_m: -91.3798, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 140.0, speed_m_s: 0.0163686, curvature_1_m: -86.8391, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0162783, curvature_1_m: -83.8247, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 160.0, speed_m_s: 0.0156347, curvature_1_m: -80.171, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 170.0, speed_m_s: 0.0145316, curvature_1_m: -73.5483, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 180.0, speed_m_s: 0.0128168, curvature_1_m: -63.9033, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 190.0, speed_m_s: 0.00942583, curvature_1_m: -62.2345, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00643295, curvature_1_m: -57.8459, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 210.0, speed_m_s: 0.00489392, curvature_1_m: -49.11, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 220.0, speed_m_s: 0.00430456, curvature_1_m: -42.3735, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 230.0, speed_m_s: 0.00395194, curvature_1_m: -40.1615, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 240.0, speed_m_s: 0.0034397, curvature_1_m: -41.419, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.00267437, curvature_1_m: -51.0865, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00497411, curvature_1_m: 44.2831, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -240.0, speed_m_s: 0.00528848, curvature_1_m: 49.8692, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -230.0, speed_m_s: 0.00585804, curvature_1_m: 59.179, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -220.0, speed_m_s: 0.0076864, curvature_1_m: 66.9912, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -210.0, speed_m_s: 0.0112424, curvature_1_m: 68.7174, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.0148403, curvature_1_m: 69.3954, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -190.0, speed_m_s: 0.0168266, curvature_1_m: 78.0094, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -180.0, speed_m_s: 0.0184169, curvature_1_m: 85.7019, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -170.0, speed_m_s: 0.0196886, curvature_1_m: 89.4738, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -160.0, speed_m_s: 0.020279, curvature_1_m: 92.8871, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0201962, curvature_1_m: 96.8307, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -140.0, speed_m_s: 0.0196749, curvature_1_m: 100.047, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -130.0, speed_m_s: 0.0187716, curvature_1_m: 102.898, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -120.0, speed_m_s: 0.0175997, curvature_1_m: 105.466, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -110.0, speed_m_s: 0.0162656, curvature_1_m: 107.74, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0161149, curvature_1_m: 78.3921, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -90.0, speed_m_s: 0.0152972, curvature_1_m: 70.3068, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -80.0, speed_m_s: 0.0151865, curvature_1_m: 52.653, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -70.0, speed_m_s: 0.0139589, curvature_1_m: 50.119, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -60.0, speed_m_s: 0.0129299, curvature_1_m: 47.278, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0121046, curvature_1_m: 44.0243, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -40.0, speed_m_s: 0.0106655, curvature_1_m: 37.1226, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -30.0, speed_m_s: 0.00993008, curvature_1_m: 33.1925, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -20.0, speed_m_s: 0.00936159, curvature_1_m: 26.2621, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -10.0, speed_m_s: 0.00902914, curvature_1_m: 14.0787, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.00894, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 10.0, speed_m_s: 0.00902914, curvature_1_m: -14.0787, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 20.0, speed_m_s: 0.00936159, curvature_1_m: -26.2621, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 30.0, speed_m_s: 0.00993008, curvature_1_m: -33.1925, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 40.0, speed_m_s: 0.0106655, curvature_1_m: -37.1226, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0121046, curvature_1_m: -44.0243, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 60.0, speed_m_s: 0.0129299, curvature_1_m: -47.278, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 70.0, speed_m_s: 0.0139589, curvature_1_m: -50.119, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 80.0, speed_m_s: 0.0151865, curvature_1_m: -52.653, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 90.0, speed_m_s: 0.0152972, curvature_1_m: -70.3068, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0161149, curvature_1_m: -78.3921, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 110.0, speed_m_s: 0.0162656, curvature_1_m: -107.74, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 120.0, speed_m_s: 0.0175997, curvature_1_m: -105.466, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 130.0, speed_m_s: 0.0187716, curvature_1_m: -102.898, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 140.0, speed_m_s: 0.0196749, curvature_1_m: -100.047, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0201962, curvature_1_m: -96.8307, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 160.0, speed_m_s: 0.020279, curvature_1_m: -92.8871, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 170.0, speed_m_s: 0.0196886, curvature_1_m: -89.4738, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 180.0, speed_m_s: 0.0184169, curvature_1_m: -85.7019, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 190.0, speed_m_s: 0.0168266, curvature_1_m: -78.0094, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.0148403, curvature_1_m: -69.3954, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 210.0, speed_m_s: 0.0112424, curvature_1_m: -68.7174, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 220.0, speed_m_s: 0.0076864, curvature_1_m: -66.9912, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 230.0, speed_m_s: 0.00585804, curvature_1_m: -59.179, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 240.0, speed_m_s: 0.00528848, curvature_1_m: -49.8692, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00497411, curvature_1_m: -44.2831, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00657874, curvature_1_m: 69.0228, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -240.0, speed_m_s: 0.00838658, curvature_1_m: 75.9097, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -230.0, speed_m_s: 0.0121874, curvature_1_m: 75.7403, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -220.0, speed_m_s: 0.0160236, curvature_1_m: 75.1763, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -210.0, speed_m_s: 0.0189034, curvature_1_m: 77.0615, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0203503, curvature_1_m: 88.8056, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -190.0, speed_m_s: 0.0223429, curvature_1_m: 93.2156, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -180.0, speed_m_s: 0.0237129, curvature_1_m: 96.9271, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -170.0, speed_m_s: 0.0244357, curvature_1_m: 100.181, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -160.0, speed_m_s: 0.0245793, curvature_1_m: 102.758, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0241447, curvature_1_m: 105.034, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -140.0, speed_m_s: 0.0232435, curvature_1_m: 107.099, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -130.0, speed_m_s: 0.0219917, curvature_1_m: 109.003, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -120.0, speed_m_s: 0.0205084, curvature_1_m: 110.737, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -110.0, speed_m_s: 0.0189179, curvature_1_m: 112.154, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0183471, curvature_1_m: 71.0783, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -90.0, speed_m_s: 0.0169672, curvature_1_m: 72.3072, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -80.0, speed_m_s: 0.0167886, curvature_1_m: 54.3444, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -70.0, speed_m_s: 0.0151061, curvature_1_m: 53.8685, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -60.0, speed_m_s: 0.0139521, curvature_1_m: 50.717, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.013185, curvature_1_m: 46.2253, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -40.0, speed_m_s: 0.012638, curvature_1_m: 41.3784, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -30.0, speed_m_s: 0.0121973, curvature_1_m: 35.8274, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -20.0, speed_m_s: 0.0112447, curvature_1_m: 23.504, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -10.0, speed_m_s: 0.0109656, curvature_1_m: 12.1254, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0108919, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 10.0, speed_m_s: 0.0109656, curvature_1_m: -12.1254, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 20.0, speed_m_s: 0.0112447, curvature_1_m: -23.504, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 30.0, speed_m_s: 0.0121973, curvature_1_m: -35.8274, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 40.0, speed_m_s: 0.012638, curvature_1_m: -41.3784, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.013185, curvature_1_m: -46.2253, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 60.0, speed_m_s: 0.0139521, curvature_1_m: -50.717, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 70.0, speed_m_s: 0.0151061, curvature_1_m: -53.8685, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 80.0, speed_m_s: 0.0167886, curvature_1_m: -54.3444, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 90.0, speed_m_s: 0.0169672, curvature_1_m: -72.3072, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0183471, curvature_1_m: -71.0783, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 110.0, speed_m_s: 0.0189179, curvature_1_m: -112.154, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 120.0, speed_m_s: 0.0205084, curvature_1_m: -110.737, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 130.0, speed_m_s: 0.0219917, curvature_1_m: -109.003, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 140.0, speed_m_s: 0.0232435, curvature_1_m: -107.099, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0241447, curvature_1_m: -105.034, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 160.0, speed_m_s: 0.0245793, curvature_1_m: -102.758, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 170.0, speed_m_s: 0.0244357, curvature_1_m: -100.181, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 180.0, speed_m_s: 0.0237129, curvature_1_m: -96.9271, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 190.0, speed_m_s: 0.0223429, curvature_1_m: -93.2156, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0203503, curvature_1_m: -88.8056, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 210.0, speed_m_s: 0.0189034, curvature_1_m: -77.0615, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 220.0, speed_m_s: 0.0160236, curvature_1_m: -75.1763, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 230.0, speed_m_s: 0.0121874, curvature_1_m: -75.7403, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 240.0, speed_m_s: 0.00838658, curvature_1_m: -75.9097, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00657874, curvature_1_m: -69.0228, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.0122469, curvature_1_m: 83.9842, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -240.0, speed_m_s: 0.0164881, curvature_1_m: 81.5305, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -230.0, speed_m_s: 0.0197195, curvature_1_m: 81.3777, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -220.0, speed_m_s: 0.0218364, curvature_1_m: 87.6644, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -210.0, speed_m_s: 0.0238606, curvature_1_m: 95.2724, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0260306, curvature_1_m: 99.5437, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -190.0, speed_m_s: 0.0278157, curvature_1_m: 102.354, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -180.0, speed_m_s: 0.028974, curvature_1_m: 104.437, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -170.0, speed_m_s: 0.0293847, curvature_1_m: 106.274, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -160.0, speed_m_s: 0.0291285, curvature_1_m: 107.934, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.028305, curvature_1_m: 109.465, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -140.0, speed_m_s: 0.0270299, curvature_1_m: 110.902, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -130.0, speed_m_s: 0.0254309, curvature_1_m: 112.24, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -120.0, speed_m_s: 0.02364, curvature_1_m: 113.412, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -110.0, speed_m_s: 0.0211678, curvature_1_m: 80.7209, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0202324, curvature_1_m: 70.8887, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -90.0, speed_m_s: 0.0189594, curvature_1_m: 71.5968, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -80.0, speed_m_s: 0.0186501, curvature_1_m: 53.0917, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -70.0, speed_m_s: 0.017131, curvature_1_m: 52.6937, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -60.0, speed_m_s: 0.0155173, curvature_1_m: 51.2881, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0143297, curvature_1_m: 48.0037, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -40.0, speed_m_s: 0.013775, curvature_1_m: 41.9609, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -30.0, speed_m_s: 0.0134726, curvature_1_m: 34.788, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -20.0, speed_m_s: 0.0133118, curvature_1_m: 25.1647, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -10.0, speed_m_s: 0.0132049, curvature_1_m: 12.5394, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0131896, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 10.0, speed_m_s: 0.0132049, curvature_1_m: -12.5394, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 20.0, speed_m_s: 0.0133118, curvature_1_m: -25.1647, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 30.0, speed_m_s: 0.0134726, curvature_1_m: -34.788, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 40.0, speed_m_s: 0.013775, curvature_1_m: -41.9609, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0143297, curvature_1_m: -48.0037, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 60.0, speed_m_s: 0.0155173, curvature_1_m: -51.2881, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 70.0, speed_m_s: 0.017131, curvature_1_m: -52.6937, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 80.0, speed_m_s: 0.0186501, curvature_1_m: -53.0917, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 90.0, speed_m_s: 0.0189594, curvature_1_m: -71.5968, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0202324, curvature_1_m: -70.8887, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 110.0, speed_m_s: 0.0211678, curvature_1_m: -80.7209, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 120.0, speed_m_s: 0.02364, curvature_1_m: -113.412, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 130.0, speed_m_s: 0.0254309, curvature_1_m: -112.24, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 140.0, speed_m_s: 0.0270299, curvature_1_m: -110.902, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.028305, curvature_1_m: -109.465, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 160.0, speed_m_s: 0.0291285, curvature_1_m: -107.934, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 170.0, speed_m_s: 0.0293847, curvature_1_m: -106.274, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 180.0, speed_m_s: 0.028974, curvature_1_m: -104.437, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 190.0, speed_m_s: 0.0278157, curvature_1_m: -102.354, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0260306, curvature_1_m: -99.5437, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 210.0, speed_m_s: 0.0238606, curvature_1_m: -95.2724, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 220.0, speed_m_s: 0.0218364, curvature_1_m: -87.6644, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 230.0, speed_m_s: 0.0197195, curvature_1_m: -81.3777, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 240.0, speed_m_s: 0.0164881, curvature_1_m: -81.5305, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.0122469, curvature_1_m: -83.9842, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.0197914, curvature_1_m: 87.4629, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -240.0, speed_m_s: 0.022849, curvature_1_m: 87.0235, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -230.0, speed_m_s: 0.0248726, curvature_1_m: 93.7799, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -220.0, speed_m_s: 0.0270138, curvature_1_m: 100.57, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -210.0, speed_m_s: 0.0296148, curvature_1_m: 103.825, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.032006, curvature_1_m: 105.607, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -190.0, speed_m_s: 0.0336365, curvature_1_m: 107.053, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -180.0, speed_m_s: 0.0344388, curvature_1_m: 108.383, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -170.0, speed_m_s: 0.0344789, curvature_1_m: 109.618, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -160.0, speed_m_s: 0.0338422, curvature_1_m: 110.778, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0326379, curvature_1_m: 111.878, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -140.0, speed_m_s: 0.0309971, curvature_1_m: 112.913, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -130.0, speed_m_s: 0.0290615, curvature_1_m: 113.845, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -120.0, speed_m_s: 0.0269778, curvature_1_m: 114.554, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -110.0, speed_m_s: 0.0231587, curvature_1_m: 80.2132, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0221314, curvature_1_m: 69.3242, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -90.0, speed_m_s: 0.0210433, curvature_1_m: 69.2433, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -80.0, speed_m_s: 0.0204934, curvature_1_m: 50.1876, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -70.0, speed_m_s: 0.0194268, curvature_1_m: 49.9241, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -60.0, speed_m_s: 0.0179193, curvature_1_m: 48.2191, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.016464, curvature_1_m: 45.1613, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -40.0, speed_m_s: 0.0154115, curvature_1_m: 40.4688, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -30.0, speed_m_s: 0.0148002, curvature_1_m: 33.4894, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -20.0, speed_m_s: 0.0145787, curvature_1_m: 23.1758, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -10.0, speed_m_s: 0.0145194, curvature_1_m: 11.6646, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0145263, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 10.0, speed_m_s: 0.0145194, curvature_1_m: -11.6646, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 20.0, speed_m_s: 0.0145787, curvature_1_m: -23.1758, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 30.0, speed_m_s: 0.0148002, curvature_1_m: -33.4894, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 40.0, speed_m_s: 0.0154115, curvature_1_m: -40.4688, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.016464, curvature_1_m: -45.1613, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 60.0, speed_m_s: 0.0179193, curvature_1_m: -48.2191, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 70.0, speed_m_s: 0.0194268, curvature_1_m: -49.9241, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 80.0, speed_m_s: 0.0204934, curvature_1_m: -50.1876, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 90.0, speed_m_s: 0.0210433, curvature_1_m: -69.2433, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0221314, curvature_1_m: -69.3242, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 110.0, speed_m_s: 0.0231587, curvature_1_m: -80.2132, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 120.0, speed_m_s: 0.0269778, curvature_1_m: -114.554, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 130.0, speed_m_s: 0.0290615, curvature_1_m: -113.845, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 140.0, speed_m_s: 0.0309971, curvature_1_m: -112.913, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0326379, curvature_1_m: -111.878, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 160.0, speed_m_s: 0.0338422, curvature_1_m: -110.778, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 170.0, speed_m_s: 0.0344789, curvature_1_m: -109.618, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 180.0, speed_m_s: 0.0344388, curvature_1_m: -108.383, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 190.0, speed_m_s: 0.0336365, curvature_1_m: -107.053, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.032006, curvature_1_m: -105.607, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 210.0, speed_m_s: 0.0296148, curvature_1_m: -103.825, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 220.0, speed_m_s: 0.0270138, curvature_1_m: -100.57, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 230.0, speed_m_s: 0.0248726, curvature_1_m: -93.7799, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 240.0, speed_m_s: 0.022849, curvature_1_m: -87.0235, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.0197914, curvature_1_m: -87.4629, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0255849, curvature_1_m: 92.2437, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -240.0, speed_m_s: 0.0276678, curvature_1_m: 98.049, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -230.0, speed_m_s: 0.0300933, curvature_1_m: 103.593, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -220.0, speed_m_s: 0.0330523, curvature_1_m: 106.333, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -210.0, speed_m_s: 0.0359806, curvature_1_m: 107.685, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.038197, curvature_1_m: 108.698, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -190.0, speed_m_s: 0.0395253, curvature_1_m: 109.66, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -180.0, speed_m_s: 0.0399989, curvature_1_m: 110.586, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -170.0, speed_m_s: 0.0396857, curvature_1_m: 111.477, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -160.0, speed_m_s: 0.0386813, curvature_1_m: 112.332, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.037111, curvature_1_m: 113.14, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -140.0, speed_m_s: 0.0351216, curvature_1_m: 113.871, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -130.0, speed_m_s: 0.032868, curvature_1_m: 114.458, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -120.0, speed_m_s: 0.0285203, curvature_1_m: 101.23, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -110.0, speed_m_s: 0.0252843, curvature_1_m: 78.4635, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0240982, curvature_1_m: 66.8384, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -90.0, speed_m_s: 0.0231066, curvature_1_m: 65.9497, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -80.0, speed_m_s: 0.0224009, curvature_1_m: 46.4187, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -70.0, speed_m_s: 0.021389, curvature_1_m: 45.8896, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -60.0, speed_m_s: 0.0203779, curvature_1_m: 44.3063, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0192134, curvature_1_m: 41.104, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -40.0, speed_m_s: 0.0180076, curvature_1_m: 36.0159, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -30.0, speed_m_s: 0.0172328, curvature_1_m: 28.908, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -20.0, speed_m_s: 0.0167677, curvature_1_m: 20.2195, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -10.0, speed_m_s: 0.0165775, curvature_1_m: 10.3726, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0165474, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 10.0, speed_m_s: 0.0165775, curvature_1_m: -10.3726, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 20.0, speed_m_s: 0.0167677, curvature_1_m: -20.2195, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 30.0, speed_m_s: 0.0172328, curvature_1_m: -28.908, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 40.0, speed_m_s: 0.0180076, curvature_1_m: -36.0159, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0192134, curvature_1_m: -41.104, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 60.0, speed_m_s: 0.0203779, curvature_1_m: -44.3063, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 70.0, speed_m_s: 0.021389, curvature_1_m: -45.8896, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 80.0, speed_m_s: 0.0224009, curvature_1_m: -46.4187, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 90.0, speed_m_s: 0.0231066, curvature_1_m: -65.9497, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0240982, curvature_1_m: -66.8384, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 110.0, speed_m_s: 0.0252843, curvature_1_m: -78.4635, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 120.0, speed_m_s: 0.0285203, curvature_1_m: -101.23, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 130.0, speed_m_s: 0.032868, curvature_1_m: -114.458, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 140.0, speed_m_s: 0.0351216, curvature_1_m: -113.871, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.037111, curvature_1_m: -113.14, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 160.0, speed_m_s: 0.0386813, curvature_1_m: -112.332, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 170.0, speed_m_s: 0.0396857, curvature_1_m: -111.477, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 180.0, speed_m_s: 0.0399989, curvature_1_m: -110.586, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 190.0, speed_m_s: 0.0395253, curvature_1_m: -109.66, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.038197, curvature_1_m: -108.698, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 210.0, speed_m_s: 0.0359806, curvature_1_m: -107.685, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 220.0, speed_m_s: 0.0330523, curvature_1_m: -106.333, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 230.0, speed_m_s: 0.0300933, curvature_1_m: -103.593, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 240.0, speed_m_s: 0.0276678, curvature_1_m: -98.049, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0255849, curvature_1_m: -92.2437, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0305308, curvature_1_m: 99.8268, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -240.0, speed_m_s: 0.0330711, curvature_1_m: 104.985, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -230.0, speed_m_s: 0.0361827, curvature_1_m: 107.671, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -220.0, speed_m_s: 0.039518, curvature_1_m: 109.028, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -210.0, speed_m_s: 0.0424064, curvature_1_m: 109.769, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0443977, curvature_1_m: 110.447, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -190.0, speed_m_s: 0.0454513, curvature_1_m: 111.133, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -180.0, speed_m_s: 0.0456152, curvature_1_m: 111.819, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -170.0, speed_m_s: 0.0449662, curvature_1_m: 112.49, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -160.0, speed_m_s: 0.0436145, curvature_1_m: 113.129, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0417013, curvature_1_m: 113.706, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -140.0, speed_m_s: 0.0393875, curvature_1_m: 114.171, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -130.0, speed_m_s: 0.0368395, curvature_1_m: 114.435, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -120.0, speed_m_s: 0.0303161, curvature_1_m: 90.2699, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -110.0, speed_m_s: 0.0276304, curvature_1_m: 75.731, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0262218, curvature_1_m: 63.6305, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -90.0, speed_m_s: 0.0253172, curvature_1_m: 62.0823, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -80.0, speed_m_s: 0.0243856, curvature_1_m: 59.8754, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -70.0, speed_m_s: 0.0234486, curvature_1_m: 41.3126, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -60.0, speed_m_s: 0.0224652, curvature_1_m: 39.4535, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0216089, curvature_1_m: 36.1417, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -40.0, speed_m_s: 0.0209734, curvature_1_m: 30.9967, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -30.0, speed_m_s: 0.0203762, curvature_1_m: 24.7475, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -20.0, speed_m_s: 0.0199899, curvature_1_m: 17.0563, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -10.0, speed_m_s: 0.0198837, curvature_1_m: 8.64256, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0198953, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 10.0, speed_m_s: 0.0198837, curvature_1_m: -8.64256, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 20.0, speed_m_s: 0.0199899, curvature_1_m: -17.0563, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 30.0, speed_m_s: 0.0203762, curvature_1_m: -24.7475, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 40.0, speed_m_s: 0.0209734, curvature_1_m: -30.9967, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0216089, curvature_1_m: -36.1417, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 60.0, speed_m_s: 0.0224652, curvature_1_m: -39.4535, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 70.0, speed_m_s: 0.0234486, curvature_1_m: -41.3126, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 80.0, speed_m_s: 0.0243856, curvature_1_m: -59.8754, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 90.0, speed_m_s: 0.0253172, curvature_1_m: -62.0823, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0262218, curvature_1_m: -63.6305, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 110.0, speed_m_s: 0.0276304, curvature_1_m: -75.731, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 120.0, speed_m_s: 0.0303161, curvature_1_m: -90.2699, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 130.0, speed_m_s: 0.0368395, curvature_1_m: -114.435, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 140.0, speed_m_s: 0.0393875, curvature_1_m: -114.171, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0417013, curvature_1_m: -113.706, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 160.0, speed_m_s: 0.0436145, curvature_1_m: -113.129, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 170.0, speed_m_s: 0.0449662, curvature_1_m: -112.49, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 180.0, speed_m_s: 0.0456152, curvature_1_m: -111.819, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 190.0, speed_m_s: 0.0454513, curvature_1_m: -111.133, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0443977, curvature_1_m: -110.447, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 210.0, speed_m_s: 0.0424064, curvature_1_m: -109.769, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 220.0, speed_m_s: 0.039518, curvature_1_m: -109.028, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 230.0, speed_m_s: 0.0361827, curvature_1_m: -107.671, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 240.0, speed_m_s: 0.0330711, curvature_1_m: -104.985, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0305308, curvature_1_m: -99.8268, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0358365, curvature_1_m: 105.309, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -240.0, speed_m_s: 0.0389749, curvature_1_m: 108.12, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -230.0, speed_m_s: 0.0425068, curvature_1_m: 109.76, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -220.0, speed_m_s: 0.0460191, curvature_1_m: 110.484, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -210.0, speed_m_s: 0.0487932, curvature_1_m: 110.953, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0505744, curvature_1_m: 111.441, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -190.0, speed_m_s: 0.0513735, curvature_1_m: 111.958, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -180.0, speed_m_s: 0.0512486, curvature_1_m: 112.483, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -170.0, speed_m_s: 0.0502886, curvature_1_m: 112.992, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -160.0, speed_m_s: 0.0486176, curvature_1_m: 113.454, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0463909, curvature_1_m: 113.825, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -140.0, speed_m_s: 0.0437812, curvature_1_m: 114.037, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -130.0, speed_m_s: 0.0409655, curvature_1_m: 113.986, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -120.0, speed_m_s: 0.0351737, curvature_1_m: 98.6565, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -110.0, speed_m_s: 0.0303185, curvature_1_m: 72.4638, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0285921, curvature_1_m: 59.8527, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -90.0, speed_m_s: 0.0277889, curvature_1_m: 57.8108, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -80.0, speed_m_s: 0.027005, curvature_1_m: 54.9883, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -70.0, speed_m_s: 0.0257746, curvature_1_m: 36.226, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -60.0, speed_m_s: 0.0248397, curvature_1_m: 34.132, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0240955, curvature_1_m: 30.4758, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -40.0, speed_m_s: 0.0235506, curvature_1_m: 25.8122, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -30.0, speed_m_s: 0.0232869, curvature_1_m: 20.303, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -20.0, speed_m_s: 0.0232969, curvature_1_m: 13.9139, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -10.0, speed_m_s: 0.0234486, curvature_1_m: 7.03199, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.023531, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 10.0, speed_m_s: 0.0234486, curvature_1_m: -7.03199, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 20.0, speed_m_s: 0.0232969, curvature_1_m: -13.9139, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 30.0, speed_m_s: 0.0232869, curvature_1_m: -20.303, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 40.0, speed_m_s: 0.0235506, curvature_1_m: -25.8122, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0240955, curvature_1_m: -30.4758, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 60.0, speed_m_s: 0.0248397, curvature_1_m: -34.132, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 70.0, speed_m_s: 0.0257746, curvature_1_m: -36.226, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 80.0, speed_m_s: 0.027005, curvature_1_m: -54.9883, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 90.0, speed_m_s: 0.0277889, curvature_1_m: -57.8108, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0285921, curvature_1_m: -59.8527, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 110.0, speed_m_s: 0.0303185, curvature_1_m: -72.4638, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 120.0, speed_m_s: 0.0351737, curvature_1_m: -98.6565, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 130.0, speed_m_s: 0.0409655, curvature_1_m: -113.986, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 140.0, speed_m_s: 0.0437812, curvature_1_m: -114.037, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0463909, curvature_1_m: -113.825, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 160.0, speed_m_s: 0.0486176, curvature_1_m: -113.454, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 170.0, speed_m_s: 0.0502886, curvature_1_m: -112.992, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 180.0, speed_m_s: 0.0512486, curvature_1_m: -112.483, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 190.0, speed_m_s: 0.0513735, curvature_1_m: -111.958, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0505744, curvature_1_m: -111.441, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 210.0, speed_m_s: 0.0487932, curvature_1_m: -110.953, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 220.0, speed_m_s: 0.0460191, curvature_1_m: -110.484, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 230.0, speed_m_s: 0.0425068, curvature_1_m: -109.76, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 240.0, speed_m_s: 0.0389749, curvature_1_m: -108.12, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0358365, curvature_1_m: -105.309, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0414829, curvature_1_m: 107.851, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -240.0, speed_m_s: 0.0450225, curvature_1_m: 109.825, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -230.0, speed_m_s: 0.0488765, curvature_1_m: 110.878, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -220.0, speed_m_s: 0.0524498, curvature_1_m: 111.298, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -210.0, speed_m_s: 0.0550973, curvature_1_m: 111.623, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0566869, curvature_1_m: 111.992, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -190.0, speed_m_s: 0.0572542, curvature_1_m: 112.391, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -180.0, speed_m_s: 0.0568676, curvature_1_m: 112.793, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -170.0, speed_m_s: 0.0556276, curvature_1_m: 113.166, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -160.0, speed_m_s: 0.0536704, curvature_1_m: 113.467, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0511628, curvature_1_m: 113.64, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -140.0, speed_m_s: 0.0482886, curvature_1_m: 113.604, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -130.0, speed_m_s: 0.0452336, curvature_1_m: 113.24, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -120.0, speed_m_s: 0.0421967, curvature_1_m: 112.329, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -110.0, speed_m_s: 0.0334643, curvature_1_m: 69.1658, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0312786, curvature_1_m: 55.7554, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -90.0, speed_m_s: 0.030631, curvature_1_m: 53.3444, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -80.0, speed_m_s: 0.0300114, curvature_1_m: 50.1527, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -70.0, speed_m_s: 0.0294485, curvature_1_m: 46.078, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -60.0, speed_m_s: 0.027786, curvature_1_m: 28.136, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0271749, curvature_1_m: 24.6647, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -40.0, speed_m_s: 0.0267273, curvature_1_m: 20.8772, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -30.0, speed_m_s: 0.0265819, curvature_1_m: 16.1828, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -20.0, speed_m_s: 0.0266496, curvature_1_m: 10.9192, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -10.0, speed_m_s: 0.0267382, curvature_1_m: 5.46015, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0267429, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 10.0, speed_m_s: 0.0267382, curvature_1_m: -5.46015, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 20.0, speed_m_s: 0.0266496, curvature_1_m: -10.9192, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 30.0, speed_m_s: 0.0265819, curvature_1_m: -16.1828, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 40.0, speed_m_s: 0.0267273, curvature_1_m: -20.8772, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0271749, curvature_1_m: -24.6647, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 60.0, speed_m_s: 0.027786, curvature_1_m: -28.136, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 70.0, speed_m_s: 0.0294485, curvature_1_m: -46.078, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 80.0, speed_m_s: 0.0300114, curvature_1_m: -50.1527, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 90.0, speed_m_s: 0.030631, curvature_1_m: -53.3444, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0312786, curvature_1_m: -55.7554, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 110.0, speed_m_s: 0.0334643, curvature_1_m: -69.1658, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 120.0, speed_m_s: 0.0421967, curvature_1_m: -112.329, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 130.0, speed_m_s: 0.0452336, curvature_1_m: -113.24, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 140.0, speed_m_s: 0.0482886, curvature_1_m: -113.604, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0511628, curvature_1_m: -113.64, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 160.0, speed_m_s: 0.0536704, curvature_1_m: -113.467, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 170.0, speed_m_s: 0.0556276, curvature_1_m: -113.166, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 180.0, speed_m_s: 0.0568676, curvature_1_m: -112.793, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 190.0, speed_m_s: 0.0572542, curvature_1_m: -112.391, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0566869, curvature_1_m: -111.992, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 210.0, speed_m_s: 0.0550973, curvature_1_m: -111.623, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 220.0, speed_m_s: 0.0524498, curvature_1_m: -111.298, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 230.0, speed_m_s: 0.0488765, curvature_1_m: -110.878, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 240.0, speed_m_s: 0.0450225, curvature_1_m: -109.825, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0414829, curvature_1_m: -107.851, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0472148, curvature_1_m: 109.264, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -240.0, speed_m_s: 0.0510851, curvature_1_m: 110.766, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -230.0, speed_m_s: 0.0551713, curvature_1_m: 111.481, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -220.0, speed_m_s: 0.0587497, curvature_1_m: 111.747, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -210.0, speed_m_s: 0.0612789, curvature_1_m: 111.985, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0626992, curvature_1_m: 112.267, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -190.0, speed_m_s: 0.0630621, curvature_1_m: 112.573, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -180.0, speed_m_s: 0.0624462, curvature_1_m: 112.869, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -170.0, speed_m_s: 0.0609611, curvature_1_m: 113.116, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -160.0, speed_m_s: 0.0587533, curvature_1_m: 113.262, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0559998, curvature_1_m: 113.239, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -140.0, speed_m_s: 0.0528935, curvature_1_m: 112.955, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -130.0, speed_m_s: 0.0496297, curvature_1_m: 112.279, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -120.0, speed_m_s: 0.0464144, curvature_1_m: 110.991, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -110.0, speed_m_s: 0.0396067, curvature_1_m: 73.0845, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0364319, curvature_1_m: 62.8063, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -90.0, speed_m_s: 0.0337605, curvature_1_m: 49.148, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -80.0, speed_m_s: 0.0332864, curvature_1_m: 45.6088, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -70.0, speed_m_s: 0.0329589, curvature_1_m: 41.2027, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -60.0, speed_m_s: 0.0326922, curvature_1_m: 36.4167, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0325091, curvature_1_m: 31.3442, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -40.0, speed_m_s: 0.0304862, curvature_1_m: 16.286, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -30.0, speed_m_s: 0.0303236, curvature_1_m: 12.5665, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -20.0, speed_m_s: 0.0302248, curvature_1_m: 8.50702, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -10.0, speed_m_s: 0.0301291, curvature_1_m: 4.2794, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.030086, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 10.0, speed_m_s: 0.0301291, curvature_1_m: -4.2794, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 20.0, speed_m_s: 0.0302248, curvature_1_m: -8.50702, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 30.0, speed_m_s: 0.0303236, curvature_1_m: -12.5665, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 40.0, speed_m_s: 0.0304862, curvature_1_m: -16.286, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0325091, curvature_1_m: -31.3442, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 60.0, speed_m_s: 0.0326922, curvature_1_m: -36.4167, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 70.0, speed_m_s: 0.0329589, curvature_1_m: -41.2027, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 80.0, speed_m_s: 0.0332864, curvature_1_m: -45.6088, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 90.0, speed_m_s: 0.0337605, curvature_1_m: -49.148, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0364319, curvature_1_m: -62.8063, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 110.0, speed_m_s: 0.0396067, curvature_1_m: -73.0845, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 120.0, speed_m_s: 0.0464144, curvature_1_m: -110.991, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 130.0, speed_m_s: 0.0496297, curvature_1_m: -112.279, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 140.0, speed_m_s: 0.0528935, curvature_1_m: -112.955, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0559998, curvature_1_m: -113.239, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 160.0, speed_m_s: 0.0587533, curvature_1_m: -113.262, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 170.0, speed_m_s: 0.0609611, curvature_1_m: -113.116, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 180.0, speed_m_s: 0.0624462, curvature_1_m: -112.869, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 190.0, speed_m_s: 0.0630621, curvature_1_m: -112.573, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0626992, curvature_1_m: -112.267, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 210.0, speed_m_s: 0.0612789, curvature_1_m: -111.985, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 220.0, speed_m_s: 0.0587497, curvature_1_m: -111.747, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 230.0, speed_m_s: 0.0551713, curvature_1_m: -111.481, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 240.0, speed_m_s: 0.0510851, curvature_1_m: -110.766, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0472148, curvature_1_m: -109.264, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.052901, curvature_1_m: 110.103, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -240.0, speed_m_s: 0.0570574, curvature_1_m: 111.282, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -230.0, speed_m_s: 0.0613106, curvature_1_m: 111.796, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -220.0, speed_m_s: 0.0648762, curvature_1_m: 111.975, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -210.0, speed_m_s: 0.067305, curvature_1_m: 112.149, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0685822, curvature_1_m: 112.361, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -190.0, speed_m_s: 0.0687721, curvature_1_m: 112.584, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -180.0, speed_m_s: 0.0679614, curvature_1_m: 112.78, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -170.0, speed_m_s: 0.0662679, curvature_1_m: 112.902, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -160.0, speed_m_s: 0.0638464, curvature_1_m: 112.894, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0608824, curvature_1_m: 112.675, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -140.0, speed_m_s: 0.057578, curvature_1_m: 112.144, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -130.0, speed_m_s: 0.0541375, curvature_1_m: 111.158, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -120.0, speed_m_s: 0.050772, curvature_1_m: 109.5, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -110.0, speed_m_s: 0.0468417, curvature_1_m: 87.9477, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0417204, curvature_1_m: 58.5828, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -90.0, speed_m_s: 0.0413332, curvature_1_m: 54.5812, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -80.0, speed_m_s: 0.0369898, curvature_1_m: 41.1795, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -70.0, speed_m_s: 0.0368675, curvature_1_m: 36.8106, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -60.0, speed_m_s: 0.0367359, curvature_1_m: 32.2876, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.0367591, curvature_1_m: 27.3383, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -40.0, speed_m_s: 0.0369949, curvature_1_m: 21.8826, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -30.0, speed_m_s: 0.0372871, curvature_1_m: 16.448, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -20.0, speed_m_s: 0.0376105, curvature_1_m: 10.9547, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -10.0, speed_m_s: 0.033539, curvature_1_m: 3.39392, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.033496, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 10.0, speed_m_s: 0.033539, curvature_1_m: -3.39392, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 20.0, speed_m_s: 0.0376105, curvature_1_m: -10.9547, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 30.0, speed_m_s: 0.0372871, curvature_1_m: -16.448, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 40.0, speed_m_s: 0.0369949, curvature_1_m: -21.8826, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.0367591, curvature_1_m: -27.3383, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 60.0, speed_m_s: 0.0367359, curvature_1_m: -32.2876, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 70.0, speed_m_s: 0.0368675, curvature_1_m: -36.8106, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 80.0, speed_m_s: 0.0369898, curvature_1_m: -41.1795, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 90.0, speed_m_s: 0.0413332, curvature_1_m: -54.5812, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0417204, curvature_1_m: -58.5828, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 110.0, speed_m_s: 0.0468417, curvature_1_m: -87.9477, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 120.0, speed_m_s: 0.050772, curvature_1_m: -109.5, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 130.0, speed_m_s: 0.0541375, curvature_1_m: -111.158, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 140.0, speed_m_s: 0.057578, curvature_1_m: -112.144, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0608824, curvature_1_m: -112.675, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 160.0, speed_m_s: 0.0638464, curvature_1_m: -112.894, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 170.0, speed_m_s: 0.0662679, curvature_1_m: -112.902, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 180.0, speed_m_s: 0.0679614, curvature_1_m: -112.78, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 190.0, speed_m_s: 0.0687721, curvature_1_m: -112.584, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0685822, curvature_1_m: -112.361, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 210.0, speed_m_s: 0.067305, curvature_1_m: -112.149, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 220.0, speed_m_s: 0.0648762, curvature_1_m: -111.975, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 230.0, speed_m_s: 0.0613106, curvature_1_m: -111.796, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 240.0, speed_m_s: 0.0570574, curvature_1_m: -111.282, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.052901, curvature_1_m: -110.103, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.05844, curvature_1_m: 110.632, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -240.0, speed_m_s: 0.0628587, curvature_1_m: 111.552, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -230.0, speed_m_s: 0.0672408, curvature_1_m: 111.941, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -220.0, speed_m_s: 0.0707966, curvature_1_m: 112.06, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -210.0, speed_m_s: 0.0731485, curvature_1_m: 112.181, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0743117, curvature_1_m: 112.327, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -190.0, speed_m_s: 0.0743616, curvature_1_m: 112.469, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -180.0, speed_m_s: 0.0733916, curvature_1_m: 112.565, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -170.0, speed_m_s: 0.0715267, curvature_1_m: 112.565, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -160.0, speed_m_s: 0.0689284, curvature_1_m: 112.4, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0657899, curvature_1_m: 111.984, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -140.0, speed_m_s: 0.0623232, curvature_1_m: 111.204, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -130.0, speed_m_s: 0.0587395, curvature_1_m: 109.91, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -120.0, speed_m_s: 0.0552553, curvature_1_m: 107.89, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -110.0, speed_m_s: 0.0521236, curvature_1_m: 104.796, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0499173, curvature_1_m: 61.749, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -90.0, speed_m_s: 0.0472612, curvature_1_m: 50.3991, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -80.0, speed_m_s: 0.0472866, curvature_1_m: 45.5168, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -70.0, speed_m_s: 0.0411471, curvature_1_m: 33.0374, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -60.0, speed_m_s: 0.0412474, curvature_1_m: 28.6597, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.0415262, curvature_1_m: 23.8771, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -40.0, speed_m_s: 0.0418733, curvature_1_m: 19.1095, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -30.0, speed_m_s: 0.0422255, curvature_1_m: 14.457, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -20.0, speed_m_s: 0.0426242, curvature_1_m: 9.70564, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -10.0, speed_m_s: 0.0429227, curvature_1_m: 4.90535, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.0430307, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 10.0, speed_m_s: 0.0429227, curvature_1_m: -4.90535, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 20.0, speed_m_s: 0.0426242, curvature_1_m: -9.70564, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 30.0, speed_m_s: 0.0422255, curvature_1_m: -14.457, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 40.0, speed_m_s: 0.0418733, curvature_1_m: -19.1095, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.0415262, curvature_1_m: -23.8771, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 60.0, speed_m_s: 0.0412474, curvature_1_m: -28.6597, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 70.0, speed_m_s: 0.0411471, curvature_1_m: -33.0374, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 80.0, speed_m_s: 0.0472866, curvature_1_m: -45.5168, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 90.0, speed_m_s: 0.0472612, curvature_1_m: -50.3991, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0499173, curvature_1_m: -61.749, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 110.0, speed_m_s: 0.0521236, curvature_1_m: -104.796, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 120.0, speed_m_s: 0.0552553, curvature_1_m: -107.89, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 130.0, speed_m_s: 0.0587395, curvature_1_m: -109.91, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 140.0, speed_m_s: 0.0623232, curvature_1_m: -111.204, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0657899, curvature_1_m: -111.984, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 160.0, speed_m_s: 0.0689284, curvature_1_m: -112.4, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 170.0, speed_m_s: 0.0715267, curvature_1_m: -112.565, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 180.0, speed_m_s: 0.0733916, curvature_1_m: -112.565, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 190.0, speed_m_s: 0.0743616, curvature_1_m: -112.469, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0743117, curvature_1_m: -112.327, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 210.0, speed_m_s: 0.0731485, curvature_1_m: -112.181, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 220.0, speed_m_s: 0.0707966, curvature_1_m: -112.06, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 230.0, speed_m_s: 0.0672408, curvature_1_m: -111.941, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 240.0, speed_m_s: 0.0628587, curvature_1_m: -111.552, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.05844, curvature_1_m: -110.632, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0637629, curvature_1_m: 110.98, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -240.0, speed_m_s: 0.0684324, curvature_1_m: 111.674, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -230.0, speed_m_s: 0.072925, curvature_1_m: 111.976, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -220.0, speed_m_s: 0.0764855, curvature_1_m: 112.046, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -210.0, speed_m_s: 0.0787868, curvature_1_m: 112.114, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0798667, curvature_1_m: 112.195, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -190.0, speed_m_s: 0.0798099, curvature_1_m: 112.256, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -180.0, speed_m_s: 0.078716, curvature_1_m: 112.252, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -170.0, speed_m_s: 0.0767155, curvature_1_m: 112.125, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -160.0, speed_m_s: 0.0739771, curvature_1_m: 111.802, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0707013, curvature_1_m: 111.187, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -140.0, speed_m_s: 0.0671078, curvature_1_m: 110.158, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -130.0, speed_m_s: 0.0634178, curvature_1_m: 108.557, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -120.0, speed_m_s: 0.05985, curvature_1_m: 106.178, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -110.0, speed_m_s: 0.0566526, curvature_1_m: 102.715, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0540506, curvature_1_m: 97.8176, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -90.0, speed_m_s: 0.0560803, curvature_1_m: 53.4151, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -80.0, speed_m_s: 0.0537809, curvature_1_m: 41.9479, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -70.0, speed_m_s: 0.0540271, curvature_1_m: 37.0637, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -60.0, speed_m_s: 0.0468156, curvature_1_m: 25.3239, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.0473661, curvature_1_m: 20.9826, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -40.0, speed_m_s: 0.0477441, curvature_1_m: 17.0391, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -30.0, speed_m_s: 0.0481671, curvature_1_m: 12.9235, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -20.0, speed_m_s: 0.0485807, curvature_1_m: 8.69595, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -10.0, speed_m_s: 0.0488347, curvature_1_m: 4.38058, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.0489368, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 10.0, speed_m_s: 0.0488347, curvature_1_m: -4.38058, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 20.0, speed_m_s: 0.0485807, curvature_1_m: -8.69595, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 30.0, speed_m_s: 0.0481671, curvature_1_m: -12.9235, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 40.0, speed_m_s: 0.0477441, curvature_1_m: -17.0391, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.0473661, curvature_1_m: -20.9826, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 60.0, speed_m_s: 0.0468156, curvature_1_m: -25.3239, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 70.0, speed_m_s: 0.0540271, curvature_1_m: -37.0637, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 80.0, speed_m_s: 0.0537809, curvature_1_m: -41.9479, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 90.0, speed_m_s: 0.0560803, curvature_1_m: -53.4151, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0540506, curvature_1_m: -97.8176, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 110.0, speed_m_s: 0.0566526, curvature_1_m: -102.715, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 120.0, speed_m_s: 0.05985, curvature_1_m: -106.178, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 130.0, speed_m_s: 0.0634178, curvature_1_m: -108.557, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 140.0, speed_m_s: 0.0671078, curvature_1_m: -110.158, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0707013, curvature_1_m: -111.187, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 160.0, speed_m_s: 0.0739771, curvature_1_m: -111.802, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 170.0, speed_m_s: 0.0767155, curvature_1_m: -112.125, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 180.0, speed_m_s: 0.078716, curvature_1_m: -112.252, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 190.0, speed_m_s: 0.0798099, curvature_1_m: -112.256, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0798667, curvature_1_m: -112.195, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 210.0, speed_m_s: 0.0787868, curvature_1_m: -112.114, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 220.0, speed_m_s: 0.0764855, curvature_1_m: -112.046, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 230.0, speed_m_s: 0.072925, curvature_1_m: -111.976, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 240.0, speed_m_s: 0.0684324, curvature_1_m: -111.674, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0637629, curvature_1_m: -110.98, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0688431, curvature_1_m: 111.188, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -240.0, speed_m_s: 0.0737428, curvature_1_m: 111.694, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -230.0, speed_m_s: 0.0783366, curvature_1_m: 111.932, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -220.0, speed_m_s: 0.081922, curvature_1_m: 111.957, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -210.0, speed_m_s: 0.0842006, curvature_1_m: 111.971, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.085228, curvature_1_m: 111.985, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -190.0, speed_m_s: 0.0850966, curvature_1_m: 111.962, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -180.0, speed_m_s: 0.0839131, curvature_1_m: 111.854, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -170.0, speed_m_s: 0.0818126, curvature_1_m: 111.598, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -160.0, speed_m_s: 0.0789699, curvature_1_m: 111.114, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0755943, curvature_1_m: 110.297, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -140.0, speed_m_s: 0.0719129, curvature_1_m: 109.016, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -130.0, speed_m_s: 0.0681545, curvature_1_m: 107.109, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -120.0, speed_m_s: 0.0645425, curvature_1_m: 104.377, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -110.0, speed_m_s: 0.0613165, curvature_1_m: 100.548, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.0587161, curvature_1_m: 95.3119, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -90.0, speed_m_s: 0.0568461, curvature_1_m: 88.5223, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -80.0, speed_m_s: 0.0622768, curvature_1_m: 46.8097, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -70.0, speed_m_s: 0.0612607, curvature_1_m: 34.1272, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -60.0, speed_m_s: 0.0619979, curvature_1_m: 28.9649, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.0629073, curvature_1_m: 23.7663, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -40.0, speed_m_s: 0.0539669, curvature_1_m: 15.3394, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -30.0, speed_m_s: 0.0544118, curvature_1_m: 11.6336, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -20.0, speed_m_s: 0.0547408, curvature_1_m: 7.82666, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -10.0, speed_m_s: 0.0550204, curvature_1_m: 3.92752, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.055115, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 10.0, speed_m_s: 0.0550204, curvature_1_m: -3.92752, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 20.0, speed_m_s: 0.0547408, curvature_1_m: -7.82666, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 30.0, speed_m_s: 0.0544118, curvature_1_m: -11.6336, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 40.0, speed_m_s: 0.0539669, curvature_1_m: -15.3394, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.0629073, curvature_1_m: -23.7663, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 60.0, speed_m_s: 0.0619979, curvature_1_m: -28.9649, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 70.0, speed_m_s: 0.0612607, curvature_1_m: -34.1272, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 80.0, speed_m_s: 0.0622768, curvature_1_m: -46.8097, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 90.0, speed_m_s: 0.0568461, curvature_1_m: -88.5223, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.0587161, curvature_1_m: -95.3119, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 110.0, speed_m_s: 0.0613165, curvature_1_m: -100.548, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 120.0, speed_m_s: 0.0645425, curvature_1_m: -104.377, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 130.0, speed_m_s: 0.0681545, curvature_1_m: -107.109, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 140.0, speed_m_s: 0.0719129, curvature_1_m: -109.016, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0755943, curvature_1_m: -110.297, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 160.0, speed_m_s: 0.0789699, curvature_1_m: -111.114, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 170.0, speed_m_s: 0.0818126, curvature_1_m: -111.598, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 180.0, speed_m_s: 0.0839131, curvature_1_m: -111.854, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 190.0, speed_m_s: 0.0850966, curvature_1_m: -111.962, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.085228, curvature_1_m: -111.985, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 210.0, speed_m_s: 0.0842006, curvature_1_m: -111.971, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 220.0, speed_m_s: 0.081922, curvature_1_m: -111.957, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 230.0, speed_m_s: 0.0783366, curvature_1_m: -111.932, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 240.0, speed_m_s: 0.0737428, curvature_1_m: -111.694, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0688431, curvature_1_m: -111.188, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0736809, curvature_1_m: 111.26, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -240.0, speed_m_s: 0.0787681, curvature_1_m: 111.634, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -230.0, speed_m_s: 0.0834558, curvature_1_m: 111.828, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -220.0, speed_m_s: 0.0870878, curvature_1_m: 111.808, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -210.0, speed_m_s: 0.0893726, curvature_1_m: 111.764, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0903767, curvature_1_m: 111.707, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -190.0, speed_m_s: 0.0902023, curvature_1_m: 111.597, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -180.0, speed_m_s: 0.0889614, curvature_1_m: 111.381, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -170.0, speed_m_s: 0.0867957, curvature_1_m: 110.993, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -160.0, speed_m_s: 0.0838863, curvature_1_m: 110.343, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0804489, curvature_1_m: 109.319, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -140.0, speed_m_s: 0.0767187, curvature_1_m: 107.784, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -130.0, speed_m_s: 0.0729325, curvature_1_m: 105.573, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -120.0, speed_m_s: 0.0693184, curvature_1_m: 102.489, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -110.0, speed_m_s: 0.0661078, curvature_1_m: 98.3002, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.0635444, curvature_1_m: 92.7355, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -90.0, speed_m_s: 0.0617711, curvature_1_m: 85.6565, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -80.0, speed_m_s: 0.0608286, curvature_1_m: 77.132, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -70.0, speed_m_s: 0.0607434, curvature_1_m: 67.3729, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -60.0, speed_m_s: 0.0701818, curvature_1_m: 33.2924, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.0707041, curvature_1_m: 22.0158, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -40.0, speed_m_s: 0.071701, curvature_1_m: 17.5052, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -30.0, speed_m_s: 0.0726456, curvature_1_m: 13.0468, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -20.0, speed_m_s: 0.0734904, curvature_1_m: 8.64392, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -10.0, speed_m_s: 0.0741724, curvature_1_m: 4.30861, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.0744411, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 10.0, speed_m_s: 0.0741724, curvature_1_m: -4.30861, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 20.0, speed_m_s: 0.0734904, curvature_1_m: -8.64392, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 30.0, speed_m_s: 0.0726456, curvature_1_m: -13.0468, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 40.0, speed_m_s: 0.071701, curvature_1_m: -17.5052, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.0707041, curvature_1_m: -22.0158, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 60.0, speed_m_s: 0.0701818, curvature_1_m: -33.2924, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 70.0, speed_m_s: 0.0607434, curvature_1_m: -67.3729, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 80.0, speed_m_s: 0.0608286, curvature_1_m: -77.132, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 90.0, speed_m_s: 0.0617711, curvature_1_m: -85.6565, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.0635444, curvature_1_m: -92.7355, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 110.0, speed_m_s: 0.0661078, curvature_1_m: -98.3002, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 120.0, speed_m_s: 0.0693184, curvature_1_m: -102.489, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 130.0, speed_m_s: 0.0729325, curvature_1_m: -105.573, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 140.0, speed_m_s: 0.0767187, curvature_1_m: -107.784, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0804489, curvature_1_m: -109.319, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 160.0, speed_m_s: 0.0838863, curvature_1_m: -110.343, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 170.0, speed_m_s: 0.0867957, curvature_1_m: -110.993, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 180.0, speed_m_s: 0.0889614, curvature_1_m: -111.381, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 190.0, speed_m_s: 0.0902023, curvature_1_m: -111.597, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0903767, curvature_1_m: -111.707, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 210.0, speed_m_s: 0.0893726, curvature_1_m: -111.764, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 220.0, speed_m_s: 0.0870878, curvature_1_m: -111.808, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 230.0, speed_m_s: 0.0834558, curvature_1_m: -111.828, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 240.0, speed_m_s: 0.0787681, curvature_1_m: -111.634, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0736809, curvature_1_m: -111.26, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0782686, curvature_1_m: 111.211, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -240.0, speed_m_s: 0.0834945, curvature_1_m: 111.506, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -230.0, speed_m_s: 0.0882656, curvature_1_m: 111.672, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -220.0, speed_m_s: 0.0919659, curvature_1_m: 111.605, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -210.0, speed_m_s: 0.094285, curvature_1_m: 111.5, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0952952, curvature_1_m: 111.367, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -190.0, speed_m_s: 0.095107, curvature_1_m: 111.165, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -180.0, speed_m_s: 0.0938398, curvature_1_m: 110.838, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -170.0, speed_m_s: 0.0916425, curvature_1_m: 110.312, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -160.0, speed_m_s: 0.0887029, curvature_1_m: 109.49, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0852439, curvature_1_m: 108.255, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -140.0, speed_m_s: 0.0815064, curvature_1_m: 106.464, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -130.0, speed_m_s: 0.0777368, curvature_1_m: 103.945, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -120.0, speed_m_s: 0.0741649, curvature_1_m: 100.516, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -110.0, speed_m_s: 0.0710191, curvature_1_m: 95.9673, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.0685365, curvature_1_m: 90.0818, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -90.0, speed_m_s: 0.0668958, curvature_1_m: 82.7355, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -80.0, speed_m_s: 0.0661629, curvature_1_m: 74.0057, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -70.0, speed_m_s: 0.0663701, curvature_1_m: 64.1225, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -60.0, speed_m_s: 0.0675631, curvature_1_m: 53.3759, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.068993, curvature_1_m: 43.3785, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -40.0, speed_m_s: 0.080278, curvature_1_m: 22.0359, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -30.0, speed_m_s: 0.0812728, curvature_1_m: 15.1515, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -20.0, speed_m_s: 0.0818923, curvature_1_m: 9.05907, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -10.0, speed_m_s: 0.0822669, curvature_1_m: 4.07264, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.0824956, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 10.0, speed_m_s: 0.0822669, curvature_1_m: -4.07264, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 20.0, speed_m_s: 0.0818923, curvature_1_m: -9.05907, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 30.0, speed_m_s: 0.0812728, curvature_1_m: -15.1515, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 40.0, speed_m_s: 0.080278, curvature_1_m: -22.0359, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.068993, curvature_1_m: -43.3785, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 60.0, speed_m_s: 0.0675631, curvature_1_m: -53.3759, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 70.0, speed_m_s: 0.0663701, curvature_1_m: -64.1225, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 80.0, speed_m_s: 0.0661629, curvature_1_m: -74.0057, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 90.0, speed_m_s: 0.0668958, curvature_1_m: -82.7355, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.0685365, curvature_1_m: -90.0818, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 110.0, speed_m_s: 0.0710191, curvature_1_m: -95.9673, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 120.0, speed_m_s: 0.0741649, curvature_1_m: -100.516, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 130.0, speed_m_s: 0.0777368, curvature_1_m: -103.945, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 140.0, speed_m_s: 0.0815064, curvature_1_m: -106.464, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0852439, curvature_1_m: -108.255, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 160.0, speed_m_s: 0.0887029, curvature_1_m: -109.49, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 170.0, speed_m_s: 0.0916425, curvature_1_m: -110.312, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 180.0, speed_m_s: 0.0938398, curvature_1_m: -110.838, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 190.0, speed_m_s: 0.095107, curvature_1_m: -111.165, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0952952, curvature_1_m: -111.367, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 210.0, speed_m_s: 0.094285, curvature_1_m: -111.5, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 220.0, speed_m_s: 0.0919659, curvature_1_m: -111.605, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 230.0, speed_m_s: 0.0882656, curvature_1_m: -111.672, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 240.0, speed_m_s: 0.0834945, curvature_1_m: -111.506, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0782686, curvature_1_m: -111.211, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 7.99549, speed_m_s: 0.000925828}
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
    - [95.7417436061311, 95.7417436061311, 93.20116279479342, 62.18074081068235, 62.18074081068235, 62.18074081068235, 62.18074081068235,
      62.18074081068235, 62.18074081068235, 62.18074081068235, 62.18074081068235, 62.18074081068235, 62.18074081068235, 62.18074081068235,
      62.18074081068235, 62.18074081068235, 62.18074081068235, 62.18074081068235, 41.388078003162946, 39.50811878295352, 39.34158381729311,
      39.34158381729311, 39.34158381729311, 37.90732482020105, 23.140157036856003, -3.873878995364066e-10, -23.140157035461414,
      -37.90732482371649, -39.34158381118537, -39.34158381118537, -39.34158381118537, -39.508118826090765, -41.38807815255953,
      -62.18073844166403, -62.18073844166403, -62.18073844166403, -62.18073844166403, -62.18073844166403, -62.18073844166403,
      -62.18073844166403, -62.18073844166403, -62.18073844166403, -62.18073844166403, -62.18073844166403, -62.18073844166403,
      -62.18073844166403, -62.18073844166403, -62.18073844166403, -93.20116329476616, -95.7417436268295, -95.7417436268295]
    - [68.72616946584307, 68.72616946584307, 68.72616946584307, 68.72616946584307, 68.72616946584307, 68.72616946584307, 68.72616946584307,
      68.72616946584307, 68.72616946584307, 68.72616946584307, 68.72616946584307, 68.72616946584307, 68.72616946584307, 68.72616946584307,
      68.72616946584307, 68.72616946584307, 68.72616946584307, 68.72616946584307, 45.64273825002135, 39.421739905607126, 39.421739905607126,
      39.421739905607126, 39.421739905607126, 35.13429176592828, 6.1792401558617875, 8.307310395139211e-11, -6.179240155539574,
      -35.1342917668096, -39.42173991422655, -39.42173991422655, -39.42173991422655, -39.42173991422655, -45.64273822869603,
      -68.72616899960343, -68.72616899960343, -68.72616899960343, -68.72616899960343, -68.72616899960343, -68.72616899960343,
      -68.72616899960343, -68.72616899960343, -68.72616899960343, -68.72616899960343, -68.72616899960343, -68.72616899960343,
      -68.72616899960343, -68.72616899960343, -68.72616899960343, -68.72616899960343, -68.72616899960343, -68.72616899960343]
    - [74.56790031202202, 74.56790031202202, 74.56790031202202, 74.56790031202202, 74.56790031202202, 74.56790031202202, 74.56790031202202,
      74.56790031202202, 74.56790031202202, 74.56790031202202, 74.56790031202202, 74.56790031202202, 74.56790031202202, 74.56790031202202,
      74.56790031202202, 74.56790031202202, 74.56790031202202, 73.38747694681467, 45.887702463190664, 42.84365809853659, 40.97880251373481,
      36.85828983595177, 35.561498239160315, 34.37019923382508, 7.722443639154786, -6.826539333815163e-11, -7.722443639437863,
      -34.37019923249348, -35.56149823544819, -36.85828983033634, -40.9788025087801, -42.84365809066503, -45.88770254605304,
      -73.38747732320329, -74.56790045403721, -74.56790045403721, -74.56790045403721, -74.56790045403721, -74.56790045403721,
      -74.56790045403721, -74.56790045403721, -74.56790045403721, -74.56790045403721, -74.56790045403721, -74.56790045403721,
      -74.56790045403721, -74.56790045403721, -74.56790045403721, -74.56790045403721, -74.56790045403721, -74.56790045403721]
    - [87.86887802718415, 87.86887802718415, 87.86887802718415, 87.86887802718415, 87.86887802718415, 87.86887802718415, 87.86887802718415,
      87.86887802718415, 87.86887802718415, 87.86887802718415, 87.86887802718415, 87.86887802718415, 87.86887802718415, 87.86887802718415,
      87.86887802718415, 87.77408019622436, 76.13908040205324, 54.97083461178849, 50.42162617974512, 50.42162617974512, 46.84983728880502,
      37.8535899230014, 33.75982687448778, 26.14652333117118, 16.266560040882908, 6.939870900168899e-11, -16.266560040878893,
      -26.14652333171388, -33.75982687599699, -37.85358992337916, -46.84983729788061, -50.42162616125002, -50.42162616125002,
      -54.970834626554094, -76.13908026389271, -87.77408018533677, -87.86887811496251, -87.86887811496251, -87.86887811496251,
      -87.86887811496251, -87.86887811496251, -87.86887811496251, -87.86887811496251, -87.86887811496251, -87.86887811496251,
      -87.86887811496251, -87.86887811496251, -87.86887811496251, -87.86887811496251, -87.86887811496251, -87.86887811496251]
    - [99.79507527501725, 99.79507527501725, 99.79507527501725, 99.79507527501725, 99.79507527501725, 99.79507527501725, 99.79507527501725,
      99.79507527501725, 99.79507527501725, 99.79507527501725, 99.79507527501725, 99.79507527501725, 99.79507527501725, 99.79507527501725,
      99.79507527501725, 73.00209969779979, 73.00209969779979, 55.844427243084866, 54.416156859608165, 54.416156859608165,
      48.923389100830775, 44.12804657888516, 39.42036475865315, 24.509077980250616, 11.548144168972193, -3.3580249692022335e-11,
      -11.548144168953407, -24.509077979900205, -39.420364758560844, -44.12804657721009, -48.92338909973219, -54.416156866834825,
      -54.416156866834825, -55.84442723155992, -73.0020996742334, -73.0020996742334, -99.79507534832294, -99.79507534832294,
      -99.79507534832294, -99.79507534832294, -99.79507534832294, -99.79507534832294, -99.79507534832294, -99.79507534832294,
      -99.79507534832294, -99.79507534832294, -99.79507534832294, -99.79507534832294, -99.79507534832294, -99.79507534832294,
      -99.79507534832294]
    - [106.3235894124561, 106.3235894124561, 106.3235894124561, 106.3235894124561, 106.3235894124561, 106.3235894124561, 106.3235894124561,
      106.3235894124561, 106.3235894124561, 106.3235894124561, 106.3235894124561, 106.3235894124561, 106.3235894124561, 106.3235894124561,
      94.10626393303762, 68.44388940311106, 68.44388940311106, 51.437190636241, 50.822264650094795, 50.822264650094795, 48.8991843518253,
      43.138724421618036, 36.02493278415882, 27.01154901701267, 13.601482100009434, 1.6825651982799172e-11, -13.601482100054035,
      -27.01154901709095, -36.024932784287664, -43.13872442258772, -48.89918435118135, -50.82226464793787, -50.82226464793787,
      -51.43719064072302, -68.44388941620036, -68.44388941620036, -94.10626400265087, -106.3235894156793, -106.3235894156793,
      -106.3235894156793, -106.3235894156793, -106.3235894156793, -106.3235894156793, -106.3235894156793, -106.3235894156793,
      -106.3235894156793, -106.3235894156793, -106.3235894156793, -106.3235894156793, -106.3235894156793, -106.3235894156793]
    - [109.63160009783643, 109.63160009783643, 109.63160009783643, 109.63160009783643, 109.63160009783643, 109.63160009783643,
      109.63160009783643, 109.63160009783643, 109.63160009783643, 109.63160009783643, 109.63160009783643, 109.63160009783643,
      109.63160009783643, 109.63160009783643, 91.34308079607801, 67.99996451160558, 67.99996451160558, 51.7727708689245, 46.14509550494278,
      46.14509550494278, 43.46971176040477, 39.051323439086445, 32.32444585838725, 21.876567710637794, 10.992652188543836,
      -1.8189894035458565e-12, -10.992652188524893, -21.876567710635904, -32.324445858223804, -39.05132343879129, -43.46971176086194,
      -46.14509550552958, -46.14509550552958, -51.772770866462864, -67.99996450499643, -67.99996450499643, -91.34308080322802,
      -109.6316000933765, -109.6316000933765, -109.6316000933765, -109.6316000933765, -109.6316000933765, -109.6316000933765,
      -109.6316000933765, -109.6316000933765, -109.6316000933765, -109.6316000933765, -109.6316000933765, -109.6316000933765,
      -109.6316000933765, -109.6316000933765]
    - [110.84838795975354, 110.84838795975354, 110.84838795975354, 110.84838795975354, 110.84838795975354, 110.84838795975354,
      110.84838795975354, 110.84838795975354, 110.84838795975354, 110.84838795975354, 110.84838795975354, 110.84838795975354,
      110.84838795975354, 110.84838795975354, 82.4484905628533, 64.02779718154426, 64.02779718154426, 64.02779718154426, 41.45720134303751,
      40.29154015542367, 39.704974749573005, 32.37782121373911, 26.092930287153244, 18.34677430616236, 9.47609590625622, -2.2453150450019166e-12,
      -9.476095906256134, -18.34677430616761, -26.092930287248414, -32.377821213774055, -39.70497474943686, -40.2915401551642,
      -41.457201342969284, -64.02779718281505, -64.02779718281505, -64.02779718281505, -82.44849055821632, -110.8483879607146,
      -110.8483879607146, -110.8483879607146, -110.8483879607146, -110.8483879607146, -110.8483879607146, -110.8483879607146,
      -110.8483879607146, -110.8483879607146, -110.8483879607146, -110.8483879607146, -110.8483879607146, -110.8483879607146,
      -110.8483879607146]
    - [112.14762604488716, 112.14762604488716, 112.14762604488716, 112.14762604488716, 112.14762604488716, 112.14762604488716,
      112.14762604488716, 112.14762604488716, 112.14762604488716, 112.14762604488716, 112.14762604488716, 112.14762604488716,
      112.14762604488716, 112.14762604488716, 83.16229708248447, 58.971446066907674, 58.971446066907674, 58.971446066907674,
      43.58722329094476, 31.469498465138543, 31.167937171706456, 27.53250576810683, 21.856618651873816, 14.652656315849669,
      7.232322783862934, 1.2008172234345693e-12, -7.232322783864859, -14.6526563158395, -21.856618651841934, -27.53250576810685,
      -31.167937171756563, -31.46949846520728, -43.58722329091749, -58.97144606679112, -58.97144606679112, -58.97144606679112,
      -83.16229708340559, -112.14762604475976, -112.14762604475976, -112.14762604475976, -112.14762604475976, -112.14762604475976,
      -112.14762604475976, -112.14762604475976, -112.14762604475976, -112.14762604475976, -112.14762604475976, -112.14762604475976,
      -112.14762604475976, -112.14762604475976, -112.14762604475976]
    - [112.48116758504848, 112.48116758504848, 112.48116758504848, 112.48116758504848, 112.48116758504848, 112.48116758504848,
      112.48116758504848, 112.48116758504848, 112.48116758504848, 112.48116758504848, 112.48116758504848, 112.48116758504848,
      112.48116758504848, 112.48116758504848, 86.2049657620621, 52.41827818304973, 52.41827818304973, 51.26552017030378, 51.26552017030378,
      32.163078657756586, 23.075228991627085, 18.810527052244666, 15.38665854269074, 10.369392360961015, 5.699182945562157,
      4.973799150320701e-13, -5.699182945561745, -10.369392360965946, -15.386658542699294, -18.810527052239024, -23.075228991608512,
      -32.16307865777817, -51.26552017032313, -51.26552017032313, -52.418278182998385, -52.418278182998385, -86.20496576277438,
      -112.48116758505958, -112.48116758505958, -112.48116758505958, -112.48116758505958, -112.48116758505958, -112.48116758505958,
      -112.48116758505958, -112.48116758505958, -112.48116758505958, -112.48116758505958, -112.48116758505958, -112.48116758505958,
      -112.48116758505958, -112.48116758505958]
    - [112.35185330914567, 112.35185330914567, 112.35185330914567, 112.35185330914567, 112.35185330914567, 112.35185330914567,
      112.35185330914567, 112.35185330914567, 112.35185330914567, 112.35185330914567, 112.35185330914567, 112.35185330914567,
      112.35185330914567, 112.35185330914567, 99.81469821042667, 58.852069774310586, 52.44548420155078, 43.145297657021594,
      40.702115466935034, 39.97613488922897, 36.6427652692567, 18.091124886484593, 11.610805854218256, 9.049125863940219,
      3.007334265089341, -6.110667527536862e-13, -3.00733426509008, -9.049125863938542, -11.61080585421773, -18.091124886487876,
      -36.64276526925172, -39.97613488922527, -40.70211546692321, -43.145297657023185, -52.44548420158941, -58.852069774344415,
      -99.81469821051138, -112.35185330914902, -112.35185330914902, -112.35185330914902, -112.35185330914902, -112.35185330914902,
      -112.35185330914902, -112.35185330914902, -112.35185330914902, -112.35185330914902, -112.35185330914902, -112.35185330914902,
      -112.35185330914902, -112.35185330914902, -112.35185330914902]
    - [112.08244681725485, 112.08244681725485, 112.08244681725485, 112.08244681725485, 112.08244681725485, 112.08244681725485,
      112.08244681725485, 112.08244681725485, 112.08244681725485, 112.08244681725485, 112.08244681725485, 112.08244681725485,
      111.59154211674924, 111.59154211674924, 111.59154211674924, 67.95373237015751, 46.28800574229517, 46.28800574229517,
      34.46935308240249, 29.728251520081983, 26.926308717406997, 24.008931479063975, 19.474804733030254, 13.04727394240981,
      3.520226855085461, 2.2737367544323206e-13, -3.5202268550856814, -13.04727394241057, -19.47480473303, -24.008931479063293,
      -26.926308717408773, -29.728251520085166, -34.469353082404126, -46.28800574229447, -46.28800574229447, -67.95373237010551,
      -111.59154211673113, -111.59154211673113, -111.59154211673113, -112.08244681725178, -112.08244681725178, -112.08244681725178,
      -112.08244681725178, -112.08244681725178, -112.08244681725178, -112.08244681725178, -112.08244681725178, -112.08244681725178,
      -112.08244681725178, -112.08244681725178, -112.08244681725178]
    - [112.03942610900572, 112.03942610900572, 112.03942610900572, 112.03942610900572, 112.03942610900572, 112.03942610900572,
      112.03942610900572, 112.03942610900572, 112.03942610900572, 112.03942610900572, 112.03942610900572, 111.71482259077388,
      109.80828352847355, 107.48841964049633, 107.48841964049633, 97.82332094464216, 57.04058008538277, 42.914372584346, 38.12099017526255,
      27.239832733106837, 20.391508157842694, 17.146389856644248, 13.026752095216075, 8.774702782213552, 5.515664468395322,
      -1.4210854715202004e-14, -5.515664468395016, -8.774702782213268, -13.026752095215521, -17.14638985664326, -20.39150815784076,
      -27.239832733103512, -38.120990175258946, -42.91437258434441, -57.04058008538193, -97.82332094463106, -107.48841964050283,
      -107.48841964050283, -109.8082835284825, -111.71482259077584, -112.03942610900623, -112.03942610900623, -112.03942610900623,
      -112.03942610900623, -112.03942610900623, -112.03942610900623, -112.03942610900623, -112.03942610900623, -112.03942610900623,
      -112.03942610900623, -112.03942610900623]
    - [111.85423330227377, 111.85423330227377, 111.85423330227377, 111.85423330227377, 111.85423330227377, 111.85423330227377,
      111.85423330227377, 111.85423330227377, 111.85423330227377, 111.85423330227377, 111.21406503048712, 109.98723881799364,
      109.20488537151128, 106.0566737274886, 103.6858369664526, 103.6858369664526, 89.69714022141801, 46.432309539201995,
      26.759125011724706, 26.520843384851396, 26.520843384851396, 16.22725847264526, 11.81732960316883, 8.402614755414724,
      3.8516719224653073, 4.263256414560601e-13, -3.8516719224655063, -8.402614755414056, -11.817329603168254, -16.227258472644785,
      -26.52084338485124, -26.52084338485124, -26.759125011725963, -46.43230953920244, -89.6971402214174, -103.68583696645369,
      -103.68583696645369, -106.05667372748327, -109.20488537150787, -109.98723881799177, -111.214065030487, -111.85423330227381,
      -111.85423330227381, -111.85423330227381, -111.85423330227381, -111.85423330227381, -111.85423330227381, -111.85423330227381,
      -111.85423330227381, -111.85423330227381, -111.85423330227381]
    - [111.68787508472671, 111.68787508472671, 111.68787508472671, 111.68787508472671, 111.68787508472671, 111.68787508472671,
      111.68787508472671, 111.68787508472671, 111.61298611489858, 110.92373905371625, 110.21995149955566, 109.01983814886293,
      107.15155893316721, 104.68990114350373, 99.61993851098121, 94.75858084121703, 91.75602482515437, 80.40146762152507,
      64.55656933993146, 33.19950372293806, 21.095431406304556, 17.04843832489722, 12.432218430273267, 8.246759373700257,
      4.219852582867716, 4.973799150320701e-13, -4.21985258286675, -8.24675937369993, -12.432218430272215, -17.048438324896594,
      -21.095431406303177, -33.19950372293788, -64.55656933993392, -80.4014676215241, -91.75602482515467, -94.75858084121663,
      -99.61993851098083, -104.68990114350629, -107.15155893316935, -109.01983814886412, -110.21995149955586, -110.9237390537161,
      -111.61298611489799, -111.68787508472627, -111.68787508472627, -111.68787508472627, -111.68787508472627, -111.68787508472627,
      -111.68787508472627, -111.68787508472627, -111.68787508472627]
    - [111.57722208441353, 111.57722208441353, 111.57722208441353, 111.57722208441353, 111.57722208441353, 111.57722208441353,
      111.57722208441353, 111.33554353215938, 110.86378436229022, 110.36837157925562, 109.58917453801378, 108.21730875972762,
      105.96942192141539, 103.7997207073775, 100.44432706128848, 92.17965833682094, 89.51842479566368, 89.51842479566368,
      86.81872474842987, 45.57850854597057, 22.67101141110148, 19.405027655327743, 15.946642423122412, 10.224081806216034,
      4.958397779567193, -6.963318810448982e-13, -4.958397779567754, -10.224081806216482, -15.946642423123457, -19.40502765532907,
      -22.671011411101716, -45.57850854597122, -86.81872474843033, -89.5184247956634, -89.5184247956634, -92.17965833682149,
      -100.44432706128823, -103.79972070737583, -105.96942192141316, -108.2173087597257, -109.58917453801251, -110.36837157925467,
      -110.86378436228999, -111.33554353215835, -111.57722208441245, -111.57722208441245, -111.57722208441245, -111.57722208441245,
      -111.57722208441245, -111.57722208441245, -111.57722208441245]
    - [111.50125163016625, 111.50125163016625, 111.50125163016625, 111.50125163016625, 111.50125163016625, 111.50125163016625,
      111.34461105189769, 111.12365986856115, 110.74618828838545, 110.13368117768138, 109.16955304574486, 107.68812116891044,
      105.57569244470594, 102.49106658534177, 98.52806733714466, 92.82965778727649, 86.13693889342744, 76.8588343301086, 68.50453890885059,
      53.78326302065115, 50.5822336088757, 21.441696007259466, 15.425381298524258, 9.652176618526937, 3.9467527695639006,
      2.1316282072803006e-13, -3.946752769563915, -9.65217661852698, -15.42538129852393, -21.441696007259594, -50.58223360887584,
      -53.78326302065088, -68.50453890885063, -76.8588343301083, -86.13693889342748, -92.82965778727596, -98.52806733714448,
      -102.49106658534104, -105.57569244470571, -107.68812116890994, -109.16955304574428, -110.13368117768076, -110.74618828838476,
      -111.1236598685607, -111.34461105189703, -111.50125163016591, -111.50125163016591, -111.50125163016591, -111.50125163016591,
      -111.50125163016591, -111.50125163016591]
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
    - [0.0006379396322199836, 0.0006617137489082655, 0.0009265124522497385, 0.0014931719261798155, 0.002220354834780885, 0.002942811137530813,
      0.0031560384403334658, 0.003690730432001593, 0.004921504555238423, 0.007676964514397096, 0.01106319797351598, 0.012149124350894172,
      0.01257396652251365, 0.012695177592290594, 0.012155713999017145, 0.011329351376222, 0.009777939884586258, 0.010058291900431338,
      0.012021746864132155, 0.011251018772545807, 0.009248846879731598, 0.008037864502290631, 0.006944136238998498, 0.006001082217470401,
      0.005381259854473963, 0.0060201117463791875, 0.005381259854474234, 0.006001082217470546, 0.006944136238998554, 0.00803786450229085,
      0.009248846879731772, 0.011251018772545689, 0.012021746864132599, 0.010058291900430944, 0.009777939884587675, 0.011329351376221578,
      0.012155713999017659, 0.012695177592290868, 0.01257396652251368, 0.012149124350894287, 0.011063197973515668, 0.007676964514397004,
      0.004921504555238717, 0.0036907304320012314, 0.003156038440333519, 0.0029428111375308158, 0.002220354834780788, 0.0014931719261798751,
      0.0009265124522494896, 0.0006617137489085512, 0.0006379396322201856]
    - [0.0015340578278618192, 0.002065507558027138, 0.0025977280201467993, 0.002674417575422229, 0.002313566628956024, 0.0026936844649347574,
      0.004406572886722365, 0.0070064362464000345, 0.009601835274034203, 0.011512200990153772, 0.013128989569731282, 0.014208318078827517,
      0.014327559045771383, 0.013809159194545506, 0.012895602275456752, 0.011835284084017005, 0.011699849151606859, 0.012068281310220174,
      0.012641761340193632, 0.011881289913771189, 0.009845981536335738, 0.008375109640262491, 0.007502850038452397, 0.006912606453057494,
      0.007453452124931749, 0.007964166730137367, 0.007453452124931279, 0.00691260645305737, 0.007502850038452611, 0.008375109640263329,
      0.009845981536335658, 0.01188128991377142, 0.012641761340193399, 0.012068281310219909, 0.0116998491516074, 0.011835284084017187,
      0.012895602275456958, 0.01380915919454561, 0.014327559045771638, 0.014208318078827489, 0.013128989569731457, 0.011512200990154646,
      0.009601835274034446, 0.007006436246399876, 0.00440657288672222, 0.0026936844649343796, 0.0023135666289561983, 0.0026744175754225717,
      0.0025977280201482907, 0.0020655075580285932, 0.0015340578278615396]
    - [0.0030213734142929445, 0.003122134376156121, 0.0034840021429535005, 0.003832923413629405, 0.004300663523399265, 0.005993521497386307,
      0.009120468912691165, 0.01223952180388802, 0.014686323920516721, 0.016134814292948416, 0.01677904544133186, 0.01711499346044481,
      0.016720000894860716, 0.01587325041191244, 0.0146186725978347, 0.013502315193907974, 0.01366213883179343, 0.013824981561012788,
      0.013561247950208744, 0.012600169229026709, 0.010987424321755927, 0.009421493778061745, 0.008444055156569742, 0.00790489536951804,
      0.008308569938352127, 0.008617047645862689, 0.008308569938352385, 0.00790489536951843, 0.008444055156569522, 0.009421493778061675,
      0.010987424321755701, 0.012600169229027021, 0.013561247950208691, 0.013824981561012754, 0.013662138831793466, 0.013502315193907755,
      0.014618672597834585, 0.015873250411912475, 0.0167200008948606, 0.017114993460444983, 0.016779045441332067, 0.016134814292948243,
      0.014686323920516883, 0.012239521803887743, 0.009120468912691127, 0.005993521497386792, 0.004300663523399467, 0.003832923413630641,
      0.003484002142954901, 0.003122134376157973, 0.0030213734142929445]
    - [0.004715288379168469, 0.005130254120235605, 0.00562111213562563, 0.007186264069401472, 0.010137132848789587, 0.0135370685904306,
      0.01690907649706874, 0.019065542731504934, 0.02035871861129311, 0.021409581612710265, 0.021566022121150982, 0.02109849507460759,
      0.020157408022766603, 0.01906509491294756, 0.017456855824976858, 0.016386275873082376, 0.015929008149765986, 0.015712287198691836,
      0.014508422880953664, 0.013260530281592397, 0.012739331050400699, 0.011570882913214642, 0.0104961171571128, 0.009668142527015314,
      0.009145664265851467, 0.009028012501704498, 0.009145664265851523, 0.009668142527015271, 0.010496117157111748, 0.011570882913214202,
      0.012739331050400659, 0.013260530281592358, 0.014508422880953617, 0.015712287198692193, 0.015929008149765604, 0.016386275873081765,
      0.017456855824976473, 0.01906509491294764, 0.020157408022766984, 0.02109849507460755, 0.021566022121150923, 0.02140958161271046,
      0.020358718611293018, 0.0190655427315048, 0.016909076497068836, 0.013537068590431026, 0.01013713284878945, 0.007186264069401394,
      0.005621112135626262, 0.005130254120236676, 0.004715288379169189]
    - [0.008028337049577942, 0.010654818007708282, 0.012672096669400659, 0.015270435372607563, 0.01859805211827533, 0.021208330036207475,
      0.023351150112729695, 0.02511390976716625, 0.02628914191967956, 0.026627668038301352, 0.026366629749515685, 0.025583225875109746,
      0.02417646933531097, 0.022784333052591133, 0.02074605898905069, 0.01929957450688279, 0.018246979779882072, 0.01780094767238623,
      0.01631877316460424, 0.014430205489467397, 0.01358791678934328, 0.013270585767025419, 0.013074791316298543, 0.012343633486716772,
      0.012018847273709355, 0.012014653785254683, 0.012018847273709353, 0.012343633486716792, 0.013074791316298295, 0.013270585767025053,
      0.01358791678934345, 0.014430205489467218, 0.016318773164604256, 0.017800947672386595, 0.018246979779882832, 0.01929957450688315,
      0.020746058989050624, 0.02278433305259114, 0.024176469335311254, 0.025583225875110062, 0.026366629749515817, 0.02662766803830183,
      0.026289141919679914, 0.0251139097671661, 0.02335115011272953, 0.02120833003620755, 0.018598052118275362, 0.015270435372607416,
      0.012672096669400364, 0.010654818007708058, 0.008028337049578034]
    - [0.016307039492598027, 0.018381519103237376, 0.020834326813438386, 0.023037147807721217, 0.025064630945340796, 0.027376138309571717,
      0.029801324635387674, 0.031496285437715696, 0.032330313251774025, 0.03228021335431668, 0.031569314816132496, 0.030176837501346924,
      0.02854121473897059, 0.026822459799025526, 0.02368133412580236, 0.02170898321519659, 0.02042991190367396, 0.019999876064548776,
      0.01910678374423363, 0.01711713484522222, 0.01529761733196694, 0.014272739221692088, 0.013968924335984853, 0.013893592746234478,
      0.013959626967403698, 0.014022894207658933, 0.01395962696740374, 0.01389359274623462, 0.013968924335985327, 0.0142727392216921,
      0.01529761733196701, 0.01711713484522211, 0.019106783744233812, 0.01999987606454902, 0.02042991190367504, 0.021708983215197868,
      0.023681334125803033, 0.02682245979902569, 0.028541214738971022, 0.030176837501346893, 0.031569314816133086, 0.03228021335431699,
      0.03233031325177457, 0.031496285437715585, 0.029801324635387823, 0.0273761383095718, 0.025064630945340997, 0.023037147807721026,
      0.0208343268134387, 0.01838151910323717, 0.016307039492597902]
    - [0.024451011976966305, 0.024802847125929825, 0.02627889820502255, 0.02852671463293337, 0.03141996173472626, 0.03464979224354228,
      0.037008983451830964, 0.038231276654096924, 0.03854202567487512, 0.03804610570807131, 0.036883681060917675, 0.035056731383925566,
      0.03311992017218445, 0.029974116234023476, 0.02551482758987545, 0.023812446234979842, 0.022739138348467598, 0.022066792904709392,
      0.021328735350721665, 0.020199921735091164, 0.01883322284118414, 0.01717601286010488, 0.016129096565655525, 0.01564291235631241,
      0.015449183625982275, 0.01542629976583702, 0.015449183625982361, 0.01564291235631235, 0.01612909656565574, 0.017176012860105005,
      0.018833222841184202, 0.020199921735091338, 0.021328735350721814, 0.022066792904709455, 0.022739138348467594, 0.023812446234980432,
      0.02551482758987554, 0.029974116234023396, 0.0331199201721846, 0.03505673138392585, 0.03688368106091832, 0.038046105708072105,
      0.03854202567487549, 0.0382312766540972, 0.03700898345183117, 0.03464979224354261, 0.031419961734726484, 0.02852671463293348,
      0.026278898205022393, 0.024802847125929964, 0.02445101197696598]
    - [0.029718623037022947, 0.030470166721636004, 0.03211315751656635, 0.0353845371404797, 0.03909199407176367, 0.04212433662164024,
      0.04397245643991955, 0.044873052613592486, 0.04485143644593774, 0.04395508947976356, 0.042335601265888964, 0.04017696110255543,
      0.03773467782085735, 0.033089255775280345, 0.02768374798156714, 0.026135820907392616, 0.025352217655950617, 0.024218584268322817,
      0.023278202269683003, 0.022342648421518757, 0.02148673130773334, 0.020793301889720166, 0.02009671793845091, 0.019471481785010635,
      0.019254988416218425, 0.019274684544528818, 0.019254988416218508, 0.019471481785010767, 0.0200967179384508, 0.020793301889720225,
      0.021486731307733414, 0.02234264842151886, 0.02327820226968287, 0.024218584268322792, 0.025352217655950457, 0.02613582090739254,
      0.027683747981567072, 0.03308925577528029, 0.03773467782085744, 0.04017696110255549, 0.04233560126588962, 0.04395508947976433,
      0.04485143644593828, 0.04487305261359267, 0.04397245643991993, 0.04212433662164069, 0.03909199407176369, 0.03538453714047998,
      0.03211315751656639, 0.030470166721635997, 0.02971862303702319]
    - [0.035734590120064295, 0.036789835486526756, 0.03902225087462605, 0.042822600943289754, 0.046615048550298625, 0.04935209947473998,
      0.051007317298501276, 0.05160556005307379, 0.05120114587869426, 0.0499127253660775, 0.047922455652576246, 0.045349127406717635,
      0.04264331827514075, 0.03799332183354156, 0.03155721936310568, 0.028541399170549087, 0.02802860972429114, 0.0273442696755996,
      0.026116919020117785, 0.02471043013662247, 0.02393304343234289, 0.023460200842452598, 0.023195590490443865, 0.023277989017846633,
      0.02359269962411019, 0.023723289447503418, 0.023592699624110425, 0.023277989017846615, 0.023195590490443747, 0.02346020084245254,
      0.02393304343234296, 0.0247104301366225, 0.02611691902011745, 0.027344269675599584, 0.02802860972429128, 0.02854139917054924,
      0.03155721936310559, 0.0379933218335413, 0.04264331827514078, 0.04534912740671797, 0.04792245565257664, 0.04991272536607808,
      0.05120114587869474, 0.051605560053074116, 0.05100731729850191, 0.04935209947474049, 0.0466150485502987, 0.04282260094328938,
      0.03902225087462606, 0.036789835486526576, 0.03573459012006419]
    - [0.04230092845155466, 0.043437145539883704, 0.046017047875773265, 0.05017057168288141, 0.05398286638760451, 0.056543066969793845,
      0.057958022722500585, 0.058253614388372565, 0.05753774286312565, 0.0559104158243781, 0.053599762109477936, 0.050639843704453714,
      0.04769213610441333, 0.04406221204624924, 0.037579851709349424, 0.0321847393471297, 0.030682639365939814, 0.03052968885289404,
      0.030196585934378913, 0.028964475355932648, 0.027760374730453372, 0.02684184848127295, 0.026717965391849004, 0.026945568135648693,
      0.02713184631678452, 0.027191901896561406, 0.027131846316784416, 0.0269455681356485, 0.026717965391849036, 0.026841848481272846,
      0.027760374730453216, 0.028964475355932426, 0.03019658593437868, 0.030529688852894227, 0.030682639365940092, 0.03218473934712991,
      0.037579851709349466, 0.044062212046249064, 0.04769213610441325, 0.05063984370445363, 0.05359976210947823, 0.05591041582437835,
      0.057537742863126344, 0.05825361438837304, 0.057958022722500877, 0.056543066969793866, 0.05398286638760493, 0.05017057168288126,
      0.046017047875773286, 0.04343714553988351, 0.04230092845155467]
    - [0.04885478156291077, 0.0501463753708823, 0.05298677303820446, 0.057415116699718764, 0.06115970794890438, 0.06355312757074828,
      0.064762578938782, 0.06481631667924291, 0.06382633477678709, 0.06191503688783589, 0.059289838151741596, 0.05613674556417333,
      0.05265025444020874, 0.04946880394915013, 0.04480181406853205, 0.039070589785971825, 0.03565511526473597, 0.034010539194445896,
      0.03361678307358646, 0.03367580836703051, 0.0335878464271891, 0.032853336142211406, 0.032400153591237664, 0.03191295212215846,
      0.03089668810725814, 0.03062643868599348, 0.030896688107258187, 0.031912952122158444, 0.03240015359123763, 0.032853336142211274,
      0.033587846427189004, 0.033675808367030234, 0.03361678307358618, 0.03401053919444562, 0.035655115264735984, 0.039070589785971735,
      0.044801814068531697, 0.049468803949150125, 0.052650254440208516, 0.056136745564173474, 0.05928983815174186, 0.06191503688783636,
      0.06382633477678809, 0.06481631667924287, 0.06476257893878233, 0.06355312757074857, 0.06115970794890462, 0.05741511669971872,
      0.05298677303820471, 0.05014637537088225, 0.04885478156291089]
    - [0.05534316342079566, 0.0567648904206071, 0.059809298950447516, 0.0644167359156784, 0.06809480891938505, 0.07036874461464464,
      0.07141133171056865, 0.07126471118834082, 0.07004685852460096, 0.06790929426818482, 0.06501770176537901, 0.061683769489610754,
      0.05792310598729278, 0.05441066556849704, 0.05130742149182517, 0.04725710786452507, 0.043845884646853246, 0.04172747451789531,
      0.03965771163201526, 0.03826495893709054, 0.038243298407809434, 0.0388946666549737, 0.03942418758093414, 0.039406960010912484,
      0.038129722481240726, 0.03751031488436674, 0.03812972248124072, 0.03940696001091254, 0.03942418758093382, 0.038894666654973584,
      0.03824329840780948, 0.0382649589370906, 0.0396577116320154, 0.04172747451789523, 0.04384588464685321, 0.04725710786452474,
      0.05130742149182453, 0.05441066556849687, 0.057923105987292535, 0.06168376948961095, 0.06501770176537933, 0.06790929426818516,
      0.07004685852460117, 0.07126471118834092, 0.07141133171056906, 0.07036874461464478, 0.06809480891938526, 0.06441673591567823,
      0.059809298950447114, 0.056764890420606916, 0.055343163420795365]
    - [0.061547166218630385, 0.06314074268391959, 0.06632059166193233, 0.07107398800634748, 0.07472031718622094, 0.07690729555876862,
      0.07782260734947975, 0.0775231249383279, 0.0761322935045462, 0.07380674053261338, 0.07073711889541266, 0.06717293769988372,
      0.06338939427368667, 0.059440326921765, 0.056015286895735115, 0.053080012355650595, 0.051456626652894015, 0.05149613384143134,
      0.05024063626396288, 0.04725863953933453, 0.04504042416760894, 0.04443991028545493, 0.04490985662932749, 0.04577302987582369,
      0.0459085556606276, 0.045903012147917685, 0.04590855566062747, 0.045773029875823844, 0.04490985662932753, 0.04443991028545492,
      0.0450404241676088, 0.04725863953933439, 0.05024063626396279, 0.05149613384143132, 0.05145662665289405, 0.053080012355650866,
      0.05601528689573538, 0.0594403269217651, 0.06338939427368698, 0.06717293769988351, 0.07073711889541277, 0.0738067405326139,
      0.07613229350454638, 0.07752312493832832, 0.07782260734948007, 0.07690729555876924, 0.0747203171862209, 0.07107398800634755,
      0.06632059166193228, 0.06314074268391971, 0.06154716621863054]
    - [0.06748743263364337, 0.06927080475285505, 0.07258847519814969, 0.0774435285815496, 0.08108819648085562, 0.08322803448318666,
      0.08406515355510659, 0.08365460238147948, 0.08213882140898995, 0.07966652809530834, 0.0764705346787096, 0.0727471200029197,
      0.06885762728247088, 0.06491762411486425, 0.06129237384067105, 0.0580078705408088, 0.056601925422410916, 0.0581877270850313,
      0.05974046458331356, 0.05917257072402658, 0.05698195157850688, 0.054124517712552805, 0.05282740560799942, 0.0531331210181803,
      0.053717602101141, 0.05402744214405961, 0.05371760210114108, 0.05313312101818037, 0.052827405607999395, 0.05412451771255225,
      0.056981951578506156, 0.05917257072402579, 0.0597404645833134, 0.05818772708503155, 0.056601925422410986, 0.05800787054080901,
      0.06129237384067116, 0.06491762411486392, 0.06885762728247084, 0.07274712000291983, 0.07647053467870976, 0.07966652809530844,
      0.08213882140898997, 0.08365460238147984, 0.08406515355510671, 0.08322803448318702, 0.08108819648085554, 0.07744352858154971,
      0.07258847519814984, 0.06927080475285523, 0.06748743263364332]
    - [0.07304596198892364, 0.07479021095346666, 0.07836704720167076, 0.08333237301609786, 0.08703698370498741, 0.08915099362423236,
      0.08994326438619105, 0.08947401054860296, 0.08788067939126909, 0.08532316887576194, 0.08203540018212256, 0.07824914827834531,
      0.07427633096005098, 0.07029687404570499, 0.0668034512935462, 0.06355999180721966, 0.060942037636040995, 0.06103965353643745,
      0.06359448813846123, 0.0667210804977734, 0.06766943522178066, 0.0660808887114307, 0.06465272232325064, 0.06439874813122587,
      0.06471044810874883, 0.0649123821410704, 0.06471044810874896, 0.06439874813122584, 0.0646527223232502, 0.06608088871142972,
      0.0676694352217796, 0.06672108049777237, 0.0635944881384608, 0.061039653536437484, 0.060942037636041044, 0.06355999180721973,
      0.06680345129354627, 0.07029687404570492, 0.0742763309600508, 0.07824914827834555, 0.0820354001821225, 0.08532316887576179,
      0.0878806793912689, 0.08947401054860334, 0.08994326438619121, 0.08915099362423258, 0.08703698370498768, 0.08333237301609765,
      0.07836704720167087, 0.07479021095346641, 0.07304596198892364]
    - [0.07651697999725682, 0.07847676490267054, 0.08211914304932752, 0.08698528327634943, 0.09077328547653318, 0.09294730742455286,
      0.09373081222838624, 0.09324007465109545, 0.09161483952098531, 0.08902719013575396, 0.08570424215041762, 0.08190625738762242,
      0.07792102172253262, 0.0739522961892429, 0.07042455342782852, 0.06733522672485437, 0.06451573976589846, 0.06335224762913064,
      0.06489737161690687, 0.0684878185842165, 0.07198952015277282, 0.07409440197465042, 0.07468474475458733, 0.07467764585874766,
      0.07481093231995738, 0.07493448052374548, 0.07481093231995738, 0.0746776458587477, 0.07468474475458714, 0.07409440197464977,
      0.0719895201527718, 0.0684878185842157, 0.06489737161690667, 0.06335224762913072, 0.06451573976589843, 0.0673352267248543,
      0.07042455342782841, 0.07395229618924277, 0.07792102172253257, 0.08190625738762264, 0.08570424215041765, 0.08902719013575373,
      0.09161483952098527, 0.09324007465109532, 0.09373081222838629, 0.09294730742455298, 0.09077328547653311, 0.0869852832763495,
      0.08211914304932758, 0.07847676490267073, 0.0765169799972566]
    - [0.07826949101970258, 0.08029649126190723, 0.08374302644513769, 0.08883064636130017, 0.09260853797535283, 0.09477356290750229,
      0.09557100146539109, 0.09508060574038547, 0.0934529822742179, 0.09086182781748095, 0.08753698702233105, 0.08374278391829407,
      0.07975798677335795, 0.07586271214415705, 0.07229397735387191, 0.06934056764522079, 0.06723824913509703, 0.06614946225181015,
      0.06600608205369562, 0.06697256215351349, 0.07151135379791046, 0.07846969869448416, 0.08157055585641128, 0.08186464634949958,
      0.08226903569774055, 0.08261035345495989, 0.08226903569774056, 0.08186464634949951, 0.0815705558564113, 0.07846969869448406,
      0.07151135379791, 0.066972562153513, 0.06600608205369557, 0.06614946225180997, 0.06723824913509711, 0.069340567645221,
      0.07229397735387214, 0.07586271214415737, 0.07975798677335799, 0.08374278391829398, 0.08753698702233108, 0.09086182781748106,
      0.09345298227421828, 0.09508060574038571, 0.09557100146539106, 0.09477356290750255, 0.09260853797535276, 0.08883064636130059,
      0.0837430264451376, 0.08029649126190722, 0.07826949101970253]
  residuals:
    curvature_1_m: [-0.1992, 1.107, -2.918, -15.21, -23.34, -23.8, -21.38, -13.91, -6.655, -3.854, 2.849, 9.582, 13.29, 16.42,
      20.27, 26.06, 31.16, 9.986, -1.326, 0.9337, -1.024, 0.1788, 0.5888, -0.1636, 0.143, 2.587e-11, -0.143, 0.1636, -0.5888,
      -0.1788, 1.024, -0.9337, 1.326, -9.986, -31.16, -26.06, -20.27, -16.42, -13.29, -9.582, -2.849, 3.854, 6.655, 13.91,
      21.38, 23.8, 23.34, 15.21, 2.918, -1.107, 0.1992, -22.95, -32.61, -33.82, -31.6, -24.86, -16.13, -11.74, -10.07, -0.4239,
      6.199, 9.853, 12.87, 17.41, 21.53, 25.23, 29.11, 0.8001, 1.717, -1.566, 0.8647, -0.8201, 0.5965, -0.1918, 1.059, -1.507,
      5.948e-12, 1.507, -1.059, 0.1918, -0.5965, 0.8201, -0.8647, 1.566, -1.717, -0.8001, -29.11, -25.23, -21.53, -17.41,
      -12.87, -9.853, -6.199, 0.4239, 10.07, 11.74, 16.13, 24.86, 31.6, 33.82, 32.61, 22.95, -40.18, -34.59, -25.28, -17.47,
      -15.74, -15.06, -6.449, 1.243, 5.015, 8.428, 12.37, 15.59, 18.44, 21.04, 24.27, -1.011, 0.4426, -4.71, 0.4792, -0.07725,
      0.6614, -0.7296, -0.4941, 0.06089, 1.066, 1.313e-12, -1.066, -0.06089, 0.4941, 0.7296, -0.6614, 0.07725, -0.4792, 4.71,
      -0.4426, 1.011, -24.27, -21.04, -18.44, -15.59, -12.37, -8.428, -5.015, -1.243, 6.449, 15.06, 15.74, 17.47, 25.28, 34.59,
      40.18, -26.07, -19.18, -19.35, -19.91, -18.03, -6.285, -1.875, 1.836, 5.09, 7.666, 9.943, 12.01, 13.92, 16.18, 24.84,
      -6.036, 5.415, -1.05, 1.111, -0.4332, -0.3377, 0.3877, 1.038, -0.8659, -0.5756, -7.365e-12, 0.5756, 0.8659, -1.038,
      -0.3877, 0.3377, 0.4332, -1.111, 1.05, -5.415, 6.036, -24.84, -16.18, -13.92, -12.01, -9.943, -7.666, -5.09, -1.836,
      1.875, 6.285, 18.03, 19.91, 19.35, 19.18, 26.07, -18.9, -21.35, -21.5, -15.22, -7.607, -3.336, -0.5256, 1.558, 3.394,
      5.054, 6.586, 8.022, 9.507, 14.03, -4.442, -0.7692, 7.606, -0.9995, 0.1945, 0.006879, 0.458, -0.4556, -0.6427, 0.6821,
      0.3591, 6.416e-12, -0.3591, -0.6821, 0.6427, 0.4556, -0.458, -0.006879, -0.1945, 0.9995, -7.606, 0.7692, 4.442, -14.03,
      -9.507, -8.022, -6.586, -5.054, -3.394, -1.558, 0.5256, 3.336, 7.607, 15.22, 21.5, 21.35, 18.9, -19.95, -20.39, -13.63,
      -6.844, -3.59, -1.808, -0.3621, 0.9686, 2.203, 3.363, 4.463, 5.498, 6.764, 14.52, -2.09, 0.1969, 7.405, -1.5, 0.7355,
      -0.05112, -0.2114, 0.2738, 0.4012, -0.2971, -0.2665, -2.047e-12, 0.2665, 0.2971, -0.4012, -0.2738, 0.2114, 0.05112,
      -0.7355, 1.5, -7.405, -0.1969, 2.09, -14.52, -6.764, -5.498, -4.463, -3.363, -2.203, -0.9686, 0.3621, 1.808, 3.59, 6.844,
      13.63, 20.39, 19.95, -17.55, -11.74, -6.196, -3.456, -2.104, -1.091, -0.129, 0.7971, 1.688, 2.543, 3.351, 4.082, 5.162,
      2.067, -0.8745, -0.5894, 3.682, -5.888, 0.3798, 0.3071, -0.146, -0.01305, -0.2205, 0.06722, 0.1515, -9.723e-13, -0.1515,
      -0.06722, 0.2205, 0.01305, 0.146, -0.3071, -0.3798, 5.888, -3.682, 0.5894, 0.8745, -2.067, -5.162, -4.082, -3.351, -2.543,
      -1.688, -0.7971, 0.129, 1.091, 2.104, 3.456, 6.196, 11.74, 17.55, -11.19, -6.035, -3.349, -1.992, -1.251, -0.5726, 0.1138,
      0.7991, 1.47, 2.109, 2.686, 3.151, 4.058, -7.082, 0.5724, -0.3565, -0.3269, 5.301, -1.124, 0.5767, -0.2787, 0.01904,
      0.109, -0.001865, -0.05401, 6.514e-13, 0.05401, 0.001865, -0.109, -0.01904, 0.2787, -0.5767, 1.124, -5.301, 0.3269,
      0.3565, -0.5724, 7.082, -4.058, -3.151, -2.686, -2.109, -1.47, -0.7991, -0.1138, 0.5726, 1.251, 1.992, 3.349, 6.035,
      11.19, -6.677, -3.867, -2.227, -1.503, -1.033, -0.5453, -0.0288, 0.4961, 1.005, 1.468, 1.838, 2.05, 2.665, 0.9191, -0.6202,
      0.239, -0.7261, 1.655, -5.273, 0.8121, 0.3232, -0.1054, -0.1762, -0.02871, -0.003054, -1.271e-13, 0.003054, 0.02871,
      0.1762, 0.1054, -0.3232, -0.8121, 5.273, -1.655, 0.7261, -0.239, 0.6202, -0.9191, -2.665, -2.05, -1.838, -1.468, -1.005,
      -0.4961, 0.0288, 0.5453, 1.033, 1.503, 2.227, 3.867, 6.677, -4.536, -2.563, -1.51, -1.09, -0.7641, -0.3956, 0.003299,
      0.4056, 0.7784, 1.08, 1.253, 1.216, 1.447, 12.85, -3.865, 0.2283, 0.08064, -0.6036, 2.8, -3.872, -0.7562, 0.6326, 0.4279,
      0.1494, -0.0286, -3.048e-13, 0.0286, -0.1494, -0.4279, -0.6326, 0.7562, 3.872, -2.8, 0.6036, -0.08064, -0.2283, 3.865,
      -12.85, -1.447, -1.216, -1.253, -1.08, -0.7784, -0.4056, -0.003299, 0.3956, 0.7641, 1.09, 1.51, 2.563, 4.536, -3.109,
      -1.607, -0.8926, -0.6263, -0.3883, -0.106, 0.1998, 0.4958, 0.7425, 0.8884, 0.8669, 0.6004, 0.3153, 7.142, -5.941, 6.323,
      -0.6952, 0.2308, -0.2141, 0.7611, 2.913, -2.357, -0.5786, -0.4948, 0.2445, 1.957e-13, -0.2445, 0.4948, 0.5786, 2.357,
      -2.913, -0.7611, 0.2141, -0.2308, 0.6952, -6.323, 5.941, -7.142, -0.3153, -0.6004, -0.8669, -0.8884, -0.7425, -0.4958,
      -0.1998, 0.106, 0.3883, 0.6263, 0.8926, 1.607, 3.109, -2.088, -0.9099, -0.3951, -0.2164, -0.04201, 0.1697, 0.3922, 0.5881,
      0.7109, 0.703, 0.5039, 0.158, -0.5072, 1.053, 0.2168, -1.379, 6.401, -1.145, 0.288, -0.6718, -0.822, 1.016, 0.9215,
      0.7198, -0.5384, 1.482e-13, 0.5384, -0.7198, -0.9215, -1.016, 0.822, 0.6718, -0.288, 1.145, -6.401, 1.379, -0.2168,
      -1.053, 0.5072, -0.158, -0.5039, -0.703, -0.7109, -0.5881, -0.3922, -0.1697, 0.04201, 0.2164, 0.3951, 0.9099, 2.088,
      -1.431, -0.5107, -0.1217, -0.002365, 0.1179, 0.2641, 0.4063, 0.5025, 0.5025, 0.3531, 0.08095, 0.002272, -0.2011, -1.027,
      8.014, -9.03, -0.2209, 3.627, -1.117, 0.8952, 0.5027, -0.5444, -0.8768, -0.4632, 0.3352, -6.161e-14, -0.3352, 0.4632,
      0.8768, 0.5444, -0.5027, -0.8952, 1.117, -3.627, 0.2209, 9.03, -8.014, 1.027, 0.2011, -0.002272, -0.08095, -0.3531,
      -0.5025, -0.5025, -0.4063, -0.2641, -0.1179, 0.002365, 0.1217, 0.5107, 1.431, -0.9843, -0.2905, 0.01122, 0.08187, 0.1499,
      0.231, 0.2916, 0.288, 0.179, 0.03178, -0.07188, -0.03211, 0.2534, -0.3309, 0.2825, 11.25, -7.727, -0.04149, 4.932, -1.006,
      -0.7404, 0.4844, 0.5735, 0.2267, -0.08265, -1.24e-13, 0.08265, -0.2267, -0.5735, -0.4844, 0.7404, 1.006, -4.932, 0.04149,
      7.727, -11.25, -0.2825, 0.3309, -0.2534, 0.03211, 0.07188, -0.03178, -0.179, -0.288, -0.2916, -0.231, -0.1499, -0.08187,
      -0.01122, 0.2905, 0.9843, -0.6255, -0.1202, 0.1184, 0.1435, 0.1574, 0.1708, 0.1505, 0.07128, -0.01896, -0.03446, 0.04424,
      -0.05652, 0.04673, 0.113, -1.012, 0.4011, 12.36, -5.4, -2.896, 0.8012, 1.245, -0.8428, -0.1132, -0.142, -0.02842, -3.021e-13,
      0.02842, 0.142, 0.1132, 0.8428, -1.245, -0.8012, 2.896, 5.4, -12.36, -0.4011, 1.012, -0.113, -0.04673, 0.05652, -0.04424,
      0.03446, 0.01896, -0.07128, -0.1505, -0.1708, -0.1574, -0.1435, -0.1184, 0.1202, 0.6255, -0.4071, -0.03269, 0.1609,
      0.1408, 0.09721, 0.047, 0.003864, -0.02967, -0.0007292, 0.0001881, -0.001382, 0.01965, -0.07123, 0.02804, 0.386, -0.4396,
      -0.8385, 1.187, 9.128, -1.322, -0.2495, 0.3481, 0.04907, 0.02745, 0.03516, -8.78e-14, -0.03516, -0.02745, -0.04907,
      -0.3481, 0.2495, 1.322, -9.128, -1.187, 0.8385, 0.4396, -0.386, -0.02804, 0.07123, -0.01965, 0.001382, -0.0001881, 0.0007292,
      0.02967, -0.003864, -0.047, -0.09721, -0.1408, -0.1609, 0.03269, 0.4071, -0.2899, 0.004736, 0.1707, 0.104, 0.01373,
      -0.003734, 0.000265, 0.001706, 0.00169, -0.0009729, 0.002953, -0.003767, 0.01215, -0.02013, 0.01143, -0.007381, 0.04444,
      -0.1934, 0.09388, -0.4222, 0.8071, -0.7276, 0.3912, -0.1456, 0.02443, -1.331e-13, -0.02443, 0.1456, -0.3912, 0.7276,
      -0.8071, 0.4222, -0.09388, 0.1934, -0.04444, 0.007381, -0.01143, 0.02013, -0.01215, 0.003767, -0.002953, 0.0009729,
      -0.00169, -0.001706, -0.000265, 0.003734, -0.01373, -0.104, -0.1707, -0.004736, 0.2899]
    speed_m_s: [2.273e-06, -5.154e-06, 1.037e-06, -4.938e-07, 1.71e-05, 8.344e-06, 4.0e-06, 1.028e-05, -2.848e-05, 0.0001416,
      5.719e-07, -6.864e-06, 6.962e-06, 2.984e-06, -3.984e-06, 2.678e-05, -0.0003334, -3.483e-06, 0.0002322, -1.445e-05, -3.611e-06,
      8.232e-06, -3.416e-06, 1.163e-05, -0.0001067, 0.0004146, -0.0001067, 1.163e-05, -3.416e-06, 8.232e-06, -3.611e-06, -1.445e-05,
      0.0002322, -3.483e-06, -0.0003334, 2.678e-05, -3.984e-06, 2.984e-06, 6.962e-06, -6.864e-06, 5.719e-07, 0.0001416, -2.848e-05,
      1.028e-05, 4.0e-06, 8.344e-06, 1.71e-05, -4.938e-07, 1.037e-06, -5.154e-06, 2.273e-06, -7.871e-06, 9.93e-05, 0.0001798,
      6.217e-07, -0.0006694, -0.001372, -0.001006, 2.057e-05, -8.605e-06, -2.156e-05, -1.196e-05, 2.017e-05, -2.712e-05, 1.431e-05,
      -9.861e-06, -0.0006271, 0.0001006, -0.0005982, 3.137e-05, 7.165e-06, -0.0002879, 2.192e-06, 2.384e-05, -0.0002456, 0.001511,
      0.001089, 0.001511, -0.0002456, 2.384e-05, 2.192e-06, -0.0002879, 7.165e-06, 3.137e-05, -0.0005982, 0.0001006, -0.0006271,
      -9.861e-06, 1.431e-05, -2.712e-05, 2.017e-05, -1.196e-05, -2.156e-05, -8.605e-06, 2.057e-05, -0.001006, -0.001372, -0.0006694,
      6.217e-07, 0.0001798, 9.93e-05, -7.871e-06, 0.0005699, -0.0001735, -0.0008481, -0.0009911, -1.748e-05, 0.0006768, 0.0001676,
      -3.878e-05, 1.432e-05, 4.26e-05, -7.352e-06, 1.484e-08, -1.334e-05, 3.105e-05, -4.87e-05, 0.0005372, -2.897e-05, 0.0002727,
      -1.974e-05, -7.962e-06, 0.0001424, -0.000206, -3.293e-05, 1.954e-05, -8.575e-05, -0.0001561, -8.575e-05, 1.954e-05,
      -3.293e-05, -0.000206, 0.0001424, -7.962e-06, -1.974e-05, 0.0002727, -2.897e-05, 0.0005372, -4.87e-05, 3.105e-05, -1.334e-05,
      1.484e-08, -7.352e-06, 4.26e-05, 1.432e-05, -3.878e-05, 0.0001676, 0.0006768, -1.748e-05, -0.0009911, -0.0008481, -0.0001735,
      0.0005699, -0.0004235, -0.00165, -3.111e-05, 0.00105, 0.001122, 1.899e-05, 6.827e-06, 2.244e-05, -1.414e-05, -1.108e-05,
      -8.817e-06, 2.698e-05, -1.482e-05, 1.935e-05, -2.986e-05, 0.0004629, -0.0002926, 0.0002458, -0.0001099, 1.322e-05, 2.163e-05,
      0.0001126, 0.0002632, -7.411e-05, -3.765e-06, -2.559e-07, -3.765e-06, -7.411e-05, 0.0002632, 0.0001126, 2.163e-05, 1.322e-05,
      -0.0001099, 0.0002458, -0.0002926, 0.0004629, -2.986e-05, 1.935e-05, -1.482e-05, 2.698e-05, -8.817e-06, -1.108e-05,
      -1.414e-05, 2.244e-05, 6.827e-06, 1.899e-05, 0.001122, 0.00105, -3.111e-05, -0.00165, -0.0004235, -2.147e-05, 3.131e-05,
      0.0007703, 0.0003931, -5.163e-06, -5.012e-05, -3.434e-05, -7.363e-06, 5.242e-06, 5.948e-06, 2.384e-06, -5.749e-07, -9.334e-05,
      0.0001077, -0.0003038, 0.0001774, -0.0002464, 0.0001701, -1.292e-05, -2.547e-05, -8.15e-05, -1.756e-05, 2.385e-05, 0.0001879,
      0.0002193, 0.0002122, 0.0002193, 0.0001879, 2.385e-05, -1.756e-05, -8.15e-05, -2.547e-05, -1.292e-05, 0.0001701, -0.0002464,
      0.0001774, -0.0003038, 0.0001077, -9.334e-05, -5.749e-07, 2.384e-06, 5.948e-06, 5.242e-06, -7.363e-06, -3.434e-05, -5.012e-05,
      -5.163e-06, 0.0003931, 0.0007703, 3.131e-05, -2.147e-05, 0.0004612, 0.0003223, 1.213e-05, -0.0001775, -7.363e-05, 2.512e-05,
      2.741e-05, 4.377e-06, -2.294e-07, -8.414e-06, 1.291e-05, -2.272e-05, 3.142e-05, 0.0007557, -0.0004209, 8.697e-05, -9.425e-05,
      1.807e-05, 1.788e-05, 1.624e-05, -7.414e-06, -1.885e-06, -5.11e-05, -2.07e-05, -1.392e-05, -1.113e-05, -1.392e-05, -2.07e-05,
      -5.11e-05, -1.885e-06, -7.414e-06, 1.624e-05, 1.788e-05, 1.807e-05, -9.425e-05, 8.697e-05, -0.0004209, 0.0007557, 3.142e-05,
      -2.272e-05, 1.291e-05, -8.414e-06, -2.294e-07, 4.377e-06, 2.741e-05, 2.512e-05, -7.363e-05, -0.0001775, 1.213e-05, 0.0003223,
      0.0004612, 1.726e-05, -2.932e-05, -0.0001074, -8.254e-06, 3.394e-05, -4.985e-06, -1.44e-05, -4.745e-06, 2.91e-06, -2.394e-06,
      8.954e-06, -2.434e-05, 0.0004761, -2.138e-05, -0.0001606, 6.063e-05, -2.748e-05, 5.055e-05, -7.414e-05, 1.241e-05, 4.593e-05,
      -2.146e-05, 3.364e-06, -5.294e-06, -1.352e-05, -1.544e-05, -1.352e-05, -5.294e-06, 3.364e-06, -2.146e-05, 4.593e-05,
      1.241e-05, -7.414e-05, 5.055e-05, -2.748e-05, 6.063e-05, -0.0001606, -2.138e-05, 0.0004761, -2.434e-05, 8.954e-06, -2.394e-06,
      2.91e-06, -4.745e-06, -1.44e-05, -4.985e-06, 3.394e-05, -8.254e-06, -0.0001074, -2.932e-05, 1.726e-05, -2.357e-05, -1.382e-05,
      2.017e-05, 1.267e-05, -4.705e-06, -3.817e-06, 5.241e-06, 2.011e-06, 7.625e-07, -6.671e-07, -1.674e-06, -8.103e-06, 0.0008497,
      -0.0009674, -9.631e-06, 3.724e-05, -1.556e-05, -1.623e-05, 1.951e-05, 2.424e-06, -2.364e-05, 4.241e-05, 2.023e-05, 6.248e-06,
      6.647e-06, 1.153e-05, 6.647e-06, 6.248e-06, 2.023e-05, 4.241e-05, -2.364e-05, 2.424e-06, 1.951e-05, -1.623e-05, -1.556e-05,
      3.724e-05, -9.631e-06, -0.0009674, 0.0008497, -8.103e-06, -1.674e-06, -6.671e-07, 7.625e-07, 2.011e-06, 5.241e-06, -3.817e-06,
      -4.705e-06, 1.267e-05, 2.017e-05, -1.382e-05, -2.357e-05, 1.016e-05, -1.357e-06, -5.373e-07, 1.498e-07, -1.374e-06,
      1.625e-06, 5.046e-07, -1.422e-06, 1.378e-06, -2.282e-06, 5.582e-06, -2.052e-05, 0.0007028, -1.843e-05, -0.0003287, 4.497e-05,
      5.968e-06, 8.246e-07, -0.0001704, -1.1e-05, 2.501e-05, -5.619e-06, -1.225e-05, -2.394e-06, 3.587e-07, 4.515e-06, 3.587e-07,
      -2.394e-06, -1.225e-05, -5.619e-06, 2.501e-05, -1.1e-05, -0.0001704, 8.246e-07, 5.968e-06, 4.497e-05, -0.0003287, -1.843e-05,
      0.0007028, -2.052e-05, 5.582e-06, -2.282e-06, 1.378e-06, -1.422e-06, 5.046e-07, 1.625e-06, -1.374e-06, 1.498e-07, -5.373e-07,
      -1.357e-06, 1.016e-05, 3.987e-06, -1.165e-05, 3.02e-06, 3.572e-06, -4.402e-07, -2.794e-08, -5.65e-07, -1.007e-06, 2.036e-06,
      -5.824e-06, 1.408e-05, -3.433e-05, 0.000243, 0.002007, -0.001444, -0.0003534, 0.0001371, 3.192e-05, 0.0001866, -0.0004749,
      -0.000189, -1.399e-05, 1.447e-05, 1.488e-05, 2.845e-05, 1.94e-06, 2.845e-05, 1.488e-05, 1.447e-05, -1.399e-05, -0.000189,
      -0.0004749, 0.0001866, 3.192e-05, 0.0001371, -0.0003534, -0.001444, 0.002007, 0.000243, -3.433e-05, 1.408e-05, -5.824e-06,
      2.036e-06, -1.007e-06, -5.65e-07, -2.794e-08, -4.402e-07, 3.572e-06, 3.02e-06, -1.165e-05, 3.987e-06, 3.133e-06, -1.152e-05,
      9.626e-06, 3.472e-06, -4.326e-07, 1.259e-06, 1.294e-06, 7.003e-07, 2.406e-06, -2.291e-06, 6.081e-06, -2.294e-06, -1.89e-05,
      0.0008444, -0.0009499, -9.314e-06, -0.0005253, -3.168e-05, 0.000139, 0.0003058, 0.0006157, -0.0008694, -0.0007346, -0.0005201,
      -0.0001314, 1.252e-05, -0.0001314, -0.0005201, -0.0007346, -0.0008694, 0.0006157, 0.0003058, 0.000139, -3.168e-05, -0.0005253,
      -9.314e-06, -0.0009499, 0.0008444, -1.89e-05, -2.294e-06, 6.081e-06, -2.291e-06, 2.406e-06, 7.003e-07, 1.294e-06, 1.259e-06,
      -4.326e-07, 3.472e-06, 9.626e-06, -1.152e-05, 3.133e-06, 3.164e-06, -1.51e-05, 6.849e-06, -1.254e-06, -2.774e-06, -1.427e-06,
      -2.026e-06, -1.862e-06, -2.081e-06, -1.58e-07, -7.84e-06, 1.58e-05, -4.71e-05, 4.957e-05, 0.0001226, -0.001118, 0.001142,
      -0.001558, -0.0005191, -4.653e-06, 0.0001621, 0.0003556, 0.0006016, 0.001247, -0.002009, -0.001674, -0.002009, 0.001247,
      0.0006016, 0.0003556, 0.0001621, -4.653e-06, -0.0005191, -0.001558, 0.001142, -0.001118, 0.0001226, 4.957e-05, -4.71e-05,
      1.58e-05, -7.84e-06, -1.58e-07, -2.081e-06, -1.862e-06, -2.026e-06, -1.427e-06, -2.774e-06, -1.254e-06, 6.849e-06, -1.51e-05,
      3.164e-06, 6.247e-06, -9.962e-06, 1.465e-05, 3.344e-06, 2.428e-06, 3.567e-06, 3.041e-06, 3.491e-06, 2.131e-06, 5.278e-06,
      -1.929e-06, 7.914e-06, 4.716e-06, -0.0001025, 3.557e-05, 0.0007688, -2.935e-05, 0.001231, -0.003254, -0.001473, -0.0003494,
      1.067e-05, -3.372e-06, 0.0002057, 0.0008655, 0.001199, 0.0008655, 0.0002057, -3.372e-06, 1.067e-05, -0.0003494, -0.001473,
      -0.003254, 0.001231, -2.935e-05, 0.0007688, 3.557e-05, -0.0001025, 4.716e-06, 7.914e-06, -1.929e-06, 5.278e-06, 2.131e-06,
      3.491e-06, 3.041e-06, 3.567e-06, 2.428e-06, 3.344e-06, 1.465e-05, -9.962e-06, 6.247e-06, 2.247e-06, -2.171e-05, 9.779e-06,
      -2.907e-06, -3.281e-06, -2.656e-06, -2.909e-06, -2.403e-06, -2.636e-06, -2.61e-06, -1.006e-08, -9.517e-06, 1.24e-05,
      -2.435e-06, -2.519e-05, -0.0002765, 0.002507, 2.488e-05, 0.0009609, -0.004477, -0.002115, -0.0005963, -1.226e-05, -4.03e-06,
      -1.153e-05, 6.093e-06, -1.153e-05, -4.03e-06, -1.226e-05, -0.0005963, -0.002115, -0.004477, 0.0009609, 2.488e-05, 0.002507,
      -0.0002765, -2.519e-05, -2.435e-06, 1.24e-05, -9.517e-06, -1.006e-08, -2.61e-06, -2.636e-06, -2.403e-06, -2.909e-06,
      -2.656e-06, -3.281e-06, -2.907e-06, 9.779e-06, -2.171e-05, 2.247e-06, -6.184e-06, -2.205e-05, 4.505e-06, -9.349e-06,
      -7.846e-06, -6.467e-06, -7.54e-06, -7.445e-06, -6.757e-06, -9.513e-06, -4.249e-06, -1.197e-05, -7.017e-06, -1.493e-05,
      2.859e-05, -8.288e-05, -0.001274, 0.003082, 0.0009185, 0.001664, 0.003901, -0.003221, -0.001832, -0.00157, -0.001659,
      -0.001754, -0.001659, -0.00157, -0.001832, -0.003221, 0.003901, 0.001664, 0.0009185, 0.003082, -0.001274, -8.288e-05,
      2.859e-05, -1.493e-05, -7.017e-06, -1.197e-05, -4.249e-06, -9.513e-06, -6.757e-06, -7.445e-06, -7.54e-06, -6.467e-06,
      -7.846e-06, -9.349e-06, 4.505e-06, -2.205e-05, -6.184e-06, 2.343e-05, -6.366e-06, 3.222e-05, 1.691e-05, 1.144e-05, 1.39e-05,
      1.367e-05, 1.345e-05, 1.41e-05, 1.271e-05, 1.441e-05, 1.035e-05, 2.187e-05, -2.479e-06, 2.051e-05, 0.0002366, -1.226e-05,
      -0.001506, -0.003733, 0.003425, 0.002946, 0.004248, 0.005694, 0.006625, 0.007105, 0.007243, 0.007105, 0.006625, 0.005694,
      0.004248, 0.002946, 0.003425, -0.003733, -0.001506, -1.226e-05, 0.0002366, 2.051e-05, -2.479e-06, 2.187e-05, 1.035e-05,
      1.441e-05, 1.271e-05, 1.41e-05, 1.345e-05, 1.367e-05, 1.39e-05, 1.144e-05, 1.691e-05, 3.222e-05, -6.366e-06, 2.343e-05,
      -8.549e-07, -2.957e-05, 1.199e-05, -5.686e-06, -5.987e-06, -4.639e-06, -5.132e-06, -4.794e-06, -4.795e-06, -4.825e-06,
      -4.69e-06, -4.838e-06, -4.926e-06, -3.843e-06, -5.517e-06, -4.56e-06, -2.086e-06, 3.698e-06, 1.134e-05, -0.0007657,
      -0.004111, 0.001695, -1.427e-05, -1.905e-05, -6.441e-06, -9.767e-07, -6.441e-06, -1.905e-05, -1.427e-05, 0.001695, -0.004111,
      -0.0007657, 1.134e-05, 3.698e-06, -2.086e-06, -4.56e-06, -5.517e-06, -3.843e-06, -4.926e-06, -4.838e-06, -4.69e-06,
      -4.825e-06, -4.795e-06, -4.794e-06, -5.132e-06, -4.639e-06, -5.987e-06, -5.686e-06, 1.199e-05, -2.957e-05, -8.549e-07]
