"""sim_node: the pure real-time fleet (robot_sim.realtime) with plain pytest, then the node over real DDS.

The node tests start the installed sim_node, publish `actuation` from an rclpy node in this process and read
`odom`, `diagnostics`, `/clock` and the `reset` services, as the driver and the controller would.
"""
import math
import time

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from robot_sim.dynamics import CMD_ENABLE, COMMAND_RANGE
from robot_sim.gait import DEFAULT_DT
from robot_sim.presets import load_params_row
from robot_sim.realtime import MAX_TICK_WALL_S, RealTimeFleet, command_problem, fleet_poses

WALK = dict(vpp=500.0, freq_hz=160.0, bias_v=0.0, waveform='square', enable=True)
# With the drive switched off mid-hop the robot lands and settles: 0.1-0.15 s with the hop-bounded tethered
# preset, 0.8-1.5 s with an earlier one that hopped centimetres high. So "rests without drift" is checked
# as: it comes to rest within SETTLE_TIMEOUT_S, and then does not move by more than STILL_M.
SETTLE_TIMEOUT_S = 5.0
STILL_M = 1e-6
MESSAGE_FIELDS = {'vpp': 'ac_amplitude_vpp', 'freq_hz': 'frequency_hz', 'bias_v': 'bias_v', 'waveform': 'waveform'}


# --- robot_sim.realtime, no ROS ---------------------------------------------------------------------------

@pytest.mark.parametrize('field, value, reason', [
    ('vpp', math.nan, 'not a finite number'), ('freq_hz', math.inf, 'not a finite number'),
    ('bias_v', -math.inf, 'not a finite number'), ('vpp', -1.0, 'outside the model range'),
    ('freq_hz', -160.0, 'outside the model range'), ('vpp', COMMAND_RANGE['vpp'][1] + 1, 'outside the model range'),
    ('bias_v', COMMAND_RANGE['bias_v'][0] - 1, 'outside the model range'),
    ('freq_hz', COMMAND_RANGE['freq_hz'][1] + 1, 'outside the model range'),
    ('waveform', 'triangle', 'not one of square, sine'), ('waveform', '', 'not one of square, sine'),
])
def test_command_problem_names_the_bad_field(field, value, reason):
    problem = command_problem(**{**WALK, field: value})
    assert problem is not None and reason in problem and MESSAGE_FIELDS[field] in problem


def test_command_problem_accepts_the_model_range_and_off():
    assert command_problem(**WALK) is None
    assert command_problem(0.0, 0.0, 0.0, 'square', False) is None  # the driver's OFF
    low = {key: bounds[0] for key, bounds in COMMAND_RANGE.items()}
    high = {key: bounds[1] for key, bounds in COMMAND_RANGE.items()}
    for corner in (low, high):
        assert command_problem(corner['vpp'], corner['freq_hz'], corner['bias_v'], 'sine', True) is None


def test_fleet_poses_are_spaced_along_y():
    np.testing.assert_allclose(fleet_poses(3, 0.1, -0.05, 0.5, 0.05),
                               [[0.1, -0.05, 0.5], [0.1, 0.0, 0.5], [0.1, 0.05, 0.5]])


def _fleet(count=1, poses=None, timeout=0.5, factor=1.0, period=0.01):
    row = load_params_row('tethered', 'paper')
    poses = fleet_poses(count, 0.0, 0.0, 0.0, 0.05) if poses is None else poses
    return RealTimeFleet([row] * count, poses, DEFAULT_DT, period, timeout, factor)


def _run(sim, start_tick, end_tick):
    """Advance sim through 10 ms periods start_tick..end_tick (inclusive) on time; the last Tick."""
    for k in range(start_tick, end_tick + 1):
        (tick,) = sim.advance(0.01 * k)
    return tick


