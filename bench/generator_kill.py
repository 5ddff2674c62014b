"""Measures how fast the waveform generator's outputs go off when its driver dies, against scpi_emulator.

Run from a shell that sourced scripts/ros_env.sh:  python bench/generator_kill.py [--trials 5]
Each trial: scpi_emulator, then driver_node on it (device generator, through TCPIP0::127.0.0.1::<port>::SOCKET),
a probe drives 300 Vpp / 100 V over DDS (run_real.sh: cmd_vel to its controller_node) until both outputs are on,
then the driver goes, and a second pyvisa-py client polls :OUTP1? / :OUTP2? every 2 ms until both say OFF.
The time from the signal to that is printed for
  - SIGINT of driver_node (its own shutdown switches off: the baseline),
  - SIGKILL of driver_node (its guard process switches off),
  - SIGKILL of scripts/run_real.sh and of every node it started (its session; the guard keeps its own),
with the ratio of each median to the baseline's. Asserts nothing; the load average is printed beside.
"""
import argparse
import os
import random
import signal
import statistics
import subprocess
import time
from pathlib import Path

os.environ.setdefault('ROS_DOMAIN_ID', str(random.randint(120, 200)))

import pyvisa  # noqa: E402
import rclpy  # noqa: E402
from geometry_msgs.msg import Twist  # noqa: E402
from msg_defs.msg import DriveCommand  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
ON = DriveCommand(ac_amplitude_vpp=300.0, frequency_hz=160.0, bias_v=100.0, waveform='square', enable=True)
FORWARD = Twist()
FORWARD.linear.x = 0.02  # [m/s]


class Probe:
    def __init__(self):
        self.node = rclpy.create_node('generator_kill_probe')
        self.publishers = {DriveCommand: self.node.create_publisher(DriveCommand, 'drive_command', 10),
                           Twist: self.node.create_publisher(Twist, 'cmd_vel', 10)}
        self.command = None
        self.node.create_timer(0.05, self._publish)

    def _publish(self):
        if self.command is not None:
            self.publishers[type(self.command)].publish(self.command)

    def spin_until(self, predicate, timeout):
        deadline = time.monotonic() + timeout
        while not predicate():
            if time.monotonic() > deadline:
                raise RuntimeError('timed out')
            rclpy.spin_once(self.node, timeout_sec=0.01)


def descendants(pid):
    """Every process below pid, from /proc."""
    children = {}
    for entry in Path('/proc').iterdir():
        if entry.name.isdigit():
            try:
                parent = int((entry / 'stat').read_text().rsplit(')', 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                continue
            children.setdefault(parent, []).append(int(entry.name))
    found, todo = [], [pid]
    while todo:
        for child in children.get(todo.pop(), []):
            found.append(child)
            todo.append(child)
    return found


def trial(probe, manager, how, logs):
    emulator = subprocess.Popen(['scpi_emulator', '--port', '0'], stdout=subprocess.PIPE, text=True)
    emulator.stdout.readline()
    resource = emulator.stdout.readline().strip()
    log = open(logs / f'{how}-{time.monotonic_ns()}.log', 'wb')
    if how == 'run_real.sh SIGKILL':
        command = [str(ROOT / 'scripts/run_real.sh'), '--device', 'generator', '--port', resource]
    else:
        command = ['driver_node', '--ros-args', '-p', 'autostart:=true', '-p', 'mode:=real', '-p', 'device:=generator',
                   '-p', f'port:={resource}']
    driver = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    watcher = manager.open_resource(resource, read_termination='\n', write_termination='\n', timeout=1000)
    try:
        probe.command = FORWARD if how == 'run_real.sh SIGKILL' else ON
        probe.spin_until(lambda: watcher.query(':OUTP1?') == 'ON' == watcher.query(':OUTP2?'), 60.0)
        if how == 'SIGINT':
            targets, sig = [driver.pid], signal.SIGINT
        elif how == 'SIGKILL':
            targets, sig = [driver.pid], signal.SIGKILL
        else:  # the script and every node it started: its session (the guard has a session of its own)
            session = os.getsid(driver.pid)
            targets = [driver.pid] + [pid for pid in descendants(driver.pid) if _sid(pid) == session]
            sig = signal.SIGKILL
        started = time.monotonic()
        for pid in targets:
            os.kill(pid, sig)
        while not (watcher.query(':OUTP1?') == 'OFF' and watcher.query(':OUTP2?') == 'OFF'):
            if time.monotonic() - started > 10.0:
                return float('inf')
            time.sleep(0.002)
        return time.monotonic() - started
    finally:
        probe.command = None
        watcher.close()
        for pid in [driver.pid, *descendants(driver.pid)]:  # what is left of this trial (a guard exits by itself)
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        driver.wait()
        log.close()
        emulator.terminate()
        emulator.wait()
        emulator.stdout.close()


def _sid(pid):
    try:
        return os.getsid(pid)
    except ProcessLookupError:
        return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--trials', type=int, default=5)
    parser.add_argument('--logs', default='/tmp/generator_kill_logs')
    args = parser.parse_args()
    logs = Path(args.logs)
    logs.mkdir(parents=True, exist_ok=True)
    rclpy.init()
    probe = Probe()
    manager = pyvisa.ResourceManager('@py')
    results = {}
    try:
        for how in ('SIGINT', 'SIGKILL', 'run_real.sh SIGKILL'):
            results[how] = [trial(probe, manager, how, logs) for _ in range(args.trials)]
            times = ', '.join(f'{1000 * t:.0f}' for t in results[how])
            print(f'{how:>20}: outputs off after [{times}] ms', flush=True)
    finally:
        probe.node.destroy_node()
        rclpy.shutdown()
    baseline = statistics.median(results['SIGINT'])
    load = ', '.join(f'{value:.2f}' for value in os.getloadavg())
    print(f'generator outputs off (median of {args.trials}; x SIGINT baseline {1000 * baseline:.0f} ms; load {load}): '
          + '; '.join(f'{how} {1000 * statistics.median(t):.0f} ms = {statistics.median(t) / baseline:.2f}x, '
                      f'max {1000 * max(t):.0f} ms' for how, t in results.items()))


if __name__ == '__main__':
    main()
