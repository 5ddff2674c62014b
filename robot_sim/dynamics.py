"""The 4-DOF piecewise dynamics of the paper's Section 6 (Eqs. 5-24), vectorized over N robots.

Pure numpy + numba, no ROS. Every interpretation of the printed equations is explained in docs/model.md;
the short version:

* u(t) is a unit signal (sine, or square = sign of the sine); the voltage on the body is U = Vpp/2 * u.
* f_act = pe * U (Eq. 6); pe < 0 in the presets, the one sign with which a negative bias turns left.
* Contact phase: the feet stand on the ground, the arch height is h = z - leg_height and the spring-damper-
  actuator force on the CG is f_s = kb (h0 - h) - f_act - db dz/dt (Eq. 14); m d2z/dt2 = f_s - m g (Eq. 15
  and Eq. 24 with the force where the printed matrix has f_s/m - g).
* Normal forces Eqs. 16-21 with U in volts; a pad's normal force is clipped at 0 (a pad that is being
  pulled off carries no friction); the robot leaves the ground when their sum f_s + E_1 + E_4 < 0.
* Aerial phase: the CG falls freely (Eq. 7); the feet are massless, so the spring-damper-actuator carries no
  force and the arch relaxes as db dh/dt = kb (h0 - h) - f_act (Eq. 8 integrated once), solved exactly over a
  step. Touch-down when the foot height z - leg_height - h reaches 0.
* Point velocities Eqs. 9-10 with omega x r as a real cross product; friction Eq. 22 with tanh(k_t |v_i|);
  yaw torque Eq. 23; planar translation and yaw from Eq. 24.
* The friction is integrated semi-implicitly (its coefficient taken at the current velocity, the velocity
  solved implicitly), so sticking feet neither chatter nor go unstable at the regularization's stiff slope.

State per robot (rows of `state`, columns STATE_*): x, y, yaw (unwrapped), z, vx, vy, yaw rate, vz, arch
height; plus a contact flag and the drive phase. Parameters per robot (rows of `params`, columns P_*) come from
`params_row(robot, substrate)`, so robots on different substrates or with different presets share one call.
Commands per robot (rows of `commands`, columns CMD_*): Vpp [V], frequency [Hz], bias [V], square (1) or
sine (0), enable (1/0).
"""
import math
from dataclasses import dataclass

import numba
import numpy as np

GRAVITY = 9.81  # m/s^2
VACUUM_PERMITTIVITY = 8.8541878128e-12  # F/m

# State columns.
STATE_X, STATE_Y, STATE_YAW, STATE_Z, STATE_VX, STATE_VY, STATE_YAW_RATE, STATE_VZ, STATE_ARCH = range(9)
STATE_SIZE = 9

# Command columns.
CMD_VPP, CMD_FREQ, CMD_BIAS, CMD_SQUARE, CMD_ENABLE = range(5)
COMMAND_SIZE = 5

# The commands the model is meant for, inclusive: the paper drives 0-500 Vpp and biases up to +-250 V at
# 100-450 Hz; the limits leave headroom and keep >= 100 steps per drive period at the default 1e-5 s step.
COMMAND_RANGE = {'vpp': (0.0, 800.0), 'freq_hz': (0.0, 1000.0), 'bias_v': (-400.0, 400.0)}

# Parameter columns (all SI).
(P_MASS, P_INERTIA, P_KB, P_DB, P_PE, P_ARCH_REST, P_ARCH_HALF_LENGTH, P_LEG_HEIGHT, P_CTF, P_BETA,
 P_REAR_OFFSET, P_PAD_LATERAL, P_REAR_LATERAL, P_ADHESION, P_MU_STATIC, P_MU_DYNAMIC, P_STRIBECK_V,
 P_STRIBECK_EXP, P_KT, P_BODY_SHIFT_X) = range(20)
PARAM_SIZE = 20

