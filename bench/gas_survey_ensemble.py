"""The leak survey's error over an ensemble of turbulent worlds: the fixed grid against the adaptive survey.

    nice -n 10 python bench/gas_survey_ensemble.py [--worlds 24] [--dwells 5 15 30 60] [--jobs 2]
        [--route bench/data/gas_survey_route.csv] [--json FILE]

Each world is config/worlds/gas_leak_filaments.yaml with its leak moved along the pipe (stratified over
x = 0.03..0.17 m on the side facing the spots), its fan speed (0.01, 0.02, 0.04 m/s) and its turbulence
(meander and centre diffusivity x0.6, x1, x1.4) varied, and its own seed. ROS is not in the loop; everything
else is the survey's own code (robot_control.survey_replay): the simulated MiCS-5524 at 10 Hz, the settled
reading of each dwell, the strategies and estimators of gas_survey, with the estimators' model world
config/worlds/gas_leak.yaml (they know the fan's direction and the nominal 0.02 m/s, not the world's).

- grid: the 9 spots of config/routes/gas_leak_grid.yaml, the robot's legs replayed from a survey recorded
  over DDS (--route: gas_survey's route.csv of `scripts/gas_survey_sim.sh`), the leak by least squares
  (robot_control.leak_estimator, what gas_survey reports). `grid+STE` is the same readings given to the
  adaptive survey's Bayesian estimator instead, to tell the estimator's share from the route's.
- adaptive: gas_survey's strategy `adaptive` with the same dwell, a time budget equal to the grid's survey
  time at that dwell, its stop rule, and straight legs at the recorded legs' pace and arrival offsets.

Prints one line per world and dwell, then the table (median and 90th percentile of the leak-position error,
survey time), then for the adaptive survey the time at which its median error first reaches the grid's
60 s-dwell median, and the load average. The last line is a JSON object with the table.
"""
import argparse
import json
import math
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import yaml

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..')
sys.path.insert(0, ROOT)

from robot_control.source_term import NoiseModel  # noqa: E402
from robot_control.survey_replay import RecordedLegs, SensorInTheWorld, StraightLegs, replay_survey  # noqa: E402
from robot_control.survey_strategy import AdaptiveOptions, SurveyModel, make_strategy  # noqa: E402
from robot_driver.gas.sensor_model import load_sensor_config  # noqa: E402
from robot_sim.gas_world import load_world_doc, world_from_dict  # noqa: E402
from robot_sim.plume import world_from_dict as closed_form_from_dict  # noqa: E402

CONFIG = os.path.join(ROOT, 'config')
FAN_SPEEDS_M_S = (0.01, 0.02, 0.04)
TURBULENCE = (0.6, 1.0, 1.4)
LEAK_X_M = (0.03, 0.17)
GAS, RATE_HZ, CALIBRATION_S = 'ethanol', 10.0, 10.0


def load_yaml(*parts):
    with open(os.path.join(CONFIG, *parts)) as handle:
        return yaml.safe_load(handle)


