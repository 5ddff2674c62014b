"""robot_sim.gait: metrics on synthetic paths of known radius, the gait and fit_model commands, and trend checks
of the model at a few points (short runs)."""
import csv
import dataclasses
import io
import json
import math

import numpy as np
import pytest
import yaml

from robot_sim import fit_model, gait_cli
from robot_sim.gait import GAIT_KEYS, cycle_means, fit_circle, gait_metrics, measure_gait, measure_grid
from robot_sim.presets import load_robot, load_substrate

BL = 0.03


def circle_path(radius, speed, seconds=2.0, period=1 / 160, ccw=True):
    t = np.arange(0.0, seconds, period)
    rate = speed / radius * (1 if ccw else -1)
    yaw = rate * t
    x = radius * np.sin(yaw) * (1 if ccw else -1)
    y = radius * (1 - np.cos(yaw)) * (1 if ccw else -1)
    return np.column_stack([x, y, yaw]), period


def test_fit_circle_recovers_a_noisy_arc():
    rng = np.random.default_rng(3)
    angle = np.linspace(0.2, 2.0, 200)
    points = np.column_stack([0.01 + 0.028 * np.cos(angle), -0.02 + 0.028 * np.sin(angle)])
    centre, radius, rms = fit_circle(points + rng.normal(0, 1e-4, points.shape))
    assert radius == pytest.approx(0.028, rel=0.01)
    assert centre == pytest.approx([0.01, -0.02], abs=5e-4)
    assert rms == pytest.approx(1e-4, rel=0.3)


@pytest.mark.parametrize('ccw', [True, False])
def test_metrics_of_a_circle(ccw):
    path, period = circle_path(0.028, 0.139, ccw=ccw)
    g = gait_metrics(path, period, BL)
    assert g['direction'] == ('ccw' if ccw else 'cw')
    assert g['speed_mm_s'] == pytest.approx(139.0, rel=1e-3)
    assert g['speed_bl_s'] == pytest.approx(139.0 / 30.0, rel=1e-3)
    assert g['turn_radius_mm'] == pytest.approx(28.0, rel=1e-3)
    assert g['yaw_rate_deg_s'] == pytest.approx(math.degrees(0.139 / 0.028) * (1 if ccw else -1), rel=1e-3)
    assert g['rel_centripetal_bl_s2'] == pytest.approx(0.139 ** 2 / 0.028 / BL, rel=2e-3)  # Table S4: 23


def test_metrics_of_straight_and_stuck_paths():
    t = np.arange(0.0, 1.0, 1 / 160)
    straight = np.column_stack([0.1 * t, np.zeros_like(t), np.zeros_like(t)])
    g = gait_metrics(straight, 1 / 160, BL)
    assert g['direction'] == 'straight' and g['turn_radius_mm'] is None and g['rel_centripetal_bl_s2'] == 0.0
    assert g['speed_mm_s'] == pytest.approx(100.0)
    still = np.zeros((100, 3))
    assert gait_metrics(still, 1 / 160, BL)['direction'] == 'stuck'


def test_cycle_means_remove_the_drive_ripple():
    sample_period, freq = 1e-4, 160.0
    t = (np.arange(20000) + 0.5) * sample_period
    signal = 0.05 * t + 1e-3 * np.sin(2 * np.pi * freq * t)
    means = cycle_means(np.column_stack([signal, signal, signal]), sample_period, freq)
    centres = (np.arange(len(means)) + 0.5) / freq
    assert np.abs(means[:, 0] - 0.05 * centres).max() < 2e-6


def test_gait_command_prints_one_json_object(capsys):
    assert gait_cli.main(['--vpp', '500', '--freq', '160', '--bias', '-150', '--substrate', 'paper',
                          '--seconds', '0.4']) == 0
    result = json.loads(capsys.readouterr().out)
    assert set(GAIT_KEYS) <= set(result)
    assert result['direction'] == 'ccw' and result['yaw_rate_deg_s'] > 0 and result['turn_radius_mm'] > 0


