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


def wait_until_started(script, logs, names, timeout=60.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if all((logs / f'{name}.log').is_file() and 'started' in (logs / f'{name}.log').read_text(errors='replace')
               for name in names):
            return children_of(script.pid)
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
    # a path that does not exist, and stamped twists were the controller's alone).
    from nav_msgs.msg import Odometry

    script, logs = start_stack(tmp_path, '--stamped')
    cleanup(script)
    nodes = wait_until_started(script, logs, SIM_NODES)
    assert len(nodes) == len(SIM_NODES)
    hint = next(line.strip() for line in (tmp_path / 'script.err').read_text().splitlines() if 'path_follower' in line)
    assert '-p stamped:=true' in hint, hint
    poses = []
    ros_node.create_subscription(Odometry, 'odom', lambda m: poses.append(m.pose.pose.position.x), 10)
    with open(tmp_path / 'hint.log', 'wb') as log:
        follower = subprocess.Popen(['bash', '-c', hint], cwd=REPO, stdout=log, stderr=subprocess.STDOUT,
                                    start_new_session=True)
    try:
        assert ros_node.spin_until(lambda: 'following figure8_50mm' in (tmp_path / 'hint.log').read_text(), 30), \
            (tmp_path / 'hint.log').read_text()
        assert ros_node.spin_until(lambda: poses and max(poses) > 0.01, 15), 'the stamped stack drives the robot'
    finally:
        os.killpg(follower.pid, signal.SIGINT)
        follower.wait(timeout=10)
    os.kill(script.pid, signal.SIGINT)
    assert script.wait(timeout=30) == 0, (tmp_path / 'script.err').read_text()
    assert not [pid for pid in nodes if alive(pid)]
    order = stop_order(tmp_path)
    assert order[0] == 'driver_node' and sorted(order) == sorted(SIM_NODES), order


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
    from driver_support import Emulator

    board = Emulator('board_emulator', '--tcp', '0')
    try:
        stderr = open(tmp_path / 'script.err', 'w')
        script = subprocess.Popen([str(REPO / 'scripts' / 'run_real.sh'), '--device', 'board', '--port', board.url,
                                   '--logs', str(tmp_path / 'logs')], stdout=subprocess.DEVNULL, stderr=stderr,
                                  start_new_session=True)
        cleanup(script)
        wait_until_started(script, tmp_path / 'logs', ['driver_node', 'controller_node'])
        said = (tmp_path / 'script.err').read_text()
        assert 'no pose source' in said and 'path following' in said and 'gas survey' in said
        os.kill(script.pid, signal.SIGTERM)
        assert script.wait(timeout=30) == 0, (tmp_path / 'script.err').read_text()
    finally:
        board.stop()
