"""run_report: the gait average, the legs, and the whole report from a bag written with the recorder's writer."""
import json
import math
from types import SimpleNamespace

import numpy as np
from PIL import Image

from footpad_robot.msg_definitions import schema_text
from footpad_robot.rosbag2_bag import BagWriter
from footpad_robot.run_report import (gait_window, leg_spots, main, path_segments, spot_positions, survey_markers,
                                      window_average)


def test_whole_drive_cycles_cancel_the_gaits_ripple():
    """odom's twist is the mean over each 10 ms; 16 cycles at 160 Hz (0.1 s) average the stroke away."""
    frequency, mean, ripple, period = 160.0, 0.03, 0.05, 0.01
    times = np.arange(0.0, 2.0, period)
    # the exact mean of mean + ripple sin(2 pi f t) over each period ending at times[k]
    phase = 2 * math.pi * frequency
    means = mean + ripple * (np.cos(phase * (times - period)) - np.cos(phase * times)) / (phase * period)
    assert np.ptp(means[1:]) > 0.5 * mean  # what the raw odom shows: a swing of more than half the speed
    cycles, window = gait_window(frequency)
    assert (cycles, window) == (16, 0.1)
    full, averaged = window_average(times, means, window)
    assert times[full[0]] >= window and len(full) == len(times) - 10
    np.testing.assert_allclose(averaged, mean, atol=1e-9)


def test_the_window_is_whole_cycles_closest_to_a_tenth_of_a_second():
    assert gait_window(333.0) == (33, 33 / 333.0)
    assert gait_window(None) == (None, 0.1)


def progress(active, done):
    return SimpleNamespace(active=active, done=done, cross_track_error_m=0.002 if active else 0.0)


def path_message(points):
    return SimpleNamespace(poses=[SimpleNamespace(pose=SimpleNamespace(position=SimpleNamespace(x=x, y=y)))
                                  for x, y in points])


def test_a_done_left_over_from_the_leg_before_does_not_end_the_next():
    run = {'plan': [], 'path': [(0.0, path_message([(0, 0), (1, 0)])), (5.0, path_message([(1, 0), (1, 1)]))],
           'follow_progress': [(1.0, progress(True, False)), (4.0, progress(False, True)),
                               (5.05, progress(False, True)),  # still the first leg's done
                               (6.0, progress(True, False)), (8.0, progress(False, True))]}
    first, second = path_segments(run)
    assert first['done'] == 4.0 and second['done'] == 8.0
    assert second['rms_cross_track_m'] == 0.002


def survey_marker_array():
    """gas_survey's markers: spot spheres (ns gas_spots, id = visit index) and the leak estimate as wide as
    twice its spread."""
    from visualization_msgs.msg import Marker, MarkerArray

    markers = []
    for index, x in enumerate((0.08, 0.12)):
        spot = Marker(ns='gas_spots', id=index, type=Marker.SPHERE)
        spot.pose.position.x = x
        markers.append(spot)
    leak = Marker(ns='leak_estimate', id=0, type=Marker.SPHERE)
    leak.pose.position.x, leak.pose.position.y = 0.1, -0.03
    leak.scale.x = leak.scale.y = 0.02
    leak.scale.z = 0.012
    return MarkerArray(markers=markers + [Marker(ns='leak_estimate', id=1, type=Marker.TEXT_VIEW_FACING), leak])


def test_legs_are_named_after_the_spot_they_went_to():
    from rclpy.serialization import deserialize_message, serialize_message
    from visualization_msgs.msg import MarkerArray

    planned = deserialize_message(serialize_message(survey_marker_array()), MarkerArray)
    visited = deserialize_message(serialize_message(survey_marker_array()), MarkerArray)
    visited.markers[1].pose.position.x, visited.markers[1].pose.position.y = 0.14, 0.025  # reached 3 cm off
    run = {'markers': [(1.0, planned), (2.0, visited)]}
    spots, leak = survey_markers(run)
    assert spots == {1: (0.08, 0.0), 2: (0.14, 0.025)} and leak == ((0.1, -0.03), 0.01)
    legs = [{'reference': np.array([[0.0, 0.0], [0.119, 0.004]])}, {'reference': np.array([[0.0, 0.0], [0.1, 0.0]])},
            {'reference': np.array([[0.1, 0.0], [0.141, 0.024]])}]
    assert leg_spots(legs, spot_positions(run)) == [2, None, 2]  # its target, or where it was reached


