"""The recorder writes rosbag2 bags: rosbags (an independent reader) reads every message back, with the QoS
the publishers offered; the MCAP inside follows rosbag2_storage_mcap's conventions and decodes with mcap_ros2."""
import time
from types import SimpleNamespace

import pytest
import yaml
from mcap.reader import make_reader
from mcap_ros2.reader import read_ros2_messages
from rosbags.interfaces import QosDurability, QosReliability
from rosbags.rosbag2 import Reader
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from footpad_robot.msg_definitions import field_types, schema_text
from footpad_robot.rosbag2_bag import BagWriter, qos_dict, storage_files
from footpad_robot.topic_watch import message_class


def test_schema_lists_each_dependency_once_after_the_top_level_text():
    schema = schema_text('nav_msgs/msg/Odometry')
    headers = [line for line in schema.splitlines() if line.startswith('MSG: ')]
    assert headers[0] == 'MSG: std_msgs/Header'
    assert len(headers) == len(set(headers))
    assert 'MSG: builtin_interfaces/Time' in headers and 'MSG: geometry_msgs/Quaternion' in headers


def test_field_types_skip_primitives_constants_arrays_and_bounds():
    text = 'uint8 A=1\nstring<=8 name\nfloat64[36] covariance\nHeader header\ngeometry_msgs/Point[] points # x\n'
    assert field_types(text, 'std_msgs') == ['std_msgs/Header', 'geometry_msgs/Point']


def test_an_actions_feedback_topic_has_a_schema_that_decodes_it():
    """The feedback topic (/follow_path/_action/feedback) carries FollowPath_FeedbackMessage, a type rosidl
    generates from the .action file: its schema is built from that file, and rosbags decodes with it."""
    from msg_defs.action import FollowPath
    from rclpy.serialization import serialize_message

    type_name = 'msg_defs/action/FollowPath_FeedbackMessage'
    schema = schema_text(type_name)
    assert schema.startswith('unique_identifier_msgs/UUID goal_id\nmsg_defs/action/FollowPath_Feedback feedback\n')
    assert 'MSG: msg_defs/action/FollowPath_Feedback\n' in schema and 'MSG: unique_identifier_msgs/UUID\n' in schema
    message = FollowPath.Impl.FeedbackMessage()
    message.goal_id.uuid = list(range(16))
    message.feedback.fraction_complete, message.feedback.distance_remaining_m = 0.25, 0.15
    typestore = get_typestore(Stores.ROS2_JAZZY)
    typestore.register(get_types_from_msg(schema, type_name))
    decoded = typestore.deserialize_cdr(serialize_message(message), type_name)
    assert list(decoded.goal_id.uuid) == list(range(16))
    assert (decoded.feedback.fraction_complete, decoded.feedback.distance_remaining_m) == (0.25, 0.15)
    assert 'float64 rms_cross_track_error_m' in schema_text('msg_defs/action/FollowPath_Result')
    assert message_class(type_name) is FollowPath.Impl.FeedbackMessage
    assert message_class('msg_defs/action/FollowPath_Goal') is FollowPath.Goal
    with pytest.raises(ValueError):
        schema_text('msg_defs/action/FollowPath_Response')


def read_bag(folder):
    """{topic: [decoded message]} and {topic: connection} of a bag, read with rosbags; every type's definition
    comes from the bag itself (the project's own msg_defs types too)."""
    typestore = get_typestore(Stores.ROS2_JAZZY)
    messages, connections = {}, {}
    with Reader(folder) as reader:
        for connection in reader.connections:
            typestore.register(get_types_from_msg(connection.msgdef.data, connection.msgtype))
            connections[connection.topic] = connection
        for connection, _, data in reader.messages():
            messages.setdefault(connection.topic, []).append(typestore.deserialize_cdr(data, connection.msgtype))
    return messages, connections


def qos(reliability='RELIABLE', durability='VOLATILE', depth=10):
    """A stand-in with rclpy QoSProfile's attributes (the bag writer needs no rclpy)."""
    def policy(name):
        return SimpleNamespace(name=name)
    infinite = SimpleNamespace(nanoseconds=9223372036854775807)
    return SimpleNamespace(history=policy('KEEP_LAST'), depth=depth, reliability=policy(reliability),
                           durability=policy(durability), deadline=infinite, lifespan=infinite,
                           liveliness=policy('AUTOMATIC'), liveliness_lease_duration=infinite,
                           avoid_ros_namespace_conventions=False)


