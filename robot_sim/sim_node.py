"""sim_node: integrates the robot dynamics in real time and publishes odom (minimal for now)."""
import sys

from rclpy.node import Node

from footpad_robot.node_runner import run_node
from footpad_robot.parameters import ParameterSpec, declare_parameters

PARAMETERS = [
    ParameterSpec('robot', 'string', 'robot preset name (config/robots) or path to a preset file'),
    ParameterSpec('substrate', 'string', 'substrate preset name (config/substrates) or path'),
    ParameterSpec('publish_rate', 'double', 'odom publish rate [Hz]', range=(1.0, 1000.0)),
]


class SimNode(Node):
    def __init__(self):
        super().__init__('sim_node')
        self.parameters = declare_parameters(self, PARAMETERS)
        self.get_logger().info(f'sim_node started with {self.parameters}')


def main(args=None) -> int:
    return run_node(SimNode, args)


if __name__ == '__main__':
    sys.exit(main())
