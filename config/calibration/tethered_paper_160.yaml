# Calibration table of the turning-radius lookup: robot tethered, substrate paper, 160 Hz square. Written by `calibrate` (docs/calibration.md).
format: footpad_robot/calibration_table/1
robot: tethered
substrate: paper
frequency_hz: 160.0
waveform: square
min_speed_m_s: 0.0006
provenance:
  command: calibrate --robot tethered --substrate paper --freq 160 --seconds 6 --out config/calibration/tethered_paper_160.yaml
  vpp: [100.0, 125.0, 150.0, 175.0, 200.0, 225.0, 250.0, 275.0, 300.0, 325.0, 350.0, 375.0, 400.0, 425.0, 450.0, 475.0, 500.0]
  bias_v: [-250.0, -225.0, -200.0, -175.0, -150.0, -125.0, -100.0, -75.0, -50.0, -25.0, 0.0, 25.0, 50.0, 75.0, 100.0, 125.0,
    150.0, 175.0, 200.0, 225.0, 250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 2
  run_time_s: 7.1
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.0939436, curvature_1_m: 6.94032, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -225.0, speed_m_s: 0.0812658, curvature_1_m: 9.55799, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.0608592, curvature_1_m: 12.121, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -175.0, speed_m_s: 0.0500322, curvature_1_m: 12.8082, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.0345449, curvature_1_m: 14.6828, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -125.0, speed_m_s: 0.0289449, curvature_1_m: 14.2525, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0191578, curvature_1_m: 17.1094, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -75.0, speed_m_s: 0.0121621, curvature_1_m: 17.9295, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.00681401, curvature_1_m: 22.556, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -25.0, speed_m_s: 0.00459259, curvature_1_m: 19.248, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.00400498, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 25.0, speed_m_s: 0.00459259, curvature_1_m: -19.248, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.00681401, curvature_1_m: -22.556, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 75.0, speed_m_s: 0.0121621, curvature_1_m: -17.9295, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0191578, curvature_1_m: -17.1094, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 125.0, speed_m_s: 0.0289449, curvature_1_m: -14.2525, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.0345449, curvature_1_m: -14.6828, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 175.0, speed_m_s: 0.0500322, curvature_1_m: -12.8082, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.0608592, curvature_1_m: -12.121, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 225.0, speed_m_s: 0.0812658, curvature_1_m: -9.55799, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.0939436, curvature_1_m: -6.94032, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.0978919, curvature_1_m: 11.0682, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -225.0, speed_m_s: 0.0803111, curvature_1_m: 12.1681, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.0607025, curvature_1_m: 14.6458, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -175.0, speed_m_s: 0.0511791, curvature_1_m: 15.3028, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0396224, curvature_1_m: 16.2249, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -125.0, speed_m_s: 0.0287561, curvature_1_m: 19.5341, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0206559, curvature_1_m: 21.4385, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -75.0, speed_m_s: 0.0135766, curvature_1_m: 22.7461, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0101047, curvature_1_m: 20.7527, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -25.0, speed_m_s: 0.00726137, curvature_1_m: 13.2807, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.00511525, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 25.0, speed_m_s: 0.00726137, curvature_1_m: -13.2807, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0101047, curvature_1_m: -20.7527, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 75.0, speed_m_s: 0.0135766, curvature_1_m: -22.7461, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0206559, curvature_1_m: -21.4385, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 125.0, speed_m_s: 0.0287561, curvature_1_m: -19.5341, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0396224, curvature_1_m: -16.2249, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 175.0, speed_m_s: 0.0511791, curvature_1_m: -15.3028, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.0607025, curvature_1_m: -14.6458, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 225.0, speed_m_s: 0.0803111, curvature_1_m: -12.1681, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.0978919, curvature_1_m: -11.0682, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.107296, curvature_1_m: 13.2313, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -225.0, speed_m_s: 0.0847297, curvature_1_m: 14.3021, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.0700418, curvature_1_m: 14.3689, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -175.0, speed_m_s: 0.0479558, curvature_1_m: 18.9211, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0395313, curvature_1_m: 20.5324, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -125.0, speed_m_s: 0.0302355, curvature_1_m: 21.3055, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0220132, curvature_1_m: 22.9555, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -75.0, speed_m_s: 0.0167596, curvature_1_m: 20.0138, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0121337, curvature_1_m: 21.6934, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -25.0, speed_m_s: 0.009197, curvature_1_m: 13.8841, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.00864159, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 25.0, speed_m_s: 0.009197, curvature_1_m: -13.8841, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0121337, curvature_1_m: -21.6934, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 75.0, speed_m_s: 0.0167596, curvature_1_m: -20.0138, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0220132, curvature_1_m: -22.9555, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 125.0, speed_m_s: 0.0302355, curvature_1_m: -21.3055, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0395313, curvature_1_m: -20.5324, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 175.0, speed_m_s: 0.0479558, curvature_1_m: -18.9211, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.0700418, curvature_1_m: -14.3689, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 225.0, speed_m_s: 0.0847297, curvature_1_m: -14.3021, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.107296, curvature_1_m: -13.2313, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.101142, curvature_1_m: 14.8693, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -225.0, speed_m_s: 0.0881133, curvature_1_m: 16.5401, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0631095, curvature_1_m: 18.9981, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -175.0, speed_m_s: 0.053987, curvature_1_m: 20.5241, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0474836, curvature_1_m: 19.1953, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -125.0, speed_m_s: 0.0358997, curvature_1_m: 18.4598, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0277684, curvature_1_m: 17.6335, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -75.0, speed_m_s: 0.0194426, curvature_1_m: 21.0306, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0174176, curvature_1_m: 16.1022, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -25.0, speed_m_s: 0.0136074, curvature_1_m: 9.03194, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0132306, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 25.0, speed_m_s: 0.0136074, curvature_1_m: -9.03194, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0174176, curvature_1_m: -16.1022, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 75.0, speed_m_s: 0.0194426, curvature_1_m: -21.0306, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0277684, curvature_1_m: -17.6335, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 125.0, speed_m_s: 0.0358997, curvature_1_m: -18.4598, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0474836, curvature_1_m: -19.1953, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 175.0, speed_m_s: 0.053987, curvature_1_m: -20.5241, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0631095, curvature_1_m: -18.9981, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 225.0, speed_m_s: 0.0881133, curvature_1_m: -16.5401, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.101142, curvature_1_m: -14.8693, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.110619, curvature_1_m: 16.7949, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -225.0, speed_m_s: 0.0818495, curvature_1_m: 19.6434, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0706446, curvature_1_m: 19.6229, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -175.0, speed_m_s: 0.0593392, curvature_1_m: 22.3309, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0490219, curvature_1_m: 21.1247, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -125.0, speed_m_s: 0.0404594, curvature_1_m: 19.5412, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0295263, curvature_1_m: 22.5182, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -75.0, speed_m_s: 0.0254895, curvature_1_m: 17.2676, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0177318, curvature_1_m: 16.5072, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -25.0, speed_m_s: 0.0149606, curvature_1_m: 10.1549, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0137811, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 25.0, speed_m_s: 0.0149606, curvature_1_m: -10.1549, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0177318, curvature_1_m: -16.5072, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 75.0, speed_m_s: 0.0254895, curvature_1_m: -17.2676, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0295263, curvature_1_m: -22.5182, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 125.0, speed_m_s: 0.0404594, curvature_1_m: -19.5412, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0490219, curvature_1_m: -21.1247, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 175.0, speed_m_s: 0.0593392, curvature_1_m: -22.3309, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0706446, curvature_1_m: -19.6229, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 225.0, speed_m_s: 0.0818495, curvature_1_m: -19.6434, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.110619, curvature_1_m: -16.7949, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.0967141, curvature_1_m: 23.4934, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -225.0, speed_m_s: 0.0707046, curvature_1_m: 19.9746, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0747316, curvature_1_m: 19.4624, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -175.0, speed_m_s: 0.0553887, curvature_1_m: 22.6255, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0523876, curvature_1_m: 22.5498, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -125.0, speed_m_s: 0.0391299, curvature_1_m: 26.2079, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0302602, curvature_1_m: 25.1533, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -75.0, speed_m_s: 0.0284687, curvature_1_m: 16.667, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0210144, curvature_1_m: 17.449, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -25.0, speed_m_s: 0.021724, curvature_1_m: 8.87854, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0178599, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 25.0, speed_m_s: 0.021724, curvature_1_m: -8.87854, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0210144, curvature_1_m: -17.449, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 75.0, speed_m_s: 0.0284687, curvature_1_m: -16.667, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0302602, curvature_1_m: -25.1533, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 125.0, speed_m_s: 0.0391299, curvature_1_m: -26.2079, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0523876, curvature_1_m: -22.5498, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 175.0, speed_m_s: 0.0553887, curvature_1_m: -22.6255, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0747316, curvature_1_m: -19.4624, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 225.0, speed_m_s: 0.0707046, curvature_1_m: -19.9746, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.0967141, curvature_1_m: -23.4934, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.100993, curvature_1_m: 22.5632, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -225.0, speed_m_s: 0.0832935, curvature_1_m: 24.1611, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0730516, curvature_1_m: 21.0168, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -175.0, speed_m_s: 0.0669454, curvature_1_m: 20.3766, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0499364, curvature_1_m: 24.4898, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -125.0, speed_m_s: 0.0457614, curvature_1_m: 18.5488, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0328655, curvature_1_m: 24.4822, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -75.0, speed_m_s: 0.0307536, curvature_1_m: 15.36, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0259868, curvature_1_m: 14.3109, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -25.0, speed_m_s: 0.0247893, curvature_1_m: 8.35986, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0241204, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 25.0, speed_m_s: 0.0247893, curvature_1_m: -8.35986, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0259868, curvature_1_m: -14.3109, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 75.0, speed_m_s: 0.0307536, curvature_1_m: -15.36, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0328655, curvature_1_m: -24.4822, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 125.0, speed_m_s: 0.0457614, curvature_1_m: -18.5488, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0499364, curvature_1_m: -24.4898, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 175.0, speed_m_s: 0.0669454, curvature_1_m: -20.3766, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0730516, curvature_1_m: -21.0168, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 225.0, speed_m_s: 0.0832935, curvature_1_m: -24.1611, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.100993, curvature_1_m: -22.5632, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.11037, curvature_1_m: 21.3943, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -225.0, speed_m_s: 0.0648289, curvature_1_m: 35.656, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.072842, curvature_1_m: 25.1582, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -175.0, speed_m_s: 0.0645514, curvature_1_m: 25.1339, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0552994, curvature_1_m: 24.0102, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -125.0, speed_m_s: 0.0524848, curvature_1_m: 20.9372, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0384417, curvature_1_m: 24.8606, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -75.0, speed_m_s: 0.0350537, curvature_1_m: 21.6511, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0290172, curvature_1_m: 16.6854, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -25.0, speed_m_s: 0.0309769, curvature_1_m: 6.67253, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0272128, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 25.0, speed_m_s: 0.0309769, curvature_1_m: -6.67253, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0290172, curvature_1_m: -16.6854, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 75.0, speed_m_s: 0.0350537, curvature_1_m: -21.6511, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0384417, curvature_1_m: -24.8606, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 125.0, speed_m_s: 0.0524848, curvature_1_m: -20.9372, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0552994, curvature_1_m: -24.0102, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 175.0, speed_m_s: 0.0645514, curvature_1_m: -25.1339, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.072842, curvature_1_m: -25.1582, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 225.0, speed_m_s: 0.0648289, curvature_1_m: -35.656, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.11037, curvature_1_m: -21.3943, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.099907, curvature_1_m: 29.9488, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -225.0, speed_m_s: 0.0706207, curvature_1_m: 37.6522, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0643217, curvature_1_m: 30.0803, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -175.0, speed_m_s: 0.0696645, curvature_1_m: 29.4969, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0675027, curvature_1_m: 25.0665, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -125.0, speed_m_s: 0.0573944, curvature_1_m: 22.8307, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0479237, curvature_1_m: 20.5456, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -75.0, speed_m_s: 0.0406976, curvature_1_m: 17.5987, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0388401, curvature_1_m: 12.3655, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -25.0, speed_m_s: 0.0366175, curvature_1_m: 5.43745, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0351461, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 25.0, speed_m_s: 0.0366175, curvature_1_m: -5.43745, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0388401, curvature_1_m: -12.3655, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 75.0, speed_m_s: 0.0406976, curvature_1_m: -17.5987, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0479237, curvature_1_m: -20.5456, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 125.0, speed_m_s: 0.0573944, curvature_1_m: -22.8307, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0675027, curvature_1_m: -25.0665, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 175.0, speed_m_s: 0.0696645, curvature_1_m: -29.4969, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0643217, curvature_1_m: -30.0803, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 225.0, speed_m_s: 0.0706207, curvature_1_m: -37.6522, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.099907, curvature_1_m: -29.9488, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0824878, curvature_1_m: 35.8765, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -225.0, speed_m_s: 0.099988, curvature_1_m: 25.0619, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0776469, curvature_1_m: 26.5365, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -175.0, speed_m_s: 0.0852538, curvature_1_m: 23.343, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0733476, curvature_1_m: 21.9563, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -125.0, speed_m_s: 0.0551211, curvature_1_m: 22.1268, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0463042, curvature_1_m: 24.9972, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -75.0, speed_m_s: 0.0365357, curvature_1_m: 20.7272, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0416299, curvature_1_m: 12.9459, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -25.0, speed_m_s: 0.0394768, curvature_1_m: 6.01255, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0380432, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 25.0, speed_m_s: 0.0394768, curvature_1_m: -6.01255, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0416299, curvature_1_m: -12.9459, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 75.0, speed_m_s: 0.0365357, curvature_1_m: -20.7272, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0463042, curvature_1_m: -24.9972, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 125.0, speed_m_s: 0.0551211, curvature_1_m: -22.1268, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0733476, curvature_1_m: -21.9563, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 175.0, speed_m_s: 0.0852538, curvature_1_m: -23.343, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0776469, curvature_1_m: -26.5365, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 225.0, speed_m_s: 0.099988, curvature_1_m: -25.0619, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0824878, curvature_1_m: -35.8765, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0837848, curvature_1_m: 39.0654, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -225.0, speed_m_s: 0.0690046, curvature_1_m: 40.0594, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.076755, curvature_1_m: 26.6603, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -175.0, speed_m_s: 0.0730163, curvature_1_m: 28.5701, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0690874, curvature_1_m: 25.1398, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -125.0, speed_m_s: 0.0551309, curvature_1_m: 28.0613, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0546081, curvature_1_m: 21.766, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -75.0, speed_m_s: 0.0376703, curvature_1_m: 21.8382, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0487746, curvature_1_m: 9.7276, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -25.0, speed_m_s: 0.0402435, curvature_1_m: 6.66498, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0439193, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 25.0, speed_m_s: 0.0402435, curvature_1_m: -6.66498, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0487746, curvature_1_m: -9.7276, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 75.0, speed_m_s: 0.0376703, curvature_1_m: -21.8382, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0546081, curvature_1_m: -21.766, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 125.0, speed_m_s: 0.0551309, curvature_1_m: -28.0613, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0690874, curvature_1_m: -25.1398, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 175.0, speed_m_s: 0.0730163, curvature_1_m: -28.5701, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.076755, curvature_1_m: -26.6603, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 225.0, speed_m_s: 0.0690046, curvature_1_m: -40.0594, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0837848, curvature_1_m: -39.0654, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.119512, curvature_1_m: 23.8604, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -225.0, speed_m_s: 0.0766084, curvature_1_m: 26.8305, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0726812, curvature_1_m: 26.1442, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -175.0, speed_m_s: 0.0741035, curvature_1_m: 35.0264, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0524092, curvature_1_m: 35.1947, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -125.0, speed_m_s: 0.0757995, curvature_1_m: 22.1152, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0510805, curvature_1_m: 19.9409, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -75.0, speed_m_s: 0.0463443, curvature_1_m: 18.609, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.052699, curvature_1_m: 12.1501, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -25.0, speed_m_s: 0.0506006, curvature_1_m: 6.41916, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.0497229, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 25.0, speed_m_s: 0.0506006, curvature_1_m: -6.41916, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.052699, curvature_1_m: -12.1501, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 75.0, speed_m_s: 0.0463443, curvature_1_m: -18.609, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0510805, curvature_1_m: -19.9409, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 125.0, speed_m_s: 0.0757995, curvature_1_m: -22.1152, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0524092, curvature_1_m: -35.1947, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 175.0, speed_m_s: 0.0741035, curvature_1_m: -35.0264, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0726812, curvature_1_m: -26.1442, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 225.0, speed_m_s: 0.0766084, curvature_1_m: -26.8305, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.119512, curvature_1_m: -23.8604, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0591971, curvature_1_m: 17.9219, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -225.0, speed_m_s: 0.0708282, curvature_1_m: 38.5773, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.10255, curvature_1_m: 25.2262, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -175.0, speed_m_s: 0.065303, curvature_1_m: 22.3856, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0658745, curvature_1_m: 30.5424, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -125.0, speed_m_s: 0.0689444, curvature_1_m: 20.8415, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0698121, curvature_1_m: 18.2294, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -75.0, speed_m_s: 0.0547033, curvature_1_m: 18.0234, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.0546755, curvature_1_m: 12.1131, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -25.0, speed_m_s: 0.0649328, curvature_1_m: 6.05651, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.0596704, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 25.0, speed_m_s: 0.0649328, curvature_1_m: -6.05651, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.0546755, curvature_1_m: -12.1131, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 75.0, speed_m_s: 0.0547033, curvature_1_m: -18.0234, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0698121, curvature_1_m: -18.2294, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 125.0, speed_m_s: 0.0689444, curvature_1_m: -20.8415, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0658745, curvature_1_m: -30.5424, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 175.0, speed_m_s: 0.065303, curvature_1_m: -22.3856, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.10255, curvature_1_m: -25.2262, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 225.0, speed_m_s: 0.0708282, curvature_1_m: -38.5773, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0591971, curvature_1_m: -17.9219, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.122455, curvature_1_m: 27.7209, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -225.0, speed_m_s: 0.0540588, curvature_1_m: 41.842, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0551104, curvature_1_m: 51.2241, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -175.0, speed_m_s: 0.0771328, curvature_1_m: 17.8466, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0586676, curvature_1_m: 30.2101, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -125.0, speed_m_s: 0.0625821, curvature_1_m: 25.7616, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0640694, curvature_1_m: 16.2763, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -75.0, speed_m_s: 0.0718324, curvature_1_m: 15.523, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.0754883, curvature_1_m: 10.4469, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -25.0, speed_m_s: 0.0703785, curvature_1_m: 5.43621, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.0657338, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 25.0, speed_m_s: 0.0703785, curvature_1_m: -5.43621, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.0754883, curvature_1_m: -10.4469, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 75.0, speed_m_s: 0.0718324, curvature_1_m: -15.523, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0640694, curvature_1_m: -16.2763, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 125.0, speed_m_s: 0.0625821, curvature_1_m: -25.7616, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0586676, curvature_1_m: -30.2101, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 175.0, speed_m_s: 0.0771328, curvature_1_m: -17.8466, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0551104, curvature_1_m: -51.2241, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 225.0, speed_m_s: 0.0540588, curvature_1_m: -41.842, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.122455, curvature_1_m: -27.7209, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0553728, curvature_1_m: 49.407, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -225.0, speed_m_s: 0.0869235, curvature_1_m: 43.5381, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0748111, curvature_1_m: 40.8188, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -175.0, speed_m_s: 0.0696947, curvature_1_m: 41.7562, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0589427, curvature_1_m: 35.5756, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -125.0, speed_m_s: 0.0720006, curvature_1_m: 29.567, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.0669946, curvature_1_m: 23.1337, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -75.0, speed_m_s: 0.0755244, curvature_1_m: 15.6024, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.0785274, curvature_1_m: 9.57058, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -25.0, speed_m_s: 0.0660401, curvature_1_m: 5.02615, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.069977, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 25.0, speed_m_s: 0.0660401, curvature_1_m: -5.02615, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.0785274, curvature_1_m: -9.57058, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 75.0, speed_m_s: 0.0755244, curvature_1_m: -15.6024, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.0669946, curvature_1_m: -23.1337, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 125.0, speed_m_s: 0.0720006, curvature_1_m: -29.567, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0589427, curvature_1_m: -35.5756, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 175.0, speed_m_s: 0.0696947, curvature_1_m: -41.7562, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0748111, curvature_1_m: -40.8188, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 225.0, speed_m_s: 0.0869235, curvature_1_m: -43.5381, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0553728, curvature_1_m: -49.407, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0728631, curvature_1_m: 17.2723, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -225.0, speed_m_s: 0.0747664, curvature_1_m: 40.9922, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0547375, curvature_1_m: 42.7929, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -175.0, speed_m_s: 0.0569727, curvature_1_m: 49.4327, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0754491, curvature_1_m: 26.2318, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -125.0, speed_m_s: 0.0734312, curvature_1_m: 30.8544, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.0668753, curvature_1_m: 21.4096, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -75.0, speed_m_s: 0.083841, curvature_1_m: 14.1568, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.0738769, curvature_1_m: 9.50814, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -25.0, speed_m_s: 0.0829525, curvature_1_m: 4.74937, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.0827698, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 25.0, speed_m_s: 0.0829525, curvature_1_m: -4.74937, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.0738769, curvature_1_m: -9.50814, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 75.0, speed_m_s: 0.083841, curvature_1_m: -14.1568, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.0668753, curvature_1_m: -21.4096, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 125.0, speed_m_s: 0.0734312, curvature_1_m: -30.8544, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0754491, curvature_1_m: -26.2318, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 175.0, speed_m_s: 0.0569727, curvature_1_m: -49.4327, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0547375, curvature_1_m: -42.7929, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 225.0, speed_m_s: 0.0747664, curvature_1_m: -40.9922, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0728631, curvature_1_m: -17.2723, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0566994, curvature_1_m: 37.6276, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -225.0, speed_m_s: 0.0587865, curvature_1_m: 43.8604, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0700175, curvature_1_m: 33.8281, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -175.0, speed_m_s: 0.0542934, curvature_1_m: 42.3539, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0738066, curvature_1_m: 25.755, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -125.0, speed_m_s: 0.0657977, curvature_1_m: 36.4059, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.0895717, curvature_1_m: 14.4224, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -75.0, speed_m_s: 0.075766, curvature_1_m: 17.1419, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.0723619, curvature_1_m: 11.5437, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -25.0, speed_m_s: 0.084637, curvature_1_m: 5.52304, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.0842816, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 25.0, speed_m_s: 0.084637, curvature_1_m: -5.52304, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.0723619, curvature_1_m: -11.5437, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 75.0, speed_m_s: 0.075766, curvature_1_m: -17.1419, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.0895717, curvature_1_m: -14.4224, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 125.0, speed_m_s: 0.0657977, curvature_1_m: -36.4059, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0738066, curvature_1_m: -25.755, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 175.0, speed_m_s: 0.0542934, curvature_1_m: -42.3539, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0700175, curvature_1_m: -33.8281, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 225.0, speed_m_s: 0.0587865, curvature_1_m: -43.8604, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0566994, curvature_1_m: -37.6276, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 5.03164, speed_m_s: 0.00796303}
  curvature_1_m:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [13.984621064189005, 13.984621064189005, 13.984621064189005, 13.984621064189005, 13.385001589624249, -13.38500158962448,
      -13.984621064189014, -13.984621064189014, -13.984621064189014, -13.984621064189014]
    - [18.3356990883858, 18.3356990883858, 18.3356990883858, 18.3356990883858, 14.237793208453766, -14.237793208453674, -18.33569908838576,
      -18.33569908838576, -18.33569908838576, -18.33569908838576]
    - [23.49350039652444, 23.49350039652444, 23.49350039652444, 23.49350039652444, 13.495111364603904, -13.4951113646039,
      -23.49350039652447, -23.49350039652447, -23.49350039652447, -23.49350039652447]
    - [32.00463399177643, 31.841854541041666, 29.196171264261054, 24.04819161335119, 10.233869189514856, -10.233869189514865,
      -24.0481916133512, -29.19617126426108, -31.841854541041705, -32.004633991776416]
    - [39.845207697152716, 39.845207697152716, 36.19533835588559, 23.36426216683863, 7.390887582864282, -7.390887582864398,
      -23.36426216683873, -36.19533835588566, -39.84520769715275, -39.84520769715275]
    - [42.80575407615384, 42.80575407615384, 39.4725683668746, 24.21591234502394, 7.158385680475984, -7.158385680476009, -24.215912345023998,
      -39.4725683668746, -42.80575407615381, -42.80575407615381]
  speed_m_s:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [0.09815824779430854, 0.07605839519722865, 0.046453806727452224, 0.0186547319799219, 0.002525236823753968, 0.0025252368237543843,
      0.018654731979921818, 0.046453806727451336, 0.07605839519722832, 0.09815824779430854]
    - [0.10613219045911697, 0.08017226328520527, 0.051603854300906596, 0.02288354674873254, 0.006169843215603911, 0.00616984321560389,
      0.0228835467487327, 0.05160385430090626, 0.08017226328520463, 0.10613219045911655]
    - [0.10200317299773753, 0.081919676056666, 0.06313443959032641, 0.03622767849184857, 0.01890778776525548, 0.018907787765255563,
      0.03622767849184849, 0.06313443959032634, 0.08191967605666592, 0.10200317299773745]
    - [0.08732890701208762, 0.07907381005913158, 0.0721263655860722, 0.0558986114551299, 0.04570324710821776, 0.045703247108217576,
      0.05589861145513003, 0.07212636558607215, 0.07907381005913167, 0.08732890701208768]
    - [0.07308983882232095, 0.07120717186147443, 0.07010521121303148, 0.07047115989437647, 0.07403358635899741, 0.07403358635899737,
      0.07047115989437608, 0.0701052112130313, 0.0712071718614746, 0.07308983882232115]
    - [0.05903709963778348, 0.0619827312983943, 0.06602388225134644, 0.07602180914449166, 0.08554984479469431, 0.08554984479469424,
      0.07602180914449147, 0.06602388225134617, 0.0619827312983946, 0.059037099637783655]
  residuals:
    curvature_1_m: [-7.044, -4.427, -1.864, -1.176, 0.7046, 0.31, 3.262, 4.629, 11.29, 12.54, 1.096e-13, -12.54, -11.29, -4.629,
      -3.262, -0.31, -0.7046, 1.176, 1.864, 4.427, 7.044, -5.19, -4.089, -1.61, -0.9513, -0.000776, 3.46, 5.748, 8.074, 8.644,
      6.204, 3.85e-14, -6.204, -8.644, -8.074, -5.748, -3.46, 0.000776, 0.9513, 1.61, 4.089, 5.19, -5.001, -3.925, -3.848,
      0.7174, 2.389, 3.43, 5.742, 4.255, 8.969, 6.56, -1.773e-15, -6.56, -8.969, -4.255, -5.742, -3.43, -2.389, -0.7174, 3.848,
      3.925, 5.001, -5.114, -3.427, -0.9342, 0.6369, -0.5807, -0.9193, -0.815, 4.442, 2.959, 1.57, -1.924e-14, -1.57, -2.959,
      -4.442, 0.815, 0.9193, 0.5807, -0.6369, 0.9342, 3.427, 5.114, -4.791, -1.904, -1.843, 0.9724, -0.04081, -1.079, 3.095,
      0.07764, 3.117, 2.646, -2.051e-14, -2.646, -3.117, -0.07764, -3.095, 1.079, 0.04081, -0.9724, 1.843, 1.904, 4.791, 0.3776,
      -3.065, -3.418, -0.04599, 0.1941, 4.574, 4.986, -0.9238, 3.957, 1.4, -1.461e-14, -1.4, -3.957, 0.9238, -4.986, -4.574,
      -0.1941, 0.04599, 3.418, 3.065, -0.3776, -2.082, -0.3523, -3.222, -3.503, 1.1, -3.905, 3.772, -2.459, 0.8392, 0.9731,
      -7.994e-15, -0.9731, -0.8392, 2.459, -3.772, 3.905, -1.1, 3.503, 3.222, 0.3523, 2.082, -4.817, 9.646, -0.427, 0.108,
      -0.2986, -2.179, 3.778, 3.752, 3.337, -0.5716, -3.814e-15, 0.5716, -3.337, -3.752, -3.778, 2.179, 0.2986, -0.108, 0.427,
      -9.646, 4.817, 2.116, 10.1, 3.13, 3.347, -0.08638, -0.828, -0.7713, -0.2561, -0.7717, -1.62, 7.494e-16, 1.62, 0.7717,
      0.2561, 0.7713, 0.828, 0.08638, -3.347, -3.13, -10.1, -2.116, 6.352, -4.101, -1.831, -3.945, -4.005, -1.992, 3.554,
      3.018, 0.0939, -0.8202, 5.496e-15, 0.8202, -0.0939, -3.018, -3.554, 1.992, 4.005, 3.945, 1.831, 4.101, -6.352, 7.762,
      9.195, -3.205, 0.08955, -1.636, 3.528, 0.2728, 4.352, -2.78, 0.0874, 1.094e-14, -0.0874, 2.78, -4.352, -0.2728, -3.528,
      1.636, -0.08955, 3.205, -9.195, -7.762, -9.325, -5.849, -5.333, 5.263, 7.561, -2.825, -1.558, 1.4, 0.03064, 0.1207,
      1.86e-14, -0.1207, -0.03064, -1.4, 1.558, 2.825, -7.561, -5.263, 5.333, 5.849, 9.325, -17.24, 3.977, -7.977, -8.766,
      1.982, -4.53, -3.266, 1.112, 0.4001, 0.04681, 2.775e-14, -0.04681, -0.4001, -1.112, 3.266, 4.53, -1.982, 8.766, 7.977,
      -3.977, 17.24, -9.445, 5.271, 16.22, -14.77, 0.6506, -0.09346, -5.253, -1.12, -0.8856, -0.3012, 3.444e-14, 0.3012, 0.8856,
      1.12, 5.253, 0.09346, -0.6506, 14.77, -16.22, -5.271, 9.445, 10.26, 5.006, 3.998, 7.613, 4.946, 3.151, 1.491, -0.8541,
      -1.453, -0.4826, 3.675e-14, 0.4826, 1.453, 0.8541, -1.491, -3.151, -4.946, -7.613, -3.998, -5.006, -10.26, -23.78, 0.5668,
      4.176, 13.74, -5.538, 3.773, -0.4725, -2.245, -1.323, -0.6011, 3.036e-14, 0.6011, 1.323, 2.245, 0.4725, -3.773, 5.538,
      -13.74, -4.176, -0.5668, 23.78, -5.178, 1.669, -6.513, 5.11, -7.226, 8.529, -7.869, 0.6102, 0.7424, 0.2332, 1.221e-14,
      -0.2332, -0.7424, -0.6102, 7.869, -8.529, 7.226, -5.11, 6.513, -1.669, 5.178]
    speed_m_s: [-0.004215, 0.003825, -6.314e-05, 0.002595, -0.001512, 0.002477, 0.0006955, 0.0001971, -0.0003291, 0.0004074,
      0.0008077, 0.0004074, -0.0003291, 0.0001971, 0.0006955, 0.002477, -0.001512, 0.002595, -6.314e-05, 0.003825, -0.004215,
      -0.00375, 0.0003283, -0.002688, 0.001063, 0.0008121, -0.0004122, -0.0004017, -0.0008824, 0.0005503, 0.0007182, -0.0004221,
      0.0007182, 0.0005503, -0.0008824, -0.0004017, -0.0004122, 0.0008121, 0.001063, -0.002688, 0.0003283, -0.00375, 0.003947,
      0.003022, 0.004479, -0.004824, -0.002206, -0.001938, -0.002034, -0.0006465, -0.0003203, -0.0002114, 0.0002507, -0.0002114,
      -0.0003203, -0.0006465, -0.002034, -0.001938, -0.002206, -0.004824, 0.004479, 0.003022, 0.003947, -0.002479, 0.005363,
      -0.004347, -0.001393, 0.002725, 0.0005056, 0.0004244, -0.001285, 0.001644, 0.000888, 0.001532, 0.000888, 0.001644, -0.001285,
      0.0004244, 0.0005056, 0.002725, -0.001393, -0.004347, 0.005363, -0.002479, 0.00782, -0.001395, 0.001559, 0.001468, 0.001225,
      0.001718, -0.001334, 0.001146, -0.001711, -0.001454, -0.001622, -0.001454, -0.001711, 0.001146, -0.001334, 0.001718,
      0.001225, 0.001468, 0.001559, -0.001395, 0.00782, -0.004509, -0.01262, 0.004265, -0.004819, 0.001613, -0.002997, -0.00425,
      0.0002929, -0.00238, 0.001291, -0.001584, 0.001291, -0.00238, 0.0002929, -0.00425, -0.002997, 0.001613, -0.004819, 0.004265,
      -0.01262, -0.004509, 0.001774, 0.0001736, 0.001438, 0.004601, -0.00368, 0.0002951, -0.005345, -0.001397, -0.001577,
      7.046e-05, 0.0003526, 7.046e-05, -0.001577, -0.001397, -0.005345, 0.0002951, -0.00368, 0.004601, 0.001438, 0.0001736,
      0.001774, 0.01345, -0.01784, 0.0003217, 0.0002972, -0.0009914, 0.003755, -0.003499, -0.001205, -0.002935, 0.001698,
      -0.001173, 0.001698, -0.002935, -0.001205, -0.003499, 0.003755, -0.0009914, 0.0002972, 0.0003217, -0.01784, 0.01345,
      0.005557, -0.01134, -0.008845, 0.003744, 0.008713, 0.005473, 0.002203, 0.0001666, 0.00224, 0.002455, 0.001799, 0.002455,
      0.00224, 0.0001666, 0.002203, 0.005473, 0.008713, 0.003744, -0.008845, -0.01134, 0.005557, -0.009022, 0.019, 0.004116,
      0.01793, 0.01224, 7.112e-05, -0.003264, -0.008464, 7.748e-05, 5.883e-05, -0.0006612, 5.883e-05, 7.748e-05, -0.008464,
      -0.003264, 7.112e-05, 0.01224, 0.01793, 0.004116, 0.019, -0.009022, -0.004629, -0.01072, 0.003161, 0.00456, 0.005853,
      -0.002989, 0.001103, -0.01203, 0.001925, -0.004851, -0.0005889, -0.004851, 0.001925, -0.01203, 0.001103, -0.002989,
      0.005853, 0.00456, 0.003161, -0.01072, -0.004629, 0.03444, -0.001561, -0.0006537, 0.00481, -0.01276, 0.01466, -0.006469,
      -0.008312, 0.0001652, -0.0006396, -0.001085, -0.0006396, 0.0001652, -0.008312, -0.006469, 0.01466, -0.01276, 0.00481,
      -0.0006537, -0.001561, 0.03444, -0.02221, -0.005418, 0.02985, -0.004497, -0.001002, 0.004869, 0.008138, -0.005139, -0.003891,
      0.007121, 0.00211, 0.007121, -0.003891, -0.005139, 0.008138, 0.004869, -0.001002, -0.004497, 0.02985, -0.005418, -0.02221,
      0.04525, -0.01975, -0.01648, 0.007227, -0.009629, -0.004278, -0.001709, 0.006707, 0.0107, 0.005753, 0.00116, 0.005753,
      0.0107, 0.006707, -0.001709, -0.004278, -0.009629, 0.007227, -0.01648, -0.01975, 0.04525, -0.01686, 0.01622, 0.004899,
      0.0001569, -0.01042, 0.002588, -0.002763, 0.005161, 0.007511, -0.005447, -0.001669, -0.005447, 0.007511, 0.005161, -0.002763,
      0.002588, -0.01042, 0.0001569, 0.004899, 0.01622, -0.01686, 0.006614, 0.007994, -0.01281, -0.01165, 0.005444, 0.001779,
      -0.00663, 0.008422, -0.003213, 0.004753, 0.004197, 0.004753, -0.003213, 0.008422, -0.00663, 0.001779, 0.005444, -0.01165,
      -0.01281, 0.007994, 0.006614, -0.002338, -0.003071, 0.005612, -0.01279, 0.003647, -0.007702, 0.01266, -0.004386, -0.01047,
      6.775e-05, -0.0008713, 6.775e-05, -0.01047, -0.004386, 0.01266, -0.007702, 0.003647, -0.01279, 0.005612, -0.003071,
      -0.002338]
