"""The 4-DOF piecewise dynamics of the paper's Section 6 (Eqs. 5-24), vectorized over N robots.

Pure numpy + numba, no ROS. Every interpretation of the printed equations is explained in docs/model.md;
the short version:

* u(t) is a unit signal (sine, or square = sign of the sine); the voltage on the body is U = Vpp/2 * u.
* f_act = pe * U (Eq. 6); pe < 0 in the presets, the one sign with which a negative bias turns left.
* Contact phase: the feet stand on the ground, the arch height is h = z - leg_height and the spring-damper-
  actuator force on the CG is F = kb (h0 - h) - f_act - db dz/dt (Eq. 14); M_v d2z/dt2 = F - W_v (Eq. 15
  and Eq. 24 with the force where the printed matrix has f_s/m - g). A payload rides the arch with coupling
  phi (docs/model.md "Payload"): M_v = m_body + phi^2 m_payload, W_v = (m_body + phi m_payload) g, and the ground
  carries f_s = a F + N_static; phi = 1 is the one-mass model (the payload on the arch, f_s = F).
* Normal forces Eqs. 16-21 with U in volts; a pad's normal force is clipped at 0 (a pad that is being
  pulled off carries no friction); the robot leaves the ground when their sum f_s + E_1 + E_4 < 0.
* Aerial phase: the CG falls freely (Eq. 7); the feet are massless, so the spring-damper-actuator carries no
  force and the arch relaxes as db dh/dt = kb (h0 - h) - f_act (Eq. 8 integrated once), solved exactly over a
  step. Touch-down when the foot height z - leg_height - h reaches 0.
* Point velocities Eqs. 9-10 with omega x r as a real cross product; friction Eq. 22 with tanh(k_t |v_i|);
  yaw torque Eq. 23; planar translation and yaw from Eq. 24.
* Integration (docs/model.md "Time step"): in contact the vertical motion is the linear spring-damper under the
  drive averaged over the step, propagated exactly; the planar motion is integrated by the implicit midpoint
  rule (one implicit stage, second order, A-stable), the friction taken at the step's midpoint and solved by
  one Newton step with its exact tangent. The drive enters as its mean over each step (mean U and
  mean U^2), so a square wave's switch between two steps is accounted for where it happens.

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
from numba.extending import intrinsic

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

# Parameter columns (all SI). P_MASS is the whole robot's (planar motion); P_VERTICAL_MASS, P_VERTICAL_WEIGHT,
# P_LOAD_GAIN and P_LOAD_STATIC carry the payload's coupling to the arch (docs/model.md "Payload").
(P_MASS, P_INERTIA, P_KB, P_DB, P_PE, P_ARCH_REST, P_ARCH_HALF_LENGTH, P_LEG_HEIGHT, P_CTF, P_BETA,
 P_REAR_OFFSET, P_PAD_LATERAL, P_REAR_LATERAL, P_ADHESION, P_MU_STATIC, P_MU_DYNAMIC, P_STRIBECK_V,
 P_STRIBECK_EXP, P_KT, P_BODY_SHIFT_X, P_VERTICAL_MASS, P_VERTICAL_WEIGHT, P_LOAD_GAIN, P_LOAD_STATIC) = range(24)
PARAM_SIZE = 24

# The arch stays between these fractions of its half length: the geometry (Eqs. 9-13) has no meaning for a
# flat or a folded body, and a bound keeps sqrt(Arc_l^2 - h^2) away from 0 whatever the command.
ARCH_MIN_FRACTION = 0.05
ARCH_MAX_FRACTION = 0.95
# Columns of Fleet.extremes: the highest foot clearance above the ground in flight (the hop height) and the
# lowest and highest arch height, since the last reset_extremes. The fit bounds the hop with them.
EXTREME_CLEARANCE, EXTREME_ARCH_MIN, EXTREME_ARCH_MAX = range(3)
# Below this slip speed [m/s] tanh(k_t s)/s is replaced by its limit k_t (0/0 otherwise).
SLIP_EPSILON = 1e-12
# The implicit midpoint rule's stage: the planar velocity at the step's midpoint, W = V0 + (dt/2) M^-1 F(W); then
# V1 = 2 W - V0 and the displacement dt W (second order with one friction evaluation per step; docs/model.md
# "Time step" has the two-stage SDIRK2 it replaced: 2 evaluations for the same 1-2 % error at 1e-5 s).
MIDPOINT_FRACTION = 0.5
# numba's fastmath without 'contract' and 'reassoc': a fused multiply-add of a left and a right foot's terms
# rounds one product and not the other, so the robot's left/right (and bias-sign) symmetry would no longer be
# exact, and near a sticking foot the Stribeck slope amplifies that asymmetry into a sideways drift within
# milliseconds. The other flags keep the integrator vectorized.
_FAST_MATH = {'nnan', 'ninf', 'nsz', 'arcp', 'afn'}
# Locate the contact <-> flight switches inside the step (lift-off where the load crosses 0, touch-down where the
# feet's clearance does; docs/model.md "Time step"): a robot that hops every drive cycle (the untethered one)
# converges in the step with it (0.3 % at 1e-5 s) and not without it (-23 %); gaits that never leave the ground
# (the Table S4 points) are the same to the bit either way. The presets are fitted with it; off (Fleet's
# locate_events=False) reproduces the kernel before it, for comparison (bench/sim_convergence.py, sim_speed.py).
LOCATE_EVENTS = True





@dataclass(frozen=True)
class RobotParams:
    """A robot's physical parameters (SI). See config/robots/*.yaml for the reasons behind each value."""
    body_length_m: float
    body_width_m: float
    mass_kg: float                       # the resonating body's mass (the arch: PVDF/PET laminate)
    frame_mass_kg: float                 # rigid structure on the legs, not on the arch (untethered: PI frames)
    payload_mass_kg: float               # carried by the body, counted in the planar mass and inertia
    payload_offset_m: float              # payload position ahead of the body centre (Fig. S15A)
    payload_coupling: float              # phi: the payload's vertical motion per unit arch motion (1: on the arch)
    resonance_hz: float                  # the unloaded body's resonance: kb = mass (2 pi f)^2
    damping_ratio: float                 # db = 2 zeta sqrt(kb M_v) (the loaded mode's damping ratio)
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
        return self.mass_kg + self.frame_mass_kg + self.payload_mass_kg

    @property
    def vertical_mass_kg(self) -> float:
        """The mass the arch's spring moves: the body and phi^2 of the payload (docs/model.md "Payload")."""
        return self.mass_kg + self.payload_coupling ** 2 * self.payload_mass_kg

    @property
    def body_stiffness_n_per_m(self) -> float:
        """kb of Eq. 14, from the unloaded body's resonance."""
        return self.mass_kg * (2.0 * math.pi * self.resonance_hz) ** 2

    @property
    def loaded_resonance_hz(self) -> float:
        """The arch's resonance with the payload on (contact phase, linear model)."""
        return math.sqrt(self.body_stiffness_n_per_m / self.vertical_mass_kg) / (2.0 * math.pi)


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
    if not 0.0 <= robot.payload_coupling <= 1.0:
        raise ValueError(f'payload_coupling {robot.payload_coupling} is outside [0, 1]')
    mass = robot.total_mass_kg
    kb = robot.body_stiffness_n_per_m
    vertical_mass = robot.vertical_mass_kg
    db = 2.0 * robot.damping_ratio * math.sqrt(kb * vertical_mass)
    # Lagrange with the payload's height phi * z (docs/model.md "Payload"): M_v z'' = F - W_v, and the ground
    # carries the rate of change of the vertical momentum plus the whole weight.
    moving = robot.mass_kg + robot.payload_coupling * robot.payload_mass_kg
    load_gain = moving / vertical_mass
    load_static = GRAVITY * (mass - moving * moving / vertical_mass)
    # The payload moves the CG forward; the contact points are measured from the body centre, so they shift
    # back by the CG's offset. The frames spread over the body like the laminate.
    body_shift = -robot.payload_offset_m * robot.payload_mass_kg / mass
    length, width = robot.body_length_m, robot.body_width_m
    plate = robot.mass_kg + robot.frame_mass_kg
    inertia = (plate * (length ** 2 + width ** 2) / 12.0
               + robot.payload_mass_kg * (robot.payload_offset_m + body_shift) ** 2
               + plate * body_shift ** 2)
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
    row[P_VERTICAL_MASS] = vertical_mass
    row[P_VERTICAL_WEIGHT] = moving * GRAVITY
    row[P_LOAD_GAIN] = load_gain
    row[P_LOAD_STATIC] = load_static
    return row


