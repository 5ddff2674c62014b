"""RViz markers: footpad_robot.markers with plain pytest, then robot_markers and gas_survey's over real DDS."""
import math

from footpad_robot.frames import RobotFrames, RobotGeometry
from footpad_robot.markers import bias_colour, gas_spot_markers, leak_marker, path_marker, robot_markers
from robot_sim.presets import load_robot

FRAMES = RobotFrames.make('robot3/', 'odom', 'base_link', 'map')


def is_blue(colour):
    return colour.b > colour.r + 0.3


def is_red(colour):
    return colour.r > colour.b + 0.3


def test_bias_colour_runs_blue_grey_red_and_dims_when_off():
    assert is_blue(bias_colour(-250.0, 250.0)) and is_red(bias_colour(250.0, 250.0))
    grey = bias_colour(0.0, 250.0)
    assert grey.r == grey.g == grey.b and grey.a == 1.0
    assert bias_colour(-1000.0, 250.0) == bias_colour(-250.0, 250.0)  # clipped at full scale
    assert bias_colour(math.nan, 250.0) == grey and bias_colour(100.0, 250.0, on=False).a < 1.0


def test_under_a_negative_bias_the_left_pad_is_blue_and_the_right_pad_red():
    robot = load_robot('tethered')
    body, left, right = robot_markers(FRAMES, RobotGeometry.from_preset(robot), -150.0, True, 250.0)
    assert (body.header.frame_id, left.header.frame_id, right.header.frame_id) == (
        'robot3/base_link', 'robot3/left_pad', 'robot3/right_pad')
    assert (body.scale.x, body.scale.y) == (robot.body_length_m, robot.body_width_m)
    assert left.scale.x == 2 * robot.pad_radius_m
    assert is_blue(body.color) and is_blue(left.color) and is_red(right.color)


def test_path_spots_and_leak_markers():
    line = path_marker('robot3/odom', [(0.0, 0.0), (0.1, 0.0), (0.1, 0.1)])
    assert line.header.frame_id == 'robot3/odom' and [(p.x, p.y) for p in line.points] == [(0, 0), (0.1, 0), (0.1, 0.1)]
    assert path_marker('robot3/odom', []).action == line.DELETE
    markers = gas_spot_markers('odom', [(0.0, 0.0, 10.0, True), (0.05, 0.0, 1000.0, True), (0.1, 0.0, math.nan, False)])
    spheres = [m for m in markers if m.ns == 'gas_spots']
    labels = [m.text for m in markers if m.ns == 'gas_spot_labels']
    assert len(spheres) == 3 and labels == ['1: 10 ppm', '2: 1000 ppm', '3']
    assert spheres[0].color.g > spheres[1].color.g  # the higher reading is redder
    assert spheres[2].color.r == spheres[2].color.g  # not reached: grey
    sphere, label = leak_marker('odom', (0.085, -0.036))
    assert (sphere.pose.position.x, sphere.pose.position.y) == (0.085, -0.036) and label.text == 'leak estimate'


def test_robot_markers_draws_the_robot_in_its_namespaced_frames_coloured_by_the_applied_bias(start_node, ros_node):
    from msg_defs.msg import DriveCommand
    from rclpy.qos import DurabilityPolicy, QoSProfile
    from visualization_msgs.msg import MarkerArray

    from robot_control.path_msgs import path_message
    from nav_msgs.msg import Path

    node = start_node('robot_markers', '--ros-args', '-r', '__ns:=/robot3')
    node.wait_for_output('robot_markers started: tethered in robot3/base_link on /robot3/markers', timeout=30)
    arrays = []
    ros_node.create_subscription(MarkerArray, '/robot3/markers', arrays.append, 10)
    actuation = ros_node.create_publisher(DriveCommand, '/robot3/actuation', 10)
    plan = ros_node.create_publisher(Path, '/robot3/plan', QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL))
    plan.publish(path_message([(0.0, 0.0), (0.1, 0.0)], ros_node.get_clock().now().to_msg(), 'robot3/odom'))
    assert ros_node.spin_until(lambda: actuation.get_subscription_count() > 0, timeout=15)

    def markers(namespace):
        return [m for m in arrays[-1].markers if m.ns == namespace] if arrays else []

    command = DriveCommand(ac_amplitude_vpp=500.0, frequency_hz=160.0, bias_v=-200.0, waveform='square', enable=True)
    assert ros_node.spin_until(lambda: actuation.publish(command) or (
        markers('pads') and is_blue(markers('pads')[0].color) and markers('reference_path')), timeout=10)
    left, right = markers('pads')
    assert left.header.frame_id == 'robot3/left_pad' and is_red(right.color)
    assert markers('body')[0].header.frame_id == 'robot3/base_link'
    assert markers('reference_path')[0].header.frame_id == 'robot3/odom'
