"""Benchmark of the robot_sim integrator: real-time factors for 1 and 100 robots at the converged step.

    python bench/sim_speed.py [--seconds 2.0]

Runs the compiled integrator (robot_sim.dynamics, numba) and, in the same run, a straightforward numpy
implementation of the same step (vectorized over robots, one Python-level iteration per time step, written
below from the same equations), checks that both give the same trajectory, and prints the real-time factors
and the speed-up. One robot runs on one core; 100 robots are timed on one thread and on two (Fleet(threads=2):
two groups of SIMD blocks on two cores). The last line is `real_time_factor=<x>` for one robot.
"""
import argparse
import math
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))

from robot_sim import dynamics as d  # noqa: E402
from robot_sim.gait import DEFAULT_DT  # noqa: E402
from robot_sim.presets import load_params_row  # noqa: E402


def numpy_advance(state, contact, phase, commands, params, dt, n_steps):
    """The same step as robot_sim.dynamics, written as plain numpy over the robot axis."""
    p = params.T
    mass, inertia, kb, db, pe = p[d.P_MASS], p[d.P_INERTIA], p[d.P_KB], p[d.P_DB], p[d.P_PE]
    h0, arch_l, leg = p[d.P_ARCH_REST], p[d.P_ARCH_HALF_LENGTH], p[d.P_LEG_HEIGHT]
    lo, hi = d.ARCH_MIN_FRACTION * arch_l, d.ARCH_MAX_FRACTION * arch_l
    enabled = commands[:, d.CMD_ENABLE] > 0.5
    half_vpp = np.where(enabled, 0.5 * commands[:, d.CMD_VPP], 0.0)
    bias = np.where(enabled, commands[:, d.CMD_BIAS], 0.0)
    phase_step = np.where(enabled, 2 * math.pi * commands[:, d.CMD_FREQ] * dt, 0.0)
    square = commands[:, d.CMD_SQUARE] > 0.5
    relax = np.exp(-dt * kb / db)
    x, y, yaw, z, vx, vy, wz, vz, arch = (state[:, i].copy() for i in range(d.STATE_SIZE))
    ground = contact > 0
    lateral = np.array([p[d.P_PAD_LATERAL], -p[d.P_PAD_LATERAL], p[d.P_REAR_LATERAL], -p[d.P_REAR_LATERAL]])
    for _ in range(n_steps):
        s = np.sin(phase)
        voltage = half_vpp * np.where(square, np.sign(s), s)
        f_act = pe * voltage
        arch_c = z - leg
        f_s = kb * (h0 - arch_c) - f_act - db * vz
        ad_l = p[d.P_ADHESION] * (voltage + bias) ** 2
        ad_r = p[d.P_ADHESION] * (voltage - bias) ** 2
        ground = ground & (f_s + ad_l + ad_r >= 0.0)
        front = np.where(f_s >= 0, 0.25 * f_s, 0.5 * f_s)
        rear = np.where(f_s >= 0, 0.25 * f_s, 0.0)
        normals = np.array([np.maximum(front + ad_l, 0), np.maximum(front + ad_r, 0), rear, rear])
        h = np.clip(arch_c, lo, hi)
        span = np.sqrt(arch_l ** 2 - h ** 2)
        slide = np.array([-(h / span) * (1 + leg / h) * vz] * 2 + [(h / span) * vz] * 2)
        fx = p[d.P_CTF] * np.sin(np.arccos(h / arch_l) - p[d.P_BETA]) + p[d.P_BODY_SHIFT_X]
        rear_x = -fx - p[d.P_REAR_OFFSET] + 2 * p[d.P_BODY_SHIFT_X]
        bx = np.array([fx, fx, rear_x, rear_x])
        c, sn = np.cos(yaw), np.sin(yaw)
        rx, ry = c * bx - sn * lateral, sn * bx + c * lateral
        dvx, dvy = c * slide, sn * slide
        pvx, pvy = vx - wz * ry + dvx, vy + wz * rx + dvy
        speed = np.hypot(pvx, pvy)
        mu = p[d.P_MU_DYNAMIC] + (p[d.P_MU_STATIC] - p[d.P_MU_DYNAMIC]) * np.exp(
            -(speed / p[d.P_STRIBECK_V]) ** p[d.P_STRIBECK_EXP])
        gain = np.where(speed < d.SLIP_EPSILON, p[d.P_KT], np.tanh(p[d.P_KT] * speed) / np.maximum(speed, d.SLIP_EPSILON))
        ci = np.where(normals > 0, normals * mu * gain, 0.0)
        a = np.zeros((len(x), 3, 3))
        a[:, 0, 0] = mass / dt + ci.sum(0)
        a[:, 1, 1] = mass / dt + ci.sum(0)
        a[:, 2, 2] = inertia / dt + (ci * (rx ** 2 + ry ** 2)).sum(0)
        a[:, 0, 2] = a[:, 2, 0] = -(ci * ry).sum(0)
        a[:, 1, 2] = a[:, 2, 1] = (ci * rx).sum(0)
        b = np.stack([mass / dt * vx - (ci * dvx).sum(0), mass / dt * vy - (ci * dvy).sum(0),
                      inertia / dt * wz - (ci * (-ry * dvx + rx * dvy)).sum(0)], axis=1)
        v_new = np.linalg.solve(a, b[:, :, None])[:, :, 0]
        vz_c = vz + dt * (f_s / mass - d.GRAVITY)
        z_c = z + dt * vz_c
        arch_new = z_c - leg
        low, high = arch_new < lo, arch_new > hi
        arch_new = np.clip(arch_new, lo, hi)
        z_c = np.where(low | high, leg + arch_new, z_c)
        vz_c = np.where(low, np.maximum(vz_c, 0), np.where(high, np.minimum(vz_c, 0), vz_c))
        # aerial branch
        vz_a = vz - dt * d.GRAVITY
        z_a = z + dt * vz_a
        rest = h0 - f_act / kb
        arch_a = np.clip(rest + (arch - rest) * relax, lo, hi)
        lands = z_a - leg - arch_a <= 0
        z_a = np.where(lands, leg + arch_a, z_a)
        vx = np.where(ground, v_new[:, 0], vx)
        vy = np.where(ground, v_new[:, 1], vy)
        wz = np.where(ground, v_new[:, 2], wz)
        vz = np.where(ground, vz_c, vz_a)
        z = np.where(ground, z_c, z_a)
        arch = np.where(ground, arch_new, arch_a)
        ground = ground | lands
        x = x + dt * vx
        y = y + dt * vy
        yaw = yaw + dt * wz
        phase = phase + phase_step
        phase = np.where(phase > 2 * math.pi, phase - 2 * math.pi, phase)
    return np.stack([x, y, yaw, z, vx, vy, wz, vz, arch], axis=1)


