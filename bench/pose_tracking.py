"""Camera in the loop, over real DDS: tracker accuracy and latency, closed-loop tracking, the emulator's rate.

    scripts/ensure_venv.sh && source scripts/ros_env.sh && python bench/pose_tracking.py \
        [--camera-config emulated_overhead] [--fps 60] [--paths figure8_50mm] [--survey] [--video-fps 30]

Starts sim_node (its odom remapped to ground_truth/odom), camera_emulator (serving HTTP MJPEG on 127.0.0.1),
pose_tracker (reading that stream with OpenCV, as it reads an IP camera; capture_stamp frame_clock, so each
odom carries the frame's true capture time), driver_node (sim), controller_node (feedback on) and
path_follower, which see only the tracked `odom`, in a ROS domain of its own (200 + pid % 30). For each path
(follow_path), and with --survey for the gas survey (gas_sensor_node + gas_survey, 5 s dwell), it records
`odom` and `ground_truth/odom` and prints:

* tracker accuracy: position and heading RMS of odom against what the camera saw at the same capture instants
  (camera_emulator's ground_truth/camera);
* latency capture -> odom publish: from each odom's DDS source timestamp (the publish) minus its stamp (the
  frame clock's capture time), and pose_tracker's own figure over its last 600 frames (diagnostics);
* closed loop: the RMS cross-track error the follower reports (on tracked odom) and that of the true path
  (ground truth against the reference path);
* the emulator's measured frame rate and its render and encode times, and the tracker's frame rate.

sim_node, camera_emulator and pose_tracker run at realtime_priority 40 (SCHED_FIFO) with the DDS profile
without shared memory, as scripts/run_sim.sh --camera runs them; with --realtime-priority P1 P2 ... at each in
turn (a stack each; 0: normal scheduling), and the capture -> odom figures of each are printed against the
last's.

With --video-fps, the ground truth of the first path is rendered again offline into a video file at that rate
and tracked from the file (robot_driver.pose.frame_source, as pose_tracker replays one): the accuracy on a
recorded video at a lower frame rate. The load average is printed beside the figures.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import Odometry
from nav_msgs.msg import Path as PathMessage
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from std_srvs.srv import Trigger

from robot_control.path_files import yaw_of
from robot_driver.pose.camera_model import load_camera
from robot_driver.pose.frame_source import FrameSource
from robot_driver.pose.markers import load_marker_spec
from robot_driver.pose.render import render_video
from robot_driver.pose.tracker import PoseTracker

LOG_DIR = Path('.')
VIDEO_MAX_S = 20.0  # the video run renders at most this much of the first path (a figure-8 takes about 12 s)
STOP_ORDER = ('gas_survey', 'gas_sensor_node', 'path_follower', 'controller_node', 'driver_node', 'pose_tracker',
              'camera_emulator', 'sim_node')


def realtime_environment():
    """This environment with the DDS profile of real-time nodes (config/dds/fastdds_localhost_realtime.xml), where
    DDS is kept on this machine."""
    env = dict(os.environ)
    profile = env.get('FASTRTPS_DEFAULT_PROFILES_FILE', '')
    if profile.endswith('config/dds/fastdds_localhost.xml'):
        env['FASTRTPS_DEFAULT_PROFILES_FILE'] = env['FASTDDS_DEFAULT_PROFILES_FILE'] = profile[:-4] + '_realtime.xml'
    return env


def stamp_s(stamp):
    return stamp.sec + stamp.nanosec * 1e-9


class Stack:
    def __init__(self, log_dir: Path):
        self.log_dir, self.processes = log_dir, {}

    def start(self, name, *args, env=None):
        log = open(self.log_dir / f'{name}.log', 'wb')
        self.processes[name] = subprocess.Popen([name, *args], stdout=log, stderr=subprocess.STDOUT,
                                                start_new_session=True, env=env)

    def log(self, name):
        return (self.log_dir / f'{name}.log').read_text(errors='replace')

    def wait_started(self, timeout=90.0):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if all('started' in self.log(name) for name in self.processes):
                return
            dead = [name for name, process in self.processes.items() if process.poll() is not None]
            if dead:
                raise RuntimeError(f'{dead} died: see {self.log_dir}')
            time.sleep(0.2)
        raise RuntimeError(f'the stack did not start within {timeout} s: see {self.log_dir}')

    def stop(self):
        for name in STOP_ORDER:
            process = self.processes.get(name)
            if process is None or process.poll() is not None:
                continue
            process.send_signal(2)
            try:
                process.wait(10)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()


class Probe:
    """Records tracked odom (with its arrival time), the ground truth, the reference path and diagnostics."""

    def __init__(self):
        self.node = rclpy.create_node('pose_tracking_bench')
        self.odom, self.truth, self.seen, self.path, self.status = [], [], [], None, {}
        # With the message's DDS source timestamp (when pose_tracker published it): capture -> publish, whatever
        # this process's own scheduling.
        self.node.create_subscription(Odometry, 'odom', lambda m, info: self.odom.append(
            (info['source_timestamp'] * 1e-9, m)), 100)
        self.node.create_subscription(Odometry, 'ground_truth/odom', lambda m: self.truth.append(m), 200)
        self.node.create_subscription(Odometry, 'ground_truth/camera', lambda m: self.seen.append(m), 200)
        latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL, reliability=ReliabilityPolicy.RELIABLE)
        # path_follower's latched plan: follow_path sends its path as a FollowPath goal, not on `path`.
        self.node.create_subscription(PathMessage, 'plan', self._on_path, latched)
        self.node.create_subscription(DiagnosticArray, 'diagnostics', self._on_diagnostics, 50)
        self.reset_client = self.node.create_client(Trigger, 'reset')

    def _on_path(self, message):
        self.path = np.array([[p.pose.position.x, p.pose.position.y] for p in message.poses])

    def _on_diagnostics(self, message):
        for status in message.status:
            self.status[status.name] = {value.key: value.value for value in status.values} | {
                '_level': status.level, '_message': status.message}

    def spin_for(self, seconds):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            rclpy.spin_once(self.node, timeout_sec=0.01)

    def reset(self):
        """The simulated robot back at its start, at rest, and seen again by the tracker."""
        future = self.reset_client.call_async(Trigger.Request())
        rclpy.spin_until_future_complete(self.node, future, timeout_sec=5.0)
        self.odom = []
        deadline = time.monotonic() + 10
        while not self.odom and time.monotonic() < deadline:
            self.spin_for(0.1)

    def clear(self):
        self.odom, self.truth, self.seen = [], [], []


def truth_track(messages):
    track = np.array([(stamp_s(m.header.stamp), m.pose.pose.position.x, m.pose.pose.position.y,
                       yaw_of(m.pose.pose.orientation)) for m in messages])
    track = track[np.argsort(track[:, 0])]
    track[:, 3] = np.unwrap(track[:, 3])
    return track


def accuracy(odom, seen):
    """Position and heading RMS of tracked odom against what the camera saw at the same capture instants
    (camera_emulator's ground_truth/camera: the rendered pose, stamped with the frame's capture time)."""
    gt = truth_track(seen)
    measured = np.array([(stamp_s(m.header.stamp), m.pose.pose.position.x, m.pose.pose.position.y,
                          yaw_of(m.pose.pose.orientation)) for _, m in odom])
    inside = (measured[:, 0] >= gt[0, 0]) & (measured[:, 0] <= gt[-1, 0])
    measured = measured[inside]
    if not len(measured):
        return {'samples': 0}
    x, y, yaw = (np.interp(measured[:, 0], gt[:, 0], gt[:, k]) for k in (1, 2, 3))
    position = np.hypot(measured[:, 1] - x, measured[:, 2] - y)
    heading = np.remainder(measured[:, 3] - yaw + math.pi, math.tau) - math.pi
    return {'samples': int(len(measured)), 'position_rms_mm': float(1e3 * np.sqrt(np.mean(position ** 2))),
            'position_max_mm': float(1e3 * position.max()),
            'heading_rms_deg': float(np.degrees(np.sqrt(np.mean(heading ** 2))))}


def cross_track_rms(points, path):
    """RMS distance of points (N, 2) to the polyline path (M, 2) [m]."""
    a, b = path[:-1], path[1:]
    ab = b - a
    lengths = np.maximum(np.sum(ab ** 2, axis=1), 1e-18)
    t = np.clip(np.einsum('nmk,mk->nm', points[:, None, :] - a[None], ab) / lengths, 0.0, 1.0)
    nearest = a[None] + t[:, :, None] * ab[None]
    distance = np.min(np.linalg.norm(points[:, None, :] - nearest, axis=2), axis=1)
    return float(np.sqrt(np.mean(distance ** 2)))


def path_run(probe, name):
    probe.reset()
    probe.path = None
    probe.clear()
    follower = subprocess.Popen(['follow_path', name, '--timeout', '120'], stdout=subprocess.PIPE, text=True)
    while follower.poll() is None:  # record while it runs (DDS keeps only a queue's worth otherwise)
        probe.spin_for(0.1)
    probe.spin_for(0.3)
    lines = [line for line in follower.stdout.read().splitlines() if line.startswith('{')]
    summary = json.loads(lines[-1]) if lines else {'completed': False}
    odom, truth, seen = list(probe.odom), list(probe.truth), list(probe.seen)
    figures = {'path': name, 'completed': bool(summary.get('completed')),
               'follower_rms_mm': None if summary.get('rms_cross_track_m') is None else round(
                   1e3 * summary['rms_cross_track_m'], 2)}
    if odom and truth and seen:
        figures.update({k: round(v, 3) for k, v in accuracy(odom, seen).items()})
        published = np.array([t - stamp_s(m.header.stamp) for t, m in odom]) * 1e3
        figures['capture_to_publish_ms_median'] = round(float(np.median(published)), 1)
        figures['capture_to_publish_ms_p99'] = round(float(np.percentile(published, 99)), 1)
        figures['capture_to_publish_ms_max'] = round(float(published.max()), 1)
        np.savez(LOG_DIR / f'{name}.npz', odom=[(stamp_s(m.header.stamp), m.pose.pose.position.x, m.pose.pose.position.y,
                                                yaw_of(m.pose.pose.orientation)) for _, m in odom],
                 seen=truth_track(seen), truth=truth_track(truth))
        figures['odom_rate_hz'] = round(len(odom) / (odom[-1][0] - odom[0][0]), 1)
        if probe.path is not None:
            figures['true_rms_mm'] = round(1e3 * cross_track_rms(truth_track(truth)[:, 1:3], probe.path), 2)
    return figures, truth


def video_run(truth, camera_name, fps, out_dir: Path):
    """Render the recorded ground truth into a video at fps, track it from the file, compare."""
    camera = load_camera(camera_name)
    spec = load_marker_spec('fiducial_10mm')
    gt = truth_track(truth)
    times = np.arange(gt[0, 0], min(gt[-1, 0], gt[0, 0] + VIDEO_MAX_S), 1.0 / fps)
    poses = np.column_stack([np.interp(times, gt[:, 0], gt[:, k]) for k in (1, 2, 3)])
    path = out_dir / f'figure8_{fps:g}fps.mp4'
    started = time.monotonic()
    render_video(path, camera, spec, 0, times, lambda t: np.column_stack(
        [np.interp(t, gt[:, 0], gt[:, k]) for k in (1, 2, 3)]), fps)
    render_s = time.monotonic() - started
    source = FrameSource(str(path), pace=False)
    source.open()
    tracker = PoseTracker(camera, spec, [0])
    errors, headings, index = [], [], 0
    while True:
        image, _ = source.read()
        if image is None:
            break
        estimate = tracker.process(image, times[index]).estimates[0]
        if estimate is not None:
            x, y, yaw = poses[index]
            errors.append(math.hypot(estimate.pose[0] - x, estimate.pose[1] - y))
            headings.append(math.remainder(estimate.pose[2] - yaw, math.tau))
        index += 1
    source.close()
    return {'video': str(path), 'fps': fps, 'frames': index, 'tracked': len(errors),
            'position_rms_mm': round(1e3 * float(np.sqrt(np.mean(np.square(errors)))), 3),
            'heading_rms_deg': round(float(np.degrees(np.sqrt(np.mean(np.square(headings))))), 3),
            'render_s': round(render_s, 1)}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--camera-config', default='emulated_overhead')
    parser.add_argument('--fps', type=float, default=60.0)
    parser.add_argument('--paths', nargs='*', default=['figure8_50mm'])
    parser.add_argument('--survey', action='store_true', help='also run the gas survey (5 s dwell)')
    parser.add_argument('--video-fps', type=float, default=0.0, help='also track a rendered video at this rate')
    parser.add_argument('--feedback', default='true', choices=('true', 'false'), help="controller_node's feedback")
    parser.add_argument('--latency-compensation', default='true', choices=('true', 'false'),
                        help="path_follower's latency_compensation")
    parser.add_argument('--capture-stamp', default='frame_clock', choices=('frame_clock', 'arrival'))
    parser.add_argument('--realtime-priority', type=int, nargs='+', default=[40],
                        help="sim_node's, camera_emulator's and pose_tracker's realtime_priority (40: as run_sim.sh "
                             '--camera runs them; 0: normal scheduling), one stack per value in turn, then the '
                             'latencies of each against the last')
    options = parser.parse_args()
    runs = [(priority, run(options, priority)) for priority in options.realtime_priority]
    if len(runs) > 1:
        keys = [(path, key) for path in options.paths for key in ('capture_to_publish_ms_median',
                                                                   'capture_to_publish_ms_p99')]
        baseline_priority, baseline = runs[-1]
        for priority, results in runs:
            figures = ', '.join(f'{path} {key.split("_ms_")[1]} {results[path].get(key)} ms '
                                f'({results[path].get(key, math.nan) / baseline[path].get(key, math.nan):.2f}x)'
                                for path, key in keys)
            print(f'realtime_priority {priority}: capture -> odom {figures} against realtime_priority '
                  f'{baseline_priority}; load {results["load_average_start"][0]:.2f} -> '
                  f'{results["load_average_end"][0]:.2f}', flush=True)
    return 0


def run(options, priority):
    """One stack, its paths (and survey, video); returns the results."""
    os.environ['ROS_DOMAIN_ID'] = str(200 + os.getpid() % 30)
    global LOG_DIR
    log_dir = LOG_DIR = Path(tempfile.mkdtemp(prefix='pose_tracking.'))
    print(f'domain {os.environ["ROS_DOMAIN_ID"]}, camera {options.camera_config} at {options.fps:g} fps, '
          f'realtime_priority {priority}, logs in {log_dir}; load average {os.getloadavg()}', flush=True)
    stack = Stack(log_dir)
    camera = ['-p', f'camera_config:={options.camera_config}']
    # As scripts/lib/stack.sh's stack_realtime starts them: real-time, and without DDS shared memory.
    scheduling = ['-p', f'realtime_priority:={priority}']
    realtime = realtime_environment() if priority > 0 else None
    stack.start('sim_node', '--ros-args', '-r', 'odom:=ground_truth/odom', *scheduling, env=realtime)
    stack.start('camera_emulator', '--ros-args', *camera, '-p', f'fps:={options.fps}', '-p', 'port:=0', *scheduling,
                env=realtime)
    stack.start('driver_node', '--ros-args', '-p', 'mode:=sim', '-p', 'autostart:=true')
    stack.start('controller_node', '--ros-args', '-p', f'feedback:={options.feedback}')
    stack.start('path_follower', '--ros-args', '-p', f'latency_compensation:={options.latency_compensation}')
    stack.wait_started()
    url = next(line.split('started: ')[1].split(' ')[0] for line in stack.log('camera_emulator').splitlines()
               if 'started: ' in line)
    stack.start('pose_tracker', '--ros-args', *camera, '-p', f'source:={url}', '-p',
                f'capture_stamp:={options.capture_stamp}', *scheduling, env=realtime)
    if options.survey:
        stack.start('gas_sensor_node', '--ros-args', '-p', 'mode:=sim', '-p', 'warmup_s:=5.0')
    stack.wait_started()
    rclpy.init()
    probe = Probe()
    results = {'load_average_start': os.getloadavg()}
    try:
        deadline = time.monotonic() + 30
        while not probe.odom and time.monotonic() < deadline:
            probe.spin_for(0.2)
        if not probe.odom:
            raise RuntimeError(f'no tracked odom within 30 s: see {log_dir}')
        truth_of_first = None
        for name in options.paths:
            figures, truth = path_run(probe, name)
            truth_of_first = truth_of_first or truth
            results[name] = figures
            print(f'path {name}: ' + json.dumps(figures), flush=True)
        probe.spin_for(1.5)
        for key in ('/camera_emulator', '/pose_tracker'):
            results[key.strip('/')] = {k: v for k, v in probe.status.get(key, {}).items()
                                       if k in ('fps_measured', 'render_ms_median', 'encode_ms_median', 'late_frames',
                                                'frame_rate_measured', 'latency_ms_median', 'latency_ms_p99',
                                                'arrival_latency_ms_median', 'arrival_latency_ms_p99',
                                                'processing_ms_median', 'processing_ms_p99',
                                                'frames_skipped', 'outliers', 'detections', 'scheduling', '_message')}
            print(f'{key}: ' + json.dumps(results[key.strip('/')]), flush=True)
        if options.survey:
            probe.reset()
            out = log_dir / 'survey'
            stack.start('gas_survey', '--ros-args', '-p', 'dwell_s:=5.0', '-p', f'output_dir:={out}')
            process = stack.processes['gas_survey']
            while process.poll() is None:
                probe.spin_for(0.5)
            summary = json.loads((out / 'summary.json').read_text()) if (out / 'summary.json').is_file() else {}
            results['survey'] = {'exit_code': process.returncode, 'completed': bool(summary.get('leak_estimate_m')),
                                 'leak_error_m': summary.get('error_m')}
            print('survey: ' + json.dumps(results['survey']), flush=True)
    finally:
        stack.stop()  # first: the nodes must stop whatever went wrong here
        probe.node.destroy_node()
        rclpy.try_shutdown()
    if options.video_fps and truth_of_first:
        results['video'] = video_run(truth_of_first, options.camera_config, options.video_fps, log_dir)
        print('video: ' + json.dumps(results['video']), flush=True)
    results['load_average_end'] = os.getloadavg()
    print('summary ' + json.dumps(results), flush=True)
    return results


if __name__ == '__main__':
    sys.exit(main())
