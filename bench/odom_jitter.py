"""Benchmark: sim_node's odom publish rate and jitter over real DDS on loopback.

    scripts/ensure_venv.sh && source scripts/ros_env.sh && python bench/odom_jitter.py [--seconds 10]

Starts sim_node (its default parameters, publish_rate 100 Hz) and a driver-less `actuation` stream that keeps
the robot walking, so the integrator does its full work each period; subscribes to odom in this process and
measures the intervals between arrivals and between header stamps. Target: jitter (std of the arrival
intervals) < 1 ms. The last line holds the figures.

Arrivals are timed in this process's Python callback, so they include this process's own scheduling. To tell
the two ends apart the run also reports, from the DDS sample info, the jitter of the writer's source
timestamps (when sim_node published: the node's own timing) and of the reader's receive timestamps (when the
sample reached this process, before any Python ran).

On a machine whose cores are busy with other work the figures are set by the scheduler more than by the node
(the load average is printed first). Real-time scheduling shows what the node does when it gets the CPU on
time: `chrt -f 10 python bench/odom_jitter.py` (sim_node inherits the policy; needs CAP_SYS_NICE).
"""
import argparse
import os
import subprocess
import sys
import time

import numpy as np
import rclpy
from msg_defs.msg import DriveCommand
from nav_msgs.msg import Odometry


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[1])
    parser.add_argument('--seconds', type=float, default=10.0)
    args = parser.parse_args()

    os.environ.setdefault('ROS_DOMAIN_ID', str(101 + os.getpid() % 100))
    sim = subprocess.Popen(['sim_node'], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    rclpy.init()
    node = rclpy.create_node('odom_jitter_bench')
    arrivals, stamps, sources, receptions = [], [], [], []

    def on_odom(message, info):
        arrivals.append(time.monotonic())
        stamps.append(message.header.stamp.sec + 1e-9 * message.header.stamp.nanosec)
        sources.append(info['source_timestamp'] * 1e-9)
        receptions.append(info['received_timestamp'] * 1e-9)

    node.create_subscription(Odometry, 'odom', on_odom, 50)
    actuation = node.create_publisher(DriveCommand, 'actuation', 10)
    command = DriveCommand(ac_amplitude_vpp=500.0, frequency_hz=160.0, bias_v=-100.0, waveform='square', enable=True)
    node.create_timer(0.02, lambda: actuation.publish(command))
    try:
        deadline = time.monotonic() + 60
        while not arrivals and time.monotonic() < deadline:  # start-up: compile, discovery
            rclpy.spin_once(node, timeout_sec=0.05)
        for series in (arrivals, stamps, sources, receptions):
            series.clear()
        end = time.monotonic() + args.seconds
        while time.monotonic() < end:
            rclpy.spin_once(node, timeout_sec=0.01)
    finally:
        sim.send_signal(2)
        sim.wait(10)
        node.destroy_node()
        rclpy.shutdown()
    if len(arrivals) < 3:
        sys.exit(f'odom_jitter: only {len(arrivals)} odom messages in {args.seconds} s')
    arrival_intervals = np.diff(arrivals) * 1e3
    stamp_intervals = np.diff(stamps) * 1e3
    rate = (len(arrivals) - 1) / (arrivals[-1] - arrivals[0])
    # The machine's load during the run: jitter on a shared 2-core machine depends on it more than on the node.
    print(f'load_average_1min={os.getloadavg()[0]:.2f} cores={os.cpu_count()}')
    print(f'messages={len(arrivals)} mean_interval_ms={arrival_intervals.mean():.3f} '
          f'p99_interval_ms={np.percentile(arrival_intervals, 99):.3f} max_interval_ms={arrival_intervals.max():.3f}')
    print(f'publish_jitter_ms={np.diff(sources).std() * 1e3:.3f} (sim_node side, DDS source timestamps) '
          f'receive_jitter_ms={np.diff(receptions).std() * 1e3:.3f} (DDS receive timestamps, before Python)')
    print(f'odom_rate_hz={rate:.2f} jitter_ms={arrival_intervals.std():.3f} '
          f'stamp_jitter_ms={stamp_intervals.std():.3f}')


if __name__ == '__main__':
    main()
