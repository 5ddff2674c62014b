"""mocap_tracker: a motion-capture system's rigid body as the robot's `odom` (the same contract as sim_node's).

Connects through libmotioncapture (robot_driver.pose.mocap) to `mocap_type` at `mocap_host` (plus
`mocap_options`, KEY=VALUE), takes the rigid body named `body` from every frame, makes it planar (`up_axis`),
filters it for the twist (robot_driver.pose.track_filter, with the system's noise `position_sigma_m`,
`yaw_sigma_rad`) and publishes nav_msgs/Odometry on `odom` through footpad_robot.odometry, stamped with the
frame's arrival time minus `capture_latency_s` (the Python binding does not carry the system's timestamp).

The connection and its blocking wait run on a thread of their own. The body missing from frames (occluded
markers), no frames at all (the system stopped or the network went) or a failed connection: no odom, the
diagnostics at ERROR, a warning every `warn_period_s`, and a new connection every `reconnect_s` while there is
none. Nothing here touches the drive.
"""
import math
import sys
import threading
import time

from nav_msgs.msg import Odometry
from rclpy.node import Node

from footpad_robot.diagnostics import ERROR, OK, WARN, DiagnosticsPublisher
from footpad_robot.node_runner import run_node
from footpad_robot.frames import RobotGeometry
from footpad_robot.odom_tf import ROBOT_PARAMETER, TF_PARAMETERS, OdomTf
from footpad_robot.odometry import odometry_message, planar_covariance_matrix, time_message
from footpad_robot.parameters import ParameterSpec, declare_parameters
from footpad_robot.realtime_priority import apply_and_log
from robot_driver.pose.mocap import SYSTEMS, UP_AXES, MocapClient, options, planar_pose
from robot_driver.pose.pose_source_parameters import POSE_SOURCE_PARAMETERS
from robot_driver.pose.track_filter import FilterSettings, PoseFilter
from robot_sim.presets import load_robot

PARAMETERS = [
    ParameterSpec('mocap_type', 'string', 'the motion-capture system (libmotioncapture)', read_only=True,
                  choices=SYSTEMS),
    ParameterSpec('mocap_host', 'string', "the system's address (an IP address for optitrack)", read_only=True),
    ParameterSpec('mocap_options', 'string[]', 'more libmotioncapture settings, KEY=VALUE (e.g. port_command=1510)',
                  read_only=True),
    ParameterSpec('body', 'string', "the robot's rigid body name in the system", read_only=True),
    ParameterSpec('up_axis', 'string', "the system's up axis (Motive streams y unless set to z)", read_only=True,
                  choices=UP_AXES),
    ParameterSpec('position_sigma_m', 'double', "the system's position noise [m]", read_only=True,
                  range=(1e-7, 0.1)),
    ParameterSpec('yaw_sigma_rad', 'double', "the system's heading noise [rad]", read_only=True, range=(1e-6, 1.0)),
    ParameterSpec('capture_latency_s', 'double', 'capture -> arrival of a frame [s]', read_only=True, range=(0.0, 1.0)),
    ROBOT_PARAMETER,
] + POSE_SOURCE_PARAMETERS + TF_PARAMETERS


