"""path_follower: follows a path on odom by publishing cmd_vel (minimal for now)."""
import sys

from rclpy.node import Node

from footpad_robot.node_runner import run_node
from footpad_robot.parameters import ParameterSpec, declare_parameters

PARAMETERS = [
    ParameterSpec('lookahead', 'double', 'pure-pursuit lookahead distance [m]', range=(0.001, 1.0)),
    ParameterSpec('speed', 'double', 'cruise speed [m/s]', range=(0.0, 0.5)),
]


class PathFollower(Node):
    def __init__(self):
        super().__init__('path_follower')
        self.parameters = declare_parameters(self, PARAMETERS)
        self.get_logger().info(f'path_follower started with {self.parameters}')


def main(args=None) -> int:
    return run_node(PathFollower, args)


if __name__ == '__main__':
    sys.exit(main())
