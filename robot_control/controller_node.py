"""controller_node: cmd_vel in, drive_command out, through the turning-radius lookup (robot_control.lookup).

Subscribes `cmd_vel` (geometry_msgs/Twist, or TwistStamped with stamped:=true) and publishes `drive_command`
(msg_defs/DriveCommand): each cmd_vel's drive at once, repeated at `rate` while the last cmd_vel is younger
than `cmd_timeout`; after that, and before any cmd_vel, it is enable=false, so a sender that dies stops the
robot, repeated at `rest_rate` (idle costs next to nothing; the next cmd_vel is answered at once). NaN or inf in a cmd_vel is refused and treated as stop; so is a TwistStamped whose stamp is older than
`cmd_timeout` or further than `stamp_tolerance` in the future (robot_control.cmd_vel). Saturations and
impossible requests (backward, turning on the spot, slower than the slowest gait) go to a throttled warning
and to `diagnostics`, as does a publisher of the other Twist type on cmd_vel.

With `feedback` (default on) the loop is closed on `odom` (robot_control.feedback): the measured speed and
yaw rate, low-pass filtered, correct the curvature (and, with a speed gain, the speed) the lookup is asked
for, by integral action kept inside the feasibility envelope; the drive is recomputed at `rate`. NaN odom is
ignored; without odom, or with odom older than `feedback_odom_timeout`, the drive is the open-loop lookup's
(a warning says so). Saturation reports are about the request as sent.

The calibration table is config/calibration/<robot>_<substrate>_<frequency>.yaml unless `calibration_file`
names one; changing any of those parameters loads the table again (a table that does not load is refused
with the reason, and the old one stays). Without a usable table at start the node runs, reports an error and
keeps the robot stopped.
"""
import math
import re
import sys

from geometry_msgs.msg import Twist, TwistStamped
from nav_msgs.msg import Odometry
from rclpy.clock import Clock, ClockType
from rclpy.duration import Duration
from rclpy.node import Node
from rclpy.time import Time
from rcl_interfaces.msg import SetParametersResult

from footpad_robot.diagnostics import ERROR, OK, WARN, DiagnosticsPublisher
from footpad_robot.node_runner import run_node
from footpad_robot.parameters import ParameterSpec, declare_parameters
from footpad_robot.paths import config_path
from msg_defs.msg import DriveCommand
from robot_control.calibration_table import TableError, load_table
from robot_control.cmd_vel import other_type_publishers, stamp_problem, stamped_parameter
from robot_control.feedback import FeedbackGains, TwistFeedback
from robot_control.lookup import Drive, lookup_from_table, stop

PARAMETERS = [
    ParameterSpec('rate', 'double', 'drive_command publish rate [Hz]', range=(1.0, 1000.0)),
    ParameterSpec('rest_rate', 'double', 'drive_command rate while stopped (no fresh cmd_vel): enable=false '
                  'repeated this often [Hz]', range=(0.1, 1000.0)),
    ParameterSpec('cmd_timeout', 'double', 'cmd_vel age after which the robot is stopped; stamped: the oldest '
                  'stamp accepted [s]', range=(0.01, 10.0)),
    stamped_parameter('subscribe'),
    ParameterSpec('stamp_tolerance', 'double', 'stamped: a stamp this far ahead of this clock is still accepted '
                  '(clock offsets between machines) [s]', range=(0.0, 10.0)),
    ParameterSpec('robot', 'string', 'robot preset the calibration table is for'),
    ParameterSpec('substrate', 'string', 'substrate the calibration table is for'),
    ParameterSpec('frequency', 'double', 'drive frequency the calibration table is for [Hz]', range=(1.0, 1000.0)),
    ParameterSpec('calibration_file', 'string',
                  "calibration table file; '' = config/calibration/<robot>_<substrate>_<frequency>.yaml"),
    ParameterSpec('feedback', 'bool', 'close the loop on odom (measured speed and yaw rate); false: open-loop lookup'),
    ParameterSpec('feedback_filter_time', 'double', 'low-pass time constant of the measured twist [s]',
                  range=(0.01, 5.0)),
    ParameterSpec('feedback_curvature_gain', 'double', 'integral gain on the curvature error [1/s]',
                  range=(0.0, 50.0)),
    ParameterSpec('feedback_speed_gain', 'double', 'integral gain on the speed error [1/s]', range=(0.0, 50.0)),
    ParameterSpec('feedback_odom_timeout', 'double', 'odom older than this: open loop [s]', range=(0.01, 5.0)),
    ParameterSpec('feedback_settle', 'double', 'after the drive starts, integrate only after this long [s]',
                  range=(0.0, 10.0)),
    ParameterSpec('feedback_min_speed_fraction', 'double',
                  'integrate only while the measured speed exceeds this fraction of the request', range=(0.0, 1.0)),
]
FEEDBACK_PARAMETERS = {'feedback_filter_time': 'filter_time_s', 'feedback_curvature_gain': 'curvature_gain',
                       'feedback_speed_gain': 'speed_gain', 'feedback_odom_timeout': 'odom_timeout_s',
                       'feedback_settle': 'settle_s', 'feedback_min_speed_fraction': 'min_speed_fraction'}
