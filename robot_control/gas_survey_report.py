"""What a gas survey leaves behind: CSVs of the spots, the readings and the route, two PNGs, a JSON summary
(no ROS).

The map shows the readings at the spots (colour, log scale), the path the robot took, the fitted plume's
contours, the leak estimate and, when the world file knows it, the true source and the pipe. The readings
plot shows each spot's readings over its dwell, as Fig. S14D does for the paper's 9 spots. route.csv is the
robot's pose over the survey with the survey's state (moving, stopping, dwelling) and the spot it was going
to: bench/gas_survey_ensemble.py replays the legs of such a recording.
"""
import csv
import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import List, Optional, Sequence

import numpy as np

CSV_NAME = 'spots.csv'
PNG_NAME = 'gas_map.png'  # the demo's name too: summary.json names the files as written
READINGS_CSV_NAME = 'readings.csv'
READINGS_PNG_NAME = 'gas_readings.png'
ROUTE_CSV_NAME = 'route.csv'
SUMMARY_NAME = 'summary.json'
ROUTE_FIELDS = ('t_s', 'x_m', 'y_m', 'state', 'spot', 'target_x_m', 'target_y_m')


@dataclass
class SpotResult:
    index: int
    target_x_m: float
    target_y_m: float
    reached_x_m: float  # mean odom position while dwelling (NaN if the spot was not reached)
    reached_y_m: float
    settled_ppm: float
    mean_ppm: float
    readings: int
    reached: bool


def spot_row(spot: SpotResult) -> dict:
    """A spot as the files show it: numbered from 1 in visit order (`spot`), as the plots and logs number it."""
    row = asdict(spot)
    return {'spot': row.pop('index') + 1, **row}


def write_csv(path: Path, spots: Sequence[SpotResult]):
    with open(path, 'w', newline='') as handle:
        writer = csv.DictWriter(handle, fieldnames=list(spot_row(spots[0]).keys()))
        writer.writeheader()
        for spot in spots:
            writer.writerow({k: (f'{v:.6g}' if isinstance(v, float) else v) for k, v in spot_row(spot).items()})


def summary(estimate, spots: Sequence[SpotResult], true_source_xy: Optional[Sequence[float]], spacing_m: float,
            duration_s: float, output_dir: Path) -> dict:
    result = {
        'leak_estimate_m': [round(v, 4) for v in estimate.position_m] if estimate else None,
        'true_source_m': [round(float(v), 4) for v in true_source_xy] if true_source_xy is not None else None,
        'error_m': None,
        'spots': sum(1 for s in spots if s.reached and math.isfinite(s.settled_ppm)),
        'spots_planned': len(spots),
        'grid_spacing_m': spacing_m,
        'emission_estimate_m3_per_s': float(f'{estimate.emission_m3_per_s:.3g}') if estimate else None,
        'diffusivity_m2_per_s': float(f'{estimate.diffusivity_m2_per_s:.3g}') if estimate else None,
        'fit_rms_log10': round(estimate.residual_rms, 4) if estimate else None,
        'leak_std_m': leak_std(estimate),
        'duration_s': round(duration_s, 1),
        'csv': str(output_dir / CSV_NAME),
        'png': str(output_dir / PNG_NAME),
        'readings_png': str(output_dir / READINGS_PNG_NAME),
    }
    if estimate and true_source_xy is not None:
        error = math.hypot(estimate.position_m[0] - true_source_xy[0], estimate.position_m[1] - true_source_xy[1])
        result['error_m'] = round(error, 4)
        result['within_half_spacing'] = error <= spacing_m / 2
    return result


def leak_std(estimate) -> Optional[float]:
    """The leak position's spread [m] (sqrt of the trace of its covariance), None when it is not known."""
    std = getattr(estimate, 'position_std_m', math.nan) if estimate else math.nan
    return round(float(std), 4) if math.isfinite(std) else None


