"""The turning-radius lookup on synthetic tables: fit (monotone, robust, residuals), inversion, envelope."""
import math
import re
import sys

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from robot_control.calibration_table import CalibrationTable, TableError, TablePoint, load_table
from robot_control.lookup import TurnLookup, lookup_from_table
from robot_control.lookup_fit import fit_lookup, grid_fit_options

VPP = np.arange(100.0, 501.0, 25.0)
BIAS = np.arange(-250.0, 251.0, 25.0)
MIN_SPEED = 0.0006


def true_curvature(vpp, bias):
    """A Section-6-like robot: negative bias turns left, harder with |bias|, saturating; more Vpp turns more."""
    return -40.0 * np.tanh(bias / 120.0) * (0.5 + vpp / 1000.0)


def true_speed(vpp, bias):
    """Faster with Vpp, slower with |bias| (the pads' adhesion brakes the stride)."""
    return 0.1 * (vpp / 500.0) * (1.0 - 0.4 * (bias / 250.0) ** 2)


def synthetic_table(noise=0.0, outlier_every=0, seed=0) -> CalibrationTable:
    rng = np.random.default_rng(seed)
    vpp, bias = (a.ravel() for a in np.meshgrid(VPP, BIAS, indexing='ij'))
    curvature = true_curvature(vpp, bias) + rng.normal(0.0, noise, len(vpp))
    speed = true_speed(vpp, bias) * (1.0 + rng.normal(0.0, noise / 40.0, len(vpp)))
    if outlier_every:
        curvature[::outlier_every] += 15.0  # chaotic gaits: single measurements far off
    points = [TablePoint(v, b, s, k, 'ccw' if k > 0 else 'cw', 'synthetic')
              for v, b, s, k in zip(vpp, bias, speed, curvature)]
    return CalibrationTable('synthetic', 'paper', 160.0, 'square', MIN_SPEED, tuple(points)).refit()


@pytest.fixture(scope='module')
def noisy():
    return synthetic_table(noise=1.0, outlier_every=17)


@pytest.fixture(scope='module')
def lookup(noisy):
    return lookup_from_table(noisy)


def test_fit_is_monotone_in_bias_and_robust_to_scatter_and_outliers(noisy):
    fit = noisy.fit
    dense_vpp, dense_bias = np.linspace(100, 500, 41), np.linspace(-250, 250, 301)
    curvature = fit.curvature.grid(dense_vpp, dense_bias)
    assert np.all(np.diff(curvature, axis=1) <= 1e-9), 'curvature must not increase with bias'
    # |R| falls as |bias| grows on both sides of straight (which the noisy fit puts within a few volts of 0).
    assert np.all(np.diff(np.abs(curvature[:, dense_bias >= 10]), axis=1) >= -1e-9)
    assert np.all(np.diff(np.abs(curvature[:, dense_bias <= -10]), axis=1) <= 1e-9)
    vpp, bias, _, _ = noisy.arrays()
    error = fit.curvature(vpp, bias) - true_curvature(vpp, bias)
    # Noise sigma 1/m plus 15/m outliers on 6 % of the points: the robust fit stays far closer to the truth.
    assert np.sqrt(np.mean(error ** 2)) < 0.5
    # Residuals are kept, one per point, and show the outliers.
    assert len(fit.curvature_residuals) == len(noisy.points)
    assert np.median(fit.curvature_residuals[::17]) > 10.0


def test_non_monotone_data_still_give_a_monotone_fit():
    """Scatter that reverses the trend locally cannot make the lookup ambiguous."""
    vpp, bias = (a.ravel() for a in np.meshgrid(VPP, BIAS, indexing='ij'))
    curvature = true_curvature(vpp, bias) + 8.0 * np.sin(bias / 20.0)
    fit = fit_lookup(vpp, bias, true_speed(vpp, bias), curvature)
    assert np.all(np.diff(fit.curvature.grid(VPP, np.linspace(-250, 250, 301)), axis=1) <= 1e-9)


def test_stuck_points_feed_the_speed_fit_only():
    vpp, bias = (a.ravel() for a in np.meshgrid(VPP, BIAS, indexing='ij'))
    speed = true_speed(vpp, bias)
    curvature = true_curvature(vpp, bias)
    stuck = vpp < 150
    speed[stuck], curvature[stuck] = 0.0, np.nan
    fit = fit_lookup(vpp, bias, speed, curvature)
    assert np.all(np.isnan(fit.curvature_residuals[stuck])) and np.all(np.isfinite(fit.curvature_residuals[~stuck]))
    lookup = TurnLookup(fit, MIN_SPEED)
    drive = lookup.command(0.03, 0.0)
    assert drive.vpp > 140.0, 'the lookup must not command a drive the table says leaves the robot stuck'


