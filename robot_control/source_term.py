"""Source-term estimation on a Bayesian grid: where the leak is, from spot readings, with its uncertainty (no ROS).

The hypotheses are every combination of a leak position (a grid over the search area, or points along the
pipe when the leak is known to be on it), a turbulent diffusivity D (the least known number of the
surroundings, `DIFFUSIVITY_VALUES` over +-1 decade of the model world's) and an emission Q (`EMISSION_VALUES`
over +-`EMISSION_DECADES` of a first guess). The forward model is the steady closed-form plume of
robot_sim.plume in the model world's flow, walls and floor (the same model as robot_control.leak_estimator).

A spot's settled reading y [ppm] is a draw around the model: log10 y ~ Normal(log10 max(c, floor), sigma), so a
reading at the sensor's floor says "at most the floor" as in the least-squares estimator. sigma combines the
model's own error (`model_error_log10`: a real plume is not the closed form) and the sampling error of a
dwell's mean in an intermittent plume, the readings' coefficient of variation `intermittency_cv` shrunk by
the number of independent looks a dwell of T seconds gets, sqrt(correlation_s / (T + correlation_s)).

The posterior is kept exactly on the grid (log space). `expected_variance_after` answers the planner's
question: for a reading at a candidate spot, how much smaller is the posterior spread of the leak position
expected to be (a Monte Carlo preposterior over a few hundred hypotheses drawn from the posterior)?
"""
import math
from dataclasses import dataclass, replace
from typing import Optional, Sequence, Tuple

import numpy as np

from robot_sim.plume import PlumeWorld

DIFFUSIVITY_VALUES = 21  # 0.1 decade apart: a coarser step biases the position (it absorbs the misfit)
DIFFUSIVITY_DECADES = 1.0
EMISSION_VALUES = 61     # 0.05 decade apart
EMISSION_DECADES = 1.5
LOG10_TINY = -300.0


@dataclass(frozen=True)
class NoiseModel:
    model_error_log10: float = 0.05  # a real plume's mean is not the closed form: ~12 % per spot (assumed)
    intermittency_cv: float = 1.0    # readings' std / mean in an intermittent plume (assumed)
    correlation_s: float = 10.0      # time between independent looks at the plume (assumed: meander + sensor)

    @staticmethod
    def log_likelihood(misfit, sigma):
        """log density (up to a constant) of a log10 misfit. (A Student-t with 4 degrees of freedom, against
        a spot that caught an unusual minute of the plume, did worse on the tuning worlds: 19 mm median at
        60 s dwells instead of 11.)"""
        return -0.5 * (misfit / sigma) ** 2

    def sigma_log10(self, dwell_s: float) -> float:
        """Spread of log10(settled reading) around the model for a dwell of dwell_s seconds."""
        relative = self.intermittency_cv * math.sqrt(self.correlation_s / (max(dwell_s, 0.0) + self.correlation_s))
        sampling = math.sqrt(math.log1p(relative ** 2)) / math.log(10.0)
        return math.hypot(self.model_error_log10, sampling)


@dataclass(frozen=True)
class PosteriorSummary:
    position_m: Tuple[float, float]       # posterior mean
    map_position_m: Tuple[float, float]   # the most probable grid position
    std_m: float                          # sqrt of the trace of the position covariance
    emission_m3_per_s: float              # posterior median
    diffusivity_m2_per_s: float           # posterior median
    readings: int


def area_positions(area, spacing_m: float) -> np.ndarray:
    """Grid points (n, 2) over area ((xmin, xmax), (ymin, ymax)) at about spacing_m."""
    (xmin, xmax), (ymin, ymax) = area
    nx = max(2, int(round((xmax - xmin) / spacing_m)) + 1)
    ny = max(2, int(round((ymax - ymin) / spacing_m)) + 1)
    gx, gy = np.meshgrid(np.linspace(xmin, xmax, nx), np.linspace(ymin, ymax, ny), indexing='ij')
    return np.column_stack([gx.ravel(), gy.ravel()])


def pipe_positions(pipe: dict, facing_xy, spacing_m: float) -> np.ndarray:
    """Points (n, 2) along the pipe's side that faces facing_xy (the survey area), at about spacing_m."""
    start, end = np.asarray(pipe['axis_start_m'], float), np.asarray(pipe['axis_end_m'], float)
    length = float(np.hypot(*(end - start)))
    along = (end - start) / length
    normal = np.array([-along[1], along[0]])
    if (np.asarray(facing_xy, float) - start) @ normal < 0:
        normal = -normal
    s = np.linspace(0.0, length, max(2, int(round(length / spacing_m)) + 1))
    return start + s[:, None] * along + float(pipe['radius_m']) * normal


