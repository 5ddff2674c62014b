"""How well a calibration table's lookup predicts the simulator it was swept on (open loop, no feedback).

    scripts/ensure_venv.sh && source scripts/ros_env.sh && python bench/lookup_accuracy.py \
        [--table config/calibration/tethered_paper_160.yaml] [--seconds 6] [--request 0.06:2 ...]

For the table's robot, substrate and frequency (square drive, as the table was swept):
* the fit at the table's own points (its residuals, as stored);
* the fit against the simulator between the table's points (every cell centre of the moving part of the grid:
  the drives the lookup interpolates to, which the sweep never ran);
* for each request (v [m/s]:omega [rad/s], default the closed-loop test's (0.06, +-2) and a few slower and
  wider ones): the lookup's drive, the radius and speed it predicts, and what the simulator does with that drive.
Curvature errors are given in 1/m and relative to the predicted curvature; radii in mm.
"""
import argparse
import time

import numpy as np

from robot_control.calibration_table import load_table
from robot_control.lookup import lookup_from_table
from robot_sim.gait import measure_grid
from footpad_robot.paths import config_path

DEFAULT_REQUESTS = ('0.06:2', '0.06:-2', '0.03:1', '0.06:1', '0.04:2', '0.08:2')


def signed_curvature(gait) -> float:
    if gait['direction'] in ('stuck', 'straight') or gait['turn_radius_mm'] is None:
        return 0.0 if gait['direction'] == 'straight' else float('nan')
    return (1.0 if gait['direction'] == 'ccw' else -1.0) * 1e3 / gait['turn_radius_mm']


def between_the_points(table):
    """Cell centres of the table's grid where all four corners move (curvature known)."""
    vpp, bias, _, curvature = table.arrays()
    vpps, biases = np.unique(vpp), np.unique(bias)
    known = {(v, b) for v, b, k in zip(vpp, bias, curvature) if np.isfinite(k)}
    centres = [((v0 + v1) / 2, (b0 + b1) / 2) for v0, v1 in zip(vpps[:-1], vpps[1:])
               for b0, b1 in zip(biases[:-1], biases[1:])
               if all(c in known for c in ((v0, b0), (v0, b1), (v1, b0), (v1, b1)))]
    return np.array(centres)


def error_line(name, predicted, simulated) -> str:
    error = simulated - predicted
    ok = np.isfinite(error)
    error = error[ok]
    return (f'{name}: {ok.sum()} points, curvature error RMS {np.sqrt(np.mean(error ** 2)):.1f} 1/m, '
            f'median |error| {np.median(np.abs(error)):.1f} 1/m, 90th percentile {np.percentile(np.abs(error), 90):.1f} 1/m, '
            f'max {np.abs(error).max():.1f} 1/m')


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--table', default=str(config_path('calibration', 'tethered_paper_160.yaml')))
    parser.add_argument('--seconds', type=float, default=6.0, help='simulated time per drive [s]')
    parser.add_argument('--transient', type=float, default=1.5, help='discarded start of each drive [s]')
    parser.add_argument('--request', nargs='*', default=DEFAULT_REQUESTS, help='v:omega pairs')
    args = parser.parse_args(argv)
    table = load_table(args.table)
    lookup = lookup_from_table(table)
    started = time.monotonic()
    print(f'{args.table}: {table.robot} on {table.substrate}, {table.frequency_hz:g} Hz {table.waveform}, '
          f'{len(table.points)} points')
    residuals = table.fit.curvature_residuals
    residuals = residuals[np.isfinite(residuals)]
    print(f'fit at the table points: {len(residuals)} moving, curvature residual RMS '
          f'{np.sqrt(np.mean(residuals ** 2)):.1f} 1/m, 90th percentile {np.percentile(np.abs(residuals), 90):.1f}, '
          f'max {np.abs(residuals).max():.1f} 1/m')

    def simulate(vpp, bias):
        return measure_grid(table.robot, table.substrate, np.asarray(vpp), table.frequency_hz, np.asarray(bias),
                            table.waveform, args.seconds, args.transient)

    centres = between_the_points(table)
    gaits = simulate(centres[:, 0], centres[:, 1])
    print(error_line('fit between the table points (simulated)', table.fit.curvature(centres[:, 0], centres[:, 1]),
                     np.array([signed_curvature(g) for g in gaits])))

    requests = [tuple(float(x) for x in text.split(':')) for text in args.request]
    drives = [lookup.command(v, omega) for v, omega in requests]
    gaits = simulate([d.vpp for d in drives], [d.bias_v for d in drives])
    for (v, omega), drive, gait in zip(requests, drives, gaits):
        curvature = signed_curvature(gait)
        predicted = drive.curvature_1_m
        print(f'request v {v * 1e3:.0f} mm/s omega {omega:+.1f} rad/s (R {1e3 * v / abs(omega):.1f} mm): drive '
              f'{drive.vpp:.1f} Vpp, bias {drive.bias_v:+.1f} V; predicted R {1e3 / abs(predicted):.1f} mm at '
              f'{drive.speed_m_s * 1e3:.1f} mm/s; simulated R '
              f'{1e3 / abs(curvature) if curvature else float("inf"):.1f} mm at {gait["speed_mm_s"]:.1f} mm/s '
              f'({gait["direction"]}); curvature error {100 * (curvature - predicted) / predicted:+.0f} %'
              + (f'; notes: {"; ".join(drive.notes)}' if drive.notes else ''))
    print(f'took {time.monotonic() - started:.0f} s')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
