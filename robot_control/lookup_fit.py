"""Fitting the calibration table: smooth surfaces over (Vpp, bias), shape-constrained and robust to scatter.

Two surfaces over the AC amplitude Vpp and the signed footpad bias, each a tensor product of clamped B-splines
with a penalty on the roughness of the coefficients (a "P-spline": it stays smooth between grid points and
where data are missing, and it works on a full sim grid as on a few tracked video points):

* the signed path curvature kappa = 1/R [1/m], REP 103 sign (> 0: counterclockwise, a left turn). Curvature
  rather than radius keeps the function finite through straight motion (kappa = 0). It is constrained to be
  non-increasing in bias at every Vpp, the physics of Section 6: a larger |bias| makes a larger normal-force
  difference between the front pads, a larger steering torque, a smaller radius, and the sign of the bias picks
  the side. So |R| falls as |bias| grows on both sides of the bias that drives straight (0 for a symmetric
  robot; a built robot may need a trim, which the fit keeps). B-spline coefficients that are non-increasing
  along the bias axis make the surface non-increasing in bias; the fit imposes exactly that, as bounds on the
  coefficient steps.
* the speed [m/s], unconstrained: how speed depends on Vpp and bias near resonance is what is being measured.

Hopping gaits at high Vpp are chaotic and single measurements scatter. Each surface is fitted by iteratively
reweighted least squares with Huber weights (scale: the median absolute residual), every step a linear
least-squares problem with bounds (scipy.optimize.lsq_linear), so an outlier pulls the surface little. The
residual of every point is returned with the fit and kept in the table file.

A sim sweep is another kind of data: the simulated robot is deterministic, and its curvature is a staircase
in bias (gait regimes: at 269 Vpp on paper, R 14 mm up to -95 V, 24-27 mm at -90..-85 V, 40-54 mm at
-80..-50 V, > 118 mm from -45 V), with steps of up to 48 1/m between two 25 V grid points. The smooth fit
(knots ~70 V apart) spreads each step over +-50 V and put the closed-loop test's turn (0.06 m/s, 2 rad/s) on a
drive the simulator turns on R 46.6 mm, not 30 (bench/lookup_accuracy.py). So `calibrate` fits its sweeps at
the grid's resolution (grid_fit_options: one basis function per swept value along each axis, a tenth of the
roughness penalty), on a 10 V bias grid; the shape constraint and the robust weights stay. Measured points
added to such a table (a tracked video) refit it with the defaults, robust to their scatter.
"""
from dataclasses import dataclass

import numpy as np
from scipy.interpolate import BSpline
from scipy.optimize import lsq_linear

MAX_BASIS_VPP = 6      # basis functions along Vpp at most (fewer when the table has fewer distinct Vpp)
MAX_BASIS_BIAS = 10    # along bias
DEGREE = 3             # cubic, where the data allow
SMOOTHING = 0.05       # roughness penalty weight per data point (dimensionless: it weighs coefficient steps)
HUBER_K = 1.345        # Huber threshold in robust standard deviations (95 % efficiency on Gaussian noise)
IRLS_ITERATIONS = 30
MAD_TO_SIGMA = 1.4826
MAX_DEGREE = 5         # a surface read from a file: higher degrees, or more knots, are not a fit of ours
MAX_KNOTS = 64
MAX_GRID_BASIS = MAX_KNOTS - DEGREE - 1  # grid_fit_options: the most basis functions a table file can hold
GRID_SMOOTHING = 0.005  # grid_fit_options: enough to bridge a missing (stuck) point, not to smear a step


