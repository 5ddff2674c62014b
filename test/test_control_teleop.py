"""teleop_key in a pseudo-terminal: keys to cmd_vel, speed steps, zero command and terminal restored at exit."""
import os
import pty
import signal
import subprocess
import termios
import time

import pytest
from geometry_msgs.msg import Twist

from conftest import executable_path
from robot_control.teleop_keymap import Teleop


def test_keymap_follows_teleop_twist_keyboard():
    teleop = Teleop(speed=0.06, turn=2.0)
    teleop.press('u')
    assert teleop.twist() == (0.06, 2.0)  # forward, turning left (REP 103)
    teleop.press('o')
    assert teleop.twist() == (0.06, -2.0)
    assert 'speed 0.0660' in teleop.press('q') and teleop.turn == pytest.approx(2.2)
    teleop.press('x')
    assert teleop.speed == pytest.approx(0.0594) and teleop.turn == pytest.approx(2.2)
    teleop.press('c')
    assert teleop.turn == pytest.approx(1.98)
    for key in ('k', ' ', 'y'):
        teleop.press('i')
        teleop.press(key)
        assert teleop.twist() == (0.0, 0.0)
    for _ in range(100):
        teleop.press('q')
    assert teleop.speed == 0.5 and teleop.turn == 20.0, 'speed steps are bounded'


class Terminal:
    """teleop_key with a pseudo-terminal as its stdin, stdout and stderr."""

    def __init__(self, *args):
        self.master, self.slave = pty.openpty()
        self.process = subprocess.Popen([str(executable_path('teleop_key')), *args], stdin=self.slave,
                                        stdout=self.slave, stderr=self.slave, start_new_session=True)
        self.text = ''

    def read_until(self, words, timeout=30.0):
        deadline = time.monotonic() + timeout
        while words not in self.text and time.monotonic() < deadline:
            import select

            if select.select([self.master], [], [], 0.1)[0]:
                self.text += os.read(self.master, 4096).decode(errors='replace')
        assert words in self.text, self.text
        return self.text

    def type(self, keys):
        os.write(self.master, keys.encode())

    def close(self):
        if self.process.poll() is None:
            self.process.kill()
        self.process.wait()
        os.close(self.master)
        os.close(self.slave)


@pytest.fixture
def terminal():
    started = []

    def start(*args):
        started.append(Terminal(*args))
        return started[-1]

    yield start
    for item in started:
        item.close()


def test_keys_drive_cmd_vel_and_exit_publishes_zero_and_restores_the_terminal(terminal, ros_node):
    received = []
    ros_node.create_subscription(Twist, 'cmd_vel', received.append, 50)
    before = termios.tcgetattr(0) if os.isatty(0) else None
    term = terminal()
    term.read_until('started')
    term.read_until('CTRL-C to quit')
    settings = termios.tcgetattr(term.slave)
    assert not settings[3] & termios.ICANON and not settings[3] & termios.ECHO, 'cbreak, no echo'
    assert ros_node.spin_until(lambda: received, timeout=20), 'the current (zero) command repeats'
    term.type('u')
    assert ros_node.spin_until(lambda: received[-1].linear.x > 0, timeout=5)
    assert (received[-1].linear.x, received[-1].angular.z) == (pytest.approx(0.06), pytest.approx(2.0))
    count = len(received)
    ros_node.spin_for(0.6)
    assert len(received) >= count + 3, 'the held key repeats at repeat_rate (10 Hz)'
    term.type('w')
    term.read_until('speed 0.0660')
    term.type('i')
    assert ros_node.spin_until(lambda: received[-1].linear.x == pytest.approx(0.066) and received[-1].angular.z == 0,
                               timeout=5)
    term.process.send_signal(signal.SIGINT)
    assert term.process.wait(timeout=5) == 0
    assert ros_node.spin_until(lambda: (received[-1].linear.x, received[-1].angular.z) == (0.0, 0.0), timeout=3), \
        'zero command on exit'
    settings = termios.tcgetattr(term.slave)
    assert settings[3] & termios.ICANON and settings[3] & termios.ECHO, 'terminal restored'
    if before is not None:
        assert termios.tcgetattr(0) == before


def test_without_a_tty_it_says_so_and_publishes_nothing(ros_node, tmp_path):
    received = []
    ros_node.create_subscription(Twist, 'cmd_vel', received.append, 10)
    log = tmp_path / 'teleop.log'
    with open(log, 'wb') as output:
        process = subprocess.Popen([str(executable_path('teleop_key'))], stdin=subprocess.DEVNULL, stdout=output,
                                   stderr=subprocess.STDOUT, start_new_session=True)
        try:
            deadline = time.monotonic() + 30
            while 'needs a terminal' not in log.read_text() and time.monotonic() < deadline:
                time.sleep(0.1)
            assert 'stdin is not a TTY' in log.read_text()
            ros_node.spin_for(1.0)
            assert not received
            process.send_signal(signal.SIGINT)
            assert process.wait(timeout=5) == 0
        finally:
            if process.poll() is None:
                process.kill()
                process.wait()
