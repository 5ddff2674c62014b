# robot_markers parameters (ROS format; pass with --ros-args --params-file). The /**/ prefix matches any namespace.
/**/robot_markers:
  ros__parameters:
    robot: tethered          # config/robots/<name>.yaml: body and pad sizes (as sim_node's robot)
    frame_prefix: auto       # as sim_node's: auto = the namespace (robot2/ for /robot2); '' bare frames
    base_frame_id: base_link # after frame_prefix
    rate: 5.0                # markers per second [Hz]
    bias_full_scale_v: 250.0 # the paper's largest bias: fully red (+) or blue (-) [V]