def test_gait_grid_prints_csv_rows(capsys):
    assert gait_cli.main(['--grid', '--vpp', '350,500', '--bias=-100:100:100', '--substrate', 'paper,metal',
                          '--seconds', '0.2', '--waveform', 'sine']) == 0
    rows = list(csv.DictReader(io.StringIO(capsys.readouterr().out)))
    assert len(rows) == 2 * 2 * 3
    assert {r['direction'] for r in rows if float(r['bias_v']) == 0.0} <= {'straight', 'stuck'}


def test_gait_command_refuses_bad_input(capsys):
    assert gait_cli.main(['--robot', 'no_such_robot', '--seconds', '0.2']) == 2
    with pytest.raises(SystemExit):
        gait_cli.main(['--vpp', '200,300'])


@pytest.mark.parametrize('args,words', [
    (['--vpp', '900'], '--vpp 900 is outside the model range [0, 800]'),
    (['--vpp', 'nan'], '--vpp nan is outside'),
    (['--freq', '0'], '--freq 0 is outside the model range (0, 1000]'),
    (['--bias=-500'], '--bias -500 is outside'),
    (['--seconds', '1e9'], '--seconds 1e+09 must be in (0, 600]'),
    (['--seconds', '1', '--transient', '2'], '--transient 2 must be in [0, --seconds)'),
    (['--grid', '--vpp', '0:800:0.0001'], 'has 8000001 values, more than 10000'),
], ids=lambda value: ' '.join(value) if isinstance(value, list) else '')
def test_out_of_range_gait_arguments_are_refused_with_a_message(capsys, args, words):
    # Issue 14: `gait --vpp 900` was accepted silently.
    with pytest.raises(SystemExit) as exit_status:
        gait_cli.main(args)
    assert exit_status.value.code == 2 and words in capsys.readouterr().err


@pytest.mark.parametrize('tool,args,words', [
    ('calibrate', ['--out', 'unused.yaml', '--vpp', '100:900:100'], '--vpp 900 is outside'),
    ('calibrate', ['--out', 'unused.yaml', '--jobs', '0'], '--jobs 0 must be at least 1'),
    ('fit_model', ['--targets', 'config/targets/table_s4.yaml', '--jobs', '0'], '--jobs 0 must be 1..1000'),
    ('follow_path', ['follow_path', 'straight', '--timeout', 'nan'], '--timeout nan must be in (0, 86400] s'),
])
def test_out_of_range_calibrate_fit_and_follow_arguments_are_refused_with_a_message(capsys, tool, args, words):
    from robot_control import calibrate, follow_path
    from robot_sim import fit_model

    try:
        code = {'calibrate': calibrate, 'fit_model': fit_model, 'follow_path': follow_path}[tool].main(args)
    except SystemExit as exit_status:
        code = exit_status.code
    assert code == 2 and words in capsys.readouterr().err


def test_trends_at_a_few_points():
    """Straight at bias 0, left for negative bias, right for positive; faster with more Vpp; the yaw rate grows
    with |bias|."""
    points = [(500, 0), (500, -150), (500, 150), (200, 0), (500, -50), (500, -250)]
    gaits = measure_grid('tethered', 'paper', [p[0] for p in points], 160.0, [p[1] for p in points],
                         seconds=1.0)
    by = dict(zip(points, gaits))
    assert by[(500, 0)]['direction'] == 'straight'
    assert by[(500, -150)]['direction'] == 'ccw' and by[(500, -150)]['yaw_rate_deg_s'] > 0
    assert by[(500, 150)]['direction'] == 'cw' and by[(500, 150)]['yaw_rate_deg_s'] < 0
    assert by[(500, 0)]['speed_mm_s'] > by[(200, 0)]['speed_mm_s']
    assert by[(500, -250)]['yaw_rate_deg_s'] > by[(500, -50)]['yaw_rate_deg_s'] > 0


