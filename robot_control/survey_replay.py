"""A gas survey without ROS: the same strategy, sensor and estimator code on a world, the robot's legs replayed
(no ROS; for bench/gas_survey_ensemble.py and the tests).

What runs as in the stack: the simulated MiCS-5524 (robot_driver.gas.sensor_model: SimulatedSensor and
Readout, sampled at gas_sensor_node's rate, calibrated in clean air first), the world (sampled at the robot's
position at world time), the settled reading of each dwell, the strategy (robot_control.survey_strategy)
and the leak estimators. What is replayed instead of simulated: the robot's legs, either the poses recorded
in a survey over DDS (`RecordedLegs`, gas_survey's route.csv: where the robot was, moment by moment, between
one dwell and the next) or straight legs timed and offset like the recorded ones (`StraightLegs`, for
spots the recording never went to).
"""
import csv
import math
from dataclasses import dataclass, field
from typing import List, Optional, Sequence, Tuple

import numpy as np

from robot_control.leak_estimator import settled_reading
from robot_control.survey_strategy import TravelModel
from robot_driver.gas.sensor_model import Readout, SensorConfig, SimulatedSensor


@dataclass
class Leg:
    times_s: np.ndarray  # from leaving the previous spot; the last is when the dwell starts
    xy: np.ndarray       # poses at those times
    reached_xy: np.ndarray  # where the robot stands while it dwells


class RecordedLegs:
    """The legs of a recorded survey (route.csv: t_s, x_m, y_m, state, spot), in the order they were driven."""

    def __init__(self, path):
        rows = list(csv.DictReader(open(path)))
        t = np.array([float(r['t_s']) for r in rows])
        xy = np.array([[float(r['x_m']), float(r['y_m'])] for r in rows])
        state = [r['state'] for r in rows]
        spot = np.array([int(r['spot']) for r in rows])
        self.legs: List[Leg] = []
        self.targets = []
        for k in sorted(set(spot[spot >= 1])):  # spots are numbered from 1; 0: before the first
            travel = np.array([s in ('moving', 'stopping') for s in state]) & (spot == k)
            dwell = np.array([s == 'dwelling' for s in state]) & (spot == k)
            if not travel.any() or not dwell.any():
                continue
            begin = np.flatnonzero(travel)[0]
            first_dwell = np.flatnonzero(dwell)[0]
            times = t[begin:first_dwell + 1] - t[begin]
            self.legs.append(Leg(times, xy[begin:first_dwell + 1], xy[dwell].mean(axis=0)))
            self.targets.append((float(rows[begin]['target_x_m']), float(rows[begin]['target_y_m'])))
        self.targets = np.array(self.targets)

    def leg(self, index: int, start_xy, target_xy) -> Leg:
        if index >= len(self.legs) or np.hypot(*(self.targets[index] - np.asarray(target_xy, float))) > 1e-6:
            raise ValueError(f'leg {index + 1} to {tuple(target_xy)} is not in the recording')
        return self.legs[index]

    def travel_model(self, cruise_speed_m_s: float) -> TravelModel:
        """Legs at the follower's cruise speed plus the recorded legs' mean overhead (starting, turning, stopping:
        duration = overhead + length / speed). The grid's legs are all about one spacing long, so the speed
        cannot be fitted from them: it is the follower's."""
        lengths = np.array([np.hypot(*(leg.reached_xy - leg.xy[0])) for leg in self.legs])
        durations = np.array([leg.times_s[-1] for leg in self.legs])
        return TravelModel(cruise_speed_m_s, max(float(np.mean(durations - lengths / cruise_speed_m_s)), 0.0))

    def arrival_offsets(self) -> np.ndarray:
        """Where the robot stopped relative to its target, in the leg's frame: (along, across) [m]."""
        offsets = []
        for leg, target in zip(self.legs, self.targets):
            heading = target - leg.xy[0]
            length = float(np.hypot(*heading))
            if length < 1e-6:
                continue
            along = heading / length
            error = leg.reached_xy - target
            offsets.append((error @ along, error @ np.array([-along[1], along[0]])))
        return np.array(offsets)


