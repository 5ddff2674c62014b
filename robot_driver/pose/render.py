"""The virtual overhead camera's image (pure: numpy + OpenCV): robots with their markers on a textured floor.

Seen through the camera model (pinhole with lens distortion), with uneven lighting (vignetting and a lamp on
one side), motion blur over the exposure (the robot drawn at several poses across it and averaged), sensor noise
and, when asked, an occluder (a dark blob, a hand or a cable) over a robot. The floor does not move, so its
image, lit, is made once from per-pixel floor maps; per frame only a window around each robot is drawn.
"""
import math
from dataclasses import dataclass, field

import cv2
import numpy as np

from robot_driver.pose import frame_clock
from robot_driver.pose.markers import MarkerSpec, marker_image

BODY_LENGTH_M, BODY_WIDTH_M = 0.030, 0.015   # the paper's robot: 30 mm long, about 15 mm wide
BODY_GREY, FLOOR_GREY = 200, 120
NOISE_BANK = 6  # noise frames made once and drawn at random (noise per frame would cost more than the render)


@dataclass
class RenderSettings:
    exposure_s: float = 0.004
    blur_samples: int = 4            # poses averaged across the exposure
    noise_sigma: float = 2.0         # sensor noise, grey levels
    vignetting: float = 0.35         # brightness lost at the image corners
    light_gradient: float = 0.25     # brightness change across the image (a lamp on one side)
    colour: bool = False             # BGR (needed for dot markers) or grey
    seed: int = 1
    frame_clock: bool = True         # write the capture time into the top-left pixels


@dataclass
class RobotLook:
    """One robot to draw: its marker id (fiducials) and its marker spec."""
    marker_id: int
    spec: MarkerSpec = field(default_factory=MarkerSpec)


