"""Issue 15's chaos test: a seeded, time-boxed attack on the real driver stack over DDS with the invariants
checked at the devices (test/driver_chaos.py; bench/chaos.py runs the same code longer), and a focused test for
each defect it found (each fails on the code before its fix):
- the generator got the gate's ramp bunched into one step after the instrument was slow to answer (the link
  sent only the latest target): the device link now limits each change by the time since the previous one;
- the board kept high voltage on while its replies were lost: a heartbeat of a drive that had expired was
  resent for 0.4 s, and a board given up as lost was not told off (it heard, and stayed on until its own
  0.5 s watchdog): the client gives up on a request that would keep the output on once off is wanted
  (Superseded), and says off as it lets go;
- a driver joining the fleet during an e-stop, discovering an operator's latched `data: false` of an earlier
  reset after the e-stop, reset the e-stop of the whole fleet: e-stop news older than what a driver acted on is
  ignored;
- the board's output-log check saw a ramp step and a frequency change stamped alike as an infinitely fast step.
"""
import math
import os
import queue
import signal
import subprocess
import sys
import threading
import time
from dataclasses import replace

import pytest

from chaos_invariants import (OFF_COMMAND, ON, REFUSED, DeviceState, Timeline, off_due, on_while_due_off,
                              report_lags, watchdog_offs)
from driver_support import emulators  # noqa: F401  (fixture)
from robot_driver.board.output_log import OutputRecord, violations as board_violations
from robot_driver.generator import output_log as generator_log
from robot_driver.hv.safety_gate import Drive, GateLimits

CHAOS_SEED = int(os.environ.get('FOOTPAD_CHAOS_SEED', '15'))
CHAOS_SECONDS = 18.0  # the suite's run: set-up, wind-down and checks add about 10 s on a quiet machine
LIMITS = GateLimits()


def test_chaos(tmp_path):
    """The attacks of issue 15 and more, against two robots (board, generator) at once; every invariant must hold
    at both devices. Prints what it ran and the largest steps it saw (also for the issue's note)."""
    from driver_chaos import Chaos, summary

    chaos = Chaos(CHAOS_SEED, CHAOS_SECONDS, tmp_path)
    chaos.run()
    print('\n' + summary(chaos))
    assert not chaos.failures, '\n'.join(chaos.failures[:30])
    episodes = {kind for kind in chaos.attacks if ': ' in kind and kind.split(': ')[0].startswith('chaos_')}
    assert {f'{robot}: {episode}' for robot in ('chaos_board', 'chaos_generator')
            for episode in ('second driver', 'driver killed')} <= episodes, episodes
    assert chaos.stats['attacks'] > 100


# --- the checks themselves --------------------------------------------------------------------------------------

def board_row(time_s, vpp, frequency=410.0, pad=0.0, enable=True):
    return OutputRecord(time_s, enable, vpp, frequency, pad, -pad, vpp, 4.2)


def test_board_log_rows_of_one_instant_are_one_change():
    """board_emulator writes a row when a request changes the frequency and another when its ramp moves in the
    same pass, both with the same stamp: one ramp step, not an infinitely fast one. A real jump stays a jump,
    and switching off and on again within one stamp must still start from 0 V."""
    ramp = [board_row(0.0, 0.0), board_row(0.002, 5.0), board_row(0.004, 5.0, frequency=160.0),
            board_row(0.004, 10.0, frequency=160.0)]
    assert board_violations(ramp) == []
    assert board_violations(ramp + [board_row(0.006, 100.0, frequency=160.0)]) != []
    restart = [board_row(0.0, 0.0), board_row(0.2, 500.0), board_row(0.2, 0.0, enable=False), board_row(0.2, 0.0),
               board_row(0.202, 5.0)]
    assert board_violations(restart) == []
    assert board_violations(restart[:3] + [board_row(0.2, 50.0)]) != []


