"""What sampling the gas world costs next to the robot's dynamics, per simulated second, in one process.

    python bench/plume_speed.py [--seconds 60] [--rate 10]

gas_sensor_node samples its world once per tick (`rate`, 10 Hz) at the robot's position; sim_node integrates
the dynamics of one robot. Both are timed here over the same simulated time, on one core, best of three
(interleaved), after a warm-up that compiles (or loads the cache of) the numba kernels: the filament world of config/worlds/
gas_leak_filaments.yaml (its own steps at time_step_s, plus one evaluation per tick), the closed-form world
of config/worlds/gas_leak.yaml, and robot_sim.dynamics for one tethered robot. The last line is
`filament_over_dynamics=<ratio>` with the load average beside it (the machine is shared: ratios, not times).
"""
import argparse
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))

from robot_sim import dynamics  # noqa: E402
from robot_sim.gait import DEFAULT_DT  # noqa: E402
from robot_sim.gas_world import load_world  # noqa: E402
from robot_sim.presets import load_params_row  # noqa: E402

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..')
SENSOR_HEIGHT_M = 0.003
REPEATS = 3


def time_sampling(world, seconds, rate_hz):
    """Wall time of sampling the world at rate_hz for `seconds` of world time, the sensor crossing the grid."""
    ticks = int(round(seconds * rate_hz))
    xs = 0.05 + 0.10 * (np.arange(ticks) % 100) / 100
    t0 = getattr(world, 'time', 0.0)  # a filament world's time only moves forward: continue from where it is
    start = time.perf_counter()
    for k in range(ticks):
        world.concentration_ppm(xs[k], 0.05, SENSOR_HEIGHT_M, t0 + (k + 1) / rate_hz)
    return time.perf_counter() - start


def time_dynamics(seconds):
    fleet = dynamics.Fleet(np.array([load_params_row('tethered', 'paper')]), dt=DEFAULT_DT)
    fleet.set_commands(500.0, 160.0, -150.0, square=True)
    fleet.advance(10)  # compile or load the cache outside the timing
    start = time.perf_counter()
    fleet.advance(int(round(seconds / DEFAULT_DT)))
    return time.perf_counter() - start


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--seconds', type=float, default=60.0, help='simulated time per measurement [s]')
    parser.add_argument('--rate', type=float, default=10.0, help="the sensor's sampling rate [Hz]")
    args = parser.parse_args(argv)
    worlds = os.path.join(ROOT, 'config', 'worlds')
    start = time.perf_counter()
    filaments = load_world(os.path.join(worlds, 'gas_leak_filaments.yaml'))
    spinup_s = time.perf_counter() - start
    closed_form = load_world(os.path.join(worlds, 'gas_leak.yaml'))
    time_sampling(filaments, 1.0, args.rate)  # warm-up
    # Best of REPEATS, interleaved, so a burst of load elsewhere hits neither side alone.
    filament_s = closed_s = dynamics_s = float('inf')
    for _ in range(REPEATS):
        filament_s = min(filament_s, time_sampling(filaments, args.seconds, args.rate) / args.seconds)
        closed_s = min(closed_s, time_sampling(closed_form, args.seconds, args.rate) / args.seconds)
        dynamics_s = min(dynamics_s, time_dynamics(args.seconds) / args.seconds)
    load = os.getloadavg()
    print(f'per simulated second, one core: dynamics (1 robot) {dynamics_s * 1e3:.2f} ms; filament world at '
          f'{args.rate:g} Hz {filament_s * 1e3:.2f} ms ({filaments.count} filaments, step '
          f'{filaments.dt:g} s); closed form {closed_s * 1e3:.2f} ms; filament spin-up and load {spinup_s:.2f} s')
    print(f'filament_over_dynamics={filament_s / dynamics_s:.3f} closed_form_over_dynamics={closed_s / dynamics_s:.3f} '
          f'load_average={load[0]:.2f},{load[1]:.2f},{load[2]:.2f}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