# The arch stays between these fractions of its half length: the geometry (Eqs. 9-13) has no meaning for a
# flat or a folded body, and a bound keeps sqrt(Arc_l^2 - h^2) away from 0 whatever the command.
ARCH_MIN_FRACTION = 0.05
ARCH_MAX_FRACTION = 0.95
# Columns of Fleet.extremes: the highest foot clearance above the ground in flight (the hop height) and the
# lowest and highest arch height, since the last reset_extremes. The fit bounds the hop with them.
EXTREME_CLEARANCE, EXTREME_ARCH_MIN, EXTREME_ARCH_MAX = range(3)
# Below this slip speed [m/s] tanh(k_t s)/s is replaced by its limit k_t (0/0 otherwise).
SLIP_EPSILON = 1e-12


@dataclass(frozen=True)
class RobotParams:
    """A robot's physical parameters (SI). See config/robots/*.yaml for the reasons behind each value."""
    body_length_m: float
    body_width_m: float
    mass_kg: float                       # body mass
    payload_mass_kg: float               # carried on top of the body, counted in mass and inertia
    payload_offset_m: float              # payload position ahead of the body centre (Fig. S15A)
    resonance_hz: float                  # the spring kb is set to give this with the total mass
    damping_ratio: float                 # db = 2 zeta sqrt(kb m)
    actuator_coefficient_n_per_v: float  # pe of Eq. 6 (signed)
    arch_rest_height_m: float            # Arc_h0
    arch_half_length_m: float            # Arc_l
    leg_height_m: float                  # Leg_z
    pad_forward_m: float                 # front pad centre ahead of the CG at rest (Table S2's y)
    pad_lateral_m: float                 # front pad centre beside the centre line (Table S2's x)
    rear_forward_m: float                # rear leg contact point behind the CG at rest
    rear_lateral_m: float                # rear leg outer point beside the centre line
    pad_radius_m: float                  # footpad radius (Fig. S12)
    pad_dielectric_thickness_m: float    # d of Eqs. 16-20
    pad_relative_permittivity: float     # epsilon_r of Eqs. 16-20

    @property
    def total_mass_kg(self) -> float:
        return self.mass_kg + self.payload_mass_kg


@dataclass(frozen=True)
class SubstrateParams:
    """The friction law of Eq. 22 between the robot's feet and one ground."""
    static_friction: float       # mu_s
    dynamic_friction: float      # mu_d
    stribeck_velocity_m_s: float  # v_s
    stribeck_exponent: float     # p
    friction_slope_s_per_m: float  # k_t
    adhesion_factor: float       # electroadhesion relative to the ideal parallel plate of Eqs. 16-20


def params_row(robot: RobotParams, substrate: SubstrateParams) -> np.ndarray:
    """The flat parameter vector (length PARAM_SIZE) the integrator reads for one robot on one substrate."""
    mass = robot.total_mass_kg
    kb = mass * (2.0 * math.pi * robot.resonance_hz) ** 2
    db = 2.0 * robot.damping_ratio * math.sqrt(kb * mass)
    # The payload moves the CG forward; the contact points are measured from the body centre, so they shift
    # back by the CG's offset.
    body_shift = -robot.payload_offset_m * robot.payload_mass_kg / mass
    length, width = robot.body_length_m, robot.body_width_m
    inertia = (robot.mass_kg * (length ** 2 + width ** 2) / 12.0
               + robot.payload_mass_kg * (robot.payload_offset_m + body_shift) ** 2
               + robot.mass_kg * body_shift ** 2)
    # Eqs. 11 and 13: r_11 = c_tf sin(arccos(h/Arc_l) - beta). c_tf and beta are chosen so that at rest the
    # pad is pad_forward_m ahead and leg + arch height below the CG, which makes Eq. 11's derivative agree
    # with Eq. 9's velocity factor (1 + Leg_z/h) h / sqrt(Arc_l^2 - h^2) at rest.
    h0, arch_l, leg = robot.arch_rest_height_m, robot.arch_half_length_m, robot.leg_height_m
    ctf = math.hypot(robot.pad_forward_m, h0 + leg)
    phi0 = math.atan2(robot.pad_forward_m, h0 + leg)
    beta = math.acos(h0 / arch_l) - phi0
    rear_offset = robot.rear_forward_m - robot.pad_forward_m  # Eq. 12: r_21 = -r_11 - r_rear
    pad_area = math.pi * robot.pad_radius_m ** 2
    adhesion = (0.5 * pad_area * VACUUM_PERMITTIVITY * robot.pad_relative_permittivity
                / robot.pad_dielectric_thickness_m ** 2) * substrate.adhesion_factor
    row = np.zeros(PARAM_SIZE)
    row[P_MASS] = mass
    row[P_INERTIA] = inertia
    row[P_KB] = kb
    row[P_DB] = db
    row[P_PE] = robot.actuator_coefficient_n_per_v
    row[P_ARCH_REST] = h0
    row[P_ARCH_HALF_LENGTH] = arch_l
    row[P_LEG_HEIGHT] = leg
    row[P_CTF] = ctf
    row[P_BETA] = beta
    row[P_REAR_OFFSET] = rear_offset
    row[P_PAD_LATERAL] = robot.pad_lateral_m
    row[P_REAR_LATERAL] = robot.rear_lateral_m
    row[P_ADHESION] = adhesion
    row[P_MU_STATIC] = substrate.static_friction
    row[P_MU_DYNAMIC] = substrate.dynamic_friction
    row[P_STRIBECK_V] = substrate.stribeck_velocity_m_s
    row[P_STRIBECK_EXP] = substrate.stribeck_exponent
    row[P_KT] = substrate.friction_slope_s_per_m
    row[P_BODY_SHIFT_X] = body_shift
    return row


