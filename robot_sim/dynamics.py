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
from concurrent.futures import ThreadPoolExecutor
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


# exp on the robot axis without a libm call, so the loop over robots compiles to SIMD: ln 2 split in a part with
# zero low bits (k * LN2_HI is exact) and the rest (Cody-Waite), a Taylor polynomial on |y| <= ln2/2, and 2^-k.
_LN2_HI = 6.93147180369123816490e-01
_LN2_LO = 1.90821492927058770002e-10
# Arguments are clamped to this (exp(-40) < 1e-17, below a rounding of every sum it enters).
_EXP_ARGUMENT_MAX = 40.0
# Taylor coefficients 1/k! of e^y - 1 for k = 1..13: |y| <= ln2/2 leaves a remainder below 1e-17 relative.
_TAYLOR = tuple(1.0 / math.factorial(k) for k in range(1, 14))


# A bound that no state reaches (fastmath assumes no infinities, so not inf).
_HUGE = 1e300


@numba.njit(cache=True, fastmath=True, inline='always')
def _larger(a, b):
    """max(a, b) as one select (the builtin's generic lowering branches, which stops vectorization)."""
    return a if a > b else b


@numba.njit(cache=True, fastmath=True, inline='always')
def _smaller(a, b):
    """min(a, b) as one select."""
    return a if a < b else b


@numba.njit(cache=True, fastmath=True, error_model='numpy', inline='always')
def _expm1_neg(t):
    """exp(-t) - 1 for 0 <= t <= _EXP_ARGUMENT_MAX, accurate to a few ulp also near t = 0 (no cancellation)."""
    k = np.floor(t * (1.0 / math.log(2.0)) + 0.5)
    y = -((t - k * _LN2_HI) - k * _LN2_LO)
    # Estrin's scheme (pairs, then powers of y^2): a short dependency chain, unlike Horner's 13 steps.
    y2 = y * y
    y4 = y2 * y2
    y8 = y4 * y4
    c = _TAYLOR
    low = (c[0] + y * c[1]) + y2 * (c[2] + y * c[3]) + y4 * ((c[4] + y * c[5]) + y2 * (c[6] + y * c[7]))
    high = (c[8] + y * c[9]) + y2 * (c[10] + y * c[11]) + y4 * c[12]
    q = y * (low + y8 * high)
    # 2^-k, 0 <= k <= 58, from the bits of k in floating point (exact: powers of two), without an integer
    # conversion or a table lookup (which would stop vectorization).
    scale = 1.0
    for bit in (32.0, 16.0, 8.0, 4.0, 2.0, 1.0):
        has_bit = k >= bit
        scale *= 2.0 ** -bit if has_bit else 1.0
        k -= bit if has_bit else 0.0
    return scale * q + (scale - 1.0)


@numba.njit(cache=True, fastmath=True, error_model='numpy', inline='always')
def _friction_coefficient(normal, vx, vy, friction):
    """c with f = -c v for Eq. 22: N (mu_d + (mu_s - mu_d) exp(-(|v|/v_s)^2)) tanh(k_t |v|) / |v|, with the
    limit k_t of tanh(k_t s)/s at s = 0 (normal >= 0); friction = (mu_s, mu_d, v_s, p, k_t), p = 2 (the
    caller checks). Branch-free, so it vectorizes over robots."""
    mu_static, mu_dynamic, stribeck_v, _, kt = friction
    slip = math.sqrt(vx * vx + vy * vy)
    ratio = slip / stribeck_v
    mu = mu_dynamic + (mu_static - mu_dynamic) * (1.0 + _expm1_neg(_smaller(ratio * ratio, _EXP_ARGUMENT_MAX)))
    # tanh(x) = -expm1(-2x) / (2 + expm1(-2x)), x >= 0; tanh(k_t eps)/eps equals k_t in double precision.
    slip = _larger(slip, SLIP_EPSILON)
    e = _expm1_neg(_smaller(2.0 * kt * slip, _EXP_ARGUMENT_MAX))
    return normal * mu * -e / ((2.0 + e) * slip)


