"""Benchmark of the robot_sim integrator: real-time factors for 1 and 100 robots at the shipped step.

    python bench/sim_speed.py [--seconds 2.0] [--baseline-commit 8aa2449] [--repeats 3]
                              [--locate-events | --no-locate-events]

Runs, in one process:

* the compiled integrator (robot_sim.dynamics, numba): 1 robot on one core, 100 robots on one thread and on
  two (Fleet(threads=2): two groups of SIMD blocks on two cores), with the 2-vs-1-thread pose mismatch;
* the integrator as it was before the converged scheme (robot_sim/dynamics.py at --baseline-commit, read
  with git from this checkout): the same three timings, and the ratio of each to it;
* a straightforward numpy implementation of the shipped step (vectorized over robots, one Python-level
  iteration per time step, written below from the same equations), as a check that both give the same
  trajectory and as the speed-up of the compiled kernel.

Each timing is the best of --repeats, the shipped and the baseline integrator taking turns, so that a burst of
other work on the shared machine does not land on one of them only. The last line is `real_time_factor=<x>` for
one robot. Print the load average beside it (the machine is shared).
"""
import argparse
import dataclasses
import importlib.util
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..')
sys.path.insert(0, ROOT)

from robot_sim import dynamics as d  # noqa: E402
from robot_sim.gait import DEFAULT_DT  # noqa: E402
from robot_sim.presets import load_params_row, load_robot, load_substrate  # noqa: E402

BASELINE_COMMIT = '8aa2449'  # the SIMD integrator with the lagged friction coefficient (docs/model.md)
COMPARE_STEPS = 20
EVENT_COMPARE_STEPS = 2000  # 8 drive cycles at 410 Hz


def numpy_drive_means(phase, phase_step, square):
    """robot_sim.dynamics._drive_means over the robot axis."""
    safe_step = np.where(phase_step > 0, phase_step, 1.0)
    end = phase + phase_step
    positive = np.clip(math.pi - phase, 0, phase_step) + np.clip(end - 2 * math.pi, 0, phase_step)
    square_mean = 2 * positive / safe_step - 1
    sine_mean = (np.cos(phase) - np.cos(end)) / safe_step
    sine_square = 0.5 - (np.sin(2 * end) - np.sin(2 * phase)) / (4 * safe_step)
    point = np.where(square, np.where(phase == 0, 0.0, np.where(phase <= math.pi, 1.0, -1.0)), np.sin(phase))
    mean = np.where(phase_step > 0, np.where(square, square_mean, sine_mean), point)
    mean_square = np.where(phase_step > 0, np.where(square, 1.0, sine_square), point * point)
    return mean, mean_square


def numpy_friction_tangent(normal, ux, uy, mu_s, mu_d, v_s, kt):
    """robot_sim.dynamics._friction_tangent (exponent 2) over arrays."""
    slip = np.maximum(np.hypot(ux, uy), d.SLIP_EPSILON)
    gaussian = np.exp(-(slip / v_s) ** 2)
    mu = mu_d + (mu_s - mu_d) * gaussian
    mu_slope = -2 * (mu_s - mu_d) * gaussian * slip / v_s ** 2
    tanh = np.tanh(kt * slip)
    alpha = normal * mu * tanh / slip
    phi_slope = normal * (mu_slope * tanh + mu * kt * (1 - tanh ** 2))
    return alpha, (phi_slope - alpha) / slip ** 2


