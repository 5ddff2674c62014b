"""Compiles the numba kernels once into their on-disk cache, so the first node start does not compile.

scripts/ensure_venv.sh runs this right after installing the package: numba caches beside the installed
modules, and a reinstall empties that cache. Compiling the integrator takes about 20 s of CPU; a node that
paid it at its first start (sim_node, the gait tools, a test's first node) looked hung for that long on a
busy machine. Every compiled kernel of the project gets one short call here.
"""
import sys

from footpad_robot.paths import config_path
from robot_sim.dynamics import Fleet
from robot_sim.gas_world import load_world
from robot_sim.presets import load_params_row


def main() -> int:
    fleet = Fleet(load_params_row('tethered', 'paper'))
    fleet.set_commands(vpp=500.0, freq=160.0, bias=-100.0)
    fleet.advance(100, sample_steps=10)
    world = load_world(config_path('worlds', 'gas_leak_filaments.yaml'))  # the filament kernels (its spin-up)
    world.concentration_ppm(0.1, 0.05, 0.003, 1.0)
    return 0


if __name__ == '__main__':
    sys.exit(main())