def rest_state(params: np.ndarray, x=0.0, y=0.0, yaw=0.0) -> np.ndarray:
    """State rows (N, STATE_SIZE) of robots standing still in contact, the spring carrying their weight."""
    params = np.atleast_2d(params)
    n = params.shape[0]
    state = np.zeros((n, STATE_SIZE))
    arch = params[:, P_ARCH_REST] - params[:, P_VERTICAL_WEIGHT] / params[:, P_KB]
    state[:, STATE_X] = x
    state[:, STATE_Y] = y
    state[:, STATE_YAW] = yaw
    state[:, STATE_ARCH] = arch
    state[:, STATE_Z] = params[:, P_LEG_HEIGHT] + arch
    return state


@numba.njit(cache=True)
def oscillator_propagator(stiffness, damping, mass, tau):
    """(p00, p01, p10, p11): the exact map of (y, dy/dt) over time tau for m y'' + d y' + k y = 0 (any damping),
    by scaling and squaring of the matrix exponential's Taylor series."""
    g00, g01, g10, g11 = 0.0, tau, -stiffness / mass * tau, -damping / mass * tau
    norm = max(abs(g01), abs(g10), abs(g11))
    squarings = 0
    while norm > 0.25:
        norm *= 0.5
        squarings += 1
    scale = 0.5 ** squarings
    g00, g01, g10, g11 = g00 * scale, g01 * scale, g10 * scale, g11 * scale
    r00, r01, r10, r11 = 1.0, 0.0, 0.0, 1.0
    t00, t01, t10, t11 = 1.0, 0.0, 0.0, 1.0
    for order in range(1, 18):
        t00, t01, t10, t11 = ((t00 * g00 + t01 * g10) / order, (t00 * g01 + t01 * g11) / order,
                              (t10 * g00 + t11 * g10) / order, (t10 * g01 + t11 * g11) / order)
        r00, r01, r10, r11 = r00 + t00, r01 + t01, r10 + t10, r11 + t11
    for _ in range(squarings):
        r00, r01, r10, r11 = (r00 * r00 + r01 * r10, r00 * r01 + r01 * r11,
                              r10 * r00 + r11 * r10, r10 * r01 + r11 * r11)
    return r00, r01, r10, r11


@numba.njit(cache=True, fastmath=_FAST_MATH)
def _drive(phase, square):
    """The unit drive signal at a phase in [0, 2 pi]: sin, or its sign (read off the phase: no sin call)."""
    if square > 0.5:
        if phase == 0.0:
            return 0.0
        # sin(math.pi) is +1.2e-16 in double precision, so the positive half ends at pi inclusive.
        return 1.0 if phase <= math.pi else -1.0
    return math.sin(phase)


@numba.njit(cache=True, fastmath=_FAST_MATH)
def _drive_means(phase, phase_step, inverse_phase_step, square):
    """(mean u, mean u^2) of the unit drive over the phase interval [phase, phase + phase_step] (phase in
    [0, 2 pi], phase_step < pi): a square wave's switch inside the step counts with the time on each side."""
    if phase_step <= 0.0:
        u = _drive(phase, square)
        return u, u * u
    end = phase + phase_step
    if square > 0.5:
        positive = (min(max(math.pi - phase, 0.0), phase_step)
                    + min(max(end - 2.0 * math.pi, 0.0), phase_step))
        return 2.0 * positive * inverse_phase_step - 1.0, 1.0
    mean = (math.cos(phase) - math.cos(end)) * inverse_phase_step
    mean_square = 0.5 - (math.sin(2.0 * end) - math.sin(2.0 * phase)) * (0.25 * inverse_phase_step)
    return mean, mean_square


@numba.njit(cache=True, fastmath=_FAST_MATH)
def _drive_start(phase, square):
    """The unit drive just after the phase (a square wave's value on the half it starts)."""
    if square > 0.5:
        return 1.0 if phase < math.pi else -1.0
    return math.sin(phase)


@numba.njit(cache=True, fastmath=_FAST_MATH)
def _drive_end(phase, phase_step, inverse_phase_step, square):
    """(u just before the end of the phase interval [phase, phase + phase_step], the fraction of it at which a
    square wave switches, 1 if it does not) (phase and step as _drive_means). The value just after the start is
    the previous interval's end."""
    end = phase + phase_step
    if square > 0.5:
        finish = -1.0 if (end > math.pi) and (end <= 2.0 * math.pi) else 1.0
        if (phase < math.pi) and (end > math.pi):
            return finish, (math.pi - phase) * inverse_phase_step
        if end > 2.0 * math.pi:
            return finish, (2.0 * math.pi - phase) * inverse_phase_step
        return finish, 1.0
    return math.sin(end), 1.0


# exp on the robot axis without a libm call, so the loop over robots compiles to SIMD: ln 2 split in a part with
# zero low bits (k * LN2_HI is exact) and the rest (Cody-Waite), a Taylor polynomial on |y| <= ln2/2, and 2^-k.
_LN2_HI = 6.93147180369123816490e-01
_LN2_LO = 1.90821492927058770002e-10
# Arguments are clamped to this (exp(-40) < 1e-17, below a rounding of every sum it enters).
_EXP_ARGUMENT_MAX = 40.0
# Taylor coefficients 1/k! of e^y - 1 for k = 1..13: |y| <= ln2/2 leaves a remainder below 1e-17 relative.
_TAYLOR = tuple(1.0 / math.factorial(k) for k in range(1, 14))


# IEEE-754 double: 52 mantissa bits, exponent bias 1023.
_MANTISSA_BITS = 52
_EXPONENT_BIAS = 1023


@intrinsic
def _double_from_bits(typingctx, bits):
    """The float64 whose IEEE-754 bit pattern is the int64 `bits` (a bit cast, no conversion)."""
    if bits != numba.types.int64:
        return None

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], context.get_value_type(signature.return_type))
    return numba.types.float64(numba.types.int64), codegen


# A bound that no state reaches (fastmath assumes no infinities, so not inf).
_HUGE = 1e300


@numba.njit(cache=True, fastmath=_FAST_MATH, inline='always')
def _larger(a, b):
    """max(a, b) as one select (the builtin's generic lowering branches, which stops vectorization)."""
    return a if a > b else b


@numba.njit(cache=True, fastmath=_FAST_MATH, inline='always')
def _smaller(a, b):
    """min(a, b) as one select."""
    return a if a < b else b


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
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
    # 2^-k, 0 <= k <= 58, written as its IEEE-754 bits: biased exponent 1023 - k, zero mantissa (a conversion,
    # a shift and a bit cast, which vectorize; a table lookup would not).
    scale = _double_from_bits((_EXPONENT_BIAS - np.int64(k)) << _MANTISSA_BITS)
    return scale * q + (scale - 1.0)


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
def _stribeck_gaussian(slip, inverse_stribeck_v):
    """exp(-(slip/v_s)^2) of Eq. 22 with the Gaussian exponent 2: exactly 0 from (slip/v_s)^2 >= _EXP_ARGUMENT_MAX
    on (_expm1_neg(_EXP_ARGUMENT_MAX) is -1 in double precision; test_sim_dynamics checks it)."""
    ratio = slip * inverse_stribeck_v
    return 1.0 + _expm1_neg(_smaller(ratio * ratio, _EXP_ARGUMENT_MAX))


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
def _tanh_expm1(slip, kt):
    """expm1(-2 k_t slip), from which _friction_tangent forms tanh(k_t slip): exactly -1 from 2 k_t slip >=
    _EXP_ARGUMENT_MAX on."""
    return _expm1_neg(_smaller(2.0 * kt * slip, _EXP_ARGUMENT_MAX))


