"""The waveform generator: SCPI strings, the emulated instrument, and the client through its guard process and
real pyvisa-py (TCPIP SOCKET) against scpi_emulator."""
import os
import socket
import time

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from driver_support import Watcher, emulators, visa_of  # noqa: F401  (fixture)
from robot_driver.generator import scpi
from robot_driver.hv.devices import DeviceError, DeviceHeld, DeviceMismatch, DeviceRefused
from robot_driver.hv.safety_gate import Drive
from robot_driver.generator.client import GeneratorClient
from robot_driver.generator.emulator import ERROR_QUEUE_SIZE, Instrument, serve
from robot_driver.generator.resource import UDEV_RULE, open_problem, visa_resource


def test_identity_parsing_and_model_allow_list():
    identity = scpi.parse_identity('RIGOL TECHNOLOGIES,DG1062Z,DG1ZA123,00.01.14\n')
    assert identity.model == 'DG1062Z' and scpi.identity_problem(identity) == ''
    assert 'unknown instrument' in scpi.identity_problem(scpi.parse_identity('RIGOL TECHNOLOGIES,DG4162,X,1'))
    assert 'unknown instrument' in scpi.identity_problem(scpi.parse_identity('Keysight,33500B,X,1'))
    for bad in ('', 'RIGOL', 'a,b,c', 'a,b,,d'):
        with pytest.raises(ValueError):
            scpi.parse_identity(bad)


def test_error_replies():
    assert scpi.parse_error('0,"No error"\n') == (0, 'No error')
    assert scpi.parse_error('-113,"Undefined header"') == (-113, 'Undefined header')
    with pytest.raises(ValueError):
        scpi.parse_error('garbage')


def test_drive_maps_onto_two_channels_through_the_gain():
    commands = scpi.drive_commands(Drive(500.0, 160.0, -150.0, 'square', True), amplifier_gain=100.0)
    assert commands == [':SOUR1:APPL:SQU 160,5,0,0', ':SOUR2:APPL:DC DEF,DEF,-1.5', ':OUTP1 ON', ':OUTP2 ON']
    assert scpi.drive_commands(Drive(400.0, 200.0, 0.0, 'sine', True), 100.0)[0] == ':SOUR1:APPL:SIN 200,4,0,0'
    assert scpi.drive_commands(Drive(), 100.0) == [':OUTP1 OFF', ':OUTP2 OFF']
    with pytest.raises(ValueError, match='beyond the generator'):
        scpi.drive_commands(Drive(500.0, 160.0, 0.0, 'square', True), amplifier_gain=20.0)  # 25 Vpp
    assert scpi.device_limits(50.0).max_vpp == 1000.0


def test_instrument_keeps_state_and_queues_errors():
    instrument = Instrument()
    for command in (':OUTP1:IMP INF', ':SOURce1:APPLy:SQUare 410,4.5,0,0', ':OUTP1 ON', ':SOUR2:APPL:DC DEF,DEF,-2'):
        assert instrument.execute(command) is None
    assert instrument.execute(':SOUR1:APPL?') == '"SQU,4.100000E+02,4.500000E+00,0.000000E+00,0.000000E+00"'
    assert instrument.execute(':OUTP1?') == 'ON' and instrument.execute(':OUTP2?') == 'OFF'
    assert instrument.execute(':SOUR2:APPL?').startswith('"DC,') and '-2.000000E+00' in instrument.execute(
        ':SOUR2:APPL?')
    assert instrument.execute(':SYST:ERR?') == '0,"No error"'
    instrument.execute(':SOUR2:APPL:SQU 1000,15,0,0')  # 15 Vpp into 50 ohm: too much
    instrument.execute(':FOO:BAR 1')
    instrument.execute(':OUTP1 MAYBE')
    assert [instrument.execute(':SYST:ERR?') for _ in range(4)] == [
        '-222,"Data out of range"', '-113,"Undefined header"', '-224,"Illegal parameter value"', '0,"No error"']
    for _ in range(ERROR_QUEUE_SIZE + 5):
        instrument.execute('NONSENSE')
    replies = [instrument.execute(':SYST:ERR?') for _ in range(ERROR_QUEUE_SIZE + 1)]
    assert replies[ERROR_QUEUE_SIZE - 1] == '-350,"Queue overflow"' and replies[-1] == '0,"No error"'


