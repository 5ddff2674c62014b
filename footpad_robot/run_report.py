"""run_report: plots and a summary of one recorded run (a rosbag2 bag written by `recorder`).

    run_report out/demo/demo_bag --out DIR [--namespace robot1]

Reads odom (the path driven, its speed and yaw rate), cmd_vel (what was asked: Twist or TwistStamped),
actuation (what the driver applied: amplitude, bias), plan (the references path_follower took up, from a
follow_path goal, a path file or `path`; recordings made before `plan` existed: path), follow_progress (the
follower's cross-track error) and markers (gas_survey's spots and leak estimate) from the recording, and writes

- DIR/path.png: the driven path over the references, each leg (each path followed) in its own colour, and
  where the recording has the gas survey's markers, its spots (numbered as the survey numbers them: each leg
  says the spot it went to) and the leak estimate with its spread;
- DIR/drive.png: the gait-averaged forward speed and yaw rate beside the commanded ones, then the AC amplitude
  [Vpp] and the footpad bias [V], each on its own axis, the legs shaded in their colours;
- DIR/run_summary.json (also printed): distance driven, mean speed while the drive was on, and per leg the
  survey spot it went to (or null), its duration and tracking RMS (from follow_progress while that path was
  active).

Lengths are in metres and times in seconds everywhere (plots and files alike), as on the topics.

The gait average: odom's twist is the mean over each publish period (10 ms), which is no whole number of drive
cycles (6.25 ms at 160 Hz), so the raw speed ripples with the gait. Averaged over a whole number of drive
cycles (the cycles closest to GAIT_WINDOW_S at the applied frequency), the stroke's forward and backward parts
cancel and what remains is the gait's speed, the quantity the paper's tables and the controller's lookup use.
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
from footpad_robot.rosbag2_bag import storage_files  # noqa: E402

TOPICS = ('odom', 'cmd_vel', 'actuation', 'plan', 'path', 'follow_progress', 'markers')
SPOT_NAMESPACE, LEAK_NAMESPACE = 'gas_spots', 'leak_estimate'  # gas_survey's markers (footpad_robot.markers)
SPOT_MATCH_M = 0.01  # a leg whose reference ends this close to a spot went to that spot
MARKER_SPHERE, MARKER_ADD = 2, 0  # visualization_msgs/Marker's constants (the decoded messages carry none)
GAIT_WINDOW_S = 0.1  # about this long, in whole drive cycles: 16 cycles at 160 Hz
IDLE_COLOUR = '0.6'
LEG_LABEL_AT = 0.4  # a leg's name stands this far along its reference (not at its end, where a spot may be)


def read_run(recording, namespace=''):
    """{topic: [(t [s], message)]} for the topics of one robot, times from the recording's log time.

    recording: a rosbag2 bag folder (its MCAP files) or one MCAP file."""
    prefix = f'/{namespace.strip("/")}' if namespace else ''
    topics = {name: f'{prefix}/{name}' for name in TOPICS}
    run = {name: [] for name in topics}
    by_topic = {topic: name for name, topic in topics.items()}
    for storage_file in storage_files(recording):
        path = regular_file(storage_file, 'MCAP recording')  # a recording may be large: streamed, but never a device
        try:
            for record in read_ros2_messages(str(path), topics=list(topics.values())):
                run[by_topic[record.channel.topic]].append((record.log_time_ns * 1e-9, record.ros_msg))
        except McapError as error:
            raise InputFileError(f'{path}: not a readable MCAP recording ({type(error).__name__}: {error})') from None
    if not run['odom']:
        raise ValueError(f'{recording}: no {topics["odom"]} messages')
    return run


def start_time(run) -> float:
    """The recording's first message of any topic read: time 0 of the plots."""
    return min(series[0][0] for series in run.values() if series)


