"""Frames from a camera through OpenCV's VideoCapture: a device, a network stream, or a video file.

* a device: `/dev/videoN` or its index `N` (V4L2); width, height, fps and exposure are asked of the driver,
  which may refuse (what it gives is logged);
* a stream URL: `http://...` (MJPEG, what IP cameras and camera_emulator serve), `rtsp://...` (FFmpeg);
* a video file: replayed at its recorded frame rate (paced on the steady clock), each frame's capture time
  the replay's start plus the frame's position in the file, or, with pace=False, as fast as it decodes.

read() returns (image, capture time [s, wall clock] or None for a live source, whose capture time the caller
estimates from the arrival); it returns None for the image when the source has ended or failed.

An MJPEG stream (what IP cameras and camera_emulator serve) is read as its JPEG packets (FFmpeg's raw mode,
CAP_PROP_FORMAT -1) and a packet is decoded only when it is wanted, by cv2.imdecode, straight to grey when the
markers need no colour: FFmpeg's own path decodes every frame as it comes off the wire, wanted or not, and
converts it to BGR (measured at 1280x720: 4.3 ms from arrival to a grey image, against 2.3 ms;
bench/pose_latency.py). A stream whose packets imdecode cannot read is reopened with FFmpeg decoding.
"""
import os
import re
import threading
import time
from pathlib import Path

import cv2

STREAM = re.compile(r'^(https?|rtsp|rtsps|rtmp|udp|tcp)://', re.IGNORECASE)
DEVICE = re.compile(r'^(/dev/video)?(\d+)$')
# A network stream must not hang the reader forever when the camera goes away.
STREAM_TIMEOUT_MS = 3000
# FFmpeg's socket receive buffer for streams (OpenCV passes these options to FFmpeg): the kernel's own grows to
# megabytes, which a reader that falls behind fills with a second of old frames; this keeps the backlog at a
# frame or two, and the camera (or camera_emulator) skips frames instead. A user's own setting wins.
STREAM_OPTIONS = 'recv_buffer_size;131072'
FFMPEG_OPTIONS_VARIABLE = 'OPENCV_FFMPEG_CAPTURE_OPTIONS'
MJPEG = int.from_bytes(b'MJPG', 'little')  # CAP_PROP_FOURCC of an MJPEG stream
RAW_PACKETS = -1                            # CAP_PROP_FORMAT: the demuxer's packets, undecoded
PACKET_FAILURES_TO_FALL_BACK = 10           # packets in a row that imdecode cannot read: let FFmpeg decode instead


class FrameSourceError(ValueError):
    """A source that cannot be opened; the message names it and says why."""


def source_kind(spec: str) -> str:
    spec = str(spec).strip()
    if STREAM.match(spec):
        return 'stream'
    if DEVICE.match(spec):
        return 'device'
    return 'file'


