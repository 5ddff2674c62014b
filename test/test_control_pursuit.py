"""Path geometry, pure pursuit on an ideal forward-only robot, and the shipped path files."""
import math

import numpy as np
import pytest

from robot_control.path_files import load_path_file, place
from robot_control.pursuit import Path, PurePursuit, round_corners

SHIPPED = ['straight', 'right_turn_90', 'left_turn_90', 'square_150mm', 'figure8_50mm']


def unicycle_run(path, lookahead=0.02, speed=0.06, min_radius=0.0228, dt=0.005, pose=(0.0, 0.0, 0.0),
                 corner_radius=0.0):
    """Follow path with a robot that turns no tighter than min_radius; return (cross-track samples, pursuit)."""
    pursuit = PurePursuit(path, lookahead, speed, 0.005, corner_radius)
    x, y, yaw = pose
    errors = []
    for _ in range(20000):
        step = pursuit.step(x, y, yaw)
        if step.done:
            break
        omega = float(np.clip(step.angular_rad_s, -speed / min_radius, speed / min_radius))
        x, y, yaw = x + speed * math.cos(yaw) * dt, y + speed * math.sin(yaw) * dt, yaw + omega * dt
        errors.append(abs(path.project((x, y), 0.0, path.length)[1]))
    return np.array(errors), pursuit


def test_projection_is_signed_left_positive_and_windowed():
    path = Path([(0, 0), (0.1, 0), (0.1, 0.1)])
    assert path.length == pytest.approx(0.2)
    assert path.project((0.05, 0.01), 0, 0.2) == pytest.approx((0.05, 0.01))
    assert path.project((0.05, -0.01), 0, 0.2) == pytest.approx((0.05, -0.01))
    # The window keeps the projection local: the same point seen from the second leg only.
    s, offset = path.project((0.05, 0.01), 0.1, 0.2)
    assert s == pytest.approx(0.11) and offset == pytest.approx(0.05)  # left of the leg going +y
    assert path.point_at(0.25) == pytest.approx([0.1, 0.15])  # beyond the end, on the last segment's line


@pytest.mark.parametrize('waypoints', [[(0, 0)], [(0, 0), (0, 0)], [(0, 0), (math.nan, 1)], [1, 2, 3]])
def test_bad_paths_are_refused(waypoints):
    with pytest.raises(ValueError):
        Path(waypoints)


@pytest.mark.parametrize('name,rms_mm', [('square_150mm', 3.0), ('figure8_50mm', 1.0), ('right_turn_90', 3.0)])
def test_pure_pursuit_tracks_the_shipped_paths_on_an_ideal_robot(name, rms_mm):
    """The geometry's own share of the error, with the tethered robot's minimum radius (22.8 mm) as the only
    limit: what the follower does when the robot does exactly what the lookup asks."""
    errors, pursuit = unicycle_run(Path(load_path_file(name).waypoints))
    assert pursuit.done
    assert math.sqrt(np.mean(errors ** 2)) * 1e3 < rms_mm


def test_figure8_progress_survives_the_self_crossing():
    path = Path(load_path_file('figure8_50mm').waypoints)
    errors, pursuit = unicycle_run(path)
    assert pursuit.done and pursuit.progress == pytest.approx(path.length, abs=0.006)
    assert len(errors) * 0.005 * 0.06 == pytest.approx(path.length, rel=0.05), 'went round once, not more'


def test_done_stops_with_zero_command():
    pursuit = PurePursuit(Path([(0, 0), (0.01, 0)]), 0.02, 0.06, 0.005)
    step = pursuit.step(0.008, 0.0, 0.0)
    assert step.done and step.linear_m_s == 0.0 and step.angular_rad_s == 0.0
    assert pursuit.step(0.0, 0.0, 0.0).done, 'done stays done'


@pytest.mark.parametrize('name', SHIPPED)
def test_shipped_path_files_load(name):
    spec = load_path_file(name)
    assert spec.frame == 'start' and np.allclose(spec.waypoints[0], [0, 0]) and spec.description


def test_shipped_paths_have_the_paper_shapes():
    square = Path(load_path_file('square_150mm').waypoints)
    assert square.length == pytest.approx(0.6) and np.allclose(square.points[-1], [0, 0])
    assert load_path_file('right_turn_90').waypoints[-1][1] < 0 < load_path_file('left_turn_90').waypoints[-1][1]
    figure8 = load_path_file('figure8_50mm').waypoints
    assert figure8[:, 1].max() == pytest.approx(0.1, abs=1e-4) and figure8[:, 1].min() == pytest.approx(-0.1, abs=1e-4)
    assert Path(figure8).length == pytest.approx(4 * math.pi * 0.05, rel=1e-3)


