"""The robot's odom and its odom -> base_link transforms as the CDR bytes DDS carries, without rclpy.

A simulated fleet publishes 100 odom messages a second per robot and every robot's nodes read them; building
and decoding rclpy message objects for each was most of what a fleet cost at rest (issue 16: per message,
rclpy's conversion from and to Python objects, with a numpy array per covariance, far outweighs the CDR). So:

* OdometryBatch writes many robots' nav_msgs/Odometry and the tf2_msgs/TFMessage of their transforms at once:
  the fixed parts (frame ids, covariances, zeros) are laid out once, and each tick writes only the stamp and
  the planar pose and twist into that layout with numpy. rclpy publishers accept the bytes as they are. The
  bytes are those rclpy's serialize_message gives for footpad_robot.odometry.odometry_message and
  footpad_robot.frames.transform_from_odometry of the same values (test_odom_cdr).
* read_planar_odometry takes from one serialized Odometry (a raw subscription's bytes) what a consumer of
  planar odom uses: its frame, the position and the body-frame twist, without building the message.

The format is ROS 2's as rmw_fastrtps writes it on this (little-endian) machine: XCDR1 (plain CDR), a 4-byte
encapsulation header (0x0001: little-endian) and the payload, whose alignment counts from the payload's
start: strings are a uint32 length (with the terminating NUL) and the bytes, doubles are 8-aligned. The
padding is zero here (rclpy leaves it as it finds it). Big-endian CDR is refused by the reader, not read.
"""
import math
import struct
from typing import NamedTuple

import numpy as np

CDR_LE = b'\x00\x01\x00\x00'
ENCAPSULATION_SIZE = 4
# Odometry after its two frame ids, in doubles: pose.pose (position xyz, orientation xyzw), pose.covariance,
# twist.twist (linear xyz, angular xyz), twist.covariance.
POSE_DOUBLES, COVARIANCE_DOUBLES, TWIST_DOUBLES = 7, 36, 6
ODOMETRY_DOUBLES = POSE_DOUBLES + COVARIANCE_DOUBLES + TWIST_DOUBLES + COVARIANCE_DOUBLES
TWIST_AT = POSE_DOUBLES + COVARIANCE_DOUBLES  # the first twist double, counted from the first pose double


class PayloadWriter:
    """A CDR payload being laid out; each writer returns the payload offset of what it wrote."""

    def __init__(self):
        self.data = bytearray()

    def align(self, size: int):
        self.data += bytes(-len(self.data) % size)

    def uint32(self, value: int) -> int:
        self.align(4)
        offset = len(self.data)
        self.data += struct.pack('<I', value)
        return offset

    def stamp(self) -> int:
        """builtin_interfaces/Time (int32 sec, uint32 nanosec), zero: filled per message."""
        offset = self.uint32(0)
        self.uint32(0)
        return offset

    def string(self, text: str) -> int:
        encoded = text.encode()
        if b'\0' in encoded:
            raise ValueError(f'{text!r}: a CDR string cannot hold a NUL')
        offset = self.uint32(len(encoded) + 1)
        self.data += encoded + b'\0'
        return offset

    def doubles(self, values) -> int:
        self.align(8)
        offset = len(self.data)
        self.data += struct.pack(f'<{len(values)}d', *values)
        return offset


def _odometry_payload(frame_id: str, child_frame_id: str, pose_covariance, twist_covariance):
    """(payload, offset of its stamp, offset of its first pose double)."""
    writer = PayloadWriter()
    stamp = writer.stamp()
    writer.string(frame_id)
    writer.string(child_frame_id)
    pose = writer.doubles([0.0] * POSE_DOUBLES + list(pose_covariance) + [0.0] * TWIST_DOUBLES + list(twist_covariance))
    return bytes(writer.data), stamp, pose


def _tf_payload(frames):
    """(payload, stamp offsets, translation offsets) of a TFMessage of one transform per (parent, child)."""
    writer = PayloadWriter()
    writer.uint32(len(frames))
    stamps, translations = [], []
    for parent, child in frames:
        stamps.append(writer.stamp())
        writer.string(parent)
        writer.string(child)
        translations.append(writer.doubles([0.0] * 7))  # translation xyz, rotation xyzw
    return bytes(writer.data), stamps, translations


