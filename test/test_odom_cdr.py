"""footpad_robot.odom_cdr against rclpy's own serialization: the same bytes (rclpy's padding is whatever its
buffer held, so padding is compared as ours, zero), the same messages back, and garbage refused cleanly."""
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from footpad_robot.odom_cdr import OdometryBatch, read_planar_odometry
from footpad_robot.odometry import planar_covariance

FRAME = st.text('abcxyz_/0123456789', max_size=13)  # every length mod 8, so every padding
FINITE = st.floats(allow_nan=False, allow_infinity=False)
POSE = st.tuples(FINITE, FINITE, st.floats(-1e6, 1e6))
TWIST = st.tuples(FINITE, FINITE, FINITE)
SEC = st.integers(-2 ** 31, 2 ** 31 - 1)
NANOSEC = st.integers(0, 999_999_999)
POSE_COVARIANCE = planar_covariance(1e-6, 2e-6, 1e-4, 3e-7)
TWIST_COVARIANCE = planar_covariance(4e-6, 5e-6, 6e-4)


def _align(position, size):
    return position + (-position % size)


def _padding_after_strings(position, strings, data):
    """Positions (in the payload) of the padding around a run of CDR strings starting at `position`, and the
    8-aligned position after them."""
    padding = []
    for text in strings:
        padding += range(position, _align(position, 4))
        position = _align(position, 4) + 4 + len(text.encode()) + 1
    padding += range(position, _align(position, 8))
    return padding, _align(position, 8)


def _equal_but_padding(ours: bytes, theirs: bytes, padding):
    assert len(ours) == len(theirs)
    theirs = bytearray(theirs)
    for position in padding:
        assert ours[4 + position] == 0
        theirs[4 + position] = 0
    assert ours == bytes(theirs)


def _messages(frames, stamp, poses, twists):
    from builtin_interfaces.msg import Time

    from footpad_robot.odometry import odometry_message

    return [odometry_message(Time(sec=stamp[0], nanosec=stamp[1]), pose, twist, POSE_COVARIANCE, TWIST_COVARIANCE,
                             odom, base) for (odom, base), pose, twist in zip(frames, poses, twists)]


@settings(max_examples=30, deadline=None)
@given(st.lists(st.tuples(FRAME, FRAME, POSE, TWIST), min_size=1, max_size=5), SEC, NANOSEC)
def test_a_batch_is_what_rclpy_serializes_for_the_same_odometry_and_tf(robots, sec, nanosec):
    from nav_msgs.msg import Odometry
    from rclpy.serialization import deserialize_message, serialize_message
    from tf2_msgs.msg import TFMessage

    from footpad_robot.frames import transform_from_odometry

    frames = [(odom, base) for odom, base, _, _ in robots]
    poses, twists = [pose for _, _, pose, _ in robots], [twist for _, _, _, twist in robots]
    batch = OdometryBatch(frames, POSE_COVARIANCE, TWIST_COVARIANCE)
    batch.encode(0, 0, np.ones((len(robots), 3)), np.ones((len(robots), 3)))  # a tick before: nothing of it stays
    encoded = batch.encode(sec, nanosec, poses, twists)
    expected = _messages(frames, (sec, nanosec), poses, twists)
    for ours, message, (odom, base) in zip(encoded, expected, frames):
        _equal_but_padding(ours, serialize_message(message), _padding_after_strings(8, [odom, base], ours)[0])
        assert deserialize_message(ours, Odometry) == message
    tf = TFMessage(transforms=[transform_from_odometry(message) for message in expected])
    padding, position = [], 4
    for odom, base in frames:
        padding += range(position, _align(position, 4))
        more, position = _padding_after_strings(_align(position, 4) + 8, [odom, base], None)
        padding += more
        position += 7 * 8
    _equal_but_padding(batch.tf(), serialize_message(tf), padding)
    assert deserialize_message(batch.tf(), TFMessage) == tf


def test_a_batch_refuses_what_it_cannot_frame():
    with pytest.raises(ValueError, match='NUL'):
        OdometryBatch([('od\0om', 'base_link')], POSE_COVARIANCE, TWIST_COVARIANCE)
    batch = OdometryBatch([('odom', 'base_link')] * 2, POSE_COVARIANCE, TWIST_COVARIANCE)
    with pytest.raises(ValueError, match=r'\(2, 3\)'):
        batch.encode(0, 0, np.zeros((3, 3)), np.zeros((3, 3)))


def _same(a, b):
    return a == b or (math.isnan(a) and math.isnan(b))


ANY = st.floats()


@settings(max_examples=30, deadline=None)
@given(FRAME, FRAME, st.tuples(ANY, ANY), st.tuples(ANY, ANY, ANY))
def test_the_reader_gives_any_odometrys_frame_position_and_twist(frame_id, child_frame_id, position, twist):
    from nav_msgs.msg import Odometry
    from rclpy.serialization import serialize_message

    message = Odometry()
    message.header.frame_id, message.child_frame_id = frame_id, child_frame_id
    message.pose.pose.position.x, message.pose.pose.position.y = position
    message.pose.pose.position.z = message.pose.pose.orientation.z = 7.0  # neither read nor mistaken for them
    message.twist.twist.linear.x, message.twist.twist.linear.y, message.twist.twist.angular.z = twist
    message.twist.twist.linear.z = message.twist.twist.angular.x = 9.0
    message.pose.covariance = message.twist.covariance = np.full(36, 8.0)
    read = read_planar_odometry(serialize_message(message))
    assert read.frame_id == frame_id
    assert all(_same(a, b) for a, b in zip(read[1:], (*position, *twist)))


@settings(max_examples=150, deadline=None)
@given(st.binary(max_size=800) | st.builds(lambda head, tail: b'\x00\x01\x00\x00' + head + tail,
                                           st.binary(max_size=40), st.binary(max_size=760)))
def test_the_reader_refuses_garbage_with_a_value_error(raw):
    try:
        read_planar_odometry(raw)
    except ValueError:
        pass


def test_the_reader_refuses_a_cut_message_and_big_endian_cdr():
    from nav_msgs.msg import Odometry
    from rclpy.serialization import serialize_message

    raw = serialize_message(Odometry())
    for cut in (0, 3, 8, 15, 16, len(raw) - 1):
        with pytest.raises(ValueError, match='not'):
            read_planar_odometry(raw[:cut])
    with pytest.raises(ValueError, match='little-endian'):
        read_planar_odometry(b'\x00\x00' + raw[2:])
