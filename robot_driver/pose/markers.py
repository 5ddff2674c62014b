"""Finding a robot in an image: a fiducial on its back (ArUco/AprilTag via cv2.aruco) or two coloured dots.

Fiducial: one marker per robot, its id naming the robot, printed with its top edge towards the robot's head, so
the marker's up is base_link +x. cv2.aruco finds the four corners, refined to sub-pixel (corner refinement
CONTOUR). Dots: a head and a tail dot of two colours (as the paper's DLTdv8 digitizing marked its robot), their
centroids from image moments, the head-tail line giving the heading; one robot per colour pair.

Every detection becomes a floor pose of base_link through the camera model (robot_driver.pose.camera_model) on
the plane at the marker's height. A fiducial's four corners are fitted with a rigid 2-D motion of the marker's
known square: the fit residual, with the known size, is the per-frame quality figure and the measured noise
(position and yaw standard deviations), and a detection whose size or residual is off is an outlier.
"""
import math
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Optional, Sequence

import cv2
import numpy as np

from footpad_robot.bounded_files import load_yaml_mapping
from footpad_robot.paths import config_path

DICTIONARIES = {
    '4x4_50': cv2.aruco.DICT_4X4_50, '4x4_100': cv2.aruco.DICT_4X4_100, '5x5_50': cv2.aruco.DICT_5X5_50,
    '6x6_50': cv2.aruco.DICT_6X6_50, 'apriltag_16h5': cv2.aruco.DICT_APRILTAG_16h5,
    'apriltag_25h9': cv2.aruco.DICT_APRILTAG_25h9, 'apriltag_36h11': cv2.aruco.DICT_APRILTAG_36h11,
}
KINDS = ('aruco', 'dots')
# The corners cv2.aruco returns (top-left, top-right, bottom-right, bottom-left of the printed marker) in the
# marker's own frame with its top towards +x: multiplied by the side length, base_link coordinates.
UNIT_CORNERS = np.array([[0.5, 0.5], [0.5, -0.5], [-0.5, -0.5], [-0.5, 0.5]])
MIN_SIGMA_PX = 0.05  # no detection is better than this; keeps the covariance positive definite


@dataclass(frozen=True)
class MarkerSpec:
    """What the robots carry and how it is found. Lengths in metres, colours as HSV ranges (OpenCV: H 0..180)."""
    kind: str = 'aruco'
    dictionary: str = '4x4_50'
    size_m: float = 0.010                  # fiducial: outer edge of the black border
    height_m: float = 0.002                # the marker plane above the floor (the robot's back)
    offset_xy_m: Sequence[float] = (0.0, 0.0)  # marker centre in base_link
    max_size_error: float = 0.2            # a fiducial whose fitted size is off by more than this fraction: outlier
    max_residual_px: float = 2.0           # ... or whose corners miss the square by more than this (RMS)
    head_hsv: Sequence[Sequence[int]] = ((0, 120, 80), (10, 255, 255))      # dots: red head
    tail_hsv: Sequence[Sequence[int]] = ((100, 120, 80), (130, 255, 255))   # dots: blue tail
    dot_spacing_m: float = 0.012           # dots: head to tail distance
    dot_diameter_m: float = 0.004

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f'marker kind {self.kind!r}: must be one of {", ".join(KINDS)}')
        if self.kind == 'aruco' and self.dictionary not in DICTIONARIES:
            raise ValueError(f'marker dictionary {self.dictionary!r}: must be one of {", ".join(DICTIONARIES)}')
        for name in ('size_m', 'dot_spacing_m', 'dot_diameter_m', 'max_size_error', 'max_residual_px'):
            if not (getattr(self, name) > 0 and math.isfinite(getattr(self, name))):
                raise ValueError(f'marker {name} must be a positive number, got {getattr(self, name)}')
        if not (0 <= self.height_m < 1):
            raise ValueError(f'marker height_m must be in [0, 1) m, got {self.height_m}')


