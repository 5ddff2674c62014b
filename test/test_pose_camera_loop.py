"""The camera in the loop over real DDS: sim_node (odom remapped to ground_truth/odom), camera_emulator serving
HTTP MJPEG on 127.0.0.1, pose_tracker reading it with OpenCV, driver_node, controller_node and path_follower
seeing only the tracked odom. Mid-path the marker is covered for 1 s: the tracker reports it at ERROR, the
robot stops (the follower's default lost-track policy) with the drive off, and resumes when the marker is
seen again; the path is completed, no node logs a traceback, every node exits 0. A small camera (640x360,
30 fps) keeps it within the test budget; bench/pose_tracking.py measures the full-size one.

Also the follower's lost-track policies against an ideal unicycle: stop, and open_loop for open_loop_max_s.
"""
import math
import time

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from msg_defs.msg import DriveCommand, FollowProgress
from nav_msgs.msg import Odometry
from nav_msgs.msg import Path as PathMsg
from std_srvs.srv import Trigger

from robot_control.path_msgs import path_message
from test_control_follower import Unicycle

CAMERA = ['-p', 'camera_config:=emulated_overhead_small']


def url_of(emulator):
    return emulator.wait_for_output(r'started: (http://\S+)', timeout=60).group(1)


def test_marker_covered_mid_path_stops_the_robot_and_it_resumes(start_node, ros_node):
    # The robot faces +y, along the small camera's long side (+-124 mm of view; +-68 mm along x).
    sim = start_node('sim_node', '--ros-args', '-r', 'odom:=ground_truth/odom', '-p', 'initial_yaw:=1.5708')
    emulator = start_node('camera_emulator', '--ros-args', *CAMERA, '-p', 'fps:=30.0', '-p', 'occlusion_s:=1.0')
    others = [start_node('driver_node', '--ros-args', '-p', 'mode:=sim', '-p', 'autostart:=true'),
              start_node('controller_node', '--ros-args', '-p', 'feedback:=true'),
              start_node('path_follower', '--ros-args')]
    tracker = start_node('pose_tracker', '--ros-args', *CAMERA, '-p', f'source:={url_of(emulator)}',
                         '-p', 'capture_latency_s:=0.02')
    nodes = [sim, emulator, tracker, *others]
    for node in nodes:
        node.wait_for_output('started', timeout=60)
    for node in (emulator, tracker):  # the frame pipeline's default: real-time where the machine allows it
        assert node.wait_for_output(r'SCHED_FIFO priority 40 on all \d+ threads|realtime_priority 40 not applied',
                                    timeout=5)

    odom, truth, drive, progress, tracker_status = [], [], [], [], []
    ros_node.create_subscription(Odometry, 'odom', lambda m: odom.append(time.monotonic()), 50)
    ros_node.create_subscription(Odometry, 'ground_truth/odom', lambda m: truth.append(
        (time.monotonic(), m.pose.pose.position.x, m.pose.pose.position.y)), 200)
    ros_node.create_subscription(DriveCommand, 'actuation', lambda m: drive.append((time.monotonic(), m.enable)), 100)
    ros_node.create_subscription(FollowProgress, 'follow_progress', progress.append, 50)
    ros_node.create_subscription(DiagnosticArray, 'diagnostics', lambda m: tracker_status.extend(
        (time.monotonic(), s.level, s.message) for s in m.status if s.name.endswith('pose_tracker')), 50)
    path = ros_node.create_publisher(PathMsg, 'path', 10)
    occlude = ros_node.create_client(Trigger, 'occlude')
    assert ros_node.spin_until(lambda: odom and truth and occlude.service_is_ready() and path.get_subscription_count() > 0,
                               timeout=40), 'no tracked odom'

    # 60 mm ahead (+y): the robot may go on for odom_timeout after its marker is covered, and stays in view.
    waypoints = np.array([[0.0, 0.0], [0.0, 0.03], [0.0, 0.06]]) + [truth[-1][1], truth[-1][2]]
    path.publish(path_message(waypoints, ros_node.get_clock().now().to_msg()))
    assert ros_node.spin_until(lambda: progress and progress[-1].active and progress[-1].fraction_complete > 0.3,
                               timeout=20), 'the robot did not get going on tracked odom'
    covered_at = time.monotonic()
    future = occlude.call_async(Trigger.Request())
    assert ros_node.spin_until(future.done, timeout=5) and future.result().success
    ros_node.spin_for(1.0)
    # While covered: no odom, the tracker at ERROR, the drive off, the robot still.
    lost = [t for t, level, message in tracker_status if t > covered_at and level == DiagnosticStatus.ERROR
            and 'track lost' in message]
    assert lost, tracker_status[-3:]
    gap_odom = [t for t in odom if covered_at + 0.4 < t < covered_at + 0.95]
    assert not gap_odom
    assert any(not enable for t, enable in drive if covered_at + 0.3 < t < covered_at + 1.0)
    still = [(x, y) for t, x, y in truth if covered_at + 0.7 < t < covered_at + 1.0]
    assert still and math.dist(still[0], still[-1]) < 0.002, 'the robot moved while its marker was covered'
    # Seen again: odom resumes and the path is completed.
    assert ros_node.spin_until(lambda: progress and progress[-1].done, timeout=30), progress[-1:]
    assert any(t > covered_at + 1.0 for t in odom)
    for node in reversed(nodes):
        assert 'Traceback' not in node.output(), node.output()[-2000:]
    for node in [*others, tracker, emulator, sim]:
        assert node.stop() == 0, node.output()[-2000:]


