"""sim_node: the robot dynamics (robot_sim.dynamics) in real time, actuation in, odom out.

Topics (relative, so a namespace per robot gives a fleet):
* subscribes `actuation` (msg_defs/DriveCommand, what the driver applies);
* publishes `odom` (nav_msgs/Odometry, frame_id odom, child_frame_id base_link, twist in base_link) at
  `publish_rate`: the pose (x, y, yaw of the CG; z, roll, pitch 0) and twist averaged over each publish period,
  see robot_sim.realtime;
* publishes `diagnostics` once a second and at once when actuation is refused;
* `/clock` (rosgraph_msgs/Clock) each tick when real_time_factor is not 1, so use_sim_time nodes follow;
* service `reset` (std_srvs/Trigger): every robot back to its initial pose, at rest.

With `robots` a list of namespaces (e.g. [robot1, robot2, robot3]) one integrator simulates them all, robot k
on `<ns_k>/actuation`, `<ns_k>/odom`, `<ns_k>/diagnostics`, with its own `<ns_k>/reset` besides the
node's `reset` for all. Robot k (0-based) starts at (initial_x, initial_y + k * fleet_spacing, initial_yaw),
all in one shared `odom` frame (the simulated ground), so fleet poses are comparable. Changed initial-pose
parameters take effect at the next reset.

No actuation, enable=false, or actuation older than `actuation_timeout`: the robot rests where it is (the
drive is off; the dynamics settle it, no drift). Refused actuation (NaN, inf, negative, outside
dynamics.COMMAND_RANGE, unknown waveform) is logged (at most once a second per robot) and reported on
diagnostics; the last good command stays, and ages.

Time: stamps and /clock are the wall time at start plus the simulated time, so at real_time_factor 1 they
agree with other nodes' clocks; they advance in whole publish periods, so consecutive odom stamps differ by
exactly 1 / publish_rate (times real_time_factor). The node paces itself on the steady clock, whatever
use_sim_time says.
"""
import math
import re
import sys
import time

from builtin_interfaces.msg import Time
from nav_msgs.msg import Odometry
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rosgraph_msgs.msg import Clock as ClockMessage
from std_srvs.srv import Trigger

from footpad_robot.diagnostics import ERROR, OK, WARN, DiagnosticsPublisher
from footpad_robot.node_runner import run_node
from footpad_robot.parameters import ParameterSpec, declare_parameters
from msg_defs.msg import DriveCommand
from robot_sim.gait import DEFAULT_DT
from robot_sim.presets import load_params_row
from robot_sim.realtime import RealTimeFleet, fleet_poses

PARAMETERS = [
    ParameterSpec('robot', 'string', 'robot preset name (config/robots) or path to a preset file', read_only=True),
    ParameterSpec('substrate', 'string', 'substrate preset name (config/substrates) or path', read_only=True),
    ParameterSpec('publish_rate', 'double', 'odom publish rate [Hz]', read_only=True, range=(1.0, 1000.0)),
    ParameterSpec('real_time_factor', 'double', 'simulated seconds per wall second; not 1: /clock is published',
                  read_only=True, range=(0.01, 100.0)),
    ParameterSpec('robots', 'string[]', 'robot namespaces, one integrator for all; empty: one robot on this '
                  "node's own topics", read_only=True),
    ParameterSpec('initial_x', 'double', 'initial x of the (first) robot in odom [m]', range=(-100.0, 100.0)),
    ParameterSpec('initial_y', 'double', 'initial y of the (first) robot in odom [m]', range=(-100.0, 100.0)),
    ParameterSpec('initial_yaw', 'double', 'initial yaw of the robots, counterclockwise [rad]',
                  range=(-3.141592653589793, 3.141592653589793)),
    ParameterSpec('fleet_spacing', 'double', 'robot k starts at initial_y + k * fleet_spacing [m]',
                  range=(0.0, 10.0)),
    ParameterSpec('actuation_timeout', 'double', 'actuation older than this: the robot rests [s]',
                  range=(0.01, 10.0)),
]
INITIAL_POSE_PARAMETERS = ('initial_x', 'initial_y', 'initial_yaw', 'fleet_spacing')
NAMESPACE = re.compile(r'^/?[A-Za-z][A-Za-z0-9_]*(/[A-Za-z][A-Za-z0-9_]*)*$')
ERROR_THROTTLE_S = 1.0
DIAGNOSTICS_PERIOD_S = 1.0
REFUSAL_SHOWN_S = 2.0  # diagnostics stay at ERROR this long after a refused actuation
# Odometry covariance (row-major 6x6 over x, y, z, roll, pitch, yaw). The simulation knows the planar pose
# exactly, but consumers (filters) need a positive definite matrix: a small variance on what is simulated
# (1 mm, 0.01 rad, 1 mm/s, 0.01 rad/s standard deviations), a large one on the dimensions odom does not carry.
POSE_VARIANCES = (1e-6, 1e-6, 1e6, 1e6, 1e6, 1e-4)
TWIST_VARIANCES = (1e-6, 1e-6, 1e6, 1e6, 1e6, 1e-4)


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


