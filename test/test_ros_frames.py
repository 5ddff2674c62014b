"""The robot's frames: footpad_robot.frames with plain pytest, then sim_node's /tf and /tf_static over real DDS.

A tf2 listener keeps one parent per frame and walks child -> parent; the test does the same with what it
receives, so a fleet whose frames clashed (two parents for base_link) or broke apart (a robot not reaching
map) fails here as it would in RViz.
"""
import json
import math
from pathlib import Path

import pytest

from footpad_robot.frames import (RobotFrames, RobotGeometry, frame_prefix, robot_namespace, static_transforms,
                                  transform_from_odometry)
from robot_sim.presets import load_robot

# tf2_msgs/msg/TFMessage as a ROS 2 Jazzy install announces it in DDS discovery: the copy built from
# third_party/tf2_msgs must have the same type hash, or a full install's RViz and tf2 would not match it.
JAZZY_TF_MESSAGE_HASH = 'RIHS01_e369d0f05a23ae52508854b66f6aa0437f3449d652e8cbf22d5abe85d020f087'


@pytest.mark.parametrize('node_namespace, robot, expected', [
    ('/', '', '/'), ('/', 'robot2', '/robot2'), ('/lab', 'robot2', '/lab/robot2'), ('/lab', '/robot2', '/robot2'),
    ('/robot3', '', '/robot3'),
])
def test_robot_namespace_joins_the_node_namespace_and_the_robot(node_namespace, robot, expected):
    assert robot_namespace(node_namespace, robot) == expected


@pytest.mark.parametrize('setting, namespace, expected', [
    ('auto', '/', ''), ('auto', '/robot2', 'robot2/'), ('auto', '/lab/robot2', 'lab/robot2/'),
    ('', '/robot2', ''), ('lab_a/', '/robot2', 'lab_a/'),
])
def test_frame_prefix_auto_follows_the_namespace_and_anything_else_is_literal(setting, namespace, expected):
    assert frame_prefix(setting, namespace) == expected


def test_static_frames_put_the_pads_ahead_left_and_right_and_map_above_odom():
    robot = load_robot('tethered')
    frames = RobotFrames.make('robot2/', 'odom', 'base_link', 'map')
    transforms = {t.child_frame_id: t for t in static_transforms(
        frames, RobotGeometry.from_preset(robot, (0.0, 0.0, 0.003)), stamp=None)}
    assert {child: t.header.frame_id for child, t in transforms.items()} == {
        'robot2/odom': 'map', 'robot2/base_footprint': 'robot2/base_link', 'robot2/left_pad': 'robot2/base_link',
        'robot2/right_pad': 'robot2/base_link', 'robot2/gas_sensor': 'robot2/base_link'}
    left, right = transforms['robot2/left_pad'].transform, transforms['robot2/right_pad'].transform
    assert (left.translation.x, left.translation.y) == (robot.pad_forward_m, robot.pad_lateral_m)  # REP 103: y left
    assert (right.translation.x, right.translation.y) == (robot.pad_forward_m, -robot.pad_lateral_m)
    assert transforms['robot2/gas_sensor'].transform.translation.z == 0.003
    assert all(t.transform.rotation.w == 1.0 for t in transforms.values())
    without_map = static_transforms(RobotFrames.make('', 'odom', 'base_link', ''), RobotGeometry.from_preset(robot), None)
    assert 'odom' not in {t.child_frame_id for t in without_map}


def test_transform_from_odometry_is_the_odom_pose_at_its_stamp():
    from nav_msgs.msg import Odometry

    odom = Odometry()
    odom.header.frame_id, odom.child_frame_id = 'robot1/odom', 'robot1/base_link'
    odom.header.stamp.sec, odom.header.stamp.nanosec = 12, 345
    odom.pose.pose.position.x, odom.pose.pose.position.y = 0.1, -0.2
    odom.pose.pose.orientation.z, odom.pose.pose.orientation.w = math.sin(0.3), math.cos(0.3)
    transform = transform_from_odometry(odom)
    assert (transform.header.frame_id, transform.child_frame_id) == ('robot1/odom', 'robot1/base_link')
    assert (transform.header.stamp.sec, transform.header.stamp.nanosec) == (12, 345)
    assert (transform.transform.translation.x, transform.transform.translation.y) == (0.1, -0.2)
    assert transform.transform.rotation.z == math.sin(0.3)


def test_the_tf2_msgs_here_has_jazzys_type_hash():
    from ament_index_python.packages import get_package_share_directory

    description = json.loads((Path(get_package_share_directory('tf2_msgs')) / 'msg' / 'TFMessage.json').read_text())
    hashes = {entry['type_name']: entry['hash_string'] for entry in description['type_hashes']}
    assert hashes['tf2_msgs/msg/TFMessage'] == JAZZY_TF_MESSAGE_HASH


def parents_of(transforms):
    """child -> set of parents named for it."""
    parents = {}
    for transform in transforms:
        parents.setdefault(transform.child_frame_id, set()).add(transform.header.frame_id)
    return parents


def root_of(frame, parents):
    seen = [frame]
    while frame in parents:
        (frame,) = parents[frame]
        assert frame not in seen, f'a loop: {seen}'
        seen.append(frame)
    return frame


def test_a_fleet_publishes_each_robots_odom_to_base_link_and_fixed_frames_without_a_clash(start_node, ros_node):
    from nav_msgs.msg import Odometry
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from tf2_msgs.msg import TFMessage

    node = start_node('sim_node', '--ros-args', '-p', 'robots:=[robot1,robot2]')
    node.wait_for_output(r'sim_node started.*TF robot1/odom -> robot1/base_link', timeout=30)
    dynamic, static, odom = [], [], {}
    ros_node.create_subscription(TFMessage, '/tf', lambda m: dynamic.extend(m.transforms), 100)
    ros_node.create_subscription(TFMessage, '/tf_static', lambda m: static.extend(m.transforms), QoSProfile(
        depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL, reliability=ReliabilityPolicy.RELIABLE))
    for robot in ('robot1', 'robot2'):
        ros_node.create_subscription(Odometry, f'/{robot}/odom', lambda m, r=robot: odom.setdefault(r, []).append(m), 10)
    assert ros_node.spin_until(lambda: static and len(dynamic) > 40 and len(odom) == 2, timeout=15)

    parents = parents_of(dynamic + static)
    assert all(len(p) == 1 for p in parents.values()), f'frames with two parents (a clash): {parents}'
    for robot in ('robot1', 'robot2'):
        assert parents[f'{robot}/base_link'] == {f'{robot}/odom'}
        for part in ('base_footprint', 'left_pad', 'right_pad', 'gas_sensor'):
            assert parents[f'{robot}/{part}'] == {f'{robot}/base_link'}
            assert root_of(f'{robot}/{part}', parents) == 'map'  # one fixed frame shows the whole fleet
        message = odom[robot][-1]
        assert (message.header.frame_id, message.child_frame_id) == (f'{robot}/odom', f'{robot}/base_link')
    # /tf carries exactly the odom pose, at the odom stamp.
    last = odom['robot2'][-1]
    same = [t for t in dynamic if t.child_frame_id == 'robot2/base_link' and t.header.stamp == last.header.stamp]
    assert same and same[0].transform.translation.y == last.pose.pose.position.y == pytest.approx(0.05)
    assert same[0].transform.rotation == last.pose.pose.orientation
