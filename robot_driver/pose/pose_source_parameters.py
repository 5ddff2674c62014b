"""The parameters every pose source node shares (pose_tracker, mocap_tracker): when a robot counts as lost, its
velocity filter, how often a lost robot or a lost source is retried and reported, and the real-time priority
of the frame pipeline."""
from footpad_robot.parameters import REALTIME_PRIORITY_PARAMETER, ParameterSpec

POSE_SOURCE_PARAMETERS = [
    ParameterSpec('lost_after_s', 'double', 'no accepted pose for this long: the robot is lost, no odom [s]',
                  read_only=True, range=(0.01, 10.0)),
    ParameterSpec('acceleration_sigma', 'double', "velocity filter: the robot's white acceleration [m/s^2]",
                  read_only=True, range=(0.001, 100.0)),
    ParameterSpec('angular_acceleration_sigma', 'double', 'velocity filter: angular [rad/s^2]', read_only=True,
                  range=(0.01, 10000.0)),
    ParameterSpec('reconnect_s', 'double', 'wait between attempts to (re)open the source [s]', read_only=True,
                  range=(0.1, 60.0)),
    ParameterSpec('warn_period_s', 'double', 'a lost robot or source: a warning this often [s]', read_only=True,
                  range=(0.1, 600.0)),
    REALTIME_PRIORITY_PARAMETER,
]
