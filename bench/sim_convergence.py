"""Time-step convergence of the gait at the Table S4 points: speed and radius against dt, and their dt -> 0 limit.

    python bench/sim_convergence.py [--robot tethered] [--points paper:-75,polymer:-100,metal:-150]
                                    [--seconds 2.0] [--halvings 4] [--waveform square]
                                    [--locate-events | --no-locate-events] [--perturbations N]

Runs `measure_grid` (the `gait` command's measurement: 500 Vpp, 160 Hz square, 2 s runs) at the shipped step
(robot_sim.gait.DEFAULT_DT) and at `--halvings` successive halvings of it, and at twice the step. The limit is
estimated by refinement: the value at the finest step, with the change over the last halving as the estimate's
uncertainty (the contact and flight switches make the error too irregular for a Richardson extrapolation). The
table printed (markdown) gives each step's deviation from that limit; docs/model.md "Time step" holds it.
--locate-events / --no-locate-events runs the integrator with or without the contact <-> flight switches
located inside the step (default: robot_sim.dynamics.LOCATE_EVENTS). A point may carry a payload in grams as a
third field (paper:0:1.66: the robot's payload_mass_kg set to 1.66e-3). --perturbations N also runs every point
at every step with the drive force (actuator_coefficient_n_per_v) changed by k * 1e-9, k = 1..N, and prints the
range of the N + 1 speeds: a periodic gait does not notice, a chaotic one has no dt -> 0 limit to estimate
(docs/model.md "The hopping robot: chaos").
"""
import argparse
import dataclasses
import os
import sys
import time

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..')
sys.path.insert(0, ROOT)

from robot_sim import dynamics  # noqa: E402
from robot_sim.fit_model import with_drive_changed  # noqa: E402
from robot_sim.gait import DEFAULT_DT, WAVEFORMS, measure_grid  # noqa: E402
from robot_sim.presets import load_robot  # noqa: E402

# The best-a_r biases of the shipped presets on the three grounds of Table S4 (docs/model.md).
DEFAULT_POINTS = 'paper:-75,polymer:-100,metal:-150'
PERTURBATION = 1e-9  # relative change of the drive force per copy


def _point(text):
    """'substrate:bias_V[:payload_g]' -> (substrate, bias, payload in kg or None)."""
    fields = text.split(':')
    return fields[0], float(fields[1]), float(fields[2]) * 1e-3 if len(fields) > 2 else None


def _label(point):
    name, bias, payload = point
    return f'{name} {bias:g} V' + (f' {payload * 1e3:g} g' if payload is not None else '')


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--robot', default='tethered')
    parser.add_argument('--points', default=DEFAULT_POINTS,
                        help='substrate:bias_V[:payload_g], comma separated')
    parser.add_argument('--vpp', type=float, default=500.0)
    parser.add_argument('--freq', type=float, default=160.0)
    parser.add_argument('--seconds', type=float, default=2.0)
    parser.add_argument('--halvings', type=int, default=4)
    parser.add_argument('--waveform', default='square', choices=WAVEFORMS)
    parser.add_argument('--locate-events', action=argparse.BooleanOptionalAction, default=None,
                        help='locate the contact <-> flight switches inside the step (default: '
                             f'robot_sim.dynamics.LOCATE_EVENTS = {dynamics.LOCATE_EVENTS})')
    parser.add_argument('--perturbations', type=int, default=0,
                        help=f'copies of each point with the drive force changed by k * {PERTURBATION:g}')
    args = parser.parse_args(argv)
    if args.locate_events is not None:
        dynamics.LOCATE_EVENTS = args.locate_events  # the fleets measure_grid makes read it
    points = [_point(p) for p in args.points.split(',')]
    base = load_robot(args.robot)
    robots = [dataclasses.replace(base, **({} if payload is None else {'payload_mass_kg': payload}))
              for _, _, payload in points]
    copies = [[with_drive_changed(r, k * PERTURBATION) for k in range(args.perturbations + 1)] for r in robots]
    steps = [2.0 * DEFAULT_DT] + [DEFAULT_DT / 2 ** k for k in range(args.halvings + 1)]
    print(f'load average {" ".join(f"{x:.2f}" for x in os.getloadavg())}; {args.waveform}, '
          f'locate_events={dynamics.LOCATE_EVENTS}', flush=True)
    results, spreads = [], []
    n = args.perturbations + 1
    for dt in steps:
        started = time.monotonic()
        gaits = measure_grid([c for group in copies for c in group], [p[0] for p in points for _ in range(n)],
                             args.vpp, args.freq, [p[1] for p in points for _ in range(n)],
                             waveform=args.waveform, seconds=args.seconds, dt=dt)
        results.append([(g['speed_mm_s'], g['turn_radius_mm'] or float('nan')) for g in gaits[::n]])
        spreads.append([[g['speed_mm_s'] for g in gaits[i * n:(i + 1) * n]] for i in range(len(points))])
        print(f'dt {dt:.3g} s done in {time.monotonic() - started:.1f} s', file=sys.stderr, flush=True)
    limit, previous = results[-1], results[-2]
    print('| dt | ' + ' | '.join(_label(p) for p in points) + ' |')
    print('|---|' + '---|' * len(points))
    for dt, row in zip(steps, results):
        shipped = ' (shipped)' if dt == DEFAULT_DT else ''
        cells = [f'{v:.2f} / {r:.2f} ({100 * (v / lv - 1):+.2f} % / {100 * (r / lr - 1):+.2f} %)'
                 for (v, r), (lv, lr) in zip(row, limit)]
        print(f'| {dt:.3g}{shipped} | ' + ' | '.join(cells) + ' |')
    uncertainty = [f'{100 * abs(v / pv - 1):.2f} % / {100 * abs(r / pr - 1):.2f} %'
                   for (v, r), (pv, pr) in zip(limit, previous)]
    print('| limit uncertainty (last halving) | ' + ' | '.join(uncertainty) + ' |')
    worst = max(max(abs(v / lv - 1), abs(r / lr - 1))
                for (v, r), (lv, lr) in zip(results[steps.index(DEFAULT_DT)], limit))
    print(f'shipped_max_deviation_percent={100 * worst:.2f}')
    if args.perturbations:
        print(f'\nspeed mm/s of the {n} copies (drive force x (1 + k {PERTURBATION:g}), k = 0..{n - 1}): min - max')
        print('| dt | ' + ' | '.join(_label(p) for p in points) + ' |')
        print('|---|' + '---|' * len(points))
        for dt, row in zip(steps, spreads):
            print(f'| {dt:.3g} | ' + ' | '.join(f'{min(v):.2f} - {max(v):.2f}' for v in row) + ' |')
    return 0


if __name__ == '__main__':
    sys.exit(main())
