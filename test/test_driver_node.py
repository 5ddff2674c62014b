"""driver_node end to end: real DDS to the node, real pyserial from the node to the emulated devices.

Each test plays the controller (publishes drive_command from a timer) and watches actuation, diagnostics and
adc. Latency and reconnect figures are printed here for the record (bench/driver_timing.py measures them
properly); nothing below asserts on speed beyond generous "eventually" bounds, but for the one safety bound the
lab relies on: high voltage off within 1 s of the driver's (or the whole stack's) death (issue 11).
"""
import math
import os
import signal
import socket
import subprocess
import time
from pathlib import Path

import pytest

from conftest import REPO
from driver_support import emulators, free_tcp_port  # noqa: F401  (fixture)
from robot_driver.board.output_log import largest_rates, read_output_log, violations

ERROR = b'\x02'  # diagnostic_msgs/DiagnosticStatus.ERROR (a byte field)
FAST_RECONNECT = ['-p', 'reconnect_backoff_initial:=0.1', '-p', 'reconnect_backoff_max:=0.2']
AUTOSTART = ['-p', 'autostart:=true']  # configure and activate at start, as the scripts do
# The only driver of its robot in the test: no DDS discovery time to wait out for another (the fleet and
# ownership tests, and the chaos test, keep the default).
ALONE = ['-p', 'discovery_time:=0.0']


class Controller:
    """Publishes drive_command at 20 Hz while `command` is set; records what the driver publishes."""

    def __init__(self, ros_node, namespace='', wait_for_actuation=True):
        from diagnostic_msgs.msg import DiagnosticArray
        from msg_defs.msg import AdcSample, DriveCommand
        from sensor_msgs.msg import BatteryState

        self.ros_node = ros_node
        self.command = None
        self.last_sent = None
        self.actuation, self.diagnostics, self.adc, self.battery = [], [], [], []
        prefix = f'/{namespace}/' if namespace else ''
        self.publisher = ros_node.create_publisher(DriveCommand, prefix + 'drive_command', 10)
        ros_node.create_subscription(DriveCommand, prefix + 'actuation',
                                     lambda m: self.actuation.append((time.monotonic(), m)), 50)
        # /diagnostics is absolute; this driver's statuses are the ones named with its namespace.
        self.status_prefix = prefix or '/'
        ros_node.create_subscription(DiagnosticArray, '/diagnostics', lambda m: self.diagnostics.append(m), 50)
        ros_node.create_subscription(AdcSample, prefix + 'adc', lambda m: self.adc.append(m), 50)
        ros_node.create_subscription(BatteryState, prefix + 'battery', lambda m: self.battery.append(m), 10)
        ros_node.create_timer(0.05, self._publish)
        waited = (lambda: self.publisher.get_subscription_count() > 0 and self.actuation) if wait_for_actuation \
            else (lambda: self.publisher.get_subscription_count() > 0)
        assert ros_node.spin_until(waited, 20.0), 'driver_node never showed up on drive_command / actuation'

    @staticmethod
    def drive(vpp=400.0, frequency=410.0, bias=-50.0, waveform='square', enable=True):
        from msg_defs.msg import DriveCommand

        message = DriveCommand(ac_amplitude_vpp=vpp, frequency_hz=frequency, bias_v=bias, waveform=waveform,
                               enable=enable)
        message.header.frame_id = 'base_link'
        return message

    def _publish(self):
        if self.command is not None:
            self.publisher.publish(self.command)
            self.last_sent = time.monotonic()

    def enabled(self):
        return bool(self.actuation) and self.actuation[-1][1].enable

    def reached(self, vpp, bias):
        """The latest actuation is on, at this amplitude and bias (the slew ramps are over)."""
        last = self.actuation[-1][1] if self.actuation else None
        return bool(last and last.enable and (last.ac_amplitude_vpp, last.bias_v) == (vpp, bias))

    def spin_until(self, predicate, timeout, what):
        assert self.ros_node.spin_until(predicate, timeout), f'{what} within {timeout} s'

    def device_status(self):
        """The latest 'driver_node: device' diagnostic status, or None."""
        for array in reversed(self.diagnostics):
            for status in array.status:
                if status.name == self.status_prefix + 'driver_node: device':
                    return status
        return None

    def device_level(self):
        status = self.device_status()
        return status.level if status else None

    def device_value(self, key):
        status = self.device_status()
        return next((v.value for v in status.values if v.key == key), None) if status else None


