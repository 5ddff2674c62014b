"""The untethered board's firmware logic, as board_emulator runs it: protocol handling, own limits, battery.

Pure (no I/O): `handle()` answers one decoded frame, `tick()` advances the clock (heartbeat watchdog, output
ramp, battery, ADC stream). The board is the paper's (Section 8, Fig. S16, Table S3): a flyback booster making
a square wave of up to ~500 V from a 3.7 V, 40 mAh Li-po, with a microcontroller added so the host can set the
drive.

What the firmware guarantees whatever the host sends (docs/board_protocol.md, "Invariants"):
- Its own limits: a SET_DRIVE beyond them, or with NaN/inf, is refused whole and the output goes off.
- Its own slew limits: a SET_DRIVE only sets the target; the output moves towards it at no more than
  `amplitude_slew_vpp_per_s` and `pad_slew_v_per_s`, in steps of at most RAMP_STEP_MAX_S of ramping each (a
  late tick ramps slower, it never jumps), and switching on starts from 0 V. Switching off is immediate.
- One owner: the first HELLO's session owns the board until it goes quiet for the heartbeat timeout; any
  other session is answered NOT_OWNER and changes nothing.
- Its own heartbeat watchdog: the owner quiet for the heartbeat timeout: output off, session over.
"""
import math
from dataclasses import dataclass, replace
from typing import List, Optional

from robot_driver.board import protocol as bp

FIRMWARE_VERSION = (1, 0, 0)

# Li-po open-circuit voltage over depth of discharge. The knee is placed so that the paper's average
# 397 mW drains the 40 mAh cell to 3.3 V in about 19 minutes (Fig. S16B), about 83 % of its charge.
DEPTH_OF_DISCHARGE = (0.0, 0.05, 0.2, 0.5, 0.75, 0.83, 0.9, 1.0)
OPEN_CIRCUIT_V = (4.2, 4.05, 3.9, 3.78, 3.65, 3.3, 3.1, 3.0)
HV_HOLD_BATTERY_V = 3.3   # above this the booster holds its setpoint (Fig. S16B)
HV_DEAD_BATTERY_V = 3.1   # below the threshold the output collapses, to nothing at this voltage
DRIVING_POWER_W = 0.397   # average battery power while driving at full amplitude (Section 8)
IDLE_POWER_W = 0.02       # microcontroller and sensor with HV off
RAMP_STEP_MAX_S = 0.02    # the longest stretch of ramping one tick applies: a later tick ramps slower, never jumps


def _interpolate(x, xs, ys):
    if x <= xs[0]:
        return ys[0]
    for (x0, y0), (x1, y1) in zip(zip(xs, ys), zip(xs[1:], ys[1:])):
        if x <= x1:
            return y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    return ys[-1]


class Battery:
    """Charge bookkeeping of the Li-po; `time_scale` > 1 drains it that much faster (for tests)."""

    def __init__(self, capacity_mah=40.0, time_scale=1.0):
        self.capacity_c = capacity_mah * 3.6
        self.time_scale = time_scale
        self.used_c = 0.0

    @property
    def voltage(self) -> float:
        return _interpolate(self.used_c / self.capacity_c, DEPTH_OF_DISCHARGE, OPEN_CIRCUIT_V)

    def draw(self, power_w: float, dt_s: float) -> None:
        self.used_c = min(self.capacity_c, self.used_c + power_w / self.voltage * dt_s * self.time_scale)

    def hv_fraction(self) -> float:
        """How much of its setpoint the booster can deliver at this battery voltage."""
        span = HV_HOLD_BATTERY_V - HV_DEAD_BATTERY_V
        return max(0.0, min(1.0, (self.voltage - HV_DEAD_BATTERY_V) / span))


@dataclass(frozen=True)
class FirmwareLimits:
    max_vpp: float = 500.0
    min_frequency_hz: float = 100.0
    max_frequency_hz: float = 450.0
    max_pad_v: float = 125.0
    heartbeat_timeout_s: float = 0.5
    amplitude_slew_vpp_per_s: float = 2500.0  # 0 -> 500 Vpp in 0.2 s, as driver_node's gate
    pad_slew_v_per_s: float = 1250.0          # per pad; the bias (left - right) moves at up to twice this


OFF = bp.SetDrive()


