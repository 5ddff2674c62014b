"""A gas plume world: concentration as a pure function of position and time (no ROS).

Each leak is a continuous point source in a uniform flow (the fan) with isotropic turbulent diffusion. The
concentration is the closed-form solution of the advection-diffusion equation

    dc/dt + u . grad c = D laplacian c + Q delta(x - xs) H(t - t_start)

in free space: for a source switched on tau = t - t_start seconds ago, at distance r, with d the offset along
the flow and U = |u|,

    c = Q / (8 pi D r) * [ exp((U d - U r) / 2D) erfc((r - U tau) / sqrt(4 D tau))
                         + exp((U d + U r) / 2D) erfc((r + U tau) / sqrt(4 D tau)) ]

which settles to the steady plume Q / (4 pi D r) exp(-U (r - d) / 2D). A source with no start time is
steady state at every t (the default world). The table (z = 0) and straight vertical walls reflect gas:
each adds a mirror-image source, which is exact for the floor and for one wall parallel to the flow (the
pipe), and an approximation otherwise. Q is the volume of pure vapour leaked per second, so c comes out as a
volume fraction, reported in ppm.
"""
import math
from dataclasses import dataclass
from typing import Optional, Sequence, Tuple

import numpy as np
from scipy.special import erfc, erfcx

from footpad_robot.bounded_files import load_yaml_mapping, schema_errors

PPM = 1e6
WORLD_FILE = 'world file'
MIN_DISTANCE_M = 1e-3  # about the size of the leak hole; the point-source formula is singular at the source


@dataclass(frozen=True)
class Source:
    position_m: Tuple[float, float, float]
    emission_m3_per_s: float  # pure vapour volume leaked per second
    start_s: Optional[float] = None  # None: leaking forever (steady state); else switched on at this time
    name: str = ''


@dataclass(frozen=True)
class Flow:
    velocity_m_per_s: Tuple[float, float]  # horizontal, in the world (odom) frame
    diffusivity_m2_per_s: float


@dataclass(frozen=True)
class Wall:
    """A vertical reflecting plane through point_m along direction (both horizontal)."""
    point_m: Tuple[float, float]
    direction: Tuple[float, float]

    def mirror(self, x, y):
        px, py = self.point_m
        dx, dy = np.asarray(self.direction, float) / math.hypot(*self.direction)
        along = (x - px) * dx + (y - py) * dy
        return 2 * (px + along * dx) - x, 2 * (py + along * dy) - y


def point_source_ppm(dx, dy, dz, emission_m3_per_s, flow: Flow, since_start_s=math.inf):
    """One free-space source at the origin, seen from offsets (dx, dy, dz) [m], since_start_s after switch-on."""
    diffusivity = flow.diffusivity_m2_per_s
    ux, uy = flow.velocity_m_per_s
    speed = math.hypot(ux, uy)
    r = np.maximum(np.sqrt(dx * dx + dy * dy + dz * dz), MIN_DISTANCE_M)
    downwind = (dx * ux + dy * uy)  # U * d
    scale = emission_m3_per_s * PPM / (4 * math.pi * diffusivity * r)
    if math.isinf(since_start_s):
        return scale * np.exp((downwind - speed * r) / (2 * diffusivity))
    if since_start_s <= 0:
        return np.zeros_like(r)
    spread = math.sqrt(4 * diffusivity * since_start_s)
    behind = (r - speed * since_start_s) / spread
    ahead = (r + speed * since_start_s) / spread
    # exp(Ur/2D) erfc(ahead) overflows alone; erfc(z) = erfcx(z) exp(-z^2) keeps it finite (ahead > 0).
    term_ahead = np.exp((downwind + speed * r) / (2 * diffusivity) - ahead ** 2) * erfcx(ahead)
    term_behind = np.exp((downwind - speed * r) / (2 * diffusivity)) * erfc(behind)
    return scale * 0.5 * (term_behind + term_ahead)


