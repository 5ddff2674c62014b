"""calibrate: make the controller's calibration table, from a sim sweep or from a tracked video.

    calibrate --robot tethered --substrate paper --freq 160 --out config/calibration/tethered_paper_160.yaml
        [--vpp 100:500:25] [--bias=-250:250:10] [--seconds 3] [--waveform square] [--jobs N]
        sweeps the sim over the Vpp x bias grid (robot_sim.gait.measure_grid, split over N processes, by default
        one per available core), fits the lookup at the grid's resolution (lookup_fit.grid_fit_options: the
        sim's curvature is a staircase in bias, a smooth fit misplaces its steps) and writes the table with its
        fit and residuals.
    calibrate --dltdv8 run1xypts.csv --fps 50 --mm-per-px 0.1 --vpp 500 --bias -150 --freq 160 --table FILE
        [--robot tethered] [--substrate NAME] [--point 1] [--camera 1]
        measures speed and turning radius of a DLTdv8 track as the sim measures a gait, adds the point to the
        table (a new one when FILE does not exist), refits and writes it back.
    calibrate --video run.mp4 --camera-config FILE --vpp 500 --bias -150 --freq 160 --table FILE
        [--marker fiducial_10mm] [--marker-id 0] [--export-dltdv8 runxypts.csv]
        tracks the robot's marker through a recorded video (robot_driver.pose, the camera calibration of
        calibrate_camera), measures it exactly as a DLTdv8 import and adds the point; --export-dltdv8 also
        writes the track (marker centre, pixels) as a DLTdv8 point file, for labs that check by hand.

Both print the fit's residuals and the envelope (minimum radius each side, top speed). docs/calibration.md.
"""
import argparse
import math
import os
import shlex
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from robot_control.calibration_table import CalibrationTable, TableError, TablePoint, load_table
from robot_control.dltdv8 import TrackFileError, measure_track
from robot_control.lookup import lookup_from_table
from robot_control.lookup_fit import grid_fit_options
from robot_sim.gait import STUCK_SPEED_BL_S, WAVEFORMS, measure_grid
from robot_sim.gait_cli import argument_problem, parse_values
from robot_sim.presets import load_robot, load_substrate


def available_cores() -> int:
    return len(os.sched_getaffinity(0))


def _measure_chunk(job):
    robot, substrate, vpp, freq, bias, waveform, seconds = job
    return measure_grid(robot, substrate, vpp, freq, bias, waveform, seconds)


def sweep(robot, substrate, freq, vpps, biases, waveform='square', seconds=3.0, jobs=None) -> list:
    """Gait metrics over the grid vpps x biases (one dict per point, Vpp-major), on `jobs` processes."""
    vpp, bias = (a.ravel() for a in np.meshgrid(np.asarray(vpps, float), np.asarray(biases, float), indexing='ij'))
    jobs = max(1, min(jobs or available_cores(), len(vpp)))
    # Interleaved chunks: neighbouring points cost about the same, so every process gets an even share.
    chunks = [np.arange(k, len(vpp), jobs) for k in range(jobs)]
    work = [(robot, substrate, vpp[c], freq, bias[c], waveform, seconds) for c in chunks]
    if jobs == 1:
        results = [_measure_chunk(work[0])]
    else:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            results = list(pool.map(_measure_chunk, work))
    ordered = [None] * len(vpp)
    for chunk, chunk_results in zip(chunks, results):
        for index, result in zip(chunk, chunk_results):
            ordered[index] = result
    return ordered


def describe(table: CalibrationTable) -> str:
    """The fit's residuals and the envelope, for the terminal."""
    lookup = lookup_from_table(table)
    rms = table.fit.rms()
    return '\n'.join([
        f'{len(table.points)} points ({sum(p.curvature_1_m is None for p in table.points)} stuck); fit RMS residual: '
        f'curvature {rms["curvature_1_m"]:.3g} 1/m, speed {rms["speed_m_s"] * 1e3:.3g} mm/s',
        f'envelope: minimum radius left {lookup.min_radius_left_m * 1e3:.1f} mm, right '
        f'{lookup.min_radius_right_m * 1e3:.1f} mm; top speed {lookup.max_speed_m_s * 1e3:.1f} mm/s; '
        f'straight speed {_describe_range(lookup.speed_range(0.0))}'])