def query(url, command):
    """Ask the instrument over a connection of the test's own (plain socket: pyserial's close sleeps 0.3 s)."""
    host, port = url.removeprefix('socket://').split(':')
    with socket.create_connection((host, int(port)), timeout=1.0) as connection:
        # *OPC? after a setting: its answer means the setting has been executed.
        connection.sendall((command + ('\n' if '?' in command else '\n*OPC?\n')).encode())
        return connection.makefile().readline().strip()


def test_client_drives_the_emulated_generator(emulators):
    emulator = emulators('scpi_emulator', '--port', '0')
    client = GeneratorClient(emulator.url, amplifier_gain=100.0)
    info = client.connect()
    assert 'DG1062Z' in info.description
    assert query(emulator.url, ':OUTP1:IMP?') == '9.900000E+37' == query(emulator.url, ':OUTP2:IMP?')
    client.apply(Drive(450.0, 410.0, 120.0, 'square', True))
    assert query(emulator.url, ':SOUR1:APPL?') == '"SQU,4.100000E+02,4.500000E+00,0.000000E+00,0.000000E+00"'
    assert '1.200000E+00' in query(emulator.url, ':SOUR2:APPL?')
    assert query(emulator.url, ':OUTP1?') == 'ON' and query(emulator.url, ':OUTP2?') == 'ON'
    client.off()
    assert query(emulator.url, ':OUTP1?') == 'OFF' and query(emulator.url, ':OUTP2?') == 'OFF'
    query(emulator.url, ':OUTP1 ON')  # the front panel, behind the client's back
    client.off()
    assert query(emulator.url, ':OUTP1?') == 'OFF'
    client.close()


def test_client_refuses_unknown_models(emulators):
    emulator = emulators('scpi_emulator', '--port', '0', '--model', 'DG4162')
    with pytest.raises(DeviceError, match='unknown instrument'):
        GeneratorClient(emulator.url).connect()


def test_generator_errors_switch_outputs_off(emulators):
    emulator = emulators('scpi_emulator', '--port', '0')
    client = GeneratorClient(emulator.url, amplifier_gain=100.0)
    client.connect()
    client.apply(Drive(400.0, 410.0, 0.0, 'square', True))
    query(emulator.url, ':OUTP1:IMP 50')  # someone at the front panel: 50 ohm halves the range
    with pytest.raises(DeviceRefused, match='-222'):
        client.apply(Drive(1900.0, 410.0, 0.0, 'square', True))  # 19 Vpp: fine into high-Z, not into 50 ohm
    assert query(emulator.url, ':OUTP1?') == 'OFF' and query(emulator.url, ':OUTP2?') == 'OFF'
    with pytest.raises(DeviceRefused, match='beyond the generator'):
        client.apply(Drive(2500.0, 410.0, 0.0, 'square', True))  # never sent: 25 Vpp
    client.close()


def test_killed_generator_is_a_device_error(emulators):
    emulator = emulators('scpi_emulator', '--port', '0')
    client = GeneratorClient(emulator.url, reply_timeout_s=0.2)
    client.connect()
    emulator.kill()
    with pytest.raises(DeviceError):
        for _ in range(3):
            client.apply(Drive(400.0, 410.0, 0.0, 'square', True))
    with pytest.raises(DeviceError, match='connection refused: nothing listens there'):
        client.connect()


class OutputWatchingInstrument(Instrument):
    """The emulated instrument, noting what each channel makes whenever its output is switched on."""

    def __init__(self):
        super().__init__()
        self.switched_on = []

    def _execute(self, header, argument):
        was_on = {number: channel.output for number, channel in self.channels.items()}
        reply = super()._execute(header, argument)
        for number, channel in self.channels.items():
            if channel.output and not was_on[number]:
                swing = 0.0 if channel.function == 'DC' else channel.amplitude_vpp  # DC ignores the amplitude
                self.switched_on.append((number, channel.function, swing, channel.offset_v))
        return reply