TABLE_S4 = {'paper': (139.0, 28.0), 'polymer': (109.0, 21.0), 'metal': (108.0, 14.0)}
TABLE_S4_BIASES = [-25.0, -50.0, -75.0, -100.0, -150.0, -200.0, -250.0]


@pytest.fixture(scope='module')
def table_s4_grid():
    """500 Vpp, 160 Hz square over the fit's bias grid on the three substrates, 2 s runs (as `gait` measures)."""
    substrates = [name for name in TABLE_S4 for _ in TABLE_S4_BIASES]
    gaits = measure_grid('tethered', substrates, 500.0, 160.0, TABLE_S4_BIASES * len(TABLE_S4), seconds=2.0)
    return {name: gaits[i * len(TABLE_S4_BIASES):(i + 1) * len(TABLE_S4_BIASES)] for i, name in enumerate(TABLE_S4)}


@pytest.mark.parametrize('substrate', list(TABLE_S4))
def test_table_s4_speed_and_radius_within_30_percent_at_the_best_bias(table_s4_grid, substrate):
    best = max(table_s4_grid[substrate], key=lambda g: g['rel_centripetal_bl_s2'])
    speed, radius = TABLE_S4[substrate]
    assert best['direction'] == 'ccw'
    assert best['speed_mm_s'] == pytest.approx(speed, rel=0.3)
    assert best['turn_radius_mm'] == pytest.approx(radius, rel=0.3)


@pytest.mark.parametrize('substrate', list(TABLE_S4))
def test_vertical_motion_stays_within_the_fit_limits(table_s4_grid, substrate):
    """The fit's bounds (config/targets/table_s4.yaml): feet rise <= 0.5 mm, arch swings <= 2 mm (Fig. S1F)."""
    assert max(g['hop_height_mm'] for g in table_s4_grid[substrate]) <= 0.5
    assert max(g['arch_stroke_mm'] for g in table_s4_grid[substrate]) <= 2.0


@pytest.mark.parametrize('substrate', list(TABLE_S4))
def test_radius_shrinks_and_speed_falls_as_bias_grows_at_500_vpp(table_s4_grid, substrate):
    gaits = table_s4_grid[substrate]
    radii = [g['turn_radius_mm'] for g in gaits]
    speeds = [g['speed_mm_s'] for g in gaits]
    assert all(later < earlier for earlier, later in zip(radii, radii[1:])), radii
    assert speeds[-1] < speeds[0], speeds


@pytest.mark.parametrize('substrate', list(TABLE_S4))
def test_centripetal_acceleration_peaks_at_a_moderate_bias(table_s4_grid, substrate):
    rates = [g['rel_centripetal_bl_s2'] for g in table_s4_grid[substrate]]
    assert 0 < rates.index(max(rates)) < len(rates) - 1, rates


def test_gait_is_periodic_not_chaotic():
    """Bounded hops give a steady gait: a 2 s and a 4 s run measure the same speed and radius (within 3 %)."""
    short, long = (measure_gait('tethered', 'metal', 500, 160, -150, seconds=s) for s in (2.0, 4.0))
    assert long['speed_mm_s'] == pytest.approx(short['speed_mm_s'], rel=0.03)
    assert long['turn_radius_mm'] == pytest.approx(short['turn_radius_mm'], rel=0.03)


def test_measure_gait_matches_measure_grid():
    one = measure_gait('tethered', 'metal', 500, 160, -100, seconds=0.3)
    grid = measure_grid(['tethered'], ['metal'], [500], [160], [-100], seconds=0.3)[0]
    assert one == grid


