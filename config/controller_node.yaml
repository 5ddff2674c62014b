# controller_node parameters (ROS format; pass with --ros-args --params-file).
/**/controller_node:
  ros__parameters:
    rate: 50.0               # drive_command rate [Hz]
    cmd_timeout: 0.5         # no cmd_vel for this long: enable=false [s]
    stamped: false           # cmd_vel is TwistStamped (read-only: set at start)
    robot: tethered          # the calibration table's robot preset
    substrate: paper         # ... substrate
    frequency: 160.0         # ... drive frequency [Hz]
    calibration_file: ''     # '' = config/calibration/<robot>_<substrate>_<frequency>.yaml
