"""The untethered board: its firmware logic, and the host client over real pyserial against board_emulator."""
import time

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from driver_support import emulators  # noqa: F401  (fixture)
from robot_driver.board import protocol as bp
from robot_driver.board.client import BoardClient
from robot_driver.board.firmware import HV_HOLD_BATTERY_V, Battery, BoardFirmware, FirmwareLimits
from robot_driver.board.output_log import OutputRecord, largest_rates, read_output_log, violations
from robot_driver.hv.device_link import DeviceLink
from robot_driver.hv.devices import DeviceError, DeviceHeld, WaveformUnsupported
from robot_driver.hv.safety_gate import Drive

DRIVE = Drive(480.0, 410.0, -60.0, 'square', True)


def frame(message, seq=1):
    return bp.Frame(seq, message)


def reply(firmware, message, now, seq=1):
    return bp.FrameDecoder().feed(firmware.handle(frame(message, seq), now))[0].message


def greeted_firmware(**kwargs):
    firmware = BoardFirmware(**kwargs)
    assert isinstance(reply(firmware, bp.Hello(), 0.0), bp.HelloReply)
    return firmware


def test_battery_drives_about_19_minutes_then_hv_collapses():
    """Fig. S16B: 40 mAh at ~397 mW holds ~500 V for about 19 min; below 3.3 V the output drops fast."""
    firmware = greeted_firmware(limits=FirmwareLimits(heartbeat_timeout_s=10.0))
    reply(firmware, bp.SetDrive(500.0, 410.0, 0.0, 0.0, 0, 1), 0.0)
    tick_through(firmware, 0.0, 0.3)  # the board's own ramp to 500 Vpp
    now, collapse = 0.3, None
    while now < 30 * 60:
        now += 1.0
        firmware.handle(frame(bp.Heartbeat()), now)
        firmware.tick(now)
        if collapse is None and firmware.hv_rail_v < 0.9 * 500.0:
            collapse = now
    status = reply(firmware, bp.GetStatus(), now)
    assert 18 * 60 <= collapse <= 20 * 60, collapse / 60
    assert status.faults & bp.FAULT_BATTERY_LOW and status.battery_v < HV_HOLD_BATTERY_V
    assert status.hv_rail_v < 50.0


def test_battery_time_scale_drains_faster():
    battery = Battery(40.0, time_scale=60.0)
    for _ in range(1900):  # 19 s at 60x: 19 min
        battery.draw(0.397, 0.01)
    assert battery.voltage == pytest.approx(HV_HOLD_BATTERY_V, abs=0.05)


def tick_through(firmware, start, end, period=0.002):
    """Tick every period from start to end [s]; the output after each tick, as the emulator's log has it."""
    records, now = [], start
    while now < end - 1e-12:
        now = min(end, now + period)
        firmware.tick(now)
        records.append(record_of(firmware, now))
    return records


def record_of(firmware, now):
    out = firmware.output
    return OutputRecord(now, bool(out.enable), out.ac_amplitude_vpp, out.frequency_hz, out.left_pad_v,
                        out.right_pad_v, firmware.hv_rail_v, firmware.battery.voltage)


def test_firmware_turns_hv_off_when_the_host_goes_quiet():
    firmware = greeted_firmware()
    assert reply(firmware, bp.SetDrive(400.0, 410.0, 10.0, -10.0, 0, 1), 0.0).result == bp.RESULT_OK
    tick_through(firmware, 0.0, 0.4)
    assert firmware.hv_rail_v == 400.0
    firmware.tick(0.6)  # heartbeat timeout 0.5 s
    status = reply(firmware, bp.GetStatus(), 0.61)
    assert status.enable == 0 and status.faults & bp.FAULT_HOST_TIMEOUT and firmware.hv_rail_v == 0.0
    # The session is over: the same host must say HELLO again before anything is applied.
    assert reply(firmware, bp.SetDrive(400.0, 410.0, 0.0, 0.0, 0, 1), 0.62).result == bp.RESULT_NOT_READY