def test_pacing_gives_one_tick_per_period_and_skips_what_it_cannot_catch_up():
    sim = _fleet(factor=2.0, period=0.01)
    (tick,) = sim.advance(0.0101)  # a little late: still period 1
    assert tick.steps == round(0.02 / DEFAULT_DT) and tick.sim_time == pytest.approx(0.02)
    assert sim.advance(0.0149) == []  # early for period 2
    ticks = sim.advance(0.0398)  # late: periods 2, 3 and 4 at once, each its own sample
    assert [t.sim_time for t in ticks] == pytest.approx([0.04, 0.06, 0.08])
    ticks = sim.advance(5.04)  # a stall: one call catches up at most MAX_TICK_WALL_S
    assert len(ticks) == round(MAX_TICK_WALL_S / 0.01)
    assert sim.skipped_sim_time == pytest.approx(2.0 * (5.04 - 0.04 - MAX_TICK_WALL_S))
    assert len(sim.advance(5.05)) == 1  # then on pace again


def test_periods_that_are_not_whole_steps_do_not_drift():
    sim = _fleet(period=1 / 30)  # 3333.3 steps
    steps = [tick.steps for k in range(1, 301) for tick in sim.advance(k / 30)]
    assert len(steps) == 300 and set(steps) == {3333, 3334}
    assert sim.sim_time == pytest.approx(10.0, abs=DEFAULT_DT)


def test_a_period_shorter_than_a_step_is_refused():
    with pytest.raises(ValueError, match='shorter than one integration step'):
        _fleet(period=1e-4, factor=0.01)
    assert len(_fleet(period=1e-3, factor=0.01).advance(0.5)) > 0  # the parameter ranges' extreme: 1 step


def test_resting_robots_do_not_drift():
    sim = _fleet(count=2, poses=[[0.01, 0.02, 0.3], [0.0, 0.05, 0.0]])
    sim.command(1, 0.0, 160.0, 0.0, 'square', False, wall_time=0.0)  # enable=false; robot 0 never commanded
    tick = _run(sim, 1, 50)
    np.testing.assert_allclose(tick.poses, [[0.01, 0.02, 0.3], [0.0, 0.05, 0.0]], atol=1e-9)
    np.testing.assert_allclose(tick.twists, 0.0, atol=1e-7)
    assert not tick.driving.any()


def test_walking_twist_is_in_the_body_frame_and_stale_commands_rest():
    sim = _fleet(poses=[[0.0, 0.0, math.pi / 2]], timeout=0.3)  # facing +y
    sim.command(0, **WALK, wall_time=0.0)
    tick = _run(sim, 1, 30)
    assert tick.driving.all()
    assert tick.poses[0, 1] > 0.005 and abs(tick.poses[0, 0]) < 0.3 * tick.poses[0, 1]
    assert tick.twists[0, 0] > 0.01  # forward in base_link although the robot moves along odom's y
    history = []
    for k in range(31, 31 + round(SETTLE_TIMEOUT_S / 0.01)):  # no command since t=0: stale after 0.3 s
        tick = _run(sim, k, k)
        assert not tick.driving.any()
        history.append(tick.poses[0].copy())
        if len(history) > 30 and np.ptp(history[-30:], axis=0).max() < STILL_M:
            break
    else:
        pytest.fail(f'still moving {SETTLE_TIMEOUT_S} s after the command went stale')
    tick = _run(sim, k + 1, k + 50)  # and then it stays
    np.testing.assert_allclose(tick.poses[0], history[-1], atol=STILL_M)


def test_a_refused_command_keeps_the_last_good_one():
    sim = _fleet()
    assert sim.command(0, **{**WALK, 'bias_v': -150.0}, wall_time=0.0) is None
    before = sim.good_commands.copy()
    assert 'bias_v' in sim.command(0, **{**WALK, 'bias_v': math.nan}, wall_time=0.01)
    assert 'ac_amplitude_vpp' in sim.command(0, **{**WALK, 'vpp': -5.0}, wall_time=0.02)
    np.testing.assert_array_equal(sim.good_commands, before)
    assert sim.command_age(0.3)[0] == pytest.approx(0.0)  # simulated time has not moved: the smaller age


@pytest.mark.parametrize('garbage', [dict(vpp=math.nan), dict(freq_hz=math.inf), dict(bias_v=-1e9),
                                     dict(waveform='saw'), dict(vpp=math.nan, freq_hz=math.nan, bias_v=math.nan,
                                                                waveform='')], ids=str)