def generator_row(time_s, vpp=0.0, bias=0.0, on=True, client=1, load=math.inf, function='SQU'):
    ch1 = generator_log.ChannelRecord(on, function, 160.0, vpp / 100.0, 0.0, load)
    ch2 = generator_log.ChannelRecord(on, 'DC', 1000.0, 5.0, bias / 100.0, math.inf)
    return generator_log.GeneratorRecord(time_s, client, ch1, ch2)


def test_generator_log_invariants_at_the_robot():
    ramp = [generator_row(0.0, on=False), generator_row(0.01, 50.0, -50.0), generator_row(0.03, 100.0, -100.0),
            generator_row(0.05, 150.0, -100.0), generator_row(0.06, 0.0, 0.0, on=False)]
    assert generator_log.violations(ramp, 100.0, LIMITS) == []
    assert generator_log.largest_steps(ramp, 100.0, LIMITS)[:2] == (50.0, 50.0)
    bunched = ramp[:3] + [generator_row(0.04, 150.0, -100.0)]  # 50 V 10 ms after the last change: 5000 V/s
    assert 'ac_vpp stepped 100.000 -> 150.000' in generator_log.violations(bunched, 100.0, LIMITS)[0]
    assert generator_log.violations([generator_row(0.0, 60.0)], 100.0, LIMITS) != []  # on above one step
    assert 'above 500' in ' '.join(generator_log.violations([generator_row(0.0, 300.0, load=50.0)], 100.0,
                                                             GateLimits(amplitude_slew_vpp_per_s=1e6)))
    outside = ramp[:2] + [generator_row(0.02, 1000.0, client=7), generator_row(0.03, 0.0, on=False)]
    assert generator_log.violations(outside, 100.0, LIMITS, lambda record: record.client == 7) == []
    assert generator_log.outside_reactions(outside, lambda record: record.client == 7) == [
        (0.02, pytest.approx(0.01))]
    # the chaos run's case: an outside client set the bias to 200 V; the driver, not knowing yet, switched CH1 off
    # (its row carries the outside bias), then CH2: not its step
    bias_set = generator_row(0.02, 50.0, 200.0, client=7)
    carried = replace(bias_set, time_s=0.022, client=1, ch1=replace(bias_set.ch1, output=False))
    assert generator_log.violations(ramp[:2] + [bias_set, carried, generator_row(0.023, on=False)], 100.0, LIMITS,
                                    lambda record: record.client == 7) == []
    # ... but once both are off the driver answers for its rows again
    assert generator_log.violations(outside + [generator_row(0.04, 60.0)], 100.0, LIMITS,
                                    lambda record: record.client == 7) != []
    # an outside client set 3.2 Vpp between the driver's read-back and its :OUTP ON (seen at load 40): the
    # switch-on with it is the outside's, 5 ms with an output on
    raced = [generator_row(0.0, on=False), generator_row(0.10, 50.0, -50.0, on=False),
             generator_row(0.11, 320.0, -50.0, on=False, client=7), generator_row(0.12, 320.0, -50.0),
             generator_row(0.125, 320.0, -50.0, on=False)]
    assert generator_log.violations(raced, 100.0, LIMITS) != []
    assert generator_log.violations(raced, 100.0, LIMITS, lambda record: record.client == 7) == []
    assert generator_log.outside_reactions(raced, lambda record: record.client == 7) == [
        (0.12, pytest.approx(0.005))]
    # an outside change the driver's next ramp step wrote over: 15 ms, the driver answers for that step again
    overwritten = ramp[:3] + [generator_row(0.035, 1000.0, -100.0, client=7), generator_row(0.05, 150.0, -100.0)]
    assert generator_log.violations(overwritten, 100.0, LIMITS, lambda record: record.client == 7) == []
    assert generator_log.outside_reactions(overwritten, lambda record: record.client == 7) == [
        (0.035, pytest.approx(0.015))]
    assert generator_log.violations(overwritten + [generator_row(0.06, 300.0, -100.0)], 100.0, LIMITS,
                                    lambda record: record.client == 7) != []
    # the outside switched CH1 on before the driver did (so the driver never wrote it): the driver's rows stay
    # the outside's until it switches CH1 off, CH2 still on at its own 60 V: where it takes over, not a step
    first_on = replace(generator_row(0.0, 500.0, on=False, client=7), ch1=replace(
        generator_row(0.0, 500.0, client=7).ch1, output=True))
    held = [generator_row(0.0, on=False), first_on, generator_row(0.01, 50.0, -50.0),
            generator_row(0.03, 100.0, -60.0)]
    held.append(replace(held[-1], time_s=0.04, ch1=replace(held[-1].ch1, output=False)))
    assert generator_log.violations(held, 100.0, LIMITS, lambda record: record.client == 7) == []
    assert generator_log.violations(held + [generator_row(0.05, 100.0, 100.0)], 100.0, LIMITS,
                                    lambda record: record.client == 7) != []  # ... and answers from then on