def test_sim_mode_gate_watchdog_and_refusals(start_node, ros_node):
    from diagnostic_msgs.msg import DiagnosticStatus

    node = start_node('driver_node', '--ros-args', *AUTOSTART, *ALONE)
    node.wait_for_output('started')
    controller = Controller(ros_node)
    controller.command = controller.drive(vpp=1e6, bias=-1e6)  # clamped to 500 Vpp, -250 V
    controller.spin_until(lambda: controller.reached(500.0, -250.0), 5.0, 'full actuation')
    applied = [m for _, m in controller.actuation if m.enable]
    assert max(m.ac_amplitude_vpp for m in applied) == 500.0 and applied[0].ac_amplitude_vpp < 500.0  # ramped
    assert all(m.header.frame_id == 'base_link' for _, m in controller.actuation)

    controller.command = controller.drive(vpp=math.nan)
    controller.spin_until(lambda: not controller.enabled(), 3.0, 'NaN command refused: output off')
    controller.spin_until(lambda: any(s.level == DiagnosticStatus.WARN and 'refused' in s.message
                                      for a in controller.diagnostics for s in a.status), 3.0, 'refusal diagnosed')
    assert 'refused' in node.output()

    controller.command = controller.drive()
    controller.spin_until(controller.enabled, 3.0, 'output back on')
    controller.command = None
    stopped = controller.last_sent
    controller.spin_until(lambda: not controller.enabled(), 3.0, 'watchdog cut')
    cut = next(t for t, m in controller.actuation if t > stopped and not m.enable)
    print(f'\nwatchdog: last command -> actuation enable=false {1000 * (cut - stopped):.0f} ms '
          f'(command_timeout 500 ms, control period 20 ms)')
    assert node.stop(signal.SIGINT) == 0


def test_board_killed_mid_run_node_survives_reconnects_stays_off(start_node, ros_node, emulators, tmp_path):
    link = tmp_path / 'board'
    board = emulators('board_emulator', '--link', link, '--adc-voltage', '1.2')
    node = start_node('driver_node', '--ros-args', *AUTOSTART, *ALONE, '-p', 'mode:=real', '-p', 'device:=board', '-p', f'port:={link}',
                      '-p', 'command_timeout:=3.0', *FAST_RECONNECT)
    node.wait_for_output('connected: board FP-EMU-0001')
    controller = Controller(ros_node)
    controller.command = controller.drive()
    controller.spin_until(lambda: controller.reached(400.0, -50.0), 5.0, 'board drives')
    controller.spin_until(lambda: controller.adc, 3.0, 'adc samples')
    assert controller.adc[-1].voltage_v == pytest.approx(1.2, abs=0.002) and controller.adc[-1].channel == 0
    controller.spin_until(lambda: controller.battery, 3.0, 'battery state')
    assert 3.3 < controller.battery[-1].voltage <= 4.2

    board.kill()
    controller.spin_until(lambda: not controller.enabled(), 3.0, 'output off after the board vanished')
    controller.spin_until(lambda: controller.device_level() == ERROR, 3.0, 'device ERROR in diagnostics')
    controller.ros_node.spin_for(0.5)  # commands keep coming during the outage
    controller.command = None
    restarted = time.monotonic()
    board = emulators('board_emulator', '--link', link)
    controller.spin_until(lambda: controller.device_value('connects') == '2', 5.0, 'reconnected')
    print(f'\nboard reconnect: emulator back -> driver connected {1000 * (time.monotonic() - restarted):.0f} ms '
          '(backoff 0.1-0.2 s)')
    # The last command is well within command_timeout (3 s), yet the output must stay off: it predates the reconnect.
    controller.ros_node.spin_for(1.5)
    assert not any(m.enable for t, m in controller.actuation if t > restarted)
    assert node.process.poll() is None

    controller.command = controller.drive()
    controller.spin_until(controller.enabled, 3.0, 'a fresh command re-enables')
    assert node.stop(signal.SIGTERM) == 0
    board.stop()
    last_hv_change = [line for line in board.log_text().splitlines() if 'HV o' in line][-1]
    assert 'HV off: faults none' in last_hv_change  # switched off by the host, not by the board's own timeout


