"""fit_model: fit a robot preset's unknown parameters to measured speeds and turning radii.

    fit_model --targets config/targets/table_s4.yaml --robot tethered [--output-dir DIR] [--seed 1]
              [--popsize 8] [--maxiter 20] [--jobs 1] [--local 0]

For each candidate parameter set, every substrate of the targets file is simulated at every bias of its bias
grid (all in one integrator call per generation, or split over --jobs processes); the bias with the best
relative centripetal acceleration (Eq. 25) is the one compared with the measured speed and turning radius, as in
Table S4. The cost is the sum of squared log ratios (model/measured) of speed and radius, plus
* one unit per point that does not go the way its bias asks (left for bias < 0, straight at 0, right for > 0);
* INTERIOR_BEST_COST when `best_bias_interior` is set and the best bias is the grid's largest |bias| (the
  paper's a_r peaks at a moderate bias);
* LIMIT_COST times the squared log ratio by which the highest hop or the widest arch stroke over the grid
  exceeds the targets' `limits` (hop_height_mm, arch_stroke_mm; docs/model.md "Vertical motion");
* TREND_COST times the squared log ratios of the steps, from one |bias| of the grid to the next larger, where
  the speed or the radius grows although the targets' `trends` (speed_falls_with_bias,
  radius_falls_with_bias) say it falls.
A targets file may instead (or as well) hold straight-line speeds against payload (`payloads`, the form of
Fig. S15B): each payload_mass_kg is simulated at bias 0 on `payload_substrate` and its speed in BL/s compared
with the measured one (squared log ratio), the speed must fall with payload over those and the
`monotone_payloads_kg` (TREND_COST), every payload point must go straight, and the loaded resonance
(RobotParams.loaded_resonance_hz) must stay inside `resonance_range_hz` over the payloads (LIMIT_COST per squared
log ratio outside); the vertical-motion limits apply to the payload points too. `frequency_peak`
({payload_mass_kg, ratios}) asks the speed against drive frequency to peak at the resonance (Table S2: the robots
are driven there): with that payload, bias 0, the speed at each ratio times the loaded resonance must stay below
the speed at the resonance (TREND_COST per squared log ratio above it). `step_check` ({dt_s}) asks the payload
points' gaits not to depend on the time step: each is simulated again at dt_s (finer than the shipped
gait.DEFAULT_DT) and the squared log ratio of the two speeds costs LIMIT_COST (a robot that hops every drive
cycle can have gait attractors the step selects between; docs/model.md "Time step"). `perturbation_check`
({relative, copies}) asks them to be periodic, not chaotic: each is simulated again `copies` times with the drive
force (actuator_coefficient_n_per_v) changed by k * relative (k = 1..copies, e.g. 1e-9), which a periodic gait does
not notice and a chaotic one answers with a different speed; the squared log ratio to the unchanged speed costs
LIMIT_COST (docs/model.md "The hopping robot: chaos"). `frequency_band` ({freqs_hz, factor}) asks the measured
payload points' speeds not to hinge on the exact drive frequency (the board's 555 timer is not exact, and a gait
that hops every cycle can lock into a different hop every few Hz): each is simulated again at those drive
frequencies, and the squared log ratio by which a speed there leaves [1/factor, factor] times the speed at the
drive frequency costs LIMIT_COST.
`square_faster_than_sine` ({biases_v}) runs every substrate again under a sine of the same Vpp at those biases
and asks the square wave to be the faster (Fig. S11, Section 6: the experiments' square drive against the
simulations' sine) straight (bias 0) and at the best-a_r bias when it is among them (TREND_COST per squared log
ratio by which the sine is faster).
The search is scipy's differential evolution: bounded by the targets file, seeded, deterministic, started from
the given presets (the population's first member), progress on stderr; a joint search over all fields, then,
since a ground's own fields change only that ground's gaits, one search per ground over its fields alone
(robot held, started from the joint result); with --local N each search's result is then refined by a bounded
Nelder-Mead simplex of up to N cost evaluations. The targets file names the robot
fields to fit (`parameters`) and, optionally, substrate fields per substrate (`substrate_parameters`; fitting
static_friction alone keeps the preset's dynamic/static ratio). It writes <output-dir>/robots/<robot>_fitted.yaml
and, for fitted substrates, <output-dir>/substrates/<name>_fitted.yaml (default output-dir: the config folder),
and prints the residuals as JSON.
"""
import argparse
import contextlib
import dataclasses
import json
import math
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
from scipy.optimize import differential_evolution, minimize

from footpad_robot.bounded_files import load_yaml_mapping, schema_errors
from footpad_robot.paths import config_path
from robot_sim.dynamics import COMMAND_RANGE, RobotParams, SubstrateParams, params_row
from robot_sim.gait import DEFAULT_DT, measure_params
from robot_sim.presets import load_robot, load_substrate, write_preset

