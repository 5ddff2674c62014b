"""Serve -> pose latency of the camera tracker over a real HTTP MJPEG stream, the old read path against the new.

    scripts/ensure_venv.sh && source scripts/ros_env.sh && python bench/pose_latency.py [--seconds 10] [--rounds 2]

One process, no DDS. The figure-8 of bench/pose_pipeline.py (60 mm/s) is rendered once at 60 fps through the
camera (robot_driver.pose.render: blur, noise, light; emulated_overhead: 1280x720 at 0.2 mm/px) and JPEG-encoded
(quality 85, as camera_emulator), each frame carrying its index in the frame clock's pixels. A thread serves
the frames at 60 fps with robot_driver.pose.mjpeg_server (what camera_emulator serves), noting when each one
was handed to the server; OpenCV reads the stream through robot_driver.pose.frame_source (FrameSource and
LatestFrame, as pose_tracker does) and robot_driver.pose.tracker tracks each frame. Per configuration, run in
turn and repeated --rounds times so that each sees the same load:

* old: FFmpeg decodes every frame to BGR (mjpeg_packets=False), search window 3 marker sizes;
* packets: JPEG packets decoded on demand to grey, window 3;
* window: FFmpeg decoding, window 1.5 marker sizes;
* new: packets and window 1.5 (pose_tracker's path now).

Prints, per configuration: serve -> image (HTTP, read, decode) and image -> pose (tracker.process) and their
sum serve -> pose, median and p99 [ms]; the frame rate tracked and the frames skipped; the position and heading
RMS against the truth; then the ratios of each to old; then the whole-frame search (acquiring or recovering a
robot) at full resolution against coarse first; with the load average at the start and the end. What the
emulator adds before serving (delay_s, render, encode) and DDS after are in bench/pose_tracking.py.
"""
import argparse
import json
import math
import os
import threading
import time

import cv2
import numpy as np

from pose_pipeline import figure8
from robot_driver.pose import frame_clock
from robot_driver.pose.camera_model import load_camera
from robot_driver.pose.frame_source import FrameSource, LatestFrame
from robot_driver.pose.markers import load_marker_spec
from robot_driver.pose.mjpeg_server import FrameHub, MjpegServer
from robot_driver.pose.render import Renderer, RenderSettings, RobotLook, exposure_times
from robot_driver.pose.tracker import PoseTracker

FPS = 60.0
CONFIGURATIONS = {'old': (False, 3.0), 'packets': (True, 3.0), 'window': (False, 1.5), 'new': (True, 1.5)}


def render_stream(camera, spec, frames):
    """JPEGs of the figure-8, frame k showing time k / FPS, its frame clock holding k + 1."""
    settings = RenderSettings()
    renderer = Renderer(camera, [RobotLook(0, spec)], settings)
    return [cv2.imencode('.jpg', renderer.render([figure8(exposure_times(k / FPS, settings))], k + 1),
                         [cv2.IMWRITE_JPEG_QUALITY, 85])[1].tobytes() for k in range(frames)]


class Server:
    """Serves the JPEGs in a loop at FPS on the steady clock; served[k]: when frame k was last handed over."""

    def __init__(self, jpegs):
        self.jpegs, self.hub = jpegs, FrameHub()
        self.server = MjpegServer(self.hub).start()
        self.served = np.full(len(jpegs), np.nan)
        self.stop_event = threading.Event()
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def _run(self):
        due, k = time.monotonic(), 0
        while not self.stop_event.is_set():
            due += 1.0 / FPS
            self.stop_event.wait(max(0.0, due - time.monotonic()))
            index = k % len(self.jpegs)
            self.served[index] = time.monotonic()
            self.hub.publish(self.jpegs[index])
            k += 1

    def stop(self):
        self.stop_event.set()
        self.thread.join()
        self.server.stop()