class FrameSource:
    def __init__(self, spec: str, width: int = 0, height: int = 0, fps: float = 0.0, exposure: float = 0.0,
                 pace: bool = True, gray: bool = False, mjpeg_packets: bool = True):
        """gray: the consumer needs no colour (a stream's packets are decoded to grey); mjpeg_packets: read an
        MJPEG stream as its JPEG packets (False: FFmpeg decodes every frame, the path before packets)."""
        self.spec, self.kind = str(spec).strip(), source_kind(spec)
        self.requested = (width, height, fps, exposure)
        self.pace = pace
        self.read_flag = cv2.IMREAD_GRAYSCALE if gray else cv2.IMREAD_COLOR
        self.mjpeg_packets = mjpeg_packets
        self.packets = False  # this opening gives JPEG packets (retrieve_packet, decode) rather than images
        self.capture = None
        self.started_wall = self.started_steady = None
        self.frame_rate = 0.0
        self.frames = 0

    def open(self) -> str:
        """Open the source; a description of what it gives. FrameSourceError when it cannot."""
        if not self.spec:
            raise FrameSourceError('no camera source given (a /dev/videoN, its index, a stream URL or a video file)')
        if self.kind == 'file' and not Path(self.spec).is_file():
            raise FrameSourceError(f'{self.spec}: no such video file')
        if self.kind == 'device':
            index = int(DEVICE.match(self.spec).group(2))
            if not Path(f'/dev/video{index}').exists():
                raise FrameSourceError(f'/dev/video{index}: no such camera device')
            capture = cv2.VideoCapture(index, cv2.CAP_V4L2)
        elif self.kind == 'stream':
            os.environ.setdefault(FFMPEG_OPTIONS_VARIABLE, STREAM_OPTIONS)
            capture = cv2.VideoCapture(self.spec, cv2.CAP_FFMPEG, [
                cv2.CAP_PROP_OPEN_TIMEOUT_MSEC, STREAM_TIMEOUT_MS, cv2.CAP_PROP_READ_TIMEOUT_MSEC, STREAM_TIMEOUT_MS])
        else:
            capture = cv2.VideoCapture(self.spec, cv2.CAP_FFMPEG)
        if not capture.isOpened():
            capture.release()
            raise FrameSourceError(f'{self.spec}: OpenCV could not open it as a {self.kind}')
        width, height, fps, exposure = self.requested
        if self.kind == 'device':
            for prop, value in ((cv2.CAP_PROP_FRAME_WIDTH, width), (cv2.CAP_PROP_FRAME_HEIGHT, height),
                                (cv2.CAP_PROP_FPS, fps), (cv2.CAP_PROP_EXPOSURE, exposure)):
                if value:
                    capture.set(prop, value)
            capture.set(cv2.CAP_PROP_BUFFERSIZE, 1)  # the newest frame, not a queue of old ones
        self.packets = (self.kind == 'stream' and self.mjpeg_packets
                        and int(capture.get(cv2.CAP_PROP_FOURCC)) == MJPEG
                        and capture.set(cv2.CAP_PROP_FORMAT, RAW_PACKETS))
        self.capture = capture
        self.frame_rate = float(capture.get(cv2.CAP_PROP_FPS) or 0.0)
        if self.kind == 'file' and not self.frame_rate > 0:
            capture.release()
            raise FrameSourceError(f'{self.spec}: the video file does not say its frame rate')
        self.started_wall, self.started_steady = time.time(), time.monotonic()
        self.frames = 0
        return (f'{self.kind} {self.spec}: {int(capture.get(cv2.CAP_PROP_FRAME_WIDTH))}x'
                f'{int(capture.get(cv2.CAP_PROP_FRAME_HEIGHT))} at {self.frame_rate:g} fps'
                + (', MJPEG packets decoded on demand' if self.packets else ''))

    def read(self):
        """(image, capture time [s] or None); (None, None) at the end of a file or when the source failed."""
        if self.capture is None:
            return None, None
        if self.kind == 'file':
            offset = self.frames / self.frame_rate
            if self.pace:
                delay = self.started_steady + offset - time.monotonic()
                if delay > 0:
                    time.sleep(delay)
            ok, image = self.capture.read()
            if not ok:
                return None, None
            position = self.capture.get(cv2.CAP_PROP_POS_MSEC) / 1e3
            self.frames += 1
            # POS_MSEC after a read is the frame's own presentation time in most containers; fall back to the index.
            stamp = position if position > 0 or self.frames == 1 else offset
            return image, self.started_wall + stamp
        ok, image = self.capture.read()
        if not ok:
            return None, None
        self.frames += 1
        return image, None

    def grab(self) -> bool:
        """A live source: take the next frame off the wire without decoding it (cheap); False when it failed."""
        ok = self.capture is not None and self.capture.grab()
        self.frames += int(ok)
        return ok

    def retrieve(self):
        """Decode the frame grab() took last; None when it cannot."""
        ok, image = self.capture.retrieve()
        return image if ok else None

    def retrieve_packet(self):
        """With packets: the JPEG grab() took last (a copy: the next grab reuses FFmpeg's buffer); None if none."""
        ok, packet = self.capture.retrieve()
        return packet if ok and packet is not None and packet.size else None

    def decode(self, packet):
        """A JPEG packet -> image (grey when asked for); None when it is not a JPEG imdecode can read."""
        try:
            return cv2.imdecode(packet, self.read_flag)
        except cv2.error:
            return None

    def close(self):
        if self.capture is not None:
            self.capture.release()
            self.capture = None