def numpy_stage(p, c, sn, arch, vz, load, adhesion_left, adhesion_right, guess, explicit, step):
    """robot_sim.dynamics._stage over the robot axis: one Newton step of V = explicit + step M^-1 F(V)."""
    arch_l, leg = p[d.P_ARCH_HALF_LENGTH], p[d.P_LEG_HEIGHT]
    h = np.clip(arch, d.ARCH_MIN_FRACTION * arch_l, d.ARCH_MAX_FRACTION * arch_l)
    span = np.sqrt(arch_l ** 2 - h ** 2)
    slides = [-(h / span) * (1 + leg / h) * vz] * 2 + [(h / span) * vz] * 2
    front_x = p[d.P_CTF] * np.sin(np.arccos(h / arch_l) - p[d.P_BETA]) + p[d.P_BODY_SHIFT_X]
    rear_x = -front_x - p[d.P_REAR_OFFSET] + 2 * p[d.P_BODY_SHIFT_X]
    front = np.where(load >= 0, 0.25 * load, 0.5 * load)
    rear = np.maximum(0.25 * load, 0.0)
    normals = [np.maximum(front + adhesion_left, 0), np.maximum(front + adhesion_right, 0), rear, rear]
    points = [(front_x, p[d.P_PAD_LATERAL]), (front_x, -p[d.P_PAD_LATERAL]), (rear_x, p[d.P_REAR_LATERAL]),
              (rear_x, -p[d.P_REAR_LATERAL])]
    gx, gy, gw = guess
    n = len(gx)
    matrix = np.zeros((n, 3, 3))
    force = np.zeros((n, 3))
    for (bx, by), normal, slide in zip(points, normals, slides):
        rx, ry = c * bx - sn * by, sn * bx + c * by
        ux, uy = gx - gw * ry + c * slide, gy + gw * rx + sn * slide
        alpha, curvature = numpy_friction_tangent(normal, ux, uy, p[d.P_MU_STATIC], p[d.P_MU_DYNAMIC],
                                                  p[d.P_STRIBECK_V], p[d.P_KT])
        jacobian = np.zeros((n, 2, 3))
        jacobian[:, 0, 0] = jacobian[:, 1, 1] = 1.0
        jacobian[:, 0, 2], jacobian[:, 1, 2] = -ry, rx
        w = np.stack([ux, uy, rx * uy - ry * ux], axis=1)
        matrix += (alpha[:, None, None] * np.einsum('nki,nkj->nij', jacobian, jacobian)
                   + curvature[:, None, None] * w[:, :, None] * w[:, None, :])
        force -= alpha[:, None] * w
    inertia = np.stack([p[d.P_MASS], p[d.P_MASS], p[d.P_INERTIA]], axis=1)
    matrix += np.einsum('ni,ij->nij', inertia / step, np.eye(3))
    guess_v, explicit_v = np.stack(guess, axis=1), np.stack(explicit, axis=1)
    rhs = force - inertia * (guess_v - explicit_v) / step
    return tuple((guess_v + np.linalg.solve(matrix, rhs[:, :, None])[:, :, 0]).T)


def turned(c, sn, turn):
    cos_turn, sin_turn = 1 - 0.5 * turn ** 2, turn * (1 - turn ** 2 / 6)
    c, sn = c * cos_turn - sn * sin_turn, sn * cos_turn + c * sin_turn
    norm = 0.5 * (3 - (c ** 2 + sn ** 2))
    return c * norm, sn * norm


def numpy_drive_ends(phase, phase_step, square):
    """robot_sim.dynamics._drive_ends over the robot axis: u after the step's start, u before its end, and the
    fraction of the step at which a square wave switches (1 without a switch)."""
    end = phase + phase_step
    safe_step = np.where(phase_step > 0, phase_step, 1.0)
    square_switch = np.where((phase < math.pi) & (end > math.pi), (math.pi - phase) / safe_step,
                             np.where(end > 2 * math.pi, (2 * math.pi - phase) / safe_step, 1.0))
    start = np.where(square, np.where(phase < math.pi, 1.0, -1.0), np.sin(phase))
    finish = np.where(square, np.where((end > math.pi) & (end <= 2 * math.pi), -1.0, 1.0), np.sin(end))
    return start, finish, np.where(square, square_switch, 1.0)


