"""mocap_emulator: an OptiTrack Motive stand-in for the simulated robots, speaking NatNet 3.0 on 127.0.0.1.

Subscribes the simulator's ground truth (`ground_truth/odom`; with `robots`, `<ns>/ground_truth/odom` each)
and streams each robot as a rigid body (`bodies`, one name per robot) at `rate` frames per second with
`position_noise_m` of noise, Z up or, like Motive's default, Y up (`up_axis`), through
robot_driver.pose.natnet: what libmotioncapture's `optitrack` client, and so mocap_tracker, reads. The command
port is `command_port` (0: a free one, printed). The service `occlude` (std_srvs/Trigger) marks the bodies
untracked for `occlusion_s`, as hidden markers do.
"""
import math
import sys
import threading
import time

import numpy as np
from nav_msgs.msg import Odometry
from rclpy.node import Node
from std_srvs.srv import Trigger

from footpad_robot.node_runner import run_node
from footpad_robot.parameters import ParameterSpec, declare_parameters
from robot_driver.pose.ground_truth import HISTORY_S, GroundTruth, odometry_sample
from robot_driver.pose.mocap import UP_AXES
from robot_driver.pose.natnet import NatNetServer, RigidBodyState

PARAMETERS = [
    ParameterSpec('bodies', 'string[]', 'rigid body name of each robot', read_only=True),
    ParameterSpec('robots', 'string[]', 'robot namespaces (<ns>/ground_truth/odom); empty: ground_truth/odom',
                  read_only=True),
    ParameterSpec('command_port', 'int', 'NatNet command port on 127.0.0.1 (0: a free one)', read_only=True,
                  range=(0, 65535)),
    ParameterSpec('rate', 'double', 'frames per second', read_only=True, range=(1.0, 1000.0)),
    ParameterSpec('up_axis', 'string', 'stream Z up or Y up (Motive\'s default)', read_only=True, choices=UP_AXES),
    ParameterSpec('position_noise_m', 'double', 'position noise of each frame [m]', read_only=True,
                  range=(0.0, 0.01)),
    ParameterSpec('occlusion_s', 'double', 'how long the occlude service hides the bodies [s]', range=(0.01, 60.0)),
]


class MocapEmulator(Node):
    def __init__(self):
        super().__init__('mocap_emulator')
        self.parameters = p = declare_parameters(self, PARAMETERS)
        namespaces = list(p['robots']) or ['']
        if len(p['bodies']) != len(namespaces):
            raise ValueError(f"bodies {list(p['bodies'])}: one name per robot ({len(namespaces)})")
        self.truth = [GroundTruth() for _ in namespaces]
        self.lock = threading.Lock()
        for index, namespace in enumerate(namespaces):
            topic = f'{namespace}/ground_truth/odom' if namespace else 'ground_truth/odom'
            self.create_subscription(Odometry, topic, lambda m, k=index: self._on_truth(k, m), 50)
        self.create_service(Trigger, 'occlude', self._on_occlude)
        self.hidden_until = 0.0
        self.rng = np.random.default_rng(3)
        self.server = NatNetServer({k + 1: name for k, name in enumerate(p['bodies'])}, p['command_port']).start()
        self.stop_event = threading.Event()
        self.thread = threading.Thread(target=self._stream, name='natnet-frames', daemon=True)
        self.thread.start()
        self.get_logger().info(f"mocap_emulator started: NatNet 3.0 on 127.0.0.1:{self.server.command_port} "
                               f"(data port {self.server.data_port}), bodies {list(p['bodies'])} at {p['rate']:g} "
                               f"Hz, {p['up_axis']}")

    def _on_truth(self, index, message):
        sample = odometry_sample(message)
        if sample is not None:
            with self.lock:
                self.truth[index].add(*sample)

    def _on_occlude(self, request, response):
        self.hidden_until = time.time() + self.parameters['occlusion_s']
        response.success, response.message = True, f'bodies hidden for {self.parameters["occlusion_s"]:g} s'
        return response

    def _stream(self):
        p = self.parameters
        period = 1.0 / p['rate']
        while not self.stop_event.wait(period):
            now = time.time()
            states = []
            with self.lock:
                for index, truth in enumerate(self.truth):
                    if truth.received is None or now - truth.received > HISTORY_S:
                        continue
                    x, y, yaw = truth.at([now - truth.lag])[0]
                    x, y = (x, y) + self.rng.normal(0.0, p['position_noise_m'], 2)
                    states.append(self._state(index + 1, x, y, yaw, now < self.hidden_until))
            self.server.send_frame(states, int(now * 1e6))

    def _state(self, body_id, x, y, yaw, hidden):
        half = 0.5 * yaw
        if self.parameters['up_axis'] == 'z_up':
            position, quaternion = (x, y, 0.002), (0.0, 0.0, math.sin(half), math.cos(half))
        else:  # Y up: floor (x, y, z) is mocap (x, z, -y); a yaw about floor z is a rotation about mocap y
            position, quaternion = (x, 0.002, -y), (0.0, math.sin(half), 0.0, math.cos(half))
        return RigidBodyState(body_id, position, quaternion, valid=not hidden)

    def on_shutdown(self):
        self.stop_event.set()
        self.thread.join(timeout=2.0)
        self.server.stop()


def main(args=None) -> int:
    return run_node(MocapEmulator, args)


if __name__ == '__main__':
    sys.exit(main())