def test_place_puts_a_relative_path_at_the_robot_pose():
    placed = place([(0.1, 0.0), (0.1, 0.1)], 1.0, 2.0, math.pi / 2)
    assert placed == pytest.approx(np.array([[1.0, 2.1], [0.9, 2.1]]))


def test_bad_path_file_names_the_file(tmp_path):
    bad = tmp_path / 'bad.yaml'
    bad.write_text('frame: start\nwaypoints: [[0, 0]]\n')
    with pytest.raises(ValueError, match='bad.yaml'):
        load_path_file(str(bad))


def test_corners_are_rounded_to_tangent_arcs_and_sampled_curves_are_kept():
    square = load_path_file('square_150mm').waypoints
    rounded = round_corners(square, 0.04)
    # Each of the three interior corners became an arc of 40 mm tangent to both legs: the first one's centre
    # is at (110, 40) mm, every arc point 40 mm from it, from (110, 0) to (150, 40).
    first = rounded[(rounded[:, 0] >= 0.11 - 1e-9) & (rounded[:, 1] <= 0.04 + 1e-9)]
    assert np.allclose(np.hypot(first[:, 0] - 0.11, first[:, 1] - 0.04), 0.04)
    assert np.allclose(first[0], [0.11, 0.0]) and np.allclose(first[-1], [0.15, 0.04])
    assert np.allclose(rounded[0], square[0]) and np.allclose(rounded[-1], square[-1])
    figure8 = load_path_file('figure8_50mm').waypoints  # 5 degrees per waypoint: a curve, not corners
    assert np.array_equal(round_corners(figure8, 0.04), Path(figure8).points)
    # Legs too short for the radius: the largest arc whose tangent points stay on the legs' halves.
    short = round_corners([(0, 0), (0.01, 0), (0.01, 0.01)], 0.04)
    assert np.allclose(short[1], [0.005, 0.0]) and np.allclose(short[-2], [0.01, 0.005])


def test_rounded_corners_steer_but_the_cross_track_is_against_the_path_as_given():
    path = Path(load_path_file('square_150mm').waypoints)
    pursuit = PurePursuit(path, 0.02, 0.06, 0.005, corner_radius_m=0.04)
    assert pursuit.path is path and pursuit.steering_path.length < path.length
    # A robot exactly on the rounded path is off the square by up to 40 mm * (1 - 1/sqrt 2) mid-corner, inside.
    on_rounded = [pursuit.step(x, y, 0.0).cross_track_m for x, y in pursuit.steering_path.points[:-1]]
    assert max(on_rounded) == pytest.approx(0.04 * (1 - 1 / math.sqrt(2)), rel=0.01) and min(on_rounded) > -1e-9
    sharp, _ = unicycle_run(path, min_radius=0.03)
    rounded, done = unicycle_run(path, min_radius=0.03, corner_radius=0.04)
    assert done.done
    assert math.sqrt(np.mean(rounded ** 2)) < 0.7 * math.sqrt(np.mean(sharp ** 2))


def test_a_path_behind_the_robot_is_reached_by_turning_round_not_by_driving_away():
    """A short leg to a point just behind the robot (the survey's case): the robot turns round towards it."""
    pursuit = PurePursuit(Path([[-0.005, 0.0], [-0.017, 0.0]]), lookahead_m=0.015, speed_m_s=0.06,
                          goal_tolerance_m=0.005)
    x = y = yaw = 0.0
    farthest = 0.0
    min_radius, dt = 0.010, 0.01  # a forward-only robot that cannot turn tighter than 10 mm
    for _ in range(1000):
        step = pursuit.step(x, y, yaw)
        if step.done:
            break
        omega = max(-step.linear_m_s / min_radius, min(step.linear_m_s / min_radius, step.angular_rad_s))
        x, y = x + step.linear_m_s * math.cos(yaw) * dt, y + step.linear_m_s * math.sin(yaw) * dt
        yaw += omega * dt
        farthest = max(farthest, math.hypot(x, y))
    assert pursuit.done and farthest < 0.05, (pursuit.done, farthest)
