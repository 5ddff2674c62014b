"""Hardware-in-the-loop endurance run (issue 12): how far the untethered robot gets on one battery, Fig. S16.

Run from a shell that sourced scripts/ros_env.sh:  python bench/hil_endurance.py [--time-scale 60]
board_emulator (the board's firmware, its battery drained --time-scale times faster) <- driver_node (real mode,
board) <- drive_command 500 Vpp, 410 Hz square, no bias (the board's fixed drive of Section 8), and sim_node
(the untethered preset) driven by driver_node's `actuation`: what the board reports it puts out, which sags
and dies with the battery below 3.3 V. The run ends when the board's output has been dead for a second.
The simulator runs in real time while the battery lives time-scale times faster, so the distance over the
battery's life is the simulated distance times the time scale. Compared with the paper's 31 m in 19 min
(Fig. S16, 27.2 mm/s on average without the sensor), and, as the baseline of the same run, with the robot's
own speed at full output kept for the whole battery life. Prints figures, the preset's commit and the load.
"""
import argparse
import math
import os
import random
import signal
import subprocess
import time
from pathlib import Path

os.environ.setdefault('ROS_DOMAIN_ID', str(random.randint(120, 200)))

import rclpy  # noqa: E402  (after the domain is chosen)
from diagnostic_msgs.msg import DiagnosticArray  # noqa: E402
from msg_defs.msg import DriveCommand  # noqa: E402
from nav_msgs.msg import Odometry  # noqa: E402


REPO = Path(__file__).resolve().parent.parent
PAPER_DISTANCE_M = 31.0
PAPER_LIFE_S = 19 * 60.0
DEAD_VPP = 1.0  # below this the board's output counts as dead


def preset_commit(robot):
    path = f'config/robots/{robot}.yaml'
    found = subprocess.run(['git', '-C', str(REPO), 'log', '-1', '--format=%h %cs', '--', path], capture_output=True,
                           text=True)
    return f'{path} at {found.stdout.strip() or "(not in git)"}'


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--time-scale', type=float, default=60.0, help='battery drain speed-up of board_emulator')
    parser.add_argument('--robot', default='untethered')
    parser.add_argument('--substrate', default='paper')
    args = parser.parse_args()
    board = subprocess.Popen(['board_emulator', '--tcp', '0', '--time-scale', str(args.time_scale)],
                             stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    url = board.stdout.readline().strip()
    nodes = [subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL) for command in (
        ['driver_node', '--ros-args', '-p', 'autostart:=true', '-p', 'mode:=real', '-p', 'device:=board',
         '-p', f'port:={url}'],
        ['sim_node', '--ros-args', '-p', f'robot:={args.robot}', '-p', f'substrate:={args.substrate}'])]
    rclpy.init()
    node = rclpy.create_node('hil_endurance')
    track, actuation, sim_values = [], [], {}
    node.create_subscription(Odometry, 'odom', lambda m: track.append(
        (time.monotonic(), m.pose.pose.position.x, m.pose.pose.position.y)), 50)
    node.create_subscription(DriveCommand, 'actuation', lambda m: actuation.append(
        (time.monotonic(), m.ac_amplitude_vpp, m.enable)), 50)
    node.create_subscription(DiagnosticArray, 'diagnostics', lambda m: sim_values.update(
        {v.key: v.value for status in m.status if 'sim_node' in status.name for v in status.values}), 50)
    command = node.create_publisher(DriveCommand, 'drive_command', 10)
    drive = DriveCommand(ac_amplitude_vpp=500.0, frequency_hz=410.0, bias_v=0.0, waveform='square', enable=True)
    node.create_timer(0.05, lambda: command.publish(drive))
    try:
        started = time.monotonic()
        deadline = started + 120.0 + 2.0 * PAPER_LIFE_S / args.time_scale
        while time.monotonic() < deadline and not any(vpp >= 499.0 for _, vpp, _ in actuation):
            rclpy.spin_once(node, timeout_sec=0.02)
        on_at = next(t for t, vpp, _ in actuation if vpp >= 499.0)
        dead_at = None
        while time.monotonic() < deadline:
            rclpy.spin_once(node, timeout_sec=0.02)
            # dead: the board still on, its output collapsed (an off is a dropout of the link, not the battery)
            recent = [(vpp, enable) for t, vpp, enable in actuation if t > time.monotonic() - 1.0]
            if recent and all(enable and vpp < DEAD_VPP for vpp, enable in recent):
                dead_at = next(t for t, vpp, enable in actuation if t > on_at and enable and vpp < DEAD_VPP)
                break
        if dead_at is None:
            raise RuntimeError('the battery did not die within the run')
    finally:
        for process in nodes:
            process.send_signal(signal.SIGINT)
        for process in nodes:
            process.wait(10)
        board.send_signal(signal.SIGTERM)
        board.wait(5)
        node.destroy_node()
        rclpy.shutdown()

    def path_length(since, until):
        points = [(x, y) for t, x, y in track if since <= t <= until]
        return sum(math.dist(a, b) for a, b in zip(points, points[1:]))

    sag_at = next(t for t, vpp, enable in actuation if t > on_at and enable and vpp < 0.9 * 500.0)  # "operation time"
    dropouts = sum(1 for (_, _, before), (t, _, after) in zip(actuation, actuation[1:]) if on_at < t and before
                   and not after)
    scale = args.time_scale
    distance, operating = path_length(on_at, dead_at) * scale, path_length(on_at, sag_at) * scale
    full_speed = operating / scale / (sag_at - on_at)  # [m/s] while the board holds 500 Vpp
    print(f'{args.robot} on {args.substrate}, 500 Vpp 410 Hz square, board battery x{scale:g}: output above 450 Vpp '
          f'for {(sag_at - on_at) * scale / 60:.1f} min, dead (< {DEAD_VPP:g} Vpp) after {(dead_at - on_at) * scale / 60:.1f}'
          f' min; distance {operating:.2f} m until the sag, {distance:.2f} m until dead (paper: {PAPER_DISTANCE_M:.0f} m '
          f'in {PAPER_LIFE_S / 60:.0f} min; ratio {distance / PAPER_DISTANCE_M:.3f}); speed while the '
          f'board holds 500 Vpp {1000 * full_speed:.2f} mm/s (paper 27.2 mm/s average); that speed for the same life '
          f'(baseline): '
          f'{full_speed * (dead_at - on_at) * scale:.2f} m')
    print(f'dropouts of the board output during the run: {dropouts}; sim_node skipped '
          f'{sim_values.get("skipped_s", "?")} s of simulated time (behind real time), measured real-time factor '
          f'{sim_values.get("real_time_factor_measured", "?")}: both should be 0 and 1 for a clean number')
    print(f'preset: {preset_commit(args.robot)}; load average: {" ".join(f"{x:.2f}" for x in os.getloadavg())}')


if __name__ == '__main__':
    main()
