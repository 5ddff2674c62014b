"""The generator guard: the process that holds the waveform generator's VISA connection for driver_node and
switches the outputs off as soon as the driver is gone, however it went.

A generator has no watchdog of its own: it keeps its last output when its controller dies. So driver_node
(robot_driver.generator.client.GeneratorClient) never holds the instrument itself: it starts this process with
a pipe on its stdin and its stdout and asks it for everything, one JSON request per line, one JSON answer per
line. When the driver dies for any reason (SIGKILL, a crash, the out-of-memory killer) the kernel closes the
pipe, the guard reads end-of-file at once and sends the off lines, waits for *OPC? and lets go of the instrument.
A driver that is alive but stopped asking (frozen, SIGSTOP) is treated the same after `heartbeat_timeout_s`.
The guard runs in a session of its own, so a signal to the driver's process group does not take it along.

While it holds an instrument, the guard holds an exclusive lock named after the instrument's serial number
(from *IDN?), so a second driver on this machine cannot take the instrument over, whatever resource string
it names it by; the kernel drops the lock when the guard exits. A VXI-11 instrument is also locked at the
instrument (device_lock), which keeps other VISA clients out.

Requests: {"op": "open", "resource", "timeout_ms", "owner"} -> the *IDN? reply; {"op": "arm", "off": [lines],
"heartbeat_timeout_s"} -> the guard's duty starts; {"op": "io", "lines": [...]} -> the replies to the queries
among them (each line goes to the instrument as a message of its own); {"op": "close"} -> outputs off (if
armed), instrument closed. Answers: {"ok": value} or {"error": text}.
"""
import fcntl
import json
import os
import select
import signal
import socket
import sys
import time
import warnings

from robot_driver.generator.resource import open_problem

LOCK_DIR_ENV = 'FOOTPAD_INSTRUMENT_LOCK_DIR'
DEFAULT_LOCK_DIR = '/tmp/footpad_robot_instruments'


class GuardRefusal(RuntimeError):
    """The guard will not do what it was asked (the instrument is someone else's, or not one it can name)."""


class InstrumentHeld(GuardRefusal):
    """The instrument is someone else's: another driver on this machine holds its lock, or another VISA client
    its VXI-11 lock."""


def is_query(line: str) -> bool:
    return line.strip().split(' ', 1)[0].endswith('?')


