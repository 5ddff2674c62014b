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
  bias_v: [-250.0, -225.0, -200.0, -175.0, -150.0, -125.0, -100.0, -75.0, -50.0, -25.0, 0.0, 25.0, 50.0, 75.0, 100.0, 125.0,
    150.0, 175.0, 200.0, 225.0, 250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 1
  run_time_s: 18.9
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.000248029, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -225.0, speed_m_s: 0.000574248, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.00208771, curvature_1_m: 38.9372, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -175.0, speed_m_s: 0.00553538, curvature_1_m: 9.02576, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.0103692, curvature_1_m: 26.3575, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -125.0, speed_m_s: 0.0201639, curvature_1_m: 41.9077, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0218413, curvature_1_m: 53.2513, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -75.0, speed_m_s: 0.0156984, curvature_1_m: 31.8753, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.0127261, curvature_1_m: 36.5511, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -25.0, speed_m_s: 0.0124149, curvature_1_m: 12.7535, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.00500383, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 25.0, speed_m_s: 0.0124149, curvature_1_m: -12.7535, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.0127261, curvature_1_m: -36.5511, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 75.0, speed_m_s: 0.0156984, curvature_1_m: -31.8753, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0218413, curvature_1_m: -53.2513, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 125.0, speed_m_s: 0.0201639, curvature_1_m: -41.9077, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.0103692, curvature_1_m: -26.3575, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 175.0, speed_m_s: 0.00553538, curvature_1_m: -9.02576, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.00208771, curvature_1_m: -38.9372, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 225.0, speed_m_s: 0.000574248, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.000248029, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.000986071, curvature_1_m: 89.1003, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -225.0, speed_m_s: 0.00267131, curvature_1_m: 35.9452, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00618384, curvature_1_m: 12.4677, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -175.0, speed_m_s: 0.00938765, curvature_1_m: 28.2455, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0202283, curvature_1_m: 42.3817, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -125.0, speed_m_s: 0.0264729, curvature_1_m: 58.9507, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0190946, curvature_1_m: 37.9886, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -75.0, speed_m_s: 0.0178011, curvature_1_m: 33.3386, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0152529, curvature_1_m: 35.5265, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -25.0, speed_m_s: 0.0151471, curvature_1_m: 8.05019, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.0181754, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 25.0, speed_m_s: 0.0151471, curvature_1_m: -8.05019, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0152529, curvature_1_m: -35.5265, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 75.0, speed_m_s: 0.0178011, curvature_1_m: -33.3386, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0190946, curvature_1_m: -37.9886, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 125.0, speed_m_s: 0.0264729, curvature_1_m: -58.9507, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0202283, curvature_1_m: -42.3817, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 175.0, speed_m_s: 0.00938765, curvature_1_m: -28.2455, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00618384, curvature_1_m: -12.4677, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 225.0, speed_m_s: 0.00267131, curvature_1_m: -35.9452, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.000986071, curvature_1_m: -89.1003, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00290105, curvature_1_m: 38.391, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -225.0, speed_m_s: 0.00625404, curvature_1_m: 18.2837, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.00938613, curvature_1_m: 29.4663, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -175.0, speed_m_s: 0.0180927, curvature_1_m: 48.9387, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0268488, curvature_1_m: 57.5395, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -125.0, speed_m_s: 0.0327232, curvature_1_m: 65.9675, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0221861, curvature_1_m: 38.9616, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -75.0, speed_m_s: 0.0202166, curvature_1_m: 32.1647, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0180564, curvature_1_m: 31.4545, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -25.0, speed_m_s: 0.0165807, curvature_1_m: 2.96322, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0164731, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 25.0, speed_m_s: 0.0165807, curvature_1_m: -2.96322, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0180564, curvature_1_m: -31.4545, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 75.0, speed_m_s: 0.0202166, curvature_1_m: -32.1647, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0221861, curvature_1_m: -38.9616, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 125.0, speed_m_s: 0.0327232, curvature_1_m: -65.9675, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0268488, curvature_1_m: -57.5395, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 175.0, speed_m_s: 0.0180927, curvature_1_m: -48.9387, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.00938613, curvature_1_m: -29.4663, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 225.0, speed_m_s: 0.00625404, curvature_1_m: -18.2837, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00290105, curvature_1_m: -38.391, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00597593, curvature_1_m: 25.5941, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -225.0, speed_m_s: 0.0100916, curvature_1_m: 31.3783, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0143342, curvature_1_m: 56.2256, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -175.0, speed_m_s: 0.0247297, curvature_1_m: 58.8124, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0336125, curvature_1_m: 68.5089, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -125.0, speed_m_s: 0.0388518, curvature_1_m: 69.4762, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0261153, curvature_1_m: 37.0635, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -75.0, speed_m_s: 0.0230755, curvature_1_m: 29.5799, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0214947, curvature_1_m: 26.9658, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -25.0, speed_m_s: 0.0184622, curvature_1_m: 21.4955, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0179536, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 25.0, speed_m_s: 0.0184622, curvature_1_m: -21.4955, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0214947, curvature_1_m: -26.9658, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 75.0, speed_m_s: 0.0230755, curvature_1_m: -29.5799, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0261153, curvature_1_m: -37.0635, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 125.0, speed_m_s: 0.0388518, curvature_1_m: -69.4762, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0336125, curvature_1_m: -68.5089, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 175.0, speed_m_s: 0.0247297, curvature_1_m: -58.8124, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0143342, curvature_1_m: -56.2256, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 225.0, speed_m_s: 0.0100916, curvature_1_m: -31.3783, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00597593, curvature_1_m: -25.5941, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.00945954, curvature_1_m: 38.4196, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -225.0, speed_m_s: 0.0114114, curvature_1_m: 61.873, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0205914, curvature_1_m: 69.2213, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -175.0, speed_m_s: 0.0310484, curvature_1_m: 65.5203, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0411361, curvature_1_m: 72.2313, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -125.0, speed_m_s: 0.0449601, curvature_1_m: 71.4177, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0306226, curvature_1_m: 34.9568, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -75.0, speed_m_s: 0.0263004, curvature_1_m: 26.4996, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.025515, curvature_1_m: 22.7843, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -25.0, speed_m_s: 0.0234375, curvature_1_m: 16.4627, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0231875, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 25.0, speed_m_s: 0.0234375, curvature_1_m: -16.4627, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.025515, curvature_1_m: -22.7843, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 75.0, speed_m_s: 0.0263004, curvature_1_m: -26.4996, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0306226, curvature_1_m: -34.9568, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 125.0, speed_m_s: 0.0449601, curvature_1_m: -71.4177, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0411361, curvature_1_m: -72.2313, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 175.0, speed_m_s: 0.0310484, curvature_1_m: -65.5203, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0205914, curvature_1_m: -69.2213, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 225.0, speed_m_s: 0.0114114, curvature_1_m: -61.873, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.00945954, curvature_1_m: -38.4196, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.0128227, curvature_1_m: 53.8994, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -225.0, speed_m_s: 0.0146173, curvature_1_m: 85.065, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0268339, curvature_1_m: 73.3484, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -175.0, speed_m_s: 0.0371475, curvature_1_m: 70.1632, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0479706, curvature_1_m: 74.0866, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -125.0, speed_m_s: 0.0485882, curvature_1_m: 46.8441, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0368005, curvature_1_m: 32.4715, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -75.0, speed_m_s: 0.0299223, curvature_1_m: 23.5014, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0303719, curvature_1_m: 19.2654, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -25.0, speed_m_s: 0.0293703, curvature_1_m: 12.2261, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0294009, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 25.0, speed_m_s: 0.0293703, curvature_1_m: -12.2261, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0303719, curvature_1_m: -19.2654, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 75.0, speed_m_s: 0.0299223, curvature_1_m: -23.5014, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0368005, curvature_1_m: -32.4715, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 125.0, speed_m_s: 0.0485882, curvature_1_m: -46.8441, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0479706, curvature_1_m: -74.0866, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 175.0, speed_m_s: 0.0371475, curvature_1_m: -70.1632, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0268339, curvature_1_m: -73.3484, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 225.0, speed_m_s: 0.0146173, curvature_1_m: -85.065, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.0128227, curvature_1_m: -53.8994, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0147863, curvature_1_m: 83.9068, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -225.0, speed_m_s: 0.0211398, curvature_1_m: 86.9702, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0323347, curvature_1_m: 77.6826, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -175.0, speed_m_s: 0.0436252, curvature_1_m: 71.8812, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0545065, curvature_1_m: 77.5662, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -125.0, speed_m_s: 0.0542574, curvature_1_m: 41.1868, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.044562, curvature_1_m: 30.7399, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -75.0, speed_m_s: 0.0348063, curvature_1_m: 20.0119, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.038224, curvature_1_m: 15.8386, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -25.0, speed_m_s: 0.0416426, curvature_1_m: 8.43601, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0419641, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 25.0, speed_m_s: 0.0416426, curvature_1_m: -8.43601, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.038224, curvature_1_m: -15.8386, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 75.0, speed_m_s: 0.0348063, curvature_1_m: -20.0119, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.044562, curvature_1_m: -30.7399, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 125.0, speed_m_s: 0.0542574, curvature_1_m: -41.1868, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0545065, curvature_1_m: -77.5662, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 175.0, speed_m_s: 0.0436252, curvature_1_m: -71.8812, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0323347, curvature_1_m: -77.6826, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 225.0, speed_m_s: 0.0211398, curvature_1_m: -86.9702, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0147863, curvature_1_m: -83.9068, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0181684, curvature_1_m: 96.3254, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -225.0, speed_m_s: 0.0269626, curvature_1_m: 88.1254, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0380737, curvature_1_m: 80.0839, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -175.0, speed_m_s: 0.0494265, curvature_1_m: 73.6438, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0609241, curvature_1_m: 77.9994, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -125.0, speed_m_s: 0.0708682, curvature_1_m: 43.893, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0535305, curvature_1_m: 29.3196, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -75.0, speed_m_s: 0.0452709, curvature_1_m: 17.621, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0484316, curvature_1_m: 12.7176, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -25.0, speed_m_s: 0.0527553, curvature_1_m: 6.52084, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0518665, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 25.0, speed_m_s: 0.0527553, curvature_1_m: -6.52084, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0484316, curvature_1_m: -12.7176, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 75.0, speed_m_s: 0.0452709, curvature_1_m: -17.621, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0535305, curvature_1_m: -29.3196, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 125.0, speed_m_s: 0.0708682, curvature_1_m: -43.893, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0609241, curvature_1_m: -77.9994, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 175.0, speed_m_s: 0.0494265, curvature_1_m: -73.6438, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0380737, curvature_1_m: -80.0839, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 225.0, speed_m_s: 0.0269626, curvature_1_m: -88.1254, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0181684, curvature_1_m: -96.3254, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0215372, curvature_1_m: 102.7, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -225.0, speed_m_s: 0.0322875, curvature_1_m: 89.0208, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0429455, curvature_1_m: 82.6809, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -175.0, speed_m_s: 0.0557161, curvature_1_m: 73.8591, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0671515, curvature_1_m: 78.7076, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -125.0, speed_m_s: 0.0761439, curvature_1_m: 45.7495, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0640058, curvature_1_m: 28.6022, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -75.0, speed_m_s: 0.0523206, curvature_1_m: 15.4962, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0573731, curvature_1_m: 10.6949, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -25.0, speed_m_s: 0.0600325, curvature_1_m: 5.16282, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0599187, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 25.0, speed_m_s: 0.0600325, curvature_1_m: -5.16282, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0573731, curvature_1_m: -10.6949, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 75.0, speed_m_s: 0.0523206, curvature_1_m: -15.4962, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0640058, curvature_1_m: -28.6022, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 125.0, speed_m_s: 0.0761439, curvature_1_m: -45.7495, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0671515, curvature_1_m: -78.7076, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 175.0, speed_m_s: 0.0557161, curvature_1_m: -73.8591, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0429455, curvature_1_m: -82.6809, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 225.0, speed_m_s: 0.0322875, curvature_1_m: -89.0208, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0215372, curvature_1_m: -102.7, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.024627, curvature_1_m: 106.234, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -225.0, speed_m_s: 0.0368707, curvature_1_m: 91.4594, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0484156, curvature_1_m: 82.9706, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -175.0, speed_m_s: 0.0613932, curvature_1_m: 74.218, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0730095, curvature_1_m: 78.65, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -125.0, speed_m_s: 0.080653, curvature_1_m: 48.2821, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0813937, curvature_1_m: 22.2167, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -75.0, speed_m_s: 0.0586731, curvature_1_m: 13.3859, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0655344, curvature_1_m: 8.80246, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -25.0, speed_m_s: 0.0681593, curvature_1_m: 4.26431, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0683797, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 25.0, speed_m_s: 0.0681593, curvature_1_m: -4.26431, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0655344, curvature_1_m: -8.80246, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 75.0, speed_m_s: 0.0586731, curvature_1_m: -13.3859, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0813937, curvature_1_m: -22.2167, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 125.0, speed_m_s: 0.080653, curvature_1_m: -48.2821, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0730095, curvature_1_m: -78.65, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 175.0, speed_m_s: 0.0613932, curvature_1_m: -74.218, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0484156, curvature_1_m: -82.9706, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 225.0, speed_m_s: 0.0368707, curvature_1_m: -91.4594, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.024627, curvature_1_m: -106.234, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0289317, curvature_1_m: 104.591, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -225.0, speed_m_s: 0.0417799, curvature_1_m: 91.8733, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0535269, curvature_1_m: 83.287, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -175.0, speed_m_s: 0.0665869, curvature_1_m: 74.2407, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0792295, curvature_1_m: 77.1891, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -125.0, speed_m_s: 0.0813844, curvature_1_m: 71.9172, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0887793, curvature_1_m: 31.7033, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -75.0, speed_m_s: 0.0860375, curvature_1_m: 17.4368, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0723494, curvature_1_m: 6.72483, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -25.0, speed_m_s: 0.0747556, curvature_1_m: 3.54182, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0754391, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 25.0, speed_m_s: 0.0747556, curvature_1_m: -3.54182, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0723494, curvature_1_m: -6.72483, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 75.0, speed_m_s: 0.0860375, curvature_1_m: -17.4368, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0887793, curvature_1_m: -31.7033, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 125.0, speed_m_s: 0.0813844, curvature_1_m: -71.9172, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0792295, curvature_1_m: -77.1891, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 175.0, speed_m_s: 0.0665869, curvature_1_m: -74.2407, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0535269, curvature_1_m: -83.287, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 225.0, speed_m_s: 0.0417799, curvature_1_m: -91.8733, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0289317, curvature_1_m: -104.591, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0345272, curvature_1_m: 101.857, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -225.0, speed_m_s: 0.0466746, curvature_1_m: 91.4965, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0584181, curvature_1_m: 83.058, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -175.0, speed_m_s: 0.0716895, curvature_1_m: 74.0715, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0844255, curvature_1_m: 76.9623, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -125.0, speed_m_s: 0.0875921, curvature_1_m: 70.6118, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0931654, curvature_1_m: 29.9425, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -75.0, speed_m_s: 0.092025, curvature_1_m: 14.432, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.0772227, curvature_1_m: 5.08411, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -25.0, speed_m_s: 0.0800225, curvature_1_m: 2.81032, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.0805381, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 25.0, speed_m_s: 0.0800225, curvature_1_m: -2.81032, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.0772227, curvature_1_m: -5.08411, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 75.0, speed_m_s: 0.092025, curvature_1_m: -14.432, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0931654, curvature_1_m: -29.9425, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 125.0, speed_m_s: 0.0875921, curvature_1_m: -70.6118, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0844255, curvature_1_m: -76.9623, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 175.0, speed_m_s: 0.0716895, curvature_1_m: -74.0715, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0584181, curvature_1_m: -83.058, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 225.0, speed_m_s: 0.0466746, curvature_1_m: -91.4965, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0345272, curvature_1_m: -101.857, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0389629, curvature_1_m: 101.809, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -225.0, speed_m_s: 0.0508474, curvature_1_m: 92.1139, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0628584, curvature_1_m: 83.0249, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -175.0, speed_m_s: 0.0766424, curvature_1_m: 73.4566, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.08958, curvature_1_m: 76.1812, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -125.0, speed_m_s: 0.0938368, curvature_1_m: 68.9806, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0980379, curvature_1_m: 34.1855, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -75.0, speed_m_s: 0.10161, curvature_1_m: 21.5145, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.102246, curvature_1_m: 8.23382, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -25.0, speed_m_s: 0.103734, curvature_1_m: 4.27483, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.104628, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 25.0, speed_m_s: 0.103734, curvature_1_m: -4.27483, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.102246, curvature_1_m: -8.23382, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 75.0, speed_m_s: 0.10161, curvature_1_m: -21.5145, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0980379, curvature_1_m: -34.1855, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 125.0, speed_m_s: 0.0938368, curvature_1_m: -68.9806, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.08958, curvature_1_m: -76.1812, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 175.0, speed_m_s: 0.0766424, curvature_1_m: -73.4566, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0628584, curvature_1_m: -83.0249, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 225.0, speed_m_s: 0.0508474, curvature_1_m: -92.1139, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0389629, curvature_1_m: -101.809, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0429033, curvature_1_m: 102.313, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -225.0, speed_m_s: 0.0547612, curvature_1_m: 92.3717, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0673242, curvature_1_m: 82.5404, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -175.0, speed_m_s: 0.081042, curvature_1_m: 72.7657, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0947173, curvature_1_m: 74.9235, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -125.0, speed_m_s: 0.099567, curvature_1_m: 68.2673, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.102947, curvature_1_m: 35.9931, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -75.0, speed_m_s: 0.108436, curvature_1_m: 19.0883, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.112884, curvature_1_m: 12.6812, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -25.0, speed_m_s: 0.108588, curvature_1_m: 3.34246, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.108968, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 25.0, speed_m_s: 0.108588, curvature_1_m: -3.34246, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.112884, curvature_1_m: -12.6812, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 75.0, speed_m_s: 0.108436, curvature_1_m: -19.0883, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.102947, curvature_1_m: -35.9931, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 125.0, speed_m_s: 0.099567, curvature_1_m: -68.2673, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0947173, curvature_1_m: -74.9235, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 175.0, speed_m_s: 0.081042, curvature_1_m: -72.7657, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0673242, curvature_1_m: -82.5404, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 225.0, speed_m_s: 0.0547612, curvature_1_m: -92.3717, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0429033, curvature_1_m: -102.313, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0466848, curvature_1_m: 102.468, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -225.0, speed_m_s: 0.0581577, curvature_1_m: 92.7521, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0713037, curvature_1_m: 81.9504, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -175.0, speed_m_s: 0.0854731, curvature_1_m: 71.9252, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.098987, curvature_1_m: 74.9579, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -125.0, speed_m_s: 0.105683, curvature_1_m: 66.3416, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.108246, curvature_1_m: 54.3567, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -75.0, speed_m_s: 0.11504, curvature_1_m: 21.7062, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.120672, curvature_1_m: 10.8265, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -25.0, speed_m_s: 0.122518, curvature_1_m: 5.39985, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.125579, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 25.0, speed_m_s: 0.122518, curvature_1_m: -5.39985, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.120672, curvature_1_m: -10.8265, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 75.0, speed_m_s: 0.11504, curvature_1_m: -21.7062, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.108246, curvature_1_m: -54.3567, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 125.0, speed_m_s: 0.105683, curvature_1_m: -66.3416, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.098987, curvature_1_m: -74.9579, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 175.0, speed_m_s: 0.0854731, curvature_1_m: -71.9252, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0713037, curvature_1_m: -81.9504, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 225.0, speed_m_s: 0.0581577, curvature_1_m: -92.7521, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0466848, curvature_1_m: -102.468, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0502119, curvature_1_m: 102.251, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -225.0, speed_m_s: 0.0617827, curvature_1_m: 92.2927, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0751937, curvature_1_m: 81.2629, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -175.0, speed_m_s: 0.0894577, curvature_1_m: 70.9765, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.104054, curvature_1_m: 73.3676, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -125.0, speed_m_s: 0.111721, curvature_1_m: 64.5348, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.115654, curvature_1_m: 52.41, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -75.0, speed_m_s: 0.122106, curvature_1_m: 24.4986, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.129288, curvature_1_m: 12.0899, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -25.0, speed_m_s: 0.129485, curvature_1_m: 4.78291, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.132678, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 25.0, speed_m_s: 0.129485, curvature_1_m: -4.78291, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.129288, curvature_1_m: -12.0899, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 75.0, speed_m_s: 0.122106, curvature_1_m: -24.4986, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.115654, curvature_1_m: -52.41, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 125.0, speed_m_s: 0.111721, curvature_1_m: -64.5348, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.104054, curvature_1_m: -73.3676, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 175.0, speed_m_s: 0.0894577, curvature_1_m: -70.9765, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0751937, curvature_1_m: -81.2629, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 225.0, speed_m_s: 0.0617827, curvature_1_m: -92.2927, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0502119, curvature_1_m: -102.251, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0536791, curvature_1_m: 101.447, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -225.0, speed_m_s: 0.0656667, curvature_1_m: 91.0657, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0789071, curvature_1_m: 80.1954, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -175.0, speed_m_s: 0.0930602, curvature_1_m: 70.1678, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.107999, curvature_1_m: 71.5008, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -125.0, speed_m_s: 0.11706, curvature_1_m: 63.0853, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.123181, curvature_1_m: 50.2734, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -75.0, speed_m_s: 0.130517, curvature_1_m: 34.9721, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.137476, curvature_1_m: 12.3689, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -25.0, speed_m_s: 0.139152, curvature_1_m: 5.3745, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.141665, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 25.0, speed_m_s: 0.139152, curvature_1_m: -5.3745, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.137476, curvature_1_m: -12.3689, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 75.0, speed_m_s: 0.130517, curvature_1_m: -34.9721, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.123181, curvature_1_m: -50.2734, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 125.0, speed_m_s: 0.11706, curvature_1_m: -63.0853, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.107999, curvature_1_m: -71.5008, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 175.0, speed_m_s: 0.0930872, curvature_1_m: -70.1437, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0789071, curvature_1_m: -80.1954, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 225.0, speed_m_s: 0.0656667, curvature_1_m: -91.0657, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0536761, curvature_1_m: -101.425, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 10.8394, speed_m_s: 0.00418852}
  curvature_1_m:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [36.22175022822157, 36.22175022822157, 36.22175022822157, 36.22175022822157, 21.158194678547915, -21.158197720284626,
      -36.22173653078776, -36.22173653078776, -36.22173653078776, -36.22173653078776]
    - [55.02666500970671, 55.02666500970671, 55.02666500970671, 47.209658027104936, 19.282934249218883, -19.28296164419374,
      -47.20963521722528, -55.026499003180895, -55.026499003180895, -55.026499003180895]
    - [84.48421008536891, 84.02220685440379, 76.03129062684867, 39.120587107896114, 7.643985291020712, -7.643990403209351,
      -39.12055413986489, -76.03117679031863, -84.02204181541312, -84.48416374341461]
    - [106.64248684801383, 96.68029737348306, 81.89387929459876, 35.08676980469805, 0.13281082184273174, -0.13274666672960933,
      -35.08688525341774, -81.89423410562887, -96.68079201642685, -106.64378127466881]
    - [105.12981153634875, 93.59976252362142, 80.69560362395501, 45.13608900407869, 6.007852747448595, -6.007865667880992,
      -45.13619476253477, -80.6958021575411, -93.60019850325568, -105.13017606101721]
    - [100.78618549610711, 88.6385416704261, 77.79181944305328, 53.81215933668212, 13.622871348547996, -13.623388330558988,
      -53.81088239029006, -77.7870667896047, -88.63472886554425, -100.77478138359314]
  speed_m_s:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [-0.002249449632038682, -0.0022166411277175398, 0.007024185877576, 0.016031374660818554, 0.012451496441805321, 0.012451485521287498,
      0.016031350085862706, 0.007024171739703267, -0.002216648159898263, -0.0022494535837274676]
    - [0.0010707243711852305, 0.005628511338566622, 0.020928855268733025, 0.02302445823146115, 0.010560804218304423, 0.01056080259926874,
      0.023024491255403706, 0.02092893648622554, 0.005628577755936774, 0.001070685861694301]
    - [0.011790008494487967, 0.021816524421467517, 0.04537705697733914, 0.048057671325889506, 0.03127082896448652, 0.031270876942548244,
      0.048057775834502284, 0.0453771297959965, 0.02181660535682469, 0.011790018390724216]
    - [0.02982019436975793, 0.04430548683524037, 0.07372381191340446, 0.08875450082823955, 0.08082227286853513, 0.08082231324750981,
      0.08875432971946452, 0.07372324755489232, 0.04430517614042535, 0.029820434380468056]
    - [0.045139277003292844, 0.060358904293833934, 0.08919680548131018, 0.11483336872635327, 0.12405745500906053, 0.12405729056614352,
      0.11483289504368076, 0.08919659287145541, 0.06035870871111494, 0.04513919616183795]
    - [0.05315020688264483, 0.06827911630716318, 0.09496487770452418, 0.12436735946505775, 0.14335965770758266, 0.1433591520308851,
      0.12436856843123353, 0.0949714684146984, 0.0682822546357424, 0.0531479051418116]
  residuals:
    curvature_1_m: [null, null, 2.715, -27.2, -9.704, 6.745, 20.37, 3.264, 14.73, 0.7168, 1.172e-06, -0.7168, -14.73, -3.264,
      -20.37, -6.745, 9.704, 27.2, -2.715, null, null, 42.73, -10.31, -33.4, -16.82, -1.226, 17.92, 1.152, 2.68, 13.14, -3.899,
      5.941e-06, 3.899, -13.14, -2.68, -1.152, -17.92, 1.226, 16.82, 33.4, 10.31, -42.73, -17.29, -36.98, -24.74, -3.336,
      8.317, 21.16, 0.1554, 1.052, 9.557, -8.401, 7.718e-06, 8.402, -9.557, -1.052, -0.1554, -21.16, -8.317, 3.336, 24.74,
      36.98, 17.29, -38.56, -31.89, -5.113, 0.7468, 15.25, 22.51, -2.22, -0.8225, 6.299, 11.06, 7.083e-06, -11.06, -6.299,
      0.8225, 2.22, -22.51, -15.25, -0.7469, 5.113, 31.89, 38.56, -33.41, -8.41, 1.881, 2.871, 16.17, 23.47, -3.806, -2.46,
      3.789, 7.147, 4.614e-06, -7.147, -3.789, 2.46, 3.806, -23.47, -16.17, -2.871, -1.882, 8.41, 33.41, -24.8, 8.751, 1.045,
      3.925, 16.09, -1.386, -5.267, -3.712, 2.078, 4.068, 8.891e-07, -4.068, -2.078, 3.712, 5.267, 1.386, -16.09, -3.925,
      -1.045, -8.751, 24.8, -0.8797, 5.589, 1.366, 2.843, 18.18, -7.063, -5.943, -5.565, 0.302, 1.326, -3.509e-06, -1.326,
      -0.302, 5.565, 5.943, 7.063, -18.18, -2.843, -1.366, -5.589, 0.88, 6.234, 2.597, 0.6085, 2.449, 17.56, -4.343, -6.508,
      -6.628, -1.465, 0.2769, -7.955e-06, -0.2769, 1.465, 6.628, 6.508, 4.343, -17.56, -2.449, -0.6085, -2.597, -6.234, 8.105,
      0.2009, 0.8047, 1.046, 17.46, -2.526, -6.644, -7.793, -2.477, -0.4222, -1.18e-05, 0.4222, 2.477, 7.793, 6.644, 2.526,
      -17.46, -1.046, -0.8046, -0.2006, -8.104, 7.951, 0.1383, -0.6465, 0.2241, 16.75, -0.1707, -12.79, -9.371, -3.744, -0.8926,
      -1.439e-05, 0.8926, 3.744, 9.371, 12.79, 0.1708, -16.75, -0.2239, 0.6467, -0.1379, -7.95, 3.453, -1.223, -1.509, -0.602,
      14.68, 23.06, -3.486, -5.273, -5.627, -1.442, -1.507e-05, 1.442, 5.627, 5.273, 3.486, -23.06, -14.68, 0.6022, 1.509,
      1.223, -3.452, -1.288, -2.713, -2.452, -1.39, 13.79, 21.05, -5.915, -8.774, -7.546, -2.279, -1.315e-05, 2.279, 7.546,
      8.774, 5.915, -21.05, -13.79, 1.39, 2.453, 2.713, 1.289, -2.493, -2.582, -2.786, -2.448, 12.25, 18.35, -2.881, -2.785,
      -5.193, -1.226, -5.535e-06, 1.226, 5.193, 2.785, 2.881, -18.35, -12.25, 2.449, 2.786, 2.582, 2.493, -2.312, -2.175,
      -3.137, -3.389, 10.15, 16.2, -2.851, -6.942, -2.108, -2.909, 1.457e-05, 2.909, 2.108, 6.942, 2.851, -16.2, -10.15, 3.389,
      3.137, 2.175, 2.312, -1.666, -0.9973, -3.134, -4.261, 9.251, 12.46, 13.14, -6.736, -5.938, -1.972, 5.43e-05, 1.972,
      5.938, 6.736, -13.14, -12.46, -9.251, 4.26, 3.133, 0.9962, 1.664, -0.5969, 0.001588, -2.742, -4.997, 6.665, 8.46, 8.211,
      -7.078, -7.31, -4.112, 0.0001208, 4.112, 7.31, 7.078, -8.212, -8.461, -6.667, 4.995, 2.74, -0.004624, 0.591, 0.6604,
      0.9067, -2.218, -5.323, 3.751, 4.438, 2.448, -0.502, -10.37, -5.479, 0.0002211, 5.479, 10.37, 0.5015, -2.449, -4.44,
      -3.755, 5.343, 2.214, -0.9127, -0.6504]
    speed_m_s: [0.002497, 0.001335, -0.0006245, -0.001245, 5.118e-05, 0.007282, 0.007697, 0.001573, -0.00073, -0.0004051,
      -0.007597, -0.0004051, -0.00073, 0.001573, 0.007697, 0.007282, 5.12e-05, -0.001245, -0.0006245, 0.001335, 0.002497,
      0.001164, -0.0008186, -0.002253, -0.003741, 0.003829, 0.008419, 0.001038, 0.001101, 0.0003993, 0.001715, 0.005227, 0.001715,
      0.0003993, 0.001101, 0.001038, 0.008419, 0.003829, -0.003741, -0.002253, -0.0008186, 0.001164, 0.0006453, -0.001561,
      -0.004712, -0.001373, 0.00412, 0.008856, -0.0008688, -0.0005695, -5.768e-05, 0.0004456, 0.001009, 0.0004456, -5.769e-05,
      -0.0005695, -0.0008688, 0.008856, 0.00412, -0.001374, -0.004712, -0.001561, 0.0006453, 0.0009918, -0.002092, -0.005342,
      -0.001028, 0.004387, 0.008674, -0.002814, -0.003039, -0.001427, -0.002122, -0.001839, -0.002122, -0.001427, -0.003039,
      -0.002814, 0.008674, 0.004387, -0.001028, -0.005342, -0.002092, 0.0009918, 0.00152, -0.005154, -0.004561, -0.0009195,
      0.005329, 0.008117, -0.00485, -0.006116, -0.003447, -0.002997, -0.002391, -0.002997, -0.003447, -0.006116, -0.00485,
      0.008117, 0.005329, -0.0009195, -0.004561, -0.005154, 0.00152, 0.001769, -0.006312, -0.003673, -0.0009125, 0.005576,
      0.004868, -0.005674, -0.009504, -0.005547, -0.00397, -0.003065, -0.00397, -0.005547, -0.009504, -0.005674, 0.004868,
      0.005576, -0.0009125, -0.003673, -0.006312, 0.001769, 0.0005231, -0.004108, -0.00339, -0.0003756, 0.005596, 0.003585,
      -0.005174, -0.01208, -0.005268, 0.0006719, 0.001849, 0.0006719, -0.005268, -0.01208, -0.005174, 0.003585, 0.005596,
      -0.0003755, -0.00339, -0.004108, 0.000523, 0.0006131, -0.002559, -0.002735, -0.0003571, 0.005602, 0.01323, -0.003635,
      -0.009407, -0.003115, 0.003572, 0.003486, 0.003572, -0.003115, -0.009407, -0.003635, 0.01323, 0.005602, -0.000357, -0.002735,
      -0.002559, 0.000613, 0.0005883, -0.001483, -0.002832, 0.0002966, 0.005522, 0.01154, -0.0007319, -0.01046, -0.002685,
      0.002079, 0.002681, 0.002079, -0.002685, -0.01046, -0.0007318, 0.01154, 0.005522, 0.0002967, -0.002832, -0.001483, 0.0005882,
      0.0001633, -0.001147, -0.002234, 0.0004734, 0.005178, 0.009103, 0.008963, -0.01249, -0.003467, 0.0009001, 0.001715,
      0.0009001, -0.003467, -0.01249, 0.008963, 0.009104, 0.005178, 0.0004737, -0.002234, -0.001147, 0.0001632, 0.0008122,
      -0.0005035, -0.001917, 0.0002914, 0.005303, 0.002916, 0.008557, 0.006237, -0.006005, -0.002323, -0.001202, -0.002323,
      -0.006005, 0.006237, 0.008557, 0.002917, 0.005303, 0.0002917, -0.001917, -0.0005034, 0.000812, 0.002591, 8.669e-05,
      -0.001761, 0.000132, 0.004512, 0.002249, 0.005077, 0.003354, -0.01087, -0.007366, -0.006605, -0.007366, -0.01087, 0.003354,
      0.005077, 0.00225, 0.004512, 0.0001323, -0.001761, 8.684e-05, 0.002591, 0.003045, -8.939e-05, -0.001996, -5.023e-05,
      0.003818, 0.001712, 0.002071, 0.003911, 0.004113, 0.005629, 0.006541, 0.005629, 0.004113, 0.003911, 0.002072, 0.001712,
      0.003818, -4.999e-05, -0.001995, -8.926e-05, 0.003045, 0.002854, -0.0005501, -0.002113, -0.000608, 0.00332, 0.0008538,
      -0.000781, 0.0017, 0.004573, -0.0004633, -0.0003235, -0.0004632, 0.004574, 0.0017, -0.0007809, 0.0008539, 0.00332, -0.0006081,
      -0.002113, -0.0005502, 0.002854, 0.002374, -0.001533, -0.002591, -0.0009026, 0.002247, 0.0006814, -0.002996, -0.0005841,
      0.00222, 0.002478, 0.005012, 0.002478, 0.00222, -0.000584, -0.002996, 0.0006809, 0.002246, -0.0009036, -0.002592, -0.001533,
      0.002374, 0.001528, -0.002271, -0.003, -0.001358, 0.002343, 0.0008356, -0.002723, -0.002104, 0.0009059, -0.001402, 0.0009559,
      -0.001402, 0.000906, -0.002104, -0.002724, 0.0008342, 0.002341, -0.001361, -0.003002, -0.002272, 0.001529, 0.0005289,
      -0.002713, -0.003394, -0.001856, 0.001766, 0.0008027, -0.001818, -0.00182, -0.0004501, -0.002253, -0.0009028, -0.002253,
      -0.0004502, -0.001821, -0.001819, 0.0007999, 0.001762, -0.001834, -0.003398, -0.002715, 0.0005282]
