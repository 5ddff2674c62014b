# Calibration table of the turning-radius lookup: robot tethered, substrate paper, 160 Hz square. Written by `calibrate` (docs/calibration.md).
format: footpad_robot/calibration_table/1
robot: tethered
substrate: paper
frequency_hz: 160.0
waveform: square
min_speed_m_s: 0.0006
provenance:
  command: calibrate --robot tethered --substrate paper --freq 160 --out config/calibration/tethered_paper_160.yaml
  vpp: [100.0, 125.0, 150.0, 175.0, 200.0, 225.0, 250.0, 275.0, 300.0, 325.0, 350.0, 375.0, 400.0, 425.0, 450.0, 475.0, 500.0]
  bias_v: [-250.0, -225.0, -200.0, -175.0, -150.0, -125.0, -100.0, -75.0, -50.0, -25.0, 0.0, 25.0, 50.0, 75.0, 100.0, 125.0,
    150.0, 175.0, 200.0, 225.0, 250.0]
  seconds_per_point: 3.0
  transient_s: 0.75
  jobs: 2
  run_time_s: 3.5
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.0841077, curvature_1_m: 5.95316, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -225.0, speed_m_s: 0.0774166, curvature_1_m: 10.8495, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.0594329, curvature_1_m: 13.1518, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -175.0, speed_m_s: 0.0505533, curvature_1_m: 13.4747, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.0362515, curvature_1_m: 15.0794, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -125.0, speed_m_s: 0.0286565, curvature_1_m: 14.3704, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0190893, curvature_1_m: 15.8121, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -75.0, speed_m_s: 0.0118486, curvature_1_m: 20.6234, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.00650619, curvature_1_m: 27.5359, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -25.0, speed_m_s: 0.00484565, curvature_1_m: 16.1468, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.00401696, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 25.0, speed_m_s: 0.00484565, curvature_1_m: -16.1468, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.00650619, curvature_1_m: -27.5359, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 75.0, speed_m_s: 0.0118486, curvature_1_m: -20.6234, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0190893, curvature_1_m: -15.8121, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 125.0, speed_m_s: 0.0286565, curvature_1_m: -14.3704, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.0362515, curvature_1_m: -15.0794, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 175.0, speed_m_s: 0.0505533, curvature_1_m: -13.4747, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.0594329, curvature_1_m: -13.1518, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 225.0, speed_m_s: 0.0774166, curvature_1_m: -10.8495, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.0841077, curvature_1_m: -5.95316, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.0956924, curvature_1_m: 13.8682, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -225.0, speed_m_s: 0.0777531, curvature_1_m: 14.5908, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.0564708, curvature_1_m: 15.0129, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -175.0, speed_m_s: 0.0461831, curvature_1_m: 14.9545, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0379209, curvature_1_m: 16.9411, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -125.0, speed_m_s: 0.0297811, curvature_1_m: 18.2707, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0193453, curvature_1_m: 21.7058, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -75.0, speed_m_s: 0.0138438, curvature_1_m: 18.2322, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0103415, curvature_1_m: 20.4381, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -25.0, speed_m_s: 0.00701486, curvature_1_m: 14.2759, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.00577452, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 25.0, speed_m_s: 0.00701486, curvature_1_m: -14.2759, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0103415, curvature_1_m: -20.4381, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 75.0, speed_m_s: 0.0138438, curvature_1_m: -18.2322, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0193453, curvature_1_m: -21.7058, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 125.0, speed_m_s: 0.0297811, curvature_1_m: -18.2707, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0379209, curvature_1_m: -16.9411, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 175.0, speed_m_s: 0.0461831, curvature_1_m: -14.9545, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.0564708, curvature_1_m: -15.0129, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 225.0, speed_m_s: 0.0777531, curvature_1_m: -14.5908, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.0956924, curvature_1_m: -13.8682, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.106019, curvature_1_m: 11.1677, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -225.0, speed_m_s: 0.0821955, curvature_1_m: 16.3046, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.0684862, curvature_1_m: 16.2334, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -175.0, speed_m_s: 0.0495023, curvature_1_m: 18.6251, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0425857, curvature_1_m: 19.7988, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -125.0, speed_m_s: 0.0326895, curvature_1_m: 18.5995, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.02342, curvature_1_m: 20.4126, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -75.0, speed_m_s: 0.0182418, curvature_1_m: 22.4837, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0130747, curvature_1_m: 20.0816, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -25.0, speed_m_s: 0.00919482, curvature_1_m: 14.1153, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.00902192, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 25.0, speed_m_s: 0.00919482, curvature_1_m: -14.1153, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0130747, curvature_1_m: -20.0816, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 75.0, speed_m_s: 0.0182418, curvature_1_m: -22.4837, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.02342, curvature_1_m: -20.4126, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 125.0, speed_m_s: 0.0326895, curvature_1_m: -18.5995, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0425857, curvature_1_m: -19.7988, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 175.0, speed_m_s: 0.0495023, curvature_1_m: -18.6251, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.0684862, curvature_1_m: -16.2334, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 225.0, speed_m_s: 0.0821955, curvature_1_m: -16.3046, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.106019, curvature_1_m: -11.1677, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.0954831, curvature_1_m: 17.5442, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -225.0, speed_m_s: 0.0880364, curvature_1_m: 15.8831, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0658095, curvature_1_m: 20.5564, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -175.0, speed_m_s: 0.0614998, curvature_1_m: 17.0836, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.04949, curvature_1_m: 18.5806, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -125.0, speed_m_s: 0.0358953, curvature_1_m: 21.3477, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0303511, curvature_1_m: 17.0485, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -75.0, speed_m_s: 0.020404, curvature_1_m: 21.7054, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0161792, curvature_1_m: 18.9086, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -25.0, speed_m_s: 0.0133433, curvature_1_m: 11.1698, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0128768, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 25.0, speed_m_s: 0.0133433, curvature_1_m: -11.1698, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0161792, curvature_1_m: -18.9086, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 75.0, speed_m_s: 0.020404, curvature_1_m: -21.7054, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0303511, curvature_1_m: -17.0485, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 125.0, speed_m_s: 0.0358953, curvature_1_m: -21.3477, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.04949, curvature_1_m: -18.5806, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 175.0, speed_m_s: 0.0614998, curvature_1_m: -17.0836, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0658095, curvature_1_m: -20.5564, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 225.0, speed_m_s: 0.0880364, curvature_1_m: -15.8831, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.0954831, curvature_1_m: -17.5442, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.115364, curvature_1_m: 14.8472, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -225.0, speed_m_s: 0.078705, curvature_1_m: 18.3351, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0720635, curvature_1_m: 21.1228, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -175.0, speed_m_s: 0.056831, curvature_1_m: 21.8658, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0503945, curvature_1_m: 18.5042, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -125.0, speed_m_s: 0.0430409, curvature_1_m: 22.1196, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0285611, curvature_1_m: 21.8251, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -75.0, speed_m_s: 0.0249614, curvature_1_m: 18.3708, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0179795, curvature_1_m: 18.5181, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -25.0, speed_m_s: 0.0138289, curvature_1_m: 12.0501, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0157929, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 25.0, speed_m_s: 0.0138289, curvature_1_m: -12.0501, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0179795, curvature_1_m: -18.5181, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 75.0, speed_m_s: 0.0249614, curvature_1_m: -18.3708, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0285611, curvature_1_m: -21.8251, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 125.0, speed_m_s: 0.0430409, curvature_1_m: -22.1196, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0503945, curvature_1_m: -18.5042, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 175.0, speed_m_s: 0.056831, curvature_1_m: -21.8658, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0720635, curvature_1_m: -21.1228, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 225.0, speed_m_s: 0.078705, curvature_1_m: -18.3351, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.115364, curvature_1_m: -14.8472, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.0929781, curvature_1_m: 21.2521, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -225.0, speed_m_s: 0.0919536, curvature_1_m: 17.5024, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0817446, curvature_1_m: 18.7484, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -175.0, speed_m_s: 0.0636101, curvature_1_m: 21.4803, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0502848, curvature_1_m: 19.7549, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -125.0, speed_m_s: 0.0439097, curvature_1_m: 19.5151, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0308693, curvature_1_m: 23.7123, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -75.0, speed_m_s: 0.0282009, curvature_1_m: 18.0547, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0242187, curvature_1_m: 16.9725, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -25.0, speed_m_s: 0.0214802, curvature_1_m: 8.52288, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0182375, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 25.0, speed_m_s: 0.0214802, curvature_1_m: -8.52288, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0242187, curvature_1_m: -16.9725, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 75.0, speed_m_s: 0.0282009, curvature_1_m: -18.0547, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0308693, curvature_1_m: -23.7123, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 125.0, speed_m_s: 0.0439097, curvature_1_m: -19.5151, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0502848, curvature_1_m: -19.7549, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 175.0, speed_m_s: 0.0636101, curvature_1_m: -21.4803, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0817446, curvature_1_m: -18.7484, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 225.0, speed_m_s: 0.0919536, curvature_1_m: -17.5024, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.0929781, curvature_1_m: -21.2521, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.118907, curvature_1_m: 18.6131, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -225.0, speed_m_s: 0.0805913, curvature_1_m: 23.9926, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0778115, curvature_1_m: 23.136, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -175.0, speed_m_s: 0.0657538, curvature_1_m: 24.3595, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0463832, curvature_1_m: 26.8012, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -125.0, speed_m_s: 0.046547, curvature_1_m: 20.5989, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0358007, curvature_1_m: 25.9344, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -75.0, speed_m_s: 0.0321135, curvature_1_m: 19.6764, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0269961, curvature_1_m: 15.5696, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -25.0, speed_m_s: 0.026755, curvature_1_m: 8.027, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0249849, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 25.0, speed_m_s: 0.026755, curvature_1_m: -8.027, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0269961, curvature_1_m: -15.5696, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 75.0, speed_m_s: 0.0321135, curvature_1_m: -19.6764, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0358007, curvature_1_m: -25.9344, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 125.0, speed_m_s: 0.046547, curvature_1_m: -20.5989, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0463832, curvature_1_m: -26.8012, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 175.0, speed_m_s: 0.0657538, curvature_1_m: -24.3595, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0778115, curvature_1_m: -23.136, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 225.0, speed_m_s: 0.0805913, curvature_1_m: -23.9926, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.118907, curvature_1_m: -18.6131, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0894118, curvature_1_m: 33.3352, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -225.0, speed_m_s: 0.0701955, curvature_1_m: 29.6834, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0823965, curvature_1_m: 24.8425, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -175.0, speed_m_s: 0.0738247, curvature_1_m: 21.6707, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0572025, curvature_1_m: 24.4817, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -125.0, speed_m_s: 0.0555166, curvature_1_m: 21.566, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0400983, curvature_1_m: 21.6025, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -75.0, speed_m_s: 0.0356739, curvature_1_m: 14.1647, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0363575, curvature_1_m: 13.2895, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -25.0, speed_m_s: 0.0323289, curvature_1_m: 6.785, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.028086, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 25.0, speed_m_s: 0.0323289, curvature_1_m: -6.785, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0363575, curvature_1_m: -13.2895, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 75.0, speed_m_s: 0.0356739, curvature_1_m: -14.1647, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0400983, curvature_1_m: -21.6025, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 125.0, speed_m_s: 0.0555166, curvature_1_m: -21.566, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0572025, curvature_1_m: -24.4817, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 175.0, speed_m_s: 0.0738247, curvature_1_m: -21.6707, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0823965, curvature_1_m: -24.8425, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 225.0, speed_m_s: 0.0701955, curvature_1_m: -29.6834, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0894118, curvature_1_m: -33.3352, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.119991, curvature_1_m: 21.7802, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -225.0, speed_m_s: 0.0688854, curvature_1_m: 32.629, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0593882, curvature_1_m: 29.462, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -175.0, speed_m_s: 0.0663581, curvature_1_m: 25.2324, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.05973, curvature_1_m: 25.4142, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -125.0, speed_m_s: 0.0508825, curvature_1_m: 24.7114, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0516655, curvature_1_m: 22.571, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -75.0, speed_m_s: 0.0401216, curvature_1_m: 19.665, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0401223, curvature_1_m: 13.4472, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -25.0, speed_m_s: 0.0315116, curvature_1_m: 8.69923, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0312466, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 25.0, speed_m_s: 0.0315116, curvature_1_m: -8.69923, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0401223, curvature_1_m: -13.4472, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 75.0, speed_m_s: 0.0401216, curvature_1_m: -19.665, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0516655, curvature_1_m: -22.571, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 125.0, speed_m_s: 0.0508825, curvature_1_m: -24.7114, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.05973, curvature_1_m: -25.4142, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 175.0, speed_m_s: 0.0663581, curvature_1_m: -25.2324, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0593882, curvature_1_m: -29.462, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 225.0, speed_m_s: 0.0688854, curvature_1_m: -32.629, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.119991, curvature_1_m: -21.7802, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0774076, curvature_1_m: 37.4929, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -225.0, speed_m_s: 0.0835518, curvature_1_m: 33.9953, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0678931, curvature_1_m: 30.4753, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -175.0, speed_m_s: 0.0894128, curvature_1_m: 21.9806, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.078418, curvature_1_m: 19.4472, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -125.0, speed_m_s: 0.0525147, curvature_1_m: 28.0429, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.052507, curvature_1_m: 21.6371, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -75.0, speed_m_s: 0.0403098, curvature_1_m: 20.6682, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0464255, curvature_1_m: 12.7725, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -25.0, speed_m_s: 0.0433538, curvature_1_m: 5.82429, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0425137, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 25.0, speed_m_s: 0.0433538, curvature_1_m: -5.82429, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0464255, curvature_1_m: -12.7725, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 75.0, speed_m_s: 0.0403098, curvature_1_m: -20.6682, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.052507, curvature_1_m: -21.6371, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 125.0, speed_m_s: 0.0525147, curvature_1_m: -28.0429, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.078418, curvature_1_m: -19.4472, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 175.0, speed_m_s: 0.0894128, curvature_1_m: -21.9806, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0678931, curvature_1_m: -30.4753, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 225.0, speed_m_s: 0.0835518, curvature_1_m: -33.9953, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0774076, curvature_1_m: -37.4929, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0721821, curvature_1_m: 43.5428, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -225.0, speed_m_s: 0.0641403, curvature_1_m: 40.3316, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0661162, curvature_1_m: 37.733, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -175.0, speed_m_s: 0.0774134, curvature_1_m: 25.8258, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0791404, curvature_1_m: 21.4564, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -125.0, speed_m_s: 0.0575859, curvature_1_m: 20.7549, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0575769, curvature_1_m: 21.4354, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -75.0, speed_m_s: 0.0423176, curvature_1_m: 20.7688, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0412755, curvature_1_m: 16.7028, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -25.0, speed_m_s: 0.0392126, curvature_1_m: 7.60538, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.043733, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 25.0, speed_m_s: 0.0392126, curvature_1_m: -7.60538, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0412755, curvature_1_m: -16.7028, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 75.0, speed_m_s: 0.0423176, curvature_1_m: -20.7688, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0575769, curvature_1_m: -21.4354, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 125.0, speed_m_s: 0.0575859, curvature_1_m: -20.7549, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0791404, curvature_1_m: -21.4564, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 175.0, speed_m_s: 0.0774134, curvature_1_m: -25.8258, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0661162, curvature_1_m: -37.733, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 225.0, speed_m_s: 0.0641403, curvature_1_m: -40.3316, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0721821, curvature_1_m: -43.5428, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.111375, curvature_1_m: 32.2385, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -225.0, speed_m_s: 0.0842663, curvature_1_m: 30.7377, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0865154, curvature_1_m: 28.214, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -175.0, speed_m_s: 0.070049, curvature_1_m: 26.42, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0718108, curvature_1_m: 21.0817, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -125.0, speed_m_s: 0.0720037, curvature_1_m: 22.6128, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.055729, curvature_1_m: 23.8346, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -75.0, speed_m_s: 0.0464359, curvature_1_m: 19.1702, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.0536126, curvature_1_m: 10.0404, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -25.0, speed_m_s: 0.0479914, curvature_1_m: 6.24802, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.047565, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 25.0, speed_m_s: 0.0479914, curvature_1_m: -6.24802, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.0536126, curvature_1_m: -10.0404, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 75.0, speed_m_s: 0.0464359, curvature_1_m: -19.1702, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.055729, curvature_1_m: -23.8346, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 125.0, speed_m_s: 0.0720037, curvature_1_m: -22.6128, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0718108, curvature_1_m: -21.0817, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 175.0, speed_m_s: 0.070049, curvature_1_m: -26.42, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0865154, curvature_1_m: -28.214, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 225.0, speed_m_s: 0.0842663, curvature_1_m: -30.7377, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.111375, curvature_1_m: -32.2385, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0645522, curvature_1_m: 59.3852, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -225.0, speed_m_s: 0.0691096, curvature_1_m: 37.3483, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.112104, curvature_1_m: 23.2788, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -175.0, speed_m_s: 0.048684, curvature_1_m: 47.8443, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.081083, curvature_1_m: 23.8057, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -125.0, speed_m_s: 0.0694941, curvature_1_m: 25.1985, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0678787, curvature_1_m: 22.2981, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -75.0, speed_m_s: 0.0515518, curvature_1_m: 19.1044, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.0597653, curvature_1_m: 12.0504, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -25.0, speed_m_s: 0.0672696, curvature_1_m: 5.7419, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.0681268, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 25.0, speed_m_s: 0.0672696, curvature_1_m: -5.7419, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.0597653, curvature_1_m: -12.0504, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 75.0, speed_m_s: 0.0515518, curvature_1_m: -19.1044, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0678787, curvature_1_m: -22.2981, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 125.0, speed_m_s: 0.0694941, curvature_1_m: -25.1985, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.081083, curvature_1_m: -23.8057, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 175.0, speed_m_s: 0.048684, curvature_1_m: -47.8443, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.112104, curvature_1_m: -23.2788, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 225.0, speed_m_s: 0.0691096, curvature_1_m: -37.3483, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0645522, curvature_1_m: -59.3852, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0816038, curvature_1_m: 50.2457, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -225.0, speed_m_s: 0.0628449, curvature_1_m: 41.239, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0606116, curvature_1_m: 56.195, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -175.0, speed_m_s: 0.0904809, curvature_1_m: 22.8876, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0872466, curvature_1_m: 25.3974, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -125.0, speed_m_s: 0.0647838, curvature_1_m: 26.604, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0570125, curvature_1_m: 16.354, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -75.0, speed_m_s: 0.0786361, curvature_1_m: 14.438, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.0834363, curvature_1_m: 8.99562, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -25.0, speed_m_s: 0.0731096, curvature_1_m: 6.04498, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.0723493, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 25.0, speed_m_s: 0.0731096, curvature_1_m: -6.04498, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.0834363, curvature_1_m: -8.99562, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 75.0, speed_m_s: 0.0786361, curvature_1_m: -14.438, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0570125, curvature_1_m: -16.354, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 125.0, speed_m_s: 0.0647838, curvature_1_m: -26.604, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0872466, curvature_1_m: -25.3974, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 175.0, speed_m_s: 0.0904809, curvature_1_m: -22.8876, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0606116, curvature_1_m: -56.195, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 225.0, speed_m_s: 0.0628449, curvature_1_m: -41.239, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0816038, curvature_1_m: -50.2457, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0572363, curvature_1_m: 36.1045, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -225.0, speed_m_s: 0.064073, curvature_1_m: 56.7582, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.112132, curvature_1_m: 25.5977, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -175.0, speed_m_s: 0.0795563, curvature_1_m: 33.961, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0658895, curvature_1_m: 22.0645, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -125.0, speed_m_s: 0.0757594, curvature_1_m: 23.5568, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.0846544, curvature_1_m: 18.9142, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -75.0, speed_m_s: 0.0862387, curvature_1_m: 15.9442, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.0797458, curvature_1_m: 9.05083, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -25.0, speed_m_s: 0.062852, curvature_1_m: 5.88822, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.0663523, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 25.0, speed_m_s: 0.062852, curvature_1_m: -5.88822, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.0797458, curvature_1_m: -9.05083, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 75.0, speed_m_s: 0.0862387, curvature_1_m: -15.9442, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.0846544, curvature_1_m: -18.9142, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 125.0, speed_m_s: 0.0757594, curvature_1_m: -23.5568, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0658895, curvature_1_m: -22.0645, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 175.0, speed_m_s: 0.0795563, curvature_1_m: -33.961, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.112132, curvature_1_m: -25.5977, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 225.0, speed_m_s: 0.064073, curvature_1_m: -56.7582, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0572363, curvature_1_m: -36.1045, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0995791, curvature_1_m: 23.5661, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -225.0, speed_m_s: 0.0646859, curvature_1_m: 43.2277, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.065533, curvature_1_m: 56.389, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -175.0, speed_m_s: 0.0954564, curvature_1_m: 21.5395, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.104317, curvature_1_m: 25.2492, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -125.0, speed_m_s: 0.0548575, curvature_1_m: 43.668, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.0709715, curvature_1_m: 26.021, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -75.0, speed_m_s: 0.0769561, curvature_1_m: 14.9848, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.0851592, curvature_1_m: 12.5065, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -25.0, speed_m_s: 0.0922537, curvature_1_m: 3.66488, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.0924543, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 25.0, speed_m_s: 0.0922537, curvature_1_m: -3.66488, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.0851592, curvature_1_m: -12.5065, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 75.0, speed_m_s: 0.0769561, curvature_1_m: -14.9848, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.0709715, curvature_1_m: -26.021, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 125.0, speed_m_s: 0.0548575, curvature_1_m: -43.668, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.104317, curvature_1_m: -25.2492, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 175.0, speed_m_s: 0.0954564, curvature_1_m: -21.5395, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.065533, curvature_1_m: -56.389, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 225.0, speed_m_s: 0.0646859, curvature_1_m: -43.2277, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0995791, curvature_1_m: -23.5661, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0643019, curvature_1_m: 42.6316, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -225.0, speed_m_s: 0.0660628, curvature_1_m: 34.3533, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0962679, curvature_1_m: 32.5971, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -175.0, speed_m_s: 0.0667724, curvature_1_m: 39.6601, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0699008, curvature_1_m: 37.8727, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -125.0, speed_m_s: 0.0712946, curvature_1_m: 26.2199, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.103818, curvature_1_m: 14.5211, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -75.0, speed_m_s: 0.0753345, curvature_1_m: 14.867, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.0792142, curvature_1_m: 10.1313, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -25.0, speed_m_s: 0.0730174, curvature_1_m: 5.49552, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.0734688, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 25.0, speed_m_s: 0.0730174, curvature_1_m: -5.49552, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.0792142, curvature_1_m: -10.1313, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 75.0, speed_m_s: 0.0753345, curvature_1_m: -14.867, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.103818, curvature_1_m: -14.5211, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 125.0, speed_m_s: 0.0712946, curvature_1_m: -26.2199, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0699008, curvature_1_m: -37.8727, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 175.0, speed_m_s: 0.0667724, curvature_1_m: -39.6601, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0962679, curvature_1_m: -32.5971, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 225.0, speed_m_s: 0.0660628, curvature_1_m: -34.3533, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0643019, curvature_1_m: -42.6316, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 5.56733, speed_m_s: 0.00991948}
  curvature_1_m:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [14.398294432437877, 14.398294432437877, 14.398294432437877, 14.398294432437877, 12.285185471509465, -12.285185471509585,
      -14.398294432437892, -14.398294432437892, -14.398294432437892, -14.398294432437892]
    - [18.006986590104788, 18.006986590104788, 18.006986590104788, 18.006986590104788, 14.06680134492256, -14.066801344922634,
      -18.006986590104837, -18.006986590104837, -18.006986590104837, -18.006986590104837]
    - [23.79791108498712, 23.79791108498712, 23.79791108498712, 23.79791108498712, 14.009508540733911, -14.009508540733933,
      -23.797911084987113, -23.797911084987113, -23.797911084987113, -23.797911084987113]
    - [39.68048341932237, 33.79927076434, 26.59979669669587, 23.60269858029695, 11.20591116651774, -11.205911166517712, -23.602698580296902,
      -26.59979669669583, -33.79927076433991, -39.68048341932227]
    - [45.9782156332869, 39.73971377211119, 29.95405190266475, 21.38884469389063, 8.118294909092906, -8.118294909092882, -21.388844693890604,
      -29.954051902664716, -39.739713772111116, -45.978215633286794]
    - [41.87557970384216, 39.97602708684806, 34.86703479036338, 22.653480953910694, 7.180656660183905, -7.180656660183882,
      -22.653480953910663, -34.86703479036336, -39.97602708684808, -41.875579703842156]
  speed_m_s:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [0.09119060814872999, 0.07240983641379521, 0.045683183372556196, 0.018937023134534367, 0.0024908142982540127, 0.0024908142982542347,
      0.0189370231345344, 0.04568318337255642, 0.07240983641379496, 0.0911906081487294]
    - [0.10489837774234946, 0.08114808937304532, 0.053300517863084124, 0.023946189553748262, 0.006389323490797516, 0.006389323490797617,
      0.02394618955374833, 0.05330051786308432, 0.08114808937304549, 0.10489837774234938]
    - [0.09876640228131295, 0.08359040588680984, 0.06535430620367935, 0.03682873409373126, 0.0191182601011749, 0.01911826010117469,
      0.03682873409373108, 0.06535430620367953, 0.08359040588680973, 0.09876640228131325]
    - [0.07760435815770288, 0.07741650872011009, 0.07613158818851509, 0.058579481964887575, 0.04619344018156169, 0.046193440181561865,
      0.05857948196488735, 0.07613158818851502, 0.07741650872010997, 0.077604358157703]
    - [0.06451486317629632, 0.07087746167669506, 0.07896050920217997, 0.07738788120883379, 0.0774662794530401, 0.07746627945304012,
      0.07738788120883372, 0.07896050920218003, 0.07087746167669502, 0.06451486317629614]
    - [0.06320008853329737, 0.06715353918509306, 0.07294825990957593, 0.07856889721241014, 0.08241223983936682, 0.0824122398393668,
      0.07856889721241025, 0.0729482599095761, 0.06715353918509294, 0.06320008853329619]
  residuals:
    curvature_1_m: [-8.445, -3.549, -1.246, -0.9235, 0.7037, 0.1206, 1.886, 7.576, 16.75, 9.833, 5.745e-14, -9.833, -16.75,
      -7.576, -1.886, -0.1206, -0.7037, 0.9235, 1.246, 3.549, 8.445, -2.497, -1.769, -1.342, -1.398, 0.6255, 2.15, 6.08, 3.782,
      8.648, 7.44, 4.489e-14, -7.44, -8.648, -3.782, -6.08, -2.15, -0.6255, 1.398, 1.342, 1.769, 2.497, -7.09, -1.906, -1.943,
      0.4737, 1.712, 0.792, 3.297, 6.87, 7.521, 6.905, 3.461e-14, -6.905, -7.521, -6.87, -3.297, -0.792, -1.712, -0.4737,
      1.943, 1.906, 7.09, -2.607, -4.109, 0.6819, -2.708, -1.094, 2.056, -1.335, 5.158, 5.787, 3.715, 2.667e-14, -3.715, -5.787,
      -5.158, 1.335, -2.056, 1.094, 2.708, -0.6819, 4.109, 2.607, -7.274, -3.408, -0.3421, 0.5967, -2.558, 1.565, 2.402, 1.114,
      5.024, 4.463, 1.964e-14, -4.463, -5.024, -1.114, -2.402, -1.565, 2.558, -0.5967, 0.3421, 3.408, 7.274, -2.991, -6.002,
      -4.213, -1.099, -2.481, -2.064, 3.49, 0.3051, 3.275, 0.8967, 1.266e-14, -0.8967, -3.275, -0.3051, -3.49, 2.064, 2.481,
      1.099, 4.213, 6.002, 2.991, -7.972, -1.321, -1.242, 0.64, 3.62, -1.752, 5.158, 1.641, 1.816, 0.4379, 7.279e-15, -0.4379,
      -1.816, -1.641, -5.158, 1.752, -3.62, -0.64, 1.242, 1.321, 7.972, 4.217, 2.515, -0.8865, -3.04, 0.5624, -1.32, 0.5016,
      -3.965, -0.3889, -0.7016, 1.618e-15, 0.7016, 0.3889, 3.965, -0.5016, 1.32, -0.5624, 3.04, 0.8865, -2.515, -4.217, -9.975,
      3.585, 2.433, -0.3564, 0.9208, 1.485, 1.343, 1.607, -0.03862, 1.374, -2.732e-15, -1.374, 0.03862, -1.607, -1.343, -1.485,
      -0.9208, 0.3564, -2.433, -3.585, 9.975, 3.088, 3.08, 2.183, -4.408, -5.499, 4.63, 0.4454, 2.827, -0.4175, -1.286, -5.933e-15,
      1.286, 0.4175, -2.827, -0.4454, -4.63, 5.499, 4.408, -2.183, -3.08, -3.088, 6.564, 7.576, 8.2, -1.321, -3.863, -2.729,
      0.4117, 3.264, 3.898, 0.7566, -9.77e-15, -0.7566, -3.898, -3.264, -0.4117, 2.729, 3.863, 1.321, -8.2, -7.576, -6.564,
      -7.147, -3.801, -2.551, -1.477, -4.576, -0.8678, 3.077, 2.099, -2.304, -0.2987, -1.158e-14, 0.2987, 2.304, -2.099, -3.077,
      0.8678, 4.576, 1.477, 2.551, 3.801, 7.147, 17.91, 1.139, -8.719, 19.15, -2.219, 1.729, 1.849, 2.521, 0.2129, -0.4758,
      -1.316e-14, 0.4758, -0.2129, -2.521, -1.849, -1.729, 2.219, -19.15, 8.719, -1.139, -17.91, 7.23, 3.578, 22.97, -6.701,
      -1.122, 3.049, -3.84, -1.68, -2.338, 0.1584, -1.391e-14, -0.1584, 2.338, 1.68, 3.84, -3.049, 1.122, 6.701, -22.97, -3.578,
      -7.23, -7.653, 17.97, -8.858, 3.298, -5.179, -0.2876, -1.173, 0.1939, -1.835, 0.3089, -1.354e-14, -0.3089, 1.835, -0.1939,
      1.173, 0.2876, 5.179, -3.298, 8.858, -17.97, 7.653, -19.89, 3.745, 20.71, -10.44, -3.048, 19.22, 5.793, -0.5729, 1.961,
      -1.657, -1.343e-14, 1.657, -1.961, 0.5729, -5.793, -19.22, 3.048, 10.44, -20.71, -3.745, 19.89, 0.7561, -5.283, -4.291,
      6.054, 8.09, 0.7541, -6.189, -0.7502, -0.2344, 0.3559, -1.238e-14, -0.3559, 0.2344, 0.7502, 6.189, -0.7541, -8.09, -6.054,
      4.291, 5.283, -0.7561]
    speed_m_s: [-0.007083, 0.004092, 0.0008136, 0.0043, 0.0006765, 0.002274, 0.0005427, -0.000223, -0.000691, 0.0006623, 0.0008409,
      0.0006623, -0.000691, -0.000223, 0.0005427, 0.002274, 0.0006765, 0.0043, 0.0008136, 0.004092, -0.007083, -0.001537,
      -0.0002339, -0.006274, -0.003975, -0.001278, 0.000105, -0.00219, -0.000983, 0.0005506, 0.0003328, 0.0001314, 0.0003328,
      0.0005506, -0.000983, -0.00219, 0.000105, -0.001278, -0.003975, -0.006274, -0.0002339, -0.001537, 0.005704, 0.001178,
      0.002485, -0.004131, -0.0001105, -0.0003676, -0.001341, 0.0003157, 0.0002764, -0.0004391, 0.0004455, -0.0004391, 0.0002764,
      0.0003157, -0.001341, -0.0003676, -0.0001105, -0.004131, 0.002485, 0.001178, 0.005704, -0.005548, 0.005325, -0.002712,
      0.00477, 0.00342, -0.0006078, 0.002161, -0.0009246, 3.272e-06, 0.0003487, 0.0009454, 0.0003487, 3.272e-06, -0.0009246,
      0.002161, -0.0006078, 0.00342, 0.00477, -0.002712, 0.005325, -0.005548, 0.0154, -0.00466, 0.001621, -0.002667, 0.001072,
      0.003049, -0.003227, -3.165e-05, -0.0019, -0.002891, 0.0001297, -0.002891, -0.0019, -3.165e-05, -0.003227, 0.003049,
      0.001072, -0.002667, 0.001621, -0.00466, 0.0154, -0.004716, 0.00868, 0.009847, 0.001622, -0.002173, 0.0004096, -0.00465,
      -0.0006776, 0.0003517, 0.0007159, -0.00149, 0.0007159, 0.0003517, -0.0006776, -0.00465, 0.0004096, -0.002173, 0.001622,
      0.009847, 0.00868, -0.004716, 0.02412, -0.002129, 0.004795, 0.001503, -0.009095, -0.0004615, -0.003552, -0.0008348,
      -0.001102, 0.001665, 0.0009004, 0.001665, -0.001102, -0.0008348, -0.003552, -0.0004615, -0.009095, 0.001503, 0.004795,
      -0.002129, 0.02412, -0.002101, -0.01165, 0.00853, 0.007511, -0.001194, 0.004994, -0.003199, -0.001544, 0.00376, 0.002603,
      -0.0006796, 0.002603, 0.00376, -0.001544, -0.003199, 0.004994, -0.001194, 0.007511, 0.00853, -0.01165, -0.002101, 0.03202,
      -0.01182, -0.01509, -0.001838, -0.001498, -0.003184, 0.004278, -0.001615, 0.002695, -0.003232, -0.002599, -0.003232,
      0.002695, -0.001615, 0.004278, -0.003184, -0.001498, -0.001838, -0.01509, -0.01182, 0.03202, -0.006832, 0.004205, -0.006975,
      0.0195, 0.01443, -0.005148, 0.0008478, -0.006245, 0.003775, 0.003138, 0.003112, 0.003138, 0.003775, -0.006245, 0.0008478,
      -0.005148, 0.01443, 0.0195, -0.006975, 0.004205, -0.006832, -0.008234, -0.01367, -0.008955, 0.005932, 0.01244, -0.003749,
      0.001429, -0.009404, -0.007056, -0.007003, -0.001775, -0.007003, -0.007056, -0.009404, 0.001429, -0.003749, 0.01244,
      0.005932, -0.008955, -0.01367, -0.008234, 0.03479, 0.008108, 0.0114, -0.002869, 0.002439, 0.006899, -0.005156, -0.01085,
      -0.0009172, -0.004821, -0.004672, -0.004821, -0.0009172, -0.01085, -0.005156, 0.006899, 0.002439, -0.002869, 0.0114,
      0.008108, 0.03479, -0.008333, -0.005307, 0.03715, -0.02547, 0.009175, 0.0006357, 0.002132, -0.01155, -0.001331, 0.00742,
      0.008695, 0.00742, -0.001331, -0.01155, 0.002132, 0.0006357, 0.009175, -0.02547, 0.03715, -0.005307, -0.008333, 0.01211,
      -0.009766, -0.01389, 0.01551, 0.01321, -0.007487, -0.01334, 0.009881, 0.01588, 0.006287, 0.005773, 0.006287, 0.01588,
      0.009881, -0.01334, -0.007487, 0.01321, 0.01551, -0.01389, -0.009766, 0.01211, -0.009387, -0.006685, 0.03851, 0.004391,
      -0.009572, 0.0007613, 0.01033, 0.01245, 0.00633, -0.01035, -0.006773, -0.01035, 0.00633, 0.01245, 0.01033, 0.0007613,
      -0.009572, 0.004391, 0.03851, -0.006685, -0.009387, 0.03512, -0.004191, -0.006677, 0.02095, 0.02842, -0.02184, -0.006275,
      -0.0007927, 0.006991, 0.01381, 0.01392, 0.01381, 0.006991, -0.0007927, -0.006275, -0.02184, 0.02842, 0.02095, -0.006677,
      -0.004191, 0.03512, 0.001102, -0.0009236, 0.02613, -0.006018, -0.005166, -0.005736, 0.02508, -0.004856, -0.002099, -0.008999,
      -0.008783, -0.008999, -0.002099, -0.004856, 0.02508, -0.005736, -0.005166, -0.006018, 0.02613, -0.0009236, 0.001102]
