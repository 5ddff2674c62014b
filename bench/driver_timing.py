"""Measures driver_node's safety timings over real DDS: watchdog, reconnect, e-stop, and the driver's death.

Run from a shell that sourced scripts/ros_env.sh:  python bench/driver_timing.py [--trials 10]
- watchdog: commands at 20 Hz stop; time until actuation says enable=false (command_timeout 0.5 s).
- reconnect: board_emulator (pty, --link) killed and started again after an outage; time from its return until
  driver_node reports the second connection (default backoff 0.2 s doubling to 2 s).
- e-stop: two drivers (robot1, robot2) driving; `data: true` on /estop; time until each one's actuation is
  stamped off, against the baseline of the same run: an enable=false drive_command to one driver, until its
  actuation is off (the ordinary command path).
- driver death (issue 11), from board_emulator's --output-log: SIGKILL of driver_node -> the board's HV off (its
  own 0.5 s watchdog); SIGKILL of scripts/run_real.sh alone -> HV off (its nodes get SIGTERM from the kernel, the
  driver switches off); SIGKILL of run_real.sh and every node at once -> HV off (the board's watchdog again).
Prints figures and the load average; asserts nothing.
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
from geometry_msgs.msg import Twist  # noqa: E402
from msg_defs.msg import DriveCommand  # noqa: E402
from rclpy.qos import DurabilityPolicy, QoSProfile  # noqa: E402
from std_msgs.msg import Bool  # noqa: E402

from robot_driver.board.output_log import read_output_log  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
AUTOSTART = ('-p', 'autostart:=true')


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
                if status.name.endswith('driver_node: device') and value.key == 'connects':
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
    driver = start('driver_node', '--ros-args', *AUTOSTART)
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
    driver = start('driver_node', '--ros-args', *AUTOSTART, '-p', 'mode:=real', '-p', 'device:=board', '-p', f'port:={link}')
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


def summary(values_s):
    return (f'min {1000 * min(values_s):.1f} ms, median {1000 * statistics.median(values_s):.1f} ms, '
            f'max {1000 * max(values_s):.1f} ms')


def stamp(message):
    return message.header.stamp.sec + 1e-9 * message.header.stamp.nanosec


def estop(probe, trials):
    """Two drivers in a fleet: /estop against an ordinary enable=false command, in one run."""
    drivers = [start('driver_node', '--ros-args', *AUTOSTART, '-r', f'__ns:=/robot{k}') for k in (1, 2)]
    heard = {k: [] for k in (1, 2)}
    for k in (1, 2):
        probe.node.create_subscription(DriveCommand, f'/robot{k}/actuation', heard[k].append, 50)
    commands = {k: probe.node.create_publisher(DriveCommand, f'/robot{k}/drive_command', 10) for k in (1, 2)}
    latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)  # as `ros2 topic pub` publishes
    estop_pub = probe.node.create_publisher(Bool, '/estop', latched)
    on = DriveCommand(ac_amplitude_vpp=400.0, frequency_hz=160.0, waveform='square', enable=True)
    state = {'command': on}

    def publish_commands():
        for publisher in commands.values():
            if state['command'] is not None:
                publisher.publish(state['command'])

    probe.node.create_timer(0.05, publish_commands)

    def first_off_after(k, since):
        return min((stamp(m) for m in heard[k] if stamp(m) > since and not m.enable), default=None)

    baseline, stopped = [], []
    try:
        probe.spin_until(lambda: all(heard[k] and heard[k][-1].enable for k in (1, 2)), 30.0)
        probe.spin_until(lambda: estop_pub.get_subscription_count() >= 4, 10.0)
        for _ in range(trials):
            state['command'] = on
            probe.spin_until(lambda: all(heard[k][-1].enable for k in (1, 2)), 5.0)
            probe.spin_for(0.2)
            sent = time.time()
            commands[1].publish(DriveCommand(enable=False))
            state['command'] = None
            probe.spin_until(lambda: first_off_after(1, sent) is not None, 5.0)
            baseline.append(first_off_after(1, sent) - sent)
            state['command'] = on
            probe.spin_until(lambda: all(heard[k][-1].enable for k in (1, 2)), 5.0)
            probe.spin_for(0.2)
            sent = time.time()
            estop_pub.publish(Bool(data=True))
            probe.spin_until(lambda: all(first_off_after(k, sent) is not None for k in (1, 2)), 5.0)
            stopped += [first_off_after(k, sent) - sent for k in (1, 2)]
            probe.spin_for(0.1)
            estop_pub.publish(Bool(data=False))
            probe.spin_for(0.1)
    finally:
        for driver in drivers:
            stop(driver)
    print(f'e-stop on /estop -> actuation stamped off, 2 drivers x {trials} trials: {summary(stopped)}; baseline '
          f'(enable=false drive_command -> actuation off): {summary(baseline)}; median ratio '
          f'{statistics.median(stopped) / statistics.median(baseline):.2f} (control period 20 ms)')


def hv_off_after(log, since, timeout=5.0):
    """When the board's log shows the output off after since [time.monotonic() s], and whether the host did it."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        records = read_output_log(log)
        off = next((r for r in records if r.time_s > since and not r.enable), None)
        if off is not None:
            return off.time_s - since
        time.sleep(0.02)
    raise RuntimeError('the board never switched off')


