"""Benchmark: what the secured lab network costs against the loopback default, measured in one run.

    scripts/ensure_venv.sh && source scripts/ros_env.sh && python bench/dds_profiles.py [--seconds 5]
                                                                         [--rounds 2] [--outsiders 3]

For each DDS choice, localhost (config/dds/fastdds_localhost.xml) and lab (config/dds/fastdds_lab.xml: TLS
over TCP through lab_discovery_server, all on 127.0.0.1 with certificate sets of its own for the server, the
robot and the laptop), a worker process starts controller_node (stamped:=true) as the robot host, waits for
it, then creates its own node as the laptop and measures
- discovery: from creating its node to its cmd_vel publisher matched by the controller and the controller's
  drive_command publisher seen (the lab's server is already running, as in a lab);
- cmd_vel -> drive_command latency at 50 Hz and at 1 kHz, as bench/cmd_latency.py does.
Rounds alternate the two choices so that both see the same machine load. --outsiders N adds a lab round in
which N processes keep trying to join the lab without a certificate (test/dds_probe.py) while the worker
discovers: Fast DDS pauses its accept loop 200 ms after each failed TLS handshake, so outsiders slow down the
discovery of the lab's own hosts. The load average is printed before and after; the last line holds the
figures (medians over the rounds that found the controller; failed_rounds counts the others) and the
lab/localhost ratios.
"""
import argparse
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(REPO / 'bench'), str(REPO / 'test')]
RATES_HZ = (50, 1000)
DISCOVERY_TIMEOUT_S = 60.0


def worker(seconds):
    """One measurement in this process, whose environment chose the DDS profile; prints a JSON line."""
    import rclpy
    from geometry_msgs.msg import TwistStamped
    from msg_defs.msg import DriveCommand
    from rclpy.qos import QoSProfile

    from cmd_latency import measure, stamp_ns

    robot_env = json.loads(os.environ.pop('BENCH_ROBOT_ENV'))
    controller = subprocess.Popen([str(Path(sys.prefix) / 'bin' / 'controller_node'), '--ros-args', '-p',
                                   'stamped:=true'], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                  env=robot_env, text=True)
    try:
        for line in controller.stdout:
            if 'started' in line:
                break
        rclpy.init()
        began = time.monotonic()
        node = rclpy.create_node('dds_profiles_bench')
        latencies, sent_stamps = [], set()

        def on_drive(message):
            stamp = stamp_ns(message.header.stamp)
            if stamp in sent_stamps:
                sent_stamps.discard(stamp)
                latencies.append((node.get_clock().now().nanoseconds - stamp) * 1e-9)

        publisher = node.create_publisher(TwistStamped, 'cmd_vel', QoSProfile(depth=100))
        node.create_subscription(DriveCommand, 'drive_command', on_drive, QoSProfile(depth=1000))
        deadline = began + DISCOVERY_TIMEOUT_S
        while (publisher.get_subscription_count() == 0 or node.count_publishers('drive_command') == 0) \
                and time.monotonic() < deadline:
            rclpy.spin_once(node, timeout_sec=0.005)
        result = {'discovery_s': time.monotonic() - began}
        if time.monotonic() >= deadline:
            result['discovery_s'] = None  # never found each other: a round that failed
            rates = ()
        else:
            measure(node, publisher, sent_stamps, latencies, 50, 1.0)  # warm-up
            rates = RATES_HZ
        for rate in rates:
            sent, ms = measure(node, publisher, sent_stamps, latencies, rate, seconds)
            result[f'{rate}hz'] = {'sent': sent, 'matched': len(ms), 'p50_ms': float(np.percentile(ms, 50)),
                                   'p99_ms': float(np.percentile(ms, 99))} if len(ms) else None
        node.destroy_node()
        rclpy.shutdown()
    finally:
        controller.send_signal(signal.SIGINT)
        try:
            controller.wait(15)
        except subprocess.TimeoutExpired:
            controller.kill()
            controller.wait()
    print(json.dumps(result), flush=True)


def run_worker(laptop_env, robot_env, seconds):
    env = {**laptop_env, 'BENCH_ROBOT_ENV': json.dumps(robot_env)}
    done = subprocess.run([sys.executable, __file__, '--worker', '--seconds', str(seconds)], env=env,
                          stdout=subprocess.PIPE, text=True, timeout=300)
    lines = [line for line in done.stdout.splitlines() if line.startswith('{')]
    if done.returncode or not lines:
        sys.exit(f'dds_profiles: the worker failed (exit {done.returncode})')
    return json.loads(lines[-1])


