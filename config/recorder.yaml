# recorder (footpad_robot/recorder.py) parameters (ROS format; pass with --ros-args --params-file).
/**/recorder:
  ros__parameters:
    output: /tmp/footpad_robot.mcap   # MCAP file to write
    topics: []                        # empty: every topic; else e.g. [odom, drive_command]
    scan_period: 0.5                  # look for new topics this often [s]
