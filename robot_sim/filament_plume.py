"""A turbulent gas plume made of filaments (Farrell et al. 2002, the model of GADEN), pure numpy, seeded.

The leak releases filaments at `release_rate_hz`; each carries an equal share of the leaked vapour volume
and is a 3D Gaussian puff. Three scales of air motion act on them, as in Farrell's model:

- large scale, the wind: the fan's mean flow plus a meander, coloured noise (Ornstein-Uhlenbeck, correlation
  time `correlation_s`) in the wind's direction and speed. Farrell drives the noise in at the boundaries of
  a wind grid and lets it advect across; here the same happens in closed form under Taylor's frozen-turbulence
  hypothesis: the wind at a point is the inlet's wind of (distance downstream from the inlet) / (mean speed)
  ago, so a gust or a swing of direction travels down the plume with the flow and the plume snakes. Around
  the pipe (a cylinder lying on the table) the wind's component across the pipe follows the 2D potential flow
  around a circle; along the pipe it passes unchanged.
- middle scale: each filament's centre does a random walk with diffusivity `centre_diffusivity` (eddies of
  about a filament's size moving it relative to the plume's centre line: the patchiness).
- small scale: each filament grows, sigma^2 = sigma0^2 + 2 (D_molecular + D_relative) * age.

The concentration at a point is the sum of the filaments' Gaussians plus their mirror images in the table,
which reflects gas (a filament centre that crosses it is reflected, so no vapour passes the floor); a centre
that enters the pipe is reflected off its surface. Filaments whose centre leaves the domain are dropped (the
vapour they carried is counted in `removed_m3`).

Limits the tests check (test/test_gas_filaments.py): in a steady wind the mean over realizations of this
model is the closed-form plume of robot_sim.plume with D = D_molecular + D_relative + D_centre; the vapour
in the air plus the vapour removed equals the vapour released, and the integral of the concentration over
space equals the vapour in the air.

Time only moves forward: `concentration_ppm(x, y, z, t)` first advances the world to time t (in fixed steps of
`time_step_s`, so a world's history depends on its seed alone, not on when it is sampled), then evaluates. At
t = 0 the leak has been open for `spinup_s` already, so the plume is developed when a survey starts.
"""
import math
from dataclasses import dataclass
from typing import Optional, Sequence, Tuple

import numba
import numpy as np

from robot_sim.plume import PPM, Source

MAX_RELEASE_RATE_HZ = 1000.0
MIN_TIME_STEP_S, MAX_TIME_STEP_S = 1e-3, 1.0
MAX_SPINUP_S = 3600.0
MAX_DOMAIN_M = 100.0
MAX_HISTORY_STEPS = 1e6  # slots of the frozen-turbulence memory
ALWAYS = -1e300  # start time of a source that has always leaked
NEGLIGIBLE_EXPONENT = 30.0  # a filament farther than sqrt(60) sigma adds < 1e-13 of its peak: skipped
NORMAL_BLOCK_ROWS = 32768  # random numbers are drawn in blocks of this many rows of 3

@dataclass(frozen=True)
class Meander:
    """Coloured noise in the large-scale wind: standard deviations and correlation time."""
    direction_std_rad: float = 0.0
    speed_std_fraction: float = 0.0  # of the mean speed
    correlation_s: float = 5.0


@dataclass(frozen=True)
class FilamentSettings:
    release_rate_hz: float
    initial_sigma_m: float
    molecular_diffusivity_m2_per_s: float
    relative_diffusivity_m2_per_s: float  # turbulent growth of a filament (eddies smaller than it)
    centre_diffusivity_m2_per_s: float    # random walk of a filament's centre (eddies about its size)
    time_step_s: float = 0.05
    spinup_s: float = 60.0

    @property
    def growth_diffusivity_m2_per_s(self) -> float:
        return self.molecular_diffusivity_m2_per_s + self.relative_diffusivity_m2_per_s


@dataclass(frozen=True)
class Pipe:
    """A cylinder lying on the table (its axis at height radius) from axis_start to axis_end (horizontal)."""
    axis_start_m: Tuple[float, float]
    axis_end_m: Tuple[float, float]
    radius_m: float


@dataclass(frozen=True)
class Domain:
    """Filaments whose centre leaves this box are dropped."""
    x_m: Tuple[float, float]
    y_m: Tuple[float, float]
    z_max_m: float


@dataclass(frozen=True)
class FilamentWorldSpec:
    sources: Sequence[Source]
    mean_wind_m_per_s: Tuple[float, float]
    meander: Meander
    filaments: FilamentSettings
    domain: Domain
    pipe: Optional[Pipe] = None
    floor: bool = True
    background_ppm: float = 0.0
    seed: int = 0