def scpi_query(port, command):
    with socket.create_connection(('127.0.0.1', port), timeout=1.0) as connection:
        connection.sendall((command + '\n').encode())
        return connection.makefile().readline().strip()


def test_generator_killed_mid_run_node_survives_reconnects_stays_off(start_node, ros_node, emulators):
    port = free_tcp_port()
    generator = emulators('scpi_emulator', '--port', port)
    node = start_node('driver_node', '--ros-args', *AUTOSTART, *ALONE, '-p', 'mode:=real', '-p', 'device:=generator',
                      '-p', f'port:=socket://127.0.0.1:{port}', *FAST_RECONNECT)
    node.wait_for_output('connected: RIGOL TECHNOLOGIES DG1062Z')
    controller = Controller(ros_node)
    controller.command = controller.drive(vpp=300.0, frequency=160.0, bias=100.0)
    controller.spin_until(lambda: controller.reached(300.0, 100.0), 5.0, 'generator drives')
    assert scpi_query(port, ':OUTP1?') == 'ON'
    assert scpi_query(port, ':SOUR1:APPL?') == '"SQU,1.600000E+02,3.000000E+00,0.000000E+00,0.000000E+00"'

    generator.kill()
    controller.spin_until(lambda: not controller.enabled(), 3.0, 'output off after the generator vanished')
    controller.spin_until(lambda: controller.device_level() == ERROR, 3.0, 'device ERROR in diagnostics')
    controller.command = None
    restarted = time.monotonic()
    generator = emulators('scpi_emulator', '--port', port)
    controller.spin_until(lambda: controller.device_value('connects') == '2', 5.0, 'reconnected')
    print(f'\ngenerator reconnect: emulator back -> driver connected {1000 * (time.monotonic() - restarted):.0f} ms')
    controller.ros_node.spin_for(0.5)
    assert scpi_query(port, ':OUTP1?') == 'OFF' and not controller.enabled()

    controller.command = controller.drive(vpp=300.0, frequency=160.0, bias=100.0)
    controller.spin_until(controller.enabled, 3.0, 'a fresh command re-enables')
    assert scpi_query(port, ':OUTP1?') == 'ON'
    assert node.stop(signal.SIGINT) == 0
    assert scpi_query(port, ':OUTP1?') == 'OFF' and scpi_query(port, ':OUTP2?') == 'OFF'


def test_board_sine_refused_once_no_diagnostics_storm_noisy_line_reported(start_node, ros_node, emulators):
    """The board makes square waves only: a controller asking for a sine at 20 Hz gets the output kept off and
    one clear report, not a refusal and a diagnostic per command. Garbage on the line shows in diagnostics."""
    board = emulators('board_emulator', '--garbage', '0.05', '--seed', '7')
    node = start_node('driver_node', '--ros-args', *AUTOSTART, *ALONE, '-p', 'mode:=real', '-p', 'device:=board',
                      '-p', f'port:={board.url}')
    node.wait_for_output('connected: board FP-EMU-0001')
    controller = Controller(ros_node)
    controller.command = controller.drive(waveform='sine')
    controller.ros_node.spin_for(0.3)  # the first sine goes to the board, which refuses it
    diagnostics_before = len(controller.diagnostics)
    controller.ros_node.spin_for(3.0)  # 60 more sine commands
    assert not any(m.enable for _, m in controller.actuation)
    published = len(controller.diagnostics) - diagnostics_before
    assert published <= 4, f'{published} diagnostics in 3 s of refused commands (period 1 s)'
    # the counts as of the next diagnostics (the last one may be up to a period old)
    controller.spin_until(lambda: len(controller.diagnostics) > diagnostics_before + published, 2.0,
                          'the next diagnostics')
    gate = next(s for s in controller.diagnostics[-1].status if s.name == '/driver_node: safety gate')
    assert gate.message == "refused: waveform='sine': the device makes square only"
    values = {v.key: v.value for v in gate.values}
    # Every command the driver took was refused but those taken before the board's own refusal of the first
    # sine came back: at 20 Hz, at most 1 + 20 * (1 + device_retries 3) * device_timeout 0.1 s = 9 (2 seen).
    # How many this process got out at 20 Hz depends on its load, not on the driver (49 of ~66 once at load 11).
    commands, refused = int(values['commands']), int(values['refused'])
    assert commands >= 30 and commands - refused <= 1 + 20 * (1 + 3) * 0.1, values
    output = node.output()
    assert output.count('cannot make a sine wave') == 1 and output.count('the device makes square only') == 1

    controller.command = controller.drive()
    controller.spin_until(lambda: controller.reached(400.0, -50.0), 5.0, 'a square wave drives')
    controller.spin_until(lambda: (controller.device_value('bad_frames') or 'none') != 'none', 5.0,
                          'bad frames in diagnostics')
    node.wait_for_output('garbage on the serial line', 3.0)
    assert node.stop(signal.SIGINT) == 0


