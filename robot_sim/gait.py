"""Gait measurement: speed, turning radius, yaw rate, direction and relative centripetal acceleration (Eq. 25).

The gait at 350-500 Vpp hops and can be chaotic, so every metric is taken from the cycle-averaged CG path
(the mean pose over each drive period) after a transient, over many periods:

* speed: the mean CG velocity expressed in the body frame (so hop-to-hop jitter averages out and a steady
  circle gives its tangential speed), in mm/s and BL/s;
* yaw rate: least-squares slope of the cycle-averaged yaw;
* turning radius: least-squares circle fits of the cycle-averaged path over windows of one revolution (half
  overlapping), their median (null when the path is straight): a chaotic gait's circle drifts, and one fit
  over several drifting revolutions would see a spiral, not a circle;
* direction: 'stuck' below STUCK_SPEED_BL_S, 'straight' when the path bends less than one radian over
  STRAIGHT_RADIUS_BL body lengths, else 'ccw' (yaw increasing, a left turn) or 'cw';
* rel_centripetal_bl_s2 = V^2 / (R BL), 0 when straight;
* hop_height_mm: the highest foot clearance above the ground after the transient, arch_stroke_mm: the range
  of the arch height after the transient (the vertical motion the fit bounds, docs/model.md).

Python API (the calibration tool's entry points; both run all points in one integrator call):

    measure_gait(robot, substrate, vpp, freq, bias, waveform='square', seconds=2.0, transient_s=None,
                 dt=DEFAULT_DT) -> dict
    measure_grid(robot, substrate, vpp, freq, bias, waveform='square', seconds=2.0, transient_s=None,
                 dt=DEFAULT_DT) -> list[dict]

robot / substrate: a preset name ('tethered', 'paper'), a path to a preset file, a RobotParams /
SubstrateParams, or (measure_grid only) a sequence of those, one per point. vpp [V], freq [Hz], bias [V]:
scalars or arrays, broadcast together (measure_grid returns one dict per broadcast element, in C order).
waveform: 'square' or 'sine'. seconds: simulated time per point; transient_s: the start that is discarded
(default a quarter of seconds). The dicts hold the keys of GAIT_KEYS. Each call is single-threaded, so
a caller may run independent calls in parallel processes.
"""
import math

import numpy as np

from robot_sim.dynamics import EXTREME_ARCH_MAX, EXTREME_ARCH_MIN, EXTREME_CLEARANCE, Fleet, params_row
from robot_sim.presets import load_robot, load_substrate

DEFAULT_DT = 1e-5            # the converged step at 160 Hz (docs/model.md)
SAMPLE_PERIOD_S = 1e-4       # pose samples are means over windows this long; cycle means are built from them
STUCK_SPEED_BL_S = 0.02      # slower than this is 'stuck' (0.6 mm/s for the tethered robot)
STRAIGHT_RADIUS_BL = 100.0   # a path whose radius exceeds this many body lengths is 'straight'
WAVEFORMS = ('square', 'sine')
GAIT_KEYS = ('vpp', 'freq_hz', 'bias_v', 'waveform', 'speed_mm_s', 'speed_bl_s', 'turn_radius_mm',
             'yaw_rate_deg_s', 'direction', 'rel_centripetal_bl_s2', 'circle_fit_rms_mm', 'seconds',
             'transient_s', 'hop_height_mm', 'arch_stroke_mm')