@pytest.fixture
def watched_instrument():
    """An OutputWatchingInstrument served on a loopback port in this process: (instrument, url)."""
    import threading

    instrument = OutputWatchingInstrument()
    server = serve(instrument, 0)
    thread = threading.Thread(target=server.serve_forever, kwargs={'poll_interval': 0.05}, daemon=True)
    thread.start()
    yield instrument, f'socket://127.0.0.1:{server.server_address[1]}'
    server.shutdown()
    server.server_close()


def test_an_output_goes_on_only_with_a_setting_the_generator_took(watched_instrument):
    """A refused :APPL must not leave the output switched on with whatever setting the channel held before
    (after *RST: a 5 Vpp, 1 kHz sine, which is 500 Vpp through a gain of 100)."""
    instrument, url = watched_instrument
    client = GeneratorClient(url, amplifier_gain=100.0)
    client.connect()
    query(url, ':OUTP1:IMP 50')  # someone at the front panel: 50 ohm halves the range
    with pytest.raises(DeviceRefused, match='-222'):
        client.apply(Drive(1900.0, 410.0, 0.0, 'square', True))  # 19 Vpp: fine into high-Z, not into 50 ohm
    assert instrument.switched_on == []
    with pytest.raises(DeviceMismatch, match='CH1 not high impedance'):  # the front panel's change is caught
        client.apply(Drive(400.0, 410.0, 50.0, 'square', True))
    assert instrument.switched_on == []
    client.connect()  # what the link does after a mismatch: set up again, high impedance
    client.apply(Drive(400.0, 410.0, 50.0, 'square', True))
    assert sorted(instrument.switched_on) == [(1, 'SQU', 4.0, 0.0), (2, 'DC', 0.0, 0.5)]
    client.close()


# --- VISA resource strings and what a failure to open one says ---

@pytest.mark.parametrize('port, resource', [
    ('USB0::0x1AB1::0x0642::DG1ZA2050XXXX::INSTR', 'USB0::0x1AB1::0x0642::DG1ZA2050XXXX::INSTR'),
    ('TCPIP0::192.0.2.10::INSTR', 'TCPIP0::192.0.2.10::INSTR'),
    ('TCPIP0::192.0.2.10::5555::SOCKET', 'TCPIP0::192.0.2.10::5555::SOCKET'),
    ('socket://192.0.2.10:5555', 'TCPIP0::192.0.2.10::5555::SOCKET'),
    ('/dev/ttyUSB0', 'ASRL/dev/ttyUSB0::INSTR'),
    ('ASRL/dev/ttyUSB0::INSTR', 'ASRL/dev/ttyUSB0::INSTR'),
])
def test_port_forms_become_visa_resource_strings(port, resource):
    assert visa_resource(port) == resource


@pytest.mark.parametrize('port', ['', 'loop://', 'socket://host', 'socket://:5555', 'generator', 'rfc2217://x:1',
                                  'FOO0::1::INSTR'])
def test_unusable_ports_are_refused_naming_the_forms_that_work(port):
    with pytest.raises(ValueError, match='USB0::0x1AB1::0x0642::<serial>::INSTR'):
        visa_resource(port)


USB = 'USB0::0x1AB1::0x0642::DG1ZA2050XXXX::INSTR'


@pytest.mark.parametrize('resource, error, words', [
    (USB, ValueError('[Errno 13] Access denied (insufficient permissions)'), UDEV_RULE),
    (USB, PermissionError(13, 'Permission denied'), 'udevadm control --reload'),
    (USB, ValueError('No device found.'), 'lsusb'),
    (USB, ValueError('PyUSB does not seem to be properly installed.'), 'no USB backend'),
    (USB, ModuleNotFoundError("No module named 'pyvisa_py'", name='pyvisa_py'), 'no VISA backend'),
    ('TCPIP0::192.0.2.10::5555::SOCKET', ConnectionRefusedError(111, 'Connection refused'), 'port 5555'),
    ('TCPIP0::nohost::INSTR', socket.gaierror(-2, 'Name or service not known'), 'unknown host'),
    ('TCPIP0::192.0.2.10::INSTR', TimeoutError('timed out'), 'no answer in time'),
    ('ASRL/dev/ttyNOPE::INSTR', OSError(2, 'could not open port /dev/ttyNOPE'), 'cannot open the serial port'),
])
def test_open_problems_say_what_to_do(resource, error, words):
    text = open_problem(resource, error)
    assert text.startswith(resource) and words in text, text