def _floor_texture(shape, rng) -> np.ndarray:
    """A paper/wood-like grain: noise at several scales around FLOOR_GREY."""
    height, width = shape
    texture = np.full(shape, float(FLOOR_GREY))
    for cells, amplitude in ((8, 18.0), (40, 10.0), (200, 6.0), (max(width, height), 4.0)):
        coarse = rng.normal(0.0, 1.0, (max(2, cells * height // max(width, height)), max(2, cells)))
        texture += amplitude * cv2.resize(coarse, (width, height), interpolation=cv2.INTER_CUBIC)
    return np.clip(texture, 0, 255)


class Renderer:
    """Draws frames of one camera; robots given per frame as poses across the exposure."""

    def __init__(self, camera, robots, settings: RenderSettings = None):
        self.camera, self.robots = camera, list(robots)
        self.settings = settings or RenderSettings()
        rng = np.random.default_rng(self.settings.seed)
        self.rng = rng
        heights = {robot.spec.height_m for robot in self.robots} or {0.0}
        self.maps = {h: camera.floor_maps(h) for h in heights}
        floor_x, floor_y = camera.floor_maps(0.0)
        self.metres_per_px = camera.metres_per_px()
        self.gain = self._lighting()
        # The floor texture at the image scale, sampled where each pixel looks.
        x0, y0 = float(floor_x.min()), float(floor_y.min())
        texel = self.metres_per_px
        size = (int((floor_y.max() - y0) / texel) + 4, int((floor_x.max() - x0) / texel) + 4)
        texture = _floor_texture(size, rng).astype(np.float32)
        floor = cv2.remap(texture, (floor_x - x0) / texel, (floor_y - y0) / texel, cv2.INTER_LINEAR,
                          borderMode=cv2.BORDER_REFLECT)
        self.background = np.clip(floor * self.gain, 0, 255).astype(np.uint8)
        if self.settings.colour:
            tint = np.array([1.0, 1.05, 1.12], np.float32)  # a warm floor, so the blue and red dots stand out
            self.background = np.clip(self.background[:, :, None] * tint, 0, 255).astype(np.uint8)
        self.textures = [self._robot_texture(robot) for robot in self.robots]
        self.noise = [self._noise_pair(rng) for _ in range(NOISE_BANK if self.settings.noise_sigma > 0 else 0)]

    # made once

    def _lighting(self) -> np.ndarray:
        height, width = self.camera.height, self.camera.width
        u = (np.arange(width, dtype=np.float32) - width / 2) / (width / 2)
        v = (np.arange(height, dtype=np.float32) - height / 2) / (width / 2)
        radius2 = u[None, :] ** 2 + v[:, None] ** 2
        corner2 = 1.0 + (height / width) ** 2
        return ((1.0 - self.settings.vignetting * radius2 / corner2) *
                (1.0 + 0.5 * self.settings.light_gradient * u[None, :])).astype(np.float32)

    def _robot_texture(self, robot: RobotLook):
        """The robot's back seen from above, in base_link, at half the image's pixel size, with its alpha.

        Returns (texture float32 HxWx(C+1): colour premultiplied by alpha, then alpha; texel [m]; extent [m]:
        texel (0, 0) is base_link (-extent, +extent); reach [m]: how far from base_link the robot can show)."""
        texel = self.metres_per_px / 2
        spec = robot.spec
        extent = max(BODY_LENGTH_M, spec.size_m + 2 * max(abs(v) for v in spec.offset_xy_m) + 0.004) / 2 + 0.002
        pixels = int(math.ceil(2 * extent / texel))
        channels = 3 if self.settings.colour else 1
        image = np.zeros((pixels, pixels, channels), np.float32)
        alpha = np.zeros((pixels, pixels), np.float32)

        def to_texel(x, y):  # base_link (x forward, y left) -> texel column, row (image of the back, +x right)
            return (x + extent) / texel, (extent - y) / texel

        # The body: a rounded rectangle (the unimorph), lighter than the floor.
        corners = np.array([to_texel(sx * BODY_LENGTH_M / 2, sy * BODY_WIDTH_M / 2)
                            for sx, sy in ((1, 1), (1, -1), (-1, -1), (-1, 1))], np.float32)
        body = np.zeros((pixels, pixels), np.uint8)
        cv2.fillConvexPoly(body, np.round(corners * 16).astype(np.int32), 255, cv2.LINE_AA, shift=4)
        alpha[:] = body / 255.0
        image[:] = BODY_GREY
        centre = np.array(spec.offset_xy_m, float)
        if spec.kind == 'aruco':
            side = int(round(spec.size_m / texel))
            printed = marker_image(spec, robot.marker_id, side).astype(np.float32)
            # generateImageMarker draws the marker's top edge at row 0: turn it so the top faces +x (texel right).
            printed = cv2.rotate(printed, cv2.ROTATE_90_CLOCKWISE)
            column, row = to_texel(centre[0], centre[1])
            c0, r0 = int(round(column - side / 2)), int(round(row - side / 2))
            # A white margin round the marker (quiet zone), then the marker.
            margin = max(1, side // 6)
            image[r0 - margin:r0 + side + margin, c0 - margin:c0 + side + margin] = 250.0
            image[r0:r0 + side, c0:c0 + side] = printed[:, :, None] if channels == 3 else printed[:, :, None]
        else:
            colours = ((40, 40, 220), (210, 60, 30)) if channels == 3 else ((70,), (70,))  # BGR: red head, blue tail
            for sign, colour in zip((0.5, -0.5), colours):
                column, row = to_texel(centre[0] + sign * spec.dot_spacing_m, centre[1])
                cv2.circle(image, (int(round(column * 16)), int(round(row * 16))),
                           int(round(spec.dot_diameter_m / 2 / texel * 16)), colour, -1, cv2.LINE_AA, shift=4)
        # Anti-aliasing for the sampling at twice the texel: blur by about one image pixel. Colour is stored
        # premultiplied by alpha, alpha last, so one remap samples both.
        image = cv2.GaussianBlur(image, (0, 0), 1.0).reshape(pixels, pixels, channels)
        alpha = cv2.GaussianBlur(alpha, (0, 0), 1.0)
        texture = np.dstack([image * alpha[:, :, None], alpha]).astype(np.float32)
        # reach: the farthest texel with any coverage, plus one. The drawing window per frame is a square of this
        # half-size round each pose, so a tight reach is a small window: the texture square's corner (extent *
        # sqrt 2, 24 mm for the 30 mm body against 17.6 mm) drew 1.9 times the pixels for the same image, to the
        # bit (render median 23 -> 6.5 ms at 1280x720, load 13).
        rows, columns = np.nonzero(alpha > 0)
        reach = float(np.max(np.hypot((columns + 0.5) * texel - extent, extent - (rows + 0.5) * texel))) + texel
        # A transparent margin as wide as the texture's half: every sample of the drawing window falls inside it
        # (remap's border path is several times slower than sampling inside the image).
        margin = pixels // 2
        texture = cv2.copyMakeBorder(texture, margin, margin, margin, margin, cv2.BORDER_CONSTANT, value=0)
        return (texture.reshape(texture.shape[0], texture.shape[1], channels + 1), texel, extent + margin * texel,
                reach)

    def _noise_pair(self, rng):
        shape = self.background.shape
        noise = rng.normal(0.0, self.settings.noise_sigma, shape).astype(np.float32)
        return (np.clip(noise, 0, 255).astype(np.uint8), np.clip(-noise, 0, 255).astype(np.uint8))

    # per frame

    def render(self, poses_per_robot, capture_ns: int = 0, occluded=()) -> np.ndarray:
        """One frame. poses_per_robot[k]: the (x, y, yaw) of robot k at blur_samples instants across the
        exposure (or None: not in view); occluded: the indices of robots covered by an occluder."""
        frame = self.background.copy()
        for index, poses in enumerate(poses_per_robot):
            if poses is not None and len(poses):
                self._draw_robot(frame, index, np.asarray(poses, float).reshape(-1, 3))
        for index in occluded:
            poses = poses_per_robot[index]
            if poses is not None and len(poses):
                self._draw_occluder(frame, np.asarray(poses, float).reshape(-1, 3)[-1])
        if self.noise:
            positive, negative = self.noise[int(self.rng.integers(len(self.noise)))]
            cv2.add(frame, positive, dst=frame)
            cv2.subtract(frame, negative, dst=frame)
        if self.settings.frame_clock and capture_ns:
            frame_clock.write(frame, capture_ns)
        return frame

    def _window(self, poses, reach_m, plane_height):
        """The image window (x0, y0, x1, y1) that holds everything within reach_m of the poses."""
        offsets = np.array([[1, 1], [1, -1], [-1, -1], [-1, 1]]) * reach_m
        points = (poses[:, None, :2] + offsets[None, :, :]).reshape(-1, 2)
        pixels = self.camera.project(points, plane_height)
        x0, y0 = np.floor(pixels.min(axis=0)).astype(int) - 2
        x1, y1 = np.ceil(pixels.max(axis=0)).astype(int) + 3
        x0, y0 = max(x0, 0), max(y0, 0)
        x1, y1 = min(x1, self.camera.width), min(y1, self.camera.height)
        return (x0, y0, x1, y1) if x1 > x0 and y1 > y0 else None

    def _draw_robot(self, frame, index, poses):
        texture, texel, extent, reach = self.textures[index]
        spec = self.robots[index].spec
        window = self._window(poses, reach, spec.height_m)
        if window is None:
            return
        x0, y0, x1, y1 = window
        map_x, map_y = self.maps[spec.height_m]
        floor_x, floor_y = map_x[y0:y1, x0:x1], map_y[y0:y1, x0:x1]
        accumulated = None
        for x, y, yaw in poses:
            # Texel coordinates are affine in the floor point: u = (c dx + s dy + extent) / texel, v likewise.
            c, s = math.cos(yaw) / texel, math.sin(yaw) / texel
            u = cv2.addWeighted(floor_x, c, floor_y, s, extent / texel - c * x - s * y)
            v = cv2.addWeighted(floor_x, s, floor_y, -c, extent / texel - s * x + c * y)
            sample = cv2.remap(texture, u, v, cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT, borderValue=0)
            accumulated = sample if accumulated is None else cv2.add(accumulated, sample)
        # The texture holds colour premultiplied by alpha, then alpha: the average over the exposure blends.
        accumulated *= 1.0 / len(poses)
        channels = texture.shape[2] - 1
        coverage = accumulated[:, :, channels:]
        lit = accumulated[:, :, :channels] * self.gain[y0:y1, x0:x1, None]
        region = frame[y0:y1, x0:x1].reshape(floor_x.shape + (channels,)).astype(np.float32)
        blended = np.clip(region * (1.0 - coverage) + lit, 0, 255).astype(np.uint8)
        frame[y0:y1, x0:x1] = blended.reshape(frame[y0:y1, x0:x1].shape)

    def _draw_occluder(self, frame, pose):
        """A dark, soft-edged blob over the robot (a hand or a cable passing between camera and robot)."""
        centre = self.camera.project([pose[:2]])[0]
        radius = 0.6 * BODY_LENGTH_M / self.metres_per_px
        colour = (35, 35, 35) if frame.ndim == 3 else 35
        cv2.ellipse(frame, (int(centre[0]), int(centre[1])), (int(radius * 1.3), int(radius)), 30.0, 0, 360,
                    colour, -1, cv2.LINE_AA)


def exposure_times(capture_s: float, settings: RenderSettings) -> np.ndarray:
    """The instants across an exposure centred on capture_s that a frame averages."""
    samples = max(1, int(settings.blur_samples))
    if samples == 1 or settings.exposure_s <= 0:
        return np.array([capture_s])
    return capture_s + settings.exposure_s * (np.arange(samples) / (samples - 1) - 0.5)


def render_video(path, camera, spec, marker_id, times, poses_at, fps, settings=None, jpeg_quality=90):
    """A video file (.mp4, or .avi for MJPG) of one robot at poses_at(instants) -> (K, 3) for each capture time
    of times [s], at fps; returns the path. What camera_emulator writes with video_file, made offline."""
    settings = settings or RenderSettings()
    renderer = Renderer(camera, [RobotLook(marker_id, spec)], settings)
    fourcc = cv2.VideoWriter_fourcc(*('MJPG' if str(path).lower().endswith('.avi') else 'mp4v'))
    writer = cv2.VideoWriter(str(path), fourcc, float(fps), (camera.width, camera.height), isColor=True)
    if not writer.isOpened():
        raise ValueError(f'{path}: OpenCV cannot write this video file (use .mp4 or .avi)')
    try:
        for capture in times:
            image = renderer.render([poses_at(exposure_times(capture, settings))], int(capture * 1e9))
            writer.write(image if image.ndim == 3 else cv2.cvtColor(image, cv2.COLOR_GRAY2BGR))
    finally:
        writer.release()
    return path
