"""path_follower over real DDS, with the robot stood in for by an ideal forward-only unicycle in the test.

The unicycle integrates the follower's cmd_vel and publishes odom, so what is tested is the node: path file
and Path topic input, progress and done, the final stop. The closed loop through the real controller, driver
and sim is test_control_closed_loop.py.
"""
import math
import time

import pytest

from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from nav_msgs.msg import Path as PathMsg

from msg_defs.msg import FollowProgress
from robot_control.path_msgs import path_message


class Unicycle:
    def __init__(self, ros_node, x=0.0, y=0.0, yaw=0.0):
        self.x, self.y, self.yaw = x, y, yaw
        self.command = Twist()
        self.commands = []
        self.command_times = []  # when each of commands arrived (time.monotonic)
        self.progress = []
        self.odom = ros_node.create_publisher(Odometry, 'odom', 10)
        ros_node.create_subscription(Twist, 'cmd_vel', self._on_cmd, 10)
        ros_node.create_subscription(FollowProgress, 'follow_progress', self.progress.append, 10)
        self.ros_node = ros_node

    def _on_cmd(self, message):
        self.command = message
        self.commands.append(message)
        self.command_times.append(time.monotonic())

    def run(self, seconds, until=None, dt=0.02):
        end = time.monotonic() + seconds
        while time.monotonic() < end and not (until and until()):
            v, omega = max(self.command.linear.x, 0.0), self.command.angular.z
            self.x += v * math.cos(self.yaw) * dt
            self.y += v * math.sin(self.yaw) * dt
            self.yaw += omega * dt
            message = Odometry()
            message.header.frame_id, message.child_frame_id = 'odom', 'base_link'
            message.pose.pose.position.x, message.pose.pose.position.y = self.x, self.y
            message.pose.pose.orientation.z, message.pose.pose.orientation.w = math.sin(self.yaw / 2), math.cos(self.yaw / 2)
            self.odom.publish(message)
            self.last_odom_sent = time.monotonic()
            self.ros_node.spin_for(dt)


def test_follows_a_path_file_reports_progress_and_stops_at_the_end(start_node, ros_node):
    node = start_node('path_follower', '--ros-args', '-p', 'path_file:=left_turn_90', '-p', 'speed:=0.1')
    node.wait_for_output('started', timeout=30)
    robot = Unicycle(ros_node, x=1.0, y=-0.5, yaw=math.pi / 2)  # the path is placed at the robot's pose
    robot.run(10.0, until=lambda: any(p.done for p in robot.progress))
    node.wait_for_output(r'done: left_turn_90 .* cross-track RMS', timeout=5)
    assert any(p.active and 0.2 < p.fraction_complete < 0.8 for p in robot.progress)
    done = next(p for p in robot.progress if p.done)
    assert done.fraction_complete > 0.95 and not done.active
    # 75 mm ahead (+y here), then 75 mm to the robot's left (-x here).
    assert math.hypot(robot.x - 0.925, robot.y - (-0.425)) < 0.012
    robot.run(0.3)
    last = robot.commands[-1]
    assert last.linear.x == 0.0 and last.angular.z == 0.0, 'stopped at the end'


@pytest.fixture
def follower_on_path_topic(start_node, ros_node):
    """path_follower without a path file, the unicycle, and a publisher of paths it listens to:
    (node, robot, path_to(*points) that sends a Path in odom)."""
    node = start_node('path_follower', '--ros-args', '-p', 'speed:=0.1')
    node.wait_for_output('started', timeout=30)
    robot = Unicycle(ros_node)
    paths = ros_node.create_publisher(PathMsg, 'path', 10)
    assert ros_node.spin_until(lambda: paths.get_subscription_count() > 0, timeout=20)

    def path_to(*points):
        message = path_message(points, ros_node.get_clock().now().to_msg()) if points else PathMsg()
        paths.publish(message)

    robot.run(0.3)  # the follower sees odom before the path
    return node, robot, path_to


def test_a_new_path_topic_message_replaces_the_current_path(follower_on_path_topic):
    node, robot, path_to = follower_on_path_topic
    path_to((0, 0), (0.3, 0))
    robot.run(1.0)
    assert robot.progress[-1].active and 0.0 < robot.progress[-1].fraction_complete < 0.5
    x0 = robot.x
    path_to((x0, robot.y), (x0 + 0.05, 0.0), (x0 + 0.05, 0.05))
    robot.run(8.0, until=lambda: robot.progress and robot.progress[-1].done)
    assert robot.progress[-1].done
    assert math.hypot(robot.x - (x0 + 0.05), robot.y - 0.05) < 0.012, 'went to the new path end'
    assert node.output().count('following Path topic') == 2


