"""How intermittent the filament world is at a near and a far spot: the air's concentration and the MiCS-5524's
readings (T90 8 s) over time, their coefficient of variation and the share of time above the sensor's noise.

    python bench/gas_intermittency.py [--world gas_leak_filaments] [--seconds 1200] [--png FILE]

The spots are the grid's nearest to the leak, (0.10, 0.00) m, and its farthest, (0.05, 0.10) m. The sensor
(robot_driver.gas.sensor_model, as gas_sensor_node runs it at 10 Hz) is calibrated in clean air first; its
noise is the standard deviation of its clean-air readings, and "above the noise" means more than three of
those above the clean-air mean. For the air itself, "above" means above the concentration law's floor
(1.6 ppm ethanol), below which the sensor cannot tell gas from clean air. Then, at each of the 9 grid spots,
how much the mean of a 60 s dwell varies from one minute to the next (the coefficient of variation of the
successive 60 s means of the readings): the noise a survey's settled readings carry. The last line is a
JSON object.
"""
import argparse
import json
import os
import sys

import numpy as np
import yaml

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..')
sys.path.insert(0, ROOT)

from robot_driver.gas.sensor_model import Readout, SimulatedSensor, load_sensor_config  # noqa: E402
from robot_sim.gas_world import load_world  # noqa: E402

SPOTS = {'near': (0.10, 0.00), 'far': (0.05, 0.10)}
DWELL_S = 60.0
RATE_HZ, SENSOR_HEIGHT_M, GAS = 10.0, 0.003, 'ethanol'


class CalibratedSensor:
    """The simulated MiCS-5524 read through Readout at 10 Hz, R0 taken in clean air first."""

    def __init__(self, config, seed):
        self.simulated = SimulatedSensor(config, GAS, 0.0, seed=seed)
        self.readout = Readout(config, GAS, 0.0, 10.0)
        self.powered_s = 0.0
        while self.readout.calibrating:
            self.read(0.0)

    def read(self, ppm: float) -> float:
        self.powered_s += 1.0 / RATE_HZ
        return self.readout.process(self.powered_s, self.simulated.sample(1.0 / RATE_HZ, ppm)).concentration_ppm

    def clean_air_noise(self):
        """rms and mean of a minute of clean-air readings."""
        clean = [self.read(0.0) for _ in range(int(60 * RATE_HZ))]
        return float(np.std(clean)), float(np.mean(clean))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--world', default='gas_leak_filaments')
    parser.add_argument('--seconds', type=float, default=1200.0)
    parser.add_argument('--png', help='plot the first 120 s of both spots into this file')
    args = parser.parse_args(argv)
    config = load_sensor_config(os.path.join(ROOT, 'config', 'gas', 'mics5524.yaml'))
    floor = config.law(GAS).a
    dt = 1.0 / RATE_HZ
    ticks = int(round(args.seconds * RATE_HZ))
    result, traces = {}, {}
    for name, (x, y) in SPOTS.items():
        world = load_world(os.path.join(ROOT, 'config', 'worlds', args.world + '.yaml'))
        sensor = CalibratedSensor(config, seed=1)
        noise_ppm, clean_ppm = sensor.clean_air_noise()
        air, read = np.empty(ticks), np.empty(ticks)
        for k in range(ticks):
            air[k] = float(world.concentration_ppm(x, y, SENSOR_HEIGHT_M, k * dt))
            read[k] = sensor.read(air[k])
        settle = int(3 * config.t90_s * RATE_HZ)  # skip the sensor's first approach from clean air
        air, read = air[settle:], read[settle:]
        result[name] = dict(
            spot_m=[x, y], air_mean_ppm=round(float(air.mean()), 2), air_cv=round(float(air.std() / air.mean()), 2),
            air_above_floor=round(float((air > floor).mean()), 3),
            reading_mean_ppm=round(float(read.mean()), 2), reading_cv=round(float(read.std() / read.mean()), 2),
            reading_above_noise=round(float((read > clean_ppm + 3 * noise_ppm).mean()), 3),
            sensor_noise_ppm=round(noise_ppm, 4))
        traces[name] = (air, read)
        print(f"{name} spot ({x:.2f}, {y:.2f}) m: air mean {result[name]['air_mean_ppm']} ppm, CV {result[name]['air_cv']}, "
              f"above the law's floor {result[name]['air_above_floor'] * 100:.0f} % of the time; readings mean "
              f"{result[name]['reading_mean_ppm']} ppm, CV {result[name]['reading_cv']}, above the noise "
              f"({noise_ppm:.3f} ppm rms in clean air) {result[name]['reading_above_noise'] * 100:.0f} % of the time")
    route = yaml.safe_load(open(os.path.join(ROOT, 'config', 'routes', 'gas_leak_grid.yaml')))
    grid = np.array(route['spots'], float)
    world = load_world(os.path.join(ROOT, 'config', 'worlds', args.world + '.yaml'))
    sensors = [CalibratedSensor(config, seed=2 + i) for i in range(len(grid))]
    readings = np.empty((ticks, len(grid)))
    for k in range(ticks):
        air = world.concentration_ppm(grid[:, 0], grid[:, 1], SENSOR_HEIGHT_M, k * dt)
        readings[k] = [sensor.read(float(c)) for sensor, c in zip(sensors, air)]
    per_dwell = int(DWELL_S * RATE_HZ)
    readings = readings[int(3 * config.t90_s * RATE_HZ):]  # after the first approach from clean air
    means = readings[:len(readings) // per_dwell * per_dwell].reshape(-1, per_dwell, len(grid)).mean(axis=1)
    dwell_cv = means.std(axis=0) / means.mean(axis=0)
    result['grid_60s_mean_cv'] = [round(float(v), 2) for v in dwell_cv]
    print(f'60 s means at the 9 grid spots ({len(means)} minutes each): coefficient of variation '
          + ', '.join(f'{v:.2f}' for v in dwell_cv) + ' (spots in route order)')
    if args.png:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        figure, axes = plt.subplots(2, 1, figsize=(8, 5), dpi=100, sharex=True)
        shown = int(120 * RATE_HZ)
        t = np.arange(shown) * dt
        for ax, (name, (air, read)) in zip(axes, traces.items()):
            ax.plot(t, air[:shown], color='0.6', linewidth=0.7, label='air at the sensor')
            ax.plot(t, read[:shown], color='tab:blue', linewidth=1.2, label='MiCS-5524 reading (T90 8 s)')
            ax.axhline(floor, color='tab:red', linestyle=':', linewidth=1, label="law's floor (clean air)")
            ax.set(ylabel='ppm ethanol', title=f'{name} spot {SPOTS[name]} m: CV air {result[name]["air_cv"]}, '
                                                 f'readings {result[name]["reading_cv"]}')
            ax.set_yscale('log')
            ax.set_ylim(bottom=0.1)  # the air far out drops to nothing between patches
            ax.legend(fontsize=7, loc='upper right')
        axes[-1].set_xlabel('time [s]')
        figure.tight_layout()
        figure.savefig(args.png)
        plt.close(figure)
    print(json.dumps(result))
    return 0


if __name__ == '__main__':
    sys.exit(main())