def odom_track(run):
    """The recorded odom as arrays: log times [s], stamps [s], positions (N, 2) [m], forward speeds [m/s],
    yaw rates [rad/s]."""
    t = np.array([t for t, _ in run['odom']])
    stamps = np.array([m.header.stamp.sec + 1e-9 * m.header.stamp.nanosec for _, m in run['odom']])
    xy = np.array([[m.pose.pose.position.x, m.pose.pose.position.y] for _, m in run['odom']])
    forward = np.array([m.twist.twist.linear.x for _, m in run['odom']])
    yaw_rate = np.array([m.twist.twist.angular.z for _, m in run['odom']])
    return {'t': t, 'stamp': stamps, 'xy': xy, 'forward': forward, 'yaw_rate': yaw_rate}


def drive_frequency(run):
    """The drive frequency applied while the drive was on [Hz] (the median), or None."""
    values = [m.frequency_hz for _, m in run['actuation'] if m.enable and m.ac_amplitude_vpp > 0 and m.frequency_hz > 0]
    return float(np.median(values)) if values else None


def gait_window(frequency_hz):
    """(cycles, seconds): the whole number of drive cycles closest to GAIT_WINDOW_S (a plain GAIT_WINDOW_S
    without a known frequency)."""
    if not frequency_hz:
        return None, GAIT_WINDOW_S
    cycles = max(1, round(GAIT_WINDOW_S * frequency_hz))
    return cycles, cycles / frequency_hz


def window_average(times, period_means, window_s):
    """The mean of a signal over the window_s before each sample, from the means over each sample period.

    period_means[k] is the signal's mean over (times[k-1], times[k]] (as odom's twist); the integral is
    piecewise linear in between, so any window is exact. Returns (indices of the samples with a full window
    behind them, their window means)."""
    times = np.asarray(times, float)
    integral = np.concatenate([[0.0], np.cumsum(np.asarray(period_means, float)[1:] * np.diff(times))])
    full = np.nonzero(times - window_s >= times[0])[0]
    before = np.interp(times[full] - window_s, times, integral)
    return full, (integral[full] - before) / window_s


def commanded(run):
    """cmd_vel as arrays: times [s], forward speed [m/s], yaw rate [rad/s] (Twist or TwistStamped)."""
    twists = [(t, getattr(m, 'twist', m)) for t, m in run['cmd_vel']]
    return (np.array([t for t, _ in twists]), np.array([w.linear.x for _, w in twists]),
            np.array([w.angular.z for _, w in twists]))


def path_segments(run):
    """One entry per path sent (a leg): its reference points, the times it was active, its cross-track RMS.

    A leg starts when its path is sent and ends when the follower reports it done after having followed it
    (a done from the leg before, still on follow_progress as the new path arrives, does not count), or when
    the next path is sent."""
    segments = []
    progress = run['follow_progress']
    sends = []
    for sent, message in run['plan'] or run['path']:  # a client may send the same path again until it is taken up
        points = np.array([[p.pose.position.x, p.pose.position.y] for p in message.poses]).reshape(-1, 2)
        if not sends or sends[-1][1].shape != points.shape or not np.allclose(sends[-1][1], points):
            sends.append((sent, points))
    for k, (sent, reference) in enumerate(sends):
        until = sends[k + 1][0] if k + 1 < len(sends) else math.inf
        active = [(t, m) for t, m in progress if sent <= t < until and m.active]
        first_active = active[0][0] if active else math.inf
        done = [t for t, m in progress if first_active < t < until and m.done]
        errors = [m.cross_track_error_m for _, m in active]
        segments.append({
            'reference': reference,
            'sent': sent,
            'done': done[0] if done else None,
            'end': done[0] if done else min(until, progress[-1][0] if progress else sent),
            'rms_cross_track_m': float(np.sqrt(np.mean(np.square(errors)))) if errors else None,
        })
    return segments


