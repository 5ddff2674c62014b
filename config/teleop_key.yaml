# teleop_key parameters (ROS format; pass with --ros-args --params-file).
/**/teleop_key:
  ros__parameters:
    speed: 0.06              # forward speed of a full forward key [m/s]
    turn: 2.0                # yaw rate of a full turn key [rad/s] (0.06 m/s at 2 rad/s: R = 30 mm)
    repeat_rate: 10.0        # the current command is republished this often [Hz] (controller cmd_timeout 0.5 s)
    key_timeout: 0.0         # no key for this long stops the robot; 0 = hold the last key [s]
    stamped: false           # publish TwistStamped (read-only)
