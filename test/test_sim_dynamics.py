"""robot_sim.dynamics: rest without drift, forward motion with both waveforms, mirror symmetry of the bias,
the hop and arch-stroke tracking, the payload's coupling to the arch and its one-mass limit, the exact vertical
propagator, the located contact <-> flight switches (converged in the step, mirror-symmetric, thread-independent),
the friction exponentials' saturated values, preset inheritance, and a property test: random in-range command
sequences keep every pose finite and bounded."""
import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from robot_sim.dynamics import (COMMAND_RANGE, EXTREME_ARCH_MIN, EXTREME_CLEARANCE, GRAVITY, P_ARCH_REST, P_KB,
                                P_LOAD_GAIN, P_LOAD_STATIC, P_MASS, P_VERTICAL_MASS, P_VERTICAL_WEIGHT, STATE_ARCH,
                                STATE_VX, STATE_X, STATE_Y, STATE_YAW, STATE_Z, Fleet, oscillator_propagator,
                                params_row, rest_state)
from robot_sim import dynamics
from robot_sim.gait import DEFAULT_DT, measure_grid
from robot_sim.presets import load_params_row, load_robot, load_substrate

DT = 1e-5


def fleet(n=1, robot='tethered', substrate='paper', threads=1):
    return Fleet(np.array([load_params_row(robot, substrate)] * n), dt=DT, threads=threads)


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
    mirror = np.array([1, -1, -1, 1, 1, -1, -1, 1, 1.0])
    assert np.array_equal(left, mirror * right)  # the equations and their rounding are mirror-symmetric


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
    """1000 random in-range command sequences at once (one integrator call per segment), on the machine's two
    cores (the thread split gives the 1-thread result to the bit: test_two_threads_give_the_one_thread_result...)."""
    rng = np.random.default_rng(seed)
    f = fleet(N_SEQUENCES, substrate='polymer', threads=2)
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


def test_payload_coupling_one_is_the_one_mass_model():
    """phi = 1 puts the payload on the arch: the vertical rows are those of a body of the total mass (the ground
    carries the spring's force, f_s = F); phi = 0 leaves the arch's resonance and rest height to the body and
    lays the payload's weight on the feet."""
    base = load_robot('tethered')
    on_arch = dataclasses.replace(base, payload_mass_kg=195e-6, payload_coupling=1.0)
    row = params_row(on_arch, load_substrate('paper'))
    assert row[P_VERTICAL_MASS] == row[P_MASS] == on_arch.total_mass_kg
    assert row[P_VERTICAL_WEIGHT] == pytest.approx(on_arch.total_mass_kg * GRAVITY, rel=1e-15)
    assert row[P_LOAD_GAIN] == 1.0 and abs(row[P_LOAD_STATIC]) < 1e-18
    assert on_arch.loaded_resonance_hz == pytest.approx(
        base.resonance_hz * math.sqrt(base.mass_kg / on_arch.total_mass_kg))
    on_legs = dataclasses.replace(on_arch, payload_coupling=0.0)
    legs_row = params_row(on_legs, load_substrate('paper'))
    assert on_legs.loaded_resonance_hz == pytest.approx(base.resonance_hz)
    assert legs_row[P_LOAD_STATIC] == pytest.approx(195e-6 * GRAVITY)
    assert rest_state(legs_row)[0, STATE_ARCH] == pytest.approx(rest_state(params_row(base, load_substrate('paper')))
                                                                 [0, STATE_ARCH])
    with pytest.raises(ValueError):
        params_row(dataclasses.replace(base, payload_coupling=1.5), load_substrate('paper'))


