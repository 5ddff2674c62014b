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


def test_fleet_robots_answer_only_their_own_cmd_vel_and_stop_driver_first(tmp_path, cleanup, ros_node):
    from geometry_msgs.msg import Twist
    from nav_msgs.msg import Odometry

    script, logs = start_stack(tmp_path, '--robots', '3')
    cleanup(script)
    names = ['sim_node'] + [f'robot{k}.{node}' for k in (1, 2, 3) for node in SIM_NODES[1:]]
    nodes = wait_until_started(script, logs, names)
    assert len(nodes) == len(names)

    poses = {}
    for k in (1, 2, 3):
        ros_node.create_subscription(Odometry, f'/robot{k}/odom', lambda m, k=k: poses.__setitem__(
            k, (m.pose.pose.position.x, m.pose.pose.position.y)), 10)
    cmd_vel = ros_node.create_publisher(Twist, '/robot2/cmd_vel', 10)
    from msg_defs.msg import DriveCommand

    actuation = []  # robot2's driver publishes it once active and past its discovery time: ready to drive
    ros_node.create_subscription(DriveCommand, '/robot2/actuation', actuation.append, 10)
    assert ros_node.spin_until(lambda: len(poses) == 3 and cmd_vel.get_subscription_count() > 0 and actuation, 30.0)
    start = dict(poses)
    command = Twist()
    command.linear.x = 0.05
    for _ in range(40):  # 2 s at 20 Hz
        cmd_vel.publish(command)
        ros_node.spin_for(0.05)
    moved = {k: math.dist(poses[k], start[k]) for k in poses}
    assert moved[2] > 0.03 and moved[1] < 1e-4 and moved[3] < 1e-4, moved
    os.kill(script.pid, signal.SIGTERM)
    assert script.wait(timeout=40) == 0, (tmp_path / 'script.err').read_text()
    assert not [pid for pid in nodes if alive(pid)]
    assert stop_order(tmp_path)[:3] == ['robot1.driver_node', 'robot2.driver_node', 'robot3.driver_node']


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
