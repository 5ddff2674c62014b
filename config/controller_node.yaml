# controller_node parameters (ROS format; pass with --ros-args --params-file).
/**/controller_node:
  ros__parameters:
    rate: 50.0               # drive_command rate while cmd_vel is fresh [Hz]
    cmd_timeout: 0.5         # no cmd_vel for this long: enable=false [s]
