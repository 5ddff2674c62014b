"""controller_node: maps cmd_vel to drive_command through the turning-radius lookup (minimal for now)."""
import sys

from rclpy.node import Node

from footpad_robot.node_runner import run_node
from footpad_robot.parameters import ParameterSpec, declare_parameters

PARAMETERS = [
    ParameterSpec('rate', 'double', 'drive_command publish rate while cmd_vel is fresh [Hz]', range=(1.0, 1000.0)),
    ParameterSpec('cmd_timeout', 'double', 'cmd_vel age after which the robot is stopped [s]', range=(0.01, 10.0)),
]


class ControllerNode(Node):
    def __init__(self):
        super().__init__('controller_node')
        self.parameters = declare_parameters(self, PARAMETERS)
        self.get_logger().info(f'controller_node started with {self.parameters}')


def main(args=None) -> int:
    return run_node(ControllerNode, args)


if __name__ == '__main__':
    sys.exit(main())