def fit_circle(points: np.ndarray):
    """Least-squares circle through points (M, 2): returns (centre (2,), radius, rms distance residual).

    An algebraic (Kasa) fit refined by Gauss-Newton on the geometric distances.
    """
    points = np.asarray(points, dtype=float)
    mean = points.mean(axis=0)
    local = points - mean
    design = np.column_stack([local, np.ones(len(local))])
    rhs = (local ** 2).sum(axis=1)
    (a, b, c), *_ = np.linalg.lstsq(design, rhs, rcond=None)
    centre = np.array([a / 2.0, b / 2.0])
    radius = math.sqrt(max(c + centre @ centre, 0.0))
    for _ in range(20):
        offsets = local - centre
        distances = np.maximum(np.hypot(offsets[:, 0], offsets[:, 1]), 1e-15)
        residual = distances - radius
        jacobian = np.column_stack([-offsets / distances[:, None], -np.ones(len(local))])
        delta, *_ = np.linalg.lstsq(jacobian, -residual, rcond=None)
        centre = centre + delta[:2]
        radius = radius + delta[2]
        if np.abs(delta).max() < 1e-12 * max(radius, 1e-9):
            break
    offsets = local - centre
    rms = float(np.sqrt(np.mean((np.hypot(offsets[:, 0], offsets[:, 1]) - abs(radius)) ** 2)))
    return centre + mean, abs(float(radius)), rms


