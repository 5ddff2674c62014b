"""From survey readings to a leak position (no ROS).

1. `settled_reading`: what a spot's concentration is, from the readings of one dwell. The sensor is a
   first-order lag (T90 < 10 s), so a short dwell still shows the approach from the previous spot; fitting
   y(t) = c + (y0 - c) exp(-(t - t0) / tau) with the sensor's tau gives the settled value c it is heading for.
2. `estimate_leak`: fits the steady plume of robot_sim.plume (one source, unknown position and emission) to
   the settled readings of all spots, in log concentration, the flow, walls and floor being the known
   surroundings (the fan and the pipe). Readings at the sensor's floor (clean air, below the concentration
   law's range) are censored: the model only has to stay at or below it there. A coarse search over the
   area seeds a least-squares refinement, so the fit does not depend on a starting guess.
"""
import dataclasses
import math
from dataclasses import dataclass
from typing import Optional, Sequence, Tuple

import numpy as np
from scipy.optimize import least_squares

from robot_sim.plume import PlumeWorld

LN10 = math.log(10.0)
COARSE_STEPS = 41  # per axis of the search area
REFINED_SEEDS = 3
COARSE_DIFFUSIVITIES = 9  # values tried in the coarse search when the diffusivity is fitted
DIFFUSIVITY_RANGE = 1.0   # fitted diffusivity within this many decades of the surroundings' value


@dataclass(frozen=True)
class SettledReading:
    settled_ppm: float  # where the first-order response is heading (NaN without two usable readings)
    mean_ppm: float     # plain mean of the dwell's readings
    count: int


def settled_reading(times_s: Sequence[float], values_ppm: Sequence[float], t90_s: float) -> SettledReading:
    times, values = np.asarray(times_s, float), np.asarray(values_ppm, float)
    keep = np.isfinite(times) & np.isfinite(values)
    times, values = times[keep], values[keep]
    if len(values) == 0:
        return SettledReading(math.nan, math.nan, 0)
    mean = float(values.mean())
    if len(values) < 2 or t90_s <= 0 or np.ptp(times) <= 0:
        return SettledReading(mean, mean, len(values))
    decay = np.exp(-(times - times[0]) * LN10 / t90_s)
    # y = c (1 - decay) + y0 decay: linear in (c, y0).
    (settled, _), *_ = np.linalg.lstsq(np.column_stack([1.0 - decay, decay]), values, rcond=None)
    return SettledReading(float(settled), mean, len(values))


@dataclass(frozen=True)
class LeakEstimate:
    position_m: Tuple[float, float]
    emission_m3_per_s: float
    diffusivity_m2_per_s: float  # the surroundings' value, or the fitted one with fit_diffusivity
    residual_rms: float  # of log10 concentration
    spots_used: int
    position_std_m: float = math.nan  # sqrt of the trace of the position's covariance (NaN: not known)