def rest_state(params: np.ndarray, x=0.0, y=0.0, yaw=0.0) -> np.ndarray:
    """State rows (N, STATE_SIZE) of robots standing still in contact, the spring carrying their weight."""
    params = np.atleast_2d(params)
    n = params.shape[0]
    state = np.zeros((n, STATE_SIZE))
    arch = params[:, P_ARCH_REST] - params[:, P_MASS] * GRAVITY / params[:, P_KB]
    state[:, STATE_X] = x
    state[:, STATE_Y] = y
    state[:, STATE_YAW] = yaw
    state[:, STATE_ARCH] = arch
    state[:, STATE_Z] = params[:, P_LEG_HEIGHT] + arch
    return state


@numba.njit(cache=True, fastmath=True)
def _drive(phase, square):
    """The unit drive signal at a phase in [0, 2 pi]: sin, or its sign (read off the phase: no sin call)."""
    if square > 0.5:
        if phase == 0.0:
            return 0.0
        # sin(math.pi) is +1.2e-16 in double precision, so the positive half ends at pi inclusive.
        return 1.0 if phase <= math.pi else -1.0
    return math.sin(phase)


@numba.njit(cache=True, fastmath=True)
def _friction_coefficient(normal, vx, vy, p):
    """c with f = -c v for Eq. 22: N (mu_d + (mu_s - mu_d) exp(-(|v|/v_s)^p)) tanh(k_t |v|) / |v|."""
    if normal <= 0.0:
        return 0.0
    slip = math.sqrt(vx * vx + vy * vy)
    ratio = slip / p[P_STRIBECK_V]
    # The common exponent 2 without a pow call: this runs four times a step.
    stribeck = ratio * ratio if p[P_STRIBECK_EXP] == 2.0 else ratio ** p[P_STRIBECK_EXP]
    # exp and tanh only where they differ from their limits in double precision (exp(-40) < 1e-17, and
    # tanh(x) rounds to 1 for x > 19): a sliding foot, the common case, then costs no transcendental call.
    mu = p[P_MU_DYNAMIC]
    if stribeck < 40.0:
        mu += (p[P_MU_STATIC] - p[P_MU_DYNAMIC]) * math.exp(-stribeck)
    if slip < SLIP_EPSILON:
        return normal * mu * p[P_KT]
    regularized = p[P_KT] * slip
    if regularized > 20.0:
        return normal * mu / slip
    return normal * mu * math.tanh(regularized) / slip


