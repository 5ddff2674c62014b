"""The plume world: closed-form advection-diffusion checked against its own PDE, walls, floor, time."""
import math

import numpy as np
import pytest

from conftest import REPO
from robot_sim.plume import Flow, PlumeWorld, Source, Wall, load_world, point_source_ppm

D = 1e-3
FLOW = Flow((0.02, 0.0), D)
Q = 3e-8


def free(flow=FLOW, start_s=None, **kwargs):
    return PlumeWorld((Source((0.0, 0.0, 0.0), Q, start_s),), flow, floor=False, **kwargs)


def pde_residual(world, x, y, z, t, h=1e-3, dt=1e-3):
    """dc/dt + u . grad c - D laplacian c, by central differences, relative to c."""
    c = lambda dx=0, dy=0, dz=0, tt=0.0: float(world.concentration_ppm(x + dx, y + dy, z + dz, t + tt))
    c0 = c()
    laplacian = sum(c(**{k: h}) + c(**{k: -h}) - 2 * c0 for k in ('dx', 'dy', 'dz')) / h ** 2
    gradient = np.array([(c(dx=h) - c(dx=-h)), (c(dy=h) - c(dy=-h))]) / (2 * h)
    dcdt = 0.0 if math.isinf(t) else (c(tt=dt) - c(tt=-dt)) / (2 * dt)
    ux, uy = world.flow.velocity_m_per_s
    return (dcdt + ux * gradient[0] + uy * gradient[1] - world.flow.diffusivity_m2_per_s * laplacian) / c0


@pytest.mark.parametrize('point', [(0.05, 0.02, 0.01), (-0.04, 0.03, 0.0), (0.1, -0.05, 0.02)])
def test_steady_plume_solves_advection_diffusion(point):
    assert abs(pde_residual(free(), *point, math.inf)) < 1e-3


@pytest.mark.parametrize('t', [2.0, 10.0, 40.0])
def test_plume_after_switch_on_solves_the_time_dependent_equation(t):
    assert abs(pde_residual(free(start_s=0.0), 0.05, 0.02, 0.01, t)) < 1e-3


def test_without_flow_the_steady_plume_is_q_over_4_pi_d_r_in_every_direction():
    world = free(Flow((0.0, 0.0), D))
    for x, y, z in [(0.05, 0, 0), (0, -0.05, 0), (0.03, 0.04, 0), (0, 0, 0.05)]:
        assert world.concentration_ppm(x, y, z) == pytest.approx(1e6 * Q / (4 * math.pi * D * 0.05))


def test_downwind_over_upwind_is_exp_u_d_over_diffusivity():
    world = free()
    ratio = world.concentration_ppm(0.05, 0, 0) / world.concentration_ppm(-0.05, 0, 0)
    assert ratio == pytest.approx(math.exp(0.02 * 0.05 / D))


def test_no_gas_before_the_leak_starts_and_the_steady_plume_long_after():
    world = free(start_s=10.0, background_ppm=0.5)
    x, y = np.meshgrid(np.linspace(-0.1, 0.1, 5), np.linspace(-0.1, 0.1, 5))
    np.testing.assert_array_equal(world.concentration_ppm(x, y, 0.01, t=9.0), 0.5)
    np.testing.assert_allclose(world.concentration_ppm(x, y, 0.01, t=1e5), free(background_ppm=0.5).concentration_ppm(x, y, 0.01), rtol=1e-9)
    series = [float(world.concentration_ppm(0.05, 0.0, 0.0, t)) for t in np.linspace(10.5, 100, 30)]
    assert np.all(np.diff(series) >= 0)


def test_still_air_switch_on_is_the_classic_erfc_solution():
    r, t = 0.04, 5.0
    expected = 1e6 * Q / (4 * math.pi * D * r) * math.erfc(r / (2 * math.sqrt(D * t)))
    assert point_source_ppm(r, 0.0, 0.0, Q, Flow((0, 0), D), t) == pytest.approx(expected, rel=1e-12)


def test_floor_and_wall_reflect_no_gas_passes_through_them():
    wall = Wall((0.0, -0.02), (1.0, 0.0))
    world = PlumeWorld((Source((0.0, 0.0, 0.01), Q),), FLOW, walls=(wall,), floor=True)
    h = 1e-5
    for x in (-0.05, 0.03, 0.08):
        d_dz = (world.concentration_ppm(x, 0.03, h) - world.concentration_ppm(x, 0.03, -h)) / (2 * h)
        d_dy = (world.concentration_ppm(x, -0.02 + h, 0.005) - world.concentration_ppm(x, -0.02 - h, 0.005)) / (2 * h)
        assert abs(d_dz) < 1e-6 * world.concentration_ppm(x, 0.03, 0.0)
        assert abs(d_dy) < 1e-6 * world.concentration_ppm(x, -0.02, 0.005)
    # Reflected gas adds up: the wall and the floor each raise the concentration near them.
    assert world.concentration_ppm(0.03, -0.015, 0.002) > free().concentration_ppm(0.03, -0.015, -0.008)


def test_default_world_is_the_fig_s14_leak_and_every_spot_reads_above_the_sensor_floor():
    import yaml

    world = load_world(REPO / 'config' / 'worlds' / 'gas_leak.yaml')
    assert len(world.sources) == 1 and world.sources[0].start_s is None
    spots = np.array(yaml.safe_load((REPO / 'config' / 'routes' / 'gas_leak_grid.yaml').read_text())['spots'])
    assert spots.shape == (9, 2)
    ppm = world.concentration_ppm(spots[:, 0], spots[:, 1], 0.003)
    assert np.all(ppm > 1.622)  # the ethanol law's floor (config/gas/mics5524.yaml)
    assert np.argmax(ppm) != np.argmin(ppm)
