# 90-degree left turn: 75 mm ahead, then 75 mm to the left (Fig. S4C)
# Waypoints [x, y] in metres, relative to the robot when it starts (x ahead, y to its left).
# Follow with: path_follower --ros-args -p path_file:=left_turn_90   (robot_control/path_files.py)
description: "90-degree left turn: 75 mm ahead, then 75 mm to the left (Fig. S4C)"
frame: start
waypoints:
  - [0.00000, 0.00000]
  - [0.07500, 0.00000]
  - [0.07500, 0.07500]