def test_enable_false_is_taken_whatever_its_other_fields_hold(garbage):
    # Issue 15, finding 7: enable=false with NaN fields was refused, and the last good command drove 0.5 s more.
    sim = _fleet()
    sim.command(0, **WALK, wall_time=0.0)
    assert _run(sim, 1, 5).driving.all()
    assert sim.command(0, **{**WALK, **garbage, 'enable': False}, wall_time=0.05) is None, 'off is never refused'
    assert not _run(sim, 6, 6).driving.any(), 'the robot rests at once'
    assert sim.good_commands[0, CMD_ENABLE] == 0.0 and np.isfinite(sim.good_commands[0]).all()


_ANY_NUMBER = st.one_of(st.floats(allow_nan=True, allow_infinity=True, width=64),
                        st.floats(-1000.0, 1000.0))
_COMMAND = st.tuples(st.floats(0.0, 500.0) | _ANY_NUMBER, st.floats(100.0, 450.0) | _ANY_NUMBER,
                     st.floats(-250.0, 250.0) | _ANY_NUMBER, st.sampled_from(['square', 'sine', 'saw', '']),
                     st.booleans(), st.integers(1, 5))


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(_COMMAND, min_size=1, max_size=15))
def test_any_actuation_sequence_keeps_odom_finite_and_bounded(sequence):
    """In-range, out-of-range and garbage commands mixed, each held 1-5 periods: the output stays finite and
    the robot stays within what its top speed allows."""
    sim = _fleet()
    period = 0
    for vpp, freq, bias, waveform, enable, hold in sequence:
        sim.command(0, vpp, freq, bias, waveform, enable, wall_time=0.01 * period)
        for _ in range(hold):
            period += 1
            (tick,) = sim.advance(0.01 * period)
            assert np.isfinite(tick.poses).all() and np.isfinite(tick.twists).all()
            assert not tick.diverged.any()
    assert np.hypot(*sim.fleet.poses()[0, :2]) < 1.0 * sim.sim_time + 1e-3  # slower than 1 m/s


def test_reset_puts_robots_back_and_keeps_the_others():
    sim = _fleet(count=2)
    sim.command(0, **WALK, wall_time=0.0)
    sim.command(1, **WALK, wall_time=0.0)
    _run(sim, 1, 20)
    moved = sim.fleet.poses()
    sim.reset([0])
    poses = sim.fleet.poses()
    np.testing.assert_allclose(poses[0], [0.0, 0.0, 0.0])
    np.testing.assert_array_equal(poses[1], moved[1])


# --- the node over real DDS -------------------------------------------------------------------------------

def _yaw(message):
    q = message.pose.pose.orientation
    return 2.0 * math.atan2(q.z, q.w)


class Robot:
    """One simulated robot seen from outside: actuation published at the driver's 50 Hz, odom recorded."""

    def __init__(self, ros_node, namespace=''):
        from msg_defs.msg import DriveCommand
        from nav_msgs.msg import Odometry

        prefix = f'{namespace}/' if namespace else ''
        self.node = ros_node
        self.odom = []
        self.command = None  # None: publish nothing
        self.publisher = ros_node.create_publisher(DriveCommand, prefix + 'actuation', 10)
        ros_node.create_subscription(Odometry, prefix + 'odom', self.odom.append, 50)
        ros_node.create_timer(0.02, self._publish)
        self._message_type = DriveCommand

    def _publish(self):
        if self.command is not None:
            self.send(**self.command)

    def send(self, vpp=500.0, freq_hz=160.0, bias_v=0.0, waveform='square', enable=True):
        self.publisher.publish(self._message_type(ac_amplitude_vpp=vpp, frequency_hz=freq_hz, bias_v=bias_v,
                                                  waveform=waveform, enable=enable))

    def connected(self):
        return self.publisher.get_subscription_count() > 0 and bool(self.odom)

    def pose(self):
        message = self.odom[-1]
        return message.pose.pose.position.x, message.pose.pose.position.y, _yaw(message)

    def turned_since(self, index):
        """Yaw change [rad] from odom message index to the latest, unwrapped."""
        yaws = np.unwrap([_yaw(message) for message in self.odom[index:]])
        return yaws[-1] - yaws[0]

    def drive_for(self, seconds, **command):
        self.command = {**WALK, **command}
        self.node.spin_for(seconds)


