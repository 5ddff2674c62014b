# Calibration table of the turning-radius lookup: robot tethered, substrate metal, 160 Hz square. Written by `calibrate` (docs/calibration.md).
format: footpad_robot/calibration_table/1
robot: tethered
substrate: metal
frequency_hz: 160.0
waveform: square
min_speed_m_s: 0.0006
provenance:
  command: calibrate --robot tethered --substrate metal --freq 160 --seconds 6 --jobs 1 --out config/calibration/tethered_metal_160.yaml
  vpp: [100.0, 125.0, 150.0, 175.0, 200.0, 225.0, 250.0, 275.0, 300.0, 325.0, 350.0, 375.0, 400.0, 425.0, 450.0, 475.0, 500.0]
  bias_v: [-250.0, -240.0, -230.0, -220.0, -210.0, -200.0, -190.0, -180.0, -170.0, -160.0, -150.0, -140.0, -130.0, -120.0,
    -110.0, -100.0, -90.0, -80.0, -70.0, -60.0, -50.0, -40.0, -30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0,
    70.0, 80.0, 90.0, 100.0, 110.0, 120.0, 130.0, 140.0, 150.0, 160.0, 170.0, 180.0, 190.0, 200.0, 210.0, 220.0, 230.0, 240.0,
    250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 1
  run_time_s: 28.5
  fit: grid resolution (robot_control.lookup_fit.grid_fit_options)
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.000183718, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -240.0, speed_m_s: 0.000297474, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -230.0, speed_m_s: 0.000470484, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -220.0, speed_m_s: 0.000649146, curvature_1_m: 92.012, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -210.0, speed_m_s: 0.000914738, curvature_1_m: 80.0737, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.00186296, curvature_1_m: 37.5251, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -190.0, speed_m_s: 0.00305573, curvature_1_m: 18.7309, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -180.0, speed_m_s: 0.00452779, curvature_1_m: 10.8621, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -170.0, speed_m_s: 0.00595083, curvature_1_m: 12.401, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -160.0, speed_m_s: 0.00728331, curvature_1_m: 19.9024, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.0109019, curvature_1_m: 29.1572, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -140.0, speed_m_s: 0.0156959, curvature_1_m: 34.7231, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -130.0, speed_m_s: 0.0195577, curvature_1_m: 39.8358, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -120.0, speed_m_s: 0.0215507, curvature_1_m: 49.9517, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -110.0, speed_m_s: 0.0226899, curvature_1_m: 54.4987, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0226974, curvature_1_m: 56.0031, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -90.0, speed_m_s: 0.0179437, curvature_1_m: 43.2513, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -80.0, speed_m_s: 0.0168419, curvature_1_m: 41.5389, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -70.0, speed_m_s: 0.0155096, curvature_1_m: 34.4878, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -60.0, speed_m_s: 0.0145932, curvature_1_m: 36.6633, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.0131494, curvature_1_m: 37.8628, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -40.0, speed_m_s: 0.0115565, curvature_1_m: 28.3252, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -30.0, speed_m_s: 0.0139823, curvature_1_m: 12.1085, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -20.0, speed_m_s: 0.0124091, curvature_1_m: 10.8861, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -10.0, speed_m_s: 0.00565396, curvature_1_m: 21.4102, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.00479463, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 10.0, speed_m_s: 0.00565396, curvature_1_m: -21.4102, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 20.0, speed_m_s: 0.0124091, curvature_1_m: -10.8861, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 30.0, speed_m_s: 0.0139823, curvature_1_m: -12.1085, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 40.0, speed_m_s: 0.0115565, curvature_1_m: -28.3252, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.0131494, curvature_1_m: -37.8628, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 60.0, speed_m_s: 0.0145932, curvature_1_m: -36.6633, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 70.0, speed_m_s: 0.0155096, curvature_1_m: -34.4878, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 80.0, speed_m_s: 0.0168419, curvature_1_m: -41.5389, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 90.0, speed_m_s: 0.0179437, curvature_1_m: -43.2513, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0226974, curvature_1_m: -56.0031, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 110.0, speed_m_s: 0.0226899, curvature_1_m: -54.4987, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 120.0, speed_m_s: 0.0215507, curvature_1_m: -49.9517, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 130.0, speed_m_s: 0.0195577, curvature_1_m: -39.8358, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 140.0, speed_m_s: 0.0156959, curvature_1_m: -34.7231, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.0109019, curvature_1_m: -29.1572, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 160.0, speed_m_s: 0.00728331, curvature_1_m: -19.9024, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 170.0, speed_m_s: 0.00595083, curvature_1_m: -12.401, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 180.0, speed_m_s: 0.00452779, curvature_1_m: -10.8621, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 190.0, speed_m_s: 0.00305573, curvature_1_m: -18.7309, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.00186296, curvature_1_m: -37.5251, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 210.0, speed_m_s: 0.000914738, curvature_1_m: -80.0737, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 220.0, speed_m_s: 0.000649146, curvature_1_m: -92.012, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 230.0, speed_m_s: 0.000470484, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 240.0, speed_m_s: 0.000297474, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.000183718, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.00100558, curvature_1_m: 93.2865, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -240.0, speed_m_s: 0.00113496, curvature_1_m: 88.2172, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -230.0, speed_m_s: 0.00189957, curvature_1_m: 52.6444, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -220.0, speed_m_s: 0.00289923, curvature_1_m: 30.6151, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -210.0, speed_m_s: 0.00422213, curvature_1_m: 19.0894, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00580519, curvature_1_m: 14.9427, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -190.0, speed_m_s: 0.00735053, curvature_1_m: 18.5892, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -180.0, speed_m_s: 0.00834566, curvature_1_m: 27.1056, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -170.0, speed_m_s: 0.0119511, curvature_1_m: 35.9717, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -160.0, speed_m_s: 0.0169594, curvature_1_m: 40.5857, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0210095, curvature_1_m: 43.8205, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -140.0, speed_m_s: 0.0236514, curvature_1_m: 53.3929, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -130.0, speed_m_s: 0.0263089, curvature_1_m: 60.1407, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -120.0, speed_m_s: 0.0280601, curvature_1_m: 62.6938, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -110.0, speed_m_s: 0.0284382, curvature_1_m: 63.2467, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0215478, curvature_1_m: 43.0208, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -90.0, speed_m_s: 0.0197868, curvature_1_m: 41.0592, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -80.0, speed_m_s: 0.0179032, curvature_1_m: 33.5391, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -70.0, speed_m_s: 0.0176918, curvature_1_m: 34.5613, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -60.0, speed_m_s: 0.0168245, curvature_1_m: 35.5281, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0155453, curvature_1_m: 36.4223, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -40.0, speed_m_s: 0.0136506, curvature_1_m: 36.103, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -30.0, speed_m_s: 0.0155254, curvature_1_m: 8.80275, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -20.0, speed_m_s: 0.0241147, curvature_1_m: 15.0286, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -10.0, speed_m_s: 0.0213139, curvature_1_m: 8.3869, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.0202337, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 10.0, speed_m_s: 0.0213139, curvature_1_m: -8.3869, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 20.0, speed_m_s: 0.0241147, curvature_1_m: -15.0286, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 30.0, speed_m_s: 0.0155254, curvature_1_m: -8.80275, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 40.0, speed_m_s: 0.0136506, curvature_1_m: -36.103, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0155453, curvature_1_m: -36.4223, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 60.0, speed_m_s: 0.0168245, curvature_1_m: -35.5281, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 70.0, speed_m_s: 0.0176918, curvature_1_m: -34.5613, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 80.0, speed_m_s: 0.0179032, curvature_1_m: -33.5391, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 90.0, speed_m_s: 0.0197868, curvature_1_m: -41.0592, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0215478, curvature_1_m: -43.0208, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 110.0, speed_m_s: 0.0284382, curvature_1_m: -63.2467, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 120.0, speed_m_s: 0.0280601, curvature_1_m: -62.6938, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 130.0, speed_m_s: 0.0263089, curvature_1_m: -60.1407, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 140.0, speed_m_s: 0.0236514, curvature_1_m: -53.3929, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0210095, curvature_1_m: -43.8205, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 160.0, speed_m_s: 0.0169594, curvature_1_m: -40.5857, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 170.0, speed_m_s: 0.0119511, curvature_1_m: -35.9717, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 180.0, speed_m_s: 0.00834566, curvature_1_m: -27.1056, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 190.0, speed_m_s: 0.00735053, curvature_1_m: -18.5892, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00580519, curvature_1_m: -14.9427, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 210.0, speed_m_s: 0.00422213, curvature_1_m: -19.0894, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 220.0, speed_m_s: 0.00289923, curvature_1_m: -30.6151, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 230.0, speed_m_s: 0.00189957, curvature_1_m: -52.6444, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 240.0, speed_m_s: 0.00113496, curvature_1_m: -88.2172, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.00100558, curvature_1_m: -93.2865, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00256318, curvature_1_m: 49.0032, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -240.0, speed_m_s: 0.00361429, curvature_1_m: 33.0332, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -230.0, speed_m_s: 0.00498962, curvature_1_m: 24.1597, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -220.0, speed_m_s: 0.00660745, curvature_1_m: 21.8876, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -210.0, speed_m_s: 0.00836832, curvature_1_m: 24.7586, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.00916095, curvature_1_m: 34.098, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -190.0, speed_m_s: 0.0115902, curvature_1_m: 43.2037, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -180.0, speed_m_s: 0.0166625, curvature_1_m: 47.5407, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -170.0, speed_m_s: 0.0207907, curvature_1_m: 50.6368, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -160.0, speed_m_s: 0.0244148, curvature_1_m: 53.3086, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.027545, curvature_1_m: 61.1966, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -140.0, speed_m_s: 0.030857, curvature_1_m: 66.4636, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -130.0, speed_m_s: 0.0333537, curvature_1_m: 68.4163, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -120.0, speed_m_s: 0.0343397, curvature_1_m: 68.6824, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -110.0, speed_m_s: 0.0290455, curvature_1_m: 49.6211, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0231727, curvature_1_m: 37.5528, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -90.0, speed_m_s: 0.0232165, curvature_1_m: 39.6426, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -80.0, speed_m_s: 0.0204365, curvature_1_m: 32.0825, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -70.0, speed_m_s: 0.020323, curvature_1_m: 32.2235, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -60.0, speed_m_s: 0.0195917, curvature_1_m: 32.2406, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0183893, curvature_1_m: 32.2788, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -40.0, speed_m_s: 0.0168728, curvature_1_m: 31.9209, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -30.0, speed_m_s: 0.0152366, curvature_1_m: 29.3678, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -20.0, speed_m_s: 0.0164909, curvature_1_m: 3.44835, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -10.0, speed_m_s: 0.029311, curvature_1_m: 7.44999, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0289842, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 10.0, speed_m_s: 0.029311, curvature_1_m: -7.44999, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 20.0, speed_m_s: 0.0164909, curvature_1_m: -3.44835, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 30.0, speed_m_s: 0.0152366, curvature_1_m: -29.3678, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 40.0, speed_m_s: 0.0168728, curvature_1_m: -31.9209, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0183893, curvature_1_m: -32.2788, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 60.0, speed_m_s: 0.0195917, curvature_1_m: -32.2406, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 70.0, speed_m_s: 0.020323, curvature_1_m: -32.2235, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 80.0, speed_m_s: 0.0204365, curvature_1_m: -32.0825, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 90.0, speed_m_s: 0.0232165, curvature_1_m: -39.6426, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0231727, curvature_1_m: -37.5528, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 110.0, speed_m_s: 0.0290455, curvature_1_m: -49.6211, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 120.0, speed_m_s: 0.0343397, curvature_1_m: -68.6824, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 130.0, speed_m_s: 0.0333537, curvature_1_m: -68.4163, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 140.0, speed_m_s: 0.030857, curvature_1_m: -66.4636, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.027545, curvature_1_m: -61.1966, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 160.0, speed_m_s: 0.0244148, curvature_1_m: -53.3086, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 170.0, speed_m_s: 0.0207907, curvature_1_m: -50.6368, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 180.0, speed_m_s: 0.0166625, curvature_1_m: -47.5407, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 190.0, speed_m_s: 0.0115902, curvature_1_m: -43.2037, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.00916095, curvature_1_m: -34.098, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 210.0, speed_m_s: 0.00836832, curvature_1_m: -24.7586, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 220.0, speed_m_s: 0.00660745, curvature_1_m: -21.8876, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 230.0, speed_m_s: 0.00498962, curvature_1_m: -24.1597, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 240.0, speed_m_s: 0.00361429, curvature_1_m: -33.0332, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00256318, curvature_1_m: -49.0032, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00543636, curvature_1_m: 31.7164, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -240.0, speed_m_s: 0.00704399, curvature_1_m: 30.3585, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -230.0, speed_m_s: 0.00883072, curvature_1_m: 32.8144, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -220.0, speed_m_s: 0.010181, curvature_1_m: 39.5378, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -210.0, speed_m_s: 0.0107363, curvature_1_m: 50.7492, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0150457, curvature_1_m: 56.0649, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -190.0, speed_m_s: 0.0194621, curvature_1_m: 58.9855, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -180.0, speed_m_s: 0.0235273, curvature_1_m: 59.946, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -170.0, speed_m_s: 0.0274971, curvature_1_m: 60.3866, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -160.0, speed_m_s: 0.0311574, curvature_1_m: 64.9627, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0348069, curvature_1_m: 70.2795, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -140.0, speed_m_s: 0.0382162, curvature_1_m: 72.4028, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -130.0, speed_m_s: 0.040089, curvature_1_m: 72.7564, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -120.0, speed_m_s: 0.0405852, curvature_1_m: 71.8341, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -110.0, speed_m_s: 0.0316164, curvature_1_m: 40.6427, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0273903, curvature_1_m: 35.9411, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -90.0, speed_m_s: 0.0223403, curvature_1_m: 29.9165, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -80.0, speed_m_s: 0.0233456, curvature_1_m: 29.2907, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -70.0, speed_m_s: 0.0234367, curvature_1_m: 28.8417, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -60.0, speed_m_s: 0.0229223, curvature_1_m: 28.1878, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0219615, curvature_1_m: 27.375, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -40.0, speed_m_s: 0.0206499, curvature_1_m: 26.3994, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -30.0, speed_m_s: 0.0194155, curvature_1_m: 23.8058, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -20.0, speed_m_s: 0.0185375, curvature_1_m: 18.5192, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -10.0, speed_m_s: 0.0181623, curvature_1_m: 10.3039, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0181174, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 10.0, speed_m_s: 0.0181623, curvature_1_m: -10.3039, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 20.0, speed_m_s: 0.0185375, curvature_1_m: -18.5192, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 30.0, speed_m_s: 0.0194155, curvature_1_m: -23.8058, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 40.0, speed_m_s: 0.0206499, curvature_1_m: -26.3994, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0219615, curvature_1_m: -27.375, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 60.0, speed_m_s: 0.0229223, curvature_1_m: -28.1878, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 70.0, speed_m_s: 0.0234367, curvature_1_m: -28.8417, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 80.0, speed_m_s: 0.0233456, curvature_1_m: -29.2907, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 90.0, speed_m_s: 0.0223403, curvature_1_m: -29.9165, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0273903, curvature_1_m: -35.9411, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 110.0, speed_m_s: 0.0316164, curvature_1_m: -40.6427, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 120.0, speed_m_s: 0.0405852, curvature_1_m: -71.8341, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 130.0, speed_m_s: 0.040089, curvature_1_m: -72.7564, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 140.0, speed_m_s: 0.0382162, curvature_1_m: -72.4028, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0348069, curvature_1_m: -70.2795, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 160.0, speed_m_s: 0.0311574, curvature_1_m: -64.9627, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 170.0, speed_m_s: 0.0274971, curvature_1_m: -60.3866, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 180.0, speed_m_s: 0.0235273, curvature_1_m: -59.946, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 190.0, speed_m_s: 0.0194621, curvature_1_m: -58.9855, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0150457, curvature_1_m: -56.0649, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 210.0, speed_m_s: 0.0107363, curvature_1_m: -50.7492, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 220.0, speed_m_s: 0.010181, curvature_1_m: -39.5378, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 230.0, speed_m_s: 0.00883072, curvature_1_m: -32.8144, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 240.0, speed_m_s: 0.00704399, curvature_1_m: -30.3585, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00543636, curvature_1_m: -31.7164, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.0089549, curvature_1_m: 42.1433, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -240.0, speed_m_s: 0.0106927, curvature_1_m: 45.3489, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -230.0, speed_m_s: 0.0114888, curvature_1_m: 55.645, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -220.0, speed_m_s: 0.0124232, curvature_1_m: 66.7801, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -210.0, speed_m_s: 0.0172485, curvature_1_m: 68.9007, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0216385, curvature_1_m: 68.6456, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -190.0, speed_m_s: 0.0258943, curvature_1_m: 67.4064, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -180.0, speed_m_s: 0.0299905, curvature_1_m: 66.7704, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -170.0, speed_m_s: 0.0340526, curvature_1_m: 67.4023, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -160.0, speed_m_s: 0.038175, curvature_1_m: 71.5718, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0422428, curvature_1_m: 74.8503, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -140.0, speed_m_s: 0.0452853, curvature_1_m: 75.6658, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -130.0, speed_m_s: 0.0467095, curvature_1_m: 75.1186, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -120.0, speed_m_s: 0.0468785, curvature_1_m: 73.4712, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -110.0, speed_m_s: 0.0319547, curvature_1_m: 31.5499, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0322815, curvature_1_m: 33.3227, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -90.0, speed_m_s: 0.0328472, curvature_1_m: 34.2335, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -80.0, speed_m_s: 0.026617, curvature_1_m: 26.0862, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -70.0, speed_m_s: 0.0270451, curvature_1_m: 25.2607, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -60.0, speed_m_s: 0.0268812, curvature_1_m: 24.1891, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0263554, curvature_1_m: 22.7746, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -40.0, speed_m_s: 0.0255645, curvature_1_m: 20.9754, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -30.0, speed_m_s: 0.0247163, curvature_1_m: 18.2301, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -20.0, speed_m_s: 0.0241463, curvature_1_m: 13.651, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -10.0, speed_m_s: 0.0239519, curvature_1_m: 6.99124, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0238109, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 10.0, speed_m_s: 0.0239519, curvature_1_m: -6.99124, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 20.0, speed_m_s: 0.0241463, curvature_1_m: -13.651, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 30.0, speed_m_s: 0.0247163, curvature_1_m: -18.2301, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 40.0, speed_m_s: 0.0255645, curvature_1_m: -20.9754, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0263554, curvature_1_m: -22.7746, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 60.0, speed_m_s: 0.0268812, curvature_1_m: -24.1891, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 70.0, speed_m_s: 0.0270451, curvature_1_m: -25.2607, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 80.0, speed_m_s: 0.026617, curvature_1_m: -26.0862, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 90.0, speed_m_s: 0.0328472, curvature_1_m: -34.2335, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0322815, curvature_1_m: -33.3227, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 110.0, speed_m_s: 0.0319547, curvature_1_m: -31.5499, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 120.0, speed_m_s: 0.0468785, curvature_1_m: -73.4712, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 130.0, speed_m_s: 0.0467095, curvature_1_m: -75.1186, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 140.0, speed_m_s: 0.0452853, curvature_1_m: -75.6658, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0422428, curvature_1_m: -74.8503, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 160.0, speed_m_s: 0.038175, curvature_1_m: -71.5718, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 170.0, speed_m_s: 0.0340526, curvature_1_m: -67.4023, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 180.0, speed_m_s: 0.0299905, curvature_1_m: -66.7704, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 190.0, speed_m_s: 0.0258943, curvature_1_m: -67.4064, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0216385, curvature_1_m: -68.6456, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 210.0, speed_m_s: 0.0172485, curvature_1_m: -68.9007, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 220.0, speed_m_s: 0.0124232, curvature_1_m: -66.7801, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 230.0, speed_m_s: 0.0114888, curvature_1_m: -55.645, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 240.0, speed_m_s: 0.0106927, curvature_1_m: -45.3489, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.0089549, curvature_1_m: -42.1433, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.0124126, curvature_1_m: 57.9772, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -240.0, speed_m_s: 0.0130041, curvature_1_m: 70.8422, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -230.0, speed_m_s: 0.014201, curvature_1_m: 81.2392, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -220.0, speed_m_s: 0.0187438, curvature_1_m: 79.798, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -210.0, speed_m_s: 0.023447, curvature_1_m: 76.5072, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0277882, curvature_1_m: 74.0287, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -190.0, speed_m_s: 0.0319576, curvature_1_m: 72.7435, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -180.0, speed_m_s: 0.0362335, curvature_1_m: 71.9961, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -170.0, speed_m_s: 0.0406299, curvature_1_m: 71.4258, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -160.0, speed_m_s: 0.0452426, curvature_1_m: 75.3376, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0494536, curvature_1_m: 77.4013, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -140.0, speed_m_s: 0.0521433, curvature_1_m: 77.4893, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -130.0, speed_m_s: 0.0532415, curvature_1_m: 76.4017, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -120.0, speed_m_s: 0.0531023, curvature_1_m: 49.1484, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -110.0, speed_m_s: 0.0387571, curvature_1_m: 30.6456, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0397673, curvature_1_m: 31.7856, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -90.0, speed_m_s: 0.0406363, curvature_1_m: 31.8094, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -80.0, speed_m_s: 0.0316206, curvature_1_m: 22.4787, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -70.0, speed_m_s: 0.0327718, curvature_1_m: 21.626, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -60.0, speed_m_s: 0.0332211, curvature_1_m: 20.3997, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0331255, curvature_1_m: 18.8608, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -40.0, speed_m_s: 0.0327914, curvature_1_m: 16.8002, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -30.0, speed_m_s: 0.0325746, curvature_1_m: 13.7197, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -20.0, speed_m_s: 0.0326468, curvature_1_m: 9.40702, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -10.0, speed_m_s: 0.0326867, curvature_1_m: 4.65789, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0326721, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 10.0, speed_m_s: 0.0326867, curvature_1_m: -4.65789, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 20.0, speed_m_s: 0.0326468, curvature_1_m: -9.40702, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 30.0, speed_m_s: 0.0325746, curvature_1_m: -13.7197, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 40.0, speed_m_s: 0.0327914, curvature_1_m: -16.8002, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0331255, curvature_1_m: -18.8608, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 60.0, speed_m_s: 0.0332211, curvature_1_m: -20.3997, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 70.0, speed_m_s: 0.0327718, curvature_1_m: -21.626, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 80.0, speed_m_s: 0.0316206, curvature_1_m: -22.4787, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 90.0, speed_m_s: 0.0406363, curvature_1_m: -31.8094, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0397673, curvature_1_m: -31.7856, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 110.0, speed_m_s: 0.0387571, curvature_1_m: -30.6456, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 120.0, speed_m_s: 0.0531023, curvature_1_m: -49.1484, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 130.0, speed_m_s: 0.0532415, curvature_1_m: -76.4017, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 140.0, speed_m_s: 0.0521433, curvature_1_m: -77.4893, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0494536, curvature_1_m: -77.4013, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 160.0, speed_m_s: 0.0452426, curvature_1_m: -75.3376, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 170.0, speed_m_s: 0.0406299, curvature_1_m: -71.4258, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 180.0, speed_m_s: 0.0362335, curvature_1_m: -71.9961, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 190.0, speed_m_s: 0.0319576, curvature_1_m: -72.7435, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0277882, curvature_1_m: -74.0287, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 210.0, speed_m_s: 0.023447, curvature_1_m: -76.5072, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 220.0, speed_m_s: 0.0187438, curvature_1_m: -79.798, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 230.0, speed_m_s: 0.014201, curvature_1_m: -81.2392, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 240.0, speed_m_s: 0.0130041, curvature_1_m: -70.8422, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.0124126, curvature_1_m: -57.9772, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0150974, curvature_1_m: 83.1883, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -240.0, speed_m_s: 0.0164033, curvature_1_m: 90.1848, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -230.0, speed_m_s: 0.0196574, curvature_1_m: 89.474, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -220.0, speed_m_s: 0.0248589, curvature_1_m: 83.4337, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -210.0, speed_m_s: 0.0292709, curvature_1_m: 80.1123, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0334922, curvature_1_m: 78.2473, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -190.0, speed_m_s: 0.0378447, curvature_1_m: 76.8464, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -180.0, speed_m_s: 0.0422914, curvature_1_m: 75.1293, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -170.0, speed_m_s: 0.0470938, curvature_1_m: 73.9782, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -160.0, speed_m_s: 0.0520745, curvature_1_m: 77.5954, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0563528, curvature_1_m: 78.8603, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -140.0, speed_m_s: 0.0587981, curvature_1_m: 78.4667, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -130.0, speed_m_s: 0.0597174, curvature_1_m: 76.9321, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -120.0, speed_m_s: 0.0660501, curvature_1_m: 52.027, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -110.0, speed_m_s: 0.0470555, curvature_1_m: 29.8, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.048395, curvature_1_m: 30.2119, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -90.0, speed_m_s: 0.0496119, curvature_1_m: 29.7681, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -80.0, speed_m_s: 0.0413917, curvature_1_m: 20.3773, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -70.0, speed_m_s: 0.0429512, curvature_1_m: 18.8886, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -60.0, speed_m_s: 0.0438208, curvature_1_m: 17.1746, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0441409, curvature_1_m: 15.3674, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -40.0, speed_m_s: 0.0443125, curvature_1_m: 13.094, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -30.0, speed_m_s: 0.0446041, curvature_1_m: 10.07, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -20.0, speed_m_s: 0.0450325, curvature_1_m: 6.54045, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -10.0, speed_m_s: 0.045031, curvature_1_m: 3.27576, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0450187, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 10.0, speed_m_s: 0.045031, curvature_1_m: -3.27576, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 20.0, speed_m_s: 0.0450325, curvature_1_m: -6.54045, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 30.0, speed_m_s: 0.0446041, curvature_1_m: -10.07, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 40.0, speed_m_s: 0.0443125, curvature_1_m: -13.094, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0441409, curvature_1_m: -15.3674, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 60.0, speed_m_s: 0.0438208, curvature_1_m: -17.1746, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 70.0, speed_m_s: 0.0429512, curvature_1_m: -18.8886, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 80.0, speed_m_s: 0.0413917, curvature_1_m: -20.3773, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 90.0, speed_m_s: 0.0496119, curvature_1_m: -29.7681, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.048395, curvature_1_m: -30.2119, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 110.0, speed_m_s: 0.0470555, curvature_1_m: -29.8, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 120.0, speed_m_s: 0.0660501, curvature_1_m: -52.027, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 130.0, speed_m_s: 0.0597174, curvature_1_m: -76.9321, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 140.0, speed_m_s: 0.0587981, curvature_1_m: -78.4667, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0563528, curvature_1_m: -78.8603, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 160.0, speed_m_s: 0.0520745, curvature_1_m: -77.5954, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 170.0, speed_m_s: 0.0470938, curvature_1_m: -73.9782, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 180.0, speed_m_s: 0.0422914, curvature_1_m: -75.1293, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 190.0, speed_m_s: 0.0378447, curvature_1_m: -76.8464, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0334922, curvature_1_m: -78.2473, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 210.0, speed_m_s: 0.0292709, curvature_1_m: -80.1123, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 220.0, speed_m_s: 0.0248589, curvature_1_m: -83.4337, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 230.0, speed_m_s: 0.0196574, curvature_1_m: -89.474, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 240.0, speed_m_s: 0.0164033, curvature_1_m: -90.1848, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0150974, curvature_1_m: -83.1883, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0188671, curvature_1_m: 95.2412, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -240.0, speed_m_s: 0.0202561, curvature_1_m: 98.062, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -230.0, speed_m_s: 0.0258377, curvature_1_m: 89.904, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -220.0, speed_m_s: 0.0303898, curvature_1_m: 85.7957, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -210.0, speed_m_s: 0.0346806, curvature_1_m: 83.2554, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0389873, curvature_1_m: 81.6084, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -190.0, speed_m_s: 0.0434609, curvature_1_m: 79.4432, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -180.0, speed_m_s: 0.0484158, curvature_1_m: 76.6174, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -170.0, speed_m_s: 0.0534259, curvature_1_m: 75.4585, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -160.0, speed_m_s: 0.05867, curvature_1_m: 78.8062, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0629552, curvature_1_m: 79.5846, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -140.0, speed_m_s: 0.0653021, curvature_1_m: 78.8189, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -130.0, speed_m_s: 0.0661354, curvature_1_m: 76.9906, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -120.0, speed_m_s: 0.072819, curvature_1_m: 48.2354, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -110.0, speed_m_s: 0.0744118, curvature_1_m: 41.5107, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0737087, curvature_1_m: 28.7324, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -90.0, speed_m_s: 0.0601702, curvature_1_m: 28.7513, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -80.0, speed_m_s: 0.0485414, curvature_1_m: 18.342, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -70.0, speed_m_s: 0.0508042, curvature_1_m: 16.6894, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -60.0, speed_m_s: 0.052352, curvature_1_m: 14.8788, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0534414, curvature_1_m: 13.04, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -40.0, speed_m_s: 0.0540713, curvature_1_m: 10.8935, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -30.0, speed_m_s: 0.0550469, curvature_1_m: 7.89365, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -20.0, speed_m_s: 0.0552373, curvature_1_m: 5.24675, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -10.0, speed_m_s: 0.0551936, curvature_1_m: 2.63861, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0551391, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 10.0, speed_m_s: 0.0551936, curvature_1_m: -2.63861, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 20.0, speed_m_s: 0.0552373, curvature_1_m: -5.24675, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 30.0, speed_m_s: 0.0550469, curvature_1_m: -7.89365, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 40.0, speed_m_s: 0.0540713, curvature_1_m: -10.8935, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0534414, curvature_1_m: -13.04, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 60.0, speed_m_s: 0.052352, curvature_1_m: -14.8788, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 70.0, speed_m_s: 0.0508042, curvature_1_m: -16.6894, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 80.0, speed_m_s: 0.0485414, curvature_1_m: -18.342, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 90.0, speed_m_s: 0.0601702, curvature_1_m: -28.7513, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0737087, curvature_1_m: -28.7324, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 110.0, speed_m_s: 0.0744118, curvature_1_m: -41.5107, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 120.0, speed_m_s: 0.072819, curvature_1_m: -48.2354, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 130.0, speed_m_s: 0.0661354, curvature_1_m: -76.9906, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 140.0, speed_m_s: 0.0653021, curvature_1_m: -78.8189, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0629552, curvature_1_m: -79.5846, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 160.0, speed_m_s: 0.05867, curvature_1_m: -78.8062, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 170.0, speed_m_s: 0.0534259, curvature_1_m: -75.4585, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 180.0, speed_m_s: 0.0484158, curvature_1_m: -76.6174, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 190.0, speed_m_s: 0.0434609, curvature_1_m: -79.4432, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0389873, curvature_1_m: -81.6084, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 210.0, speed_m_s: 0.0346806, curvature_1_m: -83.2554, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 220.0, speed_m_s: 0.0303898, curvature_1_m: -85.7957, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 230.0, speed_m_s: 0.0258377, curvature_1_m: -89.904, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 240.0, speed_m_s: 0.0202561, curvature_1_m: -98.062, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0188671, curvature_1_m: -95.2412, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0225594, curvature_1_m: 100.854, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -240.0, speed_m_s: 0.0260965, curvature_1_m: 96.707, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -230.0, speed_m_s: 0.0311539, curvature_1_m: 91.1838, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -220.0, speed_m_s: 0.0355528, curvature_1_m: 87.8683, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -210.0, speed_m_s: 0.0397122, curvature_1_m: 86.3409, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0443245, curvature_1_m: 83.5093, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -190.0, speed_m_s: 0.0491119, curvature_1_m: 80.6179, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -180.0, speed_m_s: 0.0539985, curvature_1_m: 77.8431, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -170.0, speed_m_s: 0.0593082, curvature_1_m: 76.3792, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -160.0, speed_m_s: 0.0649672, curvature_1_m: 79.3032, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0692918, curvature_1_m: 79.8785, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -140.0, speed_m_s: 0.0716271, curvature_1_m: 78.8146, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -130.0, speed_m_s: 0.0724521, curvature_1_m: 76.8009, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -120.0, speed_m_s: 0.0777737, curvature_1_m: 49.6045, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -110.0, speed_m_s: 0.0799869, curvature_1_m: 36.9108, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0789177, curvature_1_m: 31.5784, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -90.0, speed_m_s: 0.0721497, curvature_1_m: 28.1526, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -80.0, speed_m_s: 0.0766228, curvature_1_m: 23.7693, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -70.0, speed_m_s: 0.0573695, curvature_1_m: 14.3222, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -60.0, speed_m_s: 0.059792, curvature_1_m: 12.6473, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0615673, curvature_1_m: 10.7908, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -40.0, speed_m_s: 0.0631266, curvature_1_m: 8.44406, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -30.0, speed_m_s: 0.0639317, curvature_1_m: 6.23546, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -20.0, speed_m_s: 0.0640775, curvature_1_m: 4.20581, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -10.0, speed_m_s: 0.0640642, curvature_1_m: 2.11648, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0640227, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 10.0, speed_m_s: 0.0640642, curvature_1_m: -2.11648, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 20.0, speed_m_s: 0.0640775, curvature_1_m: -4.20581, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 30.0, speed_m_s: 0.0639317, curvature_1_m: -6.23546, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 40.0, speed_m_s: 0.0631266, curvature_1_m: -8.44406, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0615673, curvature_1_m: -10.7908, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 60.0, speed_m_s: 0.059792, curvature_1_m: -12.6473, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 70.0, speed_m_s: 0.0573695, curvature_1_m: -14.3222, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 80.0, speed_m_s: 0.0766228, curvature_1_m: -23.7693, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 90.0, speed_m_s: 0.0721497, curvature_1_m: -28.1526, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0789177, curvature_1_m: -31.5784, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 110.0, speed_m_s: 0.0799869, curvature_1_m: -36.9108, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 120.0, speed_m_s: 0.0777737, curvature_1_m: -49.6045, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 130.0, speed_m_s: 0.0724521, curvature_1_m: -76.8009, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 140.0, speed_m_s: 0.0716271, curvature_1_m: -78.8146, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0692918, curvature_1_m: -79.8785, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 160.0, speed_m_s: 0.0649672, curvature_1_m: -79.3032, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 170.0, speed_m_s: 0.0593082, curvature_1_m: -76.3792, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 180.0, speed_m_s: 0.0539985, curvature_1_m: -77.8431, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 190.0, speed_m_s: 0.0491119, curvature_1_m: -80.6179, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0443245, curvature_1_m: -83.5093, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 210.0, speed_m_s: 0.0397122, curvature_1_m: -86.3409, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 220.0, speed_m_s: 0.0355528, curvature_1_m: -87.8683, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 230.0, speed_m_s: 0.0311539, curvature_1_m: -91.1838, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 240.0, speed_m_s: 0.0260965, curvature_1_m: -96.707, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0225594, curvature_1_m: -100.854, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.026146, curvature_1_m: 103.642, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -240.0, speed_m_s: 0.0313311, curvature_1_m: 97.2981, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -230.0, speed_m_s: 0.0360674, curvature_1_m: 92.4251, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -220.0, speed_m_s: 0.0402095, curvature_1_m: 90.6858, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -210.0, speed_m_s: 0.0449674, curvature_1_m: 87.2227, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0493205, curvature_1_m: 84.8516, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -190.0, speed_m_s: 0.0545588, curvature_1_m: 81.1801, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -180.0, speed_m_s: 0.0594353, curvature_1_m: 78.3708, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -170.0, speed_m_s: 0.0648932, curvature_1_m: 76.6091, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -160.0, speed_m_s: 0.0709145, curvature_1_m: 79.3142, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.075364, curvature_1_m: 79.6933, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -140.0, speed_m_s: 0.0777998, curvature_1_m: 78.3874, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -130.0, speed_m_s: 0.0787471, curvature_1_m: 76.1279, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -120.0, speed_m_s: 0.0788165, curvature_1_m: 72.8539, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -110.0, speed_m_s: 0.0843203, curvature_1_m: 42.2644, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0850937, curvature_1_m: 33.9302, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -90.0, speed_m_s: 0.0834918, curvature_1_m: 27.9392, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -80.0, speed_m_s: 0.0818143, curvature_1_m: 20.6317, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -70.0, speed_m_s: 0.0818266, curvature_1_m: 18.8491, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -60.0, speed_m_s: 0.0662052, curvature_1_m: 10.2275, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0691613, curvature_1_m: 8.22419, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -40.0, speed_m_s: 0.0709461, curvature_1_m: 6.36731, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -30.0, speed_m_s: 0.0715135, curvature_1_m: 4.89867, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -20.0, speed_m_s: 0.0717796, curvature_1_m: 3.31225, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -10.0, speed_m_s: 0.0718341, curvature_1_m: 1.67125, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.071791, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 10.0, speed_m_s: 0.0718341, curvature_1_m: -1.67125, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 20.0, speed_m_s: 0.0717796, curvature_1_m: -3.31225, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 30.0, speed_m_s: 0.0715135, curvature_1_m: -4.89867, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 40.0, speed_m_s: 0.0709461, curvature_1_m: -6.36731, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0691613, curvature_1_m: -8.22419, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 60.0, speed_m_s: 0.0662052, curvature_1_m: -10.2275, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 70.0, speed_m_s: 0.0818266, curvature_1_m: -18.8491, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 80.0, speed_m_s: 0.0818143, curvature_1_m: -20.6317, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 90.0, speed_m_s: 0.0834918, curvature_1_m: -27.9392, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0850937, curvature_1_m: -33.9302, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 110.0, speed_m_s: 0.0843203, curvature_1_m: -42.2644, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 120.0, speed_m_s: 0.0788165, curvature_1_m: -72.8539, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 130.0, speed_m_s: 0.0787471, curvature_1_m: -76.1279, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 140.0, speed_m_s: 0.0777998, curvature_1_m: -78.3874, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.075364, curvature_1_m: -79.6933, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 160.0, speed_m_s: 0.0709145, curvature_1_m: -79.3142, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 170.0, speed_m_s: 0.0648932, curvature_1_m: -76.6091, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 180.0, speed_m_s: 0.0594353, curvature_1_m: -78.3708, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 190.0, speed_m_s: 0.0545588, curvature_1_m: -81.1801, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0493205, curvature_1_m: -84.8516, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 210.0, speed_m_s: 0.0449674, curvature_1_m: -87.2227, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 220.0, speed_m_s: 0.0402095, curvature_1_m: -90.6858, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 230.0, speed_m_s: 0.0360674, curvature_1_m: -92.4251, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 240.0, speed_m_s: 0.0313311, curvature_1_m: -97.2981, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.026146, curvature_1_m: -103.642, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0301467, curvature_1_m: 104.918, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -240.0, speed_m_s: 0.0361031, curvature_1_m: 97.5559, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -230.0, speed_m_s: 0.0404018, curvature_1_m: 94.8884, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -220.0, speed_m_s: 0.0448872, curvature_1_m: 91.8707, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -210.0, speed_m_s: 0.0494907, curvature_1_m: 88.5373, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0544014, curvature_1_m: 85.1111, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -190.0, speed_m_s: 0.0594955, curvature_1_m: 81.6779, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -180.0, speed_m_s: 0.0647345, curvature_1_m: 78.3589, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -170.0, speed_m_s: 0.0703458, curvature_1_m: 76.0828, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -160.0, speed_m_s: 0.0765216, curvature_1_m: 78.902, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0811994, curvature_1_m: 79.1064, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -140.0, speed_m_s: 0.0837845, curvature_1_m: 77.8968, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -130.0, speed_m_s: 0.0849424, curvature_1_m: 75.2628, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -120.0, speed_m_s: 0.0852175, curvature_1_m: 71.82, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -110.0, speed_m_s: 0.0887365, curvature_1_m: 41.0113, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0896164, curvature_1_m: 32.1087, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -90.0, speed_m_s: 0.0903547, curvature_1_m: 29.9586, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -80.0, speed_m_s: 0.0888049, curvature_1_m: 23.323, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -70.0, speed_m_s: 0.0877886, curvature_1_m: 15.6578, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -60.0, speed_m_s: 0.0889324, curvature_1_m: 13.7382, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0751453, curvature_1_m: 5.93008, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -40.0, speed_m_s: 0.0767066, curvature_1_m: 4.87111, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -30.0, speed_m_s: 0.0775986, curvature_1_m: 3.7676, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -20.0, speed_m_s: 0.0780936, curvature_1_m: 2.56695, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -10.0, speed_m_s: 0.0782384, curvature_1_m: 1.29426, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0781817, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 10.0, speed_m_s: 0.0782384, curvature_1_m: -1.29426, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 20.0, speed_m_s: 0.0780936, curvature_1_m: -2.56695, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 30.0, speed_m_s: 0.0775986, curvature_1_m: -3.7676, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 40.0, speed_m_s: 0.0767066, curvature_1_m: -4.87111, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0751453, curvature_1_m: -5.93008, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 60.0, speed_m_s: 0.0889324, curvature_1_m: -13.7382, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 70.0, speed_m_s: 0.0877886, curvature_1_m: -15.6578, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 80.0, speed_m_s: 0.0888049, curvature_1_m: -23.323, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 90.0, speed_m_s: 0.0903547, curvature_1_m: -29.9586, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0896164, curvature_1_m: -32.1087, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 110.0, speed_m_s: 0.0887365, curvature_1_m: -41.0113, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 120.0, speed_m_s: 0.0852175, curvature_1_m: -71.82, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 130.0, speed_m_s: 0.0849424, curvature_1_m: -75.2628, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 140.0, speed_m_s: 0.0837845, curvature_1_m: -77.8968, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0811994, curvature_1_m: -79.1064, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 160.0, speed_m_s: 0.0765216, curvature_1_m: -78.902, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 170.0, speed_m_s: 0.0703458, curvature_1_m: -76.0828, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 180.0, speed_m_s: 0.0647345, curvature_1_m: -78.3589, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 190.0, speed_m_s: 0.0594955, curvature_1_m: -81.6779, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0544014, curvature_1_m: -85.1111, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 210.0, speed_m_s: 0.0494907, curvature_1_m: -88.5373, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 220.0, speed_m_s: 0.0448872, curvature_1_m: -91.8707, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 230.0, speed_m_s: 0.0404018, curvature_1_m: -94.8884, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 240.0, speed_m_s: 0.0361031, curvature_1_m: -97.5559, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0301467, curvature_1_m: -104.918, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0354836, curvature_1_m: 102.375, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -240.0, speed_m_s: 0.0403144, curvature_1_m: 98.8666, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -230.0, speed_m_s: 0.0447472, curvature_1_m: 95.7337, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -220.0, speed_m_s: 0.0496865, curvature_1_m: 91.6222, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -210.0, speed_m_s: 0.0539745, curvature_1_m: 89.1808, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0592297, curvature_1_m: 85.1034, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -190.0, speed_m_s: 0.064193, curvature_1_m: 81.788, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -180.0, speed_m_s: 0.0697386, curvature_1_m: 78.0803, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -170.0, speed_m_s: 0.075643, curvature_1_m: 74.9865, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -160.0, speed_m_s: 0.0817744, curvature_1_m: 78.2057, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0866858, curvature_1_m: 78.3259, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -140.0, speed_m_s: 0.0895486, curvature_1_m: 77.0814, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -130.0, speed_m_s: 0.0909958, curvature_1_m: 74.3699, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -120.0, speed_m_s: 0.09149, curvature_1_m: 70.8449, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -110.0, speed_m_s: 0.0915634, curvature_1_m: 66.2849, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0945718, curvature_1_m: 36.5895, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -90.0, speed_m_s: 0.0955443, curvature_1_m: 27.4734, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -80.0, speed_m_s: 0.0966651, curvature_1_m: 24.9054, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -70.0, speed_m_s: 0.0976214, curvature_1_m: 22.2778, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -60.0, speed_m_s: 0.0970619, curvature_1_m: 15.8529, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.0976143, curvature_1_m: 9.20685, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -40.0, speed_m_s: 0.0983773, curvature_1_m: 7.62538, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -30.0, speed_m_s: 0.0989465, curvature_1_m: 5.77689, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -20.0, speed_m_s: 0.0995131, curvature_1_m: 3.75281, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -10.0, speed_m_s: 0.100095, curvature_1_m: 1.81249, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.100066, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 10.0, speed_m_s: 0.100095, curvature_1_m: -1.81249, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 20.0, speed_m_s: 0.0995131, curvature_1_m: -3.75281, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 30.0, speed_m_s: 0.0989465, curvature_1_m: -5.77689, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 40.0, speed_m_s: 0.0983773, curvature_1_m: -7.62538, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.0976143, curvature_1_m: -9.20685, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 60.0, speed_m_s: 0.0970619, curvature_1_m: -15.8529, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 70.0, speed_m_s: 0.0976214, curvature_1_m: -22.2778, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 80.0, speed_m_s: 0.0966651, curvature_1_m: -24.9054, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 90.0, speed_m_s: 0.0955443, curvature_1_m: -27.4734, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0945718, curvature_1_m: -36.5895, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 110.0, speed_m_s: 0.0915634, curvature_1_m: -66.2849, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 120.0, speed_m_s: 0.09149, curvature_1_m: -70.8449, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 130.0, speed_m_s: 0.0909958, curvature_1_m: -74.3699, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 140.0, speed_m_s: 0.0895486, curvature_1_m: -77.0814, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0866858, curvature_1_m: -78.3259, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 160.0, speed_m_s: 0.0817744, curvature_1_m: -78.2057, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 170.0, speed_m_s: 0.075643, curvature_1_m: -74.9865, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 180.0, speed_m_s: 0.0697386, curvature_1_m: -78.0803, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 190.0, speed_m_s: 0.064193, curvature_1_m: -81.788, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0592297, curvature_1_m: -85.1034, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 210.0, speed_m_s: 0.0539745, curvature_1_m: -89.1808, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 220.0, speed_m_s: 0.0496865, curvature_1_m: -91.6222, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 230.0, speed_m_s: 0.0447472, curvature_1_m: -95.7337, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 240.0, speed_m_s: 0.0403144, curvature_1_m: -98.8666, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0354836, curvature_1_m: -102.375, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0398196, curvature_1_m: 102.484, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -240.0, speed_m_s: 0.0443219, curvature_1_m: 99.8398, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -230.0, speed_m_s: 0.048791, curvature_1_m: 96.5984, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -220.0, speed_m_s: 0.0539342, curvature_1_m: 92.0508, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -210.0, speed_m_s: 0.0581799, curvature_1_m: 89.4259, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0637176, curvature_1_m: 84.9822, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -190.0, speed_m_s: 0.0687125, curvature_1_m: 81.5276, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -180.0, speed_m_s: 0.0743982, curvature_1_m: 77.6269, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -170.0, speed_m_s: 0.0805832, curvature_1_m: 73.8197, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -160.0, speed_m_s: 0.0866721, curvature_1_m: 77.196, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0918946, curvature_1_m: 77.3105, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -140.0, speed_m_s: 0.0950917, curvature_1_m: 75.8612, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -130.0, speed_m_s: 0.0969633, curvature_1_m: 73.0487, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -120.0, speed_m_s: 0.0979347, curvature_1_m: 69.1635, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -110.0, speed_m_s: 0.0982515, curvature_1_m: 64.8527, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0985706, curvature_1_m: 59.3241, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -90.0, speed_m_s: 0.101324, curvature_1_m: 31.1239, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -80.0, speed_m_s: 0.102834, curvature_1_m: 22.1712, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -70.0, speed_m_s: 0.104829, curvature_1_m: 19.5669, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -60.0, speed_m_s: 0.106551, curvature_1_m: 16.8633, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.10797, curvature_1_m: 14.0437, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -40.0, speed_m_s: 0.109643, curvature_1_m: 10.8772, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -30.0, speed_m_s: 0.1077, curvature_1_m: 6.56244, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -20.0, speed_m_s: 0.105314, curvature_1_m: 2.97495, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -10.0, speed_m_s: 0.105368, curvature_1_m: 1.47932, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.105243, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 10.0, speed_m_s: 0.105368, curvature_1_m: -1.47932, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 20.0, speed_m_s: 0.105314, curvature_1_m: -2.97495, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 30.0, speed_m_s: 0.1077, curvature_1_m: -6.56244, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 40.0, speed_m_s: 0.109643, curvature_1_m: -10.8772, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.10797, curvature_1_m: -14.0437, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 60.0, speed_m_s: 0.106551, curvature_1_m: -16.8633, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 70.0, speed_m_s: 0.104829, curvature_1_m: -19.5669, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 80.0, speed_m_s: 0.102834, curvature_1_m: -22.1712, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 90.0, speed_m_s: 0.101324, curvature_1_m: -31.1239, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0985706, curvature_1_m: -59.3241, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 110.0, speed_m_s: 0.0982515, curvature_1_m: -64.8527, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 120.0, speed_m_s: 0.0979347, curvature_1_m: -69.1635, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 130.0, speed_m_s: 0.0969633, curvature_1_m: -73.0487, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 140.0, speed_m_s: 0.0950917, curvature_1_m: -75.8612, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0918946, curvature_1_m: -77.3105, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 160.0, speed_m_s: 0.0866721, curvature_1_m: -77.196, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 170.0, speed_m_s: 0.0805832, curvature_1_m: -73.8197, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 180.0, speed_m_s: 0.0743982, curvature_1_m: -77.6269, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 190.0, speed_m_s: 0.0687125, curvature_1_m: -81.5276, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0637176, curvature_1_m: -84.9822, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 210.0, speed_m_s: 0.0581799, curvature_1_m: -89.4259, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 220.0, speed_m_s: 0.0539342, curvature_1_m: -92.0508, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 230.0, speed_m_s: 0.048791, curvature_1_m: -96.5984, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 240.0, speed_m_s: 0.0443219, curvature_1_m: -99.8398, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0398196, curvature_1_m: -102.484, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0437752, curvature_1_m: 102.752, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -240.0, speed_m_s: 0.0480891, curvature_1_m: 100.178, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -230.0, speed_m_s: 0.0533764, curvature_1_m: 95.1519, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -220.0, speed_m_s: 0.057559, curvature_1_m: 92.5333, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -210.0, speed_m_s: 0.0622036, curvature_1_m: 89.2962, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0679045, curvature_1_m: 84.6614, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -190.0, speed_m_s: 0.0729824, curvature_1_m: 80.9987, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -180.0, speed_m_s: 0.0787175, curvature_1_m: 77.0244, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -170.0, speed_m_s: 0.0851183, curvature_1_m: 72.8247, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -160.0, speed_m_s: 0.0912297, curvature_1_m: 75.8133, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0966657, curvature_1_m: 76.1142, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -140.0, speed_m_s: 0.100499, curvature_1_m: 74.2446, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -130.0, speed_m_s: 0.102869, curvature_1_m: 71.3525, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -120.0, speed_m_s: 0.104054, curvature_1_m: 67.9182, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -110.0, speed_m_s: 0.105153, curvature_1_m: 62.8927, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.105861, curvature_1_m: 57.5761, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -90.0, speed_m_s: 0.106638, curvature_1_m: 51.6087, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -80.0, speed_m_s: 0.109877, curvature_1_m: 25.0505, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -70.0, speed_m_s: 0.112253, curvature_1_m: 21.7828, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -60.0, speed_m_s: 0.11417, curvature_1_m: 14.5013, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.116221, curvature_1_m: 11.8079, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -40.0, speed_m_s: 0.117378, curvature_1_m: 9.38209, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -30.0, speed_m_s: 0.118102, curvature_1_m: 7.01839, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -20.0, speed_m_s: 0.118762, curvature_1_m: 4.6266, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -10.0, speed_m_s: 0.119524, curvature_1_m: 2.25941, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.12035, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 10.0, speed_m_s: 0.119524, curvature_1_m: -2.25941, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 20.0, speed_m_s: 0.118762, curvature_1_m: -4.6266, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 30.0, speed_m_s: 0.118102, curvature_1_m: -7.01839, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 40.0, speed_m_s: 0.117378, curvature_1_m: -9.38209, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.116221, curvature_1_m: -11.8079, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 60.0, speed_m_s: 0.11417, curvature_1_m: -14.5013, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 70.0, speed_m_s: 0.112253, curvature_1_m: -21.7828, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 80.0, speed_m_s: 0.109877, curvature_1_m: -25.0505, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 90.0, speed_m_s: 0.106638, curvature_1_m: -51.6087, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.105861, curvature_1_m: -57.5761, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 110.0, speed_m_s: 0.105153, curvature_1_m: -62.8927, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 120.0, speed_m_s: 0.104054, curvature_1_m: -67.9182, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 130.0, speed_m_s: 0.102869, curvature_1_m: -71.3525, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 140.0, speed_m_s: 0.100499, curvature_1_m: -74.2446, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0966657, curvature_1_m: -76.1142, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 160.0, speed_m_s: 0.0912297, curvature_1_m: -75.8133, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 170.0, speed_m_s: 0.0851183, curvature_1_m: -72.8247, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 180.0, speed_m_s: 0.0787175, curvature_1_m: -77.0244, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 190.0, speed_m_s: 0.0729824, curvature_1_m: -80.9987, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0679045, curvature_1_m: -84.6614, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 210.0, speed_m_s: 0.0622036, curvature_1_m: -89.2962, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 220.0, speed_m_s: 0.057559, curvature_1_m: -92.5333, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 230.0, speed_m_s: 0.0533764, curvature_1_m: -95.1519, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 240.0, speed_m_s: 0.0480891, curvature_1_m: -100.178, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0437752, curvature_1_m: -102.752, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0470594, curvature_1_m: 103.65, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -240.0, speed_m_s: 0.0518065, curvature_1_m: 99.944, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -230.0, speed_m_s: 0.0571315, curvature_1_m: 94.9619, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -220.0, speed_m_s: 0.0612249, curvature_1_m: 92.4077, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -210.0, speed_m_s: 0.0659994, curvature_1_m: 88.9255, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0717496, curvature_1_m: 84.2346, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -190.0, speed_m_s: 0.0771704, curvature_1_m: 80.1547, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -180.0, speed_m_s: 0.082742, curvature_1_m: 76.2889, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -170.0, speed_m_s: 0.0892234, curvature_1_m: 71.8864, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -160.0, speed_m_s: 0.0954757, curvature_1_m: 74.1406, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.100847, curvature_1_m: 75.4835, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -140.0, speed_m_s: 0.105518, curvature_1_m: 73.4348, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -130.0, speed_m_s: 0.10848, curvature_1_m: 69.9351, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -120.0, speed_m_s: 0.110446, curvature_1_m: 65.8242, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -110.0, speed_m_s: 0.111919, curvature_1_m: 61.0537, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.113191, curvature_1_m: 55.7325, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -90.0, speed_m_s: 0.114688, curvature_1_m: 49.6649, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -80.0, speed_m_s: 0.116531, curvature_1_m: 43.1967, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -70.0, speed_m_s: 0.119632, curvature_1_m: 22.3038, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -60.0, speed_m_s: 0.122371, curvature_1_m: 16.2403, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.125006, curvature_1_m: 13.0826, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -40.0, speed_m_s: 0.124345, curvature_1_m: 8.20654, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -30.0, speed_m_s: 0.12521, curvature_1_m: 6.156, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -20.0, speed_m_s: 0.125867, curvature_1_m: 4.07414, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -10.0, speed_m_s: 0.126575, curvature_1_m: 1.98822, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.12811, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 10.0, speed_m_s: 0.126575, curvature_1_m: -1.98822, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 20.0, speed_m_s: 0.125867, curvature_1_m: -4.07414, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 30.0, speed_m_s: 0.12521, curvature_1_m: -6.156, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 40.0, speed_m_s: 0.124345, curvature_1_m: -8.20654, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.125006, curvature_1_m: -13.0826, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 60.0, speed_m_s: 0.122371, curvature_1_m: -16.2403, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 70.0, speed_m_s: 0.119632, curvature_1_m: -22.3038, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 80.0, speed_m_s: 0.116531, curvature_1_m: -43.1967, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 90.0, speed_m_s: 0.114688, curvature_1_m: -49.6649, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.113191, curvature_1_m: -55.7325, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 110.0, speed_m_s: 0.111919, curvature_1_m: -61.0537, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 120.0, speed_m_s: 0.110446, curvature_1_m: -65.8242, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 130.0, speed_m_s: 0.10848, curvature_1_m: -69.9351, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 140.0, speed_m_s: 0.105518, curvature_1_m: -73.4348, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.100847, curvature_1_m: -75.4835, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 160.0, speed_m_s: 0.0954757, curvature_1_m: -74.1406, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 170.0, speed_m_s: 0.0892234, curvature_1_m: -71.8864, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 180.0, speed_m_s: 0.082742, curvature_1_m: -76.2889, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 190.0, speed_m_s: 0.0771704, curvature_1_m: -80.1547, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0717496, curvature_1_m: -84.2346, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 210.0, speed_m_s: 0.0659994, curvature_1_m: -88.9255, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 220.0, speed_m_s: 0.0612249, curvature_1_m: -92.4077, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 230.0, speed_m_s: 0.0571315, curvature_1_m: -94.9619, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 240.0, speed_m_s: 0.0518065, curvature_1_m: -99.944, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0470594, curvature_1_m: -103.65, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.050512, curvature_1_m: 103.659, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -240.0, speed_m_s: 0.0549454, curvature_1_m: 100.54, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -230.0, speed_m_s: 0.060595, curvature_1_m: 94.6693, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -220.0, speed_m_s: 0.0647499, curvature_1_m: 91.9246, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -210.0, speed_m_s: 0.0695947, curvature_1_m: 88.3111, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0755209, curvature_1_m: 83.3027, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -190.0, speed_m_s: 0.0813795, curvature_1_m: 78.9995, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -180.0, speed_m_s: 0.0866867, curvature_1_m: 75.1923, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -170.0, speed_m_s: 0.0929989, curvature_1_m: 70.8628, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -160.0, speed_m_s: 0.0994688, curvature_1_m: 72.1353, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.105059, curvature_1_m: 72.9035, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -140.0, speed_m_s: 0.110256, curvature_1_m: 70.9738, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -130.0, speed_m_s: 0.113871, curvature_1_m: 68.3862, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -120.0, speed_m_s: 0.116549, curvature_1_m: 63.7309, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -110.0, speed_m_s: 0.118618, curvature_1_m: 59.1617, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.120592, curvature_1_m: 53.7155, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -90.0, speed_m_s: 0.122877, curvature_1_m: 47.5765, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -80.0, speed_m_s: 0.12553, curvature_1_m: 41.1178, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -70.0, speed_m_s: 0.128353, curvature_1_m: 34.7982, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -60.0, speed_m_s: 0.13238, curvature_1_m: 28.1281, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.134335, curvature_1_m: 13.1024, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -40.0, speed_m_s: 0.134437, curvature_1_m: 9.1181, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -30.0, speed_m_s: 0.135427, curvature_1_m: 6.79778, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -20.0, speed_m_s: 0.136267, curvature_1_m: 4.45251, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -10.0, speed_m_s: 0.137412, curvature_1_m: 2.11833, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.139519, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 10.0, speed_m_s: 0.137412, curvature_1_m: -2.11833, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 20.0, speed_m_s: 0.136267, curvature_1_m: -4.45251, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 30.0, speed_m_s: 0.135427, curvature_1_m: -6.79778, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 40.0, speed_m_s: 0.134437, curvature_1_m: -9.1181, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.134335, curvature_1_m: -13.1024, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 60.0, speed_m_s: 0.13238, curvature_1_m: -28.1281, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 70.0, speed_m_s: 0.128353, curvature_1_m: -34.7982, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 80.0, speed_m_s: 0.12553, curvature_1_m: -41.1178, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 90.0, speed_m_s: 0.122877, curvature_1_m: -47.5765, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.120592, curvature_1_m: -53.7155, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 110.0, speed_m_s: 0.118618, curvature_1_m: -59.1617, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 120.0, speed_m_s: 0.116549, curvature_1_m: -63.7309, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 130.0, speed_m_s: 0.113871, curvature_1_m: -68.3862, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 140.0, speed_m_s: 0.110256, curvature_1_m: -70.9738, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.105059, curvature_1_m: -72.9035, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 160.0, speed_m_s: 0.0994688, curvature_1_m: -72.1353, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 170.0, speed_m_s: 0.0929989, curvature_1_m: -70.8628, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 180.0, speed_m_s: 0.0866867, curvature_1_m: -75.1923, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 190.0, speed_m_s: 0.0813795, curvature_1_m: -78.9995, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0755209, curvature_1_m: -83.3027, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 210.0, speed_m_s: 0.0695947, curvature_1_m: -88.3111, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 220.0, speed_m_s: 0.0647499, curvature_1_m: -91.9246, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 230.0, speed_m_s: 0.060595, curvature_1_m: -94.6693, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 240.0, speed_m_s: 0.0549454, curvature_1_m: -100.54, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.050512, curvature_1_m: -103.659, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0536723, curvature_1_m: 103.3, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -240.0, speed_m_s: 0.0581713, curvature_1_m: 100.106, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -230.0, speed_m_s: 0.0639709, curvature_1_m: 94.0571, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -220.0, speed_m_s: 0.0685094, curvature_1_m: 90.7425, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -210.0, speed_m_s: 0.0728926, curvature_1_m: 87.4896, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0784255, curvature_1_m: 83.1346, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -190.0, speed_m_s: 0.0849563, curvature_1_m: 77.8625, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -180.0, speed_m_s: 0.0909713, curvature_1_m: 73.6075, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -170.0, speed_m_s: 0.096779, curvature_1_m: 69.5332, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -160.0, speed_m_s: 0.103223, curvature_1_m: 69.9318, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.10863, curvature_1_m: 71.5855, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -140.0, speed_m_s: 0.114419, curvature_1_m: 69.2362, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -130.0, speed_m_s: 0.1192, curvature_1_m: 65.837, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -120.0, speed_m_s: 0.122517, curvature_1_m: 61.7269, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -110.0, speed_m_s: 0.125322, curvature_1_m: 57.0645, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.128063, curvature_1_m: 51.5045, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -90.0, speed_m_s: 0.131193, curvature_1_m: 45.3262, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -80.0, speed_m_s: 0.134656, curvature_1_m: 38.9558, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -70.0, speed_m_s: 0.138408, curvature_1_m: 32.6969, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -60.0, speed_m_s: 0.143068, curvature_1_m: 26.3508, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.146228, curvature_1_m: 21.1414, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -40.0, speed_m_s: 0.149185, curvature_1_m: 16.3359, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -30.0, speed_m_s: 0.151867, curvature_1_m: 11.8902, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -20.0, speed_m_s: 0.154649, curvature_1_m: 7.67539, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -10.0, speed_m_s: 0.152851, curvature_1_m: 2.41487, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.153374, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 10.0, speed_m_s: 0.152851, curvature_1_m: -2.41487, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 20.0, speed_m_s: 0.154649, curvature_1_m: -7.67539, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 30.0, speed_m_s: 0.151867, curvature_1_m: -11.8902, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 40.0, speed_m_s: 0.149185, curvature_1_m: -16.3359, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.146228, curvature_1_m: -21.1414, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 60.0, speed_m_s: 0.143068, curvature_1_m: -26.3508, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 70.0, speed_m_s: 0.138408, curvature_1_m: -32.6969, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 80.0, speed_m_s: 0.134656, curvature_1_m: -38.9558, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 90.0, speed_m_s: 0.131193, curvature_1_m: -45.3262, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.128063, curvature_1_m: -51.5045, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 110.0, speed_m_s: 0.125322, curvature_1_m: -57.0645, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 120.0, speed_m_s: 0.122517, curvature_1_m: -61.7269, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 130.0, speed_m_s: 0.1192, curvature_1_m: -65.837, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 140.0, speed_m_s: 0.114419, curvature_1_m: -69.2362, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.10863, curvature_1_m: -71.5855, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 160.0, speed_m_s: 0.103223, curvature_1_m: -69.9318, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 170.0, speed_m_s: 0.096779, curvature_1_m: -69.5332, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 180.0, speed_m_s: 0.0909713, curvature_1_m: -73.6075, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 190.0, speed_m_s: 0.0849563, curvature_1_m: -77.8625, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0784255, curvature_1_m: -83.1346, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 210.0, speed_m_s: 0.0728926, curvature_1_m: -87.4896, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 220.0, speed_m_s: 0.0685094, curvature_1_m: -90.7425, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 230.0, speed_m_s: 0.0639709, curvature_1_m: -94.0571, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 240.0, speed_m_s: 0.0581713, curvature_1_m: -100.106, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0536669, curvature_1_m: -103.31, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 6.56291, speed_m_s: 0.0015134}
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
    - [189.25532298278137, 155.2413125703755, 123.98566580332444, 101.13478311650022, 92.0081317630706, 73.65792002708898,
      36.27858671910944, 36.27858671910944, 36.27858671910944, 36.27858671910944, 36.27858671910944, 36.27858671910944, 36.27858671910944,
      36.27858671910944, 36.27858671910944, 36.27858671910944, 36.27858671910944, 36.27858671910944, 36.27858671910944, 36.27858671910944,
      36.27858671910944, 34.01368864372054, 10.954926198625671, 10.954926198625671, 10.954926198625671, 5.115907697472721e-13,
      -10.954926198625074, -10.954926198625074, -10.954926198625074, -34.01368864369924, -36.27858671928038, -36.27858671928038,
      -36.27858671928038, -36.27858671928038, -36.27858671928038, -36.27858671928038, -36.27858671928038, -36.27858671928038,
      -36.27858671928038, -36.27858671928038, -36.27858671928038, -36.27858671928038, -36.27858671928038, -36.27858671928038,
      -36.27858671928038, -73.65792002713374, -92.00813176212931, -101.13478311940729, -123.98566581213599, -155.24131258434204,
      -189.25532300120943]
    - [133.44809338172178, 115.87090773443978, 91.9039858402821, 59.71988694221096, 42.90771026253624, 40.87603096548342,
      40.87603096548342, 40.87603096548342, 40.87603096548342, 40.87603096548342, 40.87603096548342, 40.87603096548342, 40.87603096548342,
      40.87603096548342, 40.87603096548342, 40.87603096548342, 40.87603096548342, 36.52480362375428, 36.52480362375428, 36.52480362375428,
      36.52480362375428, 36.52480362375428, 20.182865775572097, 14.09623165367698, 11.482965344552284, -3.0269120543380268e-12,
      -11.482965344546919, -14.096231653672838, -20.182865775616598, -36.524803623912184, -36.524803623912184, -36.524803623912184,
      -36.524803623912184, -36.524803623912184, -40.876030968316165, -40.876030968316165, -40.876030968316165, -40.876030968316165,
      -40.876030968316165, -40.876030968316165, -40.876030968316165, -40.876030968316165, -40.876030968316165, -40.876030968316165,
      -40.876030968316165, -40.876030968316165, -42.90771026553482, -59.719886946577375, -91.90398584510618, -115.87090774015226,
      -133.4480933892878]
    - [75.06618028978983, 73.77097937389624, 60.40017866374167, 42.38968166834029, 42.38968166834029, 42.38968166834029, 42.38968166834029,
      42.38968166834029, 42.38968166834029, 42.38968166834029, 42.38968166834029, 42.38968166834029, 42.38968166834029, 42.38968166834029,
      42.38968166834029, 42.38968166834029, 42.38968166834029, 35.632034990322296, 35.632034990322296, 35.632034990322296,
      35.632034990322296, 35.632034990322296, 27.924639121924006, 13.973251452691102, 7.311399966599382, -3.410605131648481e-13,
      -7.31139996660184, -13.973251452690768, -27.92463912193357, -35.632034990287494, -35.632034990287494, -35.632034990287494,
      -35.632034990287494, -35.632034990287494, -42.389681668196694, -42.389681668196694, -42.389681668196694, -42.389681668196694,
      -42.389681668196694, -42.389681668196694, -42.389681668196694, -42.389681668196694, -42.389681668196694, -42.389681668196694,
      -42.389681668196694, -42.389681668196694, -42.389681668196694, -42.389681668196694, -60.40017866164317, -73.77097937078122,
      -75.06618028718721]
    - [49.90444760830876, 49.90444760830876, 49.90444760830876, 49.90444760830876, 49.90444760830876, 49.90444760830876, 49.90444760830876,
      49.90444760830876, 49.90444760830876, 49.90444760830876, 49.90444760830876, 49.90444760830876, 49.90444760830876, 49.90444760830876,
      49.90444760830876, 40.69245612404795, 36.75123425000366, 31.30837595246029, 31.30837595246029, 31.30837595246029, 31.30837595246029,
      31.30837595246029, 31.30837595246029, 18.39289696264467, 8.240289276054632, 3.907985046680551e-13, -8.240289276054014,
      -18.392896962642176, -31.308375952464985, -31.308375952464985, -31.308375952464985, -31.308375952464985, -31.308375952464985,
      -31.308375952464985, -36.751234251458385, -40.69245612324423, -49.904447596548934, -49.904447596548934, -49.904447596548934,
      -49.904447596548934, -49.904447596548934, -49.904447596548934, -49.904447596548934, -49.904447596548934, -49.904447596548934,
      -49.904447596548934, -49.904447596548934, -49.904447596548934, -49.904447596548934, -49.904447596548934, -49.904447596548934]
    - [62.88759610220665, 62.88759610220665, 62.88759610220665, 62.88759610220665, 62.88759610220665, 62.88759610220665, 62.88759610220665,
      62.88759610220665, 62.88759610220665, 62.88759610220665, 62.88759610220665, 62.88759610220665, 62.88759610220665, 62.88759610220665,
      45.88757060866282, 32.672422559406726, 32.672422559406726, 27.455445643600157, 27.455445643600157, 26.897692024046727,
      25.19643843328589, 23.76723722275348, 21.88833511191507, 19.64216658793898, 12.058461889457874, -9.734435479913373e-13,
      -12.05846188945818, -19.642166587938533, -21.888335111913058, -23.76723722275453, -25.1964384332791, -26.897692024068277,
      -27.45544564355213, -27.45544564355213, -32.672422559712324, -32.672422559712324, -45.887570601564725, -62.887596084980665,
      -62.887596084980665, -62.887596084980665, -62.887596084980665, -62.887596084980665, -62.887596084980665, -62.887596084980665,
      -62.887596084980665, -62.887596084980665, -62.887596084980665, -62.887596084980665, -62.887596084980665, -62.887596084980665,
      -62.887596084980665]
    - [73.33636283337881, 73.33636283337881, 73.33636283337881, 73.33636283337881, 73.33636283337881, 73.33636283337881, 73.33636283337881,
      73.33636283337881, 73.33636283337881, 73.33636283337881, 73.33636283337881, 73.33636283337881, 73.33636283337881, 73.33636283337881,
      32.98872868779401, 32.98872868779401, 32.98872868779401, 25.73759024749814, 22.57240012056004, 22.57240012056004, 20.86707026671258,
      19.18752955932949, 15.891807087136923, 10.630186128697517, 4.303566300600295, -2.4513724383723456e-13, -4.30356630060135,
      -10.630186128697193, -15.8918070871356, -19.187529559330862, -20.867070266706783, -22.572400120564993, -22.572400120564993,
      -25.737590247518327, -32.988728688039785, -32.988728688039785, -32.988728688039785, -73.3363628520328, -73.3363628520328,
      -73.3363628520328, -73.3363628520328, -73.3363628520328, -73.3363628520328, -73.3363628520328, -73.3363628520328, -73.3363628520328,
      -73.3363628520328, -73.3363628520328, -73.3363628520328, -73.3363628520328, -73.3363628520328]
    - [85.5367262733281, 85.5367262733281, 85.5367262733281, 85.5367262733281, 84.93494960865684, 78.93027258524742, 77.08875483703352,
      77.08875483703352, 77.08875483703352, 77.08875483703352, 77.08875483703352, 77.08875483703352, 77.08875483703352, 71.92867408165691,
      29.84632592996828, 29.84632592996828, 29.84632592996828, 21.43020801167267, 18.760338487197394, 18.760338487197394,
      16.051398851356446, 14.362831858686722, 11.329828327252645, 7.384743996827101, 3.8860178685957187, 3.765876499528531e-13,
      -3.8860178685959283, -7.384743996828362, -11.32982832725358, -14.362831858687123, -16.05139885135671, -18.76033848719829,
      -18.76033848719829, -21.430208011649597, -29.846325929552336, -29.846325929552336, -29.846325929552336, -71.92867408403367,
      -77.08875483804316, -77.08875483804316, -77.08875483804316, -77.08875483804316, -77.08875483804316, -77.08875483804316,
      -77.08875483804316, -78.93027257890506, -84.93494952805858, -85.53672670400844, -85.53672670400844, -85.53672670400844,
      -85.53672670400844]
    - [95.62417789790618, 95.62417789790618, 95.62417789790618, 91.01350217344127, 83.70047830930336, 82.22528333774468, 80.56462690058827,
      78.94015246153566, 78.94015246153566, 78.94015246153566, 78.94015246153566, 78.94015246153566, 78.94015246153566, 68.07116272966032,
      34.52664930189441, 29.829620213755227, 29.829620213755227, 21.92329836034914, 16.164987738390753, 16.164987738390753,
      13.728690709059794, 11.699442364373922, 8.282640366046465, 5.265537217483043, 2.6689892285306485, -7.531752999057062e-13,
      -2.6689892285297816, -5.265537217481544, -8.282640366044326, -11.699442364374875, -13.728690709061084, -16.164987738387616,
      -16.164987738387616, -21.923298360419665, -29.829620214161878, -29.829620214161878, -34.5266492990109, -68.07116272697407,
      -78.94015246322542, -78.94015246322542, -78.94015246322542, -78.94015246322542, -78.94015246322542, -78.94015246322542,
      -80.56462687617605, -82.22528334413472, -83.70047833260439, -91.01350201466485, -95.62417854193431, -95.62417854193431,
      -95.62417854193431]
    - [100.90643488710067, 100.90643488710067, 97.53460365121384, 89.26740779986255, 87.52966629020821, 86.74854509059037,
      83.66897310651649, 79.14776523407419, 79.14776523407419, 79.14776523407419, 79.14776523407419, 79.14776523407419, 79.14776523407419,
      68.71686666453041, 38.435635467689906, 31.468322273515362, 31.246079479790204, 25.51448020900134, 15.183165620135284,
      11.850197582387608, 11.850197582387608, 8.989031579507476, 6.4207876835883795, 4.606711890563119, 2.3536315530822876,
      2.4868995751603507e-13, -2.353631553081428, -4.606711890564334, -6.420787683590497, -8.989031579508108, -11.850197582389292,
      -11.850197582389292, -15.183165620137693, -25.51448020895336, -31.246079479727634, -31.468322273572397, -38.43563546807266,
      -68.71686666566755, -79.14776522833812, -79.14776522833812, -79.14776522833812, -79.14776522833812, -79.14776522833812,
      -79.14776522833812, -83.66897313190246, -86.74854516913072, -87.52966627555172, -89.26740747465499, -97.53460409765253,
      -100.90643269731416, -100.90643269731416]
    - [104.73162907401733, 101.10688097816539, 96.33238193193954, 92.14382592203133, 91.52815301976655, 86.40337901077098,
      85.0395241452937, 79.10282840743993, 78.76022304722123, 78.76022304722123, 78.76022304722123, 78.76022304722123, 78.76022304722123,
      77.3364377569934, 52.40046198709275, 32.279520724296916, 32.11988851714804, 21.871719623422827, 15.98747592111122, 10.78181721973317,
      7.212490771108541, 6.315568535779285, 4.702366200538293, 2.928666614701207, 1.404677986963371, 6.323830348264892e-13,
      -1.40467798696249, -2.92866661469931, -4.702366200536758, -6.315568535779214, -7.212490771106836, -10.781817219731963,
      -15.987475921082748, -21.871719623456457, -32.11988851714297, -32.27952072379192, -52.400461987475026, -77.33643775948967,
      -78.76022304581946, -78.76022304581946, -78.76022304581946, -78.76022304581946, -78.76022304581946, -79.10282843675049,
      -85.03952420580652, -86.40337863075207, -91.52815314680618, -92.14382626608915, -96.33238351037679, -101.1068796369446,
      -104.73163554847301]
    - [104.90527989994833, 100.1783735914177, 97.17943064659102, 95.45187958761754, 91.71554762241591, 88.2941095243552, 84.82937472943144,
      80.19411044282849, 78.43787269677054, 78.43787269677054, 78.43787269677054, 78.43787269677054, 75.89231624649214, 75.88193561130626,
      64.38610508405804, 32.29565261337484, 26.881703522102583, 26.881703522102583, 22.64851804927497, 17.525253869789708,
      4.079512379115748, 3.4464429092074127, 3.4464429092074127, 3.0965239115141188, 1.566775641386279, -1.2221335055073723e-12,
      -1.5667756413869895, -3.096523911514595, -3.4464429092061977, -3.4464429092061977, -4.079512379115677, -17.525253869806072,
      -22.648518049260936, -26.881703522142693, -26.881703522142693, -32.295652613444894, -64.38610508366989, -75.88193561205966,
      -75.89231624855694, -78.43787269618807, -78.43787269618807, -78.43787269618807, -78.43787269618807, -80.19411047813313,
      -84.82937440563354, -88.29411020569206, -91.71554847844021, -95.45187697596754, -97.17943066456456, -100.17836828206191,
      -104.90526315257011]
    - [101.20842277350337, 100.86843576381958, 99.7151393860625, 96.43934081770463, 90.40118371181131, 89.30549575537906,
      84.19561991224275, 80.46809543311585, 77.47471207316039, 77.47471207316039, 77.47471207316039, 77.47471207316039, 76.36243634130138,
      71.94025719528301, 71.94025719528301, 55.42561465105, 28.097765546819485, 23.26079237061053, 23.26079237061053, 20.271590839066178,
      12.546195471019686, 11.449292374610842, 7.434852608974232, 3.282579468688567, 1.695354219563427, 5.471179065352771e-13,
      -1.695354219563285, -3.2825794686900593, -7.434852608973024, -11.449292374610451, -12.546195471011771, -20.271590839072523,
      -23.260792370577654, -23.260792370577654, -28.09776554682194, -55.42561465153497, -71.94025719527457, -71.94025719527457,
      -76.3624363393216, -77.47471207440336, -77.47471207440336, -77.47471207440336, -77.47471207440336, -80.46809539756202,
      -84.195620159623, -89.30549610032791, -90.40117865155477, -96.43934801558837, -99.71514016584639, -100.86845176059636,
      -101.20846287044688]
    - [102.8971890110995, 102.6467969426787, 100.42905769018876, 95.5178679729494, 92.14135002844137, 89.20619112815346, 83.70096170692064,
      80.36719516712698, 76.03690725856434, 76.03690725856434, 76.03690725856434, 76.03690725856434, 74.15797525550607, 69.49656734182048,
      66.1501758938449, 65.60302708182724, 49.28390184970772, 21.543153821634647, 17.025358938889212, 16.41499376320123, 14.247434817152417,
      11.73008413765482, 7.426180980180469, 3.6124547959578877, 1.881239452280397, -8.526512829121202e-14, -1.8812394522807239,
      -3.6124547959577953, -7.426180980179787, -11.730084137654607, -14.247434817147699, -16.414993763199277, -17.02535893892282,
      -21.543153821655608, -49.28390184964016, -65.60302708190568, -66.15017589304423, -69.49656734316576, -74.15797525382737,
      -76.03690726300317, -76.03690726300317, -76.03690726300317, -76.03690726300317, -80.367195115617, -83.70096167832824,
      -89.20619001081772, -92.14135488205714, -95.51788104050019, -100.4289834360933, -102.64686238719995, -102.89709190318733]
    - [103.3257842718237, 103.3257842718237, 99.50745884462219, 93.53126411873497, 92.67843542772717, 88.59691345321866, 83.21813087258889,
      79.89952533861037, 74.82167660513795, 74.82167660513795, 74.82167660513795, 74.82167660513795, 72.91902855446881, 68.99647423761107,
      63.49048827145112, 57.64628025528302, 56.66430370487066, 43.54166831858249, 23.34345567600203, 11.73365361796813, 11.508551980165734,
      8.119196432768355, 6.512970352575593, 5.155153937919373, 2.536064113514904, 2.0605739337042905e-13, -2.536064113514456,
      -5.155153937917326, -6.512970352574534, -8.119196432769606, -11.508551980165862, -11.733653617966084, -23.3434556760554,
      -43.54166831868128, -56.664303704750914, -57.64628025546899, -63.49048827095175, -68.99647423827983, -72.91902855319275,
      -74.82167660367287, -74.82167660367287, -74.82167660367287, -74.82167660367287, -79.89952534394828, -83.21813122507216,
      -88.59691414971178, -92.67843219953284, -93.53123907822012, -99.50747806861212, -103.32605257731065, -103.32605257731065]
    - [104.01344172358866, 104.01344172358866, 100.4847739428883, 93.81839680282624, 92.27227051170927, 88.01085529953657,
      82.03573929514938, 78.73708728573328, 72.8549038612596, 72.8549038612596, 72.8549038612596, 72.8549038612596, 71.09278371689788,
      66.398117909761, 62.017897006648155, 55.982278138781886, 50.332970442031005, 45.53109868262984, 36.07615069968622, 28.680929239124865,
      14.839770279602881, 7.833203945003426, 6.245927991448056, 3.5429181418372977, 1.563984080603909, 6.963318810448982e-13,
      -1.5639840806033618, -3.5429181418364237, -6.245927991447175, -7.8332039450015, -14.839770279600984, -28.680929239125504,
      -36.0761506996787, -45.53109868267688, -50.332970441973714, -55.98227813896075, -62.01789700648732, -66.39811791008911,
      -71.09278371680679, -72.8549038671525, -72.8549038671525, -72.8549038671525, -72.8549038671525, -78.73708725161794,
      -82.03573864513146, -88.01085379344934, -92.27227645890063, -93.81843201969926, -100.48489109115039, -104.01256761277739,
      -104.01256761277739]
    - [103.49033201327076, 103.49033201327076, 100.49420236437324, 93.66372619243097, 91.08195097650193, 87.21575970893286,
      81.49817139304483, 77.54070920388257, 72.35660248029244, 70.65345858382284, 70.65345858382284, 70.65345858382284, 68.9352354014593,
      64.85823582860115, 60.31086970459668, 55.54217903058107, 47.29150064324719, 41.35530314826995, 41.05257607549529, 37.05952578037701,
      18.191515150237834, 9.933569804104856, 8.77785573841146, 6.0747941879414, 2.7519720833916423, -6.323830348264892e-13,
      -2.7519720833931487, -6.074794187942814, -8.777855738412654, -9.933569804105247, -18.191515150241713, -37.0595257803772,
      -41.0525760754686, -41.35530314824313, -47.29150064323151, -55.542179030487155, -60.31086970465761, -64.85823582868639,
      -68.93523540028778, -70.65345857804684, -70.65345857804684, -70.65345857804684, -72.35660250345515, -77.54070917671524,
      -81.49817232987655, -87.21576259125533, -91.08193816396471, -93.663707966771, -100.49387731735142, -103.49180675166288,
      -103.49180675166288]
    - [103.32448710597997, 103.32448710597997, 100.2243118039934, 92.95203346299394, 90.4808772215465, 87.1962829469392, 81.9677406178632,
      76.92489561970962, 71.28684227143202, 70.22238839760583, 70.22238839760583, 70.22238839760583, 68.5511089175914, 63.58809750174332,
      59.606560258222146, 54.00797906606833, 47.813261070086995, 40.90927577391162, 34.73167692947811, 27.699605480452007,
      22.025300424702507, 17.077018815430208, 12.261184659980898, 8.498109045158088, 1.8720660934877742, -2.8421709430404007e-13,
      -1.8720660934883, -8.498109045158174, -12.261184659982533, -17.07701881542752, -22.02530042471256, -27.699605480427415,
      -34.731676929538786, -40.909275773774006, -47.81326107038157, -54.00797906546826, -59.606560259401775, -63.588097499477314,
      -68.55110892182718, -70.22238839076154, -70.22238839076154, -70.22238839076154, -71.2868427855748, -76.9248951527301,
      -81.96773724610006, -87.19631603616563, -90.48067435512966, -92.9530504738485, -100.21993398383967, -103.33426867775177,
      -103.33426867775177]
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
    - [0.000182921055266694, 0.00016623232630447478, 0.000302370936074727, 0.0004903528997013216, 0.0006427818461723182, 0.0008559307060282233,
      0.0021145247929609395, 0.003291423004716486, 0.005067649091054956, 0.0062370448251971924, 0.007705424085134555, 0.012934925065513306,
      0.017987269511889677, 0.021102819499674685, 0.02211722784530027, 0.023674317334756445, 0.01995369808348124, 0.017104078185149613,
      0.015788943873172256, 0.01484290244100367, 0.013808402203974612, 0.010939406966146259, 0.014446501729637705, 0.013911317302662318,
      0.0061742570994821055, 0.004026264984582589, 0.006174257099482838, 0.01391131730266226, 0.014446501729637636, 0.010939406966145926,
      0.013808402203975834, 0.014842902441003863, 0.015788943873172014, 0.017104078185149845, 0.019953698083480555, 0.023674317334756133,
      0.022117227845301294, 0.02110281949967451, 0.017987269511889684, 0.012934925065513532, 0.007705424085134137, 0.006237044825197695,
      0.005067649091055604, 0.0032914230047166025, 0.002114524792959838, 0.00085593070603045, 0.0006427818461625134, 0.0004903528997544932,
      0.0003023709358316567, 0.00016623232683115908, 0.00018292105540046214]
    - [0.0004742017996181196, 0.00010323129072596724, 0.000113434683327817, 0.0004177078212253206, 0.0008505755248133075,
      0.002429485238829494, 0.004438347806895863, 0.004632227333064273, 0.0045839134509090855, 0.008204761509528577, 0.01394801681830409,
      0.01794183269080641, 0.02033163950791807, 0.023590024382903457, 0.025704361553200068, 0.02341353640826613, 0.019939057020941214,
      0.017190536441093935, 0.01632284810116984, 0.01570206753685819, 0.014328657217004988, 0.012389389847760977, 0.014938011661076478,
      0.018718341475542098, 0.018675302456990464, 0.017222966715733225, 0.01867530245699075, 0.018718341475542133, 0.014938011661076412,
      0.012389389847761313, 0.014328657217004832, 0.015702067536858145, 0.01632284810116997, 0.017190536441094407, 0.019939057020941234,
      0.023413536408265958, 0.02570436155319989, 0.023590024382903897, 0.020331639507917693, 0.01794183269080523, 0.013948016818306009,
      0.00820476150952717, 0.004583913450893412, 0.0046322273330161486, 0.004438347806819501, 0.0024294852388236222, 0.0008505755247860485,
      0.0004177078209263351, 0.00011343468272292943, 0.00010323129282066684, 0.00047420181456907907]
    - [0.0009163481109772074, 0.0008777304622161232, 0.0010867816705524974, 0.001945161505281034, 0.003429236747668733, 0.00497946563690581,
      0.006290603281036168, 0.008048298497134794, 0.010365494365263773, 0.015086362323979119, 0.020426933446640524, 0.023541707646690686,
      0.025703354107585463, 0.028985681489615285, 0.029519341838977274, 0.023720021403072864, 0.020336458134937983, 0.018367447273892203,
      0.018025501113315145, 0.017501641697488086, 0.0162912355972287, 0.01395066365513267, 0.014351142592365593, 0.018966947893073273,
      0.023936335654364073, 0.0245914906303419, 0.023936335654364274, 0.018966947893073263, 0.014351142592365761, 0.013950663655132816,
      0.016291235597228032, 0.01750164169748756, 0.018025501113315176, 0.01836744727389177, 0.02033645813493751, 0.02372002140307308,
      0.02951934183897783, 0.028985681489615722, 0.0257033541075863, 0.0235417076466907, 0.020426933446644306, 0.01508636232397407,
      0.010365494365238846, 0.008048298497139986, 0.006290603281057056, 0.004979465636903952, 0.0034292367476578076, 0.0019451615055114458,
      0.0010867816710022989, 0.000877730460743901, 0.0009163480935138209]
    - [0.003000190468451694, 0.0033193205458372193, 0.004201071860125798, 0.0062997788370842325, 0.008155055162762232, 0.008655192205928995,
      0.010241439467034645, 0.015085282180986008, 0.020492394258199414, 0.024592732587843575, 0.02736953286182603, 0.03077753601805496,
      0.03436996615663562, 0.03670827654266592, 0.03318958410955196, 0.02538110921271128, 0.02227189659193973, 0.020894744891776885,
      0.02132069878277283, 0.020687305814576597, 0.01956871455364965, 0.01793539569871362, 0.015500106537845509, 0.01550686139266472,
      0.020672879342453016, 0.023047447550772072, 0.02067287934245287, 0.01550686139266461, 0.015500106537845363, 0.01793539569871343,
      0.01956871455364902, 0.020687305814576548, 0.021320698782772922, 0.020894744891777093, 0.02227189659193983, 0.025381109212711465,
      0.03318958410955114, 0.03670827654266332, 0.034369966156637025, 0.030777536018055218, 0.027369532861826893, 0.024592732587838832,
      0.020492394258153298, 0.015085282181085943, 0.010241439467285401, 0.008655192205928338, 0.008155055162839826, 0.006299778836996033,
      0.004201071859523245, 0.003319320547371214, 0.00300019049203614]
    - [0.006729791261110802, 0.007735624299202739, 0.009112640658797846, 0.010617104617519106, 0.01134090226765035, 0.013783810755580593,
      0.01892568785026529, 0.023675763225298546, 0.027476613559004846, 0.031411105215214785, 0.03545587423805273, 0.039816114692137444,
      0.04282346351334169, 0.043721100803335626, 0.03711329820044238, 0.02978294851349741, 0.027191626181841587, 0.02414559036915492,
      0.02481222697840041, 0.024644373029410815, 0.023738529260500834, 0.022781592336167354, 0.021407583391736002, 0.019461134985444377,
      0.019663194781633475, 0.019936344122204887, 0.019663194781632906, 0.019461134985444346, 0.0214075833917359, 0.02278159233616751,
      0.02373852926050071, 0.0246443730294108, 0.024812226978400676, 0.024145590369154746, 0.02719162618184124, 0.029782948513496953,
      0.03711329820044398, 0.04372110080334024, 0.042823463513345185, 0.039816114692130415, 0.03545587423805763, 0.03141110521522577,
      0.027476613559011254, 0.023675763225328116, 0.018925687850097198, 0.013783810755158377, 0.011340902267594436, 0.010617104617315947,
      0.009112640660521896, 0.007735624295359861, 0.006729791212465873]
    - [0.01137480113862466, 0.011724999377831247, 0.011815702128880246, 0.012040857466102227, 0.016226540707662145, 0.02167361916059372,
      0.02635558752614973, 0.03043075274161026, 0.03482484947600718, 0.03931389325919547, 0.044044465495990615, 0.048219350653919885,
      0.050197735332240395, 0.05082263080718542, 0.04380445894772316, 0.03544088310745691, 0.034230220306539785, 0.02967335942112725,
      0.028688175202851208, 0.02932200100899261, 0.02882846240671776, 0.028242414298757665, 0.027900347540504286, 0.027986884067490385,
      0.02742337631583955, 0.02678132535105859, 0.027423376315839975, 0.027986884067490496, 0.027900347540504376, 0.028242414298757623,
      0.028828462406718, 0.029322001008992682, 0.028688175202850757, 0.029673359421126887, 0.034230220306538835, 0.03544088310745847,
      0.04380445894772803, 0.050822630807185534, 0.05019773533222274, 0.0482193506539396, 0.04404446549599364, 0.0393138932591535,
      0.034824849476033044, 0.030430752741493868, 0.026355587526367442, 0.021673619161434916, 0.01622654070790628, 0.012040857466224181,
      0.011815702128188967, 0.011724999382504528, 0.011374801247652328]
    - [0.014045510697005383, 0.014255986611798104, 0.014715504087056299, 0.01750799717951274, 0.02416092878688886, 0.02861033687214682,
      0.03277742179499986, 0.03724765678895923, 0.04181085588238011, 0.04683679392580971, 0.052132668498277204, 0.05627703646176854,
      0.0573890397031598, 0.05930603319021361, 0.056534191990479654, 0.04854764251597062, 0.04510603847418715, 0.03844169006314744,
      0.03724629153719161, 0.04083055068410459, 0.04138718760293115, 0.04090995283569897, 0.04131166079311143, 0.041895269757287974,
      0.0417928771057421, 0.04157589318467986, 0.04179287710574302, 0.041895269757288515, 0.041311660793111375, 0.04090995283569898,
      0.04138718760293118, 0.0408305506841048, 0.03724629153719136, 0.038441690063147634, 0.045106038474186615, 0.0485476425159721,
      0.05653419199048922, 0.05930603319022696, 0.05738903970316839, 0.056277036461784405, 0.05213266849818507, 0.04683679392594479,
      0.04181085588237824, 0.037247656789007585, 0.03277742179507719, 0.02861033687010949, 0.024160928785215606, 0.01750799718147505,
      0.014715504092131947, 0.014255986591961315, 0.014045510440564138]
    - [0.018210448945222536, 0.017408955733825338, 0.01959919598710369, 0.025612925152140566, 0.030520705147783145, 0.034580551206100554,
      0.03910424860741114, 0.043806121274624674, 0.049101966866386876, 0.054350308096160704, 0.059852618613239844, 0.06378957151785347,
      0.06474755417856282, 0.06877226572818726, 0.0730213534830586, 0.06968518749562493, 0.06191655161126289, 0.051609558826286366,
      0.04773979604925517, 0.050978099967521805, 0.053023553637887896, 0.053178799942057466, 0.05408136890087693, 0.054367222963508974,
      0.05424356133223212, 0.054179149287258144, 0.05424356133223258, 0.05436722296350851, 0.05408136890087672, 0.0531787999420573,
      0.0530235536378879, 0.05097809996752171, 0.047739796049255406, 0.05160955882628884, 0.061916551611261514, 0.06968518749561767,
      0.07302135348307233, 0.06877226572824438, 0.06474755417861813, 0.0637895715177483, 0.059852618613391806, 0.05435030809622597,
      0.04910196686570791, 0.04380612127529394, 0.03910424860639213, 0.0345805512102475, 0.03052070515459991, 0.02561292515130574,
      0.0195991959601175, 0.01740895581597289, 0.018210449569534274]
    - [0.022695476698937414, 0.022885373688482424, 0.026181652352982115, 0.0320011254403698, 0.03604775557055882, 0.04041396443651339,
      0.0452848244343769, 0.05040758300107102, 0.05537234674032731, 0.061283610378639046, 0.06725419621207986, 0.0710205890926249,
      0.07197061039433841, 0.07484282840797313, 0.08082856317576365, 0.0820966666942188, 0.07652064028574747, 0.06966282597842201,
      0.06260889016407976, 0.05808616252962533, 0.060088685109462484, 0.06355772636170297, 0.06445885116373891, 0.06442680420345534,
      0.06437567373138932, 0.06429891082031577, 0.06437567373138926, 0.06442680420345515, 0.06445885116373871, 0.0635577263617029,
      0.060088685109462636, 0.058086162529625146, 0.06260889016407872, 0.06966282597842201, 0.07652064028574704, 0.08209666669420457,
      0.08082856317577139, 0.07484282840802817, 0.07197061039432635, 0.07102058909261393, 0.0672541962122972, 0.061283610377637666,
      0.05537234674211679, 0.05040758300141638, 0.045284824432136994, 0.04041396443688161, 0.03604775553496893, 0.032001125455545516,
      0.026181652295622398, 0.02288537371972073, 0.02269547527120837]
    - [0.026434178065247484, 0.02888174452197658, 0.032572130651825945, 0.03716947862771562, 0.04133333872485993, 0.04650175275232856,
      0.0509415767841827, 0.05680773990425923, 0.061468136569437316, 0.06769386446798151, 0.07422687962877343, 0.07790043458248518,
      0.07934934575730786, 0.07921697052315424, 0.0832383513999285, 0.08658854507417683, 0.0859697114462188, 0.08473264225621244,
      0.08025231771835203, 0.07247215745899471, 0.06871193897203769, 0.07105285259281739, 0.07191536794248943, 0.07233657212754539,
      0.07260380635617851, 0.07253123118255503, 0.07260380635617814, 0.07233657212754506, 0.07191536794248915, 0.07105285259281705,
      0.0687119389720376, 0.07247215745899468, 0.08025231771834974, 0.08473264225620863, 0.08596971144622402, 0.08658854507417382,
      0.08323835139993634, 0.07921697052319832, 0.07934934575722075, 0.07790043458266444, 0.07422687962829037, 0.067693864468983,
      0.06146813657037609, 0.056807739893753255, 0.05094157679848098, 0.046501752749518614, 0.041333338799809834, 0.037169478687697544,
      0.03257213056753083, 0.028881744848315002, 0.026434180358313]
    - [0.03137580989297052, 0.034456355353086, 0.037754726614588174, 0.04189273643912696, 0.046850162487848714, 0.0514775731220558,
      0.05692969132485465, 0.06217129177346286, 0.06775120522121264, 0.07391408994055444, 0.08067439069064417, 0.08446775291675608,
      0.08668048208030042, 0.08654630204028786, 0.087278323618913, 0.09017372479813965, 0.09198285836591077, 0.09226834526587878,
      0.09229776227604518, 0.0900337797168996, 0.08629614421216968, 0.08566060858219712, 0.08486000120691627, 0.08371125056979592,
      0.08298361157381529, 0.08269874093220335, 0.0829836115738146, 0.08371125056979566, 0.08486000120691599, 0.085660608582197,
      0.08629614421216934, 0.09003377971690014, 0.09229776227604708, 0.09226834526587573, 0.09198285836591169, 0.09017372479813707,
      0.08727832361888936, 0.086546302040338, 0.08668048208019073, 0.08446775291692903, 0.08067439069029057, 0.07391408994184179,
      0.06775120521392612, 0.06217129179273199, 0.05692969133255479, 0.05147757303124389, 0.04685016258614602, 0.04189273574274126,
      0.03775472782842702, 0.03445635320421542, 0.03137581308749585]
    - [0.037710928983256446, 0.03941946357374773, 0.042179885084877904, 0.04678792549990534, 0.05264848777568164, 0.05635068944430963,
      0.06257269681516987, 0.067248828209017, 0.07362903304260182, 0.0798949665474171, 0.08645912810365827, 0.09081624929712041,
      0.0929327984155465, 0.09440677212612172, 0.09394330435674178, 0.09473481138988218, 0.09725457813460885, 0.09863671797760842,
      0.10058608962653304, 0.10211503385960179, 0.10305747168946511, 0.10496084833415166, 0.10290219911449677, 0.09981147922679781,
      0.09831687934286364, 0.09794596762487943, 0.09831687934286328, 0.09981147922679795, 0.10290219911449652, 0.10496084833415177,
      0.10305747168946451, 0.10211503385960238, 0.10058608962653752, 0.09863671797760651, 0.0972545781346124, 0.09473481138990937,
      0.0939433043566721, 0.09440677212618848, 0.09293279841543163, 0.09081624929729581, 0.08645912810341236, 0.07989496654765396,
      0.07362903304490673, 0.0672488282144845, 0.06257269671023837, 0.05635068965899714, 0.0526484879070763, 0.04678792527049154,
      0.04217988901570808, 0.03941945449959886, 0.03771085752797068]
    - [0.04221797689982172, 0.043456545193808614, 0.04658818770099349, 0.0519484441451894, 0.056599609694482744, 0.061094727228897375,
      0.06763243943051635, 0.07221922123733053, 0.07881262087438676, 0.08540788695658987, 0.09180661656673297, 0.09695551985674167,
      0.09953578143904016, 0.10116489818928054, 0.10197503929225968, 0.10216158959607369, 0.1030266658009071, 0.10558588907278492,
      0.10855210584290499, 0.11039842516941833, 0.11236207241328139, 0.11500563429121978, 0.11494040050277793, 0.11351020078130118,
      0.11301985161139944, 0.11326362834985024, 0.11301985161139953, 0.11351020078130102, 0.11494040050277796, 0.11500563429121961,
      0.11236207241328244, 0.11039842516941949, 0.10855210584291002, 0.10558588907278249, 0.10302666580088783, 0.10216158959610008,
      0.10197503929223943, 0.10116489818939259, 0.0995357814388753, 0.09695551985708015, 0.0918066165661595, 0.08540788695704493,
      0.07881262087171116, 0.0722192212281709, 0.06763243953242488, 0.06109472733379945, 0.056599608251043244, 0.051948445922608215,
      0.04658818365895042, 0.04345655381952028, 0.042218074543767664]
    - [0.046206343464852376, 0.04734893813170695, 0.05117219095866691, 0.05700864172874379, 0.06047411885467383, 0.06573241600778766,
      0.07205374762930718, 0.07711050313233399, 0.08334853603656853, 0.09056056524148817, 0.09654065130160552, 0.10196285263447874,
      0.10609058390372181, 0.1078927809010806, 0.10954658150592353, 0.11086321088020348, 0.11146432000608708, 0.11344111571895903,
      0.11655452001718593, 0.11888787553984231, 0.12209447973450174, 0.12197518776899645, 0.1225611791555272, 0.1232627876780825,
      0.12445779841314446, 0.1261683642746168, 0.12445779841314457, 0.12326278767808206, 0.12256117915552751, 0.12197518776899652,
      0.12209447973450219, 0.11888787553984052, 0.11655452001718726, 0.11344111571897036, 0.11146432000607201, 0.11086321088021872,
      0.10954658150588929, 0.10789278090118297, 0.10609058390353471, 0.101962852634746, 0.09654065130082114, 0.09056056524450996,
      0.08334853603501115, 0.0771105031473355, 0.07205374752087006, 0.06573241566514477, 0.06047412014551605, 0.057008647402377564,
      0.05117218051144793, 0.04734894970292549, 0.04620614403541634]
    - [0.049904847880725405, 0.05082050222820282, 0.05479499503848737, 0.060890458049903236, 0.06451614789145696, 0.06980558363139497,
      0.07646000478227873, 0.08219791866343613, 0.08746169068946277, 0.09488863555949348, 0.10117424127456945, 0.10682446313335286,
      0.11181937098263711, 0.11458914165026872, 0.11690998146602748, 0.11866009424604414, 0.12073651586934461, 0.12314370251254847,
      0.1254138216867801, 0.12964979783599234, 0.1331708262401697, 0.1318376304368594, 0.13251641065335082, 0.13321585227004126,
      0.13470742092861027, 0.13689488580907774, 0.13470742092861018, 0.13321585227004115, 0.1325164106533511, 0.13183763043686011,
      0.13317082624016877, 0.1296497978359895, 0.12541382168678092, 0.12314370251256053, 0.12073651586933863, 0.11866009424606164,
      0.1169099814659867, 0.11458914165030755, 0.11181937098255625, 0.10682446313373112, 0.10117424127424254, 0.09488863555837558,
      0.08746169067636288, 0.0821979186837171, 0.07646000484756678, 0.06980558458356134, 0.06451614585618962, 0.06089044755064093,
      0.05479497632246303, 0.05082059833208136, 0.04990536026518185]
    - [0.052656056534558286, 0.05332472926865779, 0.057122647953533986, 0.06316560109132491, 0.06736961649975443, 0.07247126666046544,
      0.0790762613721979, 0.08532005814478053, 0.09062283913916028, 0.09756459750904004, 0.1041948003082837, 0.11004094437395126,
      0.11538512776089774, 0.1188706863230057, 0.12169665848447746, 0.1240068930171227, 0.12685323019133612, 0.13025642628558995,
      0.13309222971241105, 0.13781679136382163, 0.14102612726977248, 0.14149194303890425, 0.14325705836301614, 0.14453080921918998,
      0.14512775808062472, 0.14629507642400846, 0.14512775808062478, 0.14453080921918998, 0.1432570583630162, 0.14149194303890436,
      0.14102612726977296, 0.1378167913638211, 0.13309222971241222, 0.13025642628559153, 0.12685323019132852, 0.12400689301712892,
      0.12169665848448201, 0.11887068632303789, 0.11538512776083402, 0.11004094437377715, 0.10419480030794795, 0.0975645975122416,
      0.09062283915289723, 0.08532005814439916, 0.07907626114064399, 0.07247126594750723, 0.06736961734484523, 0.0631656134365177,
      0.05712272916160622, 0.0533244369093888, 0.0526552727916728]
    - [0.053669444978838604, 0.05458081559048651, 0.058321532113637796, 0.06471299938638041, 0.06902996732726197, 0.07343259823101925,
      0.0795767168818941, 0.0867973342342712, 0.09250273163984611, 0.09887450382753797, 0.10562629776569958, 0.11073498378804532,
      0.11733688438589078, 0.12108829493701583, 0.12412011022340279, 0.1268810049805535, 0.12980287010025068, 0.13364450978550205,
      0.1367792372072515, 0.14237040472050352, 0.1456941177969913, 0.14877686256180106, 0.15137110499229003, 0.15513136849007556,
      0.15301115449527322, 0.1534301515142433, 0.1530111544952728, 0.15513136849007483, 0.15137110499229034, 0.1487768625618009,
      0.14569411779699107, 0.1423704047205021, 0.13677923720725232, 0.13364450978549802, 0.12980287010025615, 0.12688100498054064,
      0.12412011022342632, 0.12108829493696868, 0.1173368843859844, 0.11073498378782878, 0.1056262977664083, 0.09887450382380696,
      0.09250273166434385, 0.08679733407211257, 0.07957671789222363, 0.07343259250551394, 0.06902999645013426, 0.06471286696873099,
      0.058322063833570366, 0.054579716757275874, 0.05366406848525897]
  residuals:
    curvature_1_m: [null, null, null, -0.04766, 5.366, -9.394, -17.63, -25.42, -23.88, -16.38, -7.121, -1.555, 3.557, 13.67,
      18.22, 19.72, 6.973, 5.26, -1.791, 0.3899, 2.258, 0.03923, -1.465, -0.0679, 12.51, -4.223e-13, -12.51, 0.0679, 1.465,
      -0.03923, -2.258, -0.3899, 1.791, -5.26, -6.973, -19.72, -18.22, -13.67, -3.557, 1.555, 7.121, 16.38, 23.88, 25.42,
      17.63, 9.394, -5.366, 0.04766, null, null, null, 0.2533, 16.47, -0.4351, -14.2, -23.86, -27.76, -24.09, -15.58, -6.712,
      -2.098, 1.137, 10.71, 17.46, 20.03, 21.04, 1.577, 2.101, -2.227, -0.9035, 0.06331, 0.9719, 3.209, -15.29, 0.2696, 0.335,
      7.094e-13, -0.335, -0.2696, 15.29, -3.209, -0.9719, -0.06331, 0.9035, 2.227, -2.101, -1.577, -21.04, -20.03, -17.46,
      -10.71, -1.137, 2.098, 6.712, 15.58, 24.09, 27.76, 23.86, 14.2, 0.4351, -16.47, -0.2533, -10.04, -21.6, -25.54, -26.56,
      -23.67, -14.33, -5.22, -0.8832, 2.213, 4.885, 12.77, 18.04, 20.02, 20.96, 5.38, -2.257, 3.598, -0.6377, -0.1774, -0.1003,
      0.04481, 0.439, 2.44, -13.39, -0.5418, 4.471e-14, 0.5418, 13.39, -2.44, -0.439, -0.04481, 0.1003, 0.1774, 0.6377, -3.598,
      2.257, -5.38, -20.96, -20.02, -18.04, -12.77, -4.885, -2.213, 0.8832, 5.22, 14.33, 23.67, 26.56, 25.54, 21.6, 10.04,
      -26.53, -27.77, -25.18, -18.43, -7.215, -1.899, 1.022, 1.982, 2.423, 6.999, 12.32, 14.44, 15.05, 19.42, -1.598, 0.3077,
      -2.406, 0.06519, 0.07914, -0.07343, -0.01103, -0.04811, -0.2126, 0.7121, 0.7709, 2.786e-13, -0.7709, -0.7121, 0.2126,
      0.04811, 0.01103, 0.07343, -0.07914, -0.06519, 2.406, -0.3077, 1.598, -19.42, -15.05, -14.44, -12.32, -6.999, -2.423,
      -1.982, -1.022, 1.899, 7.215, 18.43, 25.18, 27.77, 26.53, -25.95, -22.75, -12.45, -1.292, 0.9142, 0.7149, -0.5133, -1.149,
      -0.5173, 3.652, 6.931, 7.749, 7.919, 19.53, -5.766, 0.2573, 3.872, -0.2506, 0.2448, -0.04945, 0.008131, -0.05022, -0.1268,
      -0.4459, -0.6093, 4.992e-13, 0.6093, 0.4459, 0.1268, 0.05022, -0.008131, 0.04945, -0.2448, 0.2506, -3.872, -0.2573,
      5.766, -19.53, -7.919, -7.749, -6.931, -3.652, 0.5173, 1.149, 0.5133, -0.7149, -0.9142, 1.292, 12.45, 22.75, 25.95,
      -19.99, -7.116, 3.346, 2.38, 0.7442, -0.6543, -1.717, -2.458, -3.029, 0.8833, 2.947, 3.098, 3.993, -3.782, -2.539, 0.1491,
      3.159, -0.9303, 0.2662, -0.1163, 0.09754, 0.05946, 0.1844, 0.2478, 0.2818, 1.404e-13, -0.2818, -0.2478, -0.1844, -0.05946,
      -0.09754, 0.1163, -0.2662, 0.9303, -3.159, -0.1491, 2.539, 3.782, -3.993, -3.098, -2.947, -0.8833, 3.029, 2.458, 1.717,
      0.6543, -0.7442, -2.38, -3.346, 7.116, 19.99, -4.709, 2.511, 3.098, -0.458, -0.3903, -0.1218, -0.7339, -2.286, -3.436,
      0.1817, 1.447, 1.247, 3.842, 0.1271, -2.231, 0.1791, 2.964, -0.5928, 0.4696, -0.2232, 0.01799, -0.1114, -0.09439, -0.1675,
      -0.09364, 9.364e-15, 0.09364, 0.1675, 0.09439, 0.1114, -0.01799, 0.2232, -0.4696, 0.5928, -2.964, -0.1791, 2.231, -0.1271,
      -3.842, -1.247, -1.447, -0.1817, 3.436, 2.286, 0.7339, 0.1218, 0.3903, 0.458, -3.098, -2.511, 4.709, -0.5062, 3.62,
      -0.4454, 0.03242, 0.05537, 0.3045, -0.00543, -2.173, -3.324, 0.02379, 0.8022, 0.3329, 4.213, -4.216, 7.737, -1.554,
      1.583, -2.377, 0.3363, -0.0204, -0.0387, 0.1429, 0.01341, 0.0815, 0.03461, 1.405e-13, -0.03461, -0.0815, -0.01341, -0.1429,
      0.0387, 0.0204, -0.3363, 2.377, -1.583, 1.554, -7.737, 4.216, -4.213, -0.3329, -0.8022, -0.02379, 3.324, 2.173, 0.00543,
      -0.3045, -0.05537, -0.03242, 0.4454, -3.62, 0.5062, 0.19, -0.1357, 0.004139, -0.08606, 0.2364, -0.2344, 0.1818, -1.24,
      -2.67, 0.2547, 0.83, 0.02952, 3.09, -5.972, -0.07845, 0.0792, -0.2312, 2.358, -0.6582, 0.3466, -0.001348, -0.1281, -0.02987,
      -0.03244, -0.0329, -2.375e-13, 0.0329, 0.03244, 0.02987, 0.1281, 0.001348, -0.3466, 0.6582, -2.358, 0.2312, -0.0792,
      0.07845, 5.972, -3.09, -0.02952, -0.83, -0.2547, 2.67, 1.24, -0.1818, 0.2344, -0.2364, 0.08606, -0.004139, 0.1357, -0.19,
      -0.2029, 0.1134, -0.2722, 0.2382, -0.2835, 0.05183, 0.275, -0.6069, -2.209, 0.4985, 0.8878, -0.1741, -0.08171, 9.955,
      -0.5352, 1.59, -0.1876, -0.5777, 3.511, -0.7154, 0.3184, 0.03719, 0.1209, 0.1132, 0.08264, -3.365e-13, -0.08264, -0.1132,
      -0.1209, -0.03719, -0.3184, 0.7154, -3.511, 0.5777, 0.1876, -1.59, 0.5352, -9.955, 0.08171, 0.1741, -0.8878, -0.4985,
      2.209, 0.6069, -0.275, -0.05183, 0.2835, -0.2382, 0.2722, -0.1134, 0.2029, 0.3382, -0.1127, 0.2515, 0.06822, 0.0805,
      -0.1454, 0.3579, -0.6046, -2.398, 0.4284, 0.6917, 0.338, -0.8456, 3.519, -8.066, -0.4974, 2.552, -0.2416, -3.467, 0.8722,
      -0.3813, 0.07542, -0.2033, -0.3107, -0.1725, 3.664e-13, 0.1725, 0.3107, 0.2033, -0.07542, 0.3813, -0.8722, 3.467, 0.2416,
      -2.552, 0.4974, 8.066, -3.519, 0.8456, -0.338, -0.6917, -0.4284, 2.398, 0.6046, -0.3579, 0.1454, -0.0805, -0.06822,
      -0.2515, 0.1127, -0.3382, -0.4052, 0.01266, -0.1664, -0.3001, 0.1923, -0.2459, 0.3479, -0.6029, -2.838, 0.3947, 0.5763,
      0.2767, -0.2883, 0.1247, 7.925, -2.972, -0.2651, 0.8067, 0.768, -0.3302, -0.544, -0.07684, 0.2888, 0.5253, 0.241, 1.592e-13,
      -0.241, -0.5253, -0.2888, 0.07684, 0.544, 0.3302, -0.768, -0.8067, 0.2651, 2.972, -7.925, -0.1247, 0.2883, -0.2767,
      -0.5763, -0.3947, 2.838, 0.6029, -0.3479, 0.2459, -0.1923, 0.3001, 0.1664, -0.01266, 0.4052, 0.3454, -0.05224, 0.4231,
      -0.0978, 0.1824, -0.166, 0.2771, -0.3729, -2.951, 0.4455, 0.6149, 0.07195, 0.1256, -0.6158, 0.3418, 8.256, -2.306, -0.6045,
      -0.1411, 0.08933, 0.9725, 0.3902, -0.3232, -0.6491, -0.2299, -1.148e-13, 0.2299, 0.6491, 0.3232, -0.3902, -0.9725, -0.08933,
      0.1411, 0.6045, 2.306, -8.256, -0.3418, 0.6158, -0.1256, -0.07195, -0.6149, -0.4455, 2.951, 0.3729, -0.2771, 0.166,
      -0.1824, 0.0978, -0.4231, 0.05223, -0.3454, -0.257, 0.1297, -0.3862, 0.04948, 0.01595, -0.1178, 0.1116, -0.1244, -2.784,
      0.2296, 0.5973, -0.2001, -0.06938, 0.4866, -0.841, 0.2351, 8.09, -2.696, 2.909, -0.149, -0.6196, -0.3195, 0.2661, 0.482,
      0.2206, -4.003e-14, -0.2206, -0.482, -0.2661, 0.3195, 0.6196, 0.149, -2.909, 2.696, -8.09, -0.2351, 0.841, -0.4866,
      0.06938, 0.2001, -0.5973, -0.2296, 2.784, 0.1244, -0.1116, 0.1178, -0.01595, -0.04948, 0.3862, -0.1297, 0.2571, 0.1375,
      -0.05164, 0.07913, 0.06701, -0.02194, 0.05418, -0.06118, 0.21, -2.419, -0.1331, 1.277, 0.296, -0.2275, 0.05074, 0.2704,
      -0.5077, 0.06689, 5.776, -2.405, -0.4598, 1.184, -0.06378, -0.0919, -0.2296, -0.1356, -2.899e-13, 0.1356, 0.2296, 0.0919,
      0.06378, -1.184, 0.4598, 2.405, -5.776, -0.06689, 0.5077, -0.2704, -0.05074, 0.2275, -0.296, -1.277, 0.1331, 2.419,
      -0.21, 0.06118, -0.05418, 0.02194, -0.06701, -0.07912, 0.05164, -0.1376, -0.09174, 0.1939, -0.2173, 0.06525, 0.03137,
      -0.03124, -0.1495, 0.4431, -1.683, -0.1638, 0.6726, -0.2317, 0.1902, -0.1964, 0.07083, 0.1424, -0.1654, -0.2722, 0.2412,
      2.295, -1.759, 0.1745, 0.0517, 0.02823, 0.04556, -7.958e-14, -0.04556, -0.02823, -0.0517, -0.1745, 1.759, -2.295, -0.2412,
      0.2722, 0.1654, -0.1424, -0.07083, 0.1964, -0.1902, 0.2317, -0.6726, 0.1638, 1.683, -0.4431, 0.1495, 0.03124, -0.03137,
      -0.06525, 0.2173, -0.1939, 0.09184, -0.02402, 0.08232, -0.09958, 0.05606, -0.03966, 0.1079, -0.2295, 0.4597, -1.111,
      -0.2988, 1.423, 0.06981, -0.09571, 0.05677, -0.02293, 0.003407, 0.02374, -0.01005, -0.01757, -0.08798, 0.04364, 0.01564,
      -0.03812, 0.07851, -0.08332, 2.802e-13, 0.08332, -0.07851, 0.03812, -0.01564, -0.04364, 0.08798, 0.01757, 0.01005, -0.02374,
      -0.003407, 0.02293, -0.05677, 0.09571, -0.06981, -1.423, 0.2988, 1.111, -0.4597, 0.2295, -0.1079, 0.03963, -0.05595,
      0.09931, -0.08192, 0.02379]
    speed_m_s: [7.968e-07, 5.659e-06, -2.151e-07, 1.777e-05, -1.04e-05, 5.736e-06, 3.1e-06, -6.957e-06, 7.564e-05, -6.014e-05,
      2.502e-05, -9.128e-06, 3.526e-05, 1.548e-07, -5.336e-05, 0.000692, -0.001034, 7.628e-05, -3.713e-05, 9.25e-06, 6.288e-05,
      -0.0005711, 6.126e-05, 5.098e-05, -0.001259, 5.236e-05, -0.001259, 5.098e-05, 6.126e-05, -0.0005711, 6.288e-05, 9.25e-06,
      -3.713e-05, 7.628e-05, -0.001034, 0.000692, -5.336e-05, 1.548e-07, 3.526e-05, -9.128e-06, 2.502e-05, -6.014e-05, 7.564e-05,
      -6.957e-06, 3.1e-06, 5.736e-06, -1.04e-05, 1.777e-05, -2.151e-07, 5.659e-06, 7.968e-07, 1.366e-05, -1.322e-05, 2.705e-05,
      -3.882e-05, -4.62e-05, 5.412e-05, 8.035e-05, -0.000745, -0.0004565, -8.723e-07, 9.288e-05, -6.145e-05, -5.815e-05, -2.039e-05,
      0.002106, -0.0009583, 9.315e-05, -0.0002781, 7.257e-05, -4.023e-05, 7.792e-05, -0.00062, 4.855e-05, 0.005453, 8.227e-05,
      -0.001518, 8.227e-05, 0.005453, 4.855e-05, -0.00062, 7.792e-05, -4.023e-05, 7.257e-05, -0.0002781, 9.315e-05, -0.0009583,
      0.002106, -2.039e-05, -5.815e-05, -6.145e-05, 9.288e-05, -8.723e-07, -0.0004565, -0.000745, 8.035e-05, 5.412e-05, -4.62e-05,
      -3.882e-05, 2.705e-05, -1.322e-05, 1.366e-05, -3.546e-05, 1.364e-05, -9.054e-05, 1.593e-05, 0.0006089, -0.0002585, -0.0009639,
      0.0001236, 0.0001673, 5.09e-05, -0.0001796, 5.057e-05, -2.834e-05, 0.0009882, -2.426e-05, -0.0008832, 0.001743, -3.676e-05,
      1.845e-05, -3.957e-05, -4.762e-06, 6.376e-05, -0.0007927, -0.001213, 0.008078, 0.006251, 0.008078, -0.001213, -0.0007927,
      6.376e-05, -4.762e-06, -3.957e-05, 1.845e-05, -3.676e-05, 0.001743, -0.0008832, -2.426e-05, 0.0009882, -2.834e-05, 5.057e-05,
      -0.0001796, 5.09e-05, 0.0001673, 0.0001236, -0.0009639, -0.0002585, 0.0006089, 1.593e-05, -9.054e-05, 1.364e-05, -3.546e-05,
      5.346e-05, -8.679e-05, 0.0001323, 8.537e-05, -0.001151, 2.791e-05, 0.0002231, -4.38e-05, -6.208e-05, -2.129e-05, -9.851e-07,
      7.364e-05, -9.756e-05, 0.002256, -0.0008219, 0.0001059, -0.002279, 1.276e-05, 6.038e-05, 8.414e-06, 7.735e-06, -1.829e-05,
      0.0001993, -0.0002846, -0.002135, -0.003018, -0.002135, -0.0002846, 0.0001993, -1.829e-05, 7.735e-06, 8.414e-06, 6.038e-05,
      1.276e-05, -0.002279, 0.0001059, -0.0008219, 0.002256, -9.756e-05, 7.364e-05, -9.851e-07, -2.129e-05, -6.208e-05, -4.38e-05,
      0.0002231, 2.791e-05, -0.001151, 8.537e-05, 0.0001323, -8.679e-05, 5.346e-05, -7.534e-05, 0.0003388, 2.814e-06, -0.00131,
      9.414e-06, 4.37e-05, -3.852e-05, -7.327e-06, 1.973e-05, 3.408e-06, 9.031e-06, -3.089e-05, 5.744e-06, 0.00297, -0.005283,
      7.921e-05, 0.003437, -0.0005468, 8.499e-05, -2.463e-05, 6.257e-05, 3.591e-05, 1.282e-05, 0.0001151, 0.0001029, 3.505e-05,
      0.0001029, 0.0001151, 1.282e-05, 3.591e-05, 6.257e-05, -2.463e-05, 8.499e-05, -0.0005468, 0.003437, 7.921e-05, -0.005283,
      0.00297, 5.744e-06, -3.089e-05, 9.031e-06, 3.408e-06, 1.973e-05, -7.327e-06, -3.852e-05, 4.37e-05, 9.414e-06, -0.00131,
      2.814e-06, 0.0003388, -7.534e-05, 0.0001035, -3.688e-05, -0.0004478, 4.797e-05, 4.757e-05, -1.475e-05, -1.863e-05, 2.988e-05,
      -4.066e-06, -3.353e-06, -3.027e-06, 3.774e-05, -0.0001019, 0.001739, -0.006522, -0.0002563, 0.004163, -0.001427, -5.78e-06,
      -0.000528, -0.0005576, -0.0005258, -0.0006869, -0.0006634, -0.0003475, -0.000105, -0.0003475, -0.0006634, -0.0006869,
      -0.0005258, -0.0005576, -0.000528, -5.78e-06, -0.001427, 0.004163, -0.0002563, -0.006522, 0.001739, -0.0001019, 3.774e-05,
      -3.027e-06, -3.353e-06, -4.066e-06, 2.988e-05, -1.863e-05, -1.475e-05, 4.757e-05, 4.797e-05, -0.0004478, -3.688e-05,
      0.0001035, -9.528e-05, 6.427e-05, -6.416e-05, 0.0001044, -5.135e-05, -1.335e-05, 3.966e-05, -3.999e-05, -1.506e-05,
      7.056e-06, -1.155e-05, 5.453e-05, -0.0007661, 0.004901, -0.01083, -0.004153, 0.002739, -0.0003353, 0.001705, 0.000498,
      8.044e-05, 0.0002095, 0.0001035, 0.000215, 0.0002827, 0.0003864, 0.0002827, 0.000215, 0.0001035, 0.0002095, 8.044e-05,
      0.000498, 0.001705, -0.0003353, 0.002739, -0.004153, -0.01083, 0.004901, -0.0007661, 5.453e-05, -1.155e-05, 7.056e-06,
      -1.506e-05, -3.999e-05, 3.966e-05, -1.335e-05, -5.135e-05, 0.0001044, -6.416e-05, 6.427e-05, -9.528e-05, 6.053e-05,
      -0.0005474, 0.0001588, -5.85e-05, 1.62e-05, 2.171e-05, -5.579e-05, 6.556e-05, -1.672e-05, 1.17e-05, -1.494e-05, 6.25e-05,
      -0.001384, 0.001922, 0.002854, 0.006324, 1.039e-05, -0.004767, -4.75e-05, 0.0003454, -4.356e-05, -0.0003258, -2.443e-05,
      -6.38e-05, -5.654e-05, -5.521e-05, -5.654e-05, -6.38e-05, -2.443e-05, -0.0003258, -4.356e-05, 0.0003454, -4.75e-05,
      -0.004767, 1.039e-05, 0.006324, 0.002854, 0.001922, -0.001384, 6.25e-05, -1.494e-05, 1.17e-05, -1.672e-05, 6.556e-05,
      -5.579e-05, 2.171e-05, 1.62e-05, -5.85e-05, 0.0001588, -0.0005474, 6.053e-05, -1.173e-05, 7.4e-06, -5.503e-06, 2.372e-05,
      -6.142e-05, 3.766e-05, -5.562e-06, -7.619e-06, -2.704e-05, 3.492e-05, -3.617e-05, 7.995e-05, -0.0009714, 0.0006541,
      -9.811e-05, 0.0004165, -0.001116, 0.009374, -0.004808, -0.0001155, 0.0005323, 8.799e-05, 3.885e-05, 2.366e-05, 1.825e-05,
      1.372e-05, 1.825e-05, 2.366e-05, 3.885e-05, 8.799e-05, 0.0005323, -0.0001155, -0.004808, 0.009374, -0.001116, 0.0004165,
      -9.811e-05, 0.0006541, -0.0009714, 7.995e-05, -3.617e-05, 3.492e-05, -2.704e-05, -7.619e-06, -5.562e-06, 3.766e-05,
      -6.142e-05, 2.372e-05, -5.503e-06, 7.4e-06, -1.173e-05, 4.509e-05, -2.116e-05, 6.01e-05, -6.042e-05, 0.0001632, -0.000102,
      7.106e-05, -1.648e-05, -3.375e-05, 4.755e-05, -4.633e-05, 5.83e-05, -4.258e-05, -0.002218, 6.819e-05, -5.647e-05, 6.575e-06,
      0.001399, 0.006291, -0.004554, -0.000325, 8.445e-05, -3.611e-05, 4.665e-05, 4.93e-05, 4.098e-05, 4.93e-05, 4.665e-05,
      -3.611e-05, 8.445e-05, -0.000325, -0.004554, 0.006291, 0.001399, 6.575e-06, -5.647e-05, 6.819e-05, -0.002218, -4.258e-05,
      5.83e-05, -4.633e-05, 4.755e-05, -3.375e-05, -1.648e-05, 7.106e-05, -0.000102, 0.0001632, -6.042e-05, 6.01e-05, -2.116e-05,
      4.509e-05, -9.485e-05, 1.496e-05, -3.356e-05, -2.789e-05, -2.04e-05, 1.051e-05, -1.308e-05, 2.631e-05, -4.526e-05, 3.123e-05,
      4.439e-06, -4.007e-05, 0.0001736, -0.0004186, 0.001, -7.909e-05, 4.685e-05, -0.0009967, -1.934e-05, 0.004448, -0.00715,
      -0.005508, -0.004255, -0.00312, -0.002531, -0.002412, -0.002531, -0.00312, -0.004255, -0.005508, -0.00715, 0.004448,
      -1.934e-05, -0.0009967, 4.685e-05, -7.909e-05, 0.001, -0.0004186, 0.0001736, -4.007e-05, 4.439e-06, 3.123e-05, -4.526e-05,
      2.631e-05, -1.308e-05, 1.051e-05, -2.04e-05, -2.789e-05, -3.356e-05, 1.496e-05, -9.485e-05, 0.0002105, -1.213e-05, 1.085e-05,
      8.723e-05, -6.072e-05, 6.575e-05, -4.853e-05, 2.548e-05, -1.363e-05, 1.908e-06, 2.228e-05, -2.297e-05, 1.498e-05, 1.013e-05,
      -0.0007269, 0.0005594, -4.699e-05, 2.496e-05, 0.0002826, -3.964e-05, 0.0008132, 0.001457, 0.003363, 0.005745, 0.007401,
      0.007687, 0.007401, 0.005745, 0.003363, 0.001457, 0.0008132, -3.964e-05, 0.0002826, 2.496e-05, -4.699e-05, 0.0005594,
      -0.0007269, 1.013e-05, 1.498e-05, -2.297e-05, 2.228e-05, 1.908e-06, -1.363e-05, 2.548e-05, -4.853e-05, 6.575e-05, -6.072e-05,
      8.723e-05, 1.085e-05, -1.213e-05, 0.0002105, -9.593e-05, 3.517e-05, -0.0002115, 9.811e-05, -9.564e-05, 5.501e-05, -2.943e-05,
      9.601e-06, 8.544e-06, -3.195e-05, 3.901e-05, -4.174e-05, -2.206e-05, 9.324e-05, 2.854e-06, -0.0006757, 0.0004053, -0.0001041,
      -0.0001369, 5.339e-05, -8.878e-05, 0.0003953, -0.0006123, -0.001299, -0.0003519, -0.0003233, -0.0003519, -0.001299,
      -0.0006123, 0.0003953, -8.878e-05, 5.339e-05, -0.0001369, -0.0001041, 0.0004053, -0.0006757, 2.854e-06, 9.324e-05, -2.206e-05,
      -4.174e-05, 3.901e-05, -3.195e-05, 8.544e-06, 9.601e-06, -2.943e-05, 5.501e-05, -9.564e-05, 9.811e-05, -0.0002115, 3.517e-05,
      -9.594e-05, 8.529e-05, -7.575e-05, 0.0001564, -4.816e-05, -2.218e-05, 6.687e-05, -3.701e-05, 3.746e-06, 1.621e-05, -3.208e-05,
      5.561e-05, -5.111e-06, 4.142e-05, -0.0001421, 7.294e-05, 3.597e-05, -0.0005574, 0.0003084, 0.0001741, -4.923e-05, -3.232e-05,
      -2.606e-05, 0.0006241, 0.001639, 0.002228, 0.002637, 0.002228, 0.001639, 0.0006241, -2.606e-05, -3.232e-05, -4.923e-05,
      0.0001741, 0.0003084, -0.0005574, 3.597e-05, 7.294e-05, -0.0001421, 4.142e-05, -5.111e-06, 5.561e-05, -3.208e-05, 1.621e-05,
      3.746e-06, -3.701e-05, 6.687e-05, -2.218e-05, -4.816e-05, 0.0001564, -7.575e-05, 8.531e-05, -5.232e-05, 3.413e-06, 3.534e-06,
      -2.23e-05, 3.355e-07, -1.417e-05, -1.587e-05, -2.201e-05, 6.944e-06, 1.918e-05, -8.14e-05, 2.504e-05, -2.88e-05, 2.893e-05,
      -4.209e-05, 3.603e-06, 1.807e-05, -0.0004116, -2.371e-05, -0.0001578, 0.0004063, -0.0004893, -8.457e-05, -8.968e-05,
      -0.0005321, -1.037e-05, -0.0005321, -8.968e-05, -8.457e-05, -0.0004893, 0.0004063, -0.0001578, -2.371e-05, -0.0004116,
      1.807e-05, 3.603e-06, -4.209e-05, 2.893e-05, -2.88e-05, 2.504e-05, -8.14e-05, 1.918e-05, 6.944e-06, -2.201e-05, -1.587e-05,
      -1.417e-05, 3.355e-07, -2.23e-05, 3.536e-06, 3.409e-06, -5.236e-05, 4.418e-05, -6.819e-05, 0.0001036, -2.975e-05, -4.106e-06,
      8.116e-06, 7.879e-05, -4.308e-05, -7.938e-06, 7.079e-05, -5.412e-05, 9.239e-05, -4.032e-05, 4.478e-05, 6.214e-06, 1.412e-05,
      6.383e-06, 0.000123, -7.113e-05, 0.0002912, 5.52e-05, -5.915e-05, 0.0001119, 1.593e-05, -1.99e-05, 0.001071, -1.99e-05,
      1.593e-05, 0.0001119, -5.915e-05, 5.52e-05, 0.0002912, -7.113e-05, 0.000123, 6.383e-06, 1.412e-05, 6.214e-06, 4.478e-05,
      -4.032e-05, 9.239e-05, -5.412e-05, 7.079e-05, -7.938e-06, -4.308e-05, 7.879e-05, 8.116e-06, -4.106e-06, -2.975e-05,
      0.0001036, -6.819e-05, 4.421e-05, 2.877e-06, -4.096e-05, 3.839e-05, -1.162e-05, -7.62e-06, -1.66e-05, 2.924e-07, 3.014e-05,
      -8.01e-05, 9.59e-05, -9.79e-05, 4.927e-05, -1.853e-05, -4.663e-06, -7.384e-06, -2.374e-06, -2.8e-05, 3.218e-05, -8.09e-05,
      6.59e-05, -6.176e-05, 4.018e-05, -8.614e-05, 0.0004505, -0.0005518, 8.333e-05, -0.0005518, 0.0004505, -8.614e-05, 4.018e-05,
      -6.176e-05, 6.59e-05, -8.09e-05, 3.218e-05, -2.8e-05, -2.374e-06, -7.384e-06, -4.663e-06, -1.853e-05, 4.927e-05, -9.79e-05,
      9.59e-05, -8.01e-05, 3.014e-05, 2.922e-07, -1.66e-05, -7.623e-06, -1.161e-05, 3.836e-05, -4.093e-05, 2.861e-06]