@dataclass(frozen=True)
class Surface:
    """f(vpp, bias) = sum_ij C_ij B_i(vpp) B_j(bias); arguments outside the knot span are clamped to it."""
    vpp_knots: np.ndarray
    vpp_degree: int
    bias_knots: np.ndarray
    bias_degree: int
    coefficients: np.ndarray  # (number of Vpp basis functions, number of bias basis functions)

    @property
    def vpp_range(self):
        return float(self.vpp_knots[0]), float(self.vpp_knots[-1])

    @property
    def bias_range(self):
        return float(self.bias_knots[0]), float(self.bias_knots[-1])

    def grid(self, vpp_values, bias_values) -> np.ndarray:
        """Values on the grid vpp_values x bias_values: shape (len(vpp_values), len(bias_values))."""
        return (design_matrix(self.vpp_knots, self.vpp_degree, vpp_values) @ self.coefficients
                @ design_matrix(self.bias_knots, self.bias_degree, bias_values).T)

    def __call__(self, vpp, bias) -> np.ndarray:
        vpp, bias = np.broadcast_arrays(np.asarray(vpp, dtype=float), np.asarray(bias, dtype=float))
        by_vpp = design_matrix(self.vpp_knots, self.vpp_degree, vpp.ravel())
        by_bias = design_matrix(self.bias_knots, self.bias_degree, bias.ravel())
        return np.einsum('pi,ij,pj->p', by_vpp, self.coefficients, by_bias).reshape(vpp.shape)

    def to_dict(self) -> dict:
        return {'vpp_knots': [float(v) for v in self.vpp_knots], 'vpp_degree': int(self.vpp_degree),
                'bias_knots': [float(v) for v in self.bias_knots], 'bias_degree': int(self.bias_degree),
                'coefficients': [[float(v) for v in row] for row in self.coefficients]}

    @classmethod
    def from_dict(cls, data: dict) -> 'Surface':
        surface = cls(np.asarray(data['vpp_knots'], dtype=float), int(data['vpp_degree']),
                      np.asarray(data['bias_knots'], dtype=float), int(data['bias_degree']),
                      np.atleast_2d(np.asarray(data['coefficients'], dtype=float)))
        for name, knots, degree in (('vpp', surface.vpp_knots, surface.vpp_degree),
                                    ('bias', surface.bias_knots, surface.bias_degree)):
            if not 0 <= degree <= MAX_DEGREE:
                raise ValueError(f'{name}_degree must be 0..{MAX_DEGREE}, not {degree}')
            if knots.ndim != 1 or not 2 * (degree + 1) <= len(knots) <= MAX_KNOTS:
                raise ValueError(f'{name}_knots must be a list of {2 * (degree + 1)}..{MAX_KNOTS} numbers')
            if not (np.all(np.isfinite(knots)) and np.all(np.diff(knots) >= 0) and knots[-1] > knots[0]):
                raise ValueError(f'{name}_knots must be finite, non-decreasing and span an interval')
        expected = (len(surface.vpp_knots) - surface.vpp_degree - 1, len(surface.bias_knots) - surface.bias_degree - 1)
        if surface.coefficients.shape != expected:
            raise ValueError(f'coefficients have shape {surface.coefficients.shape}, the knots need {expected}')
        if not np.all(np.isfinite(surface.coefficients)):
            raise ValueError('coefficients are not all finite')
        return surface


def axis_knots(values, max_basis: int):
    """A clamped, uniform knot vector and degree for one axis with the given sample values.

    As many basis functions as distinct values, up to max_basis; one distinct value gives a constant.
    """
    distinct = np.unique(np.asarray(values, dtype=float))
    low, high = float(distinct[0]), float(distinct[-1])
    if high <= low:  # one value: a constant over a unit span around it
        low, high = low - 0.5, high + 0.5
    count = int(min(max_basis, len(distinct)))
    degree = min(DEGREE, count - 1)
    interior = np.linspace(low, high, count - degree + 1)[1:-1]
    return np.concatenate([[low] * (degree + 1), interior, [high] * (degree + 1)]), degree


def design_matrix(knots, degree, x) -> np.ndarray:
    """B-spline basis values (len(x), number of basis functions) at x clamped into the knot span."""
    x = np.clip(np.atleast_1d(np.asarray(x, dtype=float)), knots[0], knots[-1])
    return BSpline.design_matrix(x, knots, degree).toarray()


def _difference_operator(count: int) -> np.ndarray:
    """Second differences of count coefficients (first differences for two, none for one)."""
    order = min(2, count - 1)
    return np.diff(np.eye(count), n=order, axis=0) if order > 0 else np.zeros((0, count))


def _steps_to_coefficients(n_vpp: int, n_bias: int) -> np.ndarray:
    """Matrix from parameters (a_i, d_ij >= 0) to C with C_ij = a_i - sum_{m <= j} d_im, flattened C order."""
    size = n_vpp * n_bias
    matrix = np.zeros((size, size))
    for i in range(n_vpp):
        for j in range(n_bias):
            row = i * n_bias + j
            matrix[row, i * n_bias] = 1.0  # a_i sits where d_i0 would be: column i*n_bias
            matrix[row, i * n_bias + 1:i * n_bias + j + 1] = -1.0
    return matrix


