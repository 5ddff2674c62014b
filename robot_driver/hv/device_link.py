"""Keeping one device connected from a thread of its own, so a slow or dead device never blocks ROS.

The thread connects (retrying with exponential backoff), applies the latest target every heartbeat period or
as soon as a new one is set, collects readings, and reports what happened as events. A target is tagged with
the link's epoch: the epoch changes on every (re)connect and every refusal, and a target tagged with an old
epoch is never applied (the device gets OFF instead). So after a reconnect nothing is applied until the node
has seen the new epoch and set a target for it, which it does only after it forced its gate off.
`applied` is what the device reports it puts out (Device.apply's answer), never merely what was asked.
A device reporting something else than it was given (DeviceMismatch: an outside change, a reset) is switched
off, closed and reconnected like a lost one, so the output stays off until a fresh command.
A target also carries its expiry (the gate's watchdog deadline): from then on the device gets OFF until a
newer target comes. The thread keeps the board's heartbeat going by itself, so without the expiry a node
that stopped stepping (a callback stuck) would keep the last drive on forever.
Off is never delayed by a request the device does not answer: the device asks `off_wanted()` before each
resend and gives up on a drive that is no longer wanted (Superseded), and the link sends the off at once.
With `slew` (the gate's limits: its slew rates and control period), a device that does not ramp by itself (the
generator: whatever reaches it, it puts out at once) is never handed a bigger change than the slew rates allow
in the time since its previous apply was done, one control period's worth at most; while ramping, an apply waits
until a control period has passed since the previous one was done (an off does not wait). So the gate's steps
reach a device that was slow to answer (a busy instrument, a frozen process) as a ramp, never bunched into one
step, and a slow device ramps slower (by a period over a period plus its answer time), never stalls.
"""
import math
import queue
import time
import threading
from dataclasses import dataclass
from typing import Any, Optional

from robot_driver.hv.devices import Device, DeviceError, DeviceHeld, DeviceMismatch, DeviceRefused, Superseded
from robot_driver.hv.safety_gate import OFF, Drive, GateLimits, slewed


@dataclass
class LinkEvent:
    kind: str    # 'connected' (data: DeviceInfo), 'lost', 'connect_failed', 'held' (another driver's device),
    #              'outside_change' (data: text),
    #              'refused' (data: the DeviceRefused), 'readings' (data: DeviceReadings)
    epoch: int
    data: Any


