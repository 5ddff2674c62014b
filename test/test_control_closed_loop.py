"""One closed-loop run of issue 5 over real DDS: sim_node, driver_node (mode sim) and controller_node (feedback
on) as processes; cmd_vel v = 0.06 m/s, omega = +2 then -2 rad/s for 5 s each turns counterclockwise, then
clockwise, on a circle of 30 mm +- 15 % (robot_sim.gait's circle fit on odom after a 1.5 s transient).
bench/control_tracking.py runs the whole acceptance (straight heading, envelope, square, figure-8)."""
import time

import pytest
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from std_srvs.srv import Trigger

from robot_control.path_files import yaw_of
from robot_control.track_metrics import drive_metrics
from robot_sim.presets import load_robot

SPEED_M_S, SECONDS, TRANSIENT_S = 0.06, 5.0, 1.5
TARGET_RADIUS_MM, TOLERANCE = 30.0, 0.15


@pytest.fixture
def stack(start_node, ros_node):
    nodes = [start_node('sim_node'), start_node('driver_node', '--ros-args', '-p', 'mode:=sim', '-p', 'autostart:=true'),
             start_node('controller_node', '--ros-args', '-p', 'feedback:=true')]
    for node in nodes:
        node.wait_for_output('started', timeout=30)
    odom = []
    ros_node.create_subscription(Odometry, 'odom', lambda m: odom.append(m), 50)
    publisher = ros_node.create_publisher(Twist, 'cmd_vel', 10)
    reset = ros_node.create_client(Trigger, 'reset')
    assert ros_node.spin_until(lambda: publisher.get_subscription_count() > 0 and odom and reset.service_is_ready()
                               and ros_node.count_subscribers('actuation') > 0, timeout=20)
    return odom, publisher, reset


def drive_circle(ros_node, stack, omega):
    """Reset the robot, send the cmd_vel at 20 Hz for SECONDS; the odom track (stamp, x, y, yaw) meanwhile."""
    odom, publisher, reset = stack
    future = reset.call_async(Trigger.Request())
    assert ros_node.spin_until(lambda: future.done(), timeout=5) and future.result().success
    ros_node.spin_for(0.3)
    command = Twist()
    command.linear.x, command.angular.z = SPEED_M_S, omega
    odom.clear()
    end = time.monotonic() + SECONDS
    while time.monotonic() < end:
        publisher.publish(command)
        ros_node.spin_for(0.05)
    publisher.publish(Twist())
    return [(m.header.stamp.sec + m.header.stamp.nanosec * 1e-9, m.pose.pose.position.x, m.pose.pose.position.y,
             yaw_of(m.pose.pose.orientation)) for m in odom]


def test_cmd_vel_turns_both_ways_on_the_requested_radius(ros_node, stack):
    body_length = load_robot('tethered').body_length_m
    measured = {}
    for omega, direction in ((2.0, 'ccw'), (-2.0, 'cw')):
        metrics = drive_metrics(drive_circle(ros_node, stack, omega), TRANSIENT_S, body_length)
        measured[direction] = (metrics['direction'], metrics['turn_radius_mm'])
    for direction, (seen, radius) in measured.items():
        assert seen == direction, measured
        assert radius == pytest.approx(TARGET_RADIUS_MM, rel=TOLERANCE), measured