def test_firmware_ramps_a_step_request_at_its_own_slew_limits():
    """A host asking 0 -> 400 Vpp and pads 0 -> +-50 V in one SET_DRIVE gets a ramp: 2500 Vpp/s, 1250 V/s per pad."""
    firmware = greeted_firmware(limits=FirmwareLimits(heartbeat_timeout_s=10.0))
    answer = reply(firmware, bp.SetDrive(400.0, 410.0, 50.0, -50.0, 0, 1), 0.0)
    assert (answer.result, answer.enable, answer.ac_amplitude_vpp) == (bp.RESULT_OK, 1, 0.0)  # on, from 0 V
    records = [record_of(firmware, 0.0)] + tick_through(firmware, 0.0, 0.3)
    assert violations(records) == []
    reached = next(r.time_s for r in records if r.ac_amplitude_vpp == 400.0)
    assert reached == pytest.approx(400.0 / 2500.0, abs=0.003)
    assert records[-1].left_pad_v == 50.0 and records[-1].right_pad_v == -50.0
    answer = reply(firmware, bp.Heartbeat(), 0.3)
    assert (answer.ac_amplitude_vpp, answer.left_pad_v, answer.right_pad_v) == (400.0, 50.0, -50.0)
    firmware.tick(5.0)  # a late tick (the board was busy) ramps one step's worth, no more
    reply(firmware, bp.SetDrive(0.0, 410.0, 0.0, 0.0, 0, 1), 5.0)
    firmware.tick(5.5)
    assert firmware.output.ac_amplitude_vpp == pytest.approx(400.0 - 2500.0 * 0.02)
    assert reply(firmware, bp.SetDrive(), 5.5).enable == 0  # off is immediate
    assert firmware.output == bp.SetDrive()


FIRMWARE_ACTIONS = st.one_of(
    st.tuples(st.just('drive'), st.floats(-10.0, 600.0), st.floats(50.0, 500.0), st.floats(-200.0, 200.0),
              st.floats(-200.0, 200.0), st.integers(0, 1), st.integers(0, 1)),
    st.tuples(st.just('heartbeat')), st.tuples(st.just('hello')), st.tuples(st.just('stranger')),
    st.tuples(st.just('wait'), st.floats(0.0, 0.7)))


@settings(max_examples=200, deadline=None)
@given(st.lists(FIRMWARE_ACTIONS, max_size=40))
def test_no_host_behaviour_steps_the_electrodes(actions):
    """Any sequence of requests at any times, a stranger's included: the applied output stays in its limits,
    never changes faster than the slew limits, and switches on from 0 V."""
    firmware = greeted_firmware()
    now, records = 0.0, [record_of(firmware, 0.0)]
    for action in actions:
        if action[0] == 'drive':
            _, vpp, frequency, left, right, waveform, enable = action
            firmware.handle(frame(bp.SetDrive(vpp, frequency, left, right, waveform, enable)), now)
        elif action[0] == 'heartbeat':
            firmware.handle(frame(bp.Heartbeat()), now)
        elif action[0] == 'hello':
            firmware.handle(frame(bp.Hello()), now)
        elif action[0] == 'stranger':
            for message in (bp.Hello(session=99), bp.SetDrive(500.0, 410.0, 125.0, -125.0, 0, 1, 99), bp.Heartbeat(99)):
                firmware.handle(frame(message), now)
                records.append(record_of(firmware, now))
        else:
            records += tick_through(firmware, now, now + action[1], period=0.01)
            now += action[1]
        records.append(record_of(firmware, now))
    records += tick_through(firmware, now, now + 0.3)
    assert violations(records) == []


