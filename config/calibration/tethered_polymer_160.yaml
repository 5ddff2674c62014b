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
  run_time_s: 25.9
  fit: grid resolution (robot_control.lookup_fit.grid_fit_options)
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 8.33812e-05, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -240.0, speed_m_s: 0.000118083, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -230.0, speed_m_s: 0.000184485, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -220.0, speed_m_s: 0.000313539, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -210.0, speed_m_s: 0.000514598, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.000703604, curvature_1_m: 91.9597, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -190.0, speed_m_s: 0.000855306, curvature_1_m: 82.755, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -180.0, speed_m_s: 0.00179116, curvature_1_m: 37.849, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -170.0, speed_m_s: 0.00304861, curvature_1_m: 18.2939, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -160.0, speed_m_s: 0.00463345, curvature_1_m: 11.9847, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.00629191, curvature_1_m: 16.2051, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -140.0, speed_m_s: 0.00780394, curvature_1_m: 28.1976, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -130.0, speed_m_s: 0.0120615, curvature_1_m: 36.9006, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -120.0, speed_m_s: 0.0163398, curvature_1_m: 41.3894, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -110.0, speed_m_s: 0.0193857, curvature_1_m: 47.6438, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0217689, curvature_1_m: 53.745, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -90.0, speed_m_s: 0.0226511, curvature_1_m: 55.3667, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -80.0, speed_m_s: 0.0169162, curvature_1_m: 38.566, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -70.0, speed_m_s: 0.015576, curvature_1_m: 32.8789, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -60.0, speed_m_s: 0.0157154, curvature_1_m: 33.9254, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.0148233, curvature_1_m: 34.6839, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -40.0, speed_m_s: 0.0135574, curvature_1_m: 34.5855, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -30.0, speed_m_s: 0.0119637, curvature_1_m: 24.7195, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -20.0, speed_m_s: 0.0143346, curvature_1_m: 8.92328, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -10.0, speed_m_s: 0.0135108, curvature_1_m: 5.65235, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.013015, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 10.0, speed_m_s: 0.0135108, curvature_1_m: -5.65235, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 20.0, speed_m_s: 0.0143346, curvature_1_m: -8.92328, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 30.0, speed_m_s: 0.0119637, curvature_1_m: -24.7195, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 40.0, speed_m_s: 0.0135574, curvature_1_m: -34.5855, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.0148233, curvature_1_m: -34.6839, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 60.0, speed_m_s: 0.0157154, curvature_1_m: -33.9254, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 70.0, speed_m_s: 0.015576, curvature_1_m: -32.8789, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 80.0, speed_m_s: 0.0169162, curvature_1_m: -38.566, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 90.0, speed_m_s: 0.0226511, curvature_1_m: -55.3667, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0217689, curvature_1_m: -53.745, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 110.0, speed_m_s: 0.0193857, curvature_1_m: -47.6438, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 120.0, speed_m_s: 0.0163398, curvature_1_m: -41.3894, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 130.0, speed_m_s: 0.0120615, curvature_1_m: -36.9006, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 140.0, speed_m_s: 0.00780394, curvature_1_m: -28.1976, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.00629191, curvature_1_m: -16.2051, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 160.0, speed_m_s: 0.00463345, curvature_1_m: -11.9847, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 170.0, speed_m_s: 0.00304861, curvature_1_m: -18.2939, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 180.0, speed_m_s: 0.00179116, curvature_1_m: -37.849, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 190.0, speed_m_s: 0.000855306, curvature_1_m: -82.755, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.000703604, curvature_1_m: -91.9597, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 210.0, speed_m_s: 0.000514598, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 220.0, speed_m_s: 0.000313539, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 230.0, speed_m_s: 0.000184485, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 240.0, speed_m_s: 0.000118083, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 8.33812e-05, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.000510345, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -240.0, speed_m_s: 0.000811419, curvature_1_m: 93.9872, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -230.0, speed_m_s: 0.00105449, curvature_1_m: 93.2397, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -220.0, speed_m_s: 0.00106681, curvature_1_m: 90.1808, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -210.0, speed_m_s: 0.00159326, curvature_1_m: 62.0561, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00250696, curvature_1_m: 35.5101, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -190.0, speed_m_s: 0.00381212, curvature_1_m: 22.3454, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -180.0, speed_m_s: 0.00542697, curvature_1_m: 19.433, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -170.0, speed_m_s: 0.00718295, curvature_1_m: 23.6954, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -160.0, speed_m_s: 0.0080848, curvature_1_m: 35.9994, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0116702, curvature_1_m: 45.2389, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -140.0, speed_m_s: 0.0159161, curvature_1_m: 50.353, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -130.0, speed_m_s: 0.0196734, curvature_1_m: 52.7263, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -120.0, speed_m_s: 0.0232153, curvature_1_m: 56.3032, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -110.0, speed_m_s: 0.0263084, curvature_1_m: 60.8133, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0280444, curvature_1_m: 61.7934, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -90.0, speed_m_s: 0.0215912, curvature_1_m: 41.9136, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -80.0, speed_m_s: 0.0198676, curvature_1_m: 40.0738, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -70.0, speed_m_s: 0.0177129, curvature_1_m: 33.4287, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -60.0, speed_m_s: 0.0180406, curvature_1_m: 33.0545, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0173539, curvature_1_m: 32.3128, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -40.0, speed_m_s: 0.0163028, curvature_1_m: 31.4753, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -30.0, speed_m_s: 0.0150174, curvature_1_m: 29.2362, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -20.0, speed_m_s: 0.0134129, curvature_1_m: 23.9503, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -10.0, speed_m_s: 0.0159188, curvature_1_m: 2.4297, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.0158955, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 10.0, speed_m_s: 0.0159188, curvature_1_m: -2.4297, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 20.0, speed_m_s: 0.0134129, curvature_1_m: -23.9503, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 30.0, speed_m_s: 0.0150174, curvature_1_m: -29.2362, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 40.0, speed_m_s: 0.0163028, curvature_1_m: -31.4753, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0173539, curvature_1_m: -32.3128, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 60.0, speed_m_s: 0.0180406, curvature_1_m: -33.0545, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 70.0, speed_m_s: 0.0177129, curvature_1_m: -33.4287, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 80.0, speed_m_s: 0.0198676, curvature_1_m: -40.0738, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 90.0, speed_m_s: 0.0215912, curvature_1_m: -41.9136, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0280444, curvature_1_m: -61.7934, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 110.0, speed_m_s: 0.0263084, curvature_1_m: -60.8133, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 120.0, speed_m_s: 0.0232153, curvature_1_m: -56.3032, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 130.0, speed_m_s: 0.0196734, curvature_1_m: -52.7263, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 140.0, speed_m_s: 0.0159161, curvature_1_m: -50.353, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0116702, curvature_1_m: -45.2389, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 160.0, speed_m_s: 0.0080848, curvature_1_m: -35.9994, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 170.0, speed_m_s: 0.00718295, curvature_1_m: -23.6954, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 180.0, speed_m_s: 0.00542697, curvature_1_m: -19.433, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 190.0, speed_m_s: 0.00381212, curvature_1_m: -22.3454, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00250696, curvature_1_m: -35.5101, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 210.0, speed_m_s: 0.00159326, curvature_1_m: -62.0561, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 220.0, speed_m_s: 0.00106681, curvature_1_m: -90.1808, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 230.0, speed_m_s: 0.00105449, curvature_1_m: -93.2397, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 240.0, speed_m_s: 0.000811419, curvature_1_m: -93.9872, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.000510345, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00147315, curvature_1_m: 92.5376, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -240.0, speed_m_s: 0.00147586, curvature_1_m: 85.3245, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -230.0, speed_m_s: 0.00203427, curvature_1_m: 61.6231, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -220.0, speed_m_s: 0.00290501, curvature_1_m: 42.0196, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -210.0, speed_m_s: 0.00417583, curvature_1_m: 31.3081, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.00575602, curvature_1_m: 30.0177, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -190.0, speed_m_s: 0.00743206, curvature_1_m: 33.9189, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -180.0, speed_m_s: 0.00897119, curvature_1_m: 41.9294, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -170.0, speed_m_s: 0.00996948, curvature_1_m: 55.2848, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -160.0, speed_m_s: 0.0142721, curvature_1_m: 60.8844, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0183717, curvature_1_m: 61.9878, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -140.0, speed_m_s: 0.0224152, curvature_1_m: 61.248, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -130.0, speed_m_s: 0.0263554, curvature_1_m: 61.556, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -120.0, speed_m_s: 0.030129, curvature_1_m: 64.8691, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -110.0, speed_m_s: 0.0330116, curvature_1_m: 66.3128, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0341607, curvature_1_m: 65.5541, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -90.0, speed_m_s: 0.0232367, curvature_1_m: 35.3351, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -80.0, speed_m_s: 0.0233782, curvature_1_m: 38.0221, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -70.0, speed_m_s: 0.0201506, curvature_1_m: 31.3422, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -60.0, speed_m_s: 0.0207935, curvature_1_m: 30.0879, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0204272, curvature_1_m: 28.2754, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -40.0, speed_m_s: 0.019669, curvature_1_m: 26.5125, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -30.0, speed_m_s: 0.0186274, curvature_1_m: 24.0022, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -20.0, speed_m_s: 0.0178592, curvature_1_m: 19.0421, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -10.0, speed_m_s: 0.0175517, curvature_1_m: 10.8475, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.01753, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 10.0, speed_m_s: 0.0175517, curvature_1_m: -10.8475, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 20.0, speed_m_s: 0.0178592, curvature_1_m: -19.0421, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 30.0, speed_m_s: 0.0186274, curvature_1_m: -24.0022, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 40.0, speed_m_s: 0.019669, curvature_1_m: -26.5125, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0204272, curvature_1_m: -28.2754, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 60.0, speed_m_s: 0.0207935, curvature_1_m: -30.0879, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 70.0, speed_m_s: 0.0201506, curvature_1_m: -31.3422, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 80.0, speed_m_s: 0.0233782, curvature_1_m: -38.0221, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 90.0, speed_m_s: 0.0232367, curvature_1_m: -35.3351, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0341607, curvature_1_m: -65.5541, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 110.0, speed_m_s: 0.0330116, curvature_1_m: -66.3128, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 120.0, speed_m_s: 0.030129, curvature_1_m: -64.8691, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 130.0, speed_m_s: 0.0263554, curvature_1_m: -61.556, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 140.0, speed_m_s: 0.0224152, curvature_1_m: -61.248, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0183717, curvature_1_m: -61.9878, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 160.0, speed_m_s: 0.0142721, curvature_1_m: -60.8844, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 170.0, speed_m_s: 0.00996948, curvature_1_m: -55.2848, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 180.0, speed_m_s: 0.00897119, curvature_1_m: -41.9294, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 190.0, speed_m_s: 0.00743206, curvature_1_m: -33.9189, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.00575602, curvature_1_m: -30.0177, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 210.0, speed_m_s: 0.00417583, curvature_1_m: -31.3081, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 220.0, speed_m_s: 0.00290501, curvature_1_m: -42.0196, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 230.0, speed_m_s: 0.00203427, curvature_1_m: -61.6231, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 240.0, speed_m_s: 0.00147586, curvature_1_m: -85.3245, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00147315, curvature_1_m: -92.5376, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00229473, curvature_1_m: 62.2159, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -240.0, speed_m_s: 0.00310253, curvature_1_m: 52.4907, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -230.0, speed_m_s: 0.00428442, curvature_1_m: 43.3224, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -220.0, speed_m_s: 0.00578716, curvature_1_m: 42.4886, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -210.0, speed_m_s: 0.00735816, curvature_1_m: 45.9865, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.00903268, curvature_1_m: 51.1245, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -190.0, speed_m_s: 0.0103859, curvature_1_m: 60.7915, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -180.0, speed_m_s: 0.0115419, curvature_1_m: 74.1293, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -170.0, speed_m_s: 0.0159385, curvature_1_m: 73.6152, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -160.0, speed_m_s: 0.0202609, curvature_1_m: 71.2656, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0244452, curvature_1_m: 68.8347, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -140.0, speed_m_s: 0.0286173, curvature_1_m: 67.4392, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -130.0, speed_m_s: 0.0329317, curvature_1_m: 66.4688, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -120.0, speed_m_s: 0.0369748, curvature_1_m: 68.9606, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -110.0, speed_m_s: 0.0394688, curvature_1_m: 69.0634, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0333235, curvature_1_m: 44.0382, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -90.0, speed_m_s: 0.0274731, curvature_1_m: 32.8942, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -80.0, speed_m_s: 0.0276899, curvature_1_m: 34.7153, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -70.0, speed_m_s: 0.022829, curvature_1_m: 28.0606, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -60.0, speed_m_s: 0.0239593, curvature_1_m: 26.2672, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0241996, curvature_1_m: 24.3443, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -40.0, speed_m_s: 0.0238878, curvature_1_m: 21.4774, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -30.0, speed_m_s: 0.0234375, curvature_1_m: 18.4039, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -20.0, speed_m_s: 0.0230729, curvature_1_m: 13.8526, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -10.0, speed_m_s: 0.0229899, curvature_1_m: 7.11718, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0228582, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 10.0, speed_m_s: 0.0229899, curvature_1_m: -7.11718, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 20.0, speed_m_s: 0.0230729, curvature_1_m: -13.8526, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 30.0, speed_m_s: 0.0234375, curvature_1_m: -18.4039, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 40.0, speed_m_s: 0.0238878, curvature_1_m: -21.4774, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0241996, curvature_1_m: -24.3443, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 60.0, speed_m_s: 0.0239593, curvature_1_m: -26.2672, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 70.0, speed_m_s: 0.022829, curvature_1_m: -28.0606, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 80.0, speed_m_s: 0.0276899, curvature_1_m: -34.7153, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 90.0, speed_m_s: 0.0274731, curvature_1_m: -32.8942, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0333235, curvature_1_m: -44.0382, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 110.0, speed_m_s: 0.0394688, curvature_1_m: -69.0634, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 120.0, speed_m_s: 0.0369748, curvature_1_m: -68.9606, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 130.0, speed_m_s: 0.0329317, curvature_1_m: -66.4688, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 140.0, speed_m_s: 0.0286173, curvature_1_m: -67.4392, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0244452, curvature_1_m: -68.8347, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 160.0, speed_m_s: 0.0202609, curvature_1_m: -71.2656, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 170.0, speed_m_s: 0.0159385, curvature_1_m: -73.6152, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 180.0, speed_m_s: 0.0115419, curvature_1_m: -74.1293, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 190.0, speed_m_s: 0.0103859, curvature_1_m: -60.7915, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.00903268, curvature_1_m: -51.1245, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 210.0, speed_m_s: 0.00735816, curvature_1_m: -45.9865, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 220.0, speed_m_s: 0.00578716, curvature_1_m: -42.4886, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 230.0, speed_m_s: 0.00428442, curvature_1_m: -43.3224, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 240.0, speed_m_s: 0.00310253, curvature_1_m: -52.4907, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00229473, curvature_1_m: -62.2159, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.00425939, curvature_1_m: 53.1171, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -240.0, speed_m_s: 0.0056475, curvature_1_m: 52.4331, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -230.0, speed_m_s: 0.00715289, curvature_1_m: 59.1722, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -220.0, speed_m_s: 0.00880901, curvature_1_m: 63.4374, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -210.0, speed_m_s: 0.0106733, curvature_1_m: 67.4708, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0123097, curvature_1_m: 77.0441, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -190.0, speed_m_s: 0.0134215, curvature_1_m: 86.0261, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -180.0, speed_m_s: 0.0170511, curvature_1_m: 84.1847, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -170.0, speed_m_s: 0.0216143, curvature_1_m: 79.5158, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -160.0, speed_m_s: 0.0258864, curvature_1_m: 75.8771, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0301598, curvature_1_m: 73.5785, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -140.0, speed_m_s: 0.0346428, curvature_1_m: 70.7883, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -130.0, speed_m_s: 0.0392997, curvature_1_m: 69.3001, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -120.0, speed_m_s: 0.0435006, curvature_1_m: 71.0992, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -110.0, speed_m_s: 0.0457768, curvature_1_m: 70.3756, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0379232, curvature_1_m: 37.0721, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -90.0, speed_m_s: 0.0321401, curvature_1_m: 30.3225, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -80.0, speed_m_s: 0.0326158, curvature_1_m: 31.423, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -70.0, speed_m_s: 0.0256403, curvature_1_m: 24.3575, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -60.0, speed_m_s: 0.0274632, curvature_1_m: 22.2999, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.028387, curvature_1_m: 20.1329, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -40.0, speed_m_s: 0.0287698, curvature_1_m: 17.4736, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -30.0, speed_m_s: 0.0289252, curvature_1_m: 13.7053, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -20.0, speed_m_s: 0.0291357, curvature_1_m: 9.23991, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -10.0, speed_m_s: 0.0289448, curvature_1_m: 4.75229, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.028848, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 10.0, speed_m_s: 0.0289448, curvature_1_m: -4.75229, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 20.0, speed_m_s: 0.0291357, curvature_1_m: -9.23991, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 30.0, speed_m_s: 0.0289252, curvature_1_m: -13.7053, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 40.0, speed_m_s: 0.0287698, curvature_1_m: -17.4736, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.028387, curvature_1_m: -20.1329, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 60.0, speed_m_s: 0.0274632, curvature_1_m: -22.2999, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 70.0, speed_m_s: 0.0256403, curvature_1_m: -24.3575, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 80.0, speed_m_s: 0.0326158, curvature_1_m: -31.423, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 90.0, speed_m_s: 0.0321401, curvature_1_m: -30.3225, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0379232, curvature_1_m: -37.0721, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 110.0, speed_m_s: 0.0457768, curvature_1_m: -70.3756, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 120.0, speed_m_s: 0.0435006, curvature_1_m: -71.0992, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 130.0, speed_m_s: 0.0392997, curvature_1_m: -69.3001, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 140.0, speed_m_s: 0.0346428, curvature_1_m: -70.7883, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0301598, curvature_1_m: -73.5785, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 160.0, speed_m_s: 0.0258864, curvature_1_m: -75.8771, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 170.0, speed_m_s: 0.0216143, curvature_1_m: -79.5158, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 180.0, speed_m_s: 0.0170511, curvature_1_m: -84.1847, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 190.0, speed_m_s: 0.0134215, curvature_1_m: -86.0261, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0123097, curvature_1_m: -77.0441, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 210.0, speed_m_s: 0.0106733, curvature_1_m: -67.4708, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 220.0, speed_m_s: 0.00880901, curvature_1_m: -63.4374, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 230.0, speed_m_s: 0.00715289, curvature_1_m: -59.1722, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 240.0, speed_m_s: 0.0056475, curvature_1_m: -52.4331, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.00425939, curvature_1_m: -53.1171, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.00688261, curvature_1_m: 69.6925, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -240.0, speed_m_s: 0.00854027, curvature_1_m: 74.1486, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -230.0, speed_m_s: 0.0104902, curvature_1_m: 78.6596, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -220.0, speed_m_s: 0.0127439, curvature_1_m: 81.9998, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -210.0, speed_m_s: 0.014668, curvature_1_m: 85.8644, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0156937, curvature_1_m: 92.4718, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -190.0, speed_m_s: 0.0174492, curvature_1_m: 94.1795, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -180.0, speed_m_s: 0.0224913, curvature_1_m: 87.1797, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -170.0, speed_m_s: 0.0268408, curvature_1_m: 82.5429, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -160.0, speed_m_s: 0.0311477, curvature_1_m: 79.5339, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0356717, curvature_1_m: 76.1299, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -140.0, speed_m_s: 0.0404999, curvature_1_m: 72.3488, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -130.0, speed_m_s: 0.0453862, curvature_1_m: 70.8864, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -120.0, speed_m_s: 0.049733, curvature_1_m: 72.0926, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -110.0, speed_m_s: 0.0519692, curvature_1_m: 70.8017, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0471073, curvature_1_m: 36.4012, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -90.0, speed_m_s: 0.0379823, curvature_1_m: 27.3396, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -80.0, speed_m_s: 0.0393136, curvature_1_m: 28.1725, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -70.0, speed_m_s: 0.0286848, curvature_1_m: 20.8814, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -60.0, speed_m_s: 0.0312975, curvature_1_m: 18.6472, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0329982, curvature_1_m: 16.2891, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -40.0, speed_m_s: 0.0341179, curvature_1_m: 13.4764, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -30.0, speed_m_s: 0.0350314, curvature_1_m: 9.96718, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -20.0, speed_m_s: 0.0416688, curvature_1_m: 6.20055, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -10.0, speed_m_s: 0.0417756, curvature_1_m: 3.16124, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0417752, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 10.0, speed_m_s: 0.0417756, curvature_1_m: -3.16124, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 20.0, speed_m_s: 0.0416688, curvature_1_m: -6.20055, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 30.0, speed_m_s: 0.0350314, curvature_1_m: -9.96718, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 40.0, speed_m_s: 0.0341179, curvature_1_m: -13.4764, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0329982, curvature_1_m: -16.2891, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 60.0, speed_m_s: 0.0312975, curvature_1_m: -18.6472, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 70.0, speed_m_s: 0.0286848, curvature_1_m: -20.8814, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 80.0, speed_m_s: 0.0393136, curvature_1_m: -28.1725, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 90.0, speed_m_s: 0.0379823, curvature_1_m: -27.3396, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0471073, curvature_1_m: -36.4012, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 110.0, speed_m_s: 0.0519692, curvature_1_m: -70.8017, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 120.0, speed_m_s: 0.049733, curvature_1_m: -72.0926, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 130.0, speed_m_s: 0.0453862, curvature_1_m: -70.8864, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 140.0, speed_m_s: 0.0404999, curvature_1_m: -72.3488, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0356717, curvature_1_m: -76.1299, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 160.0, speed_m_s: 0.0311477, curvature_1_m: -79.5339, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 170.0, speed_m_s: 0.0268408, curvature_1_m: -82.5429, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 180.0, speed_m_s: 0.0224913, curvature_1_m: -87.1797, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 190.0, speed_m_s: 0.0174492, curvature_1_m: -94.1795, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0156937, curvature_1_m: -92.4718, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 210.0, speed_m_s: 0.014668, curvature_1_m: -85.8644, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 220.0, speed_m_s: 0.0127439, curvature_1_m: -81.9998, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 230.0, speed_m_s: 0.0104902, curvature_1_m: -78.6596, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 240.0, speed_m_s: 0.00854027, curvature_1_m: -74.1486, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.00688261, curvature_1_m: -69.6925, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0103105, curvature_1_m: 87.5366, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -240.0, speed_m_s: 0.012698, curvature_1_m: 90.0092, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -230.0, speed_m_s: 0.0150655, curvature_1_m: 90.9637, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -220.0, speed_m_s: 0.0172469, curvature_1_m: 90.5269, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -210.0, speed_m_s: 0.0181474, curvature_1_m: 96.2446, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0191638, curvature_1_m: 98.8293, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -190.0, speed_m_s: 0.0228083, curvature_1_m: 94.6552, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -180.0, speed_m_s: 0.027375, curvature_1_m: 88.9925, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -170.0, speed_m_s: 0.0317122, curvature_1_m: 85.2105, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -160.0, speed_m_s: 0.0362586, curvature_1_m: 81.3048, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0409036, curvature_1_m: 77.4497, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -140.0, speed_m_s: 0.0460239, curvature_1_m: 73.0915, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -130.0, speed_m_s: 0.0511856, curvature_1_m: 71.482, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -120.0, speed_m_s: 0.0557268, curvature_1_m: 72.2902, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -110.0, speed_m_s: 0.0580554, curvature_1_m: 70.6235, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0574151, curvature_1_m: 37.2252, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -90.0, speed_m_s: 0.04584, curvature_1_m: 25.8383, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -80.0, speed_m_s: 0.0476781, curvature_1_m: 25.8043, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -70.0, speed_m_s: 0.0494118, curvature_1_m: 24.5881, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -60.0, speed_m_s: 0.0382443, curvature_1_m: 14.1694, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0413003, curvature_1_m: 12.0365, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -40.0, speed_m_s: 0.0437184, curvature_1_m: 9.4534, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -30.0, speed_m_s: 0.0454766, curvature_1_m: 6.75991, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -20.0, speed_m_s: 0.0458175, curvature_1_m: 4.71535, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -10.0, speed_m_s: 0.0459151, curvature_1_m: 2.42615, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0459025, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 10.0, speed_m_s: 0.0459151, curvature_1_m: -2.42615, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 20.0, speed_m_s: 0.0458175, curvature_1_m: -4.71535, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 30.0, speed_m_s: 0.0454766, curvature_1_m: -6.75991, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 40.0, speed_m_s: 0.0437184, curvature_1_m: -9.4534, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0413003, curvature_1_m: -12.0365, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 60.0, speed_m_s: 0.0382443, curvature_1_m: -14.1694, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 70.0, speed_m_s: 0.0494118, curvature_1_m: -24.5881, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 80.0, speed_m_s: 0.0476781, curvature_1_m: -25.8043, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 90.0, speed_m_s: 0.04584, curvature_1_m: -25.8383, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0574151, curvature_1_m: -37.2252, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 110.0, speed_m_s: 0.0580554, curvature_1_m: -70.6235, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 120.0, speed_m_s: 0.0557268, curvature_1_m: -72.2902, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 130.0, speed_m_s: 0.0511856, curvature_1_m: -71.482, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 140.0, speed_m_s: 0.0460239, curvature_1_m: -73.0915, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0409036, curvature_1_m: -77.4497, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 160.0, speed_m_s: 0.0362586, curvature_1_m: -81.3048, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 170.0, speed_m_s: 0.0317122, curvature_1_m: -85.2105, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 180.0, speed_m_s: 0.027375, curvature_1_m: -88.9925, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 190.0, speed_m_s: 0.0228083, curvature_1_m: -94.6552, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0191638, curvature_1_m: -98.8293, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 210.0, speed_m_s: 0.0181474, curvature_1_m: -96.2446, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 220.0, speed_m_s: 0.0172469, curvature_1_m: -90.5269, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 230.0, speed_m_s: 0.0150655, curvature_1_m: -90.9637, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 240.0, speed_m_s: 0.012698, curvature_1_m: -90.0092, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0103105, curvature_1_m: -87.5366, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0152734, curvature_1_m: 96.7402, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -240.0, speed_m_s: 0.0174555, curvature_1_m: 96.225, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -230.0, speed_m_s: 0.0195966, curvature_1_m: 95.2686, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -220.0, speed_m_s: 0.0207106, curvature_1_m: 98.4847, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -210.0, speed_m_s: 0.0216143, curvature_1_m: 100.719, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.022532, curvature_1_m: 101.956, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -190.0, speed_m_s: 0.0274868, curvature_1_m: 95.3344, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -180.0, speed_m_s: 0.031957, curvature_1_m: 90.4306, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -170.0, speed_m_s: 0.0363472, curvature_1_m: 86.6645, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -160.0, speed_m_s: 0.040942, curvature_1_m: 82.4693, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0459916, curvature_1_m: 77.7576, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -140.0, speed_m_s: 0.0511883, curvature_1_m: 73.3013, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -130.0, speed_m_s: 0.0566697, curvature_1_m: 71.312, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -120.0, speed_m_s: 0.0614536, curvature_1_m: 71.9607, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -110.0, speed_m_s: 0.0640186, curvature_1_m: 69.9725, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0723591, curvature_1_m: 42.387, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -90.0, speed_m_s: 0.0663796, curvature_1_m: 31.3459, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -80.0, speed_m_s: 0.0572234, curvature_1_m: 23.6641, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -70.0, speed_m_s: 0.0596938, curvature_1_m: 22.2425, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -60.0, speed_m_s: 0.0620633, curvature_1_m: 20.0239, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0505226, curvature_1_m: 9.0674, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -40.0, speed_m_s: 0.0539079, curvature_1_m: 6.60566, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -30.0, speed_m_s: 0.0554429, curvature_1_m: 4.9693, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -20.0, speed_m_s: 0.0560884, curvature_1_m: 3.45843, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -10.0, speed_m_s: 0.0563284, curvature_1_m: 1.77222, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0563212, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 10.0, speed_m_s: 0.0563284, curvature_1_m: -1.77222, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 20.0, speed_m_s: 0.0560884, curvature_1_m: -3.45843, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 30.0, speed_m_s: 0.0554429, curvature_1_m: -4.9693, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 40.0, speed_m_s: 0.0539079, curvature_1_m: -6.60566, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0505226, curvature_1_m: -9.0674, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 60.0, speed_m_s: 0.0620633, curvature_1_m: -20.0239, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 70.0, speed_m_s: 0.0596938, curvature_1_m: -22.2425, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 80.0, speed_m_s: 0.0572234, curvature_1_m: -23.6641, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 90.0, speed_m_s: 0.0663796, curvature_1_m: -31.3459, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0723591, curvature_1_m: -42.387, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 110.0, speed_m_s: 0.0640186, curvature_1_m: -69.9725, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 120.0, speed_m_s: 0.0614536, curvature_1_m: -71.9607, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 130.0, speed_m_s: 0.0566697, curvature_1_m: -71.312, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 140.0, speed_m_s: 0.0511883, curvature_1_m: -73.3013, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0459916, curvature_1_m: -77.7576, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 160.0, speed_m_s: 0.040942, curvature_1_m: -82.4693, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 170.0, speed_m_s: 0.0363472, curvature_1_m: -86.6645, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 180.0, speed_m_s: 0.031957, curvature_1_m: -90.4306, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 190.0, speed_m_s: 0.0274868, curvature_1_m: -95.3344, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.022532, curvature_1_m: -101.956, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 210.0, speed_m_s: 0.0216143, curvature_1_m: -100.719, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 220.0, speed_m_s: 0.0207106, curvature_1_m: -98.4847, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 230.0, speed_m_s: 0.0195966, curvature_1_m: -95.2686, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 240.0, speed_m_s: 0.0174555, curvature_1_m: -96.225, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0152734, curvature_1_m: -96.7402, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0200874, curvature_1_m: 99.547, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -240.0, speed_m_s: 0.0219504, curvature_1_m: 98.4931, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -230.0, speed_m_s: 0.0235408, curvature_1_m: 98.6313, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -220.0, speed_m_s: 0.0241668, curvature_1_m: 101.735, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -210.0, speed_m_s: 0.0248403, curvature_1_m: 103.181, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0266135, curvature_1_m: 102.276, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -190.0, speed_m_s: 0.0317668, curvature_1_m: 95.7729, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -180.0, speed_m_s: 0.0361399, curvature_1_m: 91.8087, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -170.0, speed_m_s: 0.0408096, curvature_1_m: 87.0357, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -160.0, speed_m_s: 0.0453795, curvature_1_m: 82.8813, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0507642, curvature_1_m: 77.623, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -140.0, speed_m_s: 0.0560668, curvature_1_m: 73.0222, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -130.0, speed_m_s: 0.0618251, curvature_1_m: 70.522, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -120.0, speed_m_s: 0.0668925, curvature_1_m: 71.1887, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -110.0, speed_m_s: 0.0697854, curvature_1_m: 69.0536, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0712855, curvature_1_m: 65.3083, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -90.0, speed_m_s: 0.081569, curvature_1_m: 30.66, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -80.0, speed_m_s: 0.0831708, curvature_1_m: 29.1294, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -70.0, speed_m_s: 0.0824956, curvature_1_m: 17.0898, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -60.0, speed_m_s: 0.0744534, curvature_1_m: 17.9372, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0776117, curvature_1_m: 15.0422, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -40.0, speed_m_s: 0.0613791, curvature_1_m: 4.65686, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -30.0, speed_m_s: 0.062937, curvature_1_m: 3.70729, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -20.0, speed_m_s: 0.0637765, curvature_1_m: 2.59141, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -10.0, speed_m_s: 0.0640397, curvature_1_m: 1.32967, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0639661, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 10.0, speed_m_s: 0.0640397, curvature_1_m: -1.32967, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 20.0, speed_m_s: 0.0637765, curvature_1_m: -2.59141, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 30.0, speed_m_s: 0.062937, curvature_1_m: -3.70729, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 40.0, speed_m_s: 0.0613791, curvature_1_m: -4.65686, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0776117, curvature_1_m: -15.0422, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 60.0, speed_m_s: 0.0744534, curvature_1_m: -17.9372, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 70.0, speed_m_s: 0.0824956, curvature_1_m: -17.0898, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 80.0, speed_m_s: 0.0831708, curvature_1_m: -29.1294, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 90.0, speed_m_s: 0.081569, curvature_1_m: -30.66, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0712855, curvature_1_m: -65.3083, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 110.0, speed_m_s: 0.0697854, curvature_1_m: -69.0536, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 120.0, speed_m_s: 0.0668925, curvature_1_m: -71.1887, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 130.0, speed_m_s: 0.0618251, curvature_1_m: -70.522, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 140.0, speed_m_s: 0.0560668, curvature_1_m: -73.0222, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0507642, curvature_1_m: -77.623, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 160.0, speed_m_s: 0.0453795, curvature_1_m: -82.8813, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 170.0, speed_m_s: 0.0408096, curvature_1_m: -87.0357, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 180.0, speed_m_s: 0.0361399, curvature_1_m: -91.8087, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 190.0, speed_m_s: 0.0317668, curvature_1_m: -95.7729, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0266135, curvature_1_m: -102.276, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 210.0, speed_m_s: 0.0248403, curvature_1_m: -103.181, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 220.0, speed_m_s: 0.0241668, curvature_1_m: -101.735, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 230.0, speed_m_s: 0.0235408, curvature_1_m: -98.6313, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 240.0, speed_m_s: 0.0219504, curvature_1_m: -98.4931, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0200874, curvature_1_m: -99.547, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0244975, curvature_1_m: 100.772, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -240.0, speed_m_s: 0.0261453, curvature_1_m: 99.4661, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -230.0, speed_m_s: 0.02679, curvature_1_m: 102.208, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -220.0, speed_m_s: 0.0273897, curvature_1_m: 103.654, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -210.0, speed_m_s: 0.0278679, curvature_1_m: 104.789, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0308497, curvature_1_m: 101.934, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -190.0, speed_m_s: 0.0356686, curvature_1_m: 96.6117, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -180.0, speed_m_s: 0.0400619, curvature_1_m: 92.3555, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -170.0, speed_m_s: 0.0448811, curvature_1_m: 87.1902, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -160.0, speed_m_s: 0.0495652, curvature_1_m: 82.7693, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0552047, curvature_1_m: 77.1704, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -140.0, speed_m_s: 0.0606696, curvature_1_m: 72.3522, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -130.0, speed_m_s: 0.06668, curvature_1_m: 69.1651, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -120.0, speed_m_s: 0.0720069, curvature_1_m: 69.9603, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -110.0, speed_m_s: 0.0754171, curvature_1_m: 67.6448, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0774296, curvature_1_m: 63.8443, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -90.0, speed_m_s: 0.0850747, curvature_1_m: 37.677, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -80.0, speed_m_s: 0.0890104, curvature_1_m: 25.2531, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -70.0, speed_m_s: 0.0909293, curvature_1_m: 22.7511, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -60.0, speed_m_s: 0.0895745, curvature_1_m: 11.5009, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0921604, curvature_1_m: 13.474, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -40.0, speed_m_s: 0.0950837, curvature_1_m: 10.6892, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -30.0, speed_m_s: 0.0957491, curvature_1_m: 5.62393, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -20.0, speed_m_s: 0.0681976, curvature_1_m: 1.7072, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -10.0, speed_m_s: 0.0686639, curvature_1_m: 0.897361, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0684141, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 10.0, speed_m_s: 0.0686639, curvature_1_m: -0.897361, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 20.0, speed_m_s: 0.0681976, curvature_1_m: -1.7072, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 30.0, speed_m_s: 0.0957491, curvature_1_m: -5.62393, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 40.0, speed_m_s: 0.0950837, curvature_1_m: -10.6892, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0921604, curvature_1_m: -13.474, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 60.0, speed_m_s: 0.0895745, curvature_1_m: -11.5009, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 70.0, speed_m_s: 0.0909293, curvature_1_m: -22.7511, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 80.0, speed_m_s: 0.0890104, curvature_1_m: -25.2531, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 90.0, speed_m_s: 0.0850747, curvature_1_m: -37.677, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0774296, curvature_1_m: -63.8443, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 110.0, speed_m_s: 0.0754171, curvature_1_m: -67.6448, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 120.0, speed_m_s: 0.0720069, curvature_1_m: -69.9603, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 130.0, speed_m_s: 0.06668, curvature_1_m: -69.1651, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 140.0, speed_m_s: 0.0606696, curvature_1_m: -72.3522, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0552047, curvature_1_m: -77.1704, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 160.0, speed_m_s: 0.0495652, curvature_1_m: -82.7693, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 170.0, speed_m_s: 0.0448811, curvature_1_m: -87.1902, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 180.0, speed_m_s: 0.0400619, curvature_1_m: -92.3555, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 190.0, speed_m_s: 0.0356686, curvature_1_m: -96.6117, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0308497, curvature_1_m: -101.934, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 210.0, speed_m_s: 0.0278679, curvature_1_m: -104.789, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 220.0, speed_m_s: 0.0273897, curvature_1_m: -103.654, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 230.0, speed_m_s: 0.02679, curvature_1_m: -102.208, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 240.0, speed_m_s: 0.0261453, curvature_1_m: -99.4661, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0244975, curvature_1_m: -100.772, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0285592, curvature_1_m: 101.233, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -240.0, speed_m_s: 0.0300058, curvature_1_m: 99.8978, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -230.0, speed_m_s: 0.0300826, curvature_1_m: 103.3, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -220.0, speed_m_s: 0.0303453, curvature_1_m: 105.229, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -210.0, speed_m_s: 0.0306674, curvature_1_m: 105.846, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0346059, curvature_1_m: 101.769, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -190.0, speed_m_s: 0.039079, curvature_1_m: 97.3655, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -180.0, speed_m_s: 0.043957, curvature_1_m: 91.699, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -170.0, speed_m_s: 0.0487181, curvature_1_m: 86.933, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -160.0, speed_m_s: 0.0534663, curvature_1_m: 82.3112, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0593108, curvature_1_m: 76.4626, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -140.0, speed_m_s: 0.065064, curvature_1_m: 71.2959, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -130.0, speed_m_s: 0.0713172, curvature_1_m: 67.2138, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -120.0, speed_m_s: 0.0766358, curvature_1_m: 68.6309, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -110.0, speed_m_s: 0.0807576, curvature_1_m: 66.0819, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0835035, curvature_1_m: 62.0646, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -90.0, speed_m_s: 0.0855376, curvature_1_m: 56.6973, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -80.0, speed_m_s: 0.0925568, curvature_1_m: 31.9429, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -70.0, speed_m_s: 0.0965273, curvature_1_m: 19.8075, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -60.0, speed_m_s: 0.0994043, curvature_1_m: 17.047, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.102167, curvature_1_m: 14.0304, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -40.0, speed_m_s: 0.102651, curvature_1_m: 8.81431, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -30.0, speed_m_s: 0.100211, curvature_1_m: 4.64954, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -20.0, speed_m_s: 0.10105, curvature_1_m: 3.0649, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -10.0, speed_m_s: 0.101307, curvature_1_m: 1.52636, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.101171, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 10.0, speed_m_s: 0.101307, curvature_1_m: -1.52636, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 20.0, speed_m_s: 0.10105, curvature_1_m: -3.0649, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 30.0, speed_m_s: 0.100211, curvature_1_m: -4.64954, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 40.0, speed_m_s: 0.102651, curvature_1_m: -8.81431, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.102167, curvature_1_m: -14.0304, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 60.0, speed_m_s: 0.0994043, curvature_1_m: -17.047, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 70.0, speed_m_s: 0.0965273, curvature_1_m: -19.8075, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 80.0, speed_m_s: 0.0925568, curvature_1_m: -31.9429, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 90.0, speed_m_s: 0.0855376, curvature_1_m: -56.6973, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0835035, curvature_1_m: -62.0646, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 110.0, speed_m_s: 0.0807576, curvature_1_m: -66.0819, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 120.0, speed_m_s: 0.0766358, curvature_1_m: -68.6309, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 130.0, speed_m_s: 0.0713172, curvature_1_m: -67.2138, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 140.0, speed_m_s: 0.065064, curvature_1_m: -71.2959, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0593108, curvature_1_m: -76.4626, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 160.0, speed_m_s: 0.0534663, curvature_1_m: -82.3112, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 170.0, speed_m_s: 0.0487181, curvature_1_m: -86.933, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 180.0, speed_m_s: 0.043957, curvature_1_m: -91.699, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 190.0, speed_m_s: 0.039079, curvature_1_m: -97.3655, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0346059, curvature_1_m: -101.769, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 210.0, speed_m_s: 0.0306674, curvature_1_m: -105.846, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 220.0, speed_m_s: 0.0303453, curvature_1_m: -105.229, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 230.0, speed_m_s: 0.0300826, curvature_1_m: -103.3, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 240.0, speed_m_s: 0.0300058, curvature_1_m: -99.8978, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0285592, curvature_1_m: -101.233, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0318983, curvature_1_m: 104.936, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -240.0, speed_m_s: 0.032488, curvature_1_m: 105.384, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -230.0, speed_m_s: 0.032895, curvature_1_m: 106.074, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -220.0, speed_m_s: 0.0330469, curvature_1_m: 106.774, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -210.0, speed_m_s: 0.0333796, curvature_1_m: 106.295, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0379081, curvature_1_m: 101.687, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -190.0, speed_m_s: 0.0423404, curvature_1_m: 97.3939, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -180.0, speed_m_s: 0.0474098, curvature_1_m: 91.3, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -170.0, speed_m_s: 0.0522733, curvature_1_m: 86.3384, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -160.0, speed_m_s: 0.0570792, curvature_1_m: 81.5381, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0630064, curvature_1_m: 75.6402, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -140.0, speed_m_s: 0.0692686, curvature_1_m: 69.9005, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -130.0, speed_m_s: 0.075655, curvature_1_m: 64.933, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -120.0, speed_m_s: 0.080852, curvature_1_m: 66.9152, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -110.0, speed_m_s: 0.0858224, curvature_1_m: 64.1577, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0895173, curvature_1_m: 59.8909, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -90.0, speed_m_s: 0.0923683, curvature_1_m: 54.4039, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -80.0, speed_m_s: 0.094893, curvature_1_m: 48.3006, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -70.0, speed_m_s: 0.101296, curvature_1_m: 27.7249, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -60.0, speed_m_s: 0.106064, curvature_1_m: 18.7506, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.109604, curvature_1_m: 11.8497, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -40.0, speed_m_s: 0.112158, curvature_1_m: 9.30157, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -30.0, speed_m_s: 0.113488, curvature_1_m: 6.98127, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -20.0, speed_m_s: 0.11459, curvature_1_m: 4.60725, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -10.0, speed_m_s: 0.115883, curvature_1_m: 2.23856, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.117326, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 10.0, speed_m_s: 0.115883, curvature_1_m: -2.23856, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 20.0, speed_m_s: 0.11459, curvature_1_m: -4.60725, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 30.0, speed_m_s: 0.113488, curvature_1_m: -6.98127, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 40.0, speed_m_s: 0.112158, curvature_1_m: -9.30157, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.109604, curvature_1_m: -11.8497, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 60.0, speed_m_s: 0.106064, curvature_1_m: -18.7506, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 70.0, speed_m_s: 0.101296, curvature_1_m: -27.7249, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 80.0, speed_m_s: 0.094893, curvature_1_m: -48.3006, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 90.0, speed_m_s: 0.0923683, curvature_1_m: -54.4039, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0895173, curvature_1_m: -59.8909, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 110.0, speed_m_s: 0.0858224, curvature_1_m: -64.1577, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 120.0, speed_m_s: 0.080852, curvature_1_m: -66.9152, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 130.0, speed_m_s: 0.075655, curvature_1_m: -64.933, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 140.0, speed_m_s: 0.0692686, curvature_1_m: -69.9005, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0630064, curvature_1_m: -75.6402, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 160.0, speed_m_s: 0.0570792, curvature_1_m: -81.5381, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 170.0, speed_m_s: 0.0522733, curvature_1_m: -86.3384, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 180.0, speed_m_s: 0.0474098, curvature_1_m: -91.3, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 190.0, speed_m_s: 0.0423404, curvature_1_m: -97.3939, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0379081, curvature_1_m: -101.687, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 210.0, speed_m_s: 0.0333796, curvature_1_m: -106.295, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 220.0, speed_m_s: 0.0330469, curvature_1_m: -106.774, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 230.0, speed_m_s: 0.032895, curvature_1_m: -106.074, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 240.0, speed_m_s: 0.032488, curvature_1_m: -105.384, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0318983, curvature_1_m: -104.936, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0351441, curvature_1_m: 105.456, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -240.0, speed_m_s: 0.035602, curvature_1_m: 105.482, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -230.0, speed_m_s: 0.0358199, curvature_1_m: 106.08, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -220.0, speed_m_s: 0.0359687, curvature_1_m: 105.908, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -210.0, speed_m_s: 0.0358625, curvature_1_m: 106.703, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0408559, curvature_1_m: 101.595, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -190.0, speed_m_s: 0.0453028, curvature_1_m: 97.1646, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -180.0, speed_m_s: 0.0500276, curvature_1_m: 91.9737, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -170.0, speed_m_s: 0.0555266, curvature_1_m: 85.4038, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -160.0, speed_m_s: 0.0605783, curvature_1_m: 80.4444, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0663584, curvature_1_m: 74.6174, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -140.0, speed_m_s: 0.0729071, curvature_1_m: 68.5821, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -130.0, speed_m_s: 0.0796769, curvature_1_m: 62.9283, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -120.0, speed_m_s: 0.0848419, curvature_1_m: 64.6086, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -110.0, speed_m_s: 0.0904345, curvature_1_m: 62.0706, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.095226, curvature_1_m: 57.4863, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -90.0, speed_m_s: 0.0989449, curvature_1_m: 52.2536, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -80.0, speed_m_s: 0.102545, curvature_1_m: 45.829, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -70.0, speed_m_s: 0.106234, curvature_1_m: 39.0489, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -60.0, speed_m_s: 0.110219, curvature_1_m: 32.1038, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.116684, curvature_1_m: 15.0713, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -40.0, speed_m_s: 0.119568, curvature_1_m: 10.215, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -30.0, speed_m_s: 0.121187, curvature_1_m: 7.63473, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -20.0, speed_m_s: 0.120402, curvature_1_m: 3.97679, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -10.0, speed_m_s: 0.122056, curvature_1_m: 1.90056, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.122743, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 10.0, speed_m_s: 0.122056, curvature_1_m: -1.90056, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 20.0, speed_m_s: 0.120402, curvature_1_m: -3.97679, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 30.0, speed_m_s: 0.121187, curvature_1_m: -7.63473, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 40.0, speed_m_s: 0.119568, curvature_1_m: -10.215, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.116684, curvature_1_m: -15.0713, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 60.0, speed_m_s: 0.110219, curvature_1_m: -32.1038, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 70.0, speed_m_s: 0.106234, curvature_1_m: -39.0489, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 80.0, speed_m_s: 0.102545, curvature_1_m: -45.829, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 90.0, speed_m_s: 0.0989449, curvature_1_m: -52.2536, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.095226, curvature_1_m: -57.4863, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 110.0, speed_m_s: 0.0904345, curvature_1_m: -62.0706, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 120.0, speed_m_s: 0.0848419, curvature_1_m: -64.6086, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 130.0, speed_m_s: 0.0796769, curvature_1_m: -62.9283, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 140.0, speed_m_s: 0.0729071, curvature_1_m: -68.5821, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0663584, curvature_1_m: -74.6174, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 160.0, speed_m_s: 0.0605783, curvature_1_m: -80.4444, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 170.0, speed_m_s: 0.0555266, curvature_1_m: -85.4038, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 180.0, speed_m_s: 0.0500276, curvature_1_m: -91.9737, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 190.0, speed_m_s: 0.0453028, curvature_1_m: -97.1646, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0408559, curvature_1_m: -101.595, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 210.0, speed_m_s: 0.0358625, curvature_1_m: -106.703, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 220.0, speed_m_s: 0.0359687, curvature_1_m: -105.908, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 230.0, speed_m_s: 0.0358199, curvature_1_m: -106.08, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 240.0, speed_m_s: 0.035602, curvature_1_m: -105.482, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0351441, curvature_1_m: -105.456, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0383542, curvature_1_m: 105.88, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -240.0, speed_m_s: 0.0383871, curvature_1_m: 106.746, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -230.0, speed_m_s: 0.0385062, curvature_1_m: 106.526, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -220.0, speed_m_s: 0.0384262, curvature_1_m: 106.405, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -210.0, speed_m_s: 0.0382566, curvature_1_m: 106.645, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0434909, curvature_1_m: 101.266, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -190.0, speed_m_s: 0.0479698, curvature_1_m: 96.7228, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -180.0, speed_m_s: 0.0526427, curvature_1_m: 91.603, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -170.0, speed_m_s: 0.058658, curvature_1_m: 84.1159, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -160.0, speed_m_s: 0.063851, curvature_1_m: 78.8636, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0695018, curvature_1_m: 73.3457, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -140.0, speed_m_s: 0.0760033, curvature_1_m: 67.3224, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -130.0, speed_m_s: 0.0830511, curvature_1_m: 61.3308, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -120.0, speed_m_s: 0.0887161, curvature_1_m: 61.7927, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -110.0, speed_m_s: 0.0945437, curvature_1_m: 59.7385, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.100462, curvature_1_m: 55.1227, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -90.0, speed_m_s: 0.105586, curvature_1_m: 49.3377, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -80.0, speed_m_s: 0.110242, curvature_1_m: 43.1428, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -70.0, speed_m_s: 0.114946, curvature_1_m: 36.4472, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -60.0, speed_m_s: 0.120238, curvature_1_m: 29.5533, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.125546, curvature_1_m: 23.0902, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -40.0, speed_m_s: 0.129141, curvature_1_m: 17.8217, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -30.0, speed_m_s: 0.132394, curvature_1_m: 12.9436, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -20.0, speed_m_s: 0.13091, curvature_1_m: 5.46472, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -10.0, speed_m_s: 0.13155, curvature_1_m: 2.32485, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.133248, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 10.0, speed_m_s: 0.13155, curvature_1_m: -2.32485, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 20.0, speed_m_s: 0.13091, curvature_1_m: -5.46472, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 30.0, speed_m_s: 0.132394, curvature_1_m: -12.9436, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 40.0, speed_m_s: 0.129141, curvature_1_m: -17.8217, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.125546, curvature_1_m: -23.0902, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 60.0, speed_m_s: 0.120238, curvature_1_m: -29.5533, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 70.0, speed_m_s: 0.114946, curvature_1_m: -36.4472, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 80.0, speed_m_s: 0.110242, curvature_1_m: -43.1428, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 90.0, speed_m_s: 0.105586, curvature_1_m: -49.3377, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.100462, curvature_1_m: -55.1227, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 110.0, speed_m_s: 0.0945437, curvature_1_m: -59.7385, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 120.0, speed_m_s: 0.0887161, curvature_1_m: -61.7927, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 130.0, speed_m_s: 0.0830511, curvature_1_m: -61.3308, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 140.0, speed_m_s: 0.0760033, curvature_1_m: -67.3224, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0695018, curvature_1_m: -73.3457, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 160.0, speed_m_s: 0.063851, curvature_1_m: -78.8636, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 170.0, speed_m_s: 0.058658, curvature_1_m: -84.1159, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 180.0, speed_m_s: 0.0526427, curvature_1_m: -91.603, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 190.0, speed_m_s: 0.0479698, curvature_1_m: -96.7228, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0434909, curvature_1_m: -101.266, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 210.0, speed_m_s: 0.0382566, curvature_1_m: -106.645, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 220.0, speed_m_s: 0.0384262, curvature_1_m: -106.405, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 230.0, speed_m_s: 0.0385062, curvature_1_m: -106.526, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 240.0, speed_m_s: 0.0383871, curvature_1_m: -106.746, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0383542, curvature_1_m: -105.88, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0412205, curvature_1_m: 105.956, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -240.0, speed_m_s: 0.0411211, curvature_1_m: 106.599, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -230.0, speed_m_s: 0.0409704, curvature_1_m: 106.92, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -220.0, speed_m_s: 0.0407882, curvature_1_m: 106.519, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -210.0, speed_m_s: 0.0404194, curvature_1_m: 106.324, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0458762, curvature_1_m: 100.534, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -190.0, speed_m_s: 0.0505361, curvature_1_m: 95.7578, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -180.0, speed_m_s: 0.05538, curvature_1_m: 90.0307, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -170.0, speed_m_s: 0.0611752, curvature_1_m: 83.1722, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -160.0, speed_m_s: 0.0668438, curvature_1_m: 77.3118, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0731014, curvature_1_m: 71.1022, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -140.0, speed_m_s: 0.0793577, curvature_1_m: 65.3979, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -130.0, speed_m_s: 0.0862765, curvature_1_m: 59.5081, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -120.0, speed_m_s: 0.0924396, curvature_1_m: 58.8021, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -110.0, speed_m_s: 0.0980617, curvature_1_m: 57.532, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.105083, curvature_1_m: 52.5924, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -90.0, speed_m_s: 0.111781, curvature_1_m: 46.5054, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -80.0, speed_m_s: 0.117633, curvature_1_m: 40.49, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -70.0, speed_m_s: 0.123673, curvature_1_m: 33.8528, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -60.0, speed_m_s: 0.129974, curvature_1_m: 27.245, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.13419, curvature_1_m: 22.0009, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -40.0, speed_m_s: 0.13797, curvature_1_m: 17.0415, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -30.0, speed_m_s: 0.141306, curvature_1_m: 12.4541, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -20.0, speed_m_s: 0.1444, curvature_1_m: 8.07788, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -10.0, speed_m_s: 0.147524, curvature_1_m: 3.91181, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.151111, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 10.0, speed_m_s: 0.147524, curvature_1_m: -3.91181, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 20.0, speed_m_s: 0.1444, curvature_1_m: -8.07788, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 30.0, speed_m_s: 0.141306, curvature_1_m: -12.4541, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 40.0, speed_m_s: 0.13797, curvature_1_m: -17.0415, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.13419, curvature_1_m: -22.0009, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 60.0, speed_m_s: 0.129974, curvature_1_m: -27.245, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 70.0, speed_m_s: 0.123673, curvature_1_m: -33.8528, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 80.0, speed_m_s: 0.117633, curvature_1_m: -40.49, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 90.0, speed_m_s: 0.111781, curvature_1_m: -46.5054, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.105083, curvature_1_m: -52.5924, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 110.0, speed_m_s: 0.0980617, curvature_1_m: -57.532, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 120.0, speed_m_s: 0.0924396, curvature_1_m: -58.8021, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 130.0, speed_m_s: 0.0862765, curvature_1_m: -59.5081, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 140.0, speed_m_s: 0.0793577, curvature_1_m: -65.3979, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0731014, curvature_1_m: -71.1022, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 160.0, speed_m_s: 0.0668438, curvature_1_m: -77.3118, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 170.0, speed_m_s: 0.0611752, curvature_1_m: -83.1722, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 180.0, speed_m_s: 0.05538, curvature_1_m: -90.0307, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 190.0, speed_m_s: 0.0505361, curvature_1_m: -95.7578, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0458762, curvature_1_m: -100.534, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 210.0, speed_m_s: 0.0404194, curvature_1_m: -106.324, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 220.0, speed_m_s: 0.0407882, curvature_1_m: -106.519, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 230.0, speed_m_s: 0.0409704, curvature_1_m: -106.92, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 240.0, speed_m_s: 0.0411211, curvature_1_m: -106.599, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0412205, curvature_1_m: -105.956, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0439162, curvature_1_m: 105.945, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -240.0, speed_m_s: 0.0436271, curvature_1_m: 106.624, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -230.0, speed_m_s: 0.0433353, curvature_1_m: 106.726, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -220.0, speed_m_s: 0.0430183, curvature_1_m: 106.059, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -210.0, speed_m_s: 0.0424283, curvature_1_m: 106.087, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0479597, curvature_1_m: 99.9302, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -190.0, speed_m_s: 0.0528845, curvature_1_m: 94.3819, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -180.0, speed_m_s: 0.0574697, curvature_1_m: 89.3138, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -170.0, speed_m_s: 0.0626516, curvature_1_m: 83.4043, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -160.0, speed_m_s: 0.0687755, curvature_1_m: 76.5472, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0755533, curvature_1_m: 69.6177, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -140.0, speed_m_s: 0.082726, curvature_1_m: 63.0201, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -130.0, speed_m_s: 0.0901273, curvature_1_m: 56.8215, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -120.0, speed_m_s: 0.0961868, curvature_1_m: 55.3772, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -110.0, speed_m_s: 0.102055, curvature_1_m: 53.7161, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.109177, curvature_1_m: 49.5325, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -90.0, speed_m_s: 0.117542, curvature_1_m: 43.4532, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -80.0, speed_m_s: 0.125077, curvature_1_m: 37.3905, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -70.0, speed_m_s: 0.132432, curvature_1_m: 31.1475, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -60.0, speed_m_s: 0.137909, curvature_1_m: 25.7374, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.142229, curvature_1_m: 20.94, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -40.0, speed_m_s: 0.146216, curvature_1_m: 16.2564, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -30.0, speed_m_s: 0.149559, curvature_1_m: 11.9335, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -20.0, speed_m_s: 0.152386, curvature_1_m: 7.80107, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -10.0, speed_m_s: 0.155931, curvature_1_m: 3.78093, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.158092, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 10.0, speed_m_s: 0.155931, curvature_1_m: -3.78093, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 20.0, speed_m_s: 0.152386, curvature_1_m: -7.80107, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 30.0, speed_m_s: 0.149559, curvature_1_m: -11.9335, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 40.0, speed_m_s: 0.146216, curvature_1_m: -16.2564, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.142229, curvature_1_m: -20.94, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 60.0, speed_m_s: 0.137909, curvature_1_m: -25.7374, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 70.0, speed_m_s: 0.132432, curvature_1_m: -31.1475, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 80.0, speed_m_s: 0.125077, curvature_1_m: -37.3905, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 90.0, speed_m_s: 0.117542, curvature_1_m: -43.4532, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.109177, curvature_1_m: -49.5325, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 110.0, speed_m_s: 0.102055, curvature_1_m: -53.7161, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 120.0, speed_m_s: 0.0961868, curvature_1_m: -55.3772, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 130.0, speed_m_s: 0.0901273, curvature_1_m: -56.8215, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 140.0, speed_m_s: 0.082726, curvature_1_m: -63.0201, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0755533, curvature_1_m: -69.6177, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 160.0, speed_m_s: 0.0687755, curvature_1_m: -76.5472, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 170.0, speed_m_s: 0.0626516, curvature_1_m: -83.4043, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 180.0, speed_m_s: 0.0574697, curvature_1_m: -89.3138, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 190.0, speed_m_s: 0.0528845, curvature_1_m: -94.3819, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0479597, curvature_1_m: -99.9302, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 210.0, speed_m_s: 0.0424283, curvature_1_m: -106.087, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 220.0, speed_m_s: 0.0430183, curvature_1_m: -106.059, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 230.0, speed_m_s: 0.0433353, curvature_1_m: -106.726, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 240.0, speed_m_s: 0.0436271, curvature_1_m: -106.624, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0439162, curvature_1_m: -105.945, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0464051, curvature_1_m: 105.999, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -240.0, speed_m_s: 0.045968, curvature_1_m: 106.42, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -230.0, speed_m_s: 0.0455347, curvature_1_m: 106.279, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -220.0, speed_m_s: 0.0449978, curvature_1_m: 105.781, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -210.0, speed_m_s: 0.044329, curvature_1_m: 105.513, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0498152, curvature_1_m: 99.0103, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -190.0, speed_m_s: 0.0548039, curvature_1_m: 93.3402, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -180.0, speed_m_s: 0.0596707, curvature_1_m: 87.4875, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -170.0, speed_m_s: 0.0650656, curvature_1_m: 81.1919, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -160.0, speed_m_s: 0.0708716, curvature_1_m: 74.9856, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0773711, curvature_1_m: 68.3845, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -140.0, speed_m_s: 0.0849677, curvature_1_m: 61.2362, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -130.0, speed_m_s: 0.092364, curvature_1_m: 55.1174, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -120.0, speed_m_s: 0.0999025, curvature_1_m: 51.7169, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -110.0, speed_m_s: 0.10618, curvature_1_m: 49.6712, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.113475, curvature_1_m: 45.9741, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -90.0, speed_m_s: 0.123082, curvature_1_m: 39.8879, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -80.0, speed_m_s: 0.132514, curvature_1_m: 34.0949, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -70.0, speed_m_s: 0.140005, curvature_1_m: 28.6364, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -60.0, speed_m_s: 0.145043, curvature_1_m: 24.2704, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.149747, curvature_1_m: 19.7494, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -40.0, speed_m_s: 0.153549, curvature_1_m: 15.5463, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -30.0, speed_m_s: 0.15722, curvature_1_m: 11.3947, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -20.0, speed_m_s: 0.159998, curvature_1_m: 7.43629, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -10.0, speed_m_s: 0.162478, curvature_1_m: 3.53782, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.163514, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 10.0, speed_m_s: 0.162478, curvature_1_m: -3.53782, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 20.0, speed_m_s: 0.159998, curvature_1_m: -7.43629, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 30.0, speed_m_s: 0.15722, curvature_1_m: -11.3947, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 40.0, speed_m_s: 0.153549, curvature_1_m: -15.5463, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.149747, curvature_1_m: -19.7494, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 60.0, speed_m_s: 0.145043, curvature_1_m: -24.2704, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 70.0, speed_m_s: 0.140005, curvature_1_m: -28.6364, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 80.0, speed_m_s: 0.132514, curvature_1_m: -34.0949, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 90.0, speed_m_s: 0.123082, curvature_1_m: -39.8879, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.113475, curvature_1_m: -45.9741, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 110.0, speed_m_s: 0.10618, curvature_1_m: -49.6712, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 120.0, speed_m_s: 0.0999025, curvature_1_m: -51.7169, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 130.0, speed_m_s: 0.092364, curvature_1_m: -55.1174, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 140.0, speed_m_s: 0.0849677, curvature_1_m: -61.2362, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0773711, curvature_1_m: -68.3845, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 160.0, speed_m_s: 0.0708716, curvature_1_m: -74.9856, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 170.0, speed_m_s: 0.0650656, curvature_1_m: -81.1919, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 180.0, speed_m_s: 0.0596707, curvature_1_m: -87.4875, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 190.0, speed_m_s: 0.0548039, curvature_1_m: -93.3402, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0498152, curvature_1_m: -99.0103, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 210.0, speed_m_s: 0.044329, curvature_1_m: -105.513, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 220.0, speed_m_s: 0.0449978, curvature_1_m: -105.781, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 230.0, speed_m_s: 0.045536, curvature_1_m: -106.276, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 240.0, speed_m_s: 0.0459712, curvature_1_m: -106.412, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0463988, curvature_1_m: -106.011, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 5.98048, speed_m_s: 0.00156997}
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
    - [145.21543542250006, 144.04901324927917, 142.8212001682735, 136.359190055006, 121.04272224414639, 101.89290388576754,
      90.67932775702911, 69.1491270446993, 36.99290837778039, 36.99290837778039, 36.99290837778039, 36.99290837778039, 36.99290837778039,
      36.99290837778039, 36.99290837778039, 36.99290837778039, 36.99290837778039, 36.99290837778039, 34.41364842601657, 34.41364842601657,
      34.41364842601657, 34.41364842601657, 29.556075857810903, 6.451599985835102, 6.451599985835102, 2.8421709430404007e-13,
      -6.451599985835301, -6.451599985835301, -29.556075857811727, -34.413648426018945, -34.413648426018945, -34.413648426018945,
      -34.413648426018945, -36.99290837814288, -36.99290837814288, -36.99290837814288, -36.99290837814288, -36.99290837814288,
      -36.99290837814288, -36.99290837814288, -36.99290837814288, -36.99290837814288, -36.99290837814288, -69.1491270513389,
      -90.67932775837053, -101.89290388023761, -121.04272225672662, -136.3591900974053, -142.8212002277788, -144.04901331319516,
      -145.21543548508947]
    - [128.69153292040482, 115.58232285922116, 114.96755197913623, 114.96755197913623, 99.86703911830526, 65.60743042980211,
      46.31421441415263, 43.049581265535345, 43.049581265535345, 43.049581265535345, 43.049581265535345, 43.049581265535345,
      43.049581265535345, 43.049581265535345, 43.049581265535345, 43.049581265535345, 42.952180260341, 42.23601843617766,
      35.04867666269813, 34.35873714088351, 34.35873714088351, 34.35873714088351, 32.45486881528573, 24.96962157037367, 6.1785059104760265,
      -1.8189894035458565e-12, -6.1785059104767015, -24.969621570374102, -32.454868815310135, -34.35873714095112, -34.35873714095112,
      -34.35873714095112, -35.04867666220643, -42.23601843223318, -42.95218026327662, -43.04958127830885, -43.04958127830885,
      -43.04958127830885, -43.04958127830885, -43.04958127830885, -43.04958127830885, -43.04958127830885, -43.04958127830885,
      -43.04958127830885, -46.31421441016214, -65.60743040694975, -99.8670391240314, -114.96755203454322, -114.96755203454322,
      -115.5823229042644, -128.69153295241534]
    - [112.22898613878763, 92.07257935024975, 85.36893074704125, 85.36893074704125, 72.27922324695274, 49.97080829614591,
      49.97080829614591, 49.97080829614591, 49.97080829614591, 49.97080829614591, 49.97080829614591, 49.97080829614591, 49.97080829614591,
      49.97080829614591, 49.97080829614591, 49.97080829614591, 43.720507868789035, 43.29156757467277, 33.97906303446044, 32.30038317766666,
      32.30038317766666, 31.30499203093988, 30.37719210006822, 28.189586904640095, 9.848062292897325, 3.765876499528531e-13,
      -9.848062292896586, -28.189586904638, -30.377192100057805, -31.304992030843827, -32.30038317783151, -32.30038317783151,
      -33.97906303429533, -43.29156756941372, -43.72050787080879, -49.970808308831394, -49.970808308831394, -49.970808308831394,
      -49.970808308831394, -49.970808308831394, -49.970808308831394, -49.970808308831394, -49.970808308831394, -49.970808308831394,
      -49.970808308831394, -49.970808308831394, -72.27922325666354, -85.36893079148619, -85.36893079148619, -92.0725793775935,
      -112.22898614597428]
    - [84.05547907193093, 75.32659747651518, 65.54232936152765, 61.44947370608403, 61.44947370608403, 61.44947370608403, 61.44947370608403,
      61.44947370608403, 61.44947370608403, 61.44947370608403, 61.44947370608403, 61.44947370608403, 61.44947370608403, 61.44947370608403,
      61.44947370608403, 61.44947370608403, 36.265554296569526, 36.265554296569526, 31.983380276433373, 29.127217153796614,
      28.095357926983887, 25.192969317592713, 22.54000255830993, 18.529016794623093, 11.810340878975463, -1.8474111129762605e-13,
      -11.810340878975765, -18.52901679462213, -22.540002558322833, -25.192969317626876, -28.0953579268346, -29.127217153884818,
      -31.983380276601455, -36.265554295806666, -36.265554295806666, -61.449473715280405, -61.449473715280405, -61.449473715280405,
      -61.449473715280405, -61.449473715280405, -61.449473715280405, -61.449473715280405, -61.449473715280405, -61.449473715280405,
      -61.449473715280405, -61.449473715280405, -61.449473715280405, -61.449473715280405, -65.54232937937161, -75.3265974873465,
      -84.05547906828872]
    - [69.97607756084734, 69.97607756084734, 69.97607756084734, 69.97607756084734, 69.97607756084734, 69.97607756084734, 69.97607756084734,
      69.97607756084734, 69.97607756084734, 69.97607756084734, 69.97607756084734, 69.97607756084734, 69.97607756084734, 69.97607756084734,
      69.97607756084734, 51.79556956414242, 30.21171892456885, 30.21171892456885, 27.924003962746582, 24.421190027591777,
      23.324813862498758, 19.836736169067713, 16.976886067132625, 11.957726343042012, 5.57821078526954, 6.252776074688882e-13,
      -5.578210785268322, -11.957726343042008, -16.97688606711913, -19.836736169077408, -23.324813862538832, -24.42119002756357,
      -27.92400396269302, -30.2117189246771, -30.2117189246771, -51.79556957099287, -69.97607756010552, -69.97607756010552,
      -69.97607756010552, -69.97607756010552, -69.97607756010552, -69.97607756010552, -69.97607756010552, -69.97607756010552,
      -69.97607756010552, -69.97607756010552, -69.97607756010552, -69.97607756010552, -69.97607756010552, -69.97607756010552,
      -69.97607756010552]
    - [79.74673344815483, 79.74673344815483, 79.74673344815483, 79.74673344815483, 79.74673344815483, 79.74673344815483, 79.74673344815483,
      79.74673344815483, 79.74673344815483, 79.74673344815483, 79.74673344815483, 73.73704487013339, 71.99553984920203, 71.99553984920203,
      71.99553984920203, 44.95375661737215, 28.122981587478776, 28.122981587478776, 23.853665562013738, 19.375564728863417,
      19.375564728863417, 16.17067642692249, 11.880217509831638, 7.107288382400952, 3.7751373482518886, -1.3713474800169934e-12,
      -3.7751373482530113, -7.107288382403382, -11.880217509834274, -16.17067642691977, -19.37556472885006, -19.37556472885006,
      -23.85366556206923, -28.12298158707862, -28.12298158707862, -44.95375662194967, -71.99553984898093, -71.99553984898093,
      -71.99553984898093, -73.73704487028776, -79.74673344830401, -79.74673344830401, -79.74673344830401, -79.74673344830401,
      -79.74673344830401, -79.74673344830401, -79.74673344830401, -79.74673344830401, -79.74673344830401, -79.74673344830401,
      -79.74673344830401]
    - [89.31179960682822, 89.31179960682822, 89.31179960682822, 89.31179960682822, 89.31179960682822, 89.31179960682822, 89.31179960682822,
      89.31179960682822, 89.31179960682822, 84.27973339728999, 79.72117483009067, 74.28709709330204, 72.15571262570401, 72.15571262570401,
      72.15571262570401, 44.2326279655279, 24.748172533954296, 24.748172533954296, 24.748172533954296, 16.63158890016306,
      11.97419214488221, 11.460657453058076, 7.739306602820548, 4.904660520652563, 2.711501193078263, 3.481659405224491e-13,
      -2.7115011930772397, -4.904660520651433, -7.7393066028215, -11.46065745306278, -11.974192144860567, -16.631588900209422,
      -24.748172534380302, -24.748172534380302, -24.748172534380302, -44.23262796840997, -72.15571262575632, -72.15571262575632,
      -72.15571262575632, -74.28709709323401, -79.72117483084632, -84.27973339623618, -89.3117996070358, -89.3117996070358,
      -89.3117996070358, -89.3117996070358, -89.3117996070358, -89.3117996070358, -89.3117996070358, -89.3117996070358, -89.3117996070358]
    - [97.01035217607334, 97.01035217607334, 97.01035217607334, 97.01035217607334, 97.01035217607334, 97.01035217607334, 97.01035217607334,
      96.65789413321009, 88.3600424216115, 85.00081833617755, 81.31009635882917, 75.43306896350879, 72.15915302962466, 72.15915302962466,
      72.15915302962466, 54.54711555458032, 28.395958451922702, 24.545234030322774, 24.348030493345227, 22.965791776276, 10.34709381304068,
      5.159538190875082, 5.159538190875082, 4.047623518007498, 1.875431026047984, -2.7000623958883807e-13, -1.8754310260492133,
      -4.04762351801044, -5.159538190872119, -5.159538190872119, -10.34709381307151, -22.965791776282245, -24.348030493298594,
      -24.545234030325517, -28.39595845254304, -54.547115555599675, -72.15915302971507, -72.15915302971507, -72.15915302971507,
      -75.43306896297767, -81.31009635881219, -85.00081833357666, -88.3600424280913, -96.65789414237395, -97.0103521673127,
      -97.0103521673127, -97.0103521673127, -97.0103521673127, -97.0103521673127, -97.0103521673127, -97.0103521673127]
    - [100.86425156669826, 100.86425156669826, 100.86425156669826, 100.86425156669826, 100.86425156669826, 100.86425156669826,
      100.86425156669826, 94.0489310403635, 90.59870122412947, 85.82267749038701, 81.44402915856222, 75.14026825094788, 71.04657179588548,
      71.04657179588548, 71.04657179588548, 70.45449309924322, 42.01629392627572, 23.78216837003683, 18.337931552765554, 18.337931552765554,
      17.597832131298958, 5.921775771796483, 2.805085979245959, 2.5711424157085006, 1.5446650240985633, 2.842170943040401e-14,
      -1.544665024097668, -2.57114241570698, -2.8050859792445806, -5.921775771806367, -17.597832131346642, -18.33793155272525,
      -18.33793155272525, -23.78216836981577, -42.01629392617055, -70.45449309908875, -71.04657179587608, -71.04657179587608,
      -71.04657179587608, -75.14026824947325, -81.44402916325002, -85.82267748997745, -90.5987012257768, -94.0489309806854,
      -100.864251618796, -100.864251618796, -100.864251618796, -100.864251618796, -100.864251618796, -100.864251618796, -100.864251618796]
    - [102.34585595535866, 102.34585595535866, 102.34585595535866, 102.34585595535866, 102.34585595535866, 102.34585595535866,
      102.34585595535866, 95.20229741570931, 91.50968047538663, 85.58782772805408, 80.86215082068107, 75.1116720628097, 69.18699633928875,
      69.18699633928875, 69.18699633928875, 69.18699633928875, 52.75711080518423, 25.970409040637918, 18.506082742087187,
      14.155753337902027, 14.155753337902027, 12.954425329286508, 6.585686433343227, 0.7662501747928232, 0.4597697588684113,
      -5.329070518200751e-13, -0.4597697588698253, -0.7662501747949193, -6.585686433344932, -12.954425329278187, -14.155753337902304,
      -14.155753337902304, -18.506082742103352, -25.97040904064425, -52.75711080541835, -69.18699633921058, -69.18699633921058,
      -69.18699633921058, -69.18699633921058, -75.11167206574483, -80.86215081640894, -85.58782771116508, -91.50968049891017,
      -95.20229747421284, -102.34585609375196, -102.34585609375196, -102.34585609375196, -102.34585609375196, -102.34585609375196,
      -102.34585609375196, -102.34585609375196]
    - [104.46369435564866, 104.46369435564866, 104.46369435564866, 104.46369435564866, 104.46369435564866, 104.46369435564866,
      101.8118444851779, 96.11934976685106, 89.2902844456894, 85.74888277897278, 80.1186472917179, 74.12863771419924, 67.52771974401712,
      67.52771974401712, 67.52771974401712, 63.078093794571316, 62.07059823068603, 42.55913438934422, 19.453173111158506,
      15.976789262997599, 15.43811174009754, 9.568270090655673, 4.442035370903412, 4.035808642332441, 2.1927487393280956,
      4.405364961712621e-13, -2.192748739327655, -4.035808642331233, -4.442035370903071, -9.56827009066005, -15.438111740094442,
      -15.976789263007241, -19.453173111100064, -42.55913438938238, -62.0705982312559, -63.078093793949336, -67.52771974431086,
      -67.52771974431086, -67.52771974431086, -74.12863770938496, -80.11864729243102, -85.7488828219314, -89.29028443030846,
      -96.119349582435, -101.81184418105688, -104.46369357968744, -104.46369357968744, -104.46369357968744, -104.46369357968744,
      -104.46369357968744, -104.46369357968744]
    - [106.35157866737607, 106.35157866737607, 106.35157866737607, 106.35157866737607, 106.35157866737607, 106.35157866737607,
      100.62221569698423, 96.2719082050512, 89.41593746147862, 84.54745058696936, 79.10799138106923, 72.90357482561443, 65.74598143483759,
      65.74598143483759, 65.74598143483759, 60.1904908730091, 56.31671420137944, 53.08828196871867, 38.233024352538834, 24.487090346991977,
      9.358555314551936, 7.069042351904201, 7.069042351904201, 5.070338026632882, 2.6202793905242316, -9.237055564881302e-14,
      -2.6202793905242316, -5.070338026632086, -7.069042351907385, -7.069042351907385, -9.358555314546216, -24.487090346991884,
      -38.2330243526712, -53.088281968805795, -56.31671420091208, -60.19049087285622, -65.74598143652229, -65.74598143652229,
      -65.74598143652229, -72.90357482082237, -79.10799140657535, -84.54745049509928, -89.41593741390285, -96.27190862104948,
      -100.62221653790058, -106.35158024749173, -106.35158024749173, -106.35158024749173, -106.35158024749173, -106.35158024749173,
      -106.35158024749173]
    - [106.00851593712115, 106.00851593712115, 106.00851593712115, 106.00851593712115, 106.00851593712115, 106.00851593712115,
      100.26316824808569, 96.68363224840186, 90.64341279338265, 82.31123341282886, 77.89413260189342, 72.74847935035163, 62.632450804913375,
      62.632450804913375, 62.632450804913375, 58.85811231678126, 52.04750543039401, 46.38708360357353, 41.3881452346253, 35.18143544502847,
      23.380819515453943, 16.691948920825034, 11.547898740119152, 2.835464763726165, 1.0170166272833256, -5.684341886080802e-14,
      -1.0170166272837662, -2.8354647637262715, -11.547898740117411, -16.691948920816984, -23.380819515471444, -35.18143544497988,
      -41.38814523474089, -46.38708360332325, -52.04750543066162, -58.85811231848056, -62.632450800675734, -62.632450800675734,
      -62.632450800675734, -72.74847935680995, -77.8941325812147, -82.31123345959385, -90.64341316336322, -96.68363139684996,
      -100.26316614006058, -106.00851231853291, -106.00851231853291, -106.00851231853291, -106.00851231853291, -106.00851231853291,
      -106.00851231853291]
    - [106.89085487817538, 106.89085487817538, 106.89085487817538, 106.89085487817538, 106.89085487817538, 106.89085487817538,
      99.16806549388633, 95.42476212468713, 88.2231082088572, 80.57537390876668, 75.09402333074294, 70.31827288160136, 61.807230889781806,
      59.625942216663226, 59.625942216663226, 56.74094754833898, 49.547000678802235, 43.44356454051932, 35.88850000248968,
      28.460857244856058, 24.50760345893589, 19.84973317543507, 14.899485780365204, 8.532114113078265, 4.127680289423623,
      2.7000623958883807e-13, -4.127680289423402, -8.532114113078755, -14.899485780365133, -19.849733175431076, -24.50760345894919,
      -28.460857244809198, -35.8885000026256, -43.44356454022332, -49.54700067982025, -56.740947543906664, -59.62594222172086,
      -59.62594222172086, -61.807230863078836, -70.31827294214366, -75.09402323709833, -80.57537405266984, -88.22310733764414,
      -95.4247628635786, -99.16807150509771, -106.89086451774203, -106.89086451774203, -106.89086451774203, -106.89086451774203,
      -106.89086451774203, -106.89086451774203]
    - [106.33676700074649, 106.33676700074649, 106.33676700074649, 106.33676700074649, 106.33676700074649, 106.33676700074649,
      98.04193974139376, 93.36274747819971, 87.84876432897211, 81.49174856405928, 73.55683324001976, 67.33223943384115, 59.39758074129137,
      55.86612563941743, 55.86612563941743, 53.04087339910663, 46.14442633919997, 40.35488305633805, 33.83197828429316, 26.819069457840335,
      21.08758115231577, 15.480967653509985, 11.371909032399351, 8.43494785281274, 4.339443243080126, 1.9184653865522705e-13,
      -4.339443243078776, -8.434947852813615, -11.371909032392942, -15.48096765352902, -21.08758115227026, -26.819069457951905,
      -33.83197828408141, -40.35488305645715, -46.1444263389824, -53.040873401131236, -55.866125647601095, -55.866125647601095,
      -59.397580688177605, -67.33223953242529, -73.55683299867994, -81.49174912761717, -87.84876417949006, -93.36275073702156,
      -98.04192116456755, -106.33674106765946, -106.33674106765946, -106.33674106765946, -106.33674106765946, -106.33674106765946,
      -106.33674106765946]
    - [106.35538498286398, 106.35538498286398, 106.35538498286398, 106.35538498286398, 106.35538498286398, 106.35538498286398,
      98.11454000740085, 92.3793087230119, 87.6285065103033, 81.45004591328201, 73.40145551505543, 66.03663395987815, 57.68819059816493,
      52.76429556130047, 52.708694490883246, 49.761583775721235, 43.76872941839848, 37.08516966110119, 30.708303881956823,
      26.136433241618874, 22.248548524690726, 17.816098877913767, 12.861603444424148, 7.764116446996908, 3.2905913568945238,
      7.531752999057062e-13, -3.290591356895611, -7.764116446986925, -12.86160344445964, -17.81609887778231, -22.248548525091472,
      -26.136433240469387, -30.708303884929478, -37.08516965427788, -43.76872943418729, -49.76158374038472, -52.708694539177685,
      -52.764295457646014, -57.68819081500459, -66.03663357283678, -73.40145634268734, -81.45004410401619, -87.62850900813942,
      -92.37929896476601, -98.11457269910633, -106.35542531285714, -106.35542531285714, -106.35542531285714, -106.35542531285714,
      -106.35542531285714, -106.35542531285714]
    - [106.21126770452189, 106.21126770452189, 106.21126770452189, 106.21126770452189, 106.05917115190475, 106.05917115190475,
      97.02891732814172, 92.24289762217543, 85.66691559262168, 79.09208296328164, 72.73026412014882, 65.5286999670442, 57.71269359968643,
      52.52530489591139, 50.649038965387334, 48.620047822025214, 42.20699878687638, 35.9653895498882, 29.835946845902768,
      25.382528284362714, 20.641687837011183, 16.232096851197397, 11.878691675444713, 7.761325103830082, 3.6031788478618623,
      8.391509709326783e-12, -3.6031788479059443, -7.7613251036575335, -11.878691676057493, -16.23209684926254, -20.641687842549445,
      -25.382528269850887, -29.835946881083323, -35.96538947022517, -42.20699895711576, -48.62004747489267, -50.64903964940143,
      -52.52530357379763, -57.712696146237974, -65.52869498933717, -72.73027419050482, -79.09206151099968, -85.66696402392489,
      -92.24278427158032, -97.02917014712853, -106.05876309047149, -106.05876309047149, -106.2118638814997, -106.2118638814997,
      -106.2118638814997, -106.2118638814997]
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
    - [8.005697452355602e-05, 6.874663809270341e-05, 0.00012608213332002995, 0.00018176761612580597, 0.00031184731664280624,
      0.0005682923983616299, 0.0007209265342644038, 0.0007821834087971581, 0.002188663951962447, 0.003347852202113928, 0.0054996756046495,
      0.006552967540097342, 0.008801028406294941, 0.014882627903727975, 0.018117819909631957, 0.020988534300568313, 0.023330242127886543,
      0.017842188629825978, 0.014965511332458825, 0.01610900613862465, 0.015036108813259619, 0.014129427072635758, 0.011180241089359902,
      0.01473265367909814, 0.013568893810071585, 0.01271732275126659, 0.01356889381007162, 0.014732653679098678, 0.011180241089361637,
      0.014129427072633927, 0.015036108813260077, 0.01610900613862505, 0.014965511332458301, 0.017842188629830454, 0.02333024212788671,
      0.020988534300567956, 0.01811781990963171, 0.01488262790372827, 0.008801028406295267, 0.0065529675400976305, 0.00549967560464999,
      0.003347852202113547, 0.0021886639519622213, 0.0007821834088004079, 0.0007209265342685787, 0.000568292398366294, 0.0003118473166676871,
      0.00018176761607988876, 0.0001260821335973574, 6.874663751858425e-05, 8.005697437510323e-05]
    - [-0.00015680288452079444, 0.00029559189960487193, 0.0006712678231093398, 0.0007628931248552292, 0.00029084442228386934,
      0.00041532675582344565, 0.0007471406294952889, 0.0017234527021510785, 0.003915865198892113, 0.004891880930508384, 0.005365074926614965,
      0.009145940436009548, 0.013450814656267449, 0.0173103038729861, 0.020567832645760863, 0.024126811430696473, 0.023220541372710294,
      0.019426463081922855, 0.01631618131457037, 0.01649407754499409, 0.01599229651637649, 0.01472338323082665, 0.013133485855600032,
      0.012543969997773272, 0.014994274904357889, 0.015981562113629735, 0.014994274904358883, 0.012543969997774925, 0.01313348585560077,
      0.014723383230826748, 0.015992296516377, 0.01649407754499352, 0.016316181314570112, 0.019426463081922567, 0.023220541372707917,
      0.02412681143069568, 0.02056783264576079, 0.0173103038729853, 0.01345081465626969, 0.009145940436009782, 0.005365074926614251,
      0.004891880930533902, 0.003915865199006601, 0.0017234527024380653, 0.000747140630017747, 0.000415326756788713, 0.00029084442371914604,
      0.0007628931265391901, 0.000671267824600338, 0.00029559189757472445, -0.00015680290110480367]
    - [0.0007495415186468089, 0.0006513428689578262, 0.0008650887391021512, 0.0010269426277869408, 0.0009080740700632391,
      0.0017449104490203926, 0.0029882697662154713, 0.0048428428374318495, 0.00668806155541871, 0.007608541974961001, 0.009589352269438804,
      0.014524084804736373, 0.01906676812862939, 0.022342415925998997, 0.026224853831744853, 0.02968678352851753, 0.025054156531430265,
      0.021032295223745827, 0.017702917834950708, 0.018408326212939804, 0.018082038023186548, 0.016945371859418884, 0.015448450981504436,
      0.01349730597408063, 0.015161994276793343, 0.01580561149015915, 0.015161994276793812, 0.013497305974081471, 0.015448450981503591,
      0.016945371859418336, 0.018082038023185944, 0.018408326212939273, 0.017702917834950198, 0.02103229522374548, 0.025054156531429048,
      0.029686783528517596, 0.0262248538317472, 0.022342415925996527, 0.01906676812863322, 0.014524084804726648, 0.009589352269444209,
      0.0076085419749672475, 0.006688061555362794, 0.004842842837124732, 0.0029882697656127373, 0.0017449104480538658, 0.0009080740684483596,
      0.0010269426257794518, 0.0008650887375409039, 0.0006513428702517265, 0.0007495415380224057]
    - [0.0016451958143466104, 0.001308248958775449, 0.0014004356344284223, 0.002217528706540215, 0.0036280345983690006, 0.0051889841447036525,
      0.0072476662107527, 0.008997814842138834, 0.009807886667356103, 0.012625722977230415, 0.01782639035960749, 0.02197841256545372,
      0.026147061973093813, 0.029907342455139582, 0.03496645025080541, 0.03515386938469272, 0.026452230312499807, 0.023567831582586952,
      0.02031347100328206, 0.02161421854280871, 0.02143284702571366, 0.020523542822378518, 0.019815234822068213, 0.018981923846593737,
      0.018162587965924196, 0.017706841317928133, 0.018162587965924584, 0.018981923846594362, 0.019815234822068865, 0.02052354282237877,
      0.021432847025713374, 0.02161421854280822, 0.020313471003281396, 0.023567831582586338, 0.02645223031250016, 0.035153869384693996,
      0.034966450250802056, 0.02990734245513984, 0.026147061973097904, 0.021978412565442418, 0.01782639035964272, 0.012625722977180573,
      0.00980788666733479, 0.008997814842423107, 0.007247666211647749, 0.005188984145762003, 0.003628034600332562, 0.002217528709416986,
      0.001400435636651961, 0.0013082489576866302, 0.001645195788149345]
    - [0.0026271998457470637, 0.003235726066398484, 0.004144362464429118, 0.005650799341588732, 0.0071559781571585036, 0.008982351862296883,
      0.010852767138625903, 0.011203227621892735, 0.014692672085104757, 0.020015082369033474, 0.024568350656972698, 0.028526990221596712,
      0.033437579440152215, 0.03785340543420984, 0.04259835637838693, 0.038415061977617834, 0.028491228184685368, 0.027201696149997876,
      0.023329406563809732, 0.02493995330523204, 0.026537240113154004, 0.026086844970078432, 0.025682865270931592, 0.025221854079329715,
      0.02536053383250914, 0.025470836173876472, 0.025360533832510572, 0.025221854079330388, 0.025682865270931415, 0.02608684497007854,
      0.026537240113153723, 0.024939953305231848, 0.0233294065638091, 0.027201696149997553, 0.02849122818468537, 0.03841506197761666,
      0.04259835637837937, 0.03785340543422494, 0.03343757944013255, 0.02852699022161533, 0.024568350656944824, 0.02001508236899368,
      0.014692672085263868, 0.011203227621649825, 0.01085276713675501, 0.008982351860017992, 0.007155978153879193, 0.005650799335459995,
      0.004144362458387656, 0.0032357260696896525, 0.002627199900001394]
    - [0.005753024423635683, 0.006029202806695069, 0.007005452242532186, 0.008611402439371613, 0.0108623215661745, 0.013453156067971473,
      0.014156998308753072, 0.015549215465381216, 0.02206145908831189, 0.026186277370413055, 0.030514116998550174, 0.03519530116124129,
      0.04041536986964014, 0.04502694005562548, 0.05004090970071362, 0.04700761360620995, 0.03652498391755864, 0.03304773762974376,
      0.027966703603348457, 0.02697238282455344, 0.03019366061915993, 0.03116933212514366, 0.031585291097286874, 0.03320299786308286,
      0.03453013214025767, 0.03494349394356009, 0.03453013214025931, 0.033202997863084616, 0.031585291097286965, 0.03116933212514367,
      0.03019366061915996, 0.026972382824553436, 0.027966703603348554, 0.033047737629743716, 0.036524983917557166, 0.04700761360621528,
      0.05004090970073858, 0.04502694005560635, 0.04041536986962388, 0.035195301161320434, 0.030514116998423834, 0.02618627737073038,
      0.02206145908792097, 0.015549215465662765, 0.014156998311121577, 0.013453156075601264, 0.010862321571015295, 0.008611402453545174,
      0.007005452257106658, 0.006029202805058703, 0.005753024300390862]
    - [0.008677977726609248, 0.009731675568461539, 0.011146543409892946, 0.013847284947280675, 0.016784314668370867, 0.017519547227733877,
      0.01799422255900953, 0.02239190222732201, 0.02764248613467707, 0.03171110867308595, 0.036580716853182364, 0.041466367184381826,
      0.04694305209714293, 0.052208309417962256, 0.05628852655584983, 0.0572222709419157, 0.05015897814864794, 0.043824461986962646,
      0.03963022772690895, 0.0354676817383685, 0.036479529732928076, 0.039561214984047674, 0.04258344968186964, 0.04374084460331114,
      0.044060740819230455, 0.044194507474509294, 0.044060740819231274, 0.043740844603311645, 0.04258344968186965, 0.03956121498404776,
      0.036479529732927916, 0.03546768173836813, 0.039630227726908614, 0.04382446198696306, 0.05015897814864424, 0.05722227094191027,
      0.056288526555869134, 0.052208309417906634, 0.04694305209728787, 0.04146636718418525, 0.03658071685324104, 0.031711108673103214,
      0.02764248613381287, 0.02239190223177097, 0.017994222560165394, 0.017519547204127052, 0.016784314655705342, 0.013847284921987762,
      0.011146543363089113, 0.009731675564738314, 0.008677978028349624]
    - [0.014556698437605032, 0.015181385734786357, 0.017050672521511028, 0.01949061184917566, 0.020582918355770318, 0.02101299147400839,
      0.021840106568773776, 0.028695775931385156, 0.03245181899772154, 0.03723991645324318, 0.0420826181862446, 0.047508909113443215,
      0.05281974244264203, 0.05914867716731095, 0.062234114997654064, 0.06528189749959855, 0.06640057686910082, 0.062179322557863716,
      0.05818140579424868, 0.054330514804845076, 0.050965163405573555, 0.05026811723368875, 0.05397625501999154, 0.054761281941412644,
      0.054601082843039286, 0.054638571553400475, 0.054601082843039835, 0.05476128194141262, 0.053976255019991544, 0.05026811723368904,
      0.05096516340557363, 0.0543305148048433, 0.058181405794245904, 0.06217932255786684, 0.06640057686910006, 0.06528189749958752,
      0.062234114997647784, 0.05914867716733243, 0.05281974244264174, 0.047508909113095, 0.042082618187419076, 0.037239916451693854,
      0.032451819000561946, 0.028695775924759068, 0.02184010656037878, 0.021012991513710375, 0.020582918435391954, 0.01949061186595169,
      0.017050672690139167, 0.015181385717176938, 0.014556697628762704]
    - [0.020198234540932797, 0.02075533828729971, 0.022153511380662426, 0.023903194668115607, 0.024297564531898356, 0.024703325034318116,
      0.02666922177322774, 0.03358619862571993, 0.0372488775122739, 0.04250287749601282, 0.0471195007611858, 0.05323251477354775,
      0.058390389680835084, 0.06523917698108515, 0.06893859471285904, 0.07076788144084435, 0.0781494424632487, 0.08318521902840681,
      0.0817404144724175, 0.07593232426427168, 0.07352537043851314, 0.06946035795642663, 0.06580734792565822, 0.062457240388621264,
      0.06206799809627691, 0.06225572876658014, 0.062067998096277055, 0.062457240388620924, 0.06580734792565815, 0.069460357956428,
      0.07352537043851609, 0.07593232426426945, 0.0817404144724051, 0.08318521902840414, 0.07814944246324783, 0.07076788144080466,
      0.06893859471288204, 0.06523917698107456, 0.05839038968071592, 0.05323251477424634, 0.04711950076023509, 0.0425028774936857,
      0.03724887751861966, 0.033586198614284336, 0.026669221832039, 0.024703325049236682, 0.02429756419214164, 0.023903194580427677,
      0.02215351116671337, 0.020755338114851987, 0.020198236809073608]
    - [0.02518274809208816, 0.026350804924080828, 0.027024305708916868, 0.02732239759693237, 0.027979672210256375, 0.02797738863760793,
      0.03235848375372418, 0.03751140856908438, 0.041876501681801695, 0.047052665856979196, 0.05205357668667125, 0.05833943688401953,
      0.06380966158868917, 0.07065798530829444, 0.07553544693376783, 0.07694105603501514, 0.08232675900781418, 0.09007233358392185,
      0.09351105882157908, 0.09179870985413914, 0.09421426680631682, 0.09366944558043784, 0.08800064386549737, 0.08255267803159297,
      0.08099246349990705, 0.08060617640909903, 0.08099246349990641, 0.0825526780315921, 0.08800064386549705, 0.09366944558043917,
      0.09421426680631961, 0.09179870985413803, 0.09351105882156951, 0.09007233358393463, 0.08232675900788047, 0.07694105603488309,
      0.07553544693390894, 0.07065798530815118, 0.06380966158899917, 0.05833943688325347, 0.05205357668565944, 0.047052665866416175,
      0.04187650167269117, 0.03751140856226616, 0.03235848372015683, 0.027977388376931825, 0.027979672998639085, 0.027322398632247495,
      0.027024305266558753, 0.026350804566114876, 0.025182741887674862]
    - [0.02976312047619636, 0.030670421406910422, 0.03106946293893613, 0.03104381128288934, 0.031098425756251935, 0.03094348024595482,
      0.03688649152356527, 0.04100292409741792, 0.04683989650196843, 0.051167419206420775, 0.05648276313752578, 0.06293081136557939,
      0.06919952089101128, 0.07564186145629456, 0.08080919033218625, 0.0842161769423788, 0.0859060362416636, 0.09069174399330165,
      0.09688090894265966, 0.10123582510392129, 0.10520010230526827, 0.10708776762485188, 0.10654466825313941, 0.10823521959437116,
      0.10970290929442382, 0.1095189598607468, 0.10970290929442382, 0.10823521959437186, 0.10654466825313988, 0.10708776762485078,
      0.1052001023052652, 0.10123582510392208, 0.09688090894266382, 0.09069174399327928, 0.08590603624178635, 0.084216176942244,
      0.0808091903324544, 0.0756418614557029, 0.06919952089185619, 0.06293081136441805, 0.05648276314341655, 0.051167419190527495,
      0.04683989648917222, 0.041002924174129866, 0.03688649154201539, 0.03094348064848644, 0.031098425347899934, 0.031043805554228747,
      0.031069466711604796, 0.030670429428030017, 0.029763136198935804]
    - [0.03319407453108107, 0.03353366715811654, 0.033549778361607656, 0.03419421953765351, 0.03425502742666077, 0.03385788104804939,
      0.040866735738305626, 0.04457857350271145, 0.05042015022944324, 0.055286324834717314, 0.060560148629459416, 0.06717818589835114,
      0.07444342142976113, 0.080281155917279, 0.08530395412752034, 0.09128782052603174, 0.09405047385982479, 0.09638333041147182,
      0.10105879190966258, 0.10678740978850731, 0.11146865455540708, 0.11502203628854271, 0.11732467087349728, 0.11856664954800201,
      0.1196141151531703, 0.12022405549008572, 0.11961411515317004, 0.11856664954800178, 0.11732467087349734, 0.11502203628854364,
      0.11146865455540826, 0.10678740978851324, 0.10105879190966753, 0.09638333041141485, 0.094050473859869, 0.09128782052591207,
      0.08530395412773674, 0.08028115591691716, 0.07444342143111025, 0.06717818589476544, 0.06056014863133166, 0.05528632482890075,
      0.050420150324711706, 0.04457857332387588, 0.04086673554179591, 0.033857880745208756, 0.034255027822257034, 0.0341942298741745,
      0.03354979473644941, 0.033533674040383196, 0.03319403746886008]
    - [0.0370944961059745, 0.0372399663815809, 0.03729300147305383, 0.03768688419853176, 0.037447215596616346, 0.03657608475018123,
      0.044246595364974904, 0.04742123934972087, 0.05290094031256209, 0.05941272383564905, 0.06411087137996963, 0.07035502834970268,
      0.07825679992357532, 0.08488163499387771, 0.08995977262993506, 0.09659193569008942, 0.10134313069990203, 0.10579616230817032,
      0.10936812295479954, 0.11391636568405027, 0.1205672523548952, 0.12484466263308207, 0.12650331152582622, 0.12417104785937955,
      0.12410512526175856, 0.1259938684184159, 0.12410512526175857, 0.12417104785937855, 0.12650331152582608, 0.12484466263308361,
      0.1205672523548875, 0.11391636568405608, 0.10936812295479258, 0.10579616230821204, 0.10134313069986946, 0.096591935690138,
      0.08995977262991027, 0.08488163499375803, 0.07825679992401754, 0.07035502835037377, 0.06411087138856303, 0.05941272382291164,
      0.052900940237396346, 0.04742123925202699, 0.04424659669665562, 0.03657608403115889, 0.037447206717817746, 0.03768685618821402,
      0.037292969518189084, 0.03723996029799732, 0.03709458226034023]
    - [0.04049660332819492, 0.040515865159549684, 0.04027065413856806, 0.04034848782839345, 0.04002216105912112, 0.039313739319246185,
      0.04706467556852789, 0.050629575978891644, 0.05639167026341599, 0.06295754345853918, 0.06836439431043036, 0.07458643954171514,
      0.08125063102531556, 0.08880441939798953, 0.09402641312838948, 0.10100650915686862, 0.10831609795181227, 0.11385129020961146,
      0.11935983799575962, 0.12650743397305653, 0.13161976241589002, 0.13526431734459782, 0.13934542464042265, 0.14067678555544186,
      0.14311163197354337, 0.1458434422282807, 0.143111631973544, 0.14067678555544363, 0.13934542464042135, 0.13526431734459723,
      0.13161976241588955, 0.12650743397308611, 0.11935983799567922, 0.11385129020971607, 0.10831609795158813, 0.10100650915728984,
      0.09402641312764347, 0.0888044193992681, 0.08125063102361413, 0.07458643954224121, 0.06836439429276539, 0.06295754347709086,
      0.056391670380298985, 0.05062957626451752, 0.04706467387163182, 0.03931373629043545, 0.04002216190329182, 0.040348550789503675,
      0.04027075747922929, 0.04051589669745719, 0.0404963923544316]
    - [0.043539210330271846, 0.04347880912615409, 0.043313688808403646, 0.04315734518440401, 0.042575180612350966, 0.04224063669809687,
      0.04924470832860373, 0.053753020418536225, 0.05855536168615853, 0.06427777936085823, 0.07115027952175548, 0.07829805246725079,
      0.08577633845283666, 0.09320608371229279, 0.09833160341460355, 0.10489133408945461, 0.1139736647321385, 0.12152861734892476,
      0.12928661155460286, 0.13625394496801382, 0.14026546510784801, 0.1443842217602136, 0.14844068460973098, 0.15150128112282568,
      0.15599752772113626, 0.15927115743058676, 0.1559975277211366, 0.15150128112282676, 0.1484406846097283, 0.14438422176022297,
      0.14026546510782184, 0.13625394496807178, 0.12928661155460977, 0.12152861734908414, 0.11397366473173308, 0.10489133409031538,
      0.09833160341290345, 0.09320608371542868, 0.0857763384463722, 0.07829805248223069, 0.07115027950374996, 0.06427777941664177,
      0.05855536132116701, 0.053753020074226325, 0.04924470938603362, 0.0422406526628032, 0.04257519795628799, 0.04315722134920844,
      0.04331332280426356, 0.043478658974178463, 0.04353977145211612]
    - [0.04553324600742589, 0.04529741834623908, 0.04504343821182748, 0.04469543900520473, 0.04399489005345431, 0.04433538419359116,
      0.05033177894368947, 0.055331329026595405, 0.059797892107222514, 0.06518518532421011, 0.07209312246514923, 0.07983670294103783,
      0.08833621870114315, 0.0958564921552311, 0.10170704415791226, 0.10808543264956126, 0.1174557479317382, 0.12703144672106884,
      0.13590170505091004, 0.14172433894464362, 0.1461209165017095, 0.15063823142954105, 0.15385829301836046, 0.15623665899331324,
      0.16015090560573542, 0.1627930749127533, 0.1601509056057354, 0.1562366589933119, 0.15385829301836387, 0.15063823142952945,
      0.1461209165017321, 0.1417243389445422, 0.13590170505134933, 0.127031446720283, 0.11745574793340897, 0.1080854326460675,
      0.10170704416489261, 0.09585649214193943, 0.08833621872689779, 0.07983670289023126, 0.07209312254658849, 0.06518518513811074,
      0.05979789281400908, 0.055331329005469505, 0.05033178035079184, 0.044335351750324714, 0.04399485375621301, 0.04469559708039908,
      0.04504406822681972, 0.04529770393788758, 0.045532386066010094]
    - [0.04640909430129145, 0.04631876258198985, 0.04588635883634728, 0.04561255511520986, 0.04478920059824347, 0.04414009979999694,
      0.051386627752668286, 0.05587486576276828, 0.0610707939702102, 0.06695331255324144, 0.07290513058263279, 0.08041714717118117,
      0.08837548413766454, 0.09628315812233082, 0.10372339029391105, 0.1093915244818266, 0.11926936393851809, 0.12975535774842764,
      0.13878895073859857, 0.14386243958372988, 0.14903748595087626, 0.15293199353258857, 0.15700473780274485, 0.15978623436325937,
      0.16265018425933414, 0.1639528437513874, 0.1626501842593385, 0.15978623436323947, 0.15700473780281587, 0.15293199353236125,
      0.1490374859515291, 0.14386243958200923, 0.13878895074278702, 0.12975535773890656, 0.11926936395894126, 0.10939152444001647,
      0.10372339037662906, 0.09628315796186837, 0.08837548444797678, 0.08041714656170416, 0.07290513182362993, 0.06695330987813274,
      0.06107080016748387, 0.05587485036423576, 0.0513866674203577, 0.04414000474772833, 0.04478895148003472, 0.04561323707827301,
      0.045890614102647116, 0.04632079495276523, 0.04640284227921016]
  residuals:
    curvature_1_m: [null, null, null, null, null, -0.09261, 9.24, -10.11, -18.87, -25.01, -20.79, -8.795, -0.09227, 4.396,
      10.65, 16.75, 18.39, 2.519, -1.695, -0.4882, 0.2768, 1.441, 0.001733, -0.5263, 0.4101, -1.454e-13, -0.4101, 0.5263,
      -0.001733, -1.441, -0.2768, 0.4882, 1.695, -2.519, -18.39, -16.75, -10.65, -4.396, 0.09227, 8.795, 20.79, 25.01, 18.87,
      10.11, -9.24, 0.09261, null, null, null, null, null, null, -1.008, 1.524, 9.152, -0.3372, -16.4, -26.89, -29.38, -25.1,
      -12.79, -3.552, 1.562, 3.936, 7.513, 12.11, 15.64, -0.7085, 0.8651, -0.7076, 0.3107, -0.01167, 0.06986, -0.1555, 1.058,
      -7.226, 3.005e-13, 7.226, -1.058, 0.1555, -0.06986, 0.01167, -0.3107, 0.7076, -0.8651, 0.7085, -15.64, -12.11, -7.513,
      -3.936, -1.562, 3.552, 12.79, 25.1, 29.38, 26.89, 16.4, 0.3372, -9.152, -1.524, 1.008, null, 0.4568, 11.15, -8.126,
      -23.74, -28.99, -28.4, -24.46, -16.45, -3.09, 2.509, 3.613, 2.873, 3.181, 6.518, 8.788, 16.45, -3.597, 2.064, -0.4936,
      0.3164, -0.2233, 0.06227, -0.06097, -0.3593, 0.5933, -3.184e-14, -0.5933, 0.3593, 0.06097, -0.06227, 0.2233, -0.3164,
      0.4936, -2.064, 3.597, -16.45, -8.788, -6.518, -3.181, -2.873, -3.613, -2.509, 3.09, 16.45, 24.46, 28.4, 28.99, 23.74,
      8.126, -11.15, -0.4568, -14.13, -17.12, -24.12, -24.52, -20.87, -15.68, -6.012, 7.326, 6.812, 4.473, 2.174, 0.9156,
      -0.02034, 2.678, 7.969, -2.057, -0.7261, 3.264, -0.4572, 0.1928, 0.03399, -0.03093, 0.05277, 0.1015, -0.3601, -2.184e-13,
      0.3601, -0.1015, -0.05277, 0.03093, -0.03399, -0.1928, 0.4572, -3.264, 0.7261, 2.057, -7.969, -2.678, 0.02034, -0.9156,
      -2.174, -4.473, -6.812, -7.326, 6.012, 15.68, 20.87, 24.52, 24.12, 17.12, 14.13, -22.24, -22.58, -15.73, -11.45, -7.412,
      2.161, 11.14, 9.308, 4.704, 1.286, 0.6458, -0.4656, -1.528, 0.6978, 9.964, -4.065, 0.2795, 3.408, -0.4611, 0.2718, -0.2817,
      0.05447, -0.02781, 0.004103, 0.1512, 2.338e-13, -0.1512, -0.004103, 0.02781, -0.05447, 0.2817, -0.2718, 0.4611, -3.408,
      -0.2795, 4.065, -9.964, -0.6978, 1.528, 0.4656, -0.6458, -1.286, -4.704, -9.308, -11.14, -2.161, 7.412, 11.45, 15.73,
      22.58, 22.24, -13.62, -9.16, -4.649, -1.309, 2.556, 9.163, 10.88, 4.049, 0.6934, -0.3241, 0.004407, -0.5454, -1.126,
      0.6108, 11.34, -1.873, -0.2883, 2.27, -1.66, 0.3282, 0.2267, -0.05836, 0.06566, -0.08893, -0.04947, 4.319e-13, 0.04947,
      0.08893, -0.06566, 0.05836, -0.2267, -0.3282, 1.66, -2.27, 0.2883, 1.873, -11.34, -0.6108, 1.126, 0.5454, -0.004407,
      0.3241, -0.6934, -4.049, -10.88, -9.163, -2.556, 1.309, 4.649, 9.16, 13.62, -3.559, -1.086, -0.1315, -0.5682, 5.149,
      7.745, 3.841, 0.01927, -0.3114, -0.2796, 0.4958, -0.2545, -0.7061, 0.5999, 9.953, -2.135, -0.7754, 0.9886, 1.983, -2.946,
      0.08687, 0.1131, -0.1731, 0.09259, 0.04492, -4.392e-14, -0.04492, -0.09259, 0.1731, -0.1131, -0.08687, 2.946, -1.983,
      -0.9886, 0.7754, 2.135, -9.953, -0.5999, 0.7061, 0.2545, -0.4958, 0.2796, 0.3114, -0.01927, -3.841, -7.745, -5.149,
      0.5682, 0.1315, 1.086, 3.559, -0.3218, -0.8371, -1.793, 1.423, 3.657, 5.051, -0.003702, -0.4381, 0.2988, -0.02996, 0.07832,
      -0.1984, -0.6448, 0.3371, 5.154, -4.191, 1.714, -0.5523, -0.1729, 1.516, -2.174, 0.2465, 0.2028, -0.07862, -0.04439,
      1.697e-13, 0.04439, 0.07862, -0.2028, -0.2465, 2.174, -1.516, 0.1729, 0.5523, -1.714, 4.191, -5.154, -0.3371, 0.6448,
      0.1984, -0.07832, 0.02996, -0.2988, 0.4381, 0.003702, -5.051, -3.657, -1.423, 1.793, 0.8371, 0.3218, -0.9219, -1.976,
      -1.838, 1.267, 2.712, 2.301, -0.3893, 0.2491, -0.1438, 0.07695, -0.06567, 0.07334, -0.4786, 0.328, 0.0169, 8.863, -5.142,
      5.756, -2.25, 0.2826, 1.522, -2.373, -0.1706, 0.1351, 0.01487, 5.287e-14, -0.01487, -0.1351, 0.1706, 2.373, -1.522,
      -0.2826, 2.25, -5.756, 5.142, -8.863, -0.0169, -0.328, 0.4786, -0.07334, 0.06567, -0.07695, 0.1438, -0.2491, 0.3893,
      -2.301, -2.712, -1.267, 1.838, 1.976, 0.9219, -1.459, -2.765, -0.02252, 1.423, 2.587, 0.5042, -0.2758, 0.2695, -0.2199,
      0.1905, -0.2014, 0.2933, -0.3791, 0.5306, -1.255, 2.74, -4.794, -0.08595, 4.727, -4.0, -0.4575, 0.7726, 0.459, -0.2206,
      0.0625, 3.063e-13, -0.0625, 0.2206, -0.459, -0.7726, 0.4575, 4.0, -4.727, 0.08595, 4.794, -2.74, 1.255, -0.5306, 0.3791,
      -0.2933, 0.2014, -0.1905, 0.2199, -0.2695, 0.2758, -0.5042, -2.587, -1.423, 0.02252, 2.765, 1.459, -2.687, -4.022, -0.6193,
      1.31, 2.126, -0.1832, 0.06868, -0.02707, -0.04366, 0.1413, -0.2404, 0.3555, -0.839, 0.7539, -0.3477, -0.03481, 6.064,
      -0.6983, -0.2399, 1.156, 0.4881, -0.7156, -0.7145, -0.004553, -0.04105, -3.178e-14, 0.04105, 0.004553, 0.7145, 0.7156,
      -0.4881, -1.156, 0.2399, 0.6983, -6.064, 0.03481, 0.3477, -0.7539, 0.839, -0.3555, 0.2404, -0.1413, 0.04366, 0.02707,
      -0.06868, 0.1832, -2.126, -1.31, 0.6193, 4.022, 2.687, -0.6153, -0.1668, 0.5227, 1.223, 1.185, -0.2586, 0.1451, -0.1695,
      -0.00375, 0.1274, -0.1515, 0.2492, -1.556, 0.6484, 0.1135, -0.2869, -0.02463, 5.926, -0.9153, -0.5481, -0.2081, 1.007,
      0.9087, 0.3146, -0.002874, -9.849e-14, 0.002874, -0.3146, -0.9087, -1.007, 0.2081, 0.5481, 0.9153, -5.926, 0.02463,
      0.2869, -0.1135, -0.6484, 1.556, -0.2492, 0.1515, -0.1274, 0.00375, 0.1695, -0.1451, 0.2586, -1.185, -1.223, -0.5227,
      0.1668, 0.6153, -0.7027, -0.6774, -0.0788, -0.2513, 1.109, -0.1314, -0.06575, 0.1994, -0.1967, 0.2155, -0.3357, 0.3841,
      -1.416, 0.5291, 0.08599, 0.08088, -0.2509, -0.1004, 2.474, 5.921, -1.27, -1.536, -0.7617, -0.3013, 0.05663, 7.377e-14,
      -0.05663, 0.3013, 0.7617, 1.536, 1.27, -5.921, -2.474, 0.1004, 0.2509, -0.08088, -0.08599, -0.5291, 1.416, -0.3841,
      0.3357, -0.2155, 0.1967, -0.1994, 0.06575, 0.1314, -1.109, 0.2513, 0.0788, 0.6774, 0.7027, -0.4962, 0.3689, 0.1496,
      0.02857, 0.9161, -0.1028, -0.09671, 0.2646, -0.2656, 0.287, -0.2586, 0.6256, -0.7803, 0.3331, -0.08142, -0.04862, 0.1869,
      -0.1947, -0.5526, -0.2208, 0.727, 0.969, 1.435, -0.1393, -0.0112, -2.147e-14, 0.0112, 0.1393, -1.435, -0.969, -0.727,
      0.2208, 0.5526, 0.1947, -0.1869, 0.04862, 0.08142, -0.3331, 0.7803, -0.6256, 0.2586, -0.287, 0.2656, -0.2646, 0.09671,
      0.1028, -0.9161, -0.02857, -0.1496, -0.3689, 0.4962, -0.6967, -0.05378, 0.2673, -0.1343, 0.4378, -0.2149, 0.1133, -0.03226,
      -0.2012, 0.234, -0.4353, 0.4603, -0.4724, 0.1678, 0.3348, -0.1441, -0.01517, 0.1455, 0.261, -0.1053, -0.3235, -0.4941,
      -0.3558, 0.1379, 0.07588, -2.302e-13, -0.07588, -0.1379, 0.3558, 0.4941, 0.3235, 0.1053, -0.261, -0.1455, 0.01517, 0.1441,
      -0.3348, -0.1678, 0.4724, -0.4603, 0.4353, -0.234, 0.2012, 0.03226, -0.1133, 0.2149, -0.4378, 0.1343, -0.2673, 0.05378,
      0.6967, -0.4599, 0.2191, 0.3209, -0.3462, 0.494, -0.1715, -0.02157, 0.04715, 0.04529, 0.05973, -0.1275, 0.2738, -0.3945,
      0.1632, -0.04729, 0.01538, -0.0337, -0.02078, -0.1012, 0.05422, 0.09624, 0.1263, 0.08475, -0.04282, -0.05328, -3.158e-13,
      0.05328, 0.04282, -0.08475, -0.1263, -0.09624, -0.05422, 0.1012, 0.02078, 0.0337, -0.01538, 0.04729, -0.1632, 0.3945,
      -0.2738, 0.1275, -0.05973, -0.04529, -0.04715, 0.02157, 0.1715, -0.494, 0.3462, -0.3209, -0.2191, 0.4599, -0.2126, 0.2085,
      0.08738, -0.3134, 0.3455, -0.1748, 0.0698, -0.01425, -0.01532, 9.831e-05, 0.006227, 0.01626, -0.02389, 0.01746, -0.01842,
      0.07529, -0.08044, 0.07585, -0.0558, 0.04591, -0.03874, 0.005044, -0.01671, 0.01286, -0.003068, 1.759e-12, 0.003068,
      -0.01286, 0.01671, -0.005044, 0.03874, -0.04591, 0.0558, -0.07585, 0.08044, -0.07529, 0.01842, -0.01746, 0.02389, -0.01626,
      -0.006225, -0.0001008, 0.01533, 0.01424, -0.06979, 0.1748, -0.3458, 0.3132, -0.08396, -0.1998, 0.2009]
    speed_m_s: [3.324e-06, -9.085e-08, -2.48e-06, 2.927e-06, -2.494e-06, 2.114e-05, -1.039e-05, 6.768e-06, 2.103e-05, -5.129e-05,
      0.000129, -0.0001371, 9.413e-05, -2.234e-05, 2.291e-05, -5.378e-05, 0.001618, -0.0001642, 4.83e-05, 2.561e-05, -4.29e-05,
      9.718e-05, -0.0003799, 0.0003071, -7.011e-05, 1.384e-05, -7.011e-05, 0.0003071, -0.0003799, 9.718e-05, -4.29e-05, 2.561e-05,
      4.83e-05, -0.0001642, 0.001618, -5.378e-05, 2.291e-05, -2.234e-05, 9.413e-05, -0.0001371, 0.000129, -5.129e-05, 2.103e-05,
      6.768e-06, -1.039e-05, 2.114e-05, -2.494e-06, 2.927e-06, -2.48e-06, -9.085e-08, 3.324e-06, -1.881e-05, -2.517e-06, 4.265e-05,
      -1.884e-05, 6.07e-06, -5.935e-06, -4.594e-05, -6.411e-05, 0.000317, -0.0003973, -3.105e-05, 2.337e-05, -1.784e-05, 2.31e-07,
      -0.0001447, 0.001475, -0.001598, 0.0001105, -0.0001871, 0.0001144, -6.188e-05, 5.035e-06, 5.185e-05, -0.0008848, 0.0006087,
      3.464e-05, 0.0006087, -0.0008848, 5.185e-05, 5.035e-06, -6.188e-05, 0.0001144, -0.0001871, 0.0001105, -0.001598, 0.001475,
      -0.0001447, 2.31e-07, -1.784e-05, 2.337e-05, -3.105e-05, -0.0003973, 0.000317, -6.411e-05, -4.594e-05, -5.935e-06, 6.07e-06,
      -1.884e-05, 4.265e-05, -2.517e-06, -1.881e-05, 4.701e-05, 9.524e-06, -2.823e-05, -4.036e-05, -8.35e-06, -1.849e-05,
      4.103e-05, 0.0001291, -0.0009027, 6.588e-05, 7.408e-05, -4.338e-05, 5.568e-05, -0.0001058, 0.0001315, 0.003784, -0.001968,
      0.001415, -0.0001294, 8.845e-05, -2.961e-05, 4.878e-05, -4.06e-05, 2.614e-05, -0.0001449, -0.0001411, -0.0001449, 2.614e-05,
      -4.06e-05, 4.878e-05, -2.961e-05, 8.845e-05, -0.0001294, 0.001415, -0.001968, 0.003784, 0.0001315, -0.0001058, 5.568e-05,
      -4.338e-05, 7.408e-05, 6.588e-05, -0.0009027, 0.0001291, 4.103e-05, -1.849e-05, -8.35e-06, -4.036e-05, -2.823e-05, 9.524e-06,
      4.701e-05, -5.221e-05, -5.441e-05, -1.513e-05, 8.827e-05, 3.166e-05, 7.38e-06, 5.839e-05, -0.0008387, 4.162e-05, 1.345e-05,
      -5.841e-06, -3.461e-05, 7.133e-05, -9.414e-05, 0.001086, -0.0001244, -7.916e-05, 0.002984, -0.0001357, 0.0001282, -0.0001342,
      -3.83e-05, 8.953e-06, 8.173e-05, 0.0002032, 0.0001452, 0.0002032, 8.173e-05, 8.953e-06, -3.83e-05, -0.0001342, 0.0001282,
      -0.0001357, 0.002984, -7.916e-05, -0.0001244, 0.001086, -9.414e-05, 7.133e-05, -3.461e-05, -5.841e-06, 1.345e-05, 4.162e-05,
      -0.0008387, 5.839e-05, 7.38e-06, 3.166e-05, 8.827e-05, -1.513e-05, -5.441e-05, -5.221e-05, 2.88e-05, 7.556e-05, 6.712e-05,
      -5.439e-05, -0.0001172, 8.6e-05, -0.0001088, 3.775e-05, 5.906e-05, -2.565e-05, 1.105e-05, -3.794e-05, 4.374e-05, -0.0001149,
      0.001335, -0.0007316, -3.625e-05, 0.003842, -0.0005528, 0.0006928, 0.000111, 9.779e-05, 5.926e-05, -0.0002386, -0.0009928,
      -0.001309, -0.0009928, -0.0002386, 5.926e-05, 9.779e-05, 0.000111, 0.0006928, -0.0005528, 0.003842, -3.625e-05, -0.0007316,
      0.001335, -0.0001149, 4.374e-05, -3.794e-05, 1.105e-05, -2.565e-05, 5.906e-05, 3.775e-05, -0.0001088, 8.6e-05, -0.0001172,
      -5.439e-05, 6.712e-05, 7.556e-05, 2.88e-05, 1.494e-05, -6.219e-05, -7.418e-05, -3.536e-05, 0.0001129, 4.476e-05, -0.0003838,
      0.0001522, -7.244e-05, -1.183e-05, 1.634e-05, 1.847e-06, 2.408e-05, -8.208e-05, 0.0005581, 4.497e-05, -0.002469, 0.003445,
      -0.003564, -6.725e-05, -3.891e-05, -0.0005563, -0.001038, 0.004399, 0.003722, 0.003457, 0.003722, 0.004399, -0.001038,
      -0.0005563, -3.891e-05, -6.725e-05, -0.003564, 0.003445, -0.002469, 4.497e-05, 0.0005581, -8.208e-05, 2.408e-05, 1.847e-06,
      1.634e-05, -1.183e-05, -7.244e-05, 0.0001522, -0.0003838, 4.476e-05, 0.0001129, -3.536e-05, -7.418e-05, -6.219e-05,
      1.494e-05, -4.42e-05, 8.6e-06, 1.599e-05, 0.0001126, -6.563e-05, -4.588e-05, 7.17e-05, -1.824e-05, -2.815e-05, 6.567e-05,
      -5.394e-05, 2.708e-05, -3.285e-05, 5.017e-05, -0.0001237, 0.0004357, -0.00657, -2.244e-06, 0.005689, -0.002892, 8.914e-05,
      0.0006811, 0.0001136, -0.0006159, -0.0008317, -0.0009385, -0.0008317, -0.0006159, 0.0001136, 0.0006811, 8.914e-05, -0.002892,
      0.005689, -2.244e-06, -0.00657, 0.0004357, -0.0001237, 5.017e-05, -3.285e-05, 2.708e-05, -5.394e-05, 6.567e-05, -2.815e-05,
      -1.824e-05, 7.17e-05, -4.588e-05, -6.563e-05, 0.0001126, 1.599e-05, 8.6e-06, -4.42e-05, 3.821e-05, -3.477e-06, 2.874e-05,
      -0.0001142, 0.0001327, -0.0002836, 0.000105, -4.79e-05, 1.736e-05, -2.493e-05, 1.496e-05, 8.41e-06, -5.436e-05, 0.0001197,
      -0.0002128, 0.006077, 1.28e-05, -0.006715, -0.0007189, 0.005236, -0.004088, -0.000302, 0.0001856, 0.0007464, 0.001094,
      0.00107, 0.001094, 0.0007464, 0.0001856, -0.000302, -0.004088, 0.005236, -0.0007189, -0.006715, 1.28e-05, 0.006077,
      -0.0002128, 0.0001197, -5.436e-05, 8.41e-06, 1.496e-05, -2.493e-05, 1.736e-05, -4.79e-05, 0.000105, -0.0002836, 0.0001327,
      -0.0001142, 2.874e-05, -3.477e-06, 3.821e-05, -1.336e-06, -2.246e-05, 7.166e-05, -3.431e-05, 7.973e-05, -0.0001442,
      0.0001244, -9.287e-05, 9.373e-05, -7.803e-05, 5.998e-05, -2.826e-05, -1.494e-05, 4.771e-05, -2.262e-06, -0.002123, 0.00339,
      0.002959, 0.004285, -0.0003194, 0.00508, -0.008491, -0.004209, -0.001024, -3.104e-05, -5.618e-05, -3.104e-05, -0.001024,
      -0.004209, -0.008491, 0.00508, -0.0003194, 0.004285, 0.002959, 0.00339, -0.002123, -2.262e-06, 4.771e-05, -1.494e-05,
      -2.826e-05, 5.998e-05, -7.803e-05, 9.373e-05, -9.287e-05, 0.0001244, -0.0001442, 7.973e-05, -3.431e-05, 7.166e-05, -2.246e-05,
      -1.336e-06, -1.68e-05, -3.814e-05, -7.996e-05, 4.786e-05, -3.9e-05, -1.974e-06, 8.2e-05, -9.358e-05, 8.189e-05, -9.124e-05,
      8.046e-05, -7.314e-05, 4.021e-05, -4.358e-05, 0.0001252, -0.001188, 0.000876, -8.153e-05, 0.0006651, -0.0001154, 0.00206,
      0.006729, 0.01137, -0.01281, -0.01116, -0.01116, -0.01116, -0.01281, 0.01137, 0.006729, 0.00206, -0.0001154, 0.0006651,
      -8.153e-05, 0.000876, -0.001188, 0.0001252, -4.358e-05, 4.021e-05, -7.314e-05, 8.046e-05, -9.124e-05, 8.189e-05, -9.358e-05,
      8.2e-05, -1.974e-06, -3.9e-05, 4.785e-05, -7.996e-05, -3.814e-05, -1.68e-05, 2.308e-05, 0.0001706, 3.502e-06, 9.666e-05,
      -0.0001064, 8.186e-05, -6.123e-05, -5.598e-07, 3.726e-05, -6.376e-05, 0.0001155, -0.0001091, 0.0001067, -9.13e-05, 8.74e-05,
      -8.775e-05, -0.001901, 4.981e-05, -8.657e-05, -9.239e-05, 2.51e-05, -3.973e-05, -0.001225, 0.0001214, 0.0001843, 6.898e-05,
      0.0001843, 0.0001214, -0.001225, -3.973e-05, 2.51e-05, -9.239e-05, -8.657e-05, 4.981e-05, -0.001901, -8.775e-05, 8.74e-05,
      -9.13e-05, 0.0001067, -0.0001091, 0.0001155, -6.376e-05, 3.726e-05, -5.598e-07, -6.123e-05, 8.186e-05, -0.0001064, 9.666e-05,
      3.503e-06, 0.0001706, 2.308e-05, -1.816e-05, -0.0001736, -5.698e-05, 2.19e-05, -0.0001095, 0.0001042, -7.722e-05, 7.728e-05,
      1.954e-05, -9.174e-05, 5.442e-05, -0.0001049, 9.377e-05, -9.695e-05, 6.84e-05, 5.873e-05, 6.931e-05, -0.001316, 0.0002212,
      0.0003075, -2.82e-05, 8.937e-05, 0.0001773, 0.0001428, 0.000477, 0.00159, 0.000477, 0.0001428, 0.0001773, 8.937e-05,
      -2.82e-05, 0.0003075, 0.0002212, -0.001316, 6.931e-05, 5.873e-05, 6.84e-05, -9.695e-05, 9.377e-05, -0.0001049, 5.442e-05,
      -9.174e-05, 1.954e-05, 7.728e-05, -7.722e-05, 0.0001042, -0.0001095, 2.19e-05, -5.698e-05, -0.0001736, -1.814e-05, 4.446e-07,
      0.0001069, 5.99e-06, 0.0001796, -0.0002353, 0.000106, -1.166e-05, -5.335e-05, 4.173e-05, -1.728e-05, 0.0001078, -5.834e-05,
      0.0001685, -0.0001456, 5.636e-05, -8.12e-05, 3.29e-05, 2.034e-05, -0.0006081, -0.001657, -5.531e-05, -0.0005439, -0.0004387,
      -0.001271, -0.0001466, -0.0001395, -0.0001466, -0.001271, -0.0004387, -0.0005439, -5.531e-05, -0.001657, -0.0006081,
      2.034e-05, 3.29e-05, -8.12e-05, 5.636e-05, -0.0001456, 0.0001685, -5.834e-05, 0.0001078, -1.728e-05, 4.173e-05, -5.335e-05,
      -1.166e-05, 0.000106, -0.0002353, 0.0001796, 5.996e-06, 0.0001069, 4.251e-07, 7.371e-06, -5.172e-05, -5.457e-05, 6.584e-05,
      -0.0003083, 0.0001061, -1.525e-05, -9.0e-05, 9.676e-05, -0.0001053, -2.845e-05, -0.0001133, 0.0001178, -6.399e-05, 8.092e-05,
      1.044e-05, -4.17e-05, 8.199e-05, 0.0001033, -3.778e-05, 0.0001443, 8.197e-05, 0.00142, -0.0001457, -0.0004788, 2.261e-05,
      -0.0004788, -0.0001457, 0.00142, 8.197e-05, 0.0001443, -3.778e-05, 0.0001033, 8.199e-05, -4.17e-05, 1.044e-05, 8.092e-05,
      -6.399e-05, 0.0001178, -0.0001133, -2.845e-05, -0.0001053, 9.676e-05, -9.0e-05, -1.525e-05, 0.0001061, -0.0003083, 6.584e-05,
      -5.458e-05, -5.173e-05, 7.404e-06, -1.132e-05, 2.66e-05, -3.196e-05, 0.0001046, -0.0005359, 0.0001156, -5.337e-05, 4.453e-06,
      7.751e-05, -4.092e-05, 0.00021, -6.399e-05, -4.014e-05, 3.672e-05, -0.0001215, 4.775e-05, 1.448e-05, -6.569e-05, -0.0001394,
      0.0002153, -0.0001026, -0.0001114, 1.674e-05, 0.001026, 0.001535, 0.003331, 0.001535, 0.001026, 1.674e-05, -0.0001114,
      -0.0001026, 0.0002153, -0.0001394, -6.569e-05, 1.448e-05, 4.775e-05, -0.0001215, 3.672e-05, -4.014e-05, -6.399e-05,
      0.00021, -4.092e-05, 7.751e-05, 4.453e-06, -5.337e-05, 0.0001156, -0.0005359, 0.0001046, -3.195e-05, 2.664e-05, -1.137e-05,
      9.138e-06, 1.047e-05, -1.893e-05, 0.0001008, -0.0009282, 9.303e-05, 7.781e-06, -1.852e-06, -3.82e-05, -1.138e-05, 2.373e-06,
      -4.127e-05, 0.000116, -2.94e-05, 5.904e-05, -8.664e-05, 0.0001096, -6.084e-05, 0.0001543, -5.376e-05, 1.593e-05, 7.373e-05,
      2.362e-05, -9.993e-05, -6.458e-05, 6.664e-05, -6.458e-05, -9.993e-05, 2.362e-05, 7.373e-05, 1.593e-05, -5.376e-05, 0.0001543,
      -6.084e-05, 0.0001096, -8.664e-05, 5.904e-05, -2.94e-05, 0.000116, -4.127e-05, 2.373e-06, -1.138e-05, -3.82e-05, -1.852e-06,
      7.781e-06, 9.303e-05, -0.0009282, 0.0001008, -1.894e-05, 1.044e-05, 9.176e-06, -3.979e-06, 4.314e-07, -2.845e-05, 9.014e-05,
      -0.000695, 0.0001027, -3.92e-05, 9.43e-06, -1.274e-05, 4.046e-05, -7.398e-05, 8.901e-05, -0.0001116, 9.162e-05, -4.489e-05,
      -2.596e-05, 2.286e-05, -3.434e-05, 4.117e-05, -6.63e-05, 3.983e-05, -5.146e-05, 2.812e-05, -2.823e-05, 5.857e-06, -4.461e-06,
      5.857e-06, -2.823e-05, 2.812e-05, -5.146e-05, 3.983e-05, -6.63e-05, 4.117e-05, -3.434e-05, 2.286e-05, -2.596e-05, -4.489e-05,
      9.162e-05, -0.0001116, 8.901e-05, -7.398e-05, 4.046e-05, -1.274e-05, 9.431e-06, -3.92e-05, 0.0001028, -0.0006949, 9.015e-05,
      -2.851e-05, 5.052e-07, -4.007e-06]
