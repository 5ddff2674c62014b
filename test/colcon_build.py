"""The colcon build of both packages that test_foundation_colcon checks, started early in the background.

The build (rosidl generators and a C/C++ compile of msg_defs) is the suite's longest single job, and most of
the suite's other tests spend their time waiting on DDS and timers. conftest starts the build as soon as the
session knows the colcon test is selected, at the lowest CPU priority (nice 19), so it fills the other
tests' idle gaps without taking their CPU; the test then waits for its result and checks it as before.
"""
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
SOURCES = ['package.xml', 'setup.py', 'setup.cfg', 'resource', 'footpad_robot', 'robot_sim', 'robot_control',
           'robot_driver', 'config', 'scripts', 'msg_defs', 'third_party']
BUILD_TIMEOUT_S = 280.0  # inside pytest-timeout's 300 s per test


class ColconBuild:
    """A copy of the sources in a workspace of its own and `colcon build` running on it."""

    def __init__(self):
        self.workspace = Path(tempfile.mkdtemp(prefix='footpad_colcon_'))
        source = self.workspace / 'src' / 'footpad_robot'
        source.mkdir(parents=True)
        for name in SOURCES:
            if (REPO / name).is_dir():
                shutil.copytree(REPO / name, source / name, ignore=shutil.ignore_patterns('build', '__pycache__'))
            else:
                shutil.copy2(REPO / name, source / name)
        venv = Path(sys.prefix)
        self.env = {**os.environ, 'AMENT_PREFIX_PATH': str(venv), 'CMAKE_PREFIX_PATH': str(venv)}
        self.log_path = self.workspace / 'colcon_build.log'
        self._log = open(self.log_path, 'w')
        # The repository root is itself a package, and colcon does not look inside packages: msg_defs is
        # named; third_party/tf2_msgs is named too, and must be skipped (COLCON_IGNORE).
        self.process = subprocess.Popen(
            ['nice', '-n', '19', str(venv / 'bin' / 'colcon'), 'build', '--base-paths', str(source),
             str(source / 'msg_defs'), str(source / 'third_party' / 'tf2_msgs'),
             '--cmake-args', f'-DPython3_EXECUTABLE={sys.executable}', '-DBUILD_TESTING=OFF'],
            cwd=self.workspace, env=self.env, stdout=self._log, stderr=subprocess.STDOUT, text=True)

    @property
    def install(self) -> Path:
        return self.workspace / 'install'

    def wait(self):
        """(exit code, output) of the build, once it has ended."""
        try:
            code = self.process.wait(BUILD_TIMEOUT_S)
        except subprocess.TimeoutExpired:
            self.process.kill()
            code = self.process.wait()
        self._log.close()
        return code, self.log_path.read_text(errors='replace')

    def discard(self):
        if self.process.poll() is None:
            self.process.kill()
            self.process.wait()
        self._log.close()
        shutil.rmtree(self.workspace, ignore_errors=True)


_build = None


def start():
    """Start the build unless it runs already; the one build of this session."""
    global _build
    if _build is None:
        _build = ColconBuild()
    return _build


def discard():
    global _build
    if _build is not None:
        _build.discard()
        _build = None