@pytest.mark.parametrize('omega', [2.0, -2.0, 0.5, -1.0, 0.0])
def test_inversion_meets_the_radius_and_the_speed(lookup, omega):
    v = 0.06
    drive = lookup.command(v, omega)
    assert drive.enable and drive.notes == ()
    assert drive.bias_v == pytest.approx(0.0, abs=1.0) if omega == 0 else (drive.bias_v < 0) == (omega > 0)
    # What the true robot does at the chosen drive: the curvature within 3 % or 0.6 1/m (the fit's own error
    # on this noisy table is 0.34 1/m RMS), the speed within 3 %.
    assert true_curvature(drive.vpp, drive.bias_v) == pytest.approx(omega / v, rel=0.03, abs=0.6)
    assert true_speed(drive.vpp, drive.bias_v) == pytest.approx(v, rel=0.03)


def test_positive_yaw_rate_turns_left_with_negative_bias(lookup):
    left, right = lookup.command(0.06, 2.0), lookup.command(0.06, -2.0)
    assert left.bias_v < 0 < right.bias_v
    assert left.yaw_rate_rad_s == pytest.approx(2.0) and right.yaw_rate_rad_s == pytest.approx(-2.0)


def test_envelope_minimum_radius_and_speed_range(lookup):
    # The truth's tightest turn: |kappa| max at |bias| 250, Vpp 500 = 40 tanh(250/120) = 38.8 1/m (R 25.8 mm).
    assert lookup.min_radius_left_m == pytest.approx(1 / 38.8, rel=0.05)
    assert lookup.min_radius_right_m == pytest.approx(1 / 38.8, rel=0.05)
    slowest, fastest = lookup.speed_range(0.0)
    assert fastest == pytest.approx(0.1, rel=0.03) and slowest < 0.03
    assert lookup.speed_range(60.0) is None  # R 17 mm: outside the envelope


def test_too_tight_a_turn_is_saturated_to_the_minimum_radius_and_reported(lookup):
    drive = lookup.command(0.05, 0.05 * 100.0)  # R 10 mm
    assert drive.enable
    assert drive.curvature_1_m == pytest.approx(1 / lookup.min_radius_left_m, rel=1e-3)
    assert any('tighter than the minimum' in note for note in drive.notes), drive.notes


def test_too_fast_is_saturated_to_the_top_speed_at_that_radius_and_reported(lookup):
    drive = lookup.command(0.5, 0.0)
    assert drive.enable and drive.speed_m_s == pytest.approx(lookup.speed_range(0.0)[1])
    assert drive.bias_v == pytest.approx(0.0, abs=1.0)
    assert any('above the maximum' in note for note in drive.notes), drive.notes


@pytest.mark.parametrize('v,omega,words', [
    (0.0, 0.0, None),
    (0.0, 1.5, 'pure rotation is impossible'),
    (-0.02, 0.0, 'backward motion is impossible'),
    (math.nan, 0.0, 'non-finite'),
    (0.05, math.inf, 'non-finite'),
])
def test_stop_requests_and_impossible_ones(lookup, v, omega, words):
    drive = lookup.command(v, omega)
    assert not drive.enable and drive.vpp == 0.0 and drive.bias_v == 0.0
    if words is None:
        assert drive.notes == ()
    else:
        assert any(words in note for note in drive.notes), drive.notes


def long_numbers(notes) -> list:
    """Numbers of more than 6 significant digits in notes (a log line should show rounded numbers)."""
    numbers = re.findall(r'[0-9][0-9.]*', ' '.join(notes))
    return [n for n in numbers if len(n.replace('.', '').lstrip('0')) > 6]


@pytest.mark.parametrize('v,omega', [(1e-320, 1e-10), (1e-300, -5.0), (1e-5, 0.0), (0.99 * MIN_SPEED, 0.0)])
def test_a_request_slower_than_the_slowest_gait_is_a_stop(lookup, v, omega):
    # Issue 15, finding 5: linear.x = 1e-320, angular.z = 1e-10 drove 436 Vpp at -250 V (omega / v = 1e310,
    # saturated to the tightest turn, and the speed saturated up to the slowest gait there).
    drive = lookup.command(v, omega)
    assert not drive.enable and drive.vpp == 0.0 and drive.bias_v == 0.0
    assert any('below the slowest gait' in note for note in drive.notes), drive.notes
    assert not long_numbers(drive.notes), drive.notes


