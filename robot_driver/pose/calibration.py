"""Camera calibration (pure, OpenCV): intrinsics from a printed ChArUco board, the floor from markers at known
floor positions. calibrate_camera (robot_driver.pose.calibrate_camera) is the command around it.

* Intrinsics: views of a ChArUco board (a chessboard with ArUco markers in its white squares, so every corner
  is identified even when the board is partly out of view) from many angles; cv2.aruco.CharucoDetector finds
  the corners, cv2.calibrateCamera fits the pinhole matrix and the plumb_bob distortion (k1 k2 p1 p2 k3).
* Floor: one image of ArUco markers lying on the floor at measured positions (config/camera/floor_markers.yaml
  lists them: id, centre x, y [m] in the floor frame, the direction their top edge faces, side length). Their
  corners give the camera's pose over the floor (cv2.solvePnP, IPPE for a plane, then refined), and with it
  the image-to-floor homography of any plane height. The floor frame, its scale and its origin are exactly
  those of the marker list: metres, REP 103 (z up).
"""
import math
from dataclasses import dataclass

import cv2
import numpy as np

from footpad_robot.bounded_files import load_yaml_mapping, schema_errors
from robot_driver.pose.markers import DICTIONARIES

MIN_CORNERS_PER_VIEW = 6
MIN_VIEWS = 4


class CalibrationError(ValueError):
    """Calibration input that cannot give a calibration; the message says what is missing."""