class OdometryBatch:
    """The Odometry of each of N robots and one TFMessage of their odom -> base_link, serialized together.

    frames: (odom frame, base frame) per robot; covariances: the row-major 6x6 of every message (fixed).
    encode(sec, nanosec, poses, twists) fills every message for one stamp and returns each robot's bytes; tf()
    then gives the TFMessage of the same poses. poses (N, 3): x, y, yaw [m, rad], yaw unwrapped or not (the
    quaternion is that of the yaw wrapped to [-pi, pi], w >= 0); twists (N, 3): forward, sideways [m/s], yaw
    rate [rad/s] in the base frame. Positions' z and the twists' other components are 0, the
    orientation's x and y 0.
    """

    def __init__(self, frames, pose_covariance, twist_covariance):
        payloads = [_odometry_payload(odom, base, pose_covariance, twist_covariance) for odom, base in frames]
        tf_payload, tf_stamps, tf_translations = _tf_payload(frames)
        # All messages in one buffer, each at a start where its payload is 8-aligned in the buffer, so a float64
        # view reaches every double of every message and one numpy assignment fills a field for all robots.
        starts, size = [], 0
        for payload in [p for p, _, _ in payloads] + [tf_payload]:
            start = size + (-(size + ENCAPSULATION_SIZE) % 8)
            starts.append(start)
            size = start + ENCAPSULATION_SIZE + len(payload)
        self._buffer = np.zeros(size + (-size % 8), dtype=np.uint8)
        for start, payload in zip(starts, [p for p, _, _ in payloads] + [tf_payload]):
            self._buffer[start:start + ENCAPSULATION_SIZE + len(payload)] = np.frombuffer(CDR_LE + payload, np.uint8)
        self._spans = [(start, start + ENCAPSULATION_SIZE + len(payload))
                       for start, (payload, _, _) in zip(starts, payloads)]
        tf_body = starts[-1] + ENCAPSULATION_SIZE
        self._tf_span = (starts[-1], tf_body + len(tf_payload))
        self._doubles = self._buffer.view('<f8')
        self._int32 = self._buffer.view('<i4')
        self._uint32 = self._buffer.view('<u4')
        bodies = np.array([start + ENCAPSULATION_SIZE for start in starts[:-1]], dtype=np.intp)
        self._odom_stamps = (bodies + [stamp for _, stamp, _ in payloads]) // 4
        self._odom_pose = (bodies + [pose for _, _, pose in payloads]) // 8
        self._tf_stamps = (tf_body + np.array(tf_stamps, dtype=np.intp)) // 4
        self._tf_translations = (tf_body + np.array(tf_translations, dtype=np.intp)) // 8

    @property
    def size(self) -> int:
        return len(self._spans)

    def encode(self, sec: int, nanosec: int, poses, twists) -> list:
        poses, twists = np.asarray(poses, dtype=float), np.asarray(twists, dtype=float)
        if poses.shape != (self.size, 3) or twists.shape != (self.size, 3):
            raise ValueError(f'poses and twists must be ({self.size}, 3), got {poses.shape} and {twists.shape}')
        # math's remainder, sin and cos, as odometry_message computes them, so the bytes agree to the bit.
        half_yaws = [0.5 * math.remainder(yaw, math.tau) for yaw in poses[:, 2].tolist()]
        quaternion_z = [math.sin(half) for half in half_yaws]
        quaternion_w = [math.cos(half) for half in half_yaws]
        doubles, pose, translation = self._doubles, self._odom_pose, self._tf_translations
        for stamps in (self._odom_stamps, self._tf_stamps):
            self._int32[stamps] = sec
            self._uint32[stamps + 1] = nanosec
        for first in (pose, translation):
            doubles[first] = poses[:, 0]
            doubles[first + 1] = poses[:, 1]
        doubles[pose + 5] = doubles[translation + 5] = quaternion_z
        doubles[pose + 6] = doubles[translation + 6] = quaternion_w
        doubles[pose + TWIST_AT] = twists[:, 0]
        doubles[pose + TWIST_AT + 1] = twists[:, 1]
        doubles[pose + TWIST_AT + 5] = twists[:, 2]
        return [self._buffer[start:end].tobytes() for start, end in self._spans]

    def tf(self) -> bytes:
        """The TFMessage of the last encode: odom -> base_link of every robot, in frames' order."""
        start, end = self._tf_span
        return self._buffer[start:end].tobytes()


class PlanarOdometry(NamedTuple):
    """What a planar consumer reads from an Odometry: its frame, position [m], body-frame twist [m/s, rad/s]."""
    frame_id: str
    x: float
    y: float
    forward: float
    sideways: float
    yaw_rate: float


def _string_end(raw, offset: int) -> int:
    """The payload offset after the CDR string whose length field is at payload `offset`."""
    if ENCAPSULATION_SIZE + offset + 4 > len(raw):
        raise ValueError(f'not an Odometry: {len(raw)} bytes end before its frame ids')
    (length,) = struct.unpack_from('<I', raw, ENCAPSULATION_SIZE + offset)
    end = offset + 4 + length
    if length == 0 or ENCAPSULATION_SIZE + end > len(raw):
        raise ValueError(f'not an Odometry: a string of {length} bytes at {offset} in {len(raw)} bytes')
    return end


def read_planar_odometry(raw: bytes) -> PlanarOdometry:
    """The planar fields of one serialized nav_msgs/Odometry; ValueError when the bytes are not one."""
    if bytes(raw[:2]) != CDR_LE[:2]:
        raise ValueError(f'not a little-endian CDR Odometry: {len(raw)} bytes starting {bytes(raw[:4]).hex()}')
    frame_end = _string_end(raw, 8)
    child_end = _string_end(raw, frame_end + (-frame_end % 4))
    pose = ENCAPSULATION_SIZE + child_end + (-child_end % 8)
    if pose + 8 * ODOMETRY_DOUBLES > len(raw):
        raise ValueError(f'not an Odometry: {len(raw)} bytes, too short for its pose and twist')
    frame_id = bytes(raw[ENCAPSULATION_SIZE + 12:ENCAPSULATION_SIZE + frame_end - 1]).decode(errors='replace')
    x, y = struct.unpack_from('<2d', raw, pose)
    forward, sideways = struct.unpack_from('<2d', raw, pose + 8 * TWIST_AT)
    (yaw_rate,) = struct.unpack_from('<d', raw, pose + 8 * (TWIST_AT + 5))
    return PlanarOdometry(frame_id, x, y, forward, sideways, yaw_rate)