@numba.njit(cache=True, fastmath=True)
def _step_filaments(position, sigma2, volume, count, kicks, history, head, wind, pipe, domain, walk_std, growth,
                    dt, floor):
    """Advance the first `count` filaments one step in place; drop those leaving the domain (compacting the
    arrays). wind = (mean speed, mean direction, axis x, axis y, inlet coordinate); pipe = (has pipe, start x,
    start y, along x, along y, length, radius); domain = (x low, x high, y low, y high, z high). Returns the
    new count and the vapour volume dropped."""
    speed0, direction0, axis_x, axis_y, inlet = wind[0], wind[1], wind[2], wind[3], wind[4]
    has_pipe, sx, sy, ax, ay, length, a = pipe[0] > 0.5, pipe[1], pipe[2], pipe[3], pipe[4], pipe[5], pipe[6]
    a2 = a * a
    slots = history.shape[0]
    kept, removed = 0, 0.0
    for i in range(count):
        x, y, z = position[i, 0], position[i, 1], position[i, 2]
        # Large scale: the inlet's wind of (distance downstream) / (mean speed) ago (frozen turbulence).
        delay = 0
        if speed0 > 0.0:
            delay = int(round(((x * axis_x + y * axis_y) - inlet) / (speed0 * dt)))
            delay = min(max(delay, 0), slots - 1)
        k = (head - delay) % slots
        speed = speed0 * max(1.0 + history[k, 1], 0.0)
        direction = direction0 + history[k, 0]
        wx, wy, wz = speed * math.cos(direction), speed * math.sin(direction), 0.0
        if has_pipe:
            # Across the pipe, 2D potential flow around a circle: with zeta = n + i z about the axis,
            # conj(w) = V (1 - a^2 / zeta^2): u_n = V (1 - a^2 (n^2 - z^2) / r^4), u_z = -2 V a^2 n z / r^4.
            rx, ry = x - sx, y - sy
            axial, n, h = rx * ax + ry * ay, ry * ax - rx * ay, z - a
            r2 = n * n + h * h
            if 0.0 <= axial <= length and r2 >= a2:
                across, along = wy * ax - wx * ay, wx * ax + wy * ay
                r4 = r2 * r2
                u_n = across * (1.0 - a2 * (n * n - h * h) / r4)
                wx, wy, wz = along * ax - u_n * ay, along * ay + u_n * ax, -2.0 * across * a2 * n * h / r4
        # Middle scale: the centre's random walk.
        x += wx * dt + walk_std * kicks[i, 0]
        y += wy * dt + walk_std * kicks[i, 1]
        z += wz * dt + walk_std * kicks[i, 2]
        if floor and z < 0.0:
            z = -z
        if has_pipe:
            # A centre inside the pipe is mirrored in its surface: r -> 2a - r about the axis.
            rx, ry = x - sx, y - sy
            axial, n, h = rx * ax + ry * ay, ry * ax - rx * ay, z - a
            r = math.sqrt(n * n + h * h)
            if 0.0 <= axial <= length and r < a:
                if r < 1e-9:
                    n, r = 1e-9, 1e-9
                grow = (2.0 * a - r) / r - 1.0
                x -= grow * n * ay
                y += grow * n * ax
                z += grow * h
        if domain[0] <= x <= domain[1] and domain[2] <= y <= domain[3] and z <= domain[4]:
            position[kept, 0], position[kept, 1], position[kept, 2] = x, y, z
            sigma2[kept] = sigma2[i] + growth * dt  # small scale: the filament grows
            volume[kept] = volume[i]
            kept += 1
        else:
            removed += volume[i]
    return kept, removed