def ensemble(count: int, seed: int):
    """count world files: leak x stratified along the pipe, fan and turbulence in a Latin arrangement."""
    base = load_world_doc(os.path.join(CONFIG, 'worlds', 'gas_leak_filaments.yaml'))
    rng = np.random.default_rng(seed)
    strata = np.linspace(*LEAK_X_M, count + 1)
    order = rng.permutation(count)
    worlds = []
    for i in range(count):
        doc = yaml.safe_load(yaml.safe_dump(base))
        x = float(rng.uniform(strata[order[i]], strata[order[i] + 1]))
        doc['sources'][0]['position_m'][0] = x
        fan = FAN_SPEEDS_M_S[i % 3]
        turbulence = TURBULENCE[(i // 3 + i) % 3]
        doc['wind']['mean_velocity_m_per_s'] = [fan, 0.0]
        doc['wind']['meander']['direction_std_deg'] *= turbulence
        doc['wind']['meander']['speed_std_fraction'] *= turbulence
        doc['filaments']['centre_diffusivity_m2_per_s'] *= turbulence
        doc['seed'] = seed * 1000 + i
        worlds.append(doc)
    return worlds


def survey_defaults():
    return load_yaml('gas_survey.yaml')['/**/gas_survey']['ros__parameters']


def adaptive_options(p, travel, budget_s, seed):
    return AdaptiveOptions(candidate_spacing_m=p['adaptive_spacing_m'], stop_std_m=p['adaptive_stop_std_m'],
                           max_spots=1000, max_survey_s=budget_s, travel=travel, prior=p['adaptive_prior'],
                           noise=NoiseModel(p['model_error_log10'], p['intermittency_cv'],
                                            p['intermittency_correlation_s']), seed=seed)


def error_m(estimate, true_xy):
    return math.hypot(estimate.position_m[0] - true_xy[0], estimate.position_m[1] - true_xy[1])


def run_world(task):
    """Every strategy and dwell on one world; returns a list of result dicts."""
    index, doc, dwells, route_path, prior, overrides = task
    p = survey_defaults()
    p['adaptive_prior'] = prior or p['adaptive_prior']
    p.update(overrides)
    route = load_yaml('routes', 'gas_leak_grid.yaml')
    spots = np.array(route['spots'], float)
    model_doc = load_yaml('worlds', route['world'] + '.yaml')
    sensor_config = load_sensor_config(os.path.join(CONFIG, 'gas', p['sensor_config'] + '.yaml'))
    model = SurveyModel(closed_form_from_dict(model_doc), p['source_height_m'], p['sensor_height_m'],
                        float(sensor_config.law(GAS).a), p['fit_diffusivity'])
    recorded = RecordedLegs(route_path)
    travel, offsets = recorded.travel_model(p['adaptive_travel_speed_m_s']), recorded.arrival_offsets()
    true_xy = doc['sources'][0]['position_m'][:2]
    results = []

    def sensor(seed_offset):
        world = world_from_dict(doc)
        return SensorInTheWorld(world, sensor_config, GAS, p['sensor_height_m'], RATE_HZ, CALIBRATION_S,
                                seed=doc['seed'] + seed_offset)

    for dwell in dwells:
        started = time.perf_counter()
        grid = make_strategy('grid', spots, model, dwell)
        grid_run = replay_survey(sensor(0), grid, recorded, dwell, sensor_config.t90_s)
        xy = [s.reached_xy for s in grid_run.spots]
        values = [s.settled_ppm for s in grid_run.spots]
        grid_error = error_m(grid.estimate(xy, values), true_xy)
        bayes = make_strategy('adaptive', spots, model, dwell, adaptive_options(p, travel, math.inf, 0), model_doc.get('pipe'))
        for where, value in zip(xy, values):
            bayes.record(where, value, dwell)
        grid_bayes_error = error_m(bayes.estimate(xy, values), true_xy)

        adaptive = make_strategy('adaptive', spots, model, dwell,
                                 adaptive_options(p, travel, grid_run.duration_s, doc['seed']), model_doc.get('pipe'))
        prior_error = math.hypot(*(np.array(adaptive.estimator.summary().position_m) - true_xy))
        trajectory = []  # (survey time, error) after each spot
        adaptive_run = replay_survey(
            sensor(1), adaptive, StraightLegs(travel, offsets, seed=doc['seed']), dwell, sensor_config.t90_s,
            on_spot=lambda run: trajectory.append(
                (run.duration_s, error_m(adaptive.estimate(None, None), true_xy))))
        results.append(dict(world=index, dwell_s=dwell, leak_x_m=round(true_xy[0], 4),
                            fan_m_s=doc['wind']['mean_velocity_m_per_s'][0],
                            meander_deg=round(doc['wind']['meander']['direction_std_deg'], 1),
                            grid_error_m=grid_error, grid_bayes_error_m=grid_bayes_error, prior_error_m=prior_error,
                            grid_time_s=grid_run.duration_s, adaptive_error_m=trajectory[-1][1],
                            adaptive_time_s=adaptive_run.duration_s, adaptive_spots=len(adaptive_run.spots),
                            adaptive_stop=adaptive_run.stop_reason, adaptive_trajectory=trajectory,
                            wall_s=time.perf_counter() - started))
    return results


def time_staying_below(results, dwell, level_m):
    """Across the worlds' adaptive runs at this dwell: the survey time from which on the median error (each
    run's latest estimate at that time; a run that has stopped keeps its final one) stays <= level_m to the
    end of the budget. (The first time it dips below is no measure: after one spot the posterior mean often
    sits between two places the reading cannot tell apart, and moves off again.)"""
    runs = [r['adaptive_trajectory'] for r in results if r['dwell_s'] == dwell]
    times = sorted({t for run in runs for t, _ in run})
    medians = [np.median([next((e for tt, e in reversed(run) if tt <= t), math.inf) for run in runs]) for t in times]
    reached = None
    for t, median in zip(times, medians):
        if median > level_m:
            reached = None
        elif reached is None:
            reached = t
    return reached


def tabulate(results, dwells, quiet=False):
    """The error table per dwell and, for the adaptive survey, when its median error first reaches the grid's
    60 s-dwell median (least squares, and the grid's readings through the adaptive survey's estimator)."""
    table = []
    for dwell in dwells:
        rows = [r for r in results if r['dwell_s'] == dwell]
        stats = lambda key: [float(np.median([r[key] for r in rows])) * 1e3,
                             float(np.percentile([r[key] for r in rows], 90)) * 1e3]
        table.append(dict(dwell_s=dwell, worlds=len(rows), grid_mm=stats('grid_error_m'),
                          grid_ste_mm=stats('grid_bayes_error_m'), adaptive_mm=stats('adaptive_error_m'),
                          grid_time_s=float(np.median([r['grid_time_s'] for r in rows])),
                          adaptive_time_s=float(np.median([r['adaptive_time_s'] for r in rows])),
                          adaptive_spots=float(np.median([r['adaptive_spots'] for r in rows]))))
    reference = next((row for row in table if row['dwell_s'] == 60.0), table[-1])
    reach = {}
    lines = ['', 'leak-position error over the ensemble, median / 90th percentile [mm], and median survey time [s]',
             'dwell   grid (least squares)   grid + STE        adaptive (equal time budget)   grid time  adaptive time, spots']
    for row in table:
        lines.append(f"{row['dwell_s']:4.0f} s  {row['grid_mm'][0]:6.1f} / {row['grid_mm'][1]:5.1f}      "
                     f"{row['grid_ste_mm'][0]:6.1f} / {row['grid_ste_mm'][1]:5.1f}    {row['adaptive_mm'][0]:6.1f} / "
                     f"{row['adaptive_mm'][1]:5.1f}                  {row['grid_time_s']:6.0f}     "
                     f"{row['adaptive_time_s']:6.0f}, {row['adaptive_spots']:.0f}")
    if 'prior_error_m' in results[0]:
        lines.append(f"before any reading, the prior's mean is {np.median([r['prior_error_m'] for r in results]) * 1e3:.1f} mm "
                     'from the leak (median)')
    for name, key in (('grid (least squares)', 'grid_mm'), ('grid + STE', 'grid_ste_mm')):
        level = reference[key][0] / 1e3
        for dwell in dwells:
            t = time_staying_below(results, dwell, level)
            reach[f'{key}/{dwell:g}'] = t
            lines.append(f"adaptive, dwell {dwell:g} s: median error down to {name} at {reference['dwell_s']:g} s "
                         f"({level * 1e3:.1f} mm, {reference['grid_time_s']:.0f} s survey) "
                         + (f'from {t:.0f} s on' if t is not None else 'not for good within its budget'))
    if not quiet:
        print('\n'.join(lines))
    return table, reach


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--worlds', type=int, default=24)
    parser.add_argument('--dwells', type=float, nargs='+', default=[5.0, 15.0, 30.0, 60.0])
    parser.add_argument('--jobs', type=int, default=2)
    parser.add_argument('--seed', type=int, default=13)
    parser.add_argument('--route', default=os.path.join(ROOT, 'bench', 'data', 'gas_survey_route.csv'))
    parser.add_argument('--prior', choices=('area', 'pipe'), help="the adaptive survey's leak prior (default: "
                        "config/gas_survey.yaml's adaptive_prior); also used for grid + STE")
    parser.add_argument('--json', help='also write every result to this file')
    parser.add_argument('--set', nargs='*', default=[], metavar='NAME=VALUE',
                        help="override gas_survey parameters of config/gas_survey.yaml (what-if runs)")
    parser.add_argument('--from-json', help='print the tables of an earlier --json file instead of running')
    args = parser.parse_args(argv)
    if args.from_json:
        with open(args.from_json) as handle:
            results = json.load(handle)['results']
        table, reach = tabulate(results, sorted({r['dwell_s'] for r in results}))
        print(json.dumps(dict(table=table, reach_s=reach)))
        return 0
    worlds = ensemble(args.worlds, args.seed)
    overrides = {k: yaml.safe_load(v) for k, v in (item.split('=', 1) for item in args.set)}
    tasks = [(i, doc, args.dwells, args.route, args.prior, overrides) for i, doc in enumerate(worlds)]
    started = time.perf_counter()
    results = []
    with ProcessPoolExecutor(max_workers=args.jobs) as pool:
        for world_results in pool.map(run_world, tasks):
            for r in world_results:
                print(f"world {r['world']:2d} leak x {r['leak_x_m']:.3f} fan {r['fan_m_s']:.2f} meander "
                      f"{r['meander_deg']:4.1f} deg dwell {r['dwell_s']:4.0f} s: grid {r['grid_error_m'] * 1e3:5.1f} mm "
                      f"(STE {r['grid_bayes_error_m'] * 1e3:5.1f}) in {r['grid_time_s']:4.0f} s; adaptive "
                      f"{r['adaptive_error_m'] * 1e3:5.1f} mm in {r['adaptive_time_s']:4.0f} s, "
                      f"{r['adaptive_spots']} spots ({r['adaptive_stop']})", flush=True)
            results += world_results
    tabulate(results, args.dwells)
    load = os.getloadavg()
    print(f'{len(worlds)} worlds, wall {time.perf_counter() - started:.0f} s on {args.jobs} processes, '
          f'load average {load[0]:.2f}, {load[1]:.2f}, {load[2]:.2f}')
    table, reach = tabulate(results, args.dwells, quiet=True)
    if args.json:
        with open(args.json, 'w') as handle:
            json.dump(dict(table=table, reach_s=reach, results=results), handle, indent=1)
    print(json.dumps(dict(table=table, reach_s=reach)))
    return 0


if __name__ == '__main__':
    sys.exit(main())
