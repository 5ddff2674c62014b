"""Path geometry and pure pursuit for a robot that only drives forward (pure numpy, no ROS).

A path is a polyline of waypoints in metres. The follower tracks how far along it the robot has come (its
progress, an arc length) by projecting the robot onto the path near the previous progress only: a figure-8
crosses itself, and a global nearest point would jump to the other lobe at the crossing. Progress never goes
back, so the robot cannot be sent round a loop again.

Steering is pure pursuit: aim at the path point one lookahead distance beyond the progress (past the end, on
the extension of the last segment, so the heading holds to the end) and drive the circle through it,
curvature 2 sin(alpha) / distance, alpha the bearing of that point from the robot's heading. The command is
(speed, speed * curvature); the controller's lookup saturates what the robot cannot turn and reports it.

A corner (the square's) is steered on a rounded copy of the path: each vertex that turns by more than
CORNER_ANGLE is replaced by the arc of `corner_radius` tangent to both legs, the path a robot with that turning
radius can drive. Smaller turns are a sampled curve (the figure-8's circles turn 5 degrees per waypoint) and
stay as they are. Pure pursuit on the sharp corner instead starts
turning one lookahead before it, too late for a robot that cannot turn on the spot, and overshoots outside by
about its turning radius (measured in docs/calibration.md). Progress, done and the cross-track error stay
those of the original path: the rounded copy only steers.
"""
import math
from dataclasses import dataclass

import numpy as np

SEARCH_AHEAD_LOOKAHEADS = 3.0  # projection window ahead of the progress, in lookaheads
SEARCH_AHEAD_MIN_M = 0.02      # ... and at least this far
CORNER_ANGLE = math.radians(30.0)  # a vertex turning more than this is a corner, not a sample of a curve
ARC_STEP_RAD = math.radians(5.0)   # a rounded corner's arc is sampled this finely


class Path:
    """A polyline (N >= 2 distinct points, metres) with arc-length parametrization."""

    def __init__(self, waypoints):
        points = np.asarray(waypoints, dtype=float)
        if points.ndim != 2 or points.shape[1] != 2:
            raise ValueError(f'waypoints must be [x, y] pairs, got shape {points.shape}')
        if not np.all(np.isfinite(points)):
            raise ValueError('waypoints must be finite numbers')
        keep = np.concatenate([[True], np.hypot(*np.diff(points, axis=0).T) > 1e-9])
        points = points[keep]
        if len(points) < 2:
            raise ValueError('a path needs at least two distinct waypoints')
        self.points = points
        self.segments = np.diff(points, axis=0)
        self.segment_lengths = np.hypot(self.segments[:, 0], self.segments[:, 1])
        self.start_s = np.concatenate([[0.0], np.cumsum(self.segment_lengths)])
        self.length = float(self.start_s[-1])

    def point_at(self, s: float) -> np.ndarray:
        """The point at arc length s; beyond the ends, on the extension of the first or last segment."""
        i = int(np.clip(np.searchsorted(self.start_s, s, side='right') - 1, 0, len(self.segments) - 1))
        return self.points[i] + self.segments[i] * ((s - self.start_s[i]) / self.segment_lengths[i])

    def project(self, point, s_from: float, s_to: float):
        """The nearest path point to point among arc lengths [s_from, s_to]: (s, signed distance, left > 0)."""
        point = np.asarray(point, dtype=float)
        s_from, s_to = max(0.0, s_from), min(self.length, s_to)
        first = int(np.clip(np.searchsorted(self.start_s, s_from, side='right') - 1, 0, len(self.segments) - 1))
        last = int(np.clip(np.searchsorted(self.start_s, s_to, side='left'), first + 1, len(self.segments)))
        starts, segments, lengths = self.points[first:last], self.segments[first:last], self.segment_lengths[first:last]
        offsets = point - starts
        along = np.clip((offsets * segments).sum(axis=1) / lengths, 0.0, lengths)
        s = np.clip(self.start_s[first:last] + along, s_from, s_to)
        along = s - self.start_s[first:last]
        nearest = starts + segments * (along / lengths)[:, None]
        distances = np.hypot(*(point - nearest).T)
        k = int(np.argmin(distances))
        side = segments[k, 0] * (point[1] - nearest[k, 1]) - segments[k, 1] * (point[0] - nearest[k, 0])
        return float(s[k]), float(math.copysign(distances[k], side) if side != 0 else 0.0)