FAILING_DRIVER = '''
import sys
from footpad_robot.node_runner import run_node
from robot_driver.driver_node import DriverNode


class FailingDriverNode(DriverNode):
    """driver_node with one fault injected: its control-period callback raises once the device drives."""

    def publish_actuation(self, drive):
        if drive.enable:
            raise RuntimeError('injected fault: a callback failed with the output on')
        super().publish_actuation(drive)


sys.exit(run_node(FailingDriverNode, sys.argv))
'''


@pytest.mark.parametrize('device', ['board', 'generator'])
def test_exception_in_a_callback_ends_with_the_device_off(ros_node, emulators, tmp_path, device):
    """No outside input makes driver_node raise, so the fault is injected by a subclass; what is tested is the
    real path: run_node catches it, on_shutdown switches the device off, the process exits 1. The fault fires
    only once the device acknowledged an enabled drive, so the output was on."""
    import subprocess
    import sys

    if device == 'board':
        emulator = emulators('board_emulator', '--tcp', '0')
    else:
        emulator = emulators('scpi_emulator', '--port', '0')
    script = tmp_path / 'failing_driver.py'
    script.write_text(FAILING_DRIVER)
    log_path = tmp_path / 'failing_driver.log'
    with open(log_path, 'wb') as log:
        process = subprocess.Popen([sys.executable, str(script), '--ros-args', '-r', '__node:=driver_node',
                                    *AUTOSTART, *ALONE, '-p', 'mode:=real', '-p', f'device:={device}', '-p', f'port:={emulator.url}'],
                                   stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    try:
        controller = Controller(ros_node)
        controller.command = controller.drive(vpp=300.0, frequency=160.0 if device == 'generator' else 410.0)
        assert ros_node.spin_until(lambda: process.poll() is not None, 10.0), 'the injected fault never fired'
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()
    output = log_path.read_text(errors='replace')
    assert process.returncode == 1 and 'injected fault' in output and 'stopped: output off' in output, output
    if device == 'board':
        emulator.stop()
        hv = [line for line in emulator.log_text().splitlines() if 'HV o' in line]
        assert 'HV on' in hv[0] and 'HV off: faults none' in hv[-1]  # off by the host, not by the board's timeout
    else:
        port = int(emulator.url.rsplit(':', 1)[1])
        assert scpi_query(port, ':OUTP1?') == 'OFF' and scpi_query(port, ':OUTP2?') == 'OFF'


class Lifecycle:
    """One driver_node's lifecycle services, called as `ros2 lifecycle get/set` calls them."""

    def __init__(self, ros_node, node='/driver_node'):
        from lifecycle_msgs.srv import ChangeState, GetState

        self.ros_node = ros_node
        self.change = ros_node.create_client(ChangeState, f'{node}/change_state')
        self.get = ros_node.create_client(GetState, f'{node}/get_state')
        assert ros_node.spin_until(lambda: self.change.service_is_ready() and self.get.service_is_ready(), 20.0), \
            f'no lifecycle services on {node}'

    def state(self):
        from lifecycle_msgs.srv import GetState

        return call(self.ros_node, self.get, GetState.Request()).current_state.label

    def set(self, transition):
        from lifecycle_msgs.msg import Transition
        from lifecycle_msgs.srv import ChangeState

        return call(self.ros_node, self.change, ChangeState.Request(transition=Transition(label=transition))).success


def call(ros_node, client, request, attempts=1):
    """The service's answer. attempts > 1, for a service that may be called twice (an e-stop): the request is
    sent again after 10 / attempts s without an answer, since service_is_ready says only that this client
    sees the server: a request sent before the server's side of discovery has matched this client is lost
    (/robot2/estop never answered once in a CI run, with the service ready)."""
    assert ros_node.spin_until(client.service_is_ready, 10.0), f'no service {client.srv_name}'
    for _ in range(attempts):
        future = client.call_async(request)
        if ros_node.spin_until(future.done, 10.0 / attempts):
            return future.result()
        client.remove_pending_request(future)
    raise AssertionError(f'{client.srv_name} did not answer ({attempts} request(s) in 10 s)')


def steps(actuation, slew_per_period=50.0):
    """Where consecutive actuation messages step faster than one driver's slew (2500 V/s at 50 Hz: 50 V a
    message), or switch on above that: what two drivers interleaving on one topic would show."""
    found = []
    for (_, before), (at, after) in zip(actuation, actuation[1:]):
        if not after.enable:
            continue
        start_vpp, start_bias = (before.ac_amplitude_vpp, before.bias_v) if before.enable else (0.0, 0.0)
        if (abs(after.ac_amplitude_vpp - start_vpp) > slew_per_period + 1e-3
                or abs(after.bias_v - start_bias) > slew_per_period + 1e-3):
            found.append(f'{at:.3f}: {start_vpp:.0f} Vpp/{start_bias:.0f} V -> {after.ac_amplitude_vpp:.0f} Vpp/'
                         f'{after.bias_v:.0f} V')
    return found


def stamped(controller):
    """(header stamp [s, system clock], message) of each actuation received, in the driver's own order."""
    return sorted(((m.header.stamp.sec + 1e-9 * m.header.stamp.nanosec, m) for _, m in controller.actuation),
                  key=lambda pair: pair[0])


def first_off(controller, since):
    """The stamp of the driver's first actuation with enable=false stamped after since [s, system clock]."""
    return next(stamp for stamp, m in stamped(controller) if stamp > since and not m.enable)


def test_fleet_lifecycle_estop_and_a_second_driver_standing_by(start_node, ros_node):
    """Two robots' drivers brought up with the lifecycle services: high voltage only while active. One e-stop
    stops both at once and only a reset clears it. A second driver for robot1 stands by: robot1's first driver
    keeps control, and robot1's actuation never steps, also when one of the two stops."""
    from rclpy.qos import DurabilityPolicy, QoSProfile
    from std_msgs.msg import Bool
    from std_srvs.srv import Trigger

    robots = ('robot1', 'robot2')
    nodes = {ns: start_node('driver_node', '--ros-args', '-r', f'__ns:=/{ns}') for ns in robots}
    controllers = {ns: Controller(ros_node, ns, wait_for_actuation=False) for ns in robots}
    lifecycles = {ns: Lifecycle(ros_node, f'/{ns}/driver_node') for ns in robots}
    for controller in controllers.values():
        controller.command = controller.drive()
    assert [lifecycle.state() for lifecycle in lifecycles.values()] == ['unconfigured'] * 2
    for lifecycle in lifecycles.values():
        assert lifecycle.set('configure') and lifecycle.state() == 'inactive'
    ros_node.spin_for(0.5)
    assert not any(controller.actuation for controller in controllers.values())  # not active: silent, HV off
    for lifecycle in lifecycles.values():
        assert lifecycle.set('activate') and lifecycle.state() == 'active'
    for ns, controller in controllers.items():
        controller.spin_until(lambda c=controller: c.reached(400.0, -50.0), 10.0, f'{ns} drives once active')

    robot2 = controllers['robot2']
    assert lifecycles['robot2'].set('deactivate') and lifecycles['robot2'].state() == 'inactive'
    robot2.spin_until(lambda: not robot2.enabled(), 2.0, 'deactivate: off at once')
    heard = len(robot2.actuation)
    ros_node.spin_for(0.5)
    assert len(robot2.actuation) == heard and controllers['robot1'].reached(400.0, -50.0)  # silent; robot1 drives
    assert lifecycles['robot2'].set('activate')
    robot2.spin_until(lambda: robot2.reached(400.0, -50.0), 5.0, 'robot2 active again')

    intruder = start_node('driver_node', '--ros-args', '-r', '__ns:=/robot1', *AUTOSTART)
    intruder.wait_for_output(r'standby: .* publish on /robot1/actuation|refused to activate', 20.0)
    ros_node.spin_for(0.3)
    assert intruder.stop(signal.SIGINT) == 0
    ros_node.spin_for(0.3)
    assert controllers['robot1'].reached(400.0, -50.0), 'the first driver kept robot1'

    estop = ros_node.create_publisher(Bool, '/estop', 10)  # an operator's `ros2 topic pub`: default, volatile QoS
    assert ros_node.spin_until(lambda: estop.get_subscription_count() >= 2, 10.0)  # the drivers' volatile readers
    sent = time.time()  # the drivers stamp actuation with the same (system) clock
    estop.publish(Bool(data=True))
    for ns, controller in controllers.items():
        controller.spin_until(lambda c=controller: not c.enabled(), 2.0, f'{ns} off after the e-stop')
        print(f'\ne-stop on /estop -> {ns} actuation stamped off after {1000 * (first_off(controller, sent) - sent):.1f}'
              ' ms (control period 20 ms)')
    ros_node.spin_for(0.5)  # commands keep coming: the e-stop holds
    latched = []
    ros_node.create_subscription(Bool, '/estop', latched.append,
                                 QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL))
    assert ros_node.spin_until(lambda: latched and latched[-1].data, 5.0), 'the e-stop is latched for late joiners'
    reset = time.time()
    assert call(ros_node, ros_node.create_client(Trigger, '/robot2/estop_reset'), Trigger.Request()).success
    for ns, controller in controllers.items():
        controller.spin_until(lambda c=controller: c.reached(400.0, -50.0), 5.0, f'{ns} drives after the reset')
        # From the driver's first off after the e-stop, nothing it published was on until the reset.
        assert not any(m.enable for stamp, m in stamped(controller) if first_off(controller, sent) <= stamp < reset)

    stopped = time.time()
    answer = call(ros_node, ros_node.create_client(Trigger, '/robot1/estop'), Trigger.Request())
    assert answer.success and 'e-stop engaged' in answer.message
    for controller in controllers.values():
        controller.spin_until(lambda c=controller: not c.enabled(), 2.0, 'one robot\'s estop service stops all')
    assert lifecycles['robot1'].set('shutdown') and lifecycles['robot1'].state() == 'finalized'
    ros_node.spin_for(0.3)
    assert not any(m.enable for stamp, m in stamped(controllers['robot1']) if stamp >= first_off(controllers['robot1'],
                                                                                               stopped))
    assert steps(controllers['robot1'].actuation) == []
    for node in nodes.values():
        assert node.stop(signal.SIGINT) == 0
    assert 'E-STOP engaged by /estop (data: true)' in nodes['robot2'].output()


