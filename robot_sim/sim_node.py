"""sim_node: the robot dynamics (robot_sim.dynamics) in real time, actuation in, odom out.

Topics (relative, so a namespace per robot gives a fleet):
* subscribes `actuation` (msg_defs/DriveCommand, what the driver applies);
* publishes `odom` (nav_msgs/Odometry, frame_id odom, child_frame_id base_link, twist in base_link) at
  `publish_rate`: the pose (x, y, yaw of the CG; z, roll, pitch 0) and twist averaged over each publish period,
  one message per period (a late timer callback publishes the periods it missed), see robot_sim.realtime;
* publishes `/diagnostics` once a second and at once when actuation is refused, one status per robot;
* `/tf`: odom -> base_link of every robot with each odom message, and `/tf_static`: map -> odom and the
  robot's footprint, pads and gas sensor (footpad_robot.odom_tf; publish_tf, frame_prefix: robot k's frames are
  <ns_k>/odom, <ns_k>/base_link, ... in a fleet, so they never clash);
* `/clock` (rosgraph_msgs/Clock) each tick with publish_clock, or when real_time_factor is not 1, so
  use_sim_time nodes follow;
* service `reset` (std_srvs/Trigger): every robot back to its initial pose, at rest.

With `robots` a list of namespaces (e.g. [robot1, robot2, robot3]) one integrator simulates them all, robot k
on `<ns_k>/actuation`, `<ns_k>/odom` (status `/sim_node: <ns_k>` on /diagnostics), with its own `<ns_k>/reset` besides the
node's `reset` for all. Robot k (0-based) starts at (initial_x, initial_y + k * fleet_spacing, initial_yaw).
Each robot's odom frame is the simulated ground, so fleet poses are comparable, and map -> <ns_k>/odom is the
identity. Changed initial-pose
parameters take effect at the next reset.

No actuation, enable=false, or actuation older than `actuation_timeout`: the robot rests where it is (the
drive is off; the dynamics settle it, no drift). Refused actuation (NaN, inf, negative, outside
dynamics.COMMAND_RANGE, unknown waveform) is logged (at most once a second per robot) and reported on
diagnostics; the last good command stays, and ages. enable=false is never refused, whatever its other fields.

Time: stamps and /clock are the wall time at start (the system clock, whatever use_sim_time says) plus the
simulated time, so at real_time_factor 1 they agree with other nodes' clocks; they advance in whole publish periods, so consecutive odom stamps differ by
exactly real_time_factor / publish_rate (to the nanosecond rounding). The node paces itself on the steady clock, whatever
use_sim_time says.
"""
import math
import re
import sys
import time
from dataclasses import dataclass

import numpy as np

from builtin_interfaces.msg import Time
from nav_msgs.msg import Odometry
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rosgraph_msgs.msg import Clock as ClockMessage
from std_srvs.srv import Trigger

from footpad_robot.diagnostics import ERROR, OK, WARN, DiagnosticsPublisher, robot_hardware_id, status_name
from footpad_robot.frames import RobotGeometry, robot_namespace
from footpad_robot.node_runner import run_node
from footpad_robot.odom_cdr import OdometryBatch
from footpad_robot.odom_tf import TF_PARAMETERS, OdomTf
from footpad_robot.odometry import planar_covariance
from footpad_robot.parameters import REALTIME_PRIORITY_PARAMETER, ParameterSpec, declare_parameters
from footpad_robot.realtime_priority import apply_and_log
from msg_defs.msg import DriveCommand
from robot_sim.dynamics import CMD_BIAS, CMD_ENABLE, CMD_FREQ, CMD_SQUARE, CMD_VPP
from robot_sim.gait import DEFAULT_DT
from robot_sim.presets import load_params_row, load_robot
from robot_sim.realtime import RealTimeFleet, fleet_poses

