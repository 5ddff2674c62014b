"""The untethered board's serial protocol: messages, framing, and a decoder that never raises.

A frame on the wire is COBS(type | seq | body | CRC-16) followed by one 0x00 delimiter. A reply carries the
seq of the request it answers; a frame the board sends by itself (ADC_SAMPLE) carries the board's own count. The CRC is
CRC-16/IBM-3740 (a.k.a. CCITT-FALSE: poly 0x1021, init 0xFFFF), big-endian, over type, seq and body. All
numbers in a body are little-endian; voltages are float32 [V], frequencies float32 [Hz]. docs/board_protocol.md
is the specification; this module is its one implementation, shared by the host client and the emulator.
"""
import struct
from collections import Counter
from dataclasses import astuple, dataclass, fields
from typing import ClassVar, Dict, List, Optional, Type

from cobs import cobs
from crc import Calculator, Crc16

PROTOCOL_VERSION = 2  # 2: host session ids (one owner per board), the board's slew limits, OUTPUT replies
DELIMITER = b'\x00'
MAX_FRAME_BYTES = 128  # longer runs without a delimiter are line noise: dropped whole
_CRC = Calculator(Crc16.IBM_3740, optimized=True)

WAVEFORM_CODES = {'square': 0, 'sine': 1}

# ACK result codes
RESULT_OK = 0
RESULT_OUT_OF_RANGE = 1     # a value beyond the board's own limits: nothing applied, HV off
RESULT_UNSUPPORTED = 2      # e.g. a sine wave on a board that only makes square waves
RESULT_BAD_VERSION = 3      # HELLO asked for a protocol version the board does not speak
RESULT_NOT_READY = 4        # SET_DRIVE before HELLO (or after the owner's session lapsed)
RESULT_NOT_OWNER = 5        # another host session owns the board: nothing applied, the owner keeps control
RESULT_NAMES = {RESULT_OK: 'ok', RESULT_OUT_OF_RANGE: 'out of range', RESULT_UNSUPPORTED: 'unsupported',
                RESULT_BAD_VERSION: 'bad protocol version', RESULT_NOT_READY: 'no handshake yet',
                RESULT_NOT_OWNER: 'owned by another host session'}

# STATUS fault flags (bits)
FAULT_HOST_TIMEOUT = 1 << 0   # heartbeats stopped: the board turned HV off by itself
FAULT_BATTERY_LOW = 1 << 1    # battery below 3.3 V: the HV rail cannot hold its setpoint
FAULT_REFUSED = 1 << 2        # the last SET_DRIVE was refused
FAULT_NAMES = {FAULT_HOST_TIMEOUT: 'host timeout', FAULT_BATTERY_LOW: 'battery low', FAULT_REFUSED: 'refused'}


def fault_text(flags: int) -> str:
    return ', '.join(name for bit, name in FAULT_NAMES.items() if flags & bit) or 'none'


@dataclass
class Message:
    """Base of all messages: TYPE is the frame's type byte, FORMAT the struct layout of the body."""
    TYPE: ClassVar[int]
    FORMAT: ClassVar[str]

    def body(self) -> bytes:
        return struct.pack(self.FORMAT, *astuple(self))

    @classmethod
    def from_body(cls, body: bytes) -> 'Message':
        values = struct.unpack(cls.FORMAT, body)
        kinds = [field.type for field in fields(cls)]
        return cls(*[value.rstrip(b'\x00').decode('ascii', 'replace') if kind is str else value
                     for value, kind in zip(values, kinds)])


# Host -> board

@dataclass
class Hello(Message):
    """Open a session: `session` is the host's id for it (random, not 0); the board serves one session at a time."""
    TYPE: ClassVar[int] = 0x01
    FORMAT: ClassVar[str] = '<BI'
    protocol_version: int = PROTOCOL_VERSION
    session: int = 0


@dataclass
class SetDrive(Message):
    """The drive the board ramps its output towards; an accepted SET_DRIVE also counts as a heartbeat."""
    TYPE: ClassVar[int] = 0x02
    FORMAT: ClassVar[str] = '<ffffBBI'
    ac_amplitude_vpp: float = 0.0
    frequency_hz: float = 0.0
    left_pad_v: float = 0.0
    right_pad_v: float = 0.0
    waveform: int = 0
    enable: int = 0
    session: int = 0


@dataclass
class GetStatus(Message):
    TYPE: ClassVar[int] = 0x03
    FORMAT: ClassVar[str] = '<'


@dataclass
class Heartbeat(Message):
    TYPE: ClassVar[int] = 0x04
    FORMAT: ClassVar[str] = '<I'
    session: int = 0


@dataclass
class SetAdcStream(Message):
    """Start (rate > 0) or stop (rate 0) the stream of ADC samples."""
    TYPE: ClassVar[int] = 0x05
    FORMAT: ClassVar[str] = '<HI'
    rate_hz: int = 0
    session: int = 0


# Board -> host

