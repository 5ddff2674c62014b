"""gas_survey end to end against the real gas_sensor_node (sim mode), with the test standing in for the
robot: it publishes odom at each path's end and serves the follow_path action as path_follower would."""
import csv
import json

import numpy as np

from conftest import REPO


def survey_with_a_stand_in_robot(start_node, ros_node, out, *survey_parameters):
    """gas_sensor_node on the closed-form world (a steady plume, so a short dwell checks the plumbing) and
    gas_survey with the given parameters, the test driving the 'robot'; returns (gas, survey, paths, markers)."""
    from msg_defs.action import FollowPath
    from nav_msgs.msg import Odometry
    from rclpy.action import ActionServer
    from visualization_msgs.msg import MarkerArray

    # The stand-in robot's odom first, as a robot's is there before the survey: the gas sensor reads only with
    # fresh odom, and a publisher created after the nodes may be discovered by the survey (which then starts)
    # before the gas sensor (seen at load 2: no reading in spot 1's dwell, 8 spots of 9).
    odom_pub = ros_node.create_publisher(Odometry, 'odom', 10)
    robot = {'xy': (0.0, 0.0)}
    paths = []

    def follow(goal):
        paths.append(goal.request.path)
        end = goal.request.path.poses[-1].pose.position
        robot['xy'] = (end.x, end.y)  # the stand-in robot arrives at once
        goal.succeed()
        return FollowPath.Result(completed=True)

    def tick():
        odom = Odometry()
        odom.header.frame_id, odom.child_frame_id = 'odom', 'base_link'
        odom.pose.pose.position.x, odom.pose.pose.position.y = robot['xy']
        odom_pub.publish(odom)

    ros_node.create_timer(0.05, tick)
    gas = start_node('gas_sensor_node', '--ros-args', '-p', 'warmup_s:=0.5', '-p', 'calibration_s:=0.5', '-p', 'seed:=3',
                     '-p', 'world:=gas_leak')
    parameters = [('-p', p) for p in (f'output_dir:={out}', 'true_world:=gas_leak', *survey_parameters)]
    survey = start_node('gas_survey', '--ros-args', *[item for pair in parameters for item in pair])
    survey.wait_for_output('started')
    ActionServer(ros_node, FollowPath, 'follow_path', follow)
    markers = []
    ros_node.create_subscription(MarkerArray, 'markers', markers.append, 10)
    assert ros_node.spin_until(lambda: survey.process.poll() is not None, timeout=90), survey.output()
    assert survey.process.returncode == 0, survey.output()
    return gas, survey, paths, markers


def test_survey_visits_every_spot_estimates_the_leak_and_reports(start_node, ros_node, tmp_path):
    out = tmp_path / 'survey'
    gas, survey, paths, markers = survey_with_a_stand_in_robot(start_node, ros_node, out, 'dwell_s:=1.0')

    assert len([p for p in paths if p.poses]) == 9
    assert all(p.header.frame_id == 'odom' for p in paths)
    summary = json.loads((out / 'summary.json').read_text())
    assert json.loads(survey.output().strip().splitlines()[-1].split('survey done: ')[-1]) == summary
    assert summary['spots'] == 9 and summary['true_source_m'] == [0.085, -0.036] and summary['strategy'] == 'grid'
    assert summary['error_m'] < summary['grid_spacing_m'] / 2, summary
    rows = list(csv.DictReader(open(out / 'spots.csv')))
    route = np.array(__import__('yaml').safe_load((REPO / 'config/routes/gas_leak_grid.yaml').read_text())['spots'])
    np.testing.assert_allclose([[float(r['reached_x_m']), float(r['reached_y_m'])] for r in rows], route, atol=1e-9)
    assert all(float(r['settled_ppm']) > 0 and r['reached'] == 'True' for r in rows)
    assert [r['spot'] for r in rows] == [str(k) for k in range(1, 10)]  # numbered as the map and the logs number them
    assert 0 <= summary['leak_std_m'] < summary['grid_spacing_m']  # the estimate comes with its spread
    assert (out / 'gas_map.png').stat().st_size > 10_000 and (out / 'gas_readings.png').stat().st_size > 10_000
    # Issue 14: summary.json named map.png, which the demo wrote as gas_map.png: one name, and it exists.
    assert summary['png'] == str(out / 'gas_map.png') and summary['csv'] == str(out / 'spots.csv')
    assert summary['readings_png'] == str(out / 'gas_readings.png')
    readings = list(csv.DictReader(open(out / 'readings.csv')))
    assert {int(r['spot']) for r in readings} == set(range(1, 10))
    route_rows = list(csv.DictReader(open(out / 'route.csv')))
    assert {'moving', 'dwelling'} <= {r['state'] for r in route_rows}
    assert ros_node.spin_until(lambda: any(m.ns == 'leak_estimate' for a in markers for m in a.markers), timeout=2)
    last = markers[-1].markers  # for RViz: every spot with its reading, and the leak estimate
    assert len([m for m in last if m.ns == 'gas_spots']) == 9
    estimate = next(m for m in last if m.ns == 'leak_estimate').pose.position
    assert [round(estimate.x, 4), round(estimate.y, 4)] == summary['leak_estimate_m']
    assert gas.stop() == 0


def test_adaptive_survey_chooses_its_spots_stops_and_finds_the_leak(start_node, ros_node, tmp_path):
    from robot_control.survey_strategy import lattice_in_box

    out = tmp_path / 'adaptive'
    gas, survey, paths, _ = survey_with_a_stand_in_robot(
        start_node, ros_node, out, 'strategy:=adaptive', 'dwell_s:=2.0', 'adaptive_max_spots:=6',
        'adaptive_stop_std_m:=0.015', 'model_error_log10:=0.05', 'intermittency_cv:=0.3')
    summary = json.loads((out / 'summary.json').read_text())
    assert summary['strategy'] == 'adaptive' and 2 <= summary['spots'] <= 6, summary
    assert summary['error_m'] < summary['grid_spacing_m'] / 4, summary
    assert summary['stop_reason'] and 'posterior_std_m' in summary
    route = np.array(__import__('yaml').safe_load((REPO / 'config/routes/gas_leak_grid.yaml').read_text())['spots'])
    candidates = {tuple(np.round(c, 6)) for c in lattice_in_box(route, 0.025)}
    ends = [(p.poses[-1].pose.position.x, p.poses[-1].pose.position.y) for p in paths if p.poses]
    assert ends and all(tuple(np.round(e, 6)) in candidates for e in ends)
    assert (out / 'gas_readings.png').stat().st_size > 10_000
    assert gas.stop() == 0
