"""Benchmark: what a fleet's odom costs its publisher and its subscribers, as rclpy messages and as bytes.

    scripts/ensure_venv.sh && source scripts/ros_env.sh && nice -n 10 python bench/odom_cost.py \
        [--robots 20] [--rate 100] [--seconds 8] [--rounds 3]

The way sim_node and a fleet host's nodes handle odom, in isolation and in the same run (issue 16), so that
a shared machine's load, which moves the whole stack's figures by more than the change (bench/fleet_cost.py),
weighs on both alike. Each round runs both variants, one after the other, for --seconds each:
- messages: this process publishes each robot's nav_msgs/Odometry (footpad_robot.odometry.odometry_message)
  and one tf2_msgs/TFMessage of them at --rate, as sim_node did before; a child process (a fleet host's
  stand-in) subscribes twice per robot (a controller and a gas sensor) and reads the twist and the position
  from the messages;
- bytes: this process serializes them with footpad_robot.odom_cdr.OdometryBatch and publishes the bytes, as
  sim_node does; the child's subscriptions are raw and read_planar_odometry reads each message.
It prints, per variant, the CPU cores of the publisher and the subscriber (each process's own CPU time over
the wall time) and the messages the subscriber got, then the bytes/messages ratios and the load average.
"""
import argparse
import os
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
CLOCK_TICKS = os.sysconf('SC_CLK_TCK')


def subscriber(robots: int, variant: str):
    """The child: two odom subscriptions per robot until stdin closes; prints what it got."""
    import rclpy
    from nav_msgs.msg import Odometry
    from rclpy.experimental import EventsExecutor

    from footpad_robot.odom_cdr import read_planar_odometry

    got = [0]
    read = []

    def on_message(message):
        got[0] += 1
        read.append((message.pose.pose.position.x, message.twist.twist.linear.x))
        del read[:-1]

    def on_bytes(raw):
        got[0] += 1
        odom = read_planar_odometry(raw)
        read.append((odom.x, odom.forward))
        del read[:-1]

    rclpy.init()
    node = rclpy.create_node('odom_cost_subscriber')
    for k in range(1, robots + 1):
        for _ in range(2):
            node.create_subscription(Odometry, f'/robot{k}/odom', on_bytes if variant == 'bytes' else on_message, 10,
                                     raw=variant == 'bytes')
    executor = EventsExecutor()
    executor.add_node(node)
    done = threading.Event()
    threading.Thread(target=lambda: (sys.stdin.read(), done.set()), daemon=True).start()
    print('ready', flush=True)
    while not done.is_set():
        executor.spin_once(timeout_sec=0.1)
    print(f'got {got[0]}', flush=True)


def cpu_s(pid):
    fields = Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / CLOCK_TICKS


def run_variant(node, variant, args):
    from builtin_interfaces.msg import Time
    from nav_msgs.msg import Odometry
    from tf2_msgs.msg import TFMessage

    from footpad_robot.frames import transform_from_odometry
    from footpad_robot.odom_cdr import OdometryBatch
    from footpad_robot.odometry import odometry_message, planar_covariance

    covariance = planar_covariance(1e-6, 1e-6, 1e-4)
    frames = [(f'robot{k}/odom', f'robot{k}/base_link') for k in range(1, args.robots + 1)]
    publishers = [node.create_publisher(Odometry, f'/robot{k}/odom', 10) for k in range(1, args.robots + 1)]
    tf = node.create_publisher(TFMessage, '/tf', 100)
    child = subprocess.Popen([sys.executable, __file__, '--subscriber', variant, '--robots', str(args.robots)],
                             stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        assert child.stdout.readline().strip() == 'ready'
        deadline = time.monotonic() + 30
        while not all(p.get_subscription_count() == 2 for p in publishers):
            assert time.monotonic() < deadline, 'the subscriber was not discovered'
            time.sleep(0.1)
        batch = OdometryBatch(frames, covariance, covariance)
        messages = [odometry_message(Time(), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), covariance, covariance, odom, base)
                    for odom, base in frames]
        rng = np.random.default_rng(1)
        period, ticks = 1.0 / args.rate, int(args.seconds * args.rate)
        poses, twists = rng.normal(size=(ticks, args.robots, 3)), rng.normal(size=(ticks, args.robots, 3))
        own_start, child_start, wall_start = time.process_time(), cpu_s(child.pid), time.monotonic()
        for tick in range(ticks):
            stamp = Time(sec=1_765_900_000 + tick // 100, nanosec=(tick % 100) * 10_000_000)
            if variant == 'bytes':
                for publisher, data in zip(publishers, batch.encode(stamp.sec, stamp.nanosec, poses[tick], twists[tick])):
                    publisher.publish(data)
                tf.publish(batch.tf())
            else:
                for publisher, message, pose, twist in zip(publishers, messages, poses[tick].tolist(),
                                                           twists[tick].tolist()):
                    odometry_message(stamp, pose, twist, frame_id=message.header.frame_id,
                                     child_frame_id=message.child_frame_id, message=message)
                    publisher.publish(message)
                tf.publish(TFMessage(transforms=[transform_from_odometry(m) for m in messages]))
            time.sleep(max(0.0, wall_start + (tick + 1) * period - time.monotonic()))
        wall = time.monotonic() - wall_start
        result = {'publisher_cores': (time.process_time() - own_start) / wall,
                  'subscriber_cores': (cpu_s(child.pid) - child_start) / wall}
        child.stdin.close()
        result['received'] = int(child.stdout.readline().split()[1]) / (2 * args.robots * ticks)
        child.wait(10)
        return result
    finally:
        if child.poll() is None:
            child.kill()
        for publisher in publishers + [tf]:
            node.destroy_publisher(publisher)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--robots', type=int, default=20)
    parser.add_argument('--rate', type=float, default=100.0, help='odom messages per robot per second [Hz]')
    parser.add_argument('--seconds', type=float, default=8.0, help='measuring window per variant [s]')
    parser.add_argument('--rounds', type=int, default=3)
    parser.add_argument('--subscriber', choices=('messages', 'bytes'), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.subscriber:
        return subscriber(args.robots, args.subscriber)

    import rclpy

    print(f'load average {os.getloadavg()}, ROS_DOMAIN_ID={os.environ.get("ROS_DOMAIN_ID")}', flush=True)
    rclpy.init()
    node = rclpy.create_node('odom_cost_publisher')
    results = {'messages': [], 'bytes': []}
    try:
        for round_ in range(1, args.rounds + 1):
            for variant in ('messages', 'bytes'):
                result = run_variant(node, variant, args)
                results[variant].append(result)
                print(f'round={round_} variant={variant} ' + ' '.join(f'{k}={v:.3f}' for k, v in result.items())
                      + f' load={os.getloadavg()[0]:.2f}', flush=True)
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    for key in ('publisher_cores', 'subscriber_cores'):
        ratios = [b[key] / m[key] for m, b in zip(results['messages'], results['bytes'])]
        print(f'{key}_ratio (bytes/messages, per round) ' + ' '.join(f'{r:.3f}' for r in ratios))
    print(f'load average {os.getloadavg()}')


if __name__ == '__main__':
    sys.exit(main())
