"""Frames in, robot poses out (pure): detection, outlier rejection, filtering and lost-track logic per robot.

Each robot (a fiducial id, or the one dot pair) is searched first in a window round where its filter predicts
it (a few marker sizes, plus the motion since the last frame), which keeps a 1280x720 frame at a few
milliseconds; a robot not found there, or not tracked yet, is searched in the whole frame. A detection that
fails the marker checks (size, fit residual: robot_driver.pose.markers) or the filter's gate
(robot_driver.pose.track_filter) is an outlier and counted. A robot with no accepted detection for
`lost_after_s` is lost: the tracker reports it once (event 'lost'), yields no estimate for it until it is seen
again (event 'recovered', the filter restarted) and the node publishes no odom for it meanwhile.
"""
import math
from dataclasses import dataclass, field
from typing import List, Optional

import cv2
import numpy as np

from robot_driver.pose.markers import (
    MarkerSpec, Measurement, aruco_detector, detect_dots, detect_fiducials, measure, to_gray)
from robot_driver.pose.track_filter import Estimate, FilterSettings, PoseFilter

# Half-size of the search window, in marker sizes: the marker's half-diagonal is 0.71 of them, so 1.5 leaves
# most of a marker size for the prediction's error (a fraction of a millimetre while tracking) and the quiet
# zone. 3.0 took the robot's whole 30 mm body into a window round a 10 mm marker, whose outline and edges
# cv2.aruco then examined as candidates: 11.5 ms against 1.7 ms per 1280x720 frame, the same accuracy
# (bench/pose_latency.py).
SEARCH_WINDOW_MARKERS = 1.5
SEARCH_SPEED_M_S = 0.3        # plus the distance the robot can go at this speed since its last sighting
# A whole-frame search for fiducials runs on a copy reduced so that the marker keeps this many pixels a side
# (cv2.aruco reads its 6 cells at 4 px each), then again at full resolution in a window round each marker found
# there, for sub-pixel corners from the full image. At 1280x720 and 0.2 mm/px (50 px markers) that is half
# size: a quarter of the pixels for the search that acquires a robot and recovers a lost one.
COARSE_MARKER_PX = 24


@dataclass
class RobotTrack:
    marker_id: int
    filter: PoseFilter
    state: str = 'searching'          # searching (never seen) | tracking | lost
    last_seen_s: Optional[float] = None
    lost_since_s: Optional[float] = None
    frames: int = 0
    detections: int = 0
    outliers: int = 0
    last_measurement: Optional[Measurement] = None


@dataclass
class FrameResult:
    """What one frame gave: per robot an Estimate (None: not measured in this frame) and the state events."""
    time_s: float
    estimates: List[Optional[Estimate]]
    measurements: List[Optional[Measurement]]
    events: List[tuple] = field(default_factory=list)   # (robot index, 'lost' | 'recovered' | 'found', seconds)
    full_frame_search: bool = False


