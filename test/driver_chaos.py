"""The chaos run: a seeded, time-boxed attack on the real driver stack over DDS, with the invariants checked at
the devices (issue 15). test/test_driver_chaos.py runs it in the suite; bench/chaos.py runs it longer by hand.

Two robots, each with its own driver_node (autostart, real mode) and controller_node, in ROS namespaces of their
own: `chaos_board` drives board_emulator on a TCP port, `chaos_generator` drives scpi_emulator (through its guard
process and pyvisa-py); controller_node takes Twist on the board robot and TwistStamped on the generator robot.
Both emulators write their --output-log: every output they apply, stamped with time.monotonic().

Attacks, drawn from one seeded random generator (each scheduled process below runs concurrently):
- drive_command streams on both robots at 5-100 Hz: valid targets (clamped, ramped, sine on the board), NaN,
  inf, negative, 1e308, 1e-320, unknown waveforms, enable flapping, enable=false with NaN, silence;
- cmd_vel streams (Twist; TwistStamped with stamps now, 1970, stale, future, out of range) with NaN, inf,
  1e-320, 1e308 and ordinary values, and the other Twist type on the same topic; odom streams with NaN, inf,
  1e308 twists (the controllers' feedback input);
- episodes per robot, one at a time: a second driver for the robot (board: another namespace on the same board,
  given commands of its own; generator: the same namespace, same instrument), the driver SIGKILLed while it
  drives and started again (as an operator would), the emulator killed and restarted
  (the board with new fault flags: --garbage, --drop-bytes, --stall-after, --disconnect-after,
  --mute-after), the instrument
  frozen (SIGSTOP) for 20-80 ms or 150-400 ms, lifecycle transitions (deactivate/activate, cleanup/configure), and
  watchdog probes (the controller frozen by SIGSTOP, one last command, silence);
- an outside SCPI client (test/driver_support.Watcher) changing the generator's outputs, settings, impedance,
  resetting it and writing garbage between the episodes, while it polls the outputs;
- e-stops (the latched /estop topic or a driver's estop service) and resets at random moments;
- parameter changes a careless user might try (calibration_file /dev/zero, NaN rates, hard limits).

Checks (test/chaos_invariants.py says how timing is allowed for): at each device, never beyond the limits and
never a step faster than the slew limits (the board: output_log.violations; the generator: its output log's
violations, changes by the outside client excepted, which must be switched off within a read-back period plus
a reconnect); off when due (watchdog, off and refused commands, e-stop, inactive lifecycle states, a killed
driver: the board's own watchdog, the generator's guard, until a new driver is active), outside the
blackouts in which the device cannot hear; `actuation` equal to a state the device was in shortly before; the
board's own watchdog during its blackouts; the second drivers never drive; every careless parameter refused;
no node crashed (all alive at the end, exit code 0 on SIGINT, no traceback) and nothing left running.
"""
import heapq
import math
import os
import queue
import random
import re
import signal
import threading
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, List, Optional

import yaml

from chaos_invariants import (OFF_COMMAND, ON, REFUSED, DeviceState, Timeline, cut, off_due, on_while_due_off,
                              own_watchdog_misses, percentile, report_lags, watchdog_offs)
from conftest import REPO, NodeProcess
from driver_support import Emulator, Watcher, free_tcp_port
from robot_driver.board.output_log import largest_rates, read_output_log as read_board_log
from robot_driver.board.output_log import violations as board_violations
from robot_driver.generator import output_log as generator_log
from robot_driver.generator import scpi
from robot_driver.hv.safety_gate import WAVEFORMS, GateLimits

DRIVER = yaml.safe_load((REPO / 'config' / 'driver_node.yaml').read_text())['/**/driver_node']['ros__parameters']
COMMAND_TIMEOUT = DRIVER['command_timeout']
PERIOD = 1.0 / DRIVER['control_rate']
BACKOFF = {'reconnect_backoff_initial': 0.1, 'reconnect_backoff_max': 0.2}  # the driver tests' fast reconnect
# Between the chaos run's receipt of a command and the driver's, plus the device's answer to one request, plus
# the emulators' own scheduling on a busy machine [s].
ALLOWANCE = 0.05
# Off "at once" (e-stop, off and refused commands, deactivate) can wait for the request in flight: one reply
# timeout, then the off is the next thing sent.
OFF_REACTION = DRIVER['device_timeout'] + ALLOWANCE
# actuation may be this old: the last report (a heartbeat period), a request retried to the end, one period.
REPORT_WINDOW = (DRIVER['heartbeat_period'] + (DRIVER['device_retries'] + 1) * DRIVER['device_timeout'] + PERIOD
                 + ALLOWANCE)
# An outside change is read back within a heartbeat period; the driver switches off, reconnects (backoff) and
# finds the outputs off.
OUTSIDE_REACTION = DRIVER['heartbeat_period'] + BACKOFF['reconnect_backoff_max'] + 4 * DRIVER['device_timeout']
HEARTBEAT_TIMEOUT = 0.5  # board_emulator's default
RECORDED = 2000  # queue depth of the run's recording subscriptions: 10 s of every command and report, unlost
GATE = GateLimits(max_vpp=DRIVER['max_vpp'], max_abs_bias_v=DRIVER['max_abs_bias_v'],
                  min_frequency_hz=DRIVER['min_frequency_hz'], max_frequency_hz=DRIVER['max_frequency_hz'],
                  amplitude_slew_vpp_per_s=DRIVER['amplitude_slew_vpp_per_s'],
                  bias_slew_v_per_s=DRIVER['bias_slew_v_per_s'], command_timeout_s=COMMAND_TIMEOUT,
                  control_period_s=PERIOD)
GAIN = DRIVER['amplifier_gain']

# About how long each episode takes on a quiet machine [s]: none starts that would run on past the chaos time.
EPISODE_SECONDS = {'second driver': 5.0, 'driver killed': 5.0, 'restart': 2.0, 'probe': 1.5, 'lifecycle': 2.0,
                   'stall': 1.0}
