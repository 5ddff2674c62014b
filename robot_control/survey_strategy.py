"""Where a gas survey goes next: the fixed grid of the paper, or an adaptive survey (no ROS).

Both answer the same three calls, so gas_survey (and bench/gas_survey_ensemble.py, which replays surveys
without ROS) drive them alike: `next_spot(robot_xy, elapsed_s)` gives the next target, or None when the survey
is over (`stop_reason` says why), `record(reached_xy, settled_ppm, dwell_s)` hands over what a spot read, and
`estimate(spots_xy, settled_ppm)` places the leak.

- `GridStrategy`: the route's spots in order (Fig. S14A), each once; the leak by least squares.
- `AdaptiveStrategy`: source-term estimation (robot_control.source_term). After each spot it scores every
  candidate spot (a lattice over the route's area: the same table, straight legs as the grid's) by the
  expected reduction of the posterior variance of the leak position per second spent (travel + dwell), and
  goes to the best; it stops when the posterior's spread is below `stop_std_m`, after `max_spots`, or when the
  next spot would end after `max_survey_s`.
"""
import math
from dataclasses import dataclass, replace
from typing import Optional

import numpy as np

from robot_control.leak_estimator import LeakEstimate, estimate_leak
from robot_control.source_term import NoiseModel, SourceTermGrid, area_positions, pipe_positions
from robot_sim.plume import PlumeWorld


STRATEGIES = ('grid', 'adaptive')


@dataclass(frozen=True)
class TravelModel:
    """Time for a straight leg of a given length: start and stop overhead plus cruising."""
    speed_m_s: float
    overhead_s: float

    def seconds(self, start_xy, end_xy) -> float:
        return self.overhead_s + float(np.hypot(*(np.asarray(end_xy, float) - np.asarray(start_xy, float)))) / self.speed_m_s


def lattice_in_box(spots_xy, spacing_m: float) -> np.ndarray:
    """Candidate spots: a lattice at about spacing_m over the bounding box of the route's spots."""
    spots = np.asarray(spots_xy, float).reshape(-1, 2)
    low, high = spots.min(axis=0), spots.max(axis=0)
    axes = [np.linspace(low[k], high[k], max(1, int(round((high[k] - low[k]) / spacing_m)) + 1)) for k in range(2)]
    gx, gy = np.meshgrid(*axes, indexing='ij')
    return np.column_stack([gx.ravel(), gy.ravel()])


@dataclass(frozen=True)
class SurveyModel:
    """What the leak estimators assume: the model world's surroundings and the heights and floor."""
    surroundings: PlumeWorld
    source_height_m: float
    sensor_height_m: float
    floor_ppm: float
    fit_diffusivity: bool = True


@dataclass(frozen=True)
class AdaptiveOptions:
    candidate_spacing_m: float = 0.025
    stop_std_m: float = 0.01
    max_spots: int = 9
    max_survey_s: float = math.inf
    travel: TravelModel = TravelModel(0.06, 1.2)
    prior: str = 'pipe'             # pipe: on the pipe's side facing the spots; area: the spots' box grown by margin_m
    hypothesis_spacing_m: float = 0.004
    margin_m: float = 0.05
    noise: NoiseModel = NoiseModel()
    seed: int = 0


class GridStrategy:
    """The route's spots in order, each once; the leak by least squares (robot_control.leak_estimator)."""
    name = 'grid'

    def __init__(self, spots_xy, model: SurveyModel):
        self.spots = np.asarray(spots_xy, float).reshape(-1, 2)
        self.model = model
        self.visited = 0
        self.stop_reason = ''

    def next_spot(self, robot_xy, elapsed_s: float) -> Optional[np.ndarray]:
        if self.visited >= len(self.spots):
            self.stop_reason = f'all {len(self.spots)} spots of the route visited'
            return None
        self.visited += 1
        return self.spots[self.visited - 1]

    def record(self, reached_xy, settled_ppm: float, dwell_s: float):
        pass  # the grid does not look at what it reads

    def estimate(self, spots_xy, settled_ppm) -> LeakEstimate:
        """The leak from the spots' settled readings (ValueError with too few usable spots)."""
        m = self.model
        return estimate_leak(spots_xy, settled_ppm, m.surroundings, m.source_height_m, m.sensor_height_m,
                             m.floor_ppm, m.fit_diffusivity)


