"""The package as `ros2 run` sees it: ament index, executables, parameter files, clean exit on signals."""
import importlib
import os
import signal
import time
from pathlib import Path

import pytest
import yaml

from conftest import REPO, executable_path

# DESIGN.md, "Executables".
NODES = ['sim_node', 'controller_node', 'driver_node', 'gas_sensor_node', 'path_follower', 'gas_survey', 'teleop_key',
         'recorder', 'foxglove_bridge',  # the demo's recorder and the live view (not in DESIGN.md, which predates them)
         'robot_markers',  # robot_markers: the robot for RViz (issue 14)
         'pose_tracker', 'camera_emulator', 'mocap_tracker', 'mocap_emulator']
TOOLS = ['gait', 'fit_model', 'calibrate', 'board_emulator', 'scpi_emulator', 'follow_path', 'run_report',
         'calibrate_camera']


def node_module(name):
    import setup_executables

    return importlib.import_module(setup_executables.EXECUTABLES[name])


@pytest.fixture(scope='module', autouse=True)
def _setup_table(tmp_path_factory):
    """Import setup.py's EXECUTABLES table without running setup()."""
    import ast
    import sys
    import types

    tree = ast.parse((REPO / 'setup.py').read_text())
    table = next(node.value for node in tree.body
                 if isinstance(node, ast.Assign) and getattr(node.targets[0], 'id', '') == 'EXECUTABLES')
    module = types.ModuleType('setup_executables')
    module.EXECUTABLES = ast.literal_eval(table)
    sys.modules['setup_executables'] = module
    yield


def test_ament_index_resolves_the_package_prefix_to_the_venv():
    from ament_index_python.packages import get_package_prefix, get_package_share_directory

    prefix = Path(get_package_prefix('footpad_robot'))
    assert (prefix / 'share' / 'ament_index' / 'resource_index' / 'packages' / 'footpad_robot').is_file()
    assert (Path(get_package_share_directory('footpad_robot')) / 'package.xml').is_file()
    assert (Path(get_package_prefix('msg_defs')) / 'share' / 'msg_defs').is_dir()


@pytest.mark.parametrize('name', NODES + TOOLS)
def test_every_executable_is_where_ros2_run_looks(name):
    import setup_executables

    assert name in setup_executables.EXECUTABLES
    path = executable_path(name)
    assert path.is_file(), path
    assert os.access(path, os.X_OK), f'{path} is not executable'


def ros_parameter_files():
    for path in sorted((REPO / 'config').glob('*.yaml')):
        document = yaml.safe_load(path.read_text())
        for key, section in document.items():
            if isinstance(section, dict) and 'ros__parameters' in section:
                yield path, key.rsplit('/', 1)[-1], section['ros__parameters']


def test_there_is_a_parameter_file_for_every_node():
    assert sorted(node for _, node, _ in ros_parameter_files()) == sorted(NODES)


@pytest.mark.parametrize('path,node,parameters', list(ros_parameter_files()), ids=lambda value: getattr(value, 'name', None) or '')
def test_parameter_file_names_only_parameters_its_node_declares(path, node, parameters):
    declared = {spec.name for spec in node_module(node).PARAMETERS}
    assert set(parameters) <= declared, f'{path.name}: undeclared {sorted(set(parameters) - declared)}'
    assert declared <= set(parameters), f'{path.name}: no default for {sorted(declared - set(parameters))}'


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM], ids=['SIGINT', 'SIGTERM'])
@pytest.mark.parametrize('name', NODES)
def test_node_starts_with_its_parameter_file_and_exits_0_on_signal(start_node, name, sig):
    node = start_node(name, '--ros-args', '--params-file', str(REPO / 'config' / f'{name}.yaml'))
    node.wait_for_output(r'started', timeout=30.0)
    sent = time.monotonic()
    exit_code = node.stop(sig, timeout=5.0)
    assert exit_code == 0, node.output()
    assert time.monotonic() - sent < 5.0


BUSY_HOST = '''
import sys, time
from rclpy.experimental import EventsExecutor
from rclpy.node import Node
from footpad_robot.node_runner import run_nodes


class Busy(Node):
    """Callbacks always due (a fleet host with 20 robots driving): the executor never runs out of work."""

    def __init__(self):
        super().__init__('busy')
        for _ in range(5):
            self.create_timer(0.001, self.work)
        print('busy started', flush=True)

    def work(self):
        started = time.monotonic()
        while time.monotonic() - started < 0.002:
            pass


sys.exit(run_nodes('busy_host', [[('busy', Busy)]], sys.argv, EventsExecutor))
'''


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM], ids=['SIGINT', 'SIGTERM'])
def test_a_host_whose_executor_never_runs_out_of_work_stops_on_a_signal(tmp_path, sig):
    """rclpy's EventsExecutor does not return at its spin timeout while callbacks keep coming: four fleet hosts
    of 20 driving robots ignored SIGINT and SIGTERM until SIGKILL (bench/fleet_cost.py). The signal completes
    the future the executor spins for, and that it does return for."""
    import subprocess
    import sys

    script = tmp_path / 'busy_host.py'
    script.write_text(BUSY_HOST)
    process = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    try:
        assert process.stdout.readline().strip() == b'busy started'
        time.sleep(0.5)
        sent = time.monotonic()
        process.send_signal(sig)
        process.wait(timeout=5.0)
        print(f'\n{sig.name} of a host that never runs out of work: exited {time.monotonic() - sent:.3f} s later')
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()
    assert process.returncode == 0, process.stdout.read().decode(errors='replace')


