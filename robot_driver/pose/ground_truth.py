"""The simulator's ground truth as the emulators (camera_emulator, mocap_emulator) see it: recent samples of one
robot's pose, interpolated at any instant, and how far their stamps trail the wall clock. No ROS."""
import math
import time

import numpy as np

from robot_control.path_files import yaw_of

HISTORY_S = 1.0  # ground truth kept for interpolation; a robot silent this long is not shown


class GroundTruth:
    """Recent (stamp, x, y, yaw unwrapped) samples of one robot, interpolated at any instant."""

    def __init__(self):
        self.times, self.poses = [], []
        self.received = None  # wall time [s] of the newest sample's arrival
        self.lags = []        # arrival - stamp of recent samples [s]

    @property
    def lag(self) -> float:
        """How far the stamps trail the wall clock: the least arrival delay of recent samples (transport, plus
        any simulated time the simulator skipped when it fell behind) [s]."""
        return min(self.lags) if self.lags else 0.0

    def add(self, stamp_s, x, y, yaw):
        self.received = time.time()
        self.lags = self.lags[-49:] + [self.received - stamp_s]
        if self.times and stamp_s <= self.times[-1]:
            if stamp_s < self.times[-1] - HISTORY_S:  # the clock went back (sim reset of time): start again
                self.times, self.poses = [], []
            else:
                return
        if self.poses:
            yaw = self.poses[-1][2] + math.remainder(yaw - self.poses[-1][2], math.tau)
        self.times.append(stamp_s)
        self.poses.append((x, y, yaw))
        while self.times and self.times[0] < stamp_s - HISTORY_S:
            self.times.pop(0)
            self.poses.pop(0)

    def at(self, times_s):
        """Poses at the instants (interpolated; held at the ends), or None with no sample yet."""
        if not self.times:
            return None
        t, p = np.asarray(self.times), np.asarray(self.poses)
        return np.column_stack([np.interp(times_s, t, p[:, k]) for k in range(3)])

    def newest(self):
        return self.times[-1] if self.times else None


def odometry_sample(message):
    """(stamp [s], x, y, yaw) of a nav_msgs/Odometry, or None when any of it is not finite."""
    pose = message.pose.pose
    values = (message.header.stamp.sec + message.header.stamp.nanosec * 1e-9, pose.position.x, pose.position.y,
              yaw_of(pose.orientation))
    return values if all(math.isfinite(v) for v in values) else None