# The values of _stribeck_gaussian and _tanh_expm1 at and beyond their arguments' clamp: a block whose every
# lane is there (a sliding foot: ~90 % of a walking gait's foot-steps) skips their exponentials.
_GAUSSIAN_SATURATED = 0.0
_TANH_EXPM1_SATURATED = -1.0


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
def _friction_tangent(normal, slip, gaussian, e, friction):
    """Eq. 22 at slip speed `slip` (>= SLIP_EPSILON) and its tangent: (alpha, curvature) with the friction force
    f = -alpha v and its Jacobian df/dv = -(alpha I + curvature v v^T). With phi(s) = N mu(s) tanh(k_t s):
    alpha = phi/s, curvature = (phi' - alpha)/s^2; at s -> 0, alpha -> N mu_s k_t. friction = (mu_s, mu_d,
    1/v_s, p, k_t), p = 2 (the caller checks); normal >= 0; gaussian = _stribeck_gaussian(slip, 1/v_s) and
    e = _tanh_expm1(slip, k_t), computed for a whole SIMD block at once (_friction_exponentials). Branch-free, so
    it vectorizes over robots, and with one division (divisions and square roots bound the step's time)."""
    mu_static, mu_dynamic, inverse_stribeck_v, _, kt = friction
    ratio = slip * inverse_stribeck_v
    mu = mu_dynamic + (mu_static - mu_dynamic) * gaussian
    mu_slope = -2.0 * (mu_static - mu_dynamic) * gaussian * ratio * inverse_stribeck_v
    # tanh(x) = -expm1(-2x) / (2 + expm1(-2x)), x >= 0; tanh(k_t eps)/eps equals k_t in double precision.
    reciprocal = 1.0 / ((2.0 + e) * slip)
    tanh = -e * slip * reciprocal
    inverse_slip = (2.0 + e) * reciprocal
    alpha = normal * mu * tanh * inverse_slip
    phi_slope = normal * (mu_slope * tanh + mu * kt * (1.0 - tanh * tanh))
    return alpha, (phi_slope - alpha) * (inverse_slip * inverse_slip)


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
def _friction_tangent_scalar(normal, slip, gaussian, e, friction):
    """_friction_tangent for a robot outside a full SIMD block: the same law (any Stribeck exponent), with
    branches that skip exp and tanh where they equal their limits, which is faster for a robot computed alone
    (gaussian and e are not used: this law computes its own)."""
    mu_static, mu_dynamic, inverse_stribeck_v, exponent, kt = friction
    if normal <= 0.0:
        return 0.0, 0.0
    ratio = slip * inverse_stribeck_v
    # The common exponent 2 without a pow call: this runs eight times a step.
    stribeck = ratio * ratio if exponent == 2.0 else ratio ** exponent
    # exp and tanh only where they differ from their limits in double precision (exp(-40) < 1e-17, and
    # tanh(x) rounds to 1 for x > 19): a sliding foot, the common case, then costs no transcendental call.
    mu, mu_slope = mu_dynamic, 0.0
    if stribeck < 40.0:
        gaussian = math.exp(-stribeck)
        mu += (mu_static - mu_dynamic) * gaussian
        mu_slope = -(mu_static - mu_dynamic) * gaussian * exponent * stribeck / slip
    regularized = kt * slip
    if regularized > 20.0:
        alpha = normal * mu / slip
        return alpha, (normal * mu_slope - alpha) / (slip * slip)
    tanh = math.tanh(regularized)
    alpha = normal * mu * tanh / slip
    phi_slope = normal * (mu_slope * tanh + mu * kt * (1.0 - tanh * tanh))
    return alpha, (phi_slope - alpha) / (slip * slip)


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
def _point_velocity(bx, by, slide, motion):
    """(rx, ry, ux, uy): a contact point at (bx, by) in the body frame, turned into the world frame, and its
    velocity: v_cg + omega x r + its deformation velocity `slide` along the body; motion = (cos yaw, sin yaw, vx,
    vy, yaw rate) at which the friction is linearized."""
    c, sn, vx, vy, wz = motion
    rx, ry = c * bx - sn * by, sn * bx + c * by
    return rx, ry, vx - wz * ry + c * slide, vy + wz * rx + sn * slide


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
def _point_terms(rx, ry, ux, uy, alpha, curvature):
    """One contact point's friction and its tangent, as terms of the planar Newton system (a00, a01, a02, a11,
    a12, a22, f0, f1, f2): point at (rx, ry) from the CG, velocity (ux, uy), friction f = -alpha u."""
    # The point's velocity moved by the body's (vx, vy, omega) is J (vx, vy, omega), J = [[1, 0, -ry], [0, 1, rx]];
    # J^T u = (ux, uy, t), so the force is -alpha (ux, uy, t) and the tangent adds alpha J^T J + curvature w w^T.
    t = rx * uy - ry * ux
    return (alpha + curvature * ux * ux, curvature * ux * uy, curvature * ux * t - alpha * ry,
            alpha + curvature * uy * uy, alpha * rx + curvature * uy * t,
            alpha * (rx * rx + ry * ry) + curvature * t * t, -alpha * ux, -alpha * uy, -alpha * t)


@numba.njit(cache=True, fastmath=_FAST_MATH, inline='always')
def _pair(a, b):
    """Element-wise a + b of two terms tuples: one rounding per element, the same for (b, a)."""
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3], a[4] + b[4], a[5] + b[5], a[6] + b[6], a[7] + b[7],
            a[8] + b[8])


# Rows of the work array of _advance (robots along columns): the state rows STATE_*, then these.
# The drive's voltage at the step's start and end and the fraction of the step at which a square wave switches (1
# without a switch), for the event location; what _vertical_step (and _located_step) leave for _contact_points and
# _step_robot: the contact's share of the step, z, vz, arch and the contact flag at the step's end, and the contact
# points' arch height, vertical velocity, normal force and the pads' adhesion (_store_vertical).
(_W_GROUND, _W_COS_YAW, _W_SIN_YAW, _W_PHASE, _W_SUM_X, _W_SUM_Y, _W_SUM_YAW, _W_CLEARANCE, _W_ARCH_MIN,
 _W_ARCH_MAX, _W_VOLTAGE_MEAN, _W_VOLTAGE_SQUARE_MEAN, _W_DRIVE_START, _W_DRIVE_END, _W_SWITCH, _W_CONTACT_SHARE,
 _W_NEXT_Z, _W_NEXT_VZ, _W_NEXT_ARCH, _W_NEXT_GROUND, _W_MID_ARCH, _W_MID_VZ, _W_MID_NORMAL, _W_MID_ADHESION_LEFT,
 _W_MID_ADHESION_RIGHT) = range(STATE_SIZE, STATE_SIZE + 25)
# Then, per contact point (1 left pad, 4 right pad, 2 left rear, 3 right rear: POINTS), the point at the step's
# midpoint as _contact_points leaves it for _step_robot: its offset from the CG (world frame), velocity, normal
# force, slip speed, and the exponentials of its friction law (_friction_exponentials).
_POINTS = 4
(_PT_RX, _PT_RY, _PT_UX, _PT_UY, _PT_NORMAL, _PT_SLIP, _PT_GAUSSIAN, _PT_TANH_EXPM1) = range(8)
_POINT_ROWS = 8
_W_POINTS = STATE_SIZE + 25
_WORK_SIZE = _W_POINTS + _POINTS * _POINT_ROWS
# Rows of the constants array of _advance: the parameter rows P_*, then these: the drive, the aerial arch
# relaxation over a step, the exact contact-phase vertical propagators over half a step (to the midpoint) and
# over the step; for the event location's partial steps kb/M_v, db/M_v, pe/M_v, the undriven contact
# equilibrium's CG height, kb/db and pe/db.
(_K_HALF_VPP, _K_BIAS, _K_PHASE_STEP, _K_SQUARE, _K_RELAX, _K_COS_BETA, _K_SIN_BETA, _K_MID00, _K_MID01,
 _K_MID10, _K_MID11, _K_STEP00, _K_STEP01, _K_STEP10, _K_STEP11, _K_CTF_PER_LENGTH, _K_INVERSE_STRIBECK_V,
 _K_MASS_RATE, _K_INERTIA_RATE, _K_INVERSE_PHASE_STEP, _K_INVERSE_KB, _K_STIFFNESS_RATE, _K_DAMPING_RATE,
 _K_ACTUATOR_RATE, _K_CONTACT_REST, _K_RELAX_RATE, _K_ACTUATOR_PER_DB, _K_LOCATE_EVENTS) = range(PARAM_SIZE,
                                                                                                PARAM_SIZE + 28)