PARAMETERS = [
    ParameterSpec('robot', 'string', 'robot preset name (config/robots) or path to a preset file', read_only=True),
    ParameterSpec('substrate', 'string', 'substrate preset name (config/substrates) or path', read_only=True),
    ParameterSpec('publish_rate', 'double', 'odom messages per wall-clock second [Hz] (per simulated second: '
                  'publish_rate / real_time_factor)', read_only=True, range=(1.0, 1000.0)),
    ParameterSpec('real_time_factor', 'double', 'simulated seconds per wall second; not 1: /clock is published',
                  read_only=True, range=(0.01, 100.0)),
    ParameterSpec('publish_clock', 'bool', 'publish /clock each tick, for nodes with use_sim_time (always when '
                  'real_time_factor is not 1)', read_only=True),
    ParameterSpec('robots', 'string[]', 'robot namespaces, one integrator for all; empty: one robot on this '
                  "node's own topics", read_only=True),
    ParameterSpec('initial_x', 'double', 'initial x of the (first) robot in odom [m]', range=(-100.0, 100.0)),
    ParameterSpec('initial_y', 'double', 'initial y of the (first) robot in odom [m]', range=(-100.0, 100.0)),
    ParameterSpec('initial_yaw', 'double', 'initial yaw of the robots, counterclockwise [rad]',
                  range=(-math.pi, math.pi)),
    ParameterSpec('fleet_spacing', 'double', 'robot k starts at initial_y + k * fleet_spacing [m]',
                  range=(0.0, 10.0)),
    ParameterSpec('actuation_timeout', 'double', 'actuation older than this: the robot rests [s]',
                  range=(0.01, 10.0)),
    ParameterSpec('threads', 'int', 'integrator threads for a large fleet (groups of 8 robots each; bench/sim_speed.py: '
                  '100 robots 3.2x real time on 1, 5.3x on 2)', read_only=True, range=(1, 64)),
    REALTIME_PRIORITY_PARAMETER,  # the world of a camera loop must keep to the wall clock the camera sees it on
] + TF_PARAMETERS
INITIAL_POSE_PARAMETERS = ('initial_x', 'initial_y', 'initial_yaw', 'fleet_spacing')
NAMESPACE = re.compile(r'^/?[A-Za-z][A-Za-z0-9_]*(/[A-Za-z][A-Za-z0-9_]*)*$')
ERROR_THROTTLE_S = 1.0
DIAGNOSTICS_PERIOD_S = 1.0
REFUSAL_SHOWN_S = 2.0  # diagnostics stay at ERROR this long after a refused actuation
# Odometry covariance (row-major 6x6 over x, y, z, roll, pitch, yaw). The simulation knows the planar pose
# exactly, but consumers (filters) need a positive definite matrix: a small variance on what is simulated
# (1 mm, 0.01 rad, 1 mm/s, 0.01 rad/s standard deviations), a large one on the dimensions odom does not carry.
POSE_COVARIANCE = planar_covariance(1e-6, 1e-6, 1e-4)
TWIST_COVARIANCE = planar_covariance(1e-6, 1e-6, 1e-4)


def robot_namespaces(names) -> list:
    """The robots parameter checked: valid, distinct namespaces; [''] (the node's own topics) when empty."""
    names = list(names)
    bad = [name for name in names if not NAMESPACE.match(name)]
    if bad:
        raise ValueError(f'robots: {bad} are not valid namespaces (letters, digits, _ and /, e.g. robot1)')
    if len(set(names)) != len(names):
        raise ValueError(f'robots: namespaces must be distinct, got {names}')
    return names or ['']


def _topic(namespace: str, name: str) -> str:
    return f'{namespace}/{name}' if namespace else name


@dataclass
class RobotTopics:
    """One simulated robot's topics and what the node reports about it."""
    namespace: str
    odom_publisher: object
    diagnostics: DiagnosticsPublisher
    refusals: int = 0            # refused actuation messages
    last_refusal: str = ''
    refused_at: float = -math.inf   # wall time since start of the last refusal [s]
    reported_at: float = -math.inf  # of the last error line
    reported_refusals: int = 0      # refusals counted in error lines so far
    resets_after_divergence: int = 0

    @property
    def label(self) -> str:
        return self.namespace or 'robot'


