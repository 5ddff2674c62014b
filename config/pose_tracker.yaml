# pose_tracker parameters (ROS format; pass with --ros-args --params-file). docs/pose_tracking.md.
/**/pose_tracker:
  ros__parameters:
    source: ''                 # /dev/video0 or 0, http://camera/stream.mjpg, rtsp://..., or a video file ('' = none: refused)
    camera_config: emulated_overhead   # config/camera/<name>.yaml (calibrate_camera writes one) or a path
    marker: fiducial_10mm      # config/markers/<name>.yaml or a path
    marker_ids: [0]            # one fiducial id per robot
    robots: []                 # namespaces, one per marker id: <ns>/odom; [] = this node's odom
    capture_stamp: arrival     # live sources: arrival - capture_latency_s, or frame_clock (time written in the frame)
    capture_latency_s: 0.012   # capture -> arrival of a frame [s] (camera_emulator: delay_s + encode + transfer)
    lost_after_s: 0.2          # no accepted detection for this long: lost, no odom [s]
    acceleration_sigma: 0.5    # velocity filter: white acceleration of the robot [m/s^2]
    angular_acceleration_sigma: 30.0  # [rad/s^2]
    width: 0                   # device: requested width (0: the driver's)
    height: 0                  # device: requested height
    fps: 0.0                   # device: requested frame rate
    exposure: 0.0              # device: requested exposure in the driver's units (0: automatic)
    realtime_priority: 40      # SCHED_FIFO for all threads (0: normal); not permitted: a warning, normal scheduling
    reconnect_s: 1.0           # wait between attempts to (re)open the source [s]
    warn_period_s: 2.0         # lost track or source: one warning this often [s]
    robot: tethered            # config/robots/<name>.yaml: where the pads' frames sit on the robot
    publish_tf: true           # odom -> base_link on /tf, footprint, pads and gas sensor on /tf_static
    odom_frame_id: odom        # after frame_prefix: robot2/odom in a fleet
    base_frame_id: base_link
    frame_prefix: auto         # auto: the robot's namespace (robot2/ for /robot2, nothing outside one); '' bare frames
    map_frame_id: map          # shared by all robots: map -> <prefix>odom is the identity (the tracking system's floor frame); '' none
    gas_sensor_xyz: [0.0, 0.0, 0.003]  # the gas sensor in base_link [m]
