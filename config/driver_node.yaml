# driver_node parameters (ROS format; pass with --ros-args --params-file).
/**/driver_node:
  ros__parameters:
    mode: sim                # sim | real
    command_timeout: 0.5     # drive_command older than this: output off [s]