class InstrumentLock:
    """An exclusive lock on one instrument for this machine: a locked file named after its serial number."""

    def __init__(self, serial: str, owner: str):
        directory = os.environ.get(LOCK_DIR_ENV, DEFAULT_LOCK_DIR)
        os.makedirs(directory, exist_ok=True)
        try:
            os.chmod(directory, 0o1777)  # every user's drivers share it, like /tmp
        except OSError:
            pass
        safe = ''.join(c if c.isalnum() or c in '-_.' else '_' for c in serial)
        self.path = os.path.join(directory, f'generator-{safe}.lock')
        try:
            self.fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o666)
        except PermissionError:
            self.fd = os.open(self.path, os.O_RDONLY)  # another user's file: locking it still works
        try:
            fcntl.flock(self.fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = os.pread(self.fd, 1000, 0).decode('utf-8', 'replace').strip() or 'another process'
            os.close(self.fd)
            raise InstrumentHeld(f'instrument {serial} is already driven from this machine by {holder}; stop that '
                               f'driver first (lock {self.path})') from None
        try:
            os.ftruncate(self.fd, 0)
            os.pwrite(self.fd, f'{owner} (guard pid {os.getpid()}, since {time.strftime("%H:%M:%S")})'.encode(), 0)
        except OSError:
            pass

    def release(self) -> None:
        os.close(self.fd)  # closing drops the flock


class Guard:
    def __init__(self, log=None):
        self.log = log or _log
        self.manager = None
        self.session = None
        self.resource = ''
        self.lock = None
        self.off_lines = []
        self.heartbeat_timeout_s = None  # None: not armed
        self.last_request = time.monotonic()
        self.tripped = ''  # why the guard switched off by itself; told at the next request

    def handle(self, request: dict) -> dict:
        self.last_request = time.monotonic()
        op = request.get('op')
        try:
            if op == 'open':
                return {'ok': self.open(request['resource'], int(request['timeout_ms']), request.get('owner', '?'))}
            if op == 'close':
                self.close_session()
                return {'ok': None}
            if self.tripped:
                return {'error': self.tripped}
            if self.session is None:
                return {'error': 'the guard holds no instrument'}
            if op == 'arm':
                self.off_lines = [str(line) for line in request['off']]
                self.heartbeat_timeout_s = float(request['heartbeat_timeout_s'])
                return {'ok': None}
            if op == 'io':
                return {'ok': self.io([str(line) for line in request['lines']])}
            return {'error': f'unknown request {op!r}'}
        except GuardRefusal as error:
            return {'error': f'{self.resource}: {error}', 'held': isinstance(error, InstrumentHeld)}
        except Exception as error:  # the instrument failed mid-request: the driver decides (it closes, reconnects)
            return {'error': open_problem(self.resource, error)}

    def open(self, resource: str, timeout_ms: int, owner: str) -> str:
        self.close_session()
        self.tripped = ''
        self.resource = resource
        if self.manager is None:
            with warnings.catch_warnings():
                warnings.simplefilter('ignore')
                import pyvisa
                self.manager = pyvisa.ResourceManager('@py')
        self.session = self.manager.open_resource(resource, read_termination='\n', write_termination='\n',
                                                  timeout=timeout_ms, open_timeout=max(timeout_ms, 1000))
        try:
            self._disable_nagle()
            identity = self.session.query('*IDN?').strip()
            fields = [field.strip() for field in identity.split(',')]
            if len(fields) != 4 or not fields[2]:
                raise GuardRefusal(f'*IDN? reply {identity!r} names no serial number')
            self.lock = InstrumentLock(f'{fields[1]}-{fields[2]}', owner)
            self._lock_at_the_instrument(timeout_ms)
        except Exception:
            self.close_session()
            raise
        self.log(f'holding {identity} through {resource} for {owner}')
        return identity

    def _disable_nagle(self) -> None:
        """TCP_NODELAY on a raw socket, as NI-VISA sets it: pyvisa-py 0.8 leaves Nagle on and refuses the
        VI_ATTR_TCPIP_NODELAY attribute (UnknownAttribute), so each small write after the
        first waits for a delayed ACK (~40 ms) and back-to-back lines reach the instrument in one TCP segment,
        which the DG1000Z is reported to choke on."""
        if type(self.session).__name__ != 'TCPIPSocket':
            return
        try:
            connection = self.manager.visalib.sessions[self.session.session].interface
            connection.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        except (AttributeError, KeyError, OSError) as error:
            self.log(f'could not switch Nagle off ({error!r}): each command may wait ~40 ms for a delayed ACK')

    def _lock_at_the_instrument(self, timeout_ms: int) -> None:
        """VXI-11 has a device lock that keeps every other client out; raw sockets and USB-TMC have none."""
        if type(self.session).__name__ != 'TCPIPInstrument':  # raw sockets are TCPIPSocket
            return
        from pyvisa import constants, errors
        try:
            self.session.lock_excl(timeout_ms)
        except errors.VisaIOError as error:
            if error.error_code == constants.StatusCode.error_resource_locked:
                raise InstrumentHeld('another VISA client holds the instrument\'s VXI-11 lock') from None
            self.log(f'no VXI-11 device lock ({error}); relying on the lock on this machine')

    def io(self, lines):
        replies = []
        for line in lines:
            if is_query(line):
                replies.append(self.session.query(line).strip())
            else:
                self.session.write(line)
        return replies

    def switch_off(self, why: str) -> None:
        if self.session is None or self.heartbeat_timeout_s is None:
            return
        started = time.monotonic()
        try:
            for line in self.off_lines:
                self.session.write(line)
            self.session.query('*OPC?')  # answered once the lines before it ran: the outputs are off
            self.log(f'{why}: outputs off ({1000 * (time.monotonic() - started):.0f} ms)')
        except Exception as error:
            self.log(f'{why}: could not switch the outputs off: {open_problem(self.resource, error)}')

    def close_session(self, why: str = 'driver closed the instrument') -> None:
        self.switch_off(why)
        self.heartbeat_timeout_s = None
        if self.session is not None:
            try:
                self.session.close()
            except Exception:
                pass
            self.session = None
        if self.lock is not None:
            self.lock.release()
            self.lock = None

    def seconds_to_trip(self):
        if self.session is None or self.heartbeat_timeout_s is None:
            return None
        return max(0.0, self.last_request + self.heartbeat_timeout_s - time.monotonic())

    def trip(self) -> None:
        quiet = time.monotonic() - self.last_request
        self.tripped = (f'the guard switched the outputs off and let go of the instrument: no request from the '
                        f'driver for {quiet:.2f} s (guard_timeout {self.heartbeat_timeout_s:.2f} s)')
        self.close_session(f'no request from the driver for {quiet:.2f} s')


def _log(text: str) -> None:
    try:
        print(f'generator_guard[{os.getpid()}]: {text}', file=sys.stderr, flush=True)
    except (OSError, ValueError):  # nobody reads our stderr any more: the outputs matter, the log does not
        pass


def serve(guard: Guard, requests_fd: int, answers_fd: int) -> None:
    """Answer requests until the driver's end of the pipe closes (or a signal ends the guard)."""
    pending = b''
    while True:
        ready, _, _ = select.select([requests_fd], [], [], guard.seconds_to_trip())
        if not ready:
            guard.trip()
            continue
        data = os.read(requests_fd, 65536)
        if not data:
            guard.close_session('the driver is gone (its pipe closed)')
            return
        pending += data
        while b'\n' in pending:
            line, pending = pending.split(b'\n', 1)
            try:
                answer = guard.handle(json.loads(line))
            except ValueError as error:
                answer = {'error': f'malformed request: {error}'}
            try:
                os.write(answers_fd, (json.dumps(answer) + '\n').encode())
            except OSError:  # the driver is gone mid-answer
                guard.close_session('the driver is gone (its pipe closed)')
                return


def main() -> int:
    guard = Guard()

    def stop(signum, _frame):
        raise SystemExit(128 + signum)

    signal.signal(signal.SIGTERM, stop)
    signal.signal(signal.SIGINT, stop)
    try:
        serve(guard, sys.stdin.fileno(), sys.stdout.fileno())
    finally:
        guard.close_session('the guard is stopping')
    return 0


if __name__ == '__main__':
    sys.exit(main())