def test_one_owner_a_second_session_changes_nothing():
    firmware = greeted_firmware()  # session 0 owns it
    reply(firmware, bp.SetDrive(300.0, 410.0, 0.0, 0.0, 0, 1), 0.0)
    tick_through(firmware, 0.0, 0.2)
    assert reply(firmware, bp.Hello(session=7), 0.2).result == bp.RESULT_NOT_OWNER
    assert reply(firmware, bp.SetDrive(session=7), 0.2).result == bp.RESULT_NOT_OWNER  # not even off
    assert reply(firmware, bp.SetDrive(500.0, 410.0, 0.0, 0.0, 0, 1, 7), 0.2).ac_amplitude_vpp == 300.0
    assert firmware.output.ac_amplitude_vpp == 300.0 and firmware.owner == 0
    tick_through(firmware, 0.2, 0.6)  # the stranger's frames are no heartbeat for the owner
    for at in (0.25, 0.3, 0.4, 0.5, 0.6):
        firmware.handle(frame(bp.Heartbeat(7)), at)
    firmware.tick(0.75)
    assert firmware.output.enable == 0 and firmware.owner is None  # the owner went quiet: off, session over
    assert isinstance(reply(firmware, bp.Hello(session=7), 0.8), bp.HelloReply)
    assert firmware.owner == 7


def test_output_reply_reports_the_battery_sag():
    battery = Battery(40.0)
    firmware = greeted_firmware(battery=battery, limits=FirmwareLimits(heartbeat_timeout_s=10.0))
    reply(firmware, bp.SetDrive(500.0, 410.0, 100.0, -100.0, 0, 1), 0.0)
    tick_through(firmware, 0.0, 0.3)
    assert reply(firmware, bp.Heartbeat(), 0.3).ac_amplitude_vpp == 500.0
    battery.used_c = 0.88 * battery.capacity_c  # 3.16 V: between 3.3 V (holds) and 3.1 V (nothing)
    answer = reply(firmware, bp.Heartbeat(), 0.31)
    share = (battery.voltage - 3.1) / 0.2
    assert answer.ac_amplitude_vpp == pytest.approx(500.0 * share, rel=1e-6) and 0.1 < share < 0.5
    assert answer.left_pad_v == pytest.approx(100.0 * share, rel=1e-6) and answer.frequency_hz == 410.0


@pytest.mark.parametrize('message, result', [
    (bp.SetDrive(501.0, 410.0, 0.0, 0.0, 0, 1), bp.RESULT_OUT_OF_RANGE),
    (bp.SetDrive(400.0, 50.0, 0.0, 0.0, 0, 1), bp.RESULT_OUT_OF_RANGE),
    (bp.SetDrive(400.0, 410.0, 200.0, 0.0, 0, 1), bp.RESULT_OUT_OF_RANGE),
    (bp.SetDrive(float('nan'), 410.0, 0.0, 0.0, 0, 1), bp.RESULT_OUT_OF_RANGE),
    (bp.SetDrive(400.0, 410.0, 0.0, 0.0, 1, 1), bp.RESULT_UNSUPPORTED),
])
def test_firmware_enforces_its_own_limits(message, result):
    firmware = greeted_firmware()
    reply(firmware, bp.SetDrive(300.0, 410.0, 0.0, 0.0, 0, 1), 0.0)
    assert reply(firmware, message, 0.1).result == result
    assert firmware.hv_rail_v == 0.0 and firmware.faults & bp.FAULT_REFUSED


def test_firmware_wants_a_handshake_first():
    firmware = BoardFirmware()
    assert reply(firmware, bp.SetDrive(300.0, 410.0, 0.0, 0.0, 0, 1), 0.0).result == bp.RESULT_NOT_READY
    assert reply(firmware, bp.Hello(protocol_version=9), 0.0).result == bp.RESULT_BAD_VERSION
    assert reply(firmware, bp.Heartbeat(), 0.0).result == bp.RESULT_NOT_READY


def drive_for(client, seconds, drive=DRIVE):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        client.apply(drive)
        time.sleep(0.02)


