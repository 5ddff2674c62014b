# 150 mm square, counterclockwise, back to the start
# Waypoints [x, y] in metres, relative to the robot when it starts (x ahead, y to its left).
# Follow with: path_follower --ros-args -p path_file:=square_150mm   (robot_control/path_files.py)
description: "150 mm square, counterclockwise, back to the start"
frame: start
waypoints:
  - [0.00000, 0.00000]
  - [0.15000, 0.00000]
  - [0.15000, 0.15000]
  - [0.00000, 0.15000]
  - [0.00000, 0.00000]