def survey_markers(run):
    """What the survey's last markers say: {spot number: (x, y)} (numbered from 1, as the survey numbers them)
    and the leak estimate ((x, y), spread [m] or None), or None before an estimate."""
    spots, leak = {}, None
    for _, array in run['markers']:
        for marker in array.markers:
            where = (marker.pose.position.x, marker.pose.position.y)
            if marker.ns == SPOT_NAMESPACE and marker.type == MARKER_SPHERE:
                spots[marker.id + 1] = where
            elif marker.ns == LEAK_NAMESPACE and marker.type == MARKER_SPHERE and marker.action == MARKER_ADD:
                # the sphere is as wide as twice the spread where one is known, else a fixed size
                spread = marker.scale.x / 2 if marker.scale.x != marker.scale.z else None
                leak = (where, spread)
    return spots, leak


def spot_positions(run):
    """Every place each survey spot's marker stood: {spot number: [(x, y), ...]}. A planned spot of the grid
    stands at its target, a visited one where its reading was taken, which may be centimetres off."""
    places = {}
    for _, array in run['markers']:
        for marker in array.markers:
            if marker.ns == SPOT_NAMESPACE and marker.type == MARKER_SPHERE:
                where = (marker.pose.position.x, marker.pose.position.y)
                if where not in places.setdefault(marker.id + 1, []):
                    places[marker.id + 1].append(where)
    return places


def leg_spots(segments, places):
    """The spot each leg went to (its reference ends within SPOT_MATCH_M of a place of it: spot_positions),
    or None."""
    found = []
    for segment in segments:
        reference = segment['reference']
        distances = ({n: min(math.dist(reference[-1], xy) for xy in where) for n, where in places.items() if where}
                     if len(reference) else {})
        nearest = min(distances, key=distances.get) if distances else None
        found.append(nearest if nearest is not None and distances[nearest] <= SPOT_MATCH_M else None)
    return found


def leg_colours(count):
    """One distinct colour per leg (tab10, then tab20 for longer runs)."""
    palette = plt.get_cmap('tab10' if count <= 10 else 'tab20')
    return [palette(k % palette.N) for k in range(count)]


def summarize(run, track, segments, to_spot):
    """The run's numbers; to_spot: the survey spot each leg went to (leg_spots), numbered as the survey does."""
    t, xy = track['t'], track['xy']
    distance = float(np.sum(np.hypot(*np.diff(xy, axis=0).T))) if len(xy) > 1 else 0.0
    on = [(t_a, m.enable and m.ac_amplitude_vpp > 0) for t_a, m in run['actuation']]
    on_time = sum(t_b - t_a for (t_a, e), (t_b, _) in zip(on, on[1:]) if e)
    return {
        'duration_s': round(float(t[-1] - t[0]), 2),
        'distance_m': round(distance, 4),
        'drive_on_s': round(on_time, 2),
        'mean_speed_m_s': round(distance / on_time, 4) if on_time > 0 else None,
        'paths': [{'leg': k + 1, 'spot': to_spot[k], 'points': len(s['reference']), 'completed': s['done'] is not None,
                   'duration_s': round(s['done'] - s['sent'], 2) if s['done'] else None,
                   'rms_cross_track_m': round(s['rms_cross_track_m'], 5) if s['rms_cross_track_m'] else None}
                  for k, s in enumerate(segments)],
    }


def along(reference, fraction):
    """The point of a polyline at this fraction of its length."""
    steps = np.hypot(*np.diff(reference, axis=0).T)
    if not len(steps) or steps.sum() == 0:
        return reference[0]
    distance = np.concatenate([[0.0], np.cumsum(steps)])
    target = fraction * distance[-1]
    return np.array([np.interp(target, distance, reference[:, 0]), np.interp(target, distance, reference[:, 1])])