def test_off_due_blackouts_and_reports():
    commands = [(t, t, kind) for t, kind in ((0.0, ON), (0.1, ON), (1.0, OFF_COMMAND), (1.05, REFUSED), (2.0, ON))]
    due = off_due(commands, command_timeout=0.5, period=0.02, allowance=0.05)
    assert [(round(start, 3), round(end, 3)) for start, end, *_ in due] == [
        (0.67, 1.95), (1.07, 1.95), (1.12, 1.95), (2.57, math.inf)]
    # seen at load 30: an off 6 ms after an enabled command of the other publisher reached the driver first
    raced = [(0.0, 0.0, ON), (0.006, 0.006, OFF_COMMAND), (0.3, 0.3, OFF_COMMAND)]
    assert [round(start, 3) for start, *_ in off_due(raced, 0.5, 0.02, 0.05)] == [0.076, 0.37]
    assert [round(start, 3) for start, *_ in off_due(raced, 0.5, 0.02, 0.05, reorder=0.05)] == [0.37]
    assert [round(start, 3) for start, *_ in off_due(raced[:2], 0.5, 0.02, 0.05, reorder=0.05)] == [0.57]
    # seen at load 15: the controller frozen, its last enabled command (sent at 0.0) reached the driver (and the
    # run) 0.3 s late: the watchdog counts from then
    late = [(0.0, 0.3, ON), (2.0, 2.0, ON)]
    assert [round(start, 3) for start, *_ in off_due(late, 0.5, 0.02, 0.05)] == [0.87, 2.57]
    timeline = Timeline()
    for at, state in ((0.0, DeviceState(True, 100.0, 410.0)), (0.6, DeviceState(False)),
                      (1.5, DeviceState(True, 50.0, 410.0)), (1.6, DeviceState(False))):
        timeline.add(at, state)
    assert watchdog_offs(timeline, due, 0.5) == [pytest.approx(0.5)]
    assert len(on_while_due_off(timeline, due)) == 3
    assert on_while_due_off(timeline, due, blackouts=[(1.4, 1.58)], allowance=0.05) == []
    reports = [(0.3, DeviceState(True, 100.0, 410.0)), (0.59, DeviceState(False)), (1.2, DeviceState(True, 1.0))]
    mismatches, lags = report_lags(timeline, reports, window=0.2, off_lead=0.02)
    assert len(mismatches) == 1 and '1.200: actuation on 1.000 Vpp' in mismatches[0] and lags == [0.0, 0.0]
    frozen = [(0.3, DeviceState(False))]  # the device on but not heard from: the driver gave it up
    assert len(report_lags(timeline, frozen, window=0.2)[0]) == 1
    assert report_lags(timeline, frozen, window=0.2, blackouts=[(0.1, 0.4)]) == ([], [])


# --- the defects the chaos found ------------------------------------------------------------------------------

def gate_ramp(link, epoch, until, vpp=(0.0, 500.0), bias=(0.0, 250.0)):
    """Feed the link a ramp as driver_node's gate makes it, one step every 20 ms at the gate's slew rates, until
    the device reports the target (or `until`)."""
    from robot_driver.hv.safety_gate import SafetyGate

    gate = SafetyGate(LIMITS)
    gate.command(Drive(vpp[1], 160.0, bias[1], 'square', True), time.monotonic())
    while time.monotonic() < until and link.applied.ac_amplitude_vpp < vpp[1]:
        now = time.monotonic()
        gate.command(Drive(vpp[1], 160.0, bias[1], 'square', True), now)
        link.set_target(gate.step(now), epoch, now + 0.5)
        time.sleep(0.02)


