"""driver_node: the one high-voltage safety gate between drive_command and the device (minimal for now)."""
import sys

from rclpy.node import Node

from footpad_robot.node_runner import run_node
from footpad_robot.parameters import ParameterSpec, declare_parameters

PARAMETERS = [
    ParameterSpec('mode', 'string', 'sim: publish actuation for sim_node; real: drive a device', read_only=True, choices=('sim', 'real')),
    ParameterSpec('command_timeout', 'double', 'drive_command age after which output goes off [s]', read_only=True, range=(0.01, 5.0)),
]


class DriverNode(Node):
    def __init__(self):
        super().__init__('driver_node')
        self.parameters = declare_parameters(self, PARAMETERS)
        self.get_logger().info(f'driver_node started with {self.parameters}')


def main(args=None) -> int:
    return run_node(DriverNode, args)


if __name__ == '__main__':
    sys.exit(main())
