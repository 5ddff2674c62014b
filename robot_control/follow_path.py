"""follow_path: have path_follower drive one path file, wait until it is done, print how well it went.

    follow_path figure8_50mm [--timeout 120] [--ros-args -r __ns:=/robot1]

Waits for the robot's first odom, places the path at that pose (path files in frame `start` are relative to
the robot), and sends it as a goal of path_follower's `follow_path` action (msg_defs/action/FollowPath) in the
robot's odom frame. It logs the feedback now and then and, when the goal ends, prints one JSON line: the path,
whether it was completed, the goal's final status, the duration, and the RMS and largest cross-track error the
follower reports in the result. Ctrl-C or the timeout cancels the goal, which stops the robot. Exit code 0
when the path was completed, 1 otherwise.
"""
import argparse
import json
import sys

from nav_msgs.msg import Odometry
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.utilities import remove_ros_args

from footpad_robot.node_runner import run_node
from robot_control.follow_path_client import FollowPathClient
from robot_control.path_files import load_path_file, place, yaw_of
from robot_control.path_msgs import path_message

TICK_S = 0.1
REPORT_EVERY_S = 2.0   # a feedback line this often
CANCEL_WAIT_S = 1.0    # at exit, how long to wait for the follower to confirm a cancel


class FollowPath(Node):
    def __init__(self, spec, timeout_s):
        super().__init__('follow_path')
        self.spec = spec
        self.timeout_s = timeout_s
        self.client = FollowPathClient(self)
        self.create_subscription(Odometry, 'odom', self._on_odom, 10)
        self.reference = self.odom_frame = None
        self.sent = None
        # Wall time for the user's timeout and the log cadence: it runs whatever use_sim_time says.
        self.steady = Clock(clock_type=ClockType.STEADY_TIME)
        self.started_at = self.reported_at = self._seconds()
        self.create_timer(TICK_S, self._tick, clock=self.steady)
        self.get_logger().info(f'follow_path started: {spec.name} ({len(spec.waypoints)} waypoints), waiting for odom')

    def _seconds(self) -> float:
        return self.steady.now().nanoseconds * 1e-9

    def _on_odom(self, message):
        if self.reference is not None:
            return
        pose = message.pose.pose
        self.odom_frame = message.header.frame_id or 'odom'
        if self.spec.frame == 'start':
            self.reference = place(self.spec.waypoints, pose.position.x, pose.position.y, yaw_of(pose.orientation))
        else:
            self.reference = self.spec.waypoints

    def _tick(self):
        now = self._seconds()
        if now - self.started_at > self.timeout_s:
            self.get_logger().error(f'{self.spec.name}: not done within {self.timeout_s} s; cancelling')
            self._finish()
            return
        if self.sent is None:
            if self.reference is not None and self.client.server_ready():
                self.sent = self.client.send(path_message(self.reference, self.get_clock().now().to_msg(),
                                                          self.odom_frame))
            elif self.reference is not None:
                self.get_logger().info("waiting for path_follower's follow_path action",
                                       throttle_duration_sec=REPORT_EVERY_S * 5)
            return
        if self.sent.done:
            self._finish()
        elif self.sent.feedback is not None and now - self.reported_at >= REPORT_EVERY_S:
            self.reported_at = now
            feedback = self.sent.feedback
            self.get_logger().info(f'{feedback.fraction_complete * 100:.0f} % done, cross-track '
                                   f'{feedback.cross_track_error_m * 1e3:+.1f} mm, '
                                   f'{feedback.distance_remaining_m * 1e3:.0f} mm to go')

    def _finish(self):
        if getattr(self, 'finished_exit_code', None) is not None:
            return
        sent, result = self.sent, self.sent.result if self.sent else None
        summary = {
            'path': self.spec.name,
            'completed': bool(sent and sent.completed),
            'status': sent.status_name if sent else 'not sent',
            'duration_s': round(result.duration_s, 3) if result else round(self._seconds() - self.started_at, 3),
            'rms_cross_track_m': result.rms_cross_track_error_m if result else None,
            'max_cross_track_m': result.max_cross_track_error_m if result else None,
            'progress_messages': sent.feedback_count if sent else 0,
            'message': result.message if result else '',
        }
        print(json.dumps(summary), flush=True)
        self.finished_exit_code = 0 if summary['completed'] else 1

    def on_shutdown(self):
        """Ctrl-C, SIGTERM or the timeout with the goal still running: cancel it, so the robot stops."""
        cancelling = self.client.cancel(self.sent)
        if cancelling is not None:
            self.executor.spin_until_future_complete(cancelling, timeout_sec=CANCEL_WAIT_S)
            self.get_logger().info('follow_path goal cancelled: robot stopped')


def main(args=None) -> int:
    argv = sys.argv if args is None else args
    parser = argparse.ArgumentParser(prog='follow_path', description=__doc__.split('\n')[0])
    parser.add_argument('path', help='config/paths/<name> or a path file')
    parser.add_argument('--timeout', type=float, default=120.0, help='give up after this long [s]')
    options = parser.parse_args(remove_ros_args(argv)[1:])
    if not 0 < options.timeout <= 86400:  # also refuses nan
        parser.error(f'--timeout {options.timeout:g} must be in (0, 86400] s')
    try:
        spec = load_path_file(options.path)
    except (FileNotFoundError, ValueError) as error:
        print(f'follow_path: {error}', file=sys.stderr)
        return 2
    return run_node(lambda: FollowPath(spec, options.timeout), argv)


if __name__ == '__main__':
    sys.exit(main())
