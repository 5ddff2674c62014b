# mocap_tracker parameters (ROS format; pass with --ros-args --params-file). docs/pose_tracking.md, "Motion capture".
/**/mocap_tracker:
  ros__parameters:
    mocap_type: optitrack      # optitrack, vicon, qualisys, vrpn, nokov, motionanalysis, fzmotion (libmotioncapture)
    mocap_host: ''             # the system's address (optitrack: an IP address); '' = refused
    mocap_options: []          # more libmotioncapture settings, KEY=VALUE, e.g. [port_command=1510]
    body: ''                   # the robot's rigid body name; '' = refused
    up_axis: z_up              # Motive streams y up unless "Up Axis: Z" is set in its streaming settings
    position_sigma_m: 0.0002   # the system's position noise [m] (a calibrated OptiTrack: 0.1-0.3 mm)
    yaw_sigma_rad: 0.01        # its heading noise [rad] (markers 10-20 mm apart)
    capture_latency_s: 0.005   # capture -> arrival [s] (Motive reports 3-8 ms)
    lost_after_s: 0.2          # the body unseen for this long: lost, no odom [s]
    acceleration_sigma: 0.5    # velocity filter [m/s^2]
    angular_acceleration_sigma: 30.0  # [rad/s^2]
    realtime_priority: 40      # SCHED_FIFO for all threads (0: normal); not permitted: a warning, normal scheduling
    reconnect_s: 1.0           # wait between connection attempts [s]
    warn_period_s: 2.0         # one warning this often while there is no pose [s]
    robot: tethered            # config/robots/<name>.yaml: where the pads' frames sit on the robot
    publish_tf: true           # odom -> base_link on /tf, footprint, pads and gas sensor on /tf_static
    odom_frame_id: odom        # after frame_prefix: robot2/odom in a fleet
    base_frame_id: base_link
    frame_prefix: auto         # auto: the robot's namespace (robot2/ for /robot2, nothing outside one); '' bare frames
    map_frame_id: map          # shared by all robots: map -> <prefix>odom is the identity (the tracking system's floor frame); '' none
    gas_sensor_xyz: [0.0, 0.0, 0.003]  # the gas sensor in base_link [m]
