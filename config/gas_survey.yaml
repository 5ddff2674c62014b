# gas_survey parameters (ROS format; pass with --ros-args --params-file). docs/gas_sensor.md, "The survey".
/**/gas_survey:
  ros__parameters:
    route: gas_leak_grid     # config/routes/<name>.yaml: the 3 x 3 grid of Fig. S14 (it names its world)
    dwell_s: 60.0            # time at each spot [s], as in the paper
    leg_timeout_s: 20.0      # a spot not reached in this time is skipped [s] (a 0.15 m leg takes ~3 s)
    waypoint_spacing_m: 0.005  # poses along each straight leg [m]
    sensor_config: mics5524  # config/gas/<name>.yaml: T90 (settling) and the law's floor (censoring)
    fit_diffusivity: true    # the eddy diffusivity is the least known number of the world: fit it (else the world's)
    source_height_m: 0.024   # the leak is assumed on the pipe axis, one radius above the table [m]
    sensor_height_m: 0.003   # as gas_sensor_node's [m]
    output_dir: gas_survey   # spots.csv, gas_map.png, gas_readings.png, readings.csv, route.csv, summary.json (relative: to the working directory)
    exit_when_done: true     # end after the report, so a script can wait for the survey
    strategy: grid           # grid: the route's spots in order (the paper) | adaptive: source-term estimation picks each next spot
    true_world: gas_leak_filaments  # sim: the world gas_sensor_node samples, for the error figure; '' on a real run
    adaptive_spacing_m: 0.025      # adaptive: candidate spots every 25 mm over the route's area (the grid's box)
    adaptive_stop_std_m: 0.01      # adaptive: done when the leak position's posterior spread is below 10 mm (a fifth of the spacing)
    adaptive_max_spots: 9          # adaptive: at most as many spots as the grid
    adaptive_max_survey_s: 3600.0  # adaptive: time budget [s]
    adaptive_travel_speed_m_s: 0.06  # adaptive: legs' cruise speed (path_follower's speed) [m/s]
    adaptive_leg_overhead_s: 1.2   # adaptive: start, turn and stop per leg [s], the mean of a recorded survey's legs (bench/data/gas_survey_route.csv)
    adaptive_prior: pipe           # adaptive: pipe (on the model world's pipe, the side facing the spots) | area (anywhere near the spots)
    model_error_log10: 0.05        # adaptive: the closed-form model's error per spot, log10 (assumed: ~12 %)
    intermittency_cv: 1.0          # adaptive: std / mean of the readings a dwell averages (assumed)
    intermittency_correlation_s: 10.0  # adaptive: time between independent looks at the plume [s] (assumed)
