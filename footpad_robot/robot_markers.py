"""robot_markers: the robot for RViz (visualization_msgs/MarkerArray on `markers`), coloured by its footpad bias.

Subscribes `actuation` (what the driver applies, in sim and real mode alike) and `plan` (the path
path_follower is following, latched), and publishes at `rate` the body and the two footpads in the robot's
own frames (<prefix>base_link, <prefix>left_pad, <prefix>right_pad: TF places them, from sim_node or the pose
tracker) and the reference path in its frame (footpad_robot.markers). gas_survey adds the gas spots and the
leak estimate on the same topic. Stamps are zero, so RViz draws each marker at the latest transform.
"""
import math
import sys

from msg_defs.msg import DriveCommand
from nav_msgs.msg import Path
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from visualization_msgs.msg import MarkerArray

from footpad_robot.diagnostics import OK, DiagnosticsPublisher
from footpad_robot.frames import RobotFrames, RobotGeometry, frame_prefix, robot_namespace
from footpad_robot.markers import path_marker, robot_markers
from footpad_robot.node_runner import run_node
from footpad_robot.odom_tf import check_frame_id
from footpad_robot.parameters import ParameterSpec, declare_parameters
from robot_sim.presets import load_robot

PARAMETERS = [
    ParameterSpec('robot', 'string', 'robot preset (config/robots) for the body and pad sizes', read_only=True),
    ParameterSpec('frame_prefix', 'string', "as sim_node's: auto = the robot's namespace (robot2/), '' = bare frames",
                  read_only=True),
    ParameterSpec('base_frame_id', 'string', "the robot's body frame, after frame_prefix", read_only=True),
    ParameterSpec('rate', 'double', 'markers per second [Hz]', read_only=True, range=(0.1, 50.0)),
    ParameterSpec('bias_full_scale_v', 'double', 'the bias drawn fully red (+) or blue (-) [V]', read_only=True,
                  range=(1.0, 1000.0)),
]
PLAN_QOS = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL, reliability=ReliabilityPolicy.RELIABLE)


class RobotMarkers(Node):
    def __init__(self, **node_options):
        """node_options: rclpy Node keyword arguments (namespace, context, cli_args, ...), for a host process."""
        super().__init__('robot_markers', **node_options)
        self.p = p = declare_parameters(self, PARAMETERS)
        check_frame_id('base_frame_id', p['base_frame_id'])
        self.frames = RobotFrames.make(frame_prefix(p['frame_prefix'], robot_namespace(self.get_namespace())),
                                       'odom', p['base_frame_id'], '')
        self.geometry = RobotGeometry.from_preset(load_robot(p['robot']))
        self.bias_v, self.on, self.actuations = 0.0, False, 0
        self.path = None
        self.publisher = self.create_publisher(MarkerArray, 'markers', 10)
        self.create_subscription(DriveCommand, 'actuation', self.on_actuation, 10)
        self.create_subscription(Path, 'plan', self.on_plan, PLAN_QOS)
        self.diagnostics = DiagnosticsPublisher(self)
        self.create_timer(1.0 / p['rate'], self.publish)
        self.create_timer(1.0, self.publish_diagnostics)
        self.get_logger().info(f'robot_markers started: {p["robot"]} in {self.frames.base_link} on '
                               f'{self.resolve_topic_name("markers")}')

    def on_actuation(self, message: DriveCommand):
        if math.isfinite(message.bias_v):
            self.bias_v = message.bias_v
        self.on = bool(message.enable and message.ac_amplitude_vpp > 0)
        self.actuations += 1

    def on_plan(self, message: Path):
        self.path = path_marker(message.header.frame_id or 'odom',
                                [(pose.pose.position.x, pose.pose.position.y) for pose in message.poses])

    def publish(self):
        markers = robot_markers(self.frames, self.geometry, self.bias_v, self.on, self.p['bias_full_scale_v'])
        self.publisher.publish(MarkerArray(markers=markers + ([self.path] if self.path else [])))

    def publish_diagnostics(self):
        self.diagnostics.publish(OK, f'drive {"on" if self.on else "off"}, bias {self.bias_v:g} V',
                                 {'actuation_messages': self.actuations, 'base_frame': self.frames.base_link,
                                  'path_points': len(self.path.points) if self.path else 0})


def main(args=None) -> int:
    return run_node(RobotMarkers, args)


if __name__ == '__main__':
    sys.exit(main())