class SourceTermGrid:
    """The posterior over (position, D, Q) of one steady leak, updated reading by reading."""

    def __init__(self, surroundings: PlumeWorld, positions_xy, source_height_m: float, sensor_height_m: float,
                 floor_ppm: float, noise: NoiseModel = NoiseModel(), emission_guess_m3_per_s: float = 3e-8):
        self.surroundings = surroundings
        self.positions = np.asarray(positions_xy, float).reshape(-1, 2)
        self.source_height_m = source_height_m
        self.sensor_height_m = sensor_height_m
        self.log_floor = math.log10(max(floor_ppm, 1e-12))
        self.noise = noise
        log_d0 = math.log10(surroundings.flow.diffusivity_m2_per_s)
        self.log_diffusivities = log_d0 + np.linspace(-1.0, 1.0, DIFFUSIVITY_VALUES) * DIFFUSIVITY_DECADES
        self.log_emissions = (math.log10(emission_guess_m3_per_s)
                              + np.linspace(-1.0, 1.0, EMISSION_VALUES) * EMISSION_DECADES)
        self.worlds = [replace(surroundings, flow=replace(surroundings.flow, diffusivity_m2_per_s=10 ** log_d))
                       for log_d in self.log_diffusivities]
        shape = (len(self.positions), len(self.log_diffusivities), len(self.log_emissions))
        self.log_posterior = np.zeros(shape)  # uniform prior over the grid
        self.readings = []  # (x, y, ppm, dwell_s)

    # --- the model -----------------------------------------------------------------------------------------
    def unit_log10_ppm(self, spot_xy, positions=None, diffusivity_index=None) -> np.ndarray:
        """log10 ppm at spot_xy of a unit emission at each position, for each diffusivity: (positions, D)."""
        positions = self.positions if positions is None else positions
        indices = range(len(self.worlds)) if diffusivity_index is None else [diffusivity_index]
        x, y = float(spot_xy[0]), float(spot_xy[1])
        columns = []
        for i in indices:
            unit = self.worlds[i].source_ppm((positions[:, 0], positions[:, 1], self.source_height_m), 1.0,
                                             x, y, self.sensor_height_m)
            columns.append(np.log10(np.maximum(unit, 10 ** LOG10_TINY)))
        return np.stack(columns, axis=-1)

    def predicted_log10(self, unit_log, log_emission):
        """log10 of the reading the sensor would settle at: the model, but never below the law's floor."""
        return np.maximum(unit_log + log_emission, self.log_floor)

    # --- updating ------------------------------------------------------------------------------------------
    def add_reading(self, spot_xy, settled_ppm: float, dwell_s: float):
        """Bayes' rule for one spot's settled reading (NaN or <= 0 readings carry no information)."""
        if not (math.isfinite(settled_ppm) and settled_ppm > 0 and np.all(np.isfinite(spot_xy))):
            return
        observed = max(math.log10(settled_ppm), self.log_floor)
        sigma = self.noise.sigma_log10(dwell_s)
        predicted = self.predicted_log10(self.unit_log10_ppm(spot_xy)[..., None], self.log_emissions)
        self.log_posterior += self.noise.log_likelihood(predicted - observed, sigma)
        self.log_posterior -= self.log_posterior.max()
        self.readings.append((float(spot_xy[0]), float(spot_xy[1]), float(settled_ppm), float(dwell_s)))

    def weights(self) -> np.ndarray:
        w = np.exp(self.log_posterior - self.log_posterior.max())
        return w / w.sum()

    def summary(self) -> PosteriorSummary:
        w = self.weights()
        over_position = w.sum(axis=(1, 2))
        mean = over_position @ self.positions
        spread = over_position @ ((self.positions - mean) ** 2).sum(axis=1)
        best = self.positions[int(np.argmax(over_position))]
        return PosteriorSummary((float(mean[0]), float(mean[1])), (float(best[0]), float(best[1])),
                                float(math.sqrt(max(spread, 0.0))),
                                float(10 ** weighted_median(self.log_emissions, w.sum(axis=(0, 1)))),
                                float(10 ** weighted_median(self.log_diffusivities, w.sum(axis=(0, 2)))),
                                len(self.readings))

    # --- planning ------------------------------------------------------------------------------------------
    def sample(self, count: int, rng: np.random.Generator):
        """count hypotheses drawn from the posterior (systematic resampling): position, D index, log10 Q."""
        w = self.weights().ravel()
        cumulative = np.cumsum(w)
        picks = np.searchsorted(cumulative, (rng.random() + np.arange(count)) / count * cumulative[-1])
        picks = np.minimum(picks, len(w) - 1)
        p, d, q = np.unravel_index(picks, self.log_posterior.shape)
        return self.positions[p], d, self.log_emissions[q]

    def expected_variance_after(self, candidates_xy, dwell_s: float, rng: np.random.Generator,
                                hypotheses: int = 300, outcomes: int = 24) -> np.ndarray:
        """For each candidate spot, the expected posterior position variance [m^2] after one more dwell there
        (the preposterior over `outcomes` simulated readings, weighting `hypotheses` posterior draws)."""
        positions, d_index, log_q = self.sample(hypotheses, rng)
        sigma = self.noise.sigma_log10(dwell_s)
        expected = np.empty(len(candidates_xy))
        for c, spot in enumerate(np.asarray(candidates_xy, float)):
            unit = np.empty(hypotheses)
            for i in np.unique(d_index):
                chosen = d_index == i
                unit[chosen] = self.unit_log10_ppm(spot, positions[chosen], i)[:, 0]
            predicted = self.predicted_log10(unit, log_q)
            # Readings as the hypotheses would give them, then how each would reweight the hypotheses.
            truth = rng.integers(0, hypotheses, outcomes)
            outcome = predicted[truth] + rng.normal(0.0, sigma, outcomes)
            outcome = np.maximum(outcome, self.log_floor)
            log_like = self.noise.log_likelihood(predicted[None, :] - outcome[:, None], sigma)
            w = np.exp(log_like - log_like.max(axis=1, keepdims=True))
            w /= w.sum(axis=1, keepdims=True)
            mean = w @ positions
            second = w @ (positions ** 2)
            expected[c] = float(np.mean((second - mean ** 2).sum(axis=1)))
        return expected


def weighted_median(values, weights) -> float:
    cumulative = np.cumsum(weights)
    return float(values[min(int(np.searchsorted(cumulative, 0.5 * cumulative[-1])), len(values) - 1)])