@numba.njit(cache=True, fastmath=True, error_model='numpy', inline='always')
def _friction_coefficient_scalar(normal, vx, vy, friction):
    """_friction_coefficient for a robot outside a full SIMD block: the same law, with branches that skip exp
    and tanh where they equal their limits, which is faster for a robot computed alone."""
    mu_static, mu_dynamic, stribeck_v, exponent, kt = friction
    if normal <= 0.0:
        return 0.0
    slip = math.sqrt(vx * vx + vy * vy)
    ratio = slip / stribeck_v
    # The common exponent 2 without a pow call: this runs four times a step.
    stribeck = ratio * ratio if exponent == 2.0 else ratio ** exponent
    # exp and tanh only where they differ from their limits in double precision (exp(-40) < 1e-17, and
    # tanh(x) rounds to 1 for x > 19): a sliding foot, the common case, then costs no transcendental call.
    mu = mu_dynamic
    if stribeck < 40.0:
        mu += (mu_static - mu_dynamic) * math.exp(-stribeck)
    if slip < SLIP_EPSILON:
        return normal * mu * kt
    regularized = kt * slip
    if regularized > 20.0:
        return normal * mu / slip
    return normal * mu * math.tanh(regularized) / slip


@numba.njit(cache=True, fastmath=True, error_model='numpy', inline='always')
def _add_point(system, bx, by, normal, slide, motion, friction, friction_coefficient):
    """Add one contact point's friction to the implicit planar system (a00, a02, a12, a22, b0, b1, b2): point
    at (bx, by) in the body frame, its normal force, its deformation velocity along the body."""
    a00, a02, a12, a22, b0, b1, b2 = system
    c, sn, vx, vy, wz = motion
    rx, ry = c * bx - sn * by, sn * bx + c * by
    dvx, dvy = c * slide, sn * slide
    # Point velocity: v_cg + omega x r + deformation velocity.
    pvx, pvy = vx - wz * ry + dvx, vy + wz * rx + dvy
    ci = friction_coefficient(normal, pvx, pvy, friction)
    return (a00 + ci, a02 - ci * ry, a12 + ci * rx, a22 + ci * (rx * rx + ry * ry), b0 - ci * dvx, b1 - ci * dvy,
            b2 - ci * (-ry * dvx + rx * dvy))


# Rows of the work array of _advance (robots along columns): the state rows STATE_*, then these.
(_W_GROUND, _W_COS_YAW, _W_SIN_YAW, _W_PHASE, _W_SUM_X, _W_SUM_Y, _W_SUM_YAW, _W_CLEARANCE, _W_ARCH_MIN,
 _W_ARCH_MAX, _W_VOLTAGE) = range(STATE_SIZE, STATE_SIZE + 11)
_WORK_SIZE = STATE_SIZE + 11
# Rows of the constants array of _advance: the parameter rows P_*, then these.
_K_HALF_VPP, _K_BIAS, _K_PHASE_STEP, _K_SQUARE, _K_RELAX, _K_COS_BETA, _K_SIN_BETA = range(
    PARAM_SIZE, PARAM_SIZE + 7)
_CONSTANTS_SIZE = PARAM_SIZE + 7
# Robots per SIMD block: 8 doubles fill an AVX-512 register (two AVX2 ones).
_LANES = 8