class PoseTracker:
    def __init__(self, camera, spec: MarkerSpec, marker_ids, filter_settings: FilterSettings = FilterSettings(),
                 lost_after_s: float = 0.2, window_markers: float = SEARCH_WINDOW_MARKERS):
        if not marker_ids:
            raise ValueError('at least one marker id (robot) to track')
        if spec.kind == 'dots' and len(marker_ids) != 1:
            raise ValueError('dot markers carry no id: one robot per tracker (use fiducials for a fleet)')
        if len(set(marker_ids)) != len(marker_ids):
            raise ValueError(f'marker ids must be distinct, got {list(marker_ids)}')
        self.camera, self.spec = camera, spec
        self.lost_after_s, self.window_markers = lost_after_s, window_markers
        self.detector = aruco_detector(spec) if spec.kind == 'aruco' else None
        self.robots = [RobotTrack(int(marker_id), PoseFilter(filter_settings)) for marker_id in marker_ids]
        self.metres_per_px = camera.metres_per_px()
        self.marker_px = spec.size_m / self.metres_per_px
        self.coarse = int(self.marker_px // COARSE_MARKER_PX) if spec.kind == 'aruco' else 1

    def _detect(self, image, window=None):
        origin = (0, 0)
        if window is not None:
            x0, y0, x1, y1 = window
            image, origin = image[y0:y1, x0:x1], (x0, y0)
        if self.spec.kind == 'aruco':
            return detect_fiducials(self.detector, to_gray(image), origin)
        return detect_dots(self.spec, image, self.metres_per_px, origin)

    def _window(self, robot: RobotTrack, time_s):
        predicted = robot.filter.predicted_pose(time_s)
        if robot.state != 'tracking' or predicted is None:
            return None
        centre = self.camera.project([predicted[:2]], self.spec.height_m)[0]
        if not np.all(np.isfinite(centre)):
            return None
        reach_m = self.window_markers * max(self.spec.size_m, self.spec.dot_spacing_m) + SEARCH_SPEED_M_S * max(
            0.0, time_s - robot.last_seen_s)
        return self._clip(centre, reach_m / self.metres_per_px)

    def _clip(self, centre, half):
        """The window of half-size half [px] round centre, inside the image; None when too small to search."""
        x0, y0 = int(max(centre[0] - half, 0)), int(max(centre[1] - half, 0))
        x1, y1 = int(min(centre[0] + half, self.camera.width)), int(min(centre[1] + half, self.camera.height))
        return (x0, y0, x1, y1) if x1 - x0 > 8 and y1 - y0 > 8 else None

    def _search_frame(self, image):
        """Every marker in the whole frame: coarse first (COARSE_MARKER_PX), each of this tracker's markers found
        there detected again at full resolution round where it was; the full-resolution search when the coarse
        one finds none of them (a marker too blurred or too cut by the edge for the reduced copy)."""
        if self.coarse > 1:
            reduced = cv2.resize(to_gray(image), None, fx=1.0 / self.coarse, fy=1.0 / self.coarse,
                                 interpolation=cv2.INTER_AREA)
            wanted = {robot.marker_id for robot in self.robots}
            detections = []
            for hit in detect_fiducials(self.detector, reduced):
                window = self._clip((hit.points_px.mean(axis=0) + 0.5) * self.coarse - 0.5,
                                    self.window_markers * self.marker_px) if hit.marker_id in wanted else None
                if window is not None:
                    detections += [d for d in self._detect(image, window) if d.marker_id == hit.marker_id]
            if detections:
                return detections
        return self._detect(image)

    def _pick(self, robot: RobotTrack, detections):
        """This robot's accepted measurement among detections (its id; for dots the pair nearest its prediction)."""
        candidates = [d for d in detections if self.spec.kind == 'dots' or d.marker_id == robot.marker_id]
        measurements = []
        for detection in candidates:
            measurement = measure(self.spec, self.camera, detection)
            if measurement is None:
                robot.outliers += 1
            else:
                measurements.append(measurement)
        if not measurements:
            return None
        predicted = robot.filter.predicted_pose(robot.last_seen_s or 0.0) if robot.state == 'tracking' else None
        if predicted is None:
            return max(measurements, key=lambda m: m.quality)
        return min(measurements, key=lambda m: math.hypot(m.x - predicted[0], m.y - predicted[1]))

    def process(self, image: np.ndarray, time_s: float) -> FrameResult:
        """One frame captured at time_s [s]."""
        result = FrameResult(time_s, [None] * len(self.robots), [None] * len(self.robots))
        if image is None or image.size == 0:
            self._age(result)
            return result
        full_frame = None
        for index, robot in enumerate(self.robots):
            robot.frames += 1
            window = self._window(robot, time_s)
            measurement = self._pick(robot, self._detect(image, window)) if window is not None else None
            if measurement is None:
                if full_frame is None:
                    full_frame = self._search_frame(image)
                    result.full_frame_search = True
                measurement = self._pick(robot, full_frame)
            if measurement is None:
                continue
            robot.detections += 1
            estimate = robot.filter.update(time_s, measurement.pose, measurement.position_sigma_m,
                                           measurement.yaw_sigma_rad)
            if estimate is None:
                robot.outliers += 1
                continue
            if robot.state == 'lost':
                result.events.append((index, 'recovered', time_s - robot.lost_since_s))
            elif robot.state == 'searching':
                result.events.append((index, 'found', 0.0))
            robot.state, robot.last_seen_s, robot.last_measurement = 'tracking', time_s, measurement
            result.estimates[index], result.measurements[index] = estimate, measurement
        self._age(result)
        return result

    def _age(self, result: FrameResult):
        """Robots unseen for lost_after_s become lost (and their filters restart when they are seen again)."""
        for index, robot in enumerate(self.robots):
            if robot.state == 'tracking' and result.time_s - robot.last_seen_s > self.lost_after_s:
                robot.state, robot.lost_since_s = 'lost', robot.last_seen_s
                robot.filter.reset()
                result.events.append((index, 'lost', result.time_s - robot.last_seen_s))