def fit_surface(vpp, bias, values, vpp_knots, bias_knots, non_increasing_in_bias: bool, smoothing=SMOOTHING):
    """Robust P-spline fit of values at (vpp, bias) on the given knots; returns (Surface, residuals)."""
    vpp, bias, values = (np.asarray(v, dtype=float) for v in (vpp, bias, values))
    (vpp_knots, vpp_degree), (bias_knots, bias_degree) = vpp_knots, bias_knots
    by_vpp = design_matrix(vpp_knots, vpp_degree, vpp)
    by_bias = design_matrix(bias_knots, bias_degree, bias)
    n_vpp, n_bias = by_vpp.shape[1], by_bias.shape[1]
    design = (by_vpp[:, :, None] * by_bias[:, None, :]).reshape(len(values), n_vpp * n_bias)
    roughness = np.vstack([np.kron(_difference_operator(n_vpp), np.eye(n_bias)),
                           np.kron(np.eye(n_vpp), _difference_operator(n_bias))])
    if non_increasing_in_bias:
        to_coefficients = _steps_to_coefficients(n_vpp, n_bias)
        lower = np.zeros(n_vpp * n_bias)
        lower[::n_bias] = -np.inf  # the a_i are free, the steps d_ij are >= 0
    else:
        to_coefficients = np.eye(n_vpp * n_bias)
        lower = np.full(n_vpp * n_bias, -np.inf)
    design, roughness = design @ to_coefficients, roughness @ to_coefficients
    penalty = np.sqrt(smoothing * len(values) / max(len(roughness), 1)) * roughness
    weights = np.ones(len(values))
    parameters = None
    for _ in range(IRLS_ITERATIONS):
        root = np.sqrt(weights)
        system = np.vstack([root[:, None] * design, penalty])
        target = np.concatenate([root * values, np.zeros(len(penalty))])
        parameters = lsq_linear(system, target, bounds=(lower, np.inf), method='bvls').x
        residuals = values - design @ parameters
        scale = MAD_TO_SIGMA * np.median(np.abs(residuals))
        if scale <= 1e-12 * max(np.abs(values).max(), 1e-12):
            break
        new_weights = np.minimum(1.0, HUBER_K * scale / np.maximum(np.abs(residuals), 1e-300))
        if np.max(np.abs(new_weights - weights)) < 1e-4:
            break
        weights = new_weights
    coefficients = (to_coefficients @ parameters).reshape(n_vpp, n_bias)
    surface = Surface(vpp_knots, vpp_degree, bias_knots, bias_degree, coefficients)
    return surface, values - surface(vpp, bias)


@dataclass(frozen=True)
class LookupFit:
    """The fitted curvature and speed surfaces and the residual of every table point (NaN where unused)."""
    curvature: Surface
    speed: Surface
    curvature_residuals: np.ndarray  # [1/m], NaN at stuck points (no curvature measured)
    speed_residuals: np.ndarray      # [m/s]

    def rms(self) -> dict:
        return {'curvature_1_m': float(np.sqrt(np.nanmean(self.curvature_residuals ** 2))),
                'speed_m_s': float(np.sqrt(np.mean(self.speed_residuals ** 2)))}


def grid_fit_options(vpps, biases) -> dict:
    """fit_lookup options for a sweep over the grid vpps x biases: a basis function per swept value."""
    return {'max_basis': (min(len(np.unique(vpps)), MAX_GRID_BASIS), min(len(np.unique(biases)), MAX_GRID_BASIS)),
            'smoothing': GRID_SMOOTHING}


def fit_lookup(vpp, bias, speed, curvature, max_basis=(MAX_BASIS_VPP, MAX_BASIS_BIAS),
               smoothing=SMOOTHING) -> LookupFit:
    """Fit both surfaces to table points; curvature is NaN at stuck points, which only the speed fit uses.

    max_basis: basis functions along (Vpp, bias) at most; smoothing: the roughness penalty weight per point.
    """
    vpp, bias, speed, curvature = (np.asarray(v, dtype=float) for v in (vpp, bias, speed, curvature))
    if len(vpp) == 0:
        raise ValueError('no table points to fit')
    if not (np.all(np.isfinite(vpp)) and np.all(np.isfinite(bias)) and np.all(np.isfinite(speed))):
        raise ValueError('table points need finite vpp, bias and speed')
    moving = np.isfinite(curvature)
    if not moving.any():
        raise ValueError('no table point moves: nothing to fit a curvature to')
    knots = axis_knots(vpp, max_basis[0]), axis_knots(bias, max_basis[1])
    speed_surface, speed_residuals = fit_surface(vpp, bias, speed, *knots, False, smoothing)
    curvature_surface, moving_residuals = fit_surface(vpp[moving], bias[moving], curvature[moving], *knots,
                                                      True, smoothing)
    curvature_residuals = np.full(len(vpp), np.nan)
    curvature_residuals[moving] = moving_residuals
    return LookupFit(curvature_surface, speed_surface, curvature_residuals, speed_residuals)
