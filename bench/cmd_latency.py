"""Benchmark: cmd_vel -> drive_command latency through controller_node over DDS on loopback.

    scripts/ensure_venv.sh && source scripts/ros_env.sh && python bench/cmd_latency.py [--seconds 5]

Starts controller_node with stamped:=true; this process publishes TwistStamped commands at 50 Hz and then at
1 kHz, each stamped with the time it is sent, and measures, for every drive_command that carries such a stamp
(the controller maps each cmd_vel at once and keeps the command's stamp), the time from sending to arrival.
Target: p99 < 2 ms. The last line holds the figures.
"""
import argparse
import os
import subprocess
import sys
import time

import numpy as np
import rclpy
from geometry_msgs.msg import TwistStamped
from msg_defs.msg import DriveCommand
from rclpy.qos import QoSProfile


def stamp_ns(stamp) -> int:
    return stamp.sec * 1_000_000_000 + stamp.nanosec


def measure(node, publisher, sent_stamps, latencies, rate_hz, seconds):
    latencies.clear()
    period = 1.0 / rate_hz
    command = TwistStamped()
    command.twist.linear.x = 0.06
    command.twist.angular.z = 1.0
    next_send = time.monotonic()
    end = next_send + seconds
    sent = 0
    while time.monotonic() < end:
        now = time.monotonic()
        if now >= next_send:
            command.header.stamp = node.get_clock().now().to_msg()
            sent_stamps.add(stamp_ns(command.header.stamp))
            publisher.publish(command)
            sent += 1
            next_send += period
        rclpy.spin_once(node, timeout_sec=max(0.0, min(period, next_send - time.monotonic())))
    settle = time.monotonic() + 0.2
    while time.monotonic() < settle:
        rclpy.spin_once(node, timeout_sec=0.01)
    return sent, np.array(latencies) * 1e3


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[1])
    parser.add_argument('--seconds', type=float, default=5.0, help='measuring time per input rate')
    args = parser.parse_args()

    os.environ.setdefault('ROS_DOMAIN_ID', str(101 + os.getpid() % 100))
    controller = subprocess.Popen(['controller_node', '--ros-args', '-p', 'stamped:=true'],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    rclpy.init()
    node = rclpy.create_node('cmd_latency_bench')
    latencies = []
    sent_stamps = set()

    def on_drive(message):
        stamp = stamp_ns(message.header.stamp)
        if stamp in sent_stamps:
            sent_stamps.discard(stamp)  # the timer's repeats of the same command are not new arrivals
            latencies.append((node.get_clock().now().nanoseconds - stamp) * 1e-9)

    publisher = node.create_publisher(TwistStamped, 'cmd_vel', QoSProfile(depth=100))
    node.create_subscription(DriveCommand, 'drive_command', on_drive, QoSProfile(depth=1000))
    results = {}
    try:
        deadline = time.monotonic() + 60
        while (publisher.get_subscription_count() == 0 or node.count_publishers('drive_command') == 0) \
                and time.monotonic() < deadline:
            rclpy.spin_once(node, timeout_sec=0.1)
        measure(node, publisher, sent_stamps, latencies, 50, 1.0)  # warm-up
        for rate in (50, 1000):
            sent, ms = measure(node, publisher, sent_stamps, latencies, rate, args.seconds)
            if len(ms) == 0:
                sys.exit(f'cmd_latency: no stamped drive_command came back at {rate} Hz')
            results[rate] = ms
            print(f'input {rate} Hz: sent={sent} matched={len(ms)} p50_ms={np.percentile(ms, 50):.3f} '
                  f'p99_ms={np.percentile(ms, 99):.3f} max_ms={ms.max():.3f}')
    finally:
        controller.send_signal(2)
        controller.wait(10)
        node.destroy_node()
        rclpy.shutdown()
    print(' '.join(f'latency_{rate}hz_p50_ms={np.percentile(ms, 50):.3f} latency_{rate}hz_p99_ms='
                   f'{np.percentile(ms, 99):.3f}' for rate, ms in results.items()))


if __name__ == '__main__':
    main()