def _settle(ros_node, robot):
    """Spin until robot's odom has not moved by STILL_M for 0.3 s; return that pose."""
    def still():
        poses = [(m.pose.pose.position.x, m.pose.pose.position.y, _yaw(m)) for m in robot.odom[-30:]]
        return len(poses) == 30 and np.ptp(poses, axis=0).max() < STILL_M
    assert ros_node.spin_until(still, timeout=SETTLE_TIMEOUT_S), f'not at rest: {robot.pose()}'
    return robot.pose()


def _start(start_node, *parameters):
    args = ['--ros-args'] + [item for parameter in parameters for item in ('-p', parameter)]
    node = start_node('sim_node', *args)
    node.wait_for_output(r'sim_node started', timeout=30)
    return node


def _wait_connected(ros_node, *robots):
    assert ros_node.spin_until(lambda: all(robot.connected() for robot in robots), timeout=15), 'no discovery'


def _call(ros_node, name):
    from std_srvs.srv import Trigger

    client = ros_node.create_client(Trigger, name)
    assert ros_node.spin_until(client.service_is_ready, timeout=10), f'no service {name}'
    future = client.call_async(Trigger.Request())
    assert ros_node.spin_until(future.done, timeout=5)
    return future.result()


def test_odom_walks_forward_and_turns_the_right_way(start_node, ros_node):
    sim = _start(start_node)
    robot = Robot(ros_node)
    _wait_connected(ros_node, robot)
    assert ros_node.count_publishers('/clock') == 0  # real_time_factor 1: no /clock
    ros_node.spin_for(0.3)  # no actuation: at rest at the origin
    message = robot.odom[-1]
    assert (message.header.frame_id, message.child_frame_id) == ('odom', 'base_link')
    assert min(message.pose.covariance[i * 7] for i in range(6)) > 0
    assert min(message.twist.covariance[i * 7] for i in range(6)) > 0
    assert max(abs(value) for value in robot.pose()) < 1e-9

    robot.drive_for(1.0, bias_v=0.0)
    x, y, yaw = robot.pose()
    assert x > 0.02 and abs(y) < 0.2 * x and abs(yaw) < 0.2, robot.pose()
    assert np.mean([m.twist.twist.linear.x for m in robot.odom[-20:]]) > 0.01

    turns = {}
    for bias in (-150.0, 150.0):
        robot.command = None
        assert _call(ros_node, 'reset').success
        count = len(robot.odom)
        robot.drive_for(1.0, bias_v=bias)
        turns[bias] = (robot.turned_since(count), np.mean([m.twist.twist.angular.z for m in robot.odom[-20:]]))
        # Walks forward while turning, not on the spot: at -150 V on paper it circles with R ~ 18 mm, so
        # the path walked counts, not the distance from the start.
        track = np.array([[m.pose.pose.position.x, m.pose.pose.position.y] for m in robot.odom[count:]])
        assert np.sum(np.hypot(*np.diff(track, axis=0).T)) > 0.02
        assert np.mean([m.twist.twist.linear.x for m in robot.odom[-20:]]) > 0.01
    assert turns[-150.0][0] > 0.3 and turns[-150.0][1] > 0, turns  # negative bias: counterclockwise
    assert turns[150.0][0] < -0.3 and turns[150.0][1] < 0, turns
    assert sim.stop() == 0


def test_rests_without_drift_when_disabled_or_stale(start_node, ros_node):
    _start(start_node, 'actuation_timeout:=0.3')
    robot = Robot(ros_node)
    _wait_connected(ros_node, robot)
    robot.drive_for(0.3)
    robot.command = dict(WALK, enable=False)
    still = _settle(ros_node, robot)
    robot.drive_for(0.5, enable=False)
    assert still[0] > 0.005
    np.testing.assert_allclose(robot.pose(), still, atol=STILL_M)

    robot.drive_for(0.3)
    assert robot.pose()[0] > still[0] + 0.005
    robot.command = None  # the driver went silent: stale after 0.3 s
    ros_node.spin_for(0.3)
    still = _settle(ros_node, robot)
    ros_node.spin_for(0.5)
    np.testing.assert_allclose(robot.pose(), still, atol=STILL_M)


