"""The filament plume world against its own limits: the closed form in a steady wind, mass conservation,
reproducibility, the pipe as an obstacle, and the intermittency it exists for."""
import dataclasses
import math

import numpy as np
import pytest

from conftest import REPO
from robot_sim.filament_plume import (Domain, FilamentPlume, FilamentSettings, FilamentWorldSpec, Meander, Pipe,
                                      check_spec)
from robot_sim.gas_world import load_world, load_world_doc, world_from_dict
from robot_sim.plume import Flow, PlumeWorld, Source

Q = 3e-8
SOURCE = Source((0.0, 0.0, 0.02), Q)
STEADY = FilamentSettings(release_rate_hz=20.0, initial_sigma_m=0.001, molecular_diffusivity_m2_per_s=1.2e-5,
                          relative_diffusivity_m2_per_s=8.8e-5, centre_diffusivity_m2_per_s=9.0e-4,
                          time_step_s=0.05, spinup_s=30.0)
WIDE = Domain((-0.4, 0.8), (-0.5, 0.5), 0.5)


def steady_spec(**changes):
    spec = FilamentWorldSpec((SOURCE,), (0.02, 0.0), Meander(), STEADY, WIDE, pipe=None, floor=True)
    return dataclasses.replace(spec, **changes)


def test_mean_of_realizations_in_a_steady_wind_is_the_closed_form_plume():
    # Filament growth and the centres' random walk together diffuse with D = 1e-3 m^2/s; without meander
    # the mean concentration is the advection-diffusion plume of robot_sim.plume with that D and the floor.
    spec = steady_spec()
    f = spec.filaments
    diffusivity = f.molecular_diffusivity_m2_per_s + f.relative_diffusivity_m2_per_s + f.centre_diffusivity_m2_per_s
    closed = PlumeWorld((SOURCE,), Flow((0.02, 0.0), diffusivity), floor=True)
    points = np.array([[0.03, 0.02, 0.003], [0.06, 0.0, 0.003], [0.05, 0.05, 0.01], [0.10, -0.03, 0.003],
                       [-0.02, 0.01, 0.02]])
    samples = []
    for seed in range(12):
        world = FilamentPlume(spec, seed=seed)
        samples += [world.concentration_ppm(*points.T, t) for t in np.arange(0.5, 40.0, 0.5)]
    samples = np.array(samples)
    mean = samples.mean(axis=0)
    expected = closed.concentration_ppm(*points.T)
    # The samples of one realization are correlated over a few seconds: the standard error counts one
    # independent sample per 2 s.
    standard_error = samples.std(axis=0) / math.sqrt(len(samples) / 4)
    assert np.all(np.abs(mean - expected) < np.maximum(3 * standard_error, 0.02 * expected)), (mean, expected)
    assert np.all(np.abs(mean / expected - 1) < 0.12), mean / expected


def test_vapour_is_conserved_released_equals_airborne_plus_removed_and_the_field_integrates_to_it():
    small = Domain((-0.1, 0.1), (-0.1, 0.1), 0.1)  # small enough that filaments leave during the run
    settings = dataclasses.replace(STEADY, initial_sigma_m=0.005, spinup_s=0.0)
    world = FilamentPlume(steady_spec(filaments=settings, domain=small, mean_wind_m_per_s=(0.05, 0.01)), seed=2)
    world.advance_to(8.0)
    assert world.released_m3 == pytest.approx(Q * 8.0, abs=Q / settings.release_rate_hz)
    assert world.removed_m3 > 0
    assert world.airborne_m3 + world.removed_m3 == pytest.approx(world.released_m3, rel=1e-12)
    # The concentration field (with the floor's images) holds exactly the airborne vapour: integrate it on a
    # grid finer than the smallest filament, over a box that holds every filament with 6 sigma to spare.
    margin = 6 * math.sqrt(world.sigma2.max())
    low, high = world.position.min(axis=0) - margin, world.position.max(axis=0) + margin
    step = 0.5 * math.sqrt(world.sigma2.min())
    axes = [np.arange(max(low[k], 0.0) if k == 2 else low[k], high[k], step) for k in range(3)]
    x, y = np.meshgrid(axes[0], axes[1], indexing='ij')
    volume = sum(world.concentration_ppm(x, y, z).sum() for z in axes[2] + step / 2) * step ** 3 / 1e6
    # z from 0 up, cells centred at step/2: the midpoint rule is second order in step / sigma.
    assert volume == pytest.approx(world.airborne_m3, rel=2e-3)