def board_on(log):
    records = read_output_log(log)
    return bool(records) and records[-1].enable and records[-1].ac_amplitude_vpp > 100.0


def wait_until(predicate, timeout, what):
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            raise RuntimeError(f'timed out: {what}')
        time.sleep(0.02)


def children(pid):
    found = []
    for entry in Path('/proc').iterdir():
        try:
            if entry.name.isdigit() and int((entry / 'stat').read_text().rsplit(')', 1)[1].split()[1]) == pid:
                if b'sleep' not in (entry / 'cmdline').read_bytes():
                    found.append(int(entry.name))
        except (OSError, IndexError, ValueError):
            continue
    return found


def driver_death(probe, trials):
    """SIGKILL of driver_node, of run_real.sh alone, and of run_real.sh with every node: time to the board off."""
    folder = Path(tempfile.mkdtemp())
    results = {'driver_node': [], 'run_real.sh alone': [], 'run_real.sh and every node': []}
    cmd_vel = probe.node.create_publisher(Twist, 'cmd_vel', 10)
    forward = Twist()
    forward.linear.x = 0.05
    for trial in range(trials):
        for case in results:
            log = folder / f'{trial}-{len(results[case])}-{case.split()[0]}.csv'
            board = start('board_emulator', '--tcp', '0', '--output-log', str(log))
            url = board.stdout.readline().strip()
            if case == 'driver_node':
                process = start('driver_node', '--ros-args', *AUTOSTART, '-p', 'mode:=real', '-p', 'device:=board',
                                '-p', f'port:={url}')
                probe.command = DriveCommand(ac_amplitude_vpp=400.0, frequency_hz=410.0, waveform='square',
                                             enable=True)
            else:
                process = subprocess.Popen([str(REPO / 'scripts' / 'run_real.sh'), '--device', 'board', '--port', url,
                                            '--logs', str(folder / 'logs')], stdout=subprocess.DEVNULL,
                                           stderr=subprocess.DEVNULL, start_new_session=True)
                probe.command = None
            timer = probe.node.create_timer(0.05, lambda: cmd_vel.publish(forward))
            try:
                deadline = time.monotonic() + 40.0
                while not board_on(log) and time.monotonic() < deadline:
                    probe.spin_for(0.05)
                nodes = children(process.pid) if case != 'driver_node' else []
                killed = time.monotonic()
                process.kill()
                if case == 'run_real.sh and every node':
                    for pid in nodes:
                        os.kill(pid, signal.SIGKILL)
                probe.spin_for(0.01)
                results[case].append(hv_off_after(log, killed))
            finally:
                probe.node.destroy_timer(timer)
                probe.command = None
                process.wait(10)
                for pid in (children(process.pid) if process.poll() is None else []):
                    os.kill(pid, signal.SIGKILL)
                stop(board, signal.SIGTERM)
                probe.spin_for(1.0)  # the nodes of a killed script finish their own shutdown
    for case, values in results.items():
        print(f'SIGKILL of {case} -> board HV off, {len(values)} trials: {summary(values)} (board watchdog 500 ms)')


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
        estop(probe, args.trials)
        driver_death(probe, max(3, args.trials // 3))
    finally:
        probe.node.destroy_node()
        rclpy.shutdown()
    print(f'load average: {" ".join(f"{load:.2f}" for load in os.getloadavg())}')


if __name__ == '__main__':
    main()