CALIBRATION_PARAMETERS = ('robot', 'substrate', 'frequency', 'calibration_file')
WARN_THROTTLE_S = 2.0
DIAGNOSTICS_PERIOD_S = 1.0
LAST_WORDS_WAIT_S = 0.5  # at exit, how long to wait for subscribers to acknowledge enable=false
NOTE_SHOWN_S = 2.0  # diagnostics stay at WARN this long after a saturated or refused command


def calibration_path(values: dict):
    """The table file the parameters name."""
    if values['calibration_file']:
        return config_path(values['calibration_file'])
    return config_path('calibration', f"{values['robot']}_{values['substrate']}_{values['frequency']:g}.yaml")


class ControllerNode(Node):
    def __init__(self, **node_options):
        """node_options: rclpy Node keyword arguments (namespace, context, cli_args, ...), for a host process."""
        super().__init__('controller_node', **node_options)
        self.parameters = declare_parameters(self, PARAMETERS)
        self.steady = Clock(clock_type=ClockType.STEADY_TIME)
        self.diagnostics = DiagnosticsPublisher(self)
        self.table = self.lookup = None
        self.table_path, self.table_problem = calibration_path(self.parameters), None
        try:
            self._use_table(self.table_path, *self._load(self.table_path))
        except (TableError, ValueError) as error:
            self.table_problem = str(error)
            self.get_logger().error(f'no calibration, the robot stays stopped: {error}')
        self._pending_table = None
        self.add_on_set_parameters_callback(self._check_parameters)
        self.add_post_set_parameters_callback(self._apply_parameters)

        self.feedback = TwistFeedback(self._gains())
        self.feedback_state = 'open loop'  # what the last drive used: 'open loop', 'closed loop', 'no odom'
        self.request = None  # (linear.x, angular.z, unsupported) of the last cmd_vel
        self.drive = stop()
        self.last_cmd_time = None
        self.timed_out = True
        self.last_notes, self.last_note_time = (), None
        self.warned_at = {}  # kind of note (its text without numbers) -> when it was last logged
        self.counts = {'cmd_vel': 0, 'saturated': 0, 'refused': 0, 'stale_stamp': 0}
        self.publisher = self.create_publisher(DriveCommand, 'drive_command', 10)
        if self.parameters['stamped']:
            self.create_subscription(TwistStamped, 'cmd_vel', self._on_stamped_twist, 10)
        else:
            self.create_subscription(Twist, 'cmd_vel', self._on_twist, 10)
        self.create_subscription(Odometry, 'odom', self._on_odom, 10)
        self.timer = self.create_timer(1.0 / self.parameters['rest_rate'], self._publish_drive)
        self.create_timer(DIAGNOSTICS_PERIOD_S, self._publish_diagnostics)
        self.get_logger().info(f'controller_node started: {self._envelope_text()}')

    def _gains(self) -> FeedbackGains:
        return FeedbackGains(**{field: self.parameters[name] for name, field in FEEDBACK_PARAMETERS.items()})

    # calibration

    @staticmethod
    def _load(path):
        table = load_table(path)
        return table, lookup_from_table(table)

    def _use_table(self, path, table, lookup):
        self.table_path, self.table, self.lookup, self.table_problem = path, table, lookup, None

    def _envelope_text(self) -> str:
        if self.lookup is None:
            return f'NO CALIBRATION ({self.table_problem})'
        return (f'{self.table_path.name}: {self.table.robot} on {self.table.substrate} at {self.table.frequency_hz:g} Hz, '
                f'minimum radius left {self.lookup.min_radius_left_m * 1e3:.1f} mm / right '
                f'{self.lookup.min_radius_right_m * 1e3:.1f} mm, top speed {self.lookup.max_speed_m_s * 1e3:.1f} mm/s')

    def _check_parameters(self, parameters) -> SetParametersResult:
        changed = {p.name: p.value for p in parameters}
        self._pending_table = None
        if not set(changed) & set(CALIBRATION_PARAMETERS):
            return SetParametersResult(successful=True)
        path = calibration_path({**self.parameters, **changed})
        try:
            self._pending_table = (path, *self._load(path))
        except (TableError, ValueError) as error:
            return SetParametersResult(successful=False, reason=f'calibration not changed: {error}')
        return SetParametersResult(successful=True)

    def _apply_parameters(self, parameters):
        self.parameters.update({p.name: p.value for p in parameters})
        if self._pending_table is not None:
            self._use_table(*self._pending_table)
            self._pending_table = None
            self.drive = stop()  # the next cmd_vel is mapped with the new table
            self.get_logger().info(f'calibration loaded: {self._envelope_text()}')
        if any(p.name in FEEDBACK_PARAMETERS for p in parameters):
            self.feedback.gains = self._gains()
        if any(p.name in ('rate', 'rest_rate') for p in parameters):
            self._pace(not self.timed_out)

    def _pace(self, driving: bool):
        """The drive_command timer: at `rate` while a cmd_vel is fresh, at `rest_rate` while stopped."""
        period_ns = round(1e9 / self.parameters['rate' if driving else 'rest_rate'])
        if self.timer.timer_period_ns != period_ns:
            self.timer.timer_period_ns = period_ns
            self.timer.reset()  # the new period counts from now (and an events executor hears of it)

    # commands

    def _now_s(self) -> float:
        return self.steady.now().nanoseconds * 1e-9

    def _on_odom(self, message: Odometry):
        twist = message.twist.twist
        if not self.feedback.on_odom(self._now_s(), twist.linear.x, twist.linear.y, twist.angular.z):
            self._warn_throttled(f'odom with non-finite twist ({twist.linear.x}, {twist.linear.y}, '
                                 f'{twist.angular.z}) ignored')

    def _drive_for_request(self) -> Drive:
        """The lookup's drive for the last cmd_vel; with feedback, for the demand the feedback corrected."""
        linear_x, angular_z, unsupported = self.request
        requested = self.lookup.command(linear_x, angular_z, unsupported)
        if not requested.enable or not self.parameters['feedback']:
            self.feedback.stop()
            self.feedback_state = 'open loop'
            return requested
        correction = self.feedback.correct(self._now_s(), linear_x, requested.curvature_1_m, self.lookup)
        state = 'closed loop' if correction.active else 'no odom'
        if state != self.feedback_state and 'no odom' in (state, self.feedback_state):
            if correction.active:
                self.get_logger().info('odom fresh: feedback on')
            else:
                self.get_logger().warning(f'no odom for {self.parameters["feedback_odom_timeout"]} s: '
                                          'feedback off, open-loop lookup')
        self.feedback_state = state
        if not correction.active:
            return requested
        corrected = self.lookup.solve(correction.speed_m_s, correction.curvature_1_m)
        return Drive(corrected.enable, corrected.vpp, corrected.bias_v, corrected.speed_m_s,
                     corrected.yaw_rate_rad_s, requested.notes)

    def _on_stamped_twist(self, message: TwistStamped):
        """A TwistStamped: mapped like a Twist if its stamp is recent, else refused (a stop) and reported."""
        try:
            age_s = (self.get_clock().now() - Time.from_msg(message.header.stamp)).nanoseconds * 1e-9
        except ValueError as error:  # a stamp rclpy cannot represent
            problem = f'TwistStamped refused: its stamp is not a time ({error})'
        else:
            problem = stamp_problem(age_s, self.parameters['cmd_timeout'], self.parameters['stamp_tolerance'])
        if problem is None:
            self._on_twist(message.twist, message.header.stamp)
            return
        self.counts['cmd_vel'] += 1
        self.counts['stale_stamp'] += 1
        self.last_cmd_time = self.steady.now()
        self.request, self.drive = None, stop(problem + ': stopped')
        self._report_notes()
        self._publish_drive()

    def _on_twist(self, twist, stamp=None):
        """Map one cmd_vel and publish the result at once (the timer repeats it while it is fresh)."""
        self.counts['cmd_vel'] += 1
        self.last_cmd_time = self.steady.now()
        unsupported = {'linear.y': twist.linear.y, 'linear.z': twist.linear.z,
                       'angular.x': twist.angular.x, 'angular.y': twist.angular.y}
        if self.lookup is None:
            self.request, self.drive = None, stop(f'no calibration ({self.table_problem}): stopped')
        else:
            self.request = (twist.linear.x, twist.angular.z, unsupported)
            self.drive = self._drive_for_request()
        if self.drive.notes:
            refused = not all(math.isfinite(v) for v in (twist.linear.x, twist.angular.z, *unsupported.values()))
            self.counts['refused' if refused else 'saturated'] += 1
            self._report_notes()
        if self.timed_out:
            self.timed_out = False
            self.get_logger().info('cmd_vel received: driving')
        self._publish_drive(stamp)

    def _report_notes(self):
        """The current drive's notes to the log (throttled) and, for a while, to diagnostics."""
        self.last_notes, self.last_note_time = self.drive.notes, self.last_cmd_time
        self._warn_throttled('cmd_vel: ' + '; '.join(self.drive.notes))

    def _warn_throttled(self, text):
        """Warn at most every WARN_THROTTLE_S per kind of problem, so one kind cannot hide another."""
        kind = re.sub(r'[-+]?[0-9][0-9.e+-]*|nan|inf', '#', text)
        now = self.steady.now()
        last = self.warned_at.get(kind)
        if last is None or (now - last).nanoseconds * 1e-9 >= WARN_THROTTLE_S:
            self.warned_at[kind] = now
            self.get_logger().warning(text)

    def _publish_drive(self, stamp=None):
        """Publish the current drive; stamp: that of the TwistStamped it answers, else now."""
        fresh = (self.last_cmd_time is not None and
                 (self.steady.now() - self.last_cmd_time).nanoseconds * 1e-9 <= self.parameters['cmd_timeout'])
        if not fresh and not self.timed_out:
            self.timed_out = True
            self.request, self.drive = None, stop()
            self.feedback.stop()
            self.get_logger().info(f'no cmd_vel for {self.parameters["cmd_timeout"]} s: stopped (enable=false)')
        elif fresh and stamp is None and self.request is not None and self.lookup is not None \
                and self.parameters['feedback']:
            self.drive = self._drive_for_request()  # the timer's tick: the feedback corrects again
        command = DriveCommand(
            ac_amplitude_vpp=self.drive.vpp if fresh else 0.0, bias_v=self.drive.bias_v if fresh else 0.0,
            frequency_hz=self.table.frequency_hz if self.table else self.parameters['frequency'],
            waveform=self.table.waveform if self.table else DriveCommand.WAVEFORM_SQUARE,
            enable=bool(fresh and self.drive.enable))
        command.header.stamp = stamp if stamp is not None else self.get_clock().now().to_msg()
        command.header.frame_id = 'base_link'
        self.publisher.publish(command)
        self._pace(fresh)

    def _publish_diagnostics(self):
        now = self.steady.now()
        recent = self.last_note_time is not None and (now - self.last_note_time).nanoseconds * 1e-9 < NOTE_SHOWN_S
        wrong_type = other_type_publishers(self, self.parameters['stamped'])
        if wrong_type:
            expected = 'TwistStamped' if self.parameters['stamped'] else 'Twist'
            mismatch = (f'cmd_vel from {", ".join(wrong_type)} is not received: this controller takes {expected} '
                        f'(stamped:={str(self.parameters["stamped"]).lower()}); give every node of the stack the same '
                        '`stamped` (scripts: --stamped)')
            self._warn_throttled(mismatch)
        if self.lookup is None:
            level, message = ERROR, f'no calibration: robot stopped ({self.table_problem})'
        elif wrong_type:
            level, message = WARN, mismatch
        elif recent:
            level, message = WARN, '; '.join(self.last_notes)
        elif self.timed_out:
            level, message = OK, 'idle: no fresh cmd_vel, robot stopped'
        else:
            level, message = OK, 'driving'
        values = {'calibration_file': self.table_path, 'envelope': self._envelope_text(),
                  'drive_vpp': f'{self.drive.vpp:.1f}', 'drive_bias_v': f'{self.drive.bias_v:.1f}',
                  'enable': self.drive.enable and not self.timed_out,
                  'predicted_speed_m_s': f'{self.drive.speed_m_s:.4f}',
                  'predicted_yaw_rate_rad_s': f'{self.drive.yaw_rate_rad_s:.3f}',
                  'feedback': self.feedback_state if self.parameters['feedback'] else 'off',
                  'measured_speed_m_s': f'{self.feedback.speed:.4f}',
                  'measured_yaw_rate_rad_s': f'{self.feedback.yaw_rate:.3f}',
                  'curvature_correction_1_m': f'{self.feedback.curvature_correction:.2f}',
                  'speed_correction_m_s': f'{self.feedback.speed_correction:.4f}',
                  **{f'{name}_count': count for name, count in self.counts.items()},
                  'last_note': '; '.join(self.last_notes)}
        self.diagnostics.publish(level, message, values)

    def on_shutdown(self):
        """Last words: high voltage off."""
        self.drive, self.last_cmd_time = stop(), None
        self._publish_drive()
        self.publisher.wait_for_all_acked(Duration(seconds=LAST_WORDS_WAIT_S))


def main(args=None) -> int:
    return run_node(ControllerNode, args)


if __name__ == '__main__':
    sys.exit(main())
