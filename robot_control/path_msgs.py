"""nav_msgs/Path from waypoints: what follow_path and gas_survey send to path_follower on `path`."""
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Path


def path_message(waypoints, stamp, frame_id: str = 'odom') -> Path:
    """A Path through the (N, 2) waypoints [m] in frame_id; orientations are left at identity."""
    message = Path()
    message.header.stamp = stamp
    message.header.frame_id = frame_id
    for x, y in waypoints:
        pose = PoseStamped()
        pose.header = message.header
        pose.pose.position.x = float(x)
        pose.pose.position.y = float(y)
        pose.pose.orientation.w = 1.0
        message.poses.append(pose)
    return message