def test_a_usb_instrument_that_is_not_there_is_named_through_real_pyvisa_py():
    client = GeneratorClient('USB0::0x1AB1::0x0642::DG1ZA0000NOPE::INSTR')
    with pytest.raises(DeviceError, match='no such USB instrument: is it plugged in'):
        client.connect()
    client.close()


# --- read-back ---

def test_readback_parsing_comparison_and_reported_drive():
    replies = ['ON', '"SQU,1.600000E+02,3.000000E+00,0.000000E+00,0.000000E+00"', '9.900000E+37',
               'ON', '"DC,DEF,DEF,1.000001E+00,DEF"', '9.900000E+37']
    readings = scpi.parse_readback(replies)
    drive = Drive(300.0, 160.0, 100.0, 'square', True)
    assert scpi.readback_problems(drive, 100.0, readings) == []
    assert scpi.reported_drive(readings, 100.0) == Drive(300.0, 160.0, pytest.approx(100.0001), 'square', True)
    assert scpi.readback_problems(Drive(), 100.0, readings) == ['CH1 output ON, applied output OFF',
                                                                 'CH2 output ON, applied output OFF']
    replies[0], replies[5] = 'OFF', '5.000000E+01'
    assert scpi.readback_problems(drive, 100.0, scpi.parse_readback(replies)) == [
        'CH1 output OFF, applied output ON', 'CH2 not high impedance, applied high impedance']
    assert scpi.reported_drive(scpi.parse_readback(replies), 100.0) == Drive()
    assert scpi.readback_problems(Drive(310.0, 160.0, 100.0, 'sine', True), 100.0, readings, fields=scpi.SETTINGS) \
        == ['CH1 function SQU, applied function SIN', 'CH1 3 Vpp, applied 3.1 Vpp']
    for bad in (['ON'] * 6, ['MAYBE', *replies[1:]], [*replies[:2], 'lots', *replies[3:]], replies[:5]):
        with pytest.raises(ValueError):
            scpi.parse_readback(bad)


def test_client_through_a_visa_resource_string_watched_by_a_second_client(emulators):
    emulator = emulators('scpi_emulator', '--port', '0')
    client = GeneratorClient(visa_of(emulator), amplifier_gain=100.0)
    watcher = Watcher(visa_of(emulator))
    assert 'through TCPIP0::127.0.0.1::' in client.connect().description
    reported = client.apply(Drive(450.0, 160.0, -120.0, 'sine', True))
    assert reported == Drive(450.0, 160.0, -120.0, 'sine', True)
    assert watcher.outputs() == ('ON', 'ON')
    assert watcher.session.query(':SOUR1:APPL?') == '"SIN,1.600000E+02,4.500000E+00,0.000000E+00,0.000000E+00"'
    assert client.poll().status['generator_outputs'] == 'CH1 ON SIN 160 Hz 4.5 Vpp; CH2 ON DC -1.2 V'
    assert client.apply(Drive()) == Drive() and watcher.outputs() == ('OFF', 'OFF')
    client.close()
    watcher.close()


def test_outside_changes_are_mismatches_and_outputs_found_on_are_switched_off(emulators):
    """Issue 15 finding 3: another client (or the front panel) switching an output on while the driver is idle,
    or just before the driver switches it on itself, changing a setting while it drives, or resetting the
    instrument, is seen at the next read-back."""
    emulator = emulators('scpi_emulator', '--port', '0')
    client = GeneratorClient(emulator.url, amplifier_gain=100.0)
    watcher = Watcher(visa_of(emulator))
    client.connect()
    assert client.apply(Drive()) == Drive()
    watcher.send(':SOUR1:APPL:SQU 160,5,0,0')
    watcher.send(':OUTP1 ON')
    with pytest.raises(DeviceMismatch, match='CH1 output ON, applied output OFF'):
        client.apply(Drive())
    client.close()  # as the link does after a mismatch (its guard switches the outputs off) ...
    assert watcher.outputs() == ('OFF', 'OFF')
    watcher.send(':OUTP2 ON')  # ... and someone switches one on again before the reconnect
    client.connect()
    assert watcher.outputs() == ('OFF', 'OFF')
    assert any('outputs were on when the driver connected' in w for w in client.poll().warnings)
    drive = Drive(300.0, 160.0, 100.0, 'square', True)
    client.apply(drive)
    watcher.send(':SOUR1:APPL:SQU 160,4,0,0')  # 400 Vpp where the gate applies 300
    with pytest.raises(DeviceMismatch, match='CH1 4 Vpp, applied 3 Vpp'):
        client.apply(drive)
    client.connect()
    watcher.send(':OUTP1 ON')  # between the driver's read-back and its own switch-on (chaos seed 5): not absorbed
    with pytest.raises(DeviceMismatch, match='switched on behind the driver\'s back: CH1 output ON'):
        client.apply(drive)
    assert watcher.outputs() == ('OFF', 'OFF')
    client.connect()
    client.apply(drive)
    watcher.send('*RST')
    with pytest.raises(DeviceMismatch, match='output OFF, applied output ON'):
        client.apply(drive)
    client.close()
    watcher.close()


