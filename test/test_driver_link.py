"""The device link's contract with a device (robot_driver.hv.device_link): `applied` is what the device reports,
and a device reporting an outside change is switched off, closed and reconnected like a lost one.

A scripted Device stands in for the hardware here: what is tested is the link's logic, not a transport (the
generator tests run the same path against the emulated instrument).
"""
import queue
import time

from robot_driver.hv.device_link import DeviceLink
from robot_driver.hv.devices import Device, DeviceInfo, DeviceMismatch
from robot_driver.hv.safety_gate import OFF, Drive

ASKED = Drive(400.0, 160.0, -50.0, 'square', True)
REPORTED = Drive(399.9, 160.0, -50.0, 'square', True)  # e.g. the instrument's own resolution


class ScriptedDevice(Device):
    """Reports REPORTED for any enabled drive; once `mismatch` is set, the next enabled apply reports an outside
    change."""

    def __init__(self):
        self.calls = queue.Queue()
        self.mismatch = False

    def connect(self):
        self.calls.put('connect')
        return DeviceInfo(description='scripted')

    def apply(self, drive):
        if self.mismatch and drive.enable:
            self.mismatch = False
            raise DeviceMismatch('CH1 output OFF, applied ON')
        return REPORTED if drive.enable else OFF

    def poll(self):
        from robot_driver.hv.devices import DeviceReadings

        return DeviceReadings()

    def off(self):
        self.calls.put('off')

    def close(self):
        self.calls.put('close')


def next_event(link, kind):
    deadline = time.monotonic() + 3.0
    while time.monotonic() < deadline:
        event = link.events.get(timeout=3.0)
        if event.kind == kind:
            return event
    raise AssertionError(f'no {kind} event')


def test_applied_is_what_the_device_reports_and_an_outside_change_is_a_loss():
    device = ScriptedDevice()
    link = DeviceLink(device, heartbeat_period_s=0.02, backoff_initial_s=0.05, backoff_max_s=0.05)
    link.start()
    try:
        epoch = next_event(link, 'connected').epoch
        link.set_target(ASKED, epoch)
        deadline = time.monotonic() + 2.0
        while link.applied != REPORTED:
            assert time.monotonic() < deadline, link.applied
            time.sleep(0.005)
        device.mismatch = True
        event = next_event(link, 'outside_change')
        assert 'CH1 output OFF' in event.data and link.applied == OFF
        reconnected = next_event(link, 'connected')
        assert reconnected.epoch > epoch
        time.sleep(0.1)
        assert link.applied == OFF  # the old target is stale: nothing on until a target for the new epoch
        calls = []
        while not device.calls.empty():
            calls.append(device.calls.get())
        assert calls[:4] == ['connect', 'off', 'close', 'connect'], calls
    finally:
        link.stop()


class SlowDevice(ScriptedDevice):
    """Takes `answer_s` to apply (a busy instrument) and puts out whatever it is given, with no ramp of its own;
    records (start, end, drive) of every apply."""

    def __init__(self, answer_s):
        super().__init__()
        self.answer_s = answer_s
        self.applies = []

    def apply(self, drive):
        start = time.monotonic()
        time.sleep(self.answer_s)
        self.applies.append((start, time.monotonic(), drive))
        return drive


def test_a_slow_device_without_a_ramp_gets_a_ramp_that_never_stalls():
    """A device slower to answer than a control period (30 ms against 20) gets the drive as a ramp: each change at
    most the slew rates times the time since the previous apply was done, and a period's worth at most. It used
    to get a step of almost nothing per apply (the next target had come while it answered: no time since), so
    the ramp to 400 Vpp stalled (minutes); now it waits for a period and steps a period's worth."""
    from robot_driver.hv.safety_gate import GateLimits

    limits = GateLimits()
    device = SlowDevice(answer_s=0.03)
    link = DeviceLink(device, heartbeat_period_s=0.1, backoff_initial_s=0.05, backoff_max_s=0.05, slew=limits)
    link.start()
    try:
        epoch = next_event(link, 'connected').epoch
        deadline = time.monotonic() + 2.0
        while link.applied.ac_amplitude_vpp < ASKED.ac_amplitude_vpp and time.monotonic() < deadline:
            link.set_target(ASKED, epoch, time.monotonic() + 0.5)  # as driver_node does every control period
            time.sleep(limits.control_period_s)
    finally:
        link.stop()
    on = [(start, end, drive) for start, end, drive in device.applies if drive.enable]
    assert on[-1][2].ac_amplitude_vpp == ASKED.ac_amplitude_vpp, 'the ramp stalled'
    for (_, done, before), (start, _, after) in zip(on, on[1:]):
        allowed = min(start - done, limits.control_period_s)
        assert abs(after.ac_amplitude_vpp - before.ac_amplitude_vpp) <= limits.amplitude_slew_vpp_per_s * allowed
        assert abs(after.bias_v - before.bias_v) <= limits.bias_slew_v_per_s * allowed
    ramp_s = on[-1][0] - on[0][0]
    print(f'\n0 -> 400 Vpp through a device answering in 30 ms: {1000 * ramp_s:.0f} ms (160 ms at the slew limit)')