@pytest.mark.parametrize('transport', ['pty', 'tcp'])
def test_client_handshake_drive_status_and_adc_stream(emulators, transport):
    emulator = emulators('board_emulator', '--adc-voltage', '1.65', *(['--tcp', '0'] if transport == 'tcp' else []))
    client = BoardClient(emulator.url, reply_timeout_s=0.1, retries=2, adc_rate_hz=50, status_period_s=0.1)
    info = client.connect()
    assert 'FP-EMU-0001' in info.description and info.limits.max_vpp == 500.0
    assert info.limits.max_abs_bias_v == 250.0  # two pads of 125 V each
    drive_for(client, 0.5)
    readings = client.poll()
    assert readings.status['hv_rail_v'] == '480.0' and readings.status['board_enable'] == 'True'
    assert 3.3 < readings.battery_v <= 4.2
    assert len(readings.adc) >= 15 and all(channel == 0 for channel, _, _ in readings.adc)
    assert readings.adc[-1][2] == pytest.approx(1.65, abs=0.002)
    with pytest.raises(WaveformUnsupported, match='cannot make a sine'):
        client.apply(Drive(480.0, 410.0, 0.0, 'sine', True))  # the board makes square waves only
    client.off()
    client.close()


def test_client_retries_through_garbage_and_dropped_bytes(emulators):
    emulator = emulators('board_emulator', '--tcp', '0', '--garbage', '0.1', '--drop-bytes', '0.002', '--seed', '3')
    client = BoardClient(emulator.url, reply_timeout_s=0.05, retries=5, adc_rate_hz=0, status_period_s=0.1)
    client.connect()
    drive_for(client, 1.0, Drive(300.0, 410.0, 0.0, 'square', True))
    assert client.retries_used > 0 and client.decoder.bad_frames > 0
    client.close()


def test_stalled_board_counts_as_lost_then_answers_again(emulators):
    emulator = emulators('board_emulator', '--stall-after', '0.8', '--stall-for', '0.8')
    client = BoardClient(emulator.url, reply_timeout_s=0.05, retries=2, adc_rate_hz=0)
    client.connect()
    with pytest.raises(DeviceError, match='no answer'):
        drive_for(client, 2.0)
    time.sleep(0.6)
    client.connect()
    drive_for(client, 0.2)
    client.close()


def test_disconnect_switch_and_reconnect_through_the_link_path(emulators, tmp_path):
    link = tmp_path / 'board'
    emulator = emulators('board_emulator', '--link', link, '--disconnect-after', '0.5', '--disconnect-for', '0.5')
    assert str(link.resolve()) == emulator.url
    client = BoardClient(str(link), reply_timeout_s=0.05, retries=1, adc_rate_hz=0)
    client.connect()
    with pytest.raises(DeviceError):
        drive_for(client, 2.0)
    deadline = time.monotonic() + 3.0
    while True:
        try:
            client.connect()
            break
        except DeviceError:
            assert time.monotonic() < deadline, 'the board did not come back'
            time.sleep(0.1)
    drive_for(client, 0.2)
    client.close()


def test_battery_collapse_seen_by_the_host(emulators):
    emulator = emulators('board_emulator', '--time-scale', '600', '--tcp', '0')  # 19 min in ~1.9 s
    client = BoardClient(emulator.url, adc_rate_hz=0, status_period_s=0.1)
    client.connect()
    warnings, rails = [], []
    deadline = time.monotonic() + 4.0
    while time.monotonic() < deadline and not any('battery low' in w for w in warnings):
        client.apply(Drive(500.0, 410.0, 0.0, 'square', True))
        readings = client.poll()
        warnings += readings.warnings
        rails += [float(readings.status['hv_rail_v'])] if readings.status else []
        time.sleep(0.02)
    assert any('battery low' in w for w in warnings), warnings
    assert max(rails) == 500.0
    client.close()