@numba.njit(cache=True, fastmath=True, error_model='numpy', inline='always')
def _step_robot(w, k, block, lane, dt, friction_coefficient):
    """One step of the robot in lane `lane` of block `block` of the work rows w and constant rows k. Both the
    contact and the aerial update are computed and one is selected, with no branch, so the loop over robots
    compiles to SIMD. friction_coefficient is _friction_coefficient (SIMD) or _friction_coefficient_scalar."""
    mass, inertia = k[block, P_MASS, lane], k[block, P_INERTIA, lane]
    kb, db = k[block, P_KB, lane], k[block, P_DB, lane]
    h0, arch_l, leg = k[block, P_ARCH_REST, lane], k[block, P_ARCH_HALF_LENGTH, lane], k[block, P_LEG_HEIGHT, lane]
    arch_lo, arch_hi = ARCH_MIN_FRACTION * arch_l, ARCH_MAX_FRACTION * arch_l
    z, vx, vy = w[block, STATE_Z, lane], w[block, STATE_VX, lane], w[block, STATE_VY, lane]
    wz, vz = w[block, STATE_YAW_RATE, lane], w[block, STATE_VZ, lane]
    c, sn = w[block, _W_COS_YAW, lane], w[block, _W_SIN_YAW, lane]
    voltage = w[block, _W_VOLTAGE, lane]
    f_act = k[block, P_PE, lane] * voltage
    # Contact: the feet stand, h = z - leg; the robot leaves the ground when the pads' total normal force < 0.
    arch = z - leg
    f_s = kb * (h0 - arch) - f_act - db * vz
    # Squares multiplied out: numba's ** is a loop, which stops vectorization.
    left, right = voltage + k[block, _K_BIAS, lane], voltage - k[block, _K_BIAS, lane]
    adhesion_left = k[block, P_ADHESION, lane] * (left * left)
    adhesion_right = k[block, P_ADHESION, lane] * (right * right)
    # & and | rather than and/or: no short-circuit branch, so the loop stays branch-free.
    ground = (w[block, _W_GROUND, lane] > 0.5) & (f_s + adhesion_left + adhesion_right >= 0.0)
    front_share = 0.25 * f_s if f_s >= 0.0 else 0.5 * f_s
    rear_normal = _larger(0.25 * f_s, 0.0)
    h = _smaller(_larger(arch, arch_lo), arch_hi)
    span = math.sqrt(arch_l * arch_l - h * h)
    # Eqs. 9-10: foot velocities along the body from the arch's rise (contraction moves the front pads back and
    # the rear legs forward).
    front_slide = -(h / span) * (1.0 + leg / h) * vz
    rear_slide = (h / span) * vz
    # Eqs. 11, 13: c_tf sin(arccos(h/Arc_l) - beta), expanded (sin(arccos(q)) = span/Arc_l).
    front_x = (k[block, P_CTF, lane] * (span * k[block, _K_COS_BETA, lane] - h * k[block, _K_SIN_BETA, lane]) / arch_l
               + k[block, P_BODY_SHIFT_X, lane])
    rear_x = -front_x - k[block, P_REAR_OFFSET, lane] + 2.0 * k[block, P_BODY_SHIFT_X, lane]
    # Implicit planar update: (M/dt + sum c_i J_i^T J_i) v' = M v/dt - sum c_i J_i^T v_def_i, summed over the
    # points 1 (left pad), 4 (right pad), 2 (left rear), 3 (right rear), written out (no loop: the robot loop
    # must be the innermost one to vectorize).
    friction = (k[block, P_MU_STATIC, lane], k[block, P_MU_DYNAMIC, lane], k[block, P_STRIBECK_V, lane],
                k[block, P_STRIBECK_EXP, lane], k[block, P_KT, lane])
    pad_lateral, rear_lateral = k[block, P_PAD_LATERAL, lane], k[block, P_REAR_LATERAL, lane]
    motion = (c, sn, vx, vy, wz)
    a00 = mass / dt
    a22 = inertia / dt
    system = (a00, 0.0, 0.0, a22, a00 * vx, a00 * vy, a22 * wz)
    system = _add_point(system, front_x, pad_lateral, _larger(front_share + adhesion_left, 0.0), front_slide, motion,
                        friction, friction_coefficient)
    system = _add_point(system, front_x, -pad_lateral, _larger(front_share + adhesion_right, 0.0), front_slide,
                        motion, friction, friction_coefficient)
    system = _add_point(system, rear_x, rear_lateral, rear_normal, rear_slide, motion, friction, friction_coefficient)
    system = _add_point(system, rear_x, -rear_lateral, rear_normal, rear_slide, motion, friction, friction_coefficient)
    a00, a02, a12, a22, b0, b1, b2 = system
    # a11 = a00 (both get every c_i) and a01 = 0 (no point couples x and y).
    a11, a01 = a00, 0.0
    # Solve the symmetric 3x3 system by cofactors.
    c00 = a11 * a22 - a12 * a12
    c01 = a02 * a12 - a01 * a22
    c02 = a01 * a12 - a02 * a11
    det = a00 * c00 + a01 * c01 + a02 * c02
    c11 = a00 * a22 - a02 * a02
    c12 = a01 * a02 - a00 * a12
    c22 = a00 * a11 - a01 * a01
    contact_vz = vz + dt * (f_s / mass - GRAVITY)
    contact_z = z + dt * contact_vz
    contact_arch = contact_z - leg
    # The body cannot fold flat through the ground (or over-extend): it stops at the bound.
    folded, stretched = contact_arch < arch_lo, contact_arch > arch_hi
    contact_arch = _smaller(_larger(contact_arch, arch_lo), arch_hi)
    contact_z = leg + contact_arch if folded | stretched else contact_z
    contact_vz = _smaller(_larger(contact_vz, 0.0 if folded else -_HUGE), 0.0 if stretched else _HUGE)
    # Aerial: free fall; the massless feet relax the arch towards h0 - f_act/kb exactly over the step.
    aerial_vz = vz - dt * GRAVITY
    aerial_z = z + dt * aerial_vz
    rest = h0 - f_act / kb
    relaxed = rest + (w[block, STATE_ARCH, lane] - rest) * k[block, _K_RELAX, lane]
    aerial_arch = _smaller(_larger(relaxed, arch_lo), arch_hi)
    lands = aerial_z - leg - aerial_arch <= 0.0
    aerial_z = leg + aerial_arch if lands else aerial_z
    # Solved unconditionally: a division left inside a branch keeps the branch.
    contact_vx = (c00 * b0 + c01 * b1 + c02 * b2) / det
    contact_vy = (c01 * b0 + c11 * b1 + c12 * b2) / det
    contact_wz = (c02 * b0 + c12 * b1 + c22 * b2) / det
    vx = contact_vx if ground else vx
    vy = contact_vy if ground else vy
    wz = contact_wz if ground else wz
    vz = contact_vz if ground else aerial_vz
    z = contact_z if ground else aerial_z
    arch = contact_arch if ground else aerial_arch
    airborne = not (ground | lands)
    # Every row is read above and written once below, unconditionally (a conditional store would branch).
    w[block, _W_CLEARANCE, lane] = _larger(w[block, _W_CLEARANCE, lane], z - leg - arch if airborne else -_HUGE)
    w[block, _W_GROUND, lane] = 0.0 if airborne else 1.0
    w[block, _W_ARCH_MIN, lane] = _smaller(w[block, _W_ARCH_MIN, lane], arch)
    w[block, _W_ARCH_MAX, lane] = _larger(w[block, _W_ARCH_MAX, lane], arch)
    x = w[block, STATE_X, lane] + dt * vx
    y = w[block, STATE_Y, lane] + dt * vy
    yaw = w[block, STATE_YAW, lane] + dt * wz
    w[block, STATE_X, lane], w[block, STATE_Y, lane], w[block, STATE_YAW, lane] = x, y, yaw
    w[block, STATE_Z, lane], w[block, STATE_VX, lane], w[block, STATE_VY, lane] = z, vx, vy
    w[block, STATE_YAW_RATE, lane], w[block, STATE_VZ, lane], w[block, STATE_ARCH, lane] = wz, vz, arch
    # Turn (cos yaw, sin yaw) by this step's angle instead of calling cos and sin: the series is exact to
    # ~turn^4/24 (< 1e-17 at gait yaw rates) and the first-order renormalization keeps the length at 1.
    turn = dt * wz
    cos_turn, sin_turn = 1.0 - 0.5 * turn * turn, turn * (1.0 - turn * turn / 6.0)
    c, sn = c * cos_turn - sn * sin_turn, sn * cos_turn + c * sin_turn
    norm = 0.5 * (3.0 - (c * c + sn * sn))
    w[block, _W_COS_YAW, lane], w[block, _W_SIN_YAW, lane] = c * norm, sn * norm
    w[block, _W_SUM_X, lane] += x
    w[block, _W_SUM_Y, lane] += y
    w[block, _W_SUM_YAW, lane] += yaw