def test_bad_actuation_is_refused_and_the_last_good_command_stays(start_node, ros_node):
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus

    sim = _start(start_node, 'actuation_timeout:=3.0')
    robot = Robot(ros_node)
    statuses = []
    ros_node.create_subscription(DiagnosticArray, 'diagnostics', lambda m: statuses.extend(m.status), 20)
    _wait_connected(ros_node, robot)
    robot.drive_for(0.5, bias_v=-150.0)
    robot.command = None  # only bad commands from now on; a good one taken by mistake would show in odom
    start = len(robot.odom) - 1
    bad = [dict(vpp=math.nan), dict(freq_hz=math.inf), dict(bias_v=-math.inf), dict(vpp=-10.0),
           dict(freq_hz=-160.0), dict(vpp=900.0), dict(bias_v=500.0), dict(waveform='triangle')]
    for _ in range(5):  # 1 s of garbage at 40 messages a second
        for fields in bad:
            robot.send(**{**WALK, 'bias_v': 150.0, **fields})
            ros_node.spin_for(0.025)
    # Still turning counterclockwise with the last good command (bias -150 V), not stopped, not clockwise.
    assert robot.turned_since(start) > 0.3, robot.turned_since(start)

    def refused_all():
        return [s for s in statuses if s.level == DiagnosticStatus.ERROR and 'refused' in s.message
                and {kv.key: kv.value for kv in s.values}.get('refused_count') == str(5 * len(bad))]
    assert ros_node.spin_until(refused_all, timeout=3), [(s.level, s.message) for s in statuses]
    values = {kv.key: kv.value for kv in refused_all()[-1].values}
    assert (values['vpp'], values['bias_v'], values['enable']) == ('500', '-150', 'True')
    output = sim.output()
    assert 'actuation refused' in output and 'not a finite number' in output
    assert output.count('actuation refused') <= 3  # throttled: about one line a second
    assert all(math.isfinite(value) for m in robot.odom for value in
               (m.pose.pose.position.x, m.pose.pose.position.y, m.twist.twist.linear.x))


def test_reset_service_returns_to_the_initial_pose(start_node, ros_node):
    initial = (0.1, -0.05, 0.5)
    _start(start_node, 'initial_x:=0.1', 'initial_y:=-0.05', 'initial_yaw:=0.5')
    robot = Robot(ros_node)
    _wait_connected(ros_node, robot)
    np.testing.assert_allclose(robot.pose(), initial, atol=1e-9)
    robot.drive_for(0.5)
    x, y, _ = robot.pose()
    assert math.hypot(x - initial[0], y - initial[1]) > 0.01
    assert (y - initial[1]) > 0  # facing 0.5 rad left of x: walking forward gains y
    robot.drive_for(0.1, enable=False)
    response = _call(ros_node, 'reset')
    assert response.success and 'x=0.1000' in response.message
    # Odom published before the reset may still be on its way (under load, several samples): judge the pose
    # by the first odom stamped after the reset's answer.
    answered = ros_node.get_clock().now().nanoseconds * 1e-9
    after_reset = lambda: [m for m in robot.odom if m.header.stamp.sec + m.header.stamp.nanosec * 1e-9 > answered]
    assert ros_node.spin_until(lambda: after_reset(), timeout=5), 'no odom after the reset'
    first = after_reset()[0]
    np.testing.assert_allclose((first.pose.pose.position.x, first.pose.pose.position.y, _yaw(first)), initial,
                               atol=1e-9)

    # A new initial pose is taken at the next reset; the structural parameters are read-only.
    from rclpy.parameter import Parameter
    from rclpy.parameter_client import AsyncParameterClient

    parameters = AsyncParameterClient(ros_node, 'sim_node')
    assert ros_node.spin_until(parameters.services_are_ready, timeout=10)
    future = parameters.set_parameters([Parameter('initial_x', value=-0.2), Parameter('robots', value=['a', 'b'])])
    assert ros_node.spin_until(future.done, timeout=5)
    assert [result.successful for result in future.result().results] == [True, False]
    np.testing.assert_allclose(robot.pose(), initial, atol=1e-9)
    assert 'x=-0.2000' in _call(ros_node, 'reset').message
    count = len(robot.odom)
    ros_node.spin_until(lambda: len(robot.odom) > count + 3, timeout=2)
    np.testing.assert_allclose(robot.pose(), (-0.2, initial[1], initial[2]), atol=1e-9)