def load_marker_spec(name_or_path) -> MarkerSpec:
    """config/markers/<name>.yaml or a path -> MarkerSpec; ValueError naming the file and the problem."""
    text = str(name_or_path)
    path = Path(text) if '/' in text or text.endswith(('.yaml', '.yml')) else Path(config_path('markers', text + '.yaml'))
    document = load_yaml_mapping(path, 'marker file')
    known = {f.name for f in fields(MarkerSpec)}
    unknown = sorted(set(document) - known)
    if unknown:
        # At most a few named: a file of another kind (a robot preset) has dozens, and the message stays one line.
        shown = ', '.join(map(repr, unknown[:4])) + (f' and {len(unknown) - 4} more' if len(unknown) > 4 else '')
        raise ValueError(f'{path}: unknown marker setting(s) {shown} (known: {sorted(known)})')
    try:
        return MarkerSpec(**document)
    except (TypeError, ValueError) as error:
        raise ValueError(f'{path}: {error}') from None


@dataclass(frozen=True)
class Detection:
    """Image points of one marker: a fiducial's 4 corners or a dot pair's head and tail [px, distorted image]."""
    marker_id: int          # the fiducial's id; -1 for dots
    points_px: np.ndarray


@dataclass(frozen=True)
class Measurement:
    """One detection as a floor pose of base_link, with its measured noise."""
    marker_id: int
    x: float
    y: float
    yaw: float
    position_sigma_m: float
    yaw_sigma_rad: float
    residual_px: float      # RMS misfit of the points to the marker's known shape
    quality: float          # 1 = a perfect fit, 0 = at the outlier threshold
    size_ratio: float       # fitted size / known size
    centre_px: tuple        # where it was in the image (for the next search window)

    @property
    def pose(self):
        return self.x, self.y, self.yaw


def aruco_detector(spec: MarkerSpec):
    """A cv2.aruco detector for the spec's dictionary with sub-pixel corner refinement.

    CONTOUR refinement (corners from lines fitted to the marker's edge, to sub-pixel) over SUBPIX (cornerSubPix):
    on a marker of 25-50 px, 4-8 px per bit, cornerSubPix's window reaches the bits inside and pulls the
    corners, which turned into a heading error of 1.5 degrees RMS at 0.4 mm/px; CONTOUR measured 0.21 degrees
    there and 0.05 degrees at 0.2 mm/px (position 0.14 and 0.07 mm RMS), on rendered frames of both cameras."""
    parameters = cv2.aruco.DetectorParameters()
    parameters.cornerRefinementMethod = cv2.aruco.CORNER_REFINE_CONTOUR
    parameters.cornerRefinementMaxIterations = 50
    parameters.cornerRefinementMinAccuracy = 0.01
    return cv2.aruco.ArucoDetector(cv2.aruco.getPredefinedDictionary(DICTIONARIES[spec.dictionary]), parameters)


def marker_image(spec: MarkerSpec, marker_id: int, pixels: int) -> np.ndarray:
    """The printed fiducial (uint8, pixels x pixels, the black border at the edge), top edge = robot head."""
    dictionary = cv2.aruco.getPredefinedDictionary(DICTIONARIES[spec.dictionary])
    return cv2.aruco.generateImageMarker(dictionary, int(marker_id), int(pixels))


def to_gray(image: np.ndarray) -> np.ndarray:
    return image if image.ndim == 2 else cv2.cvtColor(image, cv2.COLOR_BGR2GRAY)


def detect_fiducials(detector, gray: np.ndarray, origin=(0, 0)) -> list:
    """Every fiducial in gray (a whole image or a window of one at origin (x, y) in the image)."""
    corners, ids, _ = detector.detectMarkers(gray)
    if ids is None:
        return []
    shift = np.asarray(origin, float)
    return [Detection(int(marker_id), c.reshape(4, 2).astype(float) + shift) for c, marker_id in zip(corners, ids.ravel())]