def test_a_generator_that_clamps_instead_of_refusing_never_switches_on(emulators):
    """Some DG1000Z firmware clamps an out-of-range value without an error, so the error queue alone would let
    the output go on: the read-back before switching on catches it (19 Vpp asked after someone set the load to
    50 ohm, where 10 Vpp is the most)."""
    emulator = emulators('scpi_emulator', '--port', '0', '--clamp')
    client = GeneratorClient(emulator.url, amplifier_gain=100.0)
    watcher = Watcher(visa_of(emulator))
    client.connect()
    watcher.send(':OUTP1:IMP 50')
    with pytest.raises(DeviceMismatch, match='CH1 not high impedance'):
        client.apply(Drive(1900.0, 410.0, 0.0, 'square', True))
    assert watcher.outputs() == ('OFF', 'OFF')
    assert watcher.session.query(':SOUR1:APPL?').startswith('"SQU,4.100000E+02,1.000000E+01')  # clamped ...
    assert watcher.session.query(':SYST:ERR?') == '0,"No error"'  # ... silently
    client.close()
    watcher.close()


def test_a_second_driver_is_refused_and_the_first_keeps_driving(emulators):
    """Issue 15 finding 3: a second driver connecting to the same instrument (here by another resource string)
    must not take it over: it is refused with the owner named, and the first one's output is untouched."""
    from robot_driver.hv.device_link import DeviceLink

    emulator = emulators('scpi_emulator', '--port', '0')
    link = DeviceLink(GeneratorClient(emulator.url, amplifier_gain=100.0), heartbeat_period_s=0.05,
                      backoff_initial_s=0.1, backoff_max_s=0.1)
    link.start()
    watcher = Watcher(visa_of(emulator))
    try:
        event = link.events.get(timeout=10.0)
        assert event.kind == 'connected', event
        drive = Drive(400.0, 160.0, 50.0, 'square', True)
        link.set_target(drive, event.epoch)
        deadline = time.monotonic() + 3.0
        while link.applied != drive:
            assert time.monotonic() < deadline, link.applied
            time.sleep(0.01)
        second = GeneratorClient(visa_of(emulator), amplifier_gain=100.0)
        with pytest.raises(DeviceHeld, match=r'already driven from this machine by pid \d+'):
            second.connect()
        second.close()
        time.sleep(0.2)
        assert watcher.outputs() == ('ON', 'ON') and link.applied == drive and link.connected
        assert watcher.session.query(':SOUR1:APPL?').startswith('"SQU,1.600000E+02,4.000000E+00')
    finally:
        link.stop()
        watcher.close()
    assert watcher_outputs_after(emulator) == ('OFF', 'OFF')


def watcher_outputs_after(emulator):
    watcher = Watcher(visa_of(emulator))
    try:
        return watcher.outputs()
    finally:
        watcher.close()


DRIVING_PROCESS = '''
import sys, time
from robot_driver.generator.client import GeneratorClient
from robot_driver.hv.safety_gate import Drive

client = GeneratorClient(sys.argv[1], amplifier_gain=100.0, guard_timeout_s=0.3)
client.connect()
drive = Drive(400.0, 160.0, -100.0, 'square', True)
client.apply(drive)
print('driving', flush=True)
while True:  # the heartbeat a DeviceLink keeps
    client.apply(drive)
    time.sleep(0.05)
'''