@numba.njit(cache=True, fastmath=True)
def _advance_robot(s, contact, phase, cmd, p, dt, n_steps, sample_steps, samples, extremes):
    """Advance one robot by n_steps of dt; write the mean (x, y, yaw) of each window of sample_steps; raise
    extremes (EXTREME_*) to the highest foot clearance and the widest arch range reached."""
    mass, inertia, kb, db, pe = p[P_MASS], p[P_INERTIA], p[P_KB], p[P_DB], p[P_PE]
    h0, arch_l, leg = p[P_ARCH_REST], p[P_ARCH_HALF_LENGTH], p[P_LEG_HEIGHT]
    arch_lo, arch_hi = ARCH_MIN_FRACTION * arch_l, ARCH_MAX_FRACTION * arch_l
    enabled = cmd[CMD_ENABLE] > 0.5
    half_vpp = 0.5 * cmd[CMD_VPP] if enabled else 0.0
    bias = cmd[CMD_BIAS] if enabled else 0.0
    phase_step = 2.0 * math.pi * cmd[CMD_FREQ] * dt if enabled else 0.0
    relax = math.exp(-dt * kb / db)
    cos_beta, sin_beta = math.cos(p[P_BETA]), math.sin(p[P_BETA])
    x, y, yaw, z = s[STATE_X], s[STATE_Y], s[STATE_YAW], s[STATE_Z]
    vx, vy, wz, vz, arch = s[STATE_VX], s[STATE_VY], s[STATE_YAW_RATE], s[STATE_VZ], s[STATE_ARCH]
    on_ground = contact[0] > 0
    ph = phase[0]
    c, sn = math.cos(yaw), math.sin(yaw)
    clearance_max = extremes[EXTREME_CLEARANCE]
    arch_min, arch_max = extremes[EXTREME_ARCH_MIN], extremes[EXTREME_ARCH_MAX]
    sum_x = sum_y = sum_yaw = 0.0
    sample = 0
    f_s = adhesion_left = adhesion_right = 0.0
    # Body-frame lateral offsets of the points 1 (left pad), 4 (right pad), 2 (left rear), 3 (right rear).
    lateral = (p[P_PAD_LATERAL], -p[P_PAD_LATERAL], p[P_REAR_LATERAL], -p[P_REAR_LATERAL])
    for step in range(n_steps):
        voltage = half_vpp * _drive(ph, cmd[CMD_SQUARE])
        f_act = pe * voltage
        if on_ground:
            arch = z - leg
            f_s = kb * (h0 - arch) - f_act - db * vz
            adhesion_left = p[P_ADHESION] * (voltage + bias) ** 2
            adhesion_right = p[P_ADHESION] * (voltage - bias) ** 2
            if f_s + adhesion_left + adhesion_right < 0.0:
                on_ground = False
        if on_ground:
            if f_s >= 0.0:
                front_share, rear_normal = 0.25 * f_s, 0.25 * f_s
            else:
                front_share, rear_normal = 0.5 * f_s, 0.0
            normals = (max(front_share + adhesion_left, 0.0), max(front_share + adhesion_right, 0.0),
                       rear_normal, rear_normal)
            h = min(max(arch, arch_lo), arch_hi)
            span = math.sqrt(arch_l * arch_l - h * h)
            # Eqs. 9-10: foot velocities along the body from the arch's rise (contraction moves the front pads
            # back and the rear legs forward).
            front_slide = -(h / span) * (1.0 + leg / h) * vz
            rear_slide = (h / span) * vz
            # Eqs. 11, 13: c_tf sin(arccos(h/Arc_l) - beta), expanded (sin(arccos(q)) = span/Arc_l).
            front_x = p[P_CTF] * (span * cos_beta - h * sin_beta) / arch_l + p[P_BODY_SHIFT_X]
            rear_x = -front_x - p[P_REAR_OFFSET] + 2.0 * p[P_BODY_SHIFT_X]
            # Implicit planar update: (M/dt + sum c_i J_i^T J_i) v' = M v/dt - sum c_i J_i^T v_def_i.
            a00 = a11 = mass / dt
            a22 = inertia / dt
            a01 = a02 = a12 = 0.0
            b0, b1, b2 = a00 * vx, a11 * vy, a22 * wz
            for i in range(4):
                bx = front_x if i < 2 else rear_x
                by = lateral[i]
                slide = front_slide if i < 2 else rear_slide
                rx, ry = c * bx - sn * by, sn * bx + c * by
                dvx, dvy = c * slide, sn * slide
                # Point velocity: v_cg + omega x r + deformation velocity.
                pvx, pvy = vx - wz * ry + dvx, vy + wz * rx + dvy
                ci = _friction_coefficient(normals[i], pvx, pvy, p)
                a00 += ci
                a11 += ci
                a02 -= ci * ry
                a12 += ci * rx
                a22 += ci * (rx * rx + ry * ry)
                b0 -= ci * dvx
                b1 -= ci * dvy
                b2 -= ci * (-ry * dvx + rx * dvy)
            # Solve the symmetric 3x3 system by cofactors.
            c00 = a11 * a22 - a12 * a12
            c01 = a02 * a12 - a01 * a22
            c02 = a01 * a12 - a02 * a11
            det = a00 * c00 + a01 * c01 + a02 * c02
            c11 = a00 * a22 - a02 * a02
            c12 = a01 * a02 - a00 * a12
            c22 = a00 * a11 - a01 * a01
            vx = (c00 * b0 + c01 * b1 + c02 * b2) / det
            vy = (c01 * b0 + c11 * b1 + c12 * b2) / det
            wz = (c02 * b0 + c12 * b1 + c22 * b2) / det
            vz += dt * (f_s / mass - GRAVITY)
            z += dt * vz
            arch = z - leg
            if arch < arch_lo:  # the body cannot fold flat through the ground: it stops at the bound
                arch = arch_lo
                z = leg + arch
                vz = max(vz, 0.0)
            elif arch > arch_hi:
                arch = arch_hi
                z = leg + arch
                vz = min(vz, 0.0)
        else:
            vz -= dt * GRAVITY
            z += dt * vz
            rest = h0 - f_act / kb
            arch = rest + (arch - rest) * relax
            arch = min(max(arch, arch_lo), arch_hi)
            if z - leg - arch <= 0.0:
                on_ground = True
                z = leg + arch
        if not on_ground:
            clearance_max = max(clearance_max, z - leg - arch)
        arch_min = min(arch_min, arch)
        arch_max = max(arch_max, arch)
        x += dt * vx
        y += dt * vy
        yaw += dt * wz
        # Turn (cos yaw, sin yaw) by this step's angle instead of calling cos and sin: the series is exact to
        # ~turn^4/24 (< 1e-17 at gait yaw rates) and the first-order renormalization keeps the length at 1.
        turn = dt * wz
        cos_turn, sin_turn = 1.0 - 0.5 * turn * turn, turn * (1.0 - turn * turn / 6.0)
        c, sn = c * cos_turn - sn * sin_turn, sn * cos_turn + c * sin_turn
        norm = 0.5 * (3.0 - (c * c + sn * sn))
        c, sn = c * norm, sn * norm
        ph += phase_step
        if ph > 2.0 * math.pi:
            ph -= 2.0 * math.pi
        sum_x += x
        sum_y += y
        sum_yaw += yaw
        if (step + 1) % sample_steps == 0 and sample < samples.shape[0]:
            samples[sample, 0] = sum_x / sample_steps
            samples[sample, 1] = sum_y / sample_steps
            samples[sample, 2] = sum_yaw / sample_steps
            sum_x = sum_y = sum_yaw = 0.0
            sample += 1
    s[STATE_X], s[STATE_Y], s[STATE_YAW], s[STATE_Z] = x, y, yaw, z
    s[STATE_VX], s[STATE_VY], s[STATE_YAW_RATE], s[STATE_VZ], s[STATE_ARCH] = vx, vy, wz, vz, arch
    contact[0] = 1 if on_ground else 0
    phase[0] = ph
    extremes[EXTREME_CLEARANCE] = clearance_max
    extremes[EXTREME_ARCH_MIN], extremes[EXTREME_ARCH_MAX] = arch_min, arch_max


