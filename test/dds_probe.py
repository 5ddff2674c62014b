"""A DDS participant in a process of its own that tries to use the robot, for the lab network tests.

    python test/dds_probe.py --seconds MAX --publish cmd_vel|drive_command|nothing [--frequency 333]
                             [--until-applied F | --until-commanded F [--linger S]]

It subscribes to odom, drive_command and actuation, publishes what --publish says at 20 Hz until MAX seconds
have passed, SIGINT or SIGTERM arrives, or (--until-...) S seconds after it saw the driver apply (actuation)
or someone command (drive_command) frequency F (it says so on a JSON line of its own, {"event": ...}), and
prints one JSON line at the end: how many messages of each topic it saw, when it first saw odom and its publisher, the
frequencies commanded (drive_command) and applied by the driver (actuation), and how far the robot moved. The environment chooses its DDS
profile and certificates, so the same probe is an operator's laptop or an intruder.
"""
import argparse
import json
import math
import signal
import threading
import time

import rclpy
from rclpy.signals import SignalHandlerOptions
from geometry_msgs.msg import Twist
from msg_defs.msg import DriveCommand
from nav_msgs.msg import Odometry

PUBLISH_PERIOD_S = 0.05


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument('--seconds', type=float, required=True)
    parser.add_argument('--publish', choices=('cmd_vel', 'drive_command', 'nothing'), default='nothing')
    parser.add_argument('--frequency', type=float, default=333.0, help='drive_command frequency: its signature')
    parser.add_argument('--name', default='dds_probe')
    parser.add_argument('--until-applied', type=float, help='stop once actuation shows this frequency')
    parser.add_argument('--until-commanded', type=float, help='stop once drive_command shows this frequency')
    parser.add_argument('--linger', type=float, default=0.0, help='seconds to go on after the --until-... event')
    options = parser.parse_args()

    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    stop = threading.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: stop.set())
    started = time.monotonic()
    node = rclpy.create_node(options.name)
    seen = {'odom': 0, 'drive_command': 0, 'actuation': 0}
    first = {}
    poses = []
    applied, commanded = set(), set()

    def count(topic):
        def callback(message):
            seen[topic] += 1
            first.setdefault(topic, round(time.monotonic() - started, 3))
            if topic == 'odom':
                poses.append((message.pose.pose.position.x, message.pose.pose.position.y))
            if topic == 'actuation' and message.enable:
                applied.add(round(message.frequency_hz, 1))
            if topic == 'drive_command':
                commanded.add(round(message.frequency_hz, 1))
        return callback

    node.create_subscription(Odometry, 'odom', count('odom'), 10)
    node.create_subscription(DriveCommand, 'drive_command', count('drive_command'), 10)
    node.create_subscription(DriveCommand, 'actuation', count('actuation'), 10)
    if options.publish == 'cmd_vel':
        publisher = node.create_publisher(Twist, 'cmd_vel', 10)
        message = Twist()
        message.linear.x, message.angular.z = 0.06, 1.0
    elif options.publish == 'drive_command':
        publisher = node.create_publisher(DriveCommand, 'drive_command', 10)
        message = DriveCommand(ac_amplitude_vpp=400.0, frequency_hz=options.frequency, bias_v=200.0,
                               waveform=DriveCommand.WAVEFORM_SQUARE, enable=True)
        message.header.frame_id = 'base_link'
    else:
        publisher = message = None
    odom_publisher_found = None
    condition_met = False
    end = started + options.seconds
    next_publish = started
    while time.monotonic() < end and not stop.is_set():
        if not condition_met and (options.until_applied in applied or options.until_commanded in commanded):
            condition_met = True
            end = min(end, time.monotonic() + options.linger)
            print(json.dumps({'event': 'condition met', 'at_s': round(time.monotonic() - started, 3)}), flush=True)
        if odom_publisher_found is None and node.count_publishers('odom') > 0:
            odom_publisher_found = round(time.monotonic() - started, 3)
        if publisher is not None and time.monotonic() >= next_publish:
            if options.publish == 'drive_command':
                message.header.stamp = node.get_clock().now().to_msg()
            publisher.publish(message)
            next_publish += PUBLISH_PERIOD_S
        rclpy.spin_once(node, timeout_sec=0.01)
    moved = math.dist(poses[0], poses[-1]) if len(poses) > 1 else 0.0
    print(json.dumps({'seen': seen, 'first_s': first, 'odom_publisher_found_s': odom_publisher_found,
                      'applied_frequencies_hz': sorted(applied), 'commanded_frequencies_hz': sorted(commanded),
                      'moved_m': moved, 'ran_s': round(time.monotonic() - started, 3),
                      'nodes': sorted(node.get_node_names())}), flush=True)
    node.destroy_node()
    rclpy.shutdown()


if __name__ == '__main__':
    main()