@dataclass(frozen=True)
class BoardSpec:
    squares_x: int
    squares_y: int
    square_m: float
    marker_m: float
    dictionary: str = '4x4_50'

    @classmethod
    def parse(cls, text: str) -> 'BoardSpec':
        """COLUMNSxROWS:SQUARE_M:MARKER_M[:DICTIONARY], e.g. 7x5:0.030:0.022:4x4_50."""
        try:
            parts = text.split(':')
            columns, rows = (int(v) for v in parts[0].lower().split('x'))
            spec = cls(columns, rows, float(parts[1]), float(parts[2]), parts[3] if len(parts) > 3 else '4x4_50')
        except (ValueError, IndexError):
            raise CalibrationError(f'board {text!r}: expected COLUMNSxROWS:SQUARE_M:MARKER_M[:DICTIONARY], '
                                   'e.g. 7x5:0.030:0.022:4x4_50') from None
        if spec.dictionary not in DICTIONARIES or not 0 < spec.marker_m < spec.square_m or min(columns, rows) < 3:
            raise CalibrationError(f'board {text!r}: needs at least 3x3 squares, 0 < marker < square and a '
                                   f'dictionary of {", ".join(DICTIONARIES)}')
        return spec

    def board(self):
        dictionary = cv2.aruco.getPredefinedDictionary(DICTIONARIES[self.dictionary])
        return cv2.aruco.CharucoBoard((self.squares_x, self.squares_y), self.square_m, self.marker_m, dictionary)

    def image(self, pixels_per_square: int = 100) -> np.ndarray:
        """The board to print (white margin of half a square)."""
        size = (self.squares_x * pixels_per_square, self.squares_y * pixels_per_square)
        return self.board().generateImage(size, marginSize=pixels_per_square // 2)


def to_gray(image):
    return image if image.ndim == 2 else cv2.cvtColor(image, cv2.COLOR_BGR2GRAY)


def intrinsics(images, board_spec: BoardSpec):
    """(camera_matrix, distortion, RMS reprojection error [px], views used) from board views."""
    board = board_spec.board()
    detector = cv2.aruco.CharucoDetector(board)
    object_points, image_points, size = [], [], None
    for image in images:
        gray = to_gray(image)
        size = gray.shape[::-1]
        corners, ids, _, _ = detector.detectBoard(gray)
        if ids is None or len(ids) < MIN_CORNERS_PER_VIEW:
            continue
        objects, points = board.matchImagePoints(corners, ids)
        object_points.append(objects.astype(np.float32))
        image_points.append(points.astype(np.float32))
    if len(object_points) < MIN_VIEWS:
        raise CalibrationError(f'the board was found ({MIN_CORNERS_PER_VIEW}+ corners) in {len(object_points)} '
                               f'view(s); at least {MIN_VIEWS} are needed, from different angles')
    rms, matrix, distortion, _, _ = cv2.calibrateCamera(object_points, image_points, size, None, None)
    return matrix, distortion.ravel()[:5], float(rms), len(object_points)


@dataclass(frozen=True)
class FloorMarker:
    marker_id: int
    x: float
    y: float
    yaw: float      # the direction the marker's top edge faces [rad]
    size_m: float

    def corners(self) -> np.ndarray:
        """Floor corners (4, 2) in cv2.aruco's order (top-left, top-right, bottom-right, bottom-left)."""
        unit = np.array([[0.5, 0.5], [0.5, -0.5], [-0.5, -0.5], [-0.5, 0.5]]) * self.size_m  # top towards +x
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return unit @ np.array([[c, s], [-s, c]]) + (self.x, self.y)


def load_floor_markers(path):
    """(dictionary, [FloorMarker]) from a floor-marker file."""
    document = load_yaml_mapping(path, 'floor marker file')
    with schema_errors(path, 'floor marker file (dictionary, markers: [{id, x, y, yaw, size_m}])'):
        dictionary = str(document.get('dictionary', '4x4_50'))
        markers = [FloorMarker(int(m['id']), float(m['x']), float(m['y']), float(m.get('yaw', 0.0)),
                               float(m['size_m'])) for m in document['markers']]
    if dictionary not in DICTIONARIES:
        raise CalibrationError(f'{path}: dictionary {dictionary!r} is not one of {", ".join(DICTIONARIES)}')
    if len(markers) < 2 or len({m.marker_id for m in markers}) != len(markers):
        raise CalibrationError(f'{path}: at least two markers with distinct ids are needed')
    return dictionary, markers


def floor_pose(image, camera_matrix, distortion, dictionary: str, markers):
    """(rotation Rodrigues, translation, RMS reprojection error [px], ids used) of the floor in the camera."""
    parameters = cv2.aruco.DetectorParameters()
    parameters.cornerRefinementMethod = cv2.aruco.CORNER_REFINE_CONTOUR
    detector = cv2.aruco.ArucoDetector(cv2.aruco.getPredefinedDictionary(DICTIONARIES[dictionary]), parameters)
    corners, ids, _ = detector.detectMarkers(to_gray(image))
    known = {m.marker_id: m for m in markers}
    floor, pixels, used = [], [], []
    for found, marker_id in zip(corners, [] if ids is None else ids.ravel()):
        if int(marker_id) in known:
            floor.append(known[int(marker_id)].corners())
            pixels.append(found.reshape(4, 2))
            used.append(int(marker_id))
    if len(used) < 2:
        raise CalibrationError(f'{len(used)} of the listed floor markers seen (ids {sorted(known)}); at least two '
                               'are needed, spread over the field of view')
    objects = np.column_stack([np.vstack(floor), np.zeros(4 * len(used))]).astype(np.float64)
    points = np.vstack(pixels).astype(np.float64)
    ok, rotation, translation = cv2.solvePnP(objects, points, camera_matrix, distortion, flags=cv2.SOLVEPNP_IPPE)
    if not ok:
        raise CalibrationError('solvePnP found no camera pose for the floor markers')
    rotation, translation = cv2.solvePnPRefineLM(objects, points, camera_matrix, distortion, rotation, translation)
    projected, _ = cv2.projectPoints(objects, rotation, translation, camera_matrix, distortion)
    rms = float(np.sqrt(np.mean(np.sum((projected.reshape(-1, 2) - points) ** 2, axis=1))))
    return rotation.ravel(), translation.ravel(), rms, sorted(used)