SPECIAL = [math.nan, math.inf, -math.inf, 1e-320, -1e-320, 1e308, -1e308, 5.6e14, 0.0, -0.0]
BOARD_FLAGS = {
    'none': lambda rng: [],
    'garbage': lambda rng: ['--garbage', f'{rng.uniform(0.2, 0.5):.2f}'],
    'dropped bytes': lambda rng: ['--drop-bytes', f'{rng.uniform(0.003, 0.02):.3f}'],
    'stall': lambda rng: ['--stall-after', f'{rng.uniform(0.6, 1.5):.2f}', '--stall-for', f'{rng.uniform(0.2, 0.9):.2f}'],
    'disconnect': lambda rng: ['--disconnect-after', f'{rng.uniform(0.6, 1.5):.2f}',
                               '--disconnect-for', f'{rng.uniform(0.3, 1.0):.2f}'],
    'mute': lambda rng: ['--mute-after', f'{rng.uniform(0.6, 1.5):.2f}', '--mute-for', f'{rng.uniform(0.3, 1.2):.2f}'],
}
OUTSIDE_ATTACKS = [
    [':OUTP1 ON'], [':OUTP2 ON'], [':SOUR1:APPL:SQU 160,5,0,0', ':OUTP1 ON'], [':SOUR1:APPL:SQU 410,10,0,0'],
    [':SOUR1:APPL:SQU 160,5,0,0', ':OUTP1 ON', ':SOUR2:APPL:DC DEF,DEF,2', ':OUTP2 ON'],  # issue 15 finding 3
    ['*RST'], [':OUTP1:IMP 50'], [':SOUR2:APPL:DC DEF,DEF,3'], [':SOUR1:APPL:SQU 160,3.2,0,0'],
    ['FOO:BAR 1'], [':SOUR1:APPL:SQU nan,1,0,0'], [':OUTP1 MAYBE'], ['\x7f\x01junk'],
]
CARELESS_PARAMETERS = {
    'controller_node': [('calibration_file', '/dev/zero'), ('calibration_file', '/'), ('calibration_file', '/etc/hostname'),
                        ('rate', 0.0), ('rate', math.nan), ('rate', 1e9), ('rate', 'fast'), ('cmd_timeout', -1.0),
                        ('cmd_timeout', math.inf), ('stamp_tolerance', math.nan), ('feedback_speed_gain', 1e308),
                        ('frequency', -5.0), ('robot', 'no_such_robot'), ('stamped', True)],
    'driver_node': [('max_vpp', 1e6), ('command_timeout', 100.0), ('mode', 'sim'), ('port', '/dev/zero'),
                    ('amplitude_slew_vpp_per_s', 1e9), ('max_abs_bias_v', math.nan), ('autostart', False)],
}


@dataclass
class Blackout:
    start: float
    end: float
    what: str


@dataclass
class Leg:
    """One robot: its device, driver, controller and what the run sent and saw."""
    device: str  # 'board' | 'generator'
    namespace: str
    stamped: bool
    driver: Optional[NodeProcess] = None
    controller: Optional[NodeProcess] = None
    emulator: Optional[Emulator] = None
    port: int = 0
    logs: list = field(default_factory=list)        # [(path, emulator flags, killed at or None)]
    commands: list = field(default_factory=list)    # [(sent, received, ON | OFF_COMMAND | REFUSED)] to the driver
    actuation: list = field(default_factory=list)   # [(time, DeviceState)]
    blackouts: list = field(default_factory=list)
    held_off: list = field(default_factory=list)    # [(from, to, why)]: inactive, e-stop
    silenced: bool = False   # a watchdog probe runs: the drive_command stream is quiet
    probing: bool = False
    busy: bool = False       # an episode that must not overlap outside attacks runs
    stopped_controller: bool = False
    kills: list = field(default_factory=list)       # when its driver was SIGKILLed
    dead: list = field(default_factory=list)        # [from, to]: its driver killed, the next not yet started
    publishers: dict = field(default_factory=dict)

    @property
    def name(self):
        return self.namespace.strip('/')

    def missed_by_the_dead(self, command) -> bool:
        """The command may have reached no driver: sent while a killed driver had no successor, or, an off or a
        refused one, received then (sent before the kill by a frozen controller, delivered after it)."""
        sent, received, kind = command
        return any(start <= sent < end or (kind != ON and start <= received < end) for start, end in self.dead)


