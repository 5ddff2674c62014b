"""calibrate_camera on rendered views: ChArUco intrinsics and the floor from markers at known positions give
back the camera that rendered them (floor points to within a fraction of a pixel), and bad input fails clearly."""
import math

import cv2
import numpy as np
import pytest
import yaml

from robot_driver.pose.calibrate_camera import main as calibrate_camera
from robot_driver.pose.calibration import BoardSpec
from robot_driver.pose.camera_model import CameraModel, load_camera
from robot_driver.pose.markers import DICTIONARIES

BOARD = '7x5:0.030:0.022:4x4_50'
PIXELS_PER_SQUARE = 100
TRUE = CameraModel.overhead(640, 360, 0.0004, height_m=0.5, distortion=(-0.12, 0.05, 4e-4, -3e-4, 0.0),
                            yaw=math.pi / 2, tilt=(0.01, -0.008))
FLOOR_MARKERS = [(10, -0.05, -0.09, 0.0), (11, 0.05, -0.09, 1.0), (12, -0.05, 0.09, -2.0), (13, 0.05, 0.09, 3.0),
                 (14, 0.0, 0.0, 0.5)]
FLOOR_MARKER_SIZE_M = 0.02


def board_view(rotation, distance, offset):
    """The board seen by TRUE's intrinsics at a pose: board plane coordinates per pixel through floor_maps."""
    spec = BoardSpec.parse(BOARD)
    image = spec.image(PIXELS_PER_SQUARE)
    margin = PIXELS_PER_SQUARE // 2
    centre = np.array([spec.squares_x * spec.square_m / 2, spec.squares_y * spec.square_m / 2, 0.0])
    matrix = cv2.Rodrigues(np.asarray(rotation, float))[0]
    translation = np.array([offset[0], offset[1], distance]) - matrix @ centre
    view = CameraModel(TRUE.width, TRUE.height, TRUE.camera_matrix, TRUE.distortion, cv2.Rodrigues(matrix)[0].ravel(),
                       translation)
    board_x, board_y = view.floor_maps(0.0)
    scale = PIXELS_PER_SQUARE / spec.square_m
    return cv2.remap(image, margin + board_x * scale, margin + board_y * scale, cv2.INTER_LINEAR,
                     borderMode=cv2.BORDER_CONSTANT, borderValue=255)


def floor_view():
    """TRUE's view of a grey floor with the floor markers on it."""
    texel = 1e-4
    x0, y0, x1, y1 = -0.1, -0.15, 0.1, 0.15
    canvas = np.full((int((y1 - y0) / texel), int((x1 - x0) / texel)), 140, np.uint8)
    dictionary = cv2.aruco.getPredefinedDictionary(DICTIONARIES['4x4_50'])
    side = int(FLOOR_MARKER_SIZE_M / texel)
    for marker_id, x, y, yaw in FLOOR_MARKERS:
        printed = cv2.rotate(cv2.aruco.generateImageMarker(dictionary, marker_id, side), cv2.ROTATE_90_CLOCKWISE)
        quiet = cv2.copyMakeBorder(printed, side // 4, side // 4, side // 4, side // 4, cv2.BORDER_CONSTANT, value=255)
        centre = ((x - x0) / texel, (y1 - y) / texel)
        turn = cv2.getRotationMatrix2D((quiet.shape[1] / 2, quiet.shape[0] / 2), math.degrees(yaw), 1.0)
        turn[:, 2] += np.array(centre) - (quiet.shape[1] / 2, quiet.shape[0] / 2)
        mask = cv2.warpAffine(np.full_like(quiet, 255), turn, canvas.shape[::-1])
        warped = cv2.warpAffine(quiet, turn, canvas.shape[::-1])
        canvas[mask > 0] = warped[mask > 0]
    floor_x, floor_y = TRUE.floor_maps(0.0)
    return cv2.remap(canvas, (floor_x - x0) / texel, (y1 - floor_y) / texel, cv2.INTER_LINEAR)


@pytest.fixture(scope='module')
def inputs(tmp_path_factory):
    folder = tmp_path_factory.mktemp('calibration')
    rng = np.random.default_rng(2)
    views = []
    for k in range(10):
        rotation = (rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.4, 0.4))
        path = folder / f'board{k}.png'
        cv2.imwrite(str(path), board_view(rotation, rng.uniform(0.45, 0.6), rng.uniform(-0.04, 0.04, 2)))
        views.append(str(path))
    cv2.imwrite(str(folder / 'floor.png'), floor_view())
    (folder / 'floor_markers.yaml').write_text(yaml.safe_dump({'dictionary': '4x4_50', 'markers': [
        {'id': m, 'x': x, 'y': y, 'yaw': yaw, 'size_m': FLOOR_MARKER_SIZE_M} for m, x, y, yaw in FLOOR_MARKERS]}))
    return folder, views


