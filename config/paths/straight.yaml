# straight line, 150 mm ahead (Fig. S4A)
# Waypoints [x, y] in metres, relative to the robot when it starts (x ahead, y to its left).
# Follow with: path_follower --ros-args -p path_file:=straight   (robot_control/path_files.py)
description: "straight line, 150 mm ahead (Fig. S4A)"
frame: start
waypoints:
  - [0.00000, 0.00000]
  - [0.15000, 0.00000]
