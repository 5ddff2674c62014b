"""camera_emulator: a virtual overhead camera of the simulated robots, served as an HTTP MJPEG stream.

Subscribes the simulator's ground truth (`ground_truth/odom`, nav_msgs/Odometry: sim_node's odom remapped;
with `robots` a list of namespaces, `<ns>/ground_truth/odom` each) and renders, at `fps` on the steady clock,
what the camera of `camera_config` sees (robot_driver.pose.render: marker, lens distortion, motion blur over
`exposure_s`, noise, uneven light, occluders). Each frame shows the robots where they were at its capture time,
`delay_s` before it is rendered (sensor readout and transfer, as in a real camera; interpolated between
ground-truth samples, so the picture is exact; sim_node's stamps trail the wall clock when it skipped time on
a loaded machine, and the emulator follows them), and carries that capture time (wall clock) in its top-left
pixels (robot_driver.pose.frame_clock). For each frame it publishes what the frame shows, the pose at
mid-exposure stamped with the capture time, on `ground_truth/camera` (nav_msgs/Odometry): the reference a
tracker's odom of that frame is compared with. Frames go out as JPEG on http://127.0.0.1:`port`/stream.mjpg (0: a free port,
printed), and with `video_file` also into a video file, with a CSV beside it of each frame's capture time and
ground-truth poses.

Occlusion: the service `occlude` (std_srvs/Trigger) covers every robot for `occlusion_s` from now; with
`occlusion_rate` > 0 occluders also come at random (a Poisson rate per second).
"""
import csv
import math
import sys
import threading
import time
from pathlib import Path

import cv2
import numpy as np
from nav_msgs.msg import Odometry
from rclpy.node import Node
from std_srvs.srv import Trigger

from footpad_robot.diagnostics import ERROR, OK, DiagnosticsPublisher
from footpad_robot.node_runner import run_node
from footpad_robot.odometry import odometry_message, time_message
from footpad_robot.parameters import REALTIME_PRIORITY_PARAMETER, ParameterSpec, declare_parameters
from footpad_robot.realtime_priority import apply_and_log
from robot_driver.pose.camera_model import load_camera
from robot_driver.pose.ground_truth import HISTORY_S, GroundTruth, odometry_sample
from robot_driver.pose.markers import load_marker_spec
from robot_driver.pose.mjpeg_server import FrameHub, MjpegServer
from robot_driver.pose.render import Renderer, RenderSettings, RobotLook, exposure_times

PARAMETERS = [
    ParameterSpec('camera_config', 'string', 'camera calibration: config/camera/<name>.yaml or a path', read_only=True),
    ParameterSpec('marker', 'string', 'the robots\' marker: config/markers/<name>.yaml or a path', read_only=True),
    ParameterSpec('marker_ids', 'int[]', 'fiducial id of each robot (one per entry of robots, or one)', read_only=True),
    ParameterSpec('robots', 'string[]', 'robot namespaces (<ns>/ground_truth/odom); empty: ground_truth/odom',
                  read_only=True),
    ParameterSpec('fps', 'double', 'frame rate [1/s]', read_only=True, range=(1.0, 240.0)),
    ParameterSpec('exposure_s', 'double', 'exposure time: the motion blur [s]', read_only=True, range=(0.0, 0.1)),
    ParameterSpec('blur_samples', 'int', 'poses averaged across the exposure', read_only=True, range=(1, 16)),
    ParameterSpec('delay_s', 'double', 'capture -> render delay; >= one ground-truth period, so the pose is '
                  'interpolated [s]', read_only=True, range=(0.0, 0.5)),
    ParameterSpec('noise_sigma', 'double', 'sensor noise [grey levels]', read_only=True, range=(0.0, 50.0)),
    ParameterSpec('vignetting', 'double', 'brightness lost at the corners (fraction)', read_only=True, range=(0.0, 0.9)),
    ParameterSpec('light_gradient', 'double', 'brightness change across the image (fraction)', read_only=True,
                  range=(0.0, 0.9)),
    ParameterSpec('jpeg_quality', 'int', 'JPEG quality of the stream', read_only=True, range=(10, 100)),
    ParameterSpec('port', 'int', 'HTTP port on 127.0.0.1 (0: any free port)', read_only=True, range=(0, 65535)),
    ParameterSpec('occlusion_s', 'double', 'how long an occluder stays [s]', range=(0.01, 60.0)),
    ParameterSpec('occlusion_rate', 'double', 'random occluders per second (0: only on the occlude service)',
                  range=(0.0, 10.0)),
    ParameterSpec('video_file', 'string', "also write the frames to this video file (.mp4/.avi); '' = none",
                  read_only=True),
    ParameterSpec('seed', 'int', 'noise, texture and occluder seed', read_only=True, range=(0, 2 ** 31 - 1)),
    REALTIME_PRIORITY_PARAMETER,  # a real camera exposes, reads out and encodes on hardware of its own
]