def test_payload_on_the_legs_loads_the_feet_at_rest():
    """At rest the feet carry the whole weight whatever the coupling (the spring carries the moving share)."""
    for coupling in (0.0, 0.4, 1.0):
        robot = dataclasses.replace(load_robot('tethered'), payload_mass_kg=1e-3, payload_coupling=coupling)
        row = params_row(robot, load_substrate('paper'))
        state = rest_state(row)[0]
        spring = row[P_KB] * (row[P_ARCH_REST] - state[STATE_ARCH])
        assert row[P_LOAD_GAIN] * spring + row[P_LOAD_STATIC] == pytest.approx(robot.total_mass_kg * GRAVITY)


def test_oscillator_propagator_is_the_exact_free_vibration():
    """The contact phase's vertical map over a step: a damped oscillator's exact solution, at any damping."""
    mass, stiffness = 65e-6, 65.7
    omega = math.sqrt(stiffness / mass)
    for zeta in (0.08, 1.0, 3.0):
        damping = 2 * zeta * math.sqrt(stiffness * mass)
        p00, p01, p10, p11 = oscillator_propagator(stiffness, damping, mass, 1e-3)
        solution = solve_ivp(lambda t, y: [y[1], -(stiffness * y[0] + damping * y[1]) / mass], (0, 1e-3), [1e-3, 0.0],
                             rtol=1e-11, atol=1e-15).y[:, -1]
        assert [p00 * 1e-3, p10 * 1e-3] == pytest.approx(solution, rel=1e-7, abs=1e-12 * omega)
        p00, p01, p10, p11 = oscillator_propagator(stiffness, damping, mass, 2e-3)
        q = oscillator_propagator(stiffness, damping, mass, 1e-3)
        assert p01 == pytest.approx(q[0] * q[1] + q[1] * q[3], rel=1e-12)  # two steps are one step of twice the time


def test_two_threads_give_the_one_thread_result_to_the_bit():
    """The thread split keeps whole SIMD blocks together (balanced by cost, the last one not full), so a robot's
    arithmetic does not depend on it."""
    states = []
    for threads in (1, 2):
        robots = Fleet(np.array([load_params_row('tethered', 'paper')] * 17), dt=DT, threads=threads)
        robots.set_commands(vpp=500.0, freq=160.0, bias=np.linspace(-200.0, 200.0, 17))
        robots.advance(3000)
        states.append(robots.state.copy())
    assert np.array_equal(states[0], states[1])


# A robot that hops every drive cycle on a single gait, straight and turning: the untethered preset as fitted
# before the presets' refit on k_t = 1e3 (commit 7c3d52c; docs/model.md "The hopping robot": 0.32 % from its
# dt -> 0 limit with the switches located, -21 % / -66 % without). The shipped untethered preset hops straight
# but not turning at -100 V with its payload, so it shows only half of the convergence.
SINGLE_GAIT_HOPPER = {'damping_ratio': 0.4571948256640125, 'actuator_coefficient_n_per_v': -9.324164713322839e-05,
                      'arch_rest_height_m': 0.008190065423205061, 'leg_height_m': 0.0034753689335561837,
                      'payload_coupling': 0.0012551486111221366, 'resonance_hz': 412.4785375915856,
                      'pad_forward_m': 0.005591809269230756, 'pad_lateral_m': 0.006, 'rear_forward_m': 0.010,
                      'rear_lateral_m': 0.011}


def test_located_events_keep_the_mirror_symmetry_and_the_thread_split_to_the_bit():
    """Robots at 410 Hz that hop every drive cycle, so their steps have lift-offs and touch-downs located
    inside them: two full SIMD blocks of opposite biases mirror each other to the last bit, and 2 threads give
    the 1-thread result (the third block, one robot, runs the scalar law)."""
    biases = np.concatenate([np.linspace(-120.0, -15.0, 8), np.linspace(120.0, 15.0, 8), [0.0]])
    states = []
    for threads in (1, 2):
        hopper = params_row(dataclasses.replace(load_robot('untethered'), **SINGLE_GAIT_HOPPER),
                            load_substrate('paper'))
        robots = Fleet(np.array([hopper] * 17), dt=DT, threads=threads, locate_events=True)
        robots.set_commands(vpp=500.0, freq=410.0, bias=biases)
        robots.advance(2000)  # 5 drive cycles
        assert (robots.extremes[:, EXTREME_CLEARANCE] > 1e-4).all()  # every robot hopped
        states.append(robots.state.copy())
    assert np.array_equal(states[0], states[1])
    mirror = np.array([1, -1, -1, 1, 1, -1, -1, 1, 1.0])
    assert np.array_equal(states[0][:8], mirror * states[0][8:16])