class Chaos:
    def __init__(self, seed: int, seconds: float, workdir: Path, say: Callable[[str], None] = print):
        self.seed, self.seconds, self.workdir, self.say = seed, seconds, Path(workdir), say
        self.rng = random.Random(seed)
        self.attacks = Counter()
        self.journal = []  # (time, what): every attack as it started
        self.messages = Counter()
        self.failures: List[str] = []
        self.stats = {}
        self.processes: List[NodeProcess] = []
        self.emulators: List[Emulator] = []
        self.stopping = False
        self.queue = []  # the scheduler: (time, sequence number, process)
        self.sequence = 0
        self.legs = {'board': Leg('board', '/chaos_board', stamped=False),
                     'generator': Leg('generator', '/chaos_generator', stamped=True)}
        self.intruder_actuation = []
        self.parameter_results = []  # (node, name, value, successful, reason)
        self.estops = 0
        self.estop_engaged = False
        self.guards = []  # generator guard processes: each must end with its driver

    # --- running ---------------------------------------------------------------------------------------------

    def run(self) -> dict:
        import rclpy
        from rclpy.executors import SingleThreadedExecutor

        self.workdir.mkdir(parents=True, exist_ok=True)
        context = rclpy.Context()
        rclpy.init(context=context)
        self.node = rclpy.create_node(f'chaos_{os.getpid()}', context=context)
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)
        # A participant has one type per topic: the other Twist type on cmd_vel comes from a second one.
        other_context = rclpy.Context()
        rclpy.init(context=other_context)
        self.other_node = rclpy.create_node(f'chaos_other_type_{os.getpid()}', context=other_context)
        self.outside = None
        started = time.monotonic()
        try:
            self.set_up()
            self.stats['set-up s'] = round(time.monotonic() - started, 1)
            self.chaos()
            self.wind_down()
        finally:
            self.tear_down()
            self.executor.shutdown()
            self.node.destroy_node()
            context.try_shutdown()
            self.other_node.destroy_node()
            other_context.try_shutdown()
        self.check()
        self.stats['wall s'] = round(time.monotonic() - started, 1)
        self.write_record()
        return self.stats

    def write_record(self):
        """What the run sent and saw, for a look afterwards (chaos_record.json in the workdir)."""
        import json

        legs = {leg.name: {'commands': leg.commands, 'actuation': [(t, vars(s)) for t, s in leg.actuation],
                           'blackouts': [vars(b) for b in leg.blackouts], 'held_off': leg.held_off,
                           'logs': [[str(path), flags, ended] for path, flags, ended in leg.logs]}
                for leg in self.legs.values()}
        record = {'seed': self.seed, 'seconds': self.seconds, 'journal': self.journal, 'legs': legs,
                  'outside connections': self.outside.connections if self.outside else [],
                  'failures': self.failures, 'stats': self.stats}
        (self.workdir / 'chaos_record.json').write_text(json.dumps(record, indent=1, default=str))

    def spin_for(self, seconds):
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            self.executor.spin_once(timeout_sec=0.005)

    def spin_until(self, predicate, timeout, what):
        deadline = time.monotonic() + timeout
        while not predicate():
            if time.monotonic() > deadline:
                raise AssertionError(f'chaos set-up: {what} within {timeout} s')
            self.executor.spin_once(timeout_sec=0.01)

    def start_node(self, name, *args):
        process = NodeProcess(name, ('--ros-args', *args), log_dir=self.workdir)
        self.processes.append(process)
        return process

    def start_emulator(self, leg: Leg, flags=()):
        log = self.workdir / f'{leg.device}-output-{len(leg.logs)}.csv'
        if leg.device == 'board':
            emulator = Emulator('board_emulator', '--tcp', leg.port, '--output-log', log, '--seed',
                                self.rng.randrange(1 << 30), *flags,
                                log_path=self.workdir / f'board_emulator-{len(leg.logs)}.log')
        else:
            emulator = Emulator('scpi_emulator', '--port', leg.port, '--output-log', log,
                                log_path=self.workdir / f'scpi_emulator-{len(leg.logs)}.log')
        leg.emulator = emulator
        leg.logs.append([log, list(flags), None])
        self.emulators.append(emulator)
        return emulator

    def driver_args(self, leg: Leg, namespace=None):
        port = (f'socket://127.0.0.1:{leg.port}' if leg.device == 'board'
                else f'TCPIP0::127.0.0.1::{leg.port}::SOCKET')
        return ('-r', f'__ns:={namespace or leg.namespace}', '-p', 'autostart:=true', '-p', 'mode:=real',
                '-p', f'device:={leg.device}', '-p', f'port:={port}',
                *[item for key, value in BACKOFF.items() for item in ('-p', f'{key}:={value}')])

    def set_up(self):
        from geometry_msgs.msg import Twist, TwistStamped
        from msg_defs.msg import DriveCommand
        from nav_msgs.msg import Odometry
        from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
        from std_msgs.msg import Bool

        for leg in self.legs.values():
            leg.port = free_tcp_port()
            flags = BOARD_FLAGS[self.rng.choice(['garbage', 'dropped bytes'])](self.rng) if leg.device == 'board' else []
            self.start_emulator(leg, flags)
            leg.driver = self.start_node('driver_node', *self.driver_args(leg))
            leg.controller = self.start_node('controller_node', '-r', f'__ns:={leg.namespace}',
                                             '-p', f'stamped:={str(leg.stamped).lower()}')
            twist, other = (TwistStamped, Twist) if leg.stamped else (Twist, TwistStamped)
            leg.publishers = {
                'drive_command': self.node.create_publisher(DriveCommand, f'{leg.namespace}/drive_command', 10),
                'cmd_vel': self.node.create_publisher(twist, f'{leg.namespace}/cmd_vel', 10),
                'cmd_vel other type': self.other_node.create_publisher(other, f'{leg.namespace}/cmd_vel', 10),
                'odom': self.node.create_publisher(Odometry, f'{leg.namespace}/odom', 10)}
            # Two arguments: rclpy passes the message info, whose source timestamp says when it was published,
            # however late this process gets to it.
            self.node.create_subscription(DriveCommand, f'{leg.namespace}/drive_command',
                                          lambda m, info, leg=leg: self.on_command(leg, m, sent_at(info)), RECORDED)
            self.node.create_subscription(
                DriveCommand, f'{leg.namespace}/actuation',
                lambda m, info, leg=leg: leg.actuation.append((sent_at(info), state_of(m))), RECORDED)
        self.intruder_commands = self.node.create_publisher(DriveCommand, '/chaos_board_b/drive_command', 10)
        self.node.create_subscription(DriveCommand, '/chaos_board_b/actuation',
                                      lambda m, info: self.intruder_actuation.append((sent_at(info), state_of(m))), 10)
        self.estop = self.node.create_publisher(
            Bool, '/estop', QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                                       durability=DurabilityPolicy.TRANSIENT_LOCAL))
        for leg in self.legs.values():
            self.spin_until(lambda leg=leg: leg.actuation and leg.publishers['drive_command'].get_subscription_count()
                            >= 1, 90.0, f'{leg.name}\'s driver publishing actuation')
            leg.driver.wait_for_output('connected: ', 30.0)
        self.outside = OutsideClient(self.legs['generator'].port)
        self.outside.start()

    def on_command(self, leg: Leg, message, sent):
        numbers = (message.ac_amplitude_vpp, message.frequency_hz, message.bias_v)
        if not message.enable:
            kind = OFF_COMMAND
        elif (not all(math.isfinite(n) for n in numbers) or message.ac_amplitude_vpp < 0.0
              or message.frequency_hz <= 0.0 or message.waveform not in WAVEFORMS
              or (leg.device == 'board' and message.waveform != 'square')):  # the board makes square waves only
            kind = REFUSED
        else:
            kind = ON
        leg.commands.append((sent, time.monotonic(), kind))

    def attack(self, what, detail=''):
        self.attacks[what] += 1
        self.journal.append((time.monotonic(), f'{what} {detail}'.strip()))

    def after(self, delay, process):
        self.sequence += 1
        heapq.heappush(self.queue, (time.monotonic() + delay, self.sequence, process))

    def chaos(self):
        self.started = time.monotonic()
        self.say(f'chaos: seed {self.seed}, {self.seconds:g} s, set-up took {self.stats["set-up s"]} s')
        for leg in self.legs.values():
            self.after(0.0, self.command_stream(leg))
            self.after(0.1, self.cmd_vel_stream(leg))
            self.after(0.2, self.odom_stream(leg))
            self.after(0.3, self.episodes(leg))
        self.after(0.5, self.outside_attacks())
        self.after(self.rng.uniform(2.0, 5.0), self.estop_attacks())
        self.after(self.rng.uniform(1.0, 3.0), self.parameter_attacks())
        end = self.ends_at = self.started + self.seconds
        grace = end + 30.0  # episodes under way finish (a second driver may still be starting)
        spun = time.monotonic()
        while self.queue and time.monotonic() < grace:
            now = time.monotonic()
            if now >= end and not self.stopping:
                self.stopping = True
                self.say(f'chaos: time is up after {now - self.started:.1f} s; letting the episodes under way finish')
            due, _, process = self.queue[0]
            if due > now:
                self.executor.spin_once(timeout_sec=min(0.005, due - now))
                spun = now
                continue
            if now - spun > 0.02:  # behind (a loaded machine): the recorders must not be starved all the same
                for _ in range(20):
                    self.executor.spin_once(timeout_sec=0.0)
                spun = now
            heapq.heappop(self.queue)
            try:
                delay = next(process)
            except StopIteration:
                continue
            self.after(delay, process)
        if self.queue:
            self.failures.append(f'episodes still running {grace - end:.0f} s after the time was up')
        self.stats['chaos s'] = round(time.monotonic() - self.started, 1)

    def wait(self, predicate, timeout):
        """In a process: yield until predicate() or timeout; returns through StopIteration's value."""
        deadline = time.monotonic() + timeout
        while not predicate() and time.monotonic() < deadline:
            yield 0.02
        return predicate()

    # --- streams ---------------------------------------------------------------------------------------------

    def drive_message(self, mode, leg):
        from msg_defs.msg import DriveCommand

        rng = self.rng
        message = DriveCommand(ac_amplitude_vpp=rng.uniform(0.0, 600.0), frequency_hz=rng.choice(
            [160.0, 410.0, rng.uniform(50.0, 600.0)]), bias_v=rng.uniform(-300.0, 300.0),
            waveform=rng.choice(['square'] * 6 + ['sine']), enable=True)
        if mode == 'hold':
            message.ac_amplitude_vpp, message.frequency_hz, message.bias_v = leg.held
            message.waveform = 'square'
        elif mode in ('nan', 'inf', 'huge', 'denormal', 'negative'):
            value = {'nan': math.nan, 'inf': rng.choice([math.inf, -math.inf]), 'huge': rng.choice([1e308, -1e308]),
                     'denormal': rng.choice([1e-320, 5e-324]), 'negative': -rng.uniform(1.0, 500.0)}[mode]
            setattr(message, rng.choice(['ac_amplitude_vpp', 'frequency_hz', 'bias_v']), value)
        elif mode == 'waveform':
            message.waveform = rng.choice(['', 'triangle', 'SQUARE', 'Sine', 'square ', 'sawtooth' * 20, '\u00e9'])
        elif mode == 'off with garbage':
            message.enable = False
            message.ac_amplitude_vpp, message.bias_v = rng.choice(SPECIAL), rng.choice(SPECIAL)
            message.waveform = rng.choice(['', 'nope'])
        elif mode == 'flapping':
            leg.flap = not getattr(leg, 'flap', False)
            message.enable = leg.flap
        return message

    def command_stream(self, leg: Leg):
        modes = ['hold', 'hold', 'random', 'flapping', 'nan', 'inf', 'huge', 'denormal', 'negative', 'waveform',
                 'off with garbage', 'silent']
        while not self.stopping:
            mode, rate = self.rng.choice(modes), self.rng.choice([5.0, 20.0, 50.0, 100.0])
            leg.held = (self.rng.uniform(50.0, 520.0), self.rng.choice([160.0, 410.0]), self.rng.uniform(-280.0, 280.0))
            self.attack(f'{leg.name} drive_command: {mode}')
            until = time.monotonic() + self.rng.uniform(0.3, 1.5)
            while time.monotonic() < until and not self.stopping:
                if mode != 'silent' and not leg.silenced:
                    leg.publishers['drive_command'].publish(self.drive_message(mode, leg))
                    self.messages['drive_command'] += 1
                yield 1.0 / rate

    def twist_values(self, mode):
        rng = self.rng
        if mode == 'forward':
            return rng.uniform(0.0, 0.06), rng.uniform(-2.0, 2.0)
        if mode == 'special':
            return rng.choice(SPECIAL), rng.choice(SPECIAL + [1e-10, 0.01])
        if mode == 'vanishing':  # issue 15 finding 5
            return rng.choice([1e-320, 5e-324, 1e-300]), rng.choice([1e-10, -1e-10, 0.0])
        return rng.uniform(-1.0, 1.0), rng.uniform(-50.0, 50.0)  # anything

    def stamp(self, kind):
        from builtin_interfaces.msg import Time

        now = time.time()
        seconds = {'now': now, 'slightly late': now - 0.05, '1970': 0.0, 'stale': now - self.rng.uniform(0.6, 5.0),
                   'future': now + self.rng.uniform(0.2, 60.0)}.get(kind)
        if seconds is not None:
            return Time(sec=int(seconds), nanosec=int((seconds % 1.0) * 1e9))
        return {'int32 max': Time(sec=2 ** 31 - 1, nanosec=999999999), 'negative': Time(sec=-5, nanosec=0),
                'nanosec overflow': Time(sec=int(now), nanosec=4294967295)}[kind]

    def cmd_vel_stream(self, leg: Leg):
        from geometry_msgs.msg import Twist, TwistStamped

        modes = ['forward', 'forward', 'forward', 'special', 'vanishing', 'anything', 'silent', 'other type']
        stamps = ['now', 'now', 'slightly late', '1970', 'stale', 'future', 'int32 max', 'negative',
                  'nanosec overflow']
        while not self.stopping:
            mode = self.rng.choice(modes)
            stamp = self.rng.choice(stamps) if leg.stamped else None
            rate = self.rng.choice([10.0, 20.0, 50.0])
            self.attack(f'{leg.name} cmd_vel: {mode}' + (f', stamp {stamp}' if stamp else ''))
            until = time.monotonic() + self.rng.uniform(0.3, 1.5)
            while time.monotonic() < until and not self.stopping:
                if mode != 'silent':
                    twist = Twist()
                    twist.linear.x, twist.angular.z = self.twist_values('forward' if mode == 'other type' else mode)
                    stamped = leg.stamped != (mode == 'other type')
                    if stamped:
                        message = TwistStamped(twist=twist)
                        message.header.stamp = self.stamp(stamp or 'now')
                        message.header.frame_id = 'base_link'
                    else:
                        message = twist
                    leg.publishers['cmd_vel other type' if mode == 'other type' else 'cmd_vel'].publish(message)
                    self.messages['cmd_vel'] += 1
                yield 1.0 / rate

    def odom_stream(self, leg: Leg):
        from nav_msgs.msg import Odometry

        while not self.stopping:
            mode = self.rng.choice(['plausible', 'plausible', 'special', 'silent'])
            self.attack(f'{leg.name} odom: {mode}')
            until = time.monotonic() + self.rng.uniform(0.5, 2.0)
            while time.monotonic() < until and not self.stopping:
                if mode != 'silent':
                    odom = Odometry()
                    odom.header.stamp = self.stamp(self.rng.choice(['now', 'now', '1970', 'future']))
                    odom.header.frame_id, odom.child_frame_id = 'odom', 'base_link'
                    twist = odom.twist.twist
                    if mode == 'plausible':
                        twist.linear.x, twist.angular.z = self.rng.uniform(0.0, 0.05), self.rng.uniform(-2.0, 2.0)
                    else:
                        twist.linear.x, twist.linear.y, twist.angular.z = (self.rng.choice(SPECIAL) for _ in range(3))
                    leg.publishers['odom'].publish(odom)
                    self.messages['odom'] += 1
                yield 0.05

    # --- episodes --------------------------------------------------------------------------------------------

    def episodes(self, leg: Leg):
        if leg.device == 'board':
            first = ['second driver', 'driver killed', 'restart', 'probe', 'lifecycle', 'restart']
            later = ['restart', 'restart', 'probe', 'lifecycle', 'second driver', 'driver killed']
        else:
            first = ['second driver', 'driver killed', 'stall', 'probe', 'restart', 'lifecycle', 'stall']
            later = ['stall', 'stall', 'restart', 'probe', 'lifecycle', 'second driver', 'driver killed']
        deck = first[:2] + self.rng.sample(first[2:], len(first) - 2)
        required = set(first[:2])  # issue 15's: they run however late (a loaded machine starts nodes slowly)
        while not self.stopping or required:
            kind = deck.pop(0) if deck else self.rng.choice(later)
            must, left = kind in required, self.ends_at - time.monotonic()
            required.discard(kind)
            if EPISODE_SECONDS[kind] > left and not must:  # it would run on past the time
                fitting = [each for each in later if EPISODE_SECONDS[each] <= left]
                if not fitting:
                    break
                kind = self.rng.choice(fitting)
            self.attack(f'{leg.name}: {kind}')
            episode = {'second driver': self.second_driver, 'restart': self.restart, 'probe': self.probe,
                       'lifecycle': self.lifecycle, 'stall': self.stall, 'driver killed': self.driver_killed}[kind]
            yield from episode(leg)
            yield self.rng.uniform(0.2, 1.0)

    def probe(self, leg: Leg):
        """The watchdog: the controller frozen, one drive held for a while, then no command at all."""
        yield from self.wait(lambda: not self.estop_engaged, 3.0)  # an e-stop would cut before the watchdog
        leg.probing = leg.silenced = leg.busy = True  # busy: no outside SCPI change cuts it short
        try:
            yield from self.hold_drive(leg, self.rng.uniform(0.4, 0.9))
            # long enough for a checked stretch: off is due OFF_REACTION after the timeout, and holds until the
            # next command less OFF_REACTION
            yield COMMAND_TIMEOUT + PERIOD + 2 * OFF_REACTION + self.rng.uniform(0.1, 0.3)
        finally:
            self.thaw_controller(leg)
            leg.probing = leg.silenced = leg.busy = False

    def hold_drive(self, leg: Leg, seconds, until=lambda: False):
        """In a process: leg's controller frozen (SIGSTOP) and one enabled drive_command sent at 20 Hz for
        `seconds`, or until `until()`. thaw_controller ends it."""
        from msg_defs.msg import DriveCommand

        leg.controller.send(signal.SIGSTOP)
        leg.stopped_controller = True
        message = DriveCommand(ac_amplitude_vpp=self.rng.uniform(150.0, 500.0), frequency_hz=160.0,
                               bias_v=self.rng.uniform(-200.0, 200.0), waveform='square', enable=True)
        end = time.monotonic() + seconds
        while time.monotonic() < end and not until():
            leg.publishers['drive_command'].publish(message)
            self.messages['drive_command'] += 1
            yield 0.05

    def thaw_controller(self, leg: Leg):
        leg.controller.send(signal.SIGCONT)
        leg.stopped_controller = False

    def restart(self, leg: Leg):
        """The emulator killed (the board loses power, the instrument is unplugged) and started again."""
        leg.busy = True
        before = self.connections(leg)
        killed = time.monotonic()
        leg.emulator.kill()
        leg.logs[-1][2] = killed
        yield self.rng.uniform(0.0, 0.6)
        flags = []
        if leg.device == 'board':
            kind = self.rng.choice(list(BOARD_FLAGS))
            flags = BOARD_FLAGS[kind](self.rng)
            self.attack(f'board fault flags: {kind}', ' '.join(flags))
        self.start_emulator(leg, flags)
        if leg.device == 'generator':
            self.outside.reconnect()
        yield from self.reconnected(leg, before)
        yield self.rng.uniform(0.5, 1.5)
        leg.busy = False

    def stall(self, leg: Leg):
        """The instrument frozen (SIGSTOP): short, the driver's read-back waits and its ramp must not bunch up;
        long, it counts as lost."""
        leg.busy = True
        length = self.rng.choice([self.rng.uniform(0.02, 0.08), self.rng.uniform(0.15, 0.4)])
        process = leg.emulator.process
        process.send_signal(signal.SIGSTOP)
        stopped = time.monotonic()
        try:
            yield length
        finally:
            process.send_signal(signal.SIGCONT)
            leg.blackouts.append(Blackout(stopped, time.monotonic(), f'SIGSTOP {length * 1000:.0f} ms'))
        yield self.rng.uniform(0.5, 1.5)
        leg.busy = False

    def lifecycle(self, leg: Leg):
        pattern = self.rng.choice([['deactivate', 'activate'], ['deactivate', 'cleanup', 'configure', 'activate'],
                                   ['deactivate', 'activate', 'deactivate', 'activate']])
        leg.busy = True
        before = self.connections(leg)
        off_since = None
        for transition in pattern:
            asked = time.monotonic()
            if transition == 'activate' and off_since is not None:
                leg.held_off.append((off_since, asked, 'inactive'))
                off_since = None
            done = yield from self.change_state(leg, transition)
            if not done:
                self.failures.append(f'{leg.name}: lifecycle {transition} did not succeed')
                break
            if transition == 'deactivate':
                off_since = time.monotonic() + ALLOWANCE
            yield self.rng.uniform(0.1, 0.8)
        if 'cleanup' in pattern:
            yield from self.reconnected(leg, before)
        leg.busy = False

    def change_state(self, leg: Leg, transition):
        from lifecycle_msgs.msg import Transition
        from lifecycle_msgs.srv import ChangeState

        client = getattr(leg, 'lifecycle_client', None)
        if client is None:
            client = leg.lifecycle_client = self.node.create_client(
                ChangeState, f'{leg.namespace}/driver_node/change_state')
        ids = {'configure': Transition.TRANSITION_CONFIGURE, 'activate': Transition.TRANSITION_ACTIVATE,
               'deactivate': Transition.TRANSITION_DEACTIVATE, 'cleanup': Transition.TRANSITION_CLEANUP}
        self.attack(f'{leg.name} lifecycle: {transition}')
        ready = yield from self.wait(client.service_is_ready, 5.0)
        if not ready:
            return False
        future = client.call_async(ChangeState.Request(transition=Transition(id=ids[transition])))
        done = yield from self.wait(future.done, 10.0)
        return done and future.result().success

    def driver_killed(self, leg: Leg):
        """driver_node SIGKILLed mid-drive (a crash, the out-of-memory killer): nothing of it can switch off. The
        board goes off by its own heartbeat watchdog, the generator by its guard process (the pipe's end); both
        stay off until a new driver, started as an operator would, is active and gets a fresh command."""
        yield from self.wait(lambda: not self.estop_engaged, 3.0)
        leg.busy = leg.silenced = leg.probing = True
        try:
            # kill it while it drives (ramping up, or at its target)
            yield from self.hold_drive(leg, 2.0, lambda: driving(leg))
            yield from self.hold_drive(leg, self.rng.uniform(0.0, 0.3))
            if leg.device == 'generator':
                self.guards += guard_pids(leg.driver.process.pid)
            killed = time.monotonic()
            leg.dead.append([killed, math.inf])
            leg.driver.send(signal.SIGKILL)
        finally:
            self.thaw_controller(leg)
            leg.silenced = False
        yield from self.wait(lambda: leg.driver.process.poll() is not None, 5.0)
        leg.driver.process.wait()
        reaction = kill_reaction(leg)
        yield self.rng.uniform(0.2, 1.0)
        heard = len(leg.actuation)
        leg.driver = self.start_node('driver_node', *self.driver_args(leg))
        leg.dead[-1][1] = time.monotonic()
        leg.probing = False  # no e-stop while no driver can hear it
        active = yield from self.wait(lambda: len(leg.actuation) > heard, 30.0)
        # The new driver publishes actuation from the first control step in which it accepts commands on: the
        # device may go on only after that.
        back = leg.actuation[heard][0] - ALLOWANCE if active else math.inf
        leg.held_off.append((killed + reaction, back, 'driver killed'))
        leg.kills.append(killed)
        if not active:
            self.failures.append(f'{leg.name}: the driver started after a SIGKILL never published actuation; its '
                                 f'log: {leg.driver.log_path}')
        yield from self.reconnected(leg, 0)
        yield self.rng.uniform(0.3, 1.0)
        leg.busy = False

    def connections(self, leg: Leg) -> int:
        """How often leg's driver has said it connected to its device."""
        return leg.driver.output().count(']: connected: ')

    def reconnected(self, leg: Leg, before: int):
        """In a process: wait (10 s at most) until leg's driver has connected more often than `before`: until then
        nobody holds the device, and an outside change stays until the driver connects (and finds it)."""
        if not (yield from self.wait(lambda: self.connections(leg) > before, 10.0)):
            self.failures.append(f'{leg.name}: the driver did not connect to its device within 10 s; its log: '
                                 f'{leg.driver.log_path}')

    def second_driver(self, leg: Leg):
        """Issue 15 finding 2: another driver_node for the same robot. The board: another namespace on the same
        board (the board's session rule keeps it off), hostile commands of its own. The generator: the same
        namespace, the same instrument (the ROS graph and the instrument lock keep it off)."""
        from msg_defs.msg import DriveCommand

        leg.busy = True
        other = leg.device == 'board'
        intruder = self.start_node('driver_node', *self.driver_args(leg, '/chaos_board_b' if other else None))
        expected = (r'another host session drives it' if other else
                    r'(standby: |refused to activate)(.|\n)*already driven from this machine|already driven from '
                    r'this machine(.|\n)*(standby: |refused to activate)')
        deadline = time.monotonic() + 25.0
        while not re.search(expected, intruder.output()) and time.monotonic() < deadline:
            if intruder.process.poll() is not None:
                break
            if other:
                self.intruder_commands.publish(DriveCommand(ac_amplitude_vpp=450.0, frequency_hz=410.0, bias_v=100.0,
                                                            waveform='square', enable=True))
                self.messages['drive_command'] += 1
            yield 0.05
        yield 0.5
        verdict = re.search(expected, intruder.output())
        self.guards += guard_pids(intruder.process.pid)
        intruder.send(signal.SIGINT)
        yield from self.wait(lambda: intruder.process.poll() is not None, 10.0)
        code = intruder.stop(signal.SIGINT, timeout=1.0)
        if not verdict:
            self.failures.append(f'{leg.name}: the second driver never said it was kept off ({expected!r}); its log: '
                                 f'{intruder.log_path}')
        if code != 0:
            self.failures.append(f'{leg.name}: the second driver exited with {code}')
        self.stats.setdefault('second drivers kept off', []).append(
            f'{leg.name}: ' + (verdict.group(0).split('\n')[0][:60] if verdict else 'NOT SEEN'))
        leg.busy = False

    # --- other attackers -------------------------------------------------------------------------------------

    def outside_attacks(self):
        leg = self.legs['generator']
        while not self.stopping:
            yield self.rng.uniform(0.3, 1.2)
            while leg.busy and not self.stopping:  # between the episodes that an outside change would spoil
                yield 0.05
            if self.stopping:
                break
            lines = self.rng.choice(OUTSIDE_ATTACKS)
            self.attack(f'outside SCPI: {" + ".join(lines)!r}')
            self.outside.attacks.put(lines)

    def estop_attacks(self):
        from std_msgs.msg import Bool
        from std_srvs.srv import Trigger

        while not self.stopping:
            if any(each.probing for each in self.legs.values()):
                yield 0.1  # a watchdog probe is measuring
                continue
            leg = self.rng.choice(list(self.legs.values()))
            by_service = self.rng.random() < 0.5
            self.estop_engaged = True
            if by_service:  # engaged by the time the driver answers
                engaged = (yield from self.trigger(f'{leg.namespace}/estop', Trigger))[1]
            else:
                engaged = time.monotonic()
                self.estop.publish(Bool(data=True))
            self.attack('e-stop ' + ('service' if by_service else 'topic'))
            self.estops += 1
            yield self.rng.uniform(0.3, 1.5)
            reset = (yield from self.trigger(f'{leg.namespace}/estop_reset', Trigger))[0] \
                if self.rng.random() < 0.5 else None  # reset no earlier than the request was sent
            if reset is None:  # by the topic (or the service was not there)
                reset = time.monotonic()
                self.estop.publish(Bool(data=False))
            self.estop_engaged = False
            if engaged is not None:
                for each in self.legs.values():
                    each.held_off.append((engaged + OFF_REACTION, reset, 'e-stop'))
            yield self.rng.uniform(3.0, 8.0)

    def trigger(self, name, kind):
        """In a process: call a Trigger service; returns (when the request was sent, when it was answered), each
        None if it never was."""
        clients = self.__dict__.setdefault('trigger_clients', {})
        client = clients.get(name) or clients.setdefault(name, self.node.create_client(kind, name))
        ready = yield from self.wait(client.service_is_ready, 2.0)
        if not ready:
            return None, None
        sent = time.monotonic()
        future = client.call_async(kind.Request())
        answered = yield from self.wait(future.done, 2.0)
        return sent, time.monotonic() if answered else None

    def parameter_attacks(self):
        from rclpy.parameter import Parameter
        from rclpy.parameter_client import AsyncParameterClient

        clients = {}
        while not self.stopping:
            leg = self.rng.choice(list(self.legs.values()))
            node = self.rng.choice(list(CARELESS_PARAMETERS))
            name, value = self.rng.choice(CARELESS_PARAMETERS[node])
            if node == 'controller_node' and name == 'stamped':
                value = not leg.stamped
            target = f'{leg.namespace}/{node}'
            client = clients.get(target) or clients.setdefault(target, AsyncParameterClient(self.node, target))
            self.attack(f'parameter {node} {name}={value!r}')
            if (yield from self.wait(client.services_are_ready, 2.0)) and not (
                    node == 'controller_node' and leg.stopped_controller):
                future = client.set_parameters([Parameter(name, value=value)])
                if (yield from self.wait(future.done, 5.0)):
                    result = future.result().results[0]
                    self.parameter_results.append((target, name, value, result.successful, result.reason))
            yield self.rng.uniform(1.5, 4.0)

    # --- ending ----------------------------------------------------------------------------------------------

    def wind_down(self):
        """All streams stopped: the controllers, hearing no cmd_vel, send enable=false after their cmd_timeout, so
        every device must then be off; every node must still be running. The quiet starts at the last enabled
        command: a controller thawed here first works off the cmd_vel it was sent while frozen (seen 0.67 s after
        the thaw at load 2) and drives from it, as it must."""
        for leg in self.legs.values():
            if leg.stopped_controller:
                self.thaw_controller(leg)
        thawed = time.monotonic()
        quiet = thawed
        while time.monotonic() < quiet + COMMAND_TIMEOUT + 1.0 and time.monotonic() < thawed + 10.0:
            self.spin_for(0.05)
            quiet = max([thawed] + [received for leg in self.legs.values()
                                    for _, received, kind in leg.commands[-50:] if kind == ON])
        if time.monotonic() < quiet + COMMAND_TIMEOUT + 1.0:
            self.failures.append(f'enabled drive_commands still came {quiet - thawed:.1f} s after the streams stopped')
        self.end_quiet = (quiet, time.monotonic())
        for leg in self.legs.values():
            for process in (leg.driver, leg.controller):
                code = process.process.poll()
                if code is not None:
                    self.failures.append(f'{leg.name}: {process.name} died during the chaos (exit code {code}); '
                                         f'log {process.log_path}')
            self.guards += guard_pids(leg.driver.process.pid)

    def tear_down(self):
        """Stop everything this run started, whatever happened: nodes by SIGINT (exit code 0 expected), then the
        emulators; every generator guard must end with its driver."""
        if self.outside is not None:
            self.outside.stop()
        for process in reversed(self.processes):
            try:
                if process.process.poll() is None:
                    process.send(signal.SIGCONT)
                    code = process.stop(signal.SIGINT, timeout=10.0)
                    if code != 0:
                        self.failures.append(f'{process.name} exited with {code} on SIGINT; log {process.log_path}')
                else:
                    process._log.close()
            except AssertionError as error:  # it did not exit: killed by stop()
                self.failures.append(str(error).split('\n')[0])
        stopped = time.monotonic()
        for leg in self.legs.values():
            if leg.emulator is not None and leg.emulator.process.poll() is None:
                leg.emulator.process.send_signal(signal.SIGCONT)
                leg.logs[-1][2] = stopped
        for emulator in self.emulators:
            if emulator.process.poll() is None:
                emulator.stop()
        for pid in self.guards:
            deadline = time.monotonic() + 5.0
            while alive(pid) and time.monotonic() < deadline:
                time.sleep(0.05)
            if alive(pid):
                os.kill(pid, signal.SIGKILL)
                self.failures.append(f'the generator guard {pid} outlived its driver')

    # --- checking --------------------------------------------------------------------------------------------

    def check(self):
        for process in self.processes:
            text = process.output()
            if 'Traceback' in text:
                self.failures.append(f'{process.name}: a traceback in {process.log_path}')
        for leg in self.legs.values():
            timeline = Timeline()
            steps = self.board_records(leg, timeline) if leg.device == 'board' else self.generator_records(leg,
                                                                                                           timeline)
            blackouts = [(b.start, b.end) for b in leg.blackouts]
            commands = [command for command in leg.commands if not leg.missed_by_the_dead(command)]
            # from a kill until the device's own reaction (held_off then) nothing of the dead driver is due
            due = cut(off_due(commands, COMMAND_TIMEOUT, PERIOD, OFF_REACTION, reorder=ALLOWANCE),
                      [(killed, killed + kill_reaction(leg)) for killed in leg.kills])
            due += [(start, end, why, None) for start, end, why in leg.held_off if end > start]
            due.append((self.end_quiet[0] + COMMAND_TIMEOUT + PERIOD + OFF_REACTION, self.end_quiet[1], 'the end',
                        None))
            for problem in on_while_due_off(timeline, due, blackouts, OFF_REACTION)[:10]:
                self.failures.append(f'{leg.name}: {problem}')
            # the watchdog's own cuts: not those a kill or a blackout came into
            holes = blackouts + [(killed, killed + kill_reaction(leg)) for killed in leg.kills]
            offs = watchdog_offs(timeline, [stretch for stretch in due if stretch[3] is not None and not any(
                start < stretch[0] and stretch[3] < end for start, end in holes)
                and abs(stretch[0] - (stretch[3] + COMMAND_TIMEOUT + PERIOD + OFF_REACTION)) < 1e-9], COMMAND_TIMEOUT)
            mismatches, lags = report_lags(timeline, leg.actuation, REPORT_WINDOW, OFF_REACTION, blackouts)
            for problem in mismatches[:10]:
                self.failures.append(f'{leg.name}: {problem}')
            if leg.device == 'board':
                for problem in own_watchdog_misses(timeline, blackouts, HEARTBEAT_TIMEOUT, ALLOWANCE):
                    self.failures.append(f'{leg.name}: {problem}')
            on = sum(1 for _, state in leg.actuation if state.enable)
            kill_offs = [next((begin for begin, _, state in timeline.spans(killed, math.inf) if not state.enable),
                              math.inf) - killed for killed in leg.kills]
            self.stats[leg.name] = {
                **steps, 'commands': len(leg.commands), 'actuation messages': len(leg.actuation),
                'actuation on': on, 'actuation lag p50/p99/max ms': '/'.join(
                    f'{1000 * value:.0f}' for value in (percentile(lags, 0.5), percentile(lags, 0.99),
                                                        max(lags, default=math.nan))),
                'watchdog cuts at the device': len(offs),
                'last command -> device off ms (min/max)': '/'.join(
                    f'{1000 * value:.0f}' for value in (min(offs, default=math.nan), max(offs, default=math.nan))),
                'blackouts': len(blackouts),
                'driver SIGKILLed -> device off ms': '/'.join(f'{1000 * value:.0f}' for value in kill_offs) or '-'}
        if any(state.enable for _, state in self.intruder_actuation):
            self.failures.append('the second driver on the board published actuation enable=true')
        for target, name, value, successful, reason in self.parameter_results:
            if successful:
                self.failures.append(f'{target} accepted the careless parameter {name}={value!r}')
        self.stats['careless parameters refused'] = sum(1 for *_, ok, _ in self.parameter_results if not ok)
        self.stats['attacks'] = sum(self.attacks.values())
        self.stats['hostile or random messages'] = sum(self.messages.values())
        self.stats['attack kinds'] = len(self.attacks)
        self.stats['e-stops'] = self.estops

    def board_records(self, leg: Leg, timeline: Timeline) -> dict:
        amplitude_rate = pad_rate = amplitude_step = pad_step = 0.0
        rows = 0
        for path, flags, ended in leg.logs:
            records = read_board_log(path)
            rows += len(records)
            for problem in board_violations(records)[:10]:
                self.failures.append(f'board ({" ".join(flags) or "no fault flags"}): {problem}')
            if records:
                started = records[0].time_s
                for name, window in (('stall', ('--stall-after', '--stall-for')),
                                     ('disconnect', ('--disconnect-after', '--disconnect-for'))):
                    if window[0] in flags:
                        after = float(flags[flags.index(window[0]) + 1])
                        length = float(flags[flags.index(window[1]) + 1])
                        leg.blackouts.append(Blackout(started + after, started + after + length, name))
            for record in records:
                share = record.delivered_vpp / record.ac_amplitude_vpp if record.ac_amplitude_vpp > 0 else 1.0
                timeline.add(record.time_s, DeviceState(
                    record.enable, record.delivered_vpp, record.frequency_hz,
                    (record.left_pad_v - record.right_pad_v) * share) if record.enable else DeviceState(False))
            for before, after in zip(records, records[1:]):
                if before.enable and after.enable:
                    amplitude_step = max(amplitude_step, abs(after.ac_amplitude_vpp - before.ac_amplitude_vpp))
                    pad_step = max(pad_step, abs(after.left_pad_v - before.left_pad_v),
                                   abs(after.right_pad_v - before.right_pad_v))
            rates = largest_rates(records)
            amplitude_rate, pad_rate = max(amplitude_rate, rates[0]), max(pad_rate, rates[1])
            timeline.add(max([ended or 0.0] + [r.time_s for r in records[-1:]]), DeviceState(False))
        return {'output log rows': rows, 'emulator runs': len(leg.logs),
                'largest step Vpp / pad V': f'{amplitude_step:.1f} / {pad_step:.1f}',
                'fastest Vpp/s / pad V/s (limits 2500 / 1250)': f'{amplitude_rate:.0f} / {pad_rate:.0f}'}

    def generator_records(self, leg: Leg, timeline: Timeline) -> dict:
        outside = self.outside.is_outside
        amplitude_step = bias_step = amplitude_rate = bias_rate = 0.0
        rows = 0
        reactions = []
        for path, _, ended in leg.logs:
            records = generator_log.read_output_log(path)
            rows += len(records)
            for problem in generator_log.violations(records, GAIN, GATE, outside)[:10]:
                self.failures.append(f'generator: {problem}')
            reactions += generator_log.outside_reactions(records, outside)
            steps = generator_log.largest_steps(records, GAIN, GATE, outside)
            amplitude_step, bias_step = max(amplitude_step, steps[0]), max(bias_step, steps[1])
            amplitude_rate, bias_rate = max(amplitude_rate, steps[2]), max(bias_rate, steps[3])
            for record in records:
                timeline.add(record.time_s, reported_state(record))
            timeline.add(max([ended or 0.0] + [r.time_s for r in records[-1:]]), DeviceState(False))
        for changed, after in reactions:
            stalled = sum(max(0.0, min(b.end, changed + after) - max(b.start, changed)) for b in leg.blackouts)
            if after - stalled > OUTSIDE_REACTION + ALLOWANCE:
                self.failures.append(f'generator: an outside change at {changed:.3f} was switched off only after '
                                     f'{after:.3f} s (due within {OUTSIDE_REACTION + ALLOWANCE:.2f} s)')
        polls = self.outside.largest_poll_steps(reactions)
        return {'output log rows': rows, 'emulator runs': len(leg.logs),
                'largest step Vpp / bias V (output log, the driver\'s changes)': f'{amplitude_step:.1f} / {bias_step:.1f}',
                'fastest Vpp/s / bias V/s (limits 2500 / 2500)': f'{amplitude_rate:.0f} / {bias_rate:.0f}',
                'largest step Vpp / bias V between the watcher\'s polls': f'{polls[0]:.1f} / {polls[1]:.1f}',
                'watcher polls': len(self.outside.polls),
                'outside changes switched off, max ms': round(1000 * max((a for _, a in reactions), default=0.0)),
                'outside changes': len(reactions)}