def test_fit_model_writes_presets_that_load(tmp_path):
    targets = {'drive': {'vpp': 500.0, 'freq_hz': 160.0, 'waveform': 'square'}, 'bias_grid_v': [-100.0, -200.0],
               'seconds': 0.3, 'substrates': {'paper': {'speed_mm_s': 139.0, 'turn_radius_mm': 28.0}},
               'parameters': {'damping_ratio': [0.1, 0.3]},
               'substrate_parameters': {'paper': {'static_friction': [0.2, 0.4]}}}
    path = tmp_path / 'targets.yaml'
    path.write_text(yaml.safe_dump(targets))
    assert fit_model.main(['--targets', str(path), '--robot', 'tethered', '--output-dir', str(tmp_path),
                           '--popsize', '2', '--maxiter', '1']) == 0
    robot = load_robot(str(tmp_path / 'robots' / 'tethered_fitted.yaml'))
    substrate = load_substrate(str(tmp_path / 'substrates' / 'paper_fitted.yaml'))
    assert 0.1 <= robot.damping_ratio <= 0.3 and 0.2 <= substrate.static_friction <= 0.4
    base = load_substrate('paper')
    assert substrate.dynamic_friction / substrate.static_friction == pytest.approx(
        base.dynamic_friction / base.static_friction)


def test_fit_cost_penalises_hops_and_trend_violations():
    assert fit_model._rises([3.0, 2.0, 1.0]) == 0.0
    assert fit_model._rises([1.0, math.e, 2.0]) == pytest.approx(1.0)
    assert fit_model._rises([math.inf, 50.0, math.inf]) == 1.0  # a turn that goes straight again
    targets = {'drive': {'vpp': 500.0, 'freq_hz': 160.0}, 'bias_grid_v': [0.0, -100.0],
               'substrates': {'paper': {'speed_mm_s': 139.0, 'turn_radius_mm': 28.0}},
               'parameters': {'damping_ratio': [0.1, 0.3]}, 'limits': {'hop_height_mm': 0.5}}
    objective = fit_model.Objective(load_robot('tethered'), targets)
    entry = {'wrong_turns': 0, 'best_at_edge': False, 'speed_error': 0.0, 'radius_error': 0.0,
             'hop_height_mm': 0.5, 'arch_stroke_mm': 5.0, 'speed_rises': 0.0, 'radius_rises': 0.0}
    assert objective.cost_of({'paper': entry}) == 0.0  # at the hop limit; no stroke limit given
    higher = dict(entry, hop_height_mm=0.5 * math.e, speed_rises=0.25)
    assert objective.cost_of({'paper': higher}) == pytest.approx(fit_model.LIMIT_COST + fit_model.TREND_COST * 0.25)


def test_bias_sign_mirrors_the_gait():
    """Negative bias turns left as positive turns right, at the same speed and radius: the integrator keeps the
    left/right symmetry to the last bit (test_sim_dynamics), so the gaits mirror exactly."""
    substrates = [name for name in TABLE_S4 for _ in range(4)]
    biases = [-150.0, 150.0, -50.0, 50.0] * len(TABLE_S4)
    gaits = measure_grid('tethered', substrates, 500.0, 160.0, biases, seconds=2.0)
    for left, right in zip(gaits[::2], gaits[1::2]):
        assert (left['direction'], right['direction']) == ('ccw', 'cw')
        assert right['speed_mm_s'] == left['speed_mm_s']
        assert right['turn_radius_mm'] == left['turn_radius_mm']
        assert -right['yaw_rate_deg_s'] == left['yaw_rate_deg_s']


def test_square_drive_is_faster_than_sine():
    """Fig. S11: the experiments' square wave (measured) drives the robot faster than the simulations' sine of
    the same Vpp: straight (bias 0) on every ground and at each ground's Table S4 point (the fitted presets'
    best-a_r bias). docs/model.md reports the ratios, and where at larger |bias| the sine's wider turn is faster."""
    points = [('paper', 0.0), ('polymer', 0.0), ('metal', 0.0), ('paper', -75.0), ('polymer', -100.0),
              ('metal', -150.0)]
    square, sine = (measure_grid('tethered', [p[0] for p in points], 500.0, 160.0, [p[1] for p in points], waveform,
                                 seconds=2.0) for waveform in ('square', 'sine'))
    for point, fast, slow in zip(points, square, sine):
        assert fast['speed_mm_s'] > slow['speed_mm_s'], (point, fast['speed_mm_s'], slow['speed_mm_s'])


