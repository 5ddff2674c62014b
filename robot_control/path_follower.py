"""path_follower: follows a path on `odom` by publishing `cmd_vel` (pure pursuit, robot_control.pursuit).

cmd_vel is a geometry_msgs/Twist, or a TwistStamped stamped now with stamped:=true (robot_control.cmd_vel).

Corners (the square's) are steered on arcs of `corner_radius`, which a robot that cannot turn on the spot can
drive; the cross-track error is still measured against the path as given.

The path comes from a goal of the `follow_path` action (msg_defs/action/FollowPath: feedback with the
progress and cross-track error at `rate`, a result with the RMS and whether it completed; cancel stops the
robot at once), from `path_file` (config/paths/<name>.yaml or a file path; loaded at the first odom, and again
whenever the parameter is set) or from a nav_msgs/Path on `path` (quick use; an empty Path cancels). Whatever
comes last replaces the current path at once; a goal so replaced ends aborted. Paths are given in the robot's
odom frame (as its odom messages name it, or plain `odom`) or in base_link (placed at the current pose).
The path being followed goes out on `plan` (latched, in odom), so a recording or RViz has the reference.
`follow_progress` (msg_defs/FollowProgress) reports the progress at `rate`: the fraction done, the signed
cross-track error, the distance to go, active and done. At the end the follower publishes a zero cmd_vel
(the controller then switches the high voltage off), sets done and logs the run's RMS cross-track error.
Odom older than `odom_timeout` (a camera that lost the robot publishes none) is handled by
`lost_track_policy`: `stop` (the default) stops the robot until odom comes back; `open_loop` repeats the last
command for at most `open_loop_max_s` more, then stops. Either way the follower resumes when odom returns.
With `latency_compensation` (for a camera's odom, stamped at the frame's capture, tens of milliseconds old on
arrival) the pose is carried forward by its twist over its age, up to `odom_timeout`.
"""
import math
import sys
from dataclasses import dataclass, field

import numpy as np
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from nav_msgs.msg import Path as PathMsg
from rcl_interfaces.msg import SetParametersResult
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.clock import Clock, ClockType
from rclpy.duration import Duration
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.task import Future
from rclpy.time import Time

from footpad_robot.diagnostics import ERROR, OK, WARN, DiagnosticsPublisher
from footpad_robot.node_runner import run_node
from footpad_robot.parameters import ParameterSpec, declare_parameters
from msg_defs.action import FollowPath
from msg_defs.msg import FollowProgress
from robot_control.cmd_vel import CmdVelPublisher, stamped_parameter
from robot_control.path_files import load_path_file, place, yaw_of
from robot_control.path_msgs import path_message
from robot_control.pursuit import Path, PurePursuit, extrapolate

PARAMETERS = [
    ParameterSpec('lookahead', 'double', 'pure-pursuit lookahead distance [m]', range=(0.001, 1.0)),
    ParameterSpec('speed', 'double', 'cruise speed along the path [m/s]', range=(0.001, 0.5)),
    ParameterSpec('corner_radius', 'double', 'corners are steered on arcs of this radius; 0 = sharp (takes '
                  'effect with the next path) [m]', range=(0.0, 1.0)),
    ParameterSpec('goal_tolerance', 'double', 'the path is done this close to its end (arc length) [m]',
                  range=(0.0001, 0.5)),
    ParameterSpec('rate', 'double', 'cmd_vel and follow_progress rate [Hz]', range=(1.0, 200.0)),
    ParameterSpec('odom_timeout', 'double', 'odom older than this: the lost-track policy applies [s]',
                  range=(0.01, 10.0)),
    ParameterSpec('lost_track_policy', 'string', 'no fresh odom: stop, or go on open loop with the last command',
                  choices=('stop', 'open_loop')),
    ParameterSpec('latency_compensation', 'bool', "carry each odom pose forward by its twist over its stamp's age "
                  '(a camera tracker; off for sim_node, whose stamps trail the clock when it skips time)'),
    ParameterSpec('open_loop_max_s', 'double', 'open_loop: how long the last command is repeated without odom [s]',
                  range=(0.0, 10.0)),
    ParameterSpec('path_file', 'string', "path to follow at start: config/paths/<name>.yaml or a file; '' = wait "
                  'for a nav_msgs/Path on `path`'),
    stamped_parameter('publish'),
]
PURSUIT_PARAMETERS = ('lookahead', 'speed', 'goal_tolerance')
LAST_WORDS_WAIT_S = 0.5  # at exit, how long to wait for subscribers to acknowledge the zero command
PLAN_QOS = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL, reliability=ReliabilityPolicy.RELIABLE)


