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
  bias_v: [-250.0, -225.0, -200.0, -175.0, -150.0, -125.0, -100.0, -75.0, -50.0, -25.0, 0.0, 25.0, 50.0, 75.0, 100.0, 125.0,
    150.0, 175.0, 200.0, 225.0, 250.0]
  seconds_per_point: 6.0
  transient_s: 1.5
  jobs: 1
  run_time_s: 23.4
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.0020885, curvature_1_m: 54.2812, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -225.0, speed_m_s: 0.00308228, curvature_1_m: 37.0928, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.0049102, curvature_1_m: 37.064, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -175.0, speed_m_s: 0.011516, curvature_1_m: 49.9867, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.0124539, curvature_1_m: 65.2876, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -125.0, speed_m_s: 0.011498, curvature_1_m: 72.1897, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.00905244, curvature_1_m: 83.8512, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -75.0, speed_m_s: 0.0106994, curvature_1_m: 37.6648, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.00740939, curvature_1_m: 40.9895, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -25.0, speed_m_s: 0.00574417, curvature_1_m: 27.81, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.00463925, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 25.0, speed_m_s: 0.00574417, curvature_1_m: -27.81, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.00740939, curvature_1_m: -40.9895, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 75.0, speed_m_s: 0.0106994, curvature_1_m: -37.6648, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.00905244, curvature_1_m: -83.8512, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 125.0, speed_m_s: 0.011498, curvature_1_m: -72.1897, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.0124539, curvature_1_m: -65.2876, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 175.0, speed_m_s: 0.011516, curvature_1_m: -49.9867, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.0049102, curvature_1_m: -37.064, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 225.0, speed_m_s: 0.00308228, curvature_1_m: -37.0928, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.0020885, curvature_1_m: -54.2812, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.00416098, curvature_1_m: 35.0635, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -225.0, speed_m_s: 0.00642822, curvature_1_m: 44.9463, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.0141557, curvature_1_m: 54.2674, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -175.0, speed_m_s: 0.0158268, curvature_1_m: 73.3081, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0154668, curvature_1_m: 79.8511, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -125.0, speed_m_s: 0.0129959, curvature_1_m: 90.522, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0130717, curvature_1_m: 57.1292, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -75.0, speed_m_s: 0.0117719, curvature_1_m: 41.3366, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.00834951, curvature_1_m: 42.3582, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -25.0, speed_m_s: 0.00827708, curvature_1_m: 20.6003, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.00719667, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 25.0, speed_m_s: 0.00827708, curvature_1_m: -20.6003, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.00834951, curvature_1_m: -42.3582, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 75.0, speed_m_s: 0.0117719, curvature_1_m: -41.3366, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0130717, curvature_1_m: -57.1292, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 125.0, speed_m_s: 0.0129959, curvature_1_m: -90.522, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0154668, curvature_1_m: -79.8511, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 175.0, speed_m_s: 0.0158268, curvature_1_m: -73.3081, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.0141557, curvature_1_m: -54.2674, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 225.0, speed_m_s: 0.00642822, curvature_1_m: -44.9463, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.00416098, curvature_1_m: -35.0635, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.00735142, curvature_1_m: 51.2978, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -225.0, speed_m_s: 0.015772, curvature_1_m: 59.1095, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.0188147, curvature_1_m: 78.9485, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -175.0, speed_m_s: 0.0195685, curvature_1_m: 85.634, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.0176844, curvature_1_m: 94.4322, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -125.0, speed_m_s: 0.0152734, curvature_1_m: 89.0865, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.015137, curvature_1_m: 49.2593, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -75.0, speed_m_s: 0.0123852, curvature_1_m: 46.5675, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.00943767, curvature_1_m: 42.5228, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -25.0, speed_m_s: 0.0107537, curvature_1_m: 16.3943, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.00975237, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 25.0, speed_m_s: 0.0107537, curvature_1_m: -16.3943, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.00943767, curvature_1_m: -42.5228, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 75.0, speed_m_s: 0.0123852, curvature_1_m: -46.5675, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.015137, curvature_1_m: -49.2593, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 125.0, speed_m_s: 0.0152734, curvature_1_m: -89.0865, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.0176844, curvature_1_m: -94.4322, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 175.0, speed_m_s: 0.0195685, curvature_1_m: -85.634, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.0188147, curvature_1_m: -78.9485, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 225.0, speed_m_s: 0.015772, curvature_1_m: -59.1095, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.00735142, curvature_1_m: -51.2978, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.0165049, curvature_1_m: 63.395, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -225.0, speed_m_s: 0.0208482, curvature_1_m: 82.3631, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0234955, curvature_1_m: 89.2616, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -175.0, speed_m_s: 0.0226797, curvature_1_m: 97.3027, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.0201047, curvature_1_m: 103.275, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -125.0, speed_m_s: 0.0180545, curvature_1_m: 66.9557, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.016112, curvature_1_m: 53.4786, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -75.0, speed_m_s: 0.0130957, curvature_1_m: 50.9994, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.010669, curvature_1_m: 42.3886, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -25.0, speed_m_s: 0.00898962, curvature_1_m: 32.9477, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.00835613, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 25.0, speed_m_s: 0.00898962, curvature_1_m: -32.9477, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.010669, curvature_1_m: -42.3886, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 75.0, speed_m_s: 0.0130957, curvature_1_m: -50.9994, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.016112, curvature_1_m: -53.4786, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 125.0, speed_m_s: 0.0180545, curvature_1_m: -66.9557, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.0201047, curvature_1_m: -103.275, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 175.0, speed_m_s: 0.0226797, curvature_1_m: -97.3027, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0234955, curvature_1_m: -89.2616, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 225.0, speed_m_s: 0.0208482, curvature_1_m: -82.3631, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.0165049, curvature_1_m: -63.395, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.0220357, curvature_1_m: 82.118, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -225.0, speed_m_s: 0.0264176, curvature_1_m: 92.0411, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0275551, curvature_1_m: 99.0554, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -175.0, speed_m_s: 0.0260373, curvature_1_m: 104.029, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0227625, curvature_1_m: 108.447, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -125.0, speed_m_s: 0.019736, curvature_1_m: 68.5803, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0177294, curvature_1_m: 54.0212, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -75.0, speed_m_s: 0.0138178, curvature_1_m: 55.0419, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0120537, curvature_1_m: 49.3394, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -25.0, speed_m_s: 0.010944, curvature_1_m: 29.5548, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0104405, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 25.0, speed_m_s: 0.010944, curvature_1_m: -29.5548, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0120537, curvature_1_m: -49.3394, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 75.0, speed_m_s: 0.0138178, curvature_1_m: -55.0419, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0177294, curvature_1_m: -54.0212, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 125.0, speed_m_s: 0.019736, curvature_1_m: -68.5803, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0227625, curvature_1_m: -108.447, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 175.0, speed_m_s: 0.0260373, curvature_1_m: -104.029, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0275551, curvature_1_m: -99.0554, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 225.0, speed_m_s: 0.0264176, curvature_1_m: -92.0411, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.0220357, curvature_1_m: -82.118, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.02777, curvature_1_m: 93.5139, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -225.0, speed_m_s: 0.0314561, curvature_1_m: 100.409, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0319446, curvature_1_m: 104.461, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -175.0, speed_m_s: 0.0295291, curvature_1_m: 108.214, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0255844, curvature_1_m: 111.629, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -125.0, speed_m_s: 0.0213633, curvature_1_m: 69.0088, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0194382, curvature_1_m: 53.0004, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -75.0, speed_m_s: 0.015401, curvature_1_m: 54.0934, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0128759, curvature_1_m: 50.5164, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -25.0, speed_m_s: 0.0118952, curvature_1_m: 35.6265, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0116064, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 25.0, speed_m_s: 0.0118952, curvature_1_m: -35.6265, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0128759, curvature_1_m: -50.5164, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 75.0, speed_m_s: 0.015401, curvature_1_m: -54.0934, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0194382, curvature_1_m: -53.0004, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 125.0, speed_m_s: 0.0213633, curvature_1_m: -69.0088, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0255844, curvature_1_m: -111.629, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 175.0, speed_m_s: 0.0295291, curvature_1_m: -108.214, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0319446, curvature_1_m: -104.461, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 225.0, speed_m_s: 0.0314561, curvature_1_m: -100.409, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.02777, curvature_1_m: -93.5139, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.0334932, curvature_1_m: 101.326, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -225.0, speed_m_s: 0.036784, curvature_1_m: 105.103, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0363891, curvature_1_m: 107.943, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -175.0, speed_m_s: 0.0330545, curvature_1_m: 111.157, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.025341, curvature_1_m: 77.961, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -125.0, speed_m_s: 0.0230839, curvature_1_m: 68.071, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.021125, curvature_1_m: 50.609, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -75.0, speed_m_s: 0.0173975, curvature_1_m: 51.451, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.0142874, curvature_1_m: 48.4666, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -25.0, speed_m_s: 0.0128463, curvature_1_m: 34.2379, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0126919, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 25.0, speed_m_s: 0.0128463, curvature_1_m: -34.2379, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.0142874, curvature_1_m: -48.4666, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 75.0, speed_m_s: 0.0173975, curvature_1_m: -51.451, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.021125, curvature_1_m: -50.609, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 125.0, speed_m_s: 0.0230839, curvature_1_m: -68.071, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.025341, curvature_1_m: -77.961, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 175.0, speed_m_s: 0.0330545, curvature_1_m: -111.157, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0363891, curvature_1_m: -107.943, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 225.0, speed_m_s: 0.036784, curvature_1_m: -105.103, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.0334932, curvature_1_m: -101.326, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.0397161, curvature_1_m: 105.422, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -225.0, speed_m_s: 0.0421816, curvature_1_m: 108.045, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.0407691, curvature_1_m: 110.571, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -175.0, speed_m_s: 0.0367898, curvature_1_m: 112.749, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0273794, curvature_1_m: 77.1775, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -125.0, speed_m_s: 0.0248845, curvature_1_m: 66.3819, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0229175, curvature_1_m: 47.5118, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -75.0, speed_m_s: 0.0199031, curvature_1_m: 48.3198, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0163782, curvature_1_m: 43.8571, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -25.0, speed_m_s: 0.0145753, curvature_1_m: 29.522, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0143663, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 25.0, speed_m_s: 0.0145753, curvature_1_m: -29.522, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0163782, curvature_1_m: -43.8571, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 75.0, speed_m_s: 0.0199031, curvature_1_m: -48.3198, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0229175, curvature_1_m: -47.5118, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 125.0, speed_m_s: 0.0248845, curvature_1_m: -66.3819, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0273794, curvature_1_m: -77.1775, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 175.0, speed_m_s: 0.0367898, curvature_1_m: -112.749, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.0407691, curvature_1_m: -110.571, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 225.0, speed_m_s: 0.0421816, curvature_1_m: -108.045, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.0397161, curvature_1_m: -105.422, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.0459968, curvature_1_m: 107.948, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -225.0, speed_m_s: 0.0477299, curvature_1_m: 109.691, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0453683, curvature_1_m: 111.969, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -175.0, speed_m_s: 0.040655, curvature_1_m: 113.66, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0296035, curvature_1_m: 75.6194, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -125.0, speed_m_s: 0.0268572, curvature_1_m: 64.0262, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0248206, curvature_1_m: 44.1379, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -75.0, speed_m_s: 0.0219594, curvature_1_m: 44.5708, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0189409, curvature_1_m: 39.1161, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -25.0, speed_m_s: 0.0172703, curvature_1_m: 23.3969, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0172479, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 25.0, speed_m_s: 0.0172703, curvature_1_m: -23.3969, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0189409, curvature_1_m: -39.1161, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 75.0, speed_m_s: 0.0219594, curvature_1_m: -44.5708, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0248206, curvature_1_m: -44.1379, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 125.0, speed_m_s: 0.0268572, curvature_1_m: -64.0262, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0296035, curvature_1_m: -75.6194, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 175.0, speed_m_s: 0.040655, curvature_1_m: -113.66, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0453683, curvature_1_m: -111.969, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 225.0, speed_m_s: 0.0477299, curvature_1_m: -109.691, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.0459968, curvature_1_m: -107.948, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.0523095, curvature_1_m: 109.463, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -225.0, speed_m_s: 0.0532116, curvature_1_m: 110.945, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0501414, curvature_1_m: 112.674, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -175.0, speed_m_s: 0.0446422, curvature_1_m: 114.073, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0322311, curvature_1_m: 73.6892, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -125.0, speed_m_s: 0.0291129, curvature_1_m: 61.0918, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.02688, curvature_1_m: 40.4949, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -75.0, speed_m_s: 0.0239323, curvature_1_m: 40.4078, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0217998, curvature_1_m: 34.2924, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -25.0, speed_m_s: 0.0204824, curvature_1_m: 19.0854, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0207533, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 25.0, speed_m_s: 0.0204824, curvature_1_m: -19.0854, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0217998, curvature_1_m: -34.2924, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 75.0, speed_m_s: 0.0239323, curvature_1_m: -40.4078, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.02688, curvature_1_m: -40.4949, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 125.0, speed_m_s: 0.0291129, curvature_1_m: -61.0918, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0322311, curvature_1_m: -73.6892, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 175.0, speed_m_s: 0.0446422, curvature_1_m: -114.073, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0501414, curvature_1_m: -112.674, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 225.0, speed_m_s: 0.0532116, curvature_1_m: -110.945, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.0523095, curvature_1_m: -109.463, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.0584673, curvature_1_m: 110.512, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -225.0, speed_m_s: 0.0586672, curvature_1_m: 111.845, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.0548855, curvature_1_m: 113.169, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -175.0, speed_m_s: 0.0487224, curvature_1_m: 114.187, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.0353034, curvature_1_m: 71.5768, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -125.0, speed_m_s: 0.0316609, curvature_1_m: 58.1184, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.0291538, curvature_1_m: 36.7728, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -75.0, speed_m_s: 0.0262209, curvature_1_m: 35.9494, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0242935, curvature_1_m: 28.977, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -25.0, speed_m_s: 0.0238737, curvature_1_m: 15.8375, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0246358, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 25.0, speed_m_s: 0.0238737, curvature_1_m: -15.8375, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0242935, curvature_1_m: -28.977, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 75.0, speed_m_s: 0.0262209, curvature_1_m: -35.9494, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.0291538, curvature_1_m: -36.7728, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 125.0, speed_m_s: 0.0316609, curvature_1_m: -58.1184, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.0353034, curvature_1_m: -71.5768, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 175.0, speed_m_s: 0.0487224, curvature_1_m: -114.187, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.0548855, curvature_1_m: -113.169, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 225.0, speed_m_s: 0.0586672, curvature_1_m: -111.845, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.0584673, curvature_1_m: -110.512, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.0646368, curvature_1_m: 111.322, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -225.0, speed_m_s: 0.0640646, curvature_1_m: 112.484, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.059687, curvature_1_m: 113.266, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -175.0, speed_m_s: 0.0528838, curvature_1_m: 114.066, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0398181, curvature_1_m: 68.727, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -125.0, speed_m_s: 0.0344589, curvature_1_m: 55.2229, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0316073, curvature_1_m: 33.0194, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -75.0, speed_m_s: 0.0290936, curvature_1_m: 30.9538, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.0273347, curvature_1_m: 23.6736, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -25.0, speed_m_s: 0.0273596, curvature_1_m: 12.5937, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.0282103, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 25.0, speed_m_s: 0.0273596, curvature_1_m: -12.5937, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.0273347, curvature_1_m: -23.6736, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 75.0, speed_m_s: 0.0290936, curvature_1_m: -30.9538, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0316073, curvature_1_m: -33.0194, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 125.0, speed_m_s: 0.0344589, curvature_1_m: -55.2229, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0398181, curvature_1_m: -68.727, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 175.0, speed_m_s: 0.0528838, curvature_1_m: -114.066, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.059687, curvature_1_m: -113.266, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 225.0, speed_m_s: 0.0640646, curvature_1_m: -112.484, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.0646368, curvature_1_m: -111.322, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0707729, curvature_1_m: 111.829, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -225.0, speed_m_s: 0.0697615, curvature_1_m: 112.522, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.0644821, curvature_1_m: 113.547, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -175.0, speed_m_s: 0.0571428, curvature_1_m: 113.812, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0447288, curvature_1_m: 66.1068, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -125.0, speed_m_s: 0.0376425, curvature_1_m: 52.3932, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0362003, curvature_1_m: 47.1811, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -75.0, speed_m_s: 0.0326407, curvature_1_m: 25.6579, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.0312291, curvature_1_m: 18.9516, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -25.0, speed_m_s: 0.0314704, curvature_1_m: 9.74832, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.0316355, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 25.0, speed_m_s: 0.0314704, curvature_1_m: -9.74832, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.0312291, curvature_1_m: -18.9516, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 75.0, speed_m_s: 0.0326407, curvature_1_m: -25.6579, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0362003, curvature_1_m: -47.1811, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 125.0, speed_m_s: 0.0376425, curvature_1_m: -52.3932, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0447288, curvature_1_m: -66.1068, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 175.0, speed_m_s: 0.0571428, curvature_1_m: -113.812, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.0644821, curvature_1_m: -113.547, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 225.0, speed_m_s: 0.0697615, curvature_1_m: -112.522, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0707729, curvature_1_m: -111.829, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.0767524, curvature_1_m: 112.022, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -225.0, speed_m_s: 0.0750667, curvature_1_m: 112.923, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0695168, curvature_1_m: 113.329, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -175.0, speed_m_s: 0.0615335, curvature_1_m: 113.277, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0500566, curvature_1_m: 63.4139, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -125.0, speed_m_s: 0.041651, curvature_1_m: 49.056, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0410502, curvature_1_m: 43.4144, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -75.0, speed_m_s: 0.0365228, curvature_1_m: 20.7546, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.0356069, curvature_1_m: 14.8996, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -25.0, speed_m_s: 0.0350319, curvature_1_m: 7.94255, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.0350799, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 25.0, speed_m_s: 0.0350319, curvature_1_m: -7.94255, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.0356069, curvature_1_m: -14.8996, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 75.0, speed_m_s: 0.0365228, curvature_1_m: -20.7546, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0410502, curvature_1_m: -43.4144, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 125.0, speed_m_s: 0.041651, curvature_1_m: -49.056, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0500566, curvature_1_m: -63.4139, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 175.0, speed_m_s: 0.0615335, curvature_1_m: -113.277, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0695168, curvature_1_m: -113.329, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 225.0, speed_m_s: 0.0750667, curvature_1_m: -112.923, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.0767524, curvature_1_m: -112.022, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0827773, curvature_1_m: 112.265, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -225.0, speed_m_s: 0.0806143, curvature_1_m: 112.771, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0744958, curvature_1_m: 112.939, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -175.0, speed_m_s: 0.0659924, curvature_1_m: 112.758, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.0558347, curvature_1_m: 61.0267, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -125.0, speed_m_s: 0.0466947, curvature_1_m: 46.2158, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.0465344, curvature_1_m: 39.9769, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -75.0, speed_m_s: 0.0398094, curvature_1_m: 17.1871, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.0390422, curvature_1_m: 12.4229, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -25.0, speed_m_s: 0.0385756, curvature_1_m: 6.6074, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.0386792, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 25.0, speed_m_s: 0.0385756, curvature_1_m: -6.6074, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.0390422, curvature_1_m: -12.4229, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 75.0, speed_m_s: 0.0398094, curvature_1_m: -17.1871, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.0465344, curvature_1_m: -39.9769, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 125.0, speed_m_s: 0.0466947, curvature_1_m: -46.2158, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.0558347, curvature_1_m: -61.0267, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 175.0, speed_m_s: 0.0659924, curvature_1_m: -112.758, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0744958, curvature_1_m: -112.939, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 225.0, speed_m_s: 0.0806143, curvature_1_m: -112.771, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0827773, curvature_1_m: -112.265, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0886474, curvature_1_m: 112.166, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -225.0, speed_m_s: 0.0859297, curvature_1_m: 112.774, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0794076, curvature_1_m: 112.667, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -175.0, speed_m_s: 0.0705368, curvature_1_m: 112.073, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.065387, curvature_1_m: 69.4489, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -125.0, speed_m_s: 0.0520815, curvature_1_m: 43.4509, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.0523003, curvature_1_m: 36.8458, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -75.0, speed_m_s: 0.0528479, curvature_1_m: 28.629, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.0426284, curvature_1_m: 10.4002, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -25.0, speed_m_s: 0.0422749, curvature_1_m: 5.50833, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.0424245, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 25.0, speed_m_s: 0.0422749, curvature_1_m: -5.50833, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.0426284, curvature_1_m: -10.4002, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 75.0, speed_m_s: 0.0528479, curvature_1_m: -28.629, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.0523003, curvature_1_m: -36.8458, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 125.0, speed_m_s: 0.0520815, curvature_1_m: -43.4509, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.065387, curvature_1_m: -69.4489, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 175.0, speed_m_s: 0.0705368, curvature_1_m: -112.073, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0794076, curvature_1_m: -112.667, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 225.0, speed_m_s: 0.0859297, curvature_1_m: -112.774, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0886474, curvature_1_m: -112.166, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0944879, curvature_1_m: 112.318, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -225.0, speed_m_s: 0.0912686, curvature_1_m: 112.687, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.0843211, curvature_1_m: 112.397, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -175.0, speed_m_s: 0.07521, curvature_1_m: 111.21, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0663221, curvature_1_m: 107.651, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -125.0, speed_m_s: 0.0616538, curvature_1_m: 50.2358, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.0584059, curvature_1_m: 34.0301, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -75.0, speed_m_s: 0.0592537, curvature_1_m: 26.1632, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.0603562, curvature_1_m: 17.5929, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -25.0, speed_m_s: 0.0461254, curvature_1_m: 4.5849, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.0463164, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 25.0, speed_m_s: 0.0461254, curvature_1_m: -4.5849, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.0603562, curvature_1_m: -17.5929, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 75.0, speed_m_s: 0.0592537, curvature_1_m: -26.1632, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.0584059, curvature_1_m: -34.0301, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 125.0, speed_m_s: 0.0616538, curvature_1_m: -50.2358, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0663221, curvature_1_m: -107.651, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 175.0, speed_m_s: 0.07521, curvature_1_m: -111.21, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.0843173, curvature_1_m: -112.396, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 225.0, speed_m_s: 0.0912656, curvature_1_m: -112.679, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0944771, curvature_1_m: -112.324, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 11.1876, speed_m_s: 0.00199516}
  curvature_1_m:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [55.72453853700725, 55.72453853700725, 55.72453853700725, 55.72453853700725, 29.065236470722986, -29.065236264559402,
      -55.72453954511005, -55.72453954511005, -55.72453954511005, -55.72453954511005]
    - [82.7516710308745, 82.7516710308745, 82.7516710308745, 73.8003343016622, 34.82705125323166, -34.827055592533085, -73.80033187968942,
      -82.75165704175555, -82.75165704175555, -82.75165704175555]
    - [106.09114426346987, 106.09114426346987, 106.09114426346987, 68.80868920959651, 33.98998012304148, -33.98998095673126,
      -68.80867646768729, -106.09113263986197, -106.09113263986197, -106.09113263986197]
    - [118.5477698550372, 118.5477698550372, 101.97926152579954, 44.79756930077406, 17.690013289090174, -17.68999710067618,
      -44.79758365076793, -101.97933907869762, -118.54783756036925, -118.54783756036925]
    - [119.62750686578998, 119.62750686578998, 94.26171671975571, 34.281504996828005, 6.002343971500537, -6.002346859531201,
      -34.28155417763694, -94.2617096822342, -119.62753668530968, -119.62753668530968]
    - [118.80435491486524, 118.80435491486524, 98.6554014605769, 42.016755939797704, 6.993075867871141, -6.993169752326992,
      -42.01664732586859, -98.654416297803, -118.80372978602284, -118.80372978602284]
  speed_m_s:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [-0.0043480676173323985, 0.0035400343709339616, 0.011156509859691327, 0.011514934710583291, 0.0066678020838666086, 0.006667803328909316,
      0.011514937675127599, 0.01115651016904702, 0.0035400284158002976, -0.00434807445257334]
    - [0.00964006400469982, 0.01774952971717629, 0.019844610826610314, 0.01449548593060623, 0.007890517950780634, 0.007890519850893677,
      0.014495483845789296, 0.019844597736869845, 0.01774950618861066, 0.009640024934143846]
    - [0.0322080490971596, 0.037685446851860864, 0.03150083322697306, 0.018665086561431593, 0.011051335454558067, 0.011051329061914942,
      0.01866507491441432, 0.03150083829330529, 0.037685468392238415, 0.03220804614650778]
    - [0.06143284422228985, 0.061771799231325364, 0.047600280142575564, 0.0289370197495919, 0.02287700332246808, 0.022876991752578832,
      0.028937036879167988, 0.0476003697822265, 0.06177193762648814, 0.061433028713507164]
    - [0.08476391185483065, 0.080364236189712, 0.06372596879363167, 0.044156523596468156, 0.03693064923003543, 0.036930672671309915,
      0.04415657199457611, 0.06372585178083967, 0.08036390977437648, 0.08476373675648531]
    - [0.10030086795895614, 0.09211335377956781, 0.07608955921140526, 0.058826732388227894, 0.048453531660321486, 0.04845363977509071,
      0.058826712490257435, 0.07608843828003801, 0.09211104589202107, 0.10029887964684092]
  residuals:
    curvature_1_m: [-1.443, -18.63, -18.66, -5.737, 9.847, 18.34, 34.04, -4.846, 9.314, 10.67, -7.778e-08, -10.67, -9.314,
      4.846, -34.04, -18.34, -9.847, 5.737, 18.66, 18.63, 1.443, -34.32, -24.4, -14.79, 5.005, 13.18, 27.19, -0.2532, -6.818,
      6.945, 1.601, 8.0e-07, -1.601, -6.945, 6.818, 0.2532, -27.19, -13.18, -5.005, 14.79, 24.4, 34.32, -28.96, -21.05, -0.5703,
      7.762, 19.7, 19.49, -12.7, -4.798, 5.035, -3.636, 1.123e-06, 3.636, -5.035, 4.798, 12.7, -19.49, -19.7, -7.762, 0.5703,
      21.05, 28.96, -25.42, -6.25, 1.732, 12.43, 23.16, -6.23, -10.59, -1.576, 4.211, 12.59, 9.808e-07, -12.59, -4.211, 1.576,
      10.59, 6.23, -23.16, -12.43, -1.732, 6.25, 25.42, -13.4, -3.116, 5.537, 14.28, 25.12, -6.078, -10.24, 2.828, 11.58,
      9.429, 4.629e-07, -9.429, -11.58, -2.828, 10.24, 6.078, -25.12, -14.28, -5.537, 3.116, 13.4, -7.288, 0.1765, 6.548,
      15.28, 26.76, -5.557, -10.07, 3.379, 13.99, 16.18, -3.414e-07, -16.18, -13.99, -3.379, 10.07, 5.557, -26.76, -15.28,
      -6.548, -0.1765, 7.288, -3.801, 0.8365, 6.818, 16.29, -7.258, -5.372, -10.41, 2.957, 13.74, 15.78, -1.338e-06, -15.78,
      -13.74, -2.957, 10.41, 5.372, 7.258, -16.29, -6.818, -0.8365, 3.801, -3.286, 0.5572, 7.17, 16.94, -7.506, -5.224, -10.89,
      2.526, 11.32, 12.29, -2.382e-06, -12.29, -11.32, -2.526, 10.89, 5.224, 7.506, -16.94, -7.17, -0.5572, 3.286, -3.676,
      -0.3037, 7.088, 17.72, -7.825, -5.201, -11.24, 1.826, 9.065, 7.569, -3.294e-06, -7.569, -9.065, -1.826, 11.24, 5.201,
      7.825, -17.72, -7.088, 0.3037, 3.676, -4.491, -0.9395, 6.974, 18.64, -7.996, -5.389, -11.59, 0.9327, 6.923, 4.79, -3.897e-06,
      -4.79, -6.923, -0.9327, 11.59, 5.389, 7.996, -18.64, -6.974, 0.9395, 4.491, -5.261, -1.409, 7.171, 19.72, -8.008, -5.419,
      -11.92, -0.1638, 4.391, 3.15, -4.01e-06, -3.15, -4.391, 0.1638, 11.92, 5.42, 8.008, -19.72, -7.171, 1.409, 5.261, -5.839,
      -1.715, 7.354, 20.87, -8.6, -5.349, -12.33, -1.835, 1.877, 1.536, -3.449e-06, -1.536, -1.877, 1.835, 12.33, 5.349, 8.6,
      -20.87, -7.353, 1.715, 5.839, -6.341, -2.287, 7.945, 21.95, -9.066, -5.455, 4.883, -4.061, -0.217, 0.2508, -1.631e-06,
      -0.2508, 0.217, 4.061, -4.883, 5.455, 9.066, -21.95, -7.945, 2.287, 6.341, -6.799, -2.232, 8.074, 22.52, -10.09, -6.717,
      3.47, -6.504, -2.075, -0.2162, 2.644e-06, 0.2162, 2.075, 6.504, -3.47, 6.717, 10.09, -22.52, -8.074, 2.232, 6.799, -6.867,
      -2.542, 7.872, 22.54, -11.67, -8.549, 1.282, -8.583, -3.075, -0.5905, 1.063e-05, 0.5905, 3.075, 8.583, -1.282, 8.549,
      11.67, -22.54, -7.872, 2.542, 6.867, -6.955, -2.577, 7.436, 21.53, -3.715, -11.79, -2.113, 3.008, -4.619, -1.263, 2.357e-05,
      1.263, 4.619, -3.008, 2.113, 11.79, 3.715, -21.53, -7.436, 2.577, 6.955, -6.486, -2.658, 6.457, 19.16, 32.37, -7.392,
      -7.114, -1.012, 1.771, -2.452, 4.272e-05, 2.452, -1.771, 1.012, 7.114, 7.391, -32.37, -19.16, -6.456, 2.665, 6.48]
    speed_m_s: [0.006437, 0.0005513, -0.002076, 0.001923, 0.001608, 0.0004675, -0.001346, 0.001436, -0.0006345, -0.001422,
      -0.002231, -0.001422, -0.0006345, 0.001436, -0.001346, 0.0004675, 0.001608, 0.001923, -0.002076, 0.0005513, 0.006437,
      0.0009132, -0.003207, 0.00119, 0.001576, 0.001148, -0.0005344, 0.0009057, 0.001231, -0.000674, 0.0002908, -0.0004399,
      0.0002908, -0.000674, 0.001231, 0.0009057, -0.0005344, 0.001148, 0.001576, 0.00119, -0.003207, 0.0009132, -0.002998,
      -0.0003193, 0.0004789, 0.001145, 0.0002448, -0.0005269, 0.001324, 0.000596, -0.0006062, 0.001864, 0.001251, 0.001864,
      -0.0006062, 0.000596, 0.001324, -0.0005269, 0.0002448, 0.001145, 0.0004789, -0.0003193, -0.002998, -0.0005292, -0.001162,
      0.000286, 0.0004664, -0.0001896, 0.0001407, 0.0007112, 3.691e-05, -0.0004769, -0.0009228, -0.001143, -0.0009228, -0.0004769,
      3.691e-05, 0.0007112, 0.0001407, -0.0001896, 0.0004664, 0.000286, -0.001162, -0.0005292, -0.001342, -0.001086, -0.0001455,
      0.0003161, -0.0002081, -0.0002082, 0.0007402, -0.000581, -0.000317, -0.0001462, -0.0002209, -0.0001462, -0.000317, -0.000581,
      0.0007402, -0.0002082, -0.0002081, 0.0003161, -0.0001455, -0.001086, -0.001342, -0.001686, -0.001224, 2.23e-05, 0.0004805,
      2.898e-05, -0.0006012, 0.0007994, -0.0004576, -0.000883, -0.0005633, -0.0004173, -0.0005633, -0.000883, -0.0004576,
      0.0007994, -0.0006012, 2.897e-05, 0.0004805, 2.228e-05, -0.001224, -0.001686, -0.001853, -0.0008665, 0.0004035, 0.0007597,
      -0.002794, -0.0009636, 0.0007153, -8.962e-05, -0.001064, -0.001206, -0.0009266, -0.001206, -0.001064, -8.962e-05, 0.0007153,
      -0.0009636, -0.002794, 0.0007597, 0.0004035, -0.0008665, -0.001853, -0.001403, -0.0003136, 0.0007968, 0.001253, -0.003399,
      -0.001371, 0.0005631, 0.0005769, -0.0008006, -0.001321, -0.001102, -0.001321, -0.0008006, 0.0005769, 0.0005631, -0.001371,
      -0.003399, 0.001253, 0.0007968, -0.0003137, -0.001403, -0.0008475, 0.0004503, 0.001423, 0.00182, -0.003942, -0.001786,
      0.0003, 0.0005466, -0.0003275, -0.0007384, -0.0003417, -0.0007384, -0.0003274, 0.0005466, 0.0003, -0.001786, -0.003942,
      0.00182, 0.001423, 0.0004502, -0.0008476, -0.0002797, 0.001143, 0.002173, 0.002391, -0.004265, -0.002153, -7.622e-05,
      0.0001483, 0.0001537, 7.318e-05, 0.000755, 7.319e-05, 0.0001537, 0.0001483, -7.623e-05, -0.002153, -0.004265, 0.00239,
      0.002173, 0.001143, -0.0002798, 4.458e-05, 0.001741, 0.002783, 0.002874, -0.004387, -0.002518, -0.0005552, -0.000256,
      -4.482e-05, 0.0007578, 0.001925, 0.0007578, -4.482e-05, -0.000256, -0.0005552, -0.002519, -0.004387, 0.002874, 0.002783,
      0.001741, 4.45e-05, 0.0002231, 0.002147, 0.003275, 0.003197, -0.003368, -0.002981, -0.00122, -0.0004357, -3.713e-05,
      0.001211, 0.002468, 0.001211, -3.713e-05, -0.0004357, -0.00122, -0.002981, -0.003368, 0.003197, 0.003275, 0.002147,
      0.000223, 0.0001246, 0.002644, 0.00351, 0.003291, -0.002349, -0.003501, -0.0002044, -0.0003828, 0.0004136, 0.001906,
      0.002485, 0.001906, 0.0004136, -0.0003828, -0.0002044, -0.003501, -0.002349, 0.003291, 0.00351, 0.002645, 0.0001246,
      -0.0004869, 0.002452, 0.003635, 0.003071, -0.001451, -0.003799, 0.0004459, -0.0005881, 0.0008038, 0.001547, 0.002032,
      0.001547, 0.0008038, -0.0005882, 0.0004459, -0.003799, -0.001451, 0.003071, 0.003635, 0.002452, -0.0004867, -0.001524,
      0.002112, 0.003257, 0.002351, -0.0007888, -0.003831, 0.000939, -0.00214, -0.0004316, 0.0005407, 0.001123, 0.0005407,
      -0.0004317, -0.00214, 0.0009391, -0.003831, -0.0007886, 0.002351, 0.003258, 0.002113, -0.001524, -0.003303, 0.00106,
      0.002265, 0.001026, 0.002815, -0.004454, 0.0007534, 0.005152, -0.002339, -0.001064, -0.0003713, -0.001064, -0.002339,
      0.005152, 0.0007534, -0.004454, 0.002815, 0.001026, 0.002266, 0.001061, -0.003302, -0.005813, -0.0005408, 0.000629,
      -0.0009844, -0.00318, -0.001991, -0.0002223, 0.004746, 0.008934, -0.003396, -0.002569, -0.003396, 0.008934, 0.004746,
      -0.0002222, -0.00199, -0.003179, -0.0009832, 0.0006268, -0.0005418, -0.005822]
