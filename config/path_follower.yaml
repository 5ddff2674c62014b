# path_follower parameters (ROS format; pass with --ros-args --params-file).
/**/path_follower:
  ros__parameters:
    lookahead: 0.015         # pure-pursuit lookahead [m] (docs/calibration.md "Closed loop": measured best of 12..20 mm)
    speed: 0.06              # cruise speed [m/s]
    corner_radius: 0.04      # corners steered on arcs of this radius [m] (docs/calibration.md "Closed loop")
    goal_tolerance: 0.005    # done this close to the end of the path [m]
    rate: 20.0               # cmd_vel and follow_progress rate [Hz]
    odom_timeout: 0.5        # odom older than this: the lost-track policy applies [s]
    lost_track_policy: stop  # no fresh odom (a camera lost the robot): stop, or open_loop on the last command
    latency_compensation: false  # true for a camera's odom: the pose carried forward by its twist over its age
    open_loop_max_s: 1.0     # open_loop: the last command is repeated this long at most, then the robot stops [s]
    path_file: ''            # config/paths/<name> or a file; '' = wait for a nav_msgs/Path on `path`
    stamped: false           # publish cmd_vel as TwistStamped (read-only; config/stack/stamped_cmd_vel.yaml sets it for a stack)
