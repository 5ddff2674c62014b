# gas_sensor_node parameters (ROS format; pass with --ros-args --params-file). docs/gas_sensor.md explains them.
/**/gas_sensor_node:
  ros__parameters:
    mode: sim                # sim | real
    source: serial           # real mode: serial ($MICS lines on port) | board (adc from driver_node)
    rate: 10.0               # gas rate [Hz]
    gas: ethanol             # ethanol | co | h2 | nh3 | ch4
    sensor_config: mics5524  # config/gas/<name>.yaml: coefficients, divider, ADC, T90
    warmup_s: 180.0          # heater warm-up before readings count [s] (3 min, as the vendors' examples)
    calibration_s: 10.0      # clean-air averaging for R0 after warm-up [s]
    r0_ohm: 0.0              # R0 from an earlier calibration [Ohm]; 0: calibrate after warm-up
    world: gas_leak_filaments  # sim: config/worlds/<name>.yaml (gas_leak: the closed-form plume)
    world_seed: -1           # sim: the filament world's realization; -1: the world file's seed
    sensor_height_m: 0.003   # sim: sensor under the robot's body, above the floor [m]
    seed: -1                 # sim: noise seed; -1: a new one each run
    port: /dev/ttyUSB0       # serial: pyserial URL
    baudrate: 115200         # serial
    reconnect_s: 2.0         # serial: retry period when the port is missing or fails [s]
    adc_channel: 0           # board: ADC channel of the sensor
    plume_view_rate: 0.0     # sim: plume views on `plume` per second (the scripts' --viz: 1); 0: none [Hz]
    plume_view_area: [-0.05, 0.25, -0.10, 0.15]  # sim: [xmin, xmax, ymin, ymax] in odom [m]: spots, source, pipe
    plume_view_cell_m: 0.01  # sim: plume view cell size [m]
    plume_view_floor_ppm: 10.0  # sim: cells below this are not drawn: the MiCS-5524's ethanol range starts at 10 [ppm]
    stale_s: 1.0             # no samples (or odom in sim) this long: diagnostics error [s]
