"""driver_node on the waveform generator, end to end: real DDS to the node, the node's guard process and pyvisa-py
to scpi_emulator, and a second pyvisa-py client watching the instrument's outputs from outside (issue 11: high
voltage off when the driver dies; issue 15 finding 3: the generator read back, outside changes caught)."""
import signal
import time

from driver_support import Watcher, emulators, free_tcp_port  # noqa: F401  (fixture)
from test_driver_node import ALONE, ERROR, Controller


def start_driver(start_node, port, *extra):
    node = start_node('driver_node', '--ros-args', '-p', 'autostart:=true', *ALONE, '-p', 'mode:=real',
                      '-p', 'device:=generator', '-p', f'port:=TCPIP0::127.0.0.1::{port}::SOCKET',
                      '-p', 'reconnect_backoff_initial:=0.1', '-p', 'reconnect_backoff_max:=0.2', *extra)
    node.wait_for_output('connected: RIGOL TECHNOLOGIES DG1062Z', 20.0)
    return node


def test_sigkill_of_driver_node_switches_both_outputs_off_within_a_second(start_node, ros_node, emulators):
    """On main before the guard, the generator kept 300 Vpp / 100 V on the robot for good after a SIGKILL."""
    port = free_tcp_port()
    emulators('scpi_emulator', '--port', port)
    node = start_driver(start_node, port)
    watcher = Watcher(f'TCPIP0::127.0.0.1::{port}::SOCKET')
    controller = Controller(ros_node)
    controller.command = controller.drive(vpp=300.0, frequency=160.0, bias=100.0)
    controller.spin_until(lambda: controller.reached(300.0, 100.0), 10.0, 'generator drives')
    assert watcher.outputs() == ('ON', 'ON')
    node.process.send_signal(signal.SIGKILL)
    killed = time.monotonic()
    while watcher.outputs() != ('OFF', 'OFF'):
        assert time.monotonic() - killed < 3.0, 'the outputs stayed on after driver_node was killed'
        time.sleep(0.002)
    off_after = time.monotonic() - killed
    node.process.wait()
    watcher.close()
    print(f'\nSIGKILL of driver_node -> both generator outputs off: {1000 * off_after:.0f} ms')
    assert off_after < 1.0


def test_an_outside_change_is_caught_reported_and_needs_a_fresh_command(start_node, ros_node, emulators):
    port = free_tcp_port()
    emulators('scpi_emulator', '--port', port)
    node = start_driver(start_node, port, '-p', 'command_timeout:=3.0')
    watcher = Watcher(f'TCPIP0::127.0.0.1::{port}::SOCKET')
    controller = Controller(ros_node)

    watcher.send(':SOUR1:APPL:SQU 160,5,0,0')  # while the driver is idle: 500 Vpp behind its back
    changed = time.monotonic()
    watcher.send(':OUTP1 ON')
    controller.spin_until(lambda: watcher.outputs() == ('OFF', 'OFF'), 3.0, 'the outside output switched off')
    print(f'\noutside :OUTP1 ON while idle -> off again: {1000 * (time.monotonic() - changed):.0f} ms')
    controller.spin_until(lambda: controller.device_level() == ERROR
                          and 'outside change' in controller.device_status().message, 3.0, 'ERROR diagnosed')
    assert 'CH1 output ON, applied output OFF' in controller.device_status().message
    assert not any(m.enable for _, m in controller.actuation)  # actuation said off all along, as the device

    controller.command = controller.drive(vpp=300.0, frequency=160.0, bias=100.0)
    controller.spin_until(lambda: controller.reached(300.0, 100.0), 10.0, 'generator drives')
    controller.command = None  # the last command stays within command_timeout (3 s) ...
    watcher.send(':SOUR1:APPL:SQU 160,4,0,0')  # ... when someone turns 300 Vpp into 400
    controller.spin_until(lambda: not controller.enabled(), 2.0, 'actuation off after the outside change')
    assert watcher.outputs() == ('OFF', 'OFF')
    controller.ros_node.spin_for(1.0)
    assert watcher.outputs() == ('OFF', 'OFF') and not controller.enabled()  # off until a fresh command
    controller.command = controller.drive(vpp=300.0, frequency=160.0, bias=100.0)
    controller.spin_until(lambda: controller.reached(300.0, 100.0), 10.0, 'a fresh command re-enables')
    assert watcher.session.query(':SOUR1:APPL?').startswith('"SQU,1.600000E+02,3.000000E+00')
    assert node.stop(signal.SIGINT) == 0
    assert watcher.outputs() == ('OFF', 'OFF')
    watcher.close()