@numba.njit(cache=True, fastmath=True, error_model='numpy', nogil=True)
def _advance(state, contact, phase, commands, params, dt, n_steps, sample_steps, samples, extremes, lanes):
    """Advance every robot by n_steps of dt; write the mean (x, y, yaw) of each window of sample_steps; raise
    extremes (EXTREME_*) to the highest foot clearance and the widest arch range reached.

    One robot's contact step is a chain of dependent square roots and divisions; the robots are independent,
    so they run side by side in SIMD lanes: blocks of _LANES robots, rows (work w, constants k) of _LANES
    values each, so that the compiler sees rows a constant stride apart and vectorizes the loop over lanes.
    Lanes past the last robot repeat it and are never written back."""
    n = state.shape[0]
    blocks = (n + _LANES - 1) // _LANES
    k = np.empty((blocks, _CONSTANTS_SIZE, _LANES))
    w = np.zeros((blocks, _WORK_SIZE, _LANES))
    for index in range(blocks * _LANES):
        block, lane, r = index // _LANES, index % _LANES, min(index, n - 1)
        p, cmd = params[r], commands[r]
        k[block, :PARAM_SIZE, lane] = p
        if cmd[CMD_ENABLE] > 0.5:
            k[block, _K_HALF_VPP, lane] = 0.5 * cmd[CMD_VPP]
            k[block, _K_BIAS, lane] = cmd[CMD_BIAS]
            k[block, _K_PHASE_STEP, lane] = 2.0 * math.pi * cmd[CMD_FREQ] * dt
        else:
            k[block, _K_HALF_VPP, lane] = k[block, _K_BIAS, lane] = k[block, _K_PHASE_STEP, lane] = 0.0
        k[block, _K_SQUARE, lane] = cmd[CMD_SQUARE]
        k[block, _K_RELAX, lane] = math.exp(-dt * p[P_KB] / p[P_DB])
        k[block, _K_COS_BETA, lane], k[block, _K_SIN_BETA, lane] = math.cos(p[P_BETA]), math.sin(p[P_BETA])
        w[block, :STATE_SIZE, lane] = state[r]
        w[block, _W_GROUND, lane] = 1.0 if contact[r] > 0 else 0.0
        w[block, _W_COS_YAW, lane] = math.cos(state[r, STATE_YAW])
        w[block, _W_SIN_YAW, lane] = math.sin(state[r, STATE_YAW])
        w[block, _W_PHASE, lane] = phase[r]
        w[block, _W_CLEARANCE, lane] = extremes[r, EXTREME_CLEARANCE]
        w[block, _W_ARCH_MIN, lane] = extremes[r, EXTREME_ARCH_MIN]
        w[block, _W_ARCH_MAX, lane] = extremes[r, EXTREME_ARCH_MAX]
    # Blocks are independent: each runs its whole time loop (its rows stay in L1).
    for block in range(blocks):
        block_lanes = min(_LANES, n - block * _LANES)
        # The vectorized friction law has the Gaussian Stribeck exponent 2 of every preset built in.
        vectorized = block_lanes == _LANES
        for lane in range(_LANES):
            vectorized = vectorized and k[block, P_STRIBECK_EXP, lane] == 2.0
        sample = 0
        for step in range(n_steps):
            # The drive (a sin call for sine robots) stays out of the vectorized loop.
            for lane in range(_LANES):
                w[block, _W_VOLTAGE, lane] = k[block, _K_HALF_VPP, lane] * _drive(w[block, _W_PHASE, lane],
                                                                                  k[block, _K_SQUARE, lane])
                next_phase = w[block, _W_PHASE, lane] + k[block, _K_PHASE_STEP, lane]
                w[block, _W_PHASE, lane] = next_phase - 2.0 * math.pi if next_phase > 2.0 * math.pi else next_phase
            if vectorized:
                for lane in range(lanes):
                    _step_robot(w, k, block, lane, dt, _friction_coefficient)
            else:
                for lane in range(block_lanes):
                    _step_robot(w, k, block, lane, dt, _friction_coefficient_scalar)
            if (step + 1) % sample_steps == 0 and sample < samples.shape[1]:
                for lane in range(min(_LANES, n - block * _LANES)):
                    r = block * _LANES + lane
                    samples[r, sample, 0] = w[block, _W_SUM_X, lane] / sample_steps
                    samples[r, sample, 1] = w[block, _W_SUM_Y, lane] / sample_steps
                    samples[r, sample, 2] = w[block, _W_SUM_YAW, lane] / sample_steps
                for lane in range(_LANES):
                    w[block, _W_SUM_X, lane] = w[block, _W_SUM_Y, lane] = w[block, _W_SUM_YAW, lane] = 0.0
                sample += 1
    for r in range(n):
        block, lane = r // _LANES, r % _LANES
        state[r] = w[block, :STATE_SIZE, lane]
        contact[r] = 1 if w[block, _W_GROUND, lane] > 0.5 else 0
        phase[r] = w[block, _W_PHASE, lane]
        extremes[r, EXTREME_CLEARANCE] = w[block, _W_CLEARANCE, lane]
        extremes[r, EXTREME_ARCH_MIN] = w[block, _W_ARCH_MIN, lane]
        extremes[r, EXTREME_ARCH_MAX] = w[block, _W_ARCH_MAX, lane]


