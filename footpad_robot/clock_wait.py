"""use_sim_time: a node whose clock waits for /clock says so, instead of doing nothing in silence.

With use_sim_time:=true a node's ROS clock stands at 0 until the first /clock message, and every timer on it
waits; when /clock stops (the simulator paused or died) they wait again. ClockWaitReport turns what the clock
does into the log lines a user needs; watch_clock (node_runner calls it for every node) checks it each second
on the steady clock, which runs whatever /clock does.
"""
from typing import Optional, Tuple

CHECK_PERIOD_S = 1.0
REPEAT_S = 10.0  # a node still waiting says so again this often
STALLED_S = 3.0  # /clock that has not moved this long (wall time) counts as stopped

INFO, WARN = 'info', 'warning'


class ClockWaitReport:
    """Fed the node's use_sim_time, its ROS time and the wall time at each check; returns what to log."""

    def __init__(self):
        self.state = 'wall'  # wall (no sim time) | waiting | running | stalled
        self.reported_at = None
        self.last_ros_ns, self.moved_at = None, None

    def check(self, use_sim_time: bool, ros_ns: int, wall_s: float) -> Optional[Tuple[str, str]]:
        if not use_sim_time:
            self.state = 'wall'
            return None
        if ros_ns != self.last_ros_ns:
            self.last_ros_ns, self.moved_at = ros_ns, wall_s
        if ros_ns == 0:
            return self._enter('waiting', wall_s, WARN, 'use_sim_time is true and no /clock has arrived: waiting '
                               'for it (nothing runs until then). Start sim_node with publish_clock:=true (the '
                               "scripts' --sim-time does), or set use_sim_time:=false")
        if wall_s - self.moved_at >= STALLED_S:
            return self._enter('stalled', wall_s, WARN, f'use_sim_time: /clock has not moved for '
                               f'{wall_s - self.moved_at:.0f} s (stopped at {ros_ns * 1e-9:.3f} s): waiting for it')
        if self.state != 'running':
            self.state = 'running'
            return INFO, f'use_sim_time: /clock is running (at {ros_ns * 1e-9:.3f} s); this node follows it'
        return None

    def _enter(self, state, wall_s, level, text):
        if self.state == state and wall_s - self.reported_at < REPEAT_S:
            return None
        self.state, self.reported_at = state, wall_s
        return level, text


def watch_clock(node):
    """Log on node's logger whenever its use_sim_time clock waits for /clock, and when it runs again."""
    import time

    from rclpy.clock import Clock, ClockType

    report = ClockWaitReport()
    logger = node.get_logger()

    def check():
        said = report.check(bool(node.get_parameter('use_sim_time').value), node.get_clock().now().nanoseconds,
                            time.monotonic())
        # rclpy refuses one call site that logs at two severities, hence two calls.
        if said and said[0] == WARN:
            logger.warning(said[1])
        elif said:
            logger.info(said[1])

    return node.create_timer(CHECK_PERIOD_S, check, clock=Clock(clock_type=ClockType.STEADY_TIME))
