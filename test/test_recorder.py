"""The MCAP recorder: what it writes reads back with mcap_ros2's reader, messages decoded, per topic."""
import time

from mcap_ros2.reader import read_ros2_messages

from footpad_robot.msg_definitions import field_types, schema_text


def test_schema_lists_each_dependency_once_after_the_top_level_text():
    schema = schema_text('nav_msgs/msg/Odometry')
    headers = [line for line in schema.splitlines() if line.startswith('MSG: ')]
    assert headers[0] == 'MSG: std_msgs/Header'
    assert len(headers) == len(set(headers))
    assert 'MSG: builtin_interfaces/Time' in headers and 'MSG: geometry_msgs/Quaternion' in headers


def test_field_types_skip_primitives_constants_arrays_and_bounds():
    text = 'uint8 A=1\nstring<=8 name\nfloat64[36] covariance\nHeader header\ngeometry_msgs/Point[] points # x\n'
    assert field_types(text, 'std_msgs') == ['std_msgs/Header', 'geometry_msgs/Point']


def test_recorder_writes_an_mcap_that_reads_back(start_node, ros_node, tmp_path):
    from msg_defs.msg import DriveCommand
    from nav_msgs.msg import Odometry

    output = tmp_path / 'run.mcap'
    recorder = start_node('recorder', '--ros-args', '-p', f'output:={output}', '-p', 'topics:=[odom, drive_command]',
                          '-p', 'scan_period:=0.1')
    recorder.wait_for_output('started')
    odom = ros_node.create_publisher(Odometry, 'odom', 10)
    drive = ros_node.create_publisher(DriveCommand, 'drive_command', 10)
    assert ros_node.spin_until(lambda: odom.get_subscription_count() and drive.get_subscription_count(), 20.0)
    for k in range(20):
        message = Odometry()
        message.header.frame_id = 'odom'
        message.pose.pose.position.x = 0.001 * k
        odom.publish(message)
        drive.publish(DriveCommand(ac_amplitude_vpp=400.0, frequency_hz=160.0, waveform='square', enable=True))
        ros_node.spin_for(0.02)
    time.sleep(0.3)
    assert recorder.stop() == 0, recorder.output()

    by_topic = {}
    for record in read_ros2_messages(str(output)):
        by_topic.setdefault(record.channel.topic, []).append(record.ros_msg)
    assert len(by_topic['/odom']) == 20 and len(by_topic['/drive_command']) == 20
    assert by_topic['/odom'][-1].pose.pose.position.x == 0.019
    assert by_topic['/drive_command'][0].ac_amplitude_vpp == 400.0


def test_a_volatile_publisher_after_a_latched_one_is_recorded_too(start_node, ros_node, tmp_path):
    from nav_msgs.msg import Path
    from rclpy.qos import DurabilityPolicy, QoSProfile

    output = tmp_path / 'paths.mcap'
    recorder = start_node('recorder', '--ros-args', '-p', f'output:={output}', '-p', 'topics:=[path]',
                          '-p', 'scan_period:=0.1')
    recorder.wait_for_output('started')
    latched = ros_node.create_publisher(Path, 'path', QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL))
    first = Path()
    first.header.frame_id = 'latched'
    latched.publish(first)  # before the recorder subscribes: it gets it from the latch
    recorder.wait_for_output('recording /path')
    volatile = ros_node.create_publisher(Path, 'path', 10)
    recorder.wait_for_output('subscribed again')
    assert ros_node.spin_until(lambda: volatile.get_subscription_count() > 0, 10.0)
    second = Path()
    second.header.frame_id = 'volatile'
    volatile.publish(second)
    ros_node.spin_for(0.5)
    assert recorder.stop() == 0, recorder.output()
    frames = [record.ros_msg.header.frame_id for record in read_ros2_messages(str(output))]
    assert 'latched' in frames and 'volatile' in frames, frames
