# 90-degree right turn: 75 mm ahead, then 75 mm to the right (Fig. S4B)
# Waypoints [x, y] in metres, relative to the robot when it starts (x ahead, y to its left).
# Follow with: path_follower --ros-args -p path_file:=right_turn_90   (robot_control/path_files.py)
description: "90-degree right turn: 75 mm ahead, then 75 mm to the right (Fig. S4B)"
frame: start
waypoints:
  - [0.00000, 0.00000]
  - [0.07500, 0.00000]
  - [0.07500, -0.07500]