class AdaptiveStrategy:
    """Source-term estimation: each next spot the one that shrinks the leak's uncertainty most per second."""
    name = 'adaptive'

    def __init__(self, spots_xy, model: SurveyModel, options: AdaptiveOptions, dwell_s: float,
                 pipe: Optional[dict] = None):
        spots = np.asarray(spots_xy, float).reshape(-1, 2)
        self.options = options
        self.dwell_s = dwell_s
        self.candidates = lattice_in_box(spots, options.candidate_spacing_m)
        if options.prior == 'pipe':
            if not pipe:
                raise ValueError("prior 'pipe' needs the model world's pipe")
            positions = pipe_positions(pipe, spots.mean(axis=0), options.hypothesis_spacing_m)
        elif options.prior == 'area':
            low, high = spots.min(axis=0) - options.margin_m, spots.max(axis=0) + options.margin_m
            positions = area_positions(((low[0], high[0]), (low[1], high[1])), options.hypothesis_spacing_m)
        else:
            raise ValueError(f'unknown leak prior {options.prior!r} (area or pipe)')
        self.estimator = SourceTermGrid(model.surroundings, positions, model.source_height_m, model.sensor_height_m,
                                        model.floor_ppm, options.noise)
        self.rng = np.random.default_rng(options.seed)
        self.visited = 0
        self.stop_reason = ''

    def next_spot(self, robot_xy, elapsed_s: float) -> Optional[np.ndarray]:
        o = self.options
        summary = self.estimator.summary()
        if self.visited >= o.max_spots:
            self.stop_reason = f'{o.max_spots} spots visited'
            return None
        if self.visited and summary.std_m < o.stop_std_m:
            self.stop_reason = f'leak position known to {summary.std_m * 1e3:.1f} mm (< {o.stop_std_m * 1e3:g} mm)'
            return None
        seconds = np.array([o.travel.seconds(robot_xy, c) for c in self.candidates]) + self.dwell_s
        fits = elapsed_s + seconds <= o.max_survey_s
        if not fits.any():
            self.stop_reason = f'no spot fits in the {o.max_survey_s:g} s budget'
            return None
        after = self.estimator.expected_variance_after(self.candidates, self.dwell_s, self.rng)
        gain = np.where(fits, np.maximum(summary.std_m ** 2 - after, 0.0) / seconds, -np.inf)
        self.visited += 1
        return self.candidates[int(np.argmax(gain))]

    def record(self, reached_xy, settled_ppm: float, dwell_s: float):
        self.estimator.add_reading(reached_xy, settled_ppm, dwell_s)

    def estimate(self, spots_xy, settled_ppm) -> LeakEstimate:
        """The posterior mean position, median emission and diffusivity, and the log10 residual rms there."""
        if not self.estimator.readings:
            raise ValueError('no spot with a reading to place a leak')
        summary = self.estimator.summary()
        world = replace(self.estimator.surroundings, flow=replace(
            self.estimator.surroundings.flow, diffusivity_m2_per_s=summary.diffusivity_m2_per_s))
        xy = np.array([(x, y) for x, y, _, _ in self.estimator.readings])
        observed = np.log10(np.maximum([ppm for _, _, ppm, _ in self.estimator.readings], 10 ** self.estimator.log_floor))
        model = world.source_ppm((*summary.position_m, self.estimator.source_height_m), summary.emission_m3_per_s,
                                 xy[:, 0], xy[:, 1], self.estimator.sensor_height_m)
        predicted = self.estimator.predicted_log10(np.log10(np.maximum(model, 1e-300)), 0.0)
        rms = float(np.sqrt(np.mean((predicted - observed) ** 2)))
        return LeakEstimate(summary.position_m, summary.emission_m3_per_s, summary.diffusivity_m2_per_s, rms, len(xy),
                            summary.std_m)


def make_strategy(name: str, spots_xy, model: SurveyModel, dwell_s: float,
                  options: AdaptiveOptions = AdaptiveOptions(), pipe: Optional[dict] = None):
    """The strategy called `name` (grid or adaptive) for the route's spots."""
    if name == 'grid':
        return GridStrategy(spots_xy, model)
    if name == 'adaptive':
        return AdaptiveStrategy(spots_xy, model, options, dwell_s, pipe)
    raise ValueError(f'unknown survey strategy {name!r} (grid or adaptive)')
