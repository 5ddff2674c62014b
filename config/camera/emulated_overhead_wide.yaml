# Camera calibration for footpad_robot pose_tracker (docs/pose_tracking.md)
image_width: 1024
image_height: 576
camera_name: emulated_overhead_wide
camera_matrix:
  rows: 3
  cols: 3
  data:
  - 1428.5714285714284
  - 0.0
  - 511.5
  - 0.0
  - 1428.5714285714284
  - 287.5
  - 0.0
  - 0.0
  - 1.0
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data:
  - -0.12
  - 0.05
  - 0.0004
  - -0.0003
  - 0.0
floor:
  frame: 'odom (REP 103: metres, z up); rotation/translation take floor points into
    the camera frame'
  rotation_rodrigues:
  - 2.2203965120260523
  - 2.2203965120260523
  - 0.019983841721431
  translation_m:
  - -0.03099658604576122
  - -0.05479726883660897
  - 0.5993008184389172
  homography_floor_to_pixels:
  - 6.7324221035119125
  - 2392.145675525116
  - 437.6125033608751
  - 2387.4915702124135
  - 4.7017778958637
  - 156.87809825182836
  - 0.013348523961542123
  - 0.016685654951932465
  - 1.0
  metres_per_px_at_centre: 0.0004200527833501372
provenance:
  made_by: CameraModel.overhead(1024, 576, 0.00042, centre (0.05, 0.025), 0.6 m up,
    yaw 90 deg, tilt (0.01, -0.008) rad, distortion as emulated_overhead)
  covers: 'about 242 x 430 mm at 0.42 mm/px: the figure-8, the 150 mm square and the
    gas survey grid from the start'
