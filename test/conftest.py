"""Shared test set-up: DDS on loopback in a ROS domain of this run's own, and helpers to run real nodes.

Every process a test starts inherits the environment set here, so nodes in different processes talk over
real DDS, all of it on 127.0.0.1 (config/dds/fastdds_localhost.xml), and two test runs on one machine never
see each other's topics.
"""
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
PROFILE = REPO / 'config' / 'dds' / 'fastdds_localhost.xml'

if 'FOOTPAD_TEST_DOMAIN_ID' not in os.environ:
    os.environ['FOOTPAD_TEST_DOMAIN_ID'] = str(1 + os.getpid() % 100)
os.environ['ROS_DOMAIN_ID'] = os.environ['FOOTPAD_TEST_DOMAIN_ID']
os.environ.setdefault('FASTDDS_DEFAULT_PROFILES_FILE', str(PROFILE))
os.environ.setdefault('FASTRTPS_DEFAULT_PROFILES_FILE', str(PROFILE))
os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'SYSTEM_DEFAULT'
os.environ.setdefault('RMW_IMPLEMENTATION', 'rmw_fastrtps_cpp')
os.environ.setdefault('AMENT_PREFIX_PATH', sys.prefix)
os.environ['PYTHONUNBUFFERED'] = '1'


def executable_path(name: str) -> Path:
    """Where `ros2 run footpad_robot <name>` finds the executable: <prefix>/lib/footpad_robot/<name>."""
    from ament_index_python.packages import get_package_prefix

    return Path(get_package_prefix('footpad_robot')) / 'lib' / 'footpad_robot' / name


class NodeProcess:
    """A footpad_robot executable started as `ros2 run` would, its output in a log file."""

    def __init__(self, name, args=(), log_dir=None, env=None):
        self.name = name
        self.log_path = Path(log_dir or '/tmp') / f'{name}-{os.getpid()}-{time.monotonic_ns()}.log'
        self._log = open(self.log_path, 'wb')
        self.process = subprocess.Popen(
            [str(executable_path(name)), *args], stdout=self._log, stderr=subprocess.STDOUT,
            env={**os.environ, **(env or {})}, start_new_session=True,
            cwd=log_dir or '/tmp')  # what a node writes to its current folder (a recorder's bag) stays out of the checkout

    def output(self) -> str:
        return self.log_path.read_text(errors='replace')

    def wait_for_output(self, pattern, timeout=20.0) -> re.Match:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            match = re.search(pattern, self.output())
            if match:
                return match
            if self.process.poll() is not None:
                break
            time.sleep(0.05)
        raise AssertionError(f'{self.name}: no {pattern!r} within {timeout} s; output:\n{self.output()}')

    def send(self, sig):
        if self.process.poll() is None:
            self.process.send_signal(sig)

    def stop(self, sig=signal.SIGINT, timeout=5.0) -> int:
        """Send sig and return the exit code; kill the process group if it does not exit in time."""
        self.send(sig)
        try:
            return self.process.wait(timeout)
        except subprocess.TimeoutExpired:
            os.killpg(self.process.pid, signal.SIGKILL)
            self.process.wait()
            raise AssertionError(f'{self.name} did not exit within {timeout} s of {sig!r}:\n{self.output()}')
        finally:
            self._log.close()


@pytest.fixture
def start_node(tmp_path):
    """start_node(name, *args, env=None) -> NodeProcess; every node still running at teardown is stopped."""
    started = []

    def start(name, *args, env=None):
        node = NodeProcess(name, args, log_dir=tmp_path, env=env)
        started.append(node)
        return node

    yield start
    for node in reversed(started):
        if node.process.poll() is None:
            try:
                node.stop(timeout=5.0)
            except AssertionError:
                pass


@pytest.fixture
def ros_node():
    """An rclpy node in the test process, with spin_until(predicate, timeout) attached."""
    import rclpy
    from rclpy.executors import SingleThreadedExecutor

    context = rclpy.Context()
    rclpy.init(context=context)
    node = rclpy.create_node(f'test_{os.getpid()}', context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)

    def spin_until(predicate, timeout=10.0):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if predicate():
                return True
            executor.spin_once(timeout_sec=0.02)
        return bool(predicate())

    def spin_for(seconds):
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.02)

    node.spin_until = spin_until
    node.spin_for = spin_for
    yield node
    executor.shutdown()
    node.destroy_node()
    context.try_shutdown()


def _is_colcon_test(item):
    return Path(str(item.fspath)).name == 'test_foundation_colcon.py'


def pytest_collection_modifyitems(session, config, items):
    """The colcon build's check runs last, so its build (started below) overlaps every other test."""
    items.sort(key=_is_colcon_test)


def pytest_collection_finish(session):
    """Start the colcon build when its test is selected (see colcon_build.py)."""
    if not session.config.option.collectonly and any(_is_colcon_test(item) for item in session.items):
        import colcon_build
        colcon_build.start()


def pytest_sessionfinish(session, exitstatus):
    import colcon_build
    colcon_build.discard()