def board_driver(start_node, board, *args):
    return start_node('driver_node', '--ros-args', *AUTOSTART, '-p', 'mode:=real', '-p', 'device:=board',
                      '-p', f'port:={board.url}', *FAST_RECONNECT, *args)


def test_board_never_steps_under_reply_loss(start_node, ros_node, emulators, tmp_path):
    """Issue 15, finding 1: with half the board's replies garbled the link retries and sends only the latest
    output, so the gate's ramp does not reach the board step by step. The board ramps by itself: its log of
    applied outputs has no step faster than its slew limits."""
    log = tmp_path / 'output.csv'
    board = emulators('board_emulator', '--tcp', '0', '--garbage', '0.5', '--seed', '2', '--output-log', log)
    node = board_driver(start_node, board, *ALONE)
    controller = Controller(ros_node)
    for _ in range(3):
        controller.command = controller.drive(vpp=400.0, bias=100.0)
        ros_node.spin_for(1.2)
        controller.command = controller.drive(enable=False)
        ros_node.spin_for(0.3)
    assert node.stop(signal.SIGINT) == 0
    board.stop()
    records = read_output_log(log)
    amplitude_rate, pad_rate = largest_rates(records)
    print(f'\n--garbage 0.5 --seed 2: {len(records)} applied outputs, top {max(r.ac_amplitude_vpp for r in records):.0f}'
          f' Vpp, fastest {amplitude_rate:.0f} Vpp/s and {pad_rate:.0f} V/s per pad (limits 2500, 1250)')
    assert violations(records) == []
    assert max(r.ac_amplitude_vpp for r in records) == 400.0 and max(r.left_pad_v for r in records) == 50.0