@numba.njit(cache=True, fastmath=True)
def _advance(steps, time, dt, position, sigma2, volume, count, normals, cursor, history, head, noise, noise_decay,
             noise_innovation, sources, source_volume, source_start, credit, release_per_step, initial_sigma2, wind,
             pipe, domain, walk_std, growth, floor):
    """Up to `steps` steps of the world in place: release, move and grow filaments, advance the meander.
    Stops early, before a step it cannot take, when the filament arrays are full or the block of normal
    numbers runs short (the caller grows or refills and calls again), so the history depends on the seed
    only. Returns (steps done, count, head, cursor, vapour removed, vapour released)."""
    slots = history.shape[0]
    removed, released = 0.0, 0.0
    for done in range(steps):
        now = time + done * dt
        new = 0
        for i in range(sources.shape[0]):
            if source_start[i] <= now:
                new += int(credit[i] + release_per_step)
        if count + new > position.shape[0] or cursor + count + new + 1 > normals.shape[0]:
            return done, count, head, cursor, removed, released
        for i in range(sources.shape[0]):
            if source_start[i] > now:
                continue
            credit[i] += release_per_step
            k = int(credit[i])
            credit[i] -= k
            for _ in range(k):
                position[count, 0], position[count, 1], position[count, 2] = sources[i, 0], sources[i, 1], sources[i, 2]
                sigma2[count] = initial_sigma2
                volume[count] = source_volume[i]
                released += source_volume[i]
                count += 1
        kicks = normals[cursor:cursor + count]
        count, gone = _step_filaments(position, sigma2, volume, count, kicks, history, head, wind, pipe, domain,
                                      walk_std, growth, dt, floor)
        removed += gone
        cursor += kicks.shape[0]
        for k in range(2):
            noise[k] = noise[k] * noise_decay + noise_innovation[k] * normals[cursor, k]
        cursor += 1
        head = (head + 1) % slots
        history[head, 0], history[head, 1] = noise[0], noise[1]
    return steps, count, head, cursor, removed, released


@numba.njit(cache=True, fastmath=True)
def _concentration(points, position, sigma2, volume, count, floor, out):
    """Adds to out[j] the volume fraction of the filaments at points[j] (with their images in the floor)."""
    for i in range(count):
        inverse = 0.5 / sigma2[i]
        peak = volume[i] / (2.0 * math.pi * sigma2[i]) ** 1.5
        fx, fy, fz = position[i, 0], position[i, 1], position[i, 2]
        for j in range(points.shape[0]):
            dx, dy = points[j, 0] - fx, points[j, 1] - fy
            horizontal = dx * dx + dy * dy
            if horizontal * inverse > NEGLIGIBLE_EXPONENT:
                continue
            above = points[j, 2] - fz
            vertical = math.exp(-above * above * inverse)
            if floor:
                below = points[j, 2] + fz
                vertical += math.exp(-below * below * inverse)
            out[j] += peak * math.exp(-horizontal * inverse) * vertical