@numba.njit(cache=True, fastmath=True)
def _advance(state, contact, phase, commands, params, dt, n_steps, sample_steps, samples, extremes):
    for r in range(state.shape[0]):
        _advance_robot(state[r], contact[r:r + 1], phase[r:r + 1], commands[r], params[r], dt, n_steps,
                       sample_steps, samples[r], extremes[r])


class Fleet:
    """N robots integrated together. Arrays are public for speed; shapes: state (N, STATE_SIZE), contact (N,),
    phase (N,), commands (N, COMMAND_SIZE), params (N, PARAM_SIZE), extremes (N, 3) (columns EXTREME_*).

    The integrator is fixed-step (default 1e-5 s, the converged step at 160 Hz; see docs/model.md).
    """

    def __init__(self, params: np.ndarray, dt: float = 1e-5, initial_state: np.ndarray = None):
        self.params = np.ascontiguousarray(np.atleast_2d(params), dtype=np.float64)
        self.dt = float(dt)
        n = self.params.shape[0]
        self.initial_state = (rest_state(self.params) if initial_state is None
                              else np.array(initial_state, dtype=np.float64).reshape(n, STATE_SIZE))
        self.commands = np.zeros((n, COMMAND_SIZE))
        self.commands[:, CMD_SQUARE] = 1.0
        self.reset()

    @property
    def size(self) -> int:
        return self.params.shape[0]

    def reset(self, robots=None) -> None:
        """Put robots (indices, default all) back at their initial poses, at rest, drive phase 0."""
        if robots is None:
            self.state = self.initial_state.copy()
            self.contact = np.ones(self.size, dtype=np.int64)
            self.phase = np.zeros(self.size)
            self.extremes = np.zeros((self.size, 3))
            self.reset_extremes()
            return
        self.state[robots] = self.initial_state[robots]
        self.contact[robots] = 1
        self.phase[robots] = 0.0
        self.reset_extremes(robots)

    def reset_extremes(self, robots=None) -> None:
        """Start tracking the hop height and arch range (extremes, columns EXTREME_*) afresh."""
        rows = slice(None) if robots is None else robots
        self.extremes[rows, EXTREME_CLEARANCE] = 0.0
        self.extremes[rows, EXTREME_ARCH_MIN] = self.state[rows, STATE_ARCH]
        self.extremes[rows, EXTREME_ARCH_MAX] = self.state[rows, STATE_ARCH]

    def set_commands(self, vpp, freq, bias, square=True, enable=True, robots=None) -> None:
        """Set the drive of robots (indices, default all); scalars broadcast."""
        rows = slice(None) if robots is None else robots
        self.commands[rows, CMD_VPP] = vpp
        self.commands[rows, CMD_FREQ] = freq
        self.commands[rows, CMD_BIAS] = bias
        self.commands[rows, CMD_SQUARE] = np.asarray(square, dtype=np.float64)
        self.commands[rows, CMD_ENABLE] = np.asarray(enable, dtype=np.float64)

    def advance(self, n_steps: int, sample_steps: int = 0) -> np.ndarray:
        """Integrate n_steps; return (N, n_steps // sample_steps, 3) window means of x, y, yaw (or an empty
        array when sample_steps is 0)."""
        n_steps = int(n_steps)
        if sample_steps <= 0:
            sample_steps, n_samples = max(n_steps, 1), 0
        else:
            n_samples = n_steps // sample_steps
        samples = np.zeros((self.size, n_samples, 3))
        _advance(self.state, self.contact, self.phase, self.commands, self.params, self.dt, n_steps,
                 int(sample_steps), samples, self.extremes)
        return samples

    def poses(self) -> np.ndarray:
        """(N, 3): x, y, yaw (unwrapped) of each robot's CG."""
        return self.state[:, [STATE_X, STATE_Y, STATE_YAW]].copy()
