"""Both packages build with colcon, as on a full ROS 2 Jazzy install, and the result is what `ros2 run` finds.

The venv's tf2_msgs (built from third_party/tf2_msgs where the wheels have none) stands in for a full install's
here; colcon must not build the repository's copy, even when pointed at it, so the install's own is used.
"""
import os
import subprocess
import sys
from pathlib import Path

import colcon_build
from test_foundation_package import NODES, TOOLS


def test_colcon_builds_msg_defs_and_footpad_robot():
    build = colcon_build.start()  # conftest started it at collection, so it has been building meanwhile
    code, output = build.wait()
    assert code == 0, output
    assert 'Summary: 2 packages finished' in output, output
    assert not (build.install / 'tf2_msgs').exists()

    venv = Path(sys.prefix)
    env = build.env
    install = build.install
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