def test_a_slow_instrument_gets_the_ramp_as_a_ramp(emulators, tmp_path):
    """Frozen for 60 ms mid-ramp (SIGSTOP: its read-back waits), the generator used to get the gate's next three
    steps in one change, 150 V at once. The device link limits every change by the time since the previous one
    was done: at the instrument no change is faster than the slew limits, and the ramp still gets to the top."""
    from robot_driver.generator.client import GeneratorClient
    from robot_driver.hv.device_link import DeviceLink

    log = tmp_path / 'generator.csv'
    emulator = emulators('scpi_emulator', '--port', '0', '--output-log', log)
    link = DeviceLink(GeneratorClient(emulator.url, amplifier_gain=100.0), heartbeat_period_s=0.1,
                      backoff_initial_s=0.1, backoff_max_s=0.2, slew=LIMITS)
    link.start()
    try:
        event = link.events.get(timeout=10.0)
        assert event.kind == 'connected', event
        def freeze():
            time.sleep(0.1)  # mid-ramp
            emulator.process.send_signal(signal.SIGSTOP)
            time.sleep(0.06)
            emulator.process.send_signal(signal.SIGCONT)

        freezer = threading.Thread(target=freeze)
        freezer.start()
        gate_ramp(link, event.epoch, time.monotonic() + 3.0, vpp=(0.0, 500.0), bias=(0.0, 200.0))
        freezer.join()
    finally:
        link.stop()
    records = generator_log.read_output_log(log)
    steps = generator_log.largest_steps(records, 100.0, LIMITS)
    print(f'\nfrozen 60 ms mid-ramp: largest change {steps[0]:.1f} Vpp / {steps[1]:.1f} V, fastest '
          f'{steps[2]:.0f} Vpp/s / {steps[3]:.0f} V/s (limits 2500)')
    assert max(generator_log.AtTheRobot.of(r, 100.0).ac_vpp for r in records) == pytest.approx(500.0)  # it ramped
    assert generator_log.violations(records, 100.0, LIMITS) == []


@pytest.mark.parametrize('expires_after', [0.15, 0.35, math.inf],
                         ids=['commands stopped', 'commands stopped late', 'still driving'])
