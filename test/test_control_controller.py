"""controller_node over real DDS: cmd_vel to drive_command, the timeout, bad input, stamped input, reloads."""
import math
import time

import pytest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import Twist, TwistStamped

from msg_defs.msg import DriveCommand
from test_control_lookup import synthetic_table


class Recorder:
    """Keeps (receive time, message) of a topic."""

    def __init__(self, node, msg_type, topic):
        self.messages = []
        node.create_subscription(msg_type, topic, lambda m: self.messages.append((time.monotonic(), m)), 50)

    def since(self, t0):
        return [m for t, m in self.messages if t >= t0]


def twist(v, omega):
    message = Twist()
    message.linear.x, message.angular.z = v, omega
    return message


def drive_for(ros_node, publisher, message, seconds):
    """Publish message at 20 Hz for seconds while spinning."""
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        publisher.publish(message)
        ros_node.spin_for(0.05)


@pytest.fixture
def controller(start_node, ros_node):
    node = start_node('controller_node')
    node.wait_for_output('started', timeout=30)
    drives = Recorder(ros_node, DriveCommand, 'drive_command')
    diagnostics = Recorder(ros_node, DiagnosticArray, 'diagnostics')
    publisher = ros_node.create_publisher(Twist, 'cmd_vel', 10)
    assert ros_node.spin_until(lambda: publisher.get_subscription_count() > 0 and drives.messages, timeout=20)
    return node, publisher, drives, diagnostics


def test_cmd_vel_drives_then_times_out_to_enable_false(ros_node, controller):
    node, publisher, drives, _ = controller
    assert not drives.messages[-1][1].enable, 'before any cmd_vel the robot is stopped'
    start = time.monotonic()
    drive_for(ros_node, publisher, twist(0.06, 2.0), 1.0)
    last_cmd = time.monotonic()
    driving = [m for m in drives.since(start + 0.3) if m.enable]
    assert len(driving) > 20, 'drive_command keeps coming at rate while cmd_vel is fresh'
    command = driving[-1]
    assert command.bias_v < 0, 'angular.z > 0 is a left turn: negative bias'
    assert 0 < command.ac_amplitude_vpp <= 500 and command.frequency_hz == 160.0
    assert command.waveform == DriveCommand.WAVEFORM_SQUARE and command.header.frame_id == 'base_link'
    ros_node.spin_for(1.5)
    after = [(t, m) for t, m in drives.messages if t > last_cmd]
    first_off = next(t for t, m in after if not m.enable)
    assert 0.3 < first_off - last_cmd < 1.2, 'cmd_timeout is 0.5 s'
    assert not any(m.enable for t, m in after if t > first_off), 'stays stopped'
    assert any(not m.enable for t, m in after if t > last_cmd + 1.2), 'keeps publishing enable=false'


def test_nan_is_refused_reported_and_stops(ros_node, controller):
    node, publisher, drives, diagnostics = controller
    drive_for(ros_node, publisher, twist(0.05, 0.0), 0.6)
    assert drives.messages[-1][1].enable
    start = time.monotonic()
    drive_for(ros_node, publisher, twist(math.nan, 0.0), 0.6)
    assert drives.since(start + 0.3) and not any(m.enable for m in drives.since(start + 0.3))
    assert ros_node.spin_until(lambda: any(
        s.level == DiagnosticStatus.WARN and 'non-finite' in s.message
        for array in diagnostics.since(start) for s in array.status), timeout=3)
    node.wait_for_output('refused non-finite cmd_vel', timeout=2)
    drive_for(ros_node, publisher, twist(0.05, math.inf), 0.3)
    assert not drives.messages[-1][1].enable
    start = time.monotonic()
    drive_for(ros_node, publisher, twist(0.05, 0.0), 0.6)
    assert drives.since(start + 0.3)[-1].enable, 'a good command drives again'


def test_envelope_saturation_and_pure_rotation_are_reported(ros_node, controller):
    node, publisher, drives, diagnostics = controller
    start = time.monotonic()
    drive_for(ros_node, publisher, twist(0.05, 50.0), 0.5)  # R = 1 mm
    assert drives.messages[-1][1].enable
    node.wait_for_output('tighter than the minimum', timeout=2)
    drive_for(ros_node, publisher, twist(0.0, 1.0), 0.5)
    assert not drives.messages[-1][1].enable
    node.wait_for_output('pure rotation is impossible', timeout=2)
    assert any('saturated_count' in [v.key for v in s.values]
               for array in diagnostics.since(start) for s in array.status)


def test_stamped_cmd_vel(start_node, ros_node):
    node = start_node('controller_node', '--ros-args', '-p', 'stamped:=true')
    node.wait_for_output('started', timeout=30)
    drives = Recorder(ros_node, DriveCommand, 'drive_command')
    publisher = ros_node.create_publisher(TwistStamped, 'cmd_vel', 10)
    assert ros_node.spin_until(lambda: publisher.get_subscription_count() > 0, timeout=20)
    message = TwistStamped()
    message.header.frame_id = 'base_link'
    message.twist = twist(0.05, -1.0)
    drive_for(ros_node, publisher, message, 0.8)
    assert drives.messages and drives.messages[-1][1].enable and drives.messages[-1][1].bias_v > 0


def test_calibration_file_is_reloaded_when_the_parameter_changes(ros_node, controller, tmp_path):
    from rcl_interfaces.srv import SetParameters
    from rclpy.parameter import Parameter

    node, publisher, drives, _ = controller
    client = ros_node.create_client(SetParameters, 'controller_node/set_parameters')
    assert client.wait_for_service(timeout_sec=10)

    def set_file(path):
        future = client.call_async(SetParameters.Request(parameters=[
            Parameter('calibration_file', Parameter.Type.STRING, str(path)).to_parameter_msg()]))
        assert ros_node.spin_until(future.done, timeout=10)
        return future.result().results[0]

    refused = set_file(tmp_path / 'missing.yaml')
    assert not refused.successful and 'missing.yaml' in refused.reason
    drive_for(ros_node, publisher, twist(0.05, 0.0), 0.5)
    before = drives.messages[-1][1].ac_amplitude_vpp
    table = tmp_path / 'synthetic.yaml'
    synthetic_table().save(table)
    assert set_file(table).successful
    node.wait_for_output('calibration loaded: synthetic.yaml', timeout=5)
    drive_for(ros_node, publisher, twist(0.05, 0.0), 0.5)
    after = drives.messages[-1][1]
    assert after.enable and after.ac_amplitude_vpp != pytest.approx(before, abs=1.0)
    # The synthetic robot: speed = 0.1 m/s * Vpp / 500 straight ahead, so 0.05 m/s takes 250 Vpp.
    assert after.ac_amplitude_vpp == pytest.approx(250.0, abs=5.0)
