"""Benchmark: what a simulated fleet costs, idle and driving, in each process layout of scripts/run_sim.sh.

    scripts/ensure_venv.sh && source scripts/ros_env.sh && nice -n 10 python bench/fleet_cost.py \
        [--robots 1,5,10,20] [--layouts default] [--warmup 15] [--idle 20] [--drive 20]

For each layout and fleet size N it starts `scripts/run_sim.sh --robots N --layout L` in this process's ROS
domain, waits until every robot's driver publishes `actuation` and its controller answers on `drive_command`,
lets it settle for --warmup seconds, and then measures, summed over the script and every process it started:
- idle: CPU cores used over --idle seconds with no cmd_vel (utime + stime from /proc, over the wall time);
- memory at the end of the idle window: resident set (RSS, the sum of each process's own, as `ps` shows it) and
  proportional set (PSS: shared pages split between the processes sharing them, so libraries count once);
- driving: CPU cores over --drive seconds while this process sends every robot cmd_vel at 20 Hz, the odom rate
  of the slowest robot as it arrives here, and the distance the least-moved robot went;
- stopping: SIGTERM to the script while every robot drives: when the last robot's actuation said enable=false
  (its driver's off; a driver that dies silently instead shows as the time its actuation publisher vanished) and
  when the last process was gone.
`processes` is today's layout (one process per node); `fleet` hosts every robot's driver, controller and gas
sensor in one process. The last line holds fleet/processes ratios per N. The machine is shared: the load average
is printed with every configuration, and this process's own work (20 Hz x N cmd_vel out, 100 Hz x N odom in)
runs beside what is measured.
"""
import argparse
import math
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import rclpy
from geometry_msgs.msg import Twist
from msg_defs.msg import DriveCommand
from nav_msgs.msg import Odometry
from rclpy.qos import QoSProfile
from rclpy.serialization import deserialize_message

ROOT = Path(__file__).resolve().parent.parent
CLOCK_TICKS = os.sysconf('SC_CLK_TCK')
PAGE_KB = os.sysconf('SC_PAGE_SIZE') // 1024
CMD_VEL_RATE_HZ = 20.0


