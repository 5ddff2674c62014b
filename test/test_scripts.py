"""The launch-free scripts: every node they start is stopped, drivers first, on Ctrl-C and when one node dies."""
import math
import os
import re
import signal
import subprocess
import time
from pathlib import Path

import pytest

from conftest import REPO

SIM_NODES = ['sim_node', 'driver_node', 'controller_node', 'gas_sensor_node']


def children_of(pid):
    """The processes pid started, but for the script's own `sleep` between checks."""
    children = []
    for entry in Path('/proc').iterdir():
        if entry.name.isdigit():
            try:
                parent = int((entry / 'stat').read_text().rsplit(')', 1)[1].split()[1])
                program = (entry / 'cmdline').read_bytes().split(b'\0')[0]
            except OSError:
                continue
            if parent == pid and b'sleep' not in program:
                children.append(int(entry.name))
    return children


def alive(pid):
    try:
        state = Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()[0]
    except OSError:
        return False
    return state != 'Z'


def start_stack(tmp_path, *args):
    logs = tmp_path / 'logs'
    stderr = open(tmp_path / 'script.err', 'w')
    script = subprocess.Popen([str(REPO / 'scripts' / 'run_sim.sh'), '--logs', str(logs), *args],
                              stdout=subprocess.DEVNULL, stderr=stderr, start_new_session=True)
    return script, logs


def is_node(pid):
    """A node the script started (every one gets --ros-args), not one of the script's passing helpers: the
    subshell and `date` of a log line, the `cat` of its hints (counted under load: 5 processes for 4 nodes)."""
    try:
        return b'--ros-args' in Path(f'/proc/{pid}/cmdline').read_bytes().split(b'\0')
    except OSError:
        return False