_CONSTANTS_SIZE = PARAM_SIZE + 28
# Terms of the Taylor series of the event location's partial steps (contact: the spring-damper's map over a
# fraction of dt; flight: the arch's relaxation): at omega dt = 0.026 (412 Hz, 1e-5 s) the remainder is ~1e-10
# (relative), at dt kb/db = 0.028 ~2e-10, in the few steps a drive cycle has a switch in.
_EVENT_SERIES_ORDER = 4
# Robots per SIMD block: 8 doubles fill an AVX-512 register (two AVX2 ones).
_LANES = 8
# A robot of a block that is not full (the scalar friction law) costs about this many of a full block's robots
# (docs/model.md "Benchmark": ~80 against ~30 ns per robot-step); Fleet's thread split weighs blocks by it.
_SCALAR_ROBOT_COST = 2.7


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
def _turned(c, sn, turn):
    """(cos, sin) of yaw + turn from (cos, sin) of yaw, without cos and sin calls: the series is exact to
    ~turn^4/24 (< 1e-17 at gait yaw rates over a step) and the first-order renormalization keeps the length 1."""
    cos_turn, sin_turn = 1.0 - 0.5 * turn * turn, turn * (1.0 - turn * turn / 6.0)
    c, sn = c * cos_turn - sn * sin_turn, sn * cos_turn + c * sin_turn
    norm = 0.5 * (3.0 - (c * c + sn * sn))
    return c * norm, sn * norm


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
def _drive_forces(w, k, block, lane):
    """(f_act, left pad's adhesion, right pad's adhesion) from this step's drive means: U for the actuator, U^2
    for the adhesion (U +- bias)^2."""
    voltage, voltage_square = w[block, _W_VOLTAGE_MEAN, lane], w[block, _W_VOLTAGE_SQUARE_MEAN, lane]
    bias = k[block, _K_BIAS, lane]
    adhesion = k[block, P_ADHESION, lane]
    return (k[block, P_PE, lane] * voltage, adhesion * (voltage_square + 2.0 * bias * voltage + bias * bias),
            adhesion * (voltage_square - 2.0 * bias * voltage + bias * bias))


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
def _contact_offset(w, k, block, lane, f_act):
    """(equilibrium, offset): the CG height about which the contact phase's linear vertical motion is
    propagated exactly over this step, and the CG's offset from it."""
    equilibrium = (k[block, P_LEG_HEIGHT, lane] + k[block, P_ARCH_REST, lane]
                   - (f_act + k[block, P_VERTICAL_WEIGHT, lane]) * k[block, _K_INVERSE_KB, lane])
    return equilibrium, w[block, STATE_Z, lane] - equilibrium


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
def _store_point(w, k, block, lane, point, bx, by, slide, normal, motion):
    """Leave contact point `point` (body frame (bx, by), deformation velocity `slide`, normal force) at the
    motion (cos yaw, sin yaw, vx, vy, yaw rate) in its work rows. Returns the point's bits of the mask of
    friction exponentials to compute (_EXPONENTIALS_NEEDED): (slip/v_s)^2 and 2 k_t slip below their clamp."""
    rx, ry, ux, uy = _point_velocity(bx, by, slide, motion)
    row = _W_POINTS + point * _POINT_ROWS
    w[block, row + _PT_RX, lane], w[block, row + _PT_RY, lane] = rx, ry
    w[block, row + _PT_UX, lane], w[block, row + _PT_UY, lane] = ux, uy
    w[block, row + _PT_NORMAL, lane] = normal
    slip = _larger(math.sqrt(ux * ux + uy * uy), SLIP_EPSILON)
    w[block, row + _PT_SLIP, lane] = slip
    ratio = slip * k[block, _K_INVERSE_STRIBECK_V, lane]
    # An integer mask: a bitwise-or over the lanes vectorizes (a boolean or a floating-point min did not).
    return ((np.int64(ratio * ratio < _EXP_ARGUMENT_MAX) << (2 * point))
            | (np.int64(2.0 * k[block, P_KT, lane] * slip < _EXP_ARGUMENT_MAX) << (2 * point + 1)))


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
def _whole_step(w, k, block, lane, dt):
    """The step's vertical motion without a switch inside it (a whole step in contact, a whole step of flight) and
    what tells whether it has one. Returns (whole, detection): whole = (mid arch, mid vz, normal, left and right
    pad's adhesion at the contact's exact midpoint; z, vz at the end in contact; z, vz, arch at the end in
    flight); detection = (lift-off fraction without location, 1 or 0; the lift-off's load at the start, its slope
    and its jump; the feet's clearance at the start and at the end of the flight; whether it lands).

    Lift-off: the load on the ground (the sum of Eqs. 19-21) is taken as linear over the step between its values
    at the start and at the end of a whole step in contact (the drive's part at the instantaneous voltage), plus
    the drive's jump at a square wave's switch. Touch-down: the feet's clearance, linear between the step's
    start and the end of a whole step of flight."""
    kb, db = k[block, P_KB, lane], k[block, P_DB, lane]
    h0, arch_l, leg = k[block, P_ARCH_REST, lane], k[block, P_ARCH_HALF_LENGTH, lane], k[block, P_LEG_HEIGHT, lane]
    gain, static, pe = k[block, P_LOAD_GAIN, lane], k[block, P_LOAD_STATIC, lane], k[block, P_PE, lane]
    z, vz, arch = w[block, STATE_Z, lane], w[block, STATE_VZ, lane], w[block, STATE_ARCH, lane]
    f_act, adhesion_left, adhesion_right = _drive_forces(w, k, block, lane)
    # A whole step in contact: linear, exact to the midpoint and over the step about this step's equilibrium.
    equilibrium, offset = _contact_offset(w, k, block, lane, f_act)
    mid_arch = equilibrium + (k[block, _K_MID00, lane] * offset + k[block, _K_MID01, lane] * vz) - leg
    mid_vz = k[block, _K_MID10, lane] * offset + k[block, _K_MID11, lane] * vz
    end_z = equilibrium + (k[block, _K_STEP00, lane] * offset + k[block, _K_STEP01, lane] * vz)
    end_vz = k[block, _K_STEP10, lane] * offset + k[block, _K_STEP11, lane] * vz
    normal = gain * (kb * (h0 - mid_arch) - f_act - db * mid_vz) + static
    # Without event location: the robot stays on the ground if the load at the step's start, with the step's
    # mean drive, is not negative.
    held = gain * (kb * (h0 - (z - leg)) - f_act - db * vz) + static + adhesion_left + adhesion_right >= 0.0
    bias, adhesion = k[block, _K_BIAS, lane], k[block, P_ADHESION, lane]
    u_start, u_end = w[block, _W_DRIVE_START, lane], w[block, _W_DRIVE_END, lane]
    drive_start = 2.0 * adhesion * (u_start * u_start + bias * bias) - gain * pe * u_start
    drive_end = 2.0 * adhesion * (u_end * u_end + bias * bias) - gain * pe * u_end
    start_load = gain * (kb * (h0 - (z - leg)) - db * vz) + static + drive_start
    end_load = gain * (kb * (h0 - (end_z - leg)) - db * end_vz) + static + drive_end
    jump = drive_end - drive_start if k[block, _K_SQUARE, lane] > 0.5 else 0.0
    # A whole step of flight (exact: free fall, the massless feet relax the arch towards h0 - f_act/kb).
    aerial_vz = vz - dt * GRAVITY
    aerial_z = z + dt * vz - 0.5 * dt * dt * GRAVITY
    rest = h0 - f_act * k[block, _K_INVERSE_KB, lane]
    aerial_arch = _smaller(_larger(rest + (arch - rest) * k[block, _K_RELAX, lane], ARCH_MIN_FRACTION * arch_l),
                           ARCH_MAX_FRACTION * arch_l)
    aerial_clearance = aerial_z - leg - aerial_arch
    return ((mid_arch, mid_vz, normal, adhesion_left, adhesion_right, end_z, end_vz, aerial_z, aerial_vz, aerial_arch),
            (1.0 if held else 0.0, start_load, end_load - jump - start_load, jump, z - leg - arch, aerial_clearance,
             aerial_clearance <= 0.0))


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
def _store_vertical(w, block, lane, motion, ground, share, point_forces):
    """Leave the step's vertical result for _contact_points and _step_robot: motion = (z, vz, arch) at the step's
    end, ground (the contact flag there, 1/0), the contact's share of the step, point_forces = (arch, vz, normal,
    left and right pad's adhesion) for the contact points."""
    w[block, _W_NEXT_Z, lane], w[block, _W_NEXT_VZ, lane], w[block, _W_NEXT_ARCH, lane] = motion
    w[block, _W_NEXT_GROUND, lane], w[block, _W_CONTACT_SHARE, lane] = ground, share
    (w[block, _W_MID_ARCH, lane], w[block, _W_MID_VZ, lane], w[block, _W_MID_NORMAL, lane],
     w[block, _W_MID_ADHESION_LEFT, lane], w[block, _W_MID_ADHESION_RIGHT, lane]) = point_forces


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
def _contact_end(k, block, lane, z, vz):
    """(z, vz, arch) at the end of a step that ends in contact: the body cannot fold flat through the ground (or
    over-extend), it stops at the bound."""
    arch_l, leg = k[block, P_ARCH_HALF_LENGTH, lane], k[block, P_LEG_HEIGHT, lane]
    arch_lo, arch_hi = ARCH_MIN_FRACTION * arch_l, ARCH_MAX_FRACTION * arch_l
    arch = z - leg
    folded, stretched = arch < arch_lo, arch > arch_hi
    arch = _smaller(_larger(arch, arch_lo), arch_hi)
    z = leg + arch if folded | stretched else z
    return z, _smaller(_larger(vz, 0.0 if folded else -_HUGE), 0.0 if stretched else _HUGE), arch


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
def _lift_crossing(start_load, slope, jump, switch):
    """Whether the lift-off's load (_whole_step) reaches 0 inside the step: before the switch, at its jump, or
    after it."""
    before_switch = start_load + switch * slope
    return (before_switch < 0.0) | (before_switch + jump < 0.0) | (start_load + slope + jump < 0.0)


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
def _vertical_step(w, k, block, lane, dt):
    """The step's vertical motion if it has no contact <-> flight switch inside (_whole_step), left for
    _contact_points and _step_robot (_store_vertical). Returns 1 if the step has a switch to locate
    (_located_step then overwrites the result), else 0; an integer, which a bitwise-or over lanes vectorizes.
    Without event location (LOCATE_EVENTS off) a lift-off is decided at the step's start, and a touch-down puts
    the feet on the ground at the step's end."""
    whole, detection = _whole_step(w, k, block, lane, dt)
    mid_arch, mid_vz, normal, adhesion_left, adhesion_right, end_z, end_vz, aerial_z, aerial_vz, aerial_arch = whole
    held, start_load, slope, jump, _, _, lands = detection
    on_ground = w[block, _W_GROUND, lane] > 0.5
    locate = k[block, _K_LOCATE_EVENTS, lane] > 0.5
    crossing = _lift_crossing(start_load, slope, jump, w[block, _W_SWITCH, lane])
    stays = on_ground & ((not crossing) if locate else (held > 0.5))
    ends_in_contact = stays | ((not on_ground) & lands)
    contact = _contact_end(k, block, lane, end_z if stays else k[block, P_LEG_HEIGHT, lane] + aerial_arch,
                           end_vz if stays else aerial_vz)
    _store_vertical(w, block, lane, contact if ends_in_contact else (aerial_z, aerial_vz, aerial_arch),
                    1.0 if ends_in_contact else 0.0, 1.0 if stays else 0.0,
                    (mid_arch, mid_vz, normal if stays else 0.0, adhesion_left if stays else 0.0,
                     adhesion_right if stays else 0.0))
    return np.int64(locate & ((on_ground & crossing) | ((not on_ground) & lands)))


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
def _drive_integral(w, k, block, lane, fraction):
    """The integral of the voltage U over the first `fraction` of the step, in units of the step (V): a square
    wave holds its start value up to its switch (_W_SWITCH) and its end value after it; a sine is taken as linear
    over the step (second order, as the event location that uses it)."""
    start, finish, switch = w[block, _W_DRIVE_START, lane], w[block, _W_DRIVE_END, lane], w[block, _W_SWITCH, lane]
    smooth = 0.0 if k[block, _K_SQUARE, lane] > 0.5 else 1.0
    return (start * _smaller(fraction, switch) + finish * _larger(fraction - switch, 0.0)
            + smooth * (finish - start) * (0.5 * fraction * fraction))


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
def _located_step(w, k, block, lane, dt):
    """The step's vertical motion with its contact <-> flight switch located inside the step (docs/model.md
    "Time step"), over _vertical_step's result in the lanes that have one (the others keep it): the lift-off
    where the load reaches 0, the touch-down where the feet's clearance does (_whole_step's lines); contact for
    the part of the step before a lift-off or after a touch-down, flight for the rest. The partial contact is a
    Taylor series of the spring-damper's exact map with the drive's integral over the part as its forcing, the
    partial flight a free fall and the arch's relaxation (a Taylor series too); the contact points get the
    contact's midpoint (the mean of its ends) and the forces times the contact's share of the step (the step's
    friction impulse is the contact part's). Branch-free: every case is computed and one selected."""
    whole, detection = _whole_step(w, k, block, lane, dt)
    aerial_z, aerial_vz, aerial_arch = whole[7], whole[8], whole[9]
    _, start_load, slope, jump, clearance, aerial_clearance, lands = detection
    kb, db = k[block, P_KB, lane], k[block, P_DB, lane]
    h0, arch_l, leg = k[block, P_ARCH_REST, lane], k[block, P_ARCH_HALF_LENGTH, lane], k[block, P_LEG_HEIGHT, lane]
    gain, static, pe = k[block, P_LOAD_GAIN, lane], k[block, P_LOAD_STATIC, lane], k[block, P_PE, lane]
    z, vz = w[block, STATE_Z, lane], w[block, STATE_VZ, lane]
    on_ground = w[block, _W_GROUND, lane] > 0.5
    switch = w[block, _W_SWITCH, lane]
    crossing = _lift_crossing(start_load, slope, jump, switch)
    event = (k[block, _K_LOCATE_EVENTS, lane] > 0.5) & ((on_ground & crossing) | ((not on_ground) & lands))
    # One division for either event: the zero of a line.
    rate = -slope if on_ground else clearance - aerial_clearance
    inverse = 1.0 / (rate if rate > 0.0 else 1.0)
    before_switch = start_load + switch * slope
    lift_fraction = (_smaller(_larger(start_load * inverse, 0.0), switch) if before_switch < 0.0 else
                     (switch if before_switch + jump < 0.0 else
                      _smaller(_larger((start_load + jump) * inverse, switch), 1.0)))
    # The event's time (a fraction of the step) and the contact's share of the step.
    fraction = lift_fraction if on_ground else _smaller(_larger(clearance * inverse, 0.0), 1.0)
    share = fraction if on_ground else 1.0 - fraction
    fall = fraction * dt
    start_z = z if on_ground else z + fall * vz - 0.5 * GRAVITY * fall * fall
    start_vz = vz if on_ground else vz - GRAVITY * fall
    # The drive's integral over the contact, and over the flight after a lift-off.
    early_integral = _drive_integral(w, k, block, lane, fraction)
    late_integral = _drive_integral(w, k, block, lane, 1.0) - early_integral
    contact_integral = early_integral if on_ground else late_integral
    # The contact part: M_v y'' = -kb y - db y' - pe U about the undriven equilibrium, the exact map's Taylor
    # series over share * dt with the drive's integral as the forcing.
    tau = share * dt
    stiffness_rate, damping_rate = k[block, _K_STIFFNESS_RATE, lane], k[block, _K_DAMPING_RATE, lane]
    contact_rest = k[block, _K_CONTACT_REST, lane]
    y = start_z - contact_rest
    term_y = tau * start_vz
    term_v = (tau * (-stiffness_rate * y - damping_rate * start_vz)
              - k[block, _K_ACTUATOR_RATE, lane] * contact_integral * dt)
    part_y, part_vz = y + term_y, start_vz + term_v
    for order in range(2, _EVENT_SERIES_ORDER + 1):
        scale = tau * (1.0 / order)
        term_y, term_v = scale * term_v, scale * (-stiffness_rate * term_y - damping_rate * term_v)
        part_y += term_y
        part_vz += term_v
    part_z = contact_rest + part_y
    # The flight after a lift-off: free fall, and db h' = kb (h0 - h) - pe U from h = z - leg (Taylor series).
    flight = dt - tau
    relax_rate = k[block, _K_RELAX_RATE, lane]
    term = -flight * relax_rate * (part_z - leg - h0) - k[block, _K_ACTUATOR_PER_DB, lane] * late_integral * dt
    flight_arch = part_z - leg + term
    for order in range(2, _EVENT_SERIES_ORDER + 1):
        term *= -flight * relax_rate * (1.0 / order)
        flight_arch += term
    # A lift-off at the step's start flies the whole step: the exact flight.
    lifted = fraction > 0.0
    flight_motion = ((part_z + flight * part_vz - 0.5 * GRAVITY * flight * flight, part_vz - GRAVITY * flight,
                      _smaller(_larger(flight_arch, ARCH_MIN_FRACTION * arch_l), ARCH_MAX_FRACTION * arch_l))
                     if lifted else (aerial_z, aerial_vz, aerial_arch))
    # The contact points: at the contact's midpoint, the forces times the contact's share.
    event_arch = 0.5 * (start_z + part_z) - leg
    event_vz = 0.5 * (start_vz + part_vz)
    bias, adhesion = k[block, _K_BIAS, lane], k[block, P_ADHESION, lane]
    constant_adhesion = share * (w[block, _W_VOLTAGE_SQUARE_MEAN, lane] + bias * bias)
    point_forces = (event_arch, event_vz,
                    gain * (share * (kb * (h0 - event_arch) - db * event_vz) - pe * contact_integral) + share * static,
                    adhesion * (constant_adhesion + 2.0 * bias * contact_integral),
                    adhesion * (constant_adhesion - 2.0 * bias * contact_integral))
    # A lift-off ends in flight, a touch-down in contact.
    motion = flight_motion if on_ground else _contact_end(k, block, lane, part_z, part_vz)
    kept_motion = (w[block, _W_NEXT_Z, lane], w[block, _W_NEXT_VZ, lane], w[block, _W_NEXT_ARCH, lane])
    kept_forces = (w[block, _W_MID_ARCH, lane], w[block, _W_MID_VZ, lane], w[block, _W_MID_NORMAL, lane],
                   w[block, _W_MID_ADHESION_LEFT, lane], w[block, _W_MID_ADHESION_RIGHT, lane])
    _store_vertical(w, block, lane, motion if event else kept_motion,
                    (0.0 if on_ground else 1.0) if event else w[block, _W_NEXT_GROUND, lane],
                    share if event else w[block, _W_CONTACT_SHARE, lane], point_forces if event else kept_forces)


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
def _contact_points(w, k, block, lane, dt):
    """The contact points at the midpoint of the step's contact, where the implicit midpoint rule takes the
    friction (after _vertical_step and _located_step; then _friction_exponentials for a SIMD block, then
    _step_robot): the geometry, vertical velocity and normal forces they left, yaw extrapolated with this step's
    yaw rate; the planar velocity is the step's start (the Newton step's starting point). Written to the points'
    work rows; returns which friction exponentials the points need (bits 2 p and 2 p + 1: point p's Gaussian and
    tanh)."""
    arch_l, leg = k[block, P_ARCH_HALF_LENGTH, lane], k[block, P_LEG_HEIGHT, lane]
    wz = w[block, STATE_YAW_RATE, lane]
    mid_arch, mid_vz, normal = w[block, _W_MID_ARCH, lane], w[block, _W_MID_VZ, lane], w[block, _W_MID_NORMAL, lane]
    adhesion_left, adhesion_right = w[block, _W_MID_ADHESION_LEFT, lane], w[block, _W_MID_ADHESION_RIGHT, lane]
    h = _smaller(_larger(mid_arch, ARCH_MIN_FRACTION * arch_l), ARCH_MAX_FRACTION * arch_l)
    span = math.sqrt(arch_l * arch_l - h * h)
    # Eqs. 9-10: foot velocities along the body from the arch's rise (contraction moves the front pads back and
    # the rear legs forward): h/span (1 + leg/h) = (h + leg)/span.
    rise = mid_vz / span
    front_slide = -(h + leg) * rise
    rear_slide = h * rise
    # Eqs. 11, 13: c_tf sin(arccos(h/Arc_l) - beta), expanded (sin(arccos(q)) = span/Arc_l); c_tf/Arc_l is a
    # constant row.
    shift = k[block, P_BODY_SHIFT_X, lane]
    front_x = k[block, _K_CTF_PER_LENGTH, lane] * (span * k[block, _K_COS_BETA, lane]
                                                   - h * k[block, _K_SIN_BETA, lane]) + shift
    rear_x = -front_x - k[block, P_REAR_OFFSET, lane] + 2.0 * shift
    # Eqs. 16-21: a quarter of the load per point pressing, half on each pad when pulling (rear legs then 0).
    front_share = 0.25 * normal if normal >= 0.0 else 0.5 * normal
    rear_normal = _larger(0.25 * normal, 0.0)
    pad_lateral, rear_lateral = k[block, P_PAD_LATERAL, lane], k[block, P_REAR_LATERAL, lane]
    c, sn = _turned(w[block, _W_COS_YAW, lane], w[block, _W_SIN_YAW, lane], MIDPOINT_FRACTION * dt * wz)
    motion = (c, sn, w[block, STATE_VX, lane], w[block, STATE_VY, lane], wz)
    # Points 1 (left pad), 4 (right pad), 2 (left rear), 3 (right rear), written out (no loop: the robot loop
    # must be the innermost one to vectorize).
    return (_store_point(w, k, block, lane, 0, front_x, pad_lateral, front_slide,
                         _larger(front_share + adhesion_left, 0.0), motion)
            | _store_point(w, k, block, lane, 1, front_x, -pad_lateral, front_slide,
                           _larger(front_share + adhesion_right, 0.0), motion)
            | _store_point(w, k, block, lane, 2, rear_x, rear_lateral, rear_slide, rear_normal, motion)
            | _store_point(w, k, block, lane, 3, rear_x, -rear_lateral, rear_slide, rear_normal, motion))


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
def _friction_exponentials(w, k, block, lanes, needed):
    """The exponentials of the friction law (_stribeck_gaussian, _tanh_expm1) at each contact point of a full
    SIMD block, into the points' work rows: computed for the block's lanes only where one of them needs them
    (`needed`: the bitwise or over the lanes of _contact_points), otherwise set to their saturated values, which
    is what the computation gives there (the same bits)."""
    for point in range(_POINTS):
        row = _W_POINTS + point * _POINT_ROWS
        if (needed >> (2 * point)) & 1:
            for lane in range(lanes):
                w[block, row + _PT_GAUSSIAN, lane] = _stribeck_gaussian(w[block, row + _PT_SLIP, lane],
                                                                        k[block, _K_INVERSE_STRIBECK_V, lane])
        else:
            for lane in range(lanes):
                w[block, row + _PT_GAUSSIAN, lane] = _GAUSSIAN_SATURATED
        if (needed >> (2 * point + 1)) & 1:
            for lane in range(lanes):
                w[block, row + _PT_TANH_EXPM1, lane] = _tanh_expm1(w[block, row + _PT_SLIP, lane], k[block, P_KT, lane])
        else:
            for lane in range(lanes):
                w[block, row + _PT_TANH_EXPM1, lane] = _TANH_EXPM1_SATURATED


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
def _stored_point_terms(w, block, lane, point, friction, friction_tangent):
    """_point_terms of a contact point left in its work rows by _contact_points (and _friction_exponentials)."""
    row = _W_POINTS + point * _POINT_ROWS
    alpha, curvature = friction_tangent(w[block, row + _PT_NORMAL, lane], w[block, row + _PT_SLIP, lane],
                                        w[block, row + _PT_GAUSSIAN, lane], w[block, row + _PT_TANH_EXPM1, lane],
                                        friction)
    return _point_terms(w[block, row + _PT_RX, lane], w[block, row + _PT_RY, lane], w[block, row + _PT_UX, lane],
                        w[block, row + _PT_UY, lane], alpha, curvature)


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
def _stage(w, k, block, lane, velocity, friction_tangent):
    """The implicit stage of the planar motion, V = v + (dt/2) M^-1 F(V) from the step's start velocity v,
    solved by one Newton step from v with the friction's exact tangent at the contact points _contact_points left
    (the step's midpoint, linearized at v). Returns V = (vx, vy, yaw rate)."""
    friction = (k[block, P_MU_STATIC, lane], k[block, P_MU_DYNAMIC, lane], k[block, _K_INVERSE_STRIBECK_V, lane],
                k[block, P_STRIBECK_EXP, lane], k[block, P_KT, lane])
    vx, vy, wz = velocity
    # Each left/right pair is summed on its own, one rounding per term: a + b = b + a exactly, so a mirrored robot
    # (bias of the other sign) gets the mirrored sums to the last bit. It must: near a sticking foot the Stribeck
    # slope amplifies any difference (docs/model.md "Time step").
    pads = _pair(_stored_point_terms(w, block, lane, 0, friction, friction_tangent),
                 _stored_point_terms(w, block, lane, 1, friction, friction_tangent))
    rears = _pair(_stored_point_terms(w, block, lane, 2, friction, friction_tangent),
                  _stored_point_terms(w, block, lane, 3, friction, friction_tangent))
    system = _pair(pads, rears)
    a00, a01, a02, a11, a12, a22, f0, f1, f2 = system
    # M/step and I/step are constant rows (the stage's step is dt/2).
    mass_rate, inertia_rate = k[block, _K_MASS_RATE, lane], k[block, _K_INERTIA_RATE, lane]
    a00 += mass_rate
    a11 += mass_rate
    a22 += inertia_rate
    # Newton from v: (M/step + J_F) delta = F(v); symmetric 3x3 by cofactors.
    c00 = a11 * a22 - a12 * a12
    c01 = a02 * a12 - a01 * a22
    c02 = a01 * a12 - a02 * a11
    inverse_det = 1.0 / (a00 * c00 + a01 * c01 + a02 * c02)
    c11 = a00 * a22 - a02 * a02
    c12 = a01 * a02 - a00 * a12
    c22 = a00 * a11 - a01 * a01
    return (vx + (c00 * f0 + c01 * f1 + c02 * f2) * inverse_det, vy + (c01 * f0 + c11 * f1 + c12 * f2) * inverse_det,
            wz + (c02 * f0 + c12 * f1 + c22 * f2) * inverse_det)


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
def _commit_vertical(w, k, block, lane):
    """The end of _step_robot: the vertical motion _vertical_step (and _located_step) left becomes the state, and
    the extremes follow it."""
    z, vz, arch = w[block, _W_NEXT_Z, lane], w[block, _W_NEXT_VZ, lane], w[block, _W_NEXT_ARCH, lane]
    airborne = w[block, _W_NEXT_GROUND, lane] < 0.5
    # In contact the candidate is -_HUGE, by a subtraction: a select of the constant made this loop 3x slower.
    clearance = _larger(w[block, _W_CLEARANCE, lane],
                        z - k[block, P_LEG_HEIGHT, lane] - arch - (0.0 if airborne else _HUGE))
    arch_min, arch_max = _smaller(w[block, _W_ARCH_MIN, lane], arch), _larger(w[block, _W_ARCH_MAX, lane], arch)
    # Every row is read above and written once below, unconditionally (a conditional store would branch).
    w[block, STATE_Z, lane], w[block, STATE_VZ, lane], w[block, STATE_ARCH, lane] = z, vz, arch
    w[block, _W_CLEARANCE, lane], w[block, _W_ARCH_MIN, lane] = clearance, arch_min
    w[block, _W_ARCH_MAX, lane] = arch_max
    w[block, _W_GROUND, lane] = 0.0 if airborne else 1.0


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', inline='always')
def _step_robot(w, k, block, lane, dt, friction_tangent):
    """The rest of the step of the robot in lane `lane` of block `block` of the work rows w and constant rows k,
    after _contact_points and _friction_exponentials: the planar motion, the implicit
    midpoint stage over the step's contact part (the friction multiplied by the contact share) and the planar
    velocity constant in its flight part; then the vertical motion _vertical_step left (_commit_vertical).
    Branch-free, so the loop over robots compiles to SIMD. friction_tangent is _friction_tangent (SIMD) or
    _friction_tangent_scalar."""
    vx, vy, wz = w[block, STATE_VX, lane], w[block, STATE_VY, lane], w[block, STATE_YAW_RATE, lane]
    c, sn = w[block, _W_COS_YAW, lane], w[block, _W_SIN_YAW, lane]
    # The implicit midpoint rule on the planar motion: the friction at the contact's midpoint.
    mid = _stage(w, k, block, lane, (vx, vy, wz), friction_tangent)
    end_vx, end_vy, end_wz = 2.0 * mid[0] - vx, 2.0 * mid[1] - vy, 2.0 * mid[2] - wz
    # The step moves by the contact share of dt times the midpoint velocity (a whole step in contact: share 1,
    # exactly dt W) and, in its flight part, by the velocity the robot flies with: the end's after a lift-off,
    # the start's before a touch-down (a whole flight: share 0, mid = the start's velocity).
    share = w[block, _W_CONTACT_SHARE, lane]
    flies = (1.0 - share) * dt
    first = w[block, _W_GROUND, lane] > 0.5
    dx = share * dt * mid[0] + flies * (end_vx if first else vx)
    dy = share * dt * mid[1] + flies * (end_vy if first else vy)
    turn = share * dt * mid[2] + flies * (end_wz if first else wz)
    x = w[block, STATE_X, lane] + dx
    y = w[block, STATE_Y, lane] + dy
    yaw = w[block, STATE_YAW, lane] + turn
    w[block, STATE_X, lane], w[block, STATE_Y, lane], w[block, STATE_YAW, lane] = x, y, yaw
    w[block, STATE_VX, lane], w[block, STATE_VY, lane], w[block, STATE_YAW_RATE, lane] = end_vx, end_vy, end_wz
    _commit_vertical(w, k, block, lane)
    # Turn (cos yaw, sin yaw) by this step's angle instead of calling cos and sin.
    w[block, _W_COS_YAW, lane], w[block, _W_SIN_YAW, lane] = _turned(c, sn, turn)
    w[block, _W_SUM_X, lane] += x
    w[block, _W_SUM_Y, lane] += y
    w[block, _W_SUM_YAW, lane] += yaw


