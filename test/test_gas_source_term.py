"""Source-term estimation (the Bayesian grid) and the adaptive survey on synthetic readings, without ROS."""
import math

import numpy as np
import pytest
import yaml

from conftest import REPO
from robot_control.source_term import NoiseModel, SourceTermGrid, area_positions, pipe_positions
from robot_control.survey_replay import SensorInTheWorld, StraightLegs, replay_survey
from robot_control.survey_strategy import AdaptiveOptions, SurveyModel, TravelModel, lattice_in_box, make_strategy
from robot_driver.gas.sensor_model import load_sensor_config
from robot_sim.plume import load_world

WORLD_DOC = yaml.safe_load((REPO / 'config' / 'worlds' / 'gas_leak.yaml').read_text())
WORLD = load_world(REPO / 'config' / 'worlds' / 'gas_leak.yaml')
SPOTS = np.array(yaml.safe_load((REPO / 'config' / 'routes' / 'gas_leak_grid.yaml').read_text())['spots'])
TRUE_XY = np.array(WORLD.sources[0].position_m[:2])
Q = WORLD.sources[0].emission_m3_per_s
SOURCE_Z, SENSOR_Z, FLOOR = 0.024, 0.003, 1.622
AREA = ((0.0, 0.2), (-0.05, 0.15))


def grid_estimator(noise=NoiseModel(0.05, 0.0, 10.0), prior='area'):
    positions = area_positions(AREA, 0.005) if prior == 'area' else pipe_positions(WORLD_DOC['pipe'], (0.1, 0.05), 0.004)
    return SourceTermGrid(WORLD, positions, SOURCE_Z, SENSOR_Z, FLOOR, noise)


def synthetic(spots, noise=0.0, seed=0):
    ppm = WORLD.concentration_ppm(spots[:, 0], spots[:, 1], SENSOR_Z)
    return np.maximum(ppm * np.exp(np.random.default_rng(seed).normal(0.0, noise, len(ppm))), FLOOR)


def test_exact_readings_put_the_posterior_on_the_source_and_its_emission():
    estimator = grid_estimator()
    for spot, ppm in zip(SPOTS, synthetic(SPOTS)):
        estimator.add_reading(spot, ppm, 60.0)
    summary = estimator.summary()
    assert np.hypot(*(np.array(summary.map_position_m) - TRUE_XY)) < 0.004  # the nearest grid point
    # Even exact readings leave some spread (12 % model error per spot; the source 36 mm outside the grid,
    # where its distance across the wind trades against the diffusivity), and the wall behind the source
    # makes it lopsided, so the mean sits a little off the most probable point.
    assert np.hypot(*(np.array(summary.position_m) - TRUE_XY)) < 0.006
    assert summary.std_m < 0.015 and summary.readings == 9
    assert summary.emission_m3_per_s == pytest.approx(Q, rel=0.25)
    assert summary.diffusivity_m2_per_s == pytest.approx(WORLD.flow.diffusivity_m2_per_s, rel=0.5)


def test_noisy_readings_the_truth_lies_within_the_posterior_spread():
    # 15 % log-normal noise, the noise model told so: the truth within 3 posterior spreads of the mean in
    # (nearly) every draw, and no reading ever makes the posterior NaN.
    noise = NoiseModel(math.log10(1.15), 0.0, 10.0)
    misses = 0
    for seed in range(8):
        estimator = grid_estimator(noise, prior='pipe')
        for spot, ppm in zip(SPOTS, synthetic(SPOTS, noise=0.14, seed=seed)):
            estimator.add_reading(spot, ppm, 60.0)
        summary = estimator.summary()
        assert math.isfinite(summary.std_m)
        misses += np.hypot(*(np.array(summary.position_m) - TRUE_XY)) > 3 * summary.std_m
    assert misses <= 1


