"""From cmd_vel to drive commands: the turning-radius lookup, its calibration, path following, teleop."""
