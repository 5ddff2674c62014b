"""An overhead camera's calibration: pinhole intrinsics with lens distortion, and where the floor is.

The floor frame is the `odom` frame of REP 103/105: metres, x and y on the floor, z up. The camera's pose is
the rotation (Rodrigues vector) and translation that take floor points into the camera frame (OpenCV's
convention: x right, y down, z along the optical axis). A point at height h above the floor (the marker on the
robot's back) maps to undistorted pixels through the plane homography K [r1 r2 (t + h r3)], so a marker a few
millimetres above the floor is not mistaken for one further out from the optical axis.

Files: the intrinsics in ROS camera_info YAML (image_width, image_height, camera_name, camera_matrix,
distortion_model plumb_bob, distortion_coefficients, as camera_calibration_parsers writes them), plus a `floor`
section: rotation_rodrigues, translation_m, and the floor-to-pixel homography for reference, and `provenance`.
"""
import math
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np
import yaml

from footpad_robot.bounded_files import InputFileError, load_yaml_mapping
from footpad_robot.paths import config_path

CAMERA_CONFIG_DIR = 'camera'


class CameraConfigError(ValueError):
    """A camera calibration file that cannot be used; the message names the file and the problem."""


@dataclass(frozen=True)
class CameraModel:
    width: int
    height: int
    camera_matrix: np.ndarray      # 3x3 [px]
    distortion: np.ndarray         # k1, k2, p1, p2, k3 (OpenCV plumb_bob)
    rotation: np.ndarray           # Rodrigues vector, floor -> camera
    translation: np.ndarray        # floor origin in the camera frame [m]
    name: str = 'overhead'
    provenance: dict = field(default_factory=dict)

    @classmethod
    def overhead(cls, width: int, height: int, metres_per_px: float, centre_xy=(0.0, 0.0), height_m: float = 0.5,
                 distortion=(0.0, 0.0, 0.0, 0.0, 0.0), yaw: float = 0.0, tilt=(0.0, 0.0), name='overhead',
                 provenance=None):
        """A camera looking straight down (up to tilt, radians about the floor x and y axes) at height_m above
        the floor point centre_xy, with metres_per_px at the floor in the image centre; image x along the
        floor's +x and image up along +y when yaw is 0."""
        focal = height_m / metres_per_px
        matrix = np.array([[focal, 0.0, (width - 1) / 2.0], [0.0, focal, (height - 1) / 2.0], [0.0, 0.0, 1.0]])
        looking_down = np.diag([1.0, -1.0, -1.0])  # camera x = floor x, camera y = -floor y, optical axis down
        spin = cv2.Rodrigues(np.array([0.0, 0.0, yaw]))[0]
        tip = cv2.Rodrigues(np.array([tilt[0], tilt[1], 0.0]))[0]
        rotation = looking_down @ (tip @ spin).T
        centre = np.array([centre_xy[0], centre_xy[1], height_m])
        return cls(int(width), int(height), matrix, np.asarray(distortion, float), cv2.Rodrigues(rotation)[0].ravel(),
                   -rotation @ centre, name, dict(provenance or {}))

    # geometry

    @property
    def rotation_matrix(self) -> np.ndarray:
        return cv2.Rodrigues(np.asarray(self.rotation, float))[0]

    def plane_homography(self, plane_height_m: float = 0.0) -> np.ndarray:
        """Floor (x, y, 1) at z = plane_height_m -> undistorted homogeneous pixels."""
        rotation = self.rotation_matrix
        columns = np.column_stack([rotation[:, 0], rotation[:, 1],
                                   np.asarray(self.translation, float) + plane_height_m * rotation[:, 2]])
        return self.camera_matrix @ columns

    def project(self, floor_xy, plane_height_m: float = 0.0) -> np.ndarray:
        """Floor points (N, 2) at that height -> distorted image pixels (N, 2)."""
        points = np.asarray(floor_xy, float).reshape(-1, 2)
        points3 = np.column_stack([points, np.full(len(points), plane_height_m)])
        pixels, _ = cv2.projectPoints(points3, np.asarray(self.rotation, float), np.asarray(self.translation, float),
                                      self.camera_matrix, self.distortion)
        return pixels.reshape(-1, 2)

    def undistort(self, pixels) -> np.ndarray:
        """Distorted image pixels (N, 2) -> undistorted pixels of the same camera matrix."""
        points = np.asarray(pixels, np.float64).reshape(-1, 1, 2)
        return cv2.undistortPoints(points, self.camera_matrix, self.distortion, P=self.camera_matrix).reshape(-1, 2)

    def to_floor(self, pixels, plane_height_m: float = 0.0) -> np.ndarray:
        """Distorted image pixels (N, 2) -> floor points (N, 2) on the plane at that height [m]."""
        undistorted = self.undistort(pixels)
        homogeneous = np.column_stack([undistorted, np.ones(len(undistorted))]) @ np.linalg.inv(
            self.plane_homography(plane_height_m)).T
        return homogeneous[:, :2] / homogeneous[:, 2:3]

    def floor_maps(self, plane_height_m: float = 0.0):
        """For every pixel of the image, the floor point it sees on that plane: (map_x, map_y) float32 [m]."""
        columns, rows = np.meshgrid(np.arange(self.width, dtype=np.float64), np.arange(self.height, dtype=np.float64))
        floor = self.to_floor(np.column_stack([columns.ravel(), rows.ravel()]), plane_height_m)
        return (floor[:, 0].reshape(self.height, self.width).astype(np.float32),
                floor[:, 1].reshape(self.height, self.width).astype(np.float32))

    def metres_per_px(self, floor_xy=None) -> float:
        """Image scale at a floor point (default: the point under the image centre) [m/px]."""
        if floor_xy is None:
            floor_xy = self.to_floor([[(self.width - 1) / 2.0, (self.height - 1) / 2.0]])[0]
        a, b = self.project([floor_xy, (floor_xy[0] + 1e-3, floor_xy[1])])
        return 1e-3 / float(np.hypot(*(b - a)))

    # files

    def to_dict(self) -> dict:
        matrix = [float(v) for v in np.asarray(self.camera_matrix).ravel()]
        return {
            'image_width': self.width, 'image_height': self.height, 'camera_name': self.name,
            'camera_matrix': {'rows': 3, 'cols': 3, 'data': matrix},
            'distortion_model': 'plumb_bob',
            'distortion_coefficients': {'rows': 1, 'cols': 5, 'data': [float(v) for v in self.distortion]},
            'floor': {
                'frame': 'odom (REP 103: metres, z up); rotation/translation take floor points into the camera frame',
                'rotation_rodrigues': [float(v) for v in self.rotation],
                'translation_m': [float(v) for v in self.translation],
                'homography_floor_to_pixels': [float(v) for v in (self.plane_homography() /
                                                                  self.plane_homography()[2, 2]).ravel()],
                'metres_per_px_at_centre': float(self.metres_per_px()),
            },
            'provenance': dict(self.provenance),
        }

    def save(self, path) -> Path:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text('# Camera calibration for footpad_robot pose_tracker (docs/pose_tracking.md)\n'
                        + yaml.safe_dump(self.to_dict(), sort_keys=False))
        return path


