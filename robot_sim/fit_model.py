"""fit_model: fit a robot preset's unknown parameters to measured speeds and turning radii.

    fit_model --targets config/targets/table_s4.yaml --robot tethered [--output-dir DIR] [--seed 1]
              [--popsize 8] [--maxiter 20]

For each candidate parameter set, every substrate of the targets file is simulated at every bias of its bias
grid (all in one integrator call per generation); the bias with the best relative centripetal acceleration
(Eq. 25) is the one compared with the measured speed and turning radius, as in Table S4. The cost is the sum of
squared log ratios (model/measured) of speed and radius, plus one unit per turn in the wrong direction or none
at all, plus INTERIOR_BEST_COST when `best_bias_interior` is set and the best bias is the grid's largest |bias|
(the paper's a_r peaks at a moderate bias). The search is scipy's differential evolution: bounded by the
targets file, seeded, deterministic, started from the given presets. The targets file names the robot fields to fit (`parameters`) and,
optionally, substrate fields per substrate (`substrate_parameters`; fitting static_friction alone keeps the
preset's dynamic/static ratio). It writes <output-dir>/robots/<robot>_fitted.yaml and, for fitted substrates,
<output-dir>/substrates/<name>_fitted.yaml (default output-dir: the config folder), and prints the residuals
as JSON.
"""
import argparse
import dataclasses
import json
import math
import sys
from pathlib import Path

import numpy as np
import yaml
from scipy.optimize import differential_evolution

from footpad_robot.paths import config_path
from robot_sim.dynamics import params_row
from robot_sim.gait import measure_params
from robot_sim.presets import load_robot, load_substrate, write_preset

WRONG_TURN_COST = 1.0  # a point that does not turn the way its bias asks counts like a factor-e miss
INTERIOR_BEST_COST = 0.5  # best a_r at the grid's edge: the peak is not where the paper has it


def load_targets(path) -> dict:
    with open(path) as stream:
        targets = yaml.safe_load(stream)
    for key in ('drive', 'bias_grid_v', 'substrates', 'parameters'):
        if key not in targets:
            raise ValueError(f'{path}: missing {key!r}')
    return targets


class Objective:
    """Vectorized cost of candidate parameter sets against a targets dict."""

    def __init__(self, robot, targets):
        self.robot = robot
        self.targets = targets
        self.substrates = {name: load_substrate(name) for name in targets['substrates']}
        # Fitted values: ('robot', field) or (substrate name, field), in the order of x.
        self.names = [('robot', field) for field in targets['parameters']]
        bounds = [targets['parameters'][field] for field in targets['parameters']]
        for substrate, fields in (targets.get('substrate_parameters') or {}).items():
            if substrate not in self.substrates:
                raise ValueError(f'substrate_parameters: {substrate!r} is not among the targets')
            self.names += [(substrate, field) for field in fields]
            bounds += [fields[field] for field in fields]
        self.bounds = [tuple(float(b) for b in pair) for pair in bounds]
        self.biases = np.asarray(targets['bias_grid_v'], dtype=float)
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
        """candidates (S, n_params) -> per candidate {substrate: list of gait dicts over the bias grid}."""
        drive = self.targets['drive']
        rows, biases = [], []
        for values in candidates:
            robot, substrates = self.presets_for(values)
            for substrate in substrates.values():
                for bias in self.biases:
                    rows.append(params_row(robot, substrate))
                    biases.append(bias)
        gaits = measure_params(np.array(rows), self.robot.body_length_m, drive['vpp'], drive['freq_hz'],
                               biases, drive.get('waveform', 'square') == 'square', self.seconds)
        per_candidate = len(self.substrates) * len(self.biases)
        results = []
        for c in range(len(candidates)):
            block = gaits[c * per_candidate:(c + 1) * per_candidate]
            results.append({name: block[i * len(self.biases):(i + 1) * len(self.biases)]
                            for i, name in enumerate(self.substrates)})
        return results

    def residuals(self, by_substrate) -> dict:
        """Per substrate: the best-a_r gait and log ratios of speed and radius, and the wrong-turn count."""
        report = {}
        for name, gaits in by_substrate.items():
            wanted = [('ccw' if g['bias_v'] < 0 else 'cw') for g in gaits]
            right = [g for g, w in zip(gaits, wanted) if g['direction'] == w]
            measured = self.targets['substrates'][name]
            entry = {'wrong_turns': len(gaits) - len(right), 'best_at_edge': False}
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
        cost = 0.0
        for entry in report.values():
            cost += WRONG_TURN_COST * entry['wrong_turns']
            if entry['best_at_edge'] and self.targets.get('best_bias_interior', False):
                cost += INTERIOR_BEST_COST
            if 'speed_error' in entry:
                cost += math.log1p(entry['speed_error']) ** 2 + math.log1p(entry['radius_error']) ** 2
            else:
                cost += 2 * WRONG_TURN_COST * len(self.biases)
        return cost

    def __call__(self, x):
        """differential_evolution's vectorized call: x (n_params, S) -> costs (S,)."""
        candidates = np.atleast_2d(np.asarray(x).T)
        return np.array([self.cost_of(self.residuals(r)) for r in self.simulate(candidates)])


def fit(robot, targets, seed=1, popsize=8, maxiter=20):
    """Returns (fitted RobotParams, {substrate: SubstrateParams}, residual report, cost, {name: value})."""
    objective = Objective(robot, targets)
    result = differential_evolution(objective, objective.bounds, seed=seed, popsize=popsize, maxiter=maxiter,
                                    vectorized=True, updating='deferred', polish=False, tol=0.0,
                                    x0=objective.start())
    fitted_robot, fitted_substrates = objective.presets_for(result.x)
    report = objective.residuals(objective.simulate([result.x])[0])
    values = {f'{owner}.{field}': float(v) for (owner, field), v in zip(objective.names, result.x)}
    return fitted_robot, fitted_substrates, report, objective.cost_of(report), values


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog='fit_model', description=__doc__.split('\n')[0])
    parser.add_argument('--targets', required=True, help='targets YAML (see config/targets/table_s4.yaml)')
    parser.add_argument('--robot', default='tethered', help='robot preset to start from (name or path)')
    parser.add_argument('--output-dir', help='folder for robots/ and substrates/ presets (default: config)')
    parser.add_argument('--seed', type=int, default=1)
    parser.add_argument('--popsize', type=int, default=8, help='differential evolution population multiplier')
    parser.add_argument('--maxiter', type=int, default=20, help='differential evolution generations')
    args = parser.parse_args(argv)
    try:
        targets = load_targets(args.targets)
        robot = load_robot(args.robot)
    except (OSError, ValueError) as error:
        print(f'fit_model: {error}', file=sys.stderr)
        return 2
    robot_preset, substrate_presets, report, cost, values = fit(robot, targets, args.seed, args.popsize,
                                                               args.maxiter)
    output_dir = Path(args.output_dir) if args.output_dir else config_path()
    header = (f'Fitted by fit_model to {args.targets} (seed {args.seed}, popsize {args.popsize}, maxiter '
              f'{args.maxiter}); cost {cost:.4f}. Fitted: {", ".join(values)}.\n'
              'Residuals (model/measured - 1): ' + '; '.join(
                  f'{name} speed {e.get("speed_error", float("nan")):+.3f} radius '
                  f'{e.get("radius_error", float("nan")):+.3f}' for name, e in report.items()))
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