def test_a_world_is_its_seed_whenever_it_is_sampled():
    doc = load_world_doc(REPO / 'config' / 'worlds' / 'gas_leak_filaments.yaml')
    often, once, other = world_from_dict(doc), world_from_dict(doc), world_from_dict(doc, seed=doc['seed'] + 1)
    for t in np.arange(0.1, 10.0, 0.1):
        often.concentration_ppm(0.1, 0.05, 0.003, t)
    at_ten = [w.concentration_ppm(0.1, 0.05, 0.003, 10.0) for w in (often, once, other)]
    assert at_ten[0] == at_ten[1]
    assert at_ten[2] != at_ten[0]
    # Time only moves forward: asking for the past gives the present.
    assert often.concentration_ppm(0.1, 0.05, 0.003, 5.0) == at_ten[0]


def test_no_filament_centre_ever_enters_the_pipe():
    world = load_world(REPO / 'config' / 'worlds' / 'gas_leak_filaments.yaml')
    pipe = world.spec.pipe
    inside = 0
    for t in np.arange(1.0, 40.0, 1.0):
        world.advance_to(t)
        p = world.position
        along_pipe = (p[:, 0] >= pipe.axis_start_m[0]) & (p[:, 0] <= pipe.axis_end_m[0])
        inside += int((along_pipe & (np.hypot(p[:, 1] - pipe.axis_start_m[1], p[:, 2] - pipe.radius_m)
                                     < pipe.radius_m - 1e-9)).sum())
    assert world.count > 100 and inside == 0


def test_the_default_world_is_intermittent_far_from_the_leak_and_steadier_near_it():
    world = load_world(REPO / 'config' / 'worlds' / 'gas_leak_filaments.yaml')
    near, far = (0.10, 0.0), (0.05, 0.10)
    series = np.array([world.concentration_ppm([near[0], far[0]], [near[1], far[1]], 0.003, t)
                       for t in np.arange(0.1, 120.0, 0.1)])
    cv = series.std(axis=0) / series.mean(axis=0)
    above_floor = (series > 1.622).mean(axis=0)  # the ethanol law's floor: below it the sensor reads clean air
    assert cv[1] > 1.0 and cv[1] > cv[0] > 0.3, cv
    assert above_floor[1] < 0.8 and above_floor[0] > 0.95, above_floor


def test_bad_world_numbers_are_refused_with_a_reason():
    spec = steady_spec()
    for change, word in [(dict(filaments=dataclasses.replace(STEADY, release_rate_hz=0.0)), 'release_rate_hz'),
                         (dict(domain=Domain((0.1, -0.1), (-0.1, 0.1), 0.1)), 'domain'),
                         (dict(meander=Meander(-1.0, 0.0, 5.0)), 'meander'),
                         (dict(pipe=Pipe((0.0, 0.0), (0.0, 0.0), 0.02)), 'pipe'),
                         (dict(mean_wind_m_per_s=(math.nan, 0.0)), 'finite'),
                         (dict(filaments=dataclasses.replace(STEADY, spinup_s=1e9)), 'spinup_s')]:
        with pytest.raises(ValueError, match=word):
            check_spec(dataclasses.replace(spec, **change))
    with pytest.raises(ValueError, match='unknown world model'):
        world_from_dict({'model': 'cfd'})