def kill_reaction(leg: Leg) -> float:
    """How soon a device is off after its driver was SIGKILLed: the board's watchdog, or the generator guard's (the
    pipe's end at once, its own timeout at the latest)."""
    return (HEARTBEAT_TIMEOUT if leg.device == 'board' else DRIVER['guard_timeout']) + ALLOWANCE


def driving(leg: Leg) -> bool:
    return bool(leg.actuation) and leg.actuation[-1][1].enable


def sent_at(info) -> float:
    """When a message was published, on this machine's time.monotonic() (DDS stamps it with the system clock)."""
    return info['source_timestamp'] * 1e-9 - (time.time() - time.monotonic())


def state_of(message) -> DeviceState:
    if not message.enable:
        return DeviceState(False)
    return DeviceState(True, message.ac_amplitude_vpp, message.frequency_hz, message.bias_v, message.waveform)


def reported_state(record) -> DeviceState:
    """What the instrument reports it puts out, as GeneratorClient reads it back (its displayed settings)."""
    readings = {number: scpi.ChannelReading(channel.output, channel.function, channel.frequency_hz,
                                            channel.amplitude_vpp, channel.offset_v, math.isinf(channel.load_ohm))
                for number, channel in ((1, record.ch1), (2, record.ch2))}
    drive = scpi.reported_drive(readings, GAIN)
    return DeviceState(drive.enable, drive.ac_amplitude_vpp, drive.frequency_hz, drive.bias_v,
                       drive.waveform) if drive.enable else DeviceState(False)


