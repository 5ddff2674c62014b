# foxglove_bridge (footpad_robot/foxglove_bridge.py) parameters (ROS format; pass with --ros-args --params-file).
/**/foxglove_bridge:
  ros__parameters:
    host: 127.0.0.1      # this machine only; a network interface's address (or 0.0.0.0) serves others too
    port: 8765           # Foxglove's default: open ws://127.0.0.1:8765 in Foxglove; 0 = any free port
    topics: []           # empty: every topic; else e.g. [odom, tf, markers]
    scan_period: 0.5     # look for new topics this often [s]
    queue_depth: 10      # messages each ROS subscription queues