def test_a_board_whose_replies_are_lost_goes_off_when_due(emulators, tmp_path, expires_after):
    """board_emulator --mute-after: the board still hears and acts, nothing it sends arrives. Commands stopped
    (the target expires into the silence): the board used to get the expired drive's heartbeat resent for 0.4 s,
    be given up without an off and stay on until its own 0.5 s watchdog: 0.9 s late. Now it is off one read slice
    after the expiry. Still driving: given up after 4 unanswered tries, it is told off as it is let go (it used
    to stay on for its watchdog's 0.5 s more). Either way the board counts as lost (and `actuation` stops saying
    what it last said) 4 reply timeouts after the first unanswered request: the off that supersedes a heartbeat
    used to get 4 tries of its own (lost 0.35 + 0.4 s into the silence, found by the chaos test, seed 5)."""
    from robot_driver.board.client import BoardClient
    from robot_driver.board.output_log import read_output_log
    from robot_driver.hv.device_link import DeviceLink

    log = tmp_path / 'board.csv'
    emulator = emulators('board_emulator', '--tcp', '0', '--output-log', log, '--mute-after', '1.2',
                         '--mute-for', '3.0')
    started = read_output_log(log)[0].time_s
    muted = started + 1.2
    link = DeviceLink(BoardClient(emulator.url, reply_timeout_s=0.1, retries=3), heartbeat_period_s=0.1,
                      backoff_initial_s=5.0, backoff_max_s=5.0, slew=LIMITS)
    link.start()
    lost = math.inf
    try:
        event = link.events.get(timeout=5.0)
        assert event.kind == 'connected', event
        expiry = muted + expires_after
        assert time.monotonic() < muted - 0.3, 'the emulator started too long ago'
        link.set_target(Drive(400.0, 410.0, 0.0, 'square', True), event.epoch, expiry)
        while time.monotonic() < muted + 0.9:
            try:
                if link.events.get(timeout=0.005).kind == 'lost':
                    lost = min(lost, time.monotonic())
            except queue.Empty:
                pass
    finally:
        link.stop()
    records = read_output_log(log)
    assert any(r.enable and r.ac_amplitude_vpp == 400.0 and r.time_s < muted for r in records)  # it drove
    # off from then on (earlier than the silence too: a host loaded enough to miss 4 replies in a row lets the
    # board go, with an off, before it: -72 ms once at load 11)
    last_on = max(i for i, r in enumerate(records) if r.enable)
    off = records[last_on + 1].time_s if last_on + 1 < len(records) else math.inf
    # the first unanswered request goes out within a heartbeat of the silence; then 4 reply timeouts
    lost_due = muted + 0.1 + 4 * 0.1 + 0.05
    # a read slice and the emulator's own loop after the expiry; or the board let go when lost
    due = min(expiry, lost_due - 0.05) + 0.05
    print(f'\nreplies lost from {muted:.3f}: board off {1000 * (off - muted):.0f} ms later (due by '
          f'{1000 * (due - muted):.0f} ms), counted lost {1000 * (lost - muted):.0f} ms later (due by '
          f'{1000 * (lost_due - muted):.0f} ms)')
    assert off <= due
    assert lost <= lost_due


OPERATOR = '''
import time, rclpy
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import Bool
rclpy.init()
node = rclpy.create_node('operator')
estop = node.create_publisher(Bool, '/estop', QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                                                         durability=DurabilityPolicy.TRANSIENT_LOCAL))
while estop.get_subscription_count() < 1:  # the test's reader
    rclpy.spin_once(node, timeout_sec=0.05)
for data in (True, False):
    estop.publish(Bool(data=data))
    time.sleep(0.2)
while True:
    rclpy.spin_once(node, timeout_sec=0.05)
'''


def test_a_driver_joining_during_an_estop_does_not_reset_it(start_node, ros_node):
    """An operator e-stopped and reset by the latched /estop topic; later the e-stop is engaged again (here: the
    new driver's estop service). A driver that discovers the operator's publisher only after that (here: the
    operator's process frozen while the driver starts) gets the operator's last sample, the old `data: false`: it
    used to reset the e-stop and publish the reset to the whole fleet. Only news newer than the e-stop counts."""
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from std_msgs.msg import Bool
    from std_srvs.srv import Trigger
    from test_driver_node import AUTOSTART, call

    heard = []  # what the fleet hears on /estop
    ros_node.create_subscription(Bool, '/estop', lambda message: heard.append(message.data), QoSProfile(
        depth=10, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL))
    operator = subprocess.Popen([sys.executable, '-c', OPERATOR], start_new_session=True)
    try:
        assert ros_node.spin_until(lambda: heard == [True, False], 20.0), heard
        operator.send_signal(signal.SIGSTOP)
        joiner = start_node('driver_node', '--ros-args', '-r', '__ns:=/robot2', *AUTOSTART)
        joiner.wait_for_output('active', 20.0)
        assert call(ros_node, ros_node.create_client(Trigger, '/robot2/estop'), Trigger.Request(), attempts=5).success
        assert ros_node.spin_until(lambda: heard[-1:] == [True], 5.0), 'the driver tells the fleet'
        operator.send_signal(signal.SIGCONT)  # now the joiner discovers it, and its history
        ros_node.spin_for(2.5)
    finally:
        operator.kill()
        operator.wait()
    assert 'e-stop reset' not in joiner.output().split('E-STOP engaged')[1]
    assert heard[2:] == [True] * len(heard[2:]), heard
