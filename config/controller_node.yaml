# controller_node parameters (ROS format; pass with --ros-args --params-file).
/**/controller_node:
  ros__parameters:
    rate: 50.0               # drive_command rate [Hz]
    rest_rate: 1.0           # drive_command (enable=false) rate while stopped: no fresh cmd_vel [Hz]
    cmd_timeout: 0.5         # no cmd_vel for this long: enable=false [s]
    stamped: false           # cmd_vel is TwistStamped (read-only: set at start)
    stamp_tolerance: 0.1     # stamped: a stamp up to this far in the future is accepted (clock offsets) [s]; older than cmd_timeout: refused
    robot: tethered          # the calibration table's robot preset
    substrate: paper         # ... substrate
    frequency: 160.0         # ... drive frequency [Hz]
    calibration_file: ''     # '' = config/calibration/<robot>_<substrate>_<frequency>.yaml
    # closed loop on odom (robot_control/feedback.py, docs/calibration.md "Closed loop")
    feedback: true                     # false: the open-loop lookup only
    feedback_filter_time: 0.2          # low-pass time constant of the measured speed and yaw rate [s] (32 drive periods)
    feedback_curvature_gain: 0.5       # integral gain on the curvature error [1/s] (2.0: same radii, figure-8 worse)
    feedback_speed_gain: 1.0           # integral gain on the speed error [1/s] (0: speed open loop)
    feedback_odom_timeout: 0.3         # odom older than this: open loop [s]
    feedback_settle: 0.3               # integrate only this long after the drive starts [s]
    feedback_min_speed_fraction: 0.3   # ... and while faster than this fraction of the request
