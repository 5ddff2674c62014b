"""recorder: writes every topic of the graph (or a chosen few) to a rosbag2 bag that `ros2 bag info/play` accept.

rosbag2 is not on PyPI, so this node does what `ros2 bag record -s mcap` does (footpad_robot.rosbag2_bag writes
the format): it looks for new topics every `scan_period` (footpad_robot.topic_watch), subscribes to each with
raw=True (the CDR bytes, no decoding) and the QoS its publishers offer, and writes the bag folder `output`:
metadata.yaml and <folder>_0.mcap with every topic's ros2msg schema and its publishers' offered QoS profiles.
"""
import sys
import time

from rclpy.node import Node

from footpad_robot.diagnostics import OK, DiagnosticsPublisher
from footpad_robot.node_runner import run_node
from footpad_robot.parameters import ParameterSpec, declare_parameters
from footpad_robot.rosbag2_bag import BagWriter, qos_dict
from footpad_robot.topic_watch import TopicWatch, type_description_hash

PARAMETERS = [
    ParameterSpec('output', 'string', "bag folder to write, a new one (as rosbag2, which overwrites no bag); '': "
                  'rosbag2_YYYY_MM_DD-HH_MM_SS in the current folder', read_only=True),
    ParameterSpec('topics', 'string[]', 'topics to record; empty: every topic', read_only=True),
    ParameterSpec('scan_period', 'double', 'how often to look for new topics [s]', read_only=True,
                  range=(0.05, 10.0)),
]


class Recorder(Node):
    def __init__(self):
        super().__init__('recorder')
        self.parameters = declare_parameters(self, PARAMETERS)
        try:
            self.bag = BagWriter(self.parameters['output'] or time.strftime('rosbag2_%Y_%m_%d-%H_%M_%S'))
        except (FileExistsError, OSError) as error:
            raise ValueError(f'output: {error}') from None
        self.watch = TopicWatch(self, self._record, self.parameters['topics'], self.parameters['scan_period'])
        self.diagnostics = DiagnosticsPublisher(self)
        self.create_timer(1.0, self._publish_diagnostics)
        self.watch.scan()
        self.get_logger().info(f'recorder started: writing the bag {self.bag.folder}')

    def _record(self, info, publishers):
        self.bag.add_topic(info.name, info.type_name, info.schema, [qos_dict(p.qos_profile) for p in publishers],
                           type_description_hash(publishers))

        def write(data: bytes, received_ns: int, sent_ns: int):
            self.bag.write(info.name, data, received_ns, sent_ns)
        self.watch.subscribe(info.name, write)
        self.get_logger().info(f'recording {info.name} ({info.type_name})')

    @property
    def message_count(self) -> int:
        return self.bag.message_count

    def _publish_diagnostics(self):
        recorded = len(self.watch.subscriptions)
        self.diagnostics.publish(OK, f'recording {recorded} topics to the bag {self.bag.folder}',
                                 {'messages': self.message_count, 'topics': recorded,
                                  'skipped_topics': sum(1 for info in self.watch.topics.values() if info is None)})

    def on_shutdown(self):
        self.bag.close()
        self.get_logger().info(f'recorder wrote {self.bag.message_count} messages on '
                               f'{len(self.watch.subscriptions)} topics to {self.bag.folder}')


def main(args=None) -> int:
    return run_node(Recorder, args)


if __name__ == '__main__':
    sys.exit(main())
