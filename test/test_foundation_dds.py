"""Our interfaces cross a process boundary over real DDS, and every DDS socket stays on 127.0.0.1."""
import subprocess
import sys
import textwrap

import pytest

from dds_support import udp_sockets_of

PUBLISHER = textwrap.dedent('''
    import time, rclpy
    from msg_defs.msg import DriveCommand, GasReading
    rclpy.init()
    node = rclpy.create_node('foundation_publisher')
    drive = node.create_publisher(DriveCommand, 'drive_command', 10)
    gas = node.create_publisher(GasReading, 'gas', 10)
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline:
        command = DriveCommand(ac_amplitude_vpp=500.0, frequency_hz=160.0, bias_v=-150.0,
                               waveform=DriveCommand.WAVEFORM_SQUARE, enable=True)
        command.header.frame_id = 'base_link'
        drive.publish(command)
        gas.publish(GasReading(gas='ethanol', sensor_voltage_v=1.25, rs_r0=0.4, concentration_ppm=12.5,
                               warmed_up=True, status=GasReading.STATUS_OK))
        time.sleep(0.05)
    rclpy.shutdown()
''')


@pytest.fixture
def publisher_process():
    process = subprocess.Popen([sys.executable, '-c', PUBLISHER])
    yield process
    process.kill()
    process.wait()


def test_drive_command_and_gas_reading_cross_processes(ros_node, publisher_process):
    from msg_defs.msg import DriveCommand, GasReading

    received = {}
    ros_node.create_subscription(DriveCommand, 'drive_command', lambda m: received.setdefault('drive', m), 10)
    ros_node.create_subscription(GasReading, 'gas', lambda m: received.setdefault('gas', m), 10)

    assert ros_node.spin_until(lambda: len(received) == 2, timeout=20.0), received
    drive, gas = received['drive'], received['gas']
    assert (drive.ac_amplitude_vpp, drive.frequency_hz, drive.bias_v) == (500.0, 160.0, -150.0)
    assert drive.waveform == 'square' and drive.enable and drive.header.frame_id == 'base_link'
    assert gas.gas == 'ethanol' and gas.concentration_ppm == 12.5 and gas.status == GasReading.STATUS_OK
    sockets = udp_sockets_of(publisher_process.pid)
    assert sockets, 'the publisher holds no UDP socket?'
    assert all(address.startswith('127.0.0.1:') for address in sockets), sockets