def numpy_advance(state, contact, phase, commands, params, dt, n_steps, locate_events=None):
    """The same step as robot_sim.dynamics (implicit midpoint, friction at the step's midpoint, the contact <->
    flight switches located inside the step if locate_events, default robot_sim.dynamics.LOCATE_EVENTS), plain
    numpy over the robots."""
    locate = d.LOCATE_EVENTS if locate_events is None else locate_events
    p = params.T
    kb, db, pe, h0 = p[d.P_KB], p[d.P_DB], p[d.P_PE], p[d.P_ARCH_REST]
    arch_l, leg = p[d.P_ARCH_HALF_LENGTH], p[d.P_LEG_HEIGHT]
    lo, hi = d.ARCH_MIN_FRACTION * arch_l, d.ARCH_MAX_FRACTION * arch_l
    gain, static, adhesion = p[d.P_LOAD_GAIN], p[d.P_LOAD_STATIC], p[d.P_ADHESION]
    mass_v = p[d.P_VERTICAL_MASS]
    enabled = commands[:, d.CMD_ENABLE] > 0.5
    half_vpp = np.where(enabled, 0.5 * commands[:, d.CMD_VPP], 0.0)
    bias = np.where(enabled, commands[:, d.CMD_BIAS], 0.0)
    phase_step = np.where(enabled, 2 * math.pi * commands[:, d.CMD_FREQ] * dt, 0.0)
    square = commands[:, d.CMD_SQUARE] > 0.5
    relax = np.exp(-dt * kb / db)
    half = d.MIDPOINT_FRACTION
    mid_map, step_map = (np.array([d.oscillator_propagator(row[d.P_KB], row[d.P_DB], row[d.P_VERTICAL_MASS], tau)
                                   for row in params]).T for tau in (half * dt, dt))
    x, y, yaw, z, vx, vy, wz, vz, arch = (state[:, i].copy() for i in range(d.STATE_SIZE))
    c, sn = np.cos(yaw), np.sin(yaw)
    ground = contact > 0
    for _ in range(n_steps):
        mean, mean_square = numpy_drive_means(phase, phase_step, square)
        voltage, voltage_square = half_vpp * mean, half_vpp ** 2 * mean_square
        u_start, u_end, switch = numpy_drive_ends(phase, phase_step, square)
        u_start, u_end = half_vpp * u_start, half_vpp * u_end
        phase = phase + phase_step
        phase = np.where(phase > 2 * math.pi, phase - 2 * math.pi, phase)
        f_act = pe * voltage
        adhesion_left = adhesion * (voltage_square + 2 * bias * voltage + bias ** 2)
        adhesion_right = adhesion * (voltage_square - 2 * bias * voltage + bias ** 2)
        # A whole step in contact (exact) and a whole step of flight.
        equilibrium = leg + h0 - (f_act + p[d.P_VERTICAL_WEIGHT]) / kb
        offset = z - equilibrium
        mid_arch = equilibrium + mid_map[0] * offset + mid_map[1] * vz - leg
        mid_vz = mid_map[2] * offset + mid_map[3] * vz
        end_z = equilibrium + step_map[0] * offset + step_map[1] * vz
        end_vz = step_map[2] * offset + step_map[3] * vz
        mid_load = gain * (kb * (h0 - mid_arch) - f_act - db * mid_vz) + static
        aerial_vz = vz - dt * d.GRAVITY
        aerial_z = z + dt * vz - 0.5 * dt ** 2 * d.GRAVITY
        rest = h0 - f_act / kb
        aerial_arch = np.clip(rest + (arch - rest) * relax, lo, hi)
        lands = aerial_z - leg - aerial_arch <= 0
        # Lift-off: the load on the ground, linear over the step, with a square wave's jump at its switch.
        def drive_load(u):
            return 2 * adhesion * (u ** 2 + bias ** 2) - gain * pe * u

        start_load = gain * (kb * (h0 - (z - leg)) - db * vz) + static + drive_load(u_start)
        end_load = gain * (kb * (h0 - (end_z - leg)) - db * end_vz) + static + drive_load(u_end)
        jump = np.where(square, drive_load(u_end) - drive_load(u_start), 0.0)
        slope = end_load - jump - start_load
        at_switch = start_load + switch * slope
        crossing = (at_switch < 0) | (at_switch + jump < 0) | (start_load + slope + jump < 0)
        held = gain * (kb * (h0 - (z - leg)) - f_act - db * vz) + static + adhesion_left + adhesion_right >= 0
        stays = ground & (~crossing if locate else held)
        event = locate & ((ground & crossing) | (~ground & lands))
        # The event's fraction of the step: the zero of the load's line, or of the feet's clearance's.
        clearance, aerial_clearance = z - leg - arch, aerial_z - leg - aerial_arch
        rate = np.where(ground, -slope, clearance - aerial_clearance)
        rate = np.where(rate > 0, rate, 1.0)
        lift = np.where(at_switch < 0, np.clip(start_load / rate, 0, switch),
                        np.where(at_switch + jump < 0, switch, np.clip((start_load + jump) / rate, switch, 1)))
        fraction = np.where(ground, lift, np.clip(clearance / rate, 0, 1))
        share = np.where(ground, fraction, 1 - fraction)
        fall = fraction * dt
        start_z = np.where(ground, z, z + fall * vz - 0.5 * d.GRAVITY * fall ** 2)
        start_vz = np.where(ground, vz, vz - d.GRAVITY * fall)
        # The drive's integral (in steps) before the event and after it.
        def integral(s):
            return (u_start * np.minimum(s, switch) + u_end * np.maximum(s - switch, 0)
                    + np.where(square, 0.0, (u_end - u_start) * s ** 2 / 2))

        early = integral(fraction)
        late = integral(1.0) - early
        contact_integral = np.where(ground, early, late)
        # The partial contact: the exact map of M_v y'' = -kb y - db y' - pe U over share dt, a Taylor series.
        tau = share * dt
        rest_z = leg + h0 - p[d.P_VERTICAL_WEIGHT] / kb
        term = np.stack([tau * start_vz, tau * (-(kb * (start_z - rest_z) + db * start_vz) / mass_v)
                         - pe / mass_v * contact_integral * dt])
        part = np.stack([start_z - rest_z, start_vz]) + term
        for order in range(2, d._EVENT_SERIES_ORDER + 1):
            term = tau / order * np.stack([term[1], -(kb * term[0] + db * term[1]) / mass_v])
            part += term
        part_z, part_vz = rest_z + part[0], part[1]
        # The flight after a lift-off: free fall and the arch's relaxation over (1 - share) dt (Taylor series).
        flight = dt - tau
        arch_term = -flight * kb / db * (part_z - leg - h0) - pe / db * late * dt
        flight_arch = part_z - leg + arch_term
        for order in range(2, d._EVENT_SERIES_ORDER + 1):
            arch_term = arch_term * (-flight * kb / db / order)
            flight_arch = flight_arch + arch_term
        lifted = fraction > 0
        flight_z = np.where(lifted, part_z + flight * part_vz - 0.5 * d.GRAVITY * flight ** 2, aerial_z)
        flight_vz = np.where(lifted, part_vz - d.GRAVITY * flight, aerial_vz)
        flight_arch = np.where(lifted, np.clip(flight_arch, lo, hi), aerial_arch)
        # The contact points: the exact midpoint for a whole step in contact, else the contact's midpoint with the
        # forces times its share (a whole step of flight: share 0).
        event_arch = (start_z + part_z) / 2 - leg
        event_vz = (start_vz + part_vz) / 2
        event_load = gain * (share * (kb * (h0 - event_arch) - db * event_vz) - pe * contact_integral) + share * static
        constant = share * (voltage_square + bias ** 2)
        points_load = np.where(stays, mid_load, np.where(event, event_load, 0.0))
        points_left = np.where(stays, adhesion_left, np.where(event, adhesion * (constant + 2 * bias * contact_integral), 0))
        points_right = np.where(stays, adhesion_right,
                                np.where(event, adhesion * (constant - 2 * bias * contact_integral), 0))
        velocity = (vx, vy, wz)
        mid = numpy_stage(p, *turned(c, sn, half * dt * wz), np.where(event, event_arch, mid_arch),
                          np.where(event, event_vz, mid_vz), points_load, points_left, points_right, velocity,
                          velocity, half * dt)
        share = np.where(event, share, np.where(stays, 1.0, 0.0))
        ends = np.where(event, ~ground, stays | (~ground & lands))
        contact_z = np.where(stays, end_z, np.where(event, part_z, leg + aerial_arch))
        contact_vz = np.where(stays, end_vz, np.where(event, part_vz, aerial_vz))
        contact_arch = np.clip(contact_z - leg, lo, hi)
        folded, stretched = contact_z - leg < lo, contact_z - leg > hi
        contact_vz = np.where(folded, np.maximum(contact_vz, 0), np.where(stretched, np.minimum(contact_vz, 0),
                                                                          contact_vz))
        contact_z = np.where(folded | stretched, leg + contact_arch, contact_z)
        end_velocity = [2 * m - v for m, v in zip(mid, velocity)]
        dx, dy, turn = (share * dt * m + (1 - share) * dt * np.where(ground, e, v)
                        for m, e, v in zip(mid, end_velocity, velocity))
        vx, vy, wz = end_velocity
        airborne_z = np.where(event & ground, flight_z, aerial_z)
        airborne_vz = np.where(event & ground, flight_vz, aerial_vz)
        airborne_arch = np.where(event & ground, flight_arch, aerial_arch)
        z = np.where(ends, contact_z, airborne_z)
        vz = np.where(ends, contact_vz, airborne_vz)
        arch = np.where(ends, contact_arch, airborne_arch)
        ground = ends
        x, y, yaw = x + dx, y + dy, yaw + turn
        c, sn = turned(c, sn, turn)
    return np.stack([x, y, yaw, z, vx, vy, wz, vz, arch], axis=1), ground


