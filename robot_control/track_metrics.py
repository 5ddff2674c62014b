"""What a recorded odom track says about a drive: turning radius and direction, heading change (pure, no ROS).

The acceptance runs of the closed loop (bench/control_tracking.py, test/test_control_closed_loop.py) record
odom while a constant cmd_vel is sent and measure it the way the calibration does: robot_sim.gait's
gait_metrics (median of one-revolution circle fits) on the track after a transient.
"""
import numpy as np

from robot_sim.gait import gait_metrics


def track_array(samples) -> np.ndarray:
    """(t [s], x [m], y [m], yaw [rad]) samples -> (M, 4) array with yaw unwrapped, in time order."""
    track = np.asarray(samples, dtype=float).reshape(-1, 4)
    track = track[np.argsort(track[:, 0], kind='stable')]
    track[:, 3] = np.unwrap(track[:, 3])
    return track


def drive_metrics(samples, transient_s: float, body_length_m: float) -> dict:
    """gait_metrics of the track after its first transient_s seconds (speed, yaw rate, radius, direction).

    Odom comes at a fixed rate; its mean interval is the period (a lost message shifts the times by one
    period, which changes no radius measurably).
    """
    track = track_array(samples)
    track = track[track[:, 0] >= track[0, 0] + transient_s]
    if len(track) < 10:
        raise ValueError(f'{len(track)} odom samples after the {transient_s} s transient: too few to measure')
    period = (track[-1, 0] - track[0, 0]) / (len(track) - 1)
    return gait_metrics(track[:, 1:], period, body_length_m)


def heading_change(samples) -> float:
    """Yaw at the end minus yaw at the start [rad], unwrapped."""
    track = track_array(samples)
    return float(track[-1, 3] - track[0, 3])
