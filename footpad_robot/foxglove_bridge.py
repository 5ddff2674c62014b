"""foxglove_bridge: the stack live in Foxglove, as ROS's foxglove_bridge serves it, on the Foxglove SDK.

Serves every ROS topic (or the `topics` given) as a channel of the SDK's WebSocket server on `host`:`port`
(ws://127.0.0.1:8765 by default; another interface only when `host` names it). Each channel carries the
topic's CDR bytes as they arrive (message encoding `cdr`) with its type's ros2msg schema (the recorder's
schemas, footpad_robot.topic_watch), so Foxglove decodes everything and draws /tf, odom, MarkerArray (the
robot, its pads coloured by bias, the reference path, the gas spots, the leak estimate, the plume) and Path in
its 3D panel natively. config/foxglove/footpad_robot.json is a layout for it.

A ROS topic is subscribed only while some client subscribes to its channel, so an idle bridge costs the DDS
discovery alone. A latched topic (all publishers transient-local: /tf_static, plans) is subscribed again for
each new client, so the publishers send it what they hold. The SDK calls the listener from its own threads;
the subscriptions change on the node's thread, which a guard condition wakes. Under use_sim_time the server
also sends clients the ROS time (/clock), so Foxglove's clock follows the simulation.
"""
import ipaddress
import queue
import sys

import foxglove
from foxglove import Channel, Schema
from foxglove.websocket import Capability
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy

from footpad_robot.diagnostics import OK, DiagnosticsPublisher
from footpad_robot.node_runner import run_node
from footpad_robot.parameters import ParameterSpec, declare_parameters
from footpad_robot.topic_watch import TopicWatch

PARAMETERS = [
    ParameterSpec('host', 'string', "address to listen on: 127.0.0.1 (this machine only) or, to serve a network, "
                  "that interface's address (0.0.0.0: every interface)", read_only=True),
    ParameterSpec('port', 'int', 'TCP port of the WebSocket server (0: any free port, printed at start)',
                  read_only=True, range=(0, 65535)),
    ParameterSpec('topics', 'string[]', 'topics to serve; empty: every topic', read_only=True),
    ParameterSpec('scan_period', 'double', 'how often to look for new topics [s]', read_only=True,
                  range=(0.05, 10.0)),
    ParameterSpec('queue_depth', 'int', "messages each ROS subscription queues (the SDK's own per-client buffer "
                  'drops the oldest when a client is slow)', read_only=True, range=(1, 1000)),
]
TIME_PERIOD_S = 0.1  # how often clients get the ROS time under use_sim_time


class SubscriptionListener(foxglove.websocket.ServerListener):
    """The SDK's callbacks (its threads) -> requests for the node's thread."""

    def __init__(self, requests: queue.SimpleQueue, wake):
        self.requests, self.wake = requests, wake

    def on_subscribe(self, client, channel):
        self.requests.put(('subscribe', channel.topic, client.id))
        self.wake()

    def on_unsubscribe(self, client, channel):
        self.requests.put(('unsubscribe', channel.topic, client.id))
        self.wake()


class FoxgloveBridge(Node):
    def __init__(self):
        super().__init__('foxglove_bridge')
        self.p = p = declare_parameters(self, PARAMETERS)
        try:
            loopback = ipaddress.ip_address(p['host']).is_loopback
        except ValueError:
            raise ValueError(f"host={p['host']!r} refused: an IP address is expected, e.g. 127.0.0.1") from None
        self.foxglove_context = foxglove.Context()
        self.channels = {}     # topic -> foxglove Channel
        self.viewers = {}      # topic -> ids of the Foxglove clients subscribed to it
        self.forwarded = 0
        self.requests = queue.SimpleQueue()
        self.wake = self.create_guard_condition(self.handle_requests)
        sim_time = self.get_parameter('use_sim_time').value
        try:
            self.server = foxglove.start_server(
                name='footpad_robot', host=p['host'], port=p['port'], context=self.foxglove_context,
                capabilities=[Capability.Time] if sim_time else [],
                server_listener=SubscriptionListener(self.requests, self.wake.trigger))
        except RuntimeError as error:  # the SDK's FoxgloveError: the address is taken or not this machine's
            raise OSError(f"cannot serve on {p['host']}:{p['port']}: {error} (port:=0 takes any free port)") from None
        if sim_time:
            self.create_timer(TIME_PERIOD_S, self.broadcast_time)
        self.watch = TopicWatch(self, self.advertise, p['topics'], p['scan_period'], depth=p['queue_depth'])
        self.diagnostics = DiagnosticsPublisher(self)
        self.create_timer(1.0, self.publish_diagnostics)
        self.watch.scan()
        self.url = f"ws://{p['host']}:{self.server.port}"
        self.get_logger().info(f'foxglove_bridge started: serving {self.url}'
                               + ('' if loopback else f' (beyond this machine: {p["host"]} is not loopback)'))

    def advertise(self, info, _publishers):
        self.channels[info.name] = Channel(
            info.name, message_encoding='cdr', context=self.foxglove_context,
            schema=Schema(name=info.type_name, encoding='ros2msg', data=info.schema.encode()))

    def handle_requests(self):
        while True:
            try:
                action, topic, client = self.requests.get_nowait()
            except queue.Empty:
                return
            if topic not in self.channels:
                continue
            clients = self.viewers.setdefault(topic, set())
            if action == 'subscribe' and not clients:
                clients.add(client)
                self.watch.subscribe(topic, self.forwarder(self.channels[topic]))
                self.get_logger().info(f'a client subscribed to {topic}: subscribing in ROS')
            elif action == 'subscribe' and client not in clients:
                clients.add(client)
                if self.watch.subscriptions[topic].qos.durability == DurabilityPolicy.TRANSIENT_LOCAL:
                    self.watch.resubscribe(topic)
            elif action == 'unsubscribe' and client in clients:
                clients.discard(client)
                if not clients:
                    self.watch.unsubscribe(topic)
                    self.get_logger().info(f'no client left on {topic}: unsubscribed in ROS')

    def forwarder(self, channel):
        def forward(data: bytes, received_ns: int, _sent_ns: int):
            channel.log(data, log_time=received_ns)
            self.forwarded += 1
        return forward

    def broadcast_time(self):
        self.server.broadcast_time(self.get_clock().now().nanoseconds)

    def publish_diagnostics(self):
        subscribed = sorted(self.watch.subscriptions)
        self.diagnostics.publish(OK, f'serving {self.url}: {len(self.channels)} topics, {len(subscribed)} subscribed',
                                 {'url': self.url, 'topics': len(self.channels), 'subscribed': ' '.join(subscribed),
                                  'messages_forwarded': self.forwarded})

    def on_shutdown(self):
        self.server.stop()


def main(args=None) -> int:
    return run_node(FoxgloveBridge, args)


if __name__ == '__main__':
    sys.exit(main())