class FilamentPlume:
    """One realization of the filament world: advance it in time, sample it anywhere."""

    def __init__(self, spec: FilamentWorldSpec, seed: Optional[int] = None):
        check_spec(spec)
        self.spec = spec
        self.sources = tuple(spec.sources)
        self.rng = np.random.default_rng(spec.seed if seed is None else seed)
        f, d, m = spec.filaments, spec.domain, spec.meander
        self.dt = f.time_step_s
        self._position = np.empty((64, 3))
        self._sigma2 = np.empty(64)
        self._volume = np.empty(64)  # m^3 of pure vapour per filament
        self.count = 0
        self.released_m3 = 0.0
        self.removed_m3 = 0.0
        self._release_credit = np.zeros(len(self.sources))
        mean = np.asarray(spec.mean_wind_m_per_s, float)
        speed = float(np.hypot(*mean))
        direction = math.atan2(mean[1], mean[0]) if speed > 0 else 0.0
        axis = np.array([math.cos(direction), math.sin(direction)])
        # Frozen turbulence: the noise at the inlet (the domain's most upwind corner) is remembered for as
        # long as the flow takes to cross the domain; a point further downstream sees an older value.
        corners = np.array([(x, y) for x in d.x_m for y in d.y_m]) @ axis
        crossing_s = float(np.ptp(corners)) / speed if speed > 0 else 0.0
        self._wind = np.array([speed, direction, axis[0], axis[1], corners.min()])
        self._history = np.zeros((int(math.ceil(crossing_s / self.dt)) + 2, 2))  # (direction, speed) noise
        self._noise_decay = math.exp(-self.dt / m.correlation_s)
        noise_std = np.array([m.direction_std_rad, m.speed_std_fraction])
        self._noise_innovation = math.sqrt(1.0 - self._noise_decay ** 2) * noise_std
        # The history starts filled from the stationary distribution, as if the meander had always run.
        self._noise = self.rng.standard_normal(2) * noise_std
        for slot in range(len(self._history)):
            self._noise = self._noise * self._noise_decay + self._noise_innovation * self.rng.standard_normal(2)
            self._history[slot] = self._noise
        self._head = len(self._history) - 1
        self._sources = np.array([s.position_m for s in self.sources], float).reshape(-1, 3)
        self._source_volume = np.array([s.emission_m3_per_s / f.release_rate_hz for s in self.sources], float)
        # Leaking since forever: a start long before any time (not NaN or inf: the kernels use fastmath).
        self._source_start = np.array([ALWAYS if s.start_s is None else s.start_s for s in self.sources], float)
        self._pipe = np.zeros(7)
        if spec.pipe is not None:
            start, end = np.asarray(spec.pipe.axis_start_m, float), np.asarray(spec.pipe.axis_end_m, float)
            length = float(np.hypot(*(end - start)))
            self._pipe = np.array([1.0, *start, *((end - start) / length), length, spec.pipe.radius_m])
        self._domain = np.array([*d.x_m, *d.y_m, d.z_max_m])
        self._normal_block, self._normal_next = np.empty((0, 3)), 0  # drawn when first needed
        self._walk_std = math.sqrt(2.0 * f.centre_diffusivity_m2_per_s * self.dt)
        self.steps = 0
        self.time = -f.spinup_s
        self.advance_to(0.0)

    @property
    def position(self) -> np.ndarray:
        return self._position[:self.count]

    @property
    def sigma2(self) -> np.ndarray:
        return self._sigma2[:self.count]

    @property
    def volume(self) -> np.ndarray:
        return self._volume[:self.count]

    @property
    def airborne_m3(self) -> float:
        return float(self.volume.sum())

    # --- time ----------------------------------------------------------------------------------------------
    def advance_to(self, t: float):
        """Step the world until its time is within half a step of t (never backwards)."""
        steps = int(math.floor((t - self.time) / self.dt + 0.5))
        f = self.spec.filaments
        while steps > 0:
            done, self.count, self._head, self._normal_next, removed, released = _advance(
                steps, self.time, self.dt, self._position, self._sigma2, self._volume, self.count, self._normal_block,
                self._normal_next, self._history, self._head, self._noise, self._noise_decay, self._noise_innovation,
                self._sources, self._source_volume, self._source_start, self._release_credit,
                f.release_rate_hz * self.dt, f.initial_sigma_m ** 2, self._wind, self._pipe, self._domain,
                self._walk_std, 2.0 * f.growth_diffusivity_m2_per_s, self.spec.floor)
            self.removed_m3 += removed
            self.released_m3 += released
            self.steps += done
            self.time = -f.spinup_s + self.steps * self.dt
            steps -= done
            if steps:
                self._make_room()

    def _make_room(self):
        """The kernel stopped: grow the filament arrays if they are nearly full, else draw new normal numbers."""
        new = int(np.sum(self._release_credit + self.spec.filaments.release_rate_hz * self.dt)) + 1
        if self.count + new > len(self._volume):
            size = 2 * (self.count + new)
            self._position = np.resize(self._position, (size, 3))
            self._sigma2, self._volume = np.resize(self._sigma2, size), np.resize(self._volume, size)
        else:
            self._normal_block = self.rng.standard_normal((max(NORMAL_BLOCK_ROWS, 2 * (self.count + new)), 3))
            self._normal_next = 0

    # --- sampling ------------------------------------------------------------------------------------------
    def concentration_ppm(self, x, y, z, t: Optional[float] = None):
        """Concentration at points (x, y, z) [m] (arrays broadcast) at time t (None: the world's time now)."""
        if t is not None:
            self.advance_to(t)
        if np.isscalar(x) and np.isscalar(y) and np.isscalar(z):  # the sensor's case: keep it cheap
            shape, points = (), np.array([[x, y, z]], dtype=float)
        else:
            x, y, z = (np.asarray(v, dtype=float) for v in (x, y, z))
            shape = np.broadcast(x, y, z).shape
            points = np.stack([np.broadcast_to(v, shape).ravel() for v in (x, y, z)], axis=1)
        fraction = np.zeros(len(points))
        _concentration(points, self._position, self._sigma2, self._volume, self.count, self.spec.floor, fraction)
        return (fraction * PPM + self.spec.background_ppm).reshape(shape)