def compare_events():
    """The event location against numpy: 16 untethered robots (410 Hz square, bias -150..150 V, paper), which hop
    every drive cycle, over EVENT_COMPARE_STEPS from rest, one step of each from the compiled state: the vertical
    motion and the contact flags, and the number of lift-offs the run had."""
    f = d.Fleet(np.array([load_params_row('untethered', 'paper')] * 16), dt=DEFAULT_DT, locate_events=True)
    f.set_commands(500.0, 410.0, np.linspace(-150.0, 150.0, 16), square=True)
    vertical = [d.STATE_Z, d.STATE_VZ, d.STATE_ARCH]
    lift_offs, flag_mismatches, mismatch = 0, 0, 0.0
    for _ in range(EVENT_COMPARE_STEPS):
        # One step of each from the same state (the compiled one's), so a difference shows where it arises.
        was = f.contact.copy()
        state, ground = numpy_advance(f.state, f.contact, f.phase.copy(), f.commands, f.params, f.dt, 1,
                                      locate_events=True)
        f.advance(1)
        lift_offs += int(((was > 0) & (f.contact == 0)).sum())
        mismatch = max(mismatch, (np.abs(state[:, vertical] - f.state[:, vertical])
                                  / np.abs(f.state[:, vertical]).max(axis=0)).max())
        flag_mismatches += int((ground != (f.contact > 0)).sum())
    print(f'numpy, event location: 16 untethered robots (410 Hz, they hop), {EVENT_COMPARE_STEPS} steps, '
          f'{lift_offs} lift-offs: largest relative vertical mismatch per step {mismatch:.1e}, contact flags '
          f'decided differently {flag_mismatches} times')