def detect_dots(spec: MarkerSpec, bgr: np.ndarray, metres_per_px: float, origin=(0, 0)) -> list:
    """Head/tail pairs in a colour image: each head blob paired with the tail blob nearest the known spacing."""
    if bgr.ndim != 3:
        return []
    hsv = cv2.cvtColor(bgr, cv2.COLOR_BGR2HSV)
    dot_area_px = math.pi * (spec.dot_diameter_m / 2 / metres_per_px) ** 2
    spacing_px = spec.dot_spacing_m / metres_per_px
    blobs = []
    for low, high in (spec.head_hsv, spec.tail_hsv):
        mask = cv2.inRange(hsv, np.array(low, np.uint8), np.array(high, np.uint8))
        count, _, stats, centroids = cv2.connectedComponentsWithStats(mask)
        keep = [(centroids[k], stats[k, cv2.CC_STAT_AREA]) for k in range(1, count)
                if 0.3 * dot_area_px <= stats[k, cv2.CC_STAT_AREA] <= 3.0 * dot_area_px]
        blobs.append(keep)
    pairs = []
    for head, _ in blobs[0]:
        candidates = [(abs(math.dist(head, tail) - spacing_px), tail) for tail, _ in blobs[1]]
        if candidates:
            miss, tail = min(candidates, key=lambda c: c[0])
            if miss < 0.35 * spacing_px:
                pairs.append(Detection(-1, np.array([head, tail], float) + np.asarray(origin, float)))
    return pairs


def _rigid_fit(model: np.ndarray, measured: np.ndarray):
    """The rotation angle and translation taking model points onto measured ones (least squares), and the
    scale the measured points would need (for the size check)."""
    model_mean, measured_mean = model.mean(axis=0), measured.mean(axis=0)
    a, b = model - model_mean, measured - measured_mean
    angle = math.atan2(float(np.sum(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0])), float(np.sum(a * b)))
    rotation = np.array([[math.cos(angle), -math.sin(angle)], [math.sin(angle), math.cos(angle)]])
    scale = float(np.sum(b * (a @ rotation.T)) / np.sum(a * a))
    translation = measured_mean - model_mean @ rotation.T
    residuals = measured - (model @ rotation.T + translation)
    return angle, translation, scale, residuals


def measure(spec: MarkerSpec, camera, detection: Detection) -> Optional[Measurement]:
    """The floor pose of base_link from one detection, or None for an outlier (wrong size, poor fit)."""
    points = np.asarray(detection.points_px, float)
    if not np.all(np.isfinite(points)):
        return None
    floor = camera.to_floor(points, spec.height_m)
    metres_per_px = camera.metres_per_px(floor.mean(axis=0))
    offset = np.asarray(spec.offset_xy_m, float)
    if spec.kind == 'aruco':
        model = UNIT_CORNERS * spec.size_m + offset
    else:
        model = np.array([[0.5, 0.0], [-0.5, 0.0]]) * spec.dot_spacing_m + offset
    angle, translation, scale, residuals = _rigid_fit(model, floor)
    # The rigid fit maps the marker's model (in base_link) onto the floor: that map is base_link's pose.
    residual_m = float(np.sqrt(np.mean(np.sum(residuals ** 2, axis=1))))
    residual_px = residual_m / metres_per_px
    if abs(scale - 1.0) > spec.max_size_error or residual_px > spec.max_residual_px:
        return None
    points_count = len(model)
    # Noise of one image coordinate: the residual corrected for the 3 fitted parameters (dots: 4 coordinates,
    # 3 parameters, the residual is mostly the spacing error; floor at MIN_SIGMA_PX either way).
    dof = max(2 * points_count - 3, 1)
    sigma_m = max(residual_m * math.sqrt(2 * points_count / dof) / math.sqrt(2), MIN_SIGMA_PX * metres_per_px)
    spread = float(np.sqrt(np.sum((model - model.mean(axis=0)) ** 2)))
    quality = max(0.0, 1.0 - residual_px / spec.max_residual_px) * max(
        0.0, 1.0 - abs(scale - 1.0) / spec.max_size_error)
    centre = points.mean(axis=0)
    return Measurement(detection.marker_id, float(translation[0]), float(translation[1]),
                       math.remainder(angle, math.tau), sigma_m / math.sqrt(points_count), sigma_m / spread,
                       residual_px, quality, scale, (float(centre[0]), float(centre[1])))
