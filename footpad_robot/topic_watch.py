"""Every topic of the graph (or a chosen few) as raw CDR bytes with its ros2msg schema, for the recorder and the bridge.

`TopicWatch` looks for new topics every scan period and reports each one once, when it has a publisher
(its type, the schema text of footpad_robot.msg_definitions, what its publishers offer; a topic with
subscribers only offers nothing yet). `subscribe` then takes the topic's messages undecoded (raw=True) with
the strictest QoS every publisher offers, and follows the publishers: when one comes later that offers less
(a volatile publisher beside a latched one), it subscribes again with less, or that publisher's
messages would be lost; the latched subscription stays beside the new one for LATCHED_GRACE_S, since what the
latched publishers hold may still be on its way to it (DDS matches a subscription up to 1.65 s after its
publisher saw it, on this project's loaded 2-core machines), and a message both deliver is taken once.
Neither the recorder nor the bridge decodes a message.
"""
import collections
import importlib
import time
from dataclasses import dataclass, field
from typing import Callable, Dict, Optional, Sequence

from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from footpad_robot.msg_definitions import schema_text

LATCHED_GRACE_S = 3.0  # a replaced latched subscription is kept this long [s]
SEEN_KEPT = 1000       # (source timestamp, sequence number) of the last messages, while two subscriptions overlap


@dataclass(frozen=True)
class TopicInfo:
    name: str
    type_name: str     # pkg/msg/Type
    schema: str        # the ros2msg schema text
    msg_class: type


def message_class(type_name: str):
    package, interface, name = type_name.split('/')
    module = importlib.import_module(f'{package}.{interface}')
    if interface == 'action' and '_' in name:  # generated from an action: pkg/action/FollowPath_FeedbackMessage
        action, part = name.rsplit('_', 1)
        holder = getattr(module, action)
        return getattr(holder, part) if part in ('Goal', 'Result', 'Feedback') else getattr(holder.Impl, part)
    return getattr(module, name)


def qos_offered_by(publishers, depth: int) -> QoSProfile:
    """The strictest QoS every publisher offers: reliable and latched only where all publishers are.

    A reliable subscriber matches no best-effort publisher, a transient-local one no volatile publisher;
    where all publishers are transient-local, the subscriber also gets what was latched before it came.
    """
    reliable = publishers and all(p.qos_profile.reliability == ReliabilityPolicy.RELIABLE for p in publishers)
    latched = publishers and all(p.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL for p in publishers)
    return QoSProfile(depth=depth,
                      reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE)


def type_description_hash(publishers) -> str:
    """The type hash (RIHS01_...) all publishers agree on, '' when they disagree or say none (as rosbag2 does)."""
    hashes = {str(p.topic_type_hash) for p in publishers} - {'', 'RIHS00_'}
    return hashes.pop() if len(hashes) == 1 else ''


@dataclass
class _Subscription:
    info: TopicInfo
    callback: Callable
    qos: QoSProfile
    handle: object = None
    retiring: list = field(default_factory=list)  # (handle, steady time to destroy it) of replaced subscriptions
    seen: collections.deque = field(default_factory=lambda: collections.deque(maxlen=SEEN_KEPT))


class TopicWatch:
    """on_topic(info, publishers) is called once per new topic; topics of no or several types are skipped."""

    def __init__(self, node, on_topic: Callable, wanted: Sequence[str] = (), scan_period: float = 0.5,
                 depth: int = 100):
        self.node, self.on_topic, self.depth = node, on_topic, depth
        self.wanted = {node.resolve_topic_name(topic) for topic in wanted}
        self.topics: Dict[str, Optional[TopicInfo]] = {}  # None: seen, not usable
        self.subscriptions: Dict[str, _Subscription] = {}
        node.create_timer(scan_period, self.scan)

    def scan(self):
        self._retire()
        for topic, types in self.node.get_topic_names_and_types():
            if topic in self.subscriptions:
                self._follow_publishers(self.subscriptions[topic])
            if topic in self.topics or (self.wanted and topic not in self.wanted) or len(types) != 1:
                continue
            publishers = self.node.get_publishers_info_by_topic(topic)
            if not publishers:
                continue  # only subscribers so far: nothing to take, and no QoS offered to match
            try:
                info = TopicInfo(topic, types[0], schema_text(types[0]), message_class(types[0]))
            except (ImportError, AttributeError, OSError, LookupError, ValueError) as error:
                self.node.get_logger().warning(f'skipping {topic} ({types[0]}): {error}')
                self.topics[topic] = None
                continue
            self.topics[topic] = info
            self.on_topic(info, publishers)

    def subscribe(self, topic: str, callback: Callable):
        """callback(data: bytes, receive_time_ns, send_time_ns) for every message of a topic on_topic reported."""
        info = self.topics[topic]
        qos = qos_offered_by(self.node.get_publishers_info_by_topic(topic), self.depth)
        entry = self.subscriptions[topic] = _Subscription(info, callback, qos)
        entry.handle = self._create(entry)

    def resubscribe(self, topic: str):
        """Subscribe again as before: a latched topic's publishers send what they hold once more."""
        entry = self.subscriptions[topic]
        self.node.destroy_subscription(entry.handle)
        entry.handle = self._create(entry)

    def unsubscribe(self, topic: str):
        entry = self.subscriptions.pop(topic, None)
        if entry is not None:
            for handle in [entry.handle] + [handle for handle, _ in entry.retiring]:
                self.node.destroy_subscription(handle)

    def _create(self, entry: _Subscription):
        clock = self.node.get_clock()

        def receive(data: bytes, message_info: dict):
            if entry.retiring:  # two subscriptions may deliver the same message: take it once
                key = (message_info['source_timestamp'], message_info['publication_sequence_number'])
                if key in entry.seen:
                    return
                entry.seen.append(key)
            # As rosbag2's recorder: the middleware's receive time, or the node's clock under use_sim_time.
            received = (clock.now().nanoseconds if clock.ros_time_is_active
                        else message_info['received_timestamp'])
            entry.callback(data, received, message_info['source_timestamp'])
        return self.node.create_subscription(entry.info.msg_class, entry.info.name, receive, entry.qos, raw=True)

    def _retire(self):
        now = time.monotonic()
        for entry in self.subscriptions.values():
            if entry.retiring and all(deadline <= now for _, deadline in entry.retiring):
                for handle, _ in entry.retiring:
                    self.node.destroy_subscription(handle)
                entry.retiring = []
                entry.seen.clear()

    def _follow_publishers(self, entry: _Subscription):
        publishers = self.node.get_publishers_info_by_topic(entry.info.name)
        if not publishers:
            return  # nobody to match now: keep the subscription as it is
        offered = qos_offered_by(publishers, self.depth)
        asks_more = ((entry.qos.reliability == ReliabilityPolicy.RELIABLE and offered.reliability != entry.qos.reliability)
                     or (entry.qos.durability == DurabilityPolicy.TRANSIENT_LOCAL
                         and offered.durability != entry.qos.durability))
        if asks_more:
            entry.qos = offered
            entry.retiring.append((entry.handle, time.monotonic() + LATCHED_GRACE_S))
            entry.handle = self._create(entry)
            self.node.get_logger().info(f'{entry.info.name}: a publisher offers less, subscribed again as '
                                        f'{offered.reliability.name.lower()}, {offered.durability.name.lower()}')
