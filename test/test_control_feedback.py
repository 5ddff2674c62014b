"""The odometry feedback (pure): integral correction of the lookup's demand, anti-windup, NaN and stale odom."""
import math

import numpy as np
import pytest

from robot_control.feedback import FeedbackGains, TwistFeedback
from robot_control.track_metrics import drive_metrics, heading_change

GAINS = FeedbackGains(filter_time_s=0.2, curvature_gain=2.0, speed_gain=1.0, odom_timeout_s=0.3, settle_s=0.3,
                      min_speed_fraction=0.3)
DT = 0.01


class Envelope:
    """A lookup's envelope: |curvature| <= 40 1/m, speeds 0.02..0.1 m/s at every curvature."""
    max_curvature = 40.0

    def feasible_curvature(self, curvature):
        return float(np.clip(curvature, -self.max_curvature, self.max_curvature))

    def speed_range(self, curvature):
        return (0.02, 0.1)


def run(feedback, plant, seconds, speed=0.06, curvature=20.0, start=0.0):
    """Close the loop over a plant(demanded speed, demanded curvature) -> (speed, curvature) for seconds."""
    t, correction = start, None
    while t < start + seconds - 1e-9:
        correction = feedback.correct(t, speed, curvature, Envelope())
        actual_speed, actual_curvature = plant(correction.speed_m_s, correction.curvature_1_m)
        t += DT
        feedback.on_odom(t, actual_speed, 0.0, actual_speed * actual_curvature)
    return correction, t


def test_integral_action_removes_a_curvature_and_a_speed_error():
    """A robot that turns 30 % wider and runs 20 % faster than the table says ends up on the requested curve."""
    feedback = TwistFeedback(GAINS)
    feedback.on_odom(0.0, 0.0, 0.0, 0.0)
    correction, _ = run(feedback, lambda v, k: (1.2 * v, 0.7 * k), 8.0)
    assert correction.active and correction.integrating
    assert correction.curvature_1_m == pytest.approx(20.0 / 0.7, rel=0.02)
    assert correction.speed_m_s == pytest.approx(0.06 / 1.2, rel=0.02)
    assert feedback.yaw_rate / feedback.speed == pytest.approx(20.0, rel=0.02)


def test_sideways_slip_counts_in_the_measured_speed():
    feedback = TwistFeedback(GAINS)
    feedback.on_odom(0.0, 0.03, 0.04, 1.0)
    assert feedback.speed == pytest.approx(0.05)


def test_correction_never_leaves_the_envelope_and_does_not_wind_up():
    feedback = TwistFeedback(GAINS)
    feedback.on_odom(0.0, 0.0, 0.0, 0.0)
    correction, t = run(feedback, lambda v, k: (v, 0.5 * k), 10.0, curvature=30.0)  # would need 60 1/m
    assert correction.curvature_1_m == Envelope.max_curvature
    assert feedback.curvature_correction == pytest.approx(Envelope.max_curvature - 30.0)
    # The robot recovers (it turns as the table says again): no wound-up integrator holds the demand at the limit.
    correction, _ = run(feedback, lambda v, k: (v, k), 2.0, curvature=30.0, start=t)
    assert correction.curvature_1_m == pytest.approx(30.0, rel=0.05)


def test_nothing_is_integrated_while_the_robot_starts():
    feedback = TwistFeedback(GAINS)
    feedback.on_odom(0.0, 0.0, 0.0, 0.0)
    correction, _ = run(feedback, lambda v, k: (v, 0.5 * k), GAINS.settle_s - 2 * DT)
    assert correction.active and not correction.integrating
    assert feedback.curvature_correction == 0.0


def test_nan_odom_is_ignored():
    feedback = TwistFeedback(GAINS)
    assert feedback.on_odom(0.0, 0.05, 0.0, 1.0)
    for bad in (math.nan, math.inf):
        assert not feedback.on_odom(0.01, bad, 0.0, 1.0)
        assert not feedback.on_odom(0.01, 0.05, 0.0, bad)
        assert not feedback.on_odom(bad, 0.05, 0.0, 1.0)
    assert feedback.speed == pytest.approx(0.05) and feedback.yaw_rate == pytest.approx(1.0)


def test_no_or_stale_odom_means_open_loop():
    feedback = TwistFeedback(GAINS)
    correction = feedback.correct(0.0, 0.06, 20.0, Envelope())
    assert not correction.active and (correction.speed_m_s, correction.curvature_1_m) == (0.06, 20.0)
    feedback.on_odom(0.0, 0.0, 0.0, 0.0)
    correction, t = run(feedback, lambda v, k: (v, 0.7 * k), 3.0)
    assert correction.curvature_1_m > 21.0
    # Odom stops: past the timeout the request goes to the lookup as it is, and the corrections are gone.
    stale = feedback.correct(t + GAINS.odom_timeout_s + 0.01, 0.06, 20.0, Envelope())
    assert not stale.active and (stale.speed_m_s, stale.curvature_1_m) == (0.06, 20.0)
    assert feedback.curvature_correction == 0.0 and feedback.speed_correction == 0.0


def test_stop_clears_the_corrections():
    feedback = TwistFeedback(GAINS)
    feedback.on_odom(0.0, 0.0, 0.0, 0.0)
    run(feedback, lambda v, k: (v, 0.7 * k), 3.0)
    feedback.stop()
    assert feedback.curvature_correction == 0.0 and feedback.speed_correction == 0.0


@pytest.mark.parametrize('field,value', [('filter_time_s', 0.0), ('odom_timeout_s', -1.0),
                                         ('curvature_gain', math.nan), ('settle_s', -0.1)])
def test_bad_gains_are_refused(field, value):
    values = {**GAINS.__dict__, field: value}
    with pytest.raises(ValueError, match=field):
        FeedbackGains(**values)


def test_track_metrics_measure_a_circle_and_the_heading():
    t = np.arange(0.0, 5.0, 0.01)
    radius, omega = 0.03, 2.0
    yaw = math.remainder(1.0, 2 * math.pi) + omega * t  # wrapped on the topic, unwrapped for the metrics
    samples = np.column_stack([t, radius * np.sin(omega * t), radius * (1 - np.cos(omega * t)),
                               np.angle(np.exp(1j * yaw))])
    metrics = drive_metrics(samples, 1.5, 0.03)
    assert metrics['direction'] == 'ccw' and metrics['turn_radius_mm'] == pytest.approx(30.0, rel=1e-3)
    assert heading_change(samples) == pytest.approx(omega * t[-1], rel=1e-6)
    with pytest.raises(ValueError, match='too few'):
        drive_metrics(samples[:100], 1.5, 0.03)