def test_actuation_is_what_the_board_puts_out_as_its_battery_dies(start_node, ros_node, emulators):
    """Issue 12: in real mode `actuation` is the board's report, so a simulator driven by it (hardware in the
    loop) sees the output sag and die with the battery. --time-scale 1000: the 19 minutes in about 1.2 s."""
    board = emulators('board_emulator', '--tcp', '0', '--time-scale', '1000')
    node = board_driver(start_node, board, '-p', 'status_period:=0.1', *ALONE)
    controller = Controller(ros_node)
    controller.command = controller.drive(vpp=500.0, bias=0.0)
    controller.spin_until(lambda: controller.reached(500.0, 0.0), 10.0, 'the board at 500 Vpp')
    controller.spin_until(lambda: controller.enabled() and controller.actuation[-1][1].ac_amplitude_vpp < 50.0, 10.0,
                          'the output collapsing with the battery')
    on = [m.ac_amplitude_vpp for _, m in controller.actuation if m.enable]
    assert any(50.0 < vpp < 450.0 for vpp in on[on.index(500.0):])  # it sagged through, it did not just drop
    controller.spin_until(lambda: controller.battery and controller.battery[-1].voltage < 3.3, 5.0, 'battery low')
    battery = controller.battery[-1]
    assert math.isnan(battery.charge) and math.isnan(battery.capacity) and math.isnan(battery.percentage)
    assert battery.design_capacity == pytest.approx(0.040)
    assert node.stop(signal.SIGINT) == 0


