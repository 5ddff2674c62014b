"""The calibration table file (config/calibration/<robot>_<substrate>_<freq>.yaml): measured points and their fit.

One file per robot preset, substrate and drive frequency. `points` are measured gaits, one per row: the drive
(vpp [V], bias_v [V]) and what it did (speed_m_s, curvature_1_m = 1/R with the REP 103 sign, > 0 a
counterclockwise turn, 0 straight, null when stuck; direction as robot_sim.gait names it; source: 'sim' or the
tracked video file). `fit` holds the fitted surfaces (robot_control.lookup_fit) and each point's residual, so
the controller loads the fit as written and a reader sees how well it matches. docs/calibration.md shows how a
table is made.
"""
import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Optional

import numpy as np
import yaml

from footpad_robot.bounded_files import InputFileError, load_yaml_mapping, schema_errors
from robot_control.lookup_fit import LookupFit, Surface, fit_lookup

FORMAT = 'footpad_robot/calibration_table/1'
WAVEFORMS = ('square', 'sine')


@dataclass(frozen=True)
class TablePoint:
    vpp: float
    bias_v: float
    speed_m_s: float
    curvature_1_m: Optional[float]  # None: stuck, no path to measure a curvature on
    direction: str                  # 'ccw' | 'cw' | 'straight' | 'stuck'
    source: str                     # 'sim' or the tracked file the point came from

    @classmethod
    def from_gait(cls, gait: dict, source: str) -> 'TablePoint':
        """A point from a robot_sim.gait metrics dict (speed in mm/s, unsigned radius in mm, direction)."""
        direction = gait['direction']
        if direction == 'stuck':
            curvature = None
        elif direction == 'straight':
            curvature = 0.0
        else:
            curvature = (1.0 if direction == 'ccw' else -1.0) * 1e3 / gait['turn_radius_mm']
        return cls(float(gait['vpp']), float(gait['bias_v']), gait['speed_mm_s'] * 1e-3, curvature, direction,
                   source)

    def to_dict(self) -> dict:
        return {'vpp': round(float(self.vpp), 6), 'bias_v': round(float(self.bias_v), 6),
                'speed_m_s': float(f'{self.speed_m_s:.6g}'),
                'curvature_1_m': None if self.curvature_1_m is None else float(f'{self.curvature_1_m:.6g}'),
                'direction': self.direction, 'source': self.source}


@dataclass(frozen=True)
class CalibrationTable:
    robot: str
    substrate: str
    frequency_hz: float
    waveform: str
    min_speed_m_s: float            # slower than this counts as stuck: the lookup never commands it
    points: tuple = ()
    fit: Optional[LookupFit] = None
    provenance: dict = field(default_factory=dict)  # how the points were made (sweep settings, run time)

    def arrays(self):
        """(vpp, bias, speed, curvature) arrays of the points; curvature NaN where stuck."""
        return (np.array([p.vpp for p in self.points], dtype=float),
                np.array([p.bias_v for p in self.points], dtype=float),
                np.array([p.speed_m_s for p in self.points], dtype=float),
                np.array([np.nan if p.curvature_1_m is None else p.curvature_1_m for p in self.points]))

    def refit(self, **fit_options) -> 'CalibrationTable':
        """This table fitted again (fit_options: robot_control.lookup_fit.fit_lookup's, e.g. grid_fit_options)."""
        return replace(self, fit=fit_lookup(*self.arrays(), **fit_options))

    def with_points(self, new_points) -> 'CalibrationTable':
        """This table with new_points added, refitted."""
        return replace(self, points=tuple(self.points) + tuple(new_points)).refit()

    def to_dict(self) -> dict:
        document = {'format': FORMAT, 'robot': self.robot, 'substrate': self.substrate,
                    'frequency_hz': float(self.frequency_hz), 'waveform': self.waveform,
                    'min_speed_m_s': float(self.min_speed_m_s), 'provenance': dict(self.provenance),
                    'points': [p.to_dict() for p in self.points]}
        if self.fit is not None:
            document['fit'] = {
                'method': 'robust P-spline (robot_control/lookup_fit.py); curvature non-increasing in bias',
                'rms_residual': {k: float(f'{v:.6g}') for k, v in self.fit.rms().items()},
                'curvature_1_m': self.fit.curvature.to_dict(),
                'speed_m_s': self.fit.speed.to_dict(),
                'residuals': {
                    'curvature_1_m': [None if math.isnan(r) else float(f'{r:.4g}') for r in self.fit.curvature_residuals],
                    'speed_m_s': [float(f'{r:.4g}') for r in self.fit.speed_residuals]}}
        return document

    def save(self, path) -> None:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        header = (f'# Calibration table of the turning-radius lookup: robot {self.robot}, substrate '
                  f'{self.substrate}, {self.frequency_hz:g} Hz {self.waveform}. Written by `calibrate`'
                  ' (docs/calibration.md).\n')
        text = yaml.safe_dump(self.to_dict(), sort_keys=False, default_flow_style=None, width=120)
        path.write_text(header + text)