def test_board_and_floor_give_back_the_camera(inputs, capsys):
    folder, views = inputs
    out = folder / 'lab.yaml'
    assert calibrate_camera(['--board', BOARD, '--views', *views, '--floor', str(folder / 'floor.png'),
                             '--floor-markers', str(folder / 'floor_markers.yaml'), '--out', str(out)]) == 0
    camera = load_camera(out)
    grid = np.array([[x, y] for x in np.linspace(-0.06, 0.06, 5) for y in np.linspace(-0.11, 0.11, 5)])
    # Within 0.5 px RMS (0.2 mm at 0.4 mm/px: the tracker's accuracy target is 0.3 mm) over the field, and
    # 1.5 px at worst (the corners, where ten board views pin the distortion least).
    error_px = np.linalg.norm(camera.project(grid, 0.002) - TRUE.project(grid, 0.002), axis=1)
    assert np.sqrt(np.mean(error_px ** 2)) < 0.5 and error_px.max() < 1.5, error_px
    assert camera.metres_per_px() == pytest.approx(0.0004, rel=0.01)
    printed = capsys.readouterr().out
    assert 'RMS reprojection error' in printed and 'mm/px' in printed
    # The floor again, with the intrinsics of the file.
    again = folder / 'lab2.yaml'
    assert calibrate_camera(['--camera-config', str(out), '--floor', str(folder / 'floor.png'),
                             '--floor-markers', str(folder / 'floor_markers.yaml'), '--out', str(again)]) == 0
    np.testing.assert_allclose(load_camera(again).plane_homography(), camera.plane_homography(), rtol=1e-6)


def test_bad_input_fails_clearly(inputs, tmp_path, capsys):
    folder, views = inputs
    blank = tmp_path / 'blank.png'
    cv2.imwrite(str(blank), np.full((360, 640), 128, np.uint8))
    assert calibrate_camera(['--board', BOARD, '--views', str(blank), str(blank), '--floor', str(blank),
                             '--floor-markers', str(folder / 'floor_markers.yaml'), '--out', str(tmp_path / 'x.yaml')]) == 2
    assert 'at least 4 are needed' in capsys.readouterr().err
    assert calibrate_camera(['--camera-config', 'emulated_overhead_small', '--floor', str(blank), '--floor-markers',
                             str(folder / 'floor_markers.yaml'), '--out', str(tmp_path / 'x.yaml')]) == 2
    assert 'at least two are needed' in capsys.readouterr().err
    (tmp_path / 'm.yaml').write_text('markers: [{id: 1}]\n')
    assert calibrate_camera(['--camera-config', 'emulated_overhead_small', '--floor', str(folder / 'floor.png'),
                             '--floor-markers', str(tmp_path / 'm.yaml'), '--out', str(tmp_path / 'x.yaml')]) == 2
    assert 'm.yaml' in capsys.readouterr().err
    assert not (tmp_path / 'x.yaml').exists()
