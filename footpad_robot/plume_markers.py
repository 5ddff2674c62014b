"""The simulated gas world as a marker (visualization_msgs/Marker) for RViz and Foxglove's 3D panel; no rclpy.

The concentration is drawn where the sensor breathes it: flat tiles one cell wide at the sensor's height over
an area of the world, as one CUBE_LIST (one point and one colour per tile: a 0.3 m x 0.25 m area in 1 cm cells
is ~750 tiles, ~30 kB). Clean air (below floor_ppm) is left out. The rest goes on a log scale from pale yellow
at floor_ppm to red at the highest concentration in view, more opaque where the gas is denser: the colours the
survey's spot markers use for its readings. The marker replaces itself (one namespace and id), so a filament
world's patches move from one view to the next.
"""
import math

import numpy as np
from geometry_msgs.msg import Point
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker

TILE_THICKNESS_M = 0.0005
NAMESPACE = 'plume'


def plume_grid(area, cell_m: float):
    """Cell centres (x, y), flattened, over area = (xmin, xmax, ymin, ymax) [m] at cell_m."""
    xmin, xmax, ymin, ymax = (float(v) for v in area)
    if not (xmax > xmin and ymax > ymin and cell_m > 0):
        raise ValueError(f'plume view area {list(area)} with cell {cell_m} m: need xmin < xmax, ymin < ymax, cell > 0')
    xs = np.arange(xmin + cell_m / 2, xmax, cell_m)
    ys = np.arange(ymin + cell_m / 2, ymax, cell_m)
    gx, gy = np.meshgrid(xs, ys)
    return gx.ravel(), gy.ravel()


def plume_colour(ppm: float, floor_ppm: float, top_ppm: float) -> ColorRGBA:
    """Pale yellow at floor_ppm .. red at top_ppm (log scale); alpha 0.25 .. 0.85."""
    span = math.log10(top_ppm / floor_ppm) if top_ppm > floor_ppm else 0.0
    share = min(1.0, max(0.0, math.log10(ppm / floor_ppm) / span)) if span > 0 else 1.0
    return ColorRGBA(r=1.0, g=0.9 * (1.0 - share), b=0.2 * (1.0 - share), a=0.25 + 0.6 * share)


def plume_marker(frame_id: str, x, y, z: float, ppm, cell_m: float, floor_ppm: float, stamp=None) -> Marker:
    """The tiles of the cells (x, y) whose concentration ppm is at least floor_ppm, at height z, in frame_id."""
    marker = Marker()
    marker.header.frame_id = frame_id
    if stamp is not None:
        marker.header.stamp = stamp
    marker.ns, marker.id, marker.type, marker.action = NAMESPACE, 0, Marker.CUBE_LIST, Marker.ADD
    marker.pose.orientation.w = 1.0
    marker.scale.x = marker.scale.y = float(cell_m)
    marker.scale.z = TILE_THICKNESS_M
    ppm = np.asarray(ppm, float)
    shown = np.nonzero(np.isfinite(ppm) & (ppm >= floor_ppm))[0]
    top = float(ppm[shown].max()) if len(shown) else floor_ppm
    marker.points = [Point(x=float(x[k]), y=float(y[k]), z=float(z)) for k in shown]
    marker.colors = [plume_colour(float(ppm[k]), floor_ppm, top) for k in shown]
    marker.color = ColorRGBA(r=1.0, g=0.5, b=0.1, a=0.6)  # for viewers that ignore per-point colours
    return marker