def plot_path(track, segments, out, survey, to_spot):
    """survey: survey_markers(run); to_spot: leg_spots(segments, spot_positions(run))."""
    t, xy = track['t'], track['xy']
    spots, leak = survey
    colours = leg_colours(len(segments))
    figure, axes = plt.subplots(figsize=(7.5, 7))
    axes.plot(xy[:, 0], xy[:, 1], color=IDLE_COLOUR, lw=0.8, label='driven between legs')
    for number, (x, y) in sorted(spots.items()):
        axes.plot(x, y, 'o', markersize=11, markerfacecolor='none', markeredgecolor='0.35', zorder=3,
                  label='gas survey spots (numbered as in gas_map.png)' if number == min(spots) else None)
        axes.annotate(str(number), (x, y), ha='center', va='center', fontsize=7, fontweight='bold', color='0.15',
                      zorder=3)
    if leak:
        (x, y), spread = leak
        axes.plot(x, y, 'rx', markersize=10, markeredgewidth=2.5, zorder=4,
                  label='leak estimate' + (f' and its spread ({spread:.3f} m)' if spread else ''))
        if spread:
            axes.add_patch(plt.Circle((x, y), spread, fill=False, color='r', ls='--', lw=1.2, zorder=4))
    for k, (segment, colour) in enumerate(zip(segments, colours)):
        reference = segment['reference']
        if len(reference):
            axes.plot(reference[:, 0], reference[:, 1], '--', color=colour, lw=1.0, alpha=0.8)
        on_leg = (t >= segment['sent']) & (t <= segment['end'])
        rms = segment['rms_cross_track_m']
        axes.plot(xy[on_leg, 0], xy[on_leg, 1], color=colour, lw=1.6,
                  label=f'leg {k + 1}' + (f' -> spot {to_spot[k]}' if to_spot[k] else '')
                  + (f' (RMS {rms:.4f} m)' if rms is not None else ''))
        if len(reference):  # named along the leg, so that only spot numbers stand at the spots
            axes.annotate(f'leg {k + 1}', along(reference, LEG_LABEL_AT), textcoords='offset points', xytext=(3, 3),
                          fontsize=7, color=colour, fontweight='bold')
    axes.plot(*xy[0], 'o', color='k', label='start')
    axes.plot(*xy[-1], 's', color='k', markerfacecolor='none', markersize=9, label='end')  # hollow: a spot may be under it
    axes.plot([], [], '--', color='0.3', lw=1.0, label='reference (dashed, leg colour)')
    axes.set_xlabel('x [m] (odom)')
    axes.set_ylabel('y [m] (odom)')
    axes.set_aspect('equal', adjustable='datalim')  # a flat run still gets a square plot
    axes.grid(alpha=0.3)
    axes.legend(loc='center left', bbox_to_anchor=(1.02, 0.5), fontsize=8)
    axes.set_title('Path driven (solid) against each leg\'s reference (dashed)')
    figure.savefig(out, dpi=120, bbox_inches='tight')
    plt.close(figure)


def _shade_legs(axes, segments, colours, t0, label=False):
    for k, (segment, colour) in enumerate(zip(segments, colours)):
        axes.axvspan(segment['sent'] - t0, segment['end'] - t0, color=colour, alpha=0.12, lw=0)
        if label:
            axes.annotate(str(k + 1), ((segment['sent'] + segment['end']) / 2 - t0, 1.0),
                          xycoords=('data', 'axes fraction'), ha='center', va='bottom', fontsize=7, color=colour,
                          fontweight='bold')


def _steps(axes, times, values, **style):
    if len(times):
        axes.step(times, values, where='post', **style)


