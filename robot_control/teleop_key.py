"""teleop_key: keyboard teleop publishing cmd_vel (minimal for now)."""
import sys

from rclpy.node import Node

from footpad_robot.node_runner import run_node
from footpad_robot.parameters import ParameterSpec, declare_parameters

PARAMETERS = [
    ParameterSpec('speed', 'double', 'forward speed per key press [m/s]', range=(0.0, 0.5)),
    ParameterSpec('turn', 'double', 'yaw rate per key press [rad/s]', range=(0.0, 20.0)),
]


class TeleopKey(Node):
    def __init__(self):
        super().__init__('teleop_key')
        self.parameters = declare_parameters(self, PARAMETERS)
        self.get_logger().info(f'teleop_key started with {self.parameters}')


def main(args=None) -> int:
    return run_node(TeleopKey, args)


if __name__ == '__main__':
    sys.exit(main())