def test_unusable_readings_change_nothing_and_floor_readings_only_bound_the_model():
    estimator = grid_estimator()
    before = estimator.log_posterior.copy()
    for bad in (math.nan, 0.0, -5.0):
        estimator.add_reading((0.1, 0.05), bad, 60.0)
    estimator.add_reading((math.nan, 0.05), 10.0, 60.0)
    np.testing.assert_array_equal(estimator.log_posterior, before)
    # Beside a real reading, a reading at the floor rules out sources right next to it (they would have to
    # be weak to leave it clean, too weak for the real reading), not the ones far away.
    estimator.add_reading(SPOTS[1], synthetic(SPOTS[1:2])[0], 60.0)
    estimator.add_reading((0.0, 0.15), FLOOR, 60.0)
    near = np.argmin(np.hypot(*(estimator.positions - (0.0, 0.15)).T))
    far = np.argmin(np.hypot(*(estimator.positions - TRUE_XY).T))
    assert estimator.log_posterior[near].max() < estimator.log_posterior[far].max() - 5


def test_a_reading_is_expected_to_shrink_the_spread_most_where_the_hypotheses_disagree():
    estimator = grid_estimator(NoiseModel(0.1, 0.0, 10.0))
    for spot, ppm in zip(SPOTS[:3], synthetic(SPOTS[:3])):
        estimator.add_reading(spot, ppm, 60.0)
    now = estimator.summary().std_m ** 2
    candidates = lattice_in_box(SPOTS, 0.025)
    after = estimator.expected_variance_after(candidates, 60.0, np.random.default_rng(0))
    assert np.all(after <= now * 1.05)  # in expectation a reading never adds uncertainty (Monte Carlo slack)
    assert after.min() < 0.8 * now


def test_pipe_prior_puts_every_hypothesis_on_the_pipe_side_facing_the_spots():
    positions = pipe_positions(WORLD_DOC['pipe'], SPOTS.mean(axis=0), 0.005)
    assert np.allclose(positions[:, 1], -0.036) and positions[:, 0].min() == -0.05 and positions[:, 0].max() == 0.25


def test_adaptive_survey_finds_the_closed_form_leak_and_stops_when_sure():
    config = load_sensor_config(REPO / 'config' / 'gas' / 'mics5524.yaml')
    model = SurveyModel(WORLD, SOURCE_Z, SENSOR_Z, config.law('ethanol').a)
    options = AdaptiveOptions(stop_std_m=0.015, max_spots=12, noise=NoiseModel(0.05, 0.3, 5.0))
    strategy = make_strategy('adaptive', SPOTS, model, 20.0, options, pipe=WORLD_DOC['pipe'])
    sensor = SensorInTheWorld(WORLD, config, 'ethanol', SENSOR_Z, 10.0, 2.0, seed=1)
    run = replay_survey(sensor, strategy, StraightLegs(TravelModel(0.04, 2.0), np.zeros((1, 2))), 20.0, config.t90_s)
    estimate = strategy.estimate(None, None)
    assert np.hypot(*(np.array(estimate.position_m) - TRUE_XY)) < 0.01
    assert 'known to' in run.stop_reason and len(run.spots) < 12
    candidates = {tuple(np.round(c, 6)) for c in lattice_in_box(SPOTS, 0.025)}
    assert all(tuple(np.round(s.reached_xy, 6)) in candidates for s in run.spots)


def test_unknown_strategy_or_prior_is_refused():
    model = SurveyModel(WORLD, SOURCE_Z, SENSOR_Z, FLOOR)
    with pytest.raises(ValueError, match='strategy'):
        make_strategy('spiral', SPOTS, model, 60.0)
    with pytest.raises(ValueError, match='prior'):
        make_strategy('adaptive', SPOTS, model, 60.0, AdaptiveOptions(prior='roof'))
    with pytest.raises(ValueError, match='pipe'):
        make_strategy('adaptive', SPOTS, model, 60.0, AdaptiveOptions(prior='pipe'), pipe=None)