def test_an_empty_path_cancels_the_current_one_and_stops_the_robot(follower_on_path_topic):
    node, robot, path_to = follower_on_path_topic
    path_to((0.0, 0.0), (0.3, 0.0))
    robot.run(1.0)
    assert robot.command.linear.x > 0
    path_to()  # an empty Path
    robot.run(0.5)
    node.wait_for_output('empty Path: .* cancelled, robot stopped', timeout=5)
    x = robot.x
    robot.run(0.5)
    assert robot.command.linear.x == 0.0 and robot.x == x
    assert not robot.progress[-1].active and not robot.progress[-1].done


@pytest.fixture
def follower_and_client(start_node, ros_node):
    """path_follower without a path file, the unicycle, and a FollowPath client in the test: (node, robot, client)."""
    from robot_control.follow_path_client import FollowPathClient

    node = start_node('path_follower', '--ros-args', '-p', 'speed:=0.1')
    node.wait_for_output('started', timeout=30)
    robot = Unicycle(ros_node)
    client = FollowPathClient(ros_node)
    assert ros_node.spin_until(client.server_ready, timeout=20)
    robot.run(0.3)  # the follower sees odom before the goal
    return node, robot, client


def test_a_follow_path_goal_reports_feedback_and_ends_with_its_tracking_result(follower_and_client, ros_node):
    from action_msgs.msg import GoalStatus
    from rclpy.qos import DurabilityPolicy, QoSProfile

    node, robot, client = follower_and_client
    plans = []
    ros_node.create_subscription(PathMsg, 'plan', plans.append, QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL))
    fractions = []
    sent = client.send(path_message([(0.0, 0.0), (0.1, 0.0), (0.1, 0.05)], ros_node.get_clock().now().to_msg()))
    robot.run(10.0, until=lambda: (fractions.append(sent.feedback.fraction_complete) if sent.feedback else None) or sent.done)
    assert sent.accepted and sent.status == GoalStatus.STATUS_SUCCEEDED and sent.completed, sent
    result = sent.result
    assert 0.0 < result.rms_cross_track_error_m <= result.max_cross_track_error_m < 0.01, result
    assert result.path_length_m == pytest.approx(0.15) and result.duration_s > 1.0, result
    assert sent.feedback_count > 10 and any(0.2 < f < 0.8 for f in fractions), fractions
    assert fractions == sorted(fractions), 'progress only grows'
    assert math.hypot(robot.x - 0.1, robot.y - 0.05) < 0.012
    assert plans and [(p.pose.position.x, p.pose.position.y) for p in plans[-1].poses] == [(0.0, 0.0), (0.1, 0.0), (0.1, 0.05)]
    assert robot.commands[-1].linear.x == 0.0


def test_a_goal_in_an_unknown_frame_is_refused_a_new_goal_aborts_the_current_one_and_cancel_stops_the_robot(
        follower_and_client, ros_node):
    from action_msgs.msg import GoalStatus

    node, robot, client = follower_and_client
    refused = client.send(path_message([(0.0, 0.0), (0.1, 0.0)], ros_node.get_clock().now().to_msg(), 'map'))
    assert ros_node.spin_until(lambda: refused.done, timeout=5)
    assert refused.accepted is False and refused.status_name == 'rejected'
    node.wait_for_output("follow_path goal in frame 'map' refused", timeout=2)
    first = client.send(path_message([(0.0, 0.0), (0.5, 0.0)], ros_node.get_clock().now().to_msg()))
    robot.run(1.0)
    assert first.accepted and not first.done and robot.command.linear.x > 0
    second = client.send(path_message([(robot.x, robot.y), (robot.x + 0.5, 0.0)], ros_node.get_clock().now().to_msg()))
    robot.run(1.0, until=lambda: first.done)
    assert first.status == GoalStatus.STATUS_ABORTED and not first.completed
    assert 'replaced by follow_path goal' in first.result.message
    robot.run(0.5)
    assert second.accepted and not second.done and robot.command.linear.x > 0
    cancelling = client.cancel(second)
    assert ros_node.spin_until(cancelling.done, timeout=5)
    robot.run(1.0, until=lambda: second.done)
    assert second.status == GoalStatus.STATUS_CANCELED and not second.completed
    x = robot.x
    robot.run(0.5)
    assert robot.command.linear.x == 0.0 and robot.command.angular.z == 0.0 and robot.x == x, 'stopped'
    node.wait_for_output('goal cancelled, robot stopped', timeout=2)