class BoardFirmware:
    def __init__(self, board_id='FP-EMU-0001', limits=FirmwareLimits(), battery=None, adc_voltage=1.0,
                 adc_bits=12, adc_reference_v=3.3, now=0.0):
        self.board_id = board_id
        self.limits = limits
        self.battery = battery or Battery()
        self.adc_voltage = adc_voltage
        self.adc_bits = adc_bits
        self.adc_reference_v = adc_reference_v
        self.started = now
        self.setpoint = OFF  # the target the host set (accepted SET_DRIVE)
        self.output = OFF    # what the booster is set to now: the ramp towards the setpoint
        self.faults = 0
        self.owner: Optional[int] = None  # the session in control, None: nobody (HELLO first)
        self.last_heard = now             # the owner's last valid frame
        self.adc_rate_hz = 0
        self._next_sample = now
        self._sample_seq = 0
        self._last_tick = now
        self._last_ramp = now

    @property
    def hv_rail_v(self) -> float:
        """The peak-to-peak output the booster delivers now [V]."""
        return self.delivered().ac_amplitude_vpp

    def delivered(self) -> bp.SetDrive:
        """The output as it reaches the electrodes: below 3.3 V of battery the booster cannot hold it."""
        if not self.output.enable:
            return OFF
        share = self.battery.hv_fraction()
        return replace(self.output, ac_amplitude_vpp=self.output.ac_amplitude_vpp * share,
                       left_pad_v=self.output.left_pad_v * share, right_pad_v=self.output.right_pad_v * share)

    def handle(self, frame: bp.Frame, now: float) -> Optional[bytes]:
        """The reply frame (encoded) to one frame from the host, or None for frames it ignores."""
        message = frame.message
        if isinstance(message, bp.Hello):
            return bp.encode(self._hello(message, now), frame.seq)
        if isinstance(message, bp.GetStatus):  # reading is open to anyone; it changes nothing
            return bp.encode(self._status(now), frame.seq)
        if not isinstance(message, (bp.SetDrive, bp.Heartbeat, bp.SetAdcStream)):
            return bp.encode(bp.Ack(bp.RESULT_UNSUPPORTED), frame.seq)  # a board-to-host type sent to the board
        result = self._session_check(message.session)
        if result == bp.RESULT_OK:
            self.last_heard = now
            if isinstance(message, bp.SetDrive):
                result = self._set_drive(message, now)
            elif isinstance(message, bp.SetAdcStream):
                self.adc_rate_hz = message.rate_hz
                self._next_sample = now
        if isinstance(message, bp.SetAdcStream):
            return bp.encode(bp.Ack(result), frame.seq)
        return bp.encode(self._output_reply(result), frame.seq)

    def tick(self, now: float) -> List[bytes]:
        """Advance to now: heartbeat watchdog, output ramp, battery drain, and the ADC samples now due (encoded)."""
        dt, self._last_tick = max(0.0, now - self._last_tick), now
        if self.owner is not None and now - self.last_heard > self.limits.heartbeat_timeout_s:
            if self.setpoint.enable:
                self.faults |= bp.FAULT_HOST_TIMEOUT
            self._off()
            self.owner = None  # the host is gone: its session is over, the board is free for the next HELLO
        self._ramp(now)
        amplitude_share = self.hv_rail_v / self.limits.max_vpp
        self.battery.draw(IDLE_POWER_W + (DRIVING_POWER_W - IDLE_POWER_W) * amplitude_share ** 2, dt)
        if self.battery.voltage < HV_HOLD_BATTERY_V:
            self.faults |= bp.FAULT_BATTERY_LOW
        samples = []
        while self.adc_rate_hz > 0 and now >= self._next_sample:
            self._next_sample += 1.0 / self.adc_rate_hz
            self._sample_seq = (self._sample_seq + 1) & 0xFF
            full_scale = (1 << self.adc_bits) - 1
            raw = round(max(0.0, min(1.0, self.adc_voltage / self.adc_reference_v)) * full_scale)
            samples.append(bp.encode(bp.AdcSample(channel=0, raw=raw), self._sample_seq))
        return samples

    def _hello(self, message: bp.Hello, now: float) -> bp.Message:
        if message.protocol_version != bp.PROTOCOL_VERSION:
            return bp.Ack(bp.RESULT_BAD_VERSION)
        if self.owner is not None and message.session != self.owner:
            return bp.Ack(bp.RESULT_NOT_OWNER)  # the owner keeps control and its output: nothing changes
        self.owner = message.session
        self.last_heard = now
        self._off()
        return self._hello_reply()

    def _session_check(self, session: int) -> int:
        if self.owner is None:
            return bp.RESULT_NOT_READY
        return bp.RESULT_OK if session == self.owner else bp.RESULT_NOT_OWNER

    def _set_drive(self, message: bp.SetDrive, now: float) -> int:
        if not message.enable:
            self._off()
            self.faults &= ~(bp.FAULT_REFUSED | bp.FAULT_HOST_TIMEOUT)
            return bp.RESULT_OK
        values = (message.ac_amplitude_vpp, message.frequency_hz, message.left_pad_v, message.right_pad_v)
        limits = self.limits
        result = bp.RESULT_OK
        if not all(math.isfinite(value) for value in values) or not (
                0.0 <= message.ac_amplitude_vpp <= limits.max_vpp
                and limits.min_frequency_hz <= message.frequency_hz <= limits.max_frequency_hz
                and abs(message.left_pad_v) <= limits.max_pad_v and abs(message.right_pad_v) <= limits.max_pad_v):
            result = bp.RESULT_OUT_OF_RANGE
        elif message.waveform != bp.WAVEFORM_CODES['square']:
            result = bp.RESULT_UNSUPPORTED  # a 555 timer and a flyback make square waves only
        if result != bp.RESULT_OK:
            self._off()
            self.faults |= bp.FAULT_REFUSED
            return result
        self.setpoint = replace(message, session=0)
        if not self.output.enable:  # switching on starts from 0 V, ramping from now
            self.output = replace(self.setpoint, ac_amplitude_vpp=0.0, left_pad_v=0.0, right_pad_v=0.0)
            self._last_ramp = now
        self.output = replace(self.output, frequency_hz=message.frequency_hz, waveform=message.waveform)
        self.faults &= ~(bp.FAULT_REFUSED | bp.FAULT_HOST_TIMEOUT)
        return bp.RESULT_OK

    def _ramp(self, now: float) -> None:
        """Move the output towards the setpoint by what the slew limits allow since the last ramp step."""
        step_s = min(max(0.0, now - self._last_ramp), RAMP_STEP_MAX_S)
        self._last_ramp = now
        if not self.output.enable:
            return
        amplitude_step = self.limits.amplitude_slew_vpp_per_s * step_s
        pad_step = self.limits.pad_slew_v_per_s * step_s
        target = self.setpoint
        self.output = replace(
            self.output, ac_amplitude_vpp=_towards(self.output.ac_amplitude_vpp, target.ac_amplitude_vpp,
                                                   amplitude_step),
            left_pad_v=_towards(self.output.left_pad_v, target.left_pad_v, pad_step),
            right_pad_v=_towards(self.output.right_pad_v, target.right_pad_v, pad_step))

    def _off(self) -> None:
        self.setpoint = self.output = OFF

    def _output_reply(self, result: int) -> bp.Output:
        out = self.delivered()
        return bp.Output(result=result, ac_amplitude_vpp=out.ac_amplitude_vpp, frequency_hz=out.frequency_hz,
                         left_pad_v=out.left_pad_v, right_pad_v=out.right_pad_v, waveform=out.waveform,
                         enable=out.enable)

    def _hello_reply(self) -> bp.HelloReply:
        major, minor, patch = FIRMWARE_VERSION
        limits = self.limits
        return bp.HelloReply(
            protocol_version=bp.PROTOCOL_VERSION, board_id=self.board_id, firmware_major=major,
            firmware_minor=minor, firmware_patch=patch, max_vpp=limits.max_vpp,
            min_frequency_hz=limits.min_frequency_hz, max_frequency_hz=limits.max_frequency_hz,
            max_pad_v=limits.max_pad_v, heartbeat_timeout_ms=round(limits.heartbeat_timeout_s * 1000),
            adc_bits=self.adc_bits, adc_reference_v=self.adc_reference_v,
            amplitude_slew_vpp_per_s=limits.amplitude_slew_vpp_per_s, pad_slew_v_per_s=limits.pad_slew_v_per_s)

    def _status(self, now: float) -> bp.Status:
        point = self.setpoint
        return bp.Status(
            battery_v=self.battery.voltage, hv_rail_v=self.hv_rail_v, faults=self.faults,
            uptime_ms=round((now - self.started) * 1000) & 0xFFFFFFFF, ac_amplitude_vpp=point.ac_amplitude_vpp,
            frequency_hz=point.frequency_hz, left_pad_v=point.left_pad_v, right_pad_v=point.right_pad_v,
            enable=point.enable)


def _towards(value: float, target: float, max_step: float) -> float:
    if target > value:
        return min(target, value + max_step)
    return max(target, value - max_step)