class DeviceLink:
    def __init__(self, device: Device, heartbeat_period_s: float, backoff_initial_s: float, backoff_max_s: float,
                 slew: Optional[GateLimits] = None):
        self.device = device
        self.slew = slew
        device.off_wanted = self._off_wanted
        self.heartbeat_period_s = heartbeat_period_s
        self.backoff_initial_s = backoff_initial_s
        self.backoff_max_s = backoff_max_s
        self.events: 'queue.Queue[LinkEvent]' = queue.Queue()
        self.connected = False
        self.applied: Drive = OFF  # what the device reported last that it puts out
        self.connects = 0
        self._epoch = 0
        self._target = (OFF, -1, -math.inf)  # drive, epoch, expiry [time.monotonic() s]
        self._given = OFF  # what the device was last given (after the slew limit), and when that apply was done
        self._given_at = -math.inf
        self._lock = threading.Lock()
        self._wake = threading.Event()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name='device_link', daemon=True)

    def start(self) -> None:
        self._thread.start()

    def set_target(self, drive: Drive, epoch: int, expires_at: float = math.inf) -> None:
        """Apply drive (if epoch is still the link's) until expires_at [time.monotonic() s], then OFF."""
        with self._lock:
            self._target = (drive, epoch, expires_at)
        self._wake.set()

    def stop(self, timeout_s: float = 2.0) -> None:
        """Stop the thread; it switches the device off and closes it on its way out."""
        self._stop.set()
        self._wake.set()
        self._thread.join(timeout_s)

    def _run(self) -> None:
        backoff = self.backoff_initial_s
        try:
            while not self._stop.is_set():
                if not self.connected:
                    if self._connect():
                        backoff = self.backoff_initial_s
                    else:
                        self._stop.wait(backoff)
                        backoff = min(2.0 * backoff, self.backoff_max_s)
                    continue
                self._wake.clear()  # before reading the target: a target set while applying wakes the next wait
                expires_at = self._apply_target()
                self._wake.wait(min(self.heartbeat_period_s, max(0.0, expires_at - time.monotonic())))
        finally:
            self._switch_off_and_close()

    def _connect(self) -> bool:
        try:
            info = self.device.connect()
            problems = info.limits.problems() if info.limits else []
            if problems:  # the gate tightens to these: NaN or nonsense there must not reach it
                raise DeviceError(f'{info.description} states unusable limits: {"; ".join(problems)}')
        except Exception as error:  # DeviceError, or any failure of a half-open device: retry later
            self.device.close()
            self._report('held' if isinstance(error, DeviceHeld) else 'connect_failed', str(error))
            return False
        with self._lock:
            self._epoch += 1
        self.applied = OFF
        self.connected = True
        self.connects += 1
        self._report('connected', info)
        return True

    def _present_target(self):
        """(drive, expiry): the target, OFF if it is stale or expired."""
        with self._lock:
            drive, epoch, expires_at = self._target
            current = self._epoch
        if epoch != current or time.monotonic() >= expires_at:
            return OFF, math.inf
        return drive, expires_at

    def _apply_target(self) -> float:
        """Apply the target (OFF if it is stale or expired); return when the applied drive expires."""
        drive, expires_at = self._present_target()
        if drive.enable and self.slew is not None and not self.device.ramps_by_itself:
            period = self.slew.control_period_s
            while True:  # a ramp step waits for a full period since the last was done; a new target (off) wakes it
                since = max(0.0, time.monotonic() - self._given_at)
                if since >= period or slewed(self._given, drive, since, self.slew) == drive:
                    break
                self._wake.clear()
                self._wake.wait(period - since)
                drive, expires_at = self._present_target()
                if not drive.enable:
                    break
            if drive.enable:
                drive = slewed(self._given, drive, min(since, period), self.slew)
        self._given = OFF  # unknown until the device took it
        try:
            self.applied = self.device.apply(drive)
            self._given, self._given_at = drive, time.monotonic()
        except Superseded:
            return -math.inf  # the present target (an off) goes out at once
        except DeviceRefused as error:
            self.applied = OFF
            with self._lock:
                self._epoch += 1
            self._report('refused', error)
        except DeviceMismatch as error:
            self._switch_off_and_close()
            self._report('outside_change', str(error))
            return math.inf
        except Exception as error:  # DeviceError, or anything unexpected: the device state is unknown
            self.applied = OFF
            self.connected = False
            detail = str(error) if isinstance(error, DeviceError) else f'{type(error).__name__}: {error}'
            # Reported first: closing may take a while (pyserial's socket:// close sleeps 0.3 s for a quick
            # reconnect), and what the device reports is unknown from now. Closing tells a device that can still
            # hear to go off as it is let go.
            self._report('lost', detail)
            self.device.close()
            return math.inf
        readings = self.device.poll()
        if readings.adc or readings.status or readings.warnings:
            self._report('readings', readings)
        return expires_at if drive.enable else math.inf

    def _off_wanted(self) -> bool:
        """The output must go off now: the target is off, stale or expired (asked from inside device.apply)."""
        return not self._present_target()[0].enable

    def _switch_off_and_close(self) -> None:
        if self.connected:
            try:
                self.device.off()
            except Exception:  # the device is gone: nothing left to switch off through it
                pass
        self.applied = OFF
        self.connected = False
        self.device.close()

    def _report(self, kind: str, data) -> None:
        with self._lock:
            epoch = self._epoch
        self.events.put(LinkEvent(kind, epoch, data))