class Fleet:
    """N robots integrated together. Arrays are public for speed; shapes: state (N, STATE_SIZE), contact (N,),
    phase (N,), commands (N, COMMAND_SIZE), params (N, PARAM_SIZE), extremes (N, 3) (columns EXTREME_*).

    The integrator is fixed-step (default 1e-5 s, the converged step at 160 Hz; see docs/model.md).
    """

    def __init__(self, params: np.ndarray, dt: float = 1e-5, initial_state: np.ndarray = None, threads: int = 1):
        """threads > 1 splits the robots into that many groups of whole SIMD blocks, integrated at once on
        threads (the compiled integrator releases the GIL)."""
        self.params = np.ascontiguousarray(np.atleast_2d(params), dtype=np.float64)
        self.dt = float(dt)
        self.threads = max(1, int(threads))
        self._pool = ThreadPoolExecutor(self.threads) if self.threads > 1 else None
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

        def advance_rows(rows):
            _advance(self.state[rows], self.contact[rows], self.phase[rows], self.commands[rows],
                     self.params[rows], self.dt, n_steps, int(sample_steps), samples[rows], self.extremes[rows],
                     _LANES)

        blocks = -(-self.size // _LANES)
        groups = min(self.threads, blocks)
        if groups == 1:
            advance_rows(slice(None))
        else:
            edges = [round(i * blocks / groups) * _LANES for i in range(groups)] + [self.size]
            list(self._pool.map(advance_rows, [slice(a, b) for a, b in zip(edges[:-1], edges[1:])]))
        return samples

    def poses(self) -> np.ndarray:
        """(N, 3): x, y, yaw (unwrapped) of each robot's CG."""
        return self.state[:, [STATE_X, STATE_Y, STATE_YAW]].copy()
