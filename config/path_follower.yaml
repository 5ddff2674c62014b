# path_follower parameters (ROS format; pass with --ros-args --params-file).
/**/path_follower:
  ros__parameters:
    lookahead: 0.015         # pure-pursuit lookahead [m]
    speed: 0.06              # cruise speed [m/s]