class SimNode(Node):
    def __init__(self):
        super().__init__('sim_node')
        self.parameters = p = declare_parameters(self, PARAMETERS)
        namespaces = robot_namespaces(p['robots'])
        row = load_params_row(p['robot'], p['substrate'])
        self.sim = RealTimeFleet([row] * len(namespaces), self._initial_poses(len(namespaces)), DEFAULT_DT,
                                 1.0 / p['publish_rate'], p['actuation_timeout'], p['real_time_factor'],
                                 p['threads'])
        self.sim.warm_up()
        self.add_post_set_parameters_callback(self._apply_parameters)
        self.tf = OdomTf(self, p)
        frames = self.tf.add_robots(namespaces, RobotGeometry.from_preset(load_robot(p['robot']), self.tf.gas_sensor_xyz))
        # Every robot's odom and the /tf message of all of them, serialized together each tick: building rclpy
        # messages for them was half of this node's work at rest (issue 16).
        self.odometry = OdometryBatch([(f.odom, f.base_link) for f in frames], POSE_COVARIANCE, TWIST_COVARIANCE)

        self.robots = []
        for index, namespace in enumerate(namespaces):
            self.create_subscription(DriveCommand, _topic(namespace, 'actuation'),
                                     lambda message, robot=index: self._on_actuation(robot, message), 10)
            self.robots.append(RobotTopics(
                namespace, self.create_publisher(Odometry, _topic(namespace, 'odom'), 10),
                DiagnosticsPublisher(self, f"simulated {robot_hardware_id(robot_namespace(self.get_namespace(), namespace))}",
                                     status_name(self, namespace.strip('/')))))
            if namespace:
                self.create_service(Trigger, _topic(namespace, 'reset'),
                                    lambda request, response, robot=index: self._on_reset(response, [robot]))
        self.create_service(Trigger, 'reset', lambda request, response: self._on_reset(response, None))
        self.clock_publisher = (self.create_publisher(ClockMessage, '/clock', 10)
                                if p['publish_clock'] or p['real_time_factor'] != 1.0 else None)
        self.last_tick = None
        self.driving = np.zeros(len(namespaces), dtype=bool)

        steady = Clock(clock_type=ClockType.STEADY_TIME)
        self.origin_ns = Clock(clock_type=ClockType.SYSTEM_TIME).now().nanoseconds
        self.start_wall = time.monotonic()
        self.wall_at_diagnostics, self.sim_at_diagnostics, self.skipped_at_diagnostics = 0.0, 0.0, 0.0
        self.create_timer(1.0 / p['publish_rate'], self._tick, clock=steady)
        self.create_timer(DIAGNOSTICS_PERIOD_S, self._publish_all_diagnostics, clock=steady)
        apply_and_log(self.get_logger(), p['realtime_priority'])
        listed = ', '.join(namespace or '(own topics)' for namespace in namespaces)
        self.get_logger().info(
            f"sim_node started: {len(namespaces)} robot(s) [{listed}], {p['robot']} on {p['substrate']}, "
            f"dt {DEFAULT_DT:g} s, odom at {p['publish_rate']:g} Hz, real_time_factor {p['real_time_factor']:g}, "
            f"/clock {'on' if self.clock_publisher else 'off'}, "
            f"TF {frames[0].odom} -> {frames[0].base_link}{' ...' if len(frames) > 1 else ''}"
            f"{'' if p['publish_tf'] else ' (not published: publish_tf false)'}")

    def _initial_poses(self, count):
        p = self.parameters
        return fleet_poses(count, p['initial_x'], p['initial_y'], p['initial_yaw'], p['fleet_spacing'])

    def _apply_parameters(self, parameters):
        self.parameters.update({parameter.name: parameter.value for parameter in parameters})
        self.sim.actuation_timeout = self.parameters['actuation_timeout']
        if any(parameter.name in INITIAL_POSE_PARAMETERS for parameter in parameters):
            self.sim.set_initial_poses(self._initial_poses(self.sim.size))

    def _wall(self) -> float:
        return time.monotonic() - self.start_wall

    # actuation in

    def _on_actuation(self, index: int, message: DriveCommand):
        wall = self._wall()
        problem = self.sim.command(index, message.ac_amplitude_vpp, message.frequency_hz, message.bias_v,
                                   message.waveform, message.enable, wall)
        if problem is None:
            return
        robot = self.robots[index]
        robot.refusals += 1
        robot.last_refusal, robot.refused_at = problem, wall
        if wall - robot.reported_at >= ERROR_THROTTLE_S:
            count = robot.refusals - robot.reported_refusals
            robot.reported_at, robot.reported_refusals = wall, robot.refusals
            self.get_logger().error(f'{robot.label}: actuation refused ({count} since the last report), the last '
                                    f'good command stays: {problem}')
            self._publish_diagnostics(index)

    # odom out

    def _stamp(self, sim_time: float) -> Time:
        nanoseconds = self.origin_ns + round(sim_time * 1e9)
        return Time(sec=nanoseconds // 1_000_000_000, nanosec=nanoseconds % 1_000_000_000)

    def _tick(self):
        # Every publish period gets its message, on an exact stamp grid: a late callback publishes the periods
        # it missed (robot_sim.realtime).
        for tick in self.sim.advance(self._wall()):
            self._publish_tick(tick)

    def _publish_tick(self, tick):
        for index in np.flatnonzero(tick.driving != self.driving):
            self.get_logger().info(f'{self.robots[index].label}: {self._state_text(index, tick.driving[index])}')
        self.driving = tick.driving
        self.last_tick = tick
        stamp = self._stamp(tick.sim_time)
        if self.clock_publisher is not None:
            self.clock_publisher.publish(ClockMessage(clock=stamp))
        # The integrator's yaw is unwrapped; the batch wraps it, as odometry_message does.
        for robot, message in zip(self.robots, self.odometry.encode(stamp.sec, stamp.nanosec, tick.poses, tick.twists)):
            robot.odom_publisher.publish(message)
        if self.tf.enabled:
            self.tf.publish_serialized(self.odometry.tf())
        for index in tick.diverged.nonzero()[0]:
            robot = self.robots[index]
            robot.resets_after_divergence += 1
            self.get_logger().error(f'{robot.label}: non-finite state, reset to its initial pose (a model fault: '
                                    'please report the command that caused it)')

    # reset

    def _on_reset(self, response, indices):
        self.sim.reset(indices)
        poses = self.sim.fleet.initial_state
        response.success = True
        response.message = 'reset: ' + '; '.join(
            f'{self.robots[i].label} at x={poses[i, 0]:.4f} m, y={poses[i, 1]:.4f} m, yaw={poses[i, 2]:.4f} rad'
            for i in (range(self.sim.size) if indices is None else indices))
        self.get_logger().info(response.message)
        return response

    # diagnostics

    def _state_text(self, index: int, driving: bool) -> str:
        command = self.sim.good_commands[index]
        if driving:
            return (f'driving: {command[CMD_VPP]:g} Vpp {"square" if command[CMD_SQUARE] > 0.5 else "sine"} at '
                    f'{command[CMD_FREQ]:g} Hz, bias {command[CMD_BIAS]:g} V')
        age = float(self.sim.command_age(self._wall())[index])
        if math.isinf(age):
            return 'resting: no actuation yet'
        if command[CMD_ENABLE] < 0.5:
            return 'resting: enable=false'
        return f'resting: actuation stale ({age:.2f} s old, timeout {self.sim.actuation_timeout:g} s)'

    def _publish_all_diagnostics(self):
        for index in range(self.sim.size):
            self._publish_diagnostics(index)
        self.wall_at_diagnostics, self.sim_at_diagnostics = self._wall(), self.sim.sim_time
        self.skipped_at_diagnostics = self.sim.skipped_sim_time

    def _publish_diagnostics(self, index: int):
        robot, wall = self.robots[index], self._wall()
        command = self.sim.good_commands[index]
        age = float(self.sim.command_age(wall)[index])
        driving = bool(self.driving[index])
        if wall - robot.refused_at < REFUSAL_SHOWN_S:
            level, message = ERROR, f'actuation refused, the last good command stays: {robot.last_refusal}'
        elif self.sim.skipped_sim_time > self.skipped_at_diagnostics:
            level, message = WARN, (f'behind real time: {self.sim.skipped_sim_time:.3f} s of simulated time '
                                    'skipped so far (machine too slow for this real_time_factor)')
        elif robot.resets_after_divergence:
            level, message = WARN, f'non-finite state: reset {robot.resets_after_divergence} time(s)'
        else:
            level, message = OK, self._state_text(index, driving)
        span = wall - self.wall_at_diagnostics
        measured_factor = (self.sim.sim_time - self.sim_at_diagnostics) / span if span > 0 else 0.0
        pose = self.last_tick.poses[index] if self.last_tick is not None else self.sim.fleet.initial_state[index, :3]
        values = {'vpp': f'{command[CMD_VPP]:g}', 'frequency_hz': f'{command[CMD_FREQ]:g}',
                  'bias_v': f'{command[CMD_BIAS]:g}', 'waveform': 'square' if command[CMD_SQUARE] > 0.5 else 'sine',
                  'enable': bool(command[CMD_ENABLE] > 0.5), 'driving': driving, 'actuation_age_s': f'{age:.3f}',
                  'refused_count': robot.refusals, 'last_refusal': robot.last_refusal, 'x_m': f'{pose[0]:.5f}',
                  'y_m': f'{pose[1]:.5f}', 'yaw_rad': f'{pose[2]:.4f}', 'sim_time_s': f'{self.sim.sim_time:.3f}',
                  'real_time_factor_measured': f'{measured_factor:.3f}',
                  'skipped_s': f'{self.sim.skipped_sim_time:.3f}'}
        robot.diagnostics.publish(level, message, values)


def main(args=None) -> int:
    # rclpy's EventsExecutor: a wait-set executor rebuilds its wait set of every robot's subscriptions, services
    # and publisher events each time it looks (20 robots at rest: 0.43-0.49 cores with it, 0.30-0.38 without,
    # A/B runs at load 2-3).
    from rclpy.experimental import EventsExecutor

    return run_node(SimNode, args, EventsExecutor)


if __name__ == '__main__':
    sys.exit(main())