def write_map(path: Path, spots: Sequence[SpotResult], trace_xy: np.ndarray, estimate, fitted_ppm=None,
              true_source_xy=None, pipe: Optional[dict] = None, gas: str = ''):
    """fitted_ppm(x, y) -> concentration of the fitted plume (arrays), for contours; optional."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm
    from matplotlib.patches import Circle

    figure, axes = plt.subplots(figsize=(7, 6), dpi=110)
    reached = [s for s in spots if s.reached and math.isfinite(s.settled_ppm)]
    points = np.array([[s.target_x_m, s.target_y_m] for s in spots])
    shown = [points, np.array([[s.reached_x_m, s.reached_y_m] for s in reached]).reshape(-1, 2), trace_xy]
    shown += [np.array([estimate.position_m])] if estimate else []
    shown += [np.array([true_source_xy[:2]])] if true_source_xy is not None else []
    shown = np.vstack(shown)
    pad = 0.02
    xlim = (shown[:, 0].min() - pad, shown[:, 0].max() + pad)
    ylim = (shown[:, 1].min() - pad, shown[:, 1].max() + pad)
    positive = [s.settled_ppm for s in reached if s.settled_ppm > 0]
    norm = LogNorm(vmin=min(positive), vmax=max(positive)) if len(positive) >= 2 and min(positive) < max(positive) else None
    if fitted_ppm is not None and norm is not None:
        gx, gy = np.meshgrid(np.linspace(*xlim, 120), np.linspace(*ylim, 120))
        field = np.clip(fitted_ppm(gx, gy), norm.vmin / 10, None)
        axes.contour(gx, gy, field, levels=np.geomspace(norm.vmin, norm.vmax, 7), norm=norm, cmap='viridis',
                     linewidths=0.8, alpha=0.7)
    if pipe:
        (x0, y0), (x1, y1), radius = pipe['axis_start_m'], pipe['axis_end_m'], pipe['radius_m']
        axes.fill_between([x0, x1], [y0 - radius] * 2, [y0 + radius] * 2, color='0.85', label='pipe')
    if len(trace_xy):
        axes.plot(trace_xy[:, 0], trace_xy[:, 1], '-', color='0.4', linewidth=1, label='robot path (odom)')
    axes.plot(points[:, 0], points[:, 1], '+', color='0.6', markersize=8)
    if reached:
        scatter = axes.scatter([s.reached_x_m for s in reached], [s.reached_y_m for s in reached],
                               c=[s.settled_ppm for s in reached], cmap='viridis', norm=norm, s=160, edgecolors='k',
                               zorder=3)
        figure.colorbar(scatter, ax=axes, shrink=0.8, label=f'settled reading [ppm {gas}]')
        for s in reached:
            axes.annotate(f'{s.index + 1}: {s.settled_ppm:.0f}', (s.reached_x_m, s.reached_y_m),
                          textcoords='offset points', xytext=(8, 8), fontsize=8)
    if estimate:
        std = leak_std(estimate)
        axes.plot(*estimate.position_m, 'rx', markersize=12, markeredgewidth=3, zorder=4,
                  label='leak estimate' + (f' and its spread ({std:.3f} m)' if std is not None else ''))
        if std is not None:
            axes.add_patch(Circle(estimate.position_m, std, fill=False, color='r', linestyle='--', linewidth=1.5,
                                  zorder=5))
    if true_source_xy is not None:
        axes.plot(*true_source_xy, '*', color='orange', markeredgecolor='k', markersize=16, label='true source', zorder=4)
    axes.set(xlim=xlim, ylim=ylim, xlabel='x [m] (odom)', ylabel='y [m] (odom)', aspect='equal',
             title='Gas survey (Fig. S14): readings, path and leak estimate')
    axes.legend(loc='upper center', bbox_to_anchor=(0.5, -0.12), ncol=2, fontsize=8, framealpha=0.8)
    figure.tight_layout()
    figure.savefig(path, bbox_inches='tight')
    plt.close(figure)


def write_readings_csv(path: Path, series: Sequence[Sequence[Sequence[float]]]):
    """One row per reading: the spot (1-based, in visit order), survey time [s] and ppm."""
    with open(path, 'w', newline='') as handle:
        writer = csv.writer(handle)
        writer.writerow(['spot', 't_s', 'ppm'])
        for index, readings in enumerate(series):
            writer.writerows([index + 1, f'{t:.3f}', f'{ppm:.6g}'] for t, ppm in readings)


def write_route_csv(path: Path, rows):
    with open(path, 'w', newline='') as handle:
        writer = csv.writer(handle)
        writer.writerow(ROUTE_FIELDS)
        writer.writerows([f'{t:.3f}', f'{x:.5f}', f'{y:.5f}', state, spot, f'{tx:.5f}', f'{ty:.5f}']
                         for t, x, y, state, spot, tx, ty in rows)


def panel_layout(spots: Sequence[SpotResult]):
    """(rows, columns, panel of each spot): the grid's own layout when the spots form one (rows of equal y,
    y up, x to the right, as the map), otherwise visit order in a near-square block."""
    xs = sorted({round(s.target_x_m, 6) for s in spots})
    ys = sorted({round(s.target_y_m, 6) for s in spots}, reverse=True)
    if len(xs) * len(ys) == len(spots) == len({(round(s.target_x_m, 6), round(s.target_y_m, 6)) for s in spots}):
        return len(ys), len(xs), [ys.index(round(s.target_y_m, 6)) * len(xs) + xs.index(round(s.target_x_m, 6))
                                  for s in spots]
    columns = max(1, math.ceil(math.sqrt(len(spots))))
    return math.ceil(len(spots) / columns), columns, list(range(len(spots)))


def write_readings_plot(path: Path, spots: Sequence[SpotResult], series, gas: str = ''):
    """Each spot's readings over its dwell (the shape of Fig. S14D), on one concentration scale."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    rows, columns, panels = panel_layout(spots) if spots else (1, 1, [])
    figure, axes = plt.subplots(rows, columns, figsize=(3.0 * columns, 2.2 * rows + 0.6), dpi=100, sharey=True,
                                squeeze=False)
    top = max([ppm for readings in series for _, ppm in readings] + [1.0]
              + [s.settled_ppm for s in spots if math.isfinite(s.settled_ppm)])
    for spot, panel, readings in zip(spots, panels, series):
        ax = axes.flat[panel]
        if readings:
            t, ppm = np.asarray(readings, float).T
            ax.plot(t - t[0], ppm, '-', color='tab:blue', linewidth=1)
        if math.isfinite(spot.settled_ppm):
            ax.axhline(spot.settled_ppm, color='tab:red', linestyle='--', linewidth=1, label='settled')
        ax.set_title(f'{spot.index + 1}: ({spot.target_x_m:.3f}, {spot.target_y_m:.3f}) m', fontsize=9)
        ax.set_ylim(0, top * 1.05)
        ax.tick_params(labelsize=8)
    for panel, ax in enumerate(axes.flat):
        ax.set_visible(panel in panels)
    for ax in axes[-1]:
        ax.set_xlabel('time at the spot [s]', fontsize=8)
    for ax in axes[:, 0]:
        ax.set_ylabel(f'ppm {gas}', fontsize=8)
    figure.suptitle('Readings at each spot over its dwell (cf. Fig. S14D); dashed: settled value', fontsize=10)
    figure.tight_layout()
    figure.savefig(path)
    plt.close(figure)


def write_all(output_dir: Path, spots: List[SpotResult], trace_xy, estimate, fitted_ppm, true_source_xy, pipe,
              gas, result: dict, readings_series=(), route_rows=()):
    output_dir.mkdir(parents=True, exist_ok=True)
    write_csv(output_dir / CSV_NAME, spots)
    write_map(output_dir / PNG_NAME, spots, np.asarray(trace_xy, float).reshape(-1, 2), estimate, fitted_ppm,
              true_source_xy, pipe, gas)
    write_readings_csv(output_dir / READINGS_CSV_NAME, readings_series)
    write_readings_plot(output_dir / READINGS_PNG_NAME, spots, readings_series, gas)
    write_route_csv(output_dir / ROUTE_CSV_NAME, route_rows)
    (output_dir / SUMMARY_NAME).write_text(json.dumps(result, indent=2) + '\n')