def test_one_driver_per_board_and_the_board_watchdog_when_the_driver_is_killed(start_node, ros_node, emulators,
                                                                             tmp_path):
    """Issue 15, finding 2 at the device: a second driver (another namespace, so the ROS graph sees no clash) on
    the same board is refused by the board's session rule; the first keeps driving. A third on the same robot
    started with discovery_time 0 ends kept off: refused at activation when discovery was quick (as usual here),
    or, when its discovery missed the first, in standby because the board is another's (the chaos test, seed 7;
    that path's decision is tested in test_driver_gate, its order of events cannot be forced here). Issue 11:
    SIGKILL of the first: the board switches itself off (its 0.5 s watchdog); the second then connects, and
    stays off."""
    log = tmp_path / 'output.csv'
    board = emulators('board_emulator', '--tcp', '0', '--output-log', log)
    first = board_driver(start_node, board, '-r', '__ns:=/robot_a')
    controller = Controller(ros_node, 'robot_a')
    controller.command = controller.drive()
    controller.spin_until(lambda: controller.reached(400.0, -50.0), 10.0, 'the first driver drives')
    second = board_driver(start_node, board, '-r', '__ns:=/robot_b')
    second.wait_for_output('another host session drives it', 20.0)
    late = board_driver(start_node, board, '-r', '__ns:=/robot_a', *ALONE)
    late.wait_for_output(r'(refused to activate|standby: )', 20.0)
    assert late.stop(signal.SIGINT) == 0
    ros_node.spin_for(0.5)
    assert controller.reached(400.0, -50.0), 'the first driver kept the board'
    killed = time.monotonic()
    os.killpg(first.process.pid, signal.SIGKILL)
    first.process.wait()
    second.wait_for_output('connected: board FP-EMU-0001', 10.0)
    ros_node.spin_for(0.5)
    assert second.stop(signal.SIGINT) == 0
    board.stop()
    records = read_output_log(log)
    off = next(r for r in records if r.time_s > killed and not r.enable)
    print(f'\nSIGKILL of driver_node -> board HV off: {1000 * (off.time_s - killed):.0f} ms (board watchdog 500 ms)')
    assert off.time_s - killed < 1.0
    assert 'HV off: faults host timeout' in board.log_text()  # the board's own watchdog did it
    assert not any(r.enable for r in records if r.time_s > off.time_s)  # the second driver had no command
    assert violations(records) == []


