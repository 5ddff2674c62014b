"""Benchmark: cmd_vel -> drive_command latency through controller_node over DDS on loopback, and where it goes.

    scripts/ensure_venv.sh && source scripts/ros_env.sh && python bench/cmd_latency.py [--seconds 5]

Starts controller_node with stamped:=true; this process publishes TwistStamped commands at 50 Hz and then at
1 kHz, each stamped with the time it is sent, and measures, for every drive_command that carries such a stamp
(the controller maps each cmd_vel at once and keeps the command's stamp), the time from sending to arrival.
Target: p99 < 2 ms. The last line holds the figures.

The breakdown (each figure a p50 and p99 over the same run):
- `latency`: send -> this process's callback (the target's figure; it includes this process's own wake-up);
- `arrived`: send -> the reply's reception by DDS in this process (the sample's received_timestamp), so without
  this process's executor;
- `answered`: send -> the controller's publish (the reply's source_timestamp): the way there, the controller's
  wake-up, its callback and its publish;
- the same for `echo` nodes: the smallest node that answers a TwistStamped with a DriveCommand carrying its
  stamp, spun as node_runner spins nodes (`--echo-executor single`: rclpy's SingleThreadedExecutor, `events`:
  rclpy.experimental.EventsExecutor): the floor of DDS and rclpy without any work;
- in this process, without DDS: the controller's cmd_vel callback, the lookup alone, and publish alone.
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


def measure(node, publisher, sent_stamps, samples, rate_hz, seconds):
    for series in samples.values():
        series.clear()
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
    return sent, {name: np.array(series) * 1e3 for name, series in samples.items()}


def percentiles(ms) -> str:
    return f'p50_ms={np.percentile(ms, 50):.3f} p99_ms={np.percentile(ms, 99):.3f}'


def run_target(label, command, seconds, rates):
    """Start command (a node answering stamped cmd_vel on drive_command), measure at each rate."""
    target = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    node = rclpy.create_node(f'cmd_latency_bench_{label}')
    samples = {'latency': [], 'arrived': [], 'answered': []}
    sent_stamps = set()

    def on_drive(message, info):
        stamp = stamp_ns(message.header.stamp)
        if stamp in sent_stamps:
            sent_stamps.discard(stamp)  # the timer's repeats of the same command are not new arrivals
            samples['latency'].append((node.get_clock().now().nanoseconds - stamp) * 1e-9)
            samples['arrived'].append((info['received_timestamp'] - stamp) * 1e-9)
            samples['answered'].append((info['source_timestamp'] - stamp) * 1e-9)

    publisher = node.create_publisher(TwistStamped, 'cmd_vel', QoSProfile(depth=100))
    node.create_subscription(DriveCommand, 'drive_command', on_drive, QoSProfile(depth=1000))
    results = {}
    try:
        deadline = time.monotonic() + 60
        while (publisher.get_subscription_count() == 0 or node.count_publishers('drive_command') == 0) \
                and time.monotonic() < deadline:
            rclpy.spin_once(node, timeout_sec=0.1)
        measure(node, publisher, sent_stamps, samples, 50, 1.0)  # warm-up
        for rate in rates:
            sent, ms = measure(node, publisher, sent_stamps, samples, rate, seconds)
            if len(ms['latency']) == 0:
                sys.exit(f'cmd_latency: no stamped drive_command came back from {label} at {rate} Hz')
            results[rate] = ms
            print(f'{label} input {rate} Hz: sent={sent} matched={len(ms["latency"])} '
                  + ' '.join(f'{name}_{percentiles(series)}' for name, series in ms.items())
                  + f' max_ms={ms["latency"].max():.3f}', flush=True)
    finally:
        target.send_signal(2)
        target.wait(10)
        node.destroy_node()
    return results


def in_process_costs(repeats=2000):
    """The controller's cmd_vel callback, the lookup and publish, timed in this process (no DDS in between)."""
    from robot_control.controller_node import ControllerNode

    context = rclpy.Context()
    rclpy.init(context=context, args=['--ros-args', '-p', 'stamped:=true', '--log-level', 'error'])
    controller = ControllerNode(context=context)
    command = TwistStamped()
    command.twist.linear.x = 0.06
    command.twist.angular.z = 1.0
    message = DriveCommand()

    def callback():
        command.header.stamp = controller.get_clock().now().to_msg()
        controller._on_stamped_twist(command)

    phases = {'callback': callback,
              'lookup': lambda: controller.lookup.command(0.06, 1.0),
              'publish': lambda: controller.publisher.publish(message)}
    costs = {}
    for name, phase in phases.items():
        phase()
        times = np.empty(repeats)
        for index in range(repeats):
            start = time.perf_counter_ns()
            phase()
            times[index] = time.perf_counter_ns() - start
        costs[name] = times * 1e-6
    controller.destroy_node()
    rclpy.shutdown(context=context)
    return costs


def echo(executor_kind):
    """A node that answers each TwistStamped on cmd_vel with a DriveCommand of the same stamp, nothing else."""
    from rclpy.executors import SingleThreadedExecutor

    rclpy.init()
    node = rclpy.create_node('echo_node')
    publisher = node.create_publisher(DriveCommand, 'drive_command', 10)
    reply = DriveCommand()

    def on_twist(message):
        reply.header.stamp = message.header.stamp
        publisher.publish(reply)

    node.create_subscription(TwistStamped, 'cmd_vel', on_twist, 10)
    if executor_kind == 'events':
        from rclpy.experimental import EventsExecutor
        executor = EventsExecutor()
    else:
        executor = SingleThreadedExecutor()
    executor.add_node(node)
    try:
        while rclpy.ok():
            executor.spin_once(timeout_sec=0.05)  # as footpad_robot.node_runner spins
    except KeyboardInterrupt:
        pass
    rclpy.try_shutdown()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[1])
    parser.add_argument('--seconds', type=float, default=5.0, help='measuring time per input rate')
    parser.add_argument('--no-breakdown', action='store_true', help='only the controller, as before')
    parser.add_argument('--echo', choices=('single', 'events'), help=argparse.SUPPRESS)  # the echo target itself
    args = parser.parse_args()
    if args.echo:
        return echo(args.echo)

    os.environ.setdefault('ROS_DOMAIN_ID', str(101 + os.getpid() % 100))
    print(f'load average {os.getloadavg()}', flush=True)
    rclpy.init()
    targets = [('controller', ['controller_node', '--ros-args', '-p', 'stamped:=true'], (50, 1000))]
    if not args.no_breakdown:
        targets += [(f'echo_{kind}', [sys.executable, __file__, '--echo', kind], (50,)) for kind in ('single', 'events')]
    results = {label: run_target(label, command, args.seconds, rates) for label, command, rates in targets}
    rclpy.shutdown()
    if not args.no_breakdown:
        costs = in_process_costs()
        print('in process: ' + ' '.join(f'{name}_p50_ms={np.percentile(ms, 50):.3f} '
                                        f'{name}_p99_ms={np.percentile(ms, 99):.3f}' for name, ms in costs.items()))
    print(f'load average {os.getloadavg()}')
    print(' '.join(f'latency_{rate}hz_p50_ms={np.percentile(ms["latency"], 50):.3f} latency_{rate}hz_p99_ms='
                   f'{np.percentile(ms["latency"], 99):.3f}' for rate, ms in results['controller'].items()))


if __name__ == '__main__':
    sys.exit(main())
