"""Closed-loop acceptance of issue 5 over real DDS in simulation: cmd_vel radius accuracy and path tracking.

    scripts/ensure_venv.sh && source scripts/ros_env.sh && python bench/control_tracking.py \
        [--substrate paper] [--feedback true|false] [--lookahead 0.015] [--corner-radius 0.04] [--speed 0.06]

Starts sim_node, driver_node (mode sim), controller_node and path_follower as processes (their default
parameter files plus the options), in a ROS domain of its own (150 + pid % 50, outside the tests' 1..100),
on loopback DDS. Between runs the simulator is reset (robot back at the origin, at rest). Runs:

* cmd_vel v = 0.06 m/s, omega = +2.0 and -2.0 rad/s for 5 s each: direction and radius measured on the odom
  track after a 1.5 s transient with robot_sim.gait's circle fit (target 30 mm +- 15 %);
* omega = 0 for 3 s: heading change (target < 0.2 rad);
* a request outside the envelope (R = 3 mm): the controller's diagnostics must say saturated (WARN) and its
  log must hold the throttled warning;
* follow_path square_150mm and figure8_50mm: the RMS cross-track error path_follower reports (target < 5 mm).

One line per measurement, then a summary line. Exit code 0 when every target is met.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from std_srvs.srv import Trigger

from robot_control.path_files import yaw_of
from robot_control.track_metrics import drive_metrics, heading_change
from robot_sim.presets import load_robot

CIRCLE_SPEED_M_S, CIRCLE_OMEGA_RAD_S, CIRCLE_SECONDS, TRANSIENT_S = 0.06, 2.0, 5.0, 1.5
TARGET_RADIUS_MM, RADIUS_TOLERANCE = 30.0, 0.15
STRAIGHT_SECONDS, MAX_HEADING_CHANGE_RAD = 3.0, 0.2
OUTSIDE_ENVELOPE_OMEGA_RAD_S = 20.0  # R = 3 mm at 0.06 m/s, a tenth of the body length: tighter than any table turns
MAX_RMS_CROSS_TRACK_MM = 5.0
PATHS = ('square_150mm', 'figure8_50mm')
CMD_PERIOD_S = 0.05


class Stack:
    """The four nodes as processes, each logging to its own file."""

    def __init__(self, log_dir: Path, options):
        self.log_dir = log_dir
        self.processes = {}
        common = ['--ros-args', '-p', f'substrate:={options.substrate}']
        self._start('sim_node', *common)
        self._start('driver_node', '--ros-args', '-p', 'mode:=sim', '-p', 'autostart:=true')
        self._start('controller_node', *common, '-p', f'feedback:={options.feedback}')
        self._start('path_follower', '--ros-args', '-p', f'lookahead:={options.lookahead}',
                    '-p', f'corner_radius:={options.corner_radius}', '-p', f'speed:={options.speed}')

    def _start(self, name, *args):
        log = open(self.log_dir / f'{name}.log', 'wb')
        self.processes[name] = subprocess.Popen([name, *args], stdout=log, stderr=subprocess.STDOUT,
                                                start_new_session=True)

    def log(self, name) -> str:
        return (self.log_dir / f'{name}.log').read_text(errors='replace')

    def stop(self):
        for name in ('path_follower', 'controller_node', 'driver_node', 'sim_node'):
            process = self.processes[name]
            process.send_signal(2)
            try:
                process.wait(10)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()


class Probe:
    """This process's node: sends cmd_vel, records odom and the controller's diagnostics, resets the sim."""

    def __init__(self):
        self.node = rclpy.create_node('control_tracking_bench')
        self.cmd = self.node.create_publisher(Twist, 'cmd_vel', 10)
        self.odom = []  # (stamp [s], x, y, yaw)
        self.recording = False
        self.node.create_subscription(Odometry, 'odom', self._on_odom, 50)
        self.controller_status = []
        self.node.create_subscription(DiagnosticArray, 'diagnostics', self._on_diagnostics, 50)
        self.reset_client = self.node.create_client(Trigger, 'reset')

    def _on_odom(self, message):
        if self.recording:
            pose = message.pose.pose
            stamp = message.header.stamp.sec + message.header.stamp.nanosec * 1e-9
            self.odom.append((stamp, pose.position.x, pose.position.y, yaw_of(pose.orientation)))

    def _on_diagnostics(self, message):
        self.controller_status += [s for s in message.status if s.name.endswith('controller_node')]

    def spin_for(self, seconds):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            rclpy.spin_once(self.node, timeout_sec=0.01)

    def wait_for_graph(self, timeout=60.0):
        deadline = time.monotonic() + timeout
        self.recording = True
        while time.monotonic() < deadline:
            if self.cmd.get_subscription_count() >= 1 and self.odom and self.reset_client.service_is_ready() \
                    and self.node.count_subscribers('actuation') > 0:
                self.recording = False
                return
            rclpy.spin_once(self.node, timeout_sec=0.1)
        raise RuntimeError('the stack did not come up within 60 s (see the logs)')

    def reset(self):
        """The robot back at its start, at rest (after a zero command so nothing drives it on)."""
        self.drive(0.0, 0.0, 0.5)
        future = self.reset_client.call_async(Trigger.Request())
        rclpy.spin_until_future_complete(self.node, future, timeout_sec=5.0)
        if not (future.done() and future.result().success):
            raise RuntimeError('sim_node reset failed')
        self.spin_for(0.5)

    def drive(self, linear, angular, seconds):
        """Send this cmd_vel at 20 Hz for seconds; return the odom recorded meanwhile."""
        self.odom, self.recording = [], True
        message = Twist()
        message.linear.x, message.angular.z = float(linear), float(angular)
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.cmd.publish(message)
            self.spin_for(CMD_PERIOD_S)
        self.recording = False
        return list(self.odom)


def circle_run(probe, omega, body_length):
    probe.reset()
    metrics = drive_metrics(probe.drive(CIRCLE_SPEED_M_S, omega, CIRCLE_SECONDS), TRANSIENT_S, body_length)
    expected = 'ccw' if omega > 0 else 'cw'
    radius = metrics['turn_radius_mm']
    error = None if radius is None else radius / TARGET_RADIUS_MM - 1.0
    ok = metrics['direction'] == expected and error is not None and abs(error) <= RADIUS_TOLERANCE
    radius_text = 'none' if radius is None else f'{radius:.1f} mm ({error * 100:+.1f} %)'
    print(f'circle omega={omega:+.1f}: direction {metrics["direction"]} (want {expected}), radius {radius_text}, '
          f'speed {metrics["speed_mm_s"]:.1f} mm/s, yaw rate {math.radians(metrics["yaw_rate_deg_s"]):+.2f} rad/s '
          f'[target {TARGET_RADIUS_MM:.0f} mm +-{RADIUS_TOLERANCE:.0%}] {"PASS" if ok else "FAIL"}', flush=True)
    return ok, radius


def straight_run(probe):
    probe.reset()
    change = heading_change(probe.drive(CIRCLE_SPEED_M_S, 0.0, STRAIGHT_SECONDS))
    ok = abs(change) < MAX_HEADING_CHANGE_RAD
    print(f'straight omega=0: heading change {change:+.3f} rad over {STRAIGHT_SECONDS:.0f} s '
          f'[target < {MAX_HEADING_CHANGE_RAD}] {"PASS" if ok else "FAIL"}', flush=True)
    return ok, change


def envelope_run(probe, stack):
    probe.reset()
    probe.controller_status.clear()
    probe.drive(CIRCLE_SPEED_M_S, OUTSIDE_ENVELOPE_OMEGA_RAD_S, 2.5)
    warned = [s for s in probe.controller_status if s.level == DiagnosticStatus.WARN and 'saturated' in s.message]
    logged = 'tighter than the minimum' in stack.log('controller_node')
    ok = bool(warned) and logged
    note = warned[-1].message if warned else 'no WARN diagnostic'
    print(f'outside the envelope (R = {CIRCLE_SPEED_M_S / OUTSIDE_ENVELOPE_OMEGA_RAD_S * 1e3:.0f} mm): diagnostic '
          f'"{note}", warning logged: {logged} {"PASS" if ok else "FAIL"}', flush=True)
    return ok


def path_run(probe, name):
    probe.reset()
    result = subprocess.run(['follow_path', name, '--timeout', '90'], capture_output=True, text=True, timeout=120)
    lines = [line for line in result.stdout.splitlines() if line.startswith('{')]
    summary = json.loads(lines[-1]) if lines else {'completed': False, 'rms_cross_track_m': None}
    rms = summary.get('rms_cross_track_m')
    ok = bool(summary['completed']) and rms is not None and rms * 1e3 < MAX_RMS_CROSS_TRACK_MM
    rms_text = 'none' if rms is None else f'{rms * 1e3:.2f} mm'
    largest = summary.get('max_cross_track_m')
    print(f'path {name}: completed {summary["completed"]}, RMS cross-track {rms_text}, max '
          f'{"none" if largest is None else f"{largest * 1e3:.1f} mm"}, {summary.get("duration_s")} s '
          f'[target < {MAX_RMS_CROSS_TRACK_MM} mm] {"PASS" if ok else "FAIL"}', flush=True)
    probe.drive(0.0, 0.0, 0.3)
    return ok, rms


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--substrate', default='paper')
    parser.add_argument('--feedback', default='true', choices=('true', 'false'))
    parser.add_argument('--lookahead', type=float, default=0.015)
    parser.add_argument('--corner-radius', type=float, default=0.04)
    parser.add_argument('--speed', type=float, default=0.06, help='path speed [m/s]')
    parser.add_argument('--paths', nargs='*', default=list(PATHS))
    options = parser.parse_args()

    os.environ['ROS_DOMAIN_ID'] = str(150 + os.getpid() % 50)
    log_dir = Path(tempfile.mkdtemp(prefix='control_tracking.'))
    print(f'domain {os.environ["ROS_DOMAIN_ID"]}, substrate {options.substrate}, feedback {options.feedback}, '
          f'lookahead {options.lookahead} m, corner radius {options.corner_radius} m, path speed '
          f'{options.speed} m/s; logs in {log_dir}', flush=True)
    body_length = load_robot('tethered').body_length_m
    stack = Stack(log_dir, options)
    rclpy.init()
    probe = Probe()
    started = time.monotonic()
    try:
        probe.wait_for_graph()
        results = {}
        results['ccw'] = circle_run(probe, +CIRCLE_OMEGA_RAD_S, body_length)
        results['cw'] = circle_run(probe, -CIRCLE_OMEGA_RAD_S, body_length)
        results['straight'] = straight_run(probe)
        results['envelope'] = (envelope_run(probe, stack), None)
        for name in options.paths:
            results[name] = path_run(probe, name)
    finally:
        probe.drive(0.0, 0.0, 0.3)
        probe.node.destroy_node()
        rclpy.try_shutdown()
        stack.stop()
    passed = all(ok for ok, _ in results.values())

    def number(key, scale=1.0):
        value = results[key][1] if key in results else None
        return None if value is None else round(value * scale, 2)

    summary = {'all_passed': passed, 'feedback': options.feedback == 'true', 'substrate': options.substrate,
               'radius_ccw_mm': number('ccw'), 'radius_cw_mm': number('cw'),
               'heading_change_rad': number('straight'), 'envelope_reported': results['envelope'][0],
               **{f'rms_{name}_mm': number(name, 1e3) for name in options.paths},
               'wall_s': round(time.monotonic() - started, 1)}
    print('summary ' + json.dumps(summary), flush=True)
    return 0 if passed else 1


if __name__ == '__main__':
    sys.exit(main())