WRONG_TURN_COST = 1.0  # a point that does not turn the way its bias asks counts like a factor-e miss
INTERIOR_BEST_COST = 0.5  # best a_r at the grid's edge: the peak is not where the paper has it
LIMIT_COST = 10.0  # per squared log ratio over a vertical-motion limit: exceeding a limit by 37 % costs 1
TREND_COST = 4.0   # per summed squared log ratio of growth against a trend: 28 % growth in one step costs 0.25
MIN_STEP_CHECK_DT = 1e-7  # s: a step_check finer than this would take hours per generation
MAX_PERTURBATION = 1e-3  # relative: a larger change of the drive is a different robot, not a perturbation
MAX_PERTURBED_COPIES = 8


def _wanted_direction(bias):
    return 'ccw' if bias < 0 else 'cw' if bias > 0 else 'straight'


def _measure(run):
    return measure_params(*run)


def _ratio(a, b) -> float:
    """a / b for speeds, with a stuck robot (0) on either side counted as a factor e^-2 or e^2."""
    return min(max(a / b, math.exp(-2.0)), math.exp(2.0)) if b > 0 else (math.exp(2.0) if a > 0 else 1.0)


def with_drive_changed(robot, relative):
    """The robot with its drive force (actuator_coefficient_n_per_v) changed by `relative`: perturbation_check's
    copies (and bench/sim_convergence.py's --perturbations)."""
    changed = robot.actuator_coefficient_n_per_v * (1.0 + relative)
    return dataclasses.replace(robot, actuator_coefficient_n_per_v=changed)


def _per_point(gaits, candidate, points, copies):
    """A candidate's share of a rerun that holds `copies` gaits for each of `points` points per candidate, in
    order: one list of `copies` gaits per point."""
    mine = gaits[candidate * points * copies:(candidate + 1) * points * copies]
    return [mine[i * copies:(i + 1) * copies] for i in range(points)]


def _rises(values) -> float:
    """Sum of squared log ratios of the steps where values grow (0 for a non-increasing sequence)."""
    total = 0.0
    for before, after in zip(values, values[1:]):
        if after > before:  # before is then finite; a step to inf (e.g. a turn going straight) counts 1
            total += math.log(after / before) ** 2 if math.isfinite(after) else 1.0
    return total


TARGETS_FILE = 'targets file'
MAX_BIAS_POINTS = 64
MAX_SECONDS = 60.0  # simulated per point: a fit runs thousands of them
MAX_PAYLOAD_KG = 0.1  # a payload point heavier than 100 g is a typo (the paper's heaviest is 2.5 g)


