"""The high-voltage safety gate: what the driver may apply, given the commands it received and the clock.

Pure logic, no ROS: driver_node feeds it every drive_command (`command()`) and steps it once per control
period (`step()`); what `step()` returns is the only drive that may reach a device or the simulator.

Policy (docs/board_protocol.md repeats it for users):
- Only `step()` changes the output, so every change is one the device sees, and slew limits hold between
  the outputs it is given. Whatever turns the output off does so at the next step, within one period.
- enable=false is always accepted, whatever the other fields hold, and turns the output off.
- Refused (output off, counted): NaN or inf in any field, a negative amplitude, a frequency <= 0, an unknown
  waveform. A command that makes no sense says the sender is broken, so nothing of it is applied.
- Clamped (applied at the limit, counted): amplitude above max_vpp, |bias| above max_abs_bias_v, frequency
  outside [min_frequency_hz, max_frequency_hz]. The sender asked for too much of a sensible thing.
- Slew: while enabled, amplitude and bias move from the last output towards their targets at no more than
  their slew rates; switching on starts from 0 V. Switching off is never slowed down: off is the safe state.
  One step moves at most one control period's worth: a step that comes late (a busy machine) ramps slower
  instead of jumping by the whole time it was late.
- Watchdog: no accepted command for longer than command_timeout turns the output off; the first step after
  the timeout has passed does it, so the output is off within command_timeout + one control period.
- `require_fresh_command()` (device lost or back) forgets the current command: the output stays off until a
  command arrives after that call.
- `forbid_waveform()` (the device said it cannot make one): from then on commands with that waveform are
  refused here, so they never reach the device again.
"""
import math
from collections import Counter
from dataclasses import dataclass, replace
from typing import Optional

WAVEFORMS = ('square', 'sine')


@dataclass(frozen=True)
class Drive:
    """A drive as applied to the electrodes: AC amplitude [Vpp], frequency [Hz], footpad bias [V]."""
    ac_amplitude_vpp: float = 0.0
    frequency_hz: float = 0.0
    bias_v: float = 0.0
    waveform: str = 'square'
    enable: bool = False


OFF = Drive()


@dataclass(frozen=True)
class GateLimits:
    max_vpp: float = 500.0
    max_abs_bias_v: float = 250.0
    min_frequency_hz: float = 100.0
    max_frequency_hz: float = 450.0
    amplitude_slew_vpp_per_s: float = 2500.0
    bias_slew_v_per_s: float = 2500.0
    command_timeout_s: float = 0.5
    control_period_s: float = 0.02  # the nominal time between two steps

    def problems(self):
        """Why these limits cannot be used (empty when they can)."""
        found = []
        for name, value in vars(self).items():
            if not math.isfinite(value) or value <= 0.0:
                found.append(f'{name}={value} must be finite and > 0')
        if self.min_frequency_hz > self.max_frequency_hz:
            found.append(f'min_frequency_hz={self.min_frequency_hz} > max_frequency_hz={self.max_frequency_hz}')
        return found

    def tightened_to(self, max_vpp=None, max_abs_bias_v=None, min_frequency_hz=None, max_frequency_hz=None):
        """These limits, made no looser than a device's own (None: the device states no such limit)."""
        return replace(
            self,
            max_vpp=min(self.max_vpp, max_vpp) if max_vpp is not None else self.max_vpp,
            max_abs_bias_v=min(self.max_abs_bias_v, max_abs_bias_v) if max_abs_bias_v is not None
            else self.max_abs_bias_v,
            min_frequency_hz=max(self.min_frequency_hz, min_frequency_hz) if min_frequency_hz is not None
            else self.min_frequency_hz,
            max_frequency_hz=min(self.max_frequency_hz, max_frequency_hz) if max_frequency_hz is not None
            else self.max_frequency_hz)


