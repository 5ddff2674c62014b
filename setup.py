"""The ament_python package footpad_robot (see ../shared/DESIGN.md for its layout)."""
import os
import stat
from glob import glob

from setuptools import find_packages, setup

PACKAGE = 'footpad_robot'

# Every executable of the package: name -> module whose main() it runs. `ros2 run footpad_robot <name>` and
# the console script <name> on PATH both start it.
EXECUTABLES = {
    'sim_node': 'robot_sim.sim_node',
    'gait': 'robot_sim.gait_cli',
    'fit_model': 'robot_sim.fit_model',
    'controller_node': 'robot_control.controller_node',
    'path_follower': 'robot_control.path_follower',
    'teleop_key': 'robot_control.teleop_key',
    'calibrate': 'robot_control.calibrate',
    'follow_path': 'robot_control.follow_path',
    'driver_node': 'robot_driver.driver_node',
    'gas_sensor_node': 'robot_driver.gas.sensor_node',
    'gas_survey': 'robot_control.gas_survey',
    'board_emulator': 'robot_driver.board.emulator',
    'scpi_emulator': 'robot_driver.generator.emulator',
    'recorder': 'footpad_robot.recorder',
    'run_report': 'footpad_robot.run_report',
    'fleet_host': 'footpad_robot.fleet_host',
    'foxglove_bridge': 'footpad_robot.foxglove_bridge',
    'robot_markers': 'footpad_robot.robot_markers',
    'pose_tracker': 'robot_driver.pose.tracker_node',
    'camera_emulator': 'robot_driver.pose.emulator_node',
    'mocap_tracker': 'robot_driver.pose.mocap_node',
    'mocap_emulator': 'robot_driver.pose.mocap_emulator_node',
    'calibrate_camera': 'robot_driver.pose.calibrate_camera',
    'lab_certs': 'footpad_robot.lab_certs',
    'lab_discovery_server': 'footpad_robot.lab_discovery_server',
}

LAUNCHER = '''#!/bin/sh
# Launcher for `ros2 run {package} {name}`. After a pip install the console script sits in <prefix>/bin;
# after a colcon build this file replaces it, and the module runs with the Python on PATH.
prefix=$(cd "$(dirname "$0")/../.." && pwd)
if [ -x "$prefix/bin/{name}" ]; then
    exec "$prefix/bin/{name}" "$@"
fi
exec python3 -c 'import sys; from {module} import main; sys.exit(main())' "$@"
'''


def write_launchers(build_dir='build/ros2_run_launchers'):
    """Write one executable launcher per entry of EXECUTABLES and return their paths."""
    os.makedirs(build_dir, exist_ok=True)
    paths = []
    for name, module in sorted(EXECUTABLES.items()):
        path = os.path.join(build_dir, name)
        with open(path, 'w') as launcher:
            launcher.write(LAUNCHER.format(package=PACKAGE, name=name, module=module))
        os.chmod(path, os.stat(path).st_mode | stat.S_IXUSR | stat.S_IXGRP | stat.S_IXOTH)
        paths.append(path)
    return paths


def config_data_files():
    """config/ keeps its folder structure under share/footpad_robot/config."""
    files = {}
    for path in glob('config/**/*', recursive=True):
        if os.path.isfile(path):
            files.setdefault(os.path.join('share', PACKAGE, os.path.dirname(path)), []).append(path)
    return sorted(files.items())


setup(
    name=PACKAGE,
    version='0.1.0',
    packages=find_packages(include=['footpad_robot*', 'robot_sim*', 'robot_control*', 'robot_driver*']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + PACKAGE]),
        ('share/' + PACKAGE, ['package.xml']),
        ('lib/' + PACKAGE, write_launchers()),
        ('share/' + PACKAGE + '/scripts', sorted(glob('scripts/*.sh'))),
    ] + config_data_files(),
    install_requires=['setuptools'],
    zip_safe=False,
    maintainer='footpad_robot developers',
    maintainer_email='footpad-robot@example.com',
    description='ROS 2 software for the insect-scale soft robot with electrostatic footpads',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [f'{name} = {module}:main' for name, module in sorted(EXECUTABLES.items())],
    },
)