def descendants(root_pid):
    """root_pid and every process below it."""
    parents = {}
    for entry in Path('/proc').iterdir():
        if entry.name.isdigit():
            try:
                parents[int(entry.name)] = int((entry / 'stat').read_text().rsplit(')', 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                continue
    found, frontier = [root_pid], [root_pid]
    while frontier:
        frontier = [pid for pid, parent in parents.items() if parent in frontier]
        found += frontier
    return found


def cpu_ticks(pids):
    """{pid: utime + stime} (for the script itself also its reaped children: the `sleep`s of its loop)."""
    ticks = {}
    for index, pid in enumerate(pids):
        try:
            fields = Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()
        except OSError:
            continue
        ticks[pid] = int(fields[11]) + int(fields[12]) + (int(fields[13]) + int(fields[14]) if index == 0 else 0)
    return ticks


def memory_mb(pids):
    """(RSS, PSS) summed over pids [MB]."""
    rss = pss = 0
    for pid in pids:
        try:
            rss += int(Path(f'/proc/{pid}/statm').read_text().split()[1]) * PAGE_KB
            for line in Path(f'/proc/{pid}/smaps_rollup').read_text().splitlines():
                if line.startswith('Pss:'):
                    pss += int(line.split()[1])
        except OSError:
            continue
    return rss / 1024, pss / 1024


def cores_over(script_pid, seconds, during=None):
    """CPU cores the script's process tree used over `seconds` of wall time; during() is called meanwhile."""
    pids = descendants(script_pid)
    before, start = cpu_ticks(pids), time.monotonic()
    end = start + seconds
    while time.monotonic() < end:
        if during is not None:
            during(end)
        else:
            time.sleep(min(0.2, max(0.0, end - time.monotonic())))
    after, wall = cpu_ticks(pids), time.monotonic() - start
    used = sum(after[pid] - before[pid] for pid in after if pid in before)
    return used / CLOCK_TICKS / wall, len(pids)


class FleetWatch:
    """This process's view of the fleet: cmd_vel out, odom and actuation in, for robots 1..N."""

    def __init__(self, node, executor, robots):
        self.node, self.executor = node, executor
        self.namespaces = [f'/robot{k}' for k in range(1, robots + 1)] if robots > 1 else ['']
        self.odom_count = [0] * len(self.namespaces)
        self.last_odom = [None] * len(self.namespaces)
        self.off_at = [None] * len(self.namespaces)  # first enable=false actuation after stop_watch_from
        self.stop_watch_from = math.inf
        self.entities = []
        self.cmd_vel = []
        for index, namespace in enumerate(self.namespaces):
            self.entities.append(node.create_subscription(
                Odometry, f'{namespace}/odom', lambda raw, i=index: self._on_odom(i, raw), QoSProfile(depth=200),
                raw=True))
            self.entities.append(node.create_subscription(
                DriveCommand, f'{namespace}/actuation', lambda message, i=index: self._on_actuation(i, message),
                QoSProfile(depth=50)))
            self.cmd_vel.append(node.create_publisher(Twist, f'{namespace}/cmd_vel', 10))
        self.drive = Twist()
        self.drive.linear.x = 0.05
        self.drive.angular.z = 0.5

    def _on_odom(self, index, raw):
        self.odom_count[index] += 1
        self.last_odom[index] = raw

    def _on_actuation(self, index, message):
        if not message.enable and self.off_at[index] is None and time.monotonic() >= self.stop_watch_from:
            self.off_at[index] = time.monotonic()

    def spin_for(self, seconds):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.executor.spin_once(timeout_sec=min(0.02, max(0.0, end - time.monotonic())))

    def ready(self):
        """Every robot's driver publishes actuation and its controller listens on cmd_vel."""
        return all(self.node.count_publishers(f'{ns}/actuation') > 0 and self.node.count_publishers(f'{ns}/odom') > 0
                   and publisher.get_subscription_count() > 0 for ns, publisher in zip(self.namespaces, self.cmd_vel))

    def positions(self):
        poses = []
        for raw in self.last_odom:
            position = deserialize_message(raw, Odometry).pose.pose.position if raw is not None else None
            poses.append(None if position is None else (position.x, position.y))
        return poses

    def driving(self, until):
        """Send every robot cmd_vel at CMD_VEL_RATE_HZ until `until` (monotonic), spinning between sends."""
        next_send = time.monotonic()
        while time.monotonic() < until:
            if time.monotonic() >= next_send:
                for publisher in self.cmd_vel:
                    publisher.publish(self.drive)
                next_send += 1.0 / CMD_VEL_RATE_HZ
            self.executor.spin_once(timeout_sec=max(0.0, min(next_send, until) - time.monotonic()))

    def close(self):
        for entity in self.entities:
            self.node.destroy_subscription(entity)
        for publisher in self.cmd_vel:
            self.node.destroy_publisher(publisher)


def measure(layout, robots, args, node, executor):
    logs = Path(tempfile.mkdtemp(prefix=f'fleet_cost_{layout}_{robots}_'))
    command = [str(ROOT / 'scripts' / 'run_sim.sh'), '--robots', str(robots), '--logs', str(logs)]
    if layout != 'default':  # 'default': what run_sim.sh picks for this N
        command += ['--layout', layout]
    script = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=open(logs / 'script.err', 'w'),
                              start_new_session=True)
    watch = FleetWatch(node, executor, robots)
    result = {'layout': layout, 'robots': robots}
    try:
        started = time.monotonic()
        while not watch.ready():
            if script.poll() is not None:
                raise RuntimeError(f'run_sim.sh exited with {script.returncode}: {(logs / "script.err").read_text()}')
            if time.monotonic() - started > args.start_timeout:
                raise RuntimeError(f'{layout} x {robots}: not ready after {args.start_timeout:g} s (logs: {logs})')
            watch.spin_for(0.2)
        result['start_s'] = time.monotonic() - started
        watch.spin_for(args.warmup)
        result['load'] = os.getloadavg()[0]
        result['idle_cores'], result['processes'] = cores_over(
            script.pid, args.idle, during=lambda end: watch.spin_for(min(0.2, max(0.0, end - time.monotonic()))))
        result['rss_mb'], result['pss_mb'] = memory_mb(descendants(script.pid))
        watch.driving(time.monotonic() + 2.0)  # get every robot going
        start_poses = watch.positions()
        counts = list(watch.odom_count)
        drive_start = time.monotonic()
        result['drive_cores'], _ = cores_over(script.pid, args.drive, during=watch.driving)
        span = time.monotonic() - drive_start
        result['odom_hz_min'] = min(now - then for now, then in zip(watch.odom_count, counts)) / span
        moved = [math.dist(a, b) if a and b else 0.0 for a, b in zip(watch.positions(), start_poses)]
        result['moved_min_mm'] = min(moved) * 1e3
        # Stopping while driving.
        pids = descendants(script.pid)
        watch.stop_watch_from = time.monotonic()
        sigterm_at = time.monotonic()
        os.kill(script.pid, signal.SIGTERM)
        while time.monotonic() - sigterm_at < args.stop_timeout:
            watch.driving(time.monotonic() + 0.05)
            for index, namespace in enumerate(watch.namespaces):
                if watch.off_at[index] is None and node.count_publishers(f'{namespace}/actuation') == 0:
                    watch.off_at[index] = time.monotonic()
            if script.poll() is not None and not any(Path(f'/proc/{pid}').exists() for pid in pids):
                break
        result['stop_all_gone_s'] = time.monotonic() - sigterm_at
        offs = [at - sigterm_at if at is not None else math.inf for at in watch.off_at]
        result['stop_drivers_off_s'] = max(offs)
        result['exit_code'] = script.poll()
    finally:
        watch.close()
        if script.poll() is None:
            for pid in reversed(descendants(script.pid)):
                try:
                    os.kill(pid, signal.SIGKILL)
                except OSError:
                    pass
            script.wait()
    return result


def line(result):
    keys = ('layout', 'robots', 'processes', 'start_s', 'idle_cores', 'drive_cores', 'rss_mb', 'pss_mb', 'odom_hz_min',
            'moved_min_mm', 'stop_drivers_off_s', 'stop_all_gone_s', 'exit_code', 'load')
    return ' '.join(f'{key}={result[key]:.3f}' if isinstance(result.get(key), float) else f'{key}={result.get(key)}'
                    for key in keys)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--robots', default='1,5,10,20', help='fleet sizes, comma-separated')
    parser.add_argument('--layouts', default='default', help="run_sim.sh --layout values ('default': none)")
    parser.add_argument('--warmup', type=float, default=15.0, help='settling time after start [s]')
    parser.add_argument('--idle', type=float, default=20.0, help='idle measuring window [s]')
    parser.add_argument('--drive', type=float, default=20.0, help='driving measuring window [s]')
    parser.add_argument('--start-timeout', type=float, default=300.0, help='longest wait for a stack to start [s]')
    parser.add_argument('--stop-timeout', type=float, default=60.0, help='longest wait for a stack to stop [s]')
    args = parser.parse_args()
    sizes = [int(size) for size in args.robots.split(',')]
    layouts = args.layouts.split(',')

    print(f'load average {os.getloadavg()}, ROS_DOMAIN_ID={os.environ.get("ROS_DOMAIN_ID")}', flush=True)
    rclpy.init()
    node = rclpy.create_node('fleet_cost_bench')
    from rclpy.experimental import EventsExecutor  # this process receives 100 Hz x N odom: the lighter executor
    executor = EventsExecutor()
    executor.add_node(node)
    results = {}
    try:
        for robots in sizes:
            for layout in layouts:
                try:
                    result = measure(layout, robots, args, node, executor)
                except RuntimeError as error:  # one layout not starting on a loaded machine: still measure the rest
                    print(f'layout={layout} robots={robots} failed: {error} load={os.getloadavg()[0]:.3f}', flush=True)
                    continue
                results[layout, robots] = result
                print(line(result), flush=True)
    finally:
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown()
    if len(layouts) == 2:
        base, other = layouts
        print(' '.join(
            f'n{robots}_{key}_ratio={results[other, robots][key] / results[base, robots][key]:.3f}'
            for robots in sizes for key in ('idle_cores', 'drive_cores', 'rss_mb')
            if (base, robots) in results and (other, robots) in results and results[base, robots][key]))
    print(f'load average {os.getloadavg()}')


if __name__ == '__main__':
    sys.exit(main())