def baseline_module(commit):
    """robot_sim/dynamics.py at `commit` as a module of its own, or None (no git, or no such commit)."""
    try:
        source = subprocess.run(['git', '-C', ROOT, 'show', f'{commit}:robot_sim/dynamics.py'], check=True,
                                capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError) as error:
        print(f'baseline {commit}: not available ({error})')
        return None
    folder = tempfile.mkdtemp(prefix='sim_speed_baseline_')
    path = os.path.join(folder, f'dynamics_{commit}.py')
    with open(path, 'w') as stream:
        stream.write(source)
    spec = importlib.util.spec_from_file_location(f'dynamics_{commit}', path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def params_for(module):
    """The tethered robot on paper as `module`'s parameter row (an old module has fewer robot fields)."""
    robot = load_robot('tethered')
    fields = {field.name for field in dataclasses.fields(module.RobotParams)}
    robot = module.RobotParams(**{k: v for k, v in dataclasses.asdict(robot).items() if k in fields})
    return module.params_row(robot, load_substrate('paper'))


def fleet(module, n, threads=1):
    f = module.Fleet(np.array([params_for(module)] * n), dt=DEFAULT_DT, threads=threads)
    f.set_commands(500.0, 160.0, np.linspace(-150.0, 150.0, n) if n > 1 else -150.0, square=True)
    return f


def time_compiled(module, n, seconds, threads=1):
    """(wall time, the fleet, CPU time per robot-step [ns]) of `seconds` simulated."""
    f = fleet(module, n, threads)
    f.advance(10)  # compile (or load the cache) outside the timing
    f.reset()
    steps = int(round(seconds / f.dt))
    start, cpu = time.perf_counter(), time.process_time()
    f.advance(steps)
    return time.perf_counter() - start, f, (time.process_time() - cpu) / (steps * n) * 1e9


def timings(module, seconds):
    """Wall times of 1 robot, 100 robots on 1 thread, 100 robots on 2 threads, the CPU time per robot-step of the
    1-thread 100 (less sensitive to other work on the machine than the wall times), and the 2-thread fleet."""
    one = time_compiled(module, 1, seconds)[0]
    hundred, _, cpu = time_compiled(module, 100, seconds)
    two, two_fleet, _ = time_compiled(module, 100, seconds, threads=2)
    return (one, hundred, two, cpu), two_fleet


def best_timings(modules, seconds, repeats):
    """timings() of each module (None: skipped), best of `repeats` per figure, the modules taking turns; and the
    first module's 2-thread fleet."""
    best = [None] * len(modules)
    two = None
    for _ in range(repeats):
        for i, module in enumerate(modules):
            if module is None:
                continue
            walls, fleet_two = timings(module, seconds)
            best[i] = walls if best[i] is None else tuple(map(min, best[i], walls))
            two = fleet_two if i == 0 else two
    return best, two


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--seconds', type=float, default=2.0, help='simulated seconds per timing')
    parser.add_argument('--baseline-commit', default=BASELINE_COMMIT,
                        help='commit whose robot_sim/dynamics.py is timed as the baseline')
    parser.add_argument('--repeats', type=int, default=3, help='each timing is the best of this many')
    parser.add_argument('--locate-events', action=argparse.BooleanOptionalAction, default=None,
                        help='the shipped integrator with or without its contact <-> flight switches located '
                             f'inside the step (default: robot_sim.dynamics.LOCATE_EVENTS = {d.LOCATE_EVENTS})')
    args = parser.parse_args(argv)
    if args.locate_events is not None:
        d.LOCATE_EVENTS = args.locate_events  # the fleets made below read it
    seconds = args.seconds
    print(f'dt={DEFAULT_DT} s, simulated {seconds} s per run, 500 Vpp 160 Hz square, tethered on paper; '
          f'locate_events={d.LOCATE_EVENTS}; load average {" ".join(f"{v:.2f}" for v in os.getloadavg())}')
    labels = ('1 robot:   ', '100 robots:', '100 robots:')
    notes = ('', ' (1 thread)', ' (2 threads)')
    (shipped, baseline), two = best_timings([d, baseline_module(args.baseline_commit)], seconds,
                                            max(1, args.repeats))
    for i, (label, note) in enumerate(zip(labels, notes)):
        line = f'compiled, {label} {shipped[i]:.3f} s wall -> {seconds / shipped[i]:.1f}x real time{note}'
        if baseline is not None:
            line += (f'; baseline {args.baseline_commit}: {seconds / baseline[i]:.1f}x, shipped/baseline speed '
                     f'{baseline[i] / shipped[i]:.2f}')
        print(line)
    line = f'compiled, 100 robots, 1 thread: {shipped[3]:.1f} ns CPU per robot-step'
    if baseline is not None:
        line += f'; baseline {args.baseline_commit}: {baseline[3]:.1f} ns, ratio {baseline[3] / shipped[3]:.2f}'
    print(line)
    one_thread = fleet(d, 100)
    one_thread.advance(int(round(seconds / DEFAULT_DT)))
    print(f'2 threads vs 1: pose mismatch after {seconds} s: '
          f'{np.abs(two.state[:, :3] - one_thread.state[:, :3]).max():.1e} m')
    # The numpy implementation is slow: time it over a shorter stretch and scale. Both agree to rounding, and
    # the Stribeck slope near a sticking foot amplifies rounding within milliseconds (docs/model.md "Time
    # step"), so the trajectories are compared after COMPARE_STEPS steps.
    numpy_seconds = min(seconds, 0.005)
    steps = int(round(numpy_seconds / DEFAULT_DT))
    for n, compiled_wall in ((1, shipped[0]), (100, shipped[1])):
        f = fleet(d, n)
        start = time.perf_counter()
        numpy_advance(f.state, f.contact, f.phase, f.commands, f.params, f.dt, steps)
        wall = time.perf_counter() - start
        numpy_state, _ = numpy_advance(f.state, f.contact, f.phase, f.commands, f.params, f.dt, COMPARE_STEPS)
        f.advance(COMPARE_STEPS)
        mismatch = np.abs(numpy_state - f.state).max(axis=0) / np.maximum(np.abs(f.state).max(axis=0), 1e-300)
        print(f'numpy,    {n:3d} robot(s): {numpy_seconds / wall:.3f}x real time; compiled is '
              f'{wall / (compiled_wall * numpy_seconds / seconds):.0f}x faster (largest relative state mismatch '
              f'after {COMPARE_STEPS} steps: {mismatch.max():.1e})')
    compare_events()
    print(f'load average at the end {" ".join(f"{v:.2f}" for v in os.getloadavg())}')
    print(f'real_time_factor={seconds / shipped[0]:.1f}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
