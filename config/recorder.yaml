# recorder (footpad_robot/recorder.py) parameters (ROS format; pass with --ros-args --params-file).
/**/recorder:
  ros__parameters:
    output: ''                        # bag folder to write; '' = rosbag2_YYYY_MM_DD-HH_MM_SS here, as ros2 bag record
    topics: []                        # empty: every topic; else e.g. [odom, drive_command]
    scan_period: 0.5                  # look for new topics this often [s]