class LatestFrame:
    """A thread that takes a source's frames off the wire as fast as they come; the consumer gets the newest.

    A consumer slower than the camera then skips frames instead of falling behind: without this, frames queue
    in the stream's socket buffers and the pose is hundreds of milliseconds old by the time it is measured.
    An MJPEG stream's frames are kept as their JPEG packets (a copy of some 100 kB), the newest replacing one
    not taken yet, and get() decodes the one it returns (in the consumer's thread: cv2 releases the GIL), so
    a frame that came while the consumer was busy is taken at once instead of waiting a frame period for the
    next. Another live source's frames are grabbed (FFmpeg or V4L2 decode there), and the one after the
    consumer asked is retrieved; a file's frames are read (decoded) in turn, at the file's pace. The thread
    also (re)opens the source, every reconnect_s while it fails. get() returns (image, capture time or None,
    arrival time [s]) or None when nothing new came within the timeout.
    """

    def __init__(self, source: FrameSource, reconnect_s: float, on_status):
        self.source, self.reconnect_s, self.on_status = source, reconnect_s, on_status
        self.condition = threading.Condition()
        self.frame, self.number, self.taken = None, 0, 0
        self.encoded = False  # self.frame holds a packet to decode
        self.skipped = 0
        self.undecodable = 0  # packets in a row imdecode could not read
        self.wanted = threading.Event()
        self.stop_event = threading.Event()
        self.thread = threading.Thread(target=self._run, name='frame-reader', daemon=True)

    def start(self):
        self.thread.start()
        return self

    def _run(self):
        while not self.stop_event.is_set():
            if self.source.capture is not None and self.undecodable >= PACKET_FAILURES_TO_FALL_BACK:
                self.source.close()
                self.source.mjpeg_packets, self.undecodable = False, 0
                self.on_status(f'{PACKET_FAILURES_TO_FALL_BACK} JPEG packets in a row could not be decoded: '
                               'reopening with FFmpeg decoding', None)
            if self.source.capture is None:
                try:
                    self.on_status(None, self.source.open())
                except FrameSourceError as error:
                    self.on_status(str(error), None)
                    self.stop_event.wait(self.reconnect_s)
                    continue
            encoded = False
            if self.source.kind == 'file':
                image, stamp = self.source.read()
                arrival = time.time()
            elif self.source.grab():
                arrival, stamp = time.time(), None  # off the wire: decoding is not part of the capture delay
                if self.source.packets:
                    image, encoded = self.source.retrieve_packet(), True
                elif not self.wanted.is_set():
                    self.skipped += 1
                    continue
                else:
                    image = self.source.retrieve()
            else:
                image = stamp = arrival = None
            if image is None:
                self.source.close()
                self.on_status('the video file ended' if self.source.kind == 'file'
                               else 'the source stopped sending frames', None)
                self.stop_event.wait(self.reconnect_s)
                continue
            with self.condition:
                if self.number > self.taken:
                    self.skipped += 1
                self.frame, self.encoded, self.number = (image, stamp, arrival), encoded, self.number + 1
                self.wanted.clear()
                self.condition.notify_all()

    def get(self, timeout: float):
        self.wanted.set()
        with self.condition:
            if not self.condition.wait_for(lambda: self.number > self.taken or self.stop_event.is_set(), timeout):
                return None
            if self.stop_event.is_set():
                return None
            self.taken = self.number
            frame, encoded = self.frame, self.encoded
        if not encoded:
            return frame
        image = self.source.decode(frame[0])
        if image is None:
            self.undecodable += 1
            return None
        self.undecodable = 0
        return (image,) + frame[1:]

    def stop(self):
        self.stop_event.set()
        with self.condition:
            self.condition.notify_all()
        self.thread.join(timeout=5.0)
        self.source.close()
