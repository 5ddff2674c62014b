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
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 7.73769e-05, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -240.0, speed_m_s: 0.000108392, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -230.0, speed_m_s: 0.000167048, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -220.0, speed_m_s: 0.000283682, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -210.0, speed_m_s: 0.000477842, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.000682263, curvature_1_m: 92.8396, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -190.0, speed_m_s: 0.000783738, curvature_1_m: 87.9552, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -180.0, speed_m_s: 0.00160219, curvature_1_m: 45.0577, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -170.0, speed_m_s: 0.00279319, curvature_1_m: 22.2657, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -160.0, speed_m_s: 0.00432309, curvature_1_m: 14.6432, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.00593982, curvature_1_m: 18.5367, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -140.0, speed_m_s: 0.00720154, curvature_1_m: 30.8365, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -130.0, speed_m_s: 0.0114029, curvature_1_m: 39.7618, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -120.0, speed_m_s: 0.0159886, curvature_1_m: 43.5569, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -110.0, speed_m_s: 0.0189791, curvature_1_m: 52.1336, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0213956, curvature_1_m: 59.5861, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -90.0, speed_m_s: 0.0224295, curvature_1_m: 61.5471, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -80.0, speed_m_s: 0.0185047, curvature_1_m: 49.3779, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -70.0, speed_m_s: 0.0167862, curvature_1_m: 43.9894, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -60.0, speed_m_s: 0.0155463, curvature_1_m: 35.8519, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.0148195, curvature_1_m: 36.8255, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -40.0, speed_m_s: 0.0135843, curvature_1_m: 36.7462, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -30.0, speed_m_s: 0.0120246, curvature_1_m: 25.4469, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -20.0, speed_m_s: 0.0144583, curvature_1_m: 8.84752, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -10.0, speed_m_s: 0.0138678, curvature_1_m: 5.47602, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.0134446, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 10.0, speed_m_s: 0.0138678, curvature_1_m: -5.47602, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 20.0, speed_m_s: 0.0144583, curvature_1_m: -8.84752, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 30.0, speed_m_s: 0.0120246, curvature_1_m: -25.4469, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 40.0, speed_m_s: 0.0135843, curvature_1_m: -36.7462, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.0148195, curvature_1_m: -36.8255, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 60.0, speed_m_s: 0.0155463, curvature_1_m: -35.8519, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 70.0, speed_m_s: 0.0167862, curvature_1_m: -43.9894, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 80.0, speed_m_s: 0.0185047, curvature_1_m: -49.3779, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 90.0, speed_m_s: 0.0224295, curvature_1_m: -61.5471, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0213956, curvature_1_m: -59.5861, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 110.0, speed_m_s: 0.0189791, curvature_1_m: -52.1336, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 120.0, speed_m_s: 0.0159886, curvature_1_m: -43.5569, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 130.0, speed_m_s: 0.0114029, curvature_1_m: -39.7618, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 140.0, speed_m_s: 0.00720154, curvature_1_m: -30.8365, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.00593982, curvature_1_m: -18.5367, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 160.0, speed_m_s: 0.00432309, curvature_1_m: -14.6432, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 170.0, speed_m_s: 0.00279319, curvature_1_m: -22.2657, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 180.0, speed_m_s: 0.00160219, curvature_1_m: -45.0577, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 190.0, speed_m_s: 0.000783738, curvature_1_m: -87.9552, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.000682263, curvature_1_m: -92.8396, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 210.0, speed_m_s: 0.000477842, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 220.0, speed_m_s: 0.000283682, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 230.0, speed_m_s: 0.000167048, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 240.0, speed_m_s: 0.000108392, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 7.73769e-05, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.000456468, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -240.0, speed_m_s: 0.000755174, curvature_1_m: 94.3421, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -230.0, speed_m_s: 0.00103, curvature_1_m: 93.8759, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -220.0, speed_m_s: 0.0010828, curvature_1_m: 92.112, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -210.0, speed_m_s: 0.00144682, curvature_1_m: 71.7173, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00227505, curvature_1_m: 42.6683, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -190.0, speed_m_s: 0.00349308, curvature_1_m: 27.1974, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -180.0, speed_m_s: 0.00504595, curvature_1_m: 23.0694, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -170.0, speed_m_s: 0.00681736, curvature_1_m: 26.8596, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -160.0, speed_m_s: 0.00772586, curvature_1_m: 39.4473, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0107882, curvature_1_m: 49.1298, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -140.0, speed_m_s: 0.0155148, curvature_1_m: 52.7421, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -130.0, speed_m_s: 0.0192558, curvature_1_m: 55.512, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -120.0, speed_m_s: 0.0227478, curvature_1_m: 61.4809, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -110.0, speed_m_s: 0.0259984, curvature_1_m: 67.0507, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0279521, curvature_1_m: 68.3785, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -90.0, speed_m_s: 0.0282639, curvature_1_m: 67.4546, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -80.0, speed_m_s: 0.0194793, curvature_1_m: 42.1807, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -70.0, speed_m_s: 0.0196479, curvature_1_m: 43.5789, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -60.0, speed_m_s: 0.0178749, curvature_1_m: 34.4963, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0173787, curvature_1_m: 33.9881, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -40.0, speed_m_s: 0.0163209, curvature_1_m: 33.1085, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -30.0, speed_m_s: 0.0150521, curvature_1_m: 30.6965, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -20.0, speed_m_s: 0.0134538, curvature_1_m: 24.9273, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -10.0, speed_m_s: 0.0125154, curvature_1_m: 14.9488, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.0159165, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 10.0, speed_m_s: 0.0125154, curvature_1_m: -14.9488, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 20.0, speed_m_s: 0.0134538, curvature_1_m: -24.9273, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 30.0, speed_m_s: 0.0150521, curvature_1_m: -30.6965, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 40.0, speed_m_s: 0.0163209, curvature_1_m: -33.1085, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0173787, curvature_1_m: -33.9881, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 60.0, speed_m_s: 0.0178749, curvature_1_m: -34.4963, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 70.0, speed_m_s: 0.0196479, curvature_1_m: -43.5789, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 80.0, speed_m_s: 0.0194793, curvature_1_m: -42.1807, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 90.0, speed_m_s: 0.0282639, curvature_1_m: -67.4546, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0279521, curvature_1_m: -68.3785, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 110.0, speed_m_s: 0.0259984, curvature_1_m: -67.0507, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 120.0, speed_m_s: 0.0227478, curvature_1_m: -61.4809, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 130.0, speed_m_s: 0.0192558, curvature_1_m: -55.512, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 140.0, speed_m_s: 0.0155148, curvature_1_m: -52.7421, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0107882, curvature_1_m: -49.1298, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 160.0, speed_m_s: 0.00772586, curvature_1_m: -39.4473, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 170.0, speed_m_s: 0.00681736, curvature_1_m: -26.8596, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 180.0, speed_m_s: 0.00504595, curvature_1_m: -23.0694, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 190.0, speed_m_s: 0.00349308, curvature_1_m: -27.1974, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00227505, curvature_1_m: -42.6683, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 210.0, speed_m_s: 0.00144682, curvature_1_m: -71.7173, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 220.0, speed_m_s: 0.0010828, curvature_1_m: -92.112, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 230.0, speed_m_s: 0.00103, curvature_1_m: -93.8759, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 240.0, speed_m_s: 0.000755174, curvature_1_m: -94.3421, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.000456468, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00150922, curvature_1_m: 93.5755, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -240.0, speed_m_s: 0.00138433, curvature_1_m: 90.3453, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -230.0, speed_m_s: 0.00189687, curvature_1_m: 70.6234, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -220.0, speed_m_s: 0.00265283, curvature_1_m: 50.1943, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -210.0, speed_m_s: 0.00382414, curvature_1_m: 37.4463, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.00533776, curvature_1_m: 34.7794, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -190.0, speed_m_s: 0.00708844, curvature_1_m: 38.0115, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -180.0, speed_m_s: 0.00871082, curvature_1_m: 45.3033, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -170.0, speed_m_s: 0.00936826, curvature_1_m: 59.8582, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -160.0, speed_m_s: 0.0136633, curvature_1_m: 64.4608, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0178712, curvature_1_m: 65.2773, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -140.0, speed_m_s: 0.0219658, curvature_1_m: 64.5043, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -130.0, speed_m_s: 0.0259441, curvature_1_m: 66.0625, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -120.0, speed_m_s: 0.0298233, curvature_1_m: 71.1293, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -110.0, speed_m_s: 0.0330112, curvature_1_m: 72.9766, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0343452, curvature_1_m: 72.4251, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -90.0, speed_m_s: 0.0259193, curvature_1_m: 42.9251, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -80.0, speed_m_s: 0.0230728, curvature_1_m: 39.2602, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -70.0, speed_m_s: 0.0198413, curvature_1_m: 32.4649, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -60.0, speed_m_s: 0.0206215, curvature_1_m: 30.9416, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.020465, curvature_1_m: 29.4577, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -40.0, speed_m_s: 0.0197082, curvature_1_m: 27.5599, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -30.0, speed_m_s: 0.0186338, curvature_1_m: 24.9071, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -20.0, speed_m_s: 0.0178447, curvature_1_m: 19.5649, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -10.0, speed_m_s: 0.0175845, curvature_1_m: 10.7897, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0175831, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 10.0, speed_m_s: 0.0175845, curvature_1_m: -10.7897, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 20.0, speed_m_s: 0.0178447, curvature_1_m: -19.5649, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 30.0, speed_m_s: 0.0186338, curvature_1_m: -24.9071, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 40.0, speed_m_s: 0.0197082, curvature_1_m: -27.5599, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.020465, curvature_1_m: -29.4577, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 60.0, speed_m_s: 0.0206215, curvature_1_m: -30.9416, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 70.0, speed_m_s: 0.0198413, curvature_1_m: -32.4649, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 80.0, speed_m_s: 0.0230728, curvature_1_m: -39.2602, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 90.0, speed_m_s: 0.0259193, curvature_1_m: -42.9251, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0343452, curvature_1_m: -72.4251, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 110.0, speed_m_s: 0.0330112, curvature_1_m: -72.9766, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 120.0, speed_m_s: 0.0298233, curvature_1_m: -71.1293, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 130.0, speed_m_s: 0.0259441, curvature_1_m: -66.0625, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 140.0, speed_m_s: 0.0219658, curvature_1_m: -64.5043, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0178712, curvature_1_m: -65.2773, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 160.0, speed_m_s: 0.0136633, curvature_1_m: -64.4608, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 170.0, speed_m_s: 0.00936826, curvature_1_m: -59.8582, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 180.0, speed_m_s: 0.00871082, curvature_1_m: -45.3033, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 190.0, speed_m_s: 0.00708844, curvature_1_m: -38.0115, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.00533776, curvature_1_m: -34.7794, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 210.0, speed_m_s: 0.00382414, curvature_1_m: -37.4463, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 220.0, speed_m_s: 0.00265283, curvature_1_m: -50.1943, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 230.0, speed_m_s: 0.00189687, curvature_1_m: -70.6234, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 240.0, speed_m_s: 0.00138433, curvature_1_m: -90.3453, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00150922, curvature_1_m: -93.5755, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00216325, curvature_1_m: 71.566, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -240.0, speed_m_s: 0.00286052, curvature_1_m: 56.3108, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -230.0, speed_m_s: 0.00393814, curvature_1_m: 50.7256, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -220.0, speed_m_s: 0.00537984, curvature_1_m: 48.4006, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -210.0, speed_m_s: 0.00704998, curvature_1_m: 50.9413, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.00878757, curvature_1_m: 54.9051, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -190.0, speed_m_s: 0.0101439, curvature_1_m: 64.4595, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -180.0, speed_m_s: 0.0111508, curvature_1_m: 78.2471, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -170.0, speed_m_s: 0.0152969, curvature_1_m: 78.1825, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -160.0, speed_m_s: 0.019766, curvature_1_m: 74.9578, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0239919, curvature_1_m: 72.44, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -140.0, speed_m_s: 0.028228, curvature_1_m: 71.3717, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -130.0, speed_m_s: 0.0326105, curvature_1_m: 72.1086, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -120.0, speed_m_s: 0.0369454, curvature_1_m: 75.5036, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -110.0, speed_m_s: 0.0397626, curvature_1_m: 75.8787, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0406985, curvature_1_m: 74.3243, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -90.0, speed_m_s: 0.0315048, curvature_1_m: 41.2334, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -80.0, speed_m_s: 0.0274278, curvature_1_m: 35.7343, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -70.0, speed_m_s: 0.0224639, curvature_1_m: 28.6213, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -60.0, speed_m_s: 0.0237704, curvature_1_m: 26.5591, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0241194, curvature_1_m: 24.5037, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -40.0, speed_m_s: 0.0239368, curvature_1_m: 21.9327, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -30.0, speed_m_s: 0.0235147, curvature_1_m: 18.6509, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -20.0, speed_m_s: 0.0231962, curvature_1_m: 13.7632, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -10.0, speed_m_s: 0.0230422, curvature_1_m: 7.02323, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0229205, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 10.0, speed_m_s: 0.0230422, curvature_1_m: -7.02323, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 20.0, speed_m_s: 0.0231962, curvature_1_m: -13.7632, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 30.0, speed_m_s: 0.0235147, curvature_1_m: -18.6509, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 40.0, speed_m_s: 0.0239368, curvature_1_m: -21.9327, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0241194, curvature_1_m: -24.5037, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 60.0, speed_m_s: 0.0237704, curvature_1_m: -26.5591, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 70.0, speed_m_s: 0.0224639, curvature_1_m: -28.6213, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 80.0, speed_m_s: 0.0274278, curvature_1_m: -35.7343, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 90.0, speed_m_s: 0.0315048, curvature_1_m: -41.2334, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0406985, curvature_1_m: -74.3243, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 110.0, speed_m_s: 0.0397626, curvature_1_m: -75.8787, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 120.0, speed_m_s: 0.0369454, curvature_1_m: -75.5036, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 130.0, speed_m_s: 0.0326105, curvature_1_m: -72.1086, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 140.0, speed_m_s: 0.028228, curvature_1_m: -71.3717, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0239919, curvature_1_m: -72.44, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 160.0, speed_m_s: 0.019766, curvature_1_m: -74.9578, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 170.0, speed_m_s: 0.0152969, curvature_1_m: -78.1825, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 180.0, speed_m_s: 0.0111508, curvature_1_m: -78.2471, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 190.0, speed_m_s: 0.0101439, curvature_1_m: -64.4595, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.00878757, curvature_1_m: -54.9051, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 210.0, speed_m_s: 0.00704998, curvature_1_m: -50.9413, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 220.0, speed_m_s: 0.00537984, curvature_1_m: -48.4006, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 230.0, speed_m_s: 0.00393814, curvature_1_m: -50.7256, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 240.0, speed_m_s: 0.00286052, curvature_1_m: -56.3108, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00216325, curvature_1_m: -71.566, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.00394369, curvature_1_m: 61.5037, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -240.0, speed_m_s: 0.00529444, curvature_1_m: 59.3767, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -230.0, speed_m_s: 0.00690644, curvature_1_m: 64.7352, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -220.0, speed_m_s: 0.00861326, curvature_1_m: 67.5977, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -210.0, speed_m_s: 0.0105114, curvature_1_m: 70.5714, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0120981, curvature_1_m: 80.1238, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -190.0, speed_m_s: 0.0132959, curvature_1_m: 89.9009, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -180.0, speed_m_s: 0.0163414, curvature_1_m: 89.4348, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -170.0, speed_m_s: 0.0211498, curvature_1_m: 83.4076, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -160.0, speed_m_s: 0.0254542, curvature_1_m: 79.691, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.029784, curvature_1_m: 77.5998, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -140.0, speed_m_s: 0.0343375, curvature_1_m: 74.9872, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -130.0, speed_m_s: 0.0391756, curvature_1_m: 75.4949, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -120.0, speed_m_s: 0.0437365, curvature_1_m: 77.7138, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -110.0, speed_m_s: 0.0463036, curvature_1_m: 77.2388, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0470266, curvature_1_m: 75.0501, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -90.0, speed_m_s: 0.039592, curvature_1_m: 39.9016, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -80.0, speed_m_s: 0.0324445, curvature_1_m: 31.6873, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -70.0, speed_m_s: 0.0332395, curvature_1_m: 31.5815, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -60.0, speed_m_s: 0.0272513, curvature_1_m: 22.2159, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0283212, curvature_1_m: 19.9681, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -40.0, speed_m_s: 0.0288092, curvature_1_m: 17.2112, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -30.0, speed_m_s: 0.0290634, curvature_1_m: 13.6216, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -20.0, speed_m_s: 0.0292281, curvature_1_m: 9.11899, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -10.0, speed_m_s: 0.0289588, curvature_1_m: 4.76969, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0288668, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 10.0, speed_m_s: 0.0289588, curvature_1_m: -4.76969, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 20.0, speed_m_s: 0.0292281, curvature_1_m: -9.11899, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 30.0, speed_m_s: 0.0290634, curvature_1_m: -13.6216, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 40.0, speed_m_s: 0.0288092, curvature_1_m: -17.2112, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0283212, curvature_1_m: -19.9681, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 60.0, speed_m_s: 0.0272513, curvature_1_m: -22.2159, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 70.0, speed_m_s: 0.0332395, curvature_1_m: -31.5815, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 80.0, speed_m_s: 0.0324445, curvature_1_m: -31.6873, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 90.0, speed_m_s: 0.039592, curvature_1_m: -39.9016, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0470266, curvature_1_m: -75.0501, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 110.0, speed_m_s: 0.0463036, curvature_1_m: -77.2388, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 120.0, speed_m_s: 0.0437365, curvature_1_m: -77.7138, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 130.0, speed_m_s: 0.0391756, curvature_1_m: -75.4949, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 140.0, speed_m_s: 0.0343375, curvature_1_m: -74.9872, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.029784, curvature_1_m: -77.5998, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 160.0, speed_m_s: 0.0254542, curvature_1_m: -79.691, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 170.0, speed_m_s: 0.0211498, curvature_1_m: -83.4076, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 180.0, speed_m_s: 0.0163414, curvature_1_m: -89.4348, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 190.0, speed_m_s: 0.0132959, curvature_1_m: -89.9009, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0120981, curvature_1_m: -80.1238, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 210.0, speed_m_s: 0.0105114, curvature_1_m: -70.5714, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 220.0, speed_m_s: 0.00861326, curvature_1_m: -67.5977, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 230.0, speed_m_s: 0.00690644, curvature_1_m: -64.7352, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 240.0, speed_m_s: 0.00529444, curvature_1_m: -59.3767, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.00394369, curvature_1_m: -61.5037, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.00674547, curvature_1_m: 75.4167, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -240.0, speed_m_s: 0.00842041, curvature_1_m: 78.5369, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -230.0, speed_m_s: 0.0103881, curvature_1_m: 81.6461, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -220.0, speed_m_s: 0.0126173, curvature_1_m: 83.9272, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -210.0, speed_m_s: 0.0146183, curvature_1_m: 88.7134, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0157441, curvature_1_m: 95.7011, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -190.0, speed_m_s: 0.0170703, curvature_1_m: 98.8379, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -180.0, speed_m_s: 0.0220629, curvature_1_m: 91.112, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -170.0, speed_m_s: 0.0264565, curvature_1_m: 86.3829, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -160.0, speed_m_s: 0.0307862, curvature_1_m: 83.643, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0353531, curvature_1_m: 80.3522, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -140.0, speed_m_s: 0.0402837, curvature_1_m: 76.6611, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -130.0, speed_m_s: 0.0454334, curvature_1_m: 77.2845, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -120.0, speed_m_s: 0.0501607, curvature_1_m: 78.7248, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -110.0, speed_m_s: 0.0526539, curvature_1_m: 77.6859, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0533305, curvature_1_m: 75.0087, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -90.0, speed_m_s: 0.0495579, curvature_1_m: 39.5702, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -80.0, speed_m_s: 0.0398931, curvature_1_m: 28.9657, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -70.0, speed_m_s: 0.0413354, curvature_1_m: 28.1979, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -60.0, speed_m_s: 0.042607, curvature_1_m: 26.2309, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0343686, curvature_1_m: 15.1091, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -40.0, speed_m_s: 0.0359857, curvature_1_m: 12.4769, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -30.0, speed_m_s: 0.0372829, curvature_1_m: 9.21408, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -20.0, speed_m_s: 0.0375701, curvature_1_m: 6.3533, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -10.0, speed_m_s: 0.0375506, curvature_1_m: 3.28714, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.037515, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 10.0, speed_m_s: 0.0375506, curvature_1_m: -3.28714, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 20.0, speed_m_s: 0.0375701, curvature_1_m: -6.3533, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 30.0, speed_m_s: 0.0372829, curvature_1_m: -9.21408, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 40.0, speed_m_s: 0.0359857, curvature_1_m: -12.4769, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0343686, curvature_1_m: -15.1091, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 60.0, speed_m_s: 0.042607, curvature_1_m: -26.2309, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 70.0, speed_m_s: 0.0413354, curvature_1_m: -28.1979, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 80.0, speed_m_s: 0.0398931, curvature_1_m: -28.9657, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 90.0, speed_m_s: 0.0495579, curvature_1_m: -39.5702, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0533305, curvature_1_m: -75.0087, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 110.0, speed_m_s: 0.0526539, curvature_1_m: -77.6859, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 120.0, speed_m_s: 0.0501607, curvature_1_m: -78.7248, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 130.0, speed_m_s: 0.0454334, curvature_1_m: -77.2845, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 140.0, speed_m_s: 0.0402837, curvature_1_m: -76.6611, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0353531, curvature_1_m: -80.3522, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 160.0, speed_m_s: 0.0307862, curvature_1_m: -83.643, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 170.0, speed_m_s: 0.0264565, curvature_1_m: -86.3829, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 180.0, speed_m_s: 0.0220629, curvature_1_m: -91.112, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 190.0, speed_m_s: 0.0170703, curvature_1_m: -98.8379, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0157441, curvature_1_m: -95.7011, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 210.0, speed_m_s: 0.0146183, curvature_1_m: -88.7134, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 220.0, speed_m_s: 0.0126173, curvature_1_m: -83.9272, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 230.0, speed_m_s: 0.0103881, curvature_1_m: -81.6461, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 240.0, speed_m_s: 0.00842041, curvature_1_m: -78.5369, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.00674547, curvature_1_m: -75.4167, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0103554, curvature_1_m: 90.2502, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -240.0, speed_m_s: 0.0125702, curvature_1_m: 91.6126, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -230.0, speed_m_s: 0.0151133, curvature_1_m: 92.7653, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -220.0, speed_m_s: 0.0174092, curvature_1_m: 92.4535, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -210.0, speed_m_s: 0.0184096, curvature_1_m: 98.3263, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0194443, curvature_1_m: 101.25, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -190.0, speed_m_s: 0.0222918, curvature_1_m: 98.7275, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -180.0, speed_m_s: 0.0270508, curvature_1_m: 92.7034, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -170.0, speed_m_s: 0.0313804, curvature_1_m: 89.3251, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -160.0, speed_m_s: 0.0359605, curvature_1_m: 85.4985, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0407264, curvature_1_m: 81.5797, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -140.0, speed_m_s: 0.0457811, curvature_1_m: 77.5867, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -130.0, speed_m_s: 0.0512885, curvature_1_m: 78.0017, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -120.0, speed_m_s: 0.0562454, curvature_1_m: 78.9269, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -110.0, speed_m_s: 0.0588104, curvature_1_m: 77.4872, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.059576, curvature_1_m: 74.4654, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -90.0, speed_m_s: 0.0668421, curvature_1_m: 43.4824, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -80.0, speed_m_s: 0.0486349, curvature_1_m: 26.5345, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -70.0, speed_m_s: 0.0505398, curvature_1_m: 25.3044, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -60.0, speed_m_s: 0.0524881, curvature_1_m: 23.0887, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0450282, curvature_1_m: 11.813, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -40.0, speed_m_s: 0.0476367, curvature_1_m: 9.01359, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -30.0, speed_m_s: 0.0491772, curvature_1_m: 6.58673, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -20.0, speed_m_s: 0.0496175, curvature_1_m: 4.57727, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -10.0, speed_m_s: 0.0497714, curvature_1_m: 2.34167, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.049768, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 10.0, speed_m_s: 0.0497714, curvature_1_m: -2.34167, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 20.0, speed_m_s: 0.0496175, curvature_1_m: -4.57727, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 30.0, speed_m_s: 0.0491772, curvature_1_m: -6.58673, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 40.0, speed_m_s: 0.0476367, curvature_1_m: -9.01359, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0450282, curvature_1_m: -11.813, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 60.0, speed_m_s: 0.0524881, curvature_1_m: -23.0887, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 70.0, speed_m_s: 0.0505398, curvature_1_m: -25.3044, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 80.0, speed_m_s: 0.0486349, curvature_1_m: -26.5345, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 90.0, speed_m_s: 0.0668421, curvature_1_m: -43.4824, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.059576, curvature_1_m: -74.4654, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 110.0, speed_m_s: 0.0588104, curvature_1_m: -77.4872, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 120.0, speed_m_s: 0.0562454, curvature_1_m: -78.9269, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 130.0, speed_m_s: 0.0512885, curvature_1_m: -78.0017, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 140.0, speed_m_s: 0.0457811, curvature_1_m: -77.5867, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0407264, curvature_1_m: -81.5797, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 160.0, speed_m_s: 0.0359605, curvature_1_m: -85.4985, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 170.0, speed_m_s: 0.0313804, curvature_1_m: -89.3251, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 180.0, speed_m_s: 0.0270508, curvature_1_m: -92.7034, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 190.0, speed_m_s: 0.0222918, curvature_1_m: -98.7275, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0194443, curvature_1_m: -101.25, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 210.0, speed_m_s: 0.0184096, curvature_1_m: -98.3263, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 220.0, speed_m_s: 0.0174092, curvature_1_m: -92.4535, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 230.0, speed_m_s: 0.0151133, curvature_1_m: -92.7653, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 240.0, speed_m_s: 0.0125702, curvature_1_m: -91.6126, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0103554, curvature_1_m: -90.2502, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0154108, curvature_1_m: 98.0778, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -240.0, speed_m_s: 0.0176662, curvature_1_m: 97.6828, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -230.0, speed_m_s: 0.0199003, curvature_1_m: 96.9004, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -220.0, speed_m_s: 0.0211954, curvature_1_m: 99.7979, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -210.0, speed_m_s: 0.0221343, curvature_1_m: 102.203, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0229164, curvature_1_m: 103.98, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -190.0, speed_m_s: 0.0271751, curvature_1_m: 98.8783, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -180.0, speed_m_s: 0.0316768, curvature_1_m: 94.4123, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -170.0, speed_m_s: 0.0361513, curvature_1_m: 90.5801, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -160.0, speed_m_s: 0.0406826, curvature_1_m: 86.7173, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0458475, curvature_1_m: 81.932, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -140.0, speed_m_s: 0.0509836, curvature_1_m: 77.758, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -130.0, speed_m_s: 0.0567451, curvature_1_m: 77.9043, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -120.0, speed_m_s: 0.0619792, curvature_1_m: 78.5956, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -110.0, speed_m_s: 0.0647527, curvature_1_m: 76.8064, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0657624, curvature_1_m: 73.4596, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -90.0, speed_m_s: 0.0657829, curvature_1_m: 68.7295, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -80.0, speed_m_s: 0.0756906, curvature_1_m: 35.6046, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -70.0, speed_m_s: 0.0761523, curvature_1_m: 22.6315, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -60.0, speed_m_s: 0.0640074, curvature_1_m: 20.7442, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0666064, curvature_1_m: 17.6147, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -40.0, speed_m_s: 0.0563854, curvature_1_m: 6.48335, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -30.0, speed_m_s: 0.057614, curvature_1_m: 5.09313, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -20.0, speed_m_s: 0.0582964, curvature_1_m: 3.53619, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -10.0, speed_m_s: 0.0585484, curvature_1_m: 1.80367, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0585323, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 10.0, speed_m_s: 0.0585484, curvature_1_m: -1.80367, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 20.0, speed_m_s: 0.0582964, curvature_1_m: -3.53619, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 30.0, speed_m_s: 0.057614, curvature_1_m: -5.09313, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 40.0, speed_m_s: 0.0563854, curvature_1_m: -6.48335, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0666064, curvature_1_m: -17.6147, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 60.0, speed_m_s: 0.0640074, curvature_1_m: -20.7442, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 70.0, speed_m_s: 0.0761523, curvature_1_m: -22.6315, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 80.0, speed_m_s: 0.0756906, curvature_1_m: -35.6046, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 90.0, speed_m_s: 0.0657829, curvature_1_m: -68.7295, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0657624, curvature_1_m: -73.4596, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 110.0, speed_m_s: 0.0647527, curvature_1_m: -76.8064, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 120.0, speed_m_s: 0.0619792, curvature_1_m: -78.5956, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 130.0, speed_m_s: 0.0567451, curvature_1_m: -77.9043, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 140.0, speed_m_s: 0.0509836, curvature_1_m: -77.758, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0458475, curvature_1_m: -81.932, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 160.0, speed_m_s: 0.0406826, curvature_1_m: -86.7173, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 170.0, speed_m_s: 0.0361513, curvature_1_m: -90.5801, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 180.0, speed_m_s: 0.0316768, curvature_1_m: -94.4123, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 190.0, speed_m_s: 0.0271751, curvature_1_m: -98.8783, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0229164, curvature_1_m: -103.98, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 210.0, speed_m_s: 0.0221343, curvature_1_m: -102.203, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 220.0, speed_m_s: 0.0211954, curvature_1_m: -99.7979, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 230.0, speed_m_s: 0.0199003, curvature_1_m: -96.9004, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 240.0, speed_m_s: 0.0176662, curvature_1_m: -97.6828, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0154108, curvature_1_m: -98.0778, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0205487, curvature_1_m: 100.679, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -240.0, speed_m_s: 0.0225501, curvature_1_m: 99.7059, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -230.0, speed_m_s: 0.0243439, curvature_1_m: 98.9064, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -220.0, speed_m_s: 0.0248478, curvature_1_m: 102.885, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -210.0, speed_m_s: 0.0255192, curvature_1_m: 104.446, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0262822, curvature_1_m: 105.451, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -190.0, speed_m_s: 0.0315642, curvature_1_m: 99.2278, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -180.0, speed_m_s: 0.0358866, curvature_1_m: 95.8816, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -170.0, speed_m_s: 0.0406001, curvature_1_m: 91.1144, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -160.0, speed_m_s: 0.0451966, curvature_1_m: 87.0258, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0505389, curvature_1_m: 81.9336, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -140.0, speed_m_s: 0.05586, curvature_1_m: 77.4122, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -130.0, speed_m_s: 0.0618074, curvature_1_m: 77.1576, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -120.0, speed_m_s: 0.0673106, curvature_1_m: 77.8061, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -110.0, speed_m_s: 0.0704246, curvature_1_m: 75.814, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0718106, curvature_1_m: 72.2239, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -90.0, speed_m_s: 0.0722645, curvature_1_m: 67.1333, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -80.0, speed_m_s: 0.0808068, curvature_1_m: 36.547, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -70.0, speed_m_s: 0.0828612, curvature_1_m: 27.9176, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -60.0, speed_m_s: 0.0832955, curvature_1_m: 20.794, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0834995, curvature_1_m: 12.7435, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -40.0, speed_m_s: 0.082889, curvature_1_m: 12.7169, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -30.0, speed_m_s: 0.0851565, curvature_1_m: 9.22913, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -20.0, speed_m_s: 0.0870942, curvature_1_m: 4.80148, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -10.0, speed_m_s: 0.0646475, curvature_1_m: 1.3361, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0644766, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 10.0, speed_m_s: 0.0646475, curvature_1_m: -1.3361, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 20.0, speed_m_s: 0.0870942, curvature_1_m: -4.80148, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 30.0, speed_m_s: 0.0851565, curvature_1_m: -9.22913, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 40.0, speed_m_s: 0.082889, curvature_1_m: -12.7169, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0834995, curvature_1_m: -12.7435, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 60.0, speed_m_s: 0.0832955, curvature_1_m: -20.794, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 70.0, speed_m_s: 0.0828612, curvature_1_m: -27.9176, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 80.0, speed_m_s: 0.0808068, curvature_1_m: -36.547, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 90.0, speed_m_s: 0.0722645, curvature_1_m: -67.1333, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0718106, curvature_1_m: -72.2239, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 110.0, speed_m_s: 0.0704246, curvature_1_m: -75.814, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 120.0, speed_m_s: 0.0673106, curvature_1_m: -77.8061, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 130.0, speed_m_s: 0.0618074, curvature_1_m: -77.1576, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 140.0, speed_m_s: 0.05586, curvature_1_m: -77.4122, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0505389, curvature_1_m: -81.9336, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 160.0, speed_m_s: 0.0451966, curvature_1_m: -87.0258, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 170.0, speed_m_s: 0.0406001, curvature_1_m: -91.1144, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 180.0, speed_m_s: 0.0358866, curvature_1_m: -95.8816, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 190.0, speed_m_s: 0.0315642, curvature_1_m: -99.2278, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0262822, curvature_1_m: -105.451, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 210.0, speed_m_s: 0.0255192, curvature_1_m: -104.446, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 220.0, speed_m_s: 0.0248478, curvature_1_m: -102.885, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 230.0, speed_m_s: 0.0243439, curvature_1_m: -98.9064, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 240.0, speed_m_s: 0.0225501, curvature_1_m: -99.7059, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0205487, curvature_1_m: -100.679, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0252407, curvature_1_m: 101.714, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -240.0, speed_m_s: 0.0269257, curvature_1_m: 100.579, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -230.0, speed_m_s: 0.0276749, curvature_1_m: 102.778, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -220.0, speed_m_s: 0.0282569, curvature_1_m: 104.631, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -210.0, speed_m_s: 0.0286734, curvature_1_m: 106.152, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0302828, curvature_1_m: 105.433, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -190.0, speed_m_s: 0.0353426, curvature_1_m: 100.645, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -180.0, speed_m_s: 0.0399763, curvature_1_m: 96.0205, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -170.0, speed_m_s: 0.0445859, curvature_1_m: 91.4856, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -160.0, speed_m_s: 0.0494485, curvature_1_m: 86.777, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0549242, curvature_1_m: 81.4809, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -140.0, speed_m_s: 0.0603543, curvature_1_m: 76.7311, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -130.0, speed_m_s: 0.0664956, curvature_1_m: 75.8554, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -120.0, speed_m_s: 0.0721891, curvature_1_m: 76.5375, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -110.0, speed_m_s: 0.0758382, curvature_1_m: 74.3551, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0777314, curvature_1_m: 70.6097, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -90.0, speed_m_s: 0.07874, curvature_1_m: 65.284, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -80.0, speed_m_s: 0.0793986, curvature_1_m: 58.7815, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -70.0, speed_m_s: 0.0881053, curvature_1_m: 29.8027, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -60.0, speed_m_s: 0.0907551, curvature_1_m: 21.0546, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0926612, curvature_1_m: 17.2642, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -40.0, speed_m_s: 0.094623, curvature_1_m: 13.3905, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -30.0, speed_m_s: 0.093137, curvature_1_m: 6.06902, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -20.0, speed_m_s: 0.0938873, curvature_1_m: 4.00913, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -10.0, speed_m_s: 0.094448, curvature_1_m: 1.93685, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0944257, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 10.0, speed_m_s: 0.094448, curvature_1_m: -1.93685, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 20.0, speed_m_s: 0.0938873, curvature_1_m: -4.00913, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 30.0, speed_m_s: 0.093137, curvature_1_m: -6.06902, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 40.0, speed_m_s: 0.094623, curvature_1_m: -13.3905, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0926612, curvature_1_m: -17.2642, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 60.0, speed_m_s: 0.0907551, curvature_1_m: -21.0546, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 70.0, speed_m_s: 0.0881053, curvature_1_m: -29.8027, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 80.0, speed_m_s: 0.0793986, curvature_1_m: -58.7815, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 90.0, speed_m_s: 0.07874, curvature_1_m: -65.284, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0777314, curvature_1_m: -70.6097, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 110.0, speed_m_s: 0.0758382, curvature_1_m: -74.3551, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 120.0, speed_m_s: 0.0721891, curvature_1_m: -76.5375, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 130.0, speed_m_s: 0.0664956, curvature_1_m: -75.8554, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 140.0, speed_m_s: 0.0603543, curvature_1_m: -76.7311, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0549242, curvature_1_m: -81.4809, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 160.0, speed_m_s: 0.0494485, curvature_1_m: -86.777, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 170.0, speed_m_s: 0.0445859, curvature_1_m: -91.4856, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 180.0, speed_m_s: 0.0399763, curvature_1_m: -96.0205, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 190.0, speed_m_s: 0.0353426, curvature_1_m: -100.645, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0302828, curvature_1_m: -105.433, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 210.0, speed_m_s: 0.0286734, curvature_1_m: -106.152, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 220.0, speed_m_s: 0.0282569, curvature_1_m: -104.631, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 230.0, speed_m_s: 0.0276749, curvature_1_m: -102.778, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 240.0, speed_m_s: 0.0269257, curvature_1_m: -100.579, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0252407, curvature_1_m: -101.714, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0295192, curvature_1_m: 102.107, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -240.0, speed_m_s: 0.0309369, curvature_1_m: 100.936, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -230.0, speed_m_s: 0.0310895, curvature_1_m: 104.087, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -220.0, speed_m_s: 0.0313716, curvature_1_m: 105.859, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -210.0, speed_m_s: 0.0316171, curvature_1_m: 106.939, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0341999, curvature_1_m: 105.122, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -190.0, speed_m_s: 0.0388669, curvature_1_m: 101.43, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -180.0, speed_m_s: 0.0436576, curvature_1_m: 96.1189, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -170.0, speed_m_s: 0.0483665, curvature_1_m: 91.2994, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -160.0, speed_m_s: 0.0533228, curvature_1_m: 86.2852, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0590476, curvature_1_m: 80.6076, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -140.0, speed_m_s: 0.0645294, curvature_1_m: 75.7126, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -130.0, speed_m_s: 0.0708412, curvature_1_m: 74.0415, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -120.0, speed_m_s: 0.0765375, curvature_1_m: 75.1725, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -110.0, speed_m_s: 0.0809288, curvature_1_m: 72.735, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0835461, curvature_1_m: 68.6656, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -90.0, speed_m_s: 0.0851905, curvature_1_m: 63.1976, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -80.0, speed_m_s: 0.0866514, curvature_1_m: 56.3536, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -70.0, speed_m_s: 0.0880872, curvature_1_m: 48.8851, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -60.0, speed_m_s: 0.0958838, curvature_1_m: 25.6979, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0994206, curvature_1_m: 18.6185, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -40.0, speed_m_s: 0.102541, curvature_1_m: 11.5516, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -30.0, speed_m_s: 0.103661, curvature_1_m: 8.60526, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -20.0, speed_m_s: 0.104682, curvature_1_m: 5.60422, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -10.0, speed_m_s: 0.10568, curvature_1_m: 2.70143, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.106708, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 10.0, speed_m_s: 0.10568, curvature_1_m: -2.70143, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 20.0, speed_m_s: 0.104682, curvature_1_m: -5.60422, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 30.0, speed_m_s: 0.103661, curvature_1_m: -8.60526, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 40.0, speed_m_s: 0.102541, curvature_1_m: -11.5516, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0994206, curvature_1_m: -18.6185, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 60.0, speed_m_s: 0.0958838, curvature_1_m: -25.6979, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 70.0, speed_m_s: 0.0880872, curvature_1_m: -48.8851, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 80.0, speed_m_s: 0.0866514, curvature_1_m: -56.3536, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 90.0, speed_m_s: 0.0851905, curvature_1_m: -63.1976, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0835461, curvature_1_m: -68.6656, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 110.0, speed_m_s: 0.0809288, curvature_1_m: -72.735, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 120.0, speed_m_s: 0.0765375, curvature_1_m: -75.1725, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 130.0, speed_m_s: 0.0708412, curvature_1_m: -74.0415, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 140.0, speed_m_s: 0.0645294, curvature_1_m: -75.7126, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0590476, curvature_1_m: -80.6076, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 160.0, speed_m_s: 0.0533228, curvature_1_m: -86.2852, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 170.0, speed_m_s: 0.0483665, curvature_1_m: -91.2994, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 180.0, speed_m_s: 0.0436576, curvature_1_m: -96.1189, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 190.0, speed_m_s: 0.0388669, curvature_1_m: -101.43, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0341999, curvature_1_m: -105.122, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 210.0, speed_m_s: 0.0316171, curvature_1_m: -106.939, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 220.0, speed_m_s: 0.0313716, curvature_1_m: -105.859, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 230.0, speed_m_s: 0.0310895, curvature_1_m: -104.087, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 240.0, speed_m_s: 0.0309369, curvature_1_m: -100.936, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0295192, curvature_1_m: -102.107, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0332306, curvature_1_m: 104.032, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -240.0, speed_m_s: 0.0336955, curvature_1_m: 105.857, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -230.0, speed_m_s: 0.0340169, curvature_1_m: 106.619, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -220.0, speed_m_s: 0.0341905, curvature_1_m: 107.396, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -210.0, speed_m_s: 0.0344212, curvature_1_m: 107.47, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0376754, curvature_1_m: 104.869, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -190.0, speed_m_s: 0.0420446, curvature_1_m: 101.713, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -180.0, speed_m_s: 0.0470587, curvature_1_m: 95.7566, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -170.0, speed_m_s: 0.0517386, curvature_1_m: 90.7879, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -160.0, speed_m_s: 0.0568569, curvature_1_m: 85.4954, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0627981, curvature_1_m: 79.5258, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -140.0, speed_m_s: 0.0685736, curvature_1_m: 74.2206, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -130.0, speed_m_s: 0.0748496, curvature_1_m: 71.7462, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -120.0, speed_m_s: 0.0804685, curvature_1_m: 73.1754, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -110.0, speed_m_s: 0.0855723, curvature_1_m: 70.6842, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0891039, curvature_1_m: 66.4385, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -90.0, speed_m_s: 0.0916631, curvature_1_m: 60.5933, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -80.0, speed_m_s: 0.0938194, curvature_1_m: 53.9573, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -70.0, speed_m_s: 0.0962881, curvature_1_m: 46.2404, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -60.0, speed_m_s: 0.0991058, curvature_1_m: 38.2197, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.102712, curvature_1_m: 30.0031, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -40.0, speed_m_s: 0.109179, curvature_1_m: 14.0873, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -30.0, speed_m_s: 0.110971, curvature_1_m: 9.24571, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -20.0, speed_m_s: 0.112197, curvature_1_m: 6.04622, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -10.0, speed_m_s: 0.113353, curvature_1_m: 2.92676, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.114968, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 10.0, speed_m_s: 0.113353, curvature_1_m: -2.92676, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 20.0, speed_m_s: 0.112197, curvature_1_m: -6.04622, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 30.0, speed_m_s: 0.110971, curvature_1_m: -9.24571, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 40.0, speed_m_s: 0.109179, curvature_1_m: -14.0873, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.102712, curvature_1_m: -30.0031, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 60.0, speed_m_s: 0.0991058, curvature_1_m: -38.2197, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 70.0, speed_m_s: 0.0962881, curvature_1_m: -46.2404, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 80.0, speed_m_s: 0.0938194, curvature_1_m: -53.9573, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 90.0, speed_m_s: 0.0916631, curvature_1_m: -60.5933, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0891039, curvature_1_m: -66.4385, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 110.0, speed_m_s: 0.0855723, curvature_1_m: -70.6842, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 120.0, speed_m_s: 0.0804685, curvature_1_m: -73.1754, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 130.0, speed_m_s: 0.0748496, curvature_1_m: -71.7462, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 140.0, speed_m_s: 0.0685736, curvature_1_m: -74.2206, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0627981, curvature_1_m: -79.5258, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 160.0, speed_m_s: 0.0568569, curvature_1_m: -85.4954, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 170.0, speed_m_s: 0.0517386, curvature_1_m: -90.7879, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 180.0, speed_m_s: 0.0470587, curvature_1_m: -95.7566, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 190.0, speed_m_s: 0.0420446, curvature_1_m: -101.713, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0376754, curvature_1_m: -104.869, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 210.0, speed_m_s: 0.0344212, curvature_1_m: -107.47, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 220.0, speed_m_s: 0.0341905, curvature_1_m: -107.396, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 230.0, speed_m_s: 0.0340169, curvature_1_m: -106.619, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 240.0, speed_m_s: 0.0336955, curvature_1_m: -105.857, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0332306, curvature_1_m: -104.032, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0364989, curvature_1_m: 105.609, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -240.0, speed_m_s: 0.0369489, curvature_1_m: 106.107, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -230.0, speed_m_s: 0.0371325, curvature_1_m: 106.663, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -220.0, speed_m_s: 0.0371304, curvature_1_m: 107.173, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -210.0, speed_m_s: 0.0369165, curvature_1_m: 108.074, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0406546, curvature_1_m: 104.721, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -190.0, speed_m_s: 0.044986, curvature_1_m: 101.445, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -180.0, speed_m_s: 0.0500168, curvature_1_m: 95.4184, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -170.0, speed_m_s: 0.0550467, curvature_1_m: 89.7015, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -160.0, speed_m_s: 0.0600483, curvature_1_m: 84.6895, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.065923, curvature_1_m: 78.6118, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -140.0, speed_m_s: 0.0724121, curvature_1_m: 72.4018, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -130.0, speed_m_s: 0.0784181, curvature_1_m: 69.0062, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -120.0, speed_m_s: 0.0840254, curvature_1_m: 70.9672, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -110.0, speed_m_s: 0.0898076, curvature_1_m: 68.1573, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0945119, curvature_1_m: 63.5838, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -90.0, speed_m_s: 0.0979637, curvature_1_m: 57.8816, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -80.0, speed_m_s: 0.101179, curvature_1_m: 51.0084, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -70.0, speed_m_s: 0.104529, curvature_1_m: 43.5034, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -60.0, speed_m_s: 0.108536, curvature_1_m: 35.4583, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.113095, curvature_1_m: 27.6272, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -40.0, speed_m_s: 0.116504, curvature_1_m: 21.0499, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -30.0, speed_m_s: 0.119365, curvature_1_m: 15.2017, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -20.0, speed_m_s: 0.122134, curvature_1_m: 9.76309, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -10.0, speed_m_s: 0.124985, curvature_1_m: 4.68071, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.127443, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 10.0, speed_m_s: 0.124985, curvature_1_m: -4.68071, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 20.0, speed_m_s: 0.122134, curvature_1_m: -9.76309, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 30.0, speed_m_s: 0.119365, curvature_1_m: -15.2017, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 40.0, speed_m_s: 0.116504, curvature_1_m: -21.0499, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.113095, curvature_1_m: -27.6272, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 60.0, speed_m_s: 0.108536, curvature_1_m: -35.4583, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 70.0, speed_m_s: 0.104529, curvature_1_m: -43.5034, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 80.0, speed_m_s: 0.101179, curvature_1_m: -51.0084, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 90.0, speed_m_s: 0.0979637, curvature_1_m: -57.8816, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0945119, curvature_1_m: -63.5838, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 110.0, speed_m_s: 0.0898076, curvature_1_m: -68.1573, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 120.0, speed_m_s: 0.0840254, curvature_1_m: -70.9672, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 130.0, speed_m_s: 0.0784181, curvature_1_m: -69.0062, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 140.0, speed_m_s: 0.0724121, curvature_1_m: -72.4018, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.065923, curvature_1_m: -78.6118, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 160.0, speed_m_s: 0.0600483, curvature_1_m: -84.6895, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 170.0, speed_m_s: 0.0550467, curvature_1_m: -89.7015, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 180.0, speed_m_s: 0.0500168, curvature_1_m: -95.4184, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 190.0, speed_m_s: 0.044986, curvature_1_m: -101.445, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0406546, curvature_1_m: -104.721, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 210.0, speed_m_s: 0.0369165, curvature_1_m: -108.074, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 220.0, speed_m_s: 0.0371304, curvature_1_m: -107.173, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 230.0, speed_m_s: 0.0371325, curvature_1_m: -106.663, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 240.0, speed_m_s: 0.0369489, curvature_1_m: -106.107, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0364989, curvature_1_m: -105.609, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.039727, curvature_1_m: 106.297, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -240.0, speed_m_s: 0.0398977, curvature_1_m: 106.976, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -230.0, speed_m_s: 0.0398368, curvature_1_m: 107.599, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -220.0, speed_m_s: 0.0400007, curvature_1_m: 106.797, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -210.0, speed_m_s: 0.0393588, curvature_1_m: 108.137, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0432497, curvature_1_m: 104.41, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -190.0, speed_m_s: 0.0476513, curvature_1_m: 100.839, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -180.0, speed_m_s: 0.0530058, curvature_1_m: 93.9532, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -170.0, speed_m_s: 0.0581014, curvature_1_m: 88.4598, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -160.0, speed_m_s: 0.0630584, curvature_1_m: 83.213, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0688245, curvature_1_m: 77.2771, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -140.0, speed_m_s: 0.0753667, curvature_1_m: 70.95, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -130.0, speed_m_s: 0.0819547, curvature_1_m: 65.4706, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -120.0, speed_m_s: 0.0874631, curvature_1_m: 67.9623, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -110.0, speed_m_s: 0.0932744, curvature_1_m: 66.1555, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0991255, curvature_1_m: 61.1889, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -90.0, speed_m_s: 0.104047, curvature_1_m: 54.8651, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -80.0, speed_m_s: 0.108301, curvature_1_m: 48.2007, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -70.0, speed_m_s: 0.112844, curvature_1_m: 40.6214, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -60.0, speed_m_s: 0.117992, curvature_1_m: 32.8411, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.122076, curvature_1_m: 26.0883, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -40.0, speed_m_s: 0.125329, curvature_1_m: 20.1276, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -30.0, speed_m_s: 0.128239, curvature_1_m: 14.6195, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -20.0, speed_m_s: 0.13104, curvature_1_m: 9.41481, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -10.0, speed_m_s: 0.133405, curvature_1_m: 4.53902, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.136104, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 10.0, speed_m_s: 0.133405, curvature_1_m: -4.53902, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 20.0, speed_m_s: 0.13104, curvature_1_m: -9.41481, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 30.0, speed_m_s: 0.128239, curvature_1_m: -14.6195, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 40.0, speed_m_s: 0.125329, curvature_1_m: -20.1276, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.122076, curvature_1_m: -26.0883, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 60.0, speed_m_s: 0.117992, curvature_1_m: -32.8411, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 70.0, speed_m_s: 0.112844, curvature_1_m: -40.6214, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 80.0, speed_m_s: 0.108301, curvature_1_m: -48.2007, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 90.0, speed_m_s: 0.104047, curvature_1_m: -54.8651, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0991255, curvature_1_m: -61.1889, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 110.0, speed_m_s: 0.0932744, curvature_1_m: -66.1555, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 120.0, speed_m_s: 0.0874631, curvature_1_m: -67.9623, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 130.0, speed_m_s: 0.0819547, curvature_1_m: -65.4706, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 140.0, speed_m_s: 0.0753667, curvature_1_m: -70.95, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0688245, curvature_1_m: -77.2771, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 160.0, speed_m_s: 0.0630584, curvature_1_m: -83.213, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 170.0, speed_m_s: 0.0581014, curvature_1_m: -88.4598, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 180.0, speed_m_s: 0.0530058, curvature_1_m: -93.9532, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 190.0, speed_m_s: 0.0476513, curvature_1_m: -100.839, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0432497, curvature_1_m: -104.41, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 210.0, speed_m_s: 0.0393588, curvature_1_m: -108.137, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 220.0, speed_m_s: 0.0400007, curvature_1_m: -106.797, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 230.0, speed_m_s: 0.0398368, curvature_1_m: -107.599, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 240.0, speed_m_s: 0.0398977, curvature_1_m: -106.976, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.039727, curvature_1_m: -106.297, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.042843, curvature_1_m: 106.255, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -240.0, speed_m_s: 0.0427271, curvature_1_m: 107.016, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -230.0, speed_m_s: 0.0425253, curvature_1_m: 107.471, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -220.0, speed_m_s: 0.0422228, curvature_1_m: 107.422, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -210.0, speed_m_s: 0.0415912, curvature_1_m: 107.994, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0455075, curvature_1_m: 103.957, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -190.0, speed_m_s: 0.0501158, curvature_1_m: 99.7463, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -180.0, speed_m_s: 0.0547137, curvature_1_m: 94.6285, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -170.0, speed_m_s: 0.0607879, curvature_1_m: 86.8462, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -160.0, speed_m_s: 0.0662192, curvature_1_m: 81.0114, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0718236, curvature_1_m: 75.3189, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -140.0, speed_m_s: 0.0781259, curvature_1_m: 69.1918, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -130.0, speed_m_s: 0.0850652, curvature_1_m: 62.9819, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -120.0, speed_m_s: 0.0908792, curvature_1_m: 64.2796, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -110.0, speed_m_s: 0.0967756, curvature_1_m: 62.3279, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.10353, curvature_1_m: 57.5411, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -90.0, speed_m_s: 0.109712, curvature_1_m: 51.8426, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -80.0, speed_m_s: 0.115767, curvature_1_m: 44.546, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -70.0, speed_m_s: 0.121738, curvature_1_m: 37.1909, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -60.0, speed_m_s: 0.126572, curvature_1_m: 30.6265, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.130109, curvature_1_m: 24.8853, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -40.0, speed_m_s: 0.133614, curvature_1_m: 19.2152, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -30.0, speed_m_s: 0.136546, curvature_1_m: 13.9951, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -20.0, speed_m_s: 0.138917, curvature_1_m: 9.106, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -10.0, speed_m_s: 0.141071, curvature_1_m: 4.36458, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.144872, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 10.0, speed_m_s: 0.141071, curvature_1_m: -4.36458, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 20.0, speed_m_s: 0.138917, curvature_1_m: -9.106, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 30.0, speed_m_s: 0.136546, curvature_1_m: -13.9951, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 40.0, speed_m_s: 0.133614, curvature_1_m: -19.2152, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.130109, curvature_1_m: -24.8853, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 60.0, speed_m_s: 0.126572, curvature_1_m: -30.6265, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 70.0, speed_m_s: 0.121738, curvature_1_m: -37.1909, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 80.0, speed_m_s: 0.115767, curvature_1_m: -44.546, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 90.0, speed_m_s: 0.109712, curvature_1_m: -51.8426, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.10353, curvature_1_m: -57.5411, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 110.0, speed_m_s: 0.0967756, curvature_1_m: -62.3279, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 120.0, speed_m_s: 0.0908792, curvature_1_m: -64.2796, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 130.0, speed_m_s: 0.0850652, curvature_1_m: -62.9819, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 140.0, speed_m_s: 0.0781259, curvature_1_m: -69.1918, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0718236, curvature_1_m: -75.3189, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 160.0, speed_m_s: 0.0662192, curvature_1_m: -81.0114, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 170.0, speed_m_s: 0.0607879, curvature_1_m: -86.8462, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 180.0, speed_m_s: 0.0547137, curvature_1_m: -94.6285, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 190.0, speed_m_s: 0.0501158, curvature_1_m: -99.7463, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0455075, curvature_1_m: -103.957, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 210.0, speed_m_s: 0.0415912, curvature_1_m: -107.994, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 220.0, speed_m_s: 0.0422228, curvature_1_m: -107.422, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 230.0, speed_m_s: 0.0425253, curvature_1_m: -107.471, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 240.0, speed_m_s: 0.0427271, curvature_1_m: -107.016, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.042843, curvature_1_m: -106.255, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0456228, curvature_1_m: 106.395, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -240.0, speed_m_s: 0.0453496, curvature_1_m: 106.879, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -230.0, speed_m_s: 0.0449204, curvature_1_m: 107.436, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -220.0, speed_m_s: 0.0445399, curvature_1_m: 106.958, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -210.0, speed_m_s: 0.0436846, curvature_1_m: 107.578, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.047367, curvature_1_m: 103.388, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -190.0, speed_m_s: 0.0521832, curvature_1_m: 98.6272, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -180.0, speed_m_s: 0.0569657, curvature_1_m: 92.9826, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -170.0, speed_m_s: 0.0620546, curvature_1_m: 87.1599, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -160.0, speed_m_s: 0.0681226, curvature_1_m: 80.0801, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0747393, curvature_1_m: 73.0201, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -140.0, speed_m_s: 0.0815488, curvature_1_m: 66.3447, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -130.0, speed_m_s: 0.0886515, curvature_1_m: 60.0544, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -120.0, speed_m_s: 0.0942, curvature_1_m: 60.4882, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -110.0, speed_m_s: 0.100002, curvature_1_m: 58.8993, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.107278, curvature_1_m: 53.8565, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -90.0, speed_m_s: 0.1154, curvature_1_m: 47.9211, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -80.0, speed_m_s: 0.122974, curvature_1_m: 40.9801, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -70.0, speed_m_s: 0.129504, curvature_1_m: 34.4715, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -60.0, speed_m_s: 0.133694, curvature_1_m: 29.077, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.137534, curvature_1_m: 23.612, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -40.0, speed_m_s: 0.140915, curvature_1_m: 18.4267, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -30.0, speed_m_s: 0.143752, curvature_1_m: 13.4719, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -20.0, speed_m_s: 0.145939, curvature_1_m: 8.73619, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -10.0, speed_m_s: 0.14818, curvature_1_m: 4.19453, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.153266, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 10.0, speed_m_s: 0.14818, curvature_1_m: -4.19453, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 20.0, speed_m_s: 0.145939, curvature_1_m: -8.73619, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 30.0, speed_m_s: 0.143752, curvature_1_m: -13.4719, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 40.0, speed_m_s: 0.140915, curvature_1_m: -18.4267, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.137534, curvature_1_m: -23.612, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 60.0, speed_m_s: 0.133694, curvature_1_m: -29.077, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 70.0, speed_m_s: 0.129504, curvature_1_m: -34.4715, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 80.0, speed_m_s: 0.122974, curvature_1_m: -40.9801, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 90.0, speed_m_s: 0.1154, curvature_1_m: -47.9211, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.107278, curvature_1_m: -53.8565, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 110.0, speed_m_s: 0.100002, curvature_1_m: -58.8993, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 120.0, speed_m_s: 0.0942, curvature_1_m: -60.4882, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 130.0, speed_m_s: 0.0886515, curvature_1_m: -60.0544, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 140.0, speed_m_s: 0.0815488, curvature_1_m: -66.3447, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0747393, curvature_1_m: -73.0201, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 160.0, speed_m_s: 0.0681226, curvature_1_m: -80.0801, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 170.0, speed_m_s: 0.0620546, curvature_1_m: -87.1599, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 180.0, speed_m_s: 0.0569657, curvature_1_m: -92.9826, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 190.0, speed_m_s: 0.0521832, curvature_1_m: -98.6272, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.047367, curvature_1_m: -103.388, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 210.0, speed_m_s: 0.0436846, curvature_1_m: -107.578, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 220.0, speed_m_s: 0.0445399, curvature_1_m: -106.958, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 230.0, speed_m_s: 0.0449204, curvature_1_m: -107.436, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 240.0, speed_m_s: 0.0453496, curvature_1_m: -106.879, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0456228, curvature_1_m: -106.395, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0481977, curvature_1_m: 106.366, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -240.0, speed_m_s: 0.0477125, curvature_1_m: 106.892, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -230.0, speed_m_s: 0.0472361, curvature_1_m: 106.772, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -220.0, speed_m_s: 0.046499, curvature_1_m: 106.833, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -210.0, speed_m_s: 0.0457747, curvature_1_m: 106.541, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0489137, curvature_1_m: 102.752, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -190.0, speed_m_s: 0.0544108, curvature_1_m: 96.8212, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -180.0, speed_m_s: 0.0591561, curvature_1_m: 91.1643, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -170.0, speed_m_s: 0.0641232, curvature_1_m: 85.2646, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -160.0, speed_m_s: 0.0697535, curvature_1_m: 78.8167, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0762053, curvature_1_m: 71.8141, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -140.0, speed_m_s: 0.0836694, curvature_1_m: 64.3268, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -130.0, speed_m_s: 0.0910123, curvature_1_m: 57.796, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -120.0, speed_m_s: 0.097643, curvature_1_m: 56.2604, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -110.0, speed_m_s: 0.103082, curvature_1_m: 55.5846, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.111329, curvature_1_m: 49.7333, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -90.0, speed_m_s: 0.120613, curvature_1_m: 43.7389, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -80.0, speed_m_s: 0.129422, curvature_1_m: 37.4504, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -70.0, speed_m_s: 0.135314, curvature_1_m: 32.2505, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -60.0, speed_m_s: 0.140097, curvature_1_m: 27.2914, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.144149, curvature_1_m: 22.2523, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -40.0, speed_m_s: 0.147636, curvature_1_m: 17.4269, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -30.0, speed_m_s: 0.150178, curvature_1_m: 12.8517, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -20.0, speed_m_s: 0.152293, curvature_1_m: 8.27149, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -10.0, speed_m_s: 0.154795, curvature_1_m: 4.00107, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.158109, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 10.0, speed_m_s: 0.154795, curvature_1_m: -4.00107, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 20.0, speed_m_s: 0.152293, curvature_1_m: -8.27149, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 30.0, speed_m_s: 0.150178, curvature_1_m: -12.8517, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 40.0, speed_m_s: 0.147636, curvature_1_m: -17.4269, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.144149, curvature_1_m: -22.2523, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 60.0, speed_m_s: 0.140097, curvature_1_m: -27.2914, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 70.0, speed_m_s: 0.135314, curvature_1_m: -32.2505, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 80.0, speed_m_s: 0.129422, curvature_1_m: -37.4504, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 90.0, speed_m_s: 0.120613, curvature_1_m: -43.7389, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.111329, curvature_1_m: -49.7333, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 110.0, speed_m_s: 0.103082, curvature_1_m: -55.5846, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 120.0, speed_m_s: 0.097643, curvature_1_m: -56.2604, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 130.0, speed_m_s: 0.0910123, curvature_1_m: -57.796, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 140.0, speed_m_s: 0.0836694, curvature_1_m: -64.3268, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0762053, curvature_1_m: -71.8141, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 160.0, speed_m_s: 0.0697535, curvature_1_m: -78.8167, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 170.0, speed_m_s: 0.0641232, curvature_1_m: -85.2646, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 180.0, speed_m_s: 0.0591561, curvature_1_m: -91.1643, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 190.0, speed_m_s: 0.0544108, curvature_1_m: -96.8212, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0489137, curvature_1_m: -102.752, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 210.0, speed_m_s: 0.0457747, curvature_1_m: -106.541, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 220.0, speed_m_s: 0.046499, curvature_1_m: -106.833, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 230.0, speed_m_s: 0.0472331, curvature_1_m: -106.788, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 240.0, speed_m_s: 0.0477095, curvature_1_m: -106.895, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0481928, curvature_1_m: -106.37, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 6.03753, speed_m_s: 0.00133775}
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
    - [141.34962367471246, 141.18458453488122, 141.18458453488122, 137.04157117308839, 124.18571058761101, 103.75135237017517,
      90.96953267408449, 72.64591820377123, 41.86767675697438, 41.86767675697438, 41.86767675697438, 41.86767675697438, 41.86767675697438,
      41.86767675697438, 41.86767675697438, 41.86767675697438, 41.86767675697438, 41.86767675697438, 41.86767675697438, 37.04292209825355,
      37.04292209825355, 37.04292209825355, 30.359478658259754, 6.262828494165603, 6.262828494165603, 5.968558980384842e-13,
      -6.262828494166499, -6.262828494166499, -30.3594786582607, -37.04292209824732, -37.04292209824732, -37.04292209824732,
      -41.86767675593029, -41.86767675593029, -41.86767675593029, -41.86767675593029, -41.86767675593029, -41.86767675593029,
      -41.86767675593029, -41.86767675593029, -41.86767675593029, -41.86767675593029, -41.86767675593029, -72.6459182031639,
      -90.96953267404234, -103.75135237044151, -124.18571058802826, -137.0415711736704, -141.1845845356117, -141.1845845356117,
      -141.34962367562457]
    - [126.8579696177234, 114.0675734238161, 114.01493260278747, 114.01493260278747, 109.7699721524138, 78.3013932722079,
      51.59037372045606, 46.588857397607846, 46.588857397607846, 46.588857397607846, 46.588857397607846, 46.588857397607846,
      46.588857397607846, 46.588857397607846, 46.588857397607846, 46.588857397607846, 46.588857397607846, 44.64314490803795,
      44.25573638238519, 37.758525398819835, 36.04743990292983, 36.04743990292983, 33.68911703521861, 26.025069958339003,
      16.68636998299354, 8.526512829121202e-13, -16.686369983007623, -26.02506995836859, -33.68911703521566, -36.04743990290403,
      -36.04743990290403, -37.758525398915666, -44.25573638208324, -44.64314490796977, -46.588857397396765, -46.588857397396765,
      -46.588857397396765, -46.588857397396765, -46.588857397396765, -46.588857397396765, -46.588857397396765, -46.588857397396765,
      -46.588857397396765, -46.588857397396765, -51.59037372040174, -78.30139327221285, -109.76997215250152, -114.01493260298487,
      -114.01493260298487, -114.06757342426387, -126.85796961852355]
    - [112.20123887353532, 92.47109522642393, 85.65719926423382, 85.65719926423382, 81.68541833646121, 58.44467395610191,
      54.53041158045896, 54.53041158045896, 54.53041158045896, 54.53041158045896, 54.53041158045896, 54.53041158045896, 54.53041158045896,
      54.53041158045896, 54.53041158045896, 54.53041158045896, 54.53041158045896, 44.2471044085359, 40.084852947914236, 34.60069882961899,
      33.32848373243539, 33.32848373243539, 32.1890414217694, 27.9610993734928, 17.54127390351553, -2.5153212845907547e-12,
      -17.54127390350537, -27.96109937346138, -32.18904142172889, -33.32848373250462, -33.32848373250462, -34.600698829527744,
      -40.08485294750305, -44.24710440902804, -54.53041158054042, -54.53041158054042, -54.53041158054042, -54.53041158054042,
      -54.53041158054042, -54.53041158054042, -54.53041158054042, -54.53041158054042, -54.53041158054042, -54.53041158054042,
      -54.53041158054042, -58.444673956084145, -81.6854183364335, -85.65719926414135, -85.65719926414135, -92.4710952263898,
      -112.20123887403508]
    - [85.17975905987657, 77.99113503612729, 68.62410667471286, 67.15247002268497, 67.15247002268497, 67.15247002268497, 67.15247002268497,
      67.15247002268497, 67.15247002268497, 67.15247002268497, 67.15247002268497, 67.15247002268497, 67.15247002268497, 67.15247002268497,
      67.15247002268497, 67.15247002268497, 54.28887371213676, 39.695218445837014, 30.40131313978131, 29.15800355568986, 29.15800355568986,
      25.933233450518593, 23.442812761098132, 18.458671537015306, 9.47133738606945, -1.8545165403338615e-12, -9.471337386057414,
      -18.458671537072085, -23.442812761150712, -25.93323345052992, -29.158003555549897, -29.158003555549897, -30.40131314027311,
      -39.69521844536241, -54.28887370913238, -67.15247002271548, -67.15247002271548, -67.15247002271548, -67.15247002271548,
      -67.15247002271548, -67.15247002271548, -67.15247002271548, -67.15247002271548, -67.15247002271548, -67.15247002271548,
      -67.15247002271548, -67.15247002271548, -67.15247002271548, -68.62410667410705, -77.99113503538834, -85.179759059632]
    - [74.76067573540385, 74.76067573540385, 74.76067573540385, 74.76067573540385, 74.76067573540385, 74.76067573540385, 74.76067573540385,
      74.76067573540385, 74.76067573540385, 74.76067573540385, 74.76067573540385, 74.76067573540385, 74.76067573540385, 74.76067573540385,
      74.76067573540385, 74.76067573540385, 47.99822995541805, 33.02735019926698, 31.28836115414487, 23.8408692091429, 22.620128179964688,
      20.83668137113773, 17.00781576153765, 12.0093560023186, 5.945767982190336, 1.5589307622576598e-11, -5.945767982225384,
      -12.009356002276881, -17.007815761264908, -20.836681371238853, -22.620128179963032, -23.84086920936602, -31.288361156924246,
      -33.02735019797304, -47.99822994787008, -74.76067573503755, -74.76067573503755, -74.76067573503755, -74.76067573503755,
      -74.76067573503755, -74.76067573503755, -74.76067573503755, -74.76067573503755, -74.76067573503755, -74.76067573503755,
      -74.76067573503755, -74.76067573503755, -74.76067573503755, -74.76067573503755, -74.76067573503755, -74.76067573503755]
    - [83.2896874722185, 83.2896874722185, 83.2896874722185, 83.2896874722185, 83.2896874722185, 83.2896874722185, 83.2896874722185,
      83.2896874722185, 83.2896874722185, 83.2896874722185, 83.2896874722185, 78.2673546371353, 78.2673546371353, 78.2673546371353,
      78.2673546371353, 78.2673546371353, 44.85551044204418, 29.276218023482585, 29.276218023482585, 29.276218023482585, 16.27998239015301,
      14.966774185050433, 11.197157922665987, 6.918605280284595, 3.9325343330426286, -9.993783578465809e-12, -3.932534333047464,
      -6.918605280198314, -11.19715792332508, -14.966774185348704, -16.279982389387783, -29.276218023454135, -29.276218023454135,
      -29.276218023454135, -44.85551043374195, -78.26735463695854, -78.26735463695854, -78.26735463695854, -78.26735463695854,
      -78.26735463695854, -83.28968747553694, -83.28968747553694, -83.28968747553694, -83.28968747553694, -83.28968747553694,
      -83.28968747553694, -83.28968747553694, -83.28968747553694, -83.28968747553694, -83.28968747553694, -83.28968747553694]
    - [91.70344905567794, 91.70344905567794, 91.70344905567794, 91.70344905567794, 91.70344905567794, 91.70344905567794, 91.70344905567794,
      91.70344905567794, 91.70344905567794, 89.19199761687834, 84.01942917096427, 78.18271845495693, 78.18271845495693, 78.18271845495693,
      78.18271845495693, 78.18271845495693, 51.303344652893976, 26.041503125629326, 26.041503125629326, 26.041503125629326,
      13.647043860086633, 8.734064926666406, 7.9853126830303935, 5.332945156099953, 2.709813971623518, -1.3438494761430775e-10,
      -2.7098139713377165, -5.332945156394679, -7.98531268212443, -8.734064923872403, -13.64704386314228, -26.04150312608953,
      -26.04150312608953, -26.04150312608953, -51.303344648562316, -78.18271845415236, -78.18271845415236, -78.18271845415236,
      -78.18271845415236, -78.18271845415236, -84.01942917776611, -89.1919976158766, -91.70344904255475, -91.70344904255475,
      -91.70344904255475, -91.70344904255475, -91.70344904255475, -91.70344904255475, -91.70344904255475, -91.70344904255475,
      -91.70344904255475]
    - [99.01099334090902, 99.01099334090902, 99.01099334090902, 99.01099334090902, 99.01099334090902, 99.01099334090902, 99.01099334090902,
      99.01099334090902, 93.79560967121189, 88.41095152237085, 86.12457222604135, 78.37956559346514, 78.16663598017391, 78.16663598017391,
      78.16663598017391, 77.44762927532099, 71.75432382914057, 38.30883157194178, 20.666824263019507, 20.666824263019507,
      20.058183704489394, 5.181085336769613, 3.034908571782367, 3.034908571782367, 1.901441028282946, 3.8988900996628217e-10,
      -1.9014410287005745, -3.0349085722962172, -3.0349085722962172, -5.181085345608352, -20.05818371411398, -20.666824261753575,
      -20.666824261753575, -38.3088315718004, -71.75432382929134, -77.44762927577735, -78.16663598066822, -78.16663598066822,
      -78.16663598066822, -78.37956559192965, -86.12457224378055, -88.41095144748758, -93.79560978165414, -99.0109932675769,
      -99.0109932675769, -99.0109932675769, -99.0109932675769, -99.0109932675769, -99.0109932675769, -99.0109932675769, -99.0109932675769]
    - [101.82641206873635, 101.82641206873635, 101.82641206873635, 101.82641206873635, 101.82641206873635, 101.82641206873635,
      101.82641206873635, 99.280461172203, 94.32968273595252, 89.54959210624523, 86.43027532366125, 78.25617584229755, 77.51355242086447,
      77.51355242086447, 77.51355242086447, 73.28593839691122, 73.28593839691122, 54.04308476160841, 27.077792122670132, 21.607071402702076,
      16.6134836448552, 13.871573758312245, 11.307584238002754, 5.5525346598949525, 0.7168230346236726, 4.0115111232807976e-10,
      -0.7168230370069182, -5.552534655015826, -11.307584230432703, -13.871573753063537, -16.61348365211135, -21.607071398072314,
      -27.077792125314524, -54.04308476337942, -73.28593839651515, -73.28593839651515, -77.5135524211646, -77.5135524211646,
      -77.5135524211646, -78.25617583786195, -86.43027530740306, -89.54959215482302, -94.3296828805934, -99.28046065249191,
      -101.8264126718057, -101.8264126718057, -101.8264126718057, -101.8264126718057, -101.8264126718057, -101.8264126718057,
      -101.8264126718057]
    - [103.62525418763191, 103.62525418763191, 103.62525418763191, 103.62525418763191, 103.62525418763191, 103.62525418763191,
      103.62525418763191, 100.13583857766525, 94.71731957806252, 89.9710637311067, 85.42552908505803, 78.05016734003567, 75.9915201110407,
      75.9915201110407, 75.9915201110407, 71.75642072674982, 67.56517559521693, 64.02899156921023, 41.491141074390306, 18.724312896358136,
      16.14976671500405, 15.822493121557272, 7.187692347327307, 3.5091620661737934, 2.2125087156015653, -1.4369874179465114e-09,
      -2.2125087125539267, -3.5091620605565836, -7.187692424914438, -15.822493100542466, -16.149766719361857, -18.724312895007316,
      -41.49114107285209, -64.02899156990823, -67.56517559463992, -71.75642072770098, -75.99152011228006, -75.99152011228006,
      -75.99152011228006, -78.0501673316057, -85.42552913198011, -89.97106369959434, -94.7173191275518, -100.13583919437372,
      -103.62525534082923, -103.62525534082923, -103.62525534082923, -103.62525534082923, -103.62525534082923, -103.62525534082923,
      -103.62525534082923]
    - [105.49386441763905, 105.49386441763905, 105.49386441763905, 105.49386441763905, 105.49386441763905, 105.49386441763905,
      105.49386441763905, 100.71895231531855, 94.12804159178602, 89.81674049938624, 84.31595405926826, 77.26061028141139,
      74.15494832248338, 74.15494832248338, 74.15494832248338, 71.01729786068717, 64.15487366255746, 59.21063445273596, 53.810319166457006,
      35.131499666857934, 21.79459980713922, 9.033193164580567, 7.08180986121652, 6.161637312920121, 2.775114373681106, -1.0733032240750617e-09,
      -2.77511437099637, -6.161637309914958, -7.081809927587578, -9.033193143348441, -21.794599813886805, -35.131499674974904,
      -53.81031916432842, -59.21063445532849, -64.15487365996873, -71.01729786279282, -74.15494831466498, -74.15494831466498,
      -74.15494831466498, -77.26061033331493, -84.3159539429914, -89.8167405259816, -94.12804227278463, -100.71895281135184,
      -105.49385887406638, -105.49385887406638, -105.49385887406638, -105.49385887406638, -105.49385887406638, -105.49385887406638,
      -105.49385887406638]
    - [106.85193318615715, 106.85193318615715, 106.85193318615715, 106.85193318615715, 106.85193318615715, 106.85193318615715,
      105.00559551744864, 100.97640221564555, 93.89138376412552, 88.85962333658803, 83.30278922077015, 75.84718022333539,
      71.32136928231174, 71.32136928231174, 71.32136928231174, 67.3906374097391, 62.16908761531598, 54.35957825982308, 47.3438477607646,
      41.93851983751512, 33.76287260453804, 19.1071506686787, 11.904067318614267, 7.559849586648895, 3.4711895642573722, 6.772467031623819e-10,
      -3.4711895674183353, -7.559849582616529, -11.904067284789328, -19.10715066337596, -33.76287260700201, -41.93851983813171,
      -47.34384776077334, -54.35957825826746, -62.169087612908385, -67.39063741817247, -71.32136928344487, -71.32136928344487,
      -71.32136928344487, -75.84718029355992, -83.30278902428887, -88.8596239778494, -93.8913819781877, -100.9764008141785,
      -105.00560418151697, -106.85195210173124, -106.85195210173124, -106.85195210173124, -106.85195210173124, -106.85195210173124,
      -106.85195210173124]
    - [106.73408159223429, 106.73408159223429, 106.73408159223429, 106.73408159223429, 106.73408159223429, 106.73408159223429,
      104.49141719058139, 100.22954594150886, 91.83126181725567, 87.83913905468614, 82.63789075512494, 74.96099891512968,
      68.6984832486079, 68.6984832486079, 68.6984832486079, 65.48381266780858, 58.423772680226065, 52.405983265868386, 44.351938266683504,
      34.559191314255834, 26.75875563411973, 23.124894968805556, 18.0444427172228, 11.598899847659084, 5.549760262245698,
      4.921218987874454e-10, -5.549760262248114, -11.598899851792616, -18.044442707610038, -23.12489497855794, -26.758755632414406,
      -34.559191312471334, -44.351938270082066, -52.40598325715502, -58.42377270422139, -65.48381263407062, -68.69848325452591,
      -68.69848325452591, -68.69848325452591, -74.96099878079384, -82.6378909797475, -87.8391386981672, -91.83126220871904,
      -100.22955397249373, -104.49140181788607, -106.73403021180795, -106.73403021180795, -106.73403021180795, -106.73403021180795,
      -106.73403021180795, -106.73403021180795]
    - [107.44510125945415, 107.44510125945415, 107.44510125945415, 107.44510125945415, 107.44510125945415, 107.44510125945415,
      103.54059097715923, 99.48219138138901, 92.33196579033127, 84.38059000365048, 79.11293873003656, 74.7888417320151, 65.0472664439578,
      65.0472664439578, 65.0472664439578, 61.815827564227675, 55.1417333615568, 48.51489813914794, 40.30388178620888, 32.990615513344146,
      26.495534124615922, 19.61481856608291, 13.4630263314317, 8.667671969398434, 4.08398528409824, -3.5134917197865434e-10,
      -4.083985283288591, -8.667671969498699, -13.46302633506754, -19.614818564174037, -26.495534123902537, -32.9906155138279,
      -40.30388178728353, -48.51489813599231, -55.14173337028785, -61.815827503370684, -65.04726660470811, -65.04726660470811,
      -65.04726660470811, -74.78884101181606, -79.11294038548786, -84.38058696180008, -92.33197079295245, -99.48217247326545,
      -103.54060292969328, -107.44524345398906, -107.44524345398906, -107.44524345398906, -107.44524345398906, -107.44524345398906,
      -107.44524345398906]
    - [107.12267437545512, 107.12267437545512, 107.12267437545512, 107.12267437545512, 107.12267437545512, 107.12267437545512,
      102.81899555391902, 97.80870192846685, 92.2874059415693, 84.87801873520137, 76.74896373192034, 71.81522087666656, 61.08493757310828,
      60.711795430709415, 60.711795430709415, 57.02721838785233, 50.90581498543608, 44.05468729653565, 35.80472363201096,
      30.22113436095873, 24.999668469327233, 19.824466508002182, 14.92800638080864, 9.91164718257614, 4.691608547513404, -3.115019353572279e-11,
      -4.691608547769874, -9.911647181627991, -14.92800637957506, -19.82446650791512, -24.999668469643254, -30.22113436202978,
      -35.80472362818707, -44.05468730465939, -50.90581496869633, -57.027218479966095, -60.71179525366222, -60.71179525366222,
      -61.08493838096055, -71.81521942667267, -76.74896640240371, -84.8780123886109, -92.28742258742469, -97.80868192567436,
      -102.81909747580625, -107.12219024098442, -107.12219024098442, -107.12219024098442, -107.12219024098442, -107.12219024098442,
      -107.12219024098442]
    - [106.96082553717933, 106.96082553717933, 106.96082553717933, 106.96082553717933, 106.96082553717933, 106.96082553717933,
      102.43064396240742, 95.86135654195647, 90.4183024355319, 85.39131158513719, 76.52784639618808, 69.17045563130442, 60.00835115859732,
      58.05435009120172, 58.05435009120172, 54.801439167848486, 47.82956388998508, 41.13073125739232, 34.59655031792395, 29.668320385129448,
      23.868245258620043, 18.237101512463177, 13.075246915158672, 8.204059717816257, 3.8388263138621355, 2.0104096165596275e-10,
      -3.838826314060128, -8.204059718605336, -13.075246916097342, -18.23710151191157, -23.868245261685246, -29.66832037560213,
      -34.596550342380375, -41.13073120302153, -47.82956399775921, -54.80143891388357, -58.05435041096517, -58.05435041096517,
      -60.00834913392617, -69.1704601828842, -76.52783725427312, -85.39133191486422, -90.4182549893901, -95.86143327172454,
      -102.43041122057193, -106.96160862714532, -106.96160862714532, -106.96160862714532, -106.96160862714532, -106.96160862714532,
      -106.96160862714532]
    - [106.76785273791916, 106.76785273791916, 106.76785273791916, 106.76785273791916, 106.76785273791916, 106.76785273791916,
      101.99822050960786, 95.11833823829224, 89.61158725101974, 83.38714745832698, 76.10897478425875, 69.34156613777003, 59.650743709473076,
      56.369711326306756, 56.369711326306756, 53.602690719486404, 45.464438001797205, 39.61292987776204, 33.39791870023821,
      28.689855036213025, 23.21981762524841, 18.149015604107433, 13.436451883357613, 8.57794890265977, 4.109295748307304,
      7.296563353520469e-11, -4.10929574866821, -8.577948901225348, -13.436451888494666, -18.149015587890915, -23.219817671658383,
      -28.689854914617406, -33.397918994658575, -39.61292921356587, -45.46443940201134, -53.602688025149575, -56.36971521377112,
      -56.36971521377112, -59.65071954047559, -69.34162362466267, -76.10885282694468, -83.38741031363233, -89.61099226182732,
      -95.11973102127811, -101.9951121619167, -106.77287196077874, -106.77287196077874, -106.77287196077874, -106.77287196077874,
      -106.77287196077874, -106.77287196077874]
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
    - [7.343461988004304e-05, 5.6872937735972444e-05, 0.00011828775557617445, 0.00016414895088752782, 0.0002796319956850481,
      0.0005281349305076045, 0.0007164365965741243, 0.0006981211595283587, 0.001941828851888823, 0.003107863257687339, 0.005126437725591362,
      0.0060424252565142375, 0.008084922395195614, 0.014331548339048903, 0.017931210331534685, 0.020364510053748605, 0.023183335219293152,
      0.019915455040650065, 0.017007851247851216, 0.015678714009922573, 0.015028375974140723, 0.014080542870881896, 0.01157566836404006,
      0.014423508677439273, 0.013973360034440718, 0.013167347056108537, 0.013973360034440253, 0.01442350867744005, 0.01157566836404067,
      0.014080542870881278, 0.015028375974140896, 0.015678714009922455, 0.01700785124785107, 0.01991545504064834, 0.02318333521929275,
      0.020364510053749132, 0.017931210331534816, 0.014331548339049482, 0.008084922395195244, 0.0060424252565188154, 0.005126437725591597,
      0.0031078632576867003, 0.0019418288518915899, 0.0006981211595191683, 0.0007164365965673422, 0.0005281349305007663, 0.00027963199568639555,
      0.00016414895083068822, 0.00011828775578911142, 5.687293725701759e-05, 7.343461976043247e-05]
    - [-0.00028482872617629704, 0.00021047143566489115, 0.0005839680888897639, 0.00076309124965493, 0.000438002692957698,
      0.000424029961302491, 0.0006938682060432409, 0.0015051637248668912, 0.0035008610589951873, 0.0043201474519394805, 0.00462920471041011,
      0.008473623912670536, 0.013111853671432827, 0.01681406838340349, 0.02017799377908064, 0.023920767954630443, 0.025802202975596898,
      0.022204554136541408, 0.018894387136867277, 0.01671376456225882, 0.015788019916063427, 0.014876718748308298, 0.013513477742651218,
      0.011769745250114694, 0.010934403800358629, 0.0117661780146216, 0.010934403800358927, 0.011769745250114497, 0.013513477742650742,
      0.014876718748307574, 0.015788019916063597, 0.01671376456225998, 0.01889438713686693, 0.022204554136539576, 0.025802202975594067,
      0.023920767954628674, 0.020177993779084698, 0.01681406838339731, 0.013111853671434845, 0.008473623912680708, 0.004629204710431846,
      0.00432014745193402, 0.003500861058822579, 0.0015051637242854917, 0.0006938682052759804, 0.00042402996044170374, 0.0004380026920695518,
      0.000763091249028153, 0.0005839680889234193, 0.00021047143370567128, -0.00028482873951524493]
    - [0.000716244399062314, 0.000597699914740053, 0.0008118735818744092, 0.0010675894843147644, 0.0009717064888724869, 0.0014817515793908373,
      0.0026096743574748615, 0.0044556451619072145, 0.006247696530539543, 0.007072629598792924, 0.008808783519962256, 0.013946483707208397,
      0.01872998765823599, 0.021998917260141998, 0.02549061791990859, 0.02924190650575563, 0.028731191519380774, 0.02307348670361831,
      0.01925552950703468, 0.018260665426905884, 0.01790279569207365, 0.016813375894249645, 0.015535835219037368, 0.013272073796625724,
      0.012499046794009573, 0.013550015113047388, 0.012499046794009696, 0.013272073796625646, 0.015535835219038154, 0.016813375894249683,
      0.017902795692073908, 0.01826066542690514, 0.019255529507032684, 0.023073486703617023, 0.028731191519381825, 0.02924190650575322,
      0.025490617919911054, 0.02199891726013385, 0.01872998765825449, 0.013946483707181073, 0.008808783519996848, 0.007072629598729053,
      0.006247696530614838, 0.004455645162858645, 0.0026096743585071348, 0.0014817515801347242, 0.0009717064897594813, 0.00106758948526536,
      0.0008118735822812603, 0.0005976999165394454, 0.0007162444146675623]
    - [0.0017555306672141068, 0.0012775563051737784, 0.0013457326243353253, 0.0019925913174134204, 0.00317380169244149, 0.004746313325957041,
      0.006801668950969841, 0.008709436613697857, 0.009343550210553213, 0.012111272012234466, 0.017213241029886313, 0.021666285961327907,
      0.025482930527064643, 0.029884893275620987, 0.03404823583884686, 0.036638484119400946, 0.031550754253880535, 0.024234003456551172,
      0.01987703570097431, 0.020810677427854505, 0.021844764571080907, 0.02086270211998663, 0.019749706616991724, 0.01920069480962005,
      0.019148769829969443, 0.01907211011083151, 0.019148769829969745, 0.01920069480961995, 0.019749706616991672, 0.020862702119986583,
      0.0218447645710809, 0.020810677427853013, 0.01987703570097188, 0.024234003456553292, 0.03155075425389079, 0.03663848411941055,
      0.03404823583884227, 0.02988489327562346, 0.02548293052707449, 0.021666285961270366, 0.017213241030023408, 0.012111272012033176,
      0.009343550210090248, 0.008709436612277015, 0.006801668949038005, 0.0047463133255201155, 0.0031738016915087443, 0.0019925913159189275,
      0.0013457326228982736, 0.0012775563029418075, 0.001755530646090187]
    - [0.0023125128542776565, 0.0028774086162715665, 0.003697151860078289, 0.005209922482938827, 0.006807331757344312, 0.00877819482648242,
      0.01065762727301256, 0.01115836229895088, 0.013778254293881983, 0.019503136295499705, 0.02404162853985032, 0.02828422355395311,
      0.032794571386558044, 0.03814987800144061, 0.042103543517851075, 0.0438570065884543, 0.037569609753652936, 0.02867898403951765,
      0.025137861014158137, 0.02482445841874871, 0.025362100060100295, 0.025974007700520687, 0.025523406852532515, 0.025528859820408145,
      0.025228465741520958, 0.02492192288135311, 0.02522846574152137, 0.025528859820408402, 0.025523406852532397, 0.02597400770052063,
      0.025362100060099427, 0.02482445841874979, 0.02513786101416147, 0.02867898403952242, 0.03756960975366749, 0.04385700658846961,
      0.04210354351782387, 0.03814987800147661, 0.03279457138649547, 0.02828422355407275, 0.02404162853973575, 0.019503136295448493,
      0.013778254294593575, 0.01115836230114052, 0.010657627278219442, 0.008778194827357042, 0.00680733175769854, 0.005209922486400858,
      0.0036971518653742706, 0.002877408620703703, 0.0023125128980606047]
    - [0.005443261989119708, 0.00575659004838424, 0.006829152602288013, 0.00853887771940226, 0.01073007372610342, 0.013278543179163674,
      0.014163932203756915, 0.015308406957799073, 0.021097574064761076, 0.026018478693044512, 0.03001081242362963, 0.03500011633548809,
      0.040005854670421594, 0.045737149792228905, 0.049381999024394246, 0.051417594341926935, 0.04839464709167413, 0.03911507820725158,
      0.03587805490038391, 0.034072151868259695, 0.030294754820021592, 0.03127120315346592, 0.03262761477909426, 0.03266270876723471,
      0.0325178104501892, 0.03252195003580625, 0.03251781045018946, 0.03266270876723483, 0.03262761477909429, 0.03127120315346567,
      0.030294754820022002, 0.03407215186826764, 0.0358780549003895, 0.03911507820724015, 0.048394647091665015, 0.05141759434194506,
      0.049381999024364895, 0.04573714979228307, 0.040005854670314006, 0.03500011633571063, 0.030010812422996632, 0.02601847869437147,
      0.021097574064682576, 0.015308406954939, 0.01416393219410726, 0.0132785431688693, 0.010730073735436468, 0.008538877706901066,
      0.006829152590233891, 0.005756590028696396, 0.005443261889567098]
    - [0.008762116576021335, 0.009547296970723717, 0.010979542662398603, 0.013825434418327183, 0.016665833015056974, 0.017762993834494468,
      0.01825150891402485, 0.021518157118735018, 0.027411463924338478, 0.0313418223486985, 0.03627329664247727, 0.04131869421826076,
      0.0465922489659764, 0.05282099948671454, 0.056657840813118865, 0.05791717047167928, 0.05845438793497028, 0.05402805468434854,
      0.050956849878535423, 0.048547572693187345, 0.04284603857720754, 0.04149330120737975, 0.044728297020776166, 0.04562708299499328,
      0.04536908106775888, 0.04538574488677009, 0.04536908106775897, 0.0456270829949933, 0.04472829702077597, 0.04149330120737936,
      0.042846038577208416, 0.04854757269319087, 0.05095684987852442, 0.05402805468430088, 0.05845438793491052, 0.05791717047172958,
      0.05665784081308199, 0.05282099948674074, 0.04659224896592271, 0.041318694218416586, 0.03627329664228233, 0.03134182234963591,
      0.0274114639185938, 0.021518157111024238, 0.018251508920470637, 0.017762993890396494, 0.016665832974197575, 0.01382543444802172,
      0.010979542712105808, 0.009547297007702767, 0.008762116819650447]
    - [0.014591088874191221, 0.015217006226413345, 0.01709894217355342, 0.019733974215986133, 0.02104977516297088, 0.021641868794788455,
      0.022369319344753825, 0.027967301704965183, 0.03244303803453914, 0.036929817828087304, 0.041896268754668675, 0.047387169586299405,
      0.05260629865028864, 0.059327903080634986, 0.06360498916289352, 0.06461190918904954, 0.06521716474847974, 0.06863228692862315,
      0.07134105468070231, 0.06816671860456994, 0.06446958412057735, 0.06107641708126794, 0.06062971747052649, 0.05947965304642134,
      0.05637655995441724, 0.055317039024326525, 0.05637655995441726, 0.05947965304642093, 0.06062971747052565, 0.06107641708126814,
      0.06446958412058014, 0.0681667186045664, 0.0713410546806718, 0.06863228692857254, 0.06521716474843309, 0.06461190918911486,
      0.06360498916277545, 0.0593279030808168, 0.052606298650133526, 0.04738716958635677, 0.04189626875440776, 0.036929817827668424,
      0.03244303804045062, 0.027967301735991407, 0.02236931932915018, 0.021641868700195487, 0.021049775049365893, 0.01973397424308824,
      0.01709894197390711, 0.015217006170803318, 0.014591088220905882]
    - [0.020683655812336076, 0.021255524683485114, 0.022896199379288877, 0.02477346855562136, 0.02495375012595922, 0.025522446870999586,
      0.02667815946335152, 0.03316547744430964, 0.037062152548990736, 0.04226781007827457, 0.046970886498372694, 0.05296011931264451,
      0.05826545838262239, 0.06534065366725356, 0.06975677452082528, 0.07177822053954055, 0.07171594235060644, 0.07702862319852394,
      0.08497538217073376, 0.0852675528562561, 0.08482695696202645, 0.08436160548066744, 0.08244480908956814, 0.07964813803382978,
      0.07426538926736359, 0.07197789704351584, 0.07426538926736403, 0.07964813803382893, 0.08244480908956607, 0.08436160548066815,
      0.08482695696203486, 0.08526755285625548, 0.08497538217069703, 0.07702862319850176, 0.07171594235069259, 0.07177822053948239,
      0.06975677452081834, 0.06534065366744629, 0.05826545838194495, 0.05296011931378253, 0.04697088649761961, 0.04226781008028564,
      0.03706215253712518, 0.03316547736251058, 0.026678159421869928, 0.02552244694675061, 0.02495375071311641, 0.02477346838914652,
      0.02289619950170698, 0.021255525380930434, 0.0206836576451998]
    - [0.02595266352051193, 0.027017086727702574, 0.027812804460744252, 0.028233193483987035, 0.028919166984495842, 0.02887454903259238,
      0.031097223056998323, 0.03754005537649194, 0.041791438245282295, 0.046753042716733445, 0.05199963628434675, 0.057921951595553245,
      0.06344555632183888, 0.07073434224484174, 0.07548134474616325, 0.07853117322964825, 0.07869321525323106, 0.08002145978604415,
      0.08666995443489638, 0.09157816627724262, 0.0942567448704872, 0.09710181238859936, 0.0968039794148147, 0.09712377907154067,
      0.09663463406518874, 0.09659836944374947, 0.09663463406518945, 0.09712377907154067, 0.0968039794148135, 0.09710181238859934,
      0.09425674487048968, 0.0915781662772421, 0.08666995443488563, 0.08002145978598879, 0.07869321525331816, 0.07853117322945818,
      0.07548134474660088, 0.07073434224409515, 0.06344555632293558, 0.05792195159558064, 0.05199963628041446, 0.04675304272129426,
      0.041791438259681166, 0.037540055382909866, 0.031097223301546607, 0.028874549113577112, 0.02891916556198386, 0.028233192296617506,
      0.027812805688930898, 0.02701708634263491, 0.025952658524489802]
    - [0.030796246633476132, 0.031586881284553364, 0.03198935908049822, 0.03203757195637613, 0.03227779063653578, 0.032107336914863095,
      0.03596225639967858, 0.041154317151164084, 0.04622056575288111, 0.0507937880672886, 0.056571301711888906, 0.06251647977093347,
      0.06836266204594105, 0.07541809472136113, 0.08066627322583803, 0.08451299800984635, 0.08663470442528715, 0.0873222760307763,
      0.08911722391276247, 0.09436661525873899, 0.09994675391981876, 0.10477113654612705, 0.10581522034888514, 0.1070834334601052,
      0.1088808712686709, 0.11051479950660394, 0.1088808712686703, 0.10708343346010502, 0.10581522034888581, 0.10477113654612692,
      0.09994675391981653, 0.0943666152587391, 0.08911722391283333, 0.08732227603064673, 0.08663470442518141, 0.08451299800984645,
      0.08066627322596101, 0.07541809472040396, 0.06836266204824751, 0.06251647976310946, 0.05657130172800369, 0.05079378805547662,
      0.04622056573107825, 0.041154317119209104, 0.03596225609336401, 0.03210733685759649, 0.03227779229412815, 0.03203757923914581,
      0.03198935182477031, 0.031586870637708146, 0.03079625931246857]
    - [0.034714457062010685, 0.0349102888441334, 0.03494622450127499, 0.03539033823259066, 0.0353592763840536, 0.03509428899465884,
      0.04011624037120904, 0.04433274301002848, 0.049968079579334246, 0.05465936382247624, 0.06045257570376099, 0.0669244348544242,
      0.07327605821079908, 0.07926145448356754, 0.08533771076740754, 0.09051392008354742, 0.09347710555016164, 0.09660213798981424,
      0.09866415416881992, 0.10139623906620147, 0.10657098015978873, 0.11147071819434626, 0.11372069339937632, 0.11612175872502328,
      0.11917907614189398, 0.12137307975615493, 0.11917907614189413, 0.11612175872502371, 0.11372069339937654, 0.11147071819434606,
      0.10657098015979313, 0.10139623906619508, 0.09866415416881781, 0.09660213798971093, 0.09347710555057893, 0.09051392008389796,
      0.08533771076706717, 0.0792614544848227, 0.07327605821467821, 0.06692443484977559, 0.06045257571690269, 0.05465936375784779,
      0.04996807973543594, 0.044332742992069456, 0.04011624089098057, 0.035094289430178525, 0.03535927352296646, 0.03539032658678901,
      0.03494620366318296, 0.03491026960108683, 0.03471442683130298]
    - [0.038307657823008115, 0.03871644009464128, 0.038718483286249945, 0.038913384146800976, 0.03892303385553077, 0.037873641188082424,
      0.04333187668413936, 0.047513025713123894, 0.05361389050140605, 0.05830195428768385, 0.06336954126162704, 0.07027679756321908,
      0.07762260112590433, 0.08330973492698215, 0.08894540134791117, 0.09551333690779981, 0.10020988308568915, 0.1038587806962242,
      0.10781986907748857, 0.11291375009171306, 0.11794008670051391, 0.12102786537824406, 0.1240901519582007, 0.12743269121890755,
      0.13059357702587554, 0.13402243056316057, 0.1305935770258758, 0.12743269121890763, 0.12409015195820046, 0.12102786537824518,
      0.1179400867005131, 0.1129137500917107, 0.10781986907747476, 0.10385878069641613, 0.10020988308536291, 0.09551333690649902,
      0.0889454013475308, 0.08330973492591373, 0.07762260112188009, 0.07027679756233987, 0.06336954125797374, 0.058301954325088313,
      0.05361389052760231, 0.04751302493637976, 0.043331877302836934, 0.037873637294701605, 0.03892303405865317, 0.038913422592286126,
      0.03871851983880738, 0.03871646245486264, 0.03830772813513353]
    - [0.042087694798371544, 0.04217240976193921, 0.04187288352119934, 0.041797183679612146, 0.04164074434768867, 0.04045743949120585,
      0.046200830514270694, 0.050472708748622384, 0.056311347984727464, 0.06238540090628736, 0.06748826591111598, 0.07306293590161324,
      0.08043977116983687, 0.08745241023344272, 0.09266573240303848, 0.09982203156874095, 0.10634272131588221, 0.11158724120450048,
      0.11780396474305886, 0.12382695919744509, 0.12755203974829715, 0.13113252199129852, 0.13439801304635177, 0.13680856776715902,
      0.13884383903990377, 0.14267526478655462, 0.13884383903990433, 0.1368085677671582, 0.13439801304635346, 0.13113252199129663,
      0.12755203974829665, 0.12382695919745516, 0.11780396474310462, 0.11158724120432505, 0.10634272131561201, 0.09982203157219346,
      0.0926657324050431, 0.0874524102336851, 0.08043977116599599, 0.07306293592279657, 0.06748826588611279, 0.062385400921824784,
      0.0563113477553972, 0.05047270974061298, 0.04620083174577564, 0.04045744072160235, 0.04164071252274742, 0.04179709354802235,
      0.04187276079069665, 0.04217237992416143, 0.04208752210410241]
    - [0.045281566465126294, 0.045249152460193884, 0.045030352299995885, 0.04473570899922997, 0.0440882908810171, 0.04291434775271668,
      0.04817516656182944, 0.05311531111440908, 0.05793484782149183, 0.06382895660992331, 0.07056100904183227, 0.07701975535563278,
      0.08440918889337276, 0.09138698259536605, 0.09638660429544946, 0.10342132824590167, 0.11178338159670582, 0.11970098664185372,
      0.1276011492127483, 0.13222512614361337, 0.13572059185899818, 0.13957671954621362, 0.14278318623264666, 0.14489098714729812,
      0.14702560448283875, 0.14995354020193094, 0.14702560448283902, 0.14489098714729737, 0.1427831862326502, 0.139576719546201,
      0.135720591859028, 0.13222512614355011, 0.12760114921274388, 0.11970098664191785, 0.11178338159783059, 0.10342132824053497,
      0.09638660427999703, 0.09138698260789041, 0.08440918888779032, 0.07701975537029652, 0.0705610089875471, 0.06382895675662895,
      0.057934847674936105, 0.053115314141995745, 0.04817515488993846, 0.042914359950347085, 0.04408831013097817, 0.04473597121423754,
      0.0450306794457916, 0.04524941334988017, 0.045282028342869575]
    - [0.04723500751098936, 0.04710340164036613, 0.046807290009226246, 0.04632201057832111, 0.04553269928362878, 0.0448068161570327,
      0.04921754106887343, 0.054750698279086754, 0.059272985473760816, 0.06435122149774272, 0.07152618254769673, 0.0792726074594906,
      0.08705865927414051, 0.09379838168608771, 0.09888884127508882, 0.10574553235238558, 0.11524148527439645, 0.1247744510531723,
      0.1325126649518979, 0.1369257713936549, 0.14104551452057473, 0.14481238368094113, 0.14764222102901506, 0.14982006174462228,
      0.15239849288805096, 0.15465369177380292, 0.1523984928880507, 0.14982006174462353, 0.1476422210290101, 0.14481238368095684,
      0.14104551452054287, 0.13692577139377993, 0.13251266495126318, 0.12477445105376078, 0.11524148527199433, 0.10574553235883336,
      0.09888884130405162, 0.09379838165989693, 0.08705865932279154, 0.07927260737257372, 0.07152618274525885, 0.0643512211408542,
      0.05927298549708352, 0.05475069630691638, 0.04921754367563154, 0.04480684442658433, 0.045532826051360276, 0.04632158153890014,
      0.04680679881277085, 0.04710281501853397, 0.04723429541394644]
    - [0.04820114379963919, 0.04806600593234608, 0.047650886350756164, 0.04729538786900824, 0.046395556340918194, 0.04500833713983831,
      0.04972531058284814, 0.056019021159284116, 0.0603153173455641, 0.06587335070910244, 0.07179633403451831, 0.07916929311933231,
      0.08711318534254094, 0.09486222682748287, 0.10050074579736878, 0.10731835556360642, 0.11689732052009871, 0.127408645191231,
      0.1341065514677786, 0.13906073223310114, 0.14345432586488355, 0.14730280999452874, 0.1500394797889822, 0.1520048904549794,
      0.15456739879266337, 0.1582154181435756, 0.15456739879265755, 0.15200489045500537, 0.15003947978889112, 0.14730280999482137,
      0.14345432586404605, 0.13906073223529816, 0.1341065514625006, 0.1274086452027543, 0.11689732049899995, 0.10731835557557656,
      0.10050074609289217, 0.09486222646362712, 0.08711318591265868, 0.07916929207196449, 0.07179633613484873, 0.06587334614609308,
      0.060315328328993924, 0.05601899112455986, 0.0497254036770389, 0.04500802303545822, 0.0463966331719215, 0.047291932328227405,
      0.04764769855347285, 0.048063373375223116, 0.0481962432335764]
  residuals:
    curvature_1_m: [null, null, null, null, null, -0.2236, 11.84, -7.297, -19.77, -27.22, -23.33, -11.03, -2.106, 1.689, 10.27,
      17.72, 19.68, 7.537, 3.755, -1.544, -0.2085, 1.445, -0.05018, -0.5421, 0.3872, -2.383e-13, -0.3872, 0.5421, 0.05018,
      -1.445, 0.2085, 1.544, -3.755, -7.537, -19.68, -17.72, -10.27, -1.689, 2.106, 11.03, 23.33, 27.22, 19.77, 7.297, -11.84,
      0.2236, null, null, null, null, null, null, -0.8036, 0.637, 3.903, 0.2819, -15.46, -26.56, -30.08, -26.26, -13.67, -3.989,
      -0.377, 2.393, 8.362, 13.95, 15.95, 18.83, -0.826, 4.713, -0.6063, 0.156, 0.05602, 0.06309, 0.09824, 0.2366, 5.579e-13,
      -0.2366, -0.09824, -0.06309, -0.05602, -0.156, 0.6063, -4.713, 0.826, -18.83, -15.95, -13.95, -8.362, -2.393, 0.377,
      3.989, 13.67, 26.26, 30.08, 26.56, 15.46, -0.2819, -3.903, -0.637, 0.8036, null, 0.4861, 13.69, -3.08, -21.67, -29.34,
      -29.27, -25.64, -18.34, -3.788, 0.8145, 1.631, 0.858, 2.416, 7.483, 9.469, 13.07, -6.105, 0.5217, -0.5065, 0.3519, -0.01919,
      -0.02171, -0.000457, -0.1322, -0.1468, -7.696e-13, 0.1468, 0.1322, 0.000457, 0.02171, 0.01919, -0.3519, 0.5065, -0.5217,
      6.105, -13.07, -9.469, -7.483, -2.416, -0.858, -1.631, -0.8145, 3.788, 18.34, 25.64, 29.27, 29.34, 21.67, 3.08, -13.69,
      -0.4861, -8.019, -17.43, -21.57, -23.72, -21.04, -17.01, -7.442, 6.346, 6.282, 3.066, 0.6564, -0.3278, 0.412, 3.807,
      4.484, 11.83, -4.23, 1.08, -1.02, 0.3278, 0.004939, -0.186, -0.02871, 0.1079, -0.01761, -2.505e-12, 0.01761, -0.1079,
      0.02871, 0.186, -0.004939, -0.3278, 1.02, -1.08, 4.23, -11.83, -4.484, -3.807, -0.412, 0.3278, -0.6564, -3.066, -6.282,
      -6.346, 7.442, 17.01, 21.04, 23.72, 21.57, 17.43, 8.019, -17.91, -19.75, -14.31, -11.44, -8.471, 1.082, 10.86, 10.4,
      4.404, 0.8765, 0.1696, -1.402, -0.8588, 1.36, 1.306, 11.48, -1.954, 0.04981, 2.564, -2.447, 0.3078, 0.1301, 0.1062,
      -0.08342, 0.04235, 2.264e-12, -0.04235, 0.08342, -0.1062, -0.1301, -0.3078, 2.447, -2.564, -0.04981, 1.954, -11.48,
      -1.306, -1.36, 0.8588, 1.402, -0.1696, -0.8765, -4.404, -10.4, -10.86, -1.082, 8.471, 11.44, 14.31, 19.75, 17.91, -11.01,
      -7.894, -4.784, -2.503, 2.283, 9.271, 12.41, 4.777, 0.77, -0.2207, 0.04077, -1.503, -0.8056, 0.6349, 0.02878, 10.02,
      -1.792, -0.1956, 0.3363, 2.306, -0.6296, 0.2156, -0.3133, 0.04179, 0.000179, 1.898e-11, -0.000179, -0.04179, 0.3133,
      -0.2156, 0.6296, -2.306, -0.3363, 0.1956, 1.792, -10.02, -0.02878, -0.6349, 0.8056, 1.503, -0.04077, 0.2207, -0.77,
      -4.777, -12.41, -9.271, -2.283, 2.503, 4.784, 7.894, 11.01, -3.191, -1.828, -0.6755, -0.9874, 4.885, 7.81, 5.412, 0.5667,
      -0.2029, -0.4272, 0.5732, -0.7172, -0.1814, 0.7494, -0.2942, 5.561, -3.978, -3.03, 0.4128, 1.247, -2.574, 0.5418, 0.2201,
      0.06314, -0.04103, -3.343e-11, 0.04103, -0.06314, -0.2201, -0.5418, 2.574, -1.247, -0.4128, 3.03, 3.978, -5.561, 0.2942,
      -0.7494, 0.1814, 0.7172, -0.5732, 0.4272, 0.2029, -0.5667, -5.412, -7.81, -4.885, 0.9874, 0.6755, 1.828, 3.191, -0.7832,
      -1.178, -1.961, 0.9369, 3.342, 5.171, 0.7665, -0.5195, 0.1291, -0.05979, 0.3385, -0.5072, -0.1151, 0.609, -0.4439, 0.02824,
      10.29, -0.019, -0.8167, 0.1063, 1.931, -1.684, -0.2989, -0.1085, 0.0919, -8.863e-11, -0.0919, 0.1085, 0.2989, 1.684,
      -1.931, -0.1063, 0.8167, 0.019, -10.29, -0.02824, 0.4439, -0.609, 0.1151, 0.5072, -0.3385, 0.05979, -0.1291, 0.5195,
      -0.7665, -5.171, -3.342, -0.9369, 1.961, 1.178, 0.7832, -0.9781, -1.951, -2.751, 1.228, 2.789, 3.989, -0.4876, 0.1539,
      0.03638, -0.1499, 0.2986, -0.4672, -0.2272, 0.5045, 0.127, -0.7286, 2.695, -8.439, 0.5047, 0.4895, -3.453, 0.4456, 0.6279,
      0.1927, -0.1444, 1.298e-10, 0.1444, -0.1927, -0.6279, -0.4456, 3.453, -0.4895, -0.5047, 8.439, -2.695, 0.7286, -0.127,
      -0.5045, 0.2272, 0.4672, -0.2986, 0.1499, -0.03638, -0.1539, 0.4876, -3.989, -2.789, -1.228, 2.751, 1.951, 0.9781, -1.694,
      -2.829, -0.6302, 1.223, 2.744, 2.316, -0.0157, -0.1003, 0.1014, -0.178, 0.2893, -0.3705, -0.3254, 0.4669, 0.1286, -0.006915,
      -0.3027, 5.318, -4.819, -0.1593, 0.6616, 0.2321, -1.91, -0.283, 0.02618, 3.539e-10, -0.02618, 0.283, 1.91, -0.2321,
      -0.6616, 0.1593, 4.819, -5.318, 0.3027, 0.006915, -0.1286, -0.4669, 0.3254, 0.3705, -0.2893, 0.178, -0.1014, 0.1003,
      0.0157, -2.316, -2.744, -1.223, 0.6302, 2.829, 1.694, -2.884, -4.055, -0.9043, 0.8676, 1.961, 0.5917, -0.002605, -0.03115,
      0.08895, -0.09343, 0.1859, -0.2384, -0.5546, 0.6946, -0.1127, 0.09168, -0.2116, -0.1399, 5.266, -3.104, -0.4934, -0.08172,
      1.114, 0.5, 0.1451, 3.115e-10, -0.1451, -0.5, -1.114, 0.08172, 0.4934, 3.104, -5.266, 0.1399, 0.2116, -0.09168, 0.1127,
      -0.6946, 0.5546, 0.2384, -0.1859, 0.09343, -0.08895, 0.03115, 0.002604, -0.5917, -1.961, -0.8676, 0.9043, 4.055, 2.884,
      -2.246, -0.4207, 0.3405, 1.118, 1.302, -0.2436, 0.03529, -0.221, 0.1053, -0.1017, 0.1113, -0.09143, -0.7115, 0.8578,
      0.01778, 0.1108, 0.1265, -0.2186, -0.1439, 1.88, 4.369, -1.158, -0.8041, -0.6723, -0.2981, 1.39e-10, 0.2981, 0.6723,
      0.8041, 1.158, -4.369, -1.88, 0.1439, 0.2186, -0.1265, -0.1108, -0.01778, -0.8578, 0.7115, 0.09143, -0.1113, 0.1018,
      -0.1053, 0.221, -0.03529, 0.2436, -1.302, -1.118, -0.3405, 0.4208, 2.246, -1.17, -0.6726, -0.1162, 0.3931, 1.497, -0.2432,
      0.1297, 0.2027, -0.03634, -0.06666, 0.1353, -0.1717, -1.087, 1.04, -0.1295, -0.2843, 0.1197, 0.04227, -0.1834, -0.6592,
      -0.4541, 0.877, 0.971, 0.6413, 0.3116, -1.133e-10, -0.3116, -0.6413, -0.971, -0.877, 0.4541, 0.6592, 0.1834, -0.04227,
      -0.1197, 0.2843, 0.1295, -1.04, 1.087, 0.1717, -0.1353, 0.06666, 0.03634, -0.2027, -0.1297, 0.2432, -1.497, -0.3931,
      0.1162, 0.6726, 1.17, -0.7281, -0.04902, 0.5739, -0.2284, 1.399, -0.1779, 0.165, -0.478, 0.1456, 0.1493, -0.08918, 0.1099,
      -1.953, 0.7408, 0.452, 0.01473, -0.06339, 0.01581, 0.2668, 0.2891, 0.08195, -0.4926, -0.6298, -0.4482, -0.2145, -1.379e-10,
      0.2145, 0.4482, 0.6298, 0.4926, -0.08195, -0.2891, -0.2668, -0.01581, 0.06339, -0.01473, -0.452, -0.7408, 1.953, -0.1099,
      0.08918, -0.1493, -0.1456, 0.478, -0.165, 0.1779, -1.399, 0.2285, -0.5739, 0.04905, 0.7282, -1.037, -0.276, 0.1787,
      0.1299, 1.088, -0.1578, -0.1284, 0.5281, -0.3996, 0.1076, -0.2658, 0.625, -1.175, 0.4227, 0.0391, -0.276, 0.2411, -0.1139,
      -0.1033, -0.1632, 0.06667, 0.1585, 0.2702, 0.2221, 0.08786, 5.727e-11, -0.08786, -0.2221, -0.2702, -0.1585, -0.06667,
      0.1632, 0.1033, 0.1139, -0.2411, 0.276, -0.0391, -0.4227, 1.175, -0.625, 0.2658, -0.1076, 0.3996, -0.5281, 0.1284, 0.1578,
      -1.088, -0.1299, -0.1788, 0.276, 1.037, -0.7056, -0.2218, 0.3351, -0.1433, 0.9062, -0.1403, 0.03147, -0.1756, 0.119,
      0.1511, -0.3489, 0.5634, -0.8164, 0.2796, 0.3233, -0.2093, 0.09247, -0.05653, 0.01676, 0.08216, -0.05176, -0.0308, -0.06609,
      -0.05728, -0.03227, 9.486e-12, 0.03227, 0.05728, 0.06609, 0.0308, 0.05176, -0.08216, -0.01676, 0.05653, -0.09247, 0.2093,
      -0.3233, -0.2796, 0.8164, -0.5634, 0.3489, -0.1511, -0.119, 0.1756, -0.03147, 0.1403, -0.9061, 0.1433, -0.335, 0.2218,
      0.7057, -0.4022, 0.1244, 0.003848, 0.06476, 0.2439, -0.01374, -0.04388, 0.05049, -0.05524, 0.07342, -0.1347, 0.2659,
      -0.3437, -0.1352, 0.5897, -0.4451, 0.2839, -0.1629, 0.07991, -0.03079, 0.01211, -0.003378, 0.01473, 0.0004115, 0.003158,
      1.151e-11, -0.003158, -0.0004115, -0.01473, 0.003378, -0.01211, 0.03079, -0.07991, 0.1629, -0.2839, 0.4451, -0.5897,
      0.1352, 0.3437, -0.2659, 0.1346, -0.07339, 0.05518, -0.05038, 0.04374, 0.01333, -0.2396, -0.05974, -0.01539, -0.1221,
      0.4026]
    speed_m_s: [3.942e-06, 6.075e-07, -2.464e-06, 2.78e-06, -4.677e-06, 2.12e-05, -1.064e-05, 8.817e-06, 1.42e-05, -3.512e-05,
      0.000235, -0.0001237, 5.423e-05, 1.272e-05, 5.868e-06, -4.538e-05, 0.0006857, -0.0005078, 4.982e-05, -2.531e-05, 8.137e-06,
      5.471e-05, -0.0004998, 0.0004989, -2.091e-05, 8.581e-06, -2.091e-05, 0.0004989, -0.0004998, 5.471e-05, 8.137e-06, -2.531e-05,
      4.982e-05, -0.0005078, 0.0006857, -4.538e-05, 5.868e-06, 1.272e-05, 5.423e-05, -0.0001237, 0.000235, -3.512e-05, 1.42e-05,
      8.817e-06, -1.064e-05, 2.12e-05, -4.677e-06, 2.78e-06, -2.464e-06, 6.075e-07, 3.942e-06, -2.213e-05, -3.506e-06, 2.952e-05,
      -3.684e-06, -2.332e-06, 1.278e-05, -5.452e-05, -4.443e-05, 0.0004658, -9.802e-05, -0.0002716, 9.276e-05, -5.71e-05,
      1.721e-05, -0.0001027, 3.331e-05, 0.002305, -0.002316, 0.0006315, -8.089e-05, 4.135e-05, -2.297e-05, 5.738e-05, -4.781e-05,
      -0.0004417, 0.00266, -0.0004417, -4.781e-05, 5.738e-05, -2.297e-05, 4.135e-05, -8.089e-05, 0.0006315, -0.002316, 0.002305,
      3.331e-05, -0.0001027, 1.721e-05, -5.71e-05, 9.276e-05, -0.0002716, -9.802e-05, 0.0004658, -4.443e-05, -5.452e-05, 1.278e-05,
      -2.332e-06, -3.684e-06, 2.952e-05, -3.506e-06, -2.213e-05, 4.863e-05, 4.99e-06, -8.886e-06, -3.026e-05, -1.074e-05,
      -5.079e-05, 4.517e-05, 0.0002964, -0.0009885, 5.023e-05, 8.402e-05, -1.949e-05, -1.787e-05, 1.746e-05, -1.588e-05, 0.001325,
      -0.002549, 5.009e-05, -0.0005429, 0.0001911, -6.099e-05, -1.948e-05, -5.658e-05, 1.451e-05, 3.343e-05, -5.07e-05, 3.343e-05,
      1.451e-05, -5.658e-05, -1.948e-05, -6.099e-05, 0.0001911, -0.0005429, 5.009e-05, -0.002549, 0.001325, -1.588e-05, 1.746e-05,
      -1.787e-05, -1.949e-05, 8.402e-05, 5.023e-05, -0.0009885, 0.0002964, 4.517e-05, -5.079e-05, -1.074e-05, -3.026e-05,
      -8.886e-06, 4.99e-06, 4.863e-05, -4.089e-05, -2.662e-05, -3.263e-05, 4.019e-05, 4.149e-05, 4.205e-05, 5.379e-05, -0.0007072,
      -1.492e-05, 4.5e-05, -5.138e-05, 2.797e-05, -1.97e-05, 4.67e-05, -4.937e-05, 0.002093, -0.0009804, 0.001125, -0.001246,
      6.233e-05, 7.685e-05, 2.783e-05, 6.966e-05, 1.558e-05, 5.571e-05, 5.471e-05, 5.571e-05, 1.558e-05, 6.966e-05, 2.783e-05,
      7.685e-05, 6.233e-05, -0.001246, 0.001125, -0.0009804, 0.002093, -4.937e-05, 4.67e-05, -1.97e-05, 2.797e-05, -5.138e-05,
      4.5e-05, -1.492e-05, -0.0007072, 5.379e-05, 4.205e-05, 4.149e-05, 4.019e-05, -3.263e-05, -2.662e-05, -4.089e-05, 8.263e-06,
      1.914e-05, 8.163e-05, -1.215e-05, -8.789e-05, 3.102e-07, -3.884e-05, -4.82e-05, 0.0001527, -2.027e-05, -1.141e-05, 1.728e-05,
      -6.11e-05, 6.565e-05, -0.0001095, 0.001506, -0.000103, -0.0008854, 0.002676, -0.00198, -3.914e-05, 2.705e-05, -9.58e-05,
      4.369e-05, -6.041e-05, -5.001e-05, -6.041e-05, 4.369e-05, -9.58e-05, 2.705e-05, -3.914e-05, -0.00198, 0.002676, -0.0008854,
      -0.000103, 0.001506, -0.0001095, 6.565e-05, -6.11e-05, 1.728e-05, -1.141e-05, -2.027e-05, 0.0001527, -4.82e-05, -3.884e-05,
      3.102e-07, -8.789e-05, -1.215e-05, 8.163e-05, 1.914e-05, 8.263e-06, 2.792e-05, -1.753e-06, -7.857e-05, -6.151e-05, 8.809e-05,
      7.282e-05, -0.0004447, 0.0003002, -3.986e-05, -2.088e-05, -1.408e-05, 5.404e-05, -5.582e-05, 8.636e-05, -9.623e-05,
      0.0003813, 0.0002593, -0.004212, 7.701e-05, 0.00406, -0.001397, 7.778e-05, 2.409e-05, -0.000105, -2.69e-05, -2.362e-05,
      -2.69e-05, -0.000105, 2.409e-05, 7.778e-05, -0.001397, 0.00406, 7.701e-05, -0.004212, 0.0002593, 0.0003813, -9.623e-05,
      8.636e-05, -5.582e-05, 5.404e-05, -1.408e-05, -2.088e-05, -3.986e-05, 0.0003002, -0.0004447, 7.282e-05, 8.809e-05, -6.151e-05,
      -7.857e-05, -1.753e-06, 2.792e-05, -4.111e-05, -3.892e-05, 3.558e-05, 0.0001789, -6.953e-05, 1.177e-06, -4.835e-05,
      6.658e-05, -6.886e-05, 6.429e-05, -2.207e-05, -2.327e-06, -3.329e-05, 4.321e-05, -1.003e-05, -9.151e-05, 0.007852, -0.008659,
      -0.005047, 2.423e-05, -0.003761, -9.902e-05, 0.0003678, 0.0007154, 0.001653, 0.001978, 0.001653, 0.0007154, 0.0003678,
      -9.902e-05, -0.003761, 2.423e-05, -0.005047, -0.008659, 0.007852, -9.151e-05, -1.003e-05, 4.321e-05, -3.329e-05, -2.327e-06,
      -2.207e-05, 6.429e-05, -6.886e-05, 6.658e-05, -4.835e-05, 1.177e-06, -6.953e-05, 0.0001789, 3.558e-05, -3.892e-05, -4.111e-05,
      2.896e-05, 1.221e-05, -4.056e-06, -7.694e-05, 9.478e-05, -0.0002576, 9.534e-05, -4.054e-05, 3.604e-05, -5.369e-05, 4.701e-05,
      -2.182e-05, -8.344e-06, 2.322e-05, 5.826e-06, 2.914e-05, -0.001406, 0.005661, 0.004849, -0.005193, 0.0001709, -0.008156,
      -0.006137, -0.003882, -0.001094, -3.096e-05, -0.001094, -0.003882, -0.006137, -0.008156, 0.0001709, -0.005193, 0.004849,
      0.005661, -0.001406, 2.914e-05, 5.826e-06, 2.322e-05, -8.344e-06, -2.182e-05, 4.701e-05, -5.369e-05, 3.604e-05, -4.054e-05,
      9.534e-05, -0.0002576, 9.478e-05, -7.694e-05, -4.056e-06, 1.221e-05, 2.896e-05, 2.27e-06, -2.59e-05, 0.0001443, -6.326e-05,
      8.191e-05, -0.0005955, 0.0002107, -0.0001127, 9.434e-05, -6.972e-05, 4.775e-05, -2.401e-05, -1.599e-05, 4.37e-05, -5.296e-05,
      9.123e-05, -0.001296, 0.002387, 0.0001402, 6.745e-06, 0.0005702, 0.0006084, 0.004264, 0.008513, -0.01066, -0.009397,
      -0.01066, 0.008513, 0.004264, 0.0006084, 0.0005702, 6.745e-06, 0.0001402, 0.002387, -0.001296, 9.123e-05, -5.296e-05,
      4.37e-05, -1.599e-05, -2.401e-05, 4.775e-05, -6.972e-05, 9.434e-05, -0.0001127, 0.0002107, -0.0005955, 8.191e-05, -6.326e-05,
      0.0001443, -2.59e-05, 2.27e-06, -5.56e-06, -2.863e-05, -7.905e-05, 1.22e-05, 4.139e-05, -0.0002391, 9.049e-05, -3.517e-05,
      2.115e-05, -4.253e-05, 4.737e-05, -3.445e-05, 3.619e-06, 3.253e-05, -5.114e-05, 7.186e-05, -9.45e-05, -0.002987, 0.0006528,
      -6.461e-05, -0.0004501, 4.587e-05, -0.00126, 3.922e-05, 0.001605, 0.00197, 0.001605, 3.922e-05, -0.00126, 4.587e-05,
      -0.0004501, -6.461e-05, 0.0006528, -0.002987, -9.45e-05, 7.186e-05, -5.114e-05, 3.253e-05, 3.619e-06, -3.445e-05, 4.737e-05,
      -4.253e-05, 2.115e-05, -3.517e-05, 9.049e-05, -0.0002391, 4.139e-05, 1.22e-05, -7.905e-05, -2.863e-05, -5.558e-06, 3.598e-08,
      0.0001919, 2.857e-05, 5.43e-05, -3.661e-05, 1.499e-06, 1.826e-05, -3.877e-05, 5.56e-05, -5.986e-05, 8.703e-05, -9.492e-05,
      6.196e-05, -4.731e-05, 4.818e-05, -1.211e-05, 0.0002331, -0.0001995, -0.002404, 0.0008412, 4.326e-05, 1.831e-06, 2.659e-05,
      6.709e-05, -1.957e-05, 0.0002943, -1.957e-05, 6.709e-05, 2.659e-05, 1.831e-06, 4.326e-05, 0.0008412, -0.002404, -0.0001995,
      0.0002331, -1.211e-05, 4.818e-05, -4.731e-05, 6.196e-05, -9.492e-05, 8.703e-05, -5.986e-05, 5.56e-05, -3.877e-05, 1.826e-05,
      1.499e-06, -3.661e-05, 5.43e-05, 2.856e-05, 0.0001919, 3.191e-08, 6.837e-06, -0.0001524, -7.223e-05, 1.867e-05, -5.825e-05,
      5.882e-05, -4.109e-05, 6.737e-05, -2.74e-05, -5.54e-05, 7.9e-05, -0.0001215, 0.0001176, -6.154e-05, 3.16e-05, -0.0001109,
      1.144e-05, 9.358e-05, -3.616e-05, -0.001254, -0.002483, 0.0001238, -0.0001337, -0.0008944, -0.001995, -0.001712, -0.001995,
      -0.0008944, -0.0001337, 0.0001238, -0.002483, -0.001254, -3.616e-05, 9.358e-05, 1.144e-05, -0.0001109, 3.16e-05, -6.154e-05,
      0.0001176, -0.0001215, 7.9e-05, -5.54e-05, -2.74e-05, 6.737e-05, -4.109e-05, 5.882e-05, -5.825e-05, 1.867e-05, -7.223e-05,
      -0.0001524, 6.845e-06, -9.236e-06, 7.309e-05, 5.559e-05, 6.965e-05, -0.0002447, 7.92e-05, -3.624e-05, -4.942e-05, 3.943e-05,
      2.853e-05, -3.328e-06, 4.07e-05, -2.954e-05, -6.398e-05, 0.0001367, 7.074e-05, -5.458e-05, 1.535e-05, 9.977e-05, 3.016e-06,
      7.108e-05, -0.0001027, 4.773e-05, 7.516e-05, 6.625e-05, 0.0007271, 6.625e-05, 7.516e-05, 4.773e-05, -0.0001027, 7.108e-05,
      3.016e-06, 9.977e-05, 1.535e-05, -5.458e-05, 7.074e-05, 0.0001367, -6.398e-05, -2.954e-05, 4.07e-05, -3.328e-06, 2.853e-05,
      3.943e-05, -4.942e-05, -3.624e-05, 7.92e-05, -0.0002447, 6.964e-05, 5.558e-05, 7.309e-05, -9.252e-06, -6.421e-07, -2.557e-05,
      -0.0001047, 0.0002022, -0.0002999, 7.878e-05, -7.002e-05, 0.0001371, -3.6e-05, -0.0001028, 9.932e-06, -2.234e-05, 0.0001215,
      -3.807e-05, -5.835e-05, -6.237e-05, 6.303e-05, -4.944e-05, -0.0002845, 1.76e-05, 3.96e-05, 3.143e-05, -2.677e-05, -5.904e-06,
      -0.0004178, 0.0001894, -0.0004178, -5.904e-06, -2.677e-05, 3.143e-05, 3.96e-05, 1.76e-05, -0.0002845, -4.944e-05, 6.303e-05,
      -6.237e-05, -5.835e-05, -3.807e-05, 0.0001215, -2.234e-05, 9.932e-06, -0.0001028, -3.6e-05, 0.0001371, -7.002e-05, 7.878e-05,
      -0.0002999, 0.0002022, -0.0001046, -2.556e-05, -6.15e-07, -1.248e-06, 1.351e-05, 3.491e-06, 5.239e-05, -0.0003244, 7.415e-05,
      5.991e-06, -0.0004077, 0.0001356, 5.136e-05, 1.742e-05, -0.0001464, 9.458e-06, -2.01e-05, 1.196e-05, 7.969e-05, -5.805e-05,
      -9.898e-06, 3.452e-05, 5.579e-05, -9.945e-05, 1.175e-05, 1.235e-06, 3.865e-05, -0.0001552, 0.001646, -0.0001552, 3.865e-05,
      1.235e-06, 1.175e-05, -9.945e-05, 5.579e-05, 3.452e-05, -9.898e-06, -5.805e-05, 7.969e-05, 1.196e-05, -2.01e-05, 9.458e-06,
      -0.0001464, 1.742e-05, 5.136e-05, 0.0001356, -0.0004077, 5.991e-06, 7.415e-05, -0.0003244, 5.239e-05, 3.468e-06, 1.347e-05,
      -1.29e-06, 4.402e-06, 1.907e-05, -3.804e-05, 0.0001773, -0.0003842, 3.175e-05, 1.805e-05, 3.94e-05, -6.144e-05, -3.717e-05,
      6.322e-05, -3.425e-05, 0.0002146, -2.302e-05, -1.061e-05, -4.342e-05, 6.783e-05, -2.716e-05, 0.0001235, -8.97e-05, 7.387e-05,
      1.752e-06, 2.382e-05, 3.687e-06, -2.573e-05, 0.003385, -2.573e-05, 3.687e-06, 2.382e-05, 1.752e-06, 7.387e-05, -8.97e-05,
      0.0001235, -2.716e-05, 6.783e-05, -4.342e-05, -1.061e-05, -2.302e-05, 0.0002146, -3.425e-05, 6.322e-05, -3.717e-05,
      -6.144e-05, 3.94e-05, 1.805e-05, 3.174e-05, -0.0003843, 0.0001773, -3.803e-05, 1.911e-05, 4.435e-06, -3.446e-06, -2.655e-06,
      -1.715e-05, 5.102e-05, -5.829e-05, -1.086e-05, 4.477e-05, -2.739e-05, 2.426e-06, 2.323e-05, -5.079e-05, 4.91e-05, -7.739e-05,
      0.000102, -0.0004919, 6.984e-05, -7.931e-05, 7.952e-05, -6.909e-05, 2.427e-05, -2.749e-05, 5.831e-06, -9.403e-06, 5.815e-06,
      -7.795e-05, 0.001109, -7.795e-05, 5.815e-06, -9.403e-06, 5.831e-06, -2.749e-05, 2.427e-05, -6.909e-05, 7.952e-05, -7.931e-05,
      6.984e-05, -0.0004919, 0.000102, -7.739e-05, 4.91e-05, -5.079e-05, 2.323e-05, 2.425e-06, -2.739e-05, 4.476e-05, -1.083e-05,
      -5.837e-05, 5.116e-05, -1.729e-05, -2.609e-06, -3.462e-06]
