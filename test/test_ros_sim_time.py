"""Simulated time: what a node says while its use_sim_time clock waits (footpad_robot.clock_wait, plain pytest),
then over real DDS: a node without /clock says it waits, and run_sim.sh --sim-time publishes /clock and its
use_sim_time stack drives."""
from footpad_robot.clock_wait import REPEAT_S, STALLED_S, ClockWaitReport
from test_scripts import SIM_NODES, cleanup, start_stack, wait_until_started  # noqa: F401 (cleanup: a fixture)


def test_clock_wait_report_says_waiting_running_stalled_and_running_again():
    report = ClockWaitReport()
    assert report.check(False, 123, 0.0) is None  # wall clock: nothing to say
    level, text = report.check(True, 0, 1.0)
    assert level == 'warning' and 'waiting' in text and 'publish_clock:=true' in text
    assert report.check(True, 0, 2.0) is None  # said once ...
    assert report.check(True, 0, 1.0 + REPEAT_S)[0] == 'warning'  # ... and again after a while
    level, text = report.check(True, 5_000_000_000, 20.0)
    assert level == 'info' and '/clock is running (at 5.000 s)' in text
    assert report.check(True, 5_100_000_000, 21.0) is None
    level, text = report.check(True, 5_100_000_000, 21.0 + STALLED_S)
    assert level == 'warning' and 'has not moved' in text and '5.100 s' in text
    assert report.check(True, 5_200_000_000, 25.0)[0] == 'info'
    assert report.check(False, 5_200_000_000, 26.0) is None


def test_sim_time_stack_publishes_clock_drives_and_every_node_reports_on_diagnostics(tmp_path, cleanup, start_node,
                                                                                    ros_node):
    """run_sim.sh --sim-time, and beside it the nodes the script does not start, in a namespace (/robot9), with
    use_sim_time:=true: first they say they wait for /clock, then they run; cmd_vel drives the robot through
    the use_sim_time controller and driver; /diagnostics holds a status of every node, each named with its
    namespace and with a hardware id."""
    import math
    import os
    import signal

    from diagnostic_msgs.msg import DiagnosticArray
    from geometry_msgs.msg import Twist
    from nav_msgs.msg import Odometry
    from msg_defs.msg import DriveCommand
    from rosgraph_msgs.msg import Clock

    extra = ['-r', '__ns:=/robot9', '-p', 'use_sim_time:=true']
    others = [start_node('recorder', '--ros-args', *extra, '-p', f'output:={tmp_path / "run.mcap"}'),
              start_node('teleop_key', '--ros-args', *extra),
              start_node('gas_survey', '--ros-args', *extra, '-p', f'output_dir:={tmp_path}'),
              start_node('path_follower', '--ros-args', *extra)]
    for node in others:
        node.wait_for_output('no /clock has arrived: waiting for it', timeout=30)

    script, logs = start_stack(tmp_path, '--sim-time')
    cleanup(script)
    wait_until_started(script, logs, SIM_NODES)
    clocks, poses, statuses = [], [], {}
    ros_node.create_subscription(Clock, '/clock', clocks.append, 10)
    ros_node.create_subscription(Odometry, '/odom', lambda m: poses.append((m.pose.pose.position.x, m.pose.pose.position.y)), 10)
    ros_node.create_subscription(DiagnosticArray, '/diagnostics', lambda m: statuses.update((s.name, s) for s in m.status), 50)
    applied = []
    ros_node.create_subscription(DriveCommand, '/actuation', lambda m: m.enable and applied.append(m), 10)
    cmd_vel = ros_node.create_publisher(Twist, '/cmd_vel', 10)
    assert ros_node.spin_until(lambda: clocks and poses and cmd_vel.get_subscription_count() > 0, 30.0)
    for node in others:
        node.wait_for_output('/clock is running', timeout=10)
    for name in SIM_NODES:
        wait_in_log(logs / f'{name}.log', '/clock is running')

    command = Twist()
    command.linear.x = 0.05
    # Drive until the driver applies it, then measure 2 s of driving: discovery is not symmetric (this publisher
    # can see the controller's subscription a second or more before that subscription matches it: 1.65 s in a
    # failed run, the first 33 cmd_vel lost), and the driver takes drive_command only 3 s after its start.
    assert ros_node.spin_until(lambda: cmd_vel.publish(command) or applied, 10.0), 'no cmd_vel reached the output'
    start = poses[-1]
    for _ in range(40):  # 2 s at 20 Hz
        cmd_vel.publish(command)
        ros_node.spin_for(0.05)
    assert math.dist(poses[-1], start) > 0.03, (start, poses[-1])
    assert clocks[-1].clock.sec * 1e9 + clocks[-1].clock.nanosec > clocks[0].clock.sec * 1e9 + clocks[0].clock.nanosec

    expected = ['/sim_node', '/driver_node: safety gate', '/driver_node: device', '/controller_node',
                '/gas_sensor_node', '/robot9/recorder', '/robot9/teleop_key', '/robot9/gas_survey', '/robot9/path_follower']
    assert ros_node.spin_until(lambda: set(expected) <= set(statuses), 10.0), sorted(statuses)
    assert all(status.hardware_id for status in statuses.values()), {n: s.hardware_id for n, s in statuses.items()}
    assert statuses['/robot9/gas_survey'].hardware_id == 'robot9'
    os.kill(script.pid, signal.SIGINT)
    assert script.wait(timeout=30) == 0, (tmp_path / 'script.err').read_text()



def wait_in_log(path, pattern, timeout=10.0):
    """Until pattern appears in the log file of a node the script started."""
    import re
    import time

    deadline = time.monotonic() + timeout
    while not re.search(pattern, path.read_text(errors='replace')):
        assert time.monotonic() < deadline, f'no {pattern!r} in {path.name}:\n{path.read_text(errors="replace")}'
        time.sleep(0.1)