def test_invalid_robot_namespaces_refuse_to_start(start_node):
    node = start_node('sim_node', '--ros-args', '-p', 'robots:=[robot1,robot1]')
    assert node.process.wait(timeout=30) != 0
    assert 'namespaces must be distinct' in node.output()


def test_fleet_of_three_each_robot_answers_only_its_own_actuation(start_node, ros_node):
    _start(start_node, 'robots:=[robot1,robot2,robot3]')
    robots = [Robot(ros_node, f'robot{k}') for k in (1, 2, 3)]
    _wait_connected(ros_node, *robots)
    robots[1].drive_for(0.8)
    x, y, _ = robots[1].pose()
    assert x > 0.01 and abs(y - 0.05) < 0.5 * x, robots[1].pose()
    np.testing.assert_allclose(robots[0].pose(), (0.0, 0.0, 0.0), atol=1e-9)
    np.testing.assert_allclose(robots[2].pose(), (0.0, 0.1, 0.0), atol=1e-9)

    robots[0].drive_for(0.3)  # robot2 still walks, robot1 now too; then robot1 off and reset alone
    robots[0].drive_for(0.1, enable=False)
    assert _call(ros_node, 'robot1/reset').success
    x2 = robots[1].pose()[0]
    # odom sent before the reset can still be queued here (a few, under load): wait for the reset pose
    assert ros_node.spin_until(lambda: np.allclose(robots[0].pose(), (0.0, 0.0, 0.0), rtol=0, atol=1e-9), timeout=5), robots[0].pose()
    count = len(robots[0].odom)
    ros_node.spin_until(lambda: len(robots[0].odom) > count + 20, timeout=2)
    np.testing.assert_allclose(robots[0].pose(), (0.0, 0.0, 0.0), atol=1e-9)  # and it stays there
    assert robots[1].pose()[0] > x2 > 0.02  # robot2 not reset, still walking
    robots[1].drive_for(0.1, enable=False)
    assert _call(ros_node, 'reset').success  # the node's own reset: every robot
    initials = fleet_poses(3, 0.0, 0.0, 0.0, 0.05)
    ros_node.spin_until(lambda: all(np.allclose(robot.pose(), initial, rtol=0, atol=1e-9)
                                    for robot, initial in zip(robots, initials)), timeout=5)
    for robot, initial in zip(robots, initials):
        np.testing.assert_allclose(robot.pose(), initial, atol=1e-9)


def test_real_time_factor_publishes_clock(start_node, ros_node):
    from rosgraph_msgs.msg import Clock

    _start(start_node, 'real_time_factor:=2.0')
    robot = Robot(ros_node)
    clocks = []
    ros_node.create_subscription(Clock, '/clock', lambda m: clocks.append((time.monotonic(), m.clock)), 50)
    _wait_connected(ros_node, robot)
    assert ros_node.spin_until(lambda: len(clocks) > 5, timeout=5)
    ros_node.spin_for(1.0)
    (wall0, clock0), (wall1, clock1) = clocks[5], clocks[-1]
    simulated = (clock1.sec - clock0.sec) + 1e-9 * (clock1.nanosec - clock0.nanosec)
    assert simulated / (wall1 - wall0) == pytest.approx(2.0, rel=0.15)
    published = {(c.sec, c.nanosec) for _, c in clocks}
    stamp = robot.odom[len(robot.odom) // 2].header.stamp  # odom is stamped with the simulated clock
    assert (stamp.sec, stamp.nanosec) in published