@dataclass
class ActiveGoal:
    """A FollowPath goal; `ended` gets (state: succeed|abort|canceled, FollowPath.Result) when it ends."""
    handle: object
    accepted_ns: int  # on the node's clock
    path_length_m: float
    ended: Future = field(default_factory=Future)


class PathFollower(Node):
    def __init__(self, **node_options):
        """node_options: rclpy Node keyword arguments (namespace, context, cli_args, ...), for a host process."""
        super().__init__('path_follower', **node_options)
        self.parameters = declare_parameters(self, PARAMETERS)
        self.steady = Clock(clock_type=ClockType.STEADY_TIME)
        self.diagnostics = DiagnosticsPublisher(self)
        self.pose = self.odom_time = None
        self.pursuit = None
        self.path_name = ''
        self.pending_file = self.parameters['path_file'] or None  # placed at the first pose
        self.cross_track_squares, self.max_cross_track, self.started_at = [], 0.0, None
        self.last_step = None
        self.problem = None
        self.odom_lost = False
        self.odom_frames = ('odom', 'base_link')  # as the odom messages name them
        self.goal = None  # the ActiveGoal being followed, if the current path came from the action
        self.goals = {}  # accepted goals whose execute callback has not run yet, by goal id
        self.last_command = Twist()
        self.cmd_publisher = CmdVelPublisher(self, self.parameters['stamped'])
        self.progress_publisher = self.create_publisher(FollowProgress, 'follow_progress', 10)
        self.create_subscription(Odometry, 'odom', self._on_odom, 10)
        self.plan_publisher = self.create_publisher(PathMsg, 'plan', PLAN_QOS)
        self.create_subscription(PathMsg, 'path', self._on_path, 10)
        self.action_server = ActionServer(
            self, FollowPath, 'follow_path', execute_callback=self._execute_goal, goal_callback=self._on_goal,
            handle_accepted_callback=self._on_goal_accepted, cancel_callback=self._on_cancel)
        self.add_on_set_parameters_callback(self._check_parameters)
        self.add_post_set_parameters_callback(self._apply_parameters)
        self.timer = self.create_timer(1.0 / self.parameters['rate'], self._step)
        self.create_timer(1.0, self._publish_diagnostics)
        source = f'path_file {self.pending_file}' if self.pending_file else 'a follow_path goal or a Path on `path`'
        self.get_logger().info(f'path_follower started: waiting for odom and {source}')

    # parameters

    def _check_parameters(self, parameters) -> SetParametersResult:
        for parameter in parameters:
            if parameter.name == 'path_file' and parameter.value:
                try:
                    load_path_file(parameter.value)
                except (ValueError, FileNotFoundError) as error:
                    return SetParametersResult(successful=False, reason=str(error))
        return SetParametersResult(successful=True)

    def _apply_parameters(self, parameters):
        self.parameters.update({p.name: p.value for p in parameters})
        names = {p.name for p in parameters}
        if 'path_file' in names and self.parameters['path_file']:
            self.pending_file = self.parameters['path_file']
        if names & set(PURSUIT_PARAMETERS) and self.pursuit is not None:
            self.pursuit.lookahead = self.parameters['lookahead']
            self.pursuit.speed = self.parameters['speed']
            self.pursuit.goal_tolerance = self.parameters['goal_tolerance']
        if 'rate' in names:
            self.timer.cancel()
            self.destroy_timer(self.timer)
            self.timer = self.create_timer(1.0 / self.parameters['rate'], self._step)

    # inputs

    def _on_odom(self, message: Odometry):
        position = message.pose.pose.position
        pose = (position.x, position.y, yaw_of(message.pose.pose.orientation))
        if self.parameters['latency_compensation']:
            age = (self.get_clock().now() - Time.from_msg(message.header.stamp)).nanoseconds * 1e-9
            if 0.0 < age <= self.parameters['odom_timeout']:
                twist = message.twist.twist
                pose = extrapolate(pose, twist.linear.x, twist.linear.y, twist.angular.z, age)
        if not all(math.isfinite(v) for v in pose):
            self.get_logger().warning(f'odom with non-finite pose {pose} ignored', throttle_duration_sec=2.0)
            return
        self.pose, self.odom_time = pose, self.steady.now()
        self.odom_frames = (message.header.frame_id or 'odom', message.child_frame_id or 'base_link')
        if self.pending_file:
            name, self.pending_file = self.pending_file, None
            try:
                spec = load_path_file(name)
                path = Path(place(spec.waypoints, *pose) if spec.frame == 'start' else spec.waypoints)
            except (ValueError, FileNotFoundError) as error:
                self._report_problem(f'path_file not loaded: {error}')
                return
            self._start(path, spec.name)

    def _on_path(self, message: PathMsg):
        if not message.poses:  # the ROS convention: an empty path cancels the current one
            if self.pursuit is not None and not self.pursuit.done:
                self.get_logger().info(f'empty Path: {self.path_name} cancelled, robot stopped')
            self._end_goal('abort', 'cancelled by an empty Path on `path`')
            self.pursuit = None
            self.cmd_publisher.publish(Twist())
            return
        try:
            path = self._path_from(message, 'Path topic')
        except ValueError as error:
            self._report_problem(str(error))
            return
        self._start(path, f'Path topic ({len(message.poses)} poses, {message.header.frame_id or "odom"})')

    def _path_from(self, message: PathMsg, source: str) -> Path:
        """The waypoints of a nav_msgs/Path in odom; ValueError saying why it cannot be followed."""
        frame = message.header.frame_id or 'odom'
        odom_frame, base_frame = self.odom_frames
        waypoints = np.array([[p.pose.position.x, p.pose.position.y] for p in message.poses], dtype=float)
        if frame in ('base_link', base_frame):
            if self.pose is None:
                raise ValueError(f'{source} in {frame} refused: no odom yet to place it')
            waypoints = place(waypoints, *self.pose)
        elif frame not in ('odom', odom_frame):
            raise ValueError(f"{source} in frame {frame!r} refused: give it in {odom_frame!r} or {base_frame!r}")
        try:
            return Path(waypoints.reshape(-1, 2))
        except ValueError as error:
            raise ValueError(f'{source} refused: {error}') from None

    def _start(self, path: Path, name, goal=None):
        self._end_goal('abort', f'replaced by {name}')
        self.goal = goal
        self.pursuit = PurePursuit(path, self.parameters['lookahead'], self.parameters['speed'],
                                   self.parameters['goal_tolerance'], self.parameters['corner_radius'])
        self.path_name, self.problem = name, None
        self.cross_track_squares, self.max_cross_track, self.started_at = [], 0.0, self.steady.now()
        self.last_step = None
        self.plan_publisher.publish(path_message(path.points, self.get_clock().now().to_msg(), self.odom_frames[0]))
        self.get_logger().info(f'following {name}: {path.length * 1e3:.1f} mm')

    # the follow_path action

    def _on_goal(self, request) -> GoalResponse:
        try:
            self._path_from(request.path, 'follow_path goal')
        except ValueError as error:
            self._report_problem(str(error))
            return GoalResponse.REJECT
        return GoalResponse.ACCEPT

    def _on_goal_accepted(self, handle):
        path = self._path_from(handle.request.path, 'follow_path goal')  # checked in _on_goal just before
        goal = ActiveGoal(handle, self.get_clock().now().nanoseconds, path.length)
        self.goals[bytes(handle.goal_id.uuid)] = goal
        handle.execute()
        self._start(path, f'follow_path goal ({len(handle.request.path.poses)} poses)', goal)

    def _on_cancel(self, handle) -> CancelResponse:
        """Cancel stops the robot now; the goal ends canceled at the next step."""
        if self.goal is not None and self.goal.handle is handle:
            self.pursuit = None
            self.cmd_publisher.publish(Twist())
            self.get_logger().info(f'{self.path_name}: goal cancelled, robot stopped')
        return CancelResponse.ACCEPT

    async def _execute_goal(self, handle):
        """Waits until the goal ends (a coroutine the executor resumes: no thread), then sets its state."""
        goal = self.goals.pop(bytes(handle.goal_id.uuid))
        state, result = await goal.ended
        getattr(handle, state)()
        return result

    def _end_goal(self, state: str, message: str):
        """End the current goal, if any, as state (succeed, abort, canceled) with the tracking so far."""
        goal, self.goal = self.goal, None
        if goal is None or goal.ended.done():
            return
        result = FollowPath.Result(
            completed=state == 'succeed', rms_cross_track_error_m=self.rms_cross_track(),
            max_cross_track_error_m=self.max_cross_track, path_length_m=goal.path_length_m, message=message,
            duration_s=(self.get_clock().now().nanoseconds - goal.accepted_ns) * 1e-9)
        goal.ended.set_result((state, result))
        self.get_logger().info(f'follow_path goal {state}: {message}')

    def _report_problem(self, text):
        self.problem = text
        self.get_logger().error(text)

    # output

    def _step(self):
        if self.goal is not None and self.goal.handle.is_cancel_requested:
            self.pursuit = None  # _on_cancel has stopped the robot already
            self._end_goal('canceled', 'cancelled; robot stopped')
        if self.pursuit is None:
            self._publish_progress()
            return
        fresh = (self.odom_time is not None and
                 (self.steady.now() - self.odom_time).nanoseconds * 1e-9 <= self.parameters['odom_timeout'])
        if not self.pursuit.done and not fresh:
            age = math.inf if self.odom_time is None else (self.steady.now() - self.odom_time).nanoseconds * 1e-9
            open_loop = (self.parameters['lost_track_policy'] == 'open_loop' and
                         age <= self.parameters['odom_timeout'] + self.parameters['open_loop_max_s'])
            if not self.odom_lost:
                self.odom_lost = True
                self.get_logger().warning(f'no odom for {self.parameters["odom_timeout"]} s: ' + (
                    f'open loop on the last command for up to {self.parameters["open_loop_max_s"]:g} s'
                    if open_loop else 'robot stopped'))
            self.cmd_publisher.publish(self.last_command if open_loop else Twist())
            self._publish_progress()
            return
        if self.odom_lost:
            self.odom_lost = False
            self.get_logger().info('odom back: following again')
        was_done = self.pursuit.done
        step = self.pursuit.step(*self.pose)
        self.last_step = step
        if not was_done:
            self.cross_track_squares.append(step.cross_track_m ** 2)
            self.max_cross_track = max(self.max_cross_track, abs(step.cross_track_m))
            command = Twist()
            command.linear.x, command.angular.z = step.linear_m_s, step.angular_rad_s
            self.cmd_publisher.publish(command)  # zero when this step finished the path
            if self.goal is not None:
                self.goal.handle.publish_feedback(FollowPath.Feedback(
                    fraction_complete=min(1.0, step.progress_m / self.pursuit.path.length),
                    cross_track_error_m=step.cross_track_m, distance_remaining_m=step.remaining_m))
            self.last_command = command
            if step.done:
                seconds = (self.steady.now() - self.started_at).nanoseconds * 1e-9
                self.get_logger().info(
                    f'done: {self.path_name} in {seconds:.1f} s, cross-track RMS {self.rms_cross_track() * 1e3:.2f}'
                    f' mm, max {self.max_cross_track * 1e3:.2f} mm; robot stopped')
                self._end_goal('succeed', 'reached the end of the path')
        self._publish_progress()

    def rms_cross_track(self) -> float:
        return math.sqrt(sum(self.cross_track_squares) / len(self.cross_track_squares)) if self.cross_track_squares else 0.0

    def _publish_progress(self):
        message = FollowProgress()
        message.header.stamp = self.get_clock().now().to_msg()
        message.header.frame_id = 'odom'
        if self.pursuit is not None and self.last_step is not None:
            length = self.pursuit.path.length
            message.fraction_complete = min(1.0, self.last_step.progress_m / length)
            message.cross_track_error_m = self.last_step.cross_track_m
            message.distance_remaining_m = self.last_step.remaining_m
            message.done = self.pursuit.done
            message.active = not self.pursuit.done
        self.progress_publisher.publish(message)

    def _publish_diagnostics(self):
        if self.problem:
            level, message = ERROR, self.problem
        elif self.odom_lost:
            level, message = WARN, f'no fresh odom (lost track): policy {self.parameters["lost_track_policy"]}'
        elif self.pursuit is None:
            level, message = OK, 'idle: no path'
        else:
            level, message = OK, ('done: ' if self.pursuit.done else 'following: ') + self.path_name
        values = {'path': self.path_name, 'rms_cross_track_m': f'{self.rms_cross_track():.4f}',
                  'max_cross_track_m': f'{self.max_cross_track:.4f}'}
        if self.last_step is not None:
            values.update(progress_m=f'{self.last_step.progress_m:.4f}', remaining_m=f'{self.last_step.remaining_m:.4f}')
        self.diagnostics.publish(level, message, values)

    def on_shutdown(self):
        """Last words: a zero cmd_vel, so the robot stops now rather than at the controller's timeout."""
        if self.goal is not None:
            self.goal.handle.abort()  # the client sees the goal end (no result: the node is going)
        if self.pursuit is not None and not self.pursuit.done:
            self.cmd_publisher.publish(Twist())
            self.cmd_publisher.wait_for_all_acked(Duration(seconds=LAST_WORDS_WAIT_S))


def main(args=None) -> int:
    return run_node(PathFollower, args)


if __name__ == '__main__':
    sys.exit(main())