class CameraEmulator(Node):
    def __init__(self):
        super().__init__('camera_emulator')
        self.parameters = p = declare_parameters(self, PARAMETERS)
        self.camera = load_camera(p['camera_config'])
        spec = load_marker_spec(p['marker'])
        namespaces = list(p['robots']) or ['']
        ids = list(p['marker_ids'])
        if len(ids) != len(namespaces):
            raise ValueError(f'marker_ids {ids} must have one id per robot ({len(namespaces)})')
        self.settings = RenderSettings(exposure_s=p['exposure_s'], blur_samples=p['blur_samples'],
                                       noise_sigma=p['noise_sigma'], vignetting=p['vignetting'],
                                       light_gradient=p['light_gradient'], colour=spec.kind == 'dots', seed=p['seed'])
        self.renderer = Renderer(self.camera, [RobotLook(i, spec) for i in ids], self.settings)
        self.truth = [GroundTruth() for _ in namespaces]
        self.lock = threading.Lock()
        self.seen_publishers = []
        for index, namespace in enumerate(namespaces):
            prefix = f'{namespace}/' if namespace else ''
            self.create_subscription(Odometry, prefix + 'ground_truth/odom', lambda m, k=index: self._on_truth(k, m), 50)
            self.seen_publishers.append(self.create_publisher(Odometry, prefix + 'ground_truth/camera', 10))
        self.create_service(Trigger, 'occlude', self._on_occlude)
        self.rng = np.random.default_rng(p['seed'] + 1)
        self.occluded_until = 0.0
        self.hub = FrameHub()
        self.server = MjpegServer(self.hub, '127.0.0.1', p['port']).start()
        self.writer = self.csv_file = None
        if p['video_file']:
            self._open_video(Path(p['video_file']))
        self.diagnostics = DiagnosticsPublisher(self, 'camera_emulator')
        self.frames = self.frames_at_report = 0
        self.render_s, self.encode_s = [], []
        self.late_frames = 0
        self.last_capture = 0.0
        self.stop_event = threading.Event()
        self.thread = threading.Thread(target=self._run, name='render', daemon=True)
        self.thread.start()
        self.scheduling = apply_and_log(self.get_logger(), p['realtime_priority'])
        self.report_at = time.monotonic()
        self.create_timer(1.0, self._publish_diagnostics)
        self.get_logger().info(
            f'camera_emulator started: {self.server.url} ({self.camera.width}x{self.camera.height} at '
            f'{p["fps"]:g} fps, {self.camera.metres_per_px() * 1e3:.3f} mm/px, {len(namespaces)} robot(s), '
            f'marker {p["marker"]} ids {ids})')

    def _open_video(self, path):
        path.parent.mkdir(parents=True, exist_ok=True)
        fourcc = cv2.VideoWriter_fourcc(*('MJPG' if path.suffix.lower() == '.avi' else 'mp4v'))
        self.writer = cv2.VideoWriter(str(path), fourcc, self.parameters['fps'],
                                      (self.camera.width, self.camera.height), isColor=True)
        if not self.writer.isOpened():
            raise ValueError(f'video_file {path}: OpenCV cannot write it (use .mp4 or .avi)')
        self.csv_file = open(path.with_suffix('.csv'), 'w', newline='')
        self.csv = csv.writer(self.csv_file)
        self.csv.writerow(['frame', 'capture_time_s'] + [f'{name}{k}' for k in range(len(self.truth))
                                                          for name in ('x_m_', 'y_m_', 'yaw_rad_')])

    def _on_truth(self, index, message):
        sample = odometry_sample(message)
        if sample is not None:
            with self.lock:
                self.truth[index].add(*sample)

    def _on_occlude(self, request, response):
        self.occluded_until = time.time() + self.parameters['occlusion_s']
        response.success, response.message = True, f'robots covered for {self.parameters["occlusion_s"]:g} s'
        self.get_logger().info(response.message)
        return response

    def _run(self):
        period = 1.0 / self.parameters['fps']
        next_frame = time.monotonic()
        while not self.stop_event.is_set():
            now = time.monotonic()
            if now < next_frame:
                self.stop_event.wait(next_frame - now)
                continue
            if now - next_frame > period:  # too slow for this rate: skip, do not queue
                self.late_frames += int((now - next_frame) / period)
                next_frame = now
            next_frame += period
            try:
                self._frame()
            except Exception as error:  # a bad frame must not kill the camera; it is reported
                self.get_logger().error(f'frame failed: {type(error).__name__}: {error}', throttle_duration_sec=5.0)

    def _frame(self):
        with self.lock:
            received = [truth.received for truth in self.truth]
            lags = [truth.lag for truth in self.truth if truth.received is not None]
            newest = [truth.newest() for truth in self.truth if truth.received is not None]
        # The frame is captured delay_s before now (wall clock: its frame clock and its truth stamp). The ground
        # truth's stamps trail the wall clock by the transport and by any time the simulator skipped on a loaded
        # machine (lag); the robot is drawn where it was at the capture, in that time base, and never past the
        # newest sample: when samples come late the capture is that much earlier, so no pose is ever held.
        capture = time.time() - self.parameters['delay_s']
        lag = min(lags) if lags else 0.0
        if newest:
            capture = min(capture, min(newest) + lag - self.settings.exposure_s / 2)
        if capture <= self.last_capture:
            return  # no newer ground truth since the last frame: the camera drops this one
        self.last_capture = capture
        truth_time = capture - lag
        rate = self.parameters['occlusion_rate']
        if rate > 0 and self.rng.random() < rate / self.parameters['fps']:
            self.occluded_until = max(self.occluded_until, time.time() + self.parameters['occlusion_s'])
        instants = exposure_times(truth_time, self.settings)
        with self.lock:
            poses = [truth.at(instants) for truth in self.truth]
        # A robot whose ground truth stopped coming (simulator gone) is not drawn from a stale pose.
        now = time.time()
        poses = [None if r is None or now - r > HISTORY_S else pose for pose, r in zip(poses, received)]
        occluded = range(len(poses)) if time.time() < self.occluded_until else ()
        started = time.perf_counter()
        image = self.renderer.render(poses, int(capture * 1e9), occluded)
        rendered = time.perf_counter()
        ok, jpeg = cv2.imencode('.jpg', image, [cv2.IMWRITE_JPEG_QUALITY, self.parameters['jpeg_quality']])
        self.hub.publish(jpeg.tobytes())
        self.render_s.append(rendered - started)
        self.encode_s.append(time.perf_counter() - rendered)
        stamp = time_message(capture)
        for publisher, pose in zip(self.seen_publishers, poses):
            if pose is not None:  # what this frame shows: the pose at mid-exposure, stamped with the capture
                publisher.publish(odometry_message(stamp, pose[len(pose) // 2], (0.0, 0.0, 0.0)))
        if self.writer is not None:
            self.writer.write(image if image.ndim == 3 else cv2.cvtColor(image, cv2.COLOR_GRAY2BGR))
            row = [self.frames, f'{capture:.6f}']
            for pose in poses:
                centre = pose[len(pose) // 2] if pose is not None else (math.nan,) * 3
                row += [f'{centre[0]:.7f}', f'{centre[1]:.7f}', f'{math.remainder(centre[2], math.tau):.6f}']
            self.csv.writerow(row)
        self.frames += 1

    def _publish_diagnostics(self):
        now = time.monotonic()
        rate = (self.frames - self.frames_at_report) / max(now - self.report_at, 1e-6)
        self.frames_at_report, self.report_at = self.frames, now
        render = 1e3 * float(np.median(self.render_s)) if self.render_s else 0.0
        encode = 1e3 * float(np.median(self.encode_s)) if self.encode_s else 0.0
        self.render_s, self.encode_s = [], []
        seen = [truth.newest() is not None for truth in self.truth]
        level, message = (OK, f'serving {rate:.1f} fps') if all(seen) else (
            ERROR, 'no ground truth yet on ground_truth/odom (remap sim_node odom:=ground_truth/odom)')
        self.diagnostics.publish(level, message, {
            'url': self.server.url, 'fps_measured': f'{rate:.1f}', 'render_ms_median': f'{render:.2f}',
            'encode_ms_median': f'{encode:.2f}', 'late_frames': self.late_frames, 'clients': self.server.clients,
            'occluded': time.time() < self.occluded_until, 'scheduling': self.scheduling})

    def on_shutdown(self):
        self.stop_event.set()
        self.thread.join(timeout=2.0)
        self.server.stop()
        if self.writer is not None:
            self.writer.release()
            self.csv_file.close()


def main(args=None) -> int:
    return run_node(CameraEmulator, args)


if __name__ == '__main__':
    sys.exit(main())
