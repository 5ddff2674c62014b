"""robot_sim.dynamics: rest without drift, forward motion with both waveforms, mirror symmetry of the bias,
the hop and arch-stroke tracking, and a property test: random in-range command sequences keep every pose finite
and bounded."""
import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from robot_sim.dynamics import (COMMAND_RANGE, EXTREME_ARCH_MIN, EXTREME_CLEARANCE, STATE_ARCH, STATE_VX, STATE_X,
                                STATE_Y, STATE_YAW, STATE_Z, Fleet, rest_state)
from robot_sim.presets import load_params_row

DT = 1e-5


def fleet(n=1, robot='tethered', substrate='paper'):
    return Fleet(np.array([load_params_row(robot, substrate)] * n), dt=DT)


def test_rest_state_is_an_equilibrium_and_disabled_robot_does_not_drift():
    f = fleet(3)
    f.set_commands([500.0, 0.0, 500.0], 160.0, [-150.0, 0.0, 100.0], enable=[False, True, False])
    start = f.state.copy()
    f.advance(20000)
    assert np.abs(f.state[:, [STATE_X, STATE_Y, STATE_YAW]] - start[:, [STATE_X, STATE_Y, STATE_YAW]]).max() < 1e-12
    assert np.abs(f.state[:, STATE_Z] - start[:, STATE_Z]).max() < 1e-9


def test_robot_stops_after_disable_and_then_stays():
    f = fleet()
    f.set_commands(500.0, 160.0, 0.0)
    f.advance(30000)
    f.set_commands(500.0, 160.0, 0.0, enable=False)
    f.advance(50000)  # 0.5 s: the damped body settles (zeta ~ 0.1 at 160 Hz decays within ~50 ms)
    settled = f.poses()
    f.advance(50000)
    assert np.abs(f.poses() - settled).max() < 1e-6
    assert abs(f.state[0, STATE_VX]) < 1e-4


def test_both_waveforms_walk_forward_and_straight_without_bias():
    f = fleet(2)
    f.set_commands(500.0, 160.0, 0.0, square=[True, False])
    f.advance(50000)
    assert (f.state[:, STATE_X] > 5e-3).all()          # > 10 mm/s forward over 0.5 s
    assert np.abs(f.state[:, STATE_Y]).max() < 1e-9     # left/right symmetric: no drift sideways
    assert np.abs(f.state[:, STATE_YAW]).max() < 1e-9


def test_bias_sign_mirrors_the_motion():
    f = fleet(2)
    f.set_commands(500.0, 160.0, [-150.0, 150.0])
    f.advance(40000)
    left, right = f.state
    assert np.isclose(left[STATE_X], right[STATE_X], rtol=1e-9, atol=1e-12)
    assert np.isclose(left[STATE_Y], -right[STATE_Y], rtol=1e-9, atol=1e-12)
    assert np.isclose(left[STATE_YAW], -right[STATE_YAW], rtol=1e-9, atol=1e-12)


def test_extremes_track_the_hop_and_the_arch_stroke():
    f = fleet(2)
    f.set_commands(500.0, 160.0, 0.0, enable=[True, False])
    f.advance(30000)
    f.reset_extremes()
    f.advance(20000)
    clearance, arch_min, arch_max = f.extremes.T
    assert arch_max[0] - arch_min[0] > 1e-4           # the driven body swings its arch (0.1 mm at least)
    assert arch_max[1] - arch_min[1] < 1e-9 and clearance[1] == 0.0  # the resting one neither swings nor hops
    assert (clearance >= 0.0).all()
    f.reset()
    assert np.array_equal(f.extremes[:, EXTREME_ARCH_MIN], f.state[:, STATE_ARCH])
    assert (f.extremes[:, EXTREME_CLEARANCE] == 0).all()


def test_reset_puts_robots_back():
    f = fleet(2)
    f.set_commands(500.0, 160.0, -100.0)
    f.advance(5000)
    f.reset([1])
    assert np.array_equal(f.state[1], rest_state(f.params[1:2])[0])
    assert f.state[0, STATE_X] != 0.0


N_SEQUENCES = 1000
SEGMENTS = 4
SEGMENT_STEPS = 2000  # 20 ms per command


@settings(max_examples=3, deadline=None)
@given(st.integers(min_value=0, max_value=2 ** 32 - 1))
def test_random_command_sequences_keep_poses_finite_and_bounded(seed):
    """1000 random in-range command sequences at once (one integrator call per segment)."""
    rng = np.random.default_rng(seed)
    f = fleet(N_SEQUENCES, substrate='polymer')
    for _ in range(SEGMENTS):
        # Mix the range's edges in: extremes are where an integrator breaks.
        def draw(low, high):
            values = rng.uniform(low, high, N_SEQUENCES)
            edge = rng.random(N_SEQUENCES) < 0.2
            values[edge] = rng.choice([low, high], edge.sum())
            return values
        f.set_commands(draw(*COMMAND_RANGE['vpp']), draw(*COMMAND_RANGE['freq_hz']), draw(*COMMAND_RANGE['bias_v']),
                       square=rng.random(N_SEQUENCES) < 0.5, enable=rng.random(N_SEQUENCES) < 0.9)
        samples = f.advance(SEGMENT_STEPS, 100)
        assert np.isfinite(f.state).all() and np.isfinite(samples).all()
        # 80 ms at well under 2 m/s: inside 0.2 m; the CG stays above the ground and below 0.5 m.
        assert np.abs(f.state[:, [STATE_X, STATE_Y]]).max() < 0.2
        assert (f.state[:, STATE_Z] > 0).all() and (f.state[:, STATE_Z] < 0.5).all()