def fleet(n, threads=1):
    rows = np.array([load_params_row('tethered', 'paper')] * n)
    f = d.Fleet(rows, dt=DEFAULT_DT, threads=threads)
    f.set_commands(500.0, 160.0, np.linspace(-150.0, 150.0, n) if n > 1 else -150.0, square=True)
    return f


def time_compiled(n, seconds, threads=1):
    f = fleet(n, threads)
    f.advance(10)  # compile (or load the cache) outside the timing
    f.reset()
    start = time.perf_counter()
    f.advance(int(round(seconds / f.dt)))
    return time.perf_counter() - start, f


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--seconds', type=float, default=2.0, help='simulated seconds per timing')
    args = parser.parse_args(argv)
    seconds = args.seconds
    print(f'dt={DEFAULT_DT} s, simulated {seconds} s per run, 500 Vpp 160 Hz square, tethered on paper')
    one_wall, one = time_compiled(1, seconds)
    one_rtf = seconds / one_wall
    print(f'compiled, 1 robot:    {one_wall:.3f} s wall -> {one_rtf:.1f}x real time')
    hundred_wall, _ = time_compiled(100, seconds)
    print(f'compiled, 100 robots: {hundred_wall:.3f} s wall -> {seconds / hundred_wall:.1f}x real time '
          f'(all 100 robots, 1 thread)')
    two_wall, two = time_compiled(100, seconds, threads=2)
    print(f'compiled, 100 robots: {two_wall:.3f} s wall -> {seconds / two_wall:.1f}x real time '
          f'(all 100 robots, 2 threads)')
    one_thread = fleet(100)
    one_thread.advance(int(round(seconds / DEFAULT_DT)))
    print(f'2 threads vs 1: pose mismatch after {seconds} s: '
          f'{np.abs(two.state[:, :3] - one_thread.state[:, :3]).max():.1e} m')
    # The numpy implementation is slow: time it over a shorter stretch and scale.
    numpy_seconds = min(seconds, 0.05)
    steps = int(round(numpy_seconds / DEFAULT_DT))
    for n in (1, 100):
        f = fleet(n)
        start = time.perf_counter()
        numpy_state = numpy_advance(f.state, f.contact, f.phase, f.commands, f.params, f.dt, steps)
        wall = time.perf_counter() - start
        f.advance(steps)
        mismatch = np.abs(numpy_state[:, :3] - f.state[:, :3]).max()
        compiled_wall = (one_wall if n == 1 else hundred_wall) * numpy_seconds / seconds
        print(f'numpy,    {n:3d} robot(s): {numpy_seconds / wall:.2f}x real time; compiled is '
              f'{wall / compiled_wall:.0f}x faster (pose mismatch after {numpy_seconds} s: {mismatch:.1e} m)')
    print(f'real_time_factor={one_rtf:.1f}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