@pytest.mark.parametrize('v', [0.5, 5.6e14, 1e300, sys.float_info.max])
@pytest.mark.parametrize('omega', [0.0, 1e-10, 2.0])
def test_any_faster_request_saturates_to_the_top_speed_at_its_radius(lookup, v, omega):
    # Issue 15, finding 5: linear.x >= ~5.6e14 got the minimum amplitude, with a 200-digit log line.
    drive = lookup.command(v, omega)
    top = lookup.speed_range(lookup.feasible_curvature(omega / v))[1]
    assert drive.enable and drive.speed_m_s == pytest.approx(top, rel=1e-9)
    assert drive.vpp == pytest.approx(500.0, abs=3.0), 'the synthetic robot is fastest at the top of the table'
    assert any('above the maximum' in note for note in drive.notes), drive.notes
    assert not long_numbers(drive.notes), drive.notes


@settings(max_examples=300, deadline=None)
@given(v=st.floats(allow_nan=False, allow_infinity=False), omega=st.floats(allow_nan=False, allow_infinity=False))
def test_every_finite_request_gives_a_drive_inside_the_envelope_or_a_stop(lookup, v, omega):
    drive = lookup.command(v, omega)
    assert not long_numbers(drive.notes), drive.notes
    if not drive.enable:
        assert drive.vpp == 0.0 and drive.bias_v == 0.0
        return
    assert v >= MIN_SPEED
    assert MIN_SPEED <= drive.speed_m_s <= lookup.max_speed_m_s
    assert VPP[0] <= drive.vpp <= VPP[-1] and BIAS[0] <= drive.bias_v <= BIAS[-1]
    assert math.isfinite(drive.yaw_rate_rad_s)


def test_unsupported_components_are_reported(lookup):
    drive = lookup.command(0.05, 0.0, {'linear.y': 0.01, 'angular.x': 0.0})
    assert drive.enable and len(drive.notes) == 1 and 'linear.y' in drive.notes[0]
    assert not lookup.command(0.05, 0.0, {'linear.z': math.nan}).enable


def test_table_file_round_trip_keeps_points_fit_and_residuals(noisy, lookup, tmp_path):
    path = tmp_path / 'table.yaml'
    noisy.save(path)
    loaded = load_table(path)
    assert [p.to_dict() for p in loaded.points] == [p.to_dict() for p in noisy.points]
    assert np.allclose(loaded.fit.curvature_residuals, noisy.fit.curvature_residuals, rtol=1e-3, atol=1e-3)
    again = lookup_from_table(loaded).command(0.06, 2.0)
    assert again.vpp == pytest.approx(lookup.command(0.06, 2.0).vpp, abs=1e-6)


@pytest.mark.parametrize('content,problem', [
    ('points: [1, 2', 'not valid YAML'),
    ('robot: x\n', 'not a calibration table'),
    ('format: footpad_robot/calibration_table/1\nrobot: x\n', "not a calibration table: missing key 'points'"),
])
def test_bad_table_files_name_the_file_and_the_problem(tmp_path, content, problem):
    path = tmp_path / 'bad.yaml'
    path.write_text(content)
    with pytest.raises(TableError, match=problem) as error:
        load_table(path)
    assert str(path) in str(error.value)
    with pytest.raises(TableError, match='cannot read the calibration table'):
        load_table(tmp_path / 'missing.yaml')


def test_a_sweep_is_fitted_at_its_grid_resolution_and_keeps_the_steps_of_a_staircase():
    """The sim's curvature is a staircase in bias (gait regimes); the smooth fit spreads a step over +-50 V."""
    vpp, bias = (a.ravel() for a in np.meshgrid([200.0, 300.0], np.arange(-120.0, 121.0, 10.0), indexing='ij'))
    curvature = -np.sign(bias) * np.select([np.abs(bias) >= 95, np.abs(bias) >= 45], [72.0, 22.0], 7.0) * (bias != 0)
    speed = true_speed(vpp, bias)
    smooth = fit_lookup(vpp, bias, speed, curvature)
    grid = fit_lookup(vpp, bias, speed, curvature, **grid_fit_options(vpp, bias))
    assert grid.curvature.coefficients.shape == (2, 25)
    assert np.all(np.diff(grid.curvature.grid([250.0], np.linspace(-120, 120, 241)), axis=1) <= 1e-9)
    at_the_step = np.abs(bias) == 80  # one grid point on the low side of the 22 -> 72 step
    assert np.max(np.abs(smooth.curvature_residuals[at_the_step])) > 5.0
    assert np.max(np.abs(grid.curvature_residuals[at_the_step])) < 2.0
