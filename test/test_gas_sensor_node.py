"""gas_sensor_node as a process over real DDS: sim mode at an odom pose, serial mode on a pty, board mode on adc."""
import math
import os
import signal
import time

import pytest

from conftest import REPO
from robot_driver.gas.line_protocol import format_line

R0 = 450000.0  # the simulated sensor's R0 (config/gas/mics5524.yaml), for the real-mode runs


def collect_gas(ros_node):
    from msg_defs.msg import GasReading

    readings = []
    ros_node.create_subscription(GasReading, 'gas', readings.append, 50)
    return readings


def wait_for_publisher(ros_node, topic, timeout=15.0):
    assert ros_node.spin_until(lambda: ros_node.count_publishers(topic) > 0, timeout), f'no publisher on {topic}'


def test_sim_mode_warms_up_calibrates_then_reads_the_plume_at_the_odom_pose(start_node, ros_node):
    from nav_msgs.msg import Odometry
    from robot_sim.plume import load_world

    node = start_node('gas_sensor_node', '--ros-args', '-p', 'warmup_s:=5.0', '-p', 'calibration_s:=1.0',
                      '-p', 'seed:=0', '-p', 'stale_s:=0.5', '-p', 'world:=gas_leak')  # the closed form: one value
    node.wait_for_output('started')
    readings = collect_gas(ros_node)
    odom_pub = ros_node.create_publisher(Odometry, 'odom', 10)
    spot = (0.10, 0.0)
    odom = Odometry()
    odom.header.frame_id, odom.child_frame_id = 'odom', 'base_link'
    odom.pose.pose.position.x, odom.pose.pose.position.y = spot
    odom_timer = ros_node.create_timer(0.05, lambda: odom_pub.publish(odom))
    wait_for_publisher(ros_node, 'gas')
    assert ros_node.spin_until(lambda: sum(r.status == r.STATUS_OK for r in readings) >= 30, timeout=20)

    statuses = [r.status for r in readings]
    ok = [r for r in readings if r.status == r.STATUS_OK]
    early = [r for r in readings if r.status != r.STATUS_OK]
    assert all(math.isnan(r.concentration_ppm) for r in early)
    assert {readings[0].STATUS_WARMING_UP, readings[0].STATUS_NOT_CALIBRATED} <= set(statuses)
    assert all(r.warmed_up for r in ok)
    assert all(r.gas == 'ethanol' and r.header.frame_id == 'base_link' for r in readings)
    expected = float(load_world(REPO / 'config' / 'worlds' / 'gas_leak.yaml').concentration_ppm(*spot, 0.003))
    ppm = [r.concentration_ppm for r in ok]
    # The first-order sensor (T90 8 s) climbs towards the plume's value and does not overshoot it.
    assert ppm[-1] > ppm[0] and 0.2 * expected < ppm[-1] < 1.02 * expected

    odom_timer.cancel()  # the robot's pose is no longer known
    n = len(readings)
    assert ros_node.spin_until(lambda: any(r.status == r.STATUS_BAD_INPUT for r in readings[n:]), timeout=10)
    assert all(math.isnan(r.concentration_ppm) for r in readings[n:] if r.status != r.STATUS_OK)
    assert node.stop(signal.SIGINT) == 0


@pytest.fixture
def pty_port():
    master, slave = os.openpty()
    yield master, os.ttyname(slave)
    for fd in (master, slave):
        try:
            os.close(fd)
        except OSError:
            pass


