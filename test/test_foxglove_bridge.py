"""The live view: foxglove_bridge serves ROS topics over the Foxglove WebSocket protocol, checked with a plain
WebSocket client (websockets) that subscribes, and decodes what arrives with the schema the server advertised
(rosbags' CDR decoder, independent of the bridge)."""
from foxglove_client import foxglove_client


def start_bridge(start_node, *parameters):
    bridge = start_node('foxglove_bridge', '--ros-args', '-p', 'port:=0', '-p', 'scan_period:=0.1', *parameters)
    return bridge, int(bridge.wait_for_output(r'serving ws://127\.0\.0\.1:(\d+)', timeout=30.0).group(1))


def test_the_live_view_serves_the_robots_pose(start_node, ros_node):
    from nav_msgs.msg import Odometry

    bridge, port = start_bridge(start_node)
    odom = ros_node.create_publisher(Odometry, 'odom', 10)
    pose = Odometry()
    pose.header.frame_id, pose.child_frame_id = 'odom', 'base_link'
    pose.pose.pose.position.x, pose.pose.pose.orientation.w = 0.042, 1.0
    with foxglove_client(port) as client:
        assert client.wait_for_channel('/odom')['schemaName'] == 'nav_msgs/msg/Odometry'
        assert odom.get_subscription_count() == 0  # nobody watches: the bridge does not subscribe
        client.subscribe('/odom', 1)
        topic, message = client.next_message(poke=lambda: odom.publish(pose))
    assert topic == '/odom'
    assert message.header.frame_id == 'odom' and message.child_frame_id == 'base_link'
    assert message.pose.pose.position.x == 0.042
    bridge.wait_for_output('no client left on /odom')  # the client went away: so does the ROS subscription
    assert ros_node.spin_until(lambda: odom.get_subscription_count() == 0, 10.0)
    assert bridge.stop() == 0, bridge.output()


def test_a_latched_topic_reaches_every_client_that_comes(start_node, ros_node):
    from rclpy.qos import DurabilityPolicy, QoSProfile
    from std_msgs.msg import String

    bridge, port = start_bridge(start_node, '-p', 'topics:=[layout_note]')
    latched = ros_node.create_publisher(String, 'layout_note',
                                        QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL))
    latched.publish(String(data='published once, before anyone watched'))
    with foxglove_client(port) as first, foxglove_client(port) as second:
        first.subscribe('/layout_note', 1)
        assert first.next_message()[1].data == 'published once, before anyone watched'
        second.subscribe('/layout_note', 2)
        assert second.next_message()[1].data == 'published once, before anyone watched'
        assert set(second.channels) == {'/layout_note'}  # only the topics asked for
    assert bridge.stop() == 0, bridge.output()


def test_a_port_in_use_is_refused_with_a_message(start_node):
    first, port = start_bridge(start_node)
    second = start_node('foxglove_bridge', '--ros-args', '-p', f'port:={port}')
    assert second.process.wait(timeout=30) != 0
    assert f'cannot serve on 127.0.0.1:{port}' in second.output() and 'Address already in use' in second.output()
    assert first.stop() == 0, first.output()


def test_the_shipped_layout_is_whole_and_names_the_stacks_topics():
    """config/foxglove/footpad_robot.json: every panel of the arrangement is configured, and every topic it
    shows is one the stack publishes (README, "The graph")."""
    import json

    from conftest import REPO

    layout = json.loads((REPO / 'config' / 'foxglove' / 'footpad_robot.json').read_text())

    def leaves(node):
        return [node] if isinstance(node, str) else leaves(node['first']) + leaves(node['second'])
    assert sorted(leaves(layout['layout'])) == sorted(layout['configById'])
    scene = layout['configById']['3D!scene']
    topics = set(scene['topics'])
    for panel, config in layout['configById'].items():
        topics |= {path['value'].split('.')[0] for path in config.get('paths', [])}
    topics.add(layout['configById']['DiagnosticSummary!diagnostics']['topicToRender'])
    graph = {'/odom', '/cmd_vel', '/actuation', '/drive_command', '/gas', '/diagnostics', '/markers', '/plan',
             '/path', '/plume'}
    assert topics <= graph, topics - graph
    assert scene['followTf'] == 'base_link' and scene['layers']['grid']['frameId'] == 'odom'
