"""A robot's frames on TF, from whatever publishes its odom (sim_node; the camera/mocap pose_tracker).

Such a node adds TF_PARAMETERS to its own (their defaults go in its config file), creates one OdomTf, calls
add_robots once with the robots it publishes (each robot's frame ids come back; put them in the Odometry
messages), and calls publish with each batch of Odometry messages it sends:

* `/tf`: <prefix>odom -> <prefix>base_link at each odom message's stamp (tf2_msgs/TFMessage, one message per
  batch, so a fleet costs one message per tick);
* `/tf_static`: map -> <prefix>odom and <prefix>base_link -> base_footprint, left_pad, right_pad,
  gas_sensor (footpad_robot.frames), latched.

tf2_ros has no wheel here, so the broadcasters are plain publishers with tf2_ros' QoS (/tf: reliable, depth
100; /tf_static: reliable, transient local, depth 1, every static transform of the node in one message), which
is all tf2_ros' broadcasters are. The topics are absolute, as tf2 expects; the frame prefix keeps robots apart.
"""
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from tf2_msgs.msg import TFMessage

from footpad_robot.frames import (RobotFrames, frame_prefix, robot_namespace, static_transforms,
                                  transform_from_odometry)
from footpad_robot.parameters import ParameterSpec

TF_PARAMETERS = [
    ParameterSpec('publish_tf', 'bool', 'publish odom -> base_link on /tf with each odom message and the robot\'s '
                  'fixed frames on /tf_static', read_only=True),
    ParameterSpec('odom_frame_id', 'string', "odom's frame, after frame_prefix (REP 105)", read_only=True),
    ParameterSpec('base_frame_id', 'string', "the robot's body frame, after frame_prefix (REP 105)", read_only=True),
    ParameterSpec('frame_prefix', 'string', "prepended to each of the robot's frames; auto: its namespace and a "
                  "slash (robot2/ for /robot2, nothing outside a namespace); '' for bare frames", read_only=True),
    ParameterSpec('map_frame_id', 'string', "the world-fixed frame shared by all robots: map -> <prefix>odom "
                  "(identity) goes on /tf_static; '' = none, when a localizer publishes map -> odom", read_only=True),
    ParameterSpec('gas_sensor_xyz', 'double[]', 'the gas sensor in base_link, x y z [m]', read_only=True),
]
# For odom publishers that have no robot preset of their own (sim_node has): the pads' frames come from it.
ROBOT_PARAMETER = ParameterSpec('robot', 'string', "robot preset (config/robots) placing the pads' frames",
                                read_only=True)
TF_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=100, reliability=ReliabilityPolicy.RELIABLE,
                    durability=DurabilityPolicy.VOLATILE)
TF_STATIC_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1, reliability=ReliabilityPolicy.RELIABLE,
                           durability=DurabilityPolicy.TRANSIENT_LOCAL)


def check_frame_id(name: str, value: str, allow_empty: bool = False):
    """tf2 frame ids: no leading slash (tf2 refuses those), no spaces; ValueError with the reason."""
    if (not value and not allow_empty) or value.startswith('/') or any(c.isspace() for c in value):
        raise ValueError(f'{name}={value!r} refused: a frame id is a non-empty name without a leading slash or '
                         'spaces, e.g. odom')


class OdomTf:
    """The TF publishers of one node; parameters: the node's values of TF_PARAMETERS."""

    def __init__(self, node, parameters: dict):
        self._node = node
        self.enabled = bool(parameters['publish_tf'])
        self._settings = {name: parameters[name] for name in ('odom_frame_id', 'base_frame_id', 'frame_prefix',
                                                              'map_frame_id', 'gas_sensor_xyz')}
        check_frame_id('odom_frame_id', parameters['odom_frame_id'])
        check_frame_id('base_frame_id', parameters['base_frame_id'])
        check_frame_id('map_frame_id', parameters['map_frame_id'], allow_empty=True)
        if parameters['frame_prefix'].startswith('/'):
            raise ValueError(f"frame_prefix={parameters['frame_prefix']!r} refused: tf2 frame ids have no leading "
                             'slash (e.g. robot2/)')
        if len(parameters['gas_sensor_xyz']) != 3:
            raise ValueError(f"gas_sensor_xyz={list(parameters['gas_sensor_xyz'])} refused: three numbers, x y z [m]")
        self._tf = node.create_publisher(TFMessage, '/tf', TF_QOS) if self.enabled else None
        self._tf_static = node.create_publisher(TFMessage, '/tf_static', TF_STATIC_QOS) if self.enabled else None

    @property
    def gas_sensor_xyz(self):
        return tuple(self._settings['gas_sensor_xyz'])

    def add_robots(self, robots, geometry) -> list:
        """The RobotFrames of each robot (its namespace relative to the node's, '' for the node's own), and
        their fixed frames on /tf_static (geometry: footpad_robot.frames.RobotGeometry)."""
        settings = self._settings
        frames = [RobotFrames.make(frame_prefix(settings['frame_prefix'], robot_namespace(self._node.get_namespace(), robot)),
                                   settings['odom_frame_id'], settings['base_frame_id'], settings['map_frame_id'])
                  for robot in robots]
        if len({f.odom for f in frames}) < len(frames):
            raise ValueError(f"frame_prefix={settings['frame_prefix']!r} refused for {len(frames)} robots: they would "
                             'share one odom frame; use auto (each robot prefixed with its namespace)')
        if self.enabled:
            stamp = self._node.get_clock().now().to_msg()
            transforms = [t for robot in frames for t in static_transforms(robot, geometry, stamp)]
            self._tf_static.publish(TFMessage(transforms=transforms))
        return frames

    def publish(self, odometry_messages):
        """odom -> base_link of each nav_msgs/Odometry, in one message on /tf."""
        if self.enabled:
            self._tf.publish(TFMessage(transforms=[transform_from_odometry(m) for m in odometry_messages]))
