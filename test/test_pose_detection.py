"""robot_driver.pose, pure: the camera model, marker detection on rendered images (good and bad), the frame
clock, the velocity filter and the lost-track logic, and an MJPEG stream read on loopback. No ROS."""
import math
import threading
import time

import cv2
import numpy as np
import pytest

from robot_driver.pose import frame_clock
from robot_driver.pose.camera_model import CameraConfigError, CameraModel, load_camera
from robot_driver.pose.frame_source import PACKET_FAILURES_TO_FALL_BACK, FrameSource, LatestFrame
from robot_driver.pose.markers import load_marker_spec
from robot_driver.pose.mjpeg_server import FrameHub, MjpegServer
from robot_driver.pose.render import Renderer, RenderSettings, RobotLook
from robot_driver.pose.track_filter import PoseFilter
from robot_driver.pose.tracker import PoseTracker



@pytest.fixture(scope='module')
def camera():
    """640x360 at 0.2 mm/px (the scale the accuracy targets are set for), with lens distortion, slightly tilted."""
    return CameraModel.overhead(640, 360, 0.0002, height_m=0.5, distortion=(-0.12, 0.05, 4e-4, -3e-4, 0.0),
                                yaw=math.pi / 2, tilt=(0.01, -0.008))


@pytest.fixture(scope='module')
def fiducial():
    return load_marker_spec('fiducial_10mm')


def jpeg_roundtrip(image, quality=85):
    return cv2.imdecode(cv2.imencode('.jpg', image, [cv2.IMWRITE_JPEG_QUALITY, quality])[1], cv2.IMREAD_COLOR)


def test_floor_points_survive_projection_with_distortion_and_height(camera):
    floor = np.array([[0.0, 0.0], [0.02, -0.05], [-0.03, 0.05], [0.03, 0.06]])
    for height in (0.0, 0.002):
        pixels = camera.project(floor, height)
        np.testing.assert_allclose(camera.to_floor(pixels, height), floor, atol=1e-7)
    # A point 2 mm up, 50 mm from the axis, seen as if on the floor, would be off by about 50 * 2 / 500 mm.
    high = camera.project([[0.0, 0.05]], 0.002)
    assert math.dist(camera.to_floor(high, 0.0)[0], (0.0, 0.05)) == pytest.approx(0.05 * 0.002 / 0.5, rel=0.1)
    assert camera.metres_per_px() == pytest.approx(0.0002, rel=1e-3)
    assert load_camera('emulated_overhead').metres_per_px() == pytest.approx(0.0002, rel=1e-3)


def test_camera_file_round_trip_and_clear_errors(tmp_path, camera):
    saved = camera.save(tmp_path / 'cam.yaml')
    again = load_camera(saved)
    np.testing.assert_allclose(again.plane_homography(), camera.plane_homography())
    broken = tmp_path / 'broken.yaml'
    broken.write_text(saved.read_text().replace('rotation_rodrigues', 'rotation'))
    with pytest.raises(CameraConfigError, match=r'broken.yaml: rotation_rodrigues must be 3 finite numbers'):
        load_camera(broken)
    with pytest.raises(CameraConfigError, match='cannot read'):
        load_camera(tmp_path / 'missing.yaml')
    with pytest.raises(ValueError, match='unknown marker setting'):
        (tmp_path / 'm.yaml').write_text('kind: aruco\nsize: 0.01\n')
        load_marker_spec(tmp_path / 'm.yaml')


def test_frame_clock_survives_jpeg(camera):
    image = np.full((camera.height, camera.width), 120, np.uint8)
    stamp = 1_797_400_000_123_456_789
    frame_clock.write(image, stamp)
    assert frame_clock.read(jpeg_roundtrip(image, 60)) == stamp
    assert frame_clock.read(np.full_like(image, 120)) is None


def render(camera, spec, robots, poses, settings=None, occluded=()):
    renderer = Renderer(camera, [RobotLook(marker_id, spec) for marker_id in robots], settings or RenderSettings())
    return jpeg_roundtrip(renderer.render([[pose] * 4 if pose else None for pose in poses], 0, occluded))


def test_two_robots_are_found_by_id_within_the_accuracy_target(camera, fiducial):
    """0.3 mm and 1 degree: the issue's RMS targets, at 0.2 mm/px."""
    truth = [(0.01, -0.03, 0.4), (-0.015, 0.035, -2.6)]
    tracker = PoseTracker(camera, fiducial, [7, 3])
    result = tracker.process(render(camera, fiducial, [7, 3], truth), 10.0)
    for (x, y, yaw), measurement in zip(truth, result.measurements):
        assert math.hypot(measurement.x - x, measurement.y - y) < 3e-4
        assert abs(math.remainder(measurement.yaw - yaw, math.tau)) < math.radians(1.0)
        assert 0.2 < measurement.quality <= 1.0 and measurement.position_sigma_m < 2e-4
    assert [event for _, event, _ in result.events] == ['found', 'found']


def test_blank_frames_and_an_occluded_marker_give_nothing(camera, fiducial):
    tracker = PoseTracker(camera, fiducial, [0])
    assert tracker.process(np.zeros((camera.height, camera.width, 3), np.uint8), 1.0).estimates == [None]
    assert tracker.process(np.full((camera.height, camera.width, 3), 255, np.uint8), 1.1).estimates == [None]
    assert tracker.process(None, 1.2).estimates == [None]
    covered = render(camera, fiducial, [0], [(0.0, 0.0, 0.0)], occluded=[0])
    assert tracker.process(covered, 1.3).estimates == [None]
    assert tracker.robots[0].state == 'searching'