def load_targets(path) -> dict:
    """A targets file (config/targets/table_s4.yaml and untethered_s15.yaml show the two kinds), read bounded
    and checked before any fit runs."""
    targets = load_yaml_mapping(path, TARGETS_FILE)
    with schema_errors(path, TARGETS_FILE + ' (as config/targets/table_s4.yaml or untethered_s15.yaml)'):
        turns = 'substrates' in targets or 'payloads' not in targets
        required = ['drive', 'parameters'] + (['bias_grid_v', 'substrates'] if turns else [])
        if 'payloads' in targets:
            required.append('payload_substrate')
        for key in required:
            if key not in targets:
                raise KeyError(key)
        drive = targets['drive']
        command_problem = _drive_problem(float(drive['vpp']), float(drive['freq_hz']),
                                         [float(b) for b in targets.get('bias_grid_v') or []])
        if command_problem:
            raise ValueError(command_problem)
        if turns and not 1 <= len(targets['bias_grid_v']) <= MAX_BIAS_POINTS:
            raise ValueError(f'bias_grid_v needs 1..{MAX_BIAS_POINTS} values')
        for name, measured in dict(targets.get('substrates') or {}).items():
            if not (float(measured['speed_mm_s']) > 0 and float(measured['turn_radius_mm']) > 0):
                raise ValueError(f'substrates.{name}: speed_mm_s and turn_radius_mm must be > 0')
        payloads = list(targets.get('payloads') or []) + [
            {'payload_mass_kg': m, 'speed_bl_s': 1.0} for m in targets.get('monotone_payloads_kg') or []]
        if len(payloads) > MAX_BIAS_POINTS:
            raise ValueError(f'payloads and monotone_payloads_kg: at most {MAX_BIAS_POINTS} together')
        for point in payloads:
            if not (0 <= float(point['payload_mass_kg']) <= MAX_PAYLOAD_KG and float(point['speed_bl_s']) > 0):
                raise ValueError(f'payloads: payload_mass_kg must be in [0, {MAX_PAYLOAD_KG:g}] kg and '
                                 'speed_bl_s > 0')
        if 'resonance_range_hz' in targets:
            low, high = (float(f) for f in targets['resonance_range_hz'])
            if not 0 < low <= high:
                raise ValueError('resonance_range_hz must be [low, high] with 0 < low <= high')
        if FREQUENCY_PEAK in targets:
            peak = targets[FREQUENCY_PEAK]
            ratios = [float(r) for r in peak['ratios']]
            if not (0 <= float(peak['payload_mass_kg']) <= MAX_PAYLOAD_KG and 1 <= len(ratios) <= 8
                    and all(0.2 <= r <= 2.0 and r != 1.0 for r in ratios)):
                raise ValueError(f'{FREQUENCY_PEAK}: payload_mass_kg in [0, {MAX_PAYLOAD_KG:g}] kg and 1..8 '
                                 'ratios in [0.2, 2], not 1')
        owners = [('parameters', RobotParams, targets['parameters'])] + [
            (f'substrate_parameters.{name}', SubstrateParams, fields)
            for name, fields in dict(targets.get('substrate_parameters') or {}).items()]
        for where, cls, fields in owners:
            known = {field.name for field in dataclasses.fields(cls)}
            for field, bounds in dict(fields).items():
                low, high = (float(b) for b in bounds)
                if field not in known or not (math.isfinite(low) and math.isfinite(high) and low <= high):
                    raise ValueError(f'{where}.{field}: must be a field of {cls.__name__} with bounds [low, high]')
        if STEP_CHECK in targets:
            fine = float(targets[STEP_CHECK]['dt_s'])
            if not MIN_STEP_CHECK_DT <= fine < DEFAULT_DT:
                raise ValueError(f'{STEP_CHECK}.dt_s must be in [{MIN_STEP_CHECK_DT:g}, {DEFAULT_DT:g}) s '
                                 '(finer than the shipped step)')
        if PERTURBATION_CHECK in targets:
            relative = float(targets[PERTURBATION_CHECK]['relative'])
            copies = int(targets[PERTURBATION_CHECK]['copies'])
            if not (0 < relative <= MAX_PERTURBATION and 1 <= copies <= MAX_PERTURBED_COPIES):
                raise ValueError(f'{PERTURBATION_CHECK}: relative in (0, {MAX_PERTURBATION:g}] and copies in '
                                 f'1..{MAX_PERTURBED_COPIES}')
        if FREQUENCY_BAND in targets:
            band = [float(f) for f in targets[FREQUENCY_BAND]['freqs_hz']]
            low, high = COMMAND_RANGE['freq_hz']
            if not (1 <= len(band) <= 8 and all(low <= f <= high for f in band)
                    and float(targets[FREQUENCY_BAND]['factor']) > 1.0):
                raise ValueError(f'{FREQUENCY_BAND}: 1..8 freqs_hz within [{low:g}, {high:g}] and a factor > 1')
        for check in (STEP_CHECK, PERTURBATION_CHECK, FREQUENCY_BAND):
            if check in targets and 'payloads' not in targets:
                raise ValueError(f'{check} checks the payload points: the targets have none')
        if SINE_CHECK in targets:
            sine_biases = [float(b) for b in targets[SINE_CHECK]['biases_v']]
            if not set(sine_biases) <= {float(b) for b in targets.get('bias_grid_v') or []}:
                raise ValueError(f'{SINE_CHECK}.biases_v must be biases of bias_grid_v')
        if not 0 < float(targets.get('seconds', 1.5)) <= MAX_SECONDS:
            raise ValueError(f'seconds must be in (0, {MAX_SECONDS:g}]')
    return targets


def _drive_problem(vpp, freq_hz, biases):
    for name, key, values in (('drive.vpp', 'vpp', [vpp]), ('drive.freq_hz', 'freq_hz', [freq_hz]),
                              ('bias_grid_v', 'bias_v', biases)):
        low, high = COMMAND_RANGE[key]
        if not all(low <= v <= high for v in values):
            return f'{name} must be within the model range [{low:g}, {high:g}]'
    return None


# The key of the payload entry in a residual report (substrate entries are keyed by substrate name).
PAYLOADS = 'payloads'
FREQUENCY_PEAK = 'frequency_peak'
STEP_CHECK = 'step_check'
PERTURBATION_CHECK = 'perturbation_check'
FREQUENCY_BAND = 'frequency_band'
SINE_CHECK = 'square_faster_than_sine'


