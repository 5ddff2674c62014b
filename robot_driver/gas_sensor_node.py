"""gas_sensor_node: streams MiCS-5524 readings on gas (minimal for now)."""
import sys

from rclpy.node import Node

from footpad_robot.node_runner import run_node
from footpad_robot.parameters import ParameterSpec, declare_parameters

PARAMETERS = [
    ParameterSpec('mode', 'string', 'sim: sample the plume world at odom; real: read a sensor', read_only=True, choices=('sim', 'real')),
    ParameterSpec('rate', 'double', 'gas publish rate [Hz]', range=(0.1, 100.0)),
]


class GasSensorNode(Node):
    def __init__(self):
        super().__init__('gas_sensor_node')
        self.parameters = declare_parameters(self, PARAMETERS)
        self.get_logger().info(f'gas_sensor_node started with {self.parameters}')


def main(args=None) -> int:
    return run_node(GasSensorNode, args)


if __name__ == '__main__':
    sys.exit(main())
