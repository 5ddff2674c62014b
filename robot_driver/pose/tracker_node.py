"""pose_tracker: an overhead camera's frames in, each robot's `odom` out (the same contract as sim_node's).

Reads `source` (a /dev/videoN or its index, an http:// MJPEG or rtsp:// stream URL, or a video file replayed
at its frame rate: robot_driver.pose.frame_source) on a thread of its own, finds each robot's marker
(robot_driver.pose.tracker) and publishes nav_msgs/Odometry through footpad_robot.odometry: frame `odom` (the
floor frame of `camera_config`) -> `base_link`, twist in base_link, covariance from the filter fed by each
frame's measured noise, stamped with the frame's capture time: the frame's own (a video file; with
`capture_stamp: frame_clock`, the time the camera wrote into its pixels) or, for a live camera, the arrival
time minus `capture_latency_s` (exposure, readout, transfer: measure it, docs/pose_tracking.md).

One robot on this node's own `odom`, or with `robots` a list of namespaces, robot k (marker_ids[k]) on
`<ns_k>/odom`, `<ns_k>/diagnostics`.

Lost track (no accepted detection for `lost_after_s`): no odom for that robot (downstream nodes already treat
stale odom: the follower stops, or goes on open loop, by its `lost_track_policy`), its diagnostics at ERROR,
a warning every `warn_period_s`; when the marker is seen again the filter restarts and odom resumes. A source
that fails or disappears is reopened every `reconnect_s`, with the same reporting. Nothing here touches the
drive: losing the pose never raises the voltage.
"""
import math
import sys
import threading
import time
from dataclasses import dataclass

import numpy as np
from nav_msgs.msg import Odometry
from rclpy.node import Node

from footpad_robot.diagnostics import ERROR, OK, WARN, DiagnosticsPublisher, status_name
from footpad_robot.frames import RobotGeometry
from footpad_robot.node_runner import run_node
from footpad_robot.odom_tf import ROBOT_PARAMETER, TF_PARAMETERS, OdomTf
from footpad_robot.odometry import odometry_message, planar_covariance_matrix, time_message
from footpad_robot.parameters import ParameterSpec, declare_parameters
from footpad_robot.realtime_priority import apply_and_log
from robot_driver.pose import frame_clock
from robot_driver.pose.camera_model import load_camera
from robot_driver.pose.frame_source import FrameSource, LatestFrame
from robot_driver.pose.markers import load_marker_spec
from robot_driver.pose.pose_source_parameters import POSE_SOURCE_PARAMETERS
from robot_driver.pose.track_filter import FilterSettings
from robot_driver.pose.tracker import PoseTracker
from robot_sim.presets import load_robot
from robot_sim.sim_node import robot_namespaces

LATENCY_WINDOW = 600  # frames kept for the latency figures in diagnostics

PARAMETERS = [
    ParameterSpec('source', 'string', 'camera: /dev/videoN or N, an http(s)/rtsp URL, or a video file', read_only=True),
    ParameterSpec('camera_config', 'string', 'camera calibration: config/camera/<name>.yaml or a path '
                  '(calibrate_camera writes it)', read_only=True),
    ParameterSpec('marker', 'string', "the robots' marker: config/markers/<name>.yaml or a path", read_only=True),
    ParameterSpec('marker_ids', 'int[]', 'fiducial id of each robot (one per entry of robots, or one)', read_only=True),
    ParameterSpec('robots', 'string[]', "robot namespaces, <ns>/odom each; empty: one robot on this node's odom",
                  read_only=True),
    ParameterSpec('capture_stamp', 'string', 'live sources: arrival (arrival - capture_latency_s) or frame_clock '
                  '(the time the camera wrote into the frame)', read_only=True, choices=('arrival', 'frame_clock')),
    ParameterSpec('capture_latency_s', 'double', 'live sources, arrival stamping: capture -> arrival delay [s]',
                  read_only=True, range=(0.0, 1.0)),
    ParameterSpec('width', 'int', 'device: requested image width (0: the driver\'s)', read_only=True, range=(0, 16384)),
    ParameterSpec('height', 'int', 'device: requested image height (0: the driver\'s)', read_only=True,
                  range=(0, 16384)),
    ParameterSpec('fps', 'double', 'device: requested frame rate (0: the driver\'s)', read_only=True,
                  range=(0.0, 1000.0)),
    ParameterSpec('exposure', 'double', 'device: requested exposure, in the driver\'s units (0: automatic)',
                  read_only=True, range=(-10000.0, 10000.0)),
    ROBOT_PARAMETER,
] + POSE_SOURCE_PARAMETERS + TF_PARAMETERS