def _resonance_sweep(robot, resonance):
    frequencies = resonance * np.array([0.6, 0.75, 0.9, 1.0, 1.1, 1.25, 1.5])
    gaits = measure_grid(robot, 'paper', 500.0, frequencies, 0.0, seconds=1.0)
    return frequencies, [g['speed_mm_s'] for g in gaits]


@pytest.mark.parametrize('name', ['tethered', 'untethered', 'gas_sensing'])
def test_speed_peaks_near_the_resonance(name):
    """Speed against drive frequency (bias 0, 500 Vpp square, paper) peaks within 15 % of the preset's loaded
    resonance (Table S2: the robots are driven at resonance; the untethered one with its 1.66 g payload)."""
    robot = load_robot(name)
    frequencies, speeds = _resonance_sweep(robot, robot.loaded_resonance_hz)
    peak = frequencies[int(np.argmax(speeds))]
    assert peak == pytest.approx(robot.loaded_resonance_hz, rel=0.15), dict(zip(frequencies.round(), speeds))


UNTETHERED_S15B = {0.0: 3.4, 1.66e-3: 1.2, 2.5e-3: 0.4}  # payload [kg] -> straight speed [BL/s] (Section 8)
UNTETHERED_PAYLOADS = [0.0, 0.5e-3, 1.0e-3, 1.66e-3, 2.0e-3, 2.5e-3]


@pytest.fixture(scope='module')
def untethered_payload_sweep():
    """The untethered robot at the board's 500 Vpp, 410 Hz square, bias 0, on paper, carrying 0-2.5 g."""
    robots = [dataclasses.replace(load_robot('untethered'), payload_mass_kg=m) for m in UNTETHERED_PAYLOADS]
    return robots, measure_grid(robots, 'paper', 500.0, 410.0, [0.0] * len(robots), seconds=2.0)


def test_untethered_speed_against_payload_matches_fig_s15b(untethered_payload_sweep):
    """Fig. S15B within +-30 %, the speed falling with the payload, the loaded resonance inside 380-420 Hz."""
    robots, gaits = untethered_payload_sweep
    for robot, gait in zip(robots, gaits):
        assert gait['direction'] == 'straight'
        assert 380.0 <= robot.loaded_resonance_hz <= 420.0
        if robot.payload_mass_kg in UNTETHERED_S15B:
            assert gait['speed_bl_s'] == pytest.approx(UNTETHERED_S15B[robot.payload_mass_kg], rel=0.3)
    speeds = [g['speed_bl_s'] for g in gaits]
    assert all(later < earlier for earlier, later in zip(speeds, speeds[1:])), speeds
    assert max(g['hop_height_mm'] for g in gaits) <= 0.5 and max(g['arch_stroke_mm'] for g in gaits) <= 2.0


def test_untethered_gaits_are_periodic_and_converged_in_the_step(untethered_payload_sweep):
    """Every payload point of Fig. S15B's sweep is one periodic gait: the drive force changed by 1e-9 (relative)
    keeps its speed within 1 % (the preset fitted without perturbation_check moved by 1-95 %: chaos), and a
    quarter of the shipped step within 3 % (docs/model.md "The hopping robot: chaos")."""
    robots, gaits = untethered_payload_sweep
    perturbed = [dataclasses.replace(r, actuator_coefficient_n_per_v=r.actuator_coefficient_n_per_v * (1 + 1e-9))
                 for r in robots]
    changed = measure_grid(perturbed, 'paper', 500.0, 410.0, [0.0] * len(robots), seconds=2.0)
    fine = measure_grid(robots, 'paper', 500.0, 410.0, [0.0] * len(robots), seconds=2.0, dt=2.5e-6)
    for robot, gait, other, reference in zip(robots, gaits, changed, fine):
        assert other['speed_bl_s'] == pytest.approx(gait['speed_bl_s'], rel=0.01), robot.payload_mass_kg
        assert gait['speed_bl_s'] == pytest.approx(reference['speed_bl_s'], rel=0.03), robot.payload_mass_kg