def test_located_events_converge_the_hopping_robot_in_the_step(monkeypatch):
    """A robot that hops every cycle at 410 Hz: with the switches located, its straight and turning gaits at the
    shipped step are within 1 % of those at a quarter of it (docs/model.md "Time step")."""
    monkeypatch.setattr(dynamics, 'LOCATE_EVENTS', True)
    hopper = dataclasses.replace(load_robot('untethered'), **SINGLE_GAIT_HOPPER)
    shipped, fine = (measure_grid(hopper, 'paper', 500.0, 410.0, [0.0, -100.0], seconds=1.0, dt=dt)
                     for dt in (DEFAULT_DT, DEFAULT_DT / 4))
    for coarse, reference in zip(shipped, fine):
        assert coarse['hop_height_mm'] > 0.1
        assert coarse['speed_mm_s'] == pytest.approx(reference['speed_mm_s'], rel=0.01)
    assert shipped[1]['turn_radius_mm'] == pytest.approx(fine[1]['turn_radius_mm'], rel=0.01)


def test_friction_exponentials_saturate_to_the_constants_a_block_skips_them_for():
    """A SIMD block whose feet all slide takes the friction law's exponentials as constants: they must be the
    values the computation gives there to the last bit, or a robot's path would depend on its block-mates."""
    inverse_stribeck_v, kt = 1.0 / 0.005, 1.0e4
    limit = dynamics._EXP_ARGUMENT_MAX
    for slip in (math.sqrt(limit) / inverse_stribeck_v, 0.04, 1.0, 50.0):
        assert dynamics._stribeck_gaussian(slip, inverse_stribeck_v) == dynamics._GAUSSIAN_SATURATED
    for slip in (limit / (2.0 * kt), 0.01, 50.0):
        assert dynamics._tanh_expm1(slip, kt) == dynamics._TANH_EXPM1_SATURATED
    assert dynamics._stribeck_gaussian(0.01, inverse_stribeck_v) == pytest.approx(math.exp(-4.0), rel=1e-15)
    assert dynamics._tanh_expm1(1e-4, kt) == pytest.approx(math.expm1(-2.0), rel=1e-15)


def test_presets_inherit_their_base():
    """gas_sensing and sample5..7 start from the tethered preset, so a refit of the tethered robot carries over."""
    tethered = load_robot('tethered')
    gas = load_robot('gas_sensing')
    assert gas.actuator_coefficient_n_per_v == tethered.actuator_coefficient_n_per_v
    assert gas.loaded_resonance_hz == pytest.approx(111.0, abs=0.01)  # Table S2 sample #8
    assert gas.total_mass_kg == pytest.approx(260e-6)
    for name, x, y, resonance in (('sample5', 12.5e-3, 9.66e-3, 113), ('sample6', 12.5e-3, 5e-3, 117),
                                  ('sample7', 4e-3, 5e-3, 127)):
        sample = load_robot(name)
        assert (sample.pad_lateral_m, sample.pad_forward_m, sample.resonance_hz) == (x, y, resonance)
        assert sample.damping_ratio == tethered.damping_ratio


def test_a_preset_that_inherits_from_itself_is_refused(tmp_path):
    path = tmp_path / 'loop.yaml'
    path.write_text(f'inherits: {path}\n')
    with pytest.raises(ValueError, match='inherits from itself'):
        load_robot(str(path))