def _describe_range(speeds) -> str:
    return 'none' if speeds is None else f'{speeds[0] * 1e3:.1f}..{speeds[1] * 1e3:.1f} mm/s'


def run_sweep(args) -> int:
    robot = load_robot(args.robot)
    load_substrate(args.substrate)  # a wrong name fails here, before any process starts
    vpps, biases = parse_values(args.vpp), parse_values(args.bias)
    problem = argument_problem(vpps, [args.freq], biases, args.seconds)
    if problem:
        raise ValueError(problem)
    if args.jobs is not None and args.jobs < 1:
        raise ValueError(f'--jobs {args.jobs} must be at least 1')
    jobs = args.jobs or available_cores()
    print(f'sweeping {len(vpps)} x {len(biases)} drives ({args.seconds} s each) on {jobs} process(es)...',
          file=sys.stderr)
    started = time.monotonic()
    gaits = sweep(args.robot, args.substrate, args.freq, vpps, biases, args.waveform, args.seconds, jobs)
    run_time = time.monotonic() - started
    table = CalibrationTable(
        Path(args.robot).stem, Path(args.substrate).stem, args.freq, args.waveform,
        STUCK_SPEED_BL_S * robot.body_length_m, tuple(TablePoint.from_gait(g, 'sim') for g in gaits),
        provenance={'command': 'calibrate ' + shlex.join(sys.argv[1:] if args.argv is None else args.argv),
                    'vpp': vpps, 'bias_v': biases, 'seconds_per_point': args.seconds,
                    'transient_s': gaits[0]['transient_s'], 'jobs': jobs, 'run_time_s': round(run_time, 1),
                    'fit': 'grid resolution (robot_control.lookup_fit.grid_fit_options)'},
    ).refit(**grid_fit_options(vpps, biases))
    table.save(args.out)
    print(f'{args.out}: sweep took {run_time:.1f} s\n{describe(table)}')
    return 0


def run_dltdv8(args) -> int:
    robot = load_robot(args.robot)
    gait = measure_track(args.dltdv8, args.fps, args.mm_per_px, robot.body_length_m, args.point, args.camera)
    return add_tracked_point(args, robot, gait, f'dltdv8:{Path(args.dltdv8).name}', args.dltdv8)


def run_video(args) -> int:
    # OpenCV and the tracker load only for this mode: a sweep needs neither.
    from robot_control.dltdv8 import measure_path, positions_to_path, write_xypts
    from robot_driver.pose.camera_model import load_camera
    from robot_driver.pose.markers import load_marker_spec
    from robot_driver.pose.video_track import track_video

    robot = load_robot(args.robot)
    camera = load_camera(args.camera_config)
    track = track_video(args.video, camera, load_marker_spec(args.marker), args.marker_id)
    path = positions_to_path(args.video, track.positions_m, track.fps)
    gait = measure_path(path, track.tracked, track.fps, robot.body_length_m)
    if args.export_dltdv8:
        write_xypts(args.export_dltdv8, track.pixels)
        print(f'{args.export_dltdv8}: DLTdv8 point file of {len(track.pixels)} frames (marker centre, pixels; '
              f'{camera.metres_per_px() * 1e3:.4f} mm/px at the image centre)')
    return add_tracked_point(args, robot, gait, f'video:{Path(args.video).name}', args.video)


