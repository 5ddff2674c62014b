"""RViz markers (visualization_msgs/Marker) of the robot, its reference path and the gas survey; no rclpy.

Colours of the footpad bias, on a scale of +-full_scale_v: blue for negative, grey at 0, red for positive.
The left pad carries +bias, the right pad -bias (robot_sim.dynamics: left = U + bias, right = U - bias),
so under a negative bias (a left turn) the left pad shows blue and the right one red; the body shows the
bias itself. A robot whose drive is off is drawn dim.
"""
import math
from typing import Optional, Sequence

from geometry_msgs.msg import Point
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker

BODY_THICKNESS_M = 0.001    # the PVDF/PET laminate, drawn thicker than its ~0.1 mm to be seen
BODY_HEIGHT_M = 0.006       # the arched body's top above the floor, roughly (the preset's arch + legs)
PATH_WIDTH_M = 0.001
SPOT_DIAMETER_M = 0.008
LEAK_DIAMETER_M = 0.012
TEXT_HEIGHT_M = 0.008
GREY = (0.6, 0.6, 0.6)


def bias_colour(bias_v: float, full_scale_v: float, on: bool = True) -> ColorRGBA:
    """Blue (-full scale) .. grey (0) .. red (+full scale); dim when the drive is off."""
    share = max(-1.0, min(1.0, bias_v / full_scale_v)) if full_scale_v > 0 and math.isfinite(bias_v) else 0.0
    target = (0.9, 0.1, 0.1) if share > 0 else (0.1, 0.3, 0.95)
    r, g, b = (grey + abs(share) * (end - grey) for grey, end in zip(GREY, target))
    return ColorRGBA(r=r, g=g, b=b, a=1.0 if on else 0.4)


def _marker(stamp, frame_id: str, namespace: str, marker_id: int, kind: int) -> Marker:
    marker = Marker()
    marker.header.frame_id = frame_id
    if stamp is not None:
        marker.header.stamp = stamp
    marker.ns, marker.id, marker.type, marker.action = namespace, marker_id, kind, Marker.ADD
    marker.pose.orientation.w = 1.0
    return marker


def robot_markers(frames, geometry, bias_v: float, on: bool, full_scale_v: float, stamp=None) -> list:
    """The body (a flat box in base_link) and the two footpads (discs in their own frames)."""
    body = _marker(stamp, frames.base_link, 'body', 0, Marker.CUBE)
    body.pose.position.z = BODY_HEIGHT_M
    body.scale.x, body.scale.y, body.scale.z = geometry.body_length_m, geometry.body_width_m, BODY_THICKNESS_M
    body.color = bias_colour(bias_v, full_scale_v, on)
    markers = [body]
    for marker_id, (frame, sign) in enumerate(((frames.left_pad, 1.0), (frames.right_pad, -1.0))):
        pad = _marker(stamp, frame, 'pads', marker_id, Marker.CYLINDER)
        pad.scale.x = pad.scale.y = 2 * geometry.pad_radius_m
        pad.scale.z = BODY_THICKNESS_M
        pad.pose.position.z = BODY_THICKNESS_M / 2
        pad.color = bias_colour(sign * bias_v, full_scale_v, on)
        markers.append(pad)
    return markers


def path_marker(frame_id: str, points: Sequence[Sequence[float]], stamp=None) -> Marker:
    """The reference path as a green line; no points: a DELETE of the line drawn before."""
    marker = _marker(stamp, frame_id, 'reference_path', 0, Marker.LINE_STRIP)
    if not len(points):
        marker.action = Marker.DELETE
        return marker
    marker.scale.x = PATH_WIDTH_M
    marker.color = ColorRGBA(r=0.1, g=0.8, b=0.2, a=1.0)
    marker.points = [Point(x=float(x), y=float(y)) for x, y in points]
    return marker


def gas_spot_markers(frame_id: str, spots, stamp=None) -> list:
    """One sphere and label per spot: spots is [(x, y, ppm or NaN, reached)]; reached spots are coloured by
    their reading (yellow at the lowest, red at the highest), the others grey."""
    readings = [ppm for _, _, ppm, reached in spots if reached and math.isfinite(ppm) and ppm > 0]
    low, high = (math.log10(min(readings)), math.log10(max(readings))) if readings else (0.0, 0.0)
    markers = []
    for index, (x, y, ppm, reached) in enumerate(spots):
        sphere = _marker(stamp, frame_id, 'gas_spots', index, Marker.SPHERE)
        sphere.pose.position.x, sphere.pose.position.y = float(x), float(y)
        sphere.scale.x = sphere.scale.y = sphere.scale.z = SPOT_DIAMETER_M
        if reached and math.isfinite(ppm) and ppm > 0:
            share = (math.log10(ppm) - low) / (high - low) if high > low else 1.0
            sphere.color = ColorRGBA(r=1.0, g=0.9 * (1.0 - share), b=0.1, a=0.9)
        else:
            sphere.color = ColorRGBA(r=GREY[0], g=GREY[1], b=GREY[2], a=0.6)
        label = _marker(stamp, frame_id, 'gas_spot_labels', index, Marker.TEXT_VIEW_FACING)
        label.pose.position.x, label.pose.position.y, label.pose.position.z = float(x), float(y), SPOT_DIAMETER_M
        label.scale.z = TEXT_HEIGHT_M
        label.color = ColorRGBA(r=1.0, g=1.0, b=1.0, a=1.0)
        label.text = f'{index + 1}: {ppm:.0f} ppm' if reached and math.isfinite(ppm) else f'{index + 1}'
        markers += [sphere, label]
    return markers


def leak_marker(frame_id: str, position_m, uncertainty_m: Optional[float] = None, stamp=None) -> list:
    """The leak estimate: a magenta sphere (as wide as the uncertainty where one is known) and a label."""
    sphere = _marker(stamp, frame_id, 'leak_estimate', 0, Marker.SPHERE)
    sphere.pose.position.x, sphere.pose.position.y = float(position_m[0]), float(position_m[1])
    size = 2 * uncertainty_m if uncertainty_m and math.isfinite(uncertainty_m) else LEAK_DIAMETER_M
    sphere.scale.x = sphere.scale.y = size
    sphere.scale.z = LEAK_DIAMETER_M
    sphere.color = ColorRGBA(r=0.9, g=0.1, b=0.9, a=0.6)
    label = _marker(stamp, frame_id, 'leak_estimate', 1, Marker.TEXT_VIEW_FACING)
    label.pose.position.x, label.pose.position.y = sphere.pose.position.x, sphere.pose.position.y
    label.pose.position.z = LEAK_DIAMETER_M
    label.scale.z = TEXT_HEIGHT_M
    label.color = ColorRGBA(r=1.0, g=1.0, b=1.0, a=1.0)
    known = uncertainty_m and math.isfinite(uncertainty_m)
    label.text = f'leak estimate +-{uncertainty_m:.3f} m' if known else 'leak estimate'
    return [sphere, label]
