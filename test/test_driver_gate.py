"""The safety gate: no command stream, however wrong, gets an output over a limit, a slew over its rate, or
an output that outlives the watchdog."""
import math

from hypothesis import given, settings
from hypothesis import strategies as st

from robot_driver.hv.safety_gate import OFF, WAVEFORMS, Drive, GateLimits, SafetyGate

LIMITS = GateLimits(max_vpp=500.0, max_abs_bias_v=250.0, min_frequency_hz=100.0, max_frequency_hz=450.0,
                    amplitude_slew_vpp_per_s=2500.0, bias_slew_v_per_s=2500.0, command_timeout_s=0.5,
                    control_period_s=0.02)
PERIOD = 0.02
NASTY = [math.nan, math.inf, -math.inf, 1e308, -1e308, 0.0, -0.0, 500.0, 500.0001, 250.0, -250.0, 1e-300, -1.0]
numbers = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.sampled_from(NASTY),
                    st.floats(-1000.0, 1000.0))
drives = st.builds(Drive, ac_amplitude_vpp=numbers, frequency_hz=numbers, bias_v=numbers,
                   waveform=st.sampled_from(['square', 'sine', '', 'SQUARE', 'triangle']), enable=st.booleans())
# A stream of events: a command after some delay, or just a delay; control steps run every PERIOD meanwhile.
events = st.lists(st.tuples(st.floats(0.0, 0.8), st.one_of(st.none(), drives)), max_size=60)
# Rapid alternation: full on / full reverse bias / off in quick succession.
alternating = st.lists(st.tuples(st.floats(0.0, 0.01), st.sampled_from([
    Drive(500.0, 410.0, 250.0, 'square', True), Drive(500.0, 410.0, -250.0, 'square', True),
    Drive(0.0, 410.0, 0.0, 'square', True), Drive(500.0, 410.0, 250.0, 'square', False)])), max_size=80)


def run(stream, limits=LIMITS, jitter=0.0):
    """Play the stream; return [(step time, output, time of the last accepted command)]."""
    gate = SafetyGate(limits)
    now, next_step, last_accepted = 0.0, 0.0, -math.inf
    trace = []
    for delay, drive in list(stream) + [(2.0 * limits.command_timeout_s + 0.1, None)]:
        until = now + delay
        while next_step <= until:
            trace.append((next_step, gate.step(next_step), last_accepted))
            next_step += PERIOD + jitter
        now = until
        if drive is not None and gate.command(drive, now):
            last_accepted = now
    return gate, trace


def assert_within_limits(drive, limits=LIMITS):
    if not drive.enable:
        assert drive == OFF
        return
    assert all(math.isfinite(v) for v in (drive.ac_amplitude_vpp, drive.frequency_hz, drive.bias_v))
    assert 0.0 <= drive.ac_amplitude_vpp <= limits.max_vpp
    assert abs(drive.bias_v) <= limits.max_abs_bias_v
    assert limits.min_frequency_hz <= drive.frequency_hz <= limits.max_frequency_hz
    assert drive.waveform in WAVEFORMS


def assert_slew_limited(trace, limits=LIMITS):
    previous_time, previous = None, OFF
    for time, drive, _ in trace:
        if drive.enable and previous_time is not None:
            dt = min(time - previous_time, limits.control_period_s)  # a late step ramps no further than one period
            before = previous if previous.enable else OFF  # switching on starts from 0 V
            assert abs(drive.ac_amplitude_vpp - before.ac_amplitude_vpp) <= limits.amplitude_slew_vpp_per_s * dt + 1e-9
            assert abs(drive.bias_v - before.bias_v) <= limits.bias_slew_v_per_s * dt + 1e-9
        previous_time, previous = time, drive


def assert_watchdog(trace, limits=LIMITS):
    for time, drive, last_accepted in trace:
        if drive.enable:
            assert time - last_accepted <= limits.command_timeout_s + 1e-12


@settings(max_examples=400, deadline=None)
@given(events)
def test_random_streams_stay_within_limits_slew_and_watchdog(stream):
    _, trace = run(stream)
    for _, drive, _ in trace:
        assert_within_limits(drive)
    assert_slew_limited(trace)
    assert_watchdog(trace)
    assert not trace[-1][1].enable  # the stream ends with a long silence


@settings(max_examples=200, deadline=None)
@given(alternating, st.floats(0.0, 0.03))
def test_rapid_alternation_is_slew_limited_even_with_late_steps(stream, jitter):
    _, trace = run(stream, jitter=jitter)
    assert_slew_limited(trace)
    for _, drive, _ in trace:
        assert_within_limits(drive)


@settings(max_examples=200, deadline=None)
@given(st.floats(0.0, 1.0), st.floats(0.01, 2.0), st.floats(0.005, 0.1))
def test_watchdog_cuts_within_timeout_plus_one_period(start, timeout, period):
    limits = GateLimits(command_timeout_s=timeout)
    gate = SafetyGate(limits)
    gate.command(Drive(300.0, 200.0, 0.0, 'square', True), start)
    step = start
    while gate.step(step).enable or step == start:
        assert gate.output_expiry == start + timeout or not gate.output.enable
        step += period
        assert step - start <= timeout + period + 1e-9
    assert step - start > timeout - 1e-9  # and not much before the timeout