class TableError(InputFileError):
    """A calibration file that cannot be used; the message names the file and the problem."""


WHAT = 'calibration table'
# Drives a table may span: what any robot of this family could be driven with. A file outside them is not a
# calibration of this robot, whatever the safety gate would make of the drives it asks for.
VPP_LIMITS = (0.0, 1000.0)
BIAS_LIMITS = (-500.0, 500.0)


def load_table(path) -> CalibrationTable:
    """Read a table file (bounded, footpad_robot.bounded_files). Its fit is used as written; a file without one
    is fitted now. Every problem is a TableError naming the file."""
    path = Path(path)
    try:
        document = load_yaml_mapping(path, WHAT)
        if document.get('format') != FORMAT:
            raise TableError(f'{path}: not a calibration table (format must be {FORMAT!r})')
        with schema_errors(path, WHAT):
            table = _table_from_document(document)
    except TableError:
        raise
    except InputFileError as error:
        raise TableError(str(error)) from None
    return table


def _table_from_document(document: dict) -> CalibrationTable:
    points = tuple(TablePoint(float(p['vpp']), float(p['bias_v']), float(p['speed_m_s']),
                              None if p['curvature_1_m'] is None else float(p['curvature_1_m']),
                              str(p['direction']), str(p.get('source', ''))) for p in document['points'])
    table = CalibrationTable(str(document['robot']), str(document['substrate']),
                             float(document['frequency_hz']), str(document['waveform']),
                             float(document['min_speed_m_s']), points, None,
                             dict(document.get('provenance') or {}))
    if not (math.isfinite(table.frequency_hz) and table.frequency_hz > 0):
        raise ValueError(f'frequency_hz must be a positive number, not {table.frequency_hz}')
    if not (math.isfinite(table.min_speed_m_s) and table.min_speed_m_s > 0):
        raise ValueError(f'min_speed_m_s must be a positive number, not {table.min_speed_m_s}')
    if table.waveform not in WAVEFORMS:
        raise ValueError(f'waveform must be one of {", ".join(WAVEFORMS)}, not {table.waveform!r}')
    for point in points:
        values = (point.vpp, point.bias_v, point.speed_m_s, 0.0 if point.curvature_1_m is None else point.curvature_1_m)
        if not all(math.isfinite(v) for v in values):
            raise ValueError(f'point {point.to_dict()} has a value that is not a finite number')
    fit = document.get('fit')
    if fit is None:
        if not points:
            raise ValueError('no points and no fit')
        table = table.refit()
    else:
        residuals = fit['residuals']
        curvature_residuals = np.array([np.nan if r is None else r for r in residuals['curvature_1_m']], dtype=float)
        speed_residuals = np.array(residuals['speed_m_s'], dtype=float)
        if len(curvature_residuals) != len(points) or len(speed_residuals) != len(points):
            raise ValueError(f'{len(points)} points but residuals for {len(curvature_residuals)}/{len(speed_residuals)}')
        table = replace(table, fit=LookupFit(Surface.from_dict(fit['curvature_1_m']), Surface.from_dict(fit['speed_m_s']),
                                             curvature_residuals, speed_residuals))
    for surface in (table.fit.curvature, table.fit.speed):
        for name, (low, high), limits in (('Vpp', surface.vpp_range, VPP_LIMITS), ('bias', surface.bias_range, BIAS_LIMITS)):
            if not limits[0] <= low < high <= limits[1]:
                raise ValueError(f'the fit spans {name} {low:g}..{high:g}, outside {limits[0]:g}..{limits[1]:g}')
    return table
