# sim_node parameters (ROS format; pass with --ros-args --params-file). The /**/ prefix matches any namespace.
/**/sim_node:
  ros__parameters:
    robot: tethered          # config/robots/<name>.yaml or a path
    substrate: paper         # config/substrates/<name>.yaml or a path
    publish_rate: 100.0      # odom rate [Hz]
