"""run_report: plots and a summary of one recorded run (an MCAP file written by `recorder`).

    run_report demo.mcap --out DIR [--namespace robot1]

Reads odom (the path driven, its speed), actuation (what the driver applied: amplitude, bias), plan (the
references path_follower took up, from a follow_path goal, a path file or `path`; recordings made before
`plan` existed: path) and follow_progress (the follower's cross-track error) from the recording,
writes DIR/path.png (driven path over the references) and DIR/drive.png (speed, amplitude and bias over time),
and prints a JSON summary: distance driven, mean speed while the drive was on, and the tracking RMS of
each path followed (from follow_progress while that path was active).
"""
import argparse
import json
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use('Agg')  # headless: files only
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mcap.exceptions import McapError  # noqa: E402
from mcap_ros2.reader import read_ros2_messages  # noqa: E402

from footpad_robot.bounded_files import InputFileError, regular_file  # noqa: E402


def read_run(mcap_path, namespace=''):
    """{topic: [(t [s], message)]} for the topics of one robot, times from the recording's log time."""
    prefix = f'/{namespace.strip("/")}' if namespace else ''
    topics = {name: f'{prefix}/{name}' for name in ('odom', 'actuation', 'plan', 'path', 'follow_progress')}
    run = {name: [] for name in topics}
    by_topic = {topic: name for name, topic in topics.items()}
    path = regular_file(mcap_path, 'MCAP recording')  # a recording may be large: streamed, but never a device
    try:
        for record in read_ros2_messages(str(path), topics=list(topics.values())):
            run[by_topic[record.channel.topic]].append((record.log_time_ns * 1e-9, record.ros_msg))
    except McapError as error:
        raise InputFileError(f'{path}: not a readable MCAP recording ({type(error).__name__}: {error})') from None
    if not run['odom']:
        raise ValueError(f'{mcap_path}: no {topics["odom"]} messages')
    return run


def odom_track(run):
    """The recorded odom as arrays: times [s], positions (N, 2) [m], forward speeds [m/s]."""
    t = np.array([t for t, _ in run['odom']])
    xy = np.array([[m.pose.pose.position.x, m.pose.pose.position.y] for _, m in run['odom']])
    speed = np.array([m.twist.twist.linear.x for _, m in run['odom']])
    return t, xy, speed


def path_segments(run):
    """One entry per path sent: its reference points and the times it was active, with cross-track errors."""
    segments = []
    progress = run['follow_progress']
    sends = []
    for sent, message in run['plan'] or run['path']:  # a client may send the same path again until it is taken up
        points = np.array([[p.pose.position.x, p.pose.position.y] for p in message.poses])
        if not sends or sends[-1][1].shape != points.shape or not np.allclose(sends[-1][1], points):
            sends.append((sent, points))
    for k, (sent, reference) in enumerate(sends):
        until = sends[k + 1][0] if k + 1 < len(sends) else math.inf
        errors = [m.cross_track_error_m for t, m in progress if sent <= t < until and m.active]
        done = [t for t, m in progress if sent <= t < until and m.done]
        segments.append({
            'reference': reference,
            'sent': sent,
            'done': done[0] if done else None,
            'rms_cross_track_m': float(np.sqrt(np.mean(np.square(errors)))) if errors else None,
        })
    return segments


def summarize(run, track, segments):
    t, xy, _ = track
    distance = float(np.sum(np.hypot(*np.diff(xy, axis=0).T))) if len(xy) > 1 else 0.0
    on = [(t_a, m.enable and m.ac_amplitude_vpp > 0) for t_a, m in run['actuation']]
    on_time = sum(t_b - t_a for (t_a, e), (t_b, _) in zip(on, on[1:]) if e)
    return {
        'duration_s': round(float(t[-1] - t[0]), 2),
        'distance_m': round(distance, 4),
        'drive_on_s': round(on_time, 2),
        'mean_speed_m_s': round(distance / on_time, 4) if on_time > 0 else None,
        'paths': [{'points': len(s['reference']), 'completed': s['done'] is not None,
                   'duration_s': round(s['done'] - s['sent'], 2) if s['done'] else None,
                   'rms_cross_track_m': s['rms_cross_track_m']} for s in segments],
    }


def plot_path(track, segments, out):
    xy = track[1] * 1e3
    figure, axes = plt.subplots(figsize=(7, 7))
    for k, segment in enumerate(segments):
        reference = segment['reference'] * 1e3
        if len(reference):
            axes.plot(reference[:, 0], reference[:, 1], '--', color='0.55', lw=1.2,
                      label='reference paths' if k == 0 else None)
    axes.plot(xy[:, 0], xy[:, 1], color='tab:blue', lw=1.5, label='driven (odom)')
    axes.plot(*xy[0], 'o', color='tab:green', label='start')
    axes.plot(*xy[-1], 's', color='tab:red', label='end')
    axes.set_xlabel('x [mm]')
    axes.set_ylabel('y [mm]')
    axes.set_aspect('equal')
    axes.grid(alpha=0.3)
    axes.legend(loc='best')
    axes.set_title('Path driven against the reference')
    figure.tight_layout()
    figure.savefig(out, dpi=120)
    plt.close(figure)


def plot_drive(run, track, out):
    t0 = track[0][0]
    t, speed = track[0] - t0, track[2] * 1e3
    figure, (top, bottom) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    top.plot(t, speed, lw=0.8, color='tab:blue')
    top.set_ylabel('speed [mm/s]')
    top.grid(alpha=0.3)
    top.set_title('Speed and drive over time')
    if run['actuation']:
        ta = np.array([t for t, _ in run['actuation']]) - t0
        vpp = np.array([m.ac_amplitude_vpp if m.enable else 0.0 for _, m in run['actuation']])
        bias = np.array([m.bias_v if m.enable else 0.0 for _, m in run['actuation']])
        bottom.plot(ta, bias, color='tab:orange', lw=1.0, label='footpad bias [V]')
        bottom.plot(ta, vpp, color='tab:purple', lw=1.0, label='AC amplitude [Vpp]')
        bottom.legend(loc='best')
    bottom.set_xlabel('time [s]')
    bottom.set_ylabel('volts')
    bottom.grid(alpha=0.3)
    figure.tight_layout()
    figure.savefig(out, dpi=120)
    plt.close(figure)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog='run_report', description=__doc__.split('\n')[0])
    parser.add_argument('mcap', type=Path)
    parser.add_argument('--out', type=Path, required=True, help='folder for path.png, drive.png, run_summary.json')
    parser.add_argument('--namespace', default='', help='the robot of a fleet recording, e.g. robot1')
    options = parser.parse_args(argv)
    try:
        run = read_run(options.mcap, options.namespace)
    except (OSError, ValueError) as error:
        print(f'run_report: {error}', file=sys.stderr)
        return 2
    options.out.mkdir(parents=True, exist_ok=True)
    track = odom_track(run)
    segments = path_segments(run)
    summary = summarize(run, track, segments)
    plot_path(track, segments, options.out / 'path.png')
    plot_drive(run, track, options.out / 'drive.png')
    (options.out / 'run_summary.json').write_text(json.dumps(summary, indent=2) + '\n')
    print(json.dumps(summary))
    return 0


if __name__ == '__main__':
    sys.exit(main())
