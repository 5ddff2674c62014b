# driver_node parameters (ROS format; pass with --ros-args --params-file). All safety values are read-only at
# run time: set them here or on the command line at start. docs/board_protocol.md says what each one does.
/**/driver_node:
  ros__parameters:
    mode: sim                      # sim | real
    device: board                  # real mode: board (untethered board, serial) | generator (SCPI)
    port: /dev/ttyUSB0             # pyserial URL: /dev/ttyUSB0, /dev/pts/N, socket://127.0.0.1:5025, loop://; generator: also a VISA resource string
    command_timeout: 0.5           # drive_command older than this: output off [s]
    control_rate: 50.0             # gate steps and actuation messages [Hz]
    rest_rate: 1.0                 # ... while off with no command held and no device link (sim) [Hz]; a command is stepped at once
    # hard limits (read-only; larger requests are clamped to them)
    max_vpp: 500.0                 # AC amplitude [Vpp]
    max_abs_bias_v: 250.0          # |footpad bias| [V]
    min_frequency_hz: 100.0        # drive frequency band [Hz]: tethered robots resonate at 143-190 Hz, the untethered at 380-420 Hz
    max_frequency_hz: 450.0
    # slew limits: 0 -> 500 Vpp in 0.2 s
    amplitude_slew_vpp_per_s: 2500.0
    bias_slew_v_per_s: 2500.0
    amplifier_gain: 100.0          # generator: HV amplifier gain [V/V] (500 Vpp = 5 Vpp at the generator)
    guard_timeout: 0.5             # generator: its guard process switches the outputs off after this silence [s]
    device_timeout: 0.1            # one device reply [s]
    device_retries: 3              # board: resends before the board counts as lost
    heartbeat_period: 0.1          # longest silence towards the device [s]; the board's own timeout is 0.5 s
    reconnect_backoff_initial: 0.2 # [s], doubling up to
    reconnect_backoff_max: 2.0     # [s]
    adc_rate: 10                   # board: gas sensor ADC samples streamed on adc [Hz]
    status_period: 0.5             # board: battery and faults read every [s]
    diagnostics_period: 1.0        # [s]
    autostart: false               # true: configure and activate at start (the scripts set it); false: wait for the lifecycle services
    discovery_time: 3.0            # DDS discovery may take this long (Fast DDS announces every 3 s): until then after start, an active driver stays silent, output off, looking for another driver on actuation [s]
    estop_topic: /estop            # latched e-stop (std_msgs/Bool): absolute, so one message stops the whole fleet