def round_corners(waypoints, radius: float) -> np.ndarray:
    """The polyline with each corner (a vertex turning more than CORNER_ANGLE) replaced by a tangent arc.

    Where the legs are too short for an arc of radius (its tangent points must stay within the halves of the
    legs) the arc gets the largest radius that fits. radius 0: the waypoints unchanged.
    """
    points = Path(waypoints).points
    if radius <= 0 or len(points) < 3:
        return points
    result = [points[0]]
    for before, vertex, after in zip(points[:-2], points[1:-1], points[2:]):
        incoming, outgoing = vertex - before, after - vertex
        half_legs = 0.5 * min(np.hypot(*incoming), np.hypot(*outgoing))
        incoming, outgoing = incoming / np.hypot(*incoming), outgoing / np.hypot(*outgoing)
        turn = math.atan2(incoming[0] * outgoing[1] - incoming[1] * outgoing[0], incoming @ outgoing)
        if abs(turn) <= CORNER_ANGLE or abs(turn) > math.pi - 1e-6:  # a sampled curve, or a reversal
            result.append(vertex)
            continue
        arc_radius = min(radius, half_legs / math.tan(0.5 * abs(turn)))
        start = vertex - incoming * arc_radius * math.tan(0.5 * abs(turn))
        left = np.array([-incoming[1], incoming[0]]) * math.copysign(1.0, turn)
        centre = start + left * arc_radius
        count = max(int(math.ceil(abs(turn) / ARC_STEP_RAD)), 2)
        start_angle = math.atan2(*(start - centre)[::-1])
        angles = start_angle + np.linspace(0.0, turn, count + 1)
        result.extend(centre + arc_radius * np.column_stack([np.cos(angles), np.sin(angles)]))
    result.append(points[-1])
    return np.array(result)


def extrapolate(pose, forward: float, sideways: float, yaw_rate: float, seconds: float):
    """The pose (x, y, yaw) moved on by a body-frame twist for seconds (constant twist, midpoint heading):
    where a robot measured a little while ago (a camera frame's capture) is now."""
    x, y, yaw = pose
    heading = yaw + 0.5 * yaw_rate * seconds
    return (x + (forward * math.cos(heading) - sideways * math.sin(heading)) * seconds,
            y + (forward * math.sin(heading) + sideways * math.cos(heading)) * seconds, yaw + yaw_rate * seconds)


@dataclass(frozen=True)
class PursuitStep:
    linear_m_s: float
    angular_rad_s: float
    progress_m: float
    cross_track_m: float
    remaining_m: float
    done: bool


class PurePursuit:
    """Follows one path from its start; call step() with every new pose."""

    def __init__(self, path: Path, lookahead_m: float, speed_m_s: float, goal_tolerance_m: float,
                 corner_radius_m: float = 0.0):
        if not (lookahead_m > 0 and speed_m_s > 0 and goal_tolerance_m > 0 and corner_radius_m >= 0):
            raise ValueError('lookahead, speed and goal tolerance must be > 0, corner radius >= 0')
        self.path, self.lookahead, self.speed, self.goal_tolerance = path, lookahead_m, speed_m_s, goal_tolerance_m
        self.steering_path = Path(round_corners(path.points, corner_radius_m)) if corner_radius_m > 0 else path
        self.progress = 0.0           # along path
        self.steering_progress = 0.0  # along steering_path
        self.done = False

    def _search_ahead(self) -> float:
        return max(SEARCH_AHEAD_LOOKAHEADS * self.lookahead, SEARCH_AHEAD_MIN_M)

    def step(self, x: float, y: float, yaw: float) -> PursuitStep:
        s, cross_track = self.path.project((x, y), self.progress, self.progress + self._search_ahead())
        self.progress = max(self.progress, s)
        remaining = self.path.length - self.progress
        if remaining <= self.goal_tolerance:
            self.done = True
        if self.done:
            return PursuitStep(0.0, 0.0, self.progress, cross_track, max(remaining, 0.0), True)
        if self.steering_path is not self.path:
            s, _ = self.steering_path.project((x, y), self.steering_progress,
                                              self.steering_progress + self._search_ahead())
            self.steering_progress = max(self.steering_progress, s)
        else:
            self.steering_progress = self.progress
        target = self.steering_path.point_at(self.steering_progress + self.lookahead)
        dx, dy = target[0] - x, target[1] - y
        distance = math.hypot(dx, dy)
        alpha = math.atan2(dy, dx) - yaw
        # A target behind the robot (|alpha| > 90 degrees) asks for the tightest turn towards it: the plain law's
        # sin(alpha) falls back to 0 at 180 degrees and would drive the robot straight away from the path.
        sine = math.sin(alpha) if math.cos(alpha) >= 0 else math.copysign(1.0, math.sin(alpha))
        curvature = 2.0 * sine / distance if distance > 1e-9 else 0.0
        return PursuitStep(self.speed, self.speed * curvature, self.progress, cross_track, remaining, False)