@numba.njit(cache=True, fastmath=_FAST_MATH, error_model='numpy', nogil=True)
def _advance(state, contact, phase, commands, params, dt, n_steps, sample_steps, samples, extremes, lanes,
             locate_events):
    """Advance every robot by n_steps of dt; write the mean (x, y, yaw) of each window of sample_steps; raise
    extremes (EXTREME_*) to the highest foot clearance and the widest arch range reached.

    One robot's contact step is a chain of dependent square roots and divisions; the robots are independent,
    so they run side by side in SIMD lanes: blocks of _LANES robots, rows (work w, constants k) of _LANES
    values each, so that the compiler sees rows a constant stride apart and vectorizes the loop over lanes.
    Lanes past the last robot repeat it and are never written back. A full block's step is three loops over its
    lanes: the contact points (_contact_points), their friction law's exponentials, skipped for a point whose
    feet all slide (_friction_exponentials: a branch per block, which a loop over lanes cannot have), the rest
    (_step_robot)."""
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
        to_mid = oscillator_propagator(p[P_KB], p[P_DB], p[P_VERTICAL_MASS], MIDPOINT_FRACTION * dt)
        step = oscillator_propagator(p[P_KB], p[P_DB], p[P_VERTICAL_MASS], dt)
        k[block, _K_MID00, lane], k[block, _K_MID01, lane] = to_mid[0], to_mid[1]
        k[block, _K_MID10, lane], k[block, _K_MID11, lane] = to_mid[2], to_mid[3]
        k[block, _K_STEP00, lane], k[block, _K_STEP01, lane] = step[0], step[1]
        k[block, _K_STEP10, lane], k[block, _K_STEP11, lane] = step[2], step[3]
        # Reciprocals of constants, so that the step divides only by what changes.
        k[block, _K_CTF_PER_LENGTH, lane] = p[P_CTF] / p[P_ARCH_HALF_LENGTH]
        k[block, _K_INVERSE_STRIBECK_V, lane] = 1.0 / p[P_STRIBECK_V]
        k[block, _K_INVERSE_KB, lane] = 1.0 / p[P_KB]
        k[block, _K_STIFFNESS_RATE, lane] = p[P_KB] / p[P_VERTICAL_MASS]
        k[block, _K_DAMPING_RATE, lane] = p[P_DB] / p[P_VERTICAL_MASS]
        k[block, _K_ACTUATOR_RATE, lane] = p[P_PE] / p[P_VERTICAL_MASS]
        k[block, _K_CONTACT_REST, lane] = p[P_LEG_HEIGHT] + p[P_ARCH_REST] - p[P_VERTICAL_WEIGHT] / p[P_KB]
        k[block, _K_RELAX_RATE, lane] = p[P_KB] / p[P_DB]
        k[block, _K_ACTUATOR_PER_DB, lane] = p[P_PE] / p[P_DB]
        k[block, _K_LOCATE_EVENTS, lane] = 1.0 if locate_events else 0.0
        k[block, _K_MASS_RATE, lane] = p[P_MASS] / (MIDPOINT_FRACTION * dt)
        k[block, _K_INERTIA_RATE, lane] = p[P_INERTIA] / (MIDPOINT_FRACTION * dt)
        phase_step = k[block, _K_PHASE_STEP, lane]
        k[block, _K_INVERSE_PHASE_STEP, lane] = 1.0 / phase_step if phase_step > 0.0 else 0.0
        w[block, :STATE_SIZE, lane] = state[r]
        w[block, _W_GROUND, lane] = 1.0 if contact[r] > 0 else 0.0
        w[block, _W_COS_YAW, lane] = math.cos(state[r, STATE_YAW])
        w[block, _W_SIN_YAW, lane] = math.sin(state[r, STATE_YAW])
        w[block, _W_PHASE, lane] = phase[r]
        w[block, _W_DRIVE_END, lane] = k[block, _K_HALF_VPP, lane] * _drive_start(phase[r], cmd[CMD_SQUARE])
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
            # The drive (trigonometric calls for sine robots) stays out of the vectorized loop; lanes past the
            # last robot are never read in a block that is not full.
            for lane in range(block_lanes):
                half_vpp, phase_step = k[block, _K_HALF_VPP, lane], k[block, _K_PHASE_STEP, lane]
                mean, mean_square = _drive_means(w[block, _W_PHASE, lane], phase_step,
                                                 k[block, _K_INVERSE_PHASE_STEP, lane], k[block, _K_SQUARE, lane])
                w[block, _W_VOLTAGE_MEAN, lane] = half_vpp * mean
                w[block, _W_VOLTAGE_SQUARE_MEAN, lane] = half_vpp * half_vpp * mean_square
                finish, switch = _drive_end(w[block, _W_PHASE, lane], phase_step,
                                            k[block, _K_INVERSE_PHASE_STEP, lane], k[block, _K_SQUARE, lane])
                # The step starts where the last one ended (one sine call per step, not two).
                w[block, _W_DRIVE_START, lane] = w[block, _W_DRIVE_END, lane]
                w[block, _W_DRIVE_END, lane], w[block, _W_SWITCH, lane] = half_vpp * finish, switch
                next_phase = w[block, _W_PHASE, lane] + phase_step
                w[block, _W_PHASE, lane] = next_phase - 2.0 * math.pi if next_phase > 2.0 * math.pi else next_phase
            if vectorized:
                # A switch inside the step (a lift-off or touch-down: a few steps per drive cycle) is located for
                # the block only when one of its lanes has one (a branch per block, like the exponentials').
                events = 0
                for lane in range(lanes):
                    events |= _vertical_step(w, k, block, lane, dt)
                if events:
                    for lane in range(lanes):
                        _located_step(w, k, block, lane, dt)
                needed = 0
                for lane in range(lanes):
                    needed |= _contact_points(w, k, block, lane, dt)
                _friction_exponentials(w, k, block, lanes, needed)
                for lane in range(lanes):
                    _step_robot(w, k, block, lane, dt, _friction_tangent)
            else:
                for lane in range(block_lanes):
                    if _vertical_step(w, k, block, lane, dt):
                        _located_step(w, k, block, lane, dt)
                    _contact_points(w, k, block, lane, dt)  # the scalar law computes its own exponentials
                    _step_robot(w, k, block, lane, dt, _friction_tangent_scalar)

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

    def __init__(self, params: np.ndarray, dt: float = 1e-5, initial_state: np.ndarray = None, threads: int = 1,
                 locate_events: bool = None):
        """threads > 1 splits the robots into that many groups of whole SIMD blocks, integrated at once on
        threads (the compiled integrator releases the GIL). locate_events: the contact <-> flight switches
        located inside the step (default: LOCATE_EVENTS, read when the fleet is made)."""
        self.locate_events = bool(LOCATE_EVENTS if locate_events is None else locate_events)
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
                     _LANES, self.locate_events)

        blocks = -(-self.size // _LANES)
        groups = min(self.threads, blocks)
        if groups == 1:
            advance_rows(slice(None))
        else:
            # Whole blocks per thread (a robot's arithmetic then does not depend on the split), balanced by cost:
            # the last block, if not full, runs the scalar law.
            costs = np.ones(blocks)
            if self.size % _LANES:
                costs[-1] = (self.size % _LANES) * _SCALAR_ROBOT_COST / _LANES
            cumulative = np.concatenate([[0.0], np.cumsum(costs)])
            edges = [int(np.argmin(np.abs(cumulative - i * cumulative[-1] / groups))) * _LANES
                     for i in range(groups)] + [self.size]
            list(self._pool.map(advance_rows, [slice(a, b) for a, b in zip(edges[:-1], edges[1:]) if a < b]))
        return samples

    def poses(self) -> np.ndarray:
        """(N, 3): x, y, yaw (unwrapped) of each robot's CG."""
        return self.state[:, [STATE_X, STATE_Y, STATE_YAW]].copy()
