"""The camera pipeline in one process, no DDS: what each stage costs and how accurate the tracker is.

    scripts/ensure_venv.sh && source scripts/ros_env.sh && python bench/pose_pipeline.py [--seconds 12]

For each camera (emulated_overhead: 1280x720 at 0.2 mm/px; emulated_overhead_small: 640x360 at 0.4 mm/px) the
robot drives the figure-8 of config/paths/figure8_50mm.yaml at 60 mm/s (an exact pose function: the two
50 mm circles), rendered by robot_driver.pose.render at 60 fps (motion blur over 4 ms, noise, light), encoded
to JPEG (quality 85), decoded (to grey, as pose_tracker decodes a stream) and tracked (robot_driver.pose.tracker);
then the same figure-8 written to a video file at 30 fps and tracked from the file (robot_driver.pose.video_track).
Prints per stage the median and p99 time per frame [ms], the frame rate one core would sustain for render+encode
(the emulator) and for decode+track (pose_tracker), the position and heading RMS of the filtered track against
the truth, and, as a baseline measured in the same run, the time of a fixed numpy workload, with the load average.
"""
import argparse
import json
import math
import os
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np

from robot_driver.pose.camera_model import load_camera
from robot_driver.pose.markers import load_marker_spec
from robot_driver.pose.render import Renderer, RenderSettings, RobotLook, exposure_times, render_video
from robot_driver.pose.tracker import PoseTracker
from robot_driver.pose.video_track import track_video

RADIUS_M, SPEED_M_S = 0.05, 0.06


def figure8(times):
    """(K, 3) poses: the left circle counterclockwise, then the right one clockwise, through the origin."""
    times = np.asarray(times, float)
    period = 2 * math.pi * RADIUS_M / SPEED_M_S
    phase = np.mod(times, 2 * period)
    angle = SPEED_M_S / RADIUS_M * np.where(phase < period, phase, phase - period)
    left = phase < period
    x = RADIUS_M * np.sin(angle)
    y = np.where(left, RADIUS_M * (1 - np.cos(angle)), -RADIUS_M * (1 - np.cos(angle)))
    yaw = np.where(left, angle, -angle)
    return np.column_stack([x, y, yaw])


def baseline_ms():
    a = np.random.default_rng(0).random((400, 400))
    started = time.perf_counter()
    for _ in range(10):
        a = np.sin(a) @ a / 400
    return (time.perf_counter() - started) * 100


def stats(values):
    values = np.asarray(values) * 1e3
    return {'median_ms': round(float(np.median(values)), 2), 'p99_ms': round(float(np.percentile(values, 99)), 2)}


def rms_errors(estimates, truth):
    position = [math.hypot(e[0] - t[0], e[1] - t[1]) for e, t in zip(estimates, truth)]
    heading = [math.remainder(e[2] - t[2], math.tau) for e, t in zip(estimates, truth)]
    return (round(1e3 * float(np.sqrt(np.mean(np.square(position)))), 3),
            round(float(np.degrees(np.sqrt(np.mean(np.square(heading))))), 3))


def run_camera(name, seconds, folder):
    camera = load_camera(name)
    spec = load_marker_spec('fiducial_10mm')
    settings = RenderSettings()
    renderer = Renderer(camera, [RobotLook(0, spec)], settings)
    tracker = PoseTracker(camera, spec, [0])
    timing = {'render': [], 'encode': [], 'decode': [], 'track': []}
    estimates, truth, lost = [], [], 0
    for k in range(int(seconds * 60)):
        t = k / 60.0
        started = time.perf_counter()
        image = renderer.render([figure8(exposure_times(t, settings))], int((1e9 + t) * 1e9))
        rendered = time.perf_counter()
        jpeg = cv2.imencode('.jpg', image, [cv2.IMWRITE_JPEG_QUALITY, 85])[1]
        encoded = time.perf_counter()
        frame = cv2.imdecode(jpeg, cv2.IMREAD_GRAYSCALE)  # as pose_tracker decodes a stream's packets
        decoded = time.perf_counter()
        estimate = tracker.process(frame, t).estimates[0]
        tracked = time.perf_counter()
        for stage, span in zip(timing, (rendered - started, encoded - rendered, decoded - encoded, tracked - decoded)):
            timing[stage].append(span)
        if estimate is None:
            lost += 1
            continue
        estimates.append(estimate.pose)
        truth.append(figure8([t])[0])
    position, heading = rms_errors(estimates, truth)
    result = {name: {stage: stats(values) for stage, values in timing.items()}}
    emulator = np.median(timing['render']) + np.median(timing['encode'])
    tracker_cost = np.median(timing['decode']) + np.median(timing['track'])
    result[name].update(emulator_fps_one_core=round(1 / emulator, 1), tracker_fps_one_core=round(1 / tracker_cost, 1),
                        frames=len(timing['render']), untracked_frames=lost,
                        position_rms_mm=position, heading_rms_deg=heading,
                        metres_per_px=round(camera.metres_per_px(), 6), size=f'{camera.width}x{camera.height}')
    # The same drive from a video file at a lower frame rate.
    times = np.arange(int(seconds * 30)) / 30.0
    video = render_video(folder / f'{name}_30fps.mp4', camera, spec, 0, times, figure8, 30.0, settings)
    track = track_video(video, camera, spec, 0)
    found = track.tracked
    true_poses = figure8(times[:len(found)])[found]
    measured = np.column_stack([track.positions_m[found], track.yaw_rad[found]])
    result[name]['video_30fps'] = dict(zip(('position_rms_mm', 'heading_rms_deg'), rms_errors(measured, true_poses)),
                                       frames=len(found), tracked=int(found.sum()))
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--seconds', type=float, default=12.0, help='of the figure-8 (one takes 10.5 s)')
    parser.add_argument('--cameras', nargs='*', default=['emulated_overhead', 'emulated_overhead_small'])
    options = parser.parse_args()
    folder = Path(tempfile.mkdtemp(prefix='pose_pipeline.'))
    results = {'load_average_start': os.getloadavg(), 'baseline_ms_start': round(baseline_ms(), 1)}
    for name in options.cameras:
        results.update(run_camera(name, options.seconds, folder))
        print(json.dumps({name: results[name]}), flush=True)
    results.update(load_average_end=os.getloadavg(), baseline_ms_end=round(baseline_ms(), 1))
    print('summary ' + json.dumps(results), flush=True)


if __name__ == '__main__':
    main()
