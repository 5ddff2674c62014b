# gas_sensor_node parameters (ROS format; pass with --ros-args --params-file).
/**/gas_sensor_node:
  ros__parameters:
    mode: sim                # sim | real
    rate: 10.0               # gas rate [Hz]
