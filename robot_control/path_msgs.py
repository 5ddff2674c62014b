"""nav_msgs/Path from waypoints: what follow_path and gas_survey send to path_follower on `path`."""
import math

import numpy as np
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Path


def path_message(waypoints, stamp, frame_id: str = 'odom') -> Path:
    """A Path through the (N, 2) waypoints [m] in frame_id, each pose facing along the path (towards the
    next waypoint; the last one keeps the last leg's heading), so viewers draw the direction of travel."""
    points = np.asarray(waypoints, dtype=float)
    legs = np.diff(points, axis=0)
    headings = [math.atan2(dy, dx) for dx, dy in legs] or [0.0]
    message = Path()
    message.header.stamp = stamp
    message.header.frame_id = frame_id
    for index, (x, y) in enumerate(points):
        yaw = headings[min(index, len(headings) - 1)]
        pose = PoseStamped()
        pose.header = message.header
        pose.pose.position.x, pose.pose.position.y = float(x), float(y)
        pose.pose.orientation.z, pose.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
        message.poses.append(pose)
    return message
