"""Measures driver_node's safety timings over real DDS: watchdog latency and reconnect time.

Run from a shell that sourced scripts/ros_env.sh:  python bench/driver_timing.py [--trials 10]
- watchdog: commands at 20 Hz stop; time until actuation says enable=false (command_timeout 0.5 s).
- reconnect: board_emulator (pty, --link) killed and started again after an outage; time from its return until
  driver_node reports the second connection (default backoff 0.2 s doubling to 2 s).
Prints figures; asserts nothing.
"""
import argparse
import os
import random
import signal
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

os.environ.setdefault('ROS_DOMAIN_ID', str(random.randint(120, 200)))

import rclpy  # noqa: E402  (after the domain is chosen)
from diagnostic_msgs.msg import DiagnosticArray  # noqa: E402
from msg_defs.msg import DriveCommand  # noqa: E402


class Probe:
    def __init__(self):
        self.node = rclpy.create_node('driver_timing_probe')
        self.actuation = []
        self.connects = None
        self.command = None
        self.last_sent = None
        self.publisher = self.node.create_publisher(DriveCommand, 'drive_command', 10)
        self.node.create_subscription(DriveCommand, 'actuation', lambda m: self.actuation.append((time.monotonic(), m.enable)), 50)
        self.node.create_subscription(DiagnosticArray, 'diagnostics', self._diagnostics, 50)
        self.node.create_timer(0.05, self._publish)

    def _publish(self):
        if self.command is not None:
            self.publisher.publish(self.command)
            self.last_sent = time.monotonic()

    def _diagnostics(self, array):
        for status in array.status:
            for value in status.values:
                if status.name == 'driver_node: device' and value.key == 'connects':
                    self.connects = int(value.value)

    def spin_for(self, seconds):
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            rclpy.spin_once(self.node, timeout_sec=0.005)

    def spin_until(self, predicate, timeout):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and not predicate():
            rclpy.spin_once(self.node, timeout_sec=0.005)
        if not predicate():
            raise RuntimeError('timed out')


def start(*command):
    return subprocess.Popen(list(command), stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)


def stop(process, sig=signal.SIGINT):
    process.send_signal(sig)
    process.wait(5)


def watchdog(probe, trials):
    driver = start('driver_node')
    on = DriveCommand(ac_amplitude_vpp=400.0, frequency_hz=410.0, waveform='square', enable=True)
    latencies = []
    try:
        probe.spin_until(lambda: probe.publisher.get_subscription_count() > 0 and probe.actuation, 20.0)
        for _ in range(trials):
            probe.command = on
            probe.spin_until(lambda: probe.actuation[-1][1], 5.0)
            probe.spin_for(0.3)
            probe.command = None
            stopped = probe.last_sent
            probe.spin_until(lambda: not probe.actuation[-1][1], 5.0)
            latencies.append(next(t for t, enable in probe.actuation if t > stopped and not enable) - stopped)
    finally:
        stop(driver)
    print(f'watchdog latency over DDS, {trials} trials (command_timeout 500 ms, control period 20 ms): '
          f'min {1000 * min(latencies):.0f} ms, median {1000 * statistics.median(latencies):.0f} ms, '
          f'max {1000 * max(latencies):.0f} ms')


def reconnect(probe, trials, outage_s):
    link = Path(tempfile.mkdtemp()) / 'board'
    board = start('board_emulator', '--link', str(link))
    board.stdout.readline()
    driver = start('driver_node', '--ros-args', '-p', 'mode:=real', '-p', 'device:=board', '-p', f'port:={link}')
    times = []
    try:
        probe.spin_until(lambda: probe.connects == 1, 20.0)
        for trial in range(trials):
            board.kill()
            board.wait()
            probe.spin_for(outage_s)
            returned = time.monotonic()
            board = start('board_emulator', '--link', str(link))
            board.stdout.readline()
            probe.spin_until(lambda: probe.connects == trial + 2, 10.0)
            times.append(time.monotonic() - returned)
    finally:
        stop(driver)
        stop(board, signal.SIGTERM)
    print(f'reconnect after a {outage_s:.1f} s outage, {trials} trials (backoff 0.2 s doubling to 2 s): '
          f'min {1000 * min(times):.0f} ms, median {1000 * statistics.median(times):.0f} ms, '
          f'max {1000 * max(times):.0f} ms')


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--trials', type=int, default=10)
    args = parser.parse_args()
    rclpy.init()
    probe = Probe()
    try:
        watchdog(probe, args.trials)
        for outage in (0.5, 3.0):
            reconnect(probe, max(3, args.trials // 3), outage)
    finally:
        probe.node.destroy_node()
        rclpy.shutdown()


if __name__ == '__main__':
    main()
