"""The robot's coordinate frames (REP 105, REP 120) and their transforms; no rclpy.

Per robot, with its frame prefix P (e.g. `robot2/` in a fleet, nothing for a robot outside any namespace):

    map --(static, identity: the simulated ground, or the tracking camera's frame)--> P odom
    P odom --(each odom message)--> P base_link
    P base_link --(static)--> P base_footprint, P left_pad, P right_pad, P gas_sensor

`map` is shared by every robot (unprefixed), so one fixed frame shows a whole fleet; each robot has its own
odom and base_link, so their transforms never clash. base_link is the centre of gravity projected on the
floor (odom is planar: z = 0), x forward, y left (REP 103); base_footprint coincides with it (REP 120: the
robot's position on the floor). The pads sit where the model puts them (the robot preset's pad_forward_m,
pad_lateral_m), on the floor; the gas sensor where the node's parameter says (under the body by default).
"""
import math
from dataclasses import dataclass
from typing import Sequence

from geometry_msgs.msg import TransformStamped

AUTO_PREFIX = 'auto'


def robot_namespace(node_namespace: str, robot: str = '') -> str:
    """The absolute namespace of a robot's topics: robot ('' = the node's own topics, 'robot2' relative to the
    node's namespace, '/robot2' absolute), e.g. ('/', 'robot2') -> '/robot2', ('/lab', 'r1') -> '/lab/r1'."""
    if robot.startswith('/'):
        return '/' + robot.strip('/')
    parts = [part for part in (node_namespace.strip('/'), robot.strip('/')) if part]
    return '/' + '/'.join(parts)


def frame_prefix(setting: str, namespace: str) -> str:
    """The prefix of a robot's frames: for setting 'auto' its namespace ('/robot2' -> 'robot2/', '/' -> ''),
    otherwise setting itself (robot_state_publisher's frame_prefix: '' for bare frames, or e.g. 'lab/r2/')."""
    if setting == AUTO_PREFIX:
        stripped = namespace.strip('/')
        return stripped + '/' if stripped else ''
    return setting


@dataclass(frozen=True)
class RobotFrames:
    """The frame ids of one robot."""
    prefix: str
    odom: str
    base_link: str
    map: str  # '' when no map -> odom transform is published

    @classmethod
    def make(cls, prefix: str, odom_frame_id: str, base_frame_id: str, map_frame_id: str) -> 'RobotFrames':
        return cls(prefix, prefix + odom_frame_id, prefix + base_frame_id, map_frame_id)

    @property
    def base_footprint(self) -> str:
        return self.prefix + 'base_footprint'

    @property
    def left_pad(self) -> str:
        return self.prefix + 'left_pad'

    @property
    def right_pad(self) -> str:
        return self.prefix + 'right_pad'

    @property
    def gas_sensor(self) -> str:
        return self.prefix + 'gas_sensor'


@dataclass(frozen=True)
class RobotGeometry:
    """Where the robot's parts are in base_link [m]: the body rectangle, the two front footpads, the sensor."""
    body_length_m: float
    body_width_m: float
    pad_forward_m: float
    pad_lateral_m: float
    pad_radius_m: float
    gas_sensor_xyz_m: Sequence[float]

    @classmethod
    def from_preset(cls, robot, gas_sensor_xyz_m=(0.0, 0.0, 0.0)) -> 'RobotGeometry':
        """From a robot_sim.dynamics.RobotParams (a preset of config/robots)."""
        return cls(robot.body_length_m, robot.body_width_m, robot.pad_forward_m, robot.pad_lateral_m,
                   robot.pad_radius_m, tuple(float(v) for v in gas_sensor_xyz_m))


def transform(stamp, parent: str, child: str, x=0.0, y=0.0, z=0.0, yaw=0.0) -> TransformStamped:
    message = TransformStamped()
    message.header.stamp = stamp
    message.header.frame_id = parent
    message.child_frame_id = child
    message.transform.translation.x, message.transform.translation.y = float(x), float(y)
    message.transform.translation.z = float(z)
    message.transform.rotation.z, message.transform.rotation.w = math.sin(yaw / 2), math.cos(yaw / 2)
    return message


def transform_from_odometry(odom) -> TransformStamped:
    """odom's header.frame_id -> child_frame_id at odom's stamp, the pose of a nav_msgs/Odometry."""
    message = TransformStamped()
    message.header = odom.header
    message.child_frame_id = odom.child_frame_id
    position = odom.pose.pose.position
    message.transform.translation.x, message.transform.translation.y = position.x, position.y
    message.transform.translation.z = position.z
    message.transform.rotation = odom.pose.pose.orientation
    return message


def static_transforms(frames: RobotFrames, geometry: RobotGeometry, stamp) -> list:
    """The fixed transforms of one robot: map -> odom (when frames.map is set), base_link -> its parts."""
    transforms = [transform(stamp, frames.map, frames.odom)] if frames.map else []
    return transforms + [
        transform(stamp, frames.base_link, frames.base_footprint),
        transform(stamp, frames.base_link, frames.left_pad, geometry.pad_forward_m, geometry.pad_lateral_m),
        transform(stamp, frames.base_link, frames.right_pad, geometry.pad_forward_m, -geometry.pad_lateral_m),
        transform(stamp, frames.base_link, frames.gas_sensor, *geometry.gas_sensor_xyz_m),
    ]
