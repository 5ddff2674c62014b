"""calibrate_camera: an overhead camera's calibration for pose_tracker, written as YAML (config/camera/).

    calibrate_camera --board 7x5:0.030:0.022:4x4_50 --views board/*.png [board.mp4 ...] \\
        --floor floor.png --floor-markers config/camera/floor_markers.yaml --out config/camera/lab.yaml
    calibrate_camera --camera-config config/camera/lab.yaml --floor floor2.png --floor-markers FILE --out FILE
    calibrate_camera --print-board 7x5:0.030:0.022:4x4_50 --out board.png

1. Intrinsics (--views): 15-30 pictures (or a video, every 10th frame) of the printed ChArUco board --board
   (squares across x down, square and marker side [m], dictionary), tilted up to 45 degrees, filling every
   part of the image across the set. Or --camera-config to keep the intrinsics of an earlier calibration.
2. Floor (--floor): one picture of ArUco markers lying flat on the floor at measured positions, listed in
   --floor-markers; their positions define the floor frame (odom): origin, x, y, metres.
Prints the RMS reprojection errors and the scale (mm/px at the image centre). docs/pose_tracking.md.
"""
import argparse
import sys
from pathlib import Path

import cv2

from footpad_robot.bounded_files import InputFileError
from robot_driver.pose.calibration import (BoardSpec, CalibrationError, floor_pose, intrinsics,
                                           load_floor_markers)
from robot_driver.pose.camera_model import CameraConfigError, CameraModel, load_camera

VIDEO_STEP = 10  # frames of a board video: every 10th


def read_views(paths):
    images = []
    for path in paths:
        image = cv2.imread(str(path))
        if image is not None:
            images.append(image)
            continue
        capture = cv2.VideoCapture(str(path))
        if not capture.isOpened():
            raise CalibrationError(f'{path}: neither an image nor a video OpenCV can read')
        index = 0
        while True:
            ok, frame = capture.read()
            if not ok:
                break
            if index % VIDEO_STEP == 0:
                images.append(frame)
            index += 1
        capture.release()
    return images


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog='calibrate_camera', description=__doc__.split('\n')[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    parser.add_argument('--board', help='ChArUco board: COLUMNSxROWS:SQUARE_M:MARKER_M[:DICTIONARY]')
    parser.add_argument('--views', nargs='*', default=[], help='pictures or videos of the board (intrinsics)')
    parser.add_argument('--camera-config', help='take the intrinsics of this calibration instead of --views')
    parser.add_argument('--floor', help='a picture of the floor markers (the floor frame)')
    parser.add_argument('--floor-markers', help='the floor markers: dictionary, markers [{id, x, y, yaw, size_m}]')
    parser.add_argument('--print-board', metavar='BOARD', help='write the board image to --out and stop')
    parser.add_argument('--name', default='overhead', help='camera_name in the file')
    parser.add_argument('--out', required=True, help='the calibration YAML to write (or the board image)')
    args = parser.parse_args(argv)
    try:
        if args.print_board:
            cv2.imwrite(args.out, BoardSpec.parse(args.print_board).image())
            print(f'{args.out}: board to print at 100 % scale (check the square side with a ruler)')
            return 0
        if not args.floor or not args.floor_markers:
            parser.error('--floor and --floor-markers are needed (the floor frame)')
        provenance = {'command': 'calibrate_camera ' + ' '.join(sys.argv[1:] if argv is None else argv)}
        if args.camera_config:
            known = load_camera(args.camera_config)
            matrix, distortion, (width, height) = known.camera_matrix, known.distortion, (known.width, known.height)
            provenance['intrinsics'] = f'from {args.camera_config}'
        else:
            if not args.board or not args.views:
                parser.error('give --board and --views (or --camera-config for known intrinsics)')
            views = read_views(args.views)
            matrix, distortion, rms, used = intrinsics(views, BoardSpec.parse(args.board))
            height, width = views[0].shape[:2]
            provenance['intrinsics'] = f'{used} board views, RMS reprojection {rms:.3f} px'
            print(f'intrinsics: {used} of {len(views)} views used, RMS reprojection error {rms:.3f} px')
        floor_image = cv2.imread(args.floor)
        if floor_image is None:
            raise CalibrationError(f'{args.floor}: not an image OpenCV can read')
        if floor_image.shape[:2] != (height, width):
            raise CalibrationError(f'{args.floor}: {floor_image.shape[1]}x{floor_image.shape[0]}, the intrinsics '
                                   f'are for {width}x{height}')
        dictionary, markers = load_floor_markers(args.floor_markers)
        rotation, translation, floor_rms, ids = floor_pose(floor_image, matrix, distortion, dictionary, markers)
        provenance['floor'] = f'markers {ids} of {args.floor_markers}, RMS reprojection {floor_rms:.3f} px'
        model = CameraModel(width, height, matrix, distortion, rotation, translation, args.name, provenance)
        model.save(args.out)
        print(f'floor: markers {ids}, RMS reprojection error {floor_rms:.3f} px; camera {translation[2]:.3f} m '
              f'from the floor origin along its axis; {model.metres_per_px() * 1e3:.4f} mm/px at the image centre\n'
              f'{args.out}: written (pose_tracker -p camera_config:={args.out})')
        return 0
    except (CalibrationError, CameraConfigError, InputFileError) as error:
        print(f'calibrate_camera: error: {error}', file=sys.stderr)
        return 2


if __name__ == '__main__':
    sys.exit(main())