@dataclass
class RobotOutput:
    label: str
    publisher: object
    diagnostics: DiagnosticsPublisher
    message: Odometry
    frames: object  # footpad_robot.frames.RobotFrames
    published: int = 0
    warned_at: float = -math.inf
    lost_at: float = None  # steady time the robot was last seen before it was lost


def latency_figures(latencies) -> dict:
    """Median and p99 [ms] of the last frames' capture -> publish (latency_ms_*), and its two parts: capture ->
    arrival here (the camera's exposure, readout and transfer: what capture_latency_s should be, when the stamps
    come from the frame clock) and arrival -> publish (decode, search, filter, publish)."""
    figures = {}
    for column, name in enumerate(('latency', 'arrival_latency', 'processing')):
        values = latencies[:, column] if len(latencies) else ()
        figures[f'{name}_ms_median'] = f'{1e3 * np.median(values):.1f}' if len(values) else ''
        figures[f'{name}_ms_p99'] = f'{1e3 * np.percentile(values, 99):.1f}' if len(values) else ''
    return figures


class PoseTrackerNode(Node):
    def __init__(self):
        super().__init__('pose_tracker')
        self.parameters = p = declare_parameters(self, PARAMETERS)
        self.camera = load_camera(p['camera_config'])
        self.spec = load_marker_spec(p['marker'])
        namespaces = robot_namespaces(p['robots'])
        ids = list(p['marker_ids'])
        if len(ids) != len(namespaces):
            raise ValueError(f'marker_ids {ids}: one id per robot ({len(namespaces)} robot(s))')
        self.tracker = PoseTracker(self.camera, self.spec, ids,
                                   FilterSettings(p['acceleration_sigma'], p['angular_acceleration_sigma']),
                                   p['lost_after_s'])
        self.source = FrameSource(p['source'], p['width'], p['height'], p['fps'], p['exposure'],
                                  gray=self.spec.kind == 'aruco')
        self.reader = LatestFrame(self.source, p['reconnect_s'], self._on_source)
        self.tf = OdomTf(self, p)
        frames = self.tf.add_robots(namespaces, RobotGeometry.from_preset(load_robot(p['robot']), self.tf.gas_sensor_xyz))
        self.outputs = []
        for namespace, marker_id, robot_frames in zip(namespaces, ids, frames):
            prefix = f'{namespace}/' if namespace else ''
            label = f'{namespace or "robot"} (marker {marker_id})'
            self.outputs.append(RobotOutput(label, self.create_publisher(Odometry, prefix + 'odom', 10),
                                            DiagnosticsPublisher(self, 'camera', status_name(self, namespace.strip('/'))),
                                            Odometry(), robot_frames))
        self.lock = threading.Lock()
        self.source_problem = 'not opened yet'
        self.source_text = ''
        self.frames = self.frames_at_report = 0
        self.rate = 0.0
        self.status_lock = threading.Lock()
        self.latencies = []
        self.stop_event = threading.Event()
        self.thread = threading.Thread(target=self._run, name='frames', daemon=True)
        self.report_at = time.monotonic()
        self.create_timer(1.0, self._publish_diagnostics)
        self.reader.start()
        self.thread.start()
        self.scheduling = apply_and_log(self.get_logger(), p['realtime_priority'])
        self.get_logger().info(
            f"pose_tracker started: source {p['source'] or '(none)'}, camera {p['camera_config']} "
            f"({self.camera.metres_per_px() * 1e3:.3f} mm/px), marker {p['marker']} ({self.spec.kind}), "
            f"{len(ids)} robot(s) {ids}, stamps {'file time' if self.source.kind == 'file' else p['capture_stamp']}")

    # the frame thread (the source is read on another: robot_driver.pose.frame_source.LatestFrame)

    def _run(self):
        p = self.parameters
        last = None  # (stamp, arrival) of the newest frame
        while not self.stop_event.is_set():
            frame = self.reader.get(timeout=0.1)
            if frame is None:
                # No frame: robots still age into lost, on the frames' own clock (they may trail the wall clock).
                self._process(None, time.time() if last is None else last[0] + time.time() - last[1])
                continue
            image, stamp, arrival = frame
            if stamp is None:
                embedded = frame_clock.read(image) if p['capture_stamp'] == 'frame_clock' else None
                stamp = embedded * 1e-9 if embedded else arrival - p['capture_latency_s']
            last = (stamp, arrival)
            self._process(image, stamp, arrival)

    def _on_source(self, problem, text):
        """The reader's news: problem (None when the source opened, with text saying what it gives)."""
        with self.lock:
            changed, self.source_problem = problem != self.source_problem, problem
        if problem is None:
            self.get_logger().info(f'reading {text}')
        elif changed:
            self.get_logger().error(f'camera source: {problem}; no odom until it is back (trying again every '
                                    f'{self.parameters["reconnect_s"]:g} s)')

    def _process(self, image, stamp, arrival=None):
        result = self.tracker.process(image, stamp)
        published = []
        for index, estimate in enumerate(result.estimates):
            if estimate is None:
                continue
            output = self.outputs[index]
            message = odometry_message(time_message(estimate.time_s), estimate.pose, estimate.twist,
                                       planar_covariance_matrix(estimate.pose_covariance),
                                       planar_covariance_matrix(estimate.twist_covariance),
                                       output.frames.odom, output.frames.base_link, message=output.message)
            output.publisher.publish(message)
            output.published += 1
            published.append(message)
        if published:
            self.tf.publish(published)
        published = time.time()
        for index, event, seconds in result.events:
            label = self.outputs[index].label
            if event == 'lost':
                self.get_logger().error(f'{label}: track lost (not seen for {seconds:.2f} s): no odom until it is '
                                        'seen again')
                self.outputs[index].warned_at = time.monotonic()
                self.outputs[index].lost_at = time.monotonic() - seconds
            elif event == 'recovered':
                self.get_logger().info(f'{label}: track recovered after {seconds:.2f} s')
            else:
                self.get_logger().info(f'{label}: found')
        self._warn_lost()
        if any(event in ('lost', 'recovered') for _, event, _ in result.events):
            self._publish_status()
        if image is not None:
            with self.lock:
                self.frames += 1
                # (capture -> publish, capture -> arrival, arrival -> publish): the camera's share and ours
                self.latencies.append((published - stamp, arrival - stamp, published - arrival))
                del self.latencies[:-LATENCY_WINDOW]

    def _warn_lost(self):
        now = time.monotonic()
        for robot, output in zip(self.tracker.robots, self.outputs):
            if robot.state == 'tracking' or now - output.warned_at < self.parameters['warn_period_s']:
                continue
            output.warned_at = now
            since = 'never seen' if output.lost_at is None else f'lost {now - output.lost_at:.1f} s ago'
            self.get_logger().warning(f'{output.label}: no track ({since}); no odom published for it')

    # diagnostics

    def _publish_diagnostics(self):
        """Every second (the timer): the frame rate over the second, then every robot's status."""
        now = time.monotonic()
        with self.lock:
            frames = self.frames
        self.rate = (frames - self.frames_at_report) / max(now - self.report_at, 1e-6)
        self.frames_at_report, self.report_at = frames, now
        self._publish_status()

    def _publish_status(self):
        """Every robot's status; also at once when a track is lost or recovered (from the frame thread), so the
        ERROR does not wait for the next second."""
        with self.status_lock:
            now, rate = time.monotonic(), self.rate
            with self.lock:
                problem, latencies = self.source_problem, np.array(self.latencies).reshape(-1, 3)
            if problem:
                self._warn_source(problem)
            for robot, output in zip(self.tracker.robots, self.outputs):
                measurement = robot.last_measurement
                values = {'source': self.parameters['source'], 'frame_rate_measured': f'{rate:.1f}',
                          'state': robot.state, 'marker_id': robot.marker_id, 'frames': robot.frames,
                          'detections': robot.detections, 'frames_skipped': self.reader.skipped, 'outliers': robot.outliers, 'odom_published': output.published,
                          'scheduling': self.scheduling,
                          **latency_figures(latencies)}
                if measurement is not None:
                    values.update(quality=f'{measurement.quality:.3f}', residual_px=f'{measurement.residual_px:.3f}',
                                  position_sigma_m=f'{measurement.position_sigma_m:.2e}',
                                  yaw_sigma_rad=f'{measurement.yaw_sigma_rad:.2e}')
                if problem:
                    level, text = ERROR, f'camera source: {problem}'
                elif robot.state == 'lost':
                    lost_for = now - output.lost_at if output.lost_at is not None else 0.0
                    level, text = ERROR, f'track lost: marker {robot.marker_id} not seen for {lost_for:.1f} s; no odom'
                elif robot.state == 'searching':
                    level, text = WARN, f'searching: marker {robot.marker_id} not seen yet; no odom'
                else:
                    level, text = OK, f'tracking at {rate:.1f} fps'
                output.diagnostics.publish(level, text, values)

    def _warn_source(self, problem):
        output = self.outputs[0]
        now = time.monotonic()
        if now - output.warned_at >= self.parameters['warn_period_s']:
            output.warned_at = now
            self.get_logger().warning(f'camera source: {problem}; no odom')

    def on_shutdown(self):
        self.stop_event.set()
        self.thread.join(timeout=5.0)
        self.reader.stop()


def main(args=None) -> int:
    return run_node(PoseTrackerNode, args)


if __name__ == '__main__':
    sys.exit(main())