def plot_drive(run, track, segments, out):
    t0 = start_time(run)
    cycles, window = gait_window(drive_frequency(run))
    stamps_known = np.all(np.diff(track['stamp']) > 0)
    clock = track['stamp'] if stamps_known else track['t']  # stamps: the simulation's own steps, no DDS jitter
    full, forward = window_average(clock, track['forward'], window)
    _, yaw_rate = window_average(clock, track['yaw_rate'], window)
    t_odom = track['t'] - t0
    averaged = (f'averaged over {cycles} drive cycles ({window:.3f} s)' if cycles
                else f'averaged over {window:.3f} s')
    t_cmd, cmd_forward, cmd_yaw = commanded(run)
    t_cmd = t_cmd - t0

    colours = leg_colours(len(segments))
    figure, (speed_axes, yaw_axes, vpp_axes, bias_axes) = plt.subplots(
        4, 1, figsize=(10, 9), sharex=True, gridspec_kw={'height_ratios': [3, 3, 2, 2]})
    speed_axes.plot(t_odom, track['forward'], color='0.8', lw=0.5, label='odom (per 10 ms message)')
    speed_axes.plot(t_odom[full], forward, color='tab:blue', lw=1.2, label=f'odom, {averaged}')
    _steps(speed_axes, t_cmd, cmd_forward, color='k', lw=1.0, ls='--', label='commanded (cmd_vel)')
    speed_axes.set_ylabel('forward speed [m/s]')
    yaw_axes.plot(t_odom, track['yaw_rate'], color='0.8', lw=0.5, label='odom (per 10 ms message)')
    yaw_axes.plot(t_odom[full], yaw_rate, color='tab:green', lw=1.2, label=f'odom, {averaged}')
    _steps(yaw_axes, t_cmd, cmd_yaw, color='k', lw=1.0, ls='--', label='commanded (cmd_vel)')
    yaw_axes.set_ylabel('yaw rate [rad/s]')
    if run['actuation']:
        ta = np.array([t for t, _ in run['actuation']]) - t0
        vpp = np.array([m.ac_amplitude_vpp if m.enable else 0.0 for _, m in run['actuation']])
        bias = np.array([m.bias_v if m.enable else 0.0 for _, m in run['actuation']])
        _steps(vpp_axes, ta, vpp, color='tab:purple', lw=1.0, label='applied (actuation)')
        _steps(bias_axes, ta, bias, color='tab:orange', lw=1.0, label='applied (actuation)')
    vpp_axes.set_ylabel('AC amplitude [Vpp]')
    bias_axes.set_ylabel('footpad bias [V]')
    bias_axes.axhline(0.0, color='0.5', lw=0.6)
    bias_axes.set_xlabel('time since the recording started [s]')
    for k, axes in enumerate((speed_axes, yaw_axes, vpp_axes, bias_axes)):
        _shade_legs(axes, segments, colours, t0, label=k == 0)
        axes.grid(alpha=0.3)
        if axes.has_data():
            axes.legend(loc='upper right', fontsize=7, framealpha=0.85)
    speed_axes.set_title('Speed, yaw rate and drive over time (shaded: the legs of path.png, numbered)', pad=14)
    figure.tight_layout()
    figure.savefig(out, dpi=120)
    plt.close(figure)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog='run_report', description=__doc__.split('\n')[0])
    parser.add_argument('recording', type=Path, help='a bag folder written by recorder (or one MCAP file)')
    parser.add_argument('--out', type=Path, required=True, help='folder for path.png, drive.png, run_summary.json')
    parser.add_argument('--namespace', default='', help='the robot of a fleet recording, e.g. robot1')
    options = parser.parse_args(argv)
    try:
        run = read_run(options.recording, options.namespace)
    except (OSError, ValueError) as error:
        print(f'run_report: {error}', file=sys.stderr)
        return 2
    options.out.mkdir(parents=True, exist_ok=True)
    track = odom_track(run)
    segments = path_segments(run)
    survey = survey_markers(run)
    to_spot = leg_spots(segments, spot_positions(run))
    summary = summarize(run, track, segments, to_spot)
    plot_path(track, segments, options.out / 'path.png', survey, to_spot)
    plot_drive(run, track, segments, options.out / 'drive.png')
    (options.out / 'run_summary.json').write_text(json.dumps(summary, indent=2) + '\n')
    print(json.dumps(summary))
    return 0


if __name__ == '__main__':
    sys.exit(main())