def cycle_means(samples: np.ndarray, sample_period: float, freq: float) -> np.ndarray:
    """Non-overlapping means over whole drive periods of window-mean samples (M, 3) -> (K, 3).

    A period spans a fractional number of samples; each period's mean weighs the two boundary samples by the
    fraction of them inside it, from a cumulative sum.
    """
    per_period = 1.0 / (freq * sample_period)
    cumulative = np.vstack([np.zeros((1, samples.shape[1])), np.cumsum(samples, axis=0)])
    n_periods = int(len(samples) // per_period)
    if n_periods < 1:
        return samples.mean(axis=0, keepdims=True)
    edges = np.arange(n_periods + 1) * per_period
    index = np.floor(edges).astype(int)
    fraction = (edges - index)[:, None]
    upper = np.minimum(index + 1, len(samples))
    at_edges = cumulative[index] + fraction * (cumulative[upper] - cumulative[index])
    return np.diff(at_edges, axis=0) / per_period


def gait_metrics(path: np.ndarray, period: float, body_length: float) -> dict:
    """Gait metrics of a cycle-averaged path (K, 3) of x [m], y [m], unwrapped yaw [rad], one row per period.

    Usable on any path (the tests feed it synthetic circles).
    """
    times = np.arange(len(path)) * period
    steps = np.diff(path[:, :2], axis=0)
    heading = 0.5 * (path[1:, 2] + path[:-1, 2])
    forward = np.cos(heading) * steps[:, 0] + np.sin(heading) * steps[:, 1]
    left = -np.sin(heading) * steps[:, 0] + np.cos(heading) * steps[:, 1]
    duration = times[-1] - times[0]
    speed = math.hypot(forward.sum(), left.sum()) / duration
    yaw_rate = float(np.polyfit(times, path[:, 2], 1)[0])
    result = {'speed_mm_s': speed * 1e3, 'speed_bl_s': speed / body_length,
              'yaw_rate_deg_s': math.degrees(yaw_rate), 'turn_radius_mm': None,
              'rel_centripetal_bl_s2': 0.0, 'circle_fit_rms_mm': None}
    if speed < STUCK_SPEED_BL_S * body_length:
        result['direction'] = 'stuck'
        return result
    # Straight when the path bends less than 1 rad over STRAIGHT_RADIUS_BL body lengths of travel.
    if abs(yaw_rate) < speed / (STRAIGHT_RADIUS_BL * body_length):
        result['direction'] = 'straight'
        return result
    revolution = max(int(round(2.0 * math.pi / abs(yaw_rate) / period)), 8)
    starts = range(0, max(len(path) - revolution, 0) + 1, max(revolution // 2, 1))
    fits = [fit_circle(path[start:start + revolution, :2]) for start in starts]
    radius = float(np.median([f[1] for f in fits]))
    rms = float(np.median([f[2] for f in fits]))
    result['direction'] = 'ccw' if yaw_rate > 0 else 'cw'
    if radius > STRAIGHT_RADIUS_BL * body_length:
        result['direction'] = 'straight'
        return result
    result['turn_radius_mm'] = radius * 1e3
    result['circle_fit_rms_mm'] = rms * 1e3
    result['rel_centripetal_bl_s2'] = speed ** 2 / (radius * body_length)
    return result


def _as_list(value, n):
    if isinstance(value, (list, tuple)):
        if len(value) != n:
            raise ValueError(f'{len(value)} presets for {n} grid points')
        return list(value)
    return [value] * n


def measure_params(params: np.ndarray, body_length, vpp, freq, bias, square, seconds=2.0, transient_s=None,
                   dt=DEFAULT_DT) -> list:
    """Gait metrics of N robots with parameter rows params (N, PARAM_SIZE), in one integrator call.

    body_length [m], vpp, freq, bias, square (bool): scalars or arrays of length N. The fitting tool calls this
    with rows it builds itself; measure_grid builds rows from presets.
    """
    params = np.atleast_2d(params)
    n = params.shape[0]
    body_length, vpp, freq, bias, square = (np.broadcast_to(np.asarray(v, dtype=float), (n,))
                                            for v in (body_length, vpp, freq, bias, square))
    if transient_s is None:
        transient_s = 0.25 * seconds
    fleet = Fleet(params, dt=dt)
    fleet.set_commands(vpp, freq, bias, square=square, enable=True)
    sample_steps = max(int(round(SAMPLE_PERIOD_S / dt)), 1)
    sample_period = sample_steps * dt
    transient_steps = int(round(transient_s / sample_period)) * sample_steps
    measured_steps = int(round((seconds - transient_s) / sample_period)) * sample_steps
    if measured_steps < 2 * sample_steps:
        raise ValueError('seconds must exceed transient_s by at least two sample periods')
    fleet.advance(transient_steps)
    fleet.reset_extremes()
    samples = fleet.advance(measured_steps, sample_steps)
    results = []
    for r in range(n):
        path = cycle_means(samples[r], sample_period, freq[r])
        if len(path) < 3:
            raise ValueError(f'{seconds - transient_s} s measured: fewer than 3 drive periods at {freq[r]} Hz')
        metrics = gait_metrics(path, 1.0 / freq[r], body_length[r])
        metrics.update(vpp=float(vpp[r]), freq_hz=float(freq[r]), bias_v=float(bias[r]),
                       waveform='square' if square[r] else 'sine', seconds=float(seconds),
                       transient_s=float(transient_s),
                       hop_height_mm=float(fleet.extremes[r, EXTREME_CLEARANCE]) * 1e3,
                       arch_stroke_mm=float(fleet.extremes[r, EXTREME_ARCH_MAX]
                                            - fleet.extremes[r, EXTREME_ARCH_MIN]) * 1e3)
        results.append({key: metrics[key] for key in GAIT_KEYS})
    return results


def measure_grid(robot, substrate, vpp, freq, bias, waveform='square', seconds=2.0, transient_s=None,
                 dt=DEFAULT_DT) -> list:
    """Gait metrics at every point of the broadcast grid vpp x freq x bias, in one integrator call.

    See the module docstring for the arguments; returns one dict (keys GAIT_KEYS) per point, C order.
    """
    if waveform not in WAVEFORMS:
        raise ValueError(f'waveform must be one of {WAVEFORMS}, not {waveform!r}')
    vpp, freq, bias = (a.ravel() for a in np.broadcast_arrays(*(np.asarray(v, dtype=float)
                                                                  for v in (vpp, freq, bias))))
    n = len(vpp)
    robots = [load_robot(r) for r in _as_list(robot, n)]
    substrates = [load_substrate(s) for s in _as_list(substrate, n)]
    params = np.array([params_row(r, s) for r, s in zip(robots, substrates)])
    body_length = [r.body_length_m for r in robots]
    return measure_params(params, body_length, vpp, freq, bias, waveform == 'square', seconds, transient_s, dt)


def measure_gait(robot, substrate, vpp, freq, bias, waveform='square', seconds=2.0, transient_s=None,
                 dt=DEFAULT_DT) -> dict:
    """Gait metrics of one robot at one drive (see the module docstring)."""
    return measure_grid(robot, substrate, vpp, freq, bias, waveform, seconds, transient_s, dt)[0]