def test_non_finite_values_are_refused_and_switch_off():
    gate = SafetyGate(LIMITS)
    gate.command(Drive(500.0, 410.0, 100.0, 'square', True), 0.0)
    for t in (0.02, 0.04, 0.3):
        assert gate.step(t).enable
    for bad in (Drive(math.nan, 410.0, 0.0, 'square', True), Drive(500.0, math.inf, 0.0, 'square', True),
                Drive(500.0, 410.0, -math.inf, 'square', True), Drive(-5.0, 410.0, 0.0, 'square', True),
                Drive(500.0, 0.0, 0.0, 'square', True), Drive(500.0, 410.0, 0.0, 'triangle', True)):
        assert not gate.command(bad, 0.31)
        assert gate.step(0.32) == OFF
    assert gate.counters['refused'] == 6


def test_values_beyond_limits_are_clamped_and_counted():
    gate = SafetyGate(LIMITS)
    assert gate.command(Drive(1e9, 10_000.0, -1e9, 'sine', True), 0.0)
    for t in [i * PERIOD for i in range(20)]:
        output = gate.step(t)
    assert (output.ac_amplitude_vpp, output.frequency_hz, output.bias_v) == (500.0, 450.0, -250.0)
    assert gate.counters['clamped'] == 1 and 'ac_amplitude_vpp' in gate.last_problem


def test_disable_with_garbage_fields_is_an_accepted_stop():
    gate = SafetyGate(LIMITS)
    gate.command(Drive(500.0, 410.0, 0.0, 'square', True), 0.0)
    gate.step(0.1)
    assert gate.command(Drive(math.nan, math.nan, math.nan, '?', False), 0.12)
    assert gate.step(0.12) == OFF and gate.counters['refused'] == 0


def test_fresh_command_required_after_forced_off():
    gate = SafetyGate(LIMITS)
    on = Drive(400.0, 410.0, 0.0, 'square', True)
    gate.command(on, 0.0)
    assert gate.step(0.1).enable
    gate.require_fresh_command('device reconnected')
    assert gate.step(0.12) == OFF and gate.step(0.14) == OFF  # the old command does not come back
    gate.command(on, 0.15)
    assert gate.step(0.16).enable


def test_tighten_adopts_stricter_device_limits_only():
    gate = SafetyGate(LIMITS)
    gate.tighten(GateLimits(max_vpp=300.0, max_abs_bias_v=2000.0, min_frequency_hz=1e-6, max_frequency_hz=400.0))
    assert (gate.limits.max_vpp, gate.limits.max_abs_bias_v) == (300.0, 250.0)
    assert (gate.limits.min_frequency_hz, gate.limits.max_frequency_hz) == (100.0, 400.0)


def test_unusable_limits_refused():
    for bad in (GateLimits(max_vpp=math.nan), GateLimits(command_timeout_s=0.0),
                GateLimits(min_frequency_hz=500.0, max_frequency_hz=100.0)):
        try:
            SafetyGate(bad)
        except ValueError:
            continue
        raise AssertionError(f'{bad} accepted')


def test_forbidden_waveform_is_refused_and_switches_off():
    gate = SafetyGate(LIMITS)
    gate.command(Drive(400.0, 410.0, 0.0, 'sine', True), 0.0)
    assert gate.step(0.02).enable
    gate.forbid_waveform('sine')
    assert gate.step(0.04) == OFF
    assert not gate.command(Drive(400.0, 410.0, 0.0, 'sine', True), 0.05)
    assert 'makes square only' in gate.last_problem and gate.step(0.06) == OFF
    assert gate.command(Drive(400.0, 410.0, 0.0, 'square', True), 0.07) and gate.step(0.08).enable


def test_one_driver_per_actuation_topic():
    """robot_driver.hv.ownership: refused when another driver is visible; silent until discovery is over, and
    yields if one shows up then; after that, keeps the robot against newcomers, unless its device says it is
    another driver's (a discovery slower than discovery_s: this one was the newcomer)."""
    from robot_driver.hv.ownership import CLAIMING, CONTESTED, INACTIVE, OWNER, YIELD, OwnershipClaim

    claim = OwnershipClaim(discovery_s=3.0, started_at=100.0)
    assert claim.verdict(100.5, 0) == INACTIVE
    assert not claim.activate(others=1) and claim.verdict(100.5, 1) == INACTIVE  # refused: stays inactive
    assert claim.activate(others=0)
    assert claim.verdict(101.0, 0) == CLAIMING and claim.discovering(102.9)
    assert claim.verdict(102.9, 1) == YIELD  # an older driver (or a twin) discovered late: stand by
    assert claim.verdict(103.0, 0) == OWNER and claim.verdict(200.0, 1) == CONTESTED  # a newcomer: keep the robot
    assert claim.verdict(200.0, 0, device_held=True) == OWNER  # alone on the topic: it retries the device
    assert claim.verdict(200.0, 1, device_held=True) == YIELD  # the device is the other's: it was the newcomer
    claim.deactivate()
    assert claim.verdict(200.0, 0) == INACTIVE
    assert claim.activate(others=0) and claim.verdict(200.0, 0) == OWNER  # long after the start: no silent wait