def test_gas_sensing_robot_walks_and_turns_at_its_resonance():
    """Table S2 sample #8 at 500 Vpp, 111 Hz on paper: straight at bias 0, left for negative bias, right for
    positive, slower than the bare tethered robot at its own resonance."""
    gaits = measure_grid('gas_sensing', 'paper', 500.0, 111.0, [0.0, -150.0, 150.0], seconds=2.0)
    assert [g['direction'] for g in gaits] == ['straight', 'ccw', 'cw']
    bare = measure_gait('tethered', 'paper', 500.0, 160.0, 0.0, seconds=2.0)
    assert 0.0 < gaits[0]['speed_mm_s'] < bare['speed_mm_s']


@pytest.mark.parametrize('name', ['sample5', 'sample6', 'sample7'])
def test_structure_samples_turn_through_gait(name):
    """Table S2 samples #5-#7 (footpad positions) at their resonance: negative bias turns left."""
    robot = load_robot(name)
    gait = measure_gait(name, 'paper', 500.0, robot.resonance_hz, -100.0, seconds=2.0)
    assert gait['direction'] == 'ccw' and gait['rel_centripetal_bl_s2'] > 0.0


def test_fit_model_fits_speeds_against_payload(tmp_path):
    """A payload targets file (config/targets/untethered_s15.yaml's form) runs and reports every payload point."""
    targets = {'drive': {'vpp': 500.0, 'freq_hz': 410.0, 'waveform': 'square'}, 'payload_substrate': 'paper',
               'payloads': [{'payload_mass_kg': 0.0, 'speed_bl_s': 3.4},
                            {'payload_mass_kg': 2.5e-3, 'speed_bl_s': 0.4}],
               'monotone_payloads_kg': [1e-3], 'resonance_range_hz': [380.0, 420.0], 'seconds': 0.3,
               'parameters': {'damping_ratio': [0.05, 0.3]}}
    path = tmp_path / 'targets.yaml'
    path.write_text(yaml.safe_dump(targets))
    assert fit_model.main(['--targets', str(path), '--robot', 'untethered', '--output-dir', str(tmp_path),
                           '--popsize', '1', '--maxiter', '1']) == 0
    robot = load_robot(str(tmp_path / 'robots' / 'untethered_fitted.yaml'))
    assert 0.05 <= robot.damping_ratio <= 0.3
    objective = fit_model.Objective(robot, fit_model.load_targets(path))
    report = objective.residuals(objective.simulate([[]])[0], robot)
    masses = [p['payload_mass_kg'] for p in report[fit_model.PAYLOADS]['points']]
    assert masses == [0.0, 1e-3, 2.5e-3]
    assert all('speed_error' in p for p in report[fit_model.PAYLOADS]['points'] if p['payload_mass_kg'] != 1e-3)
    # step_check: every payload point again at the finer step, the same gait as measure_params gives there.
    checked = fit_model.Objective(robot, dict(fit_model.load_targets(path), step_check={'dt_s': 5e-6}))
    check = checked.residuals(checked.simulate([[]])[0], robot)[fit_model.STEP_CHECK]
    fine = measure_grid([dataclasses.replace(robot, payload_mass_kg=m) for m in masses], 'paper', 500.0, 410.0,
                        [0.0] * 3, seconds=0.3, dt=5e-6)
    assert check['fine_speed_bl_s'] == [g['speed_bl_s'] for g in fine]
    shipped = [p['speed_bl_s'] for p in report[fit_model.PAYLOADS]['points']]
    assert check['step_error'] == pytest.approx([s / g['speed_bl_s'] - 1.0 for s, g in zip(shipped, fine)])
    assert checked.cost_of({fit_model.STEP_CHECK: {'step_error': [math.e - 1.0, 0.0]}}) == pytest.approx(
        fit_model.LIMIT_COST)
    # perturbation_check: every payload point again with the drive force changed by 1 and 2 times `relative`.
    perturbed = fit_model.Objective(robot, dict(fit_model.load_targets(path),
                                                perturbation_check={'relative': 1e-3, 'copies': 2}))
    check = perturbed.residuals(perturbed.simulate([[]])[0], robot)[fit_model.PERTURBATION_CHECK]
    changed = measure_grid([dataclasses.replace(robot, payload_mass_kg=m, actuator_coefficient_n_per_v=(
        robot.actuator_coefficient_n_per_v * (1.0 + k * 1e-3))) for m in masses for k in (1, 2)],
                           'paper', 500.0, 410.0, [0.0] * 6, seconds=0.3)
    assert check['perturbed_speed_bl_s'] == [[g['speed_bl_s'] for g in changed[i:i + 2]] for i in (0, 2, 4)]
    assert check['perturbation_error'][2] == pytest.approx([g['speed_bl_s'] / shipped[2] - 1.0 for g in changed[4:]])
    assert perturbed.cost_of({fit_model.PERTURBATION_CHECK: {'perturbation_error': [[math.e - 1.0, 0.0]]}}) == (
        pytest.approx(fit_model.LIMIT_COST))
    # frequency_band: the measured payload points (0 and 2.5 g) again at each band frequency.
    banded = fit_model.Objective(robot, dict(fit_model.load_targets(path),
                                             frequency_band={'freqs_hz': [400.0, 420.0], 'factor': 1.3}))
    band = banded.residuals(banded.simulate([[]])[0], robot)[fit_model.FREQUENCY_BAND]
    off = measure_grid([dataclasses.replace(robot, payload_mass_kg=m) for m in (0.0, 0.0, 2.5e-3, 2.5e-3)], 'paper',
                       500.0, [400.0, 420.0] * 2, [0.0] * 4, seconds=0.3)
    assert band['speed_ratio'][0] == pytest.approx([g['speed_bl_s'] / shipped[0] for g in off[:2]])
    assert band['speed_ratio'][1] == pytest.approx([g['speed_bl_s'] / shipped[2] for g in off[2:]])
    assert banded.cost_of({fit_model.FREQUENCY_BAND: {'factor': math.e, 'speed_ratio': [[math.e ** 2, 1.0]]}}) == (
        pytest.approx(fit_model.LIMIT_COST))


