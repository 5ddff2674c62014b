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
  run_time_s: 10.0
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.00011109, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -225.0, speed_m_s: 0.00018421, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.000216133, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: -175.0, speed_m_s: 0.00110565, curvature_1_m: -2.85749, direction: cw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.0045303, curvature_1_m: 18.958, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -125.0, speed_m_s: 0.0125736, curvature_1_m: 59.2745, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0204601, curvature_1_m: 84.6161, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -75.0, speed_m_s: 0.0209232, curvature_1_m: 83.1635, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.0115947, curvature_1_m: 67.8015, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -25.0, speed_m_s: 0.00787359, curvature_1_m: 49.2663, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.00813164, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 25.0, speed_m_s: 0.00787359, curvature_1_m: -49.2663, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.0115947, curvature_1_m: -67.8015, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 75.0, speed_m_s: 0.0209232, curvature_1_m: -83.1635, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0204601, curvature_1_m: -84.6161, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 125.0, speed_m_s: 0.0125736, curvature_1_m: -59.2745, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.0045303, curvature_1_m: -18.958, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 175.0, speed_m_s: 0.00110565, curvature_1_m: 2.85749, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.000216133, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 225.0, speed_m_s: 0.00018421, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.00011109, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.000279829, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -225.0, speed_m_s: 0.00028239, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.00104045, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: -175.0, speed_m_s: 0.00386337, curvature_1_m: 20.0897, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0117257, curvature_1_m: 58.7063, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -125.0, speed_m_s: 0.020457, curvature_1_m: 86.4276, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0287472, curvature_1_m: 92.8207, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -75.0, speed_m_s: 0.0266284, curvature_1_m: 86.6004, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0139238, curvature_1_m: 57.9955, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -25.0, speed_m_s: 0.0102093, curvature_1_m: 36.0907, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.0100799, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 25.0, speed_m_s: 0.0102093, curvature_1_m: -36.0907, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0139238, curvature_1_m: -57.9955, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 75.0, speed_m_s: 0.0266284, curvature_1_m: -86.6004, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0287472, curvature_1_m: -92.8207, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 125.0, speed_m_s: 0.020457, curvature_1_m: -86.4276, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0117257, curvature_1_m: -58.7063, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 175.0, speed_m_s: 0.00386337, curvature_1_m: -20.0897, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.00104045, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 225.0, speed_m_s: 0.00028239, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.000279829, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.000344936, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 150.0, bias_v: -225.0, speed_m_s: 0.000859455, curvature_1_m: 6.77259, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.00296145, curvature_1_m: 21.2112, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -175.0, speed_m_s: 0.00941448, curvature_1_m: 60.8182, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0185238, curvature_1_m: 81.9924, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -125.0, speed_m_s: 0.0296321, curvature_1_m: 95.5671, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0368516, curvature_1_m: 96.0987, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -75.0, speed_m_s: 0.0325383, curvature_1_m: 87.8554, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0182142, curvature_1_m: 53.1861, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -25.0, speed_m_s: 0.0140571, curvature_1_m: 27.9092, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0178152, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 25.0, speed_m_s: 0.0140571, curvature_1_m: -27.9092, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0182142, curvature_1_m: -53.1861, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 75.0, speed_m_s: 0.0325383, curvature_1_m: -87.8554, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0368516, curvature_1_m: -96.0987, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 125.0, speed_m_s: 0.0296321, curvature_1_m: -95.5671, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0185238, curvature_1_m: -81.9924, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 175.0, speed_m_s: 0.00941448, curvature_1_m: -60.8182, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.00296145, curvature_1_m: -21.2112, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 225.0, speed_m_s: 0.000859455, curvature_1_m: -6.77259, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.000344936, curvature_1_m: null, direction: stuck, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.000672128, curvature_1_m: 20.6434, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -225.0, speed_m_s: 0.00212849, curvature_1_m: 23.9317, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.00701598, curvature_1_m: 63.3149, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -175.0, speed_m_s: 0.016383, curvature_1_m: 80.942, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0261088, curvature_1_m: 93.8578, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -125.0, speed_m_s: 0.0388605, curvature_1_m: 98.9348, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0446987, curvature_1_m: 97.474, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -75.0, speed_m_s: 0.0386316, curvature_1_m: 87.9868, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0242865, curvature_1_m: 49.0558, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -25.0, speed_m_s: 0.0181292, curvature_1_m: 21.6077, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.018464, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 25.0, speed_m_s: 0.0181292, curvature_1_m: -21.6077, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0242865, curvature_1_m: -49.0558, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 75.0, speed_m_s: 0.0386316, curvature_1_m: -87.9868, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0446987, curvature_1_m: -97.474, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 125.0, speed_m_s: 0.0388605, curvature_1_m: -98.9348, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0261088, curvature_1_m: -93.8578, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 175.0, speed_m_s: 0.016383, curvature_1_m: -80.942, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.00701598, curvature_1_m: -63.3149, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 225.0, speed_m_s: 0.00212849, curvature_1_m: -23.9317, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.000672128, curvature_1_m: -20.6434, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.00147592, curvature_1_m: 30.1698, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -225.0, speed_m_s: 0.00499807, curvature_1_m: 67.9415, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0136866, curvature_1_m: 84.6039, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -175.0, speed_m_s: 0.0226962, curvature_1_m: 92.0436, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0341556, curvature_1_m: 98.5762, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -125.0, speed_m_s: 0.0476144, curvature_1_m: 100.374, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.052216, curvature_1_m: 97.9329, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -75.0, speed_m_s: 0.0448708, curvature_1_m: 87.4168, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0337524, curvature_1_m: 50.0207, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -25.0, speed_m_s: 0.026014, curvature_1_m: 20.0091, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0268841, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 25.0, speed_m_s: 0.026014, curvature_1_m: -20.0091, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0337524, curvature_1_m: -50.0207, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 75.0, speed_m_s: 0.0448708, curvature_1_m: -87.4168, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.052216, curvature_1_m: -97.9329, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 125.0, speed_m_s: 0.0476144, curvature_1_m: -100.374, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0341556, curvature_1_m: -98.5762, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 175.0, speed_m_s: 0.0226962, curvature_1_m: -92.0436, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0136866, curvature_1_m: -84.6039, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 225.0, speed_m_s: 0.00499807, curvature_1_m: -67.9415, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.00147592, curvature_1_m: -30.1698, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.00345242, curvature_1_m: 76.1045, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -225.0, speed_m_s: 0.0105767, curvature_1_m: 89.7206, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0198647, curvature_1_m: 94.9527, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -175.0, speed_m_s: 0.0294412, curvature_1_m: 97.2301, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0420343, curvature_1_m: 100.639, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -125.0, speed_m_s: 0.0557185, curvature_1_m: 100.958, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0593459, curvature_1_m: 97.8464, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -75.0, speed_m_s: 0.0512022, curvature_1_m: 86.3395, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0436467, curvature_1_m: 60.2803, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -25.0, speed_m_s: 0.0383771, curvature_1_m: 19.3172, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0384493, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 25.0, speed_m_s: 0.0383771, curvature_1_m: -19.3172, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0436467, curvature_1_m: -60.2803, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 75.0, speed_m_s: 0.0512022, curvature_1_m: -86.3395, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0593459, curvature_1_m: -97.8464, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 125.0, speed_m_s: 0.0557185, curvature_1_m: -100.958, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0420343, curvature_1_m: -100.639, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 175.0, speed_m_s: 0.0294412, curvature_1_m: -97.2301, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0198647, curvature_1_m: -94.9527, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 225.0, speed_m_s: 0.0105767, curvature_1_m: -89.7206, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.00345242, curvature_1_m: -76.1045, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.00799556, curvature_1_m: 95.5262, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -225.0, speed_m_s: 0.0172857, curvature_1_m: 98.6356, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.025781, curvature_1_m: 98.2357, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -175.0, speed_m_s: 0.0361371, curvature_1_m: 99.7651, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0494437, curvature_1_m: 101.547, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -125.0, speed_m_s: 0.0630893, curvature_1_m: 101.072, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0660351, curvature_1_m: 97.3672, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -75.0, speed_m_s: 0.0575659, curvature_1_m: 84.8446, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0505729, curvature_1_m: 57.6533, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -25.0, speed_m_s: 0.0523247, curvature_1_m: 25.1556, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0534097, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 25.0, speed_m_s: 0.0523247, curvature_1_m: -25.1556, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0505729, curvature_1_m: -57.6533, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 75.0, speed_m_s: 0.0575659, curvature_1_m: -84.8446, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0660351, curvature_1_m: -97.3672, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 125.0, speed_m_s: 0.0630893, curvature_1_m: -101.072, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0494437, curvature_1_m: -101.547, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 175.0, speed_m_s: 0.0361371, curvature_1_m: -99.7651, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.025781, curvature_1_m: -98.2357, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 225.0, speed_m_s: 0.0172857, curvature_1_m: -98.6356, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.00799556, curvature_1_m: -95.5262, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0144144, curvature_1_m: 101.749, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -225.0, speed_m_s: 0.0233515, curvature_1_m: 101.577, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0316498, curvature_1_m: 100.35, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -175.0, speed_m_s: 0.0425341, curvature_1_m: 101.008, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0562169, curvature_1_m: 101.869, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -125.0, speed_m_s: 0.0696781, curvature_1_m: 100.875, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0722334, curvature_1_m: 96.5578, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -75.0, speed_m_s: 0.063904, curvature_1_m: 82.9714, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0578732, curvature_1_m: 54.8482, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -25.0, speed_m_s: 0.061395, curvature_1_m: 22.7476, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0649017, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 25.0, speed_m_s: 0.061395, curvature_1_m: -22.7476, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0578732, curvature_1_m: -54.8482, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 75.0, speed_m_s: 0.063904, curvature_1_m: -82.9714, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0722334, curvature_1_m: -96.5578, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 125.0, speed_m_s: 0.0696781, curvature_1_m: -100.875, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0562169, curvature_1_m: -101.869, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 175.0, speed_m_s: 0.0425341, curvature_1_m: -101.008, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0316498, curvature_1_m: -100.35, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 225.0, speed_m_s: 0.0233515, curvature_1_m: -101.577, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0144144, curvature_1_m: -101.749, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0211138, curvature_1_m: 103.915, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -225.0, speed_m_s: 0.0286209, curvature_1_m: 102.504, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.037303, curvature_1_m: 101.519, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -175.0, speed_m_s: 0.0484823, curvature_1_m: 101.57, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.062272, curvature_1_m: 101.84, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -125.0, speed_m_s: 0.0754666, curvature_1_m: 100.421, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0779026, curvature_1_m: 95.4344, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -75.0, speed_m_s: 0.0701702, curvature_1_m: 80.7279, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0655023, curvature_1_m: 51.8596, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -25.0, speed_m_s: 0.0703088, curvature_1_m: 20.7957, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.072343, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 25.0, speed_m_s: 0.0703088, curvature_1_m: -20.7957, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0655023, curvature_1_m: -51.8596, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 75.0, speed_m_s: 0.0701702, curvature_1_m: -80.7279, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0779026, curvature_1_m: -95.4344, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 125.0, speed_m_s: 0.0754666, curvature_1_m: -100.421, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.062272, curvature_1_m: -101.84, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 175.0, speed_m_s: 0.0484823, curvature_1_m: -101.57, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.037303, curvature_1_m: -101.519, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 225.0, speed_m_s: 0.0286209, curvature_1_m: -102.504, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0211138, curvature_1_m: -103.915, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0269253, curvature_1_m: 104.512, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -225.0, speed_m_s: 0.0337909, curvature_1_m: 103.125, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0426307, curvature_1_m: 102.123, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -175.0, speed_m_s: 0.0538988, curvature_1_m: 101.725, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.067576, curvature_1_m: 101.556, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -125.0, speed_m_s: 0.0804419, curvature_1_m: 99.7334, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0830226, curvature_1_m: 93.9883, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -75.0, speed_m_s: 0.0763276, curvature_1_m: 78.1091, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.073409, curvature_1_m: 48.6766, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -25.0, speed_m_s: 0.0781379, curvature_1_m: 19.763, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0791551, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 25.0, speed_m_s: 0.0781379, curvature_1_m: -19.763, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.073409, curvature_1_m: -48.6766, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 75.0, speed_m_s: 0.0763276, curvature_1_m: -78.1091, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0830226, curvature_1_m: -93.9883, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 125.0, speed_m_s: 0.0804419, curvature_1_m: -99.7334, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.067576, curvature_1_m: -101.556, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 175.0, speed_m_s: 0.0538988, curvature_1_m: -101.725, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0426307, curvature_1_m: -102.123, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 225.0, speed_m_s: 0.0337909, curvature_1_m: -103.125, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0269253, curvature_1_m: -104.512, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0318924, curvature_1_m: 104.718, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -225.0, speed_m_s: 0.0386966, curvature_1_m: 103.504, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0475543, curvature_1_m: 102.373, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -175.0, speed_m_s: 0.0587419, curvature_1_m: 101.602, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0721278, curvature_1_m: 101.052, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -125.0, speed_m_s: 0.084613, curvature_1_m: 98.8005, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.087588, curvature_1_m: 92.1925, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -75.0, speed_m_s: 0.0823459, curvature_1_m: 75.1019, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0815656, curvature_1_m: 45.2628, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -25.0, speed_m_s: 0.0852639, curvature_1_m: 18.9755, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0853987, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 25.0, speed_m_s: 0.0852639, curvature_1_m: -18.9755, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0815656, curvature_1_m: -45.2628, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 75.0, speed_m_s: 0.0823459, curvature_1_m: -75.1019, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.087588, curvature_1_m: -92.1925, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 125.0, speed_m_s: 0.084613, curvature_1_m: -98.8005, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0721278, curvature_1_m: -101.052, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 175.0, speed_m_s: 0.0587419, curvature_1_m: -101.602, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0475543, curvature_1_m: -102.373, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 225.0, speed_m_s: 0.0386966, curvature_1_m: -103.504, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0318924, curvature_1_m: -104.718, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0364804, curvature_1_m: 104.782, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -225.0, speed_m_s: 0.0432831, curvature_1_m: 103.693, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0520294, curvature_1_m: 102.381, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -175.0, speed_m_s: 0.0629973, curvature_1_m: 101.259, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.075948, curvature_1_m: 100.328, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -125.0, speed_m_s: 0.0880116, curvature_1_m: 97.594, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0916046, curvature_1_m: 90.0132, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -75.0, speed_m_s: 0.0881971, curvature_1_m: 71.689, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.089548, curvature_1_m: 42.1291, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -25.0, speed_m_s: 0.0916641, curvature_1_m: 18.2084, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.0923034, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 25.0, speed_m_s: 0.0916641, curvature_1_m: -18.2084, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.089548, curvature_1_m: -42.1291, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 75.0, speed_m_s: 0.0881971, curvature_1_m: -71.689, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0916046, curvature_1_m: -90.0132, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 125.0, speed_m_s: 0.0880116, curvature_1_m: -97.594, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.075948, curvature_1_m: -100.328, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 175.0, speed_m_s: 0.0629973, curvature_1_m: -101.259, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0520294, curvature_1_m: -102.381, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 225.0, speed_m_s: 0.0432831, curvature_1_m: -103.693, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0364804, curvature_1_m: -104.782, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0408764, curvature_1_m: 104.822, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -225.0, speed_m_s: 0.0475123, curvature_1_m: 103.739, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0560353, curvature_1_m: 102.207, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -175.0, speed_m_s: 0.0666702, curvature_1_m: 100.718, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0790772, curvature_1_m: 99.367, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -125.0, speed_m_s: 0.0906802, curvature_1_m: 96.0768, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.095089, curvature_1_m: 87.4071, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -75.0, speed_m_s: 0.0938787, curvature_1_m: 67.8437, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.0960685, curvature_1_m: 40.2376, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -25.0, speed_m_s: 0.0973967, curvature_1_m: 17.6051, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.0980614, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 25.0, speed_m_s: 0.0973967, curvature_1_m: -17.6051, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.0960685, curvature_1_m: -40.2376, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 75.0, speed_m_s: 0.0938787, curvature_1_m: -67.8437, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.095089, curvature_1_m: -87.4071, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 125.0, speed_m_s: 0.0906802, curvature_1_m: -96.0768, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0790772, curvature_1_m: -99.367, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 175.0, speed_m_s: 0.0666702, curvature_1_m: -100.718, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0560353, curvature_1_m: -102.207, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 225.0, speed_m_s: 0.0475123, curvature_1_m: -103.739, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0408764, curvature_1_m: -104.822, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0449737, curvature_1_m: 104.828, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -225.0, speed_m_s: 0.0513581, curvature_1_m: 103.673, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0595669, curvature_1_m: 101.88, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -175.0, speed_m_s: 0.0697791, curvature_1_m: 99.9806, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0815692, curvature_1_m: 98.1383, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -125.0, speed_m_s: 0.0926828, curvature_1_m: 94.194, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0980558, curvature_1_m: 84.3306, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -75.0, speed_m_s: 0.0995805, curvature_1_m: 63.4936, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.101783, curvature_1_m: 38.4938, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -25.0, speed_m_s: 0.102773, curvature_1_m: 16.9511, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.103411, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 25.0, speed_m_s: 0.102773, curvature_1_m: -16.9511, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.101783, curvature_1_m: -38.4938, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 75.0, speed_m_s: 0.0995805, curvature_1_m: -63.4936, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0980558, curvature_1_m: -84.3306, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 125.0, speed_m_s: 0.0926828, curvature_1_m: -94.194, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0815692, curvature_1_m: -98.1383, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 175.0, speed_m_s: 0.0697791, curvature_1_m: -99.9806, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0595669, curvature_1_m: -101.88, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 225.0, speed_m_s: 0.0513581, curvature_1_m: -103.673, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0449737, curvature_1_m: -104.828, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0487458, curvature_1_m: 104.794, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -225.0, speed_m_s: 0.0548081, curvature_1_m: 103.513, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0626296, curvature_1_m: 101.412, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -175.0, speed_m_s: 0.0723543, curvature_1_m: 99.0368, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0834918, curvature_1_m: 96.6006, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -125.0, speed_m_s: 0.0941037, curvature_1_m: 91.8882, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.100636, curvature_1_m: 80.7033, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -75.0, speed_m_s: 0.104812, curvature_1_m: 59.3158, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.106428, curvature_1_m: 36.7766, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -25.0, speed_m_s: 0.107472, curvature_1_m: 16.3399, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.107301, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 25.0, speed_m_s: 0.107472, curvature_1_m: -16.3399, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.106428, curvature_1_m: -36.7766, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 75.0, speed_m_s: 0.104812, curvature_1_m: -59.3158, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.100636, curvature_1_m: -80.7033, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 125.0, speed_m_s: 0.0941037, curvature_1_m: -91.8882, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0834918, curvature_1_m: -96.6006, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 175.0, speed_m_s: 0.0723543, curvature_1_m: -99.0368, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0626296, curvature_1_m: -101.412, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 225.0, speed_m_s: 0.0548081, curvature_1_m: -103.513, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0487458, curvature_1_m: -104.794, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0521823, curvature_1_m: 104.72, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -225.0, speed_m_s: 0.0578594, curvature_1_m: 103.269, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0652383, curvature_1_m: 100.805, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -175.0, speed_m_s: 0.0744351, curvature_1_m: 97.8668, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0849201, curvature_1_m: 94.7064, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -125.0, speed_m_s: 0.0950668, curvature_1_m: 89.0722, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.103039, curvature_1_m: 76.4282, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -75.0, speed_m_s: 0.108703, curvature_1_m: 56.0476, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.110301, curvature_1_m: 35.0402, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -25.0, speed_m_s: 0.111608, curvature_1_m: 15.7072, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.112018, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 25.0, speed_m_s: 0.111608, curvature_1_m: -15.7072, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.110301, curvature_1_m: -35.0402, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 75.0, speed_m_s: 0.108703, curvature_1_m: -56.0476, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.103039, curvature_1_m: -76.4282, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 125.0, speed_m_s: 0.0950668, curvature_1_m: -89.0722, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0849201, curvature_1_m: -94.7064, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 175.0, speed_m_s: 0.0744351, curvature_1_m: -97.8668, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0652383, curvature_1_m: -100.805, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 225.0, speed_m_s: 0.0578594, curvature_1_m: -103.269, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0521823, curvature_1_m: -104.72, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0552759, curvature_1_m: 104.609, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -225.0, speed_m_s: 0.0605172, curvature_1_m: 102.946, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0674138, curvature_1_m: 100.053, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -175.0, speed_m_s: 0.076068, curvature_1_m: 96.4444, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0859361, curvature_1_m: 92.3993, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -125.0, speed_m_s: 0.0957596, curvature_1_m: 85.646, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.105408, curvature_1_m: 71.4792, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -75.0, speed_m_s: 0.111659, curvature_1_m: 52.8658, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.113528, curvature_1_m: 33.2399, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -25.0, speed_m_s: 0.114998, curvature_1_m: 15.0375, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.115477, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 25.0, speed_m_s: 0.114998, curvature_1_m: -15.0375, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.113528, curvature_1_m: -33.2399, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 75.0, speed_m_s: 0.111659, curvature_1_m: -52.8658, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.105408, curvature_1_m: -71.4792, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 125.0, speed_m_s: 0.0957596, curvature_1_m: -85.646, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0859361, curvature_1_m: -92.3993, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 175.0, speed_m_s: 0.076068, curvature_1_m: -96.4444, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0674138, curvature_1_m: -100.053, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 225.0, speed_m_s: 0.0605172, curvature_1_m: -102.946, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0552759, curvature_1_m: -104.609, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 17.3123, speed_m_s: 0.00414698}
  curvature_1_m:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [63.48258227512929, 63.48258227512929, 63.48258227512929, 63.48258227512929, 34.04678431264558, -34.04678431264586,
      -63.48258227512944, -63.48258227512944, -63.48258227512944, -63.48258227512944]
    - [85.17780381784789, 85.17780381784789, 85.17780381784789, 85.17780381784789, 41.68086477741148, -41.680864777411564,
      -85.1778038178481, -85.1778038178481, -85.1778038178481, -85.1778038178481]
    - [101.79915052987951, 101.79915052987951, 101.79915052987951, 101.79915052987951, 45.63538761274074, -45.63538761274053,
      -101.79915052987951, -101.79915052987951, -101.79915052987951, -101.79915052987951]
    - [105.73970745673623, 105.73970745673623, 105.73970745673623, 102.00902526674996, 39.60110760051079, -39.60110760051056,
      -102.00902526674986, -105.7397074567365, -105.7397074567365, -105.7397074567365]
    - [104.8627597323906, 104.46697054767036, 104.3253510334836, 87.13571841803612, 30.158058378453735, -30.15805837845381,
      -87.13571841803613, -104.32535103348368, -104.46697054767057, -104.86275973239074]
    - [104.54300741628892, 104.44517512636918, 101.14166244419361, 76.62471890062496, 25.552166276626227, -25.552166276626245,
      -76.62471890062466, -101.14166244419333, -104.44517512636905, -104.54300741628846]
  speed_m_s:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [-0.001608863848870883, -0.004848269039613372, 0.0012285267509862807, 0.012622491254491691, 0.007927200477237634, 0.007927200477237828,
      0.01262249125449176, 0.0012285267509863917, -0.004848269039613485, -0.0016088638488709964]
    - [-0.00506893715337467, -0.003297296295774757, 0.013220183711811703, 0.03059308898522664, 0.01819341430057559, 0.018193414300575604,
      0.03059308898522674, 0.013220183711811821, -0.003297296295774549, -0.005068937153374656]
    - [0.006191305994769011, 0.013091084710839602, 0.03812038202218707, 0.06103785798457659, 0.048964784380164106, 0.048964784380164286,
      0.0610378579845767, 0.038120382022187274, 0.013091084710839689, 0.006191305994768999]
    - [0.03165664622856863, 0.03882684889274608, 0.06479003469960466, 0.09083431849732476, 0.08908427380323353, 0.08908427380323333,
      0.09083431849732482, 0.06479003469960451, 0.03882684889274614, 0.031656646228568626]
    - [0.0487963762584392, 0.054936869605087604, 0.07616068619896477, 0.10268169356386037, 0.1116862965985759, 0.11168629659857623,
      0.10268169356386028, 0.07616068619896485, 0.05493686960508777, 0.048796376258439356]
    - [0.05543875649460606, 0.060817962628599925, 0.07727579609195556, 0.10331187783695299, 0.11833968513418192, 0.1183396851341818,
      0.10331187783695317, 0.07727579609195565, 0.06081796262859989, 0.05543875649460639]
  residuals:
    curvature_1_m: [null, null, null, -66.34, -44.21, -2.138, 27.66, 34.33, 31.21, 29.37, 1.35e-13, -29.37, -31.21, -34.33,
      -27.66, 2.138, 44.21, 66.34, null, null, null, null, null, -74.34, -54.25, -15.24, 14.66, 26.59, 30.33, 16.29, 13.62,
      8.313e-14, -13.62, -16.29, -30.33, -26.59, -14.66, 15.24, 54.25, 74.34, null, null, null, -75.99, -61.55, -21.94, -0.307,
      15.8, 22.74, 25.91, 7.636, 3.528, 3.796e-14, -3.528, -7.636, -25.91, -22.74, -15.8, 0.307, 21.94, 61.55, 75.99, null,
      -68.5, -65.22, -25.83, -8.184, 5.256, 13.15, 18.8, 21.89, 0.7497, -4.113, -3.025e-15, 4.113, -0.7497, -21.89, -18.8,
      -13.15, -5.256, 8.184, 25.83, 65.22, 68.5, -63.71, -25.94, -9.262, -1.786, 5.344, 10.22, 15.45, 18.41, -0.1382, -6.577,
      -3.961e-14, 6.577, 0.1382, -18.41, -15.45, -10.22, -5.344, 1.786, 9.262, 25.94, 63.71, -21.25, -7.631, -2.373, -0.02482,
      4.069, 7.695, 12.74, 15.43, 8.989, -7.754, -6.417e-14, 7.754, -8.989, -15.43, -12.74, -7.695, -4.069, 0.02482, 2.373,
      7.631, 21.25, -4.42, -1.304, -1.66, -0.008449, 2.571, 5.636, 10.5, 12.76, 5.775, -2.111, -8.47e-14, 2.111, -5.775, -12.76,
      -10.5, -5.636, -2.571, 0.008449, 1.66, 1.304, 4.42, -0.1183, -0.2771, -1.43, -0.5739, 1.235, 4.035, 8.678, 10.36, 2.847,
      -4.466, -9.89e-14, 4.466, -2.847, -10.36, -8.678, -4.035, -1.235, 0.5739, 1.43, 0.2771, 0.1183, 0.6924, -0.6923, -1.559,
      -1.195, 0.2329, 2.904, 7.248, 8.187, 0.1824, -6.13, -1.031e-13, 6.13, -0.1824, -8.187, -7.248, -2.904, -0.2329, 1.195,
      1.559, 0.6923, -0.6924, 0.395, -0.9417, -1.758, -1.679, -0.4037, 2.223, 6.176, 6.233, -2.249, -6.651, -1.009e-13, 6.651,
      2.249, -6.233, -6.176, -2.223, 0.4037, 1.679, 1.758, 0.9417, -0.395, 0.06448, -1.061, -1.913, -1.981, -0.7022, 1.939,
      5.409, 4.458, -4.501, -6.714, -8.848e-14, 6.714, 4.501, -4.458, -5.409, -1.939, 0.7022, 1.981, 1.913, 1.061, -0.06448,
      -0.1538, -1.098, -2.004, -2.124, -0.7247, 1.982, 4.886, 2.825, -6.081, -6.556, -7.028e-14, 6.556, 6.081, -2.825, -4.886,
      -1.982, 0.7247, 2.124, 2.004, 1.098, 0.1538, -0.2209, -1.083, -2.034, -2.132, -0.5214, 2.287, 4.538, 1.279, -6.053,
      -6.05, -4.81e-14, 6.05, 6.053, -1.279, -4.538, -2.287, 0.5214, 2.132, 2.034, 1.083, 0.2209, -0.19, -1.026, -1.988, -1.992,
      -0.1127, 2.796, 4.297, -0.2881, -5.549, -5.436, -2.184e-14, 5.436, 5.549, 0.2881, -4.297, -2.796, 0.1127, 1.992, 1.988,
      1.026, 0.19, -0.1068, -0.9487, -1.864, -1.699, 0.4756, 3.448, 4.061, -1.237, -4.731, -4.645, -3.275e-15, 4.645, 4.731,
      1.237, -4.061, -3.448, -0.4756, 1.699, 1.864, 0.9487, 0.1068, -0.009012, -0.8789, -1.668, -1.257, 1.211, 4.154, 3.708,
      -0.8672, -3.683, -3.768, 7.438e-15, 3.768, 3.683, 0.8672, -3.708, -4.154, -1.211, 1.257, 1.668, 0.8789, 0.009012, 0.06607,
      -0.8503, -1.415, -0.6756, 2.052, 4.81, 3.188, -0.0394, -2.489, -2.846, -1.998e-15, 2.846, 2.489, 0.0394, -3.188, -4.81,
      -2.052, 0.6756, 1.415, 0.8503, -0.06607]
    speed_m_s: [0.00172, 0.00314, 0.001422, -0.001018, -0.001166, 0.003925, 0.01026, 0.01079, 0.002349, -0.0005368, 8.806e-06,
      -0.0005368, 0.002349, 0.01079, 0.01026, 0.003925, -0.001166, -0.001018, 0.001422, 0.00314, 0.00172, 0.002927, 0.001596,
      -0.001896, -0.0045, -0.001722, 0.003225, 0.009883, 0.008398, -0.002599, -0.00484, -0.004465, -0.00484, -0.002599, 0.008398,
      0.009883, 0.003225, -0.001722, -0.0045, -0.001896, 0.001596, 0.002927, 0.002415, -0.0005676, -0.004699, -0.005329, -0.002511,
      0.004103, 0.009514, 0.006119, -0.006022, -0.008324, -0.00393, -0.008324, -0.006022, 0.006119, 0.009514, 0.004103, -0.002511,
      -0.005329, -0.004699, -0.0005676, 0.002415, 0.0008548, -0.002895, -0.005779, -0.004774, -0.002289, 0.005363, 0.009141,
      0.004041, -0.007929, -0.01206, -0.01103, -0.01206, -0.007929, 0.004041, 0.009141, 0.005363, -0.002289, -0.004774, -0.005779,
      -0.002895, 0.0008548, -0.001238, -0.004235, -0.004481, -0.0048, -0.00132, 0.006523, 0.008754, 0.002239, -0.006534, -0.01224,
      -0.01067, -0.01224, -0.006534, 0.002239, 0.008754, 0.006523, -0.00132, -0.0048, -0.004481, -0.004235, -0.001238, -0.002863,
      -0.003237, -0.003743, -0.004215, -0.0001726, 0.007449, 0.008357, 0.0007729, -0.00463, -0.007981, -0.007251, -0.007981,
      -0.00463, 0.0007729, 0.008357, 0.007449, -0.0001726, -0.004215, -0.003743, -0.003237, -0.002863, -0.002336, -0.001248,
      -0.003171, -0.003399, 0.0009079, 0.008098, 0.007953, -0.0003116, -0.00545, -0.001975, -0.0002973, -0.001975, -0.00545,
      -0.0003116, 0.007953, 0.008098, 0.0009079, -0.003399, -0.003171, -0.001248, -0.002336, -0.0002004, 6.484e-05, -0.002481,
      -0.002564, 0.00177, 0.008427, 0.007506, -0.001038, -0.005592, -0.0006012, 0.003413, -0.0006012, -0.005592, -0.001038,
      0.007506, 0.008427, 0.00177, -0.002564, -0.002481, 6.484e-05, -0.0002004, 0.002006, 0.0005737, -0.001836, -0.001865,
      0.002319, 0.0084, 0.006961, -0.001464, -0.005105, 0.0008618, 0.003299, 0.0008618, -0.005105, -0.001464, 0.006961, 0.0084,
      0.002319, -0.001865, -0.001836, 0.0005737, 0.002006, 0.00317, 0.0009998, -0.001339, -0.00139, 0.002509, 0.007988, 0.006279,
      -0.00164, -0.004047, 0.001484, 0.002783, 0.001484, -0.004047, -0.00164, 0.006279, 0.007988, 0.002509, -0.00139, -0.001339,
      0.0009998, 0.00317, 0.003389, 0.001202, -0.001062, -0.001186, 0.002325, 0.007181, 0.005439, -0.001607, -0.002452, 0.001645,
      0.001926, 0.001645, -0.002452, -0.001607, 0.005439, 0.007181, 0.002325, -0.001186, -0.001062, 0.001202, 0.003389, 0.003184,
      0.001151, -0.001043, -0.001272, 0.001776, 0.005994, 0.004429, -0.001407, -0.0007501, 0.001322, 0.001957, 0.001322, -0.0007501,
      -0.001407, 0.004429, 0.005994, 0.001776, -0.001272, -0.001043, 0.001151, 0.003184, 0.002805, 0.0008545, -0.001264, -0.001605,
      0.0009386, 0.004507, 0.003306, -0.0009976, -0.0001799, 0.0006244, 0.001124, 0.0006244, -0.0001799, -0.0009976, 0.003306,
      0.004507, 0.0009386, -0.001605, -0.001264, 0.0008545, 0.002805, 0.002223, 0.0003656, -0.001638, -0.002059, -1.796e-05,
      0.002904, 0.002208, -6.124e-05, 4.593e-05, -4.84e-07, 0.0002982, -4.84e-07, 4.593e-05, -6.124e-05, 0.002208, 0.002904,
      -1.796e-05, -0.002059, -0.001638, 0.0003656, 0.002223, 0.001489, -0.0002451, -0.002061, -0.002495, -0.0009059, 0.001395,
      0.001397, 0.001047, -0.0001959, -0.0007331, -0.001428, -0.0007331, -0.0001959, 0.001047, 0.001397, 0.001395, -0.0009059,
      -0.002495, -0.002061, -0.0002451, 0.001489, 0.0006702, -0.0008977, -0.002425, -0.002762, -0.001529, 0.0002315, 0.001214,
      0.001593, -0.0004695, -0.001317, -0.001625, -0.001317, -0.0004695, 0.001593, 0.001214, 0.0002315, -0.001529, -0.002762,
      -0.002425, -0.0008977, 0.0006702, -0.0001628, -0.001504, -0.00261, -0.002702, -0.001685, -0.0002728, 0.001933, 0.002118,
      -0.0005089, -0.001795, -0.002236, -0.001795, -0.0005089, 0.002118, 0.001933, -0.0002728, -0.001685, -0.002702, -0.00261,
      -0.001504, -0.0001628]