def node_processes(script_pid):
    """The pids of the nodes a script started (its children), read from /proc."""
    pids = []
    for entry in Path('/proc').iterdir():
        try:
            if entry.name.isdigit() and int((entry / 'stat').read_text().rsplit(')', 1)[1].split()[1]) == script_pid:
                if b'sleep' not in (entry / 'cmdline').read_bytes():
                    pids.append(int(entry.name))
        except (OSError, IndexError, ValueError):
            continue
    return pids


def running(pid):
    try:
        return Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()[0] != 'Z'
    except OSError:
        return False


def test_run_real_killed_by_sigkill_leaves_no_node_and_no_high_voltage(ros_node, emulators, tmp_path):
    """Issue 11: SIGKILL of scripts/run_real.sh, which no trap sees. Its nodes get SIGTERM from the kernel
    (parent-death signal): the driver switches the board off itself, and no node outlives the script. (Before,
    the nodes ran on orphaned, the driver still taking drive_command.)"""
    log = tmp_path / 'output.csv'
    board = emulators('board_emulator', '--tcp', '0', '--output-log', log)
    with open(tmp_path / 'script.err', 'w') as stderr:
        script = subprocess.Popen([str(REPO / 'scripts' / 'run_real.sh'), '--device', 'board', '--port', board.url,
                                   '--logs', str(tmp_path / 'logs')], stdout=subprocess.DEVNULL, stderr=stderr,
                                  start_new_session=True)
    nodes = []
    try:
        from geometry_msgs.msg import Twist

        driver_log = tmp_path / 'logs' / 'driver_node.log'
        deadline = time.monotonic() + 90.0  # the script first checks the venv: slow on a loaded machine
        while not (driver_log.is_file() and 'active' in driver_log.read_text(errors='replace')):
            assert script.poll() is None and time.monotonic() < deadline, (tmp_path / 'script.err').read_text()
            time.sleep(0.2)
        controller = Controller(ros_node)  # here only to watch actuation: the stack's controller_node drives
        cmd_vel = ros_node.create_publisher(Twist, 'cmd_vel', 10)
        forward = Twist()
        forward.linear.x = 0.05
        ros_node.create_timer(0.05, lambda: cmd_vel.publish(forward))
        controller.spin_until(lambda: controller.enabled() and controller.actuation[-1][1].ac_amplitude_vpp > 200.0,
                              30.0, 'run_real.sh drives the board from cmd_vel')
        nodes = node_processes(script.pid)
        assert len(nodes) == 3, nodes  # driver, controller, gas sensor
        killed = time.monotonic()
        script.kill()
        script.wait()
        deadline = time.monotonic() + 10.0
        while any(running(pid) for pid in nodes) and time.monotonic() < deadline:
            ros_node.spin_for(0.05)  # the commands keep coming
        assert not [pid for pid in nodes if running(pid)], 'nodes outlived run_real.sh'
    finally:
        if script.poll() is None:
            nodes = nodes or node_processes(script.pid)
            os.killpg(script.pid, signal.SIGKILL)
            script.wait()
        for pid in nodes:
            if running(pid):
                os.killpg(pid, signal.SIGKILL)
    board.stop()
    records = read_output_log(log)
    off = next(r for r in records if r.time_s > killed and not r.enable)
    print(f'\nSIGKILL of run_real.sh -> board HV off: {1000 * (off.time_s - killed):.0f} ms (by the driver)')
    assert off.time_s - killed < 1.0
    assert 'HV off: faults none' in board.log_text()  # switched off by the host, before the board's own timeout