class SafetyGate:
    """Commands in, one safe drive out per control period; `counters` says what was refused or clamped."""

    def __init__(self, limits: GateLimits):
        problems = limits.problems()
        if problems:
            raise ValueError('unusable safety limits: ' + '; '.join(problems))
        self.limits = limits
        self.counters = Counter()
        self.last_problem = ''  # the latest refusal or clamp, for logs and diagnostics
        self._target: Optional[Drive] = None  # the latest accepted command, already clamped
        self._target_time = -math.inf
        self._output = OFF
        self._last_step: Optional[float] = None
        self.waveforms = WAVEFORMS  # the ones the device makes

    @property
    def output(self) -> Drive:
        return self._output

    @property
    def idle(self) -> bool:
        """Output off and no enabled command held: nothing for the watchdog to watch and nothing to ramp, until
        the next command."""
        return not self._output.enable and (self._target is None or not self._target.enable)

    @property
    def output_expiry(self) -> float:
        """The time [s] from which the present output must no longer be applied: the watchdog's deadline.
        Whoever applies the output holds it too, so the output goes off even if the steps stop coming."""
        return self._target_time + self.limits.command_timeout_s if self._output.enable else -math.inf

    def command(self, drive: Drive, now: float) -> bool:
        """Take one received command at time now [s]; False when it was refused (output off at the next step)."""
        self.counters['commands'] += 1
        if not drive.enable:
            self._accept(OFF, now)
            return True
        problem = self._refusal(drive)
        if problem:
            self.counters['refused'] += 1
            self.last_problem = 'refused: ' + problem
            self._target = None
            return False
        self._accept(self._clamped(drive), now)
        return True

    def step(self, now: float) -> Drive:
        """Advance to time now [s] and return the drive to apply until the next step."""
        dt = 0.0 if self._last_step is None else min(max(0.0, now - self._last_step), self.limits.control_period_s)
        self._last_step = now
        target = self._target
        if target is not None and target.enable and now - self._target_time > self.limits.command_timeout_s:
            self.counters['watchdog_trips'] += 1
            self.last_problem = f'watchdog: no command for {now - self._target_time:.3f} s'
            self._target = target = None
        if target is None or not target.enable:
            self._output = OFF
            return OFF
        self._output = slewed(self._output, target, dt, self.limits)
        return self._output

    def require_fresh_command(self, reason: str) -> None:
        """Forget the current command (off at the next step): only a command received after this call re-enables."""
        self.counters['forced_off'] += 1
        self.last_problem = 'off until a fresh command: ' + reason
        self._target = None

    def tighten(self, limits: GateLimits) -> None:
        """Adopt limits no looser than the present ones (a device reported stricter limits of its own)."""
        self.limits = self.limits.tightened_to(limits.max_vpp, limits.max_abs_bias_v,
                                               limits.min_frequency_hz, limits.max_frequency_hz)
        if self._target is not None:
            self._target = self._clamped(self._target)

    def forbid_waveform(self, waveform: str) -> None:
        """Refuse commands with this waveform from now on (the device cannot make it)."""
        self.waveforms = tuple(known for known in self.waveforms if known != waveform)
        if self._target is not None and self._target.waveform == waveform:
            self._target = None

    def _accept(self, drive: Drive, now: float) -> None:
        self._target = drive
        self._target_time = now

    def _refusal(self, drive: Drive) -> str:
        numbers = {'ac_amplitude_vpp': drive.ac_amplitude_vpp, 'frequency_hz': drive.frequency_hz,
                   'bias_v': drive.bias_v}
        for name, value in numbers.items():
            if not isinstance(value, (int, float)) or not math.isfinite(value):
                return f'{name}={value!r} is not a finite number'
        if drive.ac_amplitude_vpp < 0.0:
            return f'ac_amplitude_vpp={drive.ac_amplitude_vpp} is negative'
        if drive.frequency_hz <= 0.0:
            return f'frequency_hz={drive.frequency_hz} is not positive'
        if drive.waveform not in WAVEFORMS:
            return f'waveform={drive.waveform!r} is not one of {", ".join(WAVEFORMS)}'
        if drive.waveform not in self.waveforms:
            return f'waveform={drive.waveform!r}: the device makes {" and ".join(self.waveforms) or "none"} only'
        return ''

    def _clamped(self, drive: Drive) -> Drive:
        limits = self.limits
        amplitude = min(drive.ac_amplitude_vpp, limits.max_vpp)
        bias = max(-limits.max_abs_bias_v, min(limits.max_abs_bias_v, drive.bias_v))
        frequency = max(limits.min_frequency_hz, min(limits.max_frequency_hz, drive.frequency_hz))
        clamped = [name for name, asked, given in (
            ('ac_amplitude_vpp', drive.ac_amplitude_vpp, amplitude), ('bias_v', drive.bias_v, bias),
            ('frequency_hz', drive.frequency_hz, frequency)) if asked != given]
        if clamped:
            self.counters['clamped'] += 1
            self.last_problem = 'clamped: ' + ', '.join(clamped)
        return replace(drive, ac_amplitude_vpp=amplitude, bias_v=bias, frequency_hz=frequency)


def slewed(previous: Drive, target: Drive, dt: float, limits: GateLimits) -> Drive:
    """The enabled target as reached from previous in dt [s] at no more than the slew limits: amplitude and bias
    move towards it by at most slew * dt; from off they start at 0 V; frequency and waveform change at once."""
    start = previous if previous.enable else replace(OFF, frequency_hz=target.frequency_hz)
    return Drive(ac_amplitude_vpp=_towards(start.ac_amplitude_vpp, target.ac_amplitude_vpp,
                                           limits.amplitude_slew_vpp_per_s * dt),
                 frequency_hz=target.frequency_hz,
                 bias_v=_towards(start.bias_v, target.bias_v, limits.bias_slew_v_per_s * dt),
                 waveform=target.waveform, enable=True)


def _towards(value: float, target: float, max_step: float) -> float:
    if target > value:
        return min(target, value + max_step)
    return max(target, value - max_step)