def test_a_whole_number_given_for_a_double_parameter_is_taken(start_node):
    node = start_node('gas_survey', '--ros-args', '-p', 'dwell_s:=5', '-p', 'exit_when_done:=false')
    node.wait_for_output(r'started', timeout=30.0)
    assert node.stop() == 0, node.output()


@pytest.mark.parametrize('name', NODES)
def test_node_help_lists_every_parameter_and_exits_0_without_starting(capsys, name):
    # Issue 14: the node executables ignored --help (`recorder --help` started recording).
    module = node_module(name)
    assert module.main([name, '--help']) == 0
    out = capsys.readouterr().out
    assert out.startswith(f'{name}: ') and f'ros2 run footpad_robot {name}' in out
    for spec in module.PARAMETERS:
        assert f'\n  {spec.name} ({spec.type}, default ' in out and spec.description in out, spec.name


def test_recorder_help_prints_and_records_nothing(tmp_path):
    import subprocess

    output = tmp_path / 'never.mcap'
    result = subprocess.run([str(executable_path('recorder')), '--help', '--ros-args', '-p', f'output:={output}'],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 0 and 'output (string, default' in result.stdout, result.stderr
    assert not output.exists()


def test_a_bad_parameter_value_is_refused_in_one_clear_line_without_a_traceback(start_node):
    # Issue 14: a bad parameter value printed a Python traceback.
    cases = {'controller_node': ('rate:=5000.0', "parameter 'rate' refused: Parameter rate out of range"),
             'gas_sensor_node': ('mode:=bogus', "mode='bogus' refused: must be one of sim, real"),
             'sim_node': ('robot:=/dev/zero', '/dev/zero: is a character device, not a robot preset')}
    nodes = {name: start_node(name, '--ros-args', '-p', value) for name, (value, _) in cases.items()}
    for name, node in nodes.items():
        assert node.process.wait(timeout=60) == 1, node.output()
        output = node.output()
        assert f'{name} cannot start: {cases[name][1]}' in output and f'`{name} --help`' in output, output
        assert 'Traceback' not in output, output


# Top-level module -> rosdep key, where they differ; ROS packages are imported by their own name. None: no
# rosdep key exists, requirements.txt must pin it (README: pip install -r requirements.txt).
ROSDEP_KEYS = {'numpy': 'python3-numpy', 'scipy': 'python3-scipy', 'numba': 'python3-numba',
               'serial': 'python3-serial', 'yaml': 'python3-yaml', 'matplotlib': 'python3-matplotlib',
               'mcap': 'mcap-ros2-support', 'mcap_ros2': 'mcap-ros2-support', 'cobs': 'python-cobs-pip', 'crc': None,
               'pyvisa': 'python3-pyvisa', 'cv2': 'python3-opencv', 'filterpy': 'python3-filterpy-pip',
               'motioncapture': None, 'cryptography': 'python3-cryptography', 'foxglove': None}
PYPI_NAMES = {'crc': 'crc', 'motioncapture': 'motioncapture', 'foxglove': 'foxglove-sdk'}


def test_package_xml_lists_every_run_dependency_the_code_imports():
    # Issue 14: package.xml omitted sensor_msgs, numba, mcap, cobs, crc.
    import ast
    import sys
    import xml.etree.ElementTree as ElementTree

    ours = {'footpad_robot', 'robot_sim', 'robot_control', 'robot_driver'}
    imported = set()
    for package in ours:
        for path in (REPO / package).rglob('*.py'):
            for node in ast.walk(ast.parse(path.read_text())):
                if isinstance(node, ast.Import):
                    imported |= {alias.name.split('.')[0] for alias in node.names}
                elif isinstance(node, ast.ImportFrom) and node.level == 0:
                    imported.add(node.module.split('.')[0])
    third_party = sorted(imported - ours - set(sys.stdlib_module_names))
    declared = {element.text for element in ElementTree.parse(REPO / 'package.xml').getroot().iter('exec_depend')}
    requirements = (REPO / 'requirements.txt').read_text()
    missing = [f'{module} -> <exec_depend>{ROSDEP_KEYS.get(module, module)}</exec_depend>' for module in third_party
               if ROSDEP_KEYS.get(module, module) is not None and ROSDEP_KEYS.get(module, module) not in declared]
    assert not missing, f'package.xml lacks run dependencies (add them, or a ROSDEP_KEYS entry): {missing}'
    unpinned = [module for module in third_party if module in ROSDEP_KEYS and ROSDEP_KEYS[module] is None
                and f'\n{PYPI_NAMES.get(module, module)}==' not in requirements]
    assert not unpinned, f'no rosdep key and not pinned in requirements.txt: {unpinned}'
