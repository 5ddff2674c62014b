# sim_node parameters (ROS format; pass with --ros-args --params-file). The /**/ prefix matches any namespace.
/**/sim_node:
  ros__parameters:
    robot: tethered          # config/robots/<name>.yaml or a path
    substrate: paper         # config/substrates/<name>.yaml or a path
    publish_rate: 100.0      # odom messages per wall-clock second [Hz]
    real_time_factor: 1.0    # simulated s per wall s; not 1: /clock is published for use_sim_time nodes
    publish_clock: false     # /clock at any real_time_factor (scripts' --sim-time: true), for use_sim_time nodes
    robots: []               # namespaces, e.g. [robot1, robot2, robot3]: <ns>/actuation in, <ns>/odom out; []: one robot, own topics
    initial_x: 0.0           # [m] in odom, of the first robot
    initial_y: 0.0           # [m]
    initial_yaw: 0.0         # [rad], counterclockwise
    fleet_spacing: 0.05      # robot k starts at initial_y + k * fleet_spacing [m] (the robot is 15 mm wide)
    actuation_timeout: 0.5   # actuation older than this (on the sim and the wall clock): the robot rests [s]
    realtime_priority: 0     # SCHED_FIFO for all threads (run_sim.sh --camera: 40, as the camera's); 0: normal
    threads: 1               # integrator threads; 2 for a fleet of dozens of robots on 2 cores
    publish_tf: true         # odom -> base_link on /tf, footprint, pads and gas sensor on /tf_static
    odom_frame_id: odom      # after frame_prefix: robot2/odom in a fleet
    base_frame_id: base_link
    frame_prefix: auto       # auto: the robot's namespace (robot2/ for /robot2, nothing outside one); '' bare frames
    map_frame_id: map        # shared by all robots: map -> <prefix>odom is the identity (the simulated ground); '' none
    gas_sensor_xyz: [0.0, 0.0, 0.003]  # the gas sensor in base_link [m]: under the body, at gas_sensor_node's sensor_height_m