def test_fit_cost_asks_the_square_drive_to_be_faster_than_the_sine_straight_and_at_the_best_bias(tmp_path):
    """square_faster_than_sine: only bias 0 and the best-a_r bias count, and only where the sine is faster."""
    targets = fit_model.load_targets('config/targets/table_s4.yaml')
    objective = fit_model.Objective(load_robot('tethered'), targets)
    entry = {'paper': {'bias_v': [0.0, -75.0, -150.0], 'ratio': [1.2, 1.0 / math.e, 1.0 / math.e],
                       'checked': [True, True, False]}}
    assert objective.cost_of({fit_model.SINE_CHECK: entry}) == pytest.approx(fit_model.TREND_COST)
    squares = [{'bias_v': b, 'direction': 'ccw' if b else 'straight', 'speed_mm_s': 100.0,
                'rel_centripetal_bl_s2': a} for b, a in ((0.0, 0.0), (-75.0, 20.0), (-150.0, 10.0))]
    sines = [dict(g, speed_mm_s=s) for g, s in zip(squares, (80.0, 110.0, 150.0))]
    report = objective.sine_residuals({'paper': squares}, {'paper': sines})['paper']
    assert report['checked'] == [True, True, False] and report['ratio'][1] == pytest.approx(100.0 / 110.0)
    path = tmp_path / 'targets.yaml'
    path.write_text(yaml.safe_dump(dict(targets, square_faster_than_sine={'biases_v': [-60.0]})))
    with pytest.raises(ValueError, match='biases of bias_grid_v'):
        fit_model.load_targets(path)