def estimate_leak(spots_xy, readings_ppm, surroundings: PlumeWorld, source_height_m: float,
                  sensor_height_m: float, floor_ppm: float, fit_diffusivity: bool = False,
                  area: Optional[Tuple[Tuple[float, float], Tuple[float, float]]] = None,
                  margin_m: float = 0.05) -> LeakEstimate:
    """Fit one steady source to readings at spots; area ((xmin, xmax), (ymin, ymax)) bounds the search,
    by default the spots' bounding box grown by margin_m. With fit_diffusivity the turbulent diffusivity,
    the least known number of the surroundings, is fitted too (within DIFFUSIVITY_RANGE of the given one)."""
    spots = np.asarray(spots_xy, float).reshape(-1, 2)
    readings = np.asarray(readings_ppm, float)
    usable = np.isfinite(readings) & np.all(np.isfinite(spots), axis=1)
    spots, readings = spots[usable], readings[usable]
    needed = 4 if fit_diffusivity else 3
    if len(readings) < needed:
        raise ValueError(f'need at least {needed} spots with a reading to place a leak, have {len(readings)}')
    if area is None:
        low, high = spots.min(axis=0) - margin_m, spots.max(axis=0) + margin_m
        area = ((low[0], high[0]), (low[1], high[1]))
    (xmin, xmax), (ymin, ymax) = area
    floor = max(floor_ppm, 1e-12)
    observed = np.log10(np.maximum(readings, floor))
    at_floor = readings <= floor
    log_d0 = math.log10(surroundings.flow.diffusivity_m2_per_s)

    def unit_log_ppm(sx, sy, log_d=log_d0):
        """log10 of each spot's concentration for a unit emission at (sx, sy); sources broadcast over rows."""
        world = dataclasses.replace(surroundings, flow=dataclasses.replace(surroundings.flow, diffusivity_m2_per_s=10 ** log_d))
        sx, sy = np.asarray(sx, float)[..., None], np.asarray(sy, float)[..., None]
        unit = world.source_ppm((sx, sy, source_height_m), 1.0, spots[:, 0], spots[:, 1], sensor_height_m)
        return np.log10(np.maximum(unit, 1e-300))

    def residuals(log_unit, log_emission):
        # The sensor cannot read below its floor, so neither can the model; at a censored spot (observed at
        # the floor) only a prediction above the floor is an error.
        return np.maximum(log_unit + np.asarray(log_emission)[..., None], math.log10(floor)) - observed

    # Coarse search: for each candidate (position, diffusivity) the best emission is the mean log offset of
    # the spots above the floor (exact in log space when none is censored).
    gx, gy = np.meshgrid(np.linspace(xmin, xmax, COARSE_STEPS), np.linspace(ymin, ymax, COARSE_STEPS))
    gx, gy = gx.ravel(), gy.ravel()
    log_ds = log_d0 + np.linspace(-1, 1, COARSE_DIFFUSIVITIES) * DIFFUSIVITY_RANGE if fit_diffusivity else [log_d0]
    weights = (~at_floor).astype(float) if (~at_floor).any() else np.ones_like(observed)
    candidates, coarse_costs = [], []
    for log_d in log_ds:
        log_unit = unit_log_ppm(gx, gy, log_d)
        log_emission = ((observed - log_unit) * weights).sum(axis=1) / weights.sum()
        cost = (residuals(log_unit, log_emission) ** 2).sum(axis=1)
        coarse_costs.append(cost)
        candidates += [(cost[i], gx[i], gy[i], log_emission[i], log_d) for i in np.argsort(cost)[:REFINED_SEEDS]]
    best = None
    for _, x0, y0, log_q0, log_d in sorted(candidates)[:REFINED_SEEDS]:
        if fit_diffusivity:
            fit = least_squares(lambda p: residuals(unit_log_ppm(p[:1], p[1:2], p[3])[0], p[2]), [x0, y0, log_q0, log_d],
                                bounds=([xmin, ymin, -np.inf, log_d0 - DIFFUSIVITY_RANGE],
                                        [xmax, ymax, np.inf, log_d0 + DIFFUSIVITY_RANGE]), x_scale=[0.01, 0.01, 1.0, 0.3])
        else:
            fit = least_squares(lambda p: residuals(unit_log_ppm(p[:1], p[1:2])[0], p[2]), [x0, y0, log_q0],
                                bounds=([xmin, ymin, -np.inf], [xmax, ymax, np.inf]), x_scale=[0.01, 0.01, 1.0])
        if best is None or fit.cost < best.cost:
            best = fit
    x, y, log_emission_best = best.x[:3]
    diffusivity = 10 ** (best.x[3] if fit_diffusivity else log_d0)
    rms = math.sqrt(2 * best.cost / len(readings))
    variance = 2 * best.cost / (len(readings) - len(best.x)) if len(readings) > len(best.x) else math.nan
    return LeakEstimate((float(x), float(y)), float(10 ** log_emission_best), float(diffusivity), rms, int(len(readings)),
                        position_std_m(gx, gy, np.array(coarse_costs), variance))



def position_std_m(x, y, costs, variance: float) -> float:
    """The spread of the leak position over the search area: sqrt of the trace of the position covariance
    under the likelihood exp(-cost / 2 variance) of each coarse candidate (costs: sums of squared log10
    residuals, one row per diffusivity tried, summed over), variance the residuals' variance per degree of
    freedom left at the best fit. Unlike the fit's linearised covariance it stays finite where the readings
    leave a direction open (it is then bounded by the area), as robot_control.source_term's posterior is.
    NaN when no degree of freedom is left."""
    if not math.isfinite(variance):
        return math.nan
    costs = np.atleast_2d(costs)
    weights = np.exp(-(costs - costs.min()) / (2 * max(variance, 1e-12))).sum(axis=0)
    weights /= weights.sum()
    mean_x, mean_y = weights @ x, weights @ y
    return float(math.sqrt(weights @ ((x - mean_x) ** 2 + (y - mean_y) ** 2)))