class Objective:
    """Vectorized cost of candidate parameter sets against a targets dict."""

    def __init__(self, robot, targets, executor=None, jobs=1, substrates=None):
        """substrates: {name: SubstrateParams} to start from (default: the presets of the targets' names)."""
        self.robot = robot
        self.targets = targets
        self.executor, self.jobs = executor, jobs
        names = list(targets.get('substrates') or {})
        if 'payloads' in targets and targets['payload_substrate'] not in names:
            names.append(targets['payload_substrate'])
        self.substrates = {name: (substrates or {}).get(name) or load_substrate(name) for name in names}
        self.turn_substrates = list(targets.get('substrates') or {})
        # Payload points: the measured ones and those only the trend is checked at, in increasing mass.
        measured = [float(p['payload_mass_kg']) for p in targets.get('payloads') or []]
        self.payload_masses = sorted(set(measured) | {float(m) for m in targets.get('monotone_payloads_kg') or []})
        self.measured_payloads = {float(p['payload_mass_kg']): float(p['speed_bl_s'])
                                  for p in targets.get('payloads') or []}
        peak = targets.get(FREQUENCY_PEAK)
        # (payload mass, [1.0, ratios...]): the resonance itself first, then the frequencies that must be slower.
        self.peak = (float(peak['payload_mass_kg']), [1.0] + [float(r) for r in peak['ratios']]) if peak else None
        perturbation = targets.get(PERTURBATION_CHECK)
        # The relative changes of the drive force the payload points are run again with.
        self.perturbations = ([k * float(perturbation['relative']) for k in range(1, int(perturbation['copies']) + 1)]
                              if perturbation else [])
        self.band = [float(f) for f in (targets.get(FREQUENCY_BAND) or {}).get('freqs_hz') or []]
        # Fitted values: ('robot', field) or (substrate name, field), in the order of x.
        self.names = [('robot', field) for field in targets['parameters']]
        bounds = [targets['parameters'][field] for field in targets['parameters']]
        for substrate, fields in (targets.get('substrate_parameters') or {}).items():
            if substrate not in self.substrates:
                raise ValueError(f'substrate_parameters: {substrate!r} is not among the targets')
            self.names += [(substrate, field) for field in fields]
            bounds += [fields[field] for field in fields]
        self.bounds = [tuple(float(b) for b in pair) for pair in bounds]
        self.biases = np.asarray(targets.get('bias_grid_v') or [], dtype=float)
        self.seconds = float(targets.get('seconds', 1.5))

    def start(self):
        """The starting presets' values, clipped into the bounds: the population's first member."""
        values = [getattr(self.robot if owner == 'robot' else self.substrates[owner], field)
                  for owner, field in self.names]
        return np.clip(values, [b[0] for b in self.bounds], [b[1] for b in self.bounds])

    def presets_for(self, values):
        """(RobotParams, {substrate name: SubstrateParams}) with the candidate values put in."""
        robot_fields = {field: float(v) for (owner, field), v in zip(self.names, values) if owner == 'robot'}
        robot = dataclasses.replace(self.robot, **robot_fields)
        substrates = {}
        for name, preset in self.substrates.items():
            fields = {field: float(v) for (owner, field), v in zip(self.names, values) if owner == name}
            if 'static_friction' in fields and 'dynamic_friction' not in fields:
                fields['dynamic_friction'] = (fields['static_friction'] * preset.dynamic_friction
                                              / preset.static_friction)
            substrates[name] = dataclasses.replace(preset, **fields)
        return robot, substrates

    def simulate(self, candidates):
        """candidates (S, n_params) -> per candidate {substrate: gait dicts over the bias grid, PAYLOADS: gait
        dicts over the payload masses (with the candidate robot carrying each)}."""
        drive = self.targets['drive']
        rows, biases, frequencies, perturbed_rows, band_rows = [], [], [], [], []
        for values in candidates:
            robot, substrates = self.presets_for(values)
            payload_ground = substrates.get(self.targets.get('payload_substrate'))
            for name in self.turn_substrates:
                for bias in self.biases:
                    rows.append(params_row(robot, substrates[name]))
                    biases.append(bias)
            for mass in self.payload_masses:
                loaded = dataclasses.replace(robot, payload_mass_kg=mass)
                rows.append(params_row(loaded, payload_ground))
                biases.append(0.0)
                perturbed_rows += [params_row(with_drive_changed(loaded, change), payload_ground)
                                   for change in self.perturbations]
                if mass in self.measured_payloads:
                    band_rows += [params_row(loaded, payload_ground)] * len(self.band)
            frequencies += [drive['freq_hz']] * (len(rows) - len(frequencies))
            if self.peak:
                loaded = dataclasses.replace(robot, payload_mass_kg=self.peak[0])
                for ratio in self.peak[1]:
                    rows.append(params_row(loaded, payload_ground))
                    biases.append(0.0)
                    frequencies.append(ratio * loaded.loaded_resonance_hz)
        square = drive.get('waveform', 'square') == 'square'
        gaits = self._run(rows, frequencies, biases, square, DEFAULT_DT)
        peak_rows = len(self.peak[1]) if self.peak else 0
        per_candidate = len(self.turn_substrates) * len(self.biases) + len(self.payload_masses) + peak_rows
        turns = len(self.turn_substrates) * len(self.biases)
        candidates_run = len(rows) // per_candidate
        fine_gaits, sine_gaits = [], []
        if STEP_CHECK in self.targets and self.payload_masses:
            picked = [c * per_candidate + turns + i for c in range(candidates_run)
                      for i in range(len(self.payload_masses))]
            fine_gaits = self._run([rows[i] for i in picked], [frequencies[i] for i in picked],
                                   [biases[i] for i in picked], square, float(self.targets[STEP_CHECK]['dt_s']))
        perturbed_gaits = self._run(perturbed_rows, [drive['freq_hz']] * len(perturbed_rows),
                                    [0.0] * len(perturbed_rows), square, DEFAULT_DT) if perturbed_rows else []
        band_gaits = self._run(band_rows, self.band * (len(band_rows) // len(self.band)), [0.0] * len(band_rows),
                               square, DEFAULT_DT) if band_rows else []
        sine_biases = [float(b) for b in (self.targets.get(SINE_CHECK) or {}).get('biases_v') or []]
        columns = [list(self.biases).index(b) for b in sine_biases]
        if columns:
            picked = [c * per_candidate + s * len(self.biases) + j for c in range(candidates_run)
                      for s in range(len(self.turn_substrates)) for j in columns]
            sine_gaits = self._run([rows[i] for i in picked], [frequencies[i] for i in picked],
                                   [biases[i] for i in picked], False, DEFAULT_DT)
        results = []
        for c in range(len(candidates)):
            block = gaits[c * per_candidate:(c + 1) * per_candidate]
            result = {name: block[i * len(self.biases):(i + 1) * len(self.biases)]
                      for i, name in enumerate(self.turn_substrates)}
            if self.payload_masses:
                result[PAYLOADS] = block[turns:turns + len(self.payload_masses)]
            if self.peak:
                result[FREQUENCY_PEAK] = block[per_candidate - peak_rows:]
            if fine_gaits:
                result[STEP_CHECK] = fine_gaits[c * len(self.payload_masses):(c + 1) * len(self.payload_masses)]
            if perturbed_gaits:
                result[PERTURBATION_CHECK] = _per_point(perturbed_gaits, c, len(self.payload_masses),
                                                        len(self.perturbations))
            if band_gaits:
                result[FREQUENCY_BAND] = _per_point(band_gaits, c, len(self.measured_payloads), len(self.band))
            if sine_gaits:
                per = len(columns) * len(self.turn_substrates)
                mine = sine_gaits[c * per:(c + 1) * per]
                result[SINE_CHECK] = {name: mine[s * len(columns):(s + 1) * len(columns)]
                                      for s, name in enumerate(self.turn_substrates)}
            results.append(result)
        return results

    def _run(self, rows, frequencies, biases, square, dt):
        """The gaits of parameter rows at their drive frequencies and biases (square: bool, step dt), in order.
        Rows are dealt round-robin to the jobs (neighbouring rows cost alike), then put back in order."""
        rows = np.array(rows)
        runs = [(rows[j::self.jobs], self.robot.body_length_m, self.targets['drive']['vpp'], frequencies[j::self.jobs],
                 biases[j::self.jobs], square, self.seconds, None, dt)
                for j in range(self.jobs) if len(rows[j::self.jobs])]
        chunk_gaits = list((self.executor.map if self.executor else map)(_measure, runs))
        return [chunk_gaits[i % len(runs)][i // len(runs)] for i in range(len(rows))]

    def payload_residuals(self, gaits, robot) -> dict:
        """The payload entry of a report: per payload its speed (BL/s), direction, loaded resonance and, where
        measured, the log ratio; the trend's violations; the highest hop and widest stroke; the resonance range."""
        points = []
        for mass, gait in zip(self.payload_masses, gaits):
            loaded = dataclasses.replace(robot, payload_mass_kg=mass).loaded_resonance_hz
            point = {'payload_mass_kg': mass, 'speed_bl_s': gait['speed_bl_s'], 'direction': gait['direction'],
                     'loaded_resonance_hz': loaded}
            if mass in self.measured_payloads:
                point['measured_bl_s'] = self.measured_payloads[mass]
                point['speed_error'] = gait['speed_bl_s'] / self.measured_payloads[mass] - 1.0
            points.append(point)
        resonances = [p['loaded_resonance_hz'] for p in points]
        return {'points': points, 'wrong_turns': sum(p['direction'] != 'straight' for p in points),
                'hop_height_mm': max(g['hop_height_mm'] for g in gaits),
                'arch_stroke_mm': max(g['arch_stroke_mm'] for g in gaits),
                'speed_rises': _rises([g['speed_bl_s'] for g in gaits]),
                'resonance_hz': [min(resonances), max(resonances)]}

    def sine_residuals(self, by_substrate, sine_gaits) -> dict:
        """Per substrate, square/sine speed ratios at square_faster_than_sine's biases, and which of them the
        cost checks: bias 0 and the square drive's best-a_r bias (when it is among them)."""
        entry = {}
        for name, sines in sine_gaits.items():
            squares = {g['bias_v']: g for g in by_substrate[name]}
            turning = [g for g in by_substrate[name] if g['direction'] == _wanted_direction(g['bias_v']) != 'straight']
            best = max(turning, key=lambda g: g['rel_centripetal_bl_s2'])['bias_v'] if turning else None
            entry[name] = {'bias_v': [g['bias_v'] for g in sines],
                           'ratio': [_ratio(squares[g['bias_v']]['speed_mm_s'], g['speed_mm_s']) for g in sines],
                           'checked': [g['bias_v'] in (0.0, best) for g in sines]}
        return entry

    def residuals(self, by_substrate, robot=None) -> dict:
        """Per substrate: the best-a_r gait and log ratios of speed and radius, the wrong-turn count, the
        highest hop and widest arch stroke over the bias grid, and the trend violations (log ratios by which
        speed or radius grows from one |bias| of the grid to the next larger one); under PAYLOADS the payload
        entry (payload_residuals) of `robot` (default: the starting robot)."""
        report = {}
        trends = self.targets.get('trends') or {}
        for name, gaits in by_substrate.items():
            if name == PAYLOADS:
                report[name] = self.payload_residuals(gaits, robot or self.robot)
                continue
            if name == SINE_CHECK:
                report[name] = self.sine_residuals(by_substrate, gaits)
                continue
            if name == STEP_CHECK:
                shipped = by_substrate[PAYLOADS]
                report[name] = {'dt_s': float(self.targets[STEP_CHECK]['dt_s']),
                                'fine_speed_bl_s': [g['speed_bl_s'] for g in gaits],
                                'step_error': [_ratio(s['speed_bl_s'], g['speed_bl_s']) - 1.0
                                               for s, g in zip(shipped, gaits)]}
                continue
            if name == PERTURBATION_CHECK:
                shipped = by_substrate[PAYLOADS]
                report[name] = {'relative': self.perturbations,
                                'perturbed_speed_bl_s': [[g['speed_bl_s'] for g in copies] for copies in gaits],
                                'perturbation_error': [[_ratio(g['speed_bl_s'], s['speed_bl_s']) - 1.0 for g in copies]
                                                       for s, copies in zip(shipped, gaits)]}
                continue
            if name == FREQUENCY_BAND:
                at_drive = [g for m, g in zip(self.payload_masses, by_substrate[PAYLOADS])
                            if m in self.measured_payloads]
                report[name] = {'freqs_hz': self.band, 'factor': float(self.targets[FREQUENCY_BAND]['factor']),
                                'speed_ratio': [[_ratio(g['speed_bl_s'], drive['speed_bl_s']) for g in gaits_here]
                                                for drive, gaits_here in zip(at_drive, gaits)]}
                continue
            if name == FREQUENCY_PEAK:
                at_resonance = max(gaits[0]['speed_mm_s'], 1e-9)
                report[name] = {'ratios': self.peak[1], 'speed_mm_s': [g['speed_mm_s'] for g in gaits],
                                'above_resonance': sum(math.log(g['speed_mm_s'] / at_resonance) ** 2
                                                       for g in gaits[1:] if g['speed_mm_s'] > at_resonance)}
                continue
            wanted = [_wanted_direction(g['bias_v']) for g in gaits]
            right = [g for g, w in zip(gaits, wanted) if g['direction'] == w and w != 'straight']
            measured = self.targets['substrates'][name]
            entry = {'wrong_turns': sum(g['direction'] != w for g, w in zip(gaits, wanted)), 'best_at_edge': False,
                     'hop_height_mm': max(g['hop_height_mm'] for g in gaits),
                     'arch_stroke_mm': max(g['arch_stroke_mm'] for g in gaits),
                     'speed_rises': 0.0, 'radius_rises': 0.0}
            by_magnitude = sorted(gaits, key=lambda g: abs(g['bias_v']))
            if trends.get('speed_falls_with_bias'):
                entry['speed_rises'] = _rises([g['speed_mm_s'] for g in by_magnitude])
            if trends.get('radius_falls_with_bias'):
                entry['radius_rises'] = _rises([g['turn_radius_mm'] or math.inf for g in by_magnitude])
            if right:
                best = max(right, key=lambda g: g['rel_centripetal_bl_s2'])
                entry.update(bias_v=best['bias_v'], speed_mm_s=best['speed_mm_s'],
                             turn_radius_mm=best['turn_radius_mm'],
                             rel_centripetal_bl_s2=best['rel_centripetal_bl_s2'],
                             speed_error=best['speed_mm_s'] / measured['speed_mm_s'] - 1.0,
                             radius_error=best['turn_radius_mm'] / measured['turn_radius_mm'] - 1.0,
                             best_at_edge=bool(abs(best['bias_v']) == np.abs(self.biases).max()))
            report[name] = entry
        return report

    def cost_of(self, report) -> float:
        limits = self.targets.get('limits') or {}
        cost = 0.0
        for name, entry in report.items():
            if name == PAYLOADS:
                cost += self.payload_cost(entry, limits)
                continue
            if name == FREQUENCY_PEAK:
                cost += TREND_COST * entry['above_resonance']
                continue
            if name == SINE_CHECK:
                cost += TREND_COST * sum(math.log(ratio) ** 2 for ground in entry.values()
                                         for ratio, checked in zip(ground['ratio'], ground['checked'])
                                         if checked and ratio < 1.0)
                continue
            if name == STEP_CHECK:
                cost += LIMIT_COST * sum(math.log1p(e) ** 2 for e in entry['step_error'])
                continue
            if name == FREQUENCY_BAND:
                allowed = math.log(entry['factor'])
                cost += LIMIT_COST * sum(max(abs(math.log(r)) - allowed, 0.0) ** 2
                                         for ratios in entry['speed_ratio'] for r in ratios)
                continue
            if name == PERTURBATION_CHECK:
                cost += LIMIT_COST * sum(math.log1p(e) ** 2 for errors in entry['perturbation_error'] for e in errors)
                continue
            cost += WRONG_TURN_COST * entry['wrong_turns']
            if entry['best_at_edge'] and self.targets.get('best_bias_interior', False):
                cost += INTERIOR_BEST_COST
            if 'speed_error' in entry:
                cost += math.log1p(entry['speed_error']) ** 2 + math.log1p(entry['radius_error']) ** 2
            else:
                cost += 2 * WRONG_TURN_COST * len(self.biases)
            for key in ('hop_height_mm', 'arch_stroke_mm'):
                if key in limits and entry[key] > limits[key]:
                    cost += LIMIT_COST * math.log(entry[key] / limits[key]) ** 2
            cost += TREND_COST * (entry['speed_rises'] + entry['radius_rises'])
        return cost

    def payload_cost(self, entry, limits) -> float:
        cost = WRONG_TURN_COST * entry['wrong_turns'] + TREND_COST * entry['speed_rises']
        for point in entry['points']:
            if 'speed_error' in point:
                # A stuck robot (speed 0) counts as a factor-e^2 miss rather than an infinite one.
                cost += max(math.log1p(point['speed_error']), -2.0) ** 2
        for key in ('hop_height_mm', 'arch_stroke_mm'):
            if key in limits and entry[key] > limits[key]:
                cost += LIMIT_COST * math.log(entry[key] / limits[key]) ** 2
        low, high = self.targets.get('resonance_range_hz') or (0.0, math.inf)
        lowest, highest = entry['resonance_hz']
        if lowest < low:
            cost += LIMIT_COST * math.log(lowest / low) ** 2
        if highest > high:
            cost += LIMIT_COST * math.log(highest / high) ** 2
        return cost

    def __call__(self, x):
        """differential_evolution's vectorized call: x (n_params, S) -> costs (S,)."""
        candidates = np.atleast_2d(np.asarray(x).T)
        return np.array([self.cost_of(self.residuals(r, self.presets_for(values)[0]))
                         for r, values in zip(self.simulate(candidates), candidates)])


def fit(robot, targets, seed=1, popsize=8, maxiter=20, jobs=1, local=0):
    """Returns (fitted RobotParams, {substrate: SubstrateParams}, residual report, cost, {name: value}).

    jobs > 1 splits each generation's simulations over that many processes (the result does not change).
    local > 0 refines each search's result with up to that many cost evaluations of a bounded Nelder-Mead
    simplex (deterministic): far cheaper per step than a generation once the search is near a minimum.
    """
    def progress(intermediate_result):  # scipy passes an OptimizeResult to a callback of this parameter name
        print(f'fit_model: generation cost {intermediate_result.fun:.4f} at '
              f'{np.array2string(intermediate_result.x, precision=4)}', file=sys.stderr, flush=True)

    def search(objective):
        best = differential_evolution(objective, objective.bounds, seed=seed, popsize=popsize, maxiter=maxiter,
                                      vectorized=True, updating='deferred', polish=False, tol=0.0,
                                      x0=objective.start(), callback=progress)
        if local <= 0:
            return best.x
        refined = minimize(lambda x: objective(np.asarray(x)[:, None])[0], best.x, method='Nelder-Mead',
                           bounds=objective.bounds, callback=progress,
                           options={'maxfev': local, 'adaptive': True, 'xatol': 1e-9, 'fatol': 1e-5})
        return refined.x if refined.fun < best.fun else best.x

    with ProcessPoolExecutor(jobs) if jobs > 1 else contextlib.nullcontext() as executor:
        joint = Objective(robot, targets, executor, jobs)
        fitted_robot, fitted_substrates = joint.presets_for(search(joint))
        # A ground's own fields change only that ground's gaits: refine each ground's fields alone, the robot
        # held at the joint result. Each small search starts from the joint values, so it can only improve.
        for name, fields in (targets.get('substrate_parameters') or {}).items():
            print(f'fit_model: refining {name} alone', file=sys.stderr, flush=True)
            only_turns = {key: value for key, value in targets.items()
                          if key not in ('payloads', 'monotone_payloads_kg', FREQUENCY_PEAK, STEP_CHECK,
                                       PERTURBATION_CHECK, FREQUENCY_BAND)}
            alone = Objective(fitted_robot, dict(only_turns, substrates={name: targets['substrates'][name]},
                                                 parameters={}, substrate_parameters={name: fields}),
                              executor, jobs, {name: fitted_substrates[name]})
            fitted_substrates[name] = alone.presets_for(search(alone))[1][name]
        final = Objective(fitted_robot, dict(targets, parameters={}, substrate_parameters={}), executor, jobs,
                          fitted_substrates)
        report = final.residuals(final.simulate([[]])[0], fitted_robot)
    values = {f'{owner}.{field}': float(getattr(fitted_robot if owner == 'robot' else fitted_substrates[owner],
                                                field))
              for owner, field in joint.names}
    return fitted_robot, fitted_substrates, report, final.cost_of(report), values


def _describe(name, entry) -> str:
    """One report entry as the preset header's residual line."""
    if name == FREQUENCY_PEAK:
        at_resonance = entry['speed_mm_s'][0]
        return 'speed at ' + ', '.join(f'{r:g}' for r in entry['ratios'][1:]) + ' x resonance / at it: ' + ', '.join(
            f'{v / at_resonance:.2f}' for v in entry['speed_mm_s'][1:])
    if name == SINE_CHECK:
        return 'square/sine speed ' + ', '.join(
            f'{ground} {bias:g} V {ratio:.3f}' for ground, e in entry.items()
            for bias, ratio, checked in zip(e['bias_v'], e['ratio'], e['checked']) if checked)
    if name == STEP_CHECK:
        return f'speed at {entry["dt_s"]:g} s against the shipped step: ' + ', '.join(
            f'{e:+.3f}' for e in entry['step_error'])
    if name == FREQUENCY_BAND:
        return ('speed at ' + ', '.join(f'{f:g}' for f in entry['freqs_hz']) + ' Hz / at the drive frequency: '
                + '; '.join(', '.join(f'{r:.2f}' for r in ratios) for ratios in entry['speed_ratio']))
    if name == PERTURBATION_CHECK:
        largest = [max(errors, key=abs) for errors in entry['perturbation_error']]
        return (f'speed with the drive changed by {entry["relative"][0]:g} (x1..{len(entry["relative"])}), '
                'largest change per payload: ' + ', '.join(f'{e:+.3f}' for e in largest))
    if name == PAYLOADS:
        return ', '.join(f'{p["payload_mass_kg"] * 1e3:g} g speed {p["speed_error"]:+.3f}'
                         for p in entry['points'] if 'speed_error' in p)
    return (f'{name} speed {entry.get("speed_error", float("nan")):+.3f} radius '
            f'{entry.get("radius_error", float("nan")):+.3f}')


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog='fit_model', description=__doc__.split('\n')[0])
    parser.add_argument('--targets', required=True, help='targets YAML (see config/targets/table_s4.yaml)')
    parser.add_argument('--robot', default='tethered', help='robot preset to start from (name or path)')
    parser.add_argument('--output-dir', help='folder for robots/ and substrates/ presets (default: config)')
    parser.add_argument('--seed', type=int, default=1)
    parser.add_argument('--popsize', type=int, default=8, help='differential evolution population multiplier')
    parser.add_argument('--maxiter', type=int, default=20, help='differential evolution generations')
    parser.add_argument('--jobs', type=int, default=1, help='processes that share the simulations')
    parser.add_argument('--local', type=int, default=0,
                        help='cost evaluations of a Nelder-Mead refinement after each search (0: none)')
    args = parser.parse_args(argv)
    for option, value in (('--popsize', args.popsize), ('--maxiter', args.maxiter), ('--jobs', args.jobs)):
        if not 1 <= value <= 1000:
            parser.error(f'{option} {value} must be 1..1000')
    if not 0 <= args.local <= 100000:
        parser.error(f'--local {args.local} must be 0..100000')
    try:
        targets = load_targets(args.targets)
        robot = load_robot(args.robot)
    except (OSError, ValueError) as error:
        print(f'fit_model: {error}', file=sys.stderr)
        return 2
    robot_preset, substrate_presets, report, cost, values = fit(robot, targets, args.seed, args.popsize,
                                                               args.maxiter, args.jobs, args.local)
    output_dir = Path(args.output_dir) if args.output_dir else config_path()
    header = (f'Fitted by fit_model to {args.targets} (seed {args.seed}, popsize {args.popsize}, maxiter '
              f'{args.maxiter}, local {args.local}); cost {cost:.4f}. Fitted: {", ".join(values)}.\n'
              'Residuals (model/measured - 1): ' + '; '.join(_describe(name, e) for name, e in report.items()))
    written = [write_preset(robot_preset, output_dir / 'robots' / f'{Path(args.robot).stem}_fitted.yaml',
                            header + f'\nOther fields as robot preset {args.robot}.')]
    for name in targets.get('substrate_parameters') or {}:
        written.append(write_preset(substrate_presets[name], output_dir / 'substrates' / f'{name}_fitted.yaml',
                                    header + f'\nOther fields as substrate preset {name}.'))
    print(json.dumps({'written': [str(p) for p in written], 'cost': cost, 'fitted': values,
                      'residuals': report}, indent=2))
    return 0


if __name__ == '__main__':
    sys.exit(main())
