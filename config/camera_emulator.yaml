# camera_emulator parameters (ROS format; pass with --ros-args --params-file). docs/pose_tracking.md.
/**/camera_emulator:
  ros__parameters:
    camera_config: emulated_overhead  # config/camera/<name>.yaml: what the virtual camera is (pose_tracker loads the same)
    marker: fiducial_10mm      # config/markers/<name>.yaml
    marker_ids: [0]            # one per robot
    robots: []                 # namespaces: <ns>/ground_truth/odom; [] = ground_truth/odom
    fps: 60.0                  # frame rate [1/s]
    exposure_s: 0.004          # exposure: the motion blur [s]
    blur_samples: 4            # poses averaged across the exposure
    delay_s: 0.012             # capture -> render (readout, transfer); more than one ground-truth period [s]
    noise_sigma: 2.0           # sensor noise [grey levels]
    vignetting: 0.35           # brightness lost at the image corners
    light_gradient: 0.25       # brightness change across the image (a lamp on one side)
    jpeg_quality: 85
    port: 0                    # HTTP port on 127.0.0.1 (0: a free one, in the start-up line)
    occlusion_s: 1.0           # an occluder stays this long [s]
    occlusion_rate: 0.0        # random occluders per second (0: only when the occlude service is called)
    video_file: ''             # also write the frames here (.mp4/.avi) and their ground truth beside (.csv)
    seed: 1
    realtime_priority: 40      # SCHED_FIFO for all threads, as a camera's own hardware (0: normal)
