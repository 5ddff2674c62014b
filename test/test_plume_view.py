"""The plume in the 3D scene: the simulated world drawn as tiles where the sensor breathes it."""
import math

import numpy as np
import pytest

from footpad_robot.paths import config_path
from footpad_robot.plume_markers import plume_grid, plume_marker
from robot_sim.plume import load_world

AREA = (-0.05, 0.25, -0.10, 0.15)


def test_the_view_draws_the_gas_and_leaves_clean_air_out():
    world = load_world(config_path('worlds', 'gas_leak.yaml'))
    x, y = plume_grid(AREA, 0.01)
    assert len(x) == 30 * 25 and x.min() == pytest.approx(-0.045) and y.max() == pytest.approx(0.145)
    ppm = world.concentration_ppm(x, y, 0.003)
    marker = plume_marker('odom', x, y, 0.003, ppm, 0.01, floor_ppm=10.0)
    assert marker.header.frame_id == 'odom' and marker.ns == 'plume'
    drawn = np.array([[p.x, p.y] for p in marker.points])
    assert 0 < len(drawn) < len(x) and len(marker.colors) == len(drawn)
    assert all(math.isclose(p.z, 0.003) for p in marker.points)
    shown = np.flatnonzero(ppm >= 10.0)
    np.testing.assert_allclose(drawn, np.column_stack([x[shown], y[shown]]))  # exactly the cells with gas
    source_x = world.sources[0].position_m[0]
    assert drawn[:, 0].mean() > source_x  # the fan blows the plume along +x
    red = marker.colors[int(np.flatnonzero(shown == np.argmax(ppm))[0])]
    assert (red.r, red.g) == (1.0, 0.0) and red.a == pytest.approx(0.85)
    assert min(c.a for c in marker.colors) >= 0.25


def test_a_view_of_clean_air_is_an_empty_list():
    x, y = plume_grid(AREA, 0.05)
    marker = plume_marker('odom', x, y, 0.0, np.zeros_like(x), 0.05, floor_ppm=1.0)
    assert marker.points == [] and marker.colors == []


def test_an_empty_area_is_refused():
    with pytest.raises(ValueError, match='xmin < xmax'):
        plume_grid((0.1, 0.0, 0.0, 0.1), 0.01)


# gas_sensor_node publishing the view on `plume`: test_scripts.py, the Ctrl-C test's run_sim.sh --viz stack (decoded
# from the live view).
