"""recorder: writes every topic of the graph (or a chosen few) to a ROS 2 MCAP file that Foxglove opens.

rosbag2 is not on PyPI, so this node does the part of `ros2 bag record -s mcap` that the demo needs: it
looks for new topics every `scan_period`, subscribes to each with raw=True (the CDR bytes, no decoding), and
writes them with the ros2msg schema of their type (footpad_robot.msg_definitions).
"""
import importlib
import sys
import time
from pathlib import Path

from mcap.writer import CompressionType, Writer
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from footpad_robot.diagnostics import OK, DiagnosticsPublisher
from footpad_robot.msg_definitions import schema_text
from footpad_robot.node_runner import run_node
from footpad_robot.parameters import ParameterSpec, declare_parameters

PARAMETERS = [
    ParameterSpec('output', 'string', 'MCAP file to write (its folder is created)', read_only=True),
    ParameterSpec('topics', 'string[]', 'topics to record; empty: every topic', read_only=True),
    ParameterSpec('scan_period', 'double', 'how often to look for new topics [s]', read_only=True,
                  range=(0.05, 10.0)),
]


def message_class(type_name: str):
    package, interface, name = type_name.split('/')
    return getattr(importlib.import_module(f'{package}.{interface}'), name)


class Recorder(Node):
    def __init__(self):
        super().__init__('recorder')
        self.parameters = declare_parameters(self, PARAMETERS)
        path = Path(self.parameters['output']).expanduser()
        path.parent.mkdir(parents=True, exist_ok=True)
        self._file = open(path, 'wb')
        self._writer = Writer(self._file, compression=CompressionType.ZSTD)
        self._writer.start(profile='ros2', library='footpad_robot recorder')
        self._schemas = {}
        self._channels = {}
        self._recorded = {}  # topic -> (subscription, its QoS, message class)
        self.message_count = 0
        self._wanted = {self.resolve_topic_name(t) for t in self.parameters['topics']}
        self.create_timer(self.parameters['scan_period'], self._subscribe_to_new_topics)
        self._subscribe_to_new_topics()
        self.diagnostics = DiagnosticsPublisher(self)
        self.create_timer(1.0, self._publish_diagnostics)
        self.get_logger().info(f'recorder started: writing {path}')

    def _subscribe_to_new_topics(self):
        for topic, types in self.get_topic_names_and_types():
            if topic in self._recorded:
                self._relax_if_needed(topic)
                continue
            if topic in self._channels or (self._wanted and topic not in self._wanted) or len(types) != 1:
                continue
            type_name = types[0]
            try:
                msg_class = message_class(type_name)
                schema = schema_text(type_name)
            except (ImportError, AttributeError, OSError, LookupError, ValueError) as error:
                self.get_logger().warning(f'not recording {topic} ({type_name}): {error}', once=True)
                self._channels[topic] = None
                continue
            if type_name not in self._schemas:
                self._schemas[type_name] = self._writer.register_schema(
                    name=type_name, encoding='ros2msg', data=schema.encode())
            channel = self._writer.register_channel(
                topic=topic, message_encoding='cdr', schema_id=self._schemas[type_name])
            self._channels[topic] = channel
            self._subscribe(topic, msg_class, self._qos_offered_by(self.get_publishers_info_by_topic(topic)))
            self.get_logger().info(f'recording {topic} ({type_name})')

    def _subscribe(self, topic, msg_class, qos):
        subscription = self.create_subscription(
            msg_class, topic, self._writer_for(self._channels[topic]), qos, raw=True)
        self._recorded[topic] = (subscription, qos, msg_class)

    def _relax_if_needed(self, topic):
        """A publisher that came later may offer less than the subscription asks (a volatile one beside a
        latched one): subscribe again with what every publisher offers, or its messages would be lost."""
        publishers = self.get_publishers_info_by_topic(topic)
        if not publishers:
            return  # nobody to match now: keep the subscription as it is
        subscription, qos, msg_class = self._recorded[topic]
        offered = self._qos_offered_by(publishers)
        asks_more = ((qos.reliability == ReliabilityPolicy.RELIABLE and offered.reliability != qos.reliability) or
                     (qos.durability == DurabilityPolicy.TRANSIENT_LOCAL and offered.durability != qos.durability))
        if asks_more:
            self.destroy_subscription(subscription)
            self._subscribe(topic, msg_class, offered)
            self.get_logger().info(f'{topic}: a publisher offers less, subscribed again as '
                                   f'{offered.reliability.name.lower()}, {offered.durability.name.lower()}')

    @staticmethod
    def _qos_offered_by(publishers):
        """The strictest QoS every publisher offers: reliable and latched only where all publishers are.

        A reliable subscriber matches no best-effort publisher, a transient-local one no volatile publisher;
        where all publishers are transient-local, the recorder also gets what was latched before it came.
        """
        reliable = publishers and all(p.qos_profile.reliability == ReliabilityPolicy.RELIABLE for p in publishers)
        latched = publishers and all(p.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL for p in publishers)
        return QoSProfile(depth=100,
                          reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
                          durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE)

    def _writer_for(self, channel):
        def write(data: bytes):
            now = time.time_ns()
            self._writer.add_message(channel_id=channel, log_time=now, data=data, publish_time=now)
            self.message_count += 1
        return write

    def _publish_diagnostics(self):
        self.diagnostics.publish(OK, f'recording {len(self._recorded)} topics to {self._file.name}',
                                 {'messages': self.message_count, 'topics': len(self._recorded),
                                  'skipped_topics': sum(1 for channel in self._channels.values() if channel is None)})

    def on_shutdown(self):
        self._writer.finish()
        self._file.close()
        self.get_logger().info(f'recorder wrote {self.message_count} messages on {len(self._recorded)} topics')


def main(args=None) -> int:
    return run_node(Recorder, args)


if __name__ == '__main__':
    sys.exit(main())