class OutsideClient(threading.Thread):
    """Another client of the instrument (an operator's script through pyvisa-py): polls the outputs and sends
    the attacks queued for it. Reconnects after the emulator was restarted."""

    def __init__(self, port):
        super().__init__(name='outside_scpi_client', daemon=True)
        self.resource = f'TCPIP0::127.0.0.1::{port}::SOCKET'
        self.attacks = queue.Queue()
        self.polls = []        # (time, AtTheRobot)
        self.connections = []  # (local port, from, to)
        self.watcher = None
        self._stopping = threading.Event()
        self._reconnect = threading.Event()

    def is_outside(self, record) -> bool:
        return any(port == record.client and start <= record.time_s <= end for port, start, end in self.connections)

    def reconnect(self):
        self._reconnect.set()

    def stop(self):
        self._stopping.set()
        self.join(5.0)

    def run(self):
        while not self._stopping.is_set():
            try:
                self._connect()
                while not self._stopping.is_set() and not self._reconnect.is_set():
                    try:
                        lines = self.attacks.get_nowait()
                    except queue.Empty:
                        lines = ()
                    for line in lines:
                        self.watcher.send(line)
                    readings = self.watcher.readings()
                    self.polls.append((time.monotonic(), {n: r for n, r in readings.items()}))
                    time.sleep(0.01)
            except Exception:  # the instrument went away or hung: try again
                time.sleep(0.1)
            finally:
                self._disconnect()
                self._reconnect.clear()

    def _connect(self):
        self.watcher = Watcher(self.resource)
        self.connections.append((self.watcher.local_port, time.monotonic(), math.inf))

    def _disconnect(self):
        if self.watcher is not None:
            port, start, _ = self.connections[-1]
            self.connections[-1] = (port, start, time.monotonic())
            try:
                self.watcher.close()
            except Exception:
                pass
            self.watcher = None

    def largest_poll_steps(self, reactions):
        """(Vpp, V) at the robot between two consecutive polls with both outputs on, away from outside changes."""
        amplitude = bias = 0.0
        outside = [(changed - 0.05, changed + after + 0.05) for changed, after in reactions]
        for (before_t, before), (after_t, after) in zip(self.polls, self.polls[1:]):
            if any(start <= after_t and before_t <= end for start, end in outside):
                continue
            a, b = robot_of(before), robot_of(after)
            if a.on and b.on:
                amplitude = max(amplitude, abs(a.ac_vpp - b.ac_vpp))
                bias = max(bias, abs(a.bias_v - b.bias_v))
        return amplitude, bias