def test_link_switches_off_at_the_target_expiry_even_if_nobody_steps(emulators, tmp_path):
    """The link thread heartbeats the board by itself; a node that stopped stepping must not keep HV on."""
    emulator = emulators('board_emulator', '--tcp', '0')
    link = DeviceLink(BoardClient(emulator.url, adc_rate_hz=0), heartbeat_period_s=0.1, backoff_initial_s=0.1,
                      backoff_max_s=0.1)
    link.start()
    event = link.events.get(timeout=3.0)
    assert event.kind == 'connected'
    started = time.monotonic()
    link.set_target(DRIVE, event.epoch, expires_at=started + 0.3)  # and never again, as a stuck node would
    while not link.applied.enable:
        assert time.monotonic() - started < 1.0, 'the drive never went on'
        time.sleep(0.005)
    while link.applied.enable:
        assert time.monotonic() - started < 1.0, 'the drive outlived its expiry by far'
        time.sleep(0.005)
    off_after = time.monotonic() - started
    link.stop()
    emulator.stop()
    print(f'\nlink expiry 300 ms: drive off after {1000 * off_after:.0f} ms')
    assert off_after >= 0.3
    assert 'HV off: faults none' in emulator.log_text()  # switched off by the host, not by the board's timeout


def test_a_board_stating_nonsense_limits_is_not_used(emulators):
    emulator = emulators('board_emulator', '--tcp', '0', '--max-vpp', 'nan')
    link = DeviceLink(BoardClient(emulator.url, adc_rate_hz=0), 0.1, 0.1, 0.1)
    link.start()
    event = link.events.get(timeout=3.0)
    link.stop()
    assert event.kind == 'connect_failed' and 'unusable limits: max_vpp=nan' in event.data, event
    assert not link.connected


def test_a_second_host_cannot_take_the_board(emulators):
    """On a pty the port is locked to the first opener; over TCP the board refuses the second session."""
    pty = emulators('board_emulator')
    first = BoardClient(pty.url, adc_rate_hz=0)
    first.connect()
    with pytest.raises(DeviceHeld, match='open in another process'):
        BoardClient(pty.url, adc_rate_hz=0).connect()
    first.close()

    tcp = emulators('board_emulator', '--tcp', '0')
    owner, stranger = BoardClient(tcp.url, adc_rate_hz=0), BoardClient(tcp.url, adc_rate_hz=0, retries=0)
    owner.connect()
    drive_for(owner, 0.3)
    with pytest.raises(DeviceHeld, match='another host session drives it'):
        stranger.connect()
    assert owner.apply(DRIVE) == DRIVE  # the owner still drives, ramp done, as the board reports it
    owner.close()
    stranger.close()


def test_a_hostile_host_under_every_fault_flag_cannot_step_the_electrodes(emulators, tmp_path):
    """A host that jumps between 0 and 480 Vpp / +-60 V bias in single SET_DRIVEs, through garbage, lost bytes, a
    stall and a disconnect: the board's log of what it applied stays within its slew limits."""
    log = tmp_path / 'output.csv'
    emulator = emulators('board_emulator', '--tcp', '0', '--garbage', '0.3', '--drop-bytes', '0.005', '--seed', '5',
                         '--stall-after', '1.0', '--stall-for', '0.6', '--disconnect-after', '2.2',
                         '--disconnect-for', '0.4', '--output-log', log)
    client = BoardClient(emulator.url, reply_timeout_s=0.03, retries=1, adc_rate_hz=20)
    targets = [DRIVE, Drive(0.0, 410.0, 60.0, 'square', True), Drive(), Drive(480.0, 410.0, 60.0, 'square', True)]
    deadline, step = time.monotonic() + 3.5, 0
    while time.monotonic() < deadline:
        try:
            client.connect()
            while time.monotonic() < deadline:
                client.apply(targets[step % len(targets)])
                step += 1
                time.sleep(0.03)
        except DeviceError:
            time.sleep(0.05)
    client.close()
    emulator.stop()
    records = read_output_log(log)
    amplitude_rate, pad_rate = largest_rates(records)
    print(f'\nhostile host, all fault flags: {len(records)} applied outputs, fastest {amplitude_rate:.0f} Vpp/s, '
          f'{pad_rate:.0f} V/s per pad (limits 2500, 1250)')
    assert violations(records) == [] and max(r.ac_amplitude_vpp for r in records) > 0.0