def _diagonal(variances):
    matrix = [0.0] * 36
    for index, variance in enumerate(variances):
        matrix[index * 7] = variance
    return matrix


class SimNode(Node):
    def __init__(self):
        super().__init__('sim_node')
        self.parameters = p = declare_parameters(self, PARAMETERS)
        self.namespaces = robot_namespaces(p['robots'])
        row = load_params_row(p['robot'], p['substrate'])
        self.sim = RealTimeFleet([row] * len(self.namespaces), self._initial_poses(), DEFAULT_DT,
                                 p['actuation_timeout'], p['real_time_factor'])
        self.sim.warm_up()
        self.add_post_set_parameters_callback(self._apply_parameters)

        self.refusals = [0] * len(self.namespaces)          # refused actuation messages per robot
        self.last_refusal = [''] * len(self.namespaces)
        self.refused_at = [-1e9] * len(self.namespaces)    # wall time since start of the last refusal
        self.reported_at = [-1e9] * len(self.namespaces)   # of the last error line
        self.reported_count = [0] * len(self.namespaces)
        self.diverged = [0] * len(self.namespaces)
        self.last_tick = None
        self.odom_messages, self.odom_publishers, self.diagnostics = [], [], []
        for index, namespace in enumerate(self.namespaces):
            self.create_subscription(DriveCommand, _topic(namespace, 'actuation'),
                                     lambda message, robot=index: self._on_actuation(robot, message), 10)
            self.odom_publishers.append(self.create_publisher(Odometry, _topic(namespace, 'odom'), 10))
            self.odom_messages.append(self._odom_template())
            name = f'{self.get_fully_qualified_name()}{"/" + namespace.strip("/") if namespace else ""}'
            self.diagnostics.append(DiagnosticsPublisher(self, 'simulator', _topic(namespace, 'diagnostics'), name))
            if namespace:
                self.create_service(Trigger, _topic(namespace, 'reset'),
                                    lambda request, response, robot=index: self._on_reset(response, [robot]))
        self.create_service(Trigger, 'reset', lambda request, response: self._on_reset(response, None))
        self.clock_publisher = (self.create_publisher(ClockMessage, '/clock', 10)
                                if p['real_time_factor'] != 1.0 else None)

        steady = Clock(clock_type=ClockType.STEADY_TIME)
        self.origin_ns = self.get_clock().now().nanoseconds
        self.start_wall = time.monotonic()
        self.wall_at_diagnostics, self.sim_at_diagnostics, self.skipped_at_diagnostics = 0.0, 0.0, 0
        self.period = 1.0 / p['publish_rate']
        self.create_timer(self.period, self._tick, clock=steady)
        self.create_timer(DIAGNOSTICS_PERIOD_S, self._publish_all_diagnostics, clock=steady)
        robots = ', '.join(ns or '(own topics)' for ns in self.namespaces)
        self.get_logger().info(
            f"sim_node started: {len(self.namespaces)} robot(s) [{robots}], {p['robot']} on {p['substrate']}, "
            f"dt {DEFAULT_DT:g} s, odom at {p['publish_rate']:g} Hz, real_time_factor {p['real_time_factor']:g}")

    def _initial_poses(self):
        p = self.parameters
        return fleet_poses(len(self.namespaces), p['initial_x'], p['initial_y'], p['initial_yaw'], p['fleet_spacing'])

    def _apply_parameters(self, parameters):
        self.parameters.update({parameter.name: parameter.value for parameter in parameters})
        self.sim.actuation_timeout = self.parameters['actuation_timeout']
        if any(parameter.name in INITIAL_POSE_PARAMETERS for parameter in parameters):
            self.sim.set_initial_poses(self._initial_poses())

    def _wall(self) -> float:
        return time.monotonic() - self.start_wall

    # actuation in

    def _on_actuation(self, robot: int, message: DriveCommand):
        wall = self._wall()
        problem = self.sim.command(robot, message.ac_amplitude_vpp, message.frequency_hz, message.bias_v,
                                   message.waveform, message.enable, wall)
        if problem is None:
            return
        self.refusals[robot] += 1
        self.last_refusal[robot] = problem
        self.refused_at[robot] = wall
        if wall - self.reported_at[robot] >= ERROR_THROTTLE_S:
            count = self.refusals[robot] - self.reported_count[robot]
            self.reported_at[robot], self.reported_count[robot] = wall, self.refusals[robot]
            where = f'{self.namespaces[robot]}/' if self.namespaces[robot] else ''
            self.get_logger().error(f'{where}actuation refused ({count} since the last report), the last good '
                                    f'command stays: {problem}')
            self._publish_diagnostics(robot)

    # odom out

    def _odom_template(self) -> Odometry:
        message = Odometry()
        message.header.frame_id = 'odom'
        message.child_frame_id = 'base_link'
        message.pose.covariance = _diagonal(POSE_VARIANCES)
        message.twist.covariance = _diagonal(TWIST_VARIANCES)
        return message

    def _stamp(self, sim_time: float) -> Time:
        nanoseconds = self.origin_ns + round(sim_time * 1e9)
        return Time(sec=nanoseconds // 1_000_000_000, nanosec=nanoseconds % 1_000_000_000)

    def _tick(self):
        # Simulated time moves in whole publish periods, to the tick this callback was scheduled for: stamps sit
        # on an exact grid whatever the callback's own lateness, and a late tick still catches up.
        tick = self.sim.advance(round(self._wall() / self.period) * self.period)
        if tick.steps == 0:
            return
        self.last_tick = tick
        stamp = self._stamp(tick.sim_time)
        if self.clock_publisher is not None:
            self.clock_publisher.publish(ClockMessage(clock=stamp))
        for robot, (message, publisher) in enumerate(zip(self.odom_messages, self.odom_publishers)):
            x, y, yaw = (float(value) for value in tick.poses[robot])
            message.header.stamp = stamp
            position, orientation = message.pose.pose.position, message.pose.pose.orientation
            position.x, position.y = x, y
            half_yaw = 0.5 * math.remainder(yaw, math.tau)  # the integrator's yaw is unwrapped; w >= 0
            orientation.z, orientation.w = math.sin(half_yaw), math.cos(half_yaw)
            linear, angular = message.twist.twist.linear, message.twist.twist.angular
            linear.x, linear.y, angular.z = (float(value) for value in tick.twists[robot])
            publisher.publish(message)
        for robot in tick.diverged.nonzero()[0]:
            self.diverged[robot] += 1
            self.get_logger().error(f'robot {self.namespaces[robot] or 0}: non-finite state, reset to its initial '
                                    'pose (a model fault: please report the command that caused it)')

    # reset

    def _on_reset(self, response, robots):
        self.sim.reset(robots)
        indices = range(len(self.namespaces)) if robots is None else robots
        poses = self.sim.fleet.initial_state
        response.success = True
        response.message = 'reset: ' + '; '.join(
            f'{self.namespaces[i] or "robot"} at x={poses[i, 0]:.4f} m, y={poses[i, 1]:.4f} m, '
            f'yaw={poses[i, 2]:.4f} rad' for i in indices)
        self.get_logger().info(response.message)
        return response

    # diagnostics

    def _publish_all_diagnostics(self):
        for robot in range(len(self.namespaces)):
            self._publish_diagnostics(robot)
        self.wall_at_diagnostics, self.sim_at_diagnostics = self._wall(), self.sim.sim_time
        self.skipped_at_diagnostics = self.sim.skipped_steps

    def _publish_diagnostics(self, robot: int):
        wall = self._wall()
        command = self.sim.good_commands[robot]
        age = float(self.sim.command_age(wall)[robot])
        driving = self.last_tick is not None and bool(self.last_tick.driving[robot])
        if wall - self.refused_at[robot] < REFUSAL_SHOWN_S:
            level, message = ERROR, f'actuation refused, the last good command stays: {self.last_refusal[robot]}'
        elif self.sim.skipped_steps > self.skipped_at_diagnostics:
            level, message = WARN, (f'behind real time: {self.sim.skipped_steps * self.sim.dt:.3f} s of simulated '
                                    'time skipped so far (machine too slow for this real_time_factor)')
        elif self.diverged[robot]:
            level, message = WARN, f'non-finite state reset {self.diverged[robot]} time(s)'
        elif driving:
            level, message = OK, 'driving'
        elif math.isinf(age):
            level, message = OK, 'resting: no actuation yet'
        elif command[4] < 0.5:
            level, message = OK, 'resting: enable=false'
        else:
            level, message = OK, f'resting: actuation stale ({age:.2f} s old)'
        span = wall - self.wall_at_diagnostics
        measured_factor = (self.sim.sim_time - self.sim_at_diagnostics) / span if span > 0 else 0.0
        pose = self.last_tick.poses[robot] if self.last_tick is not None else self.sim.fleet.initial_state[robot, :3]
        values = {'vpp': f'{command[0]:g}', 'frequency_hz': f'{command[1]:g}', 'bias_v': f'{command[2]:g}',
                  'waveform': 'square' if command[3] > 0.5 else 'sine', 'enable': bool(command[4] > 0.5),
                  'driving': driving, 'actuation_age_s': f'{age:.3f}', 'refused_count': self.refusals[robot],
                  'last_refusal': self.last_refusal[robot], 'x_m': f'{pose[0]:.5f}', 'y_m': f'{pose[1]:.5f}',
                  'yaw_rad': f'{pose[2]:.4f}', 'sim_time_s': f'{self.sim.sim_time:.3f}',
                  'real_time_factor_measured': f'{measured_factor:.3f}',
                  'skipped_s': f'{self.sim.skipped_steps * self.sim.dt:.3f}'}
        self.diagnostics[robot].publish(level, message, values)


def main(args=None) -> int:
    return run_node(SimNode, args)


if __name__ == '__main__':
    sys.exit(main())