class MocapTracker(Node):
    def __init__(self):
        super().__init__('mocap_tracker')
        self.parameters = p = declare_parameters(self, PARAMETERS)
        self.config = options(p['mocap_host'], p['mocap_options'])
        self.filter = PoseFilter(FilterSettings(p['acceleration_sigma'], p['angular_acceleration_sigma']))
        self.publisher = self.create_publisher(Odometry, 'odom', 10)
        self.tf = OdomTf(self, p)
        (self.robot_frames,) = self.tf.add_robots([''], RobotGeometry.from_preset(load_robot(p['robot']), self.tf.gas_sensor_xyz))
        self.message = Odometry()
        self.diagnostics = DiagnosticsPublisher(self, f'mocap {p["mocap_type"]} {p["mocap_host"]}')
        self.lock = threading.Lock()
        self.problem = 'not connected yet'
        self.last_seen = self.last_frame = None  # steady times
        self.frames = self.published = self.missing = 0
        self.warned_at = -math.inf
        self.thread = threading.Thread(target=self._run, name='mocap', daemon=True)
        self.thread.start()
        self.scheduling = apply_and_log(self.get_logger(), p['realtime_priority'])
        self.create_timer(1.0, self._publish_diagnostics)
        self.create_timer(0.05, self._check)
        self.get_logger().info(f"mocap_tracker started: {p['mocap_type']} at {p['mocap_host']}, body {p['body']!r}, "
                               f"up axis {p['up_axis']}")

    def _run(self):
        p = self.parameters
        if not p['mocap_host'] or not p['body']:
            self._set_problem("no mocap_host or body given: set the system's address and the robot's rigid body")
            return
        while rclpy_ok():
            try:
                client = MocapClient(p['mocap_type'], self.config)
            except (ConnectionError, ValueError) as error:
                self._set_problem(str(error))
                time.sleep(p['reconnect_s'])
                continue
            self._set_problem(None)
            self.get_logger().info(f"connected to {p['mocap_type']} at {p['mocap_host']}")
            while rclpy_ok():
                try:
                    bodies = client.next_frame()
                except RuntimeError as error:
                    self._set_problem(f'connection lost: {error}')
                    break
                self._on_frame(time.time(), bodies)

    def _set_problem(self, problem):
        with self.lock:
            changed, self.problem = problem != self.problem, problem
        if problem and changed:
            self.get_logger().error(f'motion capture: {problem}; no odom (trying again every '
                                    f'{self.parameters["reconnect_s"]:g} s)')

    def _on_frame(self, arrival, bodies):
        p = self.parameters
        now = time.monotonic()
        with self.lock:
            self.frames += 1
            self.last_frame = now
        body = bodies.get(p['body'])
        if body is None:
            with self.lock:
                self.missing += 1
            return
        try:
            pose = planar_pose(*body, p['up_axis'])
        except ValueError:
            return
        if not all(math.isfinite(v) for v in pose):
            return
        stamp = arrival - p['capture_latency_s']
        recovered = self.last_seen is None or now - self.last_seen > p['lost_after_s']
        if recovered:
            self.filter.reset()
        estimate = self.filter.update(stamp, pose, p['position_sigma_m'], p['yaw_sigma_rad'])
        if estimate is None:
            return
        if recovered:
            gone = '' if self.last_seen is None else f' after {now - self.last_seen:.2f} s'
            self.get_logger().info(f"body {p['body']!r} tracked{gone}")
        with self.lock:
            self.last_seen = now
        self.publisher.publish(odometry_message(
            time_message(estimate.time_s), estimate.pose, estimate.twist,
            planar_covariance_matrix(estimate.pose_covariance), planar_covariance_matrix(estimate.twist_covariance),
            self.robot_frames.odom, self.robot_frames.base_link, message=self.message))
        self.tf.publish([self.message])
        self.published += 1

    def _lost_reason(self):
        p = self.parameters
        now = time.monotonic()
        with self.lock:
            problem, last_seen, last_frame = self.problem, self.last_seen, self.last_frame
        if problem:
            return problem
        if last_frame is None or now - last_frame > p['lost_after_s']:
            return 'no frames from the system'
        if last_seen is None or now - last_seen > p['lost_after_s']:
            return f"body {p['body']!r} not in the frames (markers hidden, or another name?)"
        return None

    def _check(self):
        reason = self._lost_reason()
        now = time.monotonic()
        if reason and now - self.warned_at >= self.parameters['warn_period_s']:
            self.warned_at = now
            self.get_logger().warning(f'no pose: {reason}; no odom published')

    def _publish_diagnostics(self):
        reason = self._lost_reason()
        with self.lock:
            values = {'frames': self.frames, 'body_missing_frames': self.missing, 'odom_published': self.published,
                      'scheduling': self.scheduling,
                      'body': self.parameters['body']}
        level, text = (ERROR, f'lost: {reason}') if reason else (OK, 'tracking')
        if reason and self.last_seen is None and self.problem is None and self.last_frame is not None:
            level = WARN if self.frames < 10 else ERROR
        self.diagnostics.publish(level, text, values)


def rclpy_ok() -> bool:
    import rclpy

    return rclpy.ok()


def main(args=None) -> int:
    return run_node(MocapTracker, args)


if __name__ == '__main__':
    sys.exit(main())