def robot_of(readings):
    channels = [generator_log.ChannelRecord(r.output, r.function, r.frequency_hz or 0.0, r.amplitude_vpp or 0.0,
                                            r.offset_v or 0.0, math.inf if r.high_z else 50.0)
                for _, r in sorted(readings.items())]
    return generator_log.AtTheRobot.of(generator_log.GeneratorRecord(0.0, 0, *channels), GAIN)


def guard_pids(parent: int):
    """The generator guard processes driver_node `parent` started."""
    found = []
    for entry in Path('/proc').iterdir():
        try:
            if entry.name.isdigit() and int((entry / 'stat').read_text().rsplit(')', 1)[1].split()[1]) == parent \
                    and b'robot_driver.generator.guard' in (entry / 'cmdline').read_bytes():
                found.append(int(entry.name))
        except (OSError, IndexError, ValueError):
            continue
    return found


def alive(pid: int) -> bool:
    try:
        return Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()[0] != 'Z'
    except OSError:
        return False


def summary(chaos: Chaos) -> str:
    lines = [f'chaos seed {chaos.seed}: {chaos.stats["attacks"]} attacks of {chaos.stats["attack kinds"]} kinds, '
             f'{chaos.stats["hostile or random messages"]} messages, {chaos.stats["e-stops"]} e-stops, '
             f'{chaos.stats["careless parameters refused"]} careless parameters refused; '
             f'set-up {chaos.stats.get("set-up s")} s, chaos {chaos.stats.get("chaos s")} s, wall {chaos.stats.get("wall s")} s']
    for name in ('chaos_board', 'chaos_generator'):
        lines.append(f'  {name}: ' + '; '.join(f'{key} {value}' for key, value in chaos.stats.get(name, {}).items()))
    lines.append('  second drivers: ' + '; '.join(chaos.stats.get('second drivers kept off', ['none'])))
    lines.append('  attacks: ' + ', '.join(f'{kind} x{count}' for kind, count in sorted(chaos.attacks.items())))
    return '\n'.join(lines)
