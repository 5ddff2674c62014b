# teleop_key parameters (ROS format; pass with --ros-args --params-file).
/**/teleop_key:
  ros__parameters:
    speed: 0.06              # forward speed [m/s]
    turn: 2.0                # yaw rate [rad/s]