def write_run(folder):
    """A 4 s run in a bag: odom at 100 Hz (moving at 30 mm/s, turning), TwistStamped cmd_vel, actuation, one
    path and its progress."""
    from builtin_interfaces.msg import Time
    from geometry_msgs.msg import PoseStamped, TwistStamped
    from msg_defs.msg import DriveCommand, FollowProgress
    from nav_msgs.msg import Odometry, Path
    from rclpy.serialization import serialize_message

    bag = BagWriter(folder)
    for topic, type_name in (('/odom', 'nav_msgs/msg/Odometry'), ('/cmd_vel', 'geometry_msgs/msg/TwistStamped'),
                             ('/actuation', 'msg_defs/msg/DriveCommand'), ('/path', 'nav_msgs/msg/Path'),
                             ('/follow_progress', 'msg_defs/msg/FollowProgress'),
                             ('/markers', 'visualization_msgs/msg/MarkerArray')):
        bag.add_topic(topic, type_name, schema_text(type_name))
    start = 1_700_000_000_000_000_000

    def write(topic, message, t):
        bag.write(topic, serialize_message(message), start + int(t * 1e9))
    reference = Path()
    reference.poses = [PoseStamped() for _ in range(3)]
    for k, pose in enumerate(reference.poses):
        pose.pose.position.x = 0.04 * k
    write('/path', reference, 0.0)
    write('/markers', survey_marker_array(), 3.9)
    for k in range(400):
        t = 0.01 * k
        odom = Odometry()
        odom.header.stamp = Time(sec=int(t), nanosec=int(round((t % 1) * 1e9)))
        odom.pose.pose.position.x, odom.pose.pose.orientation.w = 0.03 * t, 1.0
        odom.twist.twist.linear.x = 0.03 + 0.02 * (-1) ** k  # the gait's ripple, cancelled by the average
        odom.twist.twist.angular.z = 0.5
        write('/odom', odom, t)
        if k % 5 == 0:
            command = TwistStamped()
            command.twist.linear.x, command.twist.angular.z = 0.03, 0.5
            write('/cmd_vel', command, t)
            write('/actuation', DriveCommand(ac_amplitude_vpp=300.0, frequency_hz=160.0, bias_v=-40.0,
                                             waveform='square', enable=True), t)
            write('/follow_progress', FollowProgress(active=t < 3.5, done=t >= 3.5, cross_track_error_m=0.001), t)
    bag.close()


def test_the_report_of_a_recorded_bag(tmp_path, capsys):
    write_run(tmp_path / 'bag')
    assert main([str(tmp_path / 'bag'), '--out', str(tmp_path / 'report')]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary == json.loads((tmp_path / 'report' / 'run_summary.json').read_text())
    assert math.isclose(summary['distance_m'], 0.1197, abs_tol=1e-4)
    assert summary['paths'] == [{'leg': 1, 'spot': 1, 'points': 3, 'completed': True, 'duration_s': 3.5,
                                 'rms_cross_track_m': 0.001}]  # the leg ends at the survey's spot 1 (x = 0.08 m)
    for name in ('path.png', 'drive.png'):
        with Image.open(tmp_path / 'report' / name) as image:
            assert image.width > 600 and image.height > 600


def test_a_folder_that_is_not_a_bag_is_one_line(tmp_path, capsys):
    (tmp_path / 'empty').mkdir()
    assert main([str(tmp_path / 'empty'), '--out', str(tmp_path / 'report')]) == 2
    assert 'neither a rosbag2 bag nor an MCAP recording' in capsys.readouterr().err