def wait_until_started(script, logs, names, timeout=60.0):
    """The nodes' pids, once each of names has logged that it started."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if all((logs / f'{name}.log').is_file() and 'started' in (logs / f'{name}.log').read_text(errors='replace')
               for name in names):
            return [pid for pid in children_of(script.pid) if is_node(pid)]
        assert script.poll() is None, f'run_sim.sh exited early with {script.returncode}'
        time.sleep(0.2)
    raise AssertionError(f'not all of {names} started: ' + ', '.join(sorted(p.name for p in logs.glob('*.log'))))


def stop_order(tmp_path):
    return re.findall(r'stopped (\S+)', (tmp_path / 'script.err').read_text())


@pytest.fixture
def cleanup():
    """Whatever a failed test leaves: the script and its nodes (each node runs in a process group of its own)."""
    scripts = []
    yield scripts.append
    for script in scripts:
        if script.poll() is None:
            for pid in children_of(script.pid):
                try:
                    os.killpg(pid, signal.SIGKILL)
                except OSError:
                    pass
            os.killpg(script.pid, signal.SIGKILL)
            script.wait()


def test_ctrl_c_stops_every_node_driver_first_and_exits_0(tmp_path, cleanup, ros_node):
    # Run --stamped, and drive it with the path_follower command the script prints (issue 14: that hint named
    # a path that does not exist, and stamped twists were the controller's alone). With --viz, on the same
    # stack: the live view serves the robot's pose over WebSocket while it drives, and the plume
    # (gas_sensor_node's plume_view_rate, which --viz sets).
    from foxglove_client import foxglove_client
    from nav_msgs.msg import Odometry

    params = tmp_path / 'any_port.yaml'  # port 0: no clash with another run on this machine
    params.write_text('/**/foxglove_bridge:\n  ros__parameters:\n    port: 0\n')
    script, logs = start_stack(tmp_path, '--stamped', '--viz', '--params', str(params))
    cleanup(script)
    names = SIM_NODES + ['robot_markers', 'foxglove_bridge']  # --viz: the live view's nodes
    nodes = wait_until_started(script, logs, names)
    assert len(nodes) == len(names)
    hint = next(line.strip() for line in (tmp_path / 'script.err').read_text().splitlines() if 'path_follower' in line)
    assert '-p stamped:=true' in hint, hint
    poses = []
    ros_node.create_subscription(Odometry, 'odom', lambda m: poses.append(m.pose.pose.position.x), 10)
    port = int(re.search(r'serving ws://127\.0\.0\.1:(\d+)', (logs / 'foxglove_bridge.log').read_text()).group(1))
    with open(tmp_path / 'hint.log', 'wb') as log, foxglove_client(port) as client:
        client.subscribe('/odom', 1)
        topic, odom = client.next_message(timeout=20.0)
        assert topic == '/odom' and odom.child_frame_id.endswith('base_link')
        assert abs(odom.pose.pose.position.x) < 1e-3 and abs(odom.pose.pose.orientation.w) > 0.99  # at rest, facing +x
        follower = subprocess.Popen(['bash', '-c', hint], cwd=REPO, stdout=log, stderr=subprocess.STDOUT,
                                    start_new_session=True)
        try:
            assert ros_node.spin_until(lambda: 'following figure8_50mm' in (tmp_path / 'hint.log').read_text(), 30), \
                (tmp_path / 'hint.log').read_text()
            assert ros_node.spin_until(lambda: poses and max(poses) > 0.01, 15), 'the stamped stack drives the robot'
            deadline = time.monotonic() + 10.0
            while odom.pose.pose.position.x <= 0.01 and time.monotonic() < deadline:
                odom = client.next_message()[1]
            assert odom.pose.pose.position.x > 0.01, 'the live view shows the robot driving'
            client.subscribe('/plume', 2)  # gas_sensor_node's view of the world it samples (--viz: 1 Hz)
            deadline = time.monotonic() + 10.0
            while topic != '/plume' and time.monotonic() < deadline:
                topic, plume = client.next_message()
            assert topic == '/plume', 'the live view shows the plume'
            marker, = plume.markers
            assert marker.type == 6 and marker.header.frame_id == 'odom' and len(marker.points) > 10  # 6: CUBE_LIST
        finally:
            os.killpg(follower.pid, signal.SIGINT)
            follower.wait(timeout=10)
    os.kill(script.pid, signal.SIGINT)
    assert script.wait(timeout=30) == 0, (tmp_path / 'script.err').read_text()
    assert not [pid for pid in nodes if alive(pid)]
    order = stop_order(tmp_path)
    assert order[0] == 'driver_node' and sorted(order) == sorted(names), order


def test_death_of_one_node_stops_the_others_and_fails(tmp_path, cleanup):
    script, logs = start_stack(tmp_path)
    cleanup(script)
    nodes = wait_until_started(script, logs, SIM_NODES)
    sim = next(pid for pid in nodes if 'sim_node' in Path(f'/proc/{pid}/cmdline').read_text())
    os.kill(sim, signal.SIGKILL)
    assert script.wait(timeout=30) != 0
    assert not [pid for pid in nodes if alive(pid)]
    assert 'sim_node died' in (tmp_path / 'script.err').read_text()
    assert stop_order(tmp_path)[0] == 'driver_node'


FLEET = 20  # robots in the fleet test: run_sim.sh's fleet layout, the size issue 16 asks for


def test_fleet_of_20_in_fleet_hosts_robots_answer_only_their_own_commands_and_faults_and_stop_at_once(
        tmp_path, cleanup, ros_node):
    """run_sim.sh --robots 20 hosts the robots' nodes in 4 fleet_host processes. Each robot keeps its own
    namespaced nodes and services; cmd_vel on robot2 moves robot2 only; a NaN storm into robot4's driver and a
    command stream that stops on robot6 (its watchdog expires) switch off only those robots, while robot2 keeps
    driving; SIGTERM: every driver off within 2 s, every process gone within 15 s (issue 16)."""
    from geometry_msgs.msg import Twist
    from msg_defs.msg import DriveCommand
    from nav_msgs.msg import Odometry

    script, logs = start_stack(tmp_path, '--robots', str(FLEET))
    cleanup(script)
    robots = range(1, FLEET + 1)
    poses, actuation, odom = {}, {k: [] for k in robots}, []
    for k in robots:
        odom += [ros_node.create_subscription(Odometry, f'/robot{k}/odom', lambda m, k=k: poses.__setitem__(
            k, (m.pose.pose.position.x, m.pose.pose.position.y)), 10)]
        ros_node.create_subscription(DriveCommand, f'/robot{k}/actuation', lambda m, k=k: actuation[k].append(
            (time.monotonic(), m.enable)), 50)
    cmd_vel = ros_node.create_publisher(Twist, '/robot2/cmd_vel', 10)
    injected = {k: ros_node.create_publisher(DriveCommand, f'/robot{k}/drive_command', 10) for k in (4, 6)}
    # Every driver publishes actuation once active and past its discovery time: ready to drive.
    assert ros_node.spin_until(lambda: len(poses) == FLEET and all(actuation.values())
                               and cmd_vel.get_subscription_count() > 0
                               and all(p.get_subscription_count() > 0 for p in injected.values()), 90.0), \
        (f'odom from {sorted(poses)}, actuation from {sorted(k for k in robots if actuation[k])}, cmd_vel '
         f'subscribers {cmd_vel.get_subscription_count()}\n' + (tmp_path / 'script.err').read_text())
    nodes = children_of(script.pid)
    assert len(nodes) == 5, 'sim_node and 4 fleet_host processes of 5 robots'
    assert 'fleet layout' in (tmp_path / 'script.err').read_text()
    names = set(ros_node.get_fully_qualified_node_names())
    assert {f'/robot{k}/{node}' for k in robots for node in SIM_NODES[1:]} <= names
    services = {name for name, _ in ros_node.get_service_names_and_types_by_node('driver_node', '/robot7')}
    assert {'/robot7/driver_node/change_state', '/robot7/driver_node/get_state',
            '/robot7/driver_node/set_parameters'} <= services, services

    at_rest = dict(poses)
    command = Twist()
    command.linear.x = 0.05
    drive = DriveCommand(ac_amplitude_vpp=400.0, frequency_hz=160.0, waveform='square', enable=True)
    nan = DriveCommand(ac_amplitude_vpp=math.nan, frequency_hz=160.0, bias_v=math.nan, waveform='square',
                       enable=True)
    host1 = logs / 'fleet_host1.log'

    def heard():  # a subscriber seen here may not have matched this process's publisher yet: wait until it has
        cmd_vel.publish(command)
        injected[4].publish(nan)
        injected[6].publish(drive)
        ros_node.spin_for(0.05)
        return (any(enable for _, enable in actuation[2]) and any(enable for _, enable in actuation[6])
                and 'robot4.driver_node]: drive_command refused' in host1.read_text())

    assert ros_node.spin_until(heard, 60.0), 'the hosts heard cmd_vel and drive_command from this process'
    start = dict(poses)
    for tick in range(40):  # 2 s at 20 Hz; robot6 gets commands for the first second only
        cmd_vel.publish(command)
        for _ in range(10):
            injected[4].publish(nan)
        if tick < 20:
            injected[6].publish(drive)
        ros_node.spin_for(0.05)
    moved = {k: math.dist(poses[k], start[k]) for k in poses}
    assert moved[2] > 0.03, moved
    assert all(math.dist(poses[k], at_rest[k]) < 1e-4 for k in robots if k not in (2, 6)), moved
    since_fault = [enable for at, enable in actuation[2] if at > time.monotonic() - 1.5]
    assert since_fault and all(since_fault), 'robot2 drove on through the faults of robots 4 and 6'
    assert not any(enable for _, enable in actuation[4]), 'the NaN storm never reached robot4\'s output'
    # robot6's last command is 1 s old: its watchdog (or its controller's enable=false at rest) has it off
    assert not actuation[6][-1][1], 'robot6: off after its commands stopped'

    for _ in range(10):  # robot2 drives again as the stack stops
        cmd_vel.publish(command)
        ros_node.spin_for(0.05)
    for subscription in odom:  # 2000 odom a second: this process's backlog would delay what it sees below
        ros_node.destroy_subscription(subscription)
    sigterm_at, sigterm_wall = time.monotonic(), time.time()
    os.kill(script.pid, signal.SIGTERM)
    ros_node.spin_until(lambda: script.poll() is not None and not [pid for pid in nodes if alive(pid)], 15.0)
    gone_s = time.monotonic() - sigterm_at
    assert script.poll() is not None and not [pid for pid in nodes if alive(pid)] and gone_s < 15.0, \
        f'still running {gone_s:.1f} s after SIGTERM'
    assert script.returncode == 0, (tmp_path / 'script.err').read_text()
    # When the drivers were off: each host's line, stamped (wall clock) once it had told every driver it hosts
    # to switch off (the simulator hears actuation enable=false); then each driver's orderly stop.
    host_logs = ''.join(path.read_text() for path in sorted(logs.glob('fleet_host*.log')))
    told_s = [float(stamp) - sigterm_wall for stamp in re.findall(
        r'\[(\d+\.\d+)\] \[fleet_host\]: every hosted driver told to switch off', host_logs)]
    assert len(told_s) == len(nodes) - 1 and max(told_s) < 2.0, told_s
    stopped = re.findall(r'\[robot(\d+)\.driver_node\]: driver_node stopped: output off', host_logs)
    assert sorted(map(int, stopped)) == list(robots), stopped
    assert ros_node.spin_until(lambda: not actuation[2][-1][1], 1.0), 'robot2\'s last actuation: off'
    assert stop_order(tmp_path) == [f'fleet_host{host}' for host in range(1, len(nodes))] + ['sim_node']


def test_run_real_refuses_to_start_without_a_port():
    result = subprocess.run([str(REPO / 'scripts' / 'run_real.sh'), '--device', 'board'], capture_output=True,
                            text=True, timeout=30)
    assert result.returncode == 2 and '--port is required' in result.stderr


@pytest.mark.parametrize('args,problem', [
    (['--pose', 'camera'], '--pose camera needs --camera URL|DEVICE and --camera-config FILE'),
    (['--pose', 'mocap', '--mocap', 'optitrack'], '--pose mocap needs --mocap TYPE, --mocap-host HOST and --body NAME'),
    (['--pose', 'gps'], '--pose must be camera or mocap'),
])
def test_run_real_refuses_an_incomplete_pose_source(args, problem):
    result = subprocess.run([str(REPO / 'scripts' / 'run_real.sh'), '--device', 'board', '--port', '/dev/null', *args],
                            capture_output=True, text=True, timeout=30)
    assert result.returncode == 2 and problem in result.stderr


def test_run_real_without_a_pose_source_starts_and_says_what_needs_one(tmp_path, cleanup):
    """Also with --viz: the live view (foxglove_bridge and robot_markers) on the real stack."""
    from driver_support import Emulator
    from foxglove_client import foxglove_client

    params = tmp_path / 'any_port.yaml'  # port 0: no clash with another run on this machine
    params.write_text('/**/foxglove_bridge:\n  ros__parameters:\n    port: 0\n')
    board = Emulator('board_emulator', '--tcp', '0')
    try:
        stderr = open(tmp_path / 'script.err', 'w')
        script = subprocess.Popen([str(REPO / 'scripts' / 'run_real.sh'), '--device', 'board', '--port', board.url,
                                   '--viz', '--params', str(params), '--logs', str(tmp_path / 'logs')],
                                  stdout=subprocess.DEVNULL, stderr=stderr, start_new_session=True)
        cleanup(script)
        logs = tmp_path / 'logs'
        wait_until_started(script, logs, ['driver_node', 'controller_node', 'foxglove_bridge', 'robot_markers'])
        said = (tmp_path / 'script.err').read_text()
        assert 'no pose source' in said and 'path following' in said and 'gas survey' in said
        port = int(re.search(r'serving ws://127\.0\.0\.1:(\d+)', (logs / 'foxglove_bridge.log').read_text()).group(1))
        with foxglove_client(port) as client:  # the robot, drawn from the driver's actuation
            assert client.wait_for_channel('/markers')['schemaName'] == 'visualization_msgs/msg/MarkerArray'
        os.kill(script.pid, signal.SIGTERM)
        assert script.wait(timeout=30) == 0, (tmp_path / 'script.err').read_text()
        assert {'driver_node', 'foxglove_bridge', 'robot_markers'} <= set(stop_order(tmp_path))
    finally:
        board.stop()
