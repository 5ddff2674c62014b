# Floor markers for calibrate_camera --floor (docs/pose_tracking.md, "Calibrating it"): ArUco markers lying flat
# on the table at measured positions. They define the floor frame (odom): x, y [m] of each marker's centre,
# yaw [rad] the direction its top edge faces (0: +x), size_m its outer edge. An example: four 20 mm markers at
# the corners of a 160 x 240 mm rectangle round the origin; measure and list your own.
dictionary: 4x4_50
markers:
  - {id: 10, x: -0.08, y: -0.12, yaw: 0.0, size_m: 0.020}
  - {id: 11, x: 0.08, y: -0.12, yaw: 0.0, size_m: 0.020}
  - {id: 12, x: -0.08, y: 0.12, yaw: 0.0, size_m: 0.020}
  - {id: 13, x: 0.08, y: 0.12, yaw: 0.0, size_m: 0.020}