class Lab:
    """Certificates, a lab_discovery_server and the environments of the robot and the laptop host."""

    def __init__(self, folder: Path):
        from dds_support import free_port, lab_host_env
        from footpad_robot.lab_certs import new_authority, write_authority, write_host

        authority = new_authority()
        write_authority(folder / 'lab', authority)
        for host in ('server', 'robot', 'laptop'):
            write_host(folder / 'lab', authority, host)
        self.hosts = folder / 'lab' / 'hosts'
        self.port = free_port()
        self.server = subprocess.Popen([str(Path(sys.prefix) / 'bin' / 'lab_discovery_server')],
                                       env=lab_host_env(self.hosts / 'server', self.port),
                                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        self.robot_env = lab_host_env(self.hosts / 'robot', self.port)
        self.laptop_env = lab_host_env(self.hosts / 'laptop', self.port)

    def outsiders(self, count, folder: Path):
        """count processes that keep trying to join over TLS without a certificate."""
        from dds_support import Probe, free_port, profile_env, write_intruder_profile

        tls = '<tls><verify_mode><verify>VERIFY_NONE</verify></verify_mode></tls>'
        return [Probe(f'outsider{k}', profile_env(write_intruder_profile(
            folder / f'outsider{k}.xml', self.port, free_port(20000, 30000), tls)), '--seconds', 600,
            '--publish', 'drive_command', log_dir=folder) for k in range(count)]

    def stop(self):
        self.server.send_signal(signal.SIGINT)
        self.server.wait(15)


def summary(results):
    """Medians over the rounds of one choice that found the controller, and how many did not."""
    found = [r for r in results if r['discovery_s'] is not None and all(r.get(f'{rate}hz') for rate in RATES_HZ)]
    figures = {'failed_rounds': len(results) - len(found)}
    if found:
        figures['discovery_s'] = float(np.median([r['discovery_s'] for r in found]))
        for rate in RATES_HZ:
            for key in ('p50_ms', 'p99_ms'):
                figures[f'{rate}hz_{key}'] = float(np.median([r[f'{rate}hz'][key] for r in found]))
    return figures


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[1])
    parser.add_argument('--seconds', type=float, default=5.0, help='measuring time per input rate')
    parser.add_argument('--rounds', type=int, default=2, help='measurements per DDS choice')
    parser.add_argument('--outsiders', type=int, default=3, help='outsiders in the extra lab round (0: none)')
    parser.add_argument('--worker', action='store_true', help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        worker(args.seconds)
        return

    os.environ.setdefault('ROS_DOMAIN_ID', str(101 + os.getpid() % 100))
    localhost_env = {**os.environ, 'FASTRTPS_DEFAULT_PROFILES_FILE': str(REPO / 'config/dds/fastdds_localhost.xml'),
                     'FASTDDS_DEFAULT_PROFILES_FILE': str(REPO / 'config/dds/fastdds_localhost.xml'),
                     'ROS_AUTOMATIC_DISCOVERY_RANGE': 'SYSTEM_DEFAULT'}
    print(f'load_average_1min_before={os.getloadavg()[0]:.2f} cores={os.cpu_count()}', flush=True)
    results = {'localhost': [], 'lab': []}
    with tempfile.TemporaryDirectory(prefix='dds_profiles_') as folder:
        lab = Lab(Path(folder))
        try:
            for round_index in range(args.rounds):
                for choice in ('localhost', 'lab'):
                    env = (localhost_env, localhost_env) if choice == 'localhost' else (lab.laptop_env, lab.robot_env)
                    result = run_worker(*env, args.seconds)
                    results[choice].append(result)
                    print(f'round {round_index + 1} {choice}: {json.dumps(result)}', flush=True)
            if args.outsiders:
                outsiders = lab.outsiders(args.outsiders, Path(folder))
                time.sleep(5.0)  # let them start and begin knocking
                results['lab_with_outsiders'] = [run_worker(lab.laptop_env, lab.robot_env, args.seconds)]
                print(f'lab with {args.outsiders} outsiders: {json.dumps(results["lab_with_outsiders"][0])}',
                      flush=True)
                for outsider in outsiders:
                    outsider.result(stop=True)
        finally:
            lab.stop()
    print(f'load_average_1min_after={os.getloadavg()[0]:.2f}', flush=True)
    figures = {choice: summary(found) for choice, found in results.items()}
    ratios = {key: figures['lab'][key] / figures['localhost'][key] for key in figures['localhost']
              if key != 'failed_rounds' and key in figures['lab']}
    print(' '.join([f'{choice}_{key}={value:.4g}' for choice, found in figures.items() for key, value in found.items()]
                   + [f'lab_over_localhost_{key}={value:.2f}' for key, value in ratios.items()]))


if __name__ == '__main__':
    main()
