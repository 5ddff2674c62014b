# gas_survey parameters (ROS format; pass with --ros-args --params-file).
/**/gas_survey:
  ros__parameters:
    dwell_s: 60.0            # time at each spot [s], as in the paper
