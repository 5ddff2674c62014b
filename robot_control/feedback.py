"""Closing the loop on odometry: the lookup's curvature and speed demand corrected by the measured twist.

The lookup (robot_control.lookup) is open loop: it drives what the calibration table says gives the request.
A chaotic hopping gait, a stale table or a different sheet of paper make the robot turn tighter or wider than
that. TwistFeedback measures what the robot does (forward speed and yaw rate from `odom`, low-pass filtered
over several drive periods, since single periods of the gait scatter) and corrects the demand it hands the
lookup with integral action:

    curvature demand = requested curvature + I_k,   dI_k/dt = curvature_gain * (requested - measured curvature)
    speed demand     = requested speed     + I_v,   dI_v/dt = speed_gain * (requested - measured speed)

measured speed = |filtered planar velocity| (forward and sideways filtered apart, so the gait's sideways
jitter averages out; a hopping gait also slips sideways in a turn, and the path's curvature is yaw rate over
the whole planar speed), measured curvature = filtered yaw rate / measured speed. The curvature has priority,
as in the lookup.

Safety and anti-windup:
* NaN or inf odom is ignored (on_odom returns False), so it never reaches a demand;
* odom older than `odom_timeout_s`, no odom yet, or a robot still starting (less than `settle_s` of odom since
  the drive started or the odom came back, or slower than `min_speed_fraction` of the request) hold the
  integrators; stale odom also drops the corrections: the demand is then the request itself (open loop);
* the corrected demand is clamped into the feasibility envelope (the lookup's minimum radius on each side and
  the speed range at the corrected curvature) and the integrator is set back to what the clamp let through,
  so it never winds up beyond what the robot can do;
* stop() (a stop request, a cmd_vel timeout) clears everything: the next drive starts open loop.
"""
import math
from dataclasses import dataclass

MAX_STEP_S = 0.2  # a longer gap between two corrections (a stalled caller) integrates as this much


@dataclass(frozen=True)
class FeedbackGains:
    filter_time_s: float        # low-pass time constant of the measured speed and yaw rate [s]
    curvature_gain: float       # integral gain on the curvature error [1/s]
    speed_gain: float           # integral gain on the speed error [1/s]
    odom_timeout_s: float       # older odom: corrections off (open loop) [s]
    settle_s: float             # integrate only after this much odom since the drive (re)started [s]
    min_speed_fraction: float   # ... and only while the filtered speed exceeds this fraction of the request

    def __post_init__(self):
        for name in ('filter_time_s', 'odom_timeout_s'):
            if not getattr(self, name) > 0:
                raise ValueError(f'{name} must be > 0, got {getattr(self, name)}')
        for name in ('curvature_gain', 'speed_gain', 'settle_s', 'min_speed_fraction'):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise ValueError(f'{name} must be finite and >= 0, got {value}')


@dataclass(frozen=True)
class Correction:
    speed_m_s: float      # the demand for the lookup
    curvature_1_m: float
    active: bool          # odom is fresh and the corrections apply
    integrating: bool     # ... and the integrators moved this step
    measured_speed_m_s: float      # filtered (NaN before any odom)
    measured_yaw_rate_rad_s: float


class TwistFeedback:
    """Integral correction of (speed, curvature) demands from filtered odom; times in seconds, any origin."""

    def __init__(self, gains: FeedbackGains):
        self.gains = gains
        self.stop()
        self.odom_time = None
        self.forward = self.sideways = self.yaw_rate = math.nan
        self.filtered_since = None

    def stop(self):
        """The robot stops: corrections cleared, the next drive starts open loop and settles again."""
        self.curvature_correction = 0.0
        self.speed_correction = 0.0
        self.last_step_time = None
        self.driving_since = None

    def on_odom(self, time_s: float, forward_m_s: float, sideways_m_s: float, yaw_rate_rad_s: float) -> bool:
        """One measured body-frame twist; False (ignored) when any number is not finite."""
        if not all(math.isfinite(v) for v in (time_s, forward_m_s, sideways_m_s, yaw_rate_rad_s)):
            return False
        gap = None if self.odom_time is None else time_s - self.odom_time
        if gap is None or gap <= 0 or gap > self.gains.odom_timeout_s:  # restart the filter
            self.forward, self.sideways, self.yaw_rate = forward_m_s, sideways_m_s, yaw_rate_rad_s
            self.filtered_since = time_s
        else:
            weight = 1.0 - math.exp(-gap / self.gains.filter_time_s)
            self.forward += weight * (forward_m_s - self.forward)
            self.sideways += weight * (sideways_m_s - self.sideways)
            self.yaw_rate += weight * (yaw_rate_rad_s - self.yaw_rate)
        self.odom_time = time_s
        return True

    @property
    def speed(self) -> float:
        """Measured (filtered) planar speed [m/s]; NaN before any odom."""
        return math.hypot(self.forward, self.sideways)

    def fresh(self, time_s: float) -> bool:
        return self.odom_time is not None and 0 <= time_s - self.odom_time <= self.gains.odom_timeout_s

    def correct(self, time_s: float, speed_m_s: float, curvature_1_m: float, envelope) -> Correction:
        """The demand for a request of speed [m/s] > 0 along curvature [1/m].

        envelope: the lookup (feasible_curvature(k) -> k clamped; speed_range(k) -> (lo, hi) or None).
        """
        if not self.fresh(time_s):
            self.stop()
            return Correction(speed_m_s, curvature_1_m, False, False, self.speed, self.yaw_rate)
        if self.driving_since is None:
            self.driving_since = time_s
        step = 0.0 if self.last_step_time is None else min(max(time_s - self.last_step_time, 0.0), MAX_STEP_S)
        self.last_step_time = time_s
        settled = min(time_s - self.driving_since, time_s - self.filtered_since) >= self.gains.settle_s
        integrating = settled and self.speed > self.gains.min_speed_fraction * speed_m_s
        if integrating:
            measured_curvature = self.yaw_rate / self.speed
            self.curvature_correction += self.gains.curvature_gain * (curvature_1_m - measured_curvature) * step
            self.speed_correction += self.gains.speed_gain * (speed_m_s - self.speed) * step
        curvature = envelope.feasible_curvature(curvature_1_m + self.curvature_correction)
        self.curvature_correction = curvature - curvature_1_m
        speeds = envelope.speed_range(curvature)
        if speeds is None:  # no drive gives this curvature: the lookup takes its nearest, speed uncorrected
            speed = speed_m_s
        else:
            speed = min(max(speed_m_s + self.speed_correction, speeds[0]), speeds[1])
        self.speed_correction = speed - speed_m_s
        return Correction(speed, curvature, True, integrating, self.speed, self.yaw_rate)