def test_marker_at_the_image_edge(camera, fiducial):
    """Wholly in view at the edge: measured right; half out of view: not measured (never a wrong pose)."""
    edge = camera.to_floor([[camera.width / 2, 2.0]], fiducial.height_m)[0]  # under the image's top row
    centre = camera.to_floor([[camera.width / 2, camera.height / 2]], fiducial.height_m)[0]
    inward = (centre - edge) / np.linalg.norm(centre - edge)
    inside = (*(edge + 0.011 * inward), 0.0)
    tracker = PoseTracker(camera, fiducial, [0])
    measurement = tracker.process(render(camera, fiducial, [0], [inside]), 1.0).measurements[0]
    assert measurement is not None and math.hypot(measurement.x - inside[0], measurement.y - inside[1]) < 2e-4
    half_out = (*(edge - 0.001 * inward), 0.0)
    assert PoseTracker(camera, fiducial, [0]).process(render(camera, fiducial, [0], [half_out]), 1.0).measurements == [None]


def test_two_coloured_dots_give_position_and_heading(camera):
    dots = load_marker_spec('dots_12mm')
    truth = (0.01, 0.015, 2.0)
    image = render(camera, dots, [0], [truth], RenderSettings(colour=True))
    measurement = PoseTracker(camera, dots, [0]).process(image, 1.0).measurements[0]
    assert measurement is not None
    assert math.hypot(measurement.x - truth[0], measurement.y - truth[1]) < 3e-4
    assert abs(math.remainder(measurement.yaw - truth[2], math.tau)) < math.radians(3.0)


def test_filter_velocity_in_base_link_and_outlier_gate():
    rng = np.random.default_rng(4)
    pose_filter = PoseFilter()
    speed, yaw_rate, fps = 0.05, 1.0, 60.0
    for k in range(120):
        t = k / fps
        yaw = yaw_rate * t
        x, y = speed / yaw_rate * math.sin(yaw), speed / yaw_rate * (1 - math.cos(yaw))
        estimate = pose_filter.update(t, (x + rng.normal(0, 3e-5), y + rng.normal(0, 3e-5), yaw), 3e-5, 3e-3)
    forward, sideways, rate = estimate.twist
    assert forward == pytest.approx(speed, abs=0.004) and abs(sideways) < 0.004
    assert rate == pytest.approx(yaw_rate, abs=0.1)
    assert np.all(np.linalg.eigvalsh(estimate.pose_covariance) > 0)
    assert pose_filter.update(2.0 + 1 / fps, (x + 0.02, y, yaw), 3e-5, 3e-3) is None  # a 20 mm jump: gated


def test_lost_track_then_recovery(camera, fiducial):
    tracker = PoseTracker(camera, fiducial, [0], lost_after_s=0.2)
    seen = render(camera, fiducial, [0], [(0.0, 0.0, 0.0)])
    covered = render(camera, fiducial, [0], [(0.0, 0.0, 0.0)], occluded=[0])
    events = []
    for k in range(30):
        t = k / 30
        result = tracker.process(covered if 6 <= k < 20 else seen, t)
        events += [(k, event) for _, event, _ in result.events]
        assert (result.estimates[0] is not None) == (not 6 <= k < 20)
    assert events == [(0, 'found'), (12, 'lost'), (20, 'recovered')]


def test_mjpeg_stream_gives_the_newest_grey_frame_and_falls_back_on_undecodable_packets():
    """OpenCV (FFmpeg) reading robot_driver.pose.mjpeg_server's stream on loopback, as pose_tracker reads an IP
    camera: JPEG packets decoded to grey on demand, the newest frame when the consumer was busy, and a stream
    whose packets imdecode cannot read reopened with FFmpeg decoding (colour) instead of stalling."""
    def jpeg(stamp):
        image = np.full((96, 320), 120, np.uint8)
        frame_clock.write(image, stamp)
        return cv2.imencode('.jpg', image, [cv2.IMWRITE_JPEG_QUALITY, 90])[1].tobytes()

    hub = FrameHub()
    server = MjpegServer(hub).start()
    sending = {'payload': None, 'stamp': 0}
    stop = threading.Event()

    def camera():  # 50 fps: the newest stamp, or garbage when told
        while not stop.wait(0.02):
            sending['stamp'] += 1
            hub.publish(sending['payload'] or jpeg(sending['stamp']))

    thread = threading.Thread(target=camera, daemon=True)
    thread.start()
    news = []
    reader = LatestFrame(FrameSource(server.url, gray=True), 0.2, lambda problem, text: news.append(problem or text))
    try:
        reader.start()
        frame = reader.get(timeout=10)
        assert frame is not None and reader.source.packets, news
        assert frame[0].ndim == 2 and frame_clock.read(frame[0])
        time.sleep(0.3)  # busy for 15 frames: the next get is at once and the newest
        started = time.monotonic()
        image, _, arrival = reader.get(timeout=1)
        assert time.monotonic() - started < 0.015 and frame_clock.read(image) >= sending['stamp'] - 2
        assert reader.skipped >= 10
        sending['payload'] = b'\xff\xd8 not a jpeg \xff\xd9'
        for _ in range(5 * PACKET_FAILURES_TO_FALL_BACK):
            if any('could not be decoded' in text for text in news):
                break
            assert reader.get(timeout=1) is None
        sending['payload'] = None
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline:
            frame = reader.get(timeout=1)
            if frame is not None and frame[0].ndim == 3:
                break
        assert frame is not None and frame[0].ndim == 3 and frame_clock.read(frame[0]), news
        assert not reader.source.packets and any('could not be decoded' in text for text in news), news
    finally:
        reader.stop()
        stop.set()
        thread.join()
        server.stop()