def test_serial_mode_flags_garbage_and_rails_and_survives_the_device_going_away(start_node, ros_node, pty_port):
    from diagnostic_msgs.msg import DiagnosticArray

    master, port = pty_port
    node = start_node('gas_sensor_node', '--ros-args', '-p', 'mode:=real', '-p', 'source:=serial', '-p', f'port:={port}',
                      '-p', 'warmup_s:=0.0', '-p', f'r0_ohm:={R0}', '-p', 'reconnect_s:=0.2')
    node.wait_for_output(f'{port} open')
    readings = collect_gas(ros_node)
    diagnostics = []
    ros_node.create_subscription(DiagnosticArray, 'diagnostics', diagnostics.append, 10)
    wait_for_publisher(ros_node, 'gas')

    def send_for(seconds, make_line):
        deadline, seq = time.monotonic() + seconds, 0
        while time.monotonic() < deadline:
            os.write(master, make_line(seq))
            seq += 1
            ros_node.spin_for(0.05)

    def phase(start, status):
        """Readings since start, from the first with status on (one tick may still hold earlier lines)."""
        since = readings[start:]
        first = next((i for i, r in enumerate(since) if r.status == status), None)
        assert first is not None, f'no reading with status {status} in {[r.status for r in since]}'
        return since[first:]

    send_for(1.0, lambda seq: format_line(seq, 1.0))
    ok = [r for r in readings if r.status == r.STATUS_OK]
    assert ok and all(abs(r.sensor_voltage_v - 1.0) < 1e-6 and r.concentration_ppm > 0 for r in ok)

    start = len(readings)
    send_for(1.0, lambda seq: b'$MICS,1,1000.0*00\r\n' if seq % 2 else b'\x00\xffgarbage\n')
    garbage = phase(start, readings[0].STATUS_BAD_INPUT)
    assert {r.status for r in garbage} == {readings[0].STATUS_BAD_INPUT}
    assert all(math.isnan(r.concentration_ppm) for r in garbage)

    start = len(readings)
    send_for(1.0, lambda seq: format_line(seq, 0.0))  # sensor open: Vout at 0 V
    open_sensor = phase(start, readings[0].STATUS_SENSOR_FAULT)
    assert {r.status for r in open_sensor} == {readings[0].STATUS_SENSOR_FAULT}
    assert all(math.isnan(r.concentration_ppm) for r in open_sensor)

    start = len(readings)
    send_for(1.0, lambda seq: format_line(seq, 1.0))
    assert readings[-1].status == readings[-1].STATUS_OK
    assert ros_node.spin_until(lambda: any(
        kv.key == 'bad_lines' and int(kv.value) > 0 for d in diagnostics for s in d.status for kv in s.values), 5)

    os.close(master)  # the device disappears
    node.wait_for_output(r'failed|cannot open', timeout=10)
    time.sleep(0.5)
    assert node.process.poll() is None, 'the node must keep running without its device'
    assert node.stop(signal.SIGTERM) == 0


def test_board_mode_reads_its_adc_channel_from_driver_node_stream(start_node, ros_node):
    from msg_defs.msg import AdcSample

    node = start_node('gas_sensor_node', '--ros-args', '-p', 'mode:=real', '-p', 'source:=board', '-p', 'adc_channel:=2',
                      '-p', 'warmup_s:=0.0', '-p', f'r0_ohm:={R0}')
    node.wait_for_output('started')
    readings = collect_gas(ros_node)
    adc_pub = ros_node.create_publisher(AdcSample, 'adc', 10)
    assert ros_node.spin_until(lambda: adc_pub.get_subscription_count() > 0, 15)

    def publish():
        adc_pub.publish(AdcSample(channel=2, raw=819, voltage_v=1.0))
        adc_pub.publish(AdcSample(channel=0, raw=0, voltage_v=0.0))  # another channel: not the gas sensor

    ros_node.create_timer(0.02, publish)
    assert ros_node.spin_until(lambda: len(readings) >= 10, 15)
    assert all(r.status == r.STATUS_OK and r.sensor_voltage_v == pytest.approx(1.0) for r in readings)
    assert node.stop(signal.SIGINT) == 0


def test_a_window_mixing_rail_samples_is_a_fault_never_ok(start_node, ros_node):
    # Issue 15, finding 7: a -1 V and a 5 V sample in one window averaged to a 2.0 V reading with STATUS_OK.
    from msg_defs.msg import AdcSample

    node = start_node('gas_sensor_node', '--ros-args', '-p', 'mode:=real', '-p', 'source:=board',
                      '-p', 'warmup_s:=0.0', '-p', f'r0_ohm:={R0}')
    node.wait_for_output('started')
    readings = collect_gas(ros_node)
    adc_pub = ros_node.create_publisher(AdcSample, 'adc', 10)
    assert ros_node.spin_until(lambda: adc_pub.get_subscription_count() > 0, 15)
    sent = []

    def publish():  # 50 Hz against the node's 10 Hz: every window holds both rails
        voltage = -1.0 if len(sent) % 2 else 5.0
        sent.append(voltage)
        adc_pub.publish(AdcSample(channel=0, raw=0, voltage_v=voltage))

    ros_node.create_timer(0.02, publish)
    assert ros_node.spin_until(lambda: len(readings) >= 10, 15)
    assert all(r.status == r.STATUS_SENSOR_FAULT and math.isnan(r.concentration_ppm) for r in readings), \
        [(r.status, r.sensor_voltage_v) for r in readings]
    node.wait_for_output('is at a rail', timeout=5)  # (the warning is throttled: the first one may be of one sample)
    assert node.stop(signal.SIGINT) == 0


def test_a_sensor_config_that_is_not_a_sensor_file_is_refused_in_one_clear_line(start_node):
    # Issue 15, finding 7: `sensor_config:=<not a sensor file>` failed with TypeError: string indices must be integers.
    not_a_sensor_file = REPO / 'config' / 'paths' / 'straight.yaml'
    node = start_node('gas_sensor_node', '--ros-args', '-p', f'sensor_config:={not_a_sensor_file}')
    assert node.process.wait(timeout=30) == 1
    output = node.output()
    assert f'{not_a_sensor_file}: not a sensor file' in output and "missing key 'gases'" in output, output
    assert 'Traceback' not in output, output