@dataclass
class HelloReply(Message):
    TYPE: ClassVar[int] = 0x81
    FORMAT: ClassVar[str] = '<B16sBBBffffHHfff'
    protocol_version: int = PROTOCOL_VERSION
    board_id: str = ''
    firmware_major: int = 0
    firmware_minor: int = 0
    firmware_patch: int = 0
    max_vpp: float = 0.0
    min_frequency_hz: float = 0.0
    max_frequency_hz: float = 0.0
    max_pad_v: float = 0.0
    heartbeat_timeout_ms: int = 0
    adc_bits: int = 12
    adc_reference_v: float = 3.3
    amplitude_slew_vpp_per_s: float = 0.0  # the fastest the board moves its AC amplitude [Vpp/s]
    pad_slew_v_per_s: float = 0.0          # ... and each footpad's voltage [V/s]

    def body(self) -> bytes:
        values = list(astuple(self))
        values[1] = values[1].encode('ascii', 'replace')[:16]
        return struct.pack(self.FORMAT, *values)


@dataclass
class Ack(Message):
    """Answer to SET_ADC_STREAM, to a refused HELLO, and to a board-to-host type sent to the board."""
    TYPE: ClassVar[int] = 0x82
    FORMAT: ClassVar[str] = '<B'
    result: int = RESULT_OK


@dataclass
class Status(Message):
    TYPE: ClassVar[int] = 0x83
    FORMAT: ClassVar[str] = '<ffHIffffB'
    battery_v: float = 0.0
    hv_rail_v: float = 0.0  # peak-to-peak output the booster delivers now [V]
    faults: int = 0
    uptime_ms: int = 0
    ac_amplitude_vpp: float = 0.0  # the setpoint in force
    frequency_hz: float = 0.0
    left_pad_v: float = 0.0
    right_pad_v: float = 0.0
    enable: int = 0


@dataclass
class Output(Message):
    """Answer to SET_DRIVE and HEARTBEAT: the result, and what the board puts on the electrodes now (its ramp
    towards the setpoint, as the booster delivers it at this battery voltage)."""
    TYPE: ClassVar[int] = 0x85
    FORMAT: ClassVar[str] = '<BffffBB'
    result: int = RESULT_OK
    ac_amplitude_vpp: float = 0.0
    frequency_hz: float = 0.0
    left_pad_v: float = 0.0
    right_pad_v: float = 0.0
    waveform: int = 0
    enable: int = 0


@dataclass
class AdcSample(Message):
    TYPE: ClassVar[int] = 0x84
    FORMAT: ClassVar[str] = '<BH'
    channel: int = 0
    raw: int = 0


MESSAGE_TYPES: Dict[int, Type[Message]] = {
    kind.TYPE: kind for kind in (Hello, SetDrive, GetStatus, Heartbeat, SetAdcStream, HelloReply, Ack, Status,
                                 Output, AdcSample)}


@dataclass
class Frame:
    seq: int
    message: Message


def encode(message: Message, seq: int) -> bytes:
    """One frame on the wire, delimiter included."""
    payload = bytes((message.TYPE, seq & 0xFF)) + message.body()
    return cobs.encode(payload + _CRC.checksum(payload).to_bytes(2, 'big')) + DELIMITER


class FrameDecoder:
    """Bytes in, frames out. Never raises: every bad frame is counted in `errors` by its reason."""

    def __init__(self):
        self._pending = bytearray()
        self._overflowing = False
        self.errors = Counter()
        self.frames = 0

    def restart(self) -> None:
        """A new connection: what is pending from the old one is not the start of its first frame."""
        self._pending.clear()
        self._overflowing = False

    @property
    def bad_frames(self) -> int:
        return sum(self.errors.values())

    def feed(self, data: bytes) -> List[Frame]:
        decoded = []
        for chunk in self._chunks(data):
            frame = self._decode(chunk)
            if frame is not None:
                decoded.append(frame)
        return decoded

    def _chunks(self, data: bytes):
        """Each complete (delimited, non-empty) chunk; the tail stays pending for the next feed."""
        start = 0
        while True:
            end = data.find(DELIMITER, start)
            if end < 0:
                self._append(data[start:])
                return
            self._append(data[start:end])
            if self._overflowing:
                self.errors['too long'] += 1
                self._overflowing = False
                self._pending.clear()
            elif self._pending:
                chunk = bytes(self._pending)
                self._pending.clear()
                yield chunk
            start = end + 1

    def _append(self, data: bytes) -> None:
        if self._overflowing:
            return
        self._pending += data
        if len(self._pending) > MAX_FRAME_BYTES:
            self._overflowing = True
            self._pending.clear()

    def _decode(self, chunk: bytes) -> Optional[Frame]:
        try:
            payload = cobs.decode(chunk)
        except cobs.DecodeError:
            self.errors['cobs'] += 1
            return None
        if len(payload) < 4:
            self.errors['too short'] += 1
            return None
        content, checksum = payload[:-2], int.from_bytes(payload[-2:], 'big')
        if _CRC.checksum(content) != checksum:
            self.errors['crc'] += 1
            return None
        kind = MESSAGE_TYPES.get(content[0])
        if kind is None:
            self.errors['unknown type'] += 1
            return None
        body = content[2:]
        if len(body) != struct.calcsize(kind.FORMAT):
            self.errors['bad length'] += 1
            return None
        self.frames += 1
        return Frame(seq=content[1], message=kind.from_body(body))


def pad_voltages(bias_v: float):
    """(left, right) footpad voltages for a bias: symmetric about the body, bias_v = left - right."""
    return bias_v / 2.0, -bias_v / 2.0