@pytest.mark.parametrize('how', ['SIGKILL', 'SIGSTOP'])
def test_the_guard_switches_off_when_the_driving_process_dies_or_freezes(emulators, tmp_path, how):
    """On today's main the outputs stay on for good after a SIGKILL. With the guard: at once after SIGKILL (its
    pipe closes), after guard_timeout (0.3 s) after SIGSTOP. Timed for the record (bench/generator_kill.py)."""
    import signal
    import subprocess
    import sys

    emulator = emulators('scpi_emulator', '--port', '0')
    script = tmp_path / 'driving.py'
    script.write_text(DRIVING_PROCESS)
    process = subprocess.Popen([sys.executable, str(script), emulator.url], stdout=subprocess.PIPE, text=True,
                               start_new_session=True)
    watcher = Watcher(visa_of(emulator))
    try:
        assert process.stdout.readline().strip() == 'driving'
        assert watcher.outputs() == ('ON', 'ON')
        os.killpg(process.pid, getattr(signal, how))  # the process group: the guard has a session of its own
        killed = time.monotonic()
        while watcher.outputs() != ('OFF', 'OFF'):
            assert time.monotonic() - killed < 3.0, 'the outputs stayed on'
            time.sleep(0.002)
        off_after = time.monotonic() - killed
    finally:
        os.killpg(process.pid, signal.SIGKILL)
        process.wait()
        process.stdout.close()
        watcher.close()
    print(f'\n{how} of the driving process -> both outputs off: {1000 * off_after:.0f} ms')
    assert off_after < 1.0


@settings(max_examples=200, deadline=None)
@given(replies=st.lists(st.one_of(st.text(max_size=40), st.sampled_from(
    ['ON', 'OFF', '1', '9.900000E+37', '"SQU,1.6E+02,3,0,0"', '"DC,DEF,DEF,1,DEF"', '"SIN,nan,inf,-0,0"'])),
    min_size=0, max_size=8))
def test_any_readback_reply_parses_or_is_a_value_error(replies):
    """Garbage from the instrument is a ValueError (DeviceError in the client), never another exception."""
    try:
        readings = scpi.parse_readback(replies)
    except ValueError:
        return
    scpi.readback_problems(Drive(300.0, 160.0, 100.0, 'square', True), 100.0, readings)
    scpi.describe_readings(readings)
    scpi.reported_drive(readings, 100.0)


@settings(max_examples=150, deadline=None)
@given(port=st.text(max_size=60))
def test_any_port_text_is_a_resource_string_or_a_value_error(port):
    try:
        assert '::' in visa_resource(port)
    except ValueError as error:
        assert 'port' in str(error)


def test_a_generator_on_a_serial_line_works_through_pyvisa_py(tmp_path):
    """Serial ports keep working: /dev/pts/N becomes ASRL/dev/pts/N::INSTR, which pyvisa-py opens with pyserial.
    The emulated instrument answers on the other end of a pty, line by line as on its TCP port."""
    import select
    import threading
    import tty

    controller_fd, device_fd = os.openpty()
    tty.setraw(device_fd)
    tty.setraw(controller_fd)
    instrument = Instrument()
    stop = threading.Event()

    def answer():
        pending = b''
        while not stop.is_set():
            if not select.select([controller_fd], [], [], 0.05)[0]:
                continue
            try:
                pending += os.read(controller_fd, 4096)
            except OSError:
                return
            while b'\n' in pending:
                line, pending = pending.split(b'\n', 1)
                reply = instrument.execute(line.decode('ascii', 'replace'))
                if reply is not None:
                    os.write(controller_fd, (reply + '\n').encode())

    thread = threading.Thread(target=answer, daemon=True)
    thread.start()
    client = GeneratorClient(os.ttyname(device_fd), amplifier_gain=100.0)
    try:
        assert 'through ASRL/dev/pts/' in client.connect().description
        assert client.apply(Drive(300.0, 160.0, 100.0, 'square', True)).enable
        assert instrument.channels[1].output and instrument.channels[2].output
        assert client.apply(Drive()) == Drive() and not instrument.channels[1].output
    finally:
        client.close()
        stop.set()
        thread.join(2.0)
        os.close(device_fd)
        os.close(controller_fd)