@dataclass(frozen=True)
class PlumeWorld:
    sources: Sequence[Source]
    flow: Flow
    walls: Sequence[Wall] = ()
    floor: bool = True
    background_ppm: float = 0.0

    def image_positions(self, position_m):
        """The source and its mirror images in the walls and the floor."""
        x, y, z = position_m
        images = [(x, y)] + [wall.mirror(x, y) for wall in self.walls]
        heights = [z, -z] if self.floor else [z]
        return [(ix, iy, iz) for ix, iy in images for iz in heights]

    def source_ppm(self, position_m, emission_m3_per_s, x, y, z, since_start_s=math.inf):
        """What one source adds at (x, y, z), images included; every argument may be an array (broadcast)."""
        total = 0.0
        for sx, sy, sz in self.image_positions(position_m):
            total = total + point_source_ppm(x - sx, y - sy, z - sz, emission_m3_per_s, self.flow, since_start_s)
        return total

    def concentration_ppm(self, x, y, z, t=math.inf):
        """Concentration at points (x, y, z) [m] at time t [s] (world time; inf: long after every start)."""
        x, y, z = (np.asarray(v, dtype=float) for v in (x, y, z))
        total = np.full(np.broadcast(x, y, z).shape, float(self.background_ppm))
        for source in self.sources:
            since = math.inf if source.start_s is None else t - source.start_s
            total = total + self.source_ppm(source.position_m, source.emission_m3_per_s, x, y, z, since)
        return total


def sources_from_dict(doc) -> Tuple[Source, ...]:
    """The `sources` list of a world file (either model); KeyError/ValueError/TypeError when it is not one."""
    sources = tuple(
        Source(tuple(float(v) for v in s['position_m']), float(s['emission_m3_per_s']),
               None if s.get('start_s') is None else float(s['start_s']), s.get('name', f'source {i}'))
        for i, s in enumerate(doc['sources']))
    for source in sources:
        if len(source.position_m) != 3 or source.emission_m3_per_s < 0:
            raise ValueError(f'{source.name}: need position_m [x, y, z] and emission_m3_per_s >= 0')
        if not all(math.isfinite(v) for v in (*source.position_m, source.emission_m3_per_s, source.start_s or 0.0)):
            raise ValueError(f'{source.name}: every number must be finite')
    return sources


def world_from_dict(doc) -> PlumeWorld:
    """The world a world file's document describes; KeyError/ValueError/TypeError when it is not one."""
    flow_doc = doc.get('flow') or {}
    flow = Flow(tuple(float(v) for v in flow_doc.get('velocity_m_per_s', (0.0, 0.0))),
                float(flow_doc['diffusivity_m2_per_s']))
    if not flow.diffusivity_m2_per_s > 0:
        raise ValueError('flow.diffusivity_m2_per_s must be > 0')
    sources = sources_from_dict(doc)
    walls = tuple(Wall(tuple(float(v) for v in w['point_m']), tuple(float(v) for v in w['direction']))
                  for w in doc.get('walls') or ())
    for wall in walls:
        if len(wall.point_m) != 2 or len(wall.direction) != 2 or not math.hypot(*wall.direction) > 0:
            raise ValueError('a wall needs point_m [x, y] and a non-zero direction [dx, dy]')
    world = PlumeWorld(sources, flow, walls, bool(doc.get('floor', True)), float(doc.get('background_ppm', 0.0)))
    numbers = [*flow.velocity_m_per_s, flow.diffusivity_m2_per_s, world.background_ppm,
               *(v for s in sources for v in (*s.position_m, s.emission_m3_per_s, s.start_s or 0.0)),
               *(v for w in walls for v in (*w.point_m, *w.direction))]
    if len(flow.velocity_m_per_s) != 2 or not all(math.isfinite(v) for v in numbers):
        raise ValueError('flow.velocity_m_per_s must be [vx, vy] and every number finite')
    return world


def read_world(path):
    """(document, PlumeWorld) of a world file, read bounded (footpad_robot.bounded_files); errors name the file."""
    document = load_yaml_mapping(path, WORLD_FILE)
    with schema_errors(path, WORLD_FILE + ' (sources, flow, ... as in config/worlds/gas_leak.yaml)'):
        return document, world_from_dict(document)


def load_world(path) -> PlumeWorld:
    return read_world(path)[1]