def spec_from_dict(doc, sources: Sequence[Source]) -> FilamentWorldSpec:
    """The filament part of a world file (docs/gas_sensor.md); the sources are parsed by the caller."""
    wind, meander_doc = doc['wind'], doc['wind'].get('meander') or {}
    meander = Meander(math.radians(float(meander_doc.get('direction_std_deg', 0.0))),
                      float(meander_doc.get('speed_std_fraction', 0.0)), float(meander_doc.get('correlation_s', 5.0)))
    fd = doc['filaments']
    filaments = FilamentSettings(
        float(fd['release_rate_hz']), float(fd['initial_sigma_m']), float(fd['molecular_diffusivity_m2_per_s']),
        float(fd['relative_diffusivity_m2_per_s']), float(fd['centre_diffusivity_m2_per_s']),
        float(fd.get('time_step_s', 0.05)), float(fd.get('spinup_s', 60.0)))
    dd = doc['domain']
    domain = Domain(tuple(float(v) for v in dd['x_m']), tuple(float(v) for v in dd['y_m']), float(dd['z_max_m']))
    pipe_doc = doc.get('pipe')
    pipe = (Pipe(tuple(float(v) for v in pipe_doc['axis_start_m']), tuple(float(v) for v in pipe_doc['axis_end_m']),
                 float(pipe_doc['radius_m'])) if pipe_doc else None)
    spec = FilamentWorldSpec(tuple(sources), tuple(float(v) for v in wind['mean_velocity_m_per_s']), meander,
                             filaments, domain, pipe, bool(doc.get('floor', True)),
                             float(doc.get('background_ppm', 0.0)), int(doc.get('seed', 0)))
    check_spec(spec)
    return spec


def check_spec(spec: FilamentWorldSpec):
    """Refuse numbers the model cannot run with (or not in bounded time and memory), with the reason."""
    f, d, m = spec.filaments, spec.domain, spec.meander
    numbers = [*spec.mean_wind_m_per_s, m.direction_std_rad, m.speed_std_fraction, m.correlation_s,
               f.release_rate_hz, f.initial_sigma_m, f.molecular_diffusivity_m2_per_s, f.relative_diffusivity_m2_per_s,
               f.centre_diffusivity_m2_per_s, f.time_step_s, f.spinup_s, *d.x_m, *d.y_m, d.z_max_m, spec.background_ppm]
    if spec.pipe is not None:
        numbers += [*spec.pipe.axis_start_m, *spec.pipe.axis_end_m, spec.pipe.radius_m]
    if not all(math.isfinite(v) for v in numbers):
        raise ValueError('every number of a filament world must be finite')
    problems = []
    if not (0 < f.release_rate_hz <= MAX_RELEASE_RATE_HZ and f.initial_sigma_m > 0):
        problems.append(f'filaments: release_rate_hz in (0, {MAX_RELEASE_RATE_HZ:g}], initial_sigma_m > 0')
    if not (MIN_TIME_STEP_S <= f.time_step_s <= MAX_TIME_STEP_S and 0 <= f.spinup_s <= MAX_SPINUP_S):
        problems.append(f'filaments: time_step_s in [{MIN_TIME_STEP_S:g}, {MAX_TIME_STEP_S:g}] s, spinup_s in '
                        f'[0, {MAX_SPINUP_S:g}] s')
    if min(f.molecular_diffusivity_m2_per_s, f.relative_diffusivity_m2_per_s, f.centre_diffusivity_m2_per_s) < 0:
        problems.append('filaments: diffusivities must be >= 0')
    if len(d.x_m) != 2 or len(d.y_m) != 2 or not (d.x_m[0] < d.x_m[1] and d.y_m[0] < d.y_m[1] and d.z_max_m > 0):
        problems.append('domain: need x_m and y_m as [low, high] and z_max_m > 0')
    elif max(d.x_m[1] - d.x_m[0], d.y_m[1] - d.y_m[0], d.z_max_m) > MAX_DOMAIN_M:
        problems.append(f'domain: at most {MAX_DOMAIN_M:g} m across')
    if m.direction_std_rad < 0 or m.speed_std_fraction < 0 or m.correlation_s <= 0:
        problems.append('wind.meander: standard deviations >= 0, correlation_s > 0')
    if len(spec.mean_wind_m_per_s) != 2:
        problems.append('wind.mean_velocity_m_per_s must be [vx, vy]')
    else:
        speed = math.hypot(*spec.mean_wind_m_per_s)
        extent = math.hypot(d.x_m[-1] - d.x_m[0], d.y_m[-1] - d.y_m[0]) if len(d.x_m) == len(d.y_m) == 2 else 0.0
        if speed > 0 and f.time_step_s > 0 and extent / (speed * f.time_step_s) > MAX_HISTORY_STEPS:
            problems.append(f'wind: the mean wind takes more than {MAX_HISTORY_STEPS:g} steps to cross the domain')
    if spec.pipe is not None and not (len(spec.pipe.axis_start_m) == len(spec.pipe.axis_end_m) == 2
                                      and spec.pipe.radius_m > 0 and spec.pipe.axis_start_m != spec.pipe.axis_end_m):
        problems.append('pipe: axis ends [x, y], distinct, and radius_m > 0')
    if problems:
        raise ValueError('; '.join(problems))