@pytest.mark.parametrize('policy', ['stop', 'open_loop'])
def test_follower_lost_track_policy(start_node, ros_node, policy):
    follower = start_node('path_follower', '--ros-args', '-p', f'lost_track_policy:={policy}',
                          '-p', 'open_loop_max_s:=0.6', '-p', 'odom_timeout:=0.3')
    follower.wait_for_output('started', timeout=30)
    robot = Unicycle(ros_node)
    path = ros_node.create_publisher(PathMsg, 'path', 10)
    assert ros_node.spin_until(lambda: path.get_subscription_count() > 0, timeout=10)
    robot.run(0.3)
    path.publish(path_message([[0.0, 0.0], [0.5, 0.0]], ros_node.get_clock().now().to_msg()))
    robot.run(1.0)
    assert robot.command.linear.x > 0.01
    odom_stopped = robot.last_odom_sent
    ros_node.spin_for(1.5)  # no odom: the camera lost the robot
    # Driving for odom_timeout (0.3 s) with stop, 0.3 + 0.6 s with open_loop after the last odom sent, timed by
    # the arrivals of cmd_vel: the first stop not before that time (but 20 ms for the order of the clock
    # readings), the last drive not after it by more than a 20 Hz period and the delivery both ways. (A count
    # of the driving commands depends on how often a loaded machine runs the follower's timer: 10 of the
    # nominal 18 once at load 11.)
    arrivals = [(t - odom_stopped, command.linear.x > 0) for t, command in zip(robot.command_times, robot.commands)
                if t > odom_stopped]
    driving_s = max((t for t, driving in arrivals if driving), default=0.0)
    first_stop_s = min((t for t, driving in arrivals if not driving), default=float('inf'))
    assert robot.command.linear.x == 0.0, f'{policy}: still driving 1.5 s after odom stopped'
    if policy == 'stop':
        assert follower.wait_for_output('robot stopped', timeout=2)
        assert first_stop_s >= 0.28 and driving_s <= 0.45, (first_stop_s, driving_s)
    else:
        assert follower.wait_for_output('open loop on the last command', timeout=2)
        assert first_stop_s >= 0.88 and 0.35 <= driving_s <= 1.1, (first_stop_s, driving_s)
    robot.run(5.0, until=lambda: robot.command.linear.x > 0.01)
    assert robot.command.linear.x > 0.01, f'{policy}: did not resume when odom came back'
    assert follower.stop() == 0


def test_extrapolate_carries_a_pose_along_its_arc():
    from robot_control.pursuit import extrapolate

    # 60 mm/s on a 50 mm circle (1.2 rad/s), 0.1 s on: the midpoint heading keeps it on the circle to 10 um
    # (it steps the arc length along the chord).
    x, y, yaw = extrapolate((0.0, 0.0, 0.0), 0.06, 0.0, 1.2, 0.1)
    angle = 0.12
    assert (x, y) == pytest.approx((0.05 * math.sin(angle), 0.05 * (1 - math.cos(angle))), abs=1e-5)
    assert yaw == pytest.approx(angle)
    assert extrapolate((1.0, 2.0, 0.5), 0.0, 0.0, 0.0, 0.3) == (1.0, 2.0, 0.5)