@pytest.mark.parametrize('key, value, words', [
    ('step_check', {'dt_s': 1e-5}, 'finer than the shipped step'),
    ('step_check', {'dt_s': 1e-9}, 'step_check.dt_s must be in'),
    ('perturbation_check', {'relative': 0.0, 'copies': 2}, 'perturbation_check: relative in'),
    ('perturbation_check', {'relative': 0.01, 'copies': 2}, 'perturbation_check: relative in'),
    ('perturbation_check', {'relative': 1e-9, 'copies': 0}, 'perturbation_check: relative in'),
    ('perturbation_check', {'relative': 1e-9, 'copies': 9}, 'perturbation_check: relative in'),
    ('frequency_band', {'freqs_hz': [], 'factor': 1.3}, 'frequency_band: 1..8 freqs_hz'),
    ('frequency_band', {'freqs_hz': [400.0], 'factor': 1.0}, 'frequency_band: 1..8 freqs_hz'),
    ('frequency_band', {'freqs_hz': [1e6], 'factor': 1.3}, 'frequency_band: 1..8 freqs_hz')])
def test_a_payload_check_that_cannot_check_is_refused(tmp_path, key, value, words):
    """A step_check not finer than the shipped step, a perturbation that is none or no longer small, a frequency
    band that is empty, outside the model's range or without slack: refused before any fit runs."""
    targets = {'drive': {'vpp': 500.0, 'freq_hz': 410.0}, 'payload_substrate': 'paper',
               'payloads': [{'payload_mass_kg': 0.0, 'speed_bl_s': 3.4}], key: value,
               'parameters': {'damping_ratio': [0.05, 0.3]}}
    path = tmp_path / 'targets.yaml'
    path.write_text(yaml.safe_dump(targets))
    with pytest.raises(ValueError, match=words):
        fit_model.load_targets(path)


def test_payload_costs_penalise_a_resonance_outside_the_range_and_a_peak_off_resonance():
    targets = {'drive': {'vpp': 500.0, 'freq_hz': 410.0}, 'payload_substrate': 'paper',
               'payloads': [{'payload_mass_kg': 0.0, 'speed_bl_s': 3.4}], 'resonance_range_hz': [380.0, 420.0],
               'parameters': {'damping_ratio': [0.05, 0.3]}}
    objective = fit_model.Objective(load_robot('untethered'), targets)
    entry = {'points': [{'payload_mass_kg': 0.0, 'speed_bl_s': 3.4, 'speed_error': 0.0}], 'wrong_turns': 0,
             'hop_height_mm': 0.0, 'arch_stroke_mm': 0.0, 'speed_rises': 0.0, 'resonance_hz': [380.0, 420.0]}
    assert objective.payload_cost(entry, {}) == 0.0
    low = dict(entry, resonance_hz=[380.0 / math.e, 420.0])
    assert objective.payload_cost(low, {}) == pytest.approx(fit_model.LIMIT_COST)
    peak = {'ratios': [1.0, 0.75, 1.25], 'speed_mm_s': [20.0, 20.0 * math.e, 10.0], 'above_resonance': 1.0}
    assert objective.cost_of({fit_model.FREQUENCY_PEAK: peak}) == pytest.approx(fit_model.TREND_COST)


def test_frequency_peak_targets_are_checked(tmp_path):
    targets = {'drive': {'vpp': 500.0, 'freq_hz': 410.0}, 'payload_substrate': 'paper',
               'payloads': [{'payload_mass_kg': 0.0, 'speed_bl_s': 3.4}], 'parameters': {'damping_ratio': [0.05, 0.3]},
               'frequency_peak': {'payload_mass_kg': 1.66e-3, 'ratios': [1.0]}}
    path = tmp_path / 'targets.yaml'
    path.write_text(yaml.safe_dump(targets))
    with pytest.raises(ValueError, match='frequency_peak'):
        fit_model.load_targets(path)