def resolve_camera_config(name_or_path) -> Path:
    """config/camera/<name>.yaml for a bare name, else the path itself."""
    text = str(name_or_path)
    if '/' not in text and not text.endswith(('.yaml', '.yml')):
        return Path(config_path(CAMERA_CONFIG_DIR, text + '.yaml'))
    return Path(text)


def _numbers(document, key, count, path) -> np.ndarray:
    value = document.get(key)
    if isinstance(value, dict):
        value = value.get('data')
    try:
        numbers = np.asarray(value, dtype=float).ravel()
    except (TypeError, ValueError):
        raise CameraConfigError(f'{path}: {key} must be a list of {count} numbers, got {value!r}') from None
    if numbers.size != count or not np.all(np.isfinite(numbers)):
        raise CameraConfigError(f'{path}: {key} must be {count} finite numbers, got {value!r}')
    return numbers


def load_camera(name_or_path) -> CameraModel:
    """A camera file (config/camera/<name>.yaml or a path) checked: every problem names the file and the key."""
    path = resolve_camera_config(name_or_path)
    try:
        document = load_yaml_mapping(path, 'camera calibration file')
    except InputFileError as error:
        raise CameraConfigError(str(error)) from None
    try:
        width, height = int(document['image_width']), int(document['image_height'])
    except (KeyError, TypeError, ValueError):
        raise CameraConfigError(f'{path}: image_width and image_height must be whole numbers') from None
    if not (16 <= width <= 16384 and 16 <= height <= 16384):
        raise CameraConfigError(f'{path}: image size {width}x{height} out of range')
    matrix = _numbers(document, 'camera_matrix', 9, path).reshape(3, 3)
    if not (matrix[0, 0] > 0 and matrix[1, 1] > 0 and math.isclose(matrix[2, 2], 1.0)):
        raise CameraConfigError(f'{path}: camera_matrix needs positive focal lengths and a last row 0 0 1')
    if document.get('distortion_model', 'plumb_bob') != 'plumb_bob':
        raise CameraConfigError(f'{path}: distortion_model must be plumb_bob, got {document["distortion_model"]!r}')
    distortion = _numbers(document, 'distortion_coefficients', 5, path)
    floor = document.get('floor')
    if not isinstance(floor, dict):
        raise CameraConfigError(f'{path}: no floor section (rotation_rodrigues, translation_m): run calibrate_camera '
                                '--floor to measure where the floor is')
    rotation = _numbers(floor, 'rotation_rodrigues', 3, path)
    translation = _numbers(floor, 'translation_m', 3, path)
    provenance = document.get('provenance') or {}
    if not isinstance(provenance, dict):
        raise CameraConfigError(f'{path}: provenance must be a mapping (how the calibration was made), '
                                f'got {provenance!r}')
    model = CameraModel(width, height, matrix, distortion, rotation, translation,
                        str(document.get('camera_name', path.stem)), provenance)
    # The floor must be in front of the camera, or every pose would come out mirrored.
    centre = model.plane_homography() @ np.array([0.0, 0.0, 1.0])
    depth = (model.rotation_matrix @ np.zeros(3) + translation)[2]
    if depth <= 0 or centre[2] <= 0:
        raise CameraConfigError(f'{path}: the floor origin is behind the camera (translation_m z must be > 0)')
    return model
