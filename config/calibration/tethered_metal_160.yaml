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
  run_time_s: 3.3
points:
- {vpp: 100.0, bias_v: -250.0, speed_m_s: 0.103382, curvature_1_m: 6.09522, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -225.0, speed_m_s: 0.101785, curvature_1_m: 9.79199, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -200.0, speed_m_s: 0.0775434, curvature_1_m: 12.2417, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -175.0, speed_m_s: 0.0633562, curvature_1_m: 13.3223, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -150.0, speed_m_s: 0.0449465, curvature_1_m: 14.955, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -125.0, speed_m_s: 0.0363227, curvature_1_m: 15.1434, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -100.0, speed_m_s: 0.0242709, curvature_1_m: 18.1198, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -75.0, speed_m_s: 0.0158393, curvature_1_m: 18.627, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -50.0, speed_m_s: 0.00888372, curvature_1_m: 23.0089, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: -25.0, speed_m_s: 0.00598239, curvature_1_m: 19.1995, direction: ccw, source: sim}
- {vpp: 100.0, bias_v: 0.0, speed_m_s: 0.00527485, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 100.0, bias_v: 25.0, speed_m_s: 0.00598239, curvature_1_m: -19.1995, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 50.0, speed_m_s: 0.00888372, curvature_1_m: -23.0089, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 75.0, speed_m_s: 0.0158393, curvature_1_m: -18.627, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 100.0, speed_m_s: 0.0242709, curvature_1_m: -18.1198, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 125.0, speed_m_s: 0.0363227, curvature_1_m: -15.1434, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 150.0, speed_m_s: 0.0449465, curvature_1_m: -14.955, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 175.0, speed_m_s: 0.0633562, curvature_1_m: -13.3223, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 200.0, speed_m_s: 0.0775434, curvature_1_m: -12.2417, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 225.0, speed_m_s: 0.101785, curvature_1_m: -9.79199, direction: cw, source: sim}
- {vpp: 100.0, bias_v: 250.0, speed_m_s: 0.103382, curvature_1_m: -6.09522, direction: cw, source: sim}
- {vpp: 125.0, bias_v: -250.0, speed_m_s: 0.119341, curvature_1_m: 10.9798, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -225.0, speed_m_s: 0.102773, curvature_1_m: 12.6218, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -200.0, speed_m_s: 0.0778533, curvature_1_m: 14.795, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -175.0, speed_m_s: 0.0660049, curvature_1_m: 15.8698, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -150.0, speed_m_s: 0.0498718, curvature_1_m: 16.9861, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -125.0, speed_m_s: 0.0362889, curvature_1_m: 20.4158, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -100.0, speed_m_s: 0.0259738, curvature_1_m: 22.3767, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -75.0, speed_m_s: 0.0181115, curvature_1_m: 22.8762, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -50.0, speed_m_s: 0.0126605, curvature_1_m: 21.9365, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: -25.0, speed_m_s: 0.00909045, curvature_1_m: 14.092, direction: ccw, source: sim}
- {vpp: 125.0, bias_v: 0.0, speed_m_s: 0.00668341, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 125.0, bias_v: 25.0, speed_m_s: 0.00909045, curvature_1_m: -14.092, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 50.0, speed_m_s: 0.0126605, curvature_1_m: -21.9365, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 75.0, speed_m_s: 0.0181115, curvature_1_m: -22.8762, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 100.0, speed_m_s: 0.0259738, curvature_1_m: -22.3767, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 125.0, speed_m_s: 0.0362889, curvature_1_m: -20.4158, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 150.0, speed_m_s: 0.0498718, curvature_1_m: -16.9861, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 175.0, speed_m_s: 0.0660049, curvature_1_m: -15.8698, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 200.0, speed_m_s: 0.0778533, curvature_1_m: -14.795, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 225.0, speed_m_s: 0.102773, curvature_1_m: -12.6218, direction: cw, source: sim}
- {vpp: 125.0, bias_v: 250.0, speed_m_s: 0.119341, curvature_1_m: -10.9798, direction: cw, source: sim}
- {vpp: 150.0, bias_v: -250.0, speed_m_s: 0.133537, curvature_1_m: 13.962, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -225.0, speed_m_s: 0.107853, curvature_1_m: 14.5187, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -200.0, speed_m_s: 0.0883371, curvature_1_m: 15.0302, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -175.0, speed_m_s: 0.0631733, curvature_1_m: 18.8216, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -150.0, speed_m_s: 0.051504, curvature_1_m: 20.7473, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -125.0, speed_m_s: 0.0396968, curvature_1_m: 21.2116, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -100.0, speed_m_s: 0.0284238, curvature_1_m: 23.4812, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -75.0, speed_m_s: 0.0213515, curvature_1_m: 20.9477, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -50.0, speed_m_s: 0.0155777, curvature_1_m: 22.1218, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: -25.0, speed_m_s: 0.0117873, curvature_1_m: 14.1042, direction: ccw, source: sim}
- {vpp: 150.0, bias_v: 0.0, speed_m_s: 0.0113437, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 150.0, bias_v: 25.0, speed_m_s: 0.0117873, curvature_1_m: -14.1042, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 50.0, speed_m_s: 0.0155777, curvature_1_m: -22.1218, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 75.0, speed_m_s: 0.0213515, curvature_1_m: -20.9477, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 100.0, speed_m_s: 0.0284238, curvature_1_m: -23.4812, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 125.0, speed_m_s: 0.0396968, curvature_1_m: -21.2116, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 150.0, speed_m_s: 0.051504, curvature_1_m: -20.7473, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 175.0, speed_m_s: 0.0631733, curvature_1_m: -18.8216, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 200.0, speed_m_s: 0.0883371, curvature_1_m: -15.0302, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 225.0, speed_m_s: 0.107853, curvature_1_m: -14.5187, direction: cw, source: sim}
- {vpp: 150.0, bias_v: 250.0, speed_m_s: 0.133537, curvature_1_m: -13.962, direction: cw, source: sim}
- {vpp: 175.0, bias_v: -250.0, speed_m_s: 0.126676, curvature_1_m: 15.4765, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -225.0, speed_m_s: 0.108638, curvature_1_m: 16.9469, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -200.0, speed_m_s: 0.0833761, curvature_1_m: 18.9078, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -175.0, speed_m_s: 0.069597, curvature_1_m: 20.8084, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -150.0, speed_m_s: 0.058386, curvature_1_m: 20.8747, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -125.0, speed_m_s: 0.0453751, curvature_1_m: 19.5389, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -100.0, speed_m_s: 0.0350309, curvature_1_m: 18.8912, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -75.0, speed_m_s: 0.024646, curvature_1_m: 21.9824, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -50.0, speed_m_s: 0.0216304, curvature_1_m: 17.3694, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: -25.0, speed_m_s: 0.0171643, curvature_1_m: 9.58905, direction: ccw, source: sim}
- {vpp: 175.0, bias_v: 0.0, speed_m_s: 0.0162805, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 175.0, bias_v: 25.0, speed_m_s: 0.0171643, curvature_1_m: -9.58905, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 50.0, speed_m_s: 0.0216304, curvature_1_m: -17.3694, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 75.0, speed_m_s: 0.024646, curvature_1_m: -21.9824, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 100.0, speed_m_s: 0.0350309, curvature_1_m: -18.8912, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 125.0, speed_m_s: 0.0453751, curvature_1_m: -19.5389, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 150.0, speed_m_s: 0.058386, curvature_1_m: -20.8747, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 175.0, speed_m_s: 0.069597, curvature_1_m: -20.8084, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 200.0, speed_m_s: 0.0833761, curvature_1_m: -18.9078, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 225.0, speed_m_s: 0.108638, curvature_1_m: -16.9469, direction: cw, source: sim}
- {vpp: 175.0, bias_v: 250.0, speed_m_s: 0.126676, curvature_1_m: -15.4765, direction: cw, source: sim}
- {vpp: 200.0, bias_v: -250.0, speed_m_s: 0.134434, curvature_1_m: 17.155, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -225.0, speed_m_s: 0.108582, curvature_1_m: 20.2444, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -200.0, speed_m_s: 0.0905724, curvature_1_m: 20.3351, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -175.0, speed_m_s: 0.0741349, curvature_1_m: 23.2488, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -150.0, speed_m_s: 0.0612607, curvature_1_m: 22.6986, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -125.0, speed_m_s: 0.0501439, curvature_1_m: 20.7447, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -100.0, speed_m_s: 0.0373767, curvature_1_m: 23.6772, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -75.0, speed_m_s: 0.0326334, curvature_1_m: 18.2243, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -50.0, speed_m_s: 0.0230417, curvature_1_m: 17.0447, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: -25.0, speed_m_s: 0.019657, curvature_1_m: 10.2673, direction: ccw, source: sim}
- {vpp: 200.0, bias_v: 0.0, speed_m_s: 0.0179733, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 200.0, bias_v: 25.0, speed_m_s: 0.019657, curvature_1_m: -10.2673, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 50.0, speed_m_s: 0.0230417, curvature_1_m: -17.0447, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 75.0, speed_m_s: 0.0326334, curvature_1_m: -18.2243, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 100.0, speed_m_s: 0.0373767, curvature_1_m: -23.6772, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 125.0, speed_m_s: 0.0501439, curvature_1_m: -20.7447, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 150.0, speed_m_s: 0.0612607, curvature_1_m: -22.6986, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 175.0, speed_m_s: 0.0741349, curvature_1_m: -23.2488, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 200.0, speed_m_s: 0.0905724, curvature_1_m: -20.3351, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 225.0, speed_m_s: 0.108582, curvature_1_m: -20.2444, direction: cw, source: sim}
- {vpp: 200.0, bias_v: 250.0, speed_m_s: 0.134434, curvature_1_m: -17.155, direction: cw, source: sim}
- {vpp: 225.0, bias_v: -250.0, speed_m_s: 0.122331, curvature_1_m: 25.204, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -225.0, speed_m_s: 0.0890986, curvature_1_m: 23.1648, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -200.0, speed_m_s: 0.0935829, curvature_1_m: 20.1234, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -175.0, speed_m_s: 0.0687603, curvature_1_m: 22.9574, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -150.0, speed_m_s: 0.0653544, curvature_1_m: 24.0122, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -125.0, speed_m_s: 0.0492274, curvature_1_m: 27.3076, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -100.0, speed_m_s: 0.0405488, curvature_1_m: 24.603, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -75.0, speed_m_s: 0.0359366, curvature_1_m: 18.3796, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -50.0, speed_m_s: 0.0272543, curvature_1_m: 18.2317, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: -25.0, speed_m_s: 0.0271772, curvature_1_m: 9.3312, direction: ccw, source: sim}
- {vpp: 225.0, bias_v: 0.0, speed_m_s: 0.0232635, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 225.0, bias_v: 25.0, speed_m_s: 0.0271772, curvature_1_m: -9.3312, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 50.0, speed_m_s: 0.0272543, curvature_1_m: -18.2317, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 75.0, speed_m_s: 0.0359366, curvature_1_m: -18.3796, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 100.0, speed_m_s: 0.0405488, curvature_1_m: -24.603, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 125.0, speed_m_s: 0.0492274, curvature_1_m: -27.3076, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 150.0, speed_m_s: 0.0653544, curvature_1_m: -24.0122, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 175.0, speed_m_s: 0.0687603, curvature_1_m: -22.9574, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 200.0, speed_m_s: 0.0935829, curvature_1_m: -20.1234, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 225.0, speed_m_s: 0.0890986, curvature_1_m: -23.1648, direction: cw, source: sim}
- {vpp: 225.0, bias_v: 250.0, speed_m_s: 0.122331, curvature_1_m: -25.204, direction: cw, source: sim}
- {vpp: 250.0, bias_v: -250.0, speed_m_s: 0.12581, curvature_1_m: 23.0127, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -225.0, speed_m_s: 0.105978, curvature_1_m: 24.9664, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -200.0, speed_m_s: 0.0950482, curvature_1_m: 22.6824, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -175.0, speed_m_s: 0.0837509, curvature_1_m: 21.1653, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -150.0, speed_m_s: 0.0641514, curvature_1_m: 25.9625, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -125.0, speed_m_s: 0.0585648, curvature_1_m: 20.0544, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -100.0, speed_m_s: 0.0430911, curvature_1_m: 24.906, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -75.0, speed_m_s: 0.0402717, curvature_1_m: 15.9558, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -50.0, speed_m_s: 0.033741, curvature_1_m: 14.9136, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: -25.0, speed_m_s: 0.0311031, curvature_1_m: 8.86843, direction: ccw, source: sim}
- {vpp: 250.0, bias_v: 0.0, speed_m_s: 0.0306437, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 250.0, bias_v: 25.0, speed_m_s: 0.0311031, curvature_1_m: -8.86843, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 50.0, speed_m_s: 0.033741, curvature_1_m: -14.9136, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 75.0, speed_m_s: 0.0402717, curvature_1_m: -15.9558, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 100.0, speed_m_s: 0.0430911, curvature_1_m: -24.906, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 125.0, speed_m_s: 0.0585648, curvature_1_m: -20.0544, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 150.0, speed_m_s: 0.0641514, curvature_1_m: -25.9625, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 175.0, speed_m_s: 0.0837509, curvature_1_m: -21.1653, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 200.0, speed_m_s: 0.0950482, curvature_1_m: -22.6824, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 225.0, speed_m_s: 0.105978, curvature_1_m: -24.9664, direction: cw, source: sim}
- {vpp: 250.0, bias_v: 250.0, speed_m_s: 0.12581, curvature_1_m: -23.0127, direction: cw, source: sim}
- {vpp: 275.0, bias_v: -250.0, speed_m_s: 0.13404, curvature_1_m: 20.5495, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -225.0, speed_m_s: 0.0848892, curvature_1_m: 27.8842, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -200.0, speed_m_s: 0.095034, curvature_1_m: 24.8489, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -175.0, speed_m_s: 0.0789873, curvature_1_m: 26.9046, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -150.0, speed_m_s: 0.0683118, curvature_1_m: 23.8127, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -125.0, speed_m_s: 0.0659918, curvature_1_m: 22.8137, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -100.0, speed_m_s: 0.0499297, curvature_1_m: 25.5402, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -75.0, speed_m_s: 0.0447259, curvature_1_m: 22.1857, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -50.0, speed_m_s: 0.0374747, curvature_1_m: 16.8736, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: -25.0, speed_m_s: 0.0387591, curvature_1_m: 7.17074, direction: ccw, source: sim}
- {vpp: 275.0, bias_v: 0.0, speed_m_s: 0.0353781, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 275.0, bias_v: 25.0, speed_m_s: 0.0387591, curvature_1_m: -7.17074, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 50.0, speed_m_s: 0.0374747, curvature_1_m: -16.8736, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 75.0, speed_m_s: 0.0447259, curvature_1_m: -22.1857, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 100.0, speed_m_s: 0.0499297, curvature_1_m: -25.5402, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 125.0, speed_m_s: 0.0659918, curvature_1_m: -22.8137, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 150.0, speed_m_s: 0.0683118, curvature_1_m: -23.8127, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 175.0, speed_m_s: 0.0789873, curvature_1_m: -26.9046, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 200.0, speed_m_s: 0.095034, curvature_1_m: -24.8489, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 225.0, speed_m_s: 0.0848892, curvature_1_m: -27.8842, direction: cw, source: sim}
- {vpp: 275.0, bias_v: 250.0, speed_m_s: 0.13404, curvature_1_m: -20.5495, direction: cw, source: sim}
- {vpp: 300.0, bias_v: -250.0, speed_m_s: 0.125319, curvature_1_m: 29.8333, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -225.0, speed_m_s: 0.0905627, curvature_1_m: 36.7657, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -200.0, speed_m_s: 0.0828148, curvature_1_m: 31.0706, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -175.0, speed_m_s: 0.0873163, curvature_1_m: 29.5782, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -150.0, speed_m_s: 0.0821259, curvature_1_m: 29.3461, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -125.0, speed_m_s: 0.0708532, curvature_1_m: 24.6933, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -100.0, speed_m_s: 0.0600414, curvature_1_m: 21.922, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -75.0, speed_m_s: 0.0527757, curvature_1_m: 18.3238, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -50.0, speed_m_s: 0.0476852, curvature_1_m: 13.5445, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: -25.0, speed_m_s: 0.0472948, curvature_1_m: 5.79883, direction: ccw, source: sim}
- {vpp: 300.0, bias_v: 0.0, speed_m_s: 0.0433419, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 300.0, bias_v: 25.0, speed_m_s: 0.0472948, curvature_1_m: -5.79883, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 50.0, speed_m_s: 0.0476852, curvature_1_m: -13.5445, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 75.0, speed_m_s: 0.0527757, curvature_1_m: -18.3238, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 100.0, speed_m_s: 0.0600414, curvature_1_m: -21.922, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 125.0, speed_m_s: 0.0708532, curvature_1_m: -24.6933, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 150.0, speed_m_s: 0.0821259, curvature_1_m: -29.3461, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 175.0, speed_m_s: 0.0873163, curvature_1_m: -29.5782, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 200.0, speed_m_s: 0.0828148, curvature_1_m: -31.0706, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 225.0, speed_m_s: 0.0905627, curvature_1_m: -36.7657, direction: cw, source: sim}
- {vpp: 300.0, bias_v: 250.0, speed_m_s: 0.125319, curvature_1_m: -29.8333, direction: cw, source: sim}
- {vpp: 325.0, bias_v: -250.0, speed_m_s: 0.108375, curvature_1_m: 37.2377, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -225.0, speed_m_s: 0.120755, curvature_1_m: 24.0031, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -200.0, speed_m_s: 0.0949869, curvature_1_m: 31.4153, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -175.0, speed_m_s: 0.102119, curvature_1_m: 26.273, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -150.0, speed_m_s: 0.0870957, curvature_1_m: 25.6374, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -125.0, speed_m_s: 0.0714472, curvature_1_m: 22.8107, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -100.0, speed_m_s: 0.0588369, curvature_1_m: 25.7585, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -75.0, speed_m_s: 0.0470669, curvature_1_m: 21.0488, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -50.0, speed_m_s: 0.0527346, curvature_1_m: 13.6492, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: -25.0, speed_m_s: 0.0518246, curvature_1_m: 6.22592, direction: ccw, source: sim}
- {vpp: 325.0, bias_v: 0.0, speed_m_s: 0.0474686, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 325.0, bias_v: 25.0, speed_m_s: 0.0518246, curvature_1_m: -6.22592, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 50.0, speed_m_s: 0.0527346, curvature_1_m: -13.6492, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 75.0, speed_m_s: 0.0470669, curvature_1_m: -21.0488, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 100.0, speed_m_s: 0.0588369, curvature_1_m: -25.7585, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 125.0, speed_m_s: 0.0714472, curvature_1_m: -22.8107, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 150.0, speed_m_s: 0.0870957, curvature_1_m: -25.6374, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 175.0, speed_m_s: 0.102119, curvature_1_m: -26.273, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 200.0, speed_m_s: 0.0949869, curvature_1_m: -31.4153, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 225.0, speed_m_s: 0.120755, curvature_1_m: -24.0031, direction: cw, source: sim}
- {vpp: 325.0, bias_v: 250.0, speed_m_s: 0.108375, curvature_1_m: -37.2377, direction: cw, source: sim}
- {vpp: 350.0, bias_v: -250.0, speed_m_s: 0.102564, curvature_1_m: 37.0671, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -225.0, speed_m_s: 0.0906349, curvature_1_m: 42.5625, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -200.0, speed_m_s: 0.097469, curvature_1_m: 28.7559, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -175.0, speed_m_s: 0.0886518, curvature_1_m: 30.2816, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -150.0, speed_m_s: 0.085389, curvature_1_m: 27.1281, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -125.0, speed_m_s: 0.0721764, curvature_1_m: 26.7053, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -100.0, speed_m_s: 0.069061, curvature_1_m: 22.9485, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -75.0, speed_m_s: 0.0513757, curvature_1_m: 21.0383, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -50.0, speed_m_s: 0.0639786, curvature_1_m: 10.2638, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: -25.0, speed_m_s: 0.0527414, curvature_1_m: 6.72019, direction: ccw, source: sim}
- {vpp: 350.0, bias_v: 0.0, speed_m_s: 0.0569499, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 350.0, bias_v: 25.0, speed_m_s: 0.0527414, curvature_1_m: -6.72019, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 50.0, speed_m_s: 0.0639786, curvature_1_m: -10.2638, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 75.0, speed_m_s: 0.0513757, curvature_1_m: -21.0383, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 100.0, speed_m_s: 0.069061, curvature_1_m: -22.9485, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 125.0, speed_m_s: 0.0721764, curvature_1_m: -26.7053, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 150.0, speed_m_s: 0.085389, curvature_1_m: -27.1281, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 175.0, speed_m_s: 0.0886518, curvature_1_m: -30.2816, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 200.0, speed_m_s: 0.097469, curvature_1_m: -28.7559, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 225.0, speed_m_s: 0.0906349, curvature_1_m: -42.5625, direction: cw, source: sim}
- {vpp: 350.0, bias_v: 250.0, speed_m_s: 0.102564, curvature_1_m: -37.0671, direction: cw, source: sim}
- {vpp: 375.0, bias_v: -250.0, speed_m_s: 0.141106, curvature_1_m: 24.8518, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -225.0, speed_m_s: 0.102155, curvature_1_m: 31.6983, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -200.0, speed_m_s: 0.0892674, curvature_1_m: 33.0331, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -175.0, speed_m_s: 0.0905287, curvature_1_m: 32.6064, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -150.0, speed_m_s: 0.0668516, curvature_1_m: 34.0316, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -125.0, speed_m_s: 0.0888485, curvature_1_m: 22.4484, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -100.0, speed_m_s: 0.0638812, curvature_1_m: 21.2537, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -75.0, speed_m_s: 0.0625478, curvature_1_m: 18.3089, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -50.0, speed_m_s: 0.0685707, curvature_1_m: 12.4105, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: -25.0, speed_m_s: 0.0669403, curvature_1_m: 6.47466, direction: ccw, source: sim}
- {vpp: 375.0, bias_v: 0.0, speed_m_s: 0.0626356, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 375.0, bias_v: 25.0, speed_m_s: 0.0669403, curvature_1_m: -6.47466, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 50.0, speed_m_s: 0.0685707, curvature_1_m: -12.4105, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 75.0, speed_m_s: 0.0625478, curvature_1_m: -18.3089, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 100.0, speed_m_s: 0.0638812, curvature_1_m: -21.2537, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 125.0, speed_m_s: 0.0888485, curvature_1_m: -22.4484, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 150.0, speed_m_s: 0.0668516, curvature_1_m: -34.0316, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 175.0, speed_m_s: 0.0905287, curvature_1_m: -32.6064, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 200.0, speed_m_s: 0.0892674, curvature_1_m: -33.0331, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 225.0, speed_m_s: 0.102155, curvature_1_m: -31.6983, direction: cw, source: sim}
- {vpp: 375.0, bias_v: 250.0, speed_m_s: 0.141106, curvature_1_m: -24.8518, direction: cw, source: sim}
- {vpp: 400.0, bias_v: -250.0, speed_m_s: 0.0771808, curvature_1_m: 17.4554, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -225.0, speed_m_s: 0.0922289, curvature_1_m: 36.1534, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -200.0, speed_m_s: 0.120689, curvature_1_m: 27.6717, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -175.0, speed_m_s: 0.0843042, curvature_1_m: 20.3099, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -150.0, speed_m_s: 0.0808018, curvature_1_m: 34.8409, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -125.0, speed_m_s: 0.0866478, curvature_1_m: 23.7181, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -100.0, speed_m_s: 0.0839516, curvature_1_m: 22.2293, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -75.0, speed_m_s: 0.0676814, curvature_1_m: 19.0846, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -50.0, speed_m_s: 0.0693043, curvature_1_m: 12.6695, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: -25.0, speed_m_s: 0.0796453, curvature_1_m: 6.48465, direction: ccw, source: sim}
- {vpp: 400.0, bias_v: 0.0, speed_m_s: 0.0745079, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 400.0, bias_v: 25.0, speed_m_s: 0.0796453, curvature_1_m: -6.48465, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 50.0, speed_m_s: 0.0693043, curvature_1_m: -12.6695, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 75.0, speed_m_s: 0.0676814, curvature_1_m: -19.0846, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 100.0, speed_m_s: 0.0839516, curvature_1_m: -22.2293, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 125.0, speed_m_s: 0.0866478, curvature_1_m: -23.7181, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 150.0, speed_m_s: 0.0808018, curvature_1_m: -34.8409, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 175.0, speed_m_s: 0.0843042, curvature_1_m: -20.3099, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 200.0, speed_m_s: 0.120689, curvature_1_m: -27.6717, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 225.0, speed_m_s: 0.0922289, curvature_1_m: -36.1534, direction: cw, source: sim}
- {vpp: 400.0, bias_v: 250.0, speed_m_s: 0.0771808, curvature_1_m: -17.4554, direction: cw, source: sim}
- {vpp: 425.0, bias_v: -250.0, speed_m_s: 0.146875, curvature_1_m: 25.8694, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -225.0, speed_m_s: 0.0728215, curvature_1_m: 48.2995, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -200.0, speed_m_s: 0.0762326, curvature_1_m: 43.8379, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -175.0, speed_m_s: 0.0970927, curvature_1_m: 20.6741, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -150.0, speed_m_s: 0.0741253, curvature_1_m: 33.3756, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -125.0, speed_m_s: 0.0813503, curvature_1_m: 26.892, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -100.0, speed_m_s: 0.0830423, curvature_1_m: 16.9467, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -75.0, speed_m_s: 0.0890986, curvature_1_m: 16.6538, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -50.0, speed_m_s: 0.0907261, curvature_1_m: 11.4499, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: -25.0, speed_m_s: 0.0872501, curvature_1_m: 5.83026, direction: ccw, source: sim}
- {vpp: 425.0, bias_v: 0.0, speed_m_s: 0.0830745, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 425.0, bias_v: 25.0, speed_m_s: 0.0872501, curvature_1_m: -5.83026, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 50.0, speed_m_s: 0.0907261, curvature_1_m: -11.4499, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 75.0, speed_m_s: 0.0890986, curvature_1_m: -16.6538, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 100.0, speed_m_s: 0.0830423, curvature_1_m: -16.9467, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 125.0, speed_m_s: 0.0813503, curvature_1_m: -26.892, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 150.0, speed_m_s: 0.0741253, curvature_1_m: -33.3756, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 175.0, speed_m_s: 0.0970927, curvature_1_m: -20.6741, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 200.0, speed_m_s: 0.0762326, curvature_1_m: -43.8379, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 225.0, speed_m_s: 0.0728215, curvature_1_m: -48.2995, direction: cw, source: sim}
- {vpp: 425.0, bias_v: 250.0, speed_m_s: 0.146875, curvature_1_m: -25.8694, direction: cw, source: sim}
- {vpp: 450.0, bias_v: -250.0, speed_m_s: 0.0727326, curvature_1_m: 23.5177, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -225.0, speed_m_s: 0.105206, curvature_1_m: 44.5523, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -200.0, speed_m_s: 0.0913142, curvature_1_m: 30.3101, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -175.0, speed_m_s: 0.0878855, curvature_1_m: 33.4313, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -150.0, speed_m_s: 0.077865, curvature_1_m: 41.4158, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -125.0, speed_m_s: 0.0917319, curvature_1_m: 28.2338, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -100.0, speed_m_s: 0.0824211, curvature_1_m: 24.0437, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -75.0, speed_m_s: 0.0944669, curvature_1_m: 16.6717, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -50.0, speed_m_s: 0.096713, curvature_1_m: 10.5979, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: -25.0, speed_m_s: 0.0875588, curvature_1_m: 5.10893, direction: ccw, source: sim}
- {vpp: 450.0, bias_v: 0.0, speed_m_s: 0.0889296, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 450.0, bias_v: 25.0, speed_m_s: 0.0875588, curvature_1_m: -5.10893, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 50.0, speed_m_s: 0.096713, curvature_1_m: -10.5979, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 75.0, speed_m_s: 0.0944669, curvature_1_m: -16.6717, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 100.0, speed_m_s: 0.0824211, curvature_1_m: -24.0437, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 125.0, speed_m_s: 0.0917319, curvature_1_m: -28.2338, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 150.0, speed_m_s: 0.077865, curvature_1_m: -41.4158, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 175.0, speed_m_s: 0.0878855, curvature_1_m: -33.4313, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 200.0, speed_m_s: 0.0913142, curvature_1_m: -30.3101, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 225.0, speed_m_s: 0.105206, curvature_1_m: -44.5523, direction: cw, source: sim}
- {vpp: 450.0, bias_v: 250.0, speed_m_s: 0.0727326, curvature_1_m: -23.5177, direction: cw, source: sim}
- {vpp: 475.0, bias_v: -250.0, speed_m_s: 0.0825345, curvature_1_m: 19.0185, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -225.0, speed_m_s: 0.0936501, curvature_1_m: 41.4927, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -200.0, speed_m_s: 0.0712984, curvature_1_m: 38.5258, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -175.0, speed_m_s: 0.0714981, curvature_1_m: 40.8508, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -150.0, speed_m_s: 0.0883526, curvature_1_m: 30.2385, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -125.0, speed_m_s: 0.0875185, curvature_1_m: 24.8902, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -100.0, speed_m_s: 0.0853648, curvature_1_m: 21.4044, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -75.0, speed_m_s: 0.105504, curvature_1_m: 14.6391, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -50.0, speed_m_s: 0.0928655, curvature_1_m: 10.3234, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: -25.0, speed_m_s: 0.104586, curvature_1_m: 5.00939, direction: ccw, source: sim}
- {vpp: 475.0, bias_v: 0.0, speed_m_s: 0.103701, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 475.0, bias_v: 25.0, speed_m_s: 0.104586, curvature_1_m: -5.00939, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 50.0, speed_m_s: 0.0928655, curvature_1_m: -10.3234, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 75.0, speed_m_s: 0.105504, curvature_1_m: -14.6391, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 100.0, speed_m_s: 0.0853648, curvature_1_m: -21.4044, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 125.0, speed_m_s: 0.0875185, curvature_1_m: -24.8902, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 150.0, speed_m_s: 0.0883526, curvature_1_m: -30.2385, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 175.0, speed_m_s: 0.0714981, curvature_1_m: -40.8508, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 200.0, speed_m_s: 0.0712984, curvature_1_m: -38.5258, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 225.0, speed_m_s: 0.0936501, curvature_1_m: -41.4927, direction: cw, source: sim}
- {vpp: 475.0, bias_v: 250.0, speed_m_s: 0.0825345, curvature_1_m: -19.0185, direction: cw, source: sim}
- {vpp: 500.0, bias_v: -250.0, speed_m_s: 0.0738429, curvature_1_m: 5.45556, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -225.0, speed_m_s: 0.0731556, curvature_1_m: 7.2851, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -200.0, speed_m_s: 0.082809, curvature_1_m: 17.3712, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -175.0, speed_m_s: 0.0678593, curvature_1_m: 40.8358, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -150.0, speed_m_s: 0.0958839, curvature_1_m: 20.1267, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -125.0, speed_m_s: 0.0833112, curvature_1_m: 36.8307, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -100.0, speed_m_s: 0.115182, curvature_1_m: 17.1283, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -75.0, speed_m_s: 0.101288, curvature_1_m: 16.6033, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -50.0, speed_m_s: 0.090586, curvature_1_m: 12.1472, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: -25.0, speed_m_s: 0.107899, curvature_1_m: 5.68889, direction: ccw, source: sim}
- {vpp: 500.0, bias_v: 0.0, speed_m_s: 0.107921, curvature_1_m: 0.0, direction: straight, source: sim}
- {vpp: 500.0, bias_v: 25.0, speed_m_s: 0.107899, curvature_1_m: -5.68889, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 50.0, speed_m_s: 0.090586, curvature_1_m: -12.1472, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 75.0, speed_m_s: 0.101288, curvature_1_m: -16.6033, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 100.0, speed_m_s: 0.115182, curvature_1_m: -17.1283, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 125.0, speed_m_s: 0.0833112, curvature_1_m: -36.8307, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 150.0, speed_m_s: 0.0958839, curvature_1_m: -20.1267, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 175.0, speed_m_s: 0.0678593, curvature_1_m: -40.8358, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 200.0, speed_m_s: 0.082809, curvature_1_m: -17.3712, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 225.0, speed_m_s: 0.0731556, curvature_1_m: -7.2851, direction: cw, source: sim}
- {vpp: 500.0, bias_v: 250.0, speed_m_s: 0.0738429, curvature_1_m: -5.45556, direction: cw, source: sim}
fit:
  method: robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias
  rms_residual: {curvature_1_m: 5.47142, speed_m_s: 0.00848452}
  curvature_1_m:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [14.258408664862575, 14.258408664862575, 14.258408664862575, 14.258408664862575, 12.343249087441615, -12.343249087441619,
      -14.258408664862152, -14.258408664862152, -14.258408664862152, -14.258408664862152]
    - [18.86639535050558, 18.86639535050558, 18.86639535050558, 18.86639535050558, 14.004822361236094, -14.004822361235924,
      -18.8663953505049, -18.8663953505049, -18.8663953505049, -18.8663953505049]
    - [24.78734733582806, 24.78734733582806, 24.78734733582806, 24.78734733582806, 13.765225958988454, -13.765225958988525,
      -24.787347335828006, -24.787347335828006, -24.787347335828006, -24.787347335828006]
    - [32.22566250616625, 32.22566250616625, 31.856476838670904, 25.995548642940683, 10.585382300699507, -10.585382300699557,
      -25.99554864294079, -31.856476838671014, -32.22566250616635, -32.22566250616635]
    - [34.065761341606695, 34.065761341606695, 34.065761341606695, 24.8929014057481, 8.31606859587808, -8.31606859587799,
      -24.89290140574806, -34.06576134160669, -34.06576134160669, -34.06576134160669]
    - [28.793904624850118, 28.793904624850118, 28.793904624850118, 22.621794357951604, 8.058978126321385, -8.0589781263214,
      -22.621794357951572, -28.793904624850114, -28.793904624850114, -28.793904624850114]
  speed_m_s:
    vpp_knots: [100.0, 100.0, 100.0, 100.0, 233.33333333333334, 366.6666666666667, 500.0, 500.0, 500.0, 500.0]
    vpp_degree: 3
    bias_knots: [-250.0, -250.0, -250.0, -250.0, -178.57142857142856, -107.14285714285714, -35.71428571428572, 35.71428571428572,
      107.14285714285717, 178.57142857142856, 250.0, 250.0, 250.0, 250.0]
    bias_degree: 3
    coefficients:
    - [0.11891717168878382, 0.09611216210955466, 0.0599805996933393, 0.023931447416194317, 0.003241797737926766, 0.0032417977379265855,
      0.023931447416194143, 0.05998059969333944, 0.09611216210955484, 0.11891717168878461]
    - [0.13226588361767339, 0.10284858091166514, 0.06629781700264717, 0.029131391494465177, 0.007748385889139106, 0.0077483858891391165,
      0.029131391494465336, 0.0662978170026477, 0.1028485809116654, 0.13226588361767333]
    - [0.12875419829435944, 0.10534297421282543, 0.07943764831791496, 0.0459946920984004, 0.02456978376913045, 0.02456978376913034,
      0.045994692098400486, 0.07943764831791524, 0.10534297421282497, 0.1287541982943593]
    - [0.11008510408017616, 0.1006928705517012, 0.08980176586340384, 0.07082778440242783, 0.05891921036983738, 0.05891921036983695,
      0.07082778440242762, 0.08980176586340387, 0.100692870551701, 0.11008510408017577]
    - [0.08988848393512036, 0.08896467023494374, 0.08711634128827896, 0.08830740231597427, 0.09339311893293184, 0.09339311893293167,
      0.08830740231597412, 0.08711634128827901, 0.08896467023494352, 0.08988848393512029]
    - [0.07254654594049921, 0.07521878875608451, 0.08133166999586866, 0.09634622536888127, 0.109773250004571, 0.1097732500045708,
      0.09634622536888146, 0.0813316699958685, 0.0752187887560848, 0.07254654594049947]
  residuals:
    curvature_1_m: [-8.163, -4.466, -2.017, -0.9361, 0.717, 1.02, 4.289, 5.629, 12.23, 12.88, -8.382e-15, -12.88, -12.23,
      -5.629, -4.289, -1.02, -0.717, 0.9361, 2.017, 4.466, 8.163, -5.706, -4.064, -1.89, -0.8145, 0.3415, 3.986, 6.494, 8.251,
      10.06, 7.225, -4.326e-14, -7.225, -10.06, -8.251, -6.494, -3.986, -0.3415, 0.8145, 1.89, 4.064, 5.706, -4.86, -4.302,
      -3.787, 0.01263, 2.007, 2.797, 5.872, 5.013, 9.414, 6.855, -5.379e-14, -6.855, -9.414, -5.013, -5.872, -2.797, -2.007,
      -0.01263, 3.787, 4.302, 4.86, -5.244, -3.771, -1.798, 0.1297, 0.3111, -0.5711, -0.1461, 5.024, 4.071, 2.096, -4.605e-14,
      -2.096, -4.071, -5.024, 0.1461, 0.5711, -0.3111, -0.1297, 1.798, 3.771, 5.244, -5.285, -2.188, -2.069, 0.9091, 0.5479,
      -0.7994, 3.483, 0.4979, 3.363, 2.649, -2.912e-14, -2.649, -3.363, -0.4979, -3.483, 0.7994, -0.5479, -0.9091, 2.069,
      2.188, 5.285, 1.17, -0.8555, -3.84, -0.881, 0.4731, 4.561, 3.496, 0.109, 4.341, 1.684, -7.522e-15, -1.684, -4.341, -0.109,
      -3.496, -4.561, -0.4731, 0.881, 3.84, 0.8555, -1.17, -2.542, -0.5649, -2.751, -4.053, 1.198, -3.692, 3.102, -2.666,
      0.9547, 1.266, 8.36e-15, -1.266, -0.9547, 2.666, -3.102, 3.692, -1.198, 4.053, 2.751, 0.5649, 2.542, -6.46, 0.9095,
      -1.976, 0.4112, -2.032, -1.751, 3.231, 3.379, 2.965, -0.3263, 1.789e-14, 0.3263, -2.965, -3.379, -3.231, 1.751, 2.032,
      -0.4112, 1.976, -0.9095, 6.46, 1.454, 8.435, 2.948, 1.921, 2.561, -0.5249, -0.7239, -0.5235, -0.2134, -1.543, 2.19e-14,
      1.543, 0.2134, 0.5235, 0.7239, 0.5249, -2.561, -1.921, -2.948, -8.435, -1.454, 7.597, -5.578, 2.102, -2.432, -1.955,
      -2.913, 2.921, 2.281, 0.1235, -0.921, 2.132e-14, 0.921, -0.1235, -2.281, -2.921, 2.913, 1.955, 2.432, -2.102, 5.578,
      -7.597, 6.294, 11.86, -1.624, 0.6521, -1.142, 0.6079, 0.04233, 2.446, -2.966, -0.2017, 1.499e-14, 0.2017, 2.966, -2.446,
      -0.04233, -0.6079, 1.142, -0.6521, 1.624, -11.86, -6.294, -6.902, 0.01886, 1.724, 2.182, 5.208, -3.907, -1.622, -0.03283,
      -0.479, -0.2021, 4.442e-15, 0.2021, 0.479, 0.03283, 1.622, 3.907, -5.208, -2.182, -1.724, -0.01886, 6.902, -15.03, 3.739,
      -4.339, -10.7, 5.641, -2.752, -0.5103, 1.059, 0.1523, 0.0632, -7.22e-15, -0.0632, -0.1523, -1.059, 0.5103, 2.752, -5.641,
      10.7, 4.339, -3.739, 15.03, -6.907, 15.6, 11.55, -10.54, 4.118, 0.5448, -5.504, -0.977, -0.6694, -0.3349, -1.728e-14,
      0.3349, 0.6694, 0.977, 5.504, -0.5448, -4.118, 10.54, -11.55, -15.6, 6.907, -8.88, 12.22, -1.612, 2.589, 12.57, 2.346,
      2.087, -0.4689, -1.103, -0.8081, -2.119e-14, 0.8081, 1.103, 0.4689, -2.087, -2.346, -12.57, -2.589, 1.612, -12.22, 8.88,
      -12.12, 10.41, 7.815, 11.15, 2.424, -0.1012, 0.1986, -1.901, -0.9455, -0.6772, -1.532e-14, 0.6772, 0.9455, 1.901, -0.1986,
      0.1012, -2.424, -11.15, -7.815, -10.41, 12.12, -23.34, -21.46, -11.07, 13.23, -5.887, 13.27, -3.018, 0.7911, 1.32, 0.2059,
      5.163e-15, -0.2059, -1.32, -0.7911, 3.018, -13.27, 5.887, -13.23, 11.07, 21.46, 23.34]
    speed_m_s: [-0.01554, 0.005144, 0.0001381, 0.002584, -0.001432, 0.002252, 0.0005388, 0.0004781, -0.000282, 0.0006113,
      0.001171, 0.0006113, -0.000282, 0.0004781, 0.0005388, 0.002252, -0.001432, 0.002584, 0.0001381, 0.005144, -0.01554,
      -0.005577, 0.002089, -0.003003, 0.001798, 8.467e-05, -0.001106, -0.0009724, -0.000358, 0.0004745, 0.0007561, -0.0003645,
      0.0007561, 0.0004745, -0.000358, -0.0009724, -0.001106, 8.467e-05, 0.001798, -0.003003, 0.002089, -0.005577, 0.005296,
      0.004431, 0.004571, -0.00435, -0.001865, -0.0014, -0.002258, -0.0008437, -0.0003064, -0.0002211, 0.00063, -0.0002211,
      -0.0003064, -0.0008437, -0.002258, -0.0014, -0.001865, -0.00435, 0.004571, 0.004431, 0.005296, -0.00272, 0.003561, -0.002814,
      -0.001092, 0.001346, 0.0003054, 0.0002086, -0.00178, 0.001475, 0.0008691, 0.001275, 0.0008691, 0.001475, -0.00178, 0.0002086,
      0.0003054, 0.001346, -0.001092, -0.002814, 0.003561, -0.00272, 0.005541, 0.002714, 0.002387, 0.000465, 0.0005443, 0.00094,
      -0.001877, 0.001583, -0.001854, -0.00144, -0.001854, -0.00144, -0.001854, 0.001583, -0.001877, 0.00094, 0.0005443, 0.000465,
      0.002387, 0.002714, 0.005541, -0.004909, -0.01692, 0.003776, -0.007674, 0.00104, -0.004164, -0.00331, -1.814e-05, -0.002745,
      0.0008623, -0.00182, 0.0008623, -0.002745, -1.814e-05, -0.00331, -0.004164, 0.00104, -0.007674, 0.003776, -0.01692,
      -0.004909, 0.0008899, 0.0002405, 0.00394, 0.004802, -0.003601, 0.001036, -0.005438, -0.000763, -0.001629, -0.0007559,
      -4.175e-05, -0.0007559, -0.001629, -0.000763, -0.005438, 0.001036, -0.003601, 0.004802, 0.00394, 0.0002405, 0.0008899,
      0.0119, -0.02021, 0.002942, -0.002199, -0.002681, 0.004417, -0.003302, -0.001541, -0.003519, 0.001036, -0.001252, 0.001036,
      -0.003519, -0.001541, -0.003302, 0.004417, -0.002681, -0.002199, 0.002942, -0.02021, 0.0119, 0.006421, -0.01351, -0.009917,
      0.004193, 0.008105, 0.005322, 0.00206, 0.001096, 0.0007727, 0.003338, 0.0003735, 0.003338, 0.0007727, 0.001096, 0.00206,
      0.005322, 0.008105, 0.004193, -0.009917, -0.01351, 0.006421, -0.006847, 0.01809, 0.001988, 0.01738, 0.01027, 0.002049,
      -0.003957, -0.01024, -0.0004342, 0.001215, -0.002285, 0.001215, -0.0004342, -0.01024, -0.003957, 0.002049, 0.01027,
      0.01738, 0.001988, 0.01809, -0.006847, -0.008552, -0.0102, 0.004602, 0.002652, 0.006004, -0.0009993, 0.001376, -0.0118,
      0.004174, -0.00499, -8.839e-05, -0.00499, 0.004174, -0.0118, 0.001376, -0.0009993, 0.006004, 0.002652, 0.004602, -0.0102,
      -0.008552, 0.03451, 0.003589, -0.003038, 0.003638, -0.01484, 0.01198, -0.00879, -0.006766, 0.001709, 0.001569, -0.002238,
      0.001569, 0.001709, -0.006766, -0.00879, 0.01198, -0.01484, 0.003638, -0.003038, 0.003589, 0.03451, -0.0244, -0.003551,
      0.02945, -0.003051, -0.002915, 0.006205, 0.006215, -0.00803, -0.005017, 0.006137, 0.00127, 0.006137, -0.005017, -0.00803,
      0.006215, 0.006205, -0.002915, -0.003051, 0.02945, -0.003551, -0.0244, 0.051, -0.01946, -0.01329, 0.009799, -0.01126,
      -0.002504, 0.0002239, 0.006816, 0.00865, 0.005234, 0.001076, 0.005234, 0.00865, 0.006816, 0.0002239, -0.002504, -0.01126,
      0.009799, -0.01329, -0.01946, 0.051, -0.01655, 0.01733, 0.004312, 0.001283, -0.008756, 0.004692, -0.005429, 0.00553,
      0.006704, -0.003198, -0.00208, -0.003198, 0.006704, 0.00553, -0.005429, 0.004692, -0.008756, 0.001283, 0.004312, 0.01733,
      -0.01655, 0.0009621, 0.0113, -0.01222, -0.01368, 0.0009918, -0.002422, -0.007399, 0.009918, -0.005137, 0.004992, 0.003571,
      0.004992, -0.005137, 0.009918, -0.007399, -0.002422, 0.0009918, -0.01368, -0.01222, 0.0113, 0.0009621, 0.001296, -0.002363,
      0.003884, -0.01506, 0.008353, -0.009185, 0.01769, -0.0008528, -0.01535, -0.0004922, -0.001293, -0.0004922, -0.01535,
      -0.0008528, 0.01769, -0.009185, 0.008353, -0.01506, 0.003884, -0.002363, 0.001296]