def add_tracked_point(args, robot, gait, source, shown) -> int:
    """Add one measured drive (gait metrics of a tracked run) to --table, refit, write, report."""
    if args.vpp is None or args.bias is None:
        raise SystemExit('calibrate: a tracked run needs the drive it was taken at: --vpp and --bias')
    vpp, bias = float(args.vpp), float(args.bias)
    problem = argument_problem([vpp], [args.freq], [bias], 1.0)
    if problem:
        raise ValueError(problem)
    table_path = Path(args.table)
    if table_path.exists():
        table = load_table(table_path)
        if not math.isclose(table.frequency_hz, args.freq):
            raise TableError(f'{table_path}: table is for {table.frequency_hz:g} Hz, the video was taken at '
                             f'{args.freq:g} Hz (--freq); use a table per frequency')
    else:
        table = CalibrationTable(Path(args.robot).stem, args.substrate, args.freq, args.waveform,
                                 STUCK_SPEED_BL_S * robot.body_length_m, provenance={'source': source.split(':')[0]})
    gait.update(vpp=vpp, bias_v=bias)
    point = TablePoint.from_gait(gait, source)
    table = table.with_points([point])
    table.save(table_path)
    radius = 'none' if gait['turn_radius_mm'] is None else f'{gait["turn_radius_mm"]:.1f} mm'
    print(f'{shown}: {gait["frames"]} frames ({gait["interpolated_frames"]} interpolated): speed '
          f'{gait["speed_mm_s"]:.2f} mm/s, turning radius {radius}, {gait["direction"]}\n'
          f'{table_path}: point added\n{describe(table)}')
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog='calibrate', description=__doc__.split('\n')[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    parser.add_argument('--robot', default='tethered', help='robot preset or path (default tethered)')
    parser.add_argument('--substrate', default='paper', help='substrate preset or path (default paper)')
    parser.add_argument('--freq', type=float, default=160.0, help='drive frequency [Hz] (default 160)')
    parser.add_argument('--waveform', default='square', choices=WAVEFORMS)
    parser.add_argument('--vpp', default=None, help='sweep: Vpp list or start:stop:step (default 100:500:25); '
                        '--dltdv8: the video\'s Vpp')
    parser.add_argument('--bias', default=None, help='sweep: bias list or start:stop:step [V] (default '
                        '-250:250:10: the steps of the sim\'s curvature are 5-10 V wide); --dltdv8: the video\'s bias')
    parser.add_argument('--seconds', type=float, default=3.0, help='sweep: simulated time per point [s]')
    parser.add_argument('--jobs', type=int, default=None, help='sweep: processes (default: available cores)')
    parser.add_argument('--out', help='sweep: the table file to write')
    parser.add_argument('--dltdv8', metavar='XYPTS_CSV', help='import a DLTdv8 point export instead of sweeping')
    parser.add_argument('--fps', type=float, help='--dltdv8: video frame rate [1/s]')
    parser.add_argument('--mm-per-px', type=float, help='--dltdv8: image scale [mm/pixel]')
    parser.add_argument('--point', type=int, default=1, help='--dltdv8: tracked point number (default 1)')
    parser.add_argument('--camera', type=int, default=1, help='--dltdv8: camera number (default 1)')
    parser.add_argument('--table', help='--dltdv8, --video: the table to add the point to (created if missing)')
    parser.add_argument('--video', metavar='FILE', help='track a recorded video (needs --camera-config) instead')
    parser.add_argument('--camera-config', help='--video: camera calibration, config/camera/<name> or a file')
    parser.add_argument('--marker', default='fiducial_10mm', help='--video: marker, config/markers/<name> or a file')
    parser.add_argument('--marker-id', type=int, default=0, help='--video: the robot\'s fiducial id (default 0)')
    parser.add_argument('--export-dltdv8', metavar='XYPTS_CSV', help='--video: also write the track as a DLTdv8 file')
    return parser


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    args.argv = argv
    try:
        if args.video:
            missing = [name for name in ('camera_config', 'table') if getattr(args, name) is None]
            if missing:
                parser.error('--video needs ' + ', '.join('--' + m.replace('_', '-') for m in missing))
            return run_video(args)
        if args.dltdv8:
            missing = [name for name in ('fps', 'mm_per_px', 'table') if getattr(args, name) is None]
            if missing:
                parser.error('--dltdv8 needs ' + ', '.join('--' + m.replace('_', '-') for m in missing))
            return run_dltdv8(args)
        if not args.out:
            parser.error('a sweep needs --out FILE (or use --dltdv8)')
        args.vpp = args.vpp or '100:500:25'
        args.bias = args.bias or '-250:250:10'
        return run_sweep(args)
    except (TrackFileError, TableError, FileNotFoundError, ValueError, argparse.ArgumentTypeError) as error:
        print(f'calibrate: error: {error}', file=sys.stderr)
        return 2


if __name__ == '__main__':
    sys.exit(main())
