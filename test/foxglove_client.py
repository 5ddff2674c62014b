"""A Foxglove WebSocket client for the tests, as much of the protocol as they need (websockets, rosbags)."""
import contextlib
import json
import struct
import time

from rosbags.typesys import Stores, get_types_from_msg, get_typestore
from websockets.sync.client import connect

SUBPROTOCOL = 'foxglove.sdk.v1'
MESSAGE_DATA = 0x01  # binary opcode of a message on a subscription


class FoxgloveClient:
    """The client side of the protocol, as much as a test needs: channels advertised, subscribe, messages."""

    def __init__(self, socket):
        self.socket = socket
        self.channels = {}  # topic -> advertised channel
        self.subscriptions = {}  # subscription id -> topic
        self.typestore = get_typestore(Stores.ROS2_JAZZY)

    def _handle(self, frame):
        """A text frame updates the channels; a message frame comes back as (topic, log time, payload)."""
        if isinstance(frame, str):
            message = json.loads(frame)
            if message['op'] == 'advertise':
                self.channels.update({channel['topic']: channel for channel in message['channels']})
            return None
        opcode, subscription, log_time = struct.unpack_from('<BIQ', frame)
        assert opcode == MESSAGE_DATA, opcode
        return self.subscriptions[subscription], log_time, frame[13:]

    def wait_for_channel(self, topic, timeout=20.0):
        deadline = time.monotonic() + timeout
        while topic not in self.channels:
            assert time.monotonic() < deadline, f'{topic} not advertised; channels: {sorted(self.channels)}'
            try:
                self._handle(self.socket.recv(timeout=0.5))
            except TimeoutError:
                pass
        return self.channels[topic]

    def subscribe(self, topic, subscription_id):
        channel = self.wait_for_channel(topic)
        self.subscriptions[subscription_id] = topic
        self.typestore.register(get_types_from_msg(channel['schema'], channel['schemaName']))
        self.socket.send(json.dumps({'op': 'subscribe',
                                     'subscriptions': [{'id': subscription_id, 'channelId': channel['id']}]}))

    def next_message(self, timeout=10.0, poke=lambda: None):
        """The next message on any subscription, decoded: (topic, message); poke() runs while waiting."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            poke()
            try:
                received = self._handle(self.socket.recv(timeout=0.1))
            except TimeoutError:
                continue
            if received:
                topic, _, payload = received
                channel = self.channels[topic]
                assert channel['encoding'] == 'cdr' and channel['schemaEncoding'] == 'ros2msg'
                return topic, self.typestore.deserialize_cdr(payload, channel['schemaName'])
        raise AssertionError(f'no message within {timeout} s')


@contextlib.contextmanager
def foxglove_client(port: int):
    with connect(f'ws://127.0.0.1:{port}', subprotocols=[SUBPROTOCOL], open_timeout=10) as socket:
        yield FoxgloveClient(socket)
