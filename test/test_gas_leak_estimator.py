"""The leak estimator on synthetic readings from the plume model, and the settled value of a dwell."""
import dataclasses
import math

import numpy as np
import pytest
import yaml

from conftest import REPO
from robot_control.leak_estimator import estimate_leak, settled_reading
from robot_sim.plume import load_world

WORLD = load_world(REPO / 'config' / 'worlds' / 'gas_leak.yaml')
ROUTE = yaml.safe_load((REPO / 'config' / 'routes' / 'gas_leak_grid.yaml').read_text())
SPOTS = np.array(ROUTE['spots'])
TRUE_XY = np.array(WORLD.sources[0].position_m[:2])
SOURCE_Z, SENSOR_Z, FLOOR = WORLD.sources[0].position_m[2], 0.003, 1.622


def readings(world=WORLD, noise=0.0, seed=0):
    ppm = world.concentration_ppm(SPOTS[:, 0], SPOTS[:, 1], SENSOR_Z)
    ppm = ppm * np.exp(np.random.default_rng(seed).normal(0.0, noise, len(ppm)))
    return np.maximum(ppm, FLOOR)


def estimate(values, world=WORLD, spots=SPOTS):
    return estimate_leak(spots, values, world, SOURCE_Z, SENSOR_Z, FLOOR)


def test_noise_free_readings_give_back_the_source_and_its_emission():
    result = estimate(readings())
    assert np.hypot(*(np.array(result.position_m) - TRUE_XY)) < 1e-3
    assert result.emission_m3_per_s == pytest.approx(WORLD.sources[0].emission_m3_per_s, rel=1e-3)
    assert result.spots_used == 9


@pytest.mark.parametrize('seed', range(5))
def test_readings_with_5_percent_noise_land_within_half_the_grid_spacing(seed):
    result = estimate(readings(noise=0.05, seed=seed))
    assert np.hypot(*(np.array(result.position_m) - TRUE_XY)) < ROUTE['spacing_m'] / 2


def test_the_position_spread_the_fit_reports_matches_its_errors():
    """Over noise draws, the reported spread is the size of the actual error (a calibrated uncertainty)."""
    results = [estimate(readings(noise=0.3, seed=seed)) for seed in range(20)]
    errors = np.array([np.hypot(*(np.array(r.position_m) - TRUE_XY)) for r in results])
    spreads = np.array([r.position_std_m for r in results])
    assert np.all(np.isfinite(spreads)) and np.all(spreads > 0)
    assert 0.5 < math.sqrt(np.mean(errors ** 2)) / np.mean(spreads) < 2.0, (errors, spreads)
    assert math.isnan(estimate(readings()[:3], spots=SPOTS[:3]).position_std_m)  # 3 spots, 3 unknowns: nothing left


@pytest.mark.parametrize('speed_factor,diffusivity_factor', [(0.5, 1.0), (1.5, 1.0), (1.0, 0.3), (1.0, 3.0)])
def test_fitting_the_diffusivity_absorbs_a_misjudged_fan_or_diffusivity(speed_factor, diffusivity_factor):
    flow = WORLD.flow
    believed = dataclasses.replace(WORLD, flow=dataclasses.replace(
        flow, velocity_m_per_s=tuple(v * speed_factor for v in flow.velocity_m_per_s),
        diffusivity_m2_per_s=flow.diffusivity_m2_per_s * diffusivity_factor))
    values = readings(noise=0.05, seed=1)
    fixed = estimate_leak(SPOTS, values, believed, SOURCE_Z, SENSOR_Z, FLOOR)
    fitted = estimate_leak(SPOTS, values, believed, SOURCE_Z, SENSOR_Z, FLOOR, fit_diffusivity=True)
    error = lambda result: np.hypot(*(np.array(result.position_m) - TRUE_XY))
    assert error(fitted) < ROUTE['spacing_m'] / 4 < error(fixed)
    # Only the ratio of speed to diffusivity shapes the plume, so that is what the fit recovers.
    assert fitted.diffusivity_m2_per_s / speed_factor == pytest.approx(flow.diffusivity_m2_per_s, rel=0.2)


def test_spots_at_the_sensor_floor_are_censored_not_fitted_as_readings():
    weak = dataclasses.replace(WORLD, sources=(dataclasses.replace(WORLD.sources[0], emission_m3_per_s=1.2e-9),))
    values = readings(weak)
    assert 0 < np.sum(values <= FLOOR) < 7
    result = estimate(values, weak)
    assert np.hypot(*(np.array(result.position_m) - TRUE_XY)) < ROUTE['spacing_m'] / 2


def test_spots_without_a_reading_are_left_out_and_too_few_are_refused():
    values = readings()
    values[[0, 4]] = math.nan
    assert estimate(values).spots_used == 7
    with pytest.raises(ValueError, match='at least 3'):
        estimate(np.array([10.0, 20.0, math.nan]), spots=SPOTS[:3])


def test_settled_reading_sees_through_the_first_order_lag():
    t90 = 8.0
    times = np.arange(0.0, 5.0, 0.1)
    values = 100.0 + (20.0 - 100.0) * 10 ** (-times / t90)  # first-order approach from 20 to 100 ppm
    result = settled_reading(times + 1000.0, values, t90)
    assert result.settled_ppm == pytest.approx(100.0, rel=1e-9)
    assert result.mean_ppm < 80.0 and result.count == 50


def test_settled_reading_of_nothing_or_one_reading():
    assert math.isnan(settled_reading([], [], 8.0).settled_ppm)
    assert settled_reading([1.0, 2.0], [5.0, math.nan], 8.0).settled_ppm == 5.0
