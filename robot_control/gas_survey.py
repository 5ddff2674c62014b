"""gas_survey: visits the survey spots, dwells, and estimates the leak position (minimal for now)."""
import sys

from rclpy.node import Node

from footpad_robot.node_runner import run_node
from footpad_robot.parameters import ParameterSpec, declare_parameters

PARAMETERS = [
    ParameterSpec('dwell_s', 'double', 'time spent at each spot [s]', range=(0.0, 3600.0)),
]


class GasSurvey(Node):
    def __init__(self):
        super().__init__('gas_survey')
        self.parameters = declare_parameters(self, PARAMETERS)
        self.get_logger().info(f'gas_survey started with {self.parameters}')


def main(args=None) -> int:
    return run_node(GasSurvey, args)


if __name__ == '__main__':
    sys.exit(main())