def run(server, camera, spec, packets, window_markers, seconds):
    source = FrameSource(server.server.url, gray=packets, mjpeg_packets=packets)
    reader = LatestFrame(source, 1.0, lambda problem, text: problem and print(f'source: {problem}')).start()
    tracker = PoseTracker(camera, spec, [0], window_markers=window_markers)
    to_image, to_pose, errors, headings = [], [], [], []
    frames, started, end = 0, None, time.monotonic() + seconds
    loop_s = len(server.jpegs) / FPS
    while time.monotonic() < end:
        frame = reader.get(timeout=0.5)
        if frame is None:
            continue
        ready = time.monotonic()
        index = (frame_clock.read(frame[0]) or 0) - 1
        if index < 0:
            continue
        if started is None:  # the first frame comes from the stream's opening: time from here on
            started, skipped_at_start = ready, reader.skipped
            continue
        # The loop repeats the figure-8 continuously: frame time on an unwrapped clock, for the filter.
        laps = round((ready - started) / loop_s - index / len(server.jpegs))
        time_s = laps * loop_s + index / FPS
        estimate = tracker.process(frame[0], time_s).estimates[0]
        done = time.monotonic()
        frames += 1
        to_image.append(ready - server.served[index])
        to_pose.append(done - ready)
        if estimate is not None:
            x, y, yaw = figure8([index / FPS])[0]
            errors.append(math.hypot(estimate.pose[0] - x, estimate.pose[1] - y))
            headings.append(math.remainder(estimate.pose[2] - yaw, math.tau))
    duration = time.monotonic() - started
    skipped = reader.skipped - skipped_at_start
    reader.stop()
    total = np.add(to_image, to_pose) * 1e3
    figures = {'frames': frames, 'rate_hz': round(frames / duration, 1), 'skipped': skipped, 'tracked': len(errors),
               'position_rms_mm': round(1e3 * float(np.sqrt(np.mean(np.square(errors)))), 3) if errors else None,
               'heading_rms_deg': round(float(np.degrees(np.sqrt(np.mean(np.square(headings))))), 3)
               if headings else None}
    for name, values in (('serve_to_image', np.array(to_image) * 1e3), ('image_to_pose', np.array(to_pose) * 1e3),
                         ('serve_to_pose', total)):
        figures[f'{name}_ms_median'] = round(float(np.median(values)), 2)
        figures[f'{name}_ms_p99'] = round(float(np.percentile(values, 99)), 2)
    return figures


def whole_frame_search(camera, spec, jpegs, rounds):
    """The search that acquires a robot and recovers a lost one, on every 7th frame: at full resolution (as
    before) and coarse first (PoseTracker._search_frame), alternated; medians [ms], the ratio, what each found."""
    tracker = PoseTracker(camera, spec, [0])
    frames = [cv2.imdecode(np.frombuffer(jpeg, np.uint8), cv2.IMREAD_GRAYSCALE) for jpeg in jpegs[::7]]
    times = {'full_resolution': [], 'coarse_first': []}
    found = dict.fromkeys(times, 0)
    for _ in range(rounds):
        for name, search in (('full_resolution', tracker._detect), ('coarse_first', tracker._search_frame)):
            for image in frames:
                started = time.perf_counter()
                found[name] += bool(search(image))
                times[name].append(time.perf_counter() - started)
    figures = {f'{name}_ms_median': round(1e3 * float(np.median(values)), 2) for name, values in times.items()}
    figures.update({f'{name}_found': f'{found[name]}/{rounds * len(frames)}' for name in times},
                   coarse_scale=tracker.coarse,
                   coarse_over_full=round(figures['coarse_first_ms_median'] / figures['full_resolution_ms_median'], 3))
    return figures


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--camera', default='emulated_overhead')
    parser.add_argument('--seconds', type=float, default=10.0, help='per configuration and round')
    parser.add_argument('--rounds', type=int, default=2)
    parser.add_argument('--configurations', nargs='*', default=list(CONFIGURATIONS), choices=list(CONFIGURATIONS))
    options = parser.parse_args()
    camera, spec = load_camera(options.camera), load_marker_spec('fiducial_10mm')
    print(f'{options.camera}: {camera.width}x{camera.height} at {FPS:g} fps; load average {os.getloadavg()}',
          flush=True)
    # One whole figure-8 (10.47 s), so the stream loops without a jump.
    jpegs = render_stream(camera, spec, int(round(2 * 2 * math.pi * 0.05 / 0.06 * FPS)))
    server = Server(jpegs)
    results = {'load_average_start': os.getloadavg(),
               'jpeg_kb_median': round(float(np.median([len(j) for j in jpegs])) / 1e3, 1)}
    runs = {name: [] for name in options.configurations}
    try:
        for round_index in range(options.rounds):
            for name in options.configurations:
                figures = run(server, camera, spec, *CONFIGURATIONS[name], options.seconds)
                runs[name].append(figures)
                print(f'round {round_index + 1} {name}: ' + json.dumps(figures), flush=True)
    finally:
        server.stop()
    for name, figures in runs.items():  # per configuration: the median over rounds of each figure
        results[name] = {key: (float(np.median([f[key] for f in figures]))
                               if all(f[key] is not None for f in figures) else None) for key in figures[0]}
    if 'old' in results:
        for name in runs:
            if name != 'old':
                results[f'{name}_over_old'] = {key: round(results[name][key] / results['old'][key], 3)
                                               for key in results[name] if key.endswith(('_ms_median', '_ms_p99'))
                                               or key == 'rate_hz'}
    results['whole_frame_search'] = whole_frame_search(camera, spec, jpegs, options.rounds)
    print('whole-frame search: ' + json.dumps(results['whole_frame_search']), flush=True)
    results['load_average_end'] = os.getloadavg()
    print('summary ' + json.dumps(results), flush=True)


if __name__ == '__main__':
    main()
