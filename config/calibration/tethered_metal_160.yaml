# Calibration table of the turning-radius lookup: robot tethered, substrate metal, 160 Hz square. Written by `calibrate` (docs/calibration.md).
format: footpad_robot/calibration_table/1
robot: tethered
substrate: metal
frequency_hz: 160.0
waveform: square
min_speed_m_s: 0.0006
provenance:
  command: calibrate --robot tethered --substrate metal --freq 160 --seconds 6 --out config/calibration/tethered_metal_160.yaml
  vpp: [100.0, 125.0, 150.0, 175.0, 200.0, 225.0, 250.0, 275.0, 300.0, 325.0, 350.0, 375.0, 400.0, 425.0, 450.0, 475.0, 500.0]
  bias_v: [-250.0, -225.0, -200.0, -175.0, -150.0, -125.0, -100.0, -75.0, -50.0, -25.0, 0.0, 25.0, 50.0, 75.0, 100.0, 125.0,
    150.0, 175.0, 200.0, 225.0, 250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 2
  run_time_s: 9.2
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.000123591, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -225.0, speed_m_s: 0.000193152, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.000252566, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -175.0, speed_m_s: 0.00150869, curvature_1_m: -2.75521, direction: cw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.00559209, curvature_1_m: 23.582, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -125.0, speed_m_s: 0.0138339, curvature_1_m: 62.6132, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0209927, curvature_1_m: 83.0167, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -75.0, speed_m_s: 0.0203501, curvature_1_m: 80.1596, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.0113046, curvature_1_m: 66.9052, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -25.0, speed_m_s: 0.0076833, curvature_1_m: 47.5421, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.0074899, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 25.0, speed_m_s: 0.0076833, curvature_1_m: -47.5421, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.0113046, curvature_1_m: -66.9052, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 75.0, speed_m_s: 0.0203501, curvature_1_m: -80.1596, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0209927, curvature_1_m: -83.0167, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 125.0, speed_m_s: 0.0138339, curvature_1_m: -62.6132, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.00559209, curvature_1_m: -23.582, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 175.0, speed_m_s: 0.00150869, curvature_1_m: 2.75521, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.000252566, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 225.0, speed_m_s: 0.000193152, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.000123591, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.000281154, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -225.0, speed_m_s: 0.00034229, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00143296, curvature_1_m: -1.09753, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -175.0, speed_m_s: 0.00496875, curvature_1_m: 24.76, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0133165, curvature_1_m: 59.5276, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -125.0, speed_m_s: 0.0220696, curvature_1_m: 86.4322, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0287279, curvature_1_m: 90.9783, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -75.0, speed_m_s: 0.0256762, curvature_1_m: 83.5645, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0136269, curvature_1_m: 57.2857, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -25.0, speed_m_s: 0.0100173, curvature_1_m: 36.1509, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.00987818, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 25.0, speed_m_s: 0.0100173, curvature_1_m: -36.1509, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0136269, curvature_1_m: -57.2857, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 75.0, speed_m_s: 0.0256762, curvature_1_m: -83.5645, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0287279, curvature_1_m: -90.9783, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 125.0, speed_m_s: 0.0220696, curvature_1_m: -86.4322, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0133165, curvature_1_m: -59.5276, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 175.0, speed_m_s: 0.00496875, curvature_1_m: -24.76, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00143296, curvature_1_m: 1.09753, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 225.0, speed_m_s: 0.00034229, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.000281154, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.000384681, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 150.0, bias_v: -225.0, speed_m_s: 0.00120547, curvature_1_m: 2.28228, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.00397725, curvature_1_m: 25.6577, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -175.0, speed_m_s: 0.0114798, curvature_1_m: 61.3859, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0203134, curvature_1_m: 83.1586, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -125.0, speed_m_s: 0.0313473, curvature_1_m: 94.6606, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0363471, curvature_1_m: 94.2964, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -75.0, speed_m_s: 0.0312538, curvature_1_m: 84.829, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0165813, curvature_1_m: 49.5801, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -25.0, speed_m_s: 0.0137152, curvature_1_m: 28.2866, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.017813, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 25.0, speed_m_s: 0.0137152, curvature_1_m: -28.2866, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0165813, curvature_1_m: -49.5801, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 75.0, speed_m_s: 0.0312538, curvature_1_m: -84.829, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0363471, curvature_1_m: -94.2964, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 125.0, speed_m_s: 0.0313473, curvature_1_m: -94.6606, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0203134, curvature_1_m: -83.1586, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 175.0, speed_m_s: 0.0114798, curvature_1_m: -61.3859, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.00397725, curvature_1_m: -25.6577, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 225.0, speed_m_s: 0.00120547, curvature_1_m: -2.28228, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.000384681, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.00095019, curvature_1_m: 9.32686, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -225.0, speed_m_s: 0.00295468, curvature_1_m: 27.405, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.00889944, curvature_1_m: 63.5427, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -175.0, speed_m_s: 0.018195, curvature_1_m: 80.0635, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0283603, curvature_1_m: 94.0141, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -125.0, speed_m_s: 0.0404864, curvature_1_m: 97.96, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0438119, curvature_1_m: 95.7352, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -75.0, speed_m_s: 0.0370765, curvature_1_m: 84.9653, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0222429, curvature_1_m: 46.2107, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -25.0, speed_m_s: 0.0176662, curvature_1_m: 22.2244, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0180729, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 25.0, speed_m_s: 0.0176662, curvature_1_m: -22.2244, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0222429, curvature_1_m: -46.2107, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 75.0, speed_m_s: 0.0370765, curvature_1_m: -84.9653, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0438119, curvature_1_m: -95.7352, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 125.0, speed_m_s: 0.0404864, curvature_1_m: -97.96, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0283603, curvature_1_m: -94.0141, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 175.0, speed_m_s: 0.018195, curvature_1_m: -80.0635, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.00889944, curvature_1_m: -63.5427, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 225.0, speed_m_s: 0.00295468, curvature_1_m: -27.405, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.00095019, curvature_1_m: -9.32686, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.00209962, curvature_1_m: 31.2852, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -225.0, speed_m_s: 0.00658777, curvature_1_m: 66.9007, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.015871, curvature_1_m: 82.7766, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -175.0, speed_m_s: 0.0248819, curvature_1_m: 91.5045, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0368199, curvature_1_m: 98.351, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -125.0, speed_m_s: 0.0491764, curvature_1_m: 99.4443, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0510727, curvature_1_m: 96.2393, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -75.0, speed_m_s: 0.0431206, curvature_1_m: 84.4, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0304767, curvature_1_m: 44.2533, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -25.0, speed_m_s: 0.0254521, curvature_1_m: 20.159, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.022633, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 25.0, speed_m_s: 0.0254521, curvature_1_m: -20.159, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0304767, curvature_1_m: -44.2533, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 75.0, speed_m_s: 0.0431206, curvature_1_m: -84.4, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0510727, curvature_1_m: -96.2393, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 125.0, speed_m_s: 0.0491764, curvature_1_m: -99.4443, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0368199, curvature_1_m: -98.351, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 175.0, speed_m_s: 0.0248819, curvature_1_m: -91.5045, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.015871, curvature_1_m: -82.7766, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 225.0, speed_m_s: 0.00658777, curvature_1_m: -66.9007, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.00209962, curvature_1_m: -31.2852, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.00472253, curvature_1_m: 72.8008, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -225.0, speed_m_s: 0.0127666, curvature_1_m: 86.9682, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0218465, curvature_1_m: 92.2785, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -175.0, speed_m_s: 0.0319929, curvature_1_m: 96.7521, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0450871, curvature_1_m: 100.27, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -125.0, speed_m_s: 0.0573026, curvature_1_m: 100.075, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0580845, curvature_1_m: 96.1797, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -75.0, speed_m_s: 0.0493459, curvature_1_m: 83.3382, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0418734, curvature_1_m: 48.8612, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -25.0, speed_m_s: 0.0343909, curvature_1_m: 17.9694, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0329294, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 25.0, speed_m_s: 0.0343909, curvature_1_m: -17.9694, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0418734, curvature_1_m: -48.8612, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 75.0, speed_m_s: 0.0493459, curvature_1_m: -83.3382, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0580845, curvature_1_m: -96.1797, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 125.0, speed_m_s: 0.0573026, curvature_1_m: -100.075, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0450871, curvature_1_m: -100.27, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 175.0, speed_m_s: 0.0319929, curvature_1_m: -96.7521, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0218465, curvature_1_m: -92.2785, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 225.0, speed_m_s: 0.0127666, curvature_1_m: -86.9682, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.00472253, curvature_1_m: -72.8008, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.00986835, curvature_1_m: 92.1582, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -225.0, speed_m_s: 0.0193563, curvature_1_m: 96.4172, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0280371, curvature_1_m: 96.7389, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -175.0, speed_m_s: 0.0390587, curvature_1_m: 99.3116, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.05287, curvature_1_m: 101.126, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -125.0, speed_m_s: 0.0648008, curvature_1_m: 100.224, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0648003, curvature_1_m: 95.7177, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -75.0, speed_m_s: 0.0557034, curvature_1_m: 81.883, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0494126, curvature_1_m: 55.1407, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -25.0, speed_m_s: 0.04988, curvature_1_m: 18.5469, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0466301, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 25.0, speed_m_s: 0.04988, curvature_1_m: -18.5469, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0494126, curvature_1_m: -55.1407, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 75.0, speed_m_s: 0.0557034, curvature_1_m: -81.883, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0648003, curvature_1_m: -95.7177, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 125.0, speed_m_s: 0.0648008, curvature_1_m: -100.224, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.05287, curvature_1_m: -101.126, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 175.0, speed_m_s: 0.0390587, curvature_1_m: -99.3116, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0280371, curvature_1_m: -96.7389, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 225.0, speed_m_s: 0.0193563, curvature_1_m: -96.4172, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.00986835, curvature_1_m: -92.1582, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0164921, curvature_1_m: 99.8051, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -225.0, speed_m_s: 0.0250938, curvature_1_m: 99.4637, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0341825, curvature_1_m: 99.2193, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -175.0, speed_m_s: 0.0458216, curvature_1_m: 100.581, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.060013, curvature_1_m: 101.44, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -125.0, speed_m_s: 0.0716275, curvature_1_m: 100.048, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.071171, curvature_1_m: 94.9238, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -75.0, speed_m_s: 0.0621405, curvature_1_m: 80.086, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0566876, curvature_1_m: 52.5393, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -25.0, speed_m_s: 0.0598247, curvature_1_m: 22.4621, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0650299, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 25.0, speed_m_s: 0.0598247, curvature_1_m: -22.4621, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0566876, curvature_1_m: -52.5393, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 75.0, speed_m_s: 0.0621405, curvature_1_m: -80.086, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.071171, curvature_1_m: -94.9238, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 125.0, speed_m_s: 0.0716275, curvature_1_m: -100.048, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.060013, curvature_1_m: -101.44, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 175.0, speed_m_s: 0.0458216, curvature_1_m: -100.581, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0341825, curvature_1_m: -99.2193, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 225.0, speed_m_s: 0.0250938, curvature_1_m: -99.4637, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0164921, curvature_1_m: -99.8051, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0229354, curvature_1_m: 102.517, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -225.0, speed_m_s: 0.0306281, curvature_1_m: 100.911, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0401286, curvature_1_m: 100.575, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -175.0, speed_m_s: 0.0521313, curvature_1_m: 101.167, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0664403, curvature_1_m: 101.423, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -125.0, speed_m_s: 0.0777604, curvature_1_m: 99.6138, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0771557, curvature_1_m: 93.8234, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -75.0, speed_m_s: 0.0686122, curvature_1_m: 77.9659, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0643373, curvature_1_m: 49.809, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -25.0, speed_m_s: 0.0692822, curvature_1_m: 20.2449, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0724931, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 25.0, speed_m_s: 0.0692822, curvature_1_m: -20.2449, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0643373, curvature_1_m: -49.809, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 75.0, speed_m_s: 0.0686122, curvature_1_m: -77.9659, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0771557, curvature_1_m: -93.8234, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 125.0, speed_m_s: 0.0777604, curvature_1_m: -99.6138, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0664403, curvature_1_m: -101.423, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 175.0, speed_m_s: 0.0521313, curvature_1_m: -101.167, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0401286, curvature_1_m: -100.575, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 225.0, speed_m_s: 0.0306281, curvature_1_m: -100.911, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0229354, curvature_1_m: -102.517, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0284688, curvature_1_m: 103.424, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -225.0, speed_m_s: 0.0360082, curvature_1_m: 101.863, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.045747, curvature_1_m: 101.278, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -175.0, speed_m_s: 0.057902, curvature_1_m: 101.344, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0721225, curvature_1_m: 101.165, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -125.0, speed_m_s: 0.08318, curvature_1_m: 98.9441, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0827266, curvature_1_m: 92.4183, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -75.0, speed_m_s: 0.0750792, curvature_1_m: 75.5279, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0723185, curvature_1_m: 46.9403, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -25.0, speed_m_s: 0.0777342, curvature_1_m: 18.9848, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0796541, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 25.0, speed_m_s: 0.0777342, curvature_1_m: -18.9848, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0723185, curvature_1_m: -46.9403, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 75.0, speed_m_s: 0.0750792, curvature_1_m: -75.5279, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0827266, curvature_1_m: -92.4183, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 125.0, speed_m_s: 0.08318, curvature_1_m: -98.9441, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0721225, curvature_1_m: -101.165, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 175.0, speed_m_s: 0.057902, curvature_1_m: -101.344, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.045747, curvature_1_m: -101.278, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 225.0, speed_m_s: 0.0360082, curvature_1_m: -101.863, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0284688, curvature_1_m: -103.424, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0334086, curvature_1_m: 103.738, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -225.0, speed_m_s: 0.0411306, curvature_1_m: 102.422, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0509572, curvature_1_m: 101.579, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -175.0, speed_m_s: 0.0630899, curvature_1_m: 101.239, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0770536, curvature_1_m: 100.699, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -125.0, speed_m_s: 0.0878811, curvature_1_m: 98.0393, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0878671, curvature_1_m: 90.6921, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -75.0, speed_m_s: 0.0815077, curvature_1_m: 72.7673, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0805834, curvature_1_m: 43.9137, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -25.0, speed_m_s: 0.085444, curvature_1_m: 18.1527, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0866382, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 25.0, speed_m_s: 0.085444, curvature_1_m: -18.1527, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0805834, curvature_1_m: -43.9137, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 75.0, speed_m_s: 0.0815077, curvature_1_m: -72.7673, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0878671, curvature_1_m: -90.6921, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 125.0, speed_m_s: 0.0878811, curvature_1_m: -98.0393, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0770536, curvature_1_m: -100.699, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 175.0, speed_m_s: 0.0630899, curvature_1_m: -101.239, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0509572, curvature_1_m: -101.579, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 225.0, speed_m_s: 0.0411306, curvature_1_m: -102.422, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0334086, curvature_1_m: -103.738, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0382146, curvature_1_m: 103.959, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -225.0, speed_m_s: 0.0459378, curvature_1_m: 102.708, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0557147, curvature_1_m: 101.611, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -175.0, speed_m_s: 0.0676796, curvature_1_m: 100.914, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0812522, curvature_1_m: 100.031, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -125.0, speed_m_s: 0.0918821, curvature_1_m: 96.8799, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.092573, curvature_1_m: 88.6224, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -75.0, speed_m_s: 0.0878672, curvature_1_m: 69.6747, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.0890959, curvature_1_m: 40.7609, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -25.0, speed_m_s: 0.0923263, curvature_1_m: 17.4703, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.0925259, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 25.0, speed_m_s: 0.0923263, curvature_1_m: -17.4703, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.0890959, curvature_1_m: -40.7609, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 75.0, speed_m_s: 0.0878672, curvature_1_m: -69.6747, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.092573, curvature_1_m: -88.6224, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 125.0, speed_m_s: 0.0918821, curvature_1_m: -96.8799, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0812522, curvature_1_m: -100.031, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 175.0, speed_m_s: 0.0676796, curvature_1_m: -100.914, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0557147, curvature_1_m: -101.611, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 225.0, speed_m_s: 0.0459378, curvature_1_m: -102.708, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0382146, curvature_1_m: -103.959, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0427617, curvature_1_m: 104.097, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -225.0, speed_m_s: 0.0503849, curvature_1_m: 102.799, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0599979, curvature_1_m: 101.44, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -175.0, speed_m_s: 0.0716752, curvature_1_m: 100.391, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0847503, curvature_1_m: 99.1459, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -125.0, speed_m_s: 0.0951997, curvature_1_m: 95.4391, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0968476, curvature_1_m: 86.1795, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -75.0, speed_m_s: 0.0941237, curvature_1_m: 66.2401, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.0966536, curvature_1_m: 38.5486, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -25.0, speed_m_s: 0.0987358, curvature_1_m: 16.8068, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.0992006, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 25.0, speed_m_s: 0.0987358, curvature_1_m: -16.8068, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.0966536, curvature_1_m: -38.5486, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 75.0, speed_m_s: 0.0941237, curvature_1_m: -66.2401, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0968476, curvature_1_m: -86.1795, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 125.0, speed_m_s: 0.0951997, curvature_1_m: -95.4391, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0847503, curvature_1_m: -99.1459, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 175.0, speed_m_s: 0.0716752, curvature_1_m: -100.391, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0599979, curvature_1_m: -101.44, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 225.0, speed_m_s: 0.0503849, curvature_1_m: -102.799, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0427617, curvature_1_m: -104.097, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0470083, curvature_1_m: 104.149, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -225.0, speed_m_s: 0.0544456, curvature_1_m: 102.742, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0638016, curvature_1_m: 101.1, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -175.0, speed_m_s: 0.075095, curvature_1_m: 99.6747, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0875971, curvature_1_m: 98.0178, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -125.0, speed_m_s: 0.097877, curvature_1_m: 93.6778, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.100694, curvature_1_m: 83.3341, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -75.0, speed_m_s: 0.100343, curvature_1_m: 62.4177, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.103119, curvature_1_m: 36.9731, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -25.0, speed_m_s: 0.104432, curvature_1_m: 16.2906, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.105169, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 25.0, speed_m_s: 0.104432, curvature_1_m: -16.2906, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.103119, curvature_1_m: -36.9731, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 75.0, speed_m_s: 0.100343, curvature_1_m: -62.4177, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.100694, curvature_1_m: -83.3341, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 125.0, speed_m_s: 0.097877, curvature_1_m: -93.6778, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0875971, curvature_1_m: -98.0178, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 175.0, speed_m_s: 0.075095, curvature_1_m: -99.6747, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0638016, curvature_1_m: -101.1, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 225.0, speed_m_s: 0.0544456, curvature_1_m: -102.742, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0470083, curvature_1_m: -104.149, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.050935, curvature_1_m: 104.129, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -225.0, speed_m_s: 0.0581078, curvature_1_m: 102.564, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0671312, curvature_1_m: 100.606, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -175.0, speed_m_s: 0.0779694, curvature_1_m: 98.7546, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0898543, curvature_1_m: 96.6113, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -125.0, speed_m_s: 0.0999583, curvature_1_m: 91.5562, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.104124, curvature_1_m: 80.0522, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -75.0, speed_m_s: 0.10653, curvature_1_m: 58.3494, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.108769, curvature_1_m: 35.4777, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -25.0, speed_m_s: 0.109807, curvature_1_m: 15.7238, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.110437, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 25.0, speed_m_s: 0.109807, curvature_1_m: -15.7238, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.108769, curvature_1_m: -35.4777, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 75.0, speed_m_s: 0.10653, curvature_1_m: -58.3494, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.104124, curvature_1_m: -80.0522, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 125.0, speed_m_s: 0.0999583, curvature_1_m: -91.5562, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0898543, curvature_1_m: -96.6113, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 175.0, speed_m_s: 0.0779694, curvature_1_m: -98.7546, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0671312, curvature_1_m: -100.606, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 225.0, speed_m_s: 0.0581078, curvature_1_m: -102.564, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.050935, curvature_1_m: -104.129, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0545258, curvature_1_m: 104.045, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -225.0, speed_m_s: 0.0613691, curvature_1_m: 102.281, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0700011, curvature_1_m: 99.9593, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -175.0, speed_m_s: 0.0803374, curvature_1_m: 97.613, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0915949, curvature_1_m: 94.884, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -125.0, speed_m_s: 0.101519, curvature_1_m: 89.0155, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.107318, curvature_1_m: 76.2552, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -75.0, speed_m_s: 0.111765, curvature_1_m: 54.9634, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.113406, curvature_1_m: 33.9818, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -25.0, speed_m_s: 0.114658, curvature_1_m: 15.1611, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.11459, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 25.0, speed_m_s: 0.114658, curvature_1_m: -15.1611, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.113406, curvature_1_m: -33.9818, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 75.0, speed_m_s: 0.111765, curvature_1_m: -54.9634, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.107318, curvature_1_m: -76.2552, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 125.0, speed_m_s: 0.101519, curvature_1_m: -89.0155, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0915949, curvature_1_m: -94.884, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 175.0, speed_m_s: 0.0803374, curvature_1_m: -97.613, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0700011, curvature_1_m: -99.9593, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 225.0, speed_m_s: 0.0613691, curvature_1_m: -102.281, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0545258, curvature_1_m: -104.045, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0577729, curvature_1_m: 103.905, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -225.0, speed_m_s: 0.064235, curvature_1_m: 101.899, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0724329, curvature_1_m: 99.1562, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -175.0, speed_m_s: 0.0822454, curvature_1_m: 96.2256, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0928986, curvature_1_m: 92.7887, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -125.0, speed_m_s: 0.102692, curvature_1_m: 85.9821, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.110434, curvature_1_m: 71.8794, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -75.0, speed_m_s: 0.115795, curvature_1_m: 52.1709, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.117425, curvature_1_m: 32.4691, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -25.0, speed_m_s: 0.118852, curvature_1_m: 14.5912, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.118688, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 25.0, speed_m_s: 0.118852, curvature_1_m: -14.5912, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.117425, curvature_1_m: -32.4691, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 75.0, speed_m_s: 0.115795, curvature_1_m: -52.1709, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.110434, curvature_1_m: -71.8794, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 125.0, speed_m_s: 0.102692, curvature_1_m: -85.9821, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0928986, curvature_1_m: -92.7887, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 175.0, speed_m_s: 0.0822454, curvature_1_m: -96.2256, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0724329, curvature_1_m: -99.1562, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 225.0, speed_m_s: 0.064235, curvature_1_m: -101.899, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0577729, curvature_1_m: -103.905, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 17.1514, speed_m_s: 0.00405373}
  curvature_1_m:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [65.43620554235197, 65.43620554235197, 65.43620554235197, 65.43620554235197, 36.09294919335507, -36.0929491933549, -65.43620554235218,
      -65.43620554235218, -65.43620554235218, -65.43620554235218]
    - [84.43162641406074, 84.43162641406074, 84.43162641406074, 84.43162641406074, 40.8869757781272, -40.886975778127216,
      -84.43162641406089, -84.43162641406089, -84.43162641406089, -84.43162641406089]
    - [100.31246442621628, 100.31246442621628, 100.31246442621628, 100.31246442621628, 43.346765034445156, -43.34676503444531,
      -100.31246442621628, -100.31246442621628, -100.31246442621628, -100.31246442621628]
    - [104.9200128004147, 104.9200128004147, 104.9200128004147, 101.04272120415978, 37.709168837957215, -37.709168837956824,
      -101.04272120415952, -104.92001280041472, -104.92001280041472, -104.92001280041472]
    - [104.16468497441646, 104.05365075813461, 104.05365075813461, 86.34054364852318, 28.986769367185225, -28.98676936718538,
      -86.34054364852332, -104.05365075813452, -104.05365075813452, -104.16468497441649]
    - [103.65669253826039, 103.58141288575081, 101.12304139827765, 76.61696238682573, 25.110189457983726, -25.110189457983473,
      -76.61696238682549, -101.12304139827732, -103.58141288575038, -103.65669253826027]
  speed_m_s:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [-0.0019919517218508643, -0.005143031464525992, 0.0019787899116514296, 0.014045470234278323, 0.008029955199277017, 0.0080299551992771,
      0.014045470234278198, 0.0019787899116514573, -0.005143031464526174, -0.0019919517218512234]
    - [-0.004876418354035211, -0.002510901954714831, 0.01519704310810543, 0.0314042918489663, 0.015542212376332694, 0.015542212376332548,
      0.03140429184896647, 0.015197043108105442, -0.0025109019547147893, -0.00487641835403526]
    - [0.00750278293566807, 0.015159924417946545, 0.04178989929239333, 0.061904645415004, 0.04538370140546216, 0.04538370140546233,
      0.0619046454150039, 0.04178989929239349, 0.01515992441794671, 0.007502782935668306]
    - [0.03336586810137391, 0.04197845221189436, 0.07004495001892017, 0.09295788646406752, 0.08815183137709331, 0.08815183137709337,
      0.09295788646406751, 0.07004495001892014, 0.04197845221189453, 0.033365868101373736]
    - [0.0507443756915207, 0.05895702348054031, 0.08244059184129685, 0.1067646786596601, 0.11345678219613028, 0.11345678219613028,
      0.10676467865966008, 0.08244059184129686, 0.05895702348054033, 0.05074437569152045]
    - [0.05776544866389697, 0.06530952780066829, 0.08408974036664787, 0.10920824382244547, 0.12191047100129528, 0.12191047100129547,
      0.10920824382244522, 0.0840897403666476, 0.06530952780066838, 0.0577654486638972]
  residuals:
    curvature_1_m: [null, null, null, -68.19, -41.54, -0.7598, 24.09, 29.39, 28.64, 26.64, -8.615e-14, -26.64, -28.64, -29.39,
      -24.09, 0.7598, 41.54, 68.19, null, null, null, null, null, -76.1, -50.25, -15.09, 14.0, 24.08, 26.65, 15.03, 13.35,
      -3.848e-14, -13.35, -15.03, -26.65, -24.08, -14.0, 15.09, 50.25, 76.1, null, null, null, -80.27, -56.9, -21.16, 1.069,
      15.11, 21.18, 23.15, 4.282, 4.067, -9.739e-15, -4.067, -4.282, -23.15, -21.18, -15.11, -1.069, 21.16, 56.9, 80.27, null,
      -79.07, -60.99, -24.85, -8.308, 6.171, 12.96, 17.88, 19.73, -1.305, -3.003, 9.805e-15, 3.003, 1.305, -19.73, -17.88,
      -12.96, -6.171, 8.308, 24.85, 60.99, 79.07, -61.55, -25.93, -10.04, -1.275, 6.176, 10.37, 14.91, 16.62, -4.782, -5.724,
      1.735e-14, 5.724, 4.782, -16.62, -14.91, -10.37, -6.176, 1.275, 10.04, 25.93, 61.55, -23.38, -9.21, -3.873, 0.6735,
      4.888, 8.04, 12.39, 13.84, -1.118, -8.276, 1.305e-14, 8.276, 1.118, -13.84, -12.39, -8.04, -4.888, -0.6735, 3.873, 9.21,
      23.38, -6.583, -2.317, -1.95, 0.7496, 3.377, 6.066, 10.24, 11.31, 4.674, -7.826, -1.961e-15, 7.826, -4.674, -11.31,
      -10.24, -6.066, -3.377, -0.7496, 1.95, 2.317, 6.583, -0.8774, -1.207, -1.376, 0.1915, 2.019, 4.483, 8.447, 9.005, 1.99,
      -3.829, -3.106e-14, 3.829, -1.99, -9.005, -8.447, -4.483, -2.019, -0.1915, 1.376, 1.207, 0.8774, 0.4211, -1.166, -1.382,
      -0.4669, 0.9741, 3.325, 7.006, 6.94, -0.4258, -5.761, -5.623e-14, 5.761, 0.4258, -6.94, -7.006, -3.325, -0.9741, 0.4669,
      1.382, 1.166, -0.4211, 0.3521, -1.176, -1.579, -1.023, 0.2782, 2.587, 5.909, 5.108, -2.591, -6.538, -8.132e-14, 6.538,
      2.591, -5.108, -5.909, -2.587, -0.2782, 1.023, 1.579, 1.176, -0.3521, 0.04075, -1.223, -1.798, -1.42, -0.08528, 2.239,
      5.125, 3.494, -4.532, -6.693, -8.837e-14, 6.693, 4.532, -3.494, -5.125, -2.239, 0.08528, 1.42, 1.798, 1.223, -0.04075,
      -0.1018, -1.275, -1.989, -1.667, -0.1624, 2.23, 4.617, 2.082, -6.226, -6.511, -7.941e-14, 6.511, 6.226, -2.082, -4.617,
      -2.23, 0.1624, 1.667, 1.989, 1.275, 0.1018, -0.1345, -1.315, -2.136, -1.779, 0.002532, 2.508, 4.328, 0.8336, -6.629,
      -6.137, -5.277e-14, 6.137, 6.629, -0.8336, -4.328, -2.508, -0.002532, 1.779, 2.136, 1.315, 0.1345, -0.09377, -1.323,
      -2.207, -1.742, 0.3854, 3.013, 4.187, -0.3509, -6.097, -5.475, -2.598e-14, 5.475, 6.097, 0.3509, -4.187, -3.013, -0.3854,
      1.742, 2.207, 1.323, 0.09377, -0.0004521, -1.292, -2.186, -1.547, 0.9559, 3.684, 4.113, -1.386, -5.239, -4.754, -1.871e-14,
      4.754, 5.239, 1.386, -4.113, -3.684, -0.9559, 1.547, 2.186, 1.292, 0.0004521, 0.1221, -1.232, -2.067, -1.196, 1.677,
      4.442, 3.985, -1.4, -4.189, -3.953, -4.652e-14, 3.953, 4.189, 1.4, -3.985, -4.442, -1.677, 1.196, 2.067, 1.232, -0.1221,
      0.2479, -1.156, -1.852, -0.6967, 2.506, 5.191, 3.694, -0.5388, -3.016, -3.117, -1.299e-13, 3.117, 3.016, 0.5388, -3.694,
      -5.191, -2.506, 0.6967, 1.852, 1.156, -0.2479]
    speed_m_s: [0.002116, 0.003305, 0.001218, -0.001271, -0.00107, 0.004073, 0.009745, 0.009422, 0.001582, -0.0009658, -0.0007907,
      -0.0009658, 0.001582, 0.009422, 0.009745, 0.004073, -0.00107, -0.001271, 0.001218, 0.003305, 0.002116, 0.00299, 0.001308,
      -0.00229, -0.004504, -0.001336, 0.003782, 0.009211, 0.007387, -0.00235, -0.004059, -0.003549, -0.004059, -0.00235, 0.007387,
      0.009211, 0.003782, -0.001336, -0.004504, -0.00229, 0.001308, 0.00299, 0.002208, -0.001014, -0.004951, -0.004789, -0.002178,
      0.004741, 0.008592, 0.005257, -0.006421, -0.006869, -0.001947, -0.006869, -0.006421, 0.005257, 0.008592, 0.004741, -0.002178,
      -0.004789, -0.004951, -0.001014, 0.002208, 0.000595, -0.003253, -0.00559, -0.00487, -0.001754, 0.005825, 0.007936, 0.003178,
      -0.008331, -0.01023, -0.00891, -0.01023, -0.008331, 0.003178, 0.007936, 0.005825, -0.001754, -0.00487, -0.00559, -0.003253,
      0.000595, -0.001416, -0.004173, -0.004371, -0.004877, -0.0006377, 0.00678, 0.007279, 0.001276, -0.007993, -0.01028,
      -0.01217, -0.01028, -0.007993, 0.001276, 0.007279, 0.00678, -0.0006377, -0.004877, -0.004371, -0.004173, -0.001416,
      -0.002624, -0.002877, -0.004177, -0.004257, 0.0006286, 0.007545, 0.006663, -0.0003395, -0.004593, -0.009437, -0.009998,
      -0.009437, -0.004593, -0.0003395, 0.006663, 0.007545, 0.0006286, -0.004257, -0.004177, -0.002877, -0.002624, -0.001682,
      -0.001274, -0.003641, -0.003382, 0.001813, 0.00811, 0.006121, -0.001573, -0.004939, -0.002029, -0.004444, -0.002029,
      -0.004939, -0.001573, 0.006121, 0.00811, 0.001813, -0.003382, -0.003641, -0.001274, -0.001682, 0.0005111, -0.0005274,
      -0.002962, -0.002478, 0.002772, 0.008439, 0.005628, -0.002425, -0.00535, -4.136e-05, 0.005908, -4.136e-05, -0.00535,
      -0.002425, 0.005628, 0.008439, 0.002772, -0.002478, -0.002962, -0.0005274, 0.0005111, 0.002345, 3.074e-05, -0.002294,
      -0.001705, 0.003413, 0.008489, 0.005127, -0.002946, -0.005181, 0.001598, 0.005439, 0.001598, -0.005181, -0.002946, 0.005127,
      0.008489, 0.003413, -0.001705, -0.002294, 3.074e-05, 0.002345, 0.003137, 0.0004661, -0.001765, -0.001161, 0.003688,
      0.008222, 0.004572, -0.003182, -0.004469, 0.002384, 0.0048, 0.002384, -0.004469, -0.003182, 0.004572, 0.008222, 0.003688,
      -0.001161, -0.001765, 0.0004661, 0.003137, 0.00325, 0.0006924, -0.001457, -0.0008999, 0.003575, 0.007611, 0.003933,
      -0.003173, -0.003259, 0.002595, 0.004135, 0.002595, -0.003259, -0.003173, 0.003933, 0.007611, 0.003575, -0.0008999,
      -0.001457, 0.0006924, 0.00325, 0.003192, 0.0006694, -0.001414, -0.0009473, 0.003073, 0.006655, 0.003188, -0.002954,
      -0.001579, 0.002158, 0.00254, 0.002158, -0.001579, -0.002954, 0.003188, 0.006655, 0.003073, -0.0009473, -0.001414, 0.0006694,
      0.003192, 0.002891, 0.0003928, -0.001622, -0.001266, 0.002247, 0.005402, 0.002374, -0.002519, -0.0005813, 0.001488,
      0.001959, 0.001488, -0.0005813, -0.002519, 0.002374, 0.005402, 0.002247, -0.001266, -0.001622, 0.0003928, 0.002891,
      0.002371, -8.738e-05, -0.001997, -0.001738, 0.001249, 0.003999, 0.001603, -0.001688, -0.0002824, 0.0004694, 0.001027,
      0.0004694, -0.0002824, -0.001688, 0.001603, 0.003999, 0.001249, -0.001738, -0.001997, -8.738e-05, 0.002371, 0.001682,
      -0.0007038, -0.002438, -0.002226, 0.0002517, 0.002604, 0.001001, -0.0003342, -0.0002779, -0.000374, -0.0001177, -0.000374,
      -0.0002779, -0.0003342, 0.001001, 0.002604, 0.0002517, -0.002226, -0.002438, -0.0007038, 0.001682, 0.0008744, -0.001379,
      -0.002839, -0.002585, -0.00056, 0.001404, 0.0008646, 0.0007412, -0.0006391, -0.001114, -0.001755, -0.001114, -0.0006391,
      0.0007412, 0.0008646, 0.001404, -0.00056, -0.002585, -0.002839, -0.001379, 0.0008744, 7.462e-06, -0.002029, -0.003081,
      -0.002664, -0.0009963, 0.0006442, 0.001467, 0.001408, -0.0008446, -0.001751, -0.002693, -0.001751, -0.0008446, 0.001408,
      0.001467, 0.0006442, -0.0009963, -0.002664, -0.003081, -0.002029, 7.462e-06]