def test_a_bag_follows_rosbag2s_jazzy_format(tmp_path):
    from rclpy.serialization import serialize_message
    from std_msgs.msg import String

    folder = tmp_path / 'run'
    bag = BagWriter(folder)
    bag.add_topic('/chatter', 'std_msgs/msg/String', schema_text('std_msgs/msg/String'),
                  [qos_dict(qos(durability='TRANSIENT_LOCAL', depth=1))], 'RIHS01_' + 'ab' * 32)
    for k in range(5):
        bag.write('/chatter', serialize_message(String(data=f'hello {k}')), 1_000_000_000 + k, 999_999_000 + k)
    bag.close()
    bag.close()  # again: nothing more

    metadata = yaml.safe_load((folder / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    assert metadata['version'] == 9 and metadata['storage_identifier'] == 'mcap'
    assert metadata['relative_file_paths'] == ['run_0.mcap'] and metadata['message_count'] == 5
    assert metadata['starting_time'] == {'nanoseconds_since_epoch': 1_000_000_000}
    assert metadata['duration'] == {'nanoseconds': 4}
    topic = metadata['topics_with_message_count'][0]
    assert topic['message_count'] == 5
    assert topic['topic_metadata']['offered_qos_profiles'][0]['durability'] == 'transient_local'
    assert topic['topic_metadata']['offered_qos_profiles'][0]['deadline'] == {'sec': 9223372036, 'nsec': 854775807}

    with open(folder / 'run_0.mcap', 'rb') as handle:
        reader = make_reader(handle)
        header = reader.get_header()
        summary = reader.get_summary()
        records = list(reader.iter_metadata())
        times = [(m.log_time, m.publish_time) for _, _, m in reader.iter_messages()]
    assert header.profile == 'ros2'
    channel = next(iter(summary.channels.values()))
    assert channel.message_encoding == 'cdr' and summary.schemas[channel.schema_id].encoding == 'ros2msg'
    assert yaml.safe_load(channel.metadata['offered_qos_profiles']) == topic['topic_metadata']['offered_qos_profiles']
    assert channel.metadata['topic_type_hash'].startswith('RIHS01_')
    assert [r.name for r in records] == ['rosbag2']
    assert yaml.safe_load(records[0].metadata['serialized_metadata']) == metadata
    assert times[0] == (1_000_000_000, 999_999_000)

    messages, connections = read_bag(folder)
    assert [m.data for m in messages['/chatter']] == [f'hello {k}' for k in range(5)]
    offered = connections['/chatter'].ext.offered_qos_profiles[0]
    assert offered.durability == QosDurability.TRANSIENT_LOCAL and offered.depth == 1
    assert storage_files(folder) == [folder / 'run_0.mcap']


def test_a_bag_is_never_written_over(tmp_path):
    (tmp_path / 'old').mkdir()
    with pytest.raises(FileExistsError):
        BagWriter(tmp_path / 'old')


def test_recorder_writes_a_bag_that_rosbags_reads_back(start_node, ros_node, tmp_path):
    from msg_defs.action import FollowPath
    from msg_defs.msg import DriveCommand
    from nav_msgs.msg import Odometry
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

    output = tmp_path / 'run'
    feedback_topic = '/follow_path/_action/feedback'  # an action's feedback, as path_follower's action server sends it
    recorder = start_node('recorder', '--ros-args', '-p', f'output:={output}', '-p', 'scan_period:=0.1',
                          '-p', f'topics:=[odom, drive_command, {feedback_topic}]')
    recorder.wait_for_output('started')
    ros_node.create_subscription(DriveCommand, 'drive_command', lambda _: None, 10)
    ros_node.spin_for(0.5)  # a topic with a subscriber only: offers nothing yet, so it waits for its publisher
    odom = ros_node.create_publisher(Odometry, 'odom', QoSProfile(depth=10, reliability=ReliabilityPolicy.BEST_EFFORT))
    drive = ros_node.create_publisher(DriveCommand, 'drive_command',
                                      QoSProfile(depth=5, durability=DurabilityPolicy.TRANSIENT_LOCAL))
    feedback = ros_node.create_publisher(FollowPath.Impl.FeedbackMessage, feedback_topic, 10)
    assert ros_node.spin_until(lambda: odom.get_subscription_count() and drive.get_subscription_count()
                               and feedback.get_subscription_count(), 20.0)
    for k in range(20):
        progress = FollowPath.Impl.FeedbackMessage()
        progress.feedback.fraction_complete = k / 20
        feedback.publish(progress)
        message = Odometry()
        message.header.frame_id = 'odom'
        message.pose.pose.position.x = 0.001 * k
        odom.publish(message)
        drive.publish(DriveCommand(ac_amplitude_vpp=400.0, frequency_hz=160.0, waveform='square', enable=True))
        ros_node.spin_for(0.02)
    time.sleep(0.3)
    assert recorder.stop() == 0, recorder.output()

    messages, connections = read_bag(output)
    assert {topic: len(decoded) for topic, decoded in messages.items()} == \
        {'/odom': 20, '/drive_command': 20, feedback_topic: 20}  # every message published
    metadata = yaml.safe_load((output / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    assert {t['topic_metadata']['name']: t['message_count'] for t in metadata['topics_with_message_count']} == \
        {'/odom': 20, '/drive_command': 20, feedback_topic: 20} and metadata['message_count'] == 60
    assert [m.feedback.fraction_complete for m in messages[feedback_topic]] == [k / 20 for k in range(20)]
    assert [m.pose.pose.position.x for m in messages['/odom']] == [0.001 * k for k in range(20)]
    assert messages['/drive_command'][0].ac_amplitude_vpp == 400.0
    assert messages['/drive_command'][0].waveform == 'square'
    odom_qos, = connections['/odom'].ext.offered_qos_profiles
    drive_qos, = connections['/drive_command'].ext.offered_qos_profiles
    assert odom_qos.reliability == QosReliability.BEST_EFFORT
    assert drive_qos.reliability == QosReliability.RELIABLE and drive_qos.durability == QosDurability.TRANSIENT_LOCAL
    assert connections['/odom'].digest.startswith('RIHS01_')  # the type hash the publisher announced
    # The MCAP inside is an ordinary ROS 2 MCAP too (Foxglove, mcap_ros2).
    decoded = [record.ros_msg for record in read_ros2_messages(str(storage_files(output)[0]), topics=['/odom'])]
    assert decoded[-1].pose.pose.position.x == 0.019


def test_a_volatile_publisher_after_a_latched_one_is_recorded_too(start_node, ros_node, tmp_path):
    from nav_msgs.msg import Path
    from rclpy.qos import DurabilityPolicy, QoSProfile

    output = tmp_path / 'paths'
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
    messages, _ = read_bag(output)
    frames = [message.header.frame_id for message in messages['/path']]
    assert 'latched' in frames and 'volatile' in frames, frames
