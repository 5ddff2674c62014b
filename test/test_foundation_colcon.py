"""Both packages build with colcon, as on a full ROS 2 Jazzy install, and the result is what `ros2 run` finds.

The venv's tf2_msgs (built from third_party/tf2_msgs where the wheels have none) stands in for a full install's
here; colcon must not build the repository's copy, even when pointed at it, so the install's own is used.
"""
import os
import shutil
import subprocess
import sys
from pathlib import Path

from conftest import REPO
from test_foundation_package import NODES, TOOLS

SOURCES = ['package.xml', 'setup.py', 'setup.cfg', 'resource', 'footpad_robot', 'robot_sim', 'robot_control',
           'robot_driver', 'config', 'scripts', 'msg_defs', 'third_party']


def test_colcon_builds_msg_defs_and_footpad_robot(tmp_path):
    source = tmp_path / 'src' / 'footpad_robot'
    source.mkdir(parents=True)
    for name in SOURCES:
        copy = shutil.copytree if (REPO / name).is_dir() else shutil.copy2
        copy(REPO / name, source / name, **({'ignore': shutil.ignore_patterns('build', '__pycache__')}
                                             if (REPO / name).is_dir() else {}))
    venv = Path(sys.prefix)
    env = {**os.environ, 'AMENT_PREFIX_PATH': str(venv), 'CMAKE_PREFIX_PATH': str(venv)}
    # The repository root is itself a package, and colcon does not look inside packages: msg_defs is named;
    # third_party/tf2_msgs is named too, and must be skipped (COLCON_IGNORE).
    build = subprocess.run(
        [str(venv / 'bin' / 'colcon'), 'build', '--base-paths', str(source), str(source / 'msg_defs'),
         str(source / 'third_party' / 'tf2_msgs'),
         '--cmake-args', f'-DPython3_EXECUTABLE={sys.executable}', '-DBUILD_TESTING=OFF'],
        cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300)
    assert build.returncode == 0, build.stdout + build.stderr
    assert 'Summary: 2 packages finished' in build.stdout, build.stdout
    assert not (tmp_path / 'install' / 'tf2_msgs').exists()

    install = tmp_path / 'install'
    for name in NODES + TOOLS:
        path = install / 'footpad_robot' / 'lib' / 'footpad_robot' / name
        assert path.is_file() and os.access(path, os.X_OK), path
    check = subprocess.run(
        [sys.executable, '-c', 'from ament_index_python.packages import get_package_prefix as p; '
         'import msg_defs.msg, msg_defs.action, tf2_msgs.msg; print(p("footpad_robot")); print(p("msg_defs")); '
         'print(msg_defs.msg.__file__); print(p("tf2_msgs"))'],
        env={**env, 'AMENT_PREFIX_PATH': f'{install / "footpad_robot"}:{install / "msg_defs"}:{venv}',
             'PYTHONPATH': f'{install / "msg_defs" / "lib" / "python3.11" / "site-packages"}'},
        capture_output=True, text=True, timeout=60)
    assert check.returncode == 0, check.stderr
    footpad_prefix, msg_prefix, msg_module, tf2_prefix = check.stdout.split()
    assert footpad_prefix == str(install / 'footpad_robot') and msg_prefix == str(install / 'msg_defs')
    assert msg_module.startswith(str(install / 'msg_defs'))
    assert tf2_prefix == str(venv), 'tf2_msgs comes from the underlay, not from this repository'