class StraightLegs:
    """Straight legs at the recorded legs' pace, stopping off target as the recorded robot did."""

    def __init__(self, travel: TravelModel, arrival_offsets: np.ndarray, seed: int = 0, rate_hz: float = 10.0):
        self.travel = travel
        self.offsets = np.asarray(arrival_offsets, float).reshape(-1, 2)
        self.rng = np.random.default_rng(seed)
        self.rate_hz = rate_hz

    def leg(self, index: int, start_xy, target_xy) -> Leg:
        start, target = np.asarray(start_xy, float), np.asarray(target_xy, float)
        length = float(np.hypot(*(target - start)))
        reached = target.copy()
        if length > 1e-6 and len(self.offsets):
            along = (target - start) / length
            off_along, off_across = self.offsets[self.rng.integers(len(self.offsets))]
            reached = target + off_along * along + off_across * np.array([-along[1], along[0]])
        duration = self.travel.seconds(start, reached) if length > 1e-6 else 0.0
        times = np.arange(0.0, duration, 1.0 / self.rate_hz)
        times = np.append(times, duration)
        share = np.clip((times - self.travel.overhead_s / 2) / max(duration - self.travel.overhead_s, 1e-9), 0, 1)
        return Leg(times, start + share[:, None] * (reached - start), reached)


@dataclass
class SpotRecord:
    reached_xy: Tuple[float, float]
    settled_ppm: float
    mean_ppm: float
    dwell_start_s: float  # survey time
    dwell_end_s: float
    times_s: np.ndarray = field(repr=False)
    ppm: np.ndarray = field(repr=False)


@dataclass
class SurveyRun:
    spots: List[SpotRecord]
    duration_s: float
    stop_reason: str = ''


class SensorInTheWorld:
    """The simulated sensor breathing a world at gas_sensor_node's rate, calibrated in clean air first."""

    def __init__(self, world, config: SensorConfig, gas: str, sensor_height_m: float, rate_hz: float,
                 calibration_s: float, seed: int):
        self.world, self.height, self.dt = world, sensor_height_m, 1.0 / rate_hz
        self.simulated = SimulatedSensor(config, gas, 0.0, seed)
        self.readout = Readout(config, gas, 0.0, calibration_s)
        self.powered_s = 0.0
        while self.readout.calibrating:
            self._sample(0.0)
        self.world_offset_s = self.powered_s  # world time = time since the sensor (node) started

    def _sample(self, ppm: float):
        self.powered_s += self.dt
        return self.readout.process(self.powered_s, self.simulated.sample(self.dt, ppm))

    def read(self, survey_t: float, xy) -> float:
        """One reading at survey time survey_t [s] with the sensor at xy; NaN unless OK."""
        ppm = float(self.world.concentration_ppm(float(xy[0]), float(xy[1]), self.height,
                                                 self.world_offset_s + survey_t))
        return self._sample(ppm).concentration_ppm


def replay_survey(sensor: SensorInTheWorld, strategy, legs, dwell_s: float, t90_s: float,
                  start_xy=(0.0, 0.0), on_spot=None) -> SurveyRun:
    """Drive the strategy through a survey: legs, dwell, settled readings; on_spot(run) after each spot."""
    position = np.asarray(start_xy, float)
    t = 0.0
    run = SurveyRun([], 0.0)
    index = 0
    while True:
        target = strategy.next_spot(position, t)
        if target is None:
            break
        leg = legs.leg(index, position, target)
        index += 1
        tick = sensor.dt
        leg_start = t
        while t - leg_start < leg.times_s[-1]:
            k = min(int(np.searchsorted(leg.times_s, t - leg_start)), len(leg.xy) - 1)
            sensor.read(t, leg.xy[k])
            t += tick
        position = leg.reached_xy
        times, values = [], []
        dwell_start = t
        while t - dwell_start < dwell_s - 1e-9:
            t += tick
            times.append(t)
            values.append(sensor.read(t, position))
        settled = settled_reading(times, values, t90_s)
        spot = SpotRecord((float(position[0]), float(position[1])), settled.settled_ppm, settled.mean_ppm,
                          dwell_start, t, np.array(times), np.array(values))
        run.spots.append(spot)
        strategy.record(position, settled.settled_ppm, dwell_s)
        run.duration_s = t
        if on_spot is not None:
            on_spot(run)
    run.stop_reason = getattr(strategy, 'stop_reason', '')
    return run
